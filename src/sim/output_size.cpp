#include "polyform/sim/output_size.hpp"

#include <cmath>
#include <cstdio>

namespace polyform {
namespace {

// Measured on configs/hexagon.json (30 s, sample period 0.1 s): trajectory.csv rows of the
// Bullet model carry three more columns (wheel torques, xi) than those of point masses.
constexpr double kTrajectoryRowBullet = 200.0;  // bytes
constexpr double kTrajectoryRowPointMass = 141.0;
constexpr double kTimeseriesRow = 175.0;
// PNG frames at zlib level 1: 1.2 GB for 4501 frames of 1280 x 720 (0.29 bytes per pixel);
// level 0 stores the RGB bytes as they are. The H.264 video is about 0.01 bytes per pixel.
constexpr double kPngBytesPerPixel = 0.3;
constexpr double kRawBytesPerPixel = 3.0;
constexpr double kVideoBytesPerPixel = 0.01;

}  // namespace

OutputSize estimate_output_size(const Experiment& e) {
  OutputSize out;
  const double samples = std::floor(e.sim.duration / e.sim.sample_period) + 1.0;
  const double row = e.sim.model == ModelKind::Bullet ? kTrajectoryRowBullet : kTrajectoryRowPointMass;
  out.csv_bytes = samples * (row * e.total_robots() + kTimeseriesRow);
  const RenderSpec& r = e.render;
  if (r.enabled) {
    const double frames = std::floor(e.sim.duration * r.fps) + 1.0;
    const double pixels = static_cast<double>(r.width) * r.height;
    if (r.png_frames)
      out.frame_bytes = frames * pixels * (r.png_compression == 0 ? kRawBytesPerPixel : kPngBytesPerPixel);
    if (r.video) out.video_bytes = frames * pixels * kVideoBytesPerPixel;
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
