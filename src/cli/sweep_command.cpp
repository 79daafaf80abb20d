#include "sweep_command.hpp"

#include <unistd.h>

#include <iostream>
#include <optional>
#include <stdexcept>

#include "polyform/experiment/config_error.hpp"
#include "polyform/sweep/summary.hpp"
#include "polyform/sweep/sweep.hpp"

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
  Rerunning the same command resumes: complete runs are kept, the others redone.
  Sweep exit codes: 0 every run ok or a recorded failure; 1 some run could not finish
  (rerun to redo it); 2 bad input or DIR holds another sweep; 3 --collect: runs missing.
)";

namespace {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SweepArgs {
  std::string file;
  std::optional<std::string> out;
  std::optional<long long> jobs;
  std::optional<long long> task;
  std::optional<long long> of;
  bool collect = false;
  bool quiet = false;
};

long long parse_count(const std::string& flag, const std::string& text, long long lo) {
  try {
    std::size_t used = 0;
    const long long v = std::stoll(text, &used);
    if (used == text.size() && v >= lo) return v;
  } catch (const std::exception&) {
  }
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
  return a;
}

void print_ids(std::ostream& out, const Sweep& sweep, const std::vector<RunRecord>& records, RunStatus status) {
  std::size_t shown = 0;
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (records[i].status != status) continue;
    if (status == RunStatus::Failed && shown < 20) {
      const std::string values = sweep.axes.empty() ? "" : " (" + sweep.describe(sweep.runs[i]) + ")";
      out << "  " << sweep.runs[i].id << values << ": " << records[i].message << "\n";
    } else if (status == RunStatus::Missing && shown < 40) {
      out << (shown == 0 ? "  " : " ") << sweep.runs[i].id;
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

int execute(const SweepArgs& a) {
  const Sweep sweep = load_sweep_file(a.file);
  const fs::path out = a.out ? fs::path(*a.out) : default_out_dir(sweep);
  SweepResult r;
  if (a.collect) {
    r = collect_sweep(sweep, out);
  } else {
    SweepOptions options;
    options.out = out;
    options.jobs = a.jobs ? static_cast<unsigned>(*a.jobs) : 0U;
    if (a.task) options.task = Task{static_cast<std::size_t>(*a.task), static_cast<std::size_t>(*a.of)};
    options.progress = !a.quiet && isatty(STDERR_FILENO) != 0;
    r = run_sweep(sweep, options);
  }
  report(sweep, out, r, a);
  for (const auto& e : r.errors) {
    std::cerr << "polyform: run " << sweep.runs[e.index].id << " did not finish: " << e.message << "\n";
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
  } catch (const ConfigError& e) {
    std::cerr << "polyform: bad input: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "\npolyform: error: " << e.what() << '\n';
    return kExitFailure;
  }
}

}  // namespace polyform::cli
