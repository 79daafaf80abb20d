#pragma once
// The interface between the simulation loop and whatever moves the robots: ideal point
// masses or Bullet bodies. The loop senses, computes the formation law, then advances the
// plant with one command per robot; the plant never sees the law.
#include <Eigen/Core>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "polyform/experiment/experiment.hpp"
#include "polyform/geometry/robot_body.hpp"
#include "polyform/physics/step_phases.hpp"

namespace polyform {

/// A robot as sensed at the start of a control step.
struct RobotState {
  Eigen::Vector2d q = Eigen::Vector2d::Zero();  ///< m, the controlled point (axle midpoint)
  Eigen::Vector2d p = Eigen::Vector2d::Zero();  ///< m/s
  double theta = 0.0;                           ///< rad
  bool active = true;                           ///< false once the robot has failed
};

/// What a robot is asked to do over one control step.
struct Command {
  Eigen::Vector2d u = Eigen::Vector2d::Zero();  ///< m/s^2, acceleration of the controlled point
  /// Virtual feed: the agent this robot tracks (position m, velocity m/s); u is then its
  /// acceleration q_d''. Measured feed: has_reference is false and u is applied directly.
  bool has_reference = false;
  Eigen::Vector2d q_d = Eigen::Vector2d::Zero();
  Eigen::Vector2d p_d = Eigen::Vector2d::Zero();
  /// Alignment (the plan's align_time): turn in place, at rest, toward the heading of `align_to`
  /// or its opposite, whichever is nearer (the robot may then drive backwards). `u` is ignored.
  bool align = false;
  Eigen::Vector2d align_to = Eigen::Vector2d::Zero();
};

/// A physical contact that began at `time` (recorded from the physics engine's manifolds).
struct Contact {
  double time = 0.0;  ///< s
  int robot = 0;
  enum class With { Robot, Obstacle };
  With with = With::Robot;
  int other = 0;  ///< robot id or obstacle index
};

class Plant {
 public:
  Plant() = default;
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;
  Plant(Plant&&) = delete;
  Plant& operator=(Plant&&) = delete;
  virtual ~Plant() = default;

  [[nodiscard]] virtual std::string_view name() const = 0;
  /// True for ideal agents (no bodies): nothing to track, no contacts to count.
  [[nodiscard]] virtual bool ideal() const { return false; }
  /// Adds robot `id` (ids are added in order 0, 1, 2, ...) at `pose`, at rest.
  virtual void add_robot(int id, const Pose2& pose) = 0;
  /// The robot's motors stop for good; it stays where it comes to rest, a body the others avoid.
  virtual void fail_robot(int id) = 0;
  /// Sense: one entry per robot added so far, by id.
  virtual void sense(std::vector<RobotState>& out) const = 0;
  /// Actuate and step: hold `commands` (one per robot, by id) for `dt` seconds.
  virtual void advance(const std::vector<Command>& commands, double dt) = 0;

  /// Radius (m) of the disc that holds the robot's footprint about its controlled point.
  [[nodiscard]] virtual double footprint_radius() const = 0;
  /// The robot's body (what the frames and the replay page draw); the point-mass model has the
  /// nominal small one.
  [[nodiscard]] virtual const RobotBody& body() const {
    static const RobotBody nominal = nominal_point_mass_body();
    return nominal;
  }
  /// Extra per-robot columns this model adds to trajectory.csv, and their values.
  [[nodiscard]] virtual std::vector<std::string> extra_columns() const { return {}; }
  virtual void extra_values(int /*id*/, std::vector<double>& /*out*/) const {}
  /// Contacts that began since the last call, oldest first.
  virtual void drain_contacts(std::vector<Contact>& /*out*/) {}

  /// A plant whose steps have phases to report (--profile) times them from now on.
  virtual void time_phases(bool /*on*/) {}
  /// The phases timed since time_phases(true), if this plant has any.
  [[nodiscard]] virtual std::optional<StepPhases> phases() const { return std::nullopt; }
  /// Threads that step this plant (1 unless it shares its work out).
  [[nodiscard]] virtual int threads() const { return 1; }
};

}  // namespace polyform
