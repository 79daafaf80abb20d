// The plan's limits: the law's agents and the centre point never ask for more than the plan
// allows, and "robot" takes the same cap the bullet model applies.
#include "polyform/sim/plan_limits.hpp"

#include <gtest/gtest.h>

#include "polyform/experiment/load.hpp"
#include "polyform/json/config_error.hpp"
#include "polyform/models/point_mass_plant.hpp"
#include "polyform/sim/simulation.hpp"
#include "support/scenario.hpp"

namespace polyform {
namespace {

nlohmann::json hexagon(const nlohmann::json& plan) {
  return {{"law", {{"k_c1", 1.151}, {"r", 40}}},
          {"plan", plan},
          {"sim", {{"model", "point-mass"}, {"duration", 40}}},
          {"render", {{"enabled", false}}}};
}

TEST(PlanLimits, AbsentPlanIsUnlimitedAndSoIsUnlimitedByName) {
  for (const char* doc : {R"({"sim": {"model": "point-mass"}})", R"({"plan": {"max_acceleration": "unlimited"}})"}) {
    const PlanLimits l = compile_model(load_experiment(nlohmann::json::parse(doc))).plan;
    EXPECT_TRUE(std::isinf(l.agent_max_acceleration)) << doc;
    EXPECT_TRUE(std::isinf(l.centre_max_acceleration)) << doc;
    EXPECT_TRUE(std::isinf(l.centre_max_speed)) << doc;
  }
}

TEST(PlanLimits, TheFollowablePlanIsHexagonsPlan) {
  // configs/hexagon.json writes out the plan that `polyform gains` and `polyform new` print.
  EXPECT_EQ(load_experiment(testing::scenario_doc("hexagon")).plan, followable_plan());
}

TEST(PlanLimits, RobotIsAFractionOfTheRobotModelsCap) {
  const PlanLimits l = compile_model(load_experiment(hexagon({{"max_acceleration", "robot"}}))).plan;
  // diff_drive: cap 3.89 m/s^2 (docs/physics.md), default fraction 0.6.
  EXPECT_NEAR(l.agent_max_acceleration, 0.6 * 3.889, 0.01);
  const PlanLimits half =
      compile_model(load_experiment(hexagon({{"max_acceleration", "robot"}, {"robot_fraction", 0.5}}))).plan;
  EXPECT_NEAR(half.agent_max_acceleration / l.agent_max_acceleration, 0.5 / 0.6, 1e-12);
}

TEST(PlanLimits, BadValuesAreRefusedWithTheirPath) {
  for (const auto& bad : {nlohmann::json(-1), nlohmann::json("fast"), nlohmann::json(true)}) {
    try {
      (void)load_experiment(hexagon({{"max_acceleration", bad}}));
      ADD_FAILURE() << bad.dump();
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.path(), "/plan/max_acceleration");
    }
  }
  EXPECT_THROW((void)load_experiment(hexagon({{"centre_max_speed", -2}})), ConfigError);
  EXPECT_THROW((void)load_experiment(hexagon({{"speed", 2}})), ConfigError);  // unknown key
}

TEST(PlanLimits, TheResolvedConfigKeepsThePlan) {
  const Experiment e = load_experiment(hexagon({{"max_acceleration", 2.5}, {"centre_max_speed", 4}}));
  const Experiment again = load_experiment(to_json(e));
  EXPECT_EQ(again.plan.agent_limit, PlanSpec::AgentLimit::Value);
  EXPECT_DOUBLE_EQ(again.plan.max_acceleration, 2.5);
  EXPECT_DOUBLE_EQ(again.plan.centre_max_speed, 4.0);
}

TEST(PlanLimits, AgentsAndCentreStayWithinTheLimitsAndTheHexagonStillForms) {
  const Experiment e = load_experiment(
      hexagon({{"max_acceleration", 2.0}, {"centre_max_acceleration", 0.5}, {"centre_max_speed", 4.0}}));
  Simulation sim(e, std::make_unique<PointMassPlant>());
  double u_max = 0.0;
  double centre_speed = 0.0;
  double centre_accel = 0.0;
  Eigen::Vector2d p_c = sim.state().centre.p_c;
  while (!sim.done()) {
    sim.step();
    for (const auto& u : sim.state().u) u_max = std::max(u_max, u.norm());
    centre_speed = std::max(centre_speed, sim.state().centre.p_c.norm());
    centre_accel = std::max(centre_accel, (sim.state().centre.p_c - p_c).norm() / e.sim.dt);
    p_c = sim.state().centre.p_c;
  }
  EXPECT_LE(u_max, 2.0 + 1e-12);
  EXPECT_GT(u_max, 1.9);  // the limit was reached: the unlimited law asks for far more at the start
  EXPECT_LE(centre_speed, 4.0 + 1e-12);
  EXPECT_GT(centre_speed, 3.9);
  EXPECT_LE(centre_accel, 0.5 + 1e-9);
  EXPECT_LT(sim.sample().polygon_error, 0.02);
}

}  // namespace
}  // namespace polyform
