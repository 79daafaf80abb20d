// The modules' dependency arrows (src/CMakeLists.txt), checked on the includes: each module
// includes only the modules its row allows, the pure ones (the law, the controller, the plain
// descriptions, the metrics) no library but Eigen, and what must stay free of Bullet (the
// experiment, the step's and the run layer's headers, the renderer, the viewer, the Python
// module) reaches none of Bullet's headers, even through others.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Module -> the modules it may include. Everything below a module in this table; nothing above.
const std::map<std::string, std::set<std::string>>& allowed() {
  static const std::map<std::string, std::set<std::string>> table{
      {"geometry", {}},
      {"formation", {}},
      {"control", {}},
      {"json", {}},
      {"metrics", {}},
      {"physics", {"geometry"}},
      {"render", {"geometry"}},
      {"experiment", {"geometry", "formation", "json", "physics"}},
      {"models", {"geometry", "formation", "control", "json", "physics", "experiment"}},
      {"sensing", {"geometry", "formation", "control", "json", "physics", "experiment", "models"}},
      {"sim", {"geometry", "formation", "control", "json", "metrics", "physics", "experiment", "models", "sensing"}},
      {"run",
       {"geometry", "formation", "control", "json", "metrics", "physics", "experiment", "models", "sensing", "sim",
        "render"}},
      {"sweep",
       {"geometry", "formation", "control", "json", "metrics", "physics", "experiment", "models", "sensing", "sim",
        "render", "run"}},
      {"view",
       {"geometry", "formation", "control", "json", "metrics", "physics", "experiment", "models", "sensing", "sim",
        "render", "run"}},
      {"cli",
       {"geometry", "formation", "control", "json", "metrics", "physics", "experiment", "models", "sensing", "sim",
        "render", "run", "sweep", "view"}},
      {"python",
       {"geometry", "formation", "control", "json", "metrics", "physics", "experiment", "models", "sensing", "sim",
        "run"}},
  };
  return table;
}

const std::set<std::string> kPure{"geometry", "formation", "control", "metrics"};
const std::set<std::string> kNoBullet{"geometry", "formation",  "control", "json",  "metrics",
                                      "render",   "experiment", "view",    "python"};
// Modules whose headers (not their sources) must not reach Bullet: what includes them needs
// none of it.
const std::set<std::string> kHeadersWithoutBullet{"sensing", "sim", "run"};

const fs::path kRoot(POLYFORM_SOURCE_DIR);

struct Include {
  std::string target;  // "polyform/x/y.hpp" or the <...> name
  bool angle = false;
};

// The target of an `#include "..."` or `#include <...>` line, or nothing. (Parsed by hand:
// GCC 12's <regex> trips -Wmaybe-uninitialized under the sanitizers' -O2.)
std::optional<Include> parse_include(const std::string& line) {
  std::size_t i = line.find_first_not_of(" \t");
  if (i == std::string::npos || line[i] != '#') return std::nullopt;
  i = line.find_first_not_of(" \t", i + 1);
  if (i == std::string::npos || line.compare(i, 7, "include") != 0) return std::nullopt;
  i = line.find_first_not_of(" \t", i + 7);
  if (i == std::string::npos || (line[i] != '"' && line[i] != '<')) return std::nullopt;
  const char close = line[i] == '"' ? '"' : '>';
  const std::size_t end = line.find(close, i + 1);
  if (end == std::string::npos) return std::nullopt;
  return Include{line.substr(i + 1, end - i - 1), close == '>'};
}

std::vector<Include> includes_of(const fs::path& file) {
  std::vector<Include> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (auto inc = parse_include(line)) out.push_back(*inc);
  }
  return out;
}

// A standard library header: lower-case letters and underscores only (<vector>, <string_view>).
bool is_standard(const std::string& name) {
  return !name.empty() &&
         std::all_of(name.begin(), name.end(), [](char c) { return (c >= 'a' && c <= 'z') || c == '_'; });
}

// "polyform/<module>/..." -> module, or "" for another include.
std::string module_of(const std::string& target) {
  if (!target.starts_with("polyform/")) return "";
  const auto slash = target.find('/', 9);
  return slash == std::string::npos ? "" : target.substr(9, slash - 9);
}

bool is_bullet(const std::string& angle_target) {
  return angle_target.starts_with("bt") || angle_target.starts_with("Bullet") ||
         angle_target.starts_with("LinearMath/");
}

// The module's own files: src/<m>/ and include/polyform/<m>/ (python/ for the Python module).
std::vector<fs::path> files_of(const std::string& module, bool headers_only = false) {
  std::vector<fs::path> dirs;
  if (module == "python") {
    dirs.push_back(kRoot / "python");
  } else {
    dirs.push_back(kRoot / "include/polyform" / module);
    if (!headers_only) dirs.push_back(kRoot / "src" / module);
  }
  std::vector<fs::path> out;
  for (const auto& dir : dirs) {
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      const auto ext = e.path().extension();
      if (ext == ".cpp" || ext == ".hpp") out.push_back(e.path());
    }
  }
  return out;
}

// A Bullet header reached from `file` through the project's headers, as the chain that reaches
// it, or "" if none.
std::string bullet_chain(const fs::path& file, std::set<std::string>& seen) {
  for (const Include& inc : includes_of(file)) {
    if (inc.angle) {
      if (is_bullet(inc.target)) return "<" + inc.target + ">";
      continue;
    }
    if (module_of(inc.target).empty() || !seen.insert(inc.target).second) continue;
    const std::string chain = bullet_chain(kRoot / "include" / inc.target, seen);
    if (!chain.empty()) return inc.target + " -> " + chain;
  }
  return "";
}

TEST(Layering, EverySourceFolderIsAModuleOfTheTable) {
  for (const auto& e : fs::directory_iterator(kRoot / "src")) {
    if (!e.is_directory()) continue;
    EXPECT_TRUE(allowed().contains(e.path().filename().string()))
        << e.path() << " is not in the layering table: add its row";
  }
  for (const auto& e : fs::directory_iterator(kRoot / "include/polyform")) {
    EXPECT_TRUE(allowed().contains(e.path().filename().string())) << e.path() << " is not in the layering table";
  }
}

TEST(Layering, TheTableRunsOneWay) {
  // No module may reach itself through the arrows: the layers form no cycle.
  for (const auto& [module, deps] : allowed()) {
    std::set<std::string> reached;
    std::vector<std::string> todo(deps.begin(), deps.end());
    while (!todo.empty()) {
      const std::string m = todo.back();
      todo.pop_back();
      if (!reached.insert(m).second) continue;
      ASSERT_TRUE(allowed().contains(m)) << module << " allows unknown module " << m;
      for (const auto& d : allowed().at(m)) todo.push_back(d);
    }
    EXPECT_FALSE(reached.contains(module)) << module << " reaches itself";
  }
}

TEST(Layering, EachModuleIncludesOnlyTheModulesBelowIt) {
  int files = 0;
  for (const auto& [module, deps] : allowed()) {
    for (const fs::path& file : files_of(module)) {
      ++files;
      for (const Include& inc : includes_of(file)) {
        if (inc.angle) continue;
        const std::string m = module_of(inc.target);
        if (m.empty() || m == module) continue;
        EXPECT_TRUE(deps.contains(m)) << file << " (" << module << ") includes " << inc.target
                                      << ": an arrow the layering does not have";
      }
    }
  }
  EXPECT_GT(files, 200);
}

TEST(Layering, TheLawTheControllerAndTheDescriptionsArePureMath) {
  // Only the standard library and Eigen: no physics engine, no JSON, no OpenGL, no files' formats.
  for (const auto& module : kPure) {
    for (const fs::path& file : files_of(module)) {
      for (const Include& inc : includes_of(file)) {
        if (!inc.angle) continue;
        EXPECT_TRUE(is_standard(inc.target) || inc.target.starts_with("Eigen/"))
            << file << " includes <" << inc.target << ">";
      }
    }
  }
}

TEST(Layering, ThePhysicsKnowsNoFileFormat) {
  // The experiment holds the world's spec and the models layer reads the robot model file.
  for (const fs::path& file : files_of("physics")) {
    for (const Include& inc : includes_of(file)) {
      EXPECT_FALSE(inc.angle && inc.target.starts_with("nlohmann/")) << file << " includes <" << inc.target << ">";
    }
  }
}

TEST(Layering, WhatMustNotSeeBulletReachesNoneOfItsHeaders) {
  auto check = [](const std::string& module, bool headers_only) {
    for (const fs::path& file : files_of(module, headers_only)) {
      std::set<std::string> seen;
      const std::string chain = bullet_chain(file, seen);
      EXPECT_TRUE(chain.empty()) << file << " reaches Bullet: " << chain;
    }
  };
  for (const auto& module : kNoBullet) check(module, false);
  for (const auto& module : kHeadersWithoutBullet) check(module, true);
}

TEST(Layering, TheCheckSeesBulletWhereItIs) {
  // The check itself can fail: the Bullet plant's header does reach Bullet.
  std::set<std::string> seen;
  EXPECT_FALSE(bullet_chain(kRoot / "include/polyform/models/bullet_plant.hpp", seen).empty());
}

}  // namespace
