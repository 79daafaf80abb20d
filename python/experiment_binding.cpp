// polyform.load and polyform.Experiment.
#include <pybind11/stl.h>

#include <cmath>

#include "bindings.hpp"
#include "polyform/experiment/fields.hpp"
#include "polyform/experiment/load.hpp"
#include "polyform/json/config_error.hpp"
#include "polyform/json/json_reader.hpp"

namespace py = pybind11;

namespace polyform::python {

namespace {

// A Python value as JSON, walked in C++ so that what JSON cannot hold is refused at its path:
// numpy's scalars (numpy.int64, numpy.float64) are numbers as Python's are; NaN and infinities,
// sets, objects are not JSON.
nlohmann::json to_json_at(const py::handle& v, const std::string& path) {
  const std::string at = path.empty() ? "(document)" : path;
  if (v.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::dict>(v)) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, value] : v.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key)) throw ConfigError(at, "not JSON: a key that is not a string");
      const std::string k = key.cast<std::string>();
      std::string inner = path;
      inner += '/';
      inner += k;
      out[k] = to_json_at(value, inner);
    }
    return out;
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    nlohmann::json out = nlohmann::json::array();
    std::size_t i = 0;
    for (const auto& item : v) {
      std::string inner = path;
      inner += '/';
      inner += std::to_string(i++);
      out.push_back(to_json_at(item, inner));
    }
    return out;
  }
  const std::string type = py::str(py::type::of(v).attr("__name__"));
  if (py::hasattr(v, "__index__"))
    return py::int_(py::reinterpret_borrow<py::object>(v)).cast<long long>();  // int, numpy.int64, ...
  if (py::isinstance<py::float_>(v) || py::hasattr(v, "__float__")) {
    const double x = py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>();
    if (!std::isfinite(x)) throw ConfigError(at, "not JSON: " + py::str(v).cast<std::string>() + " (" + type + ")");
    return x;
  }
  throw ConfigError(at, "not JSON: a " + type);
}

}  // namespace

nlohmann::json to_json_value(const py::handle& object) { return to_json_at(object, ""); }

py::object to_python(const nlohmann::json& value) { return py::module_::import("json").attr("loads")(value.dump()); }

int checked_threads(int threads) {
  if (threads < 1 || threads > 64) throw py::value_error("threads: expected 1 ... 64, got " + std::to_string(threads));
  return threads;
}

Experiment with_model(const Experiment& experiment, const std::optional<std::string>& model) {
  Experiment e = experiment;
  if (!model) return e;
  const std::optional<ModelKind> kind = model_choices().value(*model);
  if (!kind) throw py::value_error("model: expected " + model_choices().listed("\"") + ", got \"" + *model + "\"");
  e.sim.model = *kind;
  if (e.sim.model == ModelKind::Bullet) check_plan(e);  // as a file with sim.model "bullet" would be
  return e;
}

namespace {

std::string model_name(ModelKind m) { return std::string(model_choices().name(m)); }

PyExperiment load(const py::object& source) {
  if (py::isinstance<py::str>(source) || py::hasattr(source, "__fspath__")) {
    const std::string path = py::str(py::module_::import("os").attr("fspath")(source));
    const nlohmann::json doc = read_json_file(path);
    return {std::make_shared<const Experiment>(load_experiment(doc, path))};
  }
  if (!py::isinstance<py::dict>(source)) {
    throw py::type_error("polyform.load expects a file path or a dict, got " +
                         std::string(py::str(py::type::of(source).attr("__name__"))));
  }
  const nlohmann::json doc = to_json_value(source);  // ConfigError (a ValueError) at the path
  return {std::make_shared<const Experiment>(load_experiment(doc))};
}

}  // namespace

void bind_experiment(py::module_& m) {
  py::class_<PyExperiment>(m, "Experiment", R"(A validated experiment (immutable); make one with polyform.load().

Every field, its default and unit: docs/experiment-format.md. to_dict() gives the fully
resolved experiment (what config.resolved.json holds).)")
      .def_property_readonly(
          "name", [](const PyExperiment& e) { return e.experiment->name; }, "the experiment's name")
      .def_property_readonly(
          "description", [](const PyExperiment& e) { return e.experiment->description; }, "its description")
      .def_property_readonly(
          "model", [](const PyExperiment& e) { return model_name(e.experiment->sim.model); },
          "sim.model: \"bullet\" or \"point-mass\"")
      .def_property_readonly(
          "dt", [](const PyExperiment& e) { return e.experiment->sim.dt; }, "sim.dt: the control step (s)")
      .def_property_readonly(
          "duration", [](const PyExperiment& e) { return e.experiment->sim.duration; }, "sim.duration (s)")
      .def_property_readonly(
          "robots", [](const PyExperiment& e) { return e.experiment->total_robots(); },
          "robots that exist at some time: the initial ones plus one per join event")
      .def(
          "to_dict", [](const PyExperiment& e) { return to_python(to_json(*e.experiment)); },
          "The fully resolved experiment as a dict; polyform.load(d) of it gives the same run.")
      .def("__repr__", [](const PyExperiment& e) {
        return "<polyform.Experiment '" + e.experiment->name + "': " + std::to_string(e.experiment->total_robots()) +
               " robots, " + model_name(e.experiment->sim.model) + ">";
      });

  m.def("load", &load, py::arg("source"), R"(Loads and validates an experiment.

source: a path to an experiment JSON file (str or os.PathLike), or a dict with the same
content (a missing field takes its default, docs/experiment-format.md).
Raises ValueError on bad input; the message holds the file (if any) and the JSON path,
e.g. "/obstacles/0/radius: expected a number > 0 (m), got -2".
Returns a polyform.Experiment.)");
}

}  // namespace polyform::python
