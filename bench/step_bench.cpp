// One control step of BulletPlant (sense, tracking law, cap, DFL, wheel torques, physics
// sub-steps, contact bookkeeping) against stepping the same Bullet world with the same wheel
// torques and nothing else. Robots stand on a 20 m grid, each tracking its own circle
// (R 8 m, 4 m/s, virtual feed), so commands are nonzero and nobody touches.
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

#include "polyform/models/bullet_plant.hpp"
#include "polyform/physics/bullet_world.hpp"
#include "polyform/physics/diff_drive_body.hpp"

namespace polyform {
namespace {

constexpr double kDt = 1.0 / 60.0;
constexpr double kRadius = 8.0;   // m
constexpr double kSpeed = 4.0;    // m/s
constexpr double kSpacing = 20.0; // m
constexpr int kWarmup = 120;      // control steps before timing
constexpr int kRecorded = 240;    // control steps of torques recorded for the baseline

const RobotModel& robot_model() {
  static const RobotModel m = load_robot_model(robot_model_path("diff_drive"));
  return m;
}

Eigen::Vector2d centre(int i, int n) {
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  return {kSpacing * (i % side), kSpacing * (i / side)};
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

// The same world (same model, same start poses, same physics options) stepped with the wheel
// torques the closed loop produced, replayed from a recording: no sensing, no control, no
// contact bookkeeping.
void BM_PhysicsOnly(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<double> torques;  // [step][robot][left, right]
  {
    auto plant = make_plant(n);
    std::vector<Command> commands(static_cast<std::size_t>(n));
    std::vector<double> values;
    for (long step = 0; step < kWarmup + kRecorded; ++step) {
      fill_commands(commands, n, step);
      plant->advance(commands, kDt);
      for (int i = 0; i < n; ++i) {
        values.clear();
        plant->extra_values(i, values);
        torques.push_back(values[0]);
        torques.push_back(values[1]);
      }
    }
  }
  const Experiment experiment;
  BulletWorld world(experiment.physics);
  std::vector<std::unique_ptr<DiffDriveBody>> bodies;
  for (int i = 0; i < n; ++i) bodies.push_back(std::make_unique<DiffDriveBody>(world, robot_model(), i, start(i, n)));
  const int substeps = static_cast<int>(std::lround(kDt * experiment.physics.rate_hz));
  const double h = world.time_step();
  auto control_step = [&](long step) {
    const std::size_t base = static_cast<std::size_t>(step) * 2u * static_cast<std::size_t>(n);
    for (int i = 0; i < n; ++i) {
      const std::size_t k = base + 2u * static_cast<std::size_t>(i);
      bodies[static_cast<std::size_t>(i)]->set_wheel_torques(torques[k], torques[k + 1]);
    }
    for (int s = 0; s < substeps; ++s) {
      for (auto& b : bodies) b->apply_torques(h);
      world.step();
    }
  };
  for (long step = 0; step < kWarmup; ++step) control_step(step);
  long k = 0;
  for (auto _ : state) {
    control_step(kWarmup + (k++ % kRecorded));
  }
  state.counters["robots"] = n;
}

BENCHMARK(BM_ControlStep)->Arg(6)->Arg(50)->Arg(200)->Arg(1000)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_PhysicsOnly)->Arg(6)->Arg(50)->Arg(200)->Arg(1000)->Unit(benchmark::kMicrosecond)->UseRealTime();

// Console output as usual, plus the per-repetition times kept for the summary.
class Collector : public benchmark::ConsoleReporter {
public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      if (r.run_type != Run::RT_Iteration || r.error_occurred) continue;
      const auto n = static_cast<int>(r.counters.at("robots").value);
      times[{r.run_name.function_name, n}].push_back(r.GetAdjustedRealTime());
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::pair<std::string, int>, std::vector<double>> times;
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
  std::printf("\n%8s  %28s  %28s  %8s  %10s\n", "robots", "control step us (min..max)", "physics only us (min..max)",
              "ratio", "real time");
  for (int n : {6, 50, 200, 1000}) {
    const auto a = collector.times.find({"BM_ControlStep", n});
    const auto b = collector.times.find({"BM_PhysicsOnly", n});
    if (a == collector.times.end() || b == collector.times.end()) continue;
    const double ma = polyform::median(a->second);
    const double mb = polyform::median(b->second);
    const auto [a_lo, a_hi] = std::minmax_element(a->second.begin(), a->second.end());
    const auto [b_lo, b_hi] = std::minmax_element(b->second.begin(), b->second.end());
    std::printf("%8d  %10.1f (%7.1f..%7.1f)  %10.1f (%7.1f..%7.1f)  %8.4f  %9.2fx\n", n, ma, *a_lo, *a_hi, mb, *b_lo,
                *b_hi, ma / mb, polyform::kDt * 1e6 / ma);
  }
  std::printf("(medians over %zu repetitions; ratio = control step / physics only; real time = simulated / wall)\n",
              collector.times.empty() ? std::size_t{0} : collector.times.begin()->second.size());
  benchmark::Shutdown();
  return 0;
}
