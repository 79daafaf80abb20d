#include "polyform/run/run.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>

#include "polyform/experiment/load.hpp"
#include "polyform/json/config_error.hpp"
#include "polyform/render/video_encoder.hpp"
#include "polyform/run/output_dir.hpp"
#include "polyform/run/output_error.hpp"
#include "polyform/run/output_file.hpp"
#include "polyform/run/output_size.hpp"
#include "polyform/run/recorder.hpp"
#include "polyform/run/run_profile.hpp"
#include "polyform/run/visual_output.hpp"
#include "polyform/sim/lap_clock.hpp"
#include "polyform/sim/simulation.hpp"

namespace polyform {
namespace fs = std::filesystem;

namespace {

void write_json(const fs::path& path, const nlohmann::json& j) { write_file(path, j.dump(2) + "\n"); }

std::string signal_name(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "signal " + std::to_string(signal);
  }
}

std::string one_decimal(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// A run whose outputs cannot fit would fill the disk and then fail: refuse it before it starts.
void check_free_space(const Experiment& experiment, const fs::path& staging) {
  std::error_code ec;
  const fs::space_info space = fs::space(staging, ec);
  if (ec) return;  // unknown: let the writes report a full disk
  const OutputSize size = estimate_output_size(experiment);
  if (size.total() > static_cast<double>(space.available)) {
    throw OutputError("the outputs of this run would take about " + format_bytes(size.total()) + " (CSV " +
                      format_bytes(size.csv_bytes) + ", " + std::to_string(size.png_frames) + " PNG frames " +
                      format_bytes(size.frame_bytes) + ") but only " +
                      format_bytes(static_cast<double>(space.available)) + " are free on the disk of " +
                      staging.parent_path().string() +
                      "; shorten sim.duration, raise sim.sample_period, or render fewer frames (render.png_every)");
  }
}

}  // namespace

Interrupted::Interrupted(int signal, double sim_time, const fs::path& staging)
    : std::runtime_error("interrupted by " + signal_name(signal) + " at t = " + one_decimal(sim_time) +
                         " s; what was recorded is in " + staging.string() + " (see " + kInterruptedFile + ")"),
      signal_(signal) {}

void preflight(const Experiment& experiment) {
  const RenderSpec& r = experiment.render;
  if (r.enabled && r.video) {
    try {
      render::check_ffmpeg();
    } catch (const std::exception& e) {
      throw ConfigError("/render/video", std::string(e.what()) + "; or run with --no-render");
    }
  }
}

nlohmann::json run_experiment(const Experiment& experiment, const RunOptions& options) {
  const auto run_start = std::chrono::steady_clock::now();
  RunProfile* const profile = options.profile;
  RunProfile timed;  // what the clock adds up, copied into *profile at the end
  LapClock clock(profile != nullptr);
  preflight(experiment);
  OutputDir out(options.out_dir, options.notice);  // removed again unless committed or interrupted
  check_free_space(experiment, out.staging());
  const auto model = std::make_shared<const Model>(compile_model(experiment));
  WorldOptions world;
  world.threads = options.threads;
  auto plant = make_plant(*model, world);
  const fs::path& staging = out.staging();
  write_json(staging / "config.resolved.json", to_json(experiment));

  const auto wall_start = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };

  if (profile != nullptr) {
    plant->time_phases(true);
    timed.threads = plant->threads();
  }
  Simulation sim(model, std::move(plant), options.law ? options.law() : nullptr);
  sim.time_parts(profile != nullptr);
  Recorder recorder(staging, sim);
  double last_progress = -1.0;
  auto report = [&](const char* stage, bool force) {
    // The first report waits 0.2 s, so the real-time factor is not dominated by start-up.
    if (options.progress && (force || wall() - std::max(last_progress, 0.0) > 0.2)) {
      last_progress = wall();
      options.progress({sim.state().t, experiment.sim.duration, last_progress, stage});
    }
  };
  VisualOutput visuals(experiment, sim.plant(), [&](const render::FrameProgress& p) {
    if (p.stage == render::FrameProgress::Stage::Encoding) report("encoding", true);
  });
  try {
    visuals.begin(staging);  // fails now, not after the simulation, if rendering cannot work
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("cannot render: ") + e.what() + " (run with --no-render to skip pictures)");
  }

  // A signal stops the run at a sample boundary: every file ends on a whole sample.
  auto interrupt = [&](int signal) {
    recorder.close();
    try {
      visuals.finish_frames();  // the frames being written are completed; ffmpeg may have died
    } catch (const std::exception&) {
    }
    const nlohmann::json marker = {{"interrupted", true},
                                   {"signal", signal_name(signal)},
                                   {"sim_time_s", sim.state().t},
                                   {"samples", recorder.samples().size()},
                                   {"wall_time_s", wall()}};
    out.keep(kInterruptedFile, marker.dump(2) + "\n");
    throw Interrupted(signal, sim.state().t, staging);
  };

  std::vector<Contact> contacts;
  const double sample_period = experiment.sim.sample_period;
  long next_sample = 0;  // index k of the next sample time k * sample_period
  auto sample_due = [&] { return sim.state().t >= static_cast<double>(next_sample) * sample_period - 1e-9; };
  auto take_sample = [&] {  // returns the polygon error, which the frames' HUD shows
    const Sample s = sim.sample();
    clock.lap(timed.sampling);
    recorder.record(sim, s);
    clock.lap(timed.recording);
    visuals.on_sample(sim);
    clock.lap(timed.visuals);
    return s.polygon_error;
  };
  clock.lap(timed.setup);
  double polygon_error = take_sample();
  ++next_sample;
  visuals.on_state(sim, polygon_error);
  clock.lap(timed.visuals);
  // The control steps' own time is in sim.part_times(): the clock skips it.
  while (!sim.done()) {
    try {
      sim.step();
      clock.skip();
    } catch (const RunError& e) {
      // Keep what was recorded up to the failure: it is what explains it.
      recorder.close();
      const nlohmann::json marker = {{"error", e.what()}, {"sim_time_s", sim.state().t}};
      out.keep(kFailedFile, marker.dump(2) + "\n");
      throw;
    }
    contacts.clear();
    sim.plant().drain_contacts(contacts);
    recorder.record_contacts(contacts);
    recorder.record_events(sim);
    clock.lap(timed.recording);
    const bool just_sampled = sample_due() || sim.done();
    if (just_sampled) {
      polygon_error = take_sample();
      while (sample_due()) ++next_sample;
    }
    visuals.on_state(sim, polygon_error);
    clock.lap(timed.visuals);
    report(visuals.frames() > 0 ? "simulating + rendering" : "simulating", false);
    if (options.stop_signal != nullptr && options.stop_signal->load() != 0 && just_sampled) {
      interrupt(options.stop_signal->load());
    }
  }
  clock.skip();  // progress reports and stop checks count as the rest
  recorder.close();
  clock.lap(timed.recording);
  visuals.finish_frames();
  report("figures", true);
  visuals.write_figures(staging, recorder.samples());
  clock.lap(timed.visuals);

  nlohmann::json metrics = recorder.metrics(sim, wall());
  metrics["frames"] = visuals.frames();
  metrics["png_frames"] = visuals.png_frames();
  write_json(staging / "metrics.json", metrics);
  if (options.before_commit) {
    report("view", true);
    options.before_commit(staging);
  }
  if (profile != nullptr) {
    timed.step = sim.part_times();
    timed.physics = sim.plant().phases();
    clock.lap(timed.output);
    timed.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
    // Its own file and the swap into place below are not in it (about a millisecond).
    write_json(staging / "profile.json", to_json(timed));
    *profile = timed;
  }

  out.commit();  // the earlier run is replaced only now that every new file is written and closed
  return metrics;
}

}  // namespace polyform
