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
import subprocess

from gridlib import add_common, run_cells, seed_range, tracking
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
    out = os.path.join(a.out, f"{kind}_n{n:02d}_{feed}_{seed}")
    config = out + ".json"
    if not os.path.exists(os.path.join(out, "metrics.json")):
        made = subprocess.run([a.polyform, "new", "--robots", str(n), "--side", f"{a.side:g}", "--seed", str(seed)],
                              check=True, capture_output=True, text=True)
        doc = json.loads(made.stdout)
        ev = event_for(kind, seed, n, a.side)
        doc["events"] = [ev]
        doc["sim"]["duration"] = max(doc["sim"]["duration"], ev["time"] + SETTLE + 30.0)
        doc["sim"]["model"] = "bullet"
        doc.setdefault("physics", {})["feed"] = feed
        doc["render"] = {"enabled": False}
        os.makedirs(a.out, exist_ok=True)
        with open(config, "w") as f:
            json.dump(doc, f)
        subprocess.run([a.polyform, "run", config, "--quiet", "--out", out], check=True)
    with open(config) as f:
        ev = json.load(f)["events"][0]
    with open(os.path.join(out, "metrics.json")) as f:
        m = json.load(f)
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
            "end": sum(m["shape_final"] == f"{k}+0" and m["polygon_error_final"] <= 0.02 and
                       abs(m["polygon_side_final_m"] - a.side) <= 0.02 * a.side for m, k, _, _ in rs),
            "contact": sum((m.get("robot_contacts") or 0) + (m.get("obstacle_contacts") or 0) > 0 for m, _, _, _ in rs),
            "closest": min(m["min_robot_distance_m"] for m, _, _, _ in rs),
            "track_worst": max(m["tracking_error_max_m"] for m, _, _, _ in rs) if f == "virtual" else None,
            "track_within_1m": sum(m["tracking_error_max_m"] <= 1.0 for m, _, _, _ in rs) if f == "virtual" else None,
        })
    return out


def table(rows):
    lines = [f"| event | N | feed | regular {SETTLE:g} s after the event | regular at the end | runs with a contact | "
             "closest pair (m) | runs tracking <= 1 m (worst, m) |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        track = tracking(r["track_within_1m"], r["runs"], r["track_worst"])
        lines.append(f"| {r['event']} | {r['n']} | {r['feed']} | {r['settled']}/{r['runs']} | {r['end']}/{r['runs']} | "
                     f"{r['contact']} | {r['closest']:.2f} | {track} |")
    return lines


def main():
    print("\n".join(table(stats(parser().parse_args()))), flush=True)


if __name__ == "__main__":
    main()
