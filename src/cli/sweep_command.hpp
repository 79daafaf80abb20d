#pragma once
// `polyform sweep`: argument parsing, messages and exit codes around polyform::sweep.
#include <string>
#include <vector>

namespace polyform::cli {

/// The options of `polyform sweep` for `polyform --help`.
extern const char* const kSweepHelp;

/// Runs `polyform sweep ARGS...` (args without the word "sweep"); returns the exit code.
int sweep_command(const std::vector<std::string>& args);

}  // namespace polyform::cli
