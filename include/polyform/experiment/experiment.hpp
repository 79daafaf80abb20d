#pragma once
// What an experiment is: immutable, validated once by load_experiment(). Every field has a
// default (the member initializer); its key, unit, range and meaning are described once, in
// the field walk of src/experiment/fields.cpp, which drives the reader, the writer and the docs.
#include <Eigen/Core>

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "polyform/control/pose2.hpp"
#include "polyform/formation/law_params.hpp"

namespace polyform {

/// How the initial robots are placed.
struct Placement {
  enum class Kind { Random, Explicit };
  Kind kind = Kind::Random;
  // Random: uniform in the axis-aligned box centre +- half_extent, at least min_spacing apart.
  Eigen::Vector2d centre{-90.0, -90.0};     ///< m
  Eigen::Vector2d half_extent{10.0, 10.0};  ///< m
  unsigned seed = 1;                        ///< random placement and random headings
  enum class Heading { TowardGoal, Random, Fixed };
  Heading heading = Heading::TowardGoal;
  double heading_value = 0.0;  ///< rad, used when heading == Fixed
  // Explicit: one pose per robot.
  std::vector<Pose2> poses;

  bool operator==(const Placement&) const = default;
};

struct RobotsSpec {
  int count = 6;
  /// m, centre to centre: random placement keeps robots this far apart, and explicit or
  /// joining robots closer than this to another are rejected as overlapping.
  double min_spacing = 3.0;
  std::string model = "diff_drive";  ///< robot model file assets/robots/<model>.json (bullet model)
  Placement placement;
  /// The initial poses, resolved from `placement` by load_experiment (derived, not read).
  std::vector<Pose2> initial_poses;

  bool operator==(const RobotsSpec&) const = default;
};

/// The goal point q_g, p_g. A moving goal follows q_g(t) = position + velocity * t.
struct GoalSpec {
  Eigen::Vector2d position{80.0, 80.0};                ///< m
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< m/s

  bool operator==(const GoalSpec&) const = default;
};

/// Initial state of the centre point (q_c, p_c); the paper does not give it.
struct CentreSpec {
  enum class Init { Centroid, Goal, Explicit };
  Init init = Init::Centroid;                          ///< centroid of the initial robots, at rest
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, when init == Explicit
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< m/s, when init == Explicit

  bool operator==(const CentreSpec&) const = default;
};

/// A static vertical cylinder standing on the ground.
struct Obstacle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< m
  double radius = 5.0;                               ///< m
  double height = 3.0;                               ///< m

  bool operator==(const Obstacle&) const = default;
};

struct Event {
  enum class Kind { Fail, Join };
  Kind kind = Kind::Fail;
  double time = 0.0;  ///< s
  int robot = 0;      ///< Fail: the robot that stops. Join: the id it gets (count + k for the k-th join).
  /// Join: where it enters, at rest; a theta of infinity (none given) faces the goal once loaded.
  Pose2 pose{Eigen::Vector2d::Zero(), std::numeric_limits<double>::infinity()};

  bool operator==(const Event&) const = default;
};

/// Which model moves the robots.
enum class ModelKind { PointMass, Bullet };

struct SimSpec {
  ModelKind model = ModelKind::Bullet;
  double dt = 1.0 / 60.0;      ///< s, control step (and the point-mass integration step)
  double duration = 150.0;     ///< s
  double sample_period = 0.1;  ///< s, output rows

  bool operator==(const SimSpec&) const = default;
};

/// Physics options (used by the bullet model only).
struct PhysicsSpec {
  double rate_hz = 240.0;        ///< physics steps per second; must be a multiple of 1/dt
  double gravity = 9.81;         ///< m/s^2
  double ground_friction = 1.0;  ///< Coulomb coefficient of the ground
  int solver_iterations = 10;
  /// Coulomb friction directions per contact: 2 (both tangent directions, isotropic: a rolling
  /// wheel holds sideways) or 1 (Bullet's default: only along each step's slip, so wheels creep
  /// sideways in a turn by an amount that grows with the physics step).
  int friction_directions = 2;
  /// Fraction of a joint's position error corrected per physics step (Bullet's ERP).
  double joint_erp = 0.2;
  /// Half-extents by which a moving body's broadphase box reaches ahead in its direction of
  /// motion: Bullet updates its tree and searches it for new pairs only when a body leaves its
  /// box, so a longer reach means fewer updates (Bullet's m_prediction; 0, its default: none).
  double aabb_prediction = 0.0;
  /// The caster ball: "contact" (a frictionless sphere of the chassis touching the ground, a
  /// collision contact) or "support" (the same frictionless point support as one constraint
  /// row on the flat ground: fewer rows per robot, no contact of its own).
  enum class Caster { Contact, Support };
  Caster caster = Caster::Contact;
  /// How a sphere (a wheel; the caster ball as a contact) touches the ground: "bullet" (Bullet's
  /// persistent manifold of up to four points: each step's point is added, and the points a
  /// rolling wheel has turned away from linger while within Bullet's breaking distance; about
  /// three per wheel at speed) or "single" (one point, each step's replacing the last and taking
  /// over its impulses: a sphere on a plane touches it at one point; fewer solver rows).
  enum class GroundContact { Bullet, Single };
  GroundContact ground_contact = GroundContact::Bullet;
  /// The robots' sensed velocity: "instant" (at the sampling instant, as the pose is) or "step"
  /// (Bullet's velocity as stored: that of the last physics step, which in a turn points half a
  /// step's yaw, omega h / 2, behind the path; the tracking then runs a radial bias of order h).
  enum class VelocitySensing { Instant, Step };
  VelocitySensing velocity_sensing = VelocitySensing::Instant;
  /// The wheels' gyroscopic term: "bullet" (Bullet's implicit one, whose error at a wheel's
  /// spin rate drags its yaw: a turn then needs more differential torque than the model says,
  /// about 1 % at 120 Hz and 12 m/s, in proportion to the step) or "none" (wheels integrated
  /// without it; the gyroscopic roll moment it models is under 0.2 % of a wheel's load here).
  enum class WheelGyroscopic { Bullet, None };
  WheelGyroscopic wheel_gyroscopic = WheelGyroscopic::Bullet;
  /// How Bullet's constraint solve finds each simulation island's joints: "indexed" (an index
  /// built once per step; the default), "bullet" (Bullet's own scan, O(islands x joints), the
  /// same results more slowly) or "merged" (islands not split: one solver group, other results).
  enum class Islands { Indexed, Bullet, Merged };
  Islands islands = Islands::Indexed;
  /// How the constraint solver visits its rows: "interleaved" (rows of bodies that share nothing
  /// taken in turn, with AVX arithmetic where the processor has it; the default) or "bullet"
  /// (Bullet's order and scalar code): the same results bit for bit, "bullet" more slowly.
  enum class SolverRows { Interleaved, Bullet };
  SolverRows solver_rows = SolverRows::Interleaved;
  /// Threads that step the world (the caller and threads - 1 workers) for the parts of a step
  /// that are independent per item; any count gives the same results. Used from 256 bodies on,
  /// and only with islands "indexed" or "merged".
  int threads = 2;
  /// How the formation law is fed: "measured" (closed loop on the robots' states) or
  /// "virtual" (ideal double-integrator agents that the robots track, Oriolo's DFL tracking).
  enum class Feed { Measured, Virtual };
  Feed feed = Feed::Virtual;
  double k_p = 4.0;  ///< 1/s^2, DFL tracking position gain (virtual feed)
  double k_d = 4.0;  ///< 1/s, DFL tracking velocity gain (virtual feed)

  /// Physics steps per control step of `dt` seconds: dt * rate_hz when it is a whole number >= 1
  /// (to 1e-6 relative, so dt = 0.016666667 s at 240 Hz is 4); the one check `validate` and
  /// the Bullet plant both use.
  [[nodiscard]] std::optional<int> substeps(double dt) const;

  bool operator==(const PhysicsSpec&) const = default;
};

/// What the plan (the ideal agents and the centre point) may ask of the robots. The paper's
/// agents are unlimited double integrators; a physical robot is not, and a plan it cannot follow
/// loses its clearances in tracking. Every limit is optional (absent: unlimited, as printed).
struct PlanSpec {
  /// Agents: |u_i| <= max_acceleration (the law's output scaled down, direction kept). None
  /// (the default, null) is refused on the bullet model; Unlimited is the same plan asked for by
  /// name ("unlimited": the paper's unlimited agents on robots that cannot follow them).
  enum class AgentLimit { None, Unlimited, Value, Robot };
  AgentLimit agent_limit = AgentLimit::None;
  double max_acceleration = 0.0;  ///< m/s^2, when agent_limit == Value
  /// When agent_limit == Robot: this fraction of the robot model's acceleration cap, leaving
  /// the rest for the robots' tracking feedback.
  double robot_fraction = 0.6;
  /// s: the agents' limit grows linearly from 0 over the first ramp_time seconds, so robots
  /// that start at rest facing elsewhere can turn before the plan runs away from them.
  double ramp_time = 0.0;
  /// s: the plan holds still (agents and centre point at rest) for this long while the robots
  /// turn in place toward their agents' first command, which they could not follow sideways.
  double align_time = 0.0;
  /// m/s: agents' speed limit |p_i| <= max_speed (0: none); u_i is reduced so that one step
  /// never ends faster than this.
  double max_speed = 0.0;
  /// Centre point: |p_c'| <= centre_max_acceleration and |p_c| <= centre_max_speed (<= 0: none).
  double centre_max_acceleration = 0.0;  ///< m/s^2
  double centre_max_speed = 0.0;         ///< m/s
  /// The virtual feed's agents: Point, the paper's double integrators; Unicycle, agents that
  /// move as a differential-drive robot can (along their heading, turning at a bounded rate),
  /// so that the robots are not asked to move sideways or to reverse on the spot.
  enum class Agents { Point, Unicycle };
  Agents agents = Agents::Point;

  bool operator==(const PlanSpec&) const = default;
};

/// The plan a robot model can follow, in its own terms: unicycle agents at 0.6 of the model's
/// acceleration cap and 6 m/s, the centre point at 0.5 m/s^2 and 4 m/s, a 2 s wait while the
/// robots turn toward their first command (docs/formation.md, "A plan the robots can follow").
/// `polyform gains` and `polyform new` write it; configs/hexagon.json carries the same values.
[[nodiscard]] PlanSpec followable_plan();

/// Rendering options (the render section). The defaults keep the default run (150 s of the
/// hexagon) well under a minute and 50 MB here (README); 1280x720 at 30 fps with every PNG
/// took 6x the time and 1.26 GB.
struct RenderSpec {
  bool enabled = true;
  int width = 854;    ///< px (480p)
  int height = 480;   ///< px
  double fps = 15.0;  ///< frames per simulated second
  enum class Camera { Follow, Fixed, TopDown };
  Camera camera = Camera::Follow;
  bool png_frames = true;       ///< write frames/frame_NNNNNN.png
  double png_every = 1.0;       ///< s of simulated time between PNG frames; 0: every frame (the video has all)
  bool video = true;            ///< write video.mp4
  int png_compression = 1;      ///< zlib level 0..9
  bool figures = true;          ///< trajectories.png and plots.png
  double trail_seconds = 20.0;  ///< s of trail drawn behind each robot

  bool operator==(const RenderSpec&) const = default;
};

struct Experiment {
  std::string name = "hexagon";
  std::string description;
  RobotsSpec robots;
  LawParams law;
  GoalSpec goal;
  CentreSpec centre;
  std::vector<Obstacle> obstacles;
  std::vector<Event> events;  ///< sorted by time
  SimSpec sim;
  PhysicsSpec physics;
  PlanSpec plan;
  RenderSpec render;

  /// Robots that exist at some time: the initial ones plus one per Join event.
  [[nodiscard]] int total_robots() const;

  bool operator==(const Experiment&) const = default;
};

}  // namespace polyform
