#pragma once
// Shared by the physics-level tests: load a configs/ scenario with overrides, run it into a
// temporary folder, and read the outputs back.
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "polyform/json/json_reader.hpp"
#include "polyform/experiment/load.hpp"
#include "polyform/sim/run.hpp"

namespace polyform::testing {

inline std::filesystem::path source_dir() { return POLYFORM_SOURCE_DIR; }

/// configs/<name>.json with `patch` merged over it (RFC 7386 merge patch).
inline nlohmann::json scenario_doc(const std::string& name, const nlohmann::json& patch = nlohmann::json::object()) {
  nlohmann::json doc = read_json_file((source_dir() / "configs" / (name + ".json")).string());
  doc.merge_patch(patch);
  return doc;
}

/// A fresh, empty temporary folder for one test.
inline std::filesystem::path temp_dir(const std::string& label) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("polyform-test-" + label + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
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
