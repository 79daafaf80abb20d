// One control step of BulletPlant (sense, tracking law, cap, DFL, wheel torques, physics
// sub-steps, contact bookkeeping) against stepping the same Bullet world with the same wheel
// torques and nothing else. Robots stand on a 20 m grid, each tracking its own circle
// (R 8 m, 4 m/s, virtual feed), so commands are nonzero and nobody touches.
// Each repetition builds its world afresh, warms up for kWarmup control steps and times the
// next ones (120, or 30 from 5000 robots). The baseline replays, in a fresh identical world, the
// torques a closed-loop run produced for exactly those steps: Bullet does bit-identical work in
// both (checked: the final poses must match exactly), so the difference is what the project adds.
// Every size runs with the default physics (variant "default") and the full model at 240 Hz
// ("full_model"); up to 1000 robots also with the other variants of kVariants, in the same run (Bullet
// as it comes, "bullet", is the baseline of the speed-up). A benchmark is named
// BM_<what>/<variant>/<robots>, so --benchmark_filter='(ControlStep|PhysicsOnly)/default/1000/'
// picks one variant at one size.
// Run: build-*/bench/step_bench [--benchmark_filter=...]; the tables at the end give medians
// over repetitions, the spread (min..max), the ratio and the real-time factor.
// build-*/bench/step_bench --scaling_rounds=K [--scaling_variants=default,full_model]: only the growth
// from 1000 to 10,000 robots, in K alternating rounds per variant.
// build-*/bench/step_bench --phases=1000,10000 [--scaling_rounds=K]: only where a physics step goes,
// per phase, at each size (K rounds, at least 3).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include "polyform/experiment/load.hpp"
#include "polyform/formation/formation_law.hpp"
#include "polyform/models/bullet_plant.hpp"
#include "polyform/physics/bullet_world.hpp"
#include "polyform/physics/diff_drive_body.hpp"
#include "polyform/physics/island_world.hpp"

namespace polyform {
namespace {

constexpr double kDt = 1.0 / 60.0;
constexpr double kRadius = 8.0;    // m
constexpr double kSpeed = 4.0;     // m/s
constexpr double kSpacing = 20.0;  // m
constexpr int kWarmup = 60;        // control steps before timing (1 s: past the start from rest)

// Control steps timed per repetition (2 s; 0.5 s for the largest worlds) and repetitions.
int timed_steps(int n) { return n >= 5000 ? 30 : 120; }
int repetitions(int n) { return n >= 10000 ? 2 : n >= 5000 ? 3 : 5; }

// The physics options compared, by the name the command line and the output use.
struct Variant {
  const char* name;
  const char* meaning;
};
constexpr Variant kVariants[] = {
    {"default", "the default physics (island index, 2 threads, 120 Hz, ...; docs/physics.md)"},
    {"bullet", "Bullet as it comes: the full model, its own island scan and solver rows, one thread"},
    {"indexed_1thread", "the defaults on one thread"},
    {"full_model", "WorldSpec::full_model(): 240 Hz, every option at its most detailed"},
    {"default_caster_contact", "the defaults, the caster as a collision contact (what the support saves)"},
    {"default_no_reach", "the defaults, no broadphase box reach (what the reach saves)"},
    {"default_bullet_rows", "the defaults, Bullet's solver rows (what the interleaved AVX rows save)"},
    {"default_bullet_ground", "the defaults, Bullet's ground contact manifolds (what one point per wheel saves)"},
};
constexpr int kSettings = static_cast<int>(std::size(kVariants));
// Indices into kVariants that the tables refer to.
constexpr int kDefault = 0;
constexpr int kBullet = 1;
constexpr int kFullModel = 3;

// The variant called `name`, or -1.
int variant_index(const std::string& name) {
  for (int k = 0; k < kSettings; ++k) {
    if (name == kVariants[k].name) return k;
  }
  return -1;
}

WorldSpec physics_spec(int setting) {
  const std::string name = kVariants[setting].name;
  WorldSpec p;
  if (name == "bullet" || name == "full_model") p = WorldSpec::full_model();
  if (name == "default_caster_contact") p.caster = WorldSpec::Caster::Contact;
  if (name == "default_no_reach") p.aabb_prediction = 0.0;
  if (name == "default_bullet_ground") p.ground_contact = WorldSpec::GroundContact::Bullet;
  return p;
}
WorldOptions options_for(int setting) {
  const std::string name = kVariants[setting].name;
  WorldOptions o;
  if (name == "bullet") {
    o.islands = WorldOptions::Islands::Bullet;
    o.solver_rows = WorldOptions::SolverRows::Bullet;
    o.threads = 1;
  }
  if (name == "indexed_1thread") o.threads = 1;
  if (name == "default_bullet_rows") o.solver_rows = WorldOptions::SolverRows::Bullet;
  return o;
}

Experiment experiment_for(int setting) {
  Experiment e;
  e.physics = physics_spec(setting);
  return e;
}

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

std::unique_ptr<BulletPlant> make_plant(int n, int setting) {
  auto plant = std::make_unique<BulletPlant>(experiment_for(setting), robot_model(), options_for(setting));
  for (int i = 0; i < n; ++i) plant->add_robot(i, start(i, n));
  return plant;
}

void BM_ControlStep(benchmark::State& state, int setting) {
  const int n = static_cast<int>(state.range(0));
  auto plant = make_plant(n, setting);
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

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// The wheel torques a closed-loop run produced over `steps` control steps, and its final states.
struct Recording {
  std::vector<double> torques;  // [step][robot][left, right]
  std::vector<RobotState> expected;
};

Recording record(int n, int setting, int steps) {
  Recording r;
  auto plant = make_plant(n, setting);
  std::vector<Command> commands(static_cast<std::size_t>(n));
  std::vector<double> values;
  for (long step = 0; step < steps; ++step) {
    fill_commands(commands, n, step);
    plant->advance(commands, kDt);
    for (int i = 0; i < n; ++i) {
      values.clear();
      plant->extra_values(i, values);
      r.torques.push_back(values[0]);
      r.torques.push_back(values[1]);
    }
  }
  plant->sense(r.expected);
  return r;
}

// The same world (same model, start poses, physics options) stepped with recorded torques: no
// sensing, no control, no contacts. Bullet does bit-identical work to the closed loop's.
class Replay {
 public:
  Replay(int n, int setting, const Recording& recording)
      : recording_(recording),
        physics_(experiment_for(setting).physics),
        world_(physics_, options_for(setting)),
        substeps_(static_cast<int>(std::lround(kDt * physics_.rate_hz))) {
    bodies_.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
      bodies_.push_back(std::make_unique<DiffDriveBody>(world_, robot_model().body, i, start(i, n)));
  }
  ~Replay() { world_.remove_all_bodies(); }
  Replay(const Replay&) = delete;
  Replay& operator=(const Replay&) = delete;
  [[nodiscard]] BulletWorld& world() { return world_; }
  void control_step(long step) {
    const std::size_t nn = bodies_.size();
    const std::size_t base = static_cast<std::size_t>(step) * 2u * nn;
    for (std::size_t i = 0; i < nn; ++i)
      bodies_[i]->set_wheel_torques(recording_.torques[base + 2 * i], recording_.torques[base + 2 * i + 1]);
    const double h = world_.time_step();
    for (int s = 0; s < substeps_; ++s) {
      for (auto& b : bodies_) b->apply_torques(h);
      world_.step();
    }
  }
  /// Whether the replay ended where the closed loop did (call after all recorded steps).
  [[nodiscard]] bool reproduced() const {
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      const auto s = bodies_[i]->state();
      if (s.q != recording_.expected[i].q || s.theta != recording_.expected[i].theta) return false;
    }
    return true;
  }

 private:
  const Recording& recording_;
  WorldSpec physics_;
  BulletWorld world_;
  int substeps_;
  std::vector<std::unique_ptr<DiffDriveBody>> bodies_;
};

void BM_PhysicsOnly(benchmark::State& state, int setting) {
  const int n = static_cast<int>(state.range(0));
  const Recording recording = record(n, setting, kWarmup + timed_steps(n));
  Replay replay(n, setting, recording);
  long step = 0;
  for (; step < kWarmup; ++step) replay.control_step(step);
  for (auto _ : state) replay.control_step(step++);
  if (!replay.reproduced()) state.SkipWithError("the replay did not reproduce the closed-loop run");
  state.counters["robots"] = n;
}

// The physics step's growth from 1000 to 10,000 robots measured in alternating rounds (1000,
// then 10,000, then 1000 ...), each round a fresh world of each size, so that both sizes of a
// round see the machine at the same speed (it drifts by 10-30 % over minutes): the median of
// the rounds' ratios and their spread, against N log N.
void scaling_rounds(int rounds, int setting) {
  constexpr int kSmall = 1000;
  constexpr int kLarge = 10000;
  const Recording small = record(kSmall, setting, kWarmup + timed_steps(kSmall));
  const Recording large = record(kLarge, setting, kWarmup + timed_steps(kLarge));
  const auto time_one = [&](int n, const Recording& recording) {
    Replay replay(n, setting, recording);
    long step = 0;
    for (; step < kWarmup; ++step) replay.control_step(step);
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < timed_steps(n); ++k) replay.control_step(step++);
    const auto t1 = std::chrono::steady_clock::now();
    if (!replay.reproduced()) std::printf("the replay did not reproduce the closed-loop run\n");
    return std::chrono::duration<double, std::micro>(t1 - t0).count() / timed_steps(n);
  };
  const double nlogn = (kLarge * std::log(double{kLarge})) / (kSmall * std::log(double{kSmall}));
  std::printf(
      "\nscaling of the physics step in alternating rounds (%s, wall, us per control step)\n%6s  %12s  %12s  %8s\n",
      kVariants[setting].name, "round", "1000", "10000", "ratio");
  std::vector<double> ratios;
  for (int r = 0; r < rounds; ++r) {
    const double a = time_one(kSmall, small);
    const double b = time_one(kLarge, large);
    ratios.push_back(b / a);
    std::printf("%6d  %12.1f  %12.1f  %8.3f\n", r + 1, a, b, b / a);
    std::fflush(stdout);
  }
  const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
  std::printf("median ratio %.3f (%.3f..%.3f) over %d rounds; N log N %.3f, N %d\n", median(ratios), *lo, *hi, rounds,
              nlogn, kLarge / kSmall);
}

// Where a physics step of n robots goes at the default physics: IslandWorld's phases, per
// physics step, over `rounds` fresh replays (physics only, torques replayed).
void phase_table(int n, int rounds) {
  const Recording recording = record(n, kDefault, kWarmup + timed_steps(n));
  struct Row {
    const char* name;
    double IslandWorld::Phases::*field;
  };
  const Row rows[] = {{"predict (gravity, damping, motion, boxes; shared)", &IslandWorld::Phases::predict},
                      {"boxes into the broadphase tree", &IslandWorld::Phases::boxes},
                      {"pairs and narrow phase", &IslandWorld::Phases::pairs},
                      {"simulation islands", &IslandWorld::Phases::islands},
                      {"solve: sort, island build, batching", &IslandWorld::Phases::solve_serial},
                      {"solve: solver groups (shared)", &IslandWorld::Phases::solve_groups},
                      {"integration (shared)", &IslandWorld::Phases::integrate}};
  constexpr int kRows = static_cast<int>(std::size(rows));
  std::vector<std::vector<double>> ms(kRows + 2);  // the rows, the rest of the step, the step
  for (int r = 0; r < rounds; ++r) {
    Replay replay(n, kDefault, recording);
    long step = 0;
    for (; step < kWarmup; ++step) replay.control_step(step);
    replay.world().time_phases(true);
    for (int k = 0; k < timed_steps(n); ++k) replay.control_step(step++);
    const IslandWorld::Phases& p = *replay.world().phases();
    const double per_step = 1e3 / static_cast<double>(p.steps);
    double parts = 0.0;
    for (int k = 0; k < kRows; ++k) {
      ms[static_cast<std::size_t>(k)].push_back(p.*rows[k].field * per_step);
      parts += p.*rows[k].field;
    }
    ms[kRows].push_back((p.step - parts) * per_step);
    ms[kRows + 1].push_back(p.step * per_step);
  }
  const double step_ms = median(ms[kRows + 1]);
  std::printf(
      "\nphases of a physics step, %d robots, default physics (wall, ms per physics step; median (min..max) of %d "
      "rounds)\n",
      n, rounds);
  const auto line = [&](const char* name, const std::vector<double>& v) {
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    std::printf("  %-52s %8.2f (%.2f..%.2f)  %5.1f %%\n", name, median(v), *lo, *hi, 100.0 * median(v) / step_ms);
  };
  for (int k = 0; k < kRows; ++k) line(rows[k].name, ms[static_cast<std::size_t>(k)]);
  line("the rest (the step's bookkeeping)", ms[kRows]);
  line("the whole step", ms[kRows + 1]);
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

constexpr int kSizes[] = {6, 50, 200, 1000, 5000, 10000};

// Each size with its own iterations and repetitions; the old settings up to 1000 robots (they
// are quadratic: 10,000 robots took 503 s per simulated second).
void register_all() {
  for (int n : kSizes) {
    auto each = [n](benchmark::internal::Benchmark* b) {
      b->Iterations(timed_steps(n))->Repetitions(repetitions(n))->Unit(benchmark::kMicrosecond)->UseRealTime();
    };
    each(benchmark::RegisterBenchmark("BM_FormationLaw", BM_FormationLaw)->Args({n}));
    for (int setting = 0; setting < kSettings; ++setting) {
      if (setting != kDefault && setting != kFullModel && n > 1000) continue;  // those two at every size
      // BM_<what>/<variant>, built with += (GCC 12's false -Wrestrict on "x" + std::string).
      const auto name = [setting](const char* what) {
        std::string out = what;
        out += '/';
        out += kVariants[setting].name;
        return out;
      };
      each(benchmark::RegisterBenchmark(name("BM_ControlStep").c_str(), [setting](benchmark::State& s) {
             BM_ControlStep(s, setting);
           })->Args({n}));
      each(benchmark::RegisterBenchmark(name("BM_PhysicsOnly").c_str(), [setting](benchmark::State& s) {
             BM_PhysicsOnly(s, setting);
           })->Args({n}));
    }
  }
}

// Console output as usual, plus the per-repetition times kept for the summary.
class Collector : public benchmark::ConsoleReporter {
 public:
  using Key = std::tuple<std::string, int, int>;  // benchmark, robots, variant (kVariants)
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      if (r.run_type != Run::RT_Iteration || r.error_occurred) {
        if (r.error_occurred) std::printf("%s: %s\n", r.benchmark_name().c_str(), r.error_message.c_str());
        continue;
      }
      const auto n = static_cast<int>(r.counters.at("robots").value);
      // BM_<what>/<variant>, or BM_FormationLaw alone (the default physics).
      const std::string& name = r.run_name.function_name;
      const auto slash = name.find('/');
      const std::string what = name.substr(0, slash);
      const int setting = slash == std::string::npos ? kDefault : variant_index(name.substr(slash + 1));
      times[{what, n, setting}].push_back(r.GetAdjustedRealTime());
      cpu[{what, n, setting}].push_back(r.GetAdjustedCPUTime());
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<Key, std::vector<double>> times;
  std::map<Key, std::vector<double>> cpu;
};

using Table = std::map<Collector::Key, std::vector<double>>;

const std::vector<double>* find(const Table& t, const char* what, int n, int setting) {
  const auto it = t.find({what, n, setting});
  return it == t.end() ? nullptr : &it->second;
}

void print_step_table(const Table& table, const char* clock, int setting) {
  std::printf("\n%s time per control step (us), %s: %s\n%8s  %28s  %28s  %8s  %10s\n", clock, kVariants[setting].name,
              kVariants[setting].meaning, "robots", "control step (min..max)", "physics only (min..max)", "ratio",
              "real time");
  for (int n : kSizes) {
    const auto* a = find(table, "BM_ControlStep", n, setting);
    const auto* b = find(table, "BM_PhysicsOnly", n, setting);
    if (a == nullptr || b == nullptr) continue;
    const double ma = median(*a);
    const double mb = median(*b);
    const auto [a_lo, a_hi] = std::minmax_element(a->begin(), a->end());
    const auto [b_lo, b_hi] = std::minmax_element(b->begin(), b->end());
    std::printf("%8d  %10.1f (%7.1f..%7.1f)  %10.1f (%7.1f..%7.1f)  %8.4f  %9.2fx\n", n, ma, *a_lo, *a_hi, mb, *b_lo,
                *b_hi, ma / mb, kDt * 1e6 / ma);
  }
}

// Real-time factor of the control step at a variant, its spread, and its speed-up over Bullet as
// it comes (variant "bullet"), both measured in this run.
void print_speedup(const Table& table, int setting) {
  std::printf(
      "\nspeed-up of %s over bullet (wall, medians; real time (min..max))\n%8s  %24s  %24s  %8s  "
      "%8s\n",
      kVariants[setting].name, "robots", "real time", "real time, bullet", "control", "physics");
  for (int n : kSizes) {
    const auto* a0 = find(table, "BM_ControlStep", n, setting);
    const auto* a1 = find(table, "BM_ControlStep", n, kBullet);
    const auto* b0 = find(table, "BM_PhysicsOnly", n, setting);
    const auto* b1 = find(table, "BM_PhysicsOnly", n, kBullet);
    if (a0 == nullptr || a1 == nullptr || b0 == nullptr || b1 == nullptr) continue;
    const auto rt = [](const std::vector<double>& v, char* out) {
      const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
      std::snprintf(out, 32, "%.2fx (%.2f..%.2f)", kDt * 1e6 / median(v), kDt * 1e6 / *hi, kDt * 1e6 / *lo);
    };
    char s0[32];
    char s1[32];
    rt(*a0, s0);
    rt(*a1, s1);
    std::printf("%8d  %24s  %24s  %7.2fx  %7.2fx\n", n, s0, s1, median(*a1) / median(*a0), median(*b1) / median(*b0));
  }
}

// Physics cost per robot against N and N log N, relative to 1000 robots.
void print_scaling(const Table& table, int setting) {
  const auto* base = find(table, "BM_PhysicsOnly", 1000, setting);
  if (base == nullptr) return;
  const double t0 = median(*base);
  std::printf("\nscaling of the physics step (%s, wall), relative to 1000 robots\n%8s  %14s  %12s  %10s  %12s\n",
              kVariants[setting].name, "robots", "physics (us)", "per robot", "t / t1000", "N log N ratio");
  for (int n : kSizes) {
    const auto* b = find(table, "BM_PhysicsOnly", n, setting);
    if (b == nullptr) continue;
    const double t = median(*b);
    const double nlogn = (n * std::log(static_cast<double>(n))) / (1000.0 * std::log(1000.0));
    std::printf("%8d  %14.1f  %10.3f us  %10.3f  %12.3f\n", n, t, t / n, t / t0, nlogn);
  }
}

}  // namespace
}  // namespace polyform

int main(int argc, char** argv) {
  // --scaling_rounds=K [--scaling_variants=a,b,...]: only the alternating-rounds scaling measure,
  // K rounds per variant (default and full_model unless named).
  int rounds = 0;
  std::vector<int> phase_sizes;
  std::vector<int> variants = {polyform::kDefault, polyform::kFullModel};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const std::string rounds_flag = "--scaling_rounds=";
    const std::string variants_flag = "--scaling_variants=";
    const std::string phases_flag = "--phases=";
    if (arg.starts_with(rounds_flag)) rounds = std::max(1, std::atoi(arg.c_str() + rounds_flag.size()));
    if (arg.starts_with(phases_flag)) {
      for (const char* c = arg.c_str() + phases_flag.size(); *c != '\0';) {
        char* after = nullptr;
        phase_sizes.push_back(std::max(1, static_cast<int>(std::strtol(c, &after, 10))));
        c = *after == ',' ? after + 1 : after;
        if (after == c && *c != '\0') break;
      }
    }
    if (arg.starts_with(variants_flag)) {
      variants.clear();
      std::string list = arg.substr(variants_flag.size());
      for (std::size_t from = 0; from <= list.size();) {
        const std::size_t comma = std::min(list.find(',', from), list.size());
        const std::string name = list.substr(from, comma - from);
        const int k = polyform::variant_index(name);
        if (k < 0) {
          std::fprintf(stderr, "step_bench: unknown variant \"%s\"; the variants:\n", name.c_str());
          for (const auto& v : polyform::kVariants) std::fprintf(stderr, "  %-22s %s\n", v.name, v.meaning);
          return 1;
        }
        variants.push_back(k);
        from = comma + 1;
      }
    }
  }
  if (!phase_sizes.empty()) {
    for (const int n : phase_sizes) polyform::phase_table(n, std::max(rounds, 3));
    return 0;
  }
  if (rounds > 0) {
    for (const int k : variants) polyform::scaling_rounds(rounds, k);
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  polyform::register_all();
  polyform::Collector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  for (int setting = 0; setting < polyform::kSettings; ++setting) {
    polyform::print_step_table(collector.times, "wall", setting);
    polyform::print_step_table(collector.cpu, "CPU", setting);
  }
  std::printf("(medians over repetitions; ratio = control step / physics only; real time = simulated / time)\n");
  polyform::print_speedup(collector.times, polyform::kDefault);
  polyform::print_speedup(collector.times, polyform::kFullModel);
  polyform::print_scaling(collector.times, polyform::kDefault);
  polyform::print_scaling(collector.times, polyform::kFullModel);
  std::printf("\nformation law per control step (wall, us)\n%8s  %28s  %22s\n", "robots", "law (min..max)",
              "(law + control) / physics");
  for (int n : polyform::kSizes) {
    const auto* l = polyform::find(collector.times, "BM_FormationLaw", n, polyform::kDefault);
    const auto* a = polyform::find(collector.times, "BM_ControlStep", n, polyform::kDefault);
    const auto* b = polyform::find(collector.times, "BM_PhysicsOnly", n, polyform::kDefault);
    if (l == nullptr || a == nullptr || b == nullptr) continue;
    const auto [lo, hi] = std::minmax_element(l->begin(), l->end());
    const double ml = polyform::median(*l);
    std::printf("%8d  %10.1f (%7.1f..%7.1f)  %22.4f\n", n, ml, *lo, *hi,
                (ml + polyform::median(*a)) / polyform::median(*b));
  }
  benchmark::Shutdown();
  return 0;
}
