#include "polyform/view/run_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "polyform/experiment/fields.hpp"
#include "polyform/experiment/load.hpp"
#include "polyform/json/json_reader.hpp"
#include "polyform/models/robot_model.hpp"
#include "polyform/render/colours.hpp"
#include "polyform/render/markers.hpp"
#include "polyform/render/trail_recorder.hpp"
#include "polyform/view/base64.hpp"
#include "polyform/view/csv_rows.hpp"
#include "polyform/view/view_error.hpp"

namespace polyform::view {
namespace fs = std::filesystem;
namespace {

constexpr float kAbsent = std::numeric_limits<float>::quiet_NaN();

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string float_bytes(const std::vector<float>& v) {
  std::string bytes(v.size() * sizeof(float), '\0');
  std::memcpy(bytes.data(), v.data(), bytes.size());
  return base64(bytes);
}

std::string byte_string(const std::vector<std::uint8_t>& v) {
  std::string bytes(v.size(), '\0');
  std::memcpy(bytes.data(), v.data(), v.size());
  return base64(bytes);
}

RobotBody drawn_body(const Experiment& e) {
  // The point masses are drawn with the nominal body, as in the frames.
  if (e.sim.model != ModelKind::Bullet) return nominal_point_mass_body();
  return load_robot_model(robot_model_path(e.robots.model)).body;
}

// The samples kept as pose frames: every stride-th, and the last.
std::vector<long> frame_of_sample(std::size_t samples, std::size_t stride, std::vector<double>& kept_t,
                                  const std::vector<double>& t) {
  std::vector<long> frame(samples, -1);
  for (std::size_t i = 0; i < samples; ++i) {
    if (i % stride == 0 || i + 1 == samples) {
      frame[i] = static_cast<long>(kept_t.size());
      kept_t.push_back(t[i]);
    }
  }
  return frame;
}

// Reads a per-robot CSV (t, robot, then `columns`) into frames x robots x columns floats; NaN
// where a robot is absent. Rows follow the samples in order: a new t is the next sample.
std::vector<float> per_robot(const fs::path& path, const std::vector<const char*>& columns,
                             const std::vector<double>& t, const std::vector<long>& frame, std::size_t frames,
                             std::size_t robots, std::vector<std::uint8_t>* active) {
  CsvRows csv(path);
  const int ct = csv.require("t");
  const int cr = csv.require("robot");
  std::vector<int> cols;
  cols.reserve(columns.size());
  for (const char* c : columns) cols.push_back(csv.require(c));
  const int ca = active != nullptr ? csv.require("active") : -1;
  const std::size_t width = cols.size();
  std::vector<float> out(frames * robots * width, kAbsent);
  if (active != nullptr) active->assign(frames * robots, 0);
  long sample = -1;
  double last_t = std::numeric_limits<double>::quiet_NaN();
  csv.each([&](const std::vector<std::string_view>& f) {
    const double row_t = number(f[static_cast<std::size_t>(ct)]);
    if (!(row_t == last_t)) {
      ++sample;
      last_t = row_t;
      if (static_cast<std::size_t>(sample) >= t.size() ||
          std::abs(t[static_cast<std::size_t>(sample)] - row_t) > 1e-6) {
        throw ViewError(path.string() + ": the sample at t = " + std::string(f[static_cast<std::size_t>(ct)]) +
                        " is not the next one of timeseries.csv (files of different runs?)");
      }
    }
    const long k = frame[static_cast<std::size_t>(sample)];
    if (k < 0) return;
    const double id = number(f[static_cast<std::size_t>(cr)]);
    if (!(id >= 0.0) || id >= static_cast<double>(robots)) {
      throw ViewError(path.string() + ": robot " + std::string(f[static_cast<std::size_t>(cr)]) +
                      " is not one of the experiment's " + std::to_string(robots));
    }
    const std::size_t at = static_cast<std::size_t>(k) * robots + static_cast<std::size_t>(id);
    for (std::size_t c = 0; c < width; ++c) {
      out[at * width + c] = static_cast<float>(number(f[static_cast<std::size_t>(cols[c])]));
    }
    if (active != nullptr) (*active)[at] = number(f[static_cast<std::size_t>(ca)]) == 1.0 ? 1 : 0;
  });
  return out;
}

// The time series' columns the page plots (null where a column is absent).
const std::vector<std::string> kSeriesColumns = {"polygon_error",
                                                 "min_robot_distance",
                                                 "min_obstacle_clearance",
                                                 "energy",
                                                 "centre_x",
                                                 "centre_y",
                                                 "goal_x",
                                                 "goal_y",
                                                 "tracking_error_max",
                                                 "active"};

/// timeseries.csv: t, and kSeriesColumns (NaN where absent), one row per sample.
struct Series {
  std::vector<double> t;
  std::vector<std::vector<double>> values;  // per column of kSeriesColumns
};

Series read_series(const fs::path& file) {
  CsvRows csv(file);
  std::vector<int> cols;
  cols.reserve(kSeriesColumns.size());
  for (const auto& n : kSeriesColumns) cols.push_back(csv.column(n));
  const int ct = csv.require("t");
  Series s;
  s.values.resize(kSeriesColumns.size());
  csv.each([&](const std::vector<std::string_view>& f) {
    s.t.push_back(number(f[static_cast<std::size_t>(ct)]));
    for (std::size_t c = 0; c < kSeriesColumns.size(); ++c) {
      s.values[c].push_back(cols[c] >= 0 ? number(f[static_cast<std::size_t>(cols[c])]) : std::nan(""));
    }
  });
  if (s.t.empty()) throw ViewError(file.string() + " has no samples");
  return s;
}

/// The plots' series: every stride-th sample and the last, at most limits.series of them.
nlohmann::json series_json(const Series& series, const RunDataLimits& limits) {
  const std::size_t samples = series.t.size();
  const std::size_t stride = std::max<std::size_t>(1, (samples + limits.series - 1) / limits.series);
  const auto kept = [&](std::size_t i) { return i % stride == 0 || i + 1 == samples; };
  nlohmann::json s;
  s["t"] = nlohmann::json::array();
  for (std::size_t i = 0; i < samples; ++i) {
    if (kept(i)) s["t"].push_back(series.t[i]);
  }
  for (std::size_t c = 0; c < kSeriesColumns.size(); ++c) {
    nlohmann::json& column = s[kSeriesColumns[c]];
    column = nlohmann::json::array();
    for (std::size_t i = 0; i < samples; ++i) {
      if (kept(i)) column.push_back(finite_or_null(series.values[c][i]));
    }
  }
  return s;
}

nlohmann::json body_json(const RobotBody& b) {
  return {{"length", b.chassis.length},      {"width", b.chassis.width},      {"offset", b.chassis.offset},
          {"wheel_radius", b.wheels.radius}, {"wheel_width", b.wheels.width}, {"track_width", b.wheels.track_width}};
}

/// The robots' colours in the frames (render/colours.hpp): RGB bytes, three per robot, and a
/// failed robot's [r, g, b].
nlohmann::json palette_json(std::size_t robots) {
  std::vector<std::uint8_t> rgb;
  rgb.reserve(3 * robots);
  for (std::size_t i = 0; i < robots; ++i) {
    const render::Rgba c = render::robot_colour(static_cast<int>(i));
    rgb.insert(rgb.end(), {c.r, c.g, c.b});
  }
  const render::Rgba failed = render::failed_colour();
  return {{"robots", byte_string(rgb)}, {"failed", {failed.r, failed.g, failed.b}}};
}

/// The frames' rules of size that the page draws by (render/markers.hpp), px, and the body's
/// largest extent (m) they apply to.
nlohmann::json drawing_json(const RobotBody& body) {
  return {{"min_robot_pixels", render::kMinRobotPixels},
          {"detailed_robot_pixels", render::kDetailedRobotPixels},
          {"trail_step_pixels", render::kTrailStepPixels},
          {"robot_extent", render::robot_extent(body)}};
}

nlohmann::json obstacles_json(const Experiment& e) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& o : e.obstacles) out.push_back({o.centre.x(), o.centre.y(), o.radius});
  return out;
}

/// The page's name of an event's kind (web/src/run.js).
const char* page_kind(Event::Kind kind) { return kind == Event::Kind::Join ? "join" : "failure"; }

/// events.csv: when each event took effect (a join waits for its place, so it may be later than set).
nlohmann::json events_taken_effect(const fs::path& file) {
  CsvRows csv(file);
  const auto c_t = static_cast<std::size_t>(csv.require("t"));
  const auto c_robot = static_cast<std::size_t>(csv.require("robot"));
  const auto c_kind = static_cast<std::size_t>(csv.require("kind"));
  const auto c_scheduled = static_cast<std::size_t>(csv.require("scheduled"));
  nlohmann::json out = nlohmann::json::array();
  csv.each([&](const std::vector<std::string_view>& f) {
    const std::optional<Event::Kind> kind = event_choices().value(f[c_kind]);
    if (!kind) {
      throw ViewError(file.string() + ": kind \"" + std::string(f[c_kind]) + "\" is neither " +
                      event_choices().listed("\"", " nor "));
    }
    out.push_back({{"t", number(f[c_t])},
                   {"robot", number(f[c_robot])},
                   {"kind", page_kind(*kind)},
                   {"scheduled", number(f[c_scheduled])}});
  });
  return out;
}

/// A run written before events.csv existed: the times the events were set for.
nlohmann::json events_as_set(const Experiment& e) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& ev : e.events) {
    out.push_back({{"t", ev.time}, {"robot", ev.robot}, {"kind", page_kind(ev.kind)}, {"scheduled", ev.time}});
  }
  return out;
}

/// The robots' poses and activity (and their agents', where agents.csv is), at every stride-th
/// sample and the last, so that robots x frames stays within limits.poses.
nlohmann::json frames_json(const fs::path& dir, const std::vector<double>& t, std::size_t robots,
                           const RunDataLimits& limits) {
  const std::size_t stride =
      std::max<std::size_t>(1, (t.size() * std::max<std::size_t>(robots, 1) + limits.poses - 1) / limits.poses);
  std::vector<double> frame_t;
  const std::vector<long> frame = frame_of_sample(t.size(), stride, frame_t, t);
  std::vector<std::uint8_t> active;
  const std::vector<float> poses =
      per_robot(dir / "trajectory.csv", {"x", "y", "theta"}, t, frame, frame_t.size(), robots, &active);
  nlohmann::json out = {
      {"stride", stride}, {"t", frame_t}, {"pose", float_bytes(poses)}, {"active", byte_string(active)}};
  out["agents"] = nullptr;
  if (fs::is_regular_file(dir / "agents.csv")) {
    out["agents"] = float_bytes(per_robot(dir / "agents.csv", {"x", "y"}, t, frame, frame_t.size(), robots, nullptr));
  }
  return out;
}

/// contacts.csv's first limits.contacts contacts, each [t, robot, 0 (a robot) or 1 (an
/// obstacle), other], and how many it holds in all.
std::pair<nlohmann::json, std::size_t> read_contacts(const fs::path& file, const RunDataLimits& limits) {
  nlohmann::json contacts = nlohmann::json::array();
  std::size_t count = 0;
  if (!fs::is_regular_file(file)) return {contacts, count};
  CsvRows csv(file);
  const auto c_t = static_cast<std::size_t>(csv.require("t"));
  const auto c_robot = static_cast<std::size_t>(csv.require("robot"));
  const auto c_with = static_cast<std::size_t>(csv.require("with"));
  const auto c_other = static_cast<std::size_t>(csv.require("other"));
  csv.each([&](const std::vector<std::string_view>& f) {
    if (++count > limits.contacts) return;
    contacts.push_back({number(f[c_t]), number(f[c_robot]), f[c_with] == "robot" ? 0 : 1, number(f[c_other])});
  });
  return {contacts, count};
}

/// metrics.json as it is, or null if absent or not JSON.
nlohmann::json metrics_json(const fs::path& file) {
  if (!fs::is_regular_file(file)) return nullptr;
  std::ifstream in(file);
  nlohmann::json m = nlohmann::json::parse(in, nullptr, false);
  return m.is_discarded() ? nlohmann::json(nullptr) : m;
}

void require_run_dir(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw ViewError(dir.string() + ": no such folder");
  if (!is_run_dir(dir)) {
    throw ViewError(dir.string() +
                    " is not a run's output folder (it needs config.resolved.json, trajectory.csv and timeseries.csv)");
  }
}

/// What the page shows of the experiment: its name, model, robots, times, body (with the
/// frames' palette and sizes) and obstacles.
void add_experiment(nlohmann::json& d, const Experiment& e) {
  d["name"] = e.name;
  d["model"] = std::string(model_choices().name(e.sim.model));
  d["robots"] = static_cast<std::size_t>(e.total_robots());
  d["duration"] = e.sim.duration;
  d["sample_period"] = e.sim.sample_period;
  d["trail_seconds"] = e.render.trail_seconds;
  const RobotBody body = drawn_body(e);
  d["body"] = body_json(body);
  d["drawing"] = drawing_json(body);
  d["palette"] = palette_json(static_cast<std::size_t>(e.total_robots()));
  d["obstacles"] = obstacles_json(e);
}

}  // namespace

bool is_run_dir(const fs::path& dir) {
  return fs::is_regular_file(dir / "config.resolved.json") && fs::is_regular_file(dir / "trajectory.csv") &&
         fs::is_regular_file(dir / "timeseries.csv");
}

nlohmann::json run_data(const fs::path& dir, const RunDataLimits& limits) {
  require_run_dir(dir);
  const fs::path config = dir / "config.resolved.json";
  const Experiment e = load_experiment(read_json_file(config.string()), config.string());
  const Series series = read_series(dir / "timeseries.csv");
  nlohmann::json d;
  d["kind"] = "run";
  add_experiment(d, e);
  d["polygon_max_robots"] = render::kMaxPolygonRobots;
  d["events"] = fs::is_regular_file(dir / "events.csv") ? events_taken_effect(dir / "events.csv") : events_as_set(e);
  d["series"] = series_json(series, limits);
  d["frames"] = frames_json(dir, series.t, static_cast<std::size_t>(e.total_robots()), limits);
  auto [contacts, contact_count] = read_contacts(dir / "contacts.csv", limits);
  d["contacts"] = std::move(contacts);
  d["contact_count"] = contact_count;
  d["metrics"] = metrics_json(dir / "metrics.json");
  return d;
}

}  // namespace polyform::view
