#!/usr/bin/env python3
"""Define a formation law in Python, run it and the paper's law on the same starts, and plot both.

    PYTHONPATH=build/python python3 examples/compare_laws.py --seeds 5 --out /tmp/laws.png

The law defined here, AngleSlots, is a plain displacement law: when the set of active robots
changes, the robots are given the vertices of the regular N-gon of side 20 m around the centre
point in the order of their angles about it, and each is pulled to its own vertex,
u_i = -k_p (q_i - q_c - c_i) - k_v (p_i - p_c). The paper's law is configs/hexagon.json's (the
ring option, with its barrier). Both run from the same experiment, seed by seed, on point masses
through the same plan limits. Printed: each law's formation time per seed (the polygon error
stays <= 0.05 from then on) and closest pair; plotted: the polygon error against time.
"""
import argparse
import json
import pathlib
import statistics
import sys

import matplotlib

matplotlib.use("Agg")  # headless: before pyplot is imported
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import polyform  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
FORMED_POLYGON_ERROR = 0.05  # metrics.json's formation threshold


class AngleSlots:
    """Vertices given in angle order about q_c; re-given when a robot fails or joins."""

    def __init__(self, side: float, k_p: float = 0.2, k_v: float = 1.0):
        self.side, self.k_p, self.k_v = side, k_p, k_v
        self.ids = None
        self.slots = None

    def __call__(self, state):
        q, p, n = state.positions, state.velocities, len(state.positions)
        if self.ids is None or not np.array_equal(self.ids, state.ids):
            rel = q - state.centre
            angle = np.arctan2(rel[:, 1], rel[:, 0])
            order = np.argsort(angle)
            radius = self.side / (2.0 * np.sin(np.pi / n)) if n > 1 else 0.0
            vertex = angle[order[0]] + 2.0 * np.pi * np.arange(n) / n  # the first robot's direction first
            self.slots = np.empty((n, 2))
            self.slots[order] = radius * np.stack([np.cos(vertex), np.sin(vertex)], axis=1)
            self.ids = state.ids.copy()
        return -self.k_p * (q - state.centre - self.slots) - self.k_v * (p - state.centre_velocity)


def run(experiment, law, every: int):
    """(times, polygon errors, closest pair) of one run, sampled every `every` steps."""
    sim = polyform.Simulation(experiment, law=law)
    times, errors, closest = [], [], np.inf
    while not sim.done:
        sim.step(every)
        s = sim.sample()
        times.append(s["t"])
        errors.append(s["polygon_error"])
        closest = min(closest, s["min_robot_distance"])
    return np.array(times), np.array(errors), closest


def formation_time(times, errors):
    formed = errors <= FORMED_POLYGON_ERROR
    if not formed[-1]:
        return None
    unformed = np.nonzero(~formed)[0]
    return float(times[unformed[-1] + 1]) if len(unformed) else float(times[0])


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=5, help="seeds 1..SEEDS (default 5)")
    parser.add_argument("--duration", type=float, default=150.0, help="s (default 150)")
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("compare_laws.png"))
    args = parser.parse_args()

    doc = json.loads((ROOT / "configs" / "hexagon.json").read_text())
    doc["sim"] = {"model": "point-mass", "duration": args.duration}
    doc["render"] = {"enabled": False}
    side = doc["law"]["side"]
    laws = {"paper (ring option)": lambda: None, "AngleSlots (Python)": lambda: AngleSlots(side)}
    colours = {"paper (ring option)": "tab:blue", "AngleSlots (Python)": "tab:orange"}

    fig, ax = plt.subplots(figsize=(9, 5))
    for name, make in laws.items():
        formed = []
        for seed in range(1, args.seeds + 1):
            doc["robots"]["placement"]["seed"] = seed
            e = polyform.load(doc)
            times, errors, closest = run(e, make(), every=max(1, round(0.5 / e.dt)))
            t = formation_time(times, errors)
            formed.append(t)
            shown = "not formed" if t is None else f"formed at {t:.1f} s"
            print(f"{name}: seed {seed} {shown}, closest pair {closest:.2f} m")
            ax.semilogy(times, errors, color=colours[name], alpha=0.6, label=name if seed == 1 else None)
        done = [t for t in formed if t is not None]
        median = f", median {statistics.median(done):.1f} s" if done else ""
        print(f"{name}: formed in {len(done)} of {len(formed)}{median}")
    ax.axhline(FORMED_POLYGON_ERROR, color="grey", linestyle="--", linewidth=1)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("polygon error")
    ax.set_title(f"configs/hexagon.json on point masses, seeds 1-{args.seeds}")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
