// DIR/sweep.sbatch: a Slurm job array over a sweep's runs, and its submission with sbatch.
#include "polyform/sweep/slurm.hpp"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

namespace polyform::sweep {

namespace fs = std::filesystem;

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitFailure = 1;

// Characters an `#SBATCH` line or an output-file pattern would misread: sbatch splits its
// directives on whitespace, does not undo shell quoting reliably, and expands '%' and '\'.
void check_sbatch_path(const fs::path& path, const char* what) {
  const std::string text = path.string();
  if (text.empty() || !path.is_absolute()) {
    throw SlurmError(std::string(what) + " must be an absolute path, got '" + text + "'", kExitBadInput);
  }
  for (const char c : text) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '"' || c == '\'' || c == '\\' || c == '%') {
      throw SlurmError(std::string(what) + " '" + text + "' contains '" +
                           (c == '\n' ? std::string("\\n") : std::string(1, c)) +
                           "', which an sbatch file cannot carry: use a path without whitespace, quotes, '\\' or '%'",
                       kExitBadInput);
    }
  }
}

// Slurm job names: keep letters, digits, '.', '_', '-'.
std::string job_name(const fs::path& sweep_file) {
  std::string name = "polyform-";
  for (const char c : sweep_file.stem().string()) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
    name += ok ? c : '_';
  }
  return name;
}

void check_partition(const std::string& partition) {
  if (partition.empty()) throw SlurmError("--partition: expected a partition name, got ''", kExitBadInput);
  for (const char c : partition) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '-' || c == ',';
    if (!ok) {
      throw SlurmError("--partition: '" + partition + "' is not a partition name (letters, digits, '.', '_', '-', ',')",
                       kExitBadInput);
    }
  }
}

std::optional<fs::path> find_on_path(const std::string& program) {
  const char* path_env = std::getenv("PATH");
  std::stringstream dirs(path_env != nullptr ? path_env : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path candidate = (dir.empty() ? fs::path(".") : fs::path(dir)) / program;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

struct ProcessResult {
  int status = -1;  // exit code, or -1 when killed by a signal
  std::string out;
  std::string err;
};

// Runs `argv` (argv[0] an executable path) and captures its stdout and stderr.
ProcessResult run_process(const std::vector<std::string>& argv) {
  std::array<int, 2> out_pipe{};
  std::array<int, 2> err_pipe{};
  if (::pipe(out_pipe.data()) != 0) throw std::system_error(errno, std::generic_category(), "pipe");
  if (::pipe(err_pipe.data()) != 0) {
    ::close(out_pipe[0]);
    ::close(out_pipe[1]);
    throw std::system_error(errno, std::generic_category(), "pipe");
  }
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));  // NOLINT: execv's signature
  args.push_back(nullptr);

  const pid_t pid = ::fork();
  if (pid < 0) throw std::system_error(errno, std::generic_category(), "fork");
  if (pid == 0) {
    ::dup2(out_pipe[1], STDOUT_FILENO);
    ::dup2(err_pipe[1], STDERR_FILENO);
    ::close(out_pipe[0]);
    ::close(out_pipe[1]);
    ::close(err_pipe[0]);
    ::close(err_pipe[1]);
    ::execv(args[0], args.data());
    const std::string message = std::string("cannot run ") + args[0] + ": " + std::strerror(errno) + "\n";
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, message.data(), message.size());
    ::_exit(127);
  }
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);

  ProcessResult result;
  std::array<pollfd, 2> fds{pollfd{out_pipe[0], POLLIN, 0}, pollfd{err_pipe[0], POLLIN, 0}};
  std::array<std::string*, 2> sinks{&result.out, &result.err};
  int open_fds = 2;
  std::array<char, 4096> buffer{};
  while (open_fds > 0) {
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      const ssize_t n = ::read(fds[i].fd, buffer.data(), buffer.size());
      if (n > 0) {
        sinks[i]->append(buffer.data(), static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        ::close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
      }
    }
  }
  for (const pollfd& p : fds) {
    if (p.fd >= 0) ::close(p.fd);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return {};
  const auto end = s.find_last_not_of(" \t\r\n");
  return s.substr(begin, end - begin + 1);
}

void write_file(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw SlurmError("cannot write " + tmp.string(), kExitFailure);
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw SlurmError("cannot write " + path.string() + ": " + ec.message(), kExitFailure);
}

}  // namespace

std::size_t slurm_chunk(const SlurmOptions& options) {
  if (options.runs == 0) throw SlurmError("the sweep has no runs: nothing to submit", kExitBadInput);
  if (options.chunk) {
    const std::size_t chunk = *options.chunk;
    if (chunk == 0) throw SlurmError("--chunk: expected a number of runs per task >= 1, got 0", kExitBadInput);
    const std::size_t tasks = (options.runs + chunk - 1) / chunk;
    if (tasks > kSlurmMaxArrayTasks) {
      throw SlurmError("--chunk " + std::to_string(chunk) + " makes " + std::to_string(tasks) + " array tasks for " +
                           std::to_string(options.runs) + " runs; Slurm's default limit is " +
                           std::to_string(kSlurmMaxArrayTasks) + ": use --chunk " +
                           std::to_string((options.runs + kSlurmMaxArrayTasks - 1) / kSlurmMaxArrayTasks) + " or more",
                       kExitBadInput);
    }
    return chunk;
  }
  return (options.runs + kSlurmMaxArrayTasks - 1) / kSlurmMaxArrayTasks;  // 1 up to 1000 runs
}

std::size_t slurm_task_count(const SlurmOptions& options) {
  const std::size_t chunk = slurm_chunk(options);
  return (options.runs + chunk - 1) / chunk;
}

std::string sbatch_script(const SlurmOptions& options) {
  check_sbatch_path(options.polyform_binary, "the polyform program");
  check_sbatch_path(options.sweep_file, "the sweep file");
  check_sbatch_path(options.out_dir, "--out");
  if (options.partition) check_partition(*options.partition);
  const std::size_t chunk = slurm_chunk(options);
  const std::size_t tasks = slurm_task_count(options);
  const std::string dir = options.out_dir.lexically_normal().string();
  const std::string logs = (options.out_dir / "slurm").lexically_normal().string();
  const std::string sweep = options.sweep_file.lexically_normal().string();
  const std::string binary = options.polyform_binary.lexically_normal().string();

  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by `polyform sweep " << sweep << " --out " << dir << " --slurm`.\n"
    << "# " << options.runs << (options.runs == 1 ? " run" : " runs") << ", " << chunk << " per array task, " << tasks
    << (tasks == 1 ? " task" : " tasks") << ". Task I runs its share of the runs into " << dir << "/runs/;\n"
    << "# runs already complete there are skipped, so resubmitting this file finishes an interrupted sweep.\n"
    << "# Submit: sbatch " << dir << "/sweep.sbatch\n"
    << "# Then:   polyform sweep " << sweep << " --out " << dir << " --collect\n"
    << "#SBATCH --job-name=" << job_name(options.sweep_file) << "\n"
    << "#SBATCH --array=0-" << (tasks - 1) << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --chdir=" << dir << "\n"
    << "#SBATCH --output=" << logs << "/%A_%a.out\n"
    << "#SBATCH --error=" << logs << "/%A_%a.err\n";
  if (options.partition) s << "#SBATCH --partition=" << *options.partition << "\n";
  s << "set -euo pipefail\n"
    << "exec '" << binary << "' sweep '" << sweep << "' --out '" << dir << "' --task \"$SLURM_ARRAY_TASK_ID\" --of "
    << tasks << " --jobs 1\n";
  return s.str();
}

fs::path this_executable() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw SlurmError("cannot find the polyform program (/proc/self/exe): " + ec.message(), kExitFailure);
  return exe;
}

void require_sbatch(const fs::path& script) {
  if (!find_on_path("sbatch")) {
    throw SlurmError("sbatch not found on PATH: this is not a Slurm submit host. Use --no-submit to only write " +
                         script.string() + ", then run `sbatch` on it where Slurm is",
                     kExitBadInput);
  }
}

SlurmSubmission write_and_submit_sbatch(const SlurmOptions& options, bool submit) {
  SlurmSubmission result;
  const std::string text = sbatch_script(options);  // validates everything before touching DIR
  result.chunk = slurm_chunk(options);
  result.tasks = slurm_task_count(options);
  std::optional<fs::path> sbatch;
  if (submit) {
    require_sbatch(options.out_dir / "sweep.sbatch");
    sbatch = find_on_path("sbatch");
  }

  std::error_code ec;
  fs::create_directories(options.out_dir / "slurm", ec);
  if (ec) throw SlurmError("cannot create " + (options.out_dir / "slurm").string() + ": " + ec.message(), kExitFailure);
  result.script = options.out_dir / "sweep.sbatch";
  write_file(result.script, text);
  if (!submit) return result;

  const ProcessResult r = run_process({sbatch->string(), "--parsable", result.script.string()});
  const std::string out = trim(r.out);
  const std::string id = out.substr(0, out.find(';'));  // "<id>" or "<id>;<cluster>"
  const bool numeric = !id.empty() && id.find_first_not_of("0123456789") == std::string::npos;
  if (r.status != 0 || !numeric) {
    std::string message = "sbatch " + result.script.string() + " failed";
    message += r.status >= 0 ? " (exit " + std::to_string(r.status) + ")" : std::string(" (killed)");
    const std::string detail = trim(r.err.empty() ? r.out : r.err);
    if (!detail.empty()) message += ": " + detail;
    throw SlurmError(message, kExitFailure);
  }
  result.job_id = id;
  write_file(options.out_dir / "slurm" / "job_id", id + "\n");
  return result;
}

}  // namespace polyform::sweep
