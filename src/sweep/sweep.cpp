#include "polyform/sweep/sweep.hpp"

#include "polyform/json/config_error.hpp"
#include "polyform/sweep/progress.hpp"
#include "polyform/sweep/summary.hpp"

namespace polyform::sweep {
namespace fs = std::filesystem;

namespace {

void count_share(const Sweep& sweep, const SweepDir& dir, const std::vector<std::size_t>& indices, SweepResult& r) {
  r.ok = r.failed = r.missing = 0;
  for (std::size_t i : indices) {
    const RunStatus s = r.records.empty() ? dir.read(sweep.runs.id(i)).status : r.records[i].status;
    r.ok += s == RunStatus::Ok ? 1 : 0;
    r.failed += s == RunStatus::Failed ? 1 : 0;
    r.missing += s == RunStatus::Missing ? 1 : 0;
  }
}

}  // namespace

fs::path default_out_dir(const Sweep& sweep) { return fs::path("renders") / "sweeps" / sweep.name; }

std::vector<std::size_t> share_of(const Sweep& sweep, const std::optional<Task>& task) {
  if (task) return share(sweep.runs.size(), task->index, task->of);
  return share(sweep.runs.size(), 0, 1);
}

void claim_out_dir(const Sweep& sweep, const fs::path& out) {
  const SweepDir dir(out);
  dir.check(sweep);
  dir.claim(sweep);
}

SweepResult run_sweep(const Sweep& sweep, const SweepOptions& options) {
  const SweepDir dir(options.out);
  claim_out_dir(sweep, options.out);
  // A whole sweep excludes every other process; tasks exclude only the same share.
  const auto busy = [&](const std::string& who) {
    return ConfigError("--out", "another polyform sweep process (" + who + ") is working in " + options.out.string());
  };
  const auto whole =
      FileLock::try_lock(options.out / "sweep.lock", options.task ? FileLock::Mode::Shared : FileLock::Mode::Exclusive);
  if (!whole) throw busy(options.task ? "a whole sweep" : "a sweep or a task");
  std::optional<FileLock> mine;
  if (options.task) {
    fs::create_directories(options.out / "locks");
    const std::string name =
        "task-" + std::to_string(options.task->index) + "-of-" + std::to_string(options.task->of) + ".lock";
    auto lock = FileLock::try_lock(options.out / "locks" / name, FileLock::Mode::Exclusive);
    if (!lock) throw busy("the same task");
    mine.emplace(std::move(*lock));
  }
  dir.check(sweep);  // again, now that no other sweep can claim the folder

  SweepResult result;
  const std::vector<std::size_t> indices = share_of(sweep, options.task);
  result.total = indices.size();
  std::vector<std::size_t> todo;
  for (std::size_t i : indices) {
    const std::string id = sweep.runs.id(i);
    if (dir.read(id).status != RunStatus::Missing) {
      fs::remove_all(dir.staging_dir(id));  // a stale staging folder beside a complete run
      continue;
    }
    dir.clear(id);  // an interrupted attempt's staging folder or incomplete folder
    todo.push_back(i);
  }
  result.skipped = indices.size() - todo.size();
  result.ran = todo.size();

  ProgressLine progress(result.total, result.skipped, options.progress);
  std::size_t done = result.skipped;
  std::size_t failed = 0;
  for (std::size_t i : indices) {
    if (dir.read(sweep.runs.id(i)).status == RunStatus::Failed) ++failed;
  }
  if (!todo.empty()) progress.update(done, failed, 0);
  const unsigned jobs = options.jobs > 0 ? options.jobs : available_cpus();
  run_pool(
      sweep, dir, todo, jobs,
      [&](const Outcome& o) {
        if (o.kind == Outcome::Kind::Error) {
          result.errors.push_back(o);
        } else {
          ++done;
        }
        if (o.kind == Outcome::Kind::Failed) ++failed;
        progress.update(done, failed, result.errors.size());
      },
      options.stop);
  progress.finish();
  if (options.stop != nullptr) result.stopped_by = options.stop->load();

  if (!options.task) {
    result.records = write_summary(sweep, dir).runs;
    result.summary_written = true;
  }
  count_share(sweep, dir, indices, result);
  return result;
}

SweepResult collect_sweep(const Sweep& sweep, const fs::path& out) {
  const SweepDir dir(out);
  if (!fs::exists(out / "sweep.json")) {
    throw ConfigError("--out", out.string() + " holds no sweep (no sweep.json): nothing to collect");
  }
  dir.check(sweep);
  SweepResult result;
  result.total = sweep.runs.size();
  result.records = write_summary(sweep, dir).runs;
  result.summary_written = true;
  count_share(sweep, dir, share_of(sweep, std::nullopt), result);
  return result;
}

}  // namespace polyform::sweep
