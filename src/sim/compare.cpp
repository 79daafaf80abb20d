#include "polyform/sim/compare.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace polyform {
namespace {

using Key = std::pair<long, int>;  // (t in microseconds, robot)

std::map<Key, std::pair<double, double>> read_positions(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::string line;
  std::getline(in, line);
  if (line.rfind("t,robot,x,y,", 0) != 0) throw std::runtime_error(file.string() + " is not a polyform trajectory.csv");
  std::map<Key, std::pair<double, double>> out;
  long row = 1;
  while (std::getline(in, line)) {
    ++row;
    std::istringstream s(line);
    std::string t, robot, x, y;
    if (!std::getline(s, t, ',') || !std::getline(s, robot, ',') || !std::getline(s, x, ',') ||
        !std::getline(s, y, ',')) {
      throw std::runtime_error(file.string() + ":" + std::to_string(row) + ": expected t,robot,x,y,...");
    }
    try {
      out[{std::lround(std::stod(t) * 1e6), std::stoi(robot)}] = {std::stod(x), std::stod(y)};
    } catch (const std::exception&) {
      throw std::runtime_error(file.string() + ":" + std::to_string(row) + ": not a number");
    }
  }
  return out;
}

}  // namespace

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
  for (const auto& [key, xa] : pa) {
    const auto it = pb.find(key);
    if (it == pb.end()) continue;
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
