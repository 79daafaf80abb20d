#pragma once
// How far the robots' paths of two runs deviate: e.g. Bullet robots against the point-mass
// model on the same experiment. Reads two trajectory.csv files; rows are matched by (t, robot).
#include <nlohmann/json.hpp>

#include <filesystem>

namespace polyform {

/// Per-robot and overall RMS and maximum distance (m) between the runs' positions at the
/// sample times both have. Throws std::runtime_error on unreadable or malformed files.
nlohmann::json compare_trajectories(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace polyform
