#!/usr/bin/env python3
"""The polygon through obstacles, as a new user writes it: generated layouts, both pulls.

Cases (one layout per seed, from the seed alone):
  clutter  1 to 5 cylinders (radius 3-9 m) along the path from a random start (150-260 m
           from a random goal within 40 m of the origin, in a random direction), up to 15 m
           off it, none within 30 m of the start or on the final ring;
  gate     two cylinders of radius 5 m across the path at the origin (start box at (-90, -90),
           goal (80, 80)), the gap between them FRAC (default 0.6) of the ring's diameter.
`polyform new --robots N --side S --obstacle ...` writes each experiment (its law has
law.gamma_route "around_obstacles"); the "straight" rows are the same experiments with the
printed pull (law.gamma_route "straight"). Prints one markdown row per (case, N, model, feed,
pull): re-formed (one N-gon, error <= 0.02, side within 2 %), runs that end with a robot apart
(held behind an obstacle or still on its way), runs with a contact, the least footprint
clearance and the closest pair, and on the virtual feed the runs tracking within 1 m. Runs go
to renders/obstacle_grid/ (resumable).

  scripts/obstacle_grid.py --cases clutter gate --robots 6 12 --seeds 5000-5099 --jobs 2
"""
import argparse
import math
import random

from gridlib import (CLOSER_THAN_3, CLOSEST, CONTACT, FEED, TRACKING, N, add_common, contact, field, main, of_runs,
                     regular, run_cells, run_new, seed_range)



def ring_radius(n, side):
    return side / (2 * math.sin(math.pi / n))


def clutter(seed, n, side):
    """(start, goal, obstacles) of the clutter case for this seed."""
    rng = random.Random(seed)
    R = ring_radius(n, side)
    ang = rng.uniform(0, 2 * math.pi)
    dist = rng.uniform(150, 260)
    goal = (rng.uniform(-40, 40), rng.uniform(-40, 40))
    start = (goal[0] - dist * math.cos(ang), goal[1] - dist * math.sin(ang))
    k = rng.randint(1, 5)
    obs = []
    for _ in range(1000):
        if len(obs) == k:
            break
        f, off, r = rng.uniform(0.15, 0.85), rng.uniform(-15, 15), rng.uniform(3, 9)
        x = start[0] + f * (goal[0] - start[0]) - off * math.sin(ang)
        y = start[1] + f * (goal[1] - start[1]) + off * math.cos(ang)
        if math.hypot(x - goal[0], y - goal[1]) < R + r + 12 or math.hypot(x - start[0], y - start[1]) < r + 30:
            continue
        if any(math.hypot(x - o[0], y - o[1]) < r + o[2] + 6 for o in obs):
            continue
        obs.append((round(x, 2), round(y, 2), round(r, 2)))
    return start, goal, obs


def gate(n, side, frac, post=5.0):
    off = frac * ring_radius(n, side) + post  # half the gap, plus the post's radius
    u = (math.sqrt(0.5), -math.sqrt(0.5))  # across the path from (-90, -90) to (80, 80)
    return (-90.0, -90.0), (80.0, 80.0), [(round(off * u[0], 3), round(off * u[1], 3), post),
                                          (round(-off * u[0], 3), round(-off * u[1], 3), post)]


def run(a, case, n, model, feed, pull, seed):
    start, goal, obs = clutter(seed, n, a.side) if case == "clutter" else gate(n, a.side, a.frac)
    args = ["--robots", str(n), "--side", f"{a.side:g}", "--seed", str(seed),
            "--start", "%g,%g" % start, "--goal", "%g,%g" % goal, "--duration", str(a.duration)]
    for o in obs:
        args += ["--obstacle", "%g,%g,%g" % o]

    def edit(doc):
        doc["law"]["gamma_route"] = pull
        doc["sim"]["model"] = model
        if model == "bullet":
            doc.setdefault("physics", {})["feed"] = feed

    return run_new(a.polyform, a.out, f"{case}_n{n:02d}_{model}_{feed}_{pull}_{seed}", args, edit)


def parser():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", nargs="+", default=["clutter", "gate"], choices=["clutter", "gate"])
    ap.add_argument("--robots", type=int, nargs="+", default=[6, 12])
    ap.add_argument("--side", type=float, default=20.0)
    ap.add_argument("--frac", type=float, default=0.6, help="gate: the gap as a fraction of the ring's diameter")
    ap.add_argument("--models", nargs="+", default=["bullet"], choices=["bullet", "point-mass"])
    ap.add_argument("--feeds", nargs="+", default=["virtual", "measured"])
    ap.add_argument("--pulls", nargs="+", default=["around_obstacles"], choices=["around_obstacles", "straight"])
    ap.add_argument("--seeds", type=seed_range, default=seed_range("5000-5009"))
    ap.add_argument("--duration", type=float, default=250.0)
    add_common(ap, "obstacle_grid")
    return ap


def stats(a):
    """Runs what is missing; one dict per (case, N, model, feed, pull) cell."""
    cells = [(c, n, m, f, p) for c in a.cases for n in a.robots for m in a.models
             for f in (a.feeds if m == "bullet" else ["-"]) for p in a.pulls]
    by_cell = run_cells(cells, a.seeds, a.jobs, lambda *job: run(a, *job))
    out = []
    for cell in cells:
        c, n, m, f, p = cell
        ms = by_cell[cell]
        out.append({
            "case": c, "n": n, "model": m, "feed": f, "pull": p, "runs": len(ms),
            "formed": sum(regular(x, n, a.side) for x in ms),
            "apart": sum(x["shape_final"] != f"{n}+0" for x in ms),
            # One polygon of all N, but above the error bound at the end (still settling).
            "settling": sum(x["shape_final"] == f"{n}+0" and x["polygon_error_final"] > 0.02 for x in ms),
            "contact": sum(contact(x) for x in ms) if m == "bullet" else None,
            "clearance": min(x["min_obstacle_clearance_m"] for x in ms),
            "closest": min(x["min_robot_distance_m"] for x in ms),
            "closer_than_3": sum(x["min_robot_distance_m"] < 3.0 for x in ms),
            "track_within_1m": sum(x["tracking_error_max_m"] <= 1.0 for x in ms) if f == "virtual" else None,
            "track_worst": max(x["tracking_error_max_m"] for x in ms) if f == "virtual" else None,
        })
    return out


COLUMNS = [  # the table: (header, cell of a stats() row)
    field("case"),
    N,
    field("model"),
    FEED,
    field("pull"),
    of_runs("re-formed", "formed"),
    field("a robot apart at the end", "apart"),
    CONTACT,
    ("least clearance (m)", lambda r: f"{r['clearance']:.2f}"),
    CLOSEST,
    CLOSER_THAN_3,
    TRACKING,
]


if __name__ == "__main__":
    main(parser, stats, COLUMNS)
