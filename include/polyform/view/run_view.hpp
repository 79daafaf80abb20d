#pragma once
// `polyform view RUN_DIR`: the run's replay page, RUN_DIR/view.html (docs/outputs.md).
#include <filesystem>

namespace polyform::view {

/// The name of the page in a run's or a sweep's folder.
inline constexpr const char* kViewFile = "view.html";

/// Writes `dir`/view.html for the run whose outputs are in `dir` (written whole or not at all).
/// Returns its size in bytes. Throws ViewError or ConfigError (bad input: nothing written).
std::uintmax_t write_run_view(const std::filesystem::path& dir);

}  // namespace polyform::view
