#pragma once
// Cameras: where the eye is and what it frames, resolved for one frame into view and
// projection matrices (OpenGL conventions: world z up, camera looking down -z).
#include <Eigen/Core>

#include <optional>

#include "polyform/render/scene.hpp"

namespace polyform::render {

enum class CameraKind {
  Follow,   ///< perspective, looks at the active robots' centroid, distance grows with the formation
  Fixed,    ///< perspective, never moves, frames `framing` (default: the first frame's content)
  TopDown,  ///< orthographic, straight down, frames `framing` (default: follows like Follow)
};

/// An axis-aligned region of the ground plane, m.
struct Box2 {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
};

struct CameraOptions {
  CameraKind kind = CameraKind::Follow;
  /// The region kept in view, m. TopDown maps it exactly (centred, grown on one axis to the
  /// image's aspect); Fixed and Follow fit it in the view. Unset: see CameraKind.
  /// FramePipeline sets it for the following cameras from a smoothed follow_region().
  std::optional<Box2> framing;
  double azimuth = -2.35619449;   ///< rad, direction from the target to the eye (-3pi/4: from the south-west)
  double elevation = 0.75;        ///< rad, the eye's angle above the ground (Follow, Fixed)
  double fov_y = 0.7853981634;    ///< rad, vertical field of view (Follow, Fixed)
  double follow_min_size = 14.0;  ///< m, the smallest region side the following cameras frame
  double follow_margin = 1.3;     ///< framed half-size over the formation's radius
  /// s, time constant with which FramePipeline's following cameras catch up with the
  /// formation (no jumps when a robot fails or joins); 0: no smoothing.
  double follow_smoothing = 0.5;
};

/// A camera resolved for one frame and one image size.
struct View {
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();        ///< world to eye
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();  ///< eye to clip
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();             ///< m
  Eigen::Vector2d target = Eigen::Vector2d::Zero();          ///< m, the ground point looked at
  double half_size = 1.0;                                    ///< m, half the framed region's side
  bool orthographic = false;
  int width = 1;   ///< px
  int height = 1;  ///< px
};

/// The square region the following cameras frame: centred on the active robots' centroid,
/// half side max(follow_min_size / 2, follow_margin x the formation's radius), m.
[[nodiscard]] Box2 follow_region(const SceneFrame& frame, const CameraOptions& options);

/// The region holding everything in the frame: robots, obstacles, goal, centre, trails, m.
[[nodiscard]] Box2 content_bounds(const SceneFrame& frame);

[[nodiscard]] View make_view(const SceneFrame& frame, const CameraOptions& options, int width, int height);

/// Pixel position (x right, y down, pixel centres at +0.5) of a world point; nullopt if the
/// point is behind the eye.
[[nodiscard]] std::optional<Eigen::Vector2d> project(const View& view, const Eigen::Vector3d& world);

/// Image pixels per metre of the ground plane near a world point, across the line of sight (the
/// scale a small marker at that point is drawn at); 0 if the point is behind the eye.
[[nodiscard]] double pixels_per_metre(const View& view, const Eigen::Vector3d& world);

}  // namespace polyform::render
