#pragma once
// A sweep file: a base experiment, overrides, and axes whose product is the list of runs.
// Parsed, expanded and every run validated by load_sweep() before anything runs; the format
// and the order of the runs are described in docs/sweeps.md. A run's document and experiment
// are built when asked for (Sweep::document, Sweep::experiment), never kept for every run.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <vector>

#include "polyform/experiment/experiment.hpp"
#include "polyform/sweep/run_list.hpp"

namespace polyform::sweep {

/// The experiment field the `seeds` axis sets.
inline constexpr const char* kSeedPointer = "/robots/placement/seed";

/// One axis: an experiment field (a JSON pointer into the experiment document) and its values.
struct Axis {
  std::string pointer;     ///< "/law/k_c1"; for the seeds axis kSeedPointer
  std::string column;      ///< its column in summary.csv: the pointer, or "seed"
  std::string sweep_path;  ///< where its values are in the sweep file: "/axes/~1law~1k_c1", "/seeds"
  bool range = false;      ///< values came from {"from", "to"} (no element paths)
  bool seed = false;       ///< the seeds axis (always the last axis)
  std::vector<nlohmann::json> values;

  /// The sweep file's JSON path of value `i` ("/axes/~1law~1k_c1/2"; for a range "/seeds").
  [[nodiscard]] std::string value_path(std::size_t i) const;
};

/// A loaded sweep file. The file's keys (name, base, overrides, render; axes and seeds, which
/// become `axes`) are described by its walk (sweep_spec.cpp) and in docs/sweeps.md; the comments
/// here say what the walk does not.
struct Sweep {  // NOLINT(bugprone-exception-escape): as RunRecord, nlohmann::json's noexcept move
  std::string name;
  std::string file;          ///< the sweep file ("" for an in-memory document)
  nlohmann::json base;       ///< the base experiment's document (a base file name's file, read)
  std::string base_label;    ///< where the base came from (its file name or "the inline base")
  nlohmann::json overrides;  ///< as in the file (an empty object when it has none)
  bool render = false;
  std::vector<Axis> axes;   ///< non-seed axes sorted by pointer, then the seeds axis
  nlohmann::json run_base;  ///< the base with the overrides and the render flag: every run's start
  RunList runs;             ///< the product, first axis outermost, seeds innermost
  std::size_t groups = 1;   ///< number of combinations of the non-seed axes
  /// Identity of the resolved sweep (16 hex digits): FNV-1a of the JSON text
  /// {"axes": [{"column", "pointer"} ...], "runs": [{"experiment", "id", "values"} ...]} with each
  /// run's resolved experiment (to_json). sweep.json in the output folder stores it.
  std::string hash;

  /// The non-seed axes (all but a trailing seeds axis).
  [[nodiscard]] std::size_t group_axes() const;
  /// "seed = 3, /law/k_c1 = 0.5" for a run.
  [[nodiscard]] std::string describe(const Run& run) const;
  /// The run's axis values, in axis order.
  [[nodiscard]] nlohmann::json values(const Run& run) const;
  /// The experiment document the run runs: run_base with the run's axis values.
  [[nodiscard]] nlohmann::json document(const Run& run) const;
  /// That document loaded. load_sweep validated every run, so for a loaded sweep it does not throw.
  [[nodiscard]] Experiment experiment(const Run& run) const;
};

/// Reads, expands and validates a sweep file. Throws ConfigError naming the sweep file's JSON
/// path (for an axis value that makes a bad experiment: that value's path, and the experiment's
/// message). A relative "base" path is relative to the sweep file's folder.
Sweep load_sweep_file(const std::string& file);
/// The same for a document already read; `file` labels errors and anchors a relative base.
Sweep load_sweep(const nlohmann::json& doc, const std::string& file);

/// The table of the sweep file's fields in docs/sweeps.md, the documenting visitor
/// (json/field_visitor.hpp) over the walk that also drives load_sweep's reading of the file
/// (tests/sweep/sweep_spec_test.cpp fails when the two differ).
std::string sweep_field_table();

/// The runs of share `task` of `of` (0 <= task < of): the indices i with i % of == task, in order.
std::vector<std::size_t> share(std::size_t runs, std::size_t task, std::size_t of);

/// An axis or override value as a summary cell: strings as they are, everything else as JSON.
std::string value_text(const nlohmann::json& value);

}  // namespace polyform::sweep
