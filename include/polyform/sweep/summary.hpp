#pragma once
// What a sweep's runs add up to: summary.csv (one row per run), timings.csv (wall times, kept
// apart so that the summary is deterministic), and per combination of the non-seed axes
// summary.json and summary.md (fraction formed, formation time median and p90, worst distances,
// contacts, goal error). Columns and fields: docs/sweeps.md.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "polyform/sweep/sweep_dir.hpp"
#include "polyform/sweep/sweep_spec.hpp"

namespace polyform::sweep {

/// Every run's record, in run order.
std::vector<RunRecord> read_records(const Sweep& sweep, const SweepDir& dir);

/// One combination of the non-seed axes.
struct GroupStats {
  std::size_t runs = 0, ok = 0, failed = 0, missing = 0, formed = 0;
  std::optional<double> formed_fraction;         ///< formed / (ok + failed)
  std::optional<double> formation_time_median;   ///< s, over the formed runs
  std::optional<double> formation_time_p90;      ///< s
  std::optional<double> min_robot_distance;      ///< m, smallest over the ok runs
  std::optional<double> min_obstacle_clearance;  ///< m
  std::optional<long long> robot_contacts;       ///< total (null: the model counts none)
  std::optional<long long> obstacle_contacts;
  std::optional<double> goal_error_median;  ///< m
};
std::vector<GroupStats> group_stats(const Sweep& sweep, const std::vector<RunRecord>& records);

/// Linear interpolation between closest ranks (numpy's default); nullopt for no values.
std::optional<double> percentile(std::vector<double> values, double p);

std::string summary_csv(const Sweep& sweep, const std::vector<RunRecord>& records);
std::string timings_csv(const Sweep& sweep, const std::vector<RunRecord>& records);
nlohmann::json summary_json(const Sweep& sweep, const std::vector<RunRecord>& records);
/// The per-combination table in Markdown (also what the command prints at the end).
std::string summary_table(const Sweep& sweep, const std::vector<RunRecord>& records);
std::string summary_md(const Sweep& sweep, const std::vector<RunRecord>& records);

/// Writes the four files into the sweep's folder (each atomically).
void write_summary(const Sweep& sweep, const SweepDir& dir, const std::vector<RunRecord>& records);

/// A CSV field, quoted when it must be.
std::string csv_field(const std::string& text);

}  // namespace polyform::sweep
