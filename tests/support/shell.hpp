#pragma once
// Running a shell command from a test (the polyform binary, sbatch, ...): its exit code and what
// it printed on stdout (and on stderr when the command redirects it there).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace polyform::testing {

struct ShellResult {
  int code = -1;       ///< exit code; -1 when it did not exit normally
  std::string output;  ///< what it wrote on stdout
};

inline ShellResult run_shell(const std::string& command) {
  ShellResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// `polyform ARGS` run in `cwd`, stdout and stderr together.
inline ShellResult run_polyform(const std::string& args, const std::filesystem::path& cwd) {
  return run_shell("cd '" + cwd.string() + "' && '" + std::string(POLYFORM_BINARY) + "' " + args + " 2>&1");
}

}  // namespace polyform::testing
