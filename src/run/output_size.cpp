#include "polyform/run/output_size.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace polyform {
namespace {

// Measured on configs/hexagon.json (30 s, sample period 0.1 s): trajectory.csv rows of the
// Bullet model carry three more columns (wheel torques, xi) than those of point masses.
constexpr double kTrajectoryRowBullet = 200.0;  // bytes
constexpr double kTrajectoryRowPointMass = 141.0;
constexpr double kTimeseriesRow = 175.0;
constexpr double kAgentsRow = 45.0;  // agents.csv, the default hexagon on the virtual feed
// view.html (src/view/run_data.cpp): the bundle, then per robot-sample its pose, activity and
// agent in base64, per time-series point its ten numbers as JSON; both capped by RunDataLimits.
constexpr double kViewBundle = 140e3;
constexpr double kViewPerPose = 28.0;
constexpr double kViewMaxPoses = 1.5e6;
constexpr double kViewPerSeriesPoint = 250.0;
constexpr double kViewMaxSeries = 2e4;
// PNG frames at zlib level 1, the default hexagon's frames of every simulated second measured
// (kB a frame): 121 at 640 x 360, 203 at 854 x 480, 271 at 1280 x 720, 449 at 1920 x 1080. The
// grid, labels and text keep their size in pixels, so a frame costs a fixed part plus a part per
// pixel (least squares over the four: within 23 % of each), and never more than its raw bytes.
// Level 0 stores the RGB bytes as they are. The H.264 video is about 0.01 bytes per pixel.
constexpr double kPngFrameBytes = 110e3;
constexpr double kPngBytesPerPixel = 0.166;
constexpr double kRawBytesPerPixel = 3.0;
constexpr double kVideoBytesPerPixel = 0.01;

}  // namespace

OutputSize estimate_output_size(const Experiment& e) {
  OutputSize out;
  const double samples = std::floor(e.sim.duration / e.sim.sample_period) + 1.0;
  const double row = e.sim.model == ModelKind::Bullet ? kTrajectoryRowBullet : kTrajectoryRowPointMass;
  out.csv_bytes = samples * (row * e.total_robots() + kTimeseriesRow);
  if (e.sim.model == ModelKind::Bullet && e.tracking.feed == TrackingSpec::Feed::Virtual) {
    out.csv_bytes += samples * kAgentsRow * e.total_robots();
  }
  out.view_bytes = kViewBundle + std::min(samples * e.total_robots(), kViewMaxPoses) * kViewPerPose +
                   std::min(samples, kViewMaxSeries) * kViewPerSeriesPoint;
  const RenderSpec& r = e.render;
  if (r.enabled && (r.png_frames || r.video)) {  // else no frames are made (VisualOutput)
    // Frame k shows k / fps (VisualOutput); a PNG is the first frame at or after each multiple of
    // png_every (FramePipeline). With png_every above one frame interval, each multiple up to the
    // last frame's time has its own frame; at or below it, every frame is a PNG.
    out.frames = static_cast<long>(std::floor(e.sim.duration * r.fps + 1e-9)) + 1;
    if (r.png_frames) {
      const double last = static_cast<double>(out.frames - 1) / r.fps;
      out.png_frames =
          r.png_every * r.fps <= 1.0 ? out.frames : static_cast<long>(std::floor((last + 1e-9) / r.png_every)) + 1;
    }
    const double pixels = static_cast<double>(r.width) * r.height;
    const double raw = pixels * kRawBytesPerPixel;
    const double png = r.png_compression == 0 ? raw : std::min(raw, kPngFrameBytes + pixels * kPngBytesPerPixel);
    out.frame_bytes = static_cast<double>(out.png_frames) * png;
    if (r.video) out.video_bytes = static_cast<double>(out.frames) * pixels * kVideoBytesPerPixel;
  }
  return out;
}

std::string format_bytes(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 5) {
    bytes /= 1000.0;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, bytes < 10.0 && u > 0 ? "%.1f %s" : "%.0f %s", bytes, units[u]);
  return buf;
}

}  // namespace polyform
