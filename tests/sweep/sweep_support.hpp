#pragma once
// Shared by the sweep tests: small point-mass sweeps, running the polyform binary, reading files.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/scenario.hpp"
#include "support/shell.hpp"

namespace polyform::testing {

struct CliResult {
  int code = -1;
  std::string output;  // stdout and stderr
};

/// Runs `polyform ARGS` in `cwd`, capturing its output and exit code.
inline CliResult polyform_cli(const std::string& args, const std::filesystem::path& cwd) {
  const ShellResult s = run_polyform(args, cwd);
  return {s.code, s.output};
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

/// A CI-sized sweep of configs/<config>.json on point masses: `seeds` seeds, a k_c1 axis.
inline nlohmann::json small_sweep(const std::string& config = "printed_hexagon", int seeds = 4,
                                  double duration = 20.0) {
  return {{"name", "small"},
          {"base", (source_dir() / "configs" / (config + ".json")).string()},
          {"overrides", {{"/sim/model", "point-mass"}, {"/sim/duration", duration}}},
          {"seeds", {{"from", 1}, {"to", seeds}}},
          {"axes", {{"/law/k_c1", {0.2302, 1.151}}}}};
}

}  // namespace polyform::testing
