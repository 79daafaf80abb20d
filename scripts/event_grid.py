#!/usr/bin/env python3
"""A robot fails, or one joins, at a random time and place: does the polygon re-form?

For each seed, `polyform new --robots N --side S --seed K` writes the experiment (free space,
start box around (-90, -90), goal (80, 80)), and one event is added, drawn from the seed alone:
  fail  robot k (any of the N) fails at a time uniform in [20, 120] s;
  join  a robot joins at rest at a time uniform in [20, 120] s, at a point 15-40 m outside
        the ring around the goal in a random direction, facing a random way.
The run lasts until 90 s after the event (at least as long as `new` writes). Prints one
markdown row per (event, N, feed): runs with one regular (N-1)- or (N+1)-gon (error <= 0.02,
side within 2 %) 60 s after the event and at the end, runs with a contact, the closest pair, and
on the virtual feed the worst tracking error. Runs go to renders/event_grid/ (resumable).

  scripts/event_grid.py --events fail join --robots 6 12 --seeds 6000-6099 --jobs 2
"""
import argparse
import csv
import json
import math
import os
import random

from gridlib import (CLOSEST, CONTACT, FEED, TRACKING, N, add_common, contact, field, main, of_runs, regular,
                     run_cells, run_new, seed_range)

GOAL = (80.0, 80.0)
SETTLE = 60.0  # s after the event at which the polygon is judged



def event_for(kind, seed, n, side):
    rng = random.Random(seed * 7 + (1 if kind == "join" else 0))
    t = round(rng.uniform(20.0, 120.0), 1)
    if kind == "fail":
        return {"time": t, "type": "fail", "robot": rng.randrange(n)}
    R = side / (2 * math.sin(math.pi / n))
    a, d = rng.uniform(0, 2 * math.pi), R + rng.uniform(15.0, 40.0)
    return {"time": t, "type": "join", "position": [round(GOAL[0] + d * math.cos(a), 2),
                                                      round(GOAL[1] + d * math.sin(a), 2)],
            "theta": round(rng.uniform(-math.pi, math.pi), 3)}


def run(a, kind, n, feed, seed):
    name = f"{kind}_n{n:02d}_{feed}_{seed}"

    def edit(doc):
        ev = event_for(kind, seed, n, a.side)
        doc["events"] = [ev]
        doc["sim"]["duration"] = max(doc["sim"]["duration"], ev["time"] + SETTLE + 30.0)
        doc["sim"]["model"] = "bullet"
        doc.setdefault("physics", {})["feed"] = feed

    m = run_new(a.polyform, a.out, name, ["--robots", str(n), "--side", f"{a.side:g}", "--seed", str(seed)], edit)
    out = os.path.join(a.out, name)
    with open(out + ".json") as f:
        ev = json.load(f)["events"][0]
    k = n - 1 if kind == "fail" else n + 1
    settled = None
    with open(os.path.join(out, "timeseries.csv")) as f:
        for row in csv.DictReader(f):
            if float(row["t"]) >= ev["time"] + SETTLE - 1e-9:
                settled = row["shape"] == f"{k}+0" and float(row["polygon_error"]) <= 0.02
                break
    return m, k, bool(settled), ev["time"]


def parser():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--events", nargs="+", default=["fail", "join"], choices=["fail", "join"])
    ap.add_argument("--robots", type=int, nargs="+", default=[6, 12])
    ap.add_argument("--side", type=float, default=20.0)
    ap.add_argument("--feeds", nargs="+", default=["virtual", "measured"])
    ap.add_argument("--seeds", type=seed_range, default=seed_range("6000-6009"))
    add_common(ap, "event_grid")
    return ap


def stats(a):
    """Runs what is missing; one dict per (event, N, feed) cell."""
    cells = [(e, n, f) for e in a.events for n in a.robots for f in a.feeds]
    by_cell = run_cells(cells, a.seeds, a.jobs, lambda *job: run(a, *job))
    out = []
    for cell in cells:
        e, n, f = cell
        rs = by_cell[cell]
        out.append({
            "event": e, "n": n, "feed": f, "runs": len(rs),
            "settled": sum(s for _, _, s, _ in rs),
            # Misses whose event came at 60 s or later (the formation near or at the goal).
            "late_misses": sum(not s and t >= 60.0 for _, _, s, t in rs),
            "end": sum(regular(m, k, a.side) for m, k, _, _ in rs),
            "contact": sum(contact(m) for m, _, _, _ in rs),
            "closest": min(m["min_robot_distance_m"] for m, _, _, _ in rs),
            "track_worst": max(m["tracking_error_max_m"] for m, _, _, _ in rs) if f == "virtual" else None,
            "track_within_1m": sum(m["tracking_error_max_m"] <= 1.0 for m, _, _, _ in rs) if f == "virtual" else None,
        })
    return out


COLUMNS = [  # the table: (header, cell of a stats() row)
    field("event"),
    N,
    FEED,
    of_runs(f"regular {SETTLE:g} s after the event", "settled"),
    of_runs("regular at the end", "end"),
    CONTACT,
    CLOSEST,
    TRACKING,
]


if __name__ == "__main__":
    main(parser, stats, COLUMNS)
