#pragma once
// `polyform gains`: the gain rule (polyform/formation/gain_rule.hpp) on the command line.
#include <string>
#include <vector>

namespace polyform::cli {

/// The usage of `polyform gains` for `polyform --help` and `polyform gains --help`.
extern const char* const kGainsHelp;

/// Runs `polyform gains ARGS...` (args without the word "gains"); returns the exit code:
/// 0 a stable N-gon exists (law JSON on stdout), 2 bad arguments, 3 no stable N-gon of that
/// size for the law asked for (nothing on stdout; the reason on stderr).
int gains_command(const std::vector<std::string>& args);

}  // namespace polyform::cli
