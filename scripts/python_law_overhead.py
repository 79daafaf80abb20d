#!/usr/bin/env python3
"""Time per control step of a Python law against the C++ law, on point masses.

    PYTHONPATH=build/python python3 scripts/python_law_overhead.py [--repeats 9]

For N = 6 (configs/printed_hexagon.json), 100 and 1000 robots (configs/swarm_points_1000.json,
the 100 in a box of the same density, barrier off so that the numpy law is the same law), three
simulations of one experiment step in turns: the C++ paper law; a Python law that returns zeros
(what calling into Python costs: the LawState's arrays, the call, reading the result back); and
the paper's law in numpy (examples/numpy_paper_law.py). Each repeat times a block of steps per
simulation; printed: the median time per step and the range over the repeats, in microseconds.
The overhead is the numpy law's step less the C++ law's step in the same repeat (the two give the
same trajectory); the zeros law's whole step (its robots stay at rest) bounds what the calling
alone costs.
"""
import argparse
import json
import pathlib
import statistics
import sys
import time

import numpy as np

import polyform

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "examples"))
from numpy_paper_law import paper_law  # noqa: E402


def experiment(n: int) -> polyform.Experiment:
    if n == 6:
        doc = json.loads((ROOT / "configs" / "printed_hexagon.json").read_text())
    else:
        doc = json.loads((ROOT / "configs" / "swarm_points_1000.json").read_text())
        half = 250.0 * (n / 1000) ** 0.5  # the same density
        doc["robots"]["count"] = n
        doc["robots"]["placement"]["half_extent"] = [half, half]
        doc["law"]["barrier_range"] = 0.0
    doc["sim"] = {"model": "point-mass", "duration": 1e4}
    doc["render"] = {"enabled": False}
    return polyform.load(doc)


def per_step(sim: polyform.Simulation, steps: int) -> float:
    start = time.perf_counter()
    sim.step(steps)
    return (time.perf_counter() - start) / steps * 1e6


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=9)
    args = parser.parse_args()
    print("| robots | C++ paper law (us/step) | paper's law in numpy | overhead (numpy - C++) | a law returning zeros |")
    print("|---|---|---|---|---|")
    for n, steps in ((6, 600), (100, 200), (1000, 30)):
        e = experiment(n)
        laws = {"cpp": None, "zeros": lambda s: np.zeros((len(s.positions), 2)), "numpy": paper_law(e.to_dict()["law"])}
        sims = {name: polyform.Simulation(e, law=law) for name, law in laws.items()}
        times = {name: [] for name in sims}
        for name, sim in sims.items():
            per_step(sim, steps)  # warm up: lists, caches
        for _ in range(args.repeats):
            for name, sim in sims.items():
                times[name].append(per_step(sim, steps))

        def cell(name):
            t = times[name]
            return f"{statistics.median(t):.1f} ({min(t):.1f}-{max(t):.1f})"

        overhead = [z - c for z, c in zip(times["numpy"], times["cpp"])]  # the same repeat's blocks
        print(f"| {n} | {cell('cpp')} | {cell('numpy')} | {statistics.median(overhead):.1f} "
              f"({min(overhead):.1f}-{max(overhead):.1f}) | {cell('zeros')} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
