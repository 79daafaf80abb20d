// A thousand Bullet robots end to end (configs/swarm_1000.json at the default 120 Hz, 3 s of its
// 30: the 2 s turn in place and 1 s of driving): two runs give the same bytes, and so does a run
// stepped on one thread instead of the default two.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/shell.hpp"

namespace polyform {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// metrics.json without the one field that is not simulated (the wall time).
nlohmann::json metrics(const fs::path& dir) {
  auto j = nlohmann::json::parse(read(dir / "metrics.json"));
  j.erase("wall_time_s");
  return j;
}

void expect_same_run(const fs::path& a, const fs::path& b) {
  for (const char* file : {"trajectory.csv", "timeseries.csv", "contacts.csv"}) {
    const auto x = read(a / file);
    EXPECT_FALSE(x.empty()) << file;
    EXPECT_TRUE(x == read(b / file)) << file << " differs between " << a << " and " << b;
  }
  EXPECT_EQ(metrics(a), metrics(b));
}

TEST(BulletSwarm, ThousandRobotsAreDeterministicOnAnyThreadCount) {
  const fs::path dir = fs::temp_directory_path() / ("polyform_swarm_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string config = std::string(POLYFORM_SOURCE_DIR) + "/configs/swarm_1000.json";
  const std::string common = " --no-render --duration 3 --out ";
  for (const auto& [args, out] : {std::pair{"'" + config + "'", "a"}, std::pair{"'" + config + "'", "b"},
                                  std::pair{"'" + config + "' --threads 1", "c"}}) {
    std::string command = "run ";
    command += args;
    command += common;
    command += out;
    const auto r = testing::run_polyform(command, dir);
    ASSERT_EQ(r.code, 0) << r.output;
  }
  const auto m = metrics(dir / "a");
  EXPECT_EQ(m.at("active_robots_final").get<int>(), 1000);
  expect_same_run(dir / "a", dir / "b");
  expect_same_run(dir / "a", dir / "c");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace polyform
