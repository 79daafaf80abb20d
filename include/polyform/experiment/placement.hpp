#pragma once
// Initial robot poses from a placement spec: explicit, or uniform random in a box with a
// minimum spacing, reproducible from the seed on any platform (own RNG-to-real mapping).
#include <string>
#include <vector>

#include "polyform/experiment/experiment.hpp"

namespace polyform {

/// Throws ConfigError (path "/robots/placement") when the box cannot hold the robots.
std::vector<Pose2> place_robots(const RobotsSpec& robots, const GoalSpec& goal, const std::vector<Obstacle>& obstacles,
                                const std::string& file = {});

}  // namespace polyform
