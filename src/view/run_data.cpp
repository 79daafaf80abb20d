#include "polyform/view/run_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "polyform/experiment/load.hpp"
#include "polyform/json/json_reader.hpp"
#include "polyform/models/robot_model.hpp"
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

}  // namespace

bool is_run_dir(const fs::path& dir) {
  return fs::is_regular_file(dir / "config.resolved.json") && fs::is_regular_file(dir / "trajectory.csv") &&
         fs::is_regular_file(dir / "timeseries.csv");
}

nlohmann::json run_data(const fs::path& dir, const RunDataLimits& limits) {
  if (!fs::is_directory(dir)) throw ViewError(dir.string() + ": no such folder");
  if (!is_run_dir(dir)) {
    throw ViewError(dir.string() +
                    " is not a run's output folder (it needs config.resolved.json, trajectory.csv and timeseries.csv)");
  }
  const fs::path config = dir / "config.resolved.json";
  const Experiment e = load_experiment(read_json_file(config.string()), config.string());
  const std::size_t robots = static_cast<std::size_t>(e.total_robots());

  // The time series: one row per sample.
  CsvRows series(dir / "timeseries.csv");
  const std::vector<std::string> names = {"polygon_error",
                                          "min_robot_distance",
                                          "min_obstacle_clearance",
                                          "energy",
                                          "centre_x",
                                          "centre_y",
                                          "goal_x",
                                          "goal_y",
                                          "tracking_error_max",
                                          "active"};
  std::vector<int> cols;
  cols.reserve(names.size());
  for (const auto& n : names) cols.push_back(series.column(n));
  const int ct = series.require("t");
  std::vector<double> t;
  std::vector<std::vector<double>> values(names.size());
  series.each([&](const std::vector<std::string_view>& f) {
    t.push_back(number(f[static_cast<std::size_t>(ct)]));
    for (std::size_t c = 0; c < names.size(); ++c) {
      values[c].push_back(cols[c] >= 0 ? number(f[static_cast<std::size_t>(cols[c])]) : std::nan(""));
    }
  });
  if (t.empty()) throw ViewError((dir / "timeseries.csv").string() + " has no samples");

  nlohmann::json d;
  d["kind"] = "run";
  d["name"] = e.name;
  d["model"] = e.sim.model == ModelKind::Bullet ? "bullet" : "point-mass";
  d["robots"] = robots;
  d["duration"] = e.sim.duration;
  d["sample_period"] = e.sim.sample_period;
  d["trail_seconds"] = e.render.trail_seconds;
  d["polygon_max_robots"] = render::kMaxPolygonRobots;
  const RobotBody b = drawn_body(e);
  d["body"] = {{"length", b.chassis.length},    {"width", b.chassis.width},
               {"offset", b.chassis.offset},    {"wheel_radius", b.wheels.radius},
               {"wheel_width", b.wheels.width}, {"track_width", b.wheels.track_width}};
  d["obstacles"] = nlohmann::json::array();
  for (const auto& o : e.obstacles) d["obstacles"].push_back({o.centre.x(), o.centre.y(), o.radius});
  d["events"] = nlohmann::json::array();
  if (fs::is_regular_file(dir / "events.csv")) {
    // When each took effect: a join waits for its place, so it may be later than set.
    CsvRows csv(dir / "events.csv");
    const auto c_t = static_cast<std::size_t>(csv.require("t"));
    const auto c_robot = static_cast<std::size_t>(csv.require("robot"));
    const auto c_kind = static_cast<std::size_t>(csv.require("kind"));
    const auto c_scheduled = static_cast<std::size_t>(csv.require("scheduled"));
    csv.each([&](const std::vector<std::string_view>& f) {
      if (f[c_kind] != "join" && f[c_kind] != "fail") {
        throw ViewError((dir / "events.csv").string() + ": kind \"" + std::string(f[c_kind]) +
                        "\" is neither \"fail\" nor \"join\"");
      }
      d["events"].push_back({{"t", number(f[c_t])},
                             {"robot", number(f[c_robot])},
                             {"kind", f[c_kind] == "join" ? "join" : "failure"},
                             {"scheduled", number(f[c_scheduled])}});
    });
  } else {
    // A run written before events.csv existed: the times the events were set for.
    for (const auto& ev : e.events) {
      d["events"].push_back({{"t", ev.time},
                             {"robot", ev.robot},
                             {"kind", ev.kind == Event::Kind::Join ? "join" : "failure"},
                             {"scheduled", ev.time}});
    }
  }

  const std::size_t series_stride = std::max<std::size_t>(1, (t.size() + limits.series - 1) / limits.series);
  nlohmann::json s;
  s["t"] = nlohmann::json::array();
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i % series_stride == 0 || i + 1 == t.size()) s["t"].push_back(t[i]);
  }
  for (std::size_t c = 0; c < names.size(); ++c) {
    nlohmann::json& column = s[names[c]];
    column = nlohmann::json::array();
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (i % series_stride == 0 || i + 1 == t.size()) column.push_back(finite_or_null(values[c][i]));
    }
  }
  d["series"] = std::move(s);

  // Poses: every stride-th sample so that robots x frames stays within the budget.
  const std::size_t stride =
      std::max<std::size_t>(1, (t.size() * std::max<std::size_t>(robots, 1) + limits.poses - 1) / limits.poses);
  std::vector<double> frame_t;
  const std::vector<long> frame = frame_of_sample(t.size(), stride, frame_t, t);
  std::vector<std::uint8_t> active;
  const std::vector<float> poses =
      per_robot(dir / "trajectory.csv", {"x", "y", "theta"}, t, frame, frame_t.size(), robots, &active);
  d["frames"] = {{"stride", stride}, {"t", frame_t}, {"pose", float_bytes(poses)}, {"active", byte_string(active)}};
  if (fs::is_regular_file(dir / "agents.csv")) {
    d["frames"]["agents"] =
        float_bytes(per_robot(dir / "agents.csv", {"x", "y"}, t, frame, frame_t.size(), robots, nullptr));
  } else {
    d["frames"]["agents"] = nullptr;
  }

  nlohmann::json contacts = nlohmann::json::array();
  std::size_t contact_count = 0;
  if (fs::is_regular_file(dir / "contacts.csv")) {
    CsvRows csv(dir / "contacts.csv");
    const int c_t = csv.require("t");
    const int c_robot = csv.require("robot");
    const int c_with = csv.require("with");
    const int c_other = csv.require("other");
    csv.each([&](const std::vector<std::string_view>& f) {
      if (++contact_count > limits.contacts) return;
      contacts.push_back({number(f[static_cast<std::size_t>(c_t)]), number(f[static_cast<std::size_t>(c_robot)]),
                          f[static_cast<std::size_t>(c_with)] == "robot" ? 0 : 1,
                          number(f[static_cast<std::size_t>(c_other)])});
    });
  }
  d["contacts"] = std::move(contacts);
  d["contact_count"] = contact_count;
  d["metrics"] = nullptr;
  if (fs::is_regular_file(dir / "metrics.json")) {
    std::ifstream in(dir / "metrics.json");
    d["metrics"] = nlohmann::json::parse(in, nullptr, false);
    if (d["metrics"].is_discarded()) d["metrics"] = nullptr;
  }
  return d;
}

}  // namespace polyform::view
