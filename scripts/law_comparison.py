"""The paper's law (the ring option) against the slots law on the same starts: the
section "The paper's law against the slots law" of docs/REPRODUCTION.md. scripts/reproduce.py
calls it, with the whole document or (`--only compare`) for this section alone.

Each case runs twice from one config and the same seeds, once as shipped (the paper's law with
the ring option, its barrier and plan limits) and once with `/law/name` "slots" (same side,
barrier, obstacle term, plan limits): hexagon.json, fifteen.json, obstacle.json (the paper's
obstacle (0,10) r 5) and failure.json (robot 0 fails at 40 s), on point masses and on Bullet
(virtual feed). Path length and control effort come from each run's trajectory.csv (every
sim.sample_period = 0.1 s): per robot, the sum of the distances between samples and the sum of
|u|^2 dt of the law's command u after the plan limits; per run, the mean over its robots.
"""
import csv
import math
import os
import statistics

CASES = [  # (label, config, robots at the end)
    ("free space, N = 6", "hexagon.json", 6),
    ("free space, N = 15", "fifteen.json", 15),
    ("the paper's obstacle (0,10) r 5", "obstacle.json", 6),
    ("robot 0 fails at 40 s", "failure.json", 5),
]
LAWS = [("paper, ring", "ring", {}), ("slots", "slots", {"/law/name": "slots"})]
SECTION = "## The paper's law against the slots law"

KNOWS = [
    ("paper, ring",
     "its neighbours' relative positions and velocities within `r`; `q_c`, `p_c`; the active count N (for the "
     "ring's radius `R_ref(N)`) and the side; the obstacles within `d_beta` (beta-agents). No robot knows where on "
     "the ring it will end: the pair terms space the robots along it, and the polygon's rotation is free."),
    ("slots",
     "its slot `c_i`: N, the side and the polygon's orientation, and which vertex is its own, given by a central "
     "assignment (Hungarian, least total distance) made from every active robot's position at the start and at "
     "each failure or join; its neighbours' offsets `e_j` (so their slots) and velocities within `r`; `q_c`, "
     "`p_c`; the obstacles within `d_beta`."),
]


def run_figures(run_dir):
    """(mean path length m, mean control effort m^2/s^3) over the robots of one run, or None."""
    path = os.path.join(run_dir, "trajectory.csv")
    if not os.path.exists(path):
        return None
    last = {}
    length = {}
    effort = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            r = row["robot"]
            t, x, y = float(row["t"]), float(row["x"]), float(row["y"])
            u2 = float(row["ux"]) ** 2 + float(row["uy"]) ** 2
            if r in last:
                t0, x0, y0 = last[r]
                length[r] = length.get(r, 0.0) + math.hypot(x - x0, y - y0)
                effort[r] = effort.get(r, 0.0) + u2 * (t - t0)
            else:
                length.setdefault(r, 0.0)
                effort.setdefault(r, 0.0)
            last[r] = (t, x, y)
    if not length:
        return None
    return statistics.fmean(length.values()), statistics.fmean(effort.values())


def sweep_name(config, law, model):
    return "compare_%s_%s_%s" % (config.replace(".json", ""), law, "bullet" if model == "bullet" else "pm")


def median(xs):
    return statistics.median(xs) if xs else None


def fmt(v, digits=1):
    return "-" if v is None else "%.*f" % (digits, v)


def section(run, seeds, bullet_seeds, regular, side_ok, num):
    """Markdown lines; runs the sweeps that are missing through reproduce.py's Runner."""
    L = []
    w = L.append
    w(SECTION + "\n")
    w("This section alone: `scripts/reproduce.py --only compare --compare-seeds %d --compare-bullet-seeds %d` "
      "(the whole document's command runs it too, with `--seeds` and `--bullet-seeds` unless these are given); "
      "the runs are in `renders/reproduction/compare_*`.\n" % (seeds, bullet_seeds))
    w("The same starts, two laws: each case's config as shipped (the paper's law with the ring option, "
      "`gamma: \"ring\"`, and its barrier and plan limits) and the same config with `/law/name: \"slots\"` "
      "(docs/formation.md, \"The slots law\": the same side, barrier, obstacle term and plan limits, the slots "
      "law's default gains). Seeds 1 ... %d on point masses, 1 ... %d on Bullet (virtual feed), 150 s. *Formed*: "
      "one regular polygon of the robots active at the end (error <= 0.02) with side within 2 %%. Formation time: "
      "median (p90) over the formed runs. Closest: the closest pair over the samples, worst run (median run); obstacle "
      "clearance: the worst run's, from the footprint on Bullet; contacts: robot-robot or robot-obstacle (Bullet). Path "
      "length and control effort `int |u|^2 dt` (u: the law's command after the plan limits): per robot, mean over "
      "the robots of a run, median over the runs (`scripts/law_comparison.py`).\n" % (seeds, bullet_seeds))
    w("| case | model | law | formed | formation time (s) | closest (m) | obstacle clearance (m) | runs with a contact "
      "| path length (m) | control effort (m^2/s^3) |")
    w("|---|---|---|---|---|---|---|---|---|---|")
    for label, config, k in CASES:
        for model, n_seeds in (("point-mass", seeds), ("bullet", bullet_seeds)):
            for law_label, law, overrides in LAWS:
                rows, outdir = run.sweep(sweep_name(config, law, model), config, n_seeds,
                                         overrides=dict({"/sim/model": model}, **overrides), group="compare")
                if not rows:
                    w("| %s | %s | %s | (not run) | | | | | | |" % (label, model, law_label))
                    continue
                formed = [r for r in rows if regular(r, k) and side_ok(r)]
                times = sorted(v for v in (num(r, "formation_time_s") for r in formed) if v is not None)
                p90 = times[min(len(times) - 1, math.ceil(0.9 * len(times)) - 1)] if times else None
                closest = [v for v in (num(r, "min_robot_distance_m") for r in rows) if v is not None]
                figures = [run_figures(os.path.join(outdir, "runs", r["run_id"])) for r in rows]
                figures = [f for f in figures if f is not None]
                clearance = [v for v in (num(r, "min_obstacle_clearance_m") for r in rows) if v is not None]
                contacts = "-" if model != "bullet" else "%d/%d" % (
                    sum(1 for r in rows if (num(r, "robot_contacts") or 0) + (num(r, "obstacle_contacts") or 0) > 0),
                    len(rows))
                w("| %s | %s | %s | %d/%d | %s (%s) | %s (%s) | %s | %s | %s | %s |" % (
                    label, model, law_label, len(formed), len(rows), fmt(median(times)), fmt(p90),
                    fmt(min(closest) if closest else None, 2), fmt(median(closest), 2),
                    fmt(min(clearance), 2) if clearance else "-", contacts,
                    fmt(median([f[0] for f in figures])), fmt(median([f[1] for f in figures]))))
    w("")
    w("What each law needs to know:\n")
    w("| law | needs |")
    w("|---|---|")
    for law_label, needs in KNOWS:
        w("| %s | %s |" % (law_label, needs))
    w("")
    return L


def replace_section(doc_path, lines):
    """Puts `lines` in place of the section in the document (before "## Run times" if it has none)."""
    with open(doc_path) as f:
        text = f.read().split("\n")
    start = next((i for i, l in enumerate(text) if l == SECTION), None)
    if start is None:
        start = end = next(i for i, l in enumerate(text) if l.startswith("## Run times"))
    else:
        end = next((i for i in range(start + 1, len(text)) if text[i].startswith("## ")), len(text))
    text[start:end] = lines
    with open(doc_path, "w") as f:
        f.write("\n".join(text))
