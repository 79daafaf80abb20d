#pragma once
// Writes the run's outputs (trajectory.csv, timeseries.csv, contacts.csv, events.csv, agents.csv
// on the virtual feed, metrics.json) and
// keeps the summary figures. The file formats are a contract: docs/outputs.md.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "polyform/models/plant.hpp"
#include "polyform/run/output_file.hpp"
#include "polyform/sim/sample.hpp"
#include "polyform/sim/simulation.hpp"

namespace polyform {

/// The metrics.json fields a run writes as text ("model", "shape_final"); every other field is
/// a number, a count or null (docs/outputs.md).
[[nodiscard]] bool is_text_metric(std::string_view key);

/// Threshold of polygon_error under which the formation counts as formed.
inline constexpr double kFormedPolygonError = 0.05;

class Recorder {
 public:
  /// The CSV files of `sim`'s run in `dir`; agents.csv only when it has a virtual feed.
  Recorder(const std::filesystem::path& dir, const Simulation& sim);

  /// One output sample: a row per present robot in trajectory.csv (and, on the virtual feed, its
  /// ideal agent's position in agents.csv), one row in timeseries.csv.
  void record(const Simulation& sim, const Sample& sample);
  /// The events that have taken effect since the last call (record calls it too).
  void record_events(const Simulation& sim);
  /// Contacts reported by the plant since the last call.
  void record_contacts(const std::vector<Contact>& contacts);
  /// Summary figures (metrics.json content) of everything recorded.
  [[nodiscard]] nlohmann::json metrics(const Simulation& sim, double wall_time_s) const;
  /// Flushes, syncs and closes the CSV files; throws naming the file and the reason (disk full).
  void close();

  [[nodiscard]] const std::vector<Sample>& samples() const { return samples_; }

 private:
  OutputFile trajectory_;
  OutputFile timeseries_;
  OutputFile contacts_;
  OutputFile events_;
  std::size_t events_written_ = 0;
  std::optional<OutputFile> agents_;
  std::vector<std::string> extra_columns_;
  std::vector<Sample> samples_;
  std::vector<Contact> contacts_seen_;
  std::string line_;
  std::vector<double> extra_;
  double tracking_sum2_ = 0.0;
  long tracking_count_ = 0;
};

}  // namespace polyform
