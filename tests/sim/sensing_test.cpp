// Each robot running the law on what it perceives (the sensing section), on the hexagon of
// configs/hexagon.json: a sensor without noise, misses or latency gives the ideal run's
// trajectory; UWB- and camera-class noise with 10 Hz readings, 100 ms latency and 10 % of the
// velocity broadcasts lost still forms the hexagon on the Bullet robots; metres of range noise
// do not. The same seed gives the same bytes on one and two threads. The figures quoted are
// what the runs gave when written.
#include <gtest/gtest.h>

#include "polyform/experiment/load.hpp"
#include "polyform/json/config_error.hpp"
#include "polyform/sim/simulation.hpp"
#include "support/scenario.hpp"

namespace polyform {
namespace {

nlohmann::json sensed(double range_noise, const char* model = "bullet") {
  return {
      {"sim", {{"model", model}}},
      {"physics", {{"feed", "measured"}}},
      {"render", {{"enabled", false}}},
      {"sensing",
       {{"neighbours",
         {{"model", "range_bearing"},
          {"range_noise", range_noise},
          {"bearing_noise", 0.035},
          {"rate_hz", 10},
          {"latency", 0.1}}},
        {"velocities", {{"model", "communicated"}, {"rate_hz", 10}, {"latency", 0.1}, {"loss_probability", 0.1}}}}}};
}

TEST(Sensing, ASensorWithoutNoiseOrLatencyGivesTheIdealRun) {
  // The per-robot views hold the same neighbours; only the order of the law's sums differs.
  const nlohmann::json common = {{"sim", {{"model", "point-mass"}, {"duration", 40}}},
                                 {"render", {{"enabled", false}}}};
  Simulation ideal(load_experiment(testing::scenario_doc("hexagon", common)));
  nlohmann::json patch = common;
  patch["sensing"] = {{"neighbours", {{"model", "range_bearing"}}}};
  Simulation perceived(load_experiment(testing::scenario_doc("hexagon", patch)));
  while (!ideal.done()) {
    ideal.step();
    perceived.step();
  }
  double apart = 0.0;
  for (std::size_t i = 0; i < ideal.state().robots.size(); ++i)
    apart = std::max(apart, (ideal.state().robots[i].q - perceived.state().robots[i].q).norm());
  EXPECT_LT(apart, 1e-9);
}

TEST(Sensing, NoisyDelayedReadingsAndLostBroadcastsStillFormTheHexagonOnBullet) {
  const auto out = testing::temp_dir("sensing-forms");
  const nlohmann::json m = testing::run_doc(testing::scenario_doc("hexagon", sensed(0.1)), out / "run");
  // Measured: shape 6+0, polygon error 0.0011, formed at 47.8 s (18.6 s with ideal sensing).
  EXPECT_EQ(m["shape_final"], "6+0");
  EXPECT_LT(m["polygon_error_final"].get<double>(), 0.02);
  EXPECT_EQ(m["robot_contacts"], 0);
  EXPECT_GT(m["perception_readings"].get<long>(), 0);
  EXPECT_GT(m["perception_position_error_max_m"].get<double>(), 0.0);
}

TEST(Sensing, MetresOfRangeNoiseLeaveTheHexagonIrregular) {
  const auto out = testing::temp_dir("sensing-breaks");
  const nlohmann::json m = testing::run_doc(testing::scenario_doc("hexagon", sensed(2.0)), out / "run");
  // Measured: polygon error 0.037 (1 m of noise: 0.018, 0.5 m: 0.003).
  EXPECT_GT(m["polygon_error_final"].get<double>(), 0.02);
}

TEST(Sensing, TheSameSeedGivesTheSameBytesOnOneAndTwoThreads) {
  const auto out = testing::temp_dir("sensing-threads");
  nlohmann::json patch = sensed(0.3);
  patch["sim"]["duration"] = 20;
  patch["sensing"]["neighbours"]["detection_probability"] = 0.8;
  const Experiment e = load_experiment(testing::scenario_doc("hexagon", patch));
  for (const int threads : {1, 2}) {
    RunOptions options;
    options.out_dir = out / ("t" + std::to_string(threads));
    options.threads = threads;
    (void)run_experiment(e, options);
  }
  EXPECT_EQ(testing::read_file(out / "t1" / "trajectory.csv"), testing::read_file(out / "t2" / "trajectory.csv"));
  nlohmann::json other = patch;
  other["sensing"]["seed"] = 2;
  RunOptions options;
  options.out_dir = out / "seed2";
  (void)run_experiment(load_experiment(testing::scenario_doc("hexagon", other)), options);
  EXPECT_NE(testing::read_file(out / "t1" / "trajectory.csv"), testing::read_file(out / "seed2" / "trajectory.csv"));
}

TEST(Sensing, TheVirtualFeedAndTheSlotsLawAskForIdealSensing) {
  nlohmann::json virtual_feed = sensed(0.1);
  virtual_feed["physics"]["feed"] = "virtual";
  try {
    (void)load_experiment(testing::scenario_doc("hexagon", virtual_feed));
    FAIL() << "the virtual feed with sensed neighbours was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/physics/feed"), std::string::npos) << e.what();
  }
  nlohmann::json slots = sensed(0.1, "point-mass");
  slots["law"] = {{"name", "slots"}};
  EXPECT_THROW((void)load_experiment(testing::scenario_doc("hexagon", slots)), ConfigError);
}

}  // namespace
}  // namespace polyform
