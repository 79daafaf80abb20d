#pragma once
// Initial robot poses from a placement spec: explicit, or uniform random in a box with a
// minimum spacing, reproducible from the seed on any platform (own RNG-to-real mapping).
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "polyform/experiment/experiment.hpp"

namespace polyform {

/// Throws ConfigError (path "/robots/placement") when the box cannot hold the robots.
std::vector<Pose2> place_robots(const RobotsSpec& robots, const GoalSpec& goal, const std::vector<Cylinder>& obstacles,
                                const std::string& file = {});

/// The first pair (i < j, smallest i, then smallest j) closer than `min_distance` or coincident:
/// the pair a scan of every pair would find first, in O(N).
std::optional<std::pair<std::size_t, std::size_t>> first_close_pair(const std::vector<Pose2>& poses,
                                                                    double min_distance);

}  // namespace polyform
