#include "polyform/run/visual_output.hpp"

#include <cmath>

namespace polyform {
namespace {

render::CameraKind camera_kind(RenderSpec::Camera c) {
  switch (c) {
    case RenderSpec::Camera::Follow: return render::CameraKind::Follow;
    case RenderSpec::Camera::Fixed: return render::CameraKind::Fixed;
    case RenderSpec::Camera::TopDown: return render::CameraKind::TopDown;
  }
  return render::CameraKind::Follow;
}

// The whole arena of the experiment: starts, joins, goal and obstacles, with a margin that
// holds a formation of radius ~ d around the goal.
render::Box2 arena(const Experiment& e) {
  Eigen::Vector2d lo = e.goal.position;
  Eigen::Vector2d hi = e.goal.position;
  auto grow = [&](const Eigen::Vector2d& p, double r) {
    lo = lo.cwiseMin(p - Eigen::Vector2d::Constant(r));
    hi = hi.cwiseMax(p + Eigen::Vector2d::Constant(r));
  };
  const double margin = 1.5 * e.law.d;
  grow(e.goal.position, margin);
  if (e.goal.velocity.squaredNorm() > 0.0) grow(e.goal.position + e.goal.velocity * e.sim.duration, margin);
  for (const auto& p : e.robots.initial_poses) grow(p.position, 5.0);
  for (const auto& ev : e.events) {
    if (ev.kind == Event::Kind::Join) grow(ev.pose.position, 5.0);
  }
  for (const auto& o : e.obstacles) grow(o.centre, o.radius + 2.0);
  return {lo, hi};
}

}  // namespace

VisualOutput::VisualOutput(const Experiment& experiment, const Plant& plant,
                           std::function<void(const render::FrameProgress&)> progress)
    : experiment_(experiment),
      enabled_(experiment.render.enabled),
      progress_(std::move(progress)),
      trails_(experiment.render.trail_seconds) {
  body_ = plant.body();
  frames_enabled_ = enabled_ && (experiment.render.png_frames || experiment.render.video);
}

void VisualOutput::begin(const std::filesystem::path& dir) {
  if (!frames_enabled_) return;
  const RenderSpec& r = experiment_.render;
  render::FrameOptions options;
  options.width = r.width;
  options.height = r.height;
  options.fps = r.fps;
  options.camera.kind = camera_kind(r.camera);
  if (r.camera != RenderSpec::Camera::Follow) options.camera.framing = arena(experiment_);
  options.png_frames = r.png_frames;
  options.png_every = r.png_every;
  options.video = r.video;
  options.png_compression = r.png_compression;
  pipeline_ = std::make_unique<render::FramePipeline>();
  pipeline_->begin(dir, options, progress_);
}

int VisualOutput::frames() const { return pipeline_ ? pipeline_->frames() : 0; }
int VisualOutput::png_frames() const { return pipeline_ ? pipeline_->png_frames() : 0; }

render::SceneFrame VisualOutput::scene(const Simulation& sim, double polygon_error) {
  const State& st = sim.state();
  render::SceneFrame f;
  f.time = st.t;
  f.polygon_error = polygon_error;
  for (std::size_t id = 0; id < st.robots.size(); ++id) {
    const RobotState& r = st.robots[id];
    f.robots.push_back({static_cast<int>(id), r.q.x(), r.q.y(), r.theta, r.active, body_});
  }
  for (const auto& o : experiment_.obstacles) f.obstacles.push_back(o);
  f.goal = st.goal;
  f.centre = st.centre.q_c;
  f.trails = trails_.trails(st.t);
  f.polygon = render::polygon_ring(f.robots);
  int active = 0;
  for (const auto& r : st.robots) active += r.active ? 1 : 0;
  f.hud_lines.push_back(std::to_string(active) + " of " + std::to_string(st.robots.size()) + " robots active, " +
                        std::string(sim.plant().name()) + " model");
  return f;
}

void VisualOutput::on_state(const Simulation& sim, double polygon_error) {
  if (!pipeline_ || sim.state().t + 1e-9 < pipeline_->next_frame_time()) return;
  const auto& robots = sim.state().robots;
  for (std::size_t id = 0; id < robots.size(); ++id) trails_.add(static_cast<int>(id), sim.state().t, robots[id].q);
  pipeline_->add_frame(scene(sim, polygon_error));
}

void VisualOutput::on_sample(const Simulation& sim) {
  if (!enabled_ || !experiment_.render.figures) return;
  const auto& robots = sim.state().robots;
  for (std::size_t id = tracks_.size(); id < robots.size(); ++id) tracks_.push_back({static_cast<int>(id), {}});
  for (std::size_t id = 0; id < robots.size(); ++id) {
    tracks_[id].samples.push_back({sim.state().t, robots[id].q.x(), robots[id].q.y(), robots[id].active});
  }
}

void VisualOutput::finish_frames() {
  if (pipeline_) pipeline_->finish();
}

void VisualOutput::write_figures(const std::filesystem::path& dir, const std::vector<Sample>& samples) {
  if (!enabled_ || !experiment_.render.figures || samples.empty()) return;
  render::TrajectoryFigure fig;
  fig.title = experiment_.name + ": robot trajectories";
  fig.robots = tracks_;
  for (const auto& o : experiment_.obstacles) fig.obstacles.push_back(o);
  fig.goal = samples.back().goal;
  // Final ring from the last track positions of the active robots.
  std::vector<render::RobotView> last;
  for (const auto& track : tracks_) {
    const render::TrackSample& end = track.samples.back();
    last.push_back({track.id, end.x, end.y, 0.0, end.active, body_});
  }
  fig.final_polygon = render::polygon_ring(last);
  render::write_trajectory_figure(dir / "trajectories.png", fig);

  render::TimePlots plots;
  plots.title = experiment_.name + ": formation metrics";
  const double nan = std::nan("");
  for (const auto& s : samples) {
    plots.t.push_back(s.t);
    plots.polygon_error.push_back(s.polygon_error);
    plots.min_robot_distance.push_back(std::isfinite(s.min_robot_distance) ? s.min_robot_distance : nan);
    if (!experiment_.obstacles.empty()) plots.min_obstacle_clearance.push_back(s.min_obstacle_clearance);
    plots.energy.push_back(s.energy);
  }
  render::write_time_plots(dir / "plots.png", plots);
}

}  // namespace polyform
