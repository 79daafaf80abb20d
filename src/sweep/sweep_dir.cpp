#include "polyform/sweep/sweep_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "polyform/json/config_error.hpp"
#include "polyform/run/output_dir.hpp"
#include "polyform/run/recorder.hpp"

namespace polyform::sweep {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kIdentityFile = "sweep.json";
constexpr int kFormat = 1;

// The document at `path` if it is there and parses as an object; nullopt otherwise (absent,
// truncated, being written by nobody: all mean "not complete").
std::optional<json> read_object(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  json j = json::parse(s.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  return j;
}

std::string identity_text(const Sweep& sweep) {
  json axes = json::array();
  for (const auto& a : sweep.axes) axes.push_back({{"column", a.column}, {"pointer", a.pointer}, {"values", a.values}});
  const json j = {{"format", kFormat},         {"name", sweep.name}, {"hash", sweep.hash},
                  {"runs", sweep.runs.size()}, {"axes", axes},       {"file", sweep.file}};
  return j.dump(2) + "\n";
}

std::optional<double> number_or_null(const json& j, const char* key) {
  if (j.contains(key) && j[key].is_number()) return j[key].get<double>();
  return std::nullopt;
}

}  // namespace

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::Ok: return "ok";
    case RunStatus::Failed: return "failed";
    case RunStatus::Missing: return "missing";
  }
  return "missing";
}

fs::path SweepDir::run_dir(const std::string& id) const { return root_ / "runs" / id; }

fs::path SweepDir::staging_dir(const std::string& id) const { return root_ / "runs" / (id + ".partial"); }

void SweepDir::check(const Sweep& sweep) const {
  if (!fs::exists(root_)) return;
  if (!fs::is_directory(root_)) throw ConfigError("--out", root_.string() + " exists and is not a folder");
  const fs::path identity = root_ / kIdentityFile;
  if (!fs::exists(identity)) {
    if (fs::is_empty(root_)) return;
    throw ConfigError("--out", root_.string() + " exists and is not a sweep's output folder (no " + kIdentityFile +
                                   "); choose another with --out");
  }
  const auto j = read_object(identity);
  if (!j || !j->contains("hash") || !(*j)["hash"].is_string()) {
    throw ConfigError("--out", (identity).string() + " is not a sweep identity file; choose another --out");
  }
  const std::string theirs = (*j)["hash"].get<std::string>();
  if (theirs != sweep.hash) {
    std::string what = "sweep";
    if (j->contains("name") && (*j)["name"].is_string()) what = "sweep \"" + (*j)["name"].get<std::string>() + "\"";
    throw ConfigError(
        "--out", root_.string() + " holds the results of another " + what + " (hash " + theirs + "; this sweep's is " +
                     sweep.hash +
                     "): the sweep file, its base experiment or polyform's defaults changed. Choose another --out, or "
                     "delete the "
                     "folder to start again");
  }
}

void SweepDir::claim(const Sweep& sweep) const {
  fs::create_directories(root_ / "runs");
  if (!fs::exists(root_ / kIdentityFile)) write_file_atomic(root_ / kIdentityFile, identity_text(sweep));
}

RunRecord SweepDir::read(const std::string& id) const {
  RunRecord r;
  const fs::path dir = run_dir(id);
  // A run's metrics.json always has its step count and simulated time, and text only where a
  // run writes text: otherwise (`{}`, a file of someone else's, "formation_time_s": "soon") the
  // run is not complete, and is redone; nothing of it reaches summary.csv.
  auto m = read_object(dir / "metrics.json");
  if (m && !(m->contains("steps") && (*m)["steps"].is_number() && m->contains("sim_time_s") &&
             (*m)["sim_time_s"].is_number())) {
    m.reset();
  }
  if (m) {
    for (const auto& [key, value] : m->items()) {
      if ((value.is_string() && !is_text_metric(key)) || value.is_object() || value.is_array()) {
        m.reset();
        break;
      }
    }
  }
  if (m) {
    r.status = RunStatus::Ok;
    r.wall_time_s = number_or_null(*m, "wall_time_s");
    r.metrics = std::move(*m);
    return r;
  }
  if (auto f = read_object(dir / "failure.json"); f && f->contains("message") && (*f)["message"].is_string()) {
    r.status = RunStatus::Failed;
    r.message = (*f)["message"].get<std::string>();
    r.wall_time_s = number_or_null(*f, "wall_time_s");
  }
  return r;
}

void SweepDir::clear(const std::string& id) const {
  fs::remove_all(staging_dir(id));
  const fs::path dir = run_dir(id);
  if (fs::exists(dir) && read(id).status == RunStatus::Missing) fs::remove_all(dir);
}

void SweepDir::record_failure(const std::string& id, const std::string& message, double wall_time_s) const {
  const fs::path staging = staging_dir(id);
  fs::create_directories(staging);
  const json j = {{"status", "failed"}, {"message", message}, {"wall_time_s", wall_time_s}};
  {
    std::ofstream out(staging / "failure.json", std::ios::binary);
    out << j.dump(2) << '\n';
    out.close();
    if (!out) throw std::runtime_error("cannot write " + (staging / "failure.json").string());
  }
  fs::remove(staging / kStagingLockFile);  // the run's staging folder becomes a finished run folder
  fs::remove_all(run_dir(id));
  fs::rename(staging, run_dir(id));
}

std::optional<FileLock> FileLock::try_lock(const fs::path& path, Mode mode) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot open " + path.string() + ": " + std::strerror(errno));
  if (::flock(fd, (mode == Mode::Shared ? LOCK_SH : LOCK_EX) | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd);
    if (err == EWOULDBLOCK) return std::nullopt;
    throw std::runtime_error("cannot lock " + path.string() + ": " + std::strerror(err));
  }
  return FileLock(fd);
}

FileLock::FileLock(FileLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

FileLock::~FileLock() {
  if (fd_ >= 0) ::close(fd_);
}

void write_file_atomic(const fs::path& path, const std::string& content) {
  write_file_atomic(path, [&](std::ostream& out) { out << content; });
}

void write_file_atomic(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  const fs::path tmp = path.string() + ".tmp-" + host + "-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    write(out);
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error("cannot write " + tmp.string());
    }
  }
  fs::rename(tmp, path);
}

}  // namespace polyform::sweep
