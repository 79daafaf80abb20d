#pragma once
// What the physics layer needs to build a world and its obstacles: its own small specs, built
// by the bullet plant from an experiment (the physics layer knows nothing of experiments).
#include <Eigen/Core>

namespace polyform {

struct WorldSpec {
  double rate_hz = 240.0;        ///< physics steps per second
  double gravity = 9.81;         ///< m/s^2
  double ground_friction = 1.0;  ///< Coulomb coefficient of the ground (and of obstacles)
  int solver_iterations = 10;
  /// Coulomb friction directions per contact: 2 (isotropic) or 1 (Bullet's default, along the slip only).
  int friction_directions = 2;
  double joint_erp = 0.2;  ///< fraction of a joint's position error corrected per step
  /// Half-extents by which a moving body's broadphase box reaches ahead in its direction of
  /// motion (Bullet's btDbvtBroadphase::m_prediction; 0 is Bullet's default, no reach).
  double aabb_prediction = 0.0;
  /// Robots' caster ball: a collision contact of the chassis (Contact) or a one-row support on
  /// the ground plane (Support, physics/caster_support.hpp).
  enum class Caster { Contact, Support };
  Caster caster = Caster::Contact;
  /// A sphere (wheel, caster ball) on the ground: Bullet's persistent manifold of up to four
  /// points (Bullet) or one point, each step's replacing the last (Single, ground_contact.hpp).
  enum class GroundContact { Bullet, Single };
  GroundContact ground_contact = GroundContact::Bullet;
  /// Robots' sensed velocity: at the sampling instant (Instant), or Bullet's velocity of the
  /// last step as stored (Step: half a step's yaw behind in a turn). diff_drive_body.hpp.
  enum class VelocitySensing { Instant, Step };
  VelocitySensing velocity_sensing = VelocitySensing::Instant;
  /// Wheels' gyroscopic term: Bullet's implicit one (Bullet) or none (None). diff_drive_body.hpp.
  enum class WheelGyroscopic { Bullet, None };
  WheelGyroscopic wheel_gyroscopic = WheelGyroscopic::Bullet;
  /// How the solve finds each simulation island's joints: an index built once per step
  /// (Indexed), Bullet's own O(islands x joints) scan with the same results (Bullet), or
  /// islands not split, one solver group (Merged: other results).
  enum class Islands { Indexed, Bullet, Merged };
  Islands islands = Islands::Indexed;
  /// How the solver visits its constraint rows: interleaved over bodies that share nothing,
  /// with AVX arithmetic where the processor has it (Interleaved, impulse_solver.hpp), or in
  /// Bullet's order with its scalar code (Bullet). The same results bit for bit.
  enum class SolverRows { Interleaved, Bullet };
  SolverRows solver_rows = SolverRows::Interleaved;
  /// Threads stepping the world (the caller and threads - 1 workers); any count, same results.
  int threads = 2;
};

/// A static vertical cylinder standing on the ground.
struct CylinderSpec {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< m
  double radius = 5.0;                               ///< m
  double height = 3.0;                               ///< m
};

}  // namespace polyform
