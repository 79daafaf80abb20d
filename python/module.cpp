// The polyform Python module: load experiments, step them, run them (docs/python.md).
#include "bindings.hpp"

PYBIND11_MODULE(polyform, m) {
  m.doc() = R"(polyform: multi-robot polygon formation control (docs/python.md).

    import polyform
    e = polyform.load("configs/hexagon.json")     # or a dict
    sim = polyform.Simulation(e, model="point-mass")
    sim.step(600)
    print(sim.t, sim.positions, sim.sample()["polygon_error"])
    polyform.run(e, out="/tmp/hexagon")           # the usual output folder)";
  m.attr("__version__") = POLYFORM_VERSION;
  polyform::python::bind_errors(m);
  polyform::python::bind_experiment(m);
  polyform::python::bind_law(m);
  polyform::python::bind_simulation(m);
  polyform::python::bind_run(m);
}
