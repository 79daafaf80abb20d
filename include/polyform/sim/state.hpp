#pragma once
// What changes as an experiment runs (the Model never does), as MuJoCo's mjData is: the time,
// the centre point and the goal, the robots as sensed, the events fired, and the moving parts
// that own state of their own: the plant (the bodies and each robot's controller), the ideal
// agents of the virtual feed, the law (a law may keep per-robot state), the commander's turns.
#include <Eigen/Core>

#include <memory>
#include <vector>

#include "polyform/experiment/experiment.hpp"
#include "polyform/formation/agents.hpp"
#include "polyform/formation/law.hpp"
#include "polyform/models/plant.hpp"
#include "polyform/sensing/perception.hpp"

namespace polyform {

class UnicyclePlant;

/// An event as it took effect: a join waits for its place to be clear, and the events after it
/// wait with it, so `t` may be later than the time it was set for.
struct FiredEvent {
  double t = 0.0;          ///< s, the time it took effect
  double scheduled = 0.0;  ///< s, the time it was set for (a fail asked for between steps: t)
  int robot = 0;           ///< the robot that failed or joined
  Event::Kind kind = Event::Kind::Fail;
};

/// Wall time of the steps' parts since timing was turned on, in seconds (all zero unless on).
struct PartTimes {
  double law = 0.0;        ///< the formation law, its inputs gathered and its u limited
  double plant = 0.0;      ///< the robots: their control and physics (Plant::advance)
  double reference = 0.0;  ///< the ideal agents the robots track (virtual feed)
  double rest = 0.0;       ///< commands, the centre point, events, sensing, checks
  long steps = 0;
};

struct State {
  long step = 0;                                   ///< control steps taken
  double t = 0.0;                                  ///< s
  CentreState centre;                              ///< the centre point (q_c, p_c)
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();  ///< q_g(t) (m)
  /// q_g(t) = goal_origin + goal velocity * t (m): the experiment's goal, or the last set_goal().
  Eigen::Vector2d goal_origin = Eigen::Vector2d::Zero();
  std::vector<RobotState> robots;  ///< as sensed, by id (robots that have joined)
  std::vector<RobotState> agents;  ///< what the law reads: = robots, or the virtual agents
  std::vector<Eigen::Vector2d> u;  ///< last law output, by robot id (zero if inactive)
  std::size_t next_event = 0;      ///< index into Experiment::events
  std::vector<FiredEvent> fired;   ///< the events that have taken effect, in order

  std::unique_ptr<Plant> plant;        ///< moves the robots
  std::unique_ptr<Plant> reference;    ///< the ideal agents the robots track (virtual feed only)
  UnicyclePlant* unicycles = nullptr;  ///< reference when plan.agents is "unicycle"
  std::unique_ptr<Law> law;            ///< the law the step computes (and the energy of the truth)
  /// With sensing other than ideal: what each robot perceives, and each robot's own law, which
  /// computes its command from its own view (by id; made when it first acts).
  std::unique_ptr<Perception> perception;
  std::vector<std::unique_ptr<Law>> robot_laws;
  std::unique_ptr<Law> law_prototype;  ///< a fresh law the robots' laws are copied from
  std::vector<char> turning;           ///< per robot: turning on the spot (the commander's)
  std::vector<Command> commands;       ///< per robot: the last step's command
  bool timing = false;                 ///< time the steps' parts into `times`
  PartTimes times;

  /// Scratch reused every step (no allocation in the loop once warm).
  struct Scratch {
    std::vector<Agent> law_agents;
    std::vector<int> law_ids;
    std::vector<Circle> circles;
    std::vector<Eigen::Vector2d> u_law;
    std::vector<Command> reference_commands;
    std::vector<Eigen::Vector2d> points;
    RobotView view;
    std::vector<Eigen::Vector2d> u_view;
  } scratch;
};

}  // namespace polyform
