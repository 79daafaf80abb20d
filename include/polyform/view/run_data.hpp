#pragma once
// What the replay page of one run shows, read from the run's folder (config.resolved.json,
// trajectory.csv, timeseries.csv, contacts.csv, agents.csv, metrics.json) into one document:
// numbers the plots need as JSON arrays, the robots' poses as base64 Float32 arrays, decimated
// in time so that a swarm's page stays small (docs/outputs.md, view.html).
#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>

namespace polyform::view {

struct RunDataLimits {
  std::size_t poses = 1'500'000;  ///< robots x pose frames at most (12 bytes each, 16 in base64)
  std::size_t series = 20'000;    ///< time-series points at most
  std::size_t contacts = 20'000;  ///< contacts listed at most (the count is always whole)
};

/// Whether `dir` holds a run's outputs (config.resolved.json, trajectory.csv, timeseries.csv).
[[nodiscard]] bool is_run_dir(const std::filesystem::path& dir);

/// The page's data of the run in `dir`. Throws ViewError (not a run folder, a file that cannot
/// be read or does not match the others) or ConfigError (config.resolved.json).
[[nodiscard]] nlohmann::json run_data(const std::filesystem::path& dir, const RunDataLimits& limits = {});

}  // namespace polyform::view
