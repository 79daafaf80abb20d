#pragma once
// The physics of a world: the one description, which the experiment holds as its `physics`
// section (experiment/fields.cpp reads and documents it) and from which the physics layer builds
// a world. The physics layer knows nothing of experiments, JSON or files.
#include <Eigen/Core>

#include <optional>

namespace polyform {

// The defaults are the fastest setting found within every bound of the converged reference
// (bench/fidelity.cpp, docs/physics.md "Fidelity"); full_model() is every option at its most
// detailed, from which that reference is refined.
struct WorldSpec {
  double rate_hz = 120.0;        ///< physics steps per second; a whole number per control step
  double gravity = 9.81;         ///< m/s^2
  double ground_friction = 1.0;  ///< Coulomb coefficient of the ground (and of obstacles)
  int solver_iterations = 10;
  /// Coulomb friction directions per contact: 2 (both tangent directions, isotropic: a rolling
  /// wheel holds sideways) or 1 (Bullet's default: only along each step's slip, so wheels creep
  /// sideways in a turn by an amount that grows with the physics step).
  int friction_directions = 2;
  /// Fraction of a joint's position error corrected per physics step (Bullet's ERP).
  double joint_erp = 0.3;
  /// Half-extents by which a moving body's broadphase box reaches ahead in its direction of
  /// motion: Bullet updates its tree and searches it for new pairs only when a body leaves its
  /// box, so a longer reach means fewer updates (btDbvtBroadphase::m_prediction; 0, Bullet's
  /// default: none).
  double aabb_prediction = 3.0;
  /// Robots' caster ball: a frictionless sphere of the chassis touching the ground, a collision
  /// contact (Contact), or the same frictionless point support as one constraint row on the flat
  /// ground (Support, caster_support.hpp: fewer rows per robot, no contact of its own).
  enum class Caster { Contact, Support };
  Caster caster = Caster::Support;
  /// How a sphere (a wheel; the caster ball as a contact) touches the ground: Bullet's persistent
  /// manifold of up to four points (Bullet: each step's point is added, and the points a rolling
  /// wheel has turned away from linger while within Bullet's breaking distance; about three per
  /// wheel at speed) or one point, each step's replacing the last and taking over its impulses
  /// (Single, ground_contact.hpp: a sphere on a plane touches it at one point; fewer solver rows).
  enum class GroundContact { Bullet, Single };
  GroundContact ground_contact = GroundContact::Single;
  /// Robots' sensed velocity and yaw rate: at the sampling instant, as the pose is (Instant: the
  /// last two steps' velocities extrapolated by half a step), or Bullet's as stored, those of
  /// the last physics step, half a step before the pose (Step: in a turn the velocity points
  /// omega h / 2 behind the path, under an acceleration a it is a h / 2 slow; the tracking then
  /// runs biases of order h). diff_drive_body.hpp.
  enum class VelocitySensing { Instant, Step };
  VelocitySensing velocity_sensing = VelocitySensing::Instant;
  /// Wheels' gyroscopic term: Bullet's implicit one (Bullet: its error at a wheel's spin rate
  /// drags its yaw, so a turn needs more differential torque than the model says, about 1 % at
  /// 120 Hz and 12 m/s, in proportion to the step) or none (None: the gyroscopic roll moment it
  /// models is under 0.2 % of a wheel's load here). diff_drive_body.hpp.
  enum class WheelGyroscopic { Bullet, None };
  WheelGyroscopic wheel_gyroscopic = WheelGyroscopic::None;

  /// Physics steps per control step of `dt` seconds: dt * rate_hz when it is a whole number >= 1
  /// (to 1e-6 relative, so dt = 0.016666667 s at 120 Hz is 2); the one check the experiment's
  /// validation and the Bullet plant both use.
  [[nodiscard]] std::optional<int> substeps(double dt) const;

  bool operator==(const WorldSpec&) const = default;

  /// Every modelling option at its most detailed (the caster a contact, Bullet's contact
  /// manifolds and gyroscopic term, Bullet's joint ERP 0.2, no box reach) at 240 Hz and 10
  /// iterations: the model the converged reference refines, and the tests' second setting.
  [[nodiscard]] static WorldSpec full_model();
};

}  // namespace polyform
