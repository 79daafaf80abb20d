#include "run_summary.hpp"

#include <cstdio>

namespace polyform::cli {
namespace {

bool has_number(const nlohmann::json& m, const char* key) { return m.contains(key) && m[key].is_number(); }

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Three significant digits: a polygon error spans 1e-6 ... 1.
std::string significant(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string count(long n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

}  // namespace

std::string run_summary(const nlohmann::json& m, const std::string& out_dir) {
  std::string s = "wrote " + out_dir + "\n";

  s += "  shape " + m.value("shape_final", std::string("?"));
  s += has_number(m, "polygon_error_final") ? ", polygon error " + significant(m["polygon_error_final"].get<double>())
                                            : ", no polygon (fewer than 3 active robots)";
  s += has_number(m, "formation_time_s") ? ", formed at " + fixed(m["formation_time_s"].get<double>(), 1) + " s"
                                         : ", never formed";
  if (has_number(m, "polygon_side_final_m")) s += ", side " + fixed(m["polygon_side_final_m"].get<double>(), 2) + " m";
  s += "\n";

  s += "  closest robots ";
  s += has_number(m, "min_robot_distance_m") ? fixed(m["min_robot_distance_m"].get<double>(), 2) + " m apart at " +
                                                   fixed(m["min_robot_distance_time_s"].get<double>(), 1) + " s"
                                             : std::string("- (one robot)");
  s += has_number(m, "min_obstacle_clearance_m")
           ? ", obstacle clearance " + fixed(m["min_obstacle_clearance_m"].get<double>(), 2) + " m at " +
                 fixed(m["min_obstacle_clearance_time_s"].get<double>(), 1) + " s"
           : std::string(", no obstacles");
  if (has_number(m, "goal_error_m")) s += ", goal error " + fixed(m["goal_error_m"].get<double>(), 2) + " m";
  s += "\n";

  std::string physical;
  if (has_number(m, "robot_contacts")) {
    physical = count(m["robot_contacts"].get<long>(), "robot-robot contact", "robot-robot contacts") + ", " +
               count(m["obstacle_contacts"].get<long>(), "obstacle contact", "obstacle contacts");
  }
  if (has_number(m, "tracking_error_max_m")) {
    physical += (physical.empty() ? "" : ", ") + std::string("tracking error max ") +
                fixed(m["tracking_error_max_m"].get<double>(), 2) + " m, RMS " +
                fixed(m["tracking_error_rms_m"].get<double>(), 2) + " m";
  }
  if (!physical.empty()) s += "  " + physical + "\n";

  const double sim_time = m.value("sim_time_s", 0.0);
  const double wall = m.value("wall_time_s", 0.0);
  s += "  " + fixed(sim_time, 1) + " s simulated (" + std::to_string(m.value("steps", 0L)) + " steps, " +
       m.value("model", std::string("?")) + " model) in " + fixed(wall, 1) + " s";
  if (wall > 0.0) s += ", " + fixed(sim_time / wall, 1) + "x real time";
  const long frames = m.value("frames", 0L);
  if (frames > 0) {
    s += "; " + count(frames, "frame", "frames");
    if (has_number(m, "png_frames")) s += ", " + count(m["png_frames"].get<long>(), "PNG", "PNGs");
  }
  s += "\n";
  return s;
}

}  // namespace polyform::cli
