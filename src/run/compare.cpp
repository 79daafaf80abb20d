#include "polyform/run/compare.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace polyform {
namespace {

// The whole cell as a finite double (std::stod would take "1.5abc" and "inf").
std::optional<double> finite_cell(const std::string& cell) {
  double v = 0.0;
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

TrajectoryPositions read_positions(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  return parse_trajectory_positions(in, file.string());
}

}  // namespace

TrajectoryPositions parse_trajectory_positions(std::istream& in, const std::string& name) {
  std::string line;
  std::getline(in, line);
  if (line.rfind("t,robot,x,y,", 0) != 0) throw std::runtime_error(name + " is not a polyform trajectory.csv");
  // Every row has the header's cells and ends with a newline: a row cut short (a file copied or
  // written only in part) is refused, not read as a shorter number.
  const auto cells = std::count(line.begin(), line.end(), ',');
  TrajectoryPositions out;
  long row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (in.eof() || std::count(line.begin(), line.end(), ',') != cells) {
      throw std::runtime_error(name + ":" + std::to_string(row) + ": a row cut short (expected " +
                               std::to_string(cells + 1) + " cells ending with a newline)");
    }
    std::istringstream s(line);
    std::string t, robot, x, y;
    if (!std::getline(s, t, ',') || !std::getline(s, robot, ',') || !std::getline(s, x, ',') ||
        !std::getline(s, y, ',')) {
      throw std::runtime_error(name + ":" + std::to_string(row) + ": expected t,robot,x,y,...");
    }
    const auto tv = finite_cell(t);
    const auto id = finite_cell(robot);
    const auto xv = finite_cell(x);
    const auto yv = finite_cell(y);
    if (!tv || !id || !xv || !yv || std::abs(*tv) > 1e9 || *id < 0 || *id > 1e9 || *id != std::floor(*id)) {
      throw std::runtime_error(name + ":" + std::to_string(row) + ": not a number (or out of range)");
    }
    out[{std::llround(*tv * 1e6), static_cast<int>(*id)}] = {*xv, *yv};
  }
  return out;
}

nlohmann::json compare_trajectories(const std::filesystem::path& a, const std::filesystem::path& b) {
  const auto pa = read_positions(a);
  const auto pb = read_positions(b);
  struct Acc {
    double sum2 = 0.0;
    double max = 0.0;
    double max_t = 0.0;
    long n = 0;
  };
  std::map<int, Acc> per_robot;
  Acc all;
  long only_a = 0;
  for (const auto& [key, xa] : pa) {
    const auto it = pb.find(key);
    if (it == pb.end()) {
      ++only_a;
      continue;
    }
    const double d = std::hypot(xa.first - it->second.first, xa.second - it->second.second);
    for (Acc* acc : {&per_robot[key.second], &all}) {
      acc->sum2 += d * d;
      ++acc->n;
      if (d > acc->max) {
        acc->max = d;
        acc->max_t = static_cast<double>(key.first) / 1e6;
      }
    }
  }
  if (all.n == 0) throw std::runtime_error("the two runs have no (t, robot) rows in common");
  nlohmann::json out;
  out["a"] = a.string();
  out["b"] = b.string();
  out["rows_compared"] = all.n;
  // Runs of different lengths or robot counts are compared over the rows they share; say so.
  out["rows_only_in_a"] = only_a;
  out["rows_only_in_b"] = static_cast<long>(pb.size()) - all.n;
  out["rms_m"] = std::sqrt(all.sum2 / static_cast<double>(all.n));
  out["max_m"] = all.max;
  out["max_time_s"] = all.max_t;
  out["robots"] = nlohmann::json::array();
  for (const auto& [id, acc] : per_robot) {
    out["robots"].push_back({{"robot", id},
                             {"rms_m", std::sqrt(acc.sum2 / static_cast<double>(acc.n))},
                             {"max_m", acc.max},
                             {"max_time_s", acc.max_t}});
  }
  return out;
}

}  // namespace polyform
