// Laws written in Python: polyform.Simulation(experiment, law=f) and polyform.run(..., law=f)
// call f(state) every step for the agents' accelerations (PyLaw), state a read-only LawState.
#include <pybind11/numpy.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "polyform/formation/neighbours.hpp"
#include "polyform/formation/potentials.hpp"
#include "polyform/sim/simulation.hpp"

namespace py = pybind11;

namespace polyform::python {
namespace {

// Verlet skin as a fraction of the sensing range, as the built-in laws keep their lists.
constexpr double kSkinPerRange = 0.2;

/// What a Python law is given each step: copies, flagged read-only.
struct LawState {
  double t = 0.0;
  long step = 0;
  double sensing_range = 0.0;
  py::array_t<long> ids;
  py::array_t<double> positions;
  py::array_t<double> velocities;
  py::array_t<double> centre;
  py::array_t<double> centre_velocity;
  py::array_t<double> obstacles;
  py::array_t<bool> barrier_only;
  py::array_t<bool> active;
  py::array_t<long> neighbour_offset;
  py::array_t<long> neighbour_index;

  [[nodiscard]] py::array neighbours(long row) const {
    if (row < 0 || row + 1 >= static_cast<long>(neighbour_offset.size()))
      throw py::index_error("no row " + std::to_string(row) + " (" + std::to_string(ids.size()) + " agents)");
    const auto o = neighbour_offset.unchecked<1>();
    return neighbour_index[py::slice(o(row), o(row + 1), 1)];
  }
};

template <class T>
py::array_t<T> read_only(py::array_t<T> a) {
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

py::array_t<double> vectors(std::size_t n, const auto& get) {
  py::array_t<double> out({static_cast<py::ssize_t>(n), py::ssize_t{2}});
  auto v = out.template mutable_unchecked<2>();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d x = get(i);
    v(static_cast<py::ssize_t>(i), 0) = x.x();
    v(static_cast<py::ssize_t>(i), 1) = x.y();
  }
  return read_only(out);
}

py::array_t<double> point(const Eigen::Vector2d& x) {
  py::array_t<double> out(2);
  auto v = out.mutable_unchecked<1>();
  v(0) = x.x();
  v(1) = x.y();
  return read_only(out);
}

template <class T>
py::array_t<T> integers(const std::vector<int>& values) {
  py::array_t<T> out(static_cast<py::ssize_t>(values.size()));
  auto v = out.template mutable_unchecked<1>();
  for (std::size_t i = 0; i < values.size(); ++i) v(static_cast<py::ssize_t>(i)) = values[i];
  return read_only(out);
}

/// A law whose accelerations come from a Python callable. Energy: it knows none but the kinetic.
class PyLaw final : public Law {
 public:
  // `callable` is borrowed: its owner (the Simulation's Python object, or polyform.run's
  // argument) outlives the law, so the law needs the GIL only when it calls it.
  PyLaw(const Experiment& experiment, py::handle callable)
      : callable_(callable), range_(law_distances(experiment.law).r_m), verlet_(kSkinPerRange * range_) {}

  void context(const LawContext& c) override {
    ids_.assign(c.ids.begin(), c.ids.end());
    step_ = c.step;
    t_ = c.t;
    robots_ = c.robots;
  }

  void compute(std::span<const Agent> agents, const CentreState& centre, std::span<const Circle> obstacles,
               std::vector<Eigen::Vector2d>& u) override {
    positions_.resize(agents.size());
    for (std::size_t i = 0; i < agents.size(); ++i) positions_[i] = agents[i].q;
    verlet_.update(positions_, range_, lists_);
    std::string failure;
    {
      const py::gil_scoped_acquire gil;
      try {
        const py::object result = callable_(py::cast(state(agents, centre, obstacles)));
        failure = read_accelerations(result, agents.size(), u);
      } catch (py::error_already_set& e) {
        failure = std::string("raised ") + e.what();
      }
    }
    if (!failure.empty()) {
      std::ostringstream msg;
      msg << "the Python law failed at step " << step_ << " (t = " << t_ << " s): " << failure
          << "; the step was not taken";
      throw LawError(msg.str());
    }
  }

  [[nodiscard]] Energy energy(std::span<const Agent> agents, const CentreState& /*centre*/,
                              std::span<const Circle> /*obstacles*/) override {
    Energy e;
    for (const Agent& a : agents) e.kinetic += 0.5 * a.p.squaredNorm();
    e.H = e.kinetic;
    return e;
  }

 private:
  [[nodiscard]] LawState state(std::span<const Agent> agents, const CentreState& centre,
                               std::span<const Circle> obstacles) const {
    LawState s;
    s.t = t_;
    s.step = step_;
    s.sensing_range = range_;
    // Used alone (without the loop's context) the rows are robots 0 .. N-1.
    std::vector<int> ids = ids_;
    if (ids.size() != agents.size()) {
      ids.resize(agents.size());
      for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
    }
    s.ids = integers<long>(ids);
    s.positions = vectors(agents.size(), [&](std::size_t i) { return agents[i].q; });
    s.velocities = vectors(agents.size(), [&](std::size_t i) { return agents[i].p; });
    s.centre = point(centre.q_c);
    s.centre_velocity = point(centre.p_c);
    py::array_t<double> circles({static_cast<py::ssize_t>(obstacles.size()), py::ssize_t{3}});
    py::array_t<bool> only(static_cast<py::ssize_t>(obstacles.size()));
    auto c = circles.mutable_unchecked<2>();
    auto b = only.mutable_unchecked<1>();
    for (std::size_t k = 0; k < obstacles.size(); ++k) {
      const auto row = static_cast<py::ssize_t>(k);
      c(row, 0) = obstacles[k].centre.x();
      c(row, 1) = obstacles[k].centre.y();
      c(row, 2) = obstacles[k].radius;
      b(row) = obstacles[k].barrier_only;
    }
    s.obstacles = read_only(circles);
    s.barrier_only = read_only(only);
    const std::size_t robots =
        std::max(robots_, ids.empty() ? std::size_t{0} : static_cast<std::size_t>(ids.back()) + 1);
    py::array_t<bool> active(static_cast<py::ssize_t>(robots));
    auto a = active.mutable_unchecked<1>();
    for (std::size_t k = 0; k < robots; ++k) a(static_cast<py::ssize_t>(k)) = false;
    for (const int id : ids) a(id) = true;
    s.active = read_only(active);
    s.neighbour_offset = integers<long>(lists_.offset);
    s.neighbour_index = integers<long>(lists_.index);
    return s;
  }

  // The callable's result into u, or what is wrong with it.
  [[nodiscard]] std::string read_accelerations(const py::object& result, std::size_t n,
                                               std::vector<Eigen::Vector2d>& u) const {
    using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
    const Array a = Array::ensure(result);
    if (!a) {
      return "returned " + std::string(py::str(py::type::of(result).attr("__name__"))) +
             ", expected an (N, 2) array of accelerations (m/s^2)";
    }
    if (a.ndim() != 2 || a.shape(0) != static_cast<py::ssize_t>(n) || a.shape(1) != 2) {
      std::string shape = "(";
      for (py::ssize_t k = 0; k < a.ndim(); ++k) {
        if (k > 0) shape += ", ";
        shape += std::to_string(a.shape(k));
      }
      shape += a.ndim() == 1 ? ",)" : ")";
      std::string expected = "(";
      expected += std::to_string(n);
      expected += ", 2)";
      return "returned an array of shape " + shape + ", expected " + expected + " (one row per active robot)";
    }
    const auto v = a.unchecked<2>();
    std::vector<Eigen::Vector2d> out(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto row = static_cast<py::ssize_t>(i);
      out[i] = {v(row, 0), v(row, 1)};
      if (!out[i].allFinite()) {
        std::ostringstream msg;
        msg << "returned a non-finite acceleration (" << out[i].x() << ", " << out[i].y() << ") in row " << i;
        if (i < ids_.size()) msg << " (robot " << ids_[i] << ")";
        return msg.str();
      }
    }
    u = std::move(out);
    return {};
  }

  py::handle callable_;
  double range_;
  VerletNeighbours verlet_;
  NeighbourLists lists_;
  std::vector<Eigen::Vector2d> positions_;
  std::vector<int> ids_;
  long step_ = 0;
  double t_ = 0.0;
  std::size_t robots_ = 0;
};

}  // namespace

std::unique_ptr<Law> make_python_law(const Experiment& experiment, const py::handle& callable) {
  if (callable.is_none()) return nullptr;
  if (PyCallable_Check(callable.ptr()) == 0) {
    throw py::type_error("law: expected a callable f(state) -> (N, 2) accelerations, got " +
                         std::string(py::str(py::type::of(callable).attr("__name__"))));
  }
  return std::make_unique<PyLaw>(experiment, callable);
}

void bind_law(py::module_& m) {
  py::class_<LawState>(m, "LawState", R"(What a Python law sees at one step (read-only numpy copies).

Rows are the active robots, in id order; N of them. t (s) and step: the step about to be
taken. ids (N,) int: each row's robot id. positions, velocities (N, 2) float64: q_i (m),
p_i (m/s), of the agents the law steers (on the virtual feed the plan's agents).
centre, centre_velocity (2,): q_c (m), p_c (m/s). obstacles (M, 3): x, y, radius (m) of
each circle the built-in laws keep off: the experiment's obstacles, then the failed robots
as law.failed_robots makes them ("ignore": none); barrier_only (M,) bool: a failed robot to
be kept off as a neighbour ("neighbour"). active (R,) bool over every robot that has joined.
sensing_range (m): law.r in metres; neighbour_offset (N+1,), neighbour_index (K,): the
rows within it of row i are neighbour_index[neighbour_offset[i]:neighbour_offset[i+1]],
ascending (neighbours(i) gives them).)")
      .def_readonly("t", &LawState::t)
      .def_readonly("step", &LawState::step)
      .def_readonly("sensing_range", &LawState::sensing_range)
      .def_readonly("ids", &LawState::ids)
      .def_readonly("positions", &LawState::positions)
      .def_readonly("velocities", &LawState::velocities)
      .def_readonly("centre", &LawState::centre)
      .def_readonly("centre_velocity", &LawState::centre_velocity)
      .def_readonly("obstacles", &LawState::obstacles)
      .def_readonly("barrier_only", &LawState::barrier_only)
      .def_readonly("active", &LawState::active)
      .def_readonly("neighbour_offset", &LawState::neighbour_offset)
      .def_readonly("neighbour_index", &LawState::neighbour_index)
      .def("neighbours", &LawState::neighbours, py::arg("row"), "the rows within sensing_range of row `row`");
}

}  // namespace polyform::python
