#pragma once
// Shared by the physics-level tests: load a configs/ scenario with overrides, run it into a
// temporary folder, and read the outputs back.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "polyform/experiment/load.hpp"
#include "polyform/json/json_reader.hpp"
#include "polyform/run/run.hpp"

namespace polyform::testing {

inline std::filesystem::path source_dir() { return POLYFORM_SOURCE_DIR; }

/// configs/<name>.json with `patch` merged over it (RFC 7386 merge patch).
inline nlohmann::json scenario_doc(const std::string& name, const nlohmann::json& patch = nlohmann::json::object()) {
  nlohmann::json doc = read_json_file((source_dir() / "configs" / (name + ".json")).string());
  doc.merge_patch(patch);
  return doc;
}

/// The folders temp_dir made in this test program: removed when it ends with every test passed,
/// so that runs of the suite do not fill the disk (a sweep test leaves some 100 MB); a failed
/// test's folders stay for a look, and POLYFORM_KEEP_TEST_DIRS=1 keeps them all.
class TempDirs {
 public:
  static TempDirs& instance() {
    static TempDirs dirs;  // made after gtest's UnitTest (in a test), so gone before it
    return dirs;
  }
  void add(const std::filesystem::path& dir) { dirs_.push_back(dir); }
  TempDirs(const TempDirs&) = delete;
  TempDirs& operator=(const TempDirs&) = delete;
  ~TempDirs() {
    if (std::getenv("POLYFORM_KEEP_TEST_DIRS") != nullptr || !::testing::UnitTest::GetInstance()->Passed()) return;
    for (const auto& dir : dirs_) {
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
    }
  }

 private:
  TempDirs() = default;
  std::vector<std::filesystem::path> dirs_;
};

/// A fresh, empty temporary folder for one test.
inline std::filesystem::path temp_dir(const std::string& label) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("polyform-test-" + label + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  TempDirs::instance().add(dir);
  return dir;
}

/// Runs `doc` with outputs in `out`; returns metrics.json.
inline nlohmann::json run_doc(const nlohmann::json& doc, const std::filesystem::path& out) {
  const Experiment e = load_experiment(doc);
  RunOptions options;
  options.out_dir = out;
  return run_experiment(e, options);
}

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace polyform::testing
