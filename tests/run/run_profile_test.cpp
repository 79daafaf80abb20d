// polyform run --profile: where a run's wall time went, without changing what it computes.
#include <gtest/gtest.h>

#include "polyform/run/run_profile.hpp"
#include "support/scenario.hpp"

namespace polyform {
namespace {

nlohmann::json run_profiled(const nlohmann::json& doc, const std::filesystem::path& out, RunProfile* profile) {
  RunOptions options;
  options.out_dir = out;
  options.profile = profile;
  return run_experiment(load_experiment(doc), options);
}

TEST(RunProfile, TimesTheLoopsPartsAndThePhysicsPhasesAndChangesNoResult) {
  const auto doc = testing::scenario_doc("hexagon", {{"sim", {{"duration", 3}}}, {"render", {{"enabled", false}}}});
  const auto dir = testing::temp_dir("profile-bullet");
  run_profiled(doc, dir / "plain", nullptr);
  RunProfile profile;
  const nlohmann::json metrics = run_profiled(doc, dir / "timed", &profile);
  EXPECT_FALSE(std::filesystem::exists(dir / "plain" / "profile.json"));
  for (const char* file : {"trajectory.csv", "timeseries.csv", "agents.csv"}) {
    EXPECT_EQ(testing::read_file(dir / "plain" / file), testing::read_file(dir / "timed" / file)) << file;
  }

  const Experiment e = load_experiment(doc);
  EXPECT_EQ(profile.step.steps, metrics["steps"].get<long>());
  ASSERT_TRUE(profile.physics.has_value());
  EXPECT_EQ(profile.physics->steps, profile.step.steps * e.physics.substeps(e.sim.dt).value());
  EXPECT_EQ(profile.threads, RunOptions{}.threads);
  // Disjoint intervals of one run: each part is positive and together they fit in its wall time.
  const double parts = profile.setup + profile.step.law + profile.step.plant + profile.step.reference +
                       profile.step.rest + profile.sampling + profile.recording + profile.visuals + profile.output;
  for (const double s : {profile.setup, profile.step.law, profile.step.plant, profile.step.reference, profile.sampling,
                         profile.recording}) {
    EXPECT_GT(s, 0.0);
  }
  EXPECT_LE(parts, profile.wall);
  EXPECT_LE(profile.physics->step, profile.step.plant);  // the physics is inside the robots' part

  const nlohmann::json j = read_json_file((dir / "timed" / "profile.json").string());
  EXPECT_EQ(j, to_json(profile));
  EXPECT_EQ(j["control_steps"], profile.step.steps);
  EXPECT_DOUBLE_EQ(j["parts"]["plant"]["s"].get<double>(), profile.step.plant);
  EXPECT_NEAR(j["parts"]["plant"]["share"].get<double>(), profile.step.plant / profile.wall, 1e-12);
  EXPECT_GE(j["parts"]["other"]["s"].get<double>(), 0.0);
  EXPECT_EQ(j["physics"]["steps"], profile.physics->steps);
  EXPECT_NEAR(j["physics"]["ms_per_step"]["solve_groups"].get<double>(),
              1e3 * profile.physics->solve_groups / static_cast<double>(profile.physics->steps), 1e-12);
  EXPECT_EQ(j["physics"]["threads"]["boxes"], "one thread");

  const std::string table = format_profile(profile);
  EXPECT_NE(table.find("robots: control and physics"), std::string::npos) << table;
  EXPECT_NE(table.find("solve: solver groups"), std::string::npos) << table;

  // A profiled run's folder is a run's own: the next run replaces it.
  RunProfile again;
  run_profiled(doc, dir / "timed", &again);
  run_profiled(doc, dir / "timed", nullptr);
  EXPECT_FALSE(std::filesystem::exists(dir / "timed" / "profile.json"));
}

TEST(RunProfile, AnIdealRunHasNoPhysicsPhases) {
  const auto doc = testing::scenario_doc(
      "hexagon", {{"sim", {{"model", "point-mass"}, {"duration", 2}}}, {"render", {{"enabled", false}}}});
  const auto dir = testing::temp_dir("profile-ideal");
  RunProfile profile;
  run_profiled(doc, dir / "out", &profile);
  EXPECT_FALSE(profile.physics.has_value());
  EXPECT_EQ(profile.step.reference, 0.0);  // no virtual agents beside ideal robots
  const nlohmann::json j = read_json_file((dir / "out" / "profile.json").string());
  EXPECT_TRUE(j["physics"].is_null());
  EXPECT_EQ(format_profile(profile).find("physics:"), std::string::npos);
}

}  // namespace
}  // namespace polyform
