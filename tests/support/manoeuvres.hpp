#pragma once
// Reference paths for one physical robot to track, and the contact scene: shared by the accuracy
// tests (tests/models/bullet_plant_test.cpp) and the fidelity benchmark (bench/fidelity.cpp), so
// that both measure the same manoeuvres.
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "polyform/models/bullet_plant.hpp"

namespace polyform::testing {

/// Position, velocity and acceleration of the reference at one instant.
struct Reference {
  Eigen::Vector2d q, p, a;
};
using ReferenceFn = std::function<Reference(double)>;

/// Counter-clockwise circle of radius R about the origin at speed v, at (R, 0) at t = 0.
inline ReferenceFn circle_path(double R, double v) {
  const double w = v / R;
  return [R, w](double t) {
    const Eigen::Vector2d c(std::cos(w * t), std::sin(w * t));
    const Eigen::Vector2d s(-std::sin(w * t), std::cos(w * t));
    return Reference{R * c, R * w * s, -R * w * w * c};
  };
}

/// Figure-eight 2A x A through the origin, angular rate w (peak speed A w sqrt(2) at the crossing).
inline ReferenceFn figure_eight_path(double A, double w) {
  return [A, w](double t) {
    const double s1 = std::sin(w * t), c1 = std::cos(w * t);
    const double s2 = std::sin(2 * w * t), c2 = std::cos(2 * w * t);
    return Reference{{A * s1, 0.5 * A * s2}, {A * w * c1, A * w * c2}, {-A * w * w * s1, -2.0 * A * w * w * s2}};
  };
}

/// A smooth (quintic) rest-to-rest move of `length` along `direction`, over `T` seconds.
inline ReferenceFn rest_to_rest_path(const Eigen::Vector2d& from, Eigen::Vector2d direction, double length, double T) {
  direction.normalize();
  return [=](double t) {
    const double s = std::clamp(t / T, 0.0, 1.0);
    const double pos = length * (10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5));
    const double vel = (t < T) ? length / T * (30 * s * s - 60 * s * s * s + 30 * std::pow(s, 4)) : 0.0;
    const double acc = (t < T) ? length / (T * T) * (60 * s - 180 * s * s + 120 * s * s * s) : 0.0;
    return Reference{from + pos * direction, vel * direction, acc * direction};
  };
}

/// Measured feed: u applied directly, a PD command toward each robot's target.
inline void drive_towards(BulletPlant& plant, const std::vector<Eigen::Vector2d>& targets, double seconds, double dt) {
  std::vector<RobotState> states;
  std::vector<Command> commands(targets.size());
  for (int k = 0; k < static_cast<int>(std::lround(seconds / dt)); ++k) {
    plant.sense(states);
    for (std::size_t i = 0; i < targets.size(); ++i) commands[i].u = (targets[i] - states[i].q) - states[i].p;
    plant.advance(commands, dt);
  }
}

/// Robots 0 and 1 head-on, each sent to the other's start, and robot 2 into an obstacle of
/// radius 4 m (sent to its centre), driven for `seconds` on the measured feed.
inline void run_contact_scene(BulletPlant& plant, double seconds, double dt) {
  auto pose = [](double x, double y, double theta) {
    Pose2 p;
    p.position = {x, y};
    p.theta = theta;
    return p;
  };
  plant.add_robot(0, pose(-10.0, 0.0, 0.0));
  plant.add_robot(1, pose(10.0, 0.0, std::numbers::pi));
  plant.add_robot(2, pose(0.0, 15.0, std::numbers::pi / 2));
  drive_towards(plant, {{10.0, 0.0}, {-10.0, 0.0}, {0.0, 30.0}}, seconds, dt);
}

/// The experiment of the contact scene: `physics` and its one obstacle.
inline Experiment contact_scene(const WorldSpec& physics) {
  Experiment e;
  e.physics = physics;
  Cylinder o;
  o.centre = {0.0, 30.0};
  o.radius = 4.0;
  e.obstacles = {o};
  return e;
}

}  // namespace polyform::testing
