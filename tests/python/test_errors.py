"""Errors from Python as from the CLI, never crashes: a failure while running, an output folder
that is not polyform's, and Ctrl-C (SIGINT) in a long step() or run()."""
import json
import os
import signal
import threading

import pytest

import polyform

NON_FINITE = {"law": {"k_c1": 1e306}, "sim": {"model": "point-mass"}, "render": {"enabled": False}}


def sigint_in(seconds: float) -> threading.Timer:
    """SIGINT to this process after `seconds`, as Ctrl-C in a terminal sends it."""
    timer = threading.Timer(seconds, os.kill, args=(os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def test_a_non_finite_state_is_a_run_error_naming_the_robot_and_the_time():
    sim = polyform.Simulation(polyform.load(NON_FINITE))
    with pytest.raises(polyform.RunError, match=r"robot 0 has a non-finite state at t = [0-9.]+ s") as err:
        sim.step(600)
    assert isinstance(err.value, RuntimeError)
    # Issue 24, defect 8: afterwards it says so (a ValueError about vector sizes before).
    for again in (lambda: sim.step(), sim.sample):
        with pytest.raises(polyform.RunError, match="failed and cannot go on.*non-finite state"):
            again()


def test_run_keeps_what_a_failed_run_recorded(tmp_path):
    out = tmp_path / "nan"
    with pytest.raises(polyform.RunError, match="non-finite state"):
        polyform.run(polyform.load(NON_FINITE), out=str(out))
    assert not out.exists()
    failed = json.loads((tmp_path / "nan.partial" / "failed.json").read_text())
    assert "non-finite state" in failed["error"]
    assert (tmp_path / "nan.partial" / "trajectory.csv").exists()


def test_a_folder_that_is_not_an_output_is_refused_and_kept(tmp_path):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "thesis.tex").write_text("precious")
    with pytest.raises(polyform.OutputError, match="not a polyform output folder") as err:
        polyform.run(polyform.load({"sim": {"model": "point-mass", "duration": 1.0}}), out=str(mine))
    assert isinstance(err.value, ValueError)
    assert str(mine) in str(err.value)
    assert (mine / "thesis.tex").read_text() == "precious"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mine"]


def test_ctrl_c_stops_a_long_step_between_two_steps():
    sim = polyform.Simulation(polyform.load({"sim": {"duration": 150.0}, "plan": {"max_acceleration": "robot"}}),
                              model="bullet")
    timer = sigint_in(1.0)  # well after step() has begun, however busy the machine
    try:
        with pytest.raises(KeyboardInterrupt):
            sim.step(10**8)  # hours of wall time unless the signal stops it
    finally:
        timer.join()
    taken = sim.steps
    assert 0 < taken < 10**8
    assert sim.t == pytest.approx(taken / 60.0)
    sim.step(2)  # the simulation is whole and steps on
    assert sim.steps == taken + 2


def test_ctrl_c_stops_run_at_a_sample_keeping_the_partial_folder(tmp_path):
    out = tmp_path / "long"
    experiment = polyform.load({"sim": {"duration": 3000.0}, "render": {"enabled": False},
                                "plan": {"max_acceleration": "robot"}})  # Bullet: minutes
    timer = sigint_in(1.0)
    try:
        with pytest.raises(KeyboardInterrupt, match=r"interrupted by SIGINT at t = [0-9.]+ s; .*long\.partial"):
            polyform.run(experiment, out=str(out))
    finally:
        timer.join()
    assert not out.exists()
    marker = json.loads((tmp_path / "long.partial" / "interrupted.json").read_text())
    assert marker["signal"] == "SIGINT" and marker["interrupted"] is True
    assert 0.0 < marker["sim_time_s"] < 3000.0
    # Every file ends on a whole sample: one timeseries row per sample up to the stop.
    rows = (tmp_path / "long.partial" / "timeseries.csv").read_text().splitlines()
    assert len(rows) == 1 + marker["samples"]

    # The next run of the same folder removes the stale one, says so, and succeeds.
    with pytest.warns(UserWarning, match=r"removed .*long\.partial, left by a run interrupted by SIGINT"):
        metrics = polyform.run(polyform.load({"sim": {"model": "point-mass", "duration": 2.0}}), out=str(out))
    assert metrics["sim_time_s"] == pytest.approx(2.0)
    assert (out / "metrics.json").exists() and not (tmp_path / "long.partial").exists()
