"""polyform.Simulation: arrays, stepping byte for byte as `polyform run`, the GIL, and
interactive changes (set_goal, fail)."""
import csv
import threading
import time

import numpy as np
import pytest

import polyform
from conftest import cli, config_doc


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(cell: str) -> float:
    return float("nan") if cell == "" else float(cell)


def same(a: float, b: float) -> bool:
    """Equal as written: the CSVs hold the shortest exact form, so float() gives the double back."""
    return (np.isnan(a) and np.isnan(b)) or a == b


@pytest.mark.parametrize("model", ["point-mass", "bullet"])
def test_stepping_gives_the_rows_polyform_run_writes(tmp_path, model):
    sim_section = {"duration": 12.0, "model": model}
    doc = config_doc("obstacle", sim=sim_section, render={"enabled": False})
    path = tmp_path / "experiment.json"
    import json

    path.write_text(json.dumps(doc))
    out = tmp_path / "cli"
    result = cli("run", str(path), "--out", str(out), "--quiet")
    assert result.returncode == 0, result.stderr

    trajectory = read_csv(out / "trajectory.csv")
    timeseries = read_csv(out / "timeseries.csv")
    by_time = {}
    for row in trajectory:
        by_time.setdefault(row["t"], []).append(row)

    sim = polyform.Simulation(polyform.load(str(path)))
    assert sim.model == model
    compared = 0
    for series_row in timeseries:
        t = float(series_row["t"])
        while sim.t < t:
            sim.step()
        assert sim.t == t
        rows = by_time[series_row["t"]]
        positions, velocities, headings, active = sim.positions, sim.velocities, sim.headings, sim.active
        assert len(rows) == len(positions)
        for row in rows:
            i = int(row["robot"])
            assert positions[i, 0] == float(row["x"]) and positions[i, 1] == float(row["y"]), (t, i)
            assert velocities[i, 0] == float(row["vx"]) and velocities[i, 1] == float(row["vy"]), (t, i)
            assert headings[i] == float(row["theta"]), (t, i)
            assert active[i] == (row["active"] == "1"), (t, i)
        s = sim.sample()
        for key in ("polygon_error", "min_robot_distance", "min_obstacle_clearance", "energy", "tracking_error_max"):
            assert same(s[key], number(series_row[key])), (t, key)
        assert s["shape"] == series_row["shape"]
        assert s["active"] == int(series_row["active"])
        compared += 1
    assert compared == len(timeseries) == 121
    assert sim.done
    contacts = read_csv(out / "contacts.csv")
    assert [(float(c["t"]), int(c["robot"]), c["with"], int(c["other"])) for c in contacts] == [
        (c["t"], c["robot"], c["with"], c["other"]) for c in sim.contacts
    ]


def test_run_writes_the_same_folder_as_the_cli(tmp_path):
    doc = config_doc("failure", sim={"duration": 45.0, "model": "point-mass"})
    import json

    path = tmp_path / "failure.json"
    path.write_text(json.dumps(doc))
    assert cli("run", str(path), "--no-render", "--out", str(tmp_path / "cli"), "--quiet").returncode == 0
    metrics = polyform.run(polyform.load(str(path)), out=str(tmp_path / "py"))
    for name in ("trajectory.csv", "timeseries.csv", "contacts.csv", "events.csv", "config.resolved.json"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    cli_metrics = json.loads((tmp_path / "cli" / "metrics.json").read_text())
    for m in (metrics, cli_metrics):
        del m["wall_time_s"]
    assert metrics == cli_metrics
    assert metrics["active_robots_final"] == 5  # robot 0 failed at 40 s


def test_arrays_have_the_right_shapes_and_types():
    sim = polyform.Simulation(polyform.load(config_doc("hexagon", sim={"duration": 5.0})), model="point-mass")
    sim.step(180)  # 3 s: past the plan's 2 s alignment, so the robots move
    for name, shape, dtype in [("positions", (6, 2), np.float64), ("velocities", (6, 2), np.float64),
                               ("headings", (6,), np.float64), ("active", (6,), np.bool_),
                               ("centre", (2,), np.float64), ("goal", (2,), np.float64)]:
        a = getattr(sim, name)
        assert isinstance(a, np.ndarray), name
        assert a.shape == shape and a.dtype == dtype, (name, a.shape, a.dtype)
    assert sim.t == pytest.approx(3.0)
    assert sim.steps == 180
    assert sim.active.all()
    assert np.linalg.norm(sim.velocities, axis=1).max() > 0.0


def test_arrays_are_copies():
    sim = polyform.Simulation(polyform.load(config_doc("hexagon", sim={"duration": 5.0})), model="point-mass")
    p = sim.positions
    p[:] = 0.0
    assert not np.array_equal(sim.positions, p)


def test_joined_robots_appear_in_the_arrays():
    doc = {"robots": {"count": 5}, "sim": {"model": "point-mass", "duration": 10.0},
           "events": [{"time": 2.0, "type": "join", "position": [0, -40]}]}
    sim = polyform.Simulation(polyform.load(doc))
    assert sim.positions.shape == (5, 2)
    sim.step(120)
    assert sim.positions.shape == (6, 2)
    assert tuple(sim.positions[5]) == (0.0, -40.0)


def test_sample_is_a_dict_of_metrics():
    sim = polyform.Simulation(polyform.load(config_doc("obstacle", sim={"duration": 5.0})), model="point-mass")
    s = sim.sample()
    assert s["t"] == 0.0 and s["active"] == 6 and isinstance(s["shape"], str)
    assert s["min_robot_distance"] >= 3.0
    assert np.isfinite(s["min_obstacle_clearance"])
    assert s["centroid"].shape == (2,)
    assert s["tracking_error_max"] == 0.0  # point masses: no virtual agents to track


def test_set_goal_and_fail_between_steps():
    sim = polyform.Simulation(polyform.load(config_doc("hexagon", sim={"duration": 200.0})), model="point-mass")
    sim.step(60 * 60)  # 60 s: on the way to the goal (80, 80), centroid near (61, 61)
    sim.set_goal(-90.0, -90.0)
    assert tuple(sim.goal) == (-90.0, -90.0)
    sim.fail(3)
    failed_at = sim.positions[3]
    assert not sim.active[3] and sim.active.sum() == 5
    with pytest.raises(ValueError, match="already failed"):
        sim.fail(3)
    with pytest.raises(IndexError):
        sim.fail(6)
    while not sim.done:
        sim.step(600)
    s = sim.sample()
    # The five survivors went back to the new goal (about 200 m away) and form a regular pentagon
    # around it (measured at 200 s: centroid 2e-5 m from it, polygon error 2e-7, closest pair 20.0 m).
    assert np.linalg.norm(s["centroid"] - np.array([-90.0, -90.0])) < 0.5
    assert s["active"] == 5 and s["shape"] == "5+0"
    assert s["polygon_error"] < 0.01
    assert np.array_equal(sim.positions[3], failed_at)  # a failed point mass stops at once and stays


def ticks_during(call) -> tuple[int, float]:
    """Ticks a Python thread counted in the middle 80 % of call() (with the GIL held through
    the call, it could count none there), and the call's wall time."""
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.perf_counter())

    thread = threading.Thread(target=count)
    thread.start()
    try:
        time.sleep(0.05)
        start = time.perf_counter()
        call()
        end = time.perf_counter()
    finally:
        stop.set()
        thread.join()
    margin = 0.1 * (end - start)
    return len([t for t in ticks if start + margin < t < end - margin]), end - start


def test_stepping_releases_the_gil():
    sim = polyform.Simulation(polyform.load(config_doc("hexagon", sim={"duration": 150.0})), model="bullet")
    inside, wall = ticks_during(lambda: sim.step(4000))  # about 67 s simulated: 0.3-1 s of wall time
    assert wall > 0.1
    assert inside > 1000, (inside, wall)


def test_run_releases_the_gil(tmp_path):
    experiment = polyform.load(config_doc("hexagon", sim={"duration": 100.0}))  # Bullet, no pictures
    inside, wall = ticks_during(lambda: polyform.run(experiment, out=str(tmp_path / "run")))
    assert wall > 0.1
    assert inside > 1000, (inside, wall)


def test_a_simulation_stepping_in_another_thread_refuses_other_use():
    sim = polyform.Simulation(polyform.load(config_doc("hexagon", sim={"duration": 150.0})), model="bullet")
    started = threading.Event()
    errors = []

    def step():
        started.set()
        try:
            sim.step(9000)  # the whole 150 s: a few seconds of wall time
        except Exception as e:  # noqa: BLE001 (reported by the assertion below)
            errors.append(e)

    thread = threading.Thread(target=step)
    thread.start()
    started.wait()
    time.sleep(0.2)
    try:
        for use in (lambda: sim.positions, lambda: sim.t, lambda: sim.sample(), lambda: sim.step(1),
                    lambda: sim.set_goal(0.0, 0.0), lambda: sim.fail(0), lambda: sim.contacts):
            with pytest.raises(RuntimeError, match="stepping in another thread"):
                use()
    finally:
        thread.join()
    assert errors == []
    assert sim.steps == 9000 and sim.done  # none of the refused calls changed anything
    assert sim.active.all()


def test_threads_change_no_result_and_a_bad_count_is_refused():
    e = polyform.load({"robots": {"count": 4}, "sim": {"duration": 1.0}, "plan": {"max_acceleration": "robot"},
                       "render": {"enabled": False}})
    one = polyform.Simulation(e, threads=1)
    two = polyform.Simulation(e, threads=2)
    one.step(30)
    two.step(30)
    assert (one.positions == two.positions).all()
    with pytest.raises(ValueError, match="threads: expected 1 ... 64, got 0"):
        polyform.Simulation(e, threads=0)
