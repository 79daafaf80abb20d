// Theorem 3.1's premise on the ideal model: with the goal at rest and the centre point started
// at the goal (p_c = 0 throughout), H = k_f1 V_alpha + k_c1 V_gamma + 1/2 sum |p_i|^2 is
// non-increasing along the point-mass solution.
#include <gtest/gtest.h>

#include "polyform/models/point_mass_plant.hpp"
#include "polyform/sim/simulation.hpp"
#include "support/scenario.hpp"

namespace polyform {
namespace {

TEST(Energy, NonIncreasingWithTheCentreAtRestOnTheGoal) {
  for (unsigned seed : {1U, 2U, 3U}) {
    nlohmann::json doc =
        testing::scenario_doc("printed_hexagon", {{"centre", {{"init", "goal"}}},
                                          {"sim", {{"model", "point-mass"}, {"duration", 60}}},
                                          {"robots", {{"placement", {{"seed", seed}, {"centre", {60, 70}}}}}}});
    const Experiment e = load_experiment(doc);
    Simulation sim(e, std::make_unique<PointMassPlant>());
    double previous = sim.sample().energy;
    const double initial = previous;
    double worst_rise = 0.0;
    while (!sim.done()) {
      sim.step();
      const double h = sim.sample().energy;
      worst_rise = std::max(worst_rise, h - previous);
      previous = h;
    }
    // Semi-implicit Euler need not be exactly energy-monotone, but with this damping it is:
    // measured, H fell at every one of the 3600 steps for each seed (largest rise 0). The
    // bound allows floating-point round-off only.
    EXPECT_LE(worst_rise, 1e-12 * initial) << "seed " << seed << ", relative rise " << worst_rise / initial;
    EXPECT_LT(previous, 0.5 * initial) << "H should have decayed, seed " << seed;
  }
}

}  // namespace
}  // namespace polyform
