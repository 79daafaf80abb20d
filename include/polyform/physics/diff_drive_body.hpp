#pragma once
// One differential-drive robot in a BulletWorld: a box chassis carrying a frictionless caster
// ball, and two wheels on hinge constraints (sphere collision shapes, solid-cylinder inertia).
// The only actuation is a torque about each wheel axle with the opposite torque on the chassis,
// applied as an impulse before every physics step.
#include <Eigen/Core>

#include <memory>

#include "polyform/geometry/pose2.hpp"
#include "polyform/physics/robot_body.hpp"

class btCompoundShape;
class btRigidBody;
class btSphereShape;
class btBoxShape;

namespace polyform {

class BulletWorld;
class CasterSupport;
class WheelHinge;

/// The robot as read back from the physics engine.
struct DiffDriveState {
  Eigen::Vector2d q = Eigen::Vector2d::Zero();  ///< m, axle midpoint on the ground plane
  Eigen::Vector2d p = Eigen::Vector2d::Zero();  ///< m/s, its velocity (WorldSpec::VelocitySensing)
  double theta = 0.0;                           ///< rad, heading of the chassis x axis
  double v = 0.0;                               ///< m/s, p along the heading
  double omega = 0.0;                           ///< rad/s, yaw rate
  double wheel_left = 0.0;                      ///< rad/s, wheel spin relative to the chassis
  double wheel_right = 0.0;                     ///< rad/s
};

class DiffDriveBody {
 public:
  /// Adds the robot to `world` at `pose`, at rest, its wheels on the ground.
  DiffDriveBody(BulletWorld& world, const RobotBody& model, int id, const Pose2& pose);
  ~DiffDriveBody();
  DiffDriveBody(const DiffDriveBody&) = delete;
  DiffDriveBody& operator=(const DiffDriveBody&) = delete;

  /// Motor torques (N m, positive drives forward), held until changed; not clamped here.
  void set_wheel_torques(double left, double right);
  /// Motors off for good; from then on the holding brake acts on the wheels, and the robot may
  /// sleep (allow_sleep) for good.
  void engage_brake();
  /// While on, the robot falls asleep once at rest, as Bullet's bodies at rest do (each of its
  /// bodies below kSleepSpeed and kSleepTurnRate for 2 s), and then stays exactly where it
  /// stopped until another body's box reaches it; off (the default), it is awake and stays so.
  /// Standing, the solve of its hinges and wheel friction does not settle at the default physics
  /// and lets it wander (docs/physics.md, "Known limits").
  void allow_sleep(bool on);
  static constexpr double kSleepSpeed = 0.01;     ///< m/s
  static constexpr double kSleepTurnRate = 0.05;  ///< rad/s
  /// Applies this physics step's torque impulses (motor or brake); call before every step
  /// (it also records the velocities the sensing at the sampling instant extrapolates from).
  void apply_torques(double dt);

  [[nodiscard]] DiffDriveState state() const;
  [[nodiscard]] double torque_left() const { return tau_left_; }
  [[nodiscard]] double torque_right() const { return tau_right_; }
  /// m, largest distance between a hinge pivot as seen from the chassis and from its wheel.
  [[nodiscard]] double joint_error() const;
  /// m, height of the chassis centre of mass (to see it did not tip or sink).
  [[nodiscard]] double chassis_height() const;

  [[nodiscard]] const btRigidBody& chassis() const { return *chassis_; }

 private:
  /// The axle midpoint's velocity as Bullet stores it (the last step's chord), m/s.
  [[nodiscard]] Eigen::Vector2d axle_chord_velocity() const;

  BulletWorld& world_;
  double axle_to_com_ = 0.0;      // m, chassis centre of mass ahead of the axle midpoint
  double axle_below_com_ = 0.0;   // m, axle below the chassis centre of mass
  bool sense_at_instant_ = true;  // WorldSpec::VelocitySensing::Instant
  // The velocities Bullet stored before the last step (apply_torques records them), and the
  // world's step count then: state() extrapolates from them when exactly one step has passed.
  Eigen::Vector2d p_chord_before_ = Eigen::Vector2d::Zero();
  double omega_chord_before_ = 0.0;
  long chord_step_ = -2;
  double brake_torque_ = 0.0;
  double brake_gain_ = 0.0;  // N m s/rad
  double tau_left_ = 0.0;
  double tau_right_ = 0.0;
  bool braking_ = false;
  bool sleep_allowed_ = false;
  std::unique_ptr<btBoxShape> box_;
  std::unique_ptr<btSphereShape> caster_;
  std::unique_ptr<btCompoundShape> chassis_shape_;
  std::unique_ptr<btSphereShape> wheel_shape_;
  std::unique_ptr<btRigidBody> chassis_;
  std::unique_ptr<btRigidBody> wheel_left_;
  std::unique_ptr<btRigidBody> wheel_right_;
  std::unique_ptr<WheelHinge> hinge_left_;
  std::unique_ptr<WheelHinge> hinge_right_;
  std::unique_ptr<CasterSupport> caster_support_;  // physics.caster "support" only
};

}  // namespace polyform
