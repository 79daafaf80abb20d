#include "polyform/render/camera.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace polyform::render {
namespace {

void grow(Box2& box, bool& empty, const Eigen::Vector2d& p, double r) {
  const Eigen::Vector2d d(r, r);
  if (empty) {
    box.min = p - d;
    box.max = p + d;
    empty = false;
    return;
  }
  box.min = box.min.cwiseMin(p - d);
  box.max = box.max.cwiseMax(p + d);
}

Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d perspective(double fov_y, double aspect, double near_z, double far_z) {
  const double f = 1.0 / std::tan(fov_y / 2.0);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far_z + near_z) / (near_z - far_z);
  m(2, 3) = 2.0 * far_z * near_z / (near_z - far_z);
  m(3, 2) = -1.0;
  return m;
}

Eigen::Matrix4d orthographic(double left, double right, double bottom, double top, double near_z, double far_z) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 2.0 / (right - left);
  m(1, 1) = 2.0 / (top - bottom);
  m(2, 2) = -2.0 / (far_z - near_z);
  m(0, 3) = -(right + left) / (right - left);
  m(1, 3) = -(top + bottom) / (top - bottom);
  m(2, 3) = -(far_z + near_z) / (far_z - near_z);
  return m;
}

}  // namespace

Box2 follow_region(const SceneFrame& frame, const CameraOptions& options) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (const RobotView& r : frame.robots) {
    if (r.active) {
      sum += Eigen::Vector2d(r.x, r.y);
      ++n;
    }
  }
  if (n == 0) {
    for (const RobotView& r : frame.robots) {
      sum += Eigen::Vector2d(r.x, r.y);
      ++n;
    }
  }
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  if (n > 0) {
    c = sum / static_cast<double>(n);
  } else if (frame.centre) {
    c = *frame.centre;
  } else if (frame.goal) {
    c = *frame.goal;
  }
  double radius = 0.0;
  for (const RobotView& r : frame.robots) {
    if (r.active || n == 0) {
      const double reach = 0.5 * std::hypot(r.body.chassis.length, r.body.wheels.track_width + r.body.wheels.width);
      radius = std::max(radius, (Eigen::Vector2d(r.x, r.y) - c).norm() + reach);
    }
  }
  const double half = std::max(options.follow_min_size / 2.0, options.follow_margin * radius);
  return {c - Eigen::Vector2d(half, half), c + Eigen::Vector2d(half, half)};
}

Box2 content_bounds(const SceneFrame& frame) {
  Box2 box;
  bool empty = true;
  for (const RobotView& r : frame.robots) {
    grow(box, empty, {r.x, r.y}, 0.5 * std::max(r.body.chassis.length, r.body.wheels.track_width) + 1.0);
  }
  for (const Cylinder& o : frame.obstacles) {
    grow(box, empty, {o.centre.x(), o.centre.y()}, o.radius);
  }
  if (frame.goal) {
    grow(box, empty, *frame.goal, 2.0);
  }
  if (frame.centre) {
    grow(box, empty, *frame.centre, 1.0);
  }
  for (const Trail& t : frame.trails) {
    for (const Eigen::Vector2d& p : t.points) {
      grow(box, empty, p, 0.5);
    }
  }
  if (empty) {
    box = {Eigen::Vector2d(-5.0, -5.0), Eigen::Vector2d(5.0, 5.0)};
  }
  return box;
}

View make_view(const SceneFrame& frame, const CameraOptions& options, int width, int height) {
  View v;
  v.width = std::max(width, 1);
  v.height = std::max(height, 1);
  const double aspect = static_cast<double>(v.width) / static_cast<double>(v.height);

  Box2 region;
  if (options.framing) {
    region = *options.framing;
  } else if (options.kind == CameraKind::Fixed) {
    region = content_bounds(frame);
  } else {
    region = follow_region(frame, options);
  }
  const Eigen::Vector2d c = 0.5 * (region.min + region.max);
  const Eigen::Vector2d half = (0.5 * (region.max - region.min)).cwiseMax(Eigen::Vector2d(1e-3, 1e-3));
  v.target = c;

  if (options.kind == CameraKind::TopDown) {
    v.orthographic = true;
    const double hh = std::max(half.y(), half.x() / aspect);
    const double hw = hh * aspect;
    v.half_size = hh;
    const double lift = 1000.0;
    v.eye = Eigen::Vector3d(c.x(), c.y(), lift);
    v.view = look_at(v.eye, Eigen::Vector3d(c.x(), c.y(), 0.0), Eigen::Vector3d::UnitY());
    v.projection = orthographic(-hw, hw, -hh, hh, 1.0, lift + 100.0);
    return v;
  }

  // Perspective: put the eye far enough that the region's bounding circle fits the narrower
  // field of view.
  // Follow frames the circle inside its square region; Fixed the circle around its box.
  const double radius = options.kind == CameraKind::Follow ? half.maxCoeff() : half.norm();
  const double fov_x = 2.0 * std::atan(std::tan(options.fov_y / 2.0) * aspect);
  const double fov_min = std::min(options.fov_y, fov_x);
  const double distance = radius / std::sin(fov_min / 2.0);
  v.half_size = radius;
  const double ce = std::cos(options.elevation);
  const Eigen::Vector3d dir(ce * std::cos(options.azimuth), ce * std::sin(options.azimuth),
                            std::sin(options.elevation));
  const Eigen::Vector3d target(c.x(), c.y(), 0.0);
  v.eye = target + distance * dir;
  v.view = look_at(v.eye, target, Eigen::Vector3d::UnitZ());
  v.projection = perspective(options.fov_y, aspect, std::max(0.05, distance * 0.02), distance * 12.0 + 50.0);
  return v;
}

std::optional<Eigen::Vector2d> project(const View& view, const Eigen::Vector3d& world) {
  const Eigen::Vector4d clip = view.projection * view.view * world.homogeneous();
  if (clip.w() <= 1e-9) {
    return std::nullopt;
  }
  const double nx = clip.x() / clip.w();
  const double ny = clip.y() / clip.w();
  return Eigen::Vector2d((nx * 0.5 + 0.5) * static_cast<double>(view.width),
                         (0.5 - ny * 0.5) * static_cast<double>(view.height));
}

double pixels_per_metre(const View& view, const Eigen::Vector3d& world) {
  // projection(1, 1) maps eye-space y to clip y: 2 / (top - bottom) for the orthographic camera,
  // cot(fov_y / 2) for the perspective one, where it is divided by the depth as well.
  const double half_height_px = 0.5 * static_cast<double>(view.height);
  if (view.orthographic) return view.projection(1, 1) * half_height_px;
  const double depth = -(view.view * world.homogeneous()).z();
  return depth > 1e-9 ? view.projection(1, 1) * half_height_px / depth : 0.0;
}

}  // namespace polyform::render
