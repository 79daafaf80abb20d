#pragma once
// `polyform new`: a whole experiment for a regular N-gon, written from the polygon design that
// `polyform gains` prints (law, followable plan), so that what a user runs is the safe thing.
#include <string>
#include <vector>

namespace polyform::cli {

/// The usage of `polyform new` for `polyform --help` and `polyform new --help`.
extern const char* const kNewHelp;

/// Runs `polyform new ARGS...` (args without the word "new"); returns the exit code: 0 written,
/// 2 bad arguments (or an experiment that would not validate, or an existing --out file), 3 no
/// stable N-gon of that size.
int new_command(const std::vector<std::string>& args);

}  // namespace polyform::cli
