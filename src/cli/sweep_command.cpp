#include "sweep_command.hpp"

#include <unistd.h>

#include <csignal>

#include <iostream>
#include <optional>
#include <stdexcept>
#include <utility>

#include "arguments.hpp"
#include "polyform/json/config_error.hpp"
#include "polyform/sweep/slurm.hpp"
#include "polyform/sweep/summary.hpp"
#include "polyform/sweep/sweep.hpp"
#include "stop_signals.hpp"

namespace polyform::cli {
namespace fs = std::filesystem;
using namespace polyform::sweep;

const char* const kSweepHelp = R"(Options for sweep (docs/sweeps.md):
  --out DIR         the sweep's folder (default: renders/sweeps/<sweep name>);
                    runs in DIR/runs/<id>/, summary in DIR/summary.{csv,md,json}
  --jobs N          worker processes (default: the CPUs this process may use)
  --task I --of M   run only the runs whose index % M == I (0 <= I < M), no summary
  --collect         run nothing: build the summary from the runs complete in DIR
                    and list the missing ones
  --quiet           no progress and no table on the terminal
  --slurm           run nothing here: write DIR/sweep.sbatch, a Slurm job array whose
                    task I runs --task I --of M, and submit it with sbatch (prints the
                    job id, saved in DIR/slurm/job_id); then --collect when it is done
  --chunk K         with --slurm: runs per array task, M = ceil(runs / K) (default 1)
  --partition P     with --slurm: #SBATCH --partition=P
  --no-submit       with --slurm: only write DIR/sweep.sbatch
  Rerunning the same command resumes: complete runs are kept, the others redone.
  Sweep exit codes: 0 every run ok or a recorded failure; 1 some run could not finish
  (rerun to redo it); 2 bad input or DIR holds another sweep; 3 --collect: runs missing.
)";

namespace {

struct SweepArgs {
  std::string file;
  std::optional<std::string> out;
  std::optional<long long> jobs;
  std::optional<long long> task;
  std::optional<long long> of;
  bool collect = false;
  bool quiet = false;
  bool slurm = false;
  std::optional<long long> chunk;
  std::optional<std::string> partition;
  bool no_submit = false;
};

long long parse_count(const std::string& flag, const std::string& text, long long lo) {
  if (const auto v = whole_integer(text); v && *v >= lo) return *v;
  throw UsageError(flag + " expects an integer >= " + std::to_string(lo) + ", got \"" + text + "\"");
}

SweepArgs parse(const std::vector<std::string>& argv) {
  SweepArgs a;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& s = argv[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= argv.size()) throw UsageError(s + " expects a value");
      return argv[++i];
    };
    if (s == "--out") {
      a.out = value();
    } else if (s == "--jobs") {
      a.jobs = parse_count(s, value(), 1);
    } else if (s == "--task") {
      a.task = parse_count(s, value(), 0);
    } else if (s == "--of") {
      a.of = parse_count(s, value(), 1);
    } else if (s == "--collect") {
      a.collect = true;
    } else if (s == "--quiet") {
      a.quiet = true;
    } else if (s == "--slurm") {
      a.slurm = true;
    } else if (s == "--chunk") {
      a.chunk = parse_count(s, value(), 1);
    } else if (s == "--partition") {
      a.partition = value();
    } else if (s == "--no-submit") {
      a.no_submit = true;
    } else if (!s.empty() && s[0] == '-') {
      throw UsageError("unknown option " + s + " for sweep; see polyform --help");
    } else if (a.file.empty()) {
      a.file = s;
    } else {
      throw UsageError("more than one SWEEP file given (" + a.file + ", " + s + ")");
    }
  }
  if (a.file.empty()) throw UsageError("sweep expects a SWEEP file: polyform sweep SWEEP.json [options]");
  if (a.task.has_value() != a.of.has_value()) throw UsageError("--task I and --of M go together");
  if (a.task && *a.task >= *a.of) {
    throw UsageError("--task expects 0 <= I < M (--of), got --task " + std::to_string(*a.task) + " --of " +
                     std::to_string(*a.of));
  }
  if (a.collect && a.task) throw UsageError("--collect builds the whole summary: it takes no --task");
  for (const auto& [given, flag] :
       {std::pair{a.chunk.has_value(), "--chunk"}, std::pair{a.partition.has_value(), "--partition"},
        std::pair{a.no_submit, "--no-submit"}}) {
    if (given && !a.slurm) throw UsageError(std::string(flag) + " goes with --slurm");
  }
  for (const auto& [given, flag] : {std::pair{a.collect, "--collect"}, std::pair{a.task.has_value(), "--task"},
                                    std::pair{a.jobs.has_value(), "--jobs"}}) {
    if (given && a.slurm) {
      throw UsageError(std::string("--slurm runs nothing here: it takes no ") + flag +
                       " (each array task runs its share with --jobs 1; --collect after the job)");
    }
  }
  return a;
}

void print_ids(std::ostream& out, const Sweep& sweep, const std::vector<RunDigest>& records, RunStatus status) {
  std::size_t shown = 0;
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (records[i].status != status) continue;
    if (status == RunStatus::Failed && shown < 20) {
      const std::string values = sweep.axes.empty() ? "" : " (" + sweep.describe(sweep.runs[i]) + ")";
      out << "  " << sweep.runs.id(i) << values << ": " << records[i].message << "\n";
    } else if (status == RunStatus::Missing && shown < 40) {
      out << (shown == 0 ? "  " : " ") << sweep.runs.id(i);
    }
    ++shown;
  }
  if (status == RunStatus::Failed && shown > 20) out << "  ... and " << shown - 20 << " more (summary.md)\n";
  if (status == RunStatus::Missing && shown > 0) out << (shown > 40 ? " ..." : "") << "\n";
}

void report(const Sweep& sweep, const fs::path& out, const SweepResult& r, const SweepArgs& a) {
  if (a.quiet) return;
  std::cout << "sweep " << sweep.name << " in " << out.string() << ": ";
  if (a.task) std::cout << "task " << *a.task << " of " << *a.of << ", ";
  std::cout << r.total << " runs: " << r.ok << " ok, " << r.failed << " failed, " << r.missing << " missing";
  if (!a.collect) std::cout << " (" << r.ran << " run now, " << r.skipped << " already complete)";
  std::cout << "\n";
  if (r.summary_written) {
    if (r.failed > 0) {
      std::cout << "failed runs:\n";
      print_ids(std::cout, sweep, r.records, RunStatus::Failed);
    }
    if (r.missing > 0) {
      std::cout << "missing runs (" << r.missing << "):\n";
      print_ids(std::cout, sweep, r.records, RunStatus::Missing);
    }
    std::cout << "\n" << summary_table(sweep, r.records) << "\n";
    std::cout << "wrote " << (out / "summary.csv").string() << ", summary.md, summary.json, timings.csv\n";
  }
}

// --slurm: claim DIR (so that the array's tasks find this sweep's sweep.json), write
// DIR/sweep.sbatch and submit it.
int submit_to_slurm(const Sweep& sweep, const fs::path& out, const SweepArgs& a) {
  const SweepDir dir(fs::absolute(out));
  dir.check(sweep);
  std::size_t complete = 0;
  if (fs::exists(dir.root())) {
    for (std::size_t i = 0; i < sweep.runs.size(); ++i) {
      complete += dir.read(sweep.runs.id(i)).status != RunStatus::Missing ? 1U : 0U;
    }
  }
  SlurmOptions o;
  o.polyform_binary = this_executable();
  o.sweep_file = fs::absolute(a.file);
  o.out_dir = dir.root();
  o.runs = sweep.runs.size();
  if (a.chunk) o.chunk = static_cast<std::size_t>(*a.chunk);
  o.partition = a.partition;
  const std::string collect = "polyform sweep " + a.file + " --out " + out.string() + " --collect";
  if (complete == sweep.runs.size() && !a.no_submit) {
    if (!a.quiet) {
      std::cout << "all " << complete << " runs are complete in " << out.string() << ": nothing to submit; " << collect
                << " builds the summary\n";
    }
    return kExitOk;
  }
  (void)sbatch_script(o);  // bad --chunk or paths, or no sbatch: exit 2 before DIR is touched
  if (!a.no_submit) require_sbatch(dir.root() / "sweep.sbatch");
  dir.claim(sweep);
  const SlurmSubmission s = write_and_submit_sbatch(o, !a.no_submit);
  if (a.quiet) {
    if (s.job_id) std::cout << *s.job_id << "\n";
    return kExitOk;
  }
  std::cout << "sweep " << sweep.name << ": " << sweep.runs.size() << " runs in " << s.tasks << " Slurm array task"
            << (s.tasks == 1 ? "" : "s") << " of up to " << s.chunk << (s.chunk == 1 ? " run" : " runs");
  if (complete > 0) std::cout << " (" << complete << " already complete: skipped by the tasks)";
  std::cout << "\nwrote " << s.script.string() << "\n";
  if (s.job_id) {
    std::cout << "submitted job " << *s.job_id << " (saved in " << (dir.root() / "slurm" / "job_id").string()
              << "); task logs in " << (dir.root() / "slurm").string() << "/\n";
  } else {
    std::cout << "not submitted (--no-submit): sbatch " << s.script.string() << "\n";
  }
  std::cout << "when it has finished: " << collect << "\n";
  return kExitOk;
}

int execute(const SweepArgs& a) {
  const Sweep sweep = load_sweep_file(a.file);
  const fs::path out = a.out ? fs::path(*a.out) : default_out_dir(sweep);
  if (a.slurm) return submit_to_slurm(sweep, out, a);
  SweepResult r;
  if (a.collect) {
    r = collect_sweep(sweep, out);
  } else {
    SweepOptions options;
    options.out = out;
    options.jobs = a.jobs ? static_cast<unsigned>(*a.jobs) : 0U;
    if (a.task) options.task = Task{static_cast<std::size_t>(*a.task), static_cast<std::size_t>(*a.of)};
    options.progress = !a.quiet && isatty(STDERR_FILENO) != 0;
    options.stop = &stop_signal();
    catch_stop_signals(Interrupted::Return);
    r = run_sweep(sweep, options);
  }
  report(sweep, out, r, a);
  if (r.stopped_by != 0) {
    std::cerr << "polyform: sweep stopped by " << (r.stopped_by == SIGINT ? "SIGINT" : "SIGTERM") << ": "
              << r.ok + r.failed << " of " << r.total << " runs complete; rerun the same command to run the other "
              << r.missing << "\n";
    return 128 + r.stopped_by;
  }
  for (const auto& e : r.errors) {
    std::cerr << "polyform: run " << sweep.runs.id(e.index) << " did not finish: " << e.message << "\n";
  }
  if (!r.errors.empty()) {
    std::cerr << "polyform: " << r.errors.size() << " run(s) did not finish; rerun the same command to redo them\n";
    return kExitFailure;
  }
  if (a.collect && r.missing > 0) return kExitMissing;
  return kExitOk;
}

}  // namespace

int sweep_command(const std::vector<std::string>& args) {
  try {
    return execute(parse(args));
  } catch (const UsageError& e) {
    std::cerr << "polyform: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const SlurmError& e) {
    std::cerr << "polyform: " << (e.exit_code() == kExitBadInput ? "bad input: " : "error: ") << e.what() << '\n';
    return e.exit_code();
  } catch (const ConfigError& e) {
    std::cerr << "polyform: bad input: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "\npolyform: error: " << e.what() << '\n';
    return kExitFailure;
  }
}

}  // namespace polyform::cli
