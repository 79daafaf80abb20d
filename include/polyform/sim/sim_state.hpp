#pragma once
// What changes as an experiment runs (the Experiment itself never does).
#include <Eigen/Core>

#include <vector>

#include "polyform/experiment/experiment.hpp"
#include "polyform/formation/agents.hpp"
#include "polyform/models/plant.hpp"

namespace polyform {

/// An event as it took effect: a join waits for its place to be clear, and the events after it
/// wait with it, so `t` may be later than the time it was set for.
struct FiredEvent {
  double t = 0.0;          ///< s, the time it took effect
  double scheduled = 0.0;  ///< s, the time it was set for (a fail asked for between steps: t)
  int robot = 0;           ///< the robot that failed or joined
  Event::Kind kind = Event::Kind::Fail;
};

struct SimState {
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
};

}  // namespace polyform
