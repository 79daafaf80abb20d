#!/usr/bin/env python3
"""Regular polygons of many sizes on the physical robots, as a new user writes them.

For every robot count N and side S asked for, `polyform new --robots N --side S` writes the
experiment (the gain rule's law and the plan the robots can follow; random starts in its box
around (-90, -90), goal (80, 80)), and each start runs with both feeds. Prints one markdown
table row per (N, S, feed): regular (one N-gon, error <= 0.02, side within 2 %), runs with a
contact, the closest pair, the virtual feed's worst tracking error and how many runs stayed
within 1 m, and the median formation time. Runs go to renders/polygon_grid/ (resumable).

  scripts/polygon_grid.py --robots 4 8 12 16 20 --sides 8 12 20 40 --seeds 301-305 --jobs 2
"""
import argparse
import concurrent.futures as cf
import json
import os
import statistics
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def seed_range(text):
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi or lo) + 1))


def run(polyform, out_root, agents, n, side, feed, seed):
    out = os.path.join(out_root, f"n{n:02d}_s{side:g}_{feed}_{seed}" + (f"_{agents}" if agents else ""))
    if not os.path.exists(os.path.join(out, "metrics.json")):
        made = subprocess.run([polyform, "new", "--robots", str(n), "--side", f"{side:g}", "--seed", str(seed)],
                              check=True, capture_output=True, text=True)
        doc = json.loads(made.stdout)
        doc.setdefault("physics", {})["feed"] = feed
        if agents:
            doc["plan"]["agents"] = agents
        doc["render"] = {"enabled": False}
        os.makedirs(out_root, exist_ok=True)
        config = out + ".json"
        with open(config, "w") as f:
            json.dump(doc, f)
        subprocess.run([polyform, "run", config, "--quiet", "--out", out], check=True)
    with open(os.path.join(out, "metrics.json")) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--robots", type=int, nargs="+", default=[4, 8, 12, 16, 20])
    ap.add_argument("--sides", type=float, nargs="+", default=[8, 12, 20, 40])
    ap.add_argument("--feeds", nargs="+", default=["virtual", "measured"])
    ap.add_argument("--seeds", type=seed_range, default=seed_range("301-305"))
    ap.add_argument("--agents", help="plan.agents instead of what polyform new writes (point, unicycle)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--polyform", default=os.path.join(REPO, "build", "polyform"))
    ap.add_argument("--out", default=os.path.join(REPO, "renders", "polygon_grid"))
    a = ap.parse_args()
    cells = [(n, s, f) for n in a.robots for s in a.sides for f in a.feeds]
    jobs = [(n, s, f, seed) for (n, s, f) in cells for seed in a.seeds]
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        results = list(ex.map(lambda j: run(a.polyform, a.out, a.agents, *j), jobs))
    by_cell = {}
    for job, m in zip(jobs, results):
        by_cell.setdefault(job[:3], []).append(m)
    print("| N | side (m) | feed | regular | runs with a contact | closest pair (m) | "
          "tracking max: median / worst (m) | runs tracking <= 1 m | formation median (s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for (n, s, f) in cells:
        ms = by_cell[(n, s, f)]
        regular = sum(m["shape_final"] == f"{n}+0" and m["polygon_error_final"] <= 0.02 and
                      abs(m["polygon_side_final_m"] - s) <= 0.02 * s for m in ms)
        contact = sum((m.get("robot_contacts") or 0) + (m.get("obstacle_contacts") or 0) > 0 for m in ms)
        closest = min(m["min_robot_distance_m"] for m in ms)
        times = [m["formation_time_s"] for m in ms if m.get("formation_time_s") is not None]
        formed = f"{statistics.median(times):.1f}" if len(times) * 2 > len(ms) else "-"
        if f == "virtual":
            track = [m["tracking_error_max_m"] for m in ms]
            tracking = f"{statistics.median(track):.2f} / {max(track):.2f}"
            within = f"{sum(t <= 1.0 for t in track)}/{len(ms)}"
        else:
            tracking, within = "-", "-"
        print(f"| {n} | {s:g} | {f} | {regular}/{len(ms)} | {contact} | {closest:.2f} | {tracking} | {within} | {formed} |")
    sys.stdout.flush()


if __name__ == "__main__":
    main()
