// polyform.run: one experiment end to end into the usual output folder (run_experiment).
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <atomic>
#include <csignal>
#include <filesystem>

#include "bindings.hpp"
#include "polyform/run/run.hpp"

namespace py = pybind11;

namespace polyform::python {
namespace {

py::object run(const PyExperiment& experiment, const std::optional<std::filesystem::path>& out, bool render,
               const std::optional<std::string>& model, const py::object& law, int threads) {
  Experiment e = with_model(*experiment.experiment, model);
  e.render.enabled = render;
  RunOptions options;
  options.threads = checked_threads(threads);
  if (!law.is_none()) {
    (void)make_python_law(e, law);  // TypeError now, not inside the run
    options.law = [&e, &law] {
      const py::gil_scoped_acquire acquire;
      return make_python_law(e, law);
    };
  }
  options.out_dir = out ? *out : std::filesystem::path("renders") / e.name;
  // Ctrl-C stops the run as SIGINT stops `polyform run`: at the next sample, keeping what was
  // recorded in OUT.partial (Interrupted, raised as KeyboardInterrupt). Python only sees the
  // signal when it runs its handlers, which the progress reports (every 0.2 s) ask it to do.
  std::atomic<int> stop{0};
  options.stop_signal = &stop;
  options.progress = [&stop](const Progress&) {
    if (stop.load() == 0 && check_signals()) {
      const py::gil_scoped_acquire acquire;
      PyErr_Clear();  // the KeyboardInterrupt comes back as Interrupted, with the kept folder
      stop.store(SIGINT);
    }
  };
  options.notice = [](const std::string& text) {
    const py::gil_scoped_acquire acquire;
    // -W error turns the warning into an exception: it ends the run as any Python error would.
    if (PyErr_WarnEx(PyExc_UserWarning, ("polyform: " + text).c_str(), 1) != 0) throw py::error_already_set();
  };
  nlohmann::json metrics;
  {
    const py::gil_scoped_release release;
    metrics = run_experiment(e, options);
  }
  return to_python(metrics);
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("run", &run, py::arg("experiment"), py::arg("out") = py::none(), py::arg("render") = false,
        py::arg("model") = py::none(), py::arg("law") = py::none(), py::arg("threads") = WorldOptions{}.threads,
        R"(Runs the experiment to its end and writes the usual output folder.

out: the folder (default renders/<name>), replaced only when the run succeeds, as with
`polyform run`: trajectory.csv, timeseries.csv, contacts.csv, metrics.json,
config.resolved.json (docs/outputs.md), and with render=True the frames, video and
figures of the experiment's render section. model, law: as for polyform.Simulation
(with a Python law config.resolved.json still names law.name, and timeseries.csv's energy
is the kinetic energy alone). threads: as for polyform.Simulation.
Returns metrics.json as a dict. Runs without the GIL.

Raises ValueError on bad input (polyform.OutputError for an output folder that cannot be
used), polyform.RunError for a failure while running (what was recorded is kept in
OUT.partial with failed.json), and KeyboardInterrupt on Ctrl-C, which stops the run at
the next sample and keeps what was recorded in OUT.partial with interrupted.json.)");
}

}  // namespace polyform::python
