"""The polygon on the physical robots in general: the targets, measured by the grid
scripts on layouts, starts, goals, sizes and counts generated from seeds (scripts/reproduce.py
calls this; it writes the section of docs/REPRODUCTION.md).

The grids run what is missing and read what is there (renders/reproduction/<grid>/), so the
section is rebuilt from the same runs by `scripts/reproduce.py --report-only`.
"""
import json
import math
import os
import subprocess

import event_grid
import obstacle_grid
import polygon_grid
from gridlib import REPO, column_table, markdown, seed_range

# The grids the section runs, in order: (name, grid script, its folder under the root, its options
# before --seeds, which of section()'s seeds, a note after its command in the document).
GRIDS = [
    ("obstacle_pm", obstacle_grid, "obstacle_grid", ["--models", "point-mass", "--pulls", "straight",
                                                     "around_obstacles"], "obstacle", ""),
    ("obstacle_bullet", obstacle_grid, "obstacle_grid", ["--models", "bullet"], "obstacle", ""),
    ("event", event_grid, "event_grid", [], "event", ""),
    ("polygon", polygon_grid, "polygon_grid", [], "polygon", ""),
    # The formation-time target, on what `polyform new --robots 6 --side 20` writes, both feeds.
    ("formation", polygon_grid, "formation_grid", ["--robots", "6", "--sides", "20"], "formation",
     "   # the formation-time row, in <grid> formation_grid"),
]

GAINS_NS = [3, 4, 5, 6, 7, 8, 10, 12, 15, 20, 25, 30, 35, 40]
GAINS_SIDES = [5.79, 6, 8, 12, 20, 50, 100, 200]


def gains_grid(polyform):
    """(points with a stable verdict and --check-sim passing, points, refusal below the minimum)."""
    ok = 0
    for n in GAINS_NS:
        for s in GAINS_SIDES:
            r = subprocess.run([polyform, "gains", "--robots", str(n), "--side", f"{s:g}", "--check-sim"],
                               capture_output=True, text=True)
            ok += r.returncode == 0 and "linearisation: stable" in r.stderr and "simulation:" in r.stderr
    below = subprocess.run([polyform, "gains", "--robots", "6", "--side", "5"], capture_output=True, text=True)
    refused = below.returncode == 2 and "below the smallest" in below.stderr
    return ok, len(GAINS_NS) * len(GAINS_SIDES), refused, below.stderr.strip().splitlines()[-1]


def grid_args(module, out, polyform, jobs, extra):
    return module.parser().parse_args(extra + ["--out", out, "--polyform", polyform, "--jobs", str(jobs)])


def gate_figure(run_dir, dst):
    """Trails and final poses of one gate run, with the posts."""
    import csv
    import matplotlib.pyplot as plt
    with open(run_dir + ".json") as f:
        doc = json.load(f)
    paths = {}
    with open(os.path.join(run_dir, "trajectory.csv")) as f:
        for row in csv.DictReader(f):
            paths.setdefault(int(row["robot"]), []).append((float(row["x"]), float(row["y"])))
    fig, ax = plt.subplots(figsize=(6, 6))
    for o in doc["obstacles"]:
        ax.add_patch(plt.Circle(o["centre"], o["radius"], color="0.4"))
    for r, pts in sorted(paths.items()):
        xs, ys = zip(*pts)
        ax.plot(xs, ys, lw=0.8)
        ax.plot(xs[-1], ys[-1], "o", ms=4)
    ax.plot(*doc["goal"]["position"], "k+", ms=10)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title("Gate 0.6 x the ring's diameter, N = %d, Bullet (%s feed)" % (
        doc["robots"]["count"], doc.get("physics", {}).get("feed", "virtual")))
    fig.tight_layout()
    os.makedirs(os.path.dirname(dst), exist_ok=True)
    fig.savefig(dst, dpi=100)
    plt.close(fig)


def apart_detail(grid_dir, seeds):
    """Bullet obstacle runs that end with a robot apart: (between two obstacles, by one, elsewhere),
    judged from the robots' last positions (an obstacle counts within d_beta + 2 m of its surface)."""
    import csv
    import glob
    between = by_one = elsewhere = 0
    for metrics in glob.glob(os.path.join(grid_dir, "*_bullet_*_around_obstacles_*", "metrics.json")):
        run = os.path.dirname(metrics)
        if int(run.rsplit("_", 1)[1]) not in seeds:
            continue
        with open(metrics) as f:
            m = json.load(f)
        n = int(os.path.basename(run).split("_")[1][1:])
        if m["shape_final"] == f"{n}+0":
            continue
        with open(run + ".json") as f:
            doc = json.load(f)
        reach = doc["law"]["d_beta"] + 2.0
        last = {}
        with open(os.path.join(run, "trajectory.csv")) as f:
            for row in csv.DictReader(f):
                last[row["robot"]] = (float(row["x"]), float(row["y"]))
        most = max(sum(math.hypot(x - o["centre"][0], y - o["centre"][1]) - o["radius"] < reach
                       for o in doc["obstacles"]) for x, y in last.values())
        if most >= 2:
            between += 1
        elif most == 1:
            by_one += 1
        else:
            elsewhere += 1
    return between, by_one, elsewhere


def verdict(count, runs, need_fraction):
    need = math.ceil(need_fraction * runs)
    return "met" if count >= need else "missed by %d" % (need - count)


def measured_feed_misses(pg_rows, bu_rows, ev_rows):
    """The measured-feed cells that miss their target, described."""
    out = []
    for r in pg_rows:
        if r["feed"] == "measured" and (r["regular"] < math.ceil(0.99 * r["runs"]) or r["contact"] or
                                        r["closer_than_3"]):
            out.append("free N = %d S = %g (%d/%d regular, %d closer than 3 m)" % (
                r["n"], r["side"], r["regular"], r["runs"], r["closer_than_3"]))
    for r in bu_rows:
        if r["feed"] == "measured" and not (r["formed"] >= math.ceil(0.99 * r["runs"]) and r["contact"] == 0 and
                                            r["clearance"] >= 0.5 and r["apart"] == 0):
            out.append("%s N = %d (%d/%d, apart %d, contacts %d)" % (
                r["case"], r["n"], r["formed"], r["runs"], r["apart"], r["contact"]))
    for r in ev_rows:
        if r["feed"] == "measured" and not (r["settled"] >= math.ceil(0.99 * r["runs"]) and r["contact"] == 0):
            out.append("%s N = %d (%d/%d)" % (r["event"], r["n"], r["settled"], r["runs"]))
    return out


def run_grids(root, polyform, jobs, seeds):
    """Runs what is missing of every grid of GRIDS; {name: the grid's stats() rows}."""
    return {name: module.stats(grid_args(module, os.path.join(root, folder), polyform, jobs,
                                         options + ["--seeds", seeds[which]]))
            for name, module, folder, options, which, _ in GRIDS}


def gains_target(polyform):
    g_ok, g_n, refused, refusal = gains_grid(polyform)
    return ("`polyform gains`, N = 3 ... 40, side from the minimum (5.79 m) to 200 m",
            "stable verdict and `--check-sim` at every grid point; a clear refusal below the minimum",
            "%d of %d points (N in %s, S in %s m); side 5 m: %s" % (
                g_ok, g_n, GAINS_NS, GAINS_SIDES, "exit 2, \"%s\"" % refusal if refused else "not refused"),
            "met" if g_ok == g_n and refused else "missed")


def free_space_target(pg_rows, polygon_seeds):
    reg = sum(r["regular"] for r in pg_rows)
    runs = sum(r["runs"] for r in pg_rows)
    contact = sum(r["contact"] for r in pg_rows)
    close = sum(r["closer_than_3"] for r in pg_rows)
    return ("Bullet, N = 4 ... 20, sides 8, 12, 20, 40 m, free space, both feeds",
            ">= 99 of 100 regular, 0 contacts, never closer than 3 m",
            "%d of %d regular (%d starts per cell, 40 cells), runs with a contact %d, runs closer than 3 m %d "
            "(closest %.2f m)" % (reg, runs, len(seed_range(polygon_seeds)), contact, close,
                                  min(r["closest"] for r in pg_rows)),
            "; ".join(x for x in ("regular " + verdict(reg, runs, 0.99), "contacts met" if contact == 0 else
                                  "%d runs with a contact" % contact,
                                  "3 m met" if close == 0 else "%d runs closer than 3 m" % close)))


def obstacle_bullet_target(bu_rows):
    parts, met = [], True
    for r in bu_rows:
        ok = r["formed"] >= math.ceil(0.99 * r["runs"]) and r["contact"] == 0 and r["clearance"] >= 0.5 and r["apart"] == 0
        met &= ok
        parts.append("%s N = %d %s: %d/%d, apart %d, contacts %d, clearance %.2f m" % (
            r["case"], r["n"], r["feed"], r["formed"], r["runs"], r["apart"], r["contact"], r["clearance"]))
    return ("Bullet, 1-5 obstacles along the path, and a gate 0.6x the ring's diameter, N = 6 and 12, both feeds",
            ">= 99 of 100 re-formed, 0 contacts, footprint clearance >= 0.5 m, no robot held behind an obstacle",
            "<br>".join(parts), "met" if met else "missed (see below)")


def obstacle_pm_target(pm_rows):
    parts, met = [], True
    for r in pm_rows:
        if r["pull"] != "around_obstacles":
            continue
        ok = r["formed"] == r["runs"] and r["closer_than_3"] == 0
        met &= ok
        parts.append("%s N = %d: %d/%d, closer than 3 m in %d (closest %.2f m)" % (
            r["case"], r["n"], r["formed"], r["runs"], r["closer_than_3"], r["closest"]))
    return ("Point masses, the same layouts", "100 of 100, never closer than 3 m", "<br>".join(parts),
            "met" if met else "missed (see below)")


def tracking_target(bu_rows, ev_rows, pg_rows):
    within = [(r["track_within_1m"], r["runs"], "%s N = %d" % (r["case"], r["n"])) for r in bu_rows
              if r["track_within_1m"] is not None]
    within += [(r["track_within_1m"], r["runs"], "%s N = %d" % (r["event"], r["n"])) for r in ev_rows
               if r["track_within_1m"] is not None]
    within += [(r["track_within_1m"], r["runs"], "free N = %d S = %g" % (r["n"], r["side"])) for r in pg_rows
               if r["track_within_1m"] is not None]
    tw, tn = sum(x[0] for x in within), sum(x[1] for x in within)
    worst_cells = sorted(within, key=lambda x: x[0] / x[1])[:3]
    # The target's alternative: the measured feed (what `polyform new` writes) meets every target.
    measured_misses = measured_feed_misses(pg_rows, bu_rows, ev_rows)
    tracking_met = all(a >= math.ceil(0.95 * b) for a, b, _ in within)
    return ("Tracking on the virtual feed (every case above), or the measured feed meets every target "
            "and is the default",
            "<= 1 m at all times in >= 95 of 100 runs",
            "virtual feed: %d of %d runs (%.0f %%); least: %s. Measured feed (what `polyform new` writes): %s" % (
                tw, tn, 100.0 * tw / tn, ", ".join("%s %d/%d" % (c, a, b) for a, b, c in worst_cells),
                "every target met" if not measured_misses else "missed in " + "; ".join(measured_misses)),
            "met" if tracking_met or not measured_misses else "missed")


def event_target(ev_rows):
    parts, met = [], True
    for r in ev_rows:
        ok = r["settled"] >= math.ceil(0.99 * r["runs"]) and r["contact"] == 0
        met &= ok
        parts.append("%s N = %d %s: %d/%d within 60 s, contacts %d" % (
            r["event"], r["n"], r["feed"], r["settled"], r["runs"], r["contact"]))
    return ("Failure of any one robot and a join at a random time and place, N = 6 and 12, Bullet, both feeds",
            ">= 99 of 100 regular (N-1)- or (N+1)-gon within 60 s of the event, 0 contacts",
            "<br>".join(parts), "met" if met else "missed (see below)")


def formation_target(ft_rows, hex_formation, formation_seeds):
    """hex_formation: {feed: median formation time (s) or None} of configs/hexagon.json, for comparison."""
    made = {r["feed"]: r["formation_median"] for r in ft_rows}
    shipped = {f: t for f, t in hex_formation.items() if t is not None}
    with open(os.path.join(REPO, "configs", "hexagon.json")) as f:
        hexagon_law = json.load(f)["law"]
    ft_runs = ft_rows[0]["runs"] if ft_rows else 0
    return ("Formation time, N = 6, side 20 m, free space", "median <= 30 s on Bullet",
            "median %s (`polyform new --robots 6 --side 20`, %d starts per feed, seeds %s; regular at the "
            "end %s)%s" % (
                ", ".join("%s (%s feed)" % ("%.1f s" % t if t is not None else "none", f)
                          for f, t in made.items()),
                ft_runs, formation_seeds,
                ", ".join("%d/%d %s" % (r["regular"], r["runs"], r["feed"]) for r in ft_rows),
                "; `configs/hexagon.json` (the same law and plan, k_f1 %.4g, the centre point's k_g1 %.4g, k_g2 %.4g, on the virtual feed unless asked; its own starts): %s"
                % (hexagon_law["k_f1"], hexagon_law["k_g1"], hexagon_law["k_g2"],
                   ", ".join("%.1f s (%s feed)" % (t, f) for f, t in shipped.items()))
                if shipped else ""),
            "met" if made and all(t is not None and t <= 30 for t in made.values()) else "missed")


def targets(g, polyform, seeds, hex_formation):
    """The section's targets table: (case, target, measured, verdict) rows."""
    return [gains_target(polyform),
            free_space_target(g["polygon"], seeds["polygon"]),
            obstacle_bullet_target(g["obstacle_bullet"]),
            obstacle_pm_target(g["obstacle_pm"]),
            tracking_target(g["obstacle_bullet"], g["event"], g["polygon"]),
            event_target(g["event"]),
            formation_target(g["formation"], hex_formation, seeds["formation"])]


def intro(root, seeds):
    """The section's heading, what it measures and the grids' commands."""
    commands = [" ".join(["scripts/%s.py" % module.__name__] + options + ["--seeds", seeds[which]]) + note
                for _, module, _, options, which, note in GRIDS]
    return (["## The polygon on the physical robots in general\n",
             "What a new user gets from `polyform new` (the gain rule's law with the pull around the "
             "obstacles, the braking barrier and failed robots kept off by the barrier alone, the plan the "
             "robots can follow; it writes the measured feed, `--feed virtual` the other) on counts, sizes, "
             "layouts, goals and starts generated from seeds that nothing was tuned on. Generated by "
             "`scripts/general_targets.py` (called by `scripts/reproduce.py`) from the grid scripts:\n",
             "```sh"] + commands +
            ["```\n",
             "(each with `--out %s/<grid>`). \"Apart\": the run ends with a robot not on the polygon "
             "(held behind an obstacle, or still on its way).\n" % os.path.relpath(root, REPO)])


def obstacle_lines(pm_rows, bu_rows, root, obstacle_seeds, img_dir, img_rel):
    """The clutter and gate table, the gate figure and why the Bullet cells miss."""
    L = []
    w = L.append
    w("### Obstacles: clutter and a gate\n")
    w("Clutter: 1 to 5 cylinders (r 3-9 m) along the path from a random start 150-260 m from a "
      "random goal; gate: two cylinders of r 5 m across the path, 0.6 of the ring's diameter apart "
      "(`scripts/obstacle_grid.py --help`). \"straight\" is the printed pull (`law.gamma_route`), "
      "the rest what `polyform new` writes.\n")
    L.extend(column_table(obstacle_grid.COLUMNS, pm_rows + bu_rows))
    w("")
    dst = os.path.join(img_dir, "gate_passage.png")
    gate_run = os.path.join(root, "obstacle_grid", "gate_n06_bullet_virtual_around_obstacles_%d" %
                            seed_range(obstacle_seeds)[0])
    if os.path.exists(os.path.join(gate_run, "trajectory.csv")):
        gate_figure(gate_run, dst)
        w("![A gate passage](%s/gate_passage.png)\n" % img_rel)
    settling = sum(r["settling"] for r in bu_rows)
    missed = sum(r["runs"] - r["formed"] for r in bu_rows)
    apart_bu = sum(r["apart"] for r in bu_rows)
    contact_bu = sum(r["contact"] for r in bu_rows)
    between, by_one, elsewhere = apart_detail(os.path.join(root, "obstacle_grid"), set(seed_range(obstacle_seeds)))
    if missed or apart_bu or contact_bu:
        w("Why the Bullet obstacle cells miss: of the %d runs not re-formed (both feeds), %d end as one "
          "polygon of all the robots whose error is still above 0.02 at 250 s. Of the %d runs that end with a "
          "robot apart, %d end with it between two obstacles (within `d_beta` + 2 m of both: it went into "
          "a gap narrower than the route's clearance and the repulsion from both sides holds it there), "
          "%d next to one obstacle and %d elsewhere. Runs with a contact: %d.\n" % (
              missed, settling, apart_bu, between, by_one, elsewhere, contact_bu))
    else:
        w("Every Bullet obstacle run re-formed (both feeds), none ended with a robot apart, and none had a "
          "contact.\n")
    return L


def event_lines(ev_rows):
    """The failure and join table and why failures miss."""
    L = []
    w = L.append
    w("### A robot fails or joins at a random time and place\n")
    L.extend(column_table(event_grid.COLUMNS, ev_rows))
    w("")
    fail_miss = sum(r["runs"] - r["settled"] for r in ev_rows if r["event"] == "fail")
    fail_late = sum(r["late_misses"] for r in ev_rows if r["event"] == "fail")
    fail_end = sum(r["end"] - r["settled"] for r in ev_rows if r["event"] == "fail")
    if fail_miss:
        w("Why failures miss: failure runs that are not a regular (N-1)-gon 60 s after the event: %d, of "
          "which %d had the failure at 60 s or later (the formation near or at the goal, where the failed robot "
          "stops on or next to the new ring); %d more runs are regular by the end, 90 s after the event, than "
          "at 60 s. The gap across the stopped robot is wider than the sensing range `r`, so until it "
          "closes the survivors are an open chain, which relaxes several times slower than the closed ring "
          "(docs/formation.md, the gain rule's step 4), and the chain has to spread until no vertex is within "
          "the barrier's range of the failed robot (`law.failed_robots`: \"neighbour\")." % (
              fail_miss, fail_late, fail_end))
    else:
        w("Every failure run is a regular (N-1)-gon 60 s after the event.")
    w("Tracking: the virtual feed's agents move as soon as the law asks, and robots lag them by metres where "
      "the law's command turns sharply (the spreading start, around an obstacle, after an event, when a "
      "barrier pushes); on the measured feed there is no agent to lag.\n")
    return L


def section(root, polyform, jobs, seeds, img_dir, img_rel, hex_formation):
    """Markdown lines. seeds: dict of 'obstacle', 'event', 'polygon', 'formation' seed-range strings."""
    g = run_grids(root, polyform, jobs, seeds)
    rows = targets(g, polyform, seeds, hex_formation)
    return (intro(root, seeds) + markdown(["case", "target", "measured", "verdict"], rows) + [""] +
            obstacle_lines(g["obstacle_pm"], g["obstacle_bullet"], root, seeds["obstacle"], img_dir, img_rel) +
            event_lines(g["event"]) +
            ["### Free space, N = 4 ... 20, sides 8 ... 40 m\n"] + column_table(polygon_grid.COLUMNS, g["polygon"]) + [""])
