"""Laws written in Python: polyform.Simulation(experiment, law=f) and polyform.run(..., law=f).
The paper's law re-implemented in numpy gives the C++ law's trajectory; errors in the law stop
the step, name it, and leave the simulation usable."""
import json
import sys

import numpy as np
import pytest

import polyform
from conftest import SOURCE_DIR, config_doc

sys.path.insert(0, str(SOURCE_DIR / "examples"))
from numpy_paper_law import paper_law  # noqa: E402


def printed_hexagon(duration=40.0):
    return polyform.load(config_doc("printed_hexagon", sim={"duration": duration, "model": "point-mass"},
                                    render={"enabled": False}))


def test_the_paper_law_in_numpy_gives_the_cpp_trajectory():
    e = printed_hexagon()
    law = e.to_dict()["law"]
    cpp = polyform.Simulation(e)
    py = polyform.Simulation(e, law=paper_law(law))
    start = cpp.positions
    worst = 0.0
    while not cpp.done:
        cpp.step(60)
        py.step(60)
        worst = max(worst, float(np.abs(cpp.positions - py.positions).max()))
    assert py.t == cpp.t
    assert worst <= 1e-9, worst  # measured 3.6e-15 m (40 s), 2.8e-14 m (150 s)
    assert np.abs(cpp.positions - start).max() > 10.0  # the robots went somewhere, not standing robots compared


def test_on_bullet_the_numpy_law_drives_the_robots_as_the_cpp_law_does():
    # The commands agree to ~1e-15 m/s^2, which the contact solver can amplify: measured 1.3e-13 m
    # over 20 s (2.6 mm at the former defaults, the full model at 240 Hz), so Bullet is compared
    # with a margin, not to 1e-9 m.
    e = polyform.load(config_doc("printed_hexagon", sim={"duration": 20.0, "model": "bullet"},
                                 render={"enabled": False}))
    cpp = polyform.Simulation(e)
    py = polyform.Simulation(e, law=paper_law(e.to_dict()["law"]))
    assert py.model == "bullet"
    worst = 0.0
    while not cpp.done:
        cpp.step(60)
        py.step(60)
        worst = max(worst, float(np.abs(cpp.positions - py.positions).max()))
    assert worst <= 0.02, worst


def test_the_state_holds_what_the_law_sees():
    doc = config_doc("printed_failure", sim={"duration": 5.0, "model": "point-mass"}, render={"enabled": False})
    doc["events"] = [{"type": "fail", "time": 0.5, "robot": 1}]
    doc["obstacles"] = [{"centre": [0, 10], "radius": 4}]
    seen = []

    def law(state):
        seen.append(state)
        return np.zeros((len(state.positions), 2))

    sim = polyform.Simulation(polyform.load(doc), law=law)
    sim.step(60)
    first, last = seen[0], seen[-1]
    assert first.step == 0 and first.t == 0.0 and last.step == 59
    assert first.positions.shape == (6, 2) and first.velocities.shape == (6, 2)
    assert list(first.ids) == [0, 1, 2, 3, 4, 5]
    assert list(last.ids) == [0, 2, 3, 4, 5] and last.positions.shape == (5, 2)
    assert list(last.active) == [True, False, True, True, True, True]
    assert first.obstacles.shape == (1, 3) and list(first.obstacles[0]) == [0, 10, 4]
    assert last.obstacles.shape == (2, 3) and not last.barrier_only.any()  # the failed robot: an obstacle
    assert np.allclose(last.obstacles[1, :2], sim.positions[1])
    assert first.centre.shape == (2,) and first.centre_velocity.shape == (2,)
    assert first.sensing_range == 25.0
    # The neighbours: the rows within the sensing range, both ways.
    q = first.positions
    for i in range(len(q)):
        expected = [j for j in range(len(q)) if j != i and np.linalg.norm(q[j] - q[i]) < 25.0]
        assert list(first.neighbours(i)) == expected
    with pytest.raises(ValueError):
        first.positions[0, 0] = 1.0  # read-only
    with pytest.raises(AttributeError):
        first.positions = None


@pytest.mark.parametrize(
    "result, message",
    [
        (lambda n: 1 / 0, "ZeroDivisionError"),
        (lambda n: np.zeros((n, 3)), "shape (6, 3), expected (6, 2)"),
        (lambda n: np.zeros(n), "shape (6,), expected (6, 2)"),
        (lambda n: "no", "returned str"),
        (lambda n: np.full((n, 2), np.nan), "non-finite acceleration (nan, nan) in row 0 (robot 0)"),
    ],
)
def test_a_failing_law_stops_the_step_and_leaves_the_simulation_usable(result, message):
    calls = {"n": 0}

    def law(state):
        calls["n"] += 1
        if calls["n"] == 31:
            return result(len(state.positions))
        return np.zeros((len(state.positions), 2))

    sim = polyform.Simulation(printed_hexagon(), law=law)
    with pytest.raises(polyform.RunError) as error:
        sim.step(100)
    text = str(error.value)
    assert message in text, text
    assert "step 30 (t = 0.5 s)" in text, text
    assert sim.steps == 30
    before = sim.positions
    sim.step(5)  # usable: the law works again from the next call
    assert sim.steps == 35
    assert sim.sample()["active"] == 6
    assert np.array_equal(before, before)


def test_a_law_that_is_not_callable_is_refused():
    with pytest.raises(TypeError, match="callable"):
        polyform.Simulation(printed_hexagon(), law=3)
    with pytest.raises(TypeError, match="callable"):
        polyform.run(printed_hexagon(), law="paper")


def test_run_with_a_python_law_writes_the_usual_outputs(tmp_path):
    e = printed_hexagon(duration=20.0)
    law = paper_law(e.to_dict()["law"])
    cpp = polyform.run(e, out=tmp_path / "cpp")
    py = polyform.run(e, out=tmp_path / "py", law=law)
    for key in ("polygon_error_final", "min_robot_distance_m"):
        assert py[key] == pytest.approx(cpp[key], abs=1e-9), key
    cpp_rows = (tmp_path / "cpp" / "trajectory.csv").read_text().splitlines()
    py_rows = (tmp_path / "py" / "trajectory.csv").read_text().splitlines()
    assert len(py_rows) == len(cpp_rows) and py_rows[0] == cpp_rows[0]
    assert json.loads((tmp_path / "py" / "metrics.json").read_text())["shape_final"] == cpp["shape_final"]


def test_a_python_law_goes_through_the_plan_limits():
    e = polyform.load(config_doc("hexagon", sim={"duration": 4.0, "model": "point-mass"}, render={"enabled": False}))
    sim = polyform.Simulation(e, law=lambda s: np.tile([100.0, 0.0], (len(s.positions), 1)))
    sim.step(240)
    # plan.max_speed is 6 m/s: a law asking 100 m/s^2 for 4 s gets no faster than that.
    assert np.linalg.norm(sim.velocities, axis=1).max() <= 6.0 + 1e-9


def test_run_reports_a_failing_law_as_a_run_error(tmp_path):
    def law(state):
        raise ValueError("not today")

    with pytest.raises(polyform.RunError, match="not today"):
        polyform.run(printed_hexagon(duration=1.0), out=tmp_path / "out", law=law)
