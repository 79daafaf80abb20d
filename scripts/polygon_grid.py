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
import statistics

from gridlib import (CLOSER_THAN_3, CLOSEST, CONTACT, FEED, N, add_common, contact, main, of_runs, regular, run_cells,
                     run_new, seed_range)



def run(polyform, out_root, agents, n, side, feed, seed):
    def edit(doc):
        doc.setdefault("physics", {})["feed"] = feed
        if agents:
            doc["plan"]["agents"] = agents

    return run_new(polyform, out_root, f"n{n:02d}_s{side:g}_{feed}_{seed}" + (f"_{agents}" if agents else ""),
                   ["--robots", str(n), "--side", f"{side:g}", "--seed", str(seed)], edit)


def parser():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--robots", type=int, nargs="+", default=[4, 8, 12, 16, 20])
    ap.add_argument("--sides", type=float, nargs="+", default=[8, 12, 20, 40])
    ap.add_argument("--feeds", nargs="+", default=["virtual", "measured"])
    ap.add_argument("--seeds", type=seed_range, default=seed_range("301-305"))
    ap.add_argument("--agents", help="plan.agents instead of what polyform new writes (point, unicycle)")
    add_common(ap, "polygon_grid")
    return ap


def stats(a):
    """Runs what is missing; one dict per (N, side, feed) cell."""
    cells = [(n, s, f) for n in a.robots for s in a.sides for f in a.feeds]
    by_cell = run_cells(cells, a.seeds, a.jobs, lambda *job: run(a.polyform, a.out, a.agents, *job))
    out = []
    for (n, s, f) in cells:
        ms = by_cell[(n, s, f)]
        times = [m["formation_time_s"] for m in ms if m.get("formation_time_s") is not None]
        track = [m["tracking_error_max_m"] for m in ms] if f == "virtual" else []
        out.append({
            "n": n, "side": s, "feed": f, "runs": len(ms),
            "regular": sum(regular(m, n, s) for m in ms),
            "contact": sum(contact(m) for m in ms),
            "closest": min(m["min_robot_distance_m"] for m in ms),
            "closer_than_3": sum(m["min_robot_distance_m"] < 3.0 for m in ms),
            "formation_median": statistics.median(times) if len(times) * 2 > len(ms) else None,
            "track_median": statistics.median(track) if track else None,
            "track_worst": max(track) if track else None,
            "track_within_1m": sum(t <= 1.0 for t in track) if track else None,
        })
    return out


COLUMNS = [  # the table: (header, cell of a stats() row)
    N,
    ("side (m)", lambda r: f"{r['side']:g}"),
    FEED,
    of_runs("regular", "regular"),
    CONTACT,
    CLOSEST,
    CLOSER_THAN_3,
    ("tracking max: median / worst (m)",
     lambda r: "-" if r["track_worst"] is None else f"{r['track_median']:.2f} / {r['track_worst']:.2f}"),
    ("runs tracking <= 1 m",
     lambda r: "-" if r["track_within_1m"] is None else f"{r['track_within_1m']}/{r['runs']}"),
    ("formation median (s)", lambda r: "-" if r["formation_median"] is None else f"{r['formation_median']:.1f}"),
]


if __name__ == "__main__":
    main(parser, stats, COLUMNS)
