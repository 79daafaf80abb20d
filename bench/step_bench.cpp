// One control step of BulletPlant (sense, tracking law, cap, DFL, wheel torques, physics
// sub-steps, contact bookkeeping) against stepping the same Bullet world with the same wheel
// torques and nothing else. Robots stand on a 20 m grid, each tracking its own circle
// (R 8 m, 4 m/s, virtual feed), so commands are nonzero and nobody touches.
// Each repetition builds its world afresh, warms up for kWarmup control steps and times the
// next kTimed. The baseline replays, in a fresh identical world, the torques a closed-loop run
// produced for exactly those steps: Bullet does bit-identical work in both (checked: the final
// poses must match exactly), so the difference is what the project adds.
// Run: build-*/bench/step_bench [--benchmark_repetitions=N]; the table at the end gives
// medians over repetitions, the spread (min..max) and the ratio.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "polyform/formation/formation_law.hpp"
#include "polyform/models/bullet_plant.hpp"
#include "polyform/physics/bullet_world.hpp"
#include "polyform/physics/diff_drive_body.hpp"

namespace polyform {
namespace {

constexpr double kDt = 1.0 / 60.0;
constexpr double kRadius = 8.0;    // m
constexpr double kSpeed = 4.0;     // m/s
constexpr double kSpacing = 20.0;  // m
constexpr int kWarmup = 60;        // control steps before timing (1 s: past the start from rest)
constexpr int kTimed = 120;        // control steps timed per repetition (2 s)

const RobotModel& robot_model() {
  static const RobotModel m = load_robot_model(robot_model_path("diff_drive"));
  return m;
}

Eigen::Vector2d centre(int i, int n) {
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const int row = i / side;  // integer grid coordinates
  const int column = i % side;
  return {kSpacing * column, kSpacing * row};
}

// Robot i starts at rest on its circle, heading along it.
Pose2 start(int i, int n) {
  Pose2 p;
  p.position = centre(i, n) + Eigen::Vector2d(kRadius, 0.0);
  p.theta = std::numbers::pi / 2;
  return p;
}

void fill_commands(std::vector<Command>& commands, int n, long step) {
  const double w = kSpeed / kRadius;
  const double t = static_cast<double>(step) * kDt;
  const Eigen::Vector2d c(std::cos(w * t), std::sin(w * t));
  const Eigen::Vector2d s(-std::sin(w * t), std::cos(w * t));
  for (int i = 0; i < n; ++i) {
    auto& cmd = commands[static_cast<std::size_t>(i)];
    cmd.has_reference = true;
    cmd.q_d = centre(i, n) + kRadius * c;
    cmd.p_d = kSpeed * s;
    cmd.u = -kSpeed * w * c;
  }
}

std::unique_ptr<BulletPlant> make_plant(int n) {
  auto plant = std::make_unique<BulletPlant>(Experiment{}, robot_model());
  for (int i = 0; i < n; ++i) plant->add_robot(i, start(i, n));
  return plant;
}

void BM_ControlStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  auto plant = make_plant(n);
  std::vector<Command> commands(static_cast<std::size_t>(n));
  long step = 0;
  for (; step < kWarmup; ++step) {
    fill_commands(commands, n, step);
    plant->advance(commands, kDt);
  }
  std::vector<Contact> contacts;
  for (auto _ : state) {
    fill_commands(commands, n, step++);
    plant->advance(commands, kDt);
    plant->drain_contacts(contacts);
    contacts.clear();
  }
  state.counters["robots"] = n;
}

// The same world (same model, start poses, physics options) stepped with the wheel torques
// the closed loop produced, replayed from a recording: no sensing, no control, no contacts.
void BM_PhysicsOnly(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto nn = static_cast<std::size_t>(n);
  std::vector<double> torques;  // [step][robot][left, right]
  std::vector<RobotState> expected;
  {
    auto plant = make_plant(n);
    std::vector<Command> commands(nn);
    std::vector<double> values;
    for (long step = 0; step < kWarmup + kTimed; ++step) {
      fill_commands(commands, n, step);
      plant->advance(commands, kDt);
      for (int i = 0; i < n; ++i) {
        values.clear();
        plant->extra_values(i, values);
        torques.push_back(values[0]);
        torques.push_back(values[1]);
      }
    }
    plant->sense(expected);
  }
  const Experiment experiment;
  BulletWorld world(experiment.physics);
  std::vector<std::unique_ptr<DiffDriveBody>> bodies;
  bodies.reserve(nn);
  for (int i = 0; i < n; ++i) bodies.push_back(std::make_unique<DiffDriveBody>(world, robot_model(), i, start(i, n)));
  const int substeps = static_cast<int>(std::lround(kDt * experiment.physics.rate_hz));
  const double h = world.time_step();
  auto control_step = [&](long step) {
    const std::size_t base = static_cast<std::size_t>(step) * 2u * nn;
    for (std::size_t i = 0; i < nn; ++i) bodies[i]->set_wheel_torques(torques[base + 2 * i], torques[base + 2 * i + 1]);
    for (int s = 0; s < substeps; ++s) {
      for (auto& b : bodies) b->apply_torques(h);
      world.step();
    }
  };
  long step = 0;
  for (; step < kWarmup; ++step) control_step(step);
  for (auto _ : state) control_step(step++);
  bool same = true;
  for (std::size_t i = 0; i < nn; ++i) {
    const auto s = bodies[i]->state();
    same = same && s.q == expected[i].q && s.theta == expected[i].theta;
  }
  if (!same) state.SkipWithError("the replay did not reproduce the closed-loop run");
  state.counters["robots"] = n;
}

// The formation law (u_alpha + u_beta + u_gamma with the grid neighbour search) for the same
// robots, which the simulation loop evaluates once per control step on top of BM_ControlStep.
void BM_FormationLaw(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<Agent> agents(static_cast<std::size_t>(n));
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    agents[static_cast<std::size_t>(i)].q = start(i, n).position;
    agents[static_cast<std::size_t>(i)].p = {0.0, kSpeed};
    mean += agents[static_cast<std::size_t>(i)].q / n;
  }
  FormationLaw law(LawParams{});
  const std::vector<Circle> obstacles = {{mean + Eigen::Vector2d(3.0, 3.0), 5.0}};
  std::vector<Eigen::Vector2d> u;
  for (auto _ : state) {
    law.compute(agents, CentreState{mean, Eigen::Vector2d::Zero()}, obstacles, u);
    benchmark::DoNotOptimize(u.data());
  }
  state.counters["robots"] = n;
}

// The robot counts, repetitions and units every benchmark here shares.
void sizes(benchmark::internal::Benchmark* b) {
  for (int n : {6, 50, 200, 1000}) b->Arg(n);
  b->Iterations(kTimed)->Repetitions(5)->Unit(benchmark::kMicrosecond)->UseRealTime();
}

BENCHMARK(BM_FormationLaw)->Apply(sizes);
BENCHMARK(BM_ControlStep)->Apply(sizes);
BENCHMARK(BM_PhysicsOnly)->Apply(sizes);

// Console output as usual, plus the per-repetition times kept for the summary.
class Collector : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      if (r.run_type != Run::RT_Iteration || r.error_occurred) {
        if (r.error_occurred) std::printf("%s: %s\n", r.benchmark_name().c_str(), r.error_message.c_str());
        continue;
      }
      const auto n = static_cast<int>(r.counters.at("robots").value);
      times[{r.run_name.function_name, n}].push_back(r.GetAdjustedRealTime());
      cpu[{r.run_name.function_name, n}].push_back(r.GetAdjustedCPUTime());
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::pair<std::string, int>, std::vector<double>> times;
  std::map<std::pair<std::string, int>, std::vector<double>> cpu;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

}  // namespace
}  // namespace polyform

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  polyform::Collector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  for (const auto* table : {&collector.times, &collector.cpu}) {
    std::printf("\n%s time per control step (us)\n%8s  %28s  %28s  %8s  %10s\n",
                table == &collector.times ? "wall" : "CPU", "robots", "control step (min..max)",
                "physics only (min..max)", "ratio", "real time");
    for (int n : {6, 50, 200, 1000}) {
      const auto a = table->find({"BM_ControlStep", n});
      const auto b = table->find({"BM_PhysicsOnly", n});
      if (a == table->end() || b == table->end()) continue;
      const double ma = polyform::median(a->second);
      const double mb = polyform::median(b->second);
      const auto [a_lo, a_hi] = std::minmax_element(a->second.begin(), a->second.end());
      const auto [b_lo, b_hi] = std::minmax_element(b->second.begin(), b->second.end());
      std::printf("%8d  %10.1f (%7.1f..%7.1f)  %10.1f (%7.1f..%7.1f)  %8.4f  %9.2fx\n", n, ma, *a_lo, *a_hi, mb, *b_lo,
                  *b_hi, ma / mb, polyform::kDt * 1e6 / ma);
    }
  }
  std::printf("(medians over repetitions; ratio = control step / physics only; real time = simulated / time)\n");
  std::printf("\nformation law per control step (wall, us)\n%8s  %28s  %22s\n", "robots", "law (min..max)",
              "(law + control) / physics");
  for (int n : {6, 50, 200, 1000}) {
    const auto l = collector.times.find({"BM_FormationLaw", n});
    const auto a = collector.times.find({"BM_ControlStep", n});
    const auto b = collector.times.find({"BM_PhysicsOnly", n});
    if (l == collector.times.end() || a == collector.times.end() || b == collector.times.end()) continue;
    const auto [lo, hi] = std::minmax_element(l->second.begin(), l->second.end());
    const double ml = polyform::median(l->second);
    std::printf("%8d  %10.1f (%7.1f..%7.1f)  %22.4f\n", n, ml, *lo, *hi,
                (ml + polyform::median(a->second)) / polyform::median(b->second));
  }
  benchmark::Shutdown();
  return 0;
}
