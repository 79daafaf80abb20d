#pragma once
// `polyform view`: argument parsing, messages and exit codes around polyform::view.
#include <string>
#include <vector>

namespace polyform::cli {

/// The usage of `polyform view` for `polyform --help` and `polyform view --help`.
extern const char* const kViewHelp;

/// Runs `polyform view ARGS...` (args without the word "view"); returns the exit code.
int view_command(const std::vector<std::string>& args);

}  // namespace polyform::cli
