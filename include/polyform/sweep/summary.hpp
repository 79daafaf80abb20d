#pragma once
// What a sweep's runs add up to: summary.csv (one row per run), timings.csv (wall times, kept
// apart so that the summary is deterministic), and per combination of the non-seed axes
// summary.json and summary.md (fraction formed, formation time median and p90, worst distances,
// contacts, goal error). Columns and fields: docs/sweeps.md.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <functional>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "polyform/sweep/sweep_dir.hpp"
#include "polyform/sweep/sweep_spec.hpp"

namespace polyform::sweep {

/// What the summary keeps of one run: its status and the few numbers the statistics need, not its
/// metrics.json (about 150 bytes a run, so a 1,000,000-run sweep's summary fits in memory).
struct RunDigest {
  RunStatus status = RunStatus::Missing;
  std::string message;  ///< failed: the run's error
  std::optional<double> wall_time_s;
  std::optional<double> formation_time_s;  ///< null: not formed
  std::optional<double> min_robot_distance_m;
  std::optional<double> min_obstacle_clearance_m;
  std::optional<double> goal_error_m;
  std::optional<long long> robot_contacts;  ///< null: the model counts none
  std::optional<long long> obstacle_contacts;
};

/// Every run's digest in run order, and the columns of summary.csv: every scalar metric some ok
/// run has (but the wall time), in name order, so that the same set of runs gives the same columns.
struct SweepDigest {
  std::vector<RunDigest> runs;
  std::set<std::string> columns;
  /// Appends the next run (in run order).
  void add(const RunRecord& record);
};

/// Reads every run of the sweep once, keeping only its digest.
SweepDigest read_digest(const Sweep& sweep, const SweepDir& dir);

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
std::vector<GroupStats> group_stats(const Sweep& sweep, const std::vector<RunDigest>& runs);

/// Linear interpolation between closest ranks (numpy's default); nullopt for no values.
std::optional<double> percentile(std::vector<double> values, double p);

/// summary.csv, a row at a time: `record(i)` gives run i's record (read again from its folder, so
/// that no more than one metrics.json is held at once).
void summary_csv(const Sweep& sweep, const std::set<std::string>& columns,
                 const std::function<RunRecord(std::size_t)>& record, std::ostream& out);
std::string timings_csv(const Sweep& sweep, const std::vector<RunDigest>& runs);
nlohmann::json summary_json(const Sweep& sweep, const std::vector<RunDigest>& runs);
/// The per-combination table in Markdown (also what the command prints at the end).
std::string summary_table(const Sweep& sweep, const std::vector<RunDigest>& runs);
std::string summary_md(const Sweep& sweep, const std::vector<RunDigest>& runs);

/// Writes the four files into the sweep's folder (each atomically); returns the digest.
SweepDigest write_summary(const Sweep& sweep, const SweepDir& dir);

/// A CSV field, quoted when it must be.
std::string csv_field(const std::string& text);

}  // namespace polyform::sweep
