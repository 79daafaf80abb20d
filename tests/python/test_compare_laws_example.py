"""examples/compare_laws.py: a law defined in Python against the paper's, on the same seeds."""
import subprocess
import sys

from conftest import SOURCE_DIR

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def test_compare_laws_runs_both_laws_and_plots_them(tmp_path):
    out = tmp_path / "laws.png"
    done = subprocess.run([sys.executable, str(SOURCE_DIR / "examples" / "compare_laws.py"), "--seeds", "2",
                           "--duration", "40", "--out", str(out)], capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr
    assert out.read_bytes().startswith(PNG_SIGNATURE)
    # Measured: the ring option forms at 15.0 and 16.0 s, AngleSlots at 7.0 and 7.5 s.
    assert "paper (ring option): formed in 2 of 2" in done.stdout, done.stdout
    assert "AngleSlots (Python): formed in 2 of 2" in done.stdout, done.stdout
    for line in done.stdout.splitlines():
        if "seed" in line and "closest pair" in line:
            assert float(line.split("closest pair ")[1].split(" m")[0]) >= 3.0, line  # the 3 m start kept
