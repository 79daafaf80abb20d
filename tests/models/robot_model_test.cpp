#include "polyform/models/robot_model.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "polyform/json/config_error.hpp"
#include "support/docs_table.hpp"

namespace polyform {
namespace {

nlohmann::json asset() { return to_json(load_robot_model(robot_model_path("diff_drive"))); }

// Expects parse_robot_model(j) to throw a ConfigError at `path` whose text names the file.
void expect_error(const nlohmann::json& j, const std::string& path, const std::string& words) {
  try {
    (void)parse_robot_model(j, "robot.json");
    FAIL() << "no error for " << path;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), path) << e.what();
    EXPECT_EQ(e.file(), "robot.json");
    EXPECT_NE(std::string(e.what()).find("robot.json: " + path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(RobotModel, AssetFileLoadsWithItsValues) {
  const auto path = robot_model_path("diff_drive");
  EXPECT_TRUE(std::filesystem::exists(path)) << path;
  EXPECT_EQ(path, std::string(POLYFORM_SOURCE_DIR) + "/assets/robots/diff_drive.json");
  const auto m = load_robot_model(path);
  EXPECT_EQ(m.name, "diff_drive");
  EXPECT_DOUBLE_EQ(m.body.chassis.mass, 300.0);
  EXPECT_DOUBLE_EQ(m.body.wheels.radius, 0.35);
  EXPECT_DOUBLE_EQ(m.body.wheels.track_width, 1.3);
  EXPECT_DOUBLE_EQ(m.body.caster.position, 1.1);
  EXPECT_DOUBLE_EQ(m.body.motor.torque_limit, 350.0);
}

TEST(RobotModel, ToJsonRoundTrips) {
  auto j = asset();
  j["wheels"]["radius"] = 0.4;
  j["controller"]["k_v"] = 5.5;
  const auto m = parse_robot_model(j, "x.json");
  EXPECT_DOUBLE_EQ(m.body.wheels.radius, 0.4);
  EXPECT_DOUBLE_EQ(m.controller.speed_loop.k_v, 5.5);
  EXPECT_EQ(to_json(m), j);
}

// The controller section's keys are the fields of the control layer's own structs: each key,
// given a value of its own, lands in the member of its name.
TEST(RobotModel, EveryControllerKeyReachesItsMember) {
  auto j = asset();
  j["controller"] = {{"k_v", 7.1},
                     {"k_omega", 7.2},
                     {"xi_epsilon", 1.3},
                     {"stop_acceleration", 0.04},
                     {"stop_speed", 0.015},
                     {"stop_time", 0.6},
                     {"max_lead", 1.4},
                     {"min_turn_radius", 1.5},
                     {"acceleration_margin", 0.7}};
  const RobotModel::Controller c = parse_robot_model(j, "x.json").controller;
  EXPECT_EQ(c.speed_loop.k_v, 7.1);
  EXPECT_EQ(c.speed_loop.k_omega, 7.2);
  EXPECT_EQ(c.dfl.xi_epsilon, 1.3);
  EXPECT_EQ(c.dfl.stop_acceleration, 0.04);
  EXPECT_EQ(c.dfl.stop_speed, 0.015);
  EXPECT_EQ(c.dfl.stop_time, 0.6);
  EXPECT_EQ(c.dfl.max_lead, 1.4);
  EXPECT_EQ(c.dfl.min_turn_radius, 1.5);
  EXPECT_EQ(c.acceleration_margin, 0.7);
  // The shipped file holds the control layer's defaults.
  const RobotModel::Controller shipped = load_robot_model(robot_model_path("diff_drive")).controller;
  const DflParams dfl;
  const SpeedLoopGains gains;
  EXPECT_EQ(shipped.speed_loop.k_v, gains.k_v);
  EXPECT_EQ(shipped.speed_loop.k_omega, gains.k_omega);
  EXPECT_EQ(shipped.dfl.xi_epsilon, dfl.xi_epsilon);
  EXPECT_EQ(shipped.dfl.stop_acceleration, dfl.stop_acceleration);
  EXPECT_EQ(shipped.dfl.stop_speed, dfl.stop_speed);
  EXPECT_EQ(shipped.dfl.stop_time, dfl.stop_time);
  EXPECT_EQ(shipped.dfl.max_lead, dfl.max_lead);
  EXPECT_EQ(shipped.dfl.min_turn_radius, dfl.min_turn_radius);
  EXPECT_EQ(shipped.acceleration_margin, 0.75);
}

TEST(FieldDocs, ThePhysicsDocsRobotModelTableIsTheWalksOutput) {
  testing::expect_docs_table("docs/physics.md", robot_model_field_table(), "src/models/robot_model.cpp");
  EXPECT_GT(testing::expect_complete_rows(robot_model_field_table()), 30);
}

// Every field of the walk round-trips with a value other than its default: no key is left out
// of the reader or the writer, and none lands in another's member.
TEST(RobotModel, EveryFieldRoundTripsWithANonDefaultValue) {
  const auto doc = nlohmann::json::parse(R"({
    "name": "test_bot", "description": "every field set",
    "chassis": {"length": 2.2, "width": 1.1, "height": 0.45, "mass": 280, "offset": 0.25,
                "ground_clearance": 0.12, "friction": 0.1},
    "wheels": {"radius": 0.3, "width": 0.15, "mass": 18, "track_width": 1.2, "friction": 0.8},
    "caster": {"position": 1.0, "radius": 0.1},
    "motor": {"torque_limit": 300, "brake_torque": 320},
    "controller": {"k_v": 7.1, "k_omega": 7.2, "xi_epsilon": 1.3, "stop_acceleration": 0.04,
                   "stop_speed": 0.015, "stop_time": 0.6, "max_lead": 1.4, "min_turn_radius": 1.5,
                   "acceleration_margin": 0.7,
                   "commander": {"turn_speed": 0.12, "turn_command": 0.11, "turn_start": 0.6, "turn_done": 0.12,
                                 "spot_speed": 0.35, "robot_speed": 0.55, "spot_angle": 0.2, "place_tolerance": 0.06,
                                 "align_gain": 2.5, "align_max_rate": 0.9}}
  })");
  const RobotModel m = parse_robot_model(doc, "x.json");
  EXPECT_EQ(to_json(m), doc);
  EXPECT_EQ(to_json(parse_robot_model(to_json(m), "again.json")), doc);
  const auto defaults = to_json(RobotModel{}).flatten();
  const auto flat = doc.flatten();
  EXPECT_EQ(flat.size(), defaults.size());
  for (const auto& [pointer, value] : defaults.items()) {
    ASSERT_TRUE(flat.contains(pointer)) << pointer;
    EXPECT_NE(flat[pointer], value) << pointer << " keeps its default";
  }
}

TEST(RobotModel, UnknownKeyNamesItsPath) {
  auto j = asset();
  j["wheels"]["radiuss"] = 0.3;
  expect_error(j, "/wheels/radiuss", "unknown key");
  auto k = asset();
  k["turbo"] = true;
  expect_error(k, "/turbo", "unknown key");
}

TEST(RobotModel, WrongTypeNamesItsPath) {
  auto j = asset();
  j["motor"]["torque_limit"] = "lots";
  expect_error(j, "/motor/torque_limit", "expected a number");
  auto k = asset();
  k["chassis"] = 3;
  expect_error(k, "/chassis", "expected an object");
}

TEST(RobotModel, OutOfRangeNamesItsPath) {
  auto j = asset();
  j["chassis"]["mass"] = -1.0;
  expect_error(j, "/chassis/mass", "> 0");
  auto k = asset();
  k["controller"]["acceleration_margin"] = 1.5;
  expect_error(k, "/controller/acceleration_margin", "(0, 1]");
}

TEST(RobotModel, InconsistentGeometryNamesItsPath) {
  auto j = asset();
  j["caster"]["position"] = 0.2;  // behind the chassis centre of mass (0.3): yaw-unstable
  expect_error(j, "/caster/position", "ahead of its centre of mass");
  auto k = asset();
  k["wheels"]["radius"] = 0.1;  // axle below the chassis underside
  expect_error(k, "/wheels/radius", "underside");
}

TEST(RobotModel, MissingAndMalformedFilesAreConfigErrors) {
  EXPECT_THROW((void)load_robot_model("/nonexistent/robot.json"), ConfigError);
  const auto path = std::filesystem::temp_directory_path() / "polyform_bad_robot.json";
  std::ofstream(path) << "{ \"chassis\": { \"mass\": 3,, } }";
  try {
    (void)load_robot_model(path.string());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_NE(std::string(e.what()).find("line 1"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(RobotModel, DerivedQuantitiesByHand) {
  const auto m = load_robot_model(robot_model_path("diff_drive"));
  const auto d = drive_model(m);
  // M = 300 + 2*20 = 340; I_w = 20 * 0.35^2 / 2 = 1.225; M_e = 340 + 2*1.225/0.1225 = 360.
  EXPECT_NEAR(d.M_e, 360.0, 1e-9);
  EXPECT_NEAR(d.m_d, 90.0, 1e-9);
  // J = 300 (4 + 1)/12 + 300*0.09 + 2 (20 (3*0.1225 + 0.04)/12 + 20*0.4225) = 170.258333;
  // J_e = J + 2*1.225*0.4225/0.1225 = 178.708333.
  EXPECT_NEAR(d.J_e, 178.708333, 1e-5);
  // Footprint: chassis front corner (1.3, 0.5).
  EXPECT_NEAR(footprint_radius(m.body), std::hypot(1.3, 0.5), 1e-12);
}

}  // namespace
}  // namespace polyform
