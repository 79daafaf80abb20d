// polyform: run and validate formation-control experiments (see `polyform --help`).
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "gains_command.hpp"
#include "new_command.hpp"
#include "polyform/experiment/fields.hpp"
#include "polyform/experiment/load.hpp"
#include "polyform/json/config_error.hpp"
#include "polyform/json/json_reader.hpp"
#include "polyform/run/compare.hpp"
#include "polyform/run/output_error.hpp"
#include "polyform/run/output_size.hpp"
#include "polyform/run/run.hpp"
#include "polyform/run/run_profile.hpp"
#include "polyform/sim/simulation.hpp"
#include "polyform/view/run_view.hpp"
#include "run_summary.hpp"
#include "stop_signals.hpp"
#include "sweep_command.hpp"
#include "view_command.hpp"

namespace {

namespace fs = std::filesystem;
using polyform::ConfigError;

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

constexpr const char* kHelp = R"(polyform - collision-free polygon formation of multi-robot systems

Usage:
  polyform run [CONFIG] [options]   run an experiment and write its outputs
  polyform validate CONFIG          check an experiment file; print the resolved experiment
  polyform compare DIR_A DIR_B      how far the robots' paths of two runs deviate (m), e.g.
                                    the same experiment with --model bullet and point-mass
  polyform sweep SWEEP [options]    many runs of one experiment (seeds, axes) in parallel
                                    worker processes, resumable, with a summary
  polyform view DIR [--serve [PORT]]
                                    DIR/view.html: a run's interactive replay, or a
                                    sweep's table of runs; opens from the file system
  polyform new --robots N --side S [--obstacle X,Y,R ...] [--out FILE]
                                    a whole experiment in which N robots form the
                                    regular N-gon of side S: the safe way to start
  polyform gains --robots N --side S | --radius R [--law ring|centre] [--check-sim]
                                    the law and plan sections for which the regular
                                    N-gon is a stable equilibrium that the robots
                                    can follow (see below)
  polyform --help | --version

CONFIG is an experiment JSON file (see configs/ and docs/experiment-format.md).
Without CONFIG, `run` uses the default experiment: six robots forming a regular
hexagon of side 20 m (configs/hexagon.json: the ring option with the gain rule's
gains; the paper's printed gains are in configs/printed_hexagon.json).

Options for run:
  --out DIR         output folder (default: renders/<experiment name>)
  --model NAME      bullet (physical robots, the default) | point-mass (ideal)
  --duration S      simulated seconds (overrides sim.duration)
  --seed N          random-placement seed (overrides robots.placement.seed)
  --no-render       no frames, video or figures (render.enabled = false); the
                    replay page view.html is still written (it needs no OpenGL)
  --no-view         no view.html (polyform view DIR writes it later)
  --width PX, --height PX, --fps F
                    frame size and frames per simulated second (render section)
  --png-every S     a PNG frame every S simulated seconds (render.png_every,
                    default 1; 0: every frame; the video has every frame)
  --threads N       threads stepping the Bullet world, 1 ... 64 (default 2; from
                    256 bodies on); any count gives the same results
  --quiet           no progress and no summary on the terminal
  --profile         where the run's wall time went: the loop's parts (law,
                    robots, outputs) and the physics step's phases, printed and
                    written to DIR/profile.json (the timing changes no result)

Outputs in DIR: trajectory.csv, timeseries.csv, contacts.csv, events.csv (each
event as it took effect), metrics.json, config.resolved.json, agents.csv on the
virtual feed (docs/outputs.md describes
every column and field), view.html unless --no-view (the replay: open it in a
browser), and unless --no-render: frames/frame_NNNNNN.png (one per simulated
second by default, named by video frame), video.mp4, trajectories.png, plots.png
(docs/rendering.md). DIR is replaced only when the run succeeds.

Exit codes: 0 ok; 2 bad input (experiment, model file, options, an output folder
that is not polyform's or is being written by another run), nothing written;
1 failure while running (e.g. a non-finite state, naming the robot and the time,
or a full disk; an earlier run in DIR is kept); 130/143 stopped by SIGINT/SIGTERM
at a sample boundary, what was recorded kept in DIR.partial (interrupted.json).
)";

struct Args {
  std::string command;
  std::optional<std::string> config;
  std::optional<std::string> out;
  std::optional<std::string> model;
  std::optional<double> duration;
  std::optional<long long> seed;
  std::optional<long long> width;
  std::optional<long long> height;
  std::optional<double> fps;
  std::optional<double> png_every;
  bool no_render = false;
  bool no_view = false;
  bool quiet = false;
  bool profile = false;
  int threads = polyform::WorldOptions{}.threads;
};

using polyform::cli::UsageError;

double parse_double(const std::string& flag, const std::string& text) {
  if (const auto v = polyform::cli::whole_double(text)) return *v;
  throw UsageError(flag + " expects a number, got \"" + text + "\"");
}

long long parse_integer(const std::string& flag, const std::string& text) {
  if (const auto v = polyform::cli::whole_integer(text)) return *v;
  throw UsageError(flag + " expects an integer, got \"" + text + "\"");
}

Args parse_args(const std::vector<std::string>& argv) {
  Args a;
  if (argv.empty()) throw UsageError("missing command (run, validate); see polyform --help");
  a.command = argv[0];
  if (a.command == "compare") {
    if (argv.size() != 3) throw UsageError("compare expects two output folders: polyform compare DIR_A DIR_B");
    a.config = argv[1];
    a.out = argv[2];
    return a;
  }
  if (a.command != "run" && a.command != "validate")
    throw UsageError("unknown command \"" + a.command + "\"; see polyform --help");
  for (std::size_t i = 1; i < argv.size(); ++i) {
    const std::string& s = argv[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= argv.size()) throw UsageError(s + " expects a value");
      return argv[++i];
    };
    const bool run = a.command == "run";
    if (run && s == "--out") {
      a.out = value();
    } else if (run && s == "--model") {
      a.model = value();
      if (!polyform::model_choices().value(*a.model))
        throw UsageError("--model expects " + polyform::model_choices().listed() + ", got \"" + *a.model + "\"");
    } else if (run && s == "--duration") {
      a.duration = parse_double(s, value());
    } else if (run && s == "--seed") {
      a.seed = parse_integer(s, value());
    } else if (run && s == "--width") {
      a.width = parse_integer(s, value());
    } else if (run && s == "--height") {
      a.height = parse_integer(s, value());
    } else if (run && s == "--fps") {
      a.fps = parse_double(s, value());
    } else if (run && s == "--png-every") {
      a.png_every = parse_double(s, value());
    } else if (run && s == "--no-render") {
      a.no_render = true;
    } else if (run && s == "--no-view") {
      a.no_view = true;
    } else if (run && s == "--quiet") {
      a.quiet = true;
    } else if (run && s == "--profile") {
      a.profile = true;
    } else if (run && s == "--threads") {
      const long long n = parse_integer(s, value());
      if (n < 1 || n > 64) throw UsageError("--threads expects an integer in 1 ... 64, got " + std::to_string(n));
      a.threads = static_cast<int>(n);
    } else if (!s.empty() && s[0] == '-') {
      throw UsageError("unknown option " + s + " for " + a.command + "; see polyform --help");
    } else if (!a.config) {
      a.config = s;
    } else {
      throw UsageError("more than one CONFIG given (" + *a.config + ", " + s + ")");
    }
  }
  if (a.command == "validate" && !a.config) throw UsageError("validate expects a CONFIG file");
  return a;
}

std::string default_config() {
  const fs::path local = "configs/hexagon.json";
  if (fs::exists(local)) return local.string();
  return std::string(POLYFORM_SOURCE_DIR) + "/configs/hexagon.json";
}

// Command-line overrides go into the document, so they are validated like the file itself.
void apply_overrides(nlohmann::json& doc, const Args& a) {
  if (!doc.is_object()) return;  // load_experiment reports it
  auto section = [&](const char* key) -> nlohmann::json& {
    if (!doc.contains(key) || !doc[key].is_object()) doc[key] = nlohmann::json::object();
    return doc[key];
  };
  if (a.model) section("sim")["model"] = *a.model;
  if (a.duration) section("sim")["duration"] = *a.duration;
  if (a.seed) {
    auto& robots = section("robots");
    if (!robots.contains("placement") || !robots["placement"].is_object())
      robots["placement"] = nlohmann::json::object();
    robots["placement"]["seed"] = *a.seed;
  }
  if (a.no_render) section("render")["enabled"] = false;
  if (a.width) section("render")["width"] = *a.width;
  if (a.height) section("render")["height"] = *a.height;
  if (a.fps) section("render")["fps"] = *a.fps;
  if (a.png_every) section("render")["png_every"] = *a.png_every;
}

int run(const Args& a) {
  if (a.command == "compare") {
    const fs::path dir_a = *a.config;
    const fs::path dir_b = *a.out;
    for (const auto& d : {dir_a, dir_b}) {
      if (!fs::exists(d / "trajectory.csv"))
        throw UsageError(d.string() + " holds no trajectory.csv (not a run's output folder)");
    }
    nlohmann::json result;
    try {
      result = polyform::compare_trajectories(dir_a / "trajectory.csv", dir_b / "trajectory.csv");
    } catch (const std::runtime_error& e) {  // a file that is not a whole trajectory.csv is bad input
      throw UsageError(e.what());
    }
    std::cout << result.dump(2) << '\n';
    const long only_a = result["rows_only_in_a"];
    const long only_b = result["rows_only_in_b"];
    if (only_a > 0 || only_b > 0) {
      std::cerr << "polyform: compare: " << only_a << " rows of " << dir_a.string() << " and " << only_b << " of "
                << dir_b.string()
                << " have no counterpart (runs of different lengths or robot counts); compared over the "
                << result["rows_compared"] << " rows in common\n";
    }
    return kExitOk;
  }
  const std::string config = a.config ? *a.config : default_config();
  nlohmann::json doc = polyform::read_json_file(config);
  apply_overrides(doc, a);
  const polyform::Experiment experiment = polyform::load_experiment(doc, config);
  if (a.command == "validate") {
    (void)polyform::compile_model(experiment);  // the robot model file is input too
    std::cout << polyform::to_json(experiment).dump(2) << '\n';
    const polyform::OutputSize size = polyform::estimate_output_size(experiment);
    std::cerr << "polyform: valid; a run writes about " << polyform::format_bytes(size.total()) << " (CSV "
              << polyform::format_bytes(size.csv_bytes) << ", " << size.png_frames << " PNG frames "
              << polyform::format_bytes(size.frame_bytes) << ", video " << polyform::format_bytes(size.video_bytes)
              << ", view.html " << polyform::format_bytes(size.view_bytes) << ")\n";
    return kExitOk;
  }
  polyform::RunOptions options;
  options.out_dir = a.out ? fs::path(*a.out) : fs::path("renders") / experiment.name;
  const bool tty = isatty(STDERR_FILENO) != 0;
  if (!a.quiet && tty) {
    options.progress = [](const polyform::Progress& p) {
      std::fprintf(stderr, "\r%-10s t = %7.1f / %.1f s  (%.1fx real time)   ", p.stage.c_str(), p.sim_time, p.duration,
                   p.wall_time > 0 ? p.sim_time / p.wall_time : 0.0);
      std::fflush(stderr);
    };
  }
  options.notice = [](const std::string& text) { std::fprintf(stderr, "polyform: %s\n", text.c_str()); };
  // The first SIGINT/SIGTERM stops the run at the next sample (its outputs so far are kept in
  // DIR.partial); a second one kills at once.
  options.stop_signal = &polyform::cli::stop_signal();
  polyform::cli::catch_stop_signals(polyform::cli::Interrupted::Restart);
  if (!a.no_view) {
    // The replay page is one of the run's outputs: written into the staging folder, it is swapped
    // in with the rest or not at all.
    options.before_commit = [](const fs::path& staging) { (void)polyform::view::write_run_view(staging); };
  }
  polyform::RunProfile profile;
  if (a.profile) options.profile = &profile;
  options.threads = a.threads;
  const nlohmann::json metrics = polyform::run_experiment(experiment, options);
  if (!a.quiet && tty) std::fprintf(stderr, "\n");
  if (!a.quiet) std::cout << polyform::cli::run_summary(metrics, options.out_dir.string());
  if (!a.quiet && a.profile) std::cout << polyform::format_profile(profile);
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h" || args[0] == "help")) {
    std::cout << kHelp << '\n'
              << polyform::cli::kSweepHelp << '\n'
              << polyform::cli::kGainsHelp << '\n'
              << polyform::cli::kNewHelp << '\n'
              << polyform::cli::kViewHelp;
    return kExitOk;
  }
  if (!args.empty() && args[0] == "new") return polyform::cli::new_command({args.begin() + 1, args.end()});
  if (!args.empty() && args[0] == "gains") return polyform::cli::gains_command({args.begin() + 1, args.end()});
  if (!args.empty() && args[0] == "sweep") return polyform::cli::sweep_command({args.begin() + 1, args.end()});
  if (!args.empty() && args[0] == "view") return polyform::cli::view_command({args.begin() + 1, args.end()});
  if (!args.empty() && args[0] == "--version") {
    std::cout << "polyform " << POLYFORM_VERSION << '\n';
    return kExitOk;
  }
  try {
    return run(parse_args(args));
  } catch (const UsageError& e) {
    std::cerr << "polyform: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const ConfigError& e) {
    std::cerr << "polyform: bad input: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const polyform::OutputError& e) {
    std::cerr << "polyform: bad output folder: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const polyform::Interrupted& e) {
    std::cerr << "\npolyform: " << e.what() << '\n';
    return 128 + e.signal();  // the shell's convention for "stopped by signal N"
  } catch (const polyform::RunError& e) {
    std::cerr << "\npolyform: run failed: " << e.what() << '\n';
    return kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "\npolyform: error: " << e.what() << '\n';
    return kExitFailure;
  }
}
