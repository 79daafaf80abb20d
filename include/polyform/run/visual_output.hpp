#pragma once
// The run's pictures: frames and video while it runs, figures at the end. Turns the
// simulation state into the renderer's plain scene structs; the renderer knows nothing else.
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "polyform/render/figures.hpp"
#include "polyform/render/frame_pipeline.hpp"
#include "polyform/render/scene.hpp"
#include "polyform/render/trail_recorder.hpp"
#include "polyform/sim/sample.hpp"
#include "polyform/sim/simulation.hpp"

namespace polyform {

class VisualOutput {
 public:
  /// Does nothing unless experiment.render.enabled. `progress` receives render/encode stages.
  VisualOutput(const Experiment& experiment, const Plant& plant,
               std::function<void(const render::FrameProgress&)> progress = {});

  /// Checks ffmpeg, the font and the GL context and starts the pipeline (before simulating).
  void begin(const std::filesystem::path& dir);
  /// Called after every control step (and once before the first): draws a frame when one is due.
  void on_state(const Simulation& sim, double polygon_error);
  /// Called at every output sample: keeps the tracks for the trajectory figure.
  void on_sample(const Simulation& sim);
  /// Writes the queued frames and closes the video (waits for ffmpeg).
  void finish_frames();
  /// Writes trajectories.png and plots.png.
  void write_figures(const std::filesystem::path& dir, const std::vector<Sample>& samples);

  [[nodiscard]] int frames() const;
  [[nodiscard]] int png_frames() const;

  /// The scene of the current state (drops trail points older than trail_seconds).
  [[nodiscard]] render::SceneFrame scene(const Simulation& sim, double polygon_error);

 private:
  const Experiment& experiment_;
  RobotBody body_;
  bool enabled_ = false;
  bool frames_enabled_ = false;
  std::function<void(const render::FrameProgress&)> progress_;
  std::unique_ptr<render::FramePipeline> pipeline_;
  render::TrailRecorder trails_;
  std::vector<render::RobotTrack> tracks_;
};

}  // namespace polyform
