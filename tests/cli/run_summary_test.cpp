// What `polyform run` prints at the end: words for null metrics, sensible precision.
#include "run_summary.hpp"

#include <gtest/gtest.h>

namespace polyform::cli {
namespace {

nlohmann::json bullet_metrics() {
  return nlohmann::json::parse(R"({
    "shape_final": "6+0", "polygon_error_final": 0.000123456, "formation_time_s": 26.700000000000003,
    "polygon_side_final_m": 19.9987, "min_robot_distance_m": 3.0123456, "min_robot_distance_time_s": 0.0,
    "min_obstacle_clearance_m": 2.2777, "min_obstacle_clearance_time_s": 61.2, "goal_error_m": 0.03456,
    "robot_contacts": 0, "obstacle_contacts": 1, "tracking_error_max_m": 11.81, "tracking_error_rms_m": 1.234,
    "sim_time_s": 150.00000000000003, "wall_time_s": 41.25, "steps": 9000, "model": "bullet",
    "frames": 4501, "png_frames": 151})");
}

TEST(RunSummary, ReadsAsSentences) {
  EXPECT_EQ(run_summary(bullet_metrics(), "renders/hexagon"),
            "wrote renders/hexagon\n"
            "  shape 6+0, polygon error 0.000123, formed at 26.7 s, side 20.00 m\n"
            "  closest robots 3.01 m apart at 0.0 s, obstacle clearance 2.28 m at 61.2 s, goal error 0.03 m\n"
            "  0 robot-robot contacts, 1 obstacle contact, tracking error max 11.81 m, RMS 1.23 m\n"
            "  150.0 s simulated (9000 steps, bullet model) in 41.2 s, 3.6x real time; 4501 frames, 151 PNGs\n");
}

TEST(RunSummary, NullMetricsAreWordsNotNone) {
  nlohmann::json m = bullet_metrics();
  m["formation_time_s"] = nullptr;
  m["polygon_error_final"] = nullptr;
  m["polygon_side_final_m"] = nullptr;
  m["min_obstacle_clearance_m"] = nullptr;
  m["min_obstacle_clearance_time_s"] = nullptr;
  m["robot_contacts"] = nullptr;  // point masses
  m["obstacle_contacts"] = nullptr;
  m["tracking_error_max_m"] = nullptr;
  m["tracking_error_rms_m"] = nullptr;
  m["frames"] = 0;
  m["model"] = "point-mass";
  const std::string s = run_summary(m, "out");
  EXPECT_NE(s.find("never formed"), std::string::npos) << s;
  EXPECT_NE(s.find("no polygon (fewer than 3 active robots)"), std::string::npos) << s;
  EXPECT_NE(s.find("no obstacles"), std::string::npos) << s;
  EXPECT_EQ(s.find("none"), std::string::npos) << s;
  EXPECT_EQ(s.find("null"), std::string::npos) << s;
  EXPECT_EQ(s.find("contact"), std::string::npos) << s;
  EXPECT_EQ(s.find("frames"), std::string::npos) << s;
}

}  // namespace
}  // namespace polyform::cli
