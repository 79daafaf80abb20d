#pragma once
// What changes as an experiment runs (the Experiment itself never does).
#include <Eigen/Core>

#include <vector>

#include "polyform/formation/agents.hpp"
#include "polyform/models/plant.hpp"

namespace polyform {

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
};

}  // namespace polyform
