#include "polyform/experiment/load.hpp"

#include <gtest/gtest.h>

#include "polyform/json/config_error.hpp"
#include "polyform/json/json_reader.hpp"

namespace polyform {
namespace {

using nlohmann::json;

// Three robots on the default (bullet) model, with the unlimited plan asked for by name.
json minimal() { return json::parse(R"({"robots": {"count": 3}, "plan": {"max_acceleration": "unlimited"}})"); }

// Loads `doc` expecting a ConfigError at `path` whose message contains `fragment`.
void expect_error(const json& doc, const std::string& path, const std::string& fragment) {
  try {
    (void)load_experiment(doc, "test.json");
    ADD_FAILURE() << "no error for " << doc.dump();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), path) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test.json"), std::string::npos) << e.what();
  }
}

TEST(LoadExperiment, AnUnlimitedPlanOnTheRobotsIsAskedForByName) {
  // The default plan (null: the paper's unlimited agents) is refused on the bullet model, last
  // of the checks; by name, a number or the robot's cap it loads, and point masses take null.
  expect_error(json::object(), "/plan/max_acceleration", "\"unlimited\" runs the paper's unlimited agents");
  for (const char* limit : {R"("unlimited")", R"("robot")", "2.5"}) {
    const json doc = json::parse(std::string(R"({"plan": {"max_acceleration": )") + limit + "}}");
    const Experiment e = load_experiment(doc);
    EXPECT_EQ(to_json(e)["plan"]["max_acceleration"], doc["plan"]["max_acceleration"]) << limit;
    EXPECT_EQ(load_experiment(to_json(e)), e) << limit;
  }
  EXPECT_EQ(load_experiment(json::parse(R"({"sim": {"model": "point-mass"}})")).plan.agent_limit,
            PlanSpec::AgentLimit::None);
  // Other mistakes are named first.
  expect_error(json::parse(R"({"robots": {"count": 0}})"), "/robots/count", "");
}

TEST(LoadExperiment, DefaultsAreThePapersValues) {
  const Experiment e = load_experiment(json::parse(R"({"sim": {"model": "point-mass"}})"));
  EXPECT_EQ(e.robots.count, 6);
  EXPECT_EQ(e.robots.initial_poses.size(), 6U);
  EXPECT_DOUBLE_EQ(e.law.k_f1, 6.1317);
  EXPECT_DOUBLE_EQ(e.law.k_g2, 3.966);
  EXPECT_DOUBLE_EQ(e.law.epsilon, 2.0);
  EXPECT_EQ(e.law.distance_units, LawParams::DistanceUnits::Metric);
  EXPECT_EQ(e.goal.position, Eigen::Vector2d(80, 80));
}

TEST(LoadExperiment, ResolvedJsonLoadsToTheSameExperiment) {
  json doc = minimal();
  doc["obstacles"] = json::parse(R"([{"centre": [0, 10], "radius": 4}])");
  doc["events"] =
      json::parse(R"([{"time": 5, "type": "join", "position": [50, 50]}, {"time": 9, "type": "fail", "robot": 3}])");
  const Experiment a = load_experiment(doc);
  const json resolved = to_json(a);
  const Experiment b = load_experiment(resolved);
  EXPECT_EQ(to_json(b), resolved);
  ASSERT_EQ(b.robots.initial_poses.size(), a.robots.initial_poses.size());
  for (std::size_t i = 0; i < a.robots.initial_poses.size(); ++i) {
    EXPECT_EQ(a.robots.initial_poses[i].position, b.robots.initial_poses[i].position);
  }
  EXPECT_EQ(b.total_robots(), 4);
}

TEST(LoadExperiment, RandomPlacementIsSeededAndSpaced) {
  json doc = minimal();
  doc["robots"]["count"] = 40;
  doc["robots"]["placement"] = {{"seed", 5}, {"half_extent", {30, 30}}};
  const Experiment a = load_experiment(doc);
  const Experiment b = load_experiment(doc);
  doc["robots"]["placement"]["seed"] = 6;
  const Experiment c = load_experiment(doc);
  EXPECT_EQ(a.robots.initial_poses[7].position, b.robots.initial_poses[7].position);
  EXPECT_NE(a.robots.initial_poses[7].position, c.robots.initial_poses[7].position);
  for (std::size_t i = 0; i < a.robots.initial_poses.size(); ++i) {
    const auto& x = a.robots.initial_poses[i].position;
    EXPECT_LE((x - Eigen::Vector2d(-90, -90)).cwiseAbs().maxCoeff(), 30.0);
    for (std::size_t j = i + 1; j < a.robots.initial_poses.size(); ++j) {
      EXPECT_GE((x - a.robots.initial_poses[j].position).norm(), 3.0);
    }
  }
}

TEST(LoadExperiment, RingOptionRoundTripsAndIsChecked) {
  json doc = minimal();
  doc["law"] = {{"gamma", "ring"}, {"side", 20}, {"r", 21}, {"d", 21}};
  const Experiment e = load_experiment(doc);
  EXPECT_EQ(e.law.gamma, LawParams::Gamma::Ring);
  EXPECT_DOUBLE_EQ(e.law.side, 20.0);
  const json resolved = to_json(e);
  EXPECT_EQ(resolved["law"]["gamma"], "ring");
  EXPECT_EQ(to_json(load_experiment(resolved)), resolved);
  // The default is the paper's printed law, with no side written.
  EXPECT_EQ(to_json(load_experiment(minimal()))["law"]["gamma"], "centre");
  EXPECT_FALSE(to_json(load_experiment(minimal()))["law"].contains("side"));

  doc["law"].erase("side");
  expect_error(doc, "/law/side", "needs the polygon side");
  doc["law"]["side"] = -1;
  expect_error(doc, "/law/side", "expected a number > 0");
  doc["law"]["side"] = 20;
  doc["law"]["k_c1"] = 0;
  expect_error(doc, "/law/k_c1", "with gamma \"ring\"");
  doc["law"].erase("k_c1");
  doc["law"]["r"] = 20;  // ring neighbours at the edge of the range: nothing spaces them
  expect_error(doc, "/law/r", "must exceed the side");
  doc["law"]["gamma"] = "circle";
  expect_error(doc, "/law/gamma", "expected one of \"centre\", \"ring\"");
}

TEST(LoadExperimentErrors, MalformedJsonGivesLineAndColumn) {
  try {
    (void)parse_json_text("{\n  \"robots\": {\n    \"count\": 6,\n  }\n}", "bad.json");
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("line 4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("column"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
  }
}

TEST(LoadExperimentErrors, UnknownKeys) {
  json doc = minimal();
  doc["law"] = {{"k_f", 1.0}};
  expect_error(doc, "/law/k_f", "unknown key");
  json top = minimal();
  top["obstacle"] = json::array();
  expect_error(top, "/obstacle", "unknown key");
}

TEST(LoadExperimentErrors, WrongTypes) {
  json doc = minimal();
  doc["robots"]["count"] = "six";
  expect_error(doc, "/robots/count", "expected an integer");
  json d2 = minimal();
  d2["goal"] = {{"position", {1, "x"}}};
  expect_error(d2, "/goal/position", "expected an array of two numbers");
  json d3 = minimal();
  d3["law"] = {{"adjacency", "all"}};
  expect_error(d3, "/law/adjacency", "\"binary\"");
}

TEST(LoadExperimentErrors, OutOfRange) {
  json doc = minimal();
  doc["robots"]["count"] = 0;
  expect_error(doc, "/robots/count", "expected an integer in [1,");
  json obstacles = minimal();
  obstacles["obstacles"] = json::parse(R"([{"centre": [50, 50], "radius": 2}, {"centre": [0, 10], "radius": -1}])");
  expect_error(obstacles, "/obstacles/1/radius", "expected a number > 0");
  json dt = minimal();
  dt["sim"] = {{"dt", 0}};
  expect_error(dt, "/sim/dt", "expected a number in (0, 1]");
  for (double h : {0.0, 1.0, 1.5}) {
    json d = minimal();
    d["law"] = {{"h_alpha", h}};
    expect_error(d, "/law/h_alpha", "expected a number in (0, 1)");
  }
  json rate = minimal();
  rate["physics"] = {{"rate_hz", 250}};
  expect_error(rate, "/physics/rate_hz", "whole number");
}

TEST(LoadExperimentErrors, OverlappingRobotsAndRobotsInObstacles) {
  json doc = json::parse(R"({"robots": {"placement": {"kind": "explicit", "poses": [[0, 0], [10, 0], [11, 0.5]]}}})");
  expect_error(doc, "/robots/placement/poses/2", "overlap");
  json inside = json::parse(R"({"robots": {"placement": {"kind": "explicit", "poses": [[0, 0], [10, 0], [20, 0]]}},
                              "obstacles": [{"centre": [19, 1], "radius": 3}]})");
  expect_error(inside, "/robots/placement/poses/2", "inside obstacle 0");
  json crowded = minimal();
  crowded["robots"] = {{"count", 500}, {"placement", {{"half_extent", {5, 5}}}}};
  expect_error(crowded, "/robots/placement", "cannot place 500 robots");
  json count =
      json::parse(R"({"robots": {"count": 4, "placement": {"kind": "explicit", "poses": [[0, 0], [10, 0]]}}})");
  expect_error(count, "/robots/count", "placement.poses lists 2");
}

TEST(LoadExperimentErrors, EventsNamingMissingRobots) {
  json doc = minimal();
  doc["events"] = json::parse(R"([{"time": 4, "type": "fail", "robot": 3}])");
  expect_error(doc, "/events/0/robot", "robot 3 does not exist");
  json early = minimal();
  early["events"] =
      json::parse(R"([{"time": 9, "type": "join", "position": [0, 0]}, {"time": 4, "type": "fail", "robot": 3}])");
  expect_error(early, "/events/1/robot", "before it joins");
  // The same time, the fail listed first (it used to pass validation and stop the run with a
  // range error): refused too, in either order.
  json same = minimal();
  same["events"] =
      json::parse(R"([{"time": 2, "type": "fail", "robot": 3}, {"time": 2, "type": "join", "position": [0, 0]}])");
  expect_error(same, "/events/0/robot", "fails at t = 2 s, as it joins at t = 2 s");
  std::swap(same["events"][0], same["events"][1]);
  expect_error(same, "/events/1/robot", "as it joins");
  // Two joins at one place and time, and a join onto a robot that still stands at its start.
  json twice = minimal();
  twice["events"] = json::parse(
      R"([{"time": 5, "type": "join", "position": [40, 40]}, {"time": 5, "type": "join", "position": [41, 40]}])");
  expect_error(twice, "/events/1/position", "1 m from joining robot 3, at the same time");
  twice["events"][1]["time"] = 6;  // a second later the first may have moved on: allowed
  EXPECT_NO_THROW((void)load_experiment(twice));
  json onto = json::parse(
      R"({"robots": {"count": 2, "placement": {"kind": "explicit", "poses": [[0, 0], [10, 0]]}},
          "plan": {"max_acceleration": "unlimited", "align_time": 2},
          "events": [{"time": 1, "type": "join", "position": [10, 1]}]})");
  expect_error(onto, "/events/0/position", "from robot 1, which stands at its start until t = 2 s");
  json type = minimal();
  type["events"] = json::parse(R"([{"time": 4, "type": "explode", "robot": 0}])");
  expect_error(type, "/events/0/type", "\"fail\"");
}

}  // namespace
}  // namespace polyform

namespace polyform {
namespace {

TEST(CheckFootprint, BodiesOverlappingEachOtherOrObstaclesAreRejected) {
  const Experiment e = load_experiment(json::parse(R"({"robots": {"placement": {"kind": "explicit",
      "poses": [[0, 0], [10, 0], [20, 0]]}}, "obstacles": [{"centre": [5, 6], "radius": 6.5}],
      "events": [{"time": 1, "type": "join", "position": [40, 0]}], "sim": {"model": "point-mass"}})"));
  EXPECT_NO_THROW(check_footprint(e, 0.0));  // point masses: 7.8 m from the centre, radius 6.5 m
  try {
    check_footprint(e, 1.4);
    ADD_FAILURE();
  } catch (const ConfigError& err) {
    EXPECT_EQ(err.path(), "/robots/placement");
    EXPECT_NE(std::string(err.what()).find("overlaps obstacle 0"), std::string::npos);
  }
  EXPECT_THROW(check_footprint(e, 5.5), ConfigError);  // robots 10 m apart, bodies 11 m wide
}

}  // namespace
}  // namespace polyform
