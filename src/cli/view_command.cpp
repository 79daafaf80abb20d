#include "view_command.hpp"

#include <filesystem>
#include <iostream>
#include <optional>

#include "arguments.hpp"
#include "polyform/json/config_error.hpp"
#include "polyform/run/output_size.hpp"
#include "polyform/view/run_data.hpp"
#include "polyform/view/run_view.hpp"
#include "polyform/view/server.hpp"
#include "polyform/view/sweep_view.hpp"
#include "polyform/view/view_error.hpp"
#include "stop_signals.hpp"

namespace polyform::cli {
namespace fs = std::filesystem;

const char* const kViewHelp = R"(Usage of view (docs/outputs.md, docs/sweeps.md):
  polyform view DIR [--serve [PORT]]
  DIR a run's folder: writes DIR/view.html, the run's replay (top-down, to scale:
      robots, obstacles, goal, centre point, polygon, trails; a timeline with play,
      speed, scrubber, contacts and events; plots of polygon error, closest
      distances, energy and tracking error; click a robot for its path, its ideal
      agent and its tracking error). `polyform run` writes it already (--no-view:
      not). It opens from the file system: no server, no network.
  DIR a sweep's folder (summary.csv, runs/): writes DIR/view.html, summary.csv as a
      sortable, filterable table with a histogram or scatter of any columns, each
      row linking to its run's replay; writes runs/<id>/view.html for the runs
      whose folder is present and that have none yet.
  --serve [PORT]    then serve DIR on http://127.0.0.1:PORT/ (default 8765; 0: any
                    free port), printing the address, until Ctrl-C
  View exit codes: 0 written (and served); 2 bad input (no such folder, not a run's
  or a sweep's folder, a file that cannot be read, a bad or busy port), nothing
  written; 1 failure while writing (e.g. a full disk).
)";

namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

struct ViewArgs {
  std::string dir;
  std::optional<std::uint16_t> port;
  bool help = false;
};

ViewArgs parse(const std::vector<std::string>& argv) {
  ViewArgs a;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& s = argv[i];
    if (s == "--help" || s == "-h") {
      a.help = true;
    } else if (s == "--serve") {
      a.port = view::kDefaultPort;
      if (i + 1 < argv.size() && whole_integer(argv[i + 1])) {
        const long long p = *whole_integer(argv[++i]);
        if (p < 0 || p > 65535) throw UsageError("--serve expects a port from 0 to 65535, got " + argv[i]);
        a.port = static_cast<std::uint16_t>(p);
      }
    } else if (!s.empty() && s[0] == '-') {
      throw UsageError("unknown option " + s + " for view; see polyform view --help");
    } else if (a.dir.empty()) {
      a.dir = s;
    } else if (a.port && !whole_integer(s)) {
      throw UsageError("--serve expects a port from 0 to 65535, got \"" + s + "\"");
    } else {
      throw UsageError("view expects one folder, got " + a.dir + " and " + s);
    }
  }
  if (!a.help && a.dir.empty()) throw UsageError("view expects a run's or a sweep's folder: polyform view DIR");
  return a;
}

int execute(const ViewArgs& a) {
  if (a.help) {
    std::cout << kViewHelp;
    return kExitOk;
  }
  const fs::path dir = a.dir;
  if (!fs::is_directory(dir)) throw view::ViewError(a.dir + ": no such folder");
  fs::path page;
  if (view::is_sweep_dir(dir)) {
    const view::SweepViewResult r = view::write_sweep_view(dir);
    page = dir / view::kViewFile;
    std::cout << "wrote " << page.string() << ": " << r.runs << " runs, " << r.pages_written
              << " run pages written now, " << r.pages_present << " already there";
    if (r.without_outputs > 0) std::cout << ", " << r.without_outputs << " without outputs (no replay)";
    std::cout << "\n";
  } else if (view::is_run_dir(dir)) {
    const std::uintmax_t bytes = view::write_run_view(dir);
    page = dir / view::kViewFile;
    std::cout << "wrote " << page.string() << " (" << format_bytes(static_cast<double>(bytes)) << ")\n";
  } else {
    throw view::ViewError(a.dir +
                          " is neither a run's output folder (config.resolved.json, trajectory.csv, "
                          "timeseries.csv) nor a sweep's (summary.csv, runs/)");
  }
  if (!a.port) {
    std::cout << "open file://" << fs::absolute(page).lexically_normal().string() << "\n";
    return kExitOk;
  }
  view::Server server(dir, *a.port);
  catch_stop_signals(Interrupted::Return);  // the first Ctrl-C stops serving, a second kills
  std::cout << "serving " << dir.string() << " on http://127.0.0.1:" << server.port() << "/" << view::kViewFile
            << " (Ctrl-C stops)" << std::endl;
  server.serve([] { return stop_signal().load() != 0; });
  std::cout << "stopped\n";
  return kExitOk;
}

}  // namespace

int view_command(const std::vector<std::string>& args) {
  try {
    return execute(parse(args));
  } catch (const UsageError& e) {
    std::cerr << "polyform: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const view::ViewError& e) {
    std::cerr << "polyform: bad input: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const ConfigError& e) {
    std::cerr << "polyform: bad input: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "polyform: error: " << e.what() << '\n';
    return kExitFailure;
  }
}

}  // namespace polyform::cli
