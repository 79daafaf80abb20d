#pragma once
// How far the robots' paths of two runs deviate: e.g. Bullet robots against the point-mass
// model on the same experiment. Reads two trajectory.csv files; rows are matched by (t, robot).
#include <nlohmann/json.hpp>

#include <filesystem>
#include <istream>
#include <map>
#include <string>
#include <utility>

namespace polyform {

/// A trajectory.csv's positions (x, y in m) keyed by (t in microseconds, robot id). Every cell
/// read must be a whole finite number (t within +-1e9 s, ids >= 0); anything else throws
/// std::runtime_error naming `name` and the row.
using TrajectoryPositions = std::map<std::pair<long long, int>, std::pair<double, double>>;
TrajectoryPositions parse_trajectory_positions(std::istream& in, const std::string& name);

/// Per-robot and overall RMS and maximum distance (m) between the runs' positions at the
/// sample times both have. Throws std::runtime_error on unreadable or malformed files.
nlohmann::json compare_trajectories(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace polyform
