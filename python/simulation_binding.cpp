// polyform.Simulation: step an experiment from Python and read its state as numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "polyform/run/run.hpp"
#include "polyform/sim/simulation.hpp"

namespace py = pybind11;

namespace polyform::python {
namespace {

const char* with_name(Contact::With w) { return w == Contact::With::Robot ? "robot" : "obstacle"; }

constexpr std::chrono::milliseconds kSignalCheck{100};
constexpr const char* kBusy = "this Simulation is stepping in another thread; wait for its step() to return";

// The experiment compiled once, on the plant it asks for, with the Python law if one is given.
std::unique_ptr<Simulation> start(const Experiment& experiment, const py::object& law, int threads) {
  auto model = std::make_shared<const Model>(compile_model(experiment));
  WorldOptions world;
  world.threads = checked_threads(threads);
  auto plant = make_plant(*model, world);
  return std::make_unique<Simulation>(std::move(model), std::move(plant), make_python_law(experiment, law));
}

class PySimulation {
 public:
  PySimulation(const PyExperiment& experiment, const std::optional<std::string>& model, const py::object& law,
               int threads)
      : experiment_(std::make_unique<const Experiment>(with_model(*experiment.experiment, model))),
        law_(law),
        sim_(start(*experiment_, law_, threads)) {}

  // Runs without the GIL: other Python threads go on while the simulation steps. Every 0.1 s of
  // wall time it lets Python run its signal handlers, so that Ctrl-C stops a long step(n) between
  // two steps (KeyboardInterrupt; the simulation is whole and can step on).
  void step(long n) {
    if (n < 0) throw py::value_error("step: n must be >= 0, got " + std::to_string(n));
    if (stepping_.exchange(true)) throw std::runtime_error(kBusy);
    const struct Done {
      std::atomic<bool>& flag;
      ~Done() { flag.store(false); }
    } clear_on_return{stepping_};
    if (failed_) throw RunError(*failed_);
    const py::gil_scoped_release release;
    auto next_check = std::chrono::steady_clock::now() + kSignalCheck;
    for (long k = 0; k < n; ++k) {
      try {
        sim_->step();
      } catch (const LawError&) {
        throw;  // the law failed before the step changed anything: the simulation can go on
      } catch (const RunError& e) {
        // Its state is broken (non-finite): stepping or sampling it again would fail obscurely.
        failed_ = std::string("this Simulation failed and cannot go on (make a new one): ") + e.what();
        throw;
      }
      sim_->plant().drain_contacts(contacts_);
      if (k + 1 < n && std::chrono::steady_clock::now() >= next_check) {
        if (check_signals()) {
          const py::gil_scoped_acquire acquire;
          throw py::error_already_set();
        }
        next_check = std::chrono::steady_clock::now() + kSignalCheck;
      }
    }
  }

  [[nodiscard]] double t() const { return sim().state().t; }
  [[nodiscard]] long steps() const { return sim().state().step; }
  [[nodiscard]] bool done() const { return sim().done(); }
  [[nodiscard]] long total_steps() const { return sim().total_steps(); }
  [[nodiscard]] std::string model() const { return std::string(sim().plant().name()); }

  [[nodiscard]] py::array_t<double> positions() const {
    return vectors([](const RobotState& r) { return r.q; });
  }
  [[nodiscard]] py::array_t<double> velocities() const {
    return vectors([](const RobotState& r) { return r.p; });
  }
  [[nodiscard]] py::array_t<double> headings() const {
    const auto& robots = sim().state().robots;
    py::array_t<double> out(static_cast<py::ssize_t>(robots.size()));
    auto v = out.mutable_unchecked<1>();
    for (std::size_t i = 0; i < robots.size(); ++i) v(static_cast<py::ssize_t>(i)) = robots[i].theta;
    return out;
  }
  [[nodiscard]] py::array_t<bool> active() const {
    const auto& robots = sim().state().robots;
    py::array_t<bool> out(static_cast<py::ssize_t>(robots.size()));
    auto v = out.mutable_unchecked<1>();
    for (std::size_t i = 0; i < robots.size(); ++i) v(static_cast<py::ssize_t>(i)) = robots[i].active;
    return out;
  }
  [[nodiscard]] py::array_t<double> centre() const { return point(sim().state().centre.q_c); }
  [[nodiscard]] py::array_t<double> goal() const { return point(sim().state().goal); }

  [[nodiscard]] py::dict sample() {
    if (failed_) throw RunError(*failed_);
    const Sample s = sim().sample();
    py::dict d;
    d["t"] = s.t;
    d["polygon_error"] = s.polygon_error;
    d["polygon_radius"] = s.polygon_radius;
    d["shape"] = s.shape;
    d["min_robot_distance"] = s.min_robot_distance;
    d["min_obstacle_clearance"] = s.min_obstacle_clearance;
    d["energy"] = s.energy;
    d["tracking_error_max"] = s.tracking_error_max;
    d["centre"] = point(s.centre);
    d["goal"] = point(s.goal);
    d["centroid"] = point(s.centroid);
    d["active"] = s.active;
    return d;
  }

  [[nodiscard]] py::list contacts() const {
    (void)sim();  // not while another thread steps: contacts_ is being filled
    py::list out;
    for (const auto& c : contacts_) {
      py::dict d;
      d["t"] = c.time;
      d["robot"] = c.robot;
      d["with"] = with_name(c.with);
      d["other"] = c.other;
      out.append(d);
    }
    return out;
  }

  void set_goal(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) throw py::value_error("set_goal: x and y must be finite numbers");
    sim().set_goal({x, y});
  }
  void fail(int id) { sim().fail(id); }

 private:
  template <class Get>
  [[nodiscard]] py::array_t<double> vectors(Get get) const {
    const auto& robots = sim().state().robots;
    py::array_t<double> out({static_cast<py::ssize_t>(robots.size()), py::ssize_t{2}});
    auto v = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const Eigen::Vector2d x = get(robots[i]);
      v(static_cast<py::ssize_t>(i), 0) = x.x();
      v(static_cast<py::ssize_t>(i), 1) = x.y();
    }
    return out;
  }
  static py::array_t<double> point(const Eigen::Vector2d& x) {
    py::array_t<double> out(2);
    auto v = out.mutable_unchecked<1>();
    v(0) = x.x();
    v(1) = x.y();
    return out;
  }

  // While one Python thread is in step() (without the GIL), another must not read or change the
  // simulation: it gets a RuntimeError rather than a torn state.
  [[nodiscard]] const Simulation& sim() const {
    if (stepping_.load()) throw std::runtime_error(kBusy);
    return *sim_;
  }
  [[nodiscard]] Simulation& sim() {
    if (stepping_.load()) throw std::runtime_error(kBusy);
    return *sim_;
  }

  std::optional<std::string> failed_;  // set when step() failed with a RunError
  // The simulation keeps a reference to the experiment: declared first, destroyed last.
  std::unique_ptr<const Experiment> experiment_;
  py::object law_;  // a Python law's callable, which the simulation's law borrows: declared before it
  std::unique_ptr<Simulation> sim_;
  std::vector<Contact> contacts_;
  std::atomic<bool> stepping_{false};
};

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<PySimulation>(m, "Simulation", R"(One experiment, stepped from Python.

    sim = polyform.Simulation(polyform.load("configs/hexagon.json"), model="point-mass")
    sim.step(600)                 # 10 s at the default dt = 1/60 s
    sim.positions                 # (N, 2) float64, m
    sim.sample()["polygon_error"]

The same experiment steps exactly as `polyform run` does: the positions after k steps are
the values trajectory.csv holds for t = k dt. Arrays are copies (changing them changes
nothing). Robots are indexed by id: the initial robots, then one per join event once it
has joined; failed robots stay, with active False. Between steps, set_goal() and fail()
change the run (interactive experiments). step() releases the GIL.)")
      .def(py::init<const PyExperiment&, const std::optional<std::string>&, const py::object&, int>(),
           py::arg("experiment"), py::arg("model") = py::none(), py::arg("law") = py::none(),
           py::arg("threads") = WorldOptions{}.threads,
           R"(experiment: a polyform.Experiment. model: "bullet" (physical robots in Bullet) or
"point-mass" (the paper's double integrators); None keeps the experiment's sim.model.
law: None runs the law law.name names; a callable f(state) -> (N, 2) accelerations (m/s^2)
runs instead of it, called once per step with a polyform.LawState (the active robots, the
centre point, the obstacles, the neighbours within law.r), through the same plan limits,
controller and physics (docs/python.md). threads: threads stepping the Bullet world, 1 ... 64
(from 256 bodies on; any count gives the same results). Raises ValueError on bad input (e.g. robots
overlapping given the model's footprint), TypeError if law is not callable.)")
      .def("step", &PySimulation::step, py::arg("n") = 1,
           R"(Advances n control steps of dt seconds each (without the GIL). It may step past
sim.duration (done is then True). Raises polyform.RunError (a RuntimeError) on a
non-finite state, naming the robot and the time; also when a Python law raises or returns
a wrong shape or a non-finite number, naming the step and the time: that step is not taken
and the simulation can step on (sim.steps says how many were); KeyboardInterrupt on Ctrl-C, after a
whole step (sim.steps says how many were taken).)")
      .def_property_readonly("t", &PySimulation::t, "simulated time (s)")
      .def_property_readonly("steps", &PySimulation::steps, "control steps taken")
      .def_property_readonly("total_steps", &PySimulation::total_steps,
                             "steps in sim.duration (what `polyform run` takes)")
      .def_property_readonly("done", &PySimulation::done, "True once sim.duration has been simulated")
      .def_property_readonly("model", &PySimulation::model, "\"bullet\" or \"point-mass\"")
      .def_property_readonly("positions", &PySimulation::positions,
                             "(N, 2) float64: each robot's controlled point (axle midpoint), m")
      .def_property_readonly("velocities", &PySimulation::velocities, "(N, 2) float64: their velocities, m/s")
      .def_property_readonly("headings", &PySimulation::headings, "(N,) float64: headings from +x, rad")
      .def_property_readonly("active", &PySimulation::active, "(N,) bool: False once a robot has failed")
      .def_property_readonly("centre", &PySimulation::centre, "(2,) float64: the centre point q_c, m")
      .def_property_readonly("goal", &PySimulation::goal, "(2,) float64: the goal q_g now, m")
      .def_property_readonly("contacts", &PySimulation::contacts,
                             "contacts that began so far: dicts t (s), robot, with (\"robot\" or "
                             "\"obstacle\"), other (robot id or obstacle index); empty on point masses")
      .def("sample", &PySimulation::sample,
           R"(The metrics of the current state, one timeseries.csv row, as a dict: t (s),
polygon_error (NaN with fewer than 3 active robots), polygon_radius (m), shape
("outer+inner"), min_robot_distance (m, inf with fewer than 2), min_obstacle_clearance
(m, footprint to surface; inf without obstacles), energy (H), tracking_error_max (m,
virtual feed; else 0), centre, goal, centroid ((2,) arrays, m), active (count).)")
      .def("set_goal", &PySimulation::set_goal, py::arg("x"), py::arg("y"),
           R"(Moves the goal q_g to (x, y) m now; a moving goal keeps its velocity from there.
The centre point heads for it from the next step.)")
      .def("fail", &PySimulation::fail, py::arg("robot"),
           R"(Robot `robot` fails now, exactly as a fail event at this time would make it: it
stops and stays, and the others avoid it (law.failed_robots). IndexError for a robot
that has not joined, ValueError for one that has already failed.)");
}

}  // namespace polyform::python
