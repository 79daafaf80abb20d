// The point-mass half of issue 9, in robot-steps per second.
// - BM_LawLattice: the formation law alone (FormationLaw::compute: Verlet neighbour lists,
//   u_alpha with the barrier, u_gamma) on N agents in a formed alpha-lattice: a triangular
//   lattice of side d = 20 m with the sensing range r = 25 m, so an inside agent has six
//   neighbours; the agents move every step. BM_LawLatticeFrozen: the same, never moving.
// - BM_PointMassStep: Simulation::step() on configs/swarm_points_<N>.json (point masses, the
//   printed lattice gains), after a 10 s warm-up from the config's random start.
// - BM_Sample: Simulation::sample() (polygon fit, shape, minimum pair distance, energy) on the
//   same warmed-up state.
// Counters: robot_steps_per_s (robots x iterations / wall time) and mean_neighbours (the
// sensing graph's mean degree). Run: build/bench/law_bench [--benchmark_repetitions=5].
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "polyform/experiment/load.hpp"
#include "polyform/formation/formation_law.hpp"
#include "polyform/formation/neighbours.hpp"
#include "polyform/models/point_mass_plant.hpp"
#include "polyform/sim/simulation.hpp"

namespace polyform {
namespace {

constexpr int kWarmupSteps = 600;  // 10 s at 60 Hz: past the start's first expansion

double mean_degree(std::span<const Eigen::Vector2d> q, double range) {
  NeighbourLists lists;
  find_neighbours(q, range, lists);
  return q.empty() ? 0.0 : static_cast<double>(lists.index.size()) / static_cast<double>(q.size());
}

/// N agents on a triangular lattice of side `side`, roughly square, slightly perturbed and
/// moving (so that no term is trivially zero).
std::vector<Agent> lattice(int n, double side) {
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  std::vector<Agent> agents;
  agents.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int row = i / columns;
    const int column = i % columns;
    const double jitter = 0.05 * std::sin(1.7 * i);
    Agent a;
    a.q = {side * (column + 0.5 * (row % 2)) + jitter, side * std::sqrt(3.0) / 2.0 * row - jitter};
    a.p = {0.1 * std::cos(0.3 * i), 0.1 * std::sin(0.7 * i)};
    agents.push_back(a);
  }
  return agents;
}

LawParams lattice_params() {
  LawParams params;  // the printed law: d = 20 m, r = 25 m
  params.k_c1 = 0.001;
  params.barrier_range = 6.0;
  params.k_barrier = 20.1;
  return params;
}

// The law keeps its neighbour lists across calls (a Verlet list), so here the agents move as
// 60 Hz steps move them, q += p dt, each on a circle of radius 2.5 m at 2 m/s (phases at random):
// pair distances change by up to 5 m, so some pairs cross the 25 m range, and the lists are searched
// again about every 75 steps (counter grid_searches_per_step), more often than in the swarms
// (every 30-300 steps). mean_neighbours: the mean over the calls.
void BM_LawLattice(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const LawParams params = lattice_params();
  FormationLaw law(params);
  std::vector<Agent> agents = lattice(n, params.d);
  CentreState centre;
  centre.q_c = agents[agents.size() / 2].q;
  std::vector<Eigen::Vector2d> u;
  constexpr double kDt = 1.0 / 60.0;                 // s
  constexpr double kSpeed = 2.0;                     // m/s
  constexpr double kTurn = 0.8;                      // rad/s: circles of kSpeed / kTurn = 2.5 m
  for (std::size_t i = 0; i < agents.size(); ++i) {  // each circle's centre on the lattice
    const double phase = 1.7 * static_cast<double>(i);
    agents[i].q += kSpeed / kTurn * Eigen::Vector2d(std::sin(phase), -std::cos(phase));
    agents[i].p = kSpeed * Eigen::Vector2d(std::cos(phase), std::sin(phase));
  }
  // p turns by kTurn dt each step: a rotation, not a cos and sin per agent (which would cost
  // a third of the law itself).
  const Eigen::Matrix2d turn = Eigen::Rotation2Dd(kTurn * kDt).toRotationMatrix();
  double neighbour_entries = 0.0;
  for (auto _ : state) {
    for (Agent& a : agents) {
      a.p = turn * a.p;
      a.q += a.p * kDt;
    }
    law.compute(agents, centre, {}, u);
    benchmark::DoNotOptimize(u.data());
    neighbour_entries += static_cast<double>(law.neighbours().index.size());
  }
  state.counters["robot_steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * n, benchmark::Counter::kIsRate);
  state.counters["mean_neighbours"] = neighbour_entries / (static_cast<double>(state.iterations()) * n);
  state.counters["grid_searches_per_step"] =
      static_cast<double>(law.verlet().searches()) / static_cast<double>(law.verlet().calls());
}
BENCHMARK(BM_LawLattice)->ArgName("robots")->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond)->UseRealTime();

// The same law on agents that never move (its lists are then searched once).
void BM_LawLatticeFrozen(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const LawParams params = lattice_params();
  FormationLaw law(params);
  const std::vector<Agent> agents = lattice(n, params.d);
  CentreState centre;
  centre.q_c = agents[agents.size() / 2].q;
  std::vector<Eigen::Vector2d> u;
  for (auto _ : state) {
    law.compute(agents, centre, {}, u);
    benchmark::DoNotOptimize(u.data());
  }
  std::vector<Eigen::Vector2d> q(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i) q[i] = agents[i].q;
  state.counters["robot_steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * n, benchmark::Counter::kIsRate);
  state.counters["mean_neighbours"] = mean_degree(q, params.r);
}
BENCHMARK(BM_LawLatticeFrozen)->ArgName("robots")->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond)->UseRealTime();

// The neighbour search alone on N agents scattered uniformly at the lattice's density (one
// per 346 m^2, about seven neighbours within 25 m each).
void BM_Neighbours(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const double half = 0.5 * std::sqrt(346.0 * n);
  std::vector<Eigen::Vector2d> q;
  q.reserve(static_cast<std::size_t>(n));
  unsigned x = 12345U;
  auto next = [&x] {
    x = x * 1664525U + 1013904223U;  // a fixed LCG: the same points on every machine
    return static_cast<double>(x >> 8U) / static_cast<double>(1U << 24U);
  };
  for (int i = 0; i < n; ++i) q.emplace_back(half * (2.0 * next() - 1.0), half * (2.0 * next() - 1.0));
  NeighbourLists lists;
  for (auto _ : state) {
    find_neighbours(q, 25.0, lists);
    benchmark::DoNotOptimize(lists.index.data());
  }
  state.counters["robot_steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * n, benchmark::Counter::kIsRate);
  state.counters["mean_neighbours"] = mean_degree(q, 25.0);
}
BENCHMARK(BM_Neighbours)->ArgName("robots")->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond)->UseRealTime();

std::string swarm_config(int n) {
  return std::string(POLYFORM_SOURCE_DIR) + "/configs/swarm_points_" + std::to_string(n) + ".json";
}

struct WarmSwarm {
  Experiment experiment;
  std::unique_ptr<Simulation> sim;

  explicit WarmSwarm(int n) : experiment(load_experiment_file(swarm_config(n))) {
    sim = std::make_unique<Simulation>(experiment, std::make_unique<PointMassPlant>());
    for (int s = 0; s < kWarmupSteps; ++s) sim->step();
  }

  [[nodiscard]] double mean_neighbours() const {
    const auto& robots = sim->state().robots;
    std::vector<Eigen::Vector2d> q(robots.size());
    for (std::size_t i = 0; i < robots.size(); ++i) q[i] = robots[i].q;
    return mean_degree(q, experiment.law.r);
  }
};

void BM_PointMassStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  WarmSwarm swarm(n);
  for (auto _ : state) swarm.sim->step();
  state.counters["robot_steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * n, benchmark::Counter::kIsRate);
  state.counters["mean_neighbours"] = swarm.mean_neighbours();
}
BENCHMARK(BM_PointMassStep)->ArgName("robots")->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_Sample(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  WarmSwarm swarm(n);
  for (auto _ : state) benchmark::DoNotOptimize(swarm.sim->sample().energy);
  state.counters["robots_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * n, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Sample)->ArgName("robots")->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
}  // namespace polyform

BENCHMARK_MAIN();
