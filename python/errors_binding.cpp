// The module's exceptions: polyform's C++ errors as Python exceptions holding their messages.
#include "bindings.hpp"
#include "polyform/json/config_error.hpp"
#include "polyform/run/output_error.hpp"
#include "polyform/run/run.hpp"
#include "polyform/sim/simulation.hpp"

namespace py = pybind11;

namespace polyform::python {

bool check_signals() {
  const py::gil_scoped_acquire acquire;
  return PyErr_CheckSignals() != 0;
}

void bind_errors(py::module_& m) {
  // Static: the translator below outlives this function, and the module keeps the types alive.
  static py::exception<OutputError> output_error(m, "OutputError", PyExc_ValueError);
  output_error.doc() =
      "An output folder that cannot be used (not polyform's, being written by another run, cannot be "
      "made): bad input, as the CLI's exit code 2. A ValueError.";
  static py::exception<RunError> run_error(m, "RunError", PyExc_RuntimeError);
  run_error.doc() = "A failure while running (a non-finite state), naming the robot and the time. A RuntimeError.";

  // As the CLI's exit codes: bad input (2) is a ValueError whose message starts with the file
  // and the JSON path; a run stopped by Ctrl-C is a KeyboardInterrupt naming the kept folder.
  // pybind11 takes a void (*)(std::exception_ptr): the pointer is passed by value.
  py::register_exception_translator([](std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const OutputError& e) {
      PyErr_SetString(output_error.ptr(), e.what());
    } catch (const RunError& e) {
      PyErr_SetString(run_error.ptr(), e.what());
    } catch (const Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });
}

}  // namespace polyform::python
