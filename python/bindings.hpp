#pragma once
// Shared by the pybind11 binding files of the polyform Python module.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>

#include "polyform/experiment/experiment.hpp"
#include "polyform/formation/law.hpp"

namespace polyform::python {

/// An experiment as Python holds it: immutable once loaded, shared by the simulations made
/// from it (each copies what it needs).
struct PyExperiment {
  std::shared_ptr<const Experiment> experiment;
};

/// Python object (dict, list, numbers, ...) -> JSON, through Python's json module, so that
/// what json.dumps accepts is accepted.
nlohmann::json to_json_value(const pybind11::handle& object);
/// JSON -> Python object (dict, list, float, ...).
pybind11::object to_python(const nlohmann::json& value);

/// A copy of `experiment` with sim.model replaced when `model` is given ("bullet" or
/// "point-mass"; ValueError otherwise).
Experiment with_model(const Experiment& experiment, const std::optional<std::string>& model);

/// Takes the GIL and runs Python's pending signal handlers (only the main thread has any); true
/// when one raised (e.g. KeyboardInterrupt for Ctrl-C), which is then the pending Python error.
bool check_signals();

/// The law that calls `callable` (law_binding.cpp) for `experiment`; null if it is None.
/// TypeError if it is not callable. The law borrows `callable`: keep it alive as long as the law.
std::unique_ptr<Law> make_python_law(const Experiment& experiment, const pybind11::handle& callable);
/// `threads` if it is in 1 ... 64 (WorldOptions::threads), else a ValueError naming it.
int checked_threads(int threads);

void bind_errors(pybind11::module_& m);
void bind_law(pybind11::module_& m);
void bind_experiment(pybind11::module_& m);
void bind_simulation(pybind11::module_& m);
void bind_run(pybind11::module_& m);

}  // namespace polyform::python
