#include "polyform/run/output_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "polyform/run/output_error.hpp"
#include "polyform/run/output_file.hpp"

namespace polyform {
namespace fs = std::filesystem;

namespace {

bool is_output_folder(const fs::path& dir) {
  return fs::exists(dir / "config.resolved.json") || fs::exists(dir / "metrics.json");
}

// What a run writes into its folder: anything else in a previous run's folder is the user's.
bool written_by_a_run(const std::string& name) {
  static const std::set<std::string> kNames = {
      "config.resolved.json", "metrics.json",     "timeseries.csv", "trajectory.csv", "contacts.csv",
      "trajectories.png",     "plots.png",        "video.mp4",      "ffmpeg.log",     "frames",
      "failed.json",          "interrupted.json", "failure.json",   "agents.csv",     "view.html",
      "events.csv",           "profile.json"};
  return kNames.contains(name) || name.starts_with(".polyform");
}

// A folder we may replace: absent, empty, or one of our own outputs.
bool replaceable(const fs::path& dir) {
  const fs::file_status st = fs::symlink_status(dir);
  if (!fs::exists(st)) return true;
  if (!fs::is_directory(st)) return false;
  return fs::is_empty(dir) || is_output_folder(dir);
}

bool is_within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty()) continue;  // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

fs::path with_suffix(const fs::path& p, const std::string& suffix) {
  fs::path out = p;
  out += suffix;
  return out;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::optional<double> marker_time(const fs::path& marker, nlohmann::json& j) {
  if (!fs::exists(marker)) return std::nullopt;
  j = nlohmann::json::parse(read_text(marker), nullptr, false);
  if (!j.is_object() || !j.contains("sim_time_s") || !j["sim_time_s"].is_number()) return std::nullopt;
  return j["sim_time_s"].get<double>();
}

std::string at_time(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, " at t = %.1f s", t);
  return buf;
}

// What a stale staging folder was left by, for the notice.
std::string stale_reason(const fs::path& staging) {
  nlohmann::json j;
  if (const auto t = marker_time(staging / kInterruptedFile, j)) {
    return "left by a run interrupted by " + j.value("signal", std::string("a signal")) + at_time(*t);
  }
  if (const auto t = marker_time(staging / kFailedFile, j)) return "left by a run that failed" + at_time(*t);
  if (fs::exists(staging / kCompleteFile)) return "left complete by a run that could not put it in place";
  return "left by a run that stopped before finishing (killed or crashed)";
}

// Linux's NAME_MAX and PATH_MAX, and the longest suffix a run adds (".replaced-" and a pid).
constexpr std::size_t kMaxName = 255;
constexpr std::size_t kMaxPath = 4095;
constexpr std::size_t kLongestSuffix = 24;

int open_lock(const fs::path& path, int flags) { return ::open(path.c_str(), flags | O_RDWR | O_CLOEXEC, 0644); }

}  // namespace

fs::path normalise_out_dir(const fs::path& out) {
  if (out.empty()) throw OutputError("output folder: expected a folder name, got an empty one");
  fs::path p = fs::absolute(out).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();  // "t2/" is "t2"
  if (p == p.root_path()) throw OutputError("output folder " + out.string() + ": cannot replace the root folder");
  // The folder is staged beside itself as NAME.partial and swapped through NAME.replaced-PID:
  // those names must fit the file system's limits too (checked here, before anything is made).
  for (const fs::path& part : p.relative_path()) {
    const std::size_t limit = part == p.filename() ? kMaxName - kLongestSuffix : kMaxName;
    if (part.string().size() > limit) {
      throw OutputError("output folder " + out.string() + ": the name \"" + part.string().substr(0, 40) + "...\" is " +
                        std::to_string(part.string().size()) + " bytes, longer than the " + std::to_string(limit) +
                        " a folder name may have here (with the suffixes a run adds)");
    }
  }
  if (p.string().size() + kLongestSuffix > kMaxPath) {
    throw OutputError("output folder " + out.string().substr(0, 60) + "...: the path is " +
                      std::to_string(p.string().size()) + " bytes, longer than the " +
                      std::to_string(kMaxPath - kLongestSuffix) + " a path may have here");
  }
  std::error_code ec;
  const fs::path cwd = fs::weakly_canonical(fs::current_path(), ec);
  const fs::path real = fs::weakly_canonical(p, ec);
  if (!ec && is_within(cwd, real)) {
    throw OutputError("output folder " + out.string() +
                      " is the current folder or contains it: a run replaces its output folder as a whole; "
                      "run from another folder or choose another --out");
  }
  return p;
}

OutputDir::OutputDir(const fs::path& out, const Notice& notice)
    : target_(normalise_out_dir(out)), staging_(with_suffix(target_, ".partial")) {
  const std::string shown = out.string();
  if (!replaceable(target_)) {
    throw OutputError("output folder " + shown +
                      " exists and is not a polyform output folder (no config.resolved.json); "
                      "choose another with --out");
  }
  if (fs::is_directory(fs::symlink_status(target_))) {
    // A run replaces its folder as a whole: files put there since (an analysis, notes) would go.
    std::string theirs;
    int count = 0;
    for (const auto& entry : fs::directory_iterator(target_)) {
      const std::string name = entry.path().filename().string();
      if (written_by_a_run(name)) continue;
      if (++count <= 5) theirs += (theirs.empty() ? "" : ", ") + name;
    }
    if (count > 0) {
      throw OutputError("output folder " + shown + " holds " + std::to_string(count) +
                        " file(s) a run did not write (" + theirs + (count > 5 ? ", ..." : "") +
                        "): a run replaces its folder as a whole; move them out or choose another --out");
    }
  }
  std::error_code ec;
  fs::create_directories(target_.parent_path(), ec);
  if (ec) throw OutputError("cannot create the folder " + target_.parent_path().string() + ": " + ec.message());
  finish_broken_swap(notice);

  for (int attempt = 0; attempt < 3; ++attempt) {
    const fs::file_status st = fs::symlink_status(staging_);
    if (fs::exists(st)) {
      const std::string what = staging_.string();
      if (!fs::is_directory(st)) {
        throw OutputError(what + " exists and is not a folder polyform made; move it away or choose another --out");
      }
      const fs::path lock = staging_ / kStagingLockFile;
      if (fs::exists(lock)) {
        const int fd = open_lock(lock, 0);
        if (fd < 0) throw OutputError("cannot open " + lock.string() + ": " + std::strerror(errno));
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
          const std::string pid = read_text(lock);
          ::close(fd);
          std::string message = "another polyform run";
          if (!pid.empty()) message += " (pid " + pid + ")";
          message += " is writing ";
          message += shown;
          message += " now (";
          message += what;
          message += " is locked); wait for it to finish or choose another --out";
          throw OutputError(message);
        }
        // We hold the stale folder's lock: move it aside first, so that no other run can
        // mistake a fresh staging folder for it.
        const std::string reason = stale_reason(staging_);
        const fs::path trash = with_suffix(staging_, ".stale-" + std::to_string(::getpid()));
        fs::rename(staging_, trash, ec);
        ::close(fd);
        if (ec) throw OutputError("cannot remove the stale " + what + ": " + ec.message());
        fs::remove_all(trash, ec);
        if (notice) notice("removed " + what + ", " + reason);  // NOLINT(performance-inefficient-string-concatenation)
      } else if (fs::is_empty(staging_) || is_output_folder(staging_)) {
        fs::remove_all(staging_, ec);  // empty, or an old complete run swapped out by a commit
        if (ec) throw OutputError("cannot remove " + what + ": " + ec.message());
      } else {
        throw OutputError(what + " exists and was not made by polyform (it has no " + kStagingLockFile +
                          "); polyform writes a run there before putting it in place: move it away or choose "
                          "another --out");
      }
    }
    // Build the staging folder privately, locked, then move it into place in one rename: a
    // second run sees either nothing or a locked folder.
    const fs::path mine = with_suffix(staging_, ".new-" + std::to_string(::getpid()) + "-" + std::to_string(attempt));
    fs::remove_all(mine, ec);
    if (!fs::create_directory(mine, ec) || ec) {
      throw OutputError("cannot create the output folder " + mine.string() + ": " +
                        (ec ? ec.message() : std::string("it exists")));
    }
    const int fd = open_lock(mine / kStagingLockFile, O_CREAT | O_EXCL);
    if (fd < 0 || ::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      if (fd >= 0) ::close(fd);
      fs::remove_all(mine, ec);
      throw OutputError("cannot lock " + (mine / kStagingLockFile).string() + ": " + std::strerror(err));
    }
    const std::string pid = std::to_string(::getpid());
    if (::write(fd, pid.data(), pid.size()) != static_cast<ssize_t>(pid.size())) {
      // The pid is only for the message of a refused second run; the lock is what counts.
    }
    if (::rename(mine.c_str(), staging_.c_str()) == 0) {
      lock_fd_ = fd;
      return;
    }
    ::close(fd);
    fs::remove_all(mine, ec);  // another run took the name first: look again
  }
  throw OutputError("cannot claim " + staging_.string() + ": another run keeps taking it");
}

OutputDir::~OutputDir() {
  if (!keep_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
  release_lock();
}

void OutputDir::release_lock() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
  lock_fd_ = -1;
}

void OutputDir::finish_broken_swap(const Notice& notice) {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(target_))) return;
  const std::string prefix = target_.filename().string() + ".replaced-";
  std::vector<fs::path> replaced;
  for (const auto& entry : fs::directory_iterator(target_.parent_path(), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(prefix) && entry.is_directory(ec) && is_output_folder(entry.path()))
      replaced.push_back(entry.path());
  }
  if (replaced.empty()) return;
  // A staging folder locked now belongs to a run still swapping: leave it to that run.
  const fs::path lock = staging_ / kStagingLockFile;
  if (fs::exists(lock)) {
    const int fd = open_lock(lock, 0);
    if (fd >= 0 && ::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd);
      return;
    }
    if (fd >= 0) ::close(fd);
  }
  if (fs::exists(staging_ / kCompleteFile)) {
    fs::rename(staging_, target_, ec);
    if (ec) throw OutputError("cannot put the complete run " + staging_.string() + " in place: " + ec.message());
    fs::remove(target_ / kCompleteFile, ec);
    fs::remove(target_ / kStagingLockFile, ec);
    for (const fs::path& p : replaced) fs::remove_all(p, ec);
    if (notice) notice("put in place the complete run a killed run left in " + staging_.string());
  } else {
    fs::rename(replaced.front(), target_, ec);
    if (ec) throw OutputError("cannot put the earlier run " + replaced.front().string() + " back: " + ec.message());
    if (notice) notice("put back the earlier run a killed run had moved to " + replaced.front().string());
  }
  sync_folder(target_.parent_path());
}

SwapCalls& swap_calls() {
  static SwapCalls calls{
      [](const char* from, const char* to) { return ::renameat2(AT_FDCWD, from, AT_FDCWD, to, RENAME_EXCHANGE); },
      [](const char* from, const char* to) { return ::rename(from, to); }};
  return calls;
}

namespace {
// swap_calls().rename, with std::filesystem's error reporting.
void swap_rename(const fs::path& from, const fs::path& to, std::error_code& ec) {
  ec.clear();
  if (swap_calls().rename(from.c_str(), to.c_str()) != 0) ec.assign(errno, std::generic_category());
}
}  // namespace

void OutputDir::commit() {
  // Until the new run is in place, a failure keeps it in staging and leaves the earlier run at
  // DIR: the error says where each is.
  auto kept_in_staging = [&](const std::string& what, const std::string& reason) {
    keep_ = true;
    release_lock();
    std::string message = what;
    message += " (";
    message += reason;
    message += "); the new run is complete in ";
    message += staging_.string();
    if (fs::exists(fs::symlink_status(target_))) {
      message += ", the earlier run unchanged in ";
      message += target_.string();
    }
    return std::runtime_error(message);
  };
  try {
    sync_folder(staging_);
  } catch (const std::exception& e) {
    throw kept_in_staging("cannot sync the new run", e.what());
  }
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target_))) {
    swap_rename(staging_, target_, ec);
    if (ec) throw kept_in_staging("cannot move the new run into " + target_.string(), ec.message());
  } else if (swap_calls().exchange(staging_.c_str(), target_.c_str()) == 0) {
    fs::remove_all(staging_, ec);  // now the earlier run; a crash here leaves it, and the next run removes it
  } else {
    // No atomic exchange on this file system (NFS and others): mark the new run complete, move
    // the earlier one aside, then the new one in. Killed between the two, the next run of this
    // folder finishes the swap (finish_broken_swap); failing between them, the earlier run goes
    // back and the new one stays in staging.
    try {
      write_file(staging_ / kCompleteFile, "");
    } catch (const std::exception& e) {
      throw kept_in_staging("cannot mark the new run complete", e.what());
    }
    const fs::path old = with_suffix(target_, ".replaced-" + std::to_string(::getpid()));
    keep_ = true;  // from here on the new run is never deleted
    swap_rename(target_, old, ec);
    if (ec) {
      throw std::runtime_error("cannot move the earlier run " + target_.string() + " aside (" + ec.message() +
                               "); the new run is complete in " + staging_.string());
    }
    swap_rename(staging_, target_, ec);
    if (ec) {
      std::error_code back;
      swap_rename(old, target_, back);
      throw std::runtime_error("cannot move the new run into " + target_.string() + " (" + ec.message() + "); " +
                               (back ? "the earlier run is in " + old.string() : "the earlier run is back in place") +
                               ", the new run complete in " + staging_.string());
    }
    fs::remove(target_ / kCompleteFile, ec);
    fs::remove_all(old, ec);
  }
  keep_ = true;
  fs::remove(target_ / kStagingLockFile, ec);
  release_lock();
  try {
    sync_folder(target_.parent_path());
  } catch (const std::exception& e) {
    throw std::runtime_error("the new run is in " + target_.string() + ", but its folder could not be synced (" +
                             e.what() + "): it may not survive a power cut");
  }
}

void OutputDir::keep(const char* marker, const std::string& json_text) {
  write_file(staging_ / marker, json_text);
  keep_ = true;
  release_lock();
}

}  // namespace polyform
