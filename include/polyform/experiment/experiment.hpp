#pragma once
// What an experiment is: immutable, validated once by load_experiment(). Every field has a
// default (the member initializer); its key, unit, range and meaning are described once, in
// the field walk of src/experiment/fields.cpp, which drives the reader, the writer and the docs.
#include <Eigen/Core>

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "polyform/formation/law_params.hpp"
#include "polyform/geometry/cylinder.hpp"
#include "polyform/geometry/pose2.hpp"
#include "polyform/physics/world_spec.hpp"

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

/// How the robots follow the plan (the bullet model only): what the formation law is fed and
/// the gains of the robots' tracking. In the file's `physics` section with the world's physics
/// (WorldSpec), which is all the bullet model's; it is the control's, not the world's.
struct TrackingSpec {
  /// How the formation law is fed: "measured" (closed loop on the robots' states) or
  /// "virtual" (ideal double-integrator agents that the robots track, Oriolo's DFL tracking).
  enum class Feed { Measured, Virtual };
  Feed feed = Feed::Virtual;
  double k_p = 4.0;  ///< 1/s^2, DFL tracking position gain (virtual feed)
  double k_d = 4.0;  ///< 1/s, DFL tracking velocity gain (virtual feed)

  bool operator==(const TrackingSpec&) const = default;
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

/// What each robot knows of the others (the sensing section; docs/sensing.md). "ideal", the
/// default, is every robot knowing every other's exact state at once, as the law was first run.
/// Every draw comes from `seed`, the observer, the target and the sensor's tick, so a run is the
/// same on any number of threads. Times are taken on the control steps' clock.
struct SensingSpec {
  /// How a robot perceives the others: exactly and at once (Ideal), or as a range-and-bearing
  /// sensor sees them (RangeBearing: in range and in view, with noise, misses, rate and latency).
  enum class Neighbours { Ideal, RangeBearing };
  Neighbours neighbours = Neighbours::Ideal;
  struct RangeBearing {
    double max_range = 0.0;                    ///< m; 0: the law's reach (r, or barrier_reach beyond it)
    double range_noise = 0.0;                  ///< m, 1 sigma
    double range_noise_fraction = 0.0;         ///< of the range, 1 sigma (added in quadrature)
    double bearing_noise = 0.0;                ///< rad, 1 sigma
    double detection_probability = 1.0;        ///< per neighbour and reading
    double field_of_view = 6.283185307179586;  ///< rad, centred on the heading
    double rate_hz = 0.0;                      ///< readings per second; 0: every control step
    double latency = 0.0;                      ///< s, from a reading to its use
    /// Each reading moved on by its age times the neighbour's known velocity (prediction).
    bool predict = false;

    bool operator==(const RangeBearing&) const = default;
  } range_bearing;
  /// The neighbours' velocities: exact at the reading's time (Ideal); broadcast by each robot
  /// and received with latency and loss (Communicated); or differenced from the readings
  /// (Differenced).
  enum class Velocities { Ideal, Communicated, Differenced };
  Velocities velocities = Velocities::Ideal;
  struct Communication {
    double rate_hz = 0.0;           ///< broadcasts per second; 0: every control step
    double latency = 0.0;           ///< s
    double loss_probability = 0.0;  ///< per message and receiver
    double range = 0.0;             ///< m; 0: unlimited

    bool operator==(const Communication&) const = default;
  } communication;
  int difference_readings = 3;  ///< Differenced: the readings the difference spans
  unsigned seed = 1;

  [[nodiscard]] bool ideal() const { return neighbours == Neighbours::Ideal && velocities == Velocities::Ideal; }
  bool operator==(const SensingSpec&) const = default;
};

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
  std::vector<Cylinder> obstacles;  ///< static vertical cylinders
  std::vector<Event> events;        ///< sorted by time
  SimSpec sim;
  WorldSpec physics;      ///< the bullet model's world
  TrackingSpec tracking;  ///< read from the file's `physics` section too
  PlanSpec plan;
  SensingSpec sensing;
  RenderSpec render;

  /// Robots that exist at some time: the initial ones plus one per Join event.
  [[nodiscard]] int total_robots() const;

  bool operator==(const Experiment&) const = default;
};

}  // namespace polyform
