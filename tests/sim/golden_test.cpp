// Golden hashes: the SHA-256 of trajectory.csv for one point-mass and one Bullet run of the
// default experiment, checked in (tests/golden/trajectory.sha256). Any change to what the
// simulation computes changes them. When a change is meant to alter results, regenerate with
//   POLYFORM_GOLDEN_UPDATE=1 ctest --test-dir build -R Golden
// and say in the commit why the results changed (docs/outputs.md, "Golden hashes").
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "support/bullet_version.hpp"
#include "support/scenario.hpp"
#include "support/shell.hpp"

namespace polyform {
namespace {

namespace fs = std::filesystem;

const fs::path kGoldenFile = testing::source_dir() / "tests" / "golden" / "trajectory.sha256";

std::map<std::string, std::string> read_golden() {
  std::map<std::string, std::string> out;
  std::ifstream in(kGoldenFile);
  std::string hash, name;
  while (in >> hash >> name) out[name] = hash;
  return out;
}

std::string sha256(const fs::path& file) {
  const auto r = testing::run_shell("sha256sum '" + file.string() + "'");
  return r.code == 0 ? r.output.substr(0, 64) : std::string("sha256sum failed");
}

void check(const std::string& name, const nlohmann::json& patch) {
  // A run that steps Bullet: the hash then holds Bullet's own arithmetic.
  const bool bullet = patch.at("sim").at("model") == "bullet";
  const auto dir = testing::temp_dir("golden-" + name);
  nlohmann::json doc = testing::scenario_doc("hexagon", patch);
  doc["render"] = {{"enabled", false}};
  (void)testing::run_doc(doc, dir / "run");
  const std::string actual = sha256(dir / "run" / "trajectory.csv");
  if (std::getenv("POLYFORM_GOLDEN_UPDATE") != nullptr) {
    auto golden = read_golden();
    golden[name] = actual;
    std::ofstream out(kGoldenFile);
    for (const auto& [n, h] : golden) out << h << "  " << n << '\n';
    GTEST_SKIP() << "updated " << kGoldenFile << ": " << name << " " << actual;
  }
  const auto golden = read_golden();
  ASSERT_TRUE(golden.count(name)) << name << " is not in " << kGoldenFile;
  EXPECT_EQ(actual, golden.at(name)) << "trajectory.csv of " << name
                                     << " changed; if that is meant, regenerate (see the top of this file)"
                                     << (bullet ? testing::bullet_note() : std::string());
}

TEST(Golden, PointMassHexagon) {
  check("hexagon-point-mass-60s", {{"sim", {{"model", "point-mass"}, {"duration", 60}}}});
}

TEST(Golden, BulletHexagon) { check("hexagon-bullet-10s", {{"sim", {{"model", "bullet"}, {"duration", 10}}}}); }

}  // namespace
}  // namespace polyform
