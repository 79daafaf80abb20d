#pragma once
// `polyform view SWEEP_DIR`: the sweep's summary.csv as a table and a chart, SWEEP_DIR/view.html,
// each row linking to its run's replay page (docs/sweeps.md).
#include <cstddef>
#include <filesystem>

namespace polyform::view {

struct SweepViewResult {
  std::size_t runs = 0;             ///< rows of summary.csv
  std::size_t pages_written = 0;    ///< runs whose view.html was missing and is now written
  std::size_t pages_present = 0;    ///< runs that already had one
  std::size_t without_outputs = 0;  ///< rows with no run folder (failed, missing or removed)
};

/// Whether `dir` holds a sweep (summary.csv and runs/).
[[nodiscard]] bool is_sweep_dir(const std::filesystem::path& dir);

/// Writes SWEEP_DIR/view.html, and runs/<id>/view.html for each run folder present that has no
/// page yet, so every link of the page opens from the file system. Throws ViewError.
SweepViewResult write_sweep_view(const std::filesystem::path& dir);

}  // namespace polyform::view
