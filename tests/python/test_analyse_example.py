"""examples/analyse_run.py on a short point-mass run written by the CLI."""
import json
import subprocess
import sys

from conftest import SOURCE_DIR, cli, config

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def test_analyse_run_plots_a_run(tmp_path):
    run = tmp_path / "obstacle"
    result = cli("run", str(config("obstacle")), "--model", "point-mass", "--duration", "80", "--no-render",
                 "--out", str(run), "--quiet")
    assert result.returncode == 0, result.stderr
    out = tmp_path / "analysis.png"
    done = subprocess.run([sys.executable, str(SOURCE_DIR / "examples" / "analyse_run.py"), str(run), "--out", str(out)],
                          capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr
    data = out.read_bytes()
    assert data.startswith(PNG_SIGNATURE)
    width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    assert (width, height) == (900, 650)
    assert "closest pair" in done.stdout and "obstacle clearance" in done.stdout
    # The example's own reading of timeseries.csv agrees with the run's metrics.json.
    metrics = json.loads((run / "metrics.json").read_text())
    assert metrics["formation_time_s"] is not None  # formed past the obstacle, at about 63 s
    assert f"formed at {metrics['formation_time_s']:.1f} s" in done.stdout, done.stdout
    assert f"closest pair {metrics['min_robot_distance_m']:.2f} m" in done.stdout, done.stdout


def test_analyse_run_refuses_a_folder_that_is_not_a_run(tmp_path):
    done = subprocess.run([sys.executable, str(SOURCE_DIR / "examples" / "analyse_run.py"), str(tmp_path)],
                          capture_output=True, text=True, check=False)
    assert done.returncode == 2
    assert "no timeseries.csv" in done.stderr
