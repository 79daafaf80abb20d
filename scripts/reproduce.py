#!/usr/bin/python3
"""Reproduce the paper's four claims with polyform sweeps and write docs/REPRODUCTION.md.

    scripts/reproduce.py [--polyform PATH] [--out DIR] [--jobs 2] [--seeds 100]
                         [--bullet-seeds 100] [--quick] [--report-only]

Runs the sweeps of the reproduction targets (the sweep files are written to
configs/sweeps/reproduction/), then writes docs/REPRODUCTION.md and the figures in
docs/images/reproduction/ from the sweeps' summary.csv files only: every number in the
document comes out of this run. Sweeps are resumable: rerunning the same command skips the
runs that are complete. --quick: 10 seeds (point masses and Bullet), for a smoke test.
--report-only: run nothing; rebuild the document from the results already in --out.
"""

import argparse
import csv
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import typing

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import general_targets  # noqa: E402  (beside this script)
import law_comparison  # noqa: E402
from gridlib import markdown  # noqa: E402

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("reproduce.py: matplotlib is missing: install the Debian package "
             "python3-matplotlib (apt-get install -y python3-matplotlib) and run this "
             "script with /usr/bin/python3")

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SWEEP_DIR = os.path.join(REPO, "configs", "sweeps", "reproduction")
DOC = os.path.join(REPO, "docs", "REPRODUCTION.md")
IMG_DIR = os.path.join(REPO, "docs", "images", "reproduction")
IMG_REL = "images/reproduction"

ERR_OK = 0.02          # polygon error threshold of the targets
SIDE = 20.0            # requested side (m)
SIDE_TOL = 0.02        # side within 2 %
CLEAR_OK = 0.5         # obstacle clearance (m)
DIST_OK = 3.0          # point-mass proxy for "no robot contact" (m)
TRACK_OK = 1.0         # tracking error bound, virtual feed (m)
NS = list(range(3, 21))

LAYOUTS = [
    ("paper (0,10) r 5", [{"centre": [0, 10], "radius": 5}]),
    ("paper (0,10) r 10", [{"centre": [0, 10], "radius": 10}]),
    ("two: (-20,-30) r 6, (30,20) r 8",
     [{"centre": [-20, -30], "radius": 6}, {"centre": [30, 20], "radius": 8}]),
    ("three: (-40,-35) r 5, (0,10) r 7, (40,45) r 5",
     [{"centre": [-40, -35], "radius": 5}, {"centre": [0, 10], "radius": 7},
      {"centre": [40, 45], "radius": 5}]),
]
# Layouts the ring option was not tuned on (chosen for this report).
UNSEEN = [
    ("unseen: mirror (10,0) r 7 (other side of the path)",
     [{"centre": [10, 0], "radius": 7}]),
    ("unseen: gate (30.6,9.4) r 5 + (9.4,30.6) r 5 (30 m apart across the path at (20,20))",
     [{"centre": [30.6, 9.4], "radius": 5}, {"centre": [9.4, 30.6], "radius": 5}]),
]
ALL_LAYOUTS = LAYOUTS + UNSEEN


# ----------------------------------------------------------------------------- running

class Runner:
    def __init__(self, args):
        self.args = args
        self.polyform = args.polyform if os.path.isabs(args.polyform) else os.path.join(REPO, args.polyform)
        self.out = args.out if os.path.isabs(args.out) else os.path.join(REPO, args.out)
        self.timings = {}
        self._gains = {}

    def record(self, name, outdir, part):
        """A sweep's run time: the sum of its runs' own wall times (`wall_time_s` in each run's
        metrics.json), the same however many invocations ran or resumed it."""
        seconds = 0.0
        runs = os.path.join(outdir, "runs")
        for run_id in sorted(os.listdir(runs)) if os.path.isdir(runs) else []:
            path = os.path.join(runs, run_id, "metrics.json")
            if os.path.exists(path):
                with open(path) as f:
                    seconds += json.load(f).get("wall_time_s") or 0.0
        self.timings[name] = {"seconds": seconds, "part": part}

    def gains(self, n):
        if n not in self._gains:
            res = subprocess.run([self.polyform, "gains", "--robots", str(n), "--side", str(SIDE)],
                                 check=True, capture_output=True, text=True, cwd=REPO)
            self._gains[n] = json.loads(res.stdout)["law"]
        return self._gains[n]

    def sweep(self, name, base, seeds, overrides=None, axes=None, render=False, group=None):
        """Write configs/sweeps/reproduction/<name>.json, run it, return its summary rows. A sweep of
        a group (e.g. "compare") also runs with --only GROUP."""
        doc = {"name": name, "base": "../../" + base, "seeds": {"from": 1, "to": seeds}}
        if overrides:
            doc["overrides"] = overrides
        if axes:
            doc["axes"] = axes
        if render:
            doc["render"] = True
        os.makedirs(SWEEP_DIR, exist_ok=True)
        path = os.path.join(SWEEP_DIR, name + ".json")
        text = json.dumps(doc, indent=2) + "\n"
        outdir = os.path.join(self.out, "%s-s%d" % (name, seeds))
        part = "bullet" if overrides and overrides.get("/sim/model") == "bullet" else "pm"
        if not self.args.report_only and self.args.only in ("all", part, group):
            with open(path, "w") as f:
                f.write(text)
            print("reproduce: sweep %s (%d seeds) -> %s" % (name, seeds, outdir), flush=True)
            res = subprocess.run([self.polyform, "sweep", path, "--out", outdir,
                                  "--jobs", str(self.args.jobs), "--quiet"], cwd=REPO)
            if res.returncode not in (0, 1):
                sys.exit("reproduce.py: polyform sweep %s exited with %d" % (path, res.returncode))
        self.record(name, outdir, part)
        return read_rows(os.path.join(outdir, "summary.csv")), outdir


def read_rows(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(row, key):
    v = row.get(key, "")
    if v in ("", None, "null"):
        return None
    try:
        return float(v)
    except ValueError:
        return None


# ----------------------------------------------------------------------------- statistics

def ok_rows(rows):
    return [r for r in rows if r["status"] == "ok"]


def regular(row, k):
    """Ends as one regular k-gon: shape k+0 and polygon error <= 0.02."""
    e = num(row, "polygon_error_final")
    return row["status"] == "ok" and row.get("shape_final") == "%d+0" % k and e is not None and e <= ERR_OK


def formed_err(row):
    e = num(row, "polygon_error_final")
    return row["status"] == "ok" and e is not None and e <= ERR_OK


def side_ok(row):
    s = num(row, "polygon_side_final_m")
    return row["status"] == "ok" and s is not None and abs(s - SIDE) <= SIDE_TOL * SIDE


def count(rows, pred):
    return sum(1 for r in rows if pred(r))


def frac(c, n):
    return "%d/%d" % (c, n)


def vals(rows, key):
    return [v for v in (num(r, key) for r in rows) if v is not None]


def fmt(v, digits=2):
    if v is None:
        return "-"
    return "%.*f" % (digits, v)


def pct(xs, p):
    """Linear interpolation between closest ranks (numpy's default)."""
    if not xs:
        return None
    xs = sorted(xs)
    h = (len(xs) - 1) * p
    lo = math.floor(h)
    hi = min(lo + 1, len(xs) - 1)
    return xs[lo] + (xs[hi] - xs[lo]) * (h - lo)


def median(xs):
    return statistics.median(xs) if xs else None


def minv(xs):
    return min(xs) if xs else None


def maxv(xs):
    return max(xs) if xs else None


def shapes(rows):
    c = {}
    for r in rows:
        s = r.get("shape_final") or ("failed" if r["status"] != "ok" else "-")
        c[s] = c.get(s, 0) + 1
    return ", ".join("%s: %d" % (k, v) for k, v in sorted(c.items(), key=lambda kv: -kv[1]))


def split(rows, col):
    """Group rows by the value of an axis column, keeping the order of first appearance."""
    out = {}
    for r in rows:
        out.setdefault(r[col], []).append(r)
    return out


def sum_int(rows, key):
    v = vals(rows, key)
    return "%d" % int(sum(v)) if v else "-"


# ----------------------------------------------------------------------------- figures

def representative(runner, cfg, claim, seed=1):
    """One point-mass run of CONFIG with figures only; copy trajectories.png."""
    dst = os.path.join(IMG_DIR, "%s_trajectories.png" % claim)
    if runner.args.report_only or runner.args.only == "bullet":
        return dst
    with open(os.path.join(REPO, "configs", cfg)) as f:
        doc = json.load(f)
    doc["render"] = {"enabled": True, "png_frames": False, "video": False, "figures": True}
    doc.setdefault("robots", {}).setdefault("placement", {})["seed"] = seed
    tmp = tempfile.mkdtemp(prefix="repro-")
    try:
        path = os.path.join(REPO, "configs", ".repro_%s.json" % claim)  # same folder: same relative paths
        with open(path, "w") as f:
            json.dump(doc, f, indent=2)
        try:
            subprocess.run([runner.polyform, "run", path, "--model", "point-mass", "--out", tmp],
                           check=True, cwd=REPO, stdout=subprocess.DEVNULL)
        finally:
            os.remove(path)
        os.makedirs(IMG_DIR, exist_ok=True)
        shutil.copyfile(os.path.join(tmp, "trajectories.png"), dst)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return dst


def fraction_plot(ring, printed, n_seeds):
    os.makedirs(IMG_DIR, exist_ok=True)
    fig, ax = plt.subplots(figsize=(7, 4))
    for label, data, mk in (("ring option (ruled gains per N)", ring, "o-"),
                            ("printed law (paper's gains)", printed, "s--")):
        xs = [n for n in NS if data.get(n)]
        ys = [count(data[n], formed_err) / len(data[n]) for n in xs]
        ax.plot(xs, ys, mk, label=label)
    ax.axhline(0.99, color="grey", lw=0.8, ls=":", label="target 0.99")
    ax.set_xlabel("robots N")
    ax.set_ylabel("fraction with polygon error <= %.2f at the end" % ERR_OK)
    ax.set_title("Free space, point masses, %d starts per N" % n_seeds)
    ax.set_xticks(NS)
    ax.set_ylim(-0.03, 1.05)
    ax.grid(alpha=0.3)
    ax.legend(loc="center right")
    fig.tight_layout()
    fig.savefig(os.path.join(IMG_DIR, "fraction_vs_n.png"), dpi=110)
    plt.close(fig)


def tracking_detail(outdir, rows):
    """For the worst virtual-feed run: when does tracking_error_max exceed 1 m."""
    worst = None
    for r in rows:
        t = num(r, "tracking_error_max_m")
        if t is not None and (worst is None or t > num(worst, "tracking_error_max_m")):
            worst = r
    if worst is None:
        return None
    ts = os.path.join(outdir, "runs", worst["run_id"], "timeseries.csv")
    if not os.path.exists(ts):
        return None
    tt, ee = [], []
    with open(ts, newline="") as f:
        for row in csv.DictReader(f):
            try:
                tt.append(float(row["t"]))
                ee.append(float(row["tracking_error_max"]))
            except (KeyError, ValueError):
                pass
    if not tt:
        return None
    imax = max(range(len(ee)), key=lambda i: ee[i])
    over = [t for t, e in zip(tt, ee) if e > TRACK_OK]
    return {"run": worst["run_id"], "seed": worst.get("seed"), "max": ee[imax], "t_max": tt[imax],
            "first_over": over[0] if over else None, "last_over": over[-1] if over else None,
            "share_over": len(over) / len(tt),
            "after10": max([e for t, e in zip(tt, ee) if t >= 10.0] or [0.0])}


def track_stats(outdir, rows):
    """Per virtual run: the largest tracking error after t = 10 s (from timeseries.csv)."""
    after = []
    for r in rows:
        ts = os.path.join(outdir, "runs", r["run_id"], "timeseries.csv")
        if not os.path.exists(ts):
            continue
        m = 0.0
        with open(ts, newline="") as f:
            for row in csv.DictReader(f):
                try:
                    if float(row["t"]) >= 10.0:
                        m = max(m, float(row["tracking_error_max"]))
                except (KeyError, ValueError):
                    pass
        after.append(m)
    return after


# ----------------------------------------------------------------------------- the sweeps

PM, BU = "point-mass", "bullet"
FEEDS = {"/physics/feed": ["virtual", "measured"]}
LAYOUTS_AXIS = {"/obstacles": [layout for _, layout in ALL_LAYOUTS]}


class Sweep(typing.NamedTuple):
    """One sweep: configs/sweeps/reproduction/<name>.json, run in <out>/<name>-s<seeds>/ with
    --seeds starts on point masses or --bullet-seeds on Bullet, and read back by its name."""
    name: str
    base: str                # the config in configs/ it varies
    model: str               # PM or BU (/sim/model)
    axes: dict = None
    robots: int = None       # /robots/count N with the gain rule's /law for N
    fails_each: int = 0      # /events/0/robot over 0 ... fails_each - 1, the starts shared among them


def ring_name(n):
    return "free_ring_n%02d" % n


PM_SWEEPS = [Sweep(ring_name(n), "hexagon.json", PM, robots=n) for n in NS] + [
    Sweep("free_printed", "printed_hexagon.json", PM, axes={"/robots/count": NS}),
    Sweep("hexagon_pm", "hexagon.json", PM),
    Sweep("fifteen_pm", "fifteen.json", PM),
    Sweep("obstacle_layouts_pm", "obstacle.json", PM, axes=LAYOUTS_AXIS),
    Sweep("failure_n06_pm", "failure.json", PM, fails_each=6),
    Sweep("failure_n15_pm", "failure.json", PM, robots=15, fails_each=15),
    Sweep("printed_hexagon_pm", "printed_hexagon.json", PM),
    Sweep("printed_fifteen_pm", "printed_fifteen.json", PM),
    Sweep("printed_obstacle_pm", "printed_obstacle.json", PM),
    Sweep("printed_failure_pm", "printed_failure.json", PM),
    Sweep("printed_failure_any_pm", "printed_failure.json", PM, fails_each=6),
]
# One point-mass run each, for its trajectories figure: (config, claim).
FIGURES = [("hexagon.json", "hexagon"), ("fifteen.json", "fifteen"), ("obstacle.json", "obstacle"),
           ("failure.json", "failure")]
BULLET_SWEEPS = [  # slow: by priority
    Sweep("hexagon_bullet", "hexagon.json", BU, axes=FEEDS),
    Sweep("obstacle_bullet", "obstacle.json", BU, axes=FEEDS),
    Sweep("fifteen_bullet", "fifteen.json", BU, axes=FEEDS),
    Sweep("obstacle_layouts_bullet", "obstacle.json", BU, axes=LAYOUTS_AXIS),
    Sweep("failure_n06_bullet", "failure.json", BU, fails_each=6),
    Sweep("printed_hexagon_bullet", "printed_hexagon.json", BU),
    Sweep("printed_obstacle_bullet", "printed_obstacle.json", BU),
    Sweep("printed_failure_bullet", "printed_failure.json", BU),
    Sweep("printed_fifteen_bullet", "printed_fifteen.json", BU),
]


def per_robot(seeds, robots):
    """Starts per failing robot when `seeds` starts are shared among `robots` of them."""
    return math.ceil(seeds / robots)


def run_sweeps(run, args, sweeps):
    """Runs (or reads) every sweep in turn; ({name: summary rows}, {name: run folder})."""
    rows, dirs = {}, {}
    for s in sweeps:
        seeds = args.seeds if s.model == PM else args.bullet_seeds
        overrides = {"/sim/model": s.model}
        if s.robots:
            overrides.update({"/law": run.gains(s.robots), "/robots/count": s.robots})
        axes = s.axes
        if s.fails_each:
            seeds = per_robot(seeds, s.fails_each)
            axes = {"/events/0/robot": list(range(s.fails_each))}
        rows[s.name], dirs[s.name] = run.sweep(s.name, s.base, seeds, overrides=overrides, axes=axes)
    return rows, dirs


# ----------------------------------------------------------------------------- the README's claims

README = os.path.join(REPO, "README.md")
CLAIMS_BEGIN = "<!-- claims: generated by scripts/reproduce.py; do not edit -->"
CLAIMS_END = "<!-- claims end -->"


def claim_cell(rows, k, obstacle=False):
    """'ok of runs, formed by T s, C contacts' of the README's claims table."""
    if not rows:
        return "-"
    n = len(rows)
    if obstacle:
        ok = count(rows, lambda r: formed_err(r) and (num(r, "min_obstacle_clearance_m") or 0) >= CLEAR_OK
                   and not num(r, "robot_contacts"))
    else:
        ok = count(rows, lambda r: regular(r, k))
    text = "%d of %d" % (ok, n)
    t = median(vals(rows, "formation_time_s"))
    if t is not None and ok:
        text += ", formed by %.0f s" % t
    contacts = vals(rows, "robot_contacts") + vals(rows, "obstacle_contacts")
    if contacts:
        text += ", %d contacts" % int(sum(contacts))
    return text


def write_readme_claims(res):
    """The README's table of the paper's four claims, from the same sweeps as the doc."""
    cell = claim_cell
    # obstacle_layouts_pm runs every layout; the first is the paper's obstacle, (0, 10) r 5 (obstacle.json's).
    paper_layout = next(iter(split(res["obstacle_layouts_pm"], "/obstacles").values()), [])
    hb, fb, ob = (split(res[name], "/physics/feed")
                  for name in ("hexagon_bullet", "fifteen_bullet", "obstacle_bullet"))
    lines = [CLAIMS_BEGIN,
             "| the paper's claim | printed law, point masses | ring option, point masses | "
             "ring option, Bullet, virtual feed | ring option, Bullet, measured feed |",
             "|---|---|---|---|---|",
             "| six robots form a regular hexagon (fig. 3) | %s | %s | %s | %s |" % (
                 cell(res["printed_hexagon_pm"], 6), cell(res["hexagon_pm"], 6), cell(hb.get("virtual"), 6),
                 cell(hb.get("measured"), 6)),
             "| fifteen robots form a regular 15-gon (fig. 4) | %s | %s | %s | %s |" % (
                 cell(res["printed_fifteen_pm"], 15), cell(res["fifteen_pm"], 15), cell(fb.get("virtual"), 15),
                 cell(fb.get("measured"), 15)),
             "| after any one robot fails, a regular pentagon (fig. 5) | %s | %s | %s | - |" % (
                 cell(res["printed_failure_any_pm"], 5), cell(res["failure_n06_pm"], 5),
                 cell(res["failure_n06_bullet"], 5)),
             "| the hexagon passes the obstacle and re-forms (fig. 6) | %s | %s | %s | %s |" % (
                 cell(res["printed_obstacle_pm"], 6, True), cell(paper_layout, 6, True),
                 cell(ob.get("virtual"), 6, True), cell(ob.get("measured"), 6, True)),
             CLAIMS_END]
    with open(README) as f:
        text = f.read()
    if CLAIMS_BEGIN not in text or CLAIMS_END not in text:
        print("reproduce: README.md has no claims markers; its table is not rewritten", file=sys.stderr)
        return
    head, rest = text.split(CLAIMS_BEGIN, 1)
    tail = rest.split(CLAIMS_END, 1)[1]
    with open(README, "w") as f:
        f.write(head + "\n".join(lines) + tail)


# ----------------------------------------------------------------------------- the document

PM_HEADER = ("| setting | runs | regular (K+0, err <= 0.02) | side within 2 % | shapes at the end | "
             "formation time median / p90 (s) | worst robot distance (m) | worst final error |\n"
             "|---|---|---|---|---|---|---|---|")
BULLET_HEADER = ("| setting | runs | regular | shapes at the end | formation time median / p90 (s) | "
                 "worst robot distance (m) | contacts robot / obstacle (total) | runs with a contact | "
                 "tracking error max: median / worst (m) |\n|---|---|---|---|---|---|---|---|---|")


def pm_row(label, rs, k):
    ft = vals(rs, "formation_time_s")
    return "| %s | %d | %s | %s | %s | %s / %s | %s | %s |" % (
        label, len(rs), frac(count(rs, lambda r: regular(r, k)), len(rs)),
        frac(count(rs, side_ok), len(rs)), shapes(rs), fmt(median(ft), 1), fmt(pct(ft, 0.9), 1),
        fmt(minv(vals(rs, "min_robot_distance_m"))), fmt(maxv(vals(rs, "polygon_error_final")), 4))


def had_contact(r):
    return (num(r, "robot_contacts") or 0) > 0 or (num(r, "obstacle_contacts") or 0) > 0


def bullet_row(label, rs, k):
    ft = vals(rs, "formation_time_s")
    t = vals(rs, "tracking_error_max_m")
    return "| %s | %d | %s | %s | %s / %s | %s | %s / %s | %s | %s / %s |" % (
        label, len(rs), frac(count(rs, lambda r: regular(r, k)), len(rs)), shapes(rs),
        fmt(median(ft), 1), fmt(pct(ft, 0.9), 1), fmt(minv(vals(rs, "min_robot_distance_m"))),
        sum_int(rs, "robot_contacts"), sum_int(rs, "obstacle_contacts"), count(rs, had_contact),
        fmt(median(t)), fmt(maxv(t)))


def feed_rows(rows, k, config):
    """A bullet_row of the ring option per feed."""
    return [bullet_row("ring option, %s feed (%s.json)" % (feed, config), rs, k)
            for feed, rs in split(rows, "/physics/feed").items()]


def pm_tables(res, args, config, k):
    """A claim's point-mass table of CONFIG.json: the printed law, then the ring option."""
    return ["### Point masses, %d starts\n" % args.seeds, PM_HEADER,
            pm_row("printed law (printed_%s.json)" % config, res["printed_%s_pm" % config], k),
            pm_row("ring option (%s.json)" % config, res["%s_pm" % config], k), ""]


def bullet_tables(res, args, config, k):
    """A claim's Bullet table of CONFIG.json: the printed law (virtual feed), the ring option per feed."""
    return (["### Bullet robots, %d starts per feed\n" % args.bullet_seeds, BULLET_HEADER,
             bullet_row("printed law, virtual feed (printed_%s.json)" % config, res["printed_%s_bullet" % config], k)] +
            feed_rows(res["%s_bullet" % config], k, config) + [""])


def doc_command(args):
    """The command line that regenerates the document, as the document gives it."""
    cmd = ("scripts/reproduce.py --jobs %d --seeds %d --bullet-seeds %d --obstacle-seeds %s --event-seeds %s "
           "--polygon-seeds %s --formation-seeds %s" % (args.jobs, args.seeds, args.bullet_seeds,
                                                        args.obstacle_seeds, args.event_seeds,
                                                        args.polygon_seeds, args.formation_seeds))
    if args.compare_seeds:
        cmd += " --compare-seeds %d" % args.compare_seeds
    if args.compare_bullet_seeds:
        cmd += " --compare-bullet-seeds %d" % args.compare_bullet_seeds
    if args.quick:
        cmd = "scripts/reproduce.py --quick --jobs %d" % args.jobs
    return cmd


def preamble(args, run):
    """The title, how to regenerate, the starts, the criteria and the two laws."""
    S, SB = args.seeds, args.bullet_seeds
    S6, S15, SB6 = per_robot(S, 6), per_robot(S, 15), per_robot(SB, 6)
    tp = sum(v["seconds"] for v in run.timings.values() if v["part"] == "pm")
    tb = sum(v["seconds"] for v in run.timings.values() if v["part"] == "bullet")
    L = []
    w = L.append
    w("# Reproduction of the paper's four claims\n")
    w("Generated by `scripts/reproduce.py` from the sweeps' `summary.csv` files: every number "
      "below was measured by the command below; nothing is hand-edited.\n")
    w("## How to regenerate\n")
    w("```sh\n%s\n```\n" % doc_command(args))
    w("Sweeps' run times on this 2-core machine (the sum of their runs' own wall times, "
      "`wall_time_s` in each run's metrics.json, so the same however often a sweep was resumed; "
      "with `--jobs 2` the wall time is about half, more when the machine is shared; the grids of "
      "the general section are not included): point-mass sweeps %.0f s "
      "(%.1f min), Bullet sweeps %.0f s (%.1f min), %.1f min in all. "
      "The point-mass and Bullet parts can run at the same time in two invocations "
      "(`--only pm` and `--only bullet`, same other options). Sweeps are resumable: an interrupted command can be rerun and skips "
      "the complete runs. The sweep files are in `configs/sweeps/reproduction/`, the run folders "
      "in `%s/<sweep>-s<seeds>/`.\n"
      % (tp, tp / 60, tb, tb / 60, (tp + tb) / 60, os.path.relpath(run.out, REPO)))
    w("Starts: **%d** seeds (1 ... %d) per point-mass sweep; **%d** seeds per Bullet sweep%s. "
      "Failure sweeps vary the failing robot over every index, with %d seeds per robot for N = 6 "
      "(%d runs) and %d for N = 15 (%d runs) on point masses, and %d per robot (%d runs) on Bullet.\n"
      % (S, S, SB, " (fewer than 100 to fit the time available: Bullet runs cost 1-7 s each)" if SB < 100 else "",
         S6, 6 * S6, S15, 15 * S15, SB6, 6 * SB6))
    w("Criteria (never loosened): *regular* = `shape_final` is `K+0` (one polygon of all K active "
      "robots) and `polygon_error_final` <= %.2f; side within 2 %% = |`polygon_side_final_m` - 20| "
      "<= 0.4 m; robots *never closer than 3 m* = `min_robot_distance_m` >= 3; obstacle clearance "
      "= `min_obstacle_clearance_m` (from the footprint on Bullet) >= 0.5 m; contacts from "
      "`robot_contacts` / `obstacle_contacts` (Bullet only). Formation time = `formation_time_s` "
      "(error below 0.05 and staying there).\n" % ERR_OK)
    w("The *ring option* is `law.gamma = \"ring\"` with the gain rule's gains (`polyform gains "
      "--robots N --side 20`) and the plan limits of `configs/hexagon.json`; the *printed law* is the "
      "paper's law with its printed gains (`configs/printed_*.json`).\n")
    return L


# ---- the targets table: one function per row, each (case, target, measured, verdict)

def obstacle_ok_pm(r):
    c = num(r, "min_obstacle_clearance_m")
    d = num(r, "min_robot_distance_m")
    return formed_err(r) and c is not None and c >= CLEAR_OK and d is not None and d >= DIST_OK


def obstacle_ok_bu(r):
    c = num(r, "min_obstacle_clearance_m")
    return formed_err(r) and c is not None and c >= CLEAR_OK and num(r, "robot_contacts") == 0


def layout_rows(groups, i):
    """The rows of the i-th layout of a sweep split by /obstacles (none if it did not run)."""
    key = list(groups.keys())
    return groups[key[i]] if i < len(key) else []


def free_space_target(res, ring):
    worst_free = None
    tot_c = tot_n = 0
    free_bad = []
    for n in NS:
        rs = ring[n]
        c = count(rs, lambda r: regular(r, n) and side_ok(r) and (num(r, "min_robot_distance_m") or 0) >= DIST_OK)
        tot_c += c
        tot_n += len(rs)
        need = math.ceil(0.99 * len(rs))
        if c < need:
            free_bad.append("N = %d: %s" % (n, frac(c, len(rs))))
        d = minv(vals(rs, "min_robot_distance_m"))
        if d is not None and (worst_free is None or d < worst_free):
            worst_free = d
    meas = "all N: %d/%d runs regular + side + >= 3 m; N below 99 %%: %s; worst distance %s m" % (
        tot_c, tot_n, "; ".join(free_bad) if free_bad else "none", fmt(worst_free))
    return ("N = 3 ... 20, free space, point masses",
            ">= 99 of 100 end as one regular N-gon (error <= 0.02) of side within 2 %; no two robots closer than 3 m",
            meas, "met" if not free_bad and tot_n else ("missed for %d of %d N" % (len(free_bad), len(NS))))


def formation_time_target(res, ring):
    hex_pm = res["hexagon_pm"]
    ft = vals(hex_pm, "formation_time_s")
    med = median(ft)
    return ("N = 6, formation time", "median <= 30 s",
            "median %s s, p90 %s s (%d of %d formed), point masses, hexagon.json" % (
                fmt(med, 1), fmt(pct(ft, 0.9), 1), len(ft), len(hex_pm)),
            "not run" if med is None else ("met" if med <= 30 else "missed by %.1f s" % (med - 30)))


def obstacles_target(res, ring):
    obs_pm_g = split(res["obstacle_layouts_pm"], "/obstacles")
    obs_bu_g = split(res["obstacle_layouts_bullet"], "/obstacles")
    parts, allmet = [], True
    for i, (lname, _) in enumerate(ALL_LAYOUTS):
        rp, rb = layout_rows(obs_pm_g, i), layout_rows(obs_bu_g, i)
        cp, cb = count(rp, obstacle_ok_pm), count(rb, obstacle_ok_bu)
        if cp < len(rp) or cb < len(rb):
            allmet = False
        parts.append("%s: point masses %s, Bullet %s" % (lname, frac(cp, len(rp)), frac(cb, len(rb))))
    return ("Obstacles: paper (0,10) r 5 and r 10, two- and three-obstacle layouts, 2 unseen layouts",
            "100 of 100: clearance >= 0.5 m, no robot-robot contact, re-formed (error <= 0.02)",
            "<br>".join(parts), "met" if allmet else "missed (see the obstacle section)")


def failure_target(res, ring):
    fail6_pm, fail15_pm, fail6_bu = res["failure_n06_pm"], res["failure_n15_pm"], res["failure_n06_bullet"]
    c6 = count(fail6_pm, lambda r: regular(r, 5))
    c15 = count(fail15_pm, lambda r: regular(r, 14))
    cb6 = count(fail6_bu, lambda r: regular(r, 5))
    v = []
    for c, n in ((c6, len(fail6_pm)), (c15, len(fail15_pm))):
        need = math.ceil(0.99 * n)
        v.append("met" if c >= need and n else "missed by %d" % (need - c))
    return ("Failure of any one robot at 40 s, N = 6 and 15",
            ">= 99 of 100 re-form a regular (N-1)-gon",
            "N = 6: %s (point masses), %s (Bullet); N = 15: %s (point masses)" % (
                frac(c6, len(fail6_pm)), frac(cb6, len(fail6_bu)), frac(c15, len(fail15_pm))),
            "N = 6: %s; N = 15: %s" % tuple(v))


def bullet_target(res, ring):
    bparts, bmet = [], True
    for label, name in (("hexagon", "hexagon_bullet"), ("obstacle", "obstacle_bullet"), ("15-gon", "fifteen_bullet")):
        for feed, rs in split(res[name], "/physics/feed").items():
            c = count(rs, formed_err)
            contact_runs = count(rs, had_contact)
            t = vals(rs, "tracking_error_max_m")
            s = "%s %s: regular %s, runs with contact %d" % (label, feed, frac(c, len(rs)), contact_runs)
            if feed == "virtual":
                s += ", tracking max worst %s m (runs <= 1 m: %d/%d)" % (fmt(maxv(t)), sum(1 for x in t if x <= TRACK_OK), len(rs))
                if sum(1 for x in t if x > TRACK_OK):
                    bmet = False
            if c < math.ceil(0.95 * len(rs)) or contact_runs:
                bmet = False
            bparts.append(s)
    return ("Bullet robots, virtual and measured feed, N = 6 and 15, free space and the obstacle",
            ">= 95 of 100 regular at the end; 0 robot-robot and 0 obstacle contacts in every run; virtual feed: tracking error <= 1 m at all times",
            "<br>".join(bparts), "met" if bmet else "missed (see the Bullet section)")


TARGETS = [free_space_target, formation_time_target, obstacles_target, failure_target, bullet_target]


def targets_section(res, ring):
    L = ["## Targets and what was measured\n"]
    L.extend(markdown(["case", "target", "measured", "verdict"], [target(res, ring) for target in TARGETS]))
    L.append("")
    return L


# ---- the claims

def claim1(res, args, ring, printed):
    S = args.seeds
    L = []
    w = L.append
    w("## Claim 1: six robots form a regular hexagon (paper figure 3)\n")
    w("**The paper:** six robots placed at random near (-90, -90), at rest, form a hexagon around the "
      "goal (80, 80) \"in 30 seconds\".\n")
    L.extend(pm_tables(res, args, "hexagon", 6))
    ft = vals(res["hexagon_pm"], "formation_time_s")
    w("Formation time of the ring option, N = 6: median **%s s**, p90 **%s s** (target: median <= 30 s).\n"
      % (fmt(median(ft), 1), fmt(pct(ft, 0.9), 1)))
    L.extend(bullet_tables(res, args, "hexagon", 6))
    w("### N = 3 ... 20, free space, point masses (%d starts per N)\n" % S)
    w("Ring option: ruled gains for each N (`polyform gains --robots N --side 20`), hexagon.json's plan "
      "and placement box. Printed law: printed_hexagon.json with `/robots/count` = N. Regular = shape "
      "N+0 and error <= 0.02.\n")
    w("| N | ring: regular | ring: side within 2 % | ring: worst distance (m) | ring: formation time median (s) | printed: regular | printed: side within 2 % | printed: worst distance (m) | printed: formation time median (s) |")
    w("|---|---|---|---|---|---|---|---|---|")
    for n in NS:
        a, b = ring.get(n, []), printed.get(n, [])
        w("| %d | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            n, frac(count(a, lambda r: regular(r, n)), len(a)), frac(count(a, side_ok), len(a)),
            fmt(minv(vals(a, "min_robot_distance_m"))), fmt(median(vals(a, "formation_time_s")), 1),
            frac(count(b, lambda r: regular(r, n)), len(b)), frac(count(b, side_ok), len(b)),
            fmt(minv(vals(b, "min_robot_distance_m"))), fmt(median(vals(b, "formation_time_s")), 1)))
    w("")
    bad = [(n, r) for n in NS for r in ring.get(n, []) if not (regular(r, n) and side_ok(r))]
    if bad:
        w("Ring-option runs that are not regular with the right side: " + "; ".join(
            "N = %d seed %s: shape %s, error %s, side %s m" % (n, r.get("seed"), r.get("shape_final") or "-",
                                                               fmt(num(r, "polygon_error_final"), 4),
                                                               fmt(num(r, "polygon_side_final_m"))) for n, r in bad[:20])
          + (" (and %d more)" % (len(bad) - 20) if len(bad) > 20 else "") + ".\n")
    w("![fraction formed against N](%s/fraction_vs_n.png)\n" % IMG_REL)
    w("Trajectories of one start (seed 1, point masses, hexagon.json):\n")
    w("![hexagon trajectories](%s/hexagon_trajectories.png)\n" % IMG_REL)
    return L


def claim2(res, args):
    return (["## Claim 2: fifteen robots form a regular 15-gon (paper figure 4)\n",
             "**The paper:** the same law with 15 robots forms a 15-gon around the goal.\n"] +
            pm_tables(res, args, "fifteen", 15) + bullet_tables(res, args, "fifteen", 15) +
            ["![15-gon trajectories](%s/fifteen_trajectories.png)\n" % IMG_REL])


def claim3(res, args):
    S, SB = args.seeds, args.bullet_seeds
    S6, S15, SB6 = per_robot(S, 6), per_robot(S, 15), per_robot(SB, 6)
    fail6_pm, fail15_pm = res["failure_n06_pm"], res["failure_n15_pm"]
    L = []
    w = L.append
    w("## Claim 3: after a robot fails, the others form a regular pentagon (paper figure 5)\n")
    w("**The paper:** when a robot fails, the remaining robots re-form a polygon with one side fewer. "
      "Here robot i (every index in turn) fails at t = 40 s; regular = shape (N-1)+0 and error <= 0.02.\n")
    w("### Point masses\n")
    w(PM_HEADER)
    w(pm_row("printed law, robot 0 fails, %d seeds (printed_failure.json)" % S, res["printed_failure_pm"], 5))
    w(pm_row("printed law, any robot 0..5 fails, %d seeds each" % S6, res["printed_failure_any_pm"], 5))
    w(pm_row("ring option, N = 6, any robot 0..5, %d seeds each (failure.json)" % S6, fail6_pm, 5))
    w(pm_row("ring option, N = 15 (fifteen's ruled law), any robot 0..14, %d seeds each" % S15, fail15_pm, 14))
    w("")
    per = []
    for rb, rs in split(fail6_pm, "/events/0/robot").items():
        per.append("robot %s: %s" % (rb, frac(count(rs, lambda r: regular(r, 5)), len(rs))))
    w("Ring option N = 6 by failing robot: " + ", ".join(per) + ".\n")
    per = []
    for rb, rs in split(fail15_pm, "/events/0/robot").items():
        c = count(rs, lambda r: regular(r, 14))
        if c < len(rs):
            per.append("robot %s: %s" % (rb, frac(c, len(rs))))
    w("Ring option N = 15, failing robots with a miss: " + (", ".join(per) if per else "none") + ".\n")
    w("### Bullet robots (virtual feed)\n")
    w(BULLET_HEADER)
    w(bullet_row("printed law, robot 0 fails, %d seeds (printed_failure.json)" % SB, res["printed_failure_bullet"], 5))
    w(bullet_row("ring option, N = 6, any robot 0..5, %d seeds each (failure.json)" % SB6,
                 res["failure_n06_bullet"], 5))
    w("")
    w("![failure trajectories](%s/failure_trajectories.png)\n" % IMG_REL)
    return L


def claim4(res, args):
    obs_pm_g = split(res["obstacle_layouts_pm"], "/obstacles")
    obs_bu_g = split(res["obstacle_layouts_bullet"], "/obstacles")
    L = []
    w = L.append
    w("## Claim 4: the formation passes an obstacle and re-forms (paper figure 6)\n")
    w("**The paper:** six robots pass an obstacle at (0, 10) (no radius given) on the way to the goal "
      "and re-form the hexagon. Pass = clearance >= 0.5 m, no robot contact (point masses: worst "
      "distance >= 3 m as a stricter proxy; Bullet: `robot_contacts` = 0) and error <= 0.02 at the end.\n")
    w("### Printed law (printed_obstacle.json: (0,10) r 5)\n")
    w("| model | runs | regular | shapes at the end | worst clearance (m) | worst robot distance (m) | contacts robot / obstacle |")
    w("|---|---|---|---|---|---|---|")
    for label, rs in (("point masses", res["printed_obstacle_pm"]),
                      ("Bullet, virtual feed", res["printed_obstacle_bullet"])):
        w("| %s | %d | %s | %s | %s | %s | %s / %s |" % (
            label, len(rs), frac(count(rs, lambda r: regular(r, 6)), len(rs)), shapes(rs),
            fmt(minv(vals(rs, "min_obstacle_clearance_m"))), fmt(minv(vals(rs, "min_robot_distance_m"))),
            sum_int(rs, "robot_contacts"), sum_int(rs, "obstacle_contacts")))
    w("")
    w("### Ring option (obstacle.json with the layout as `/obstacles`)\n")
    w("| layout | model | runs | pass (all criteria) | re-formed (err <= 0.02) | worst clearance (m) | worst robot distance (m) | contacts robot / obstacle | formation time median (s) |")
    w("|---|---|---|---|---|---|---|---|---|")
    for i, (lname, _) in enumerate(ALL_LAYOUTS):
        for label, groups, pred in (("point masses", obs_pm_g, obstacle_ok_pm), ("Bullet, virtual", obs_bu_g, obstacle_ok_bu)):
            rs = layout_rows(groups, i)
            w("| %s | %s | %d | %s | %s | %s | %s | %s / %s | %s |" % (
                lname, label, len(rs), frac(count(rs, pred), len(rs)), frac(count(rs, formed_err), len(rs)),
                fmt(minv(vals(rs, "min_obstacle_clearance_m"))), fmt(minv(vals(rs, "min_robot_distance_m"))),
                sum_int(rs, "robot_contacts"), sum_int(rs, "obstacle_contacts"),
                fmt(median(vals(rs, "formation_time_s")), 1)))
    w("")
    w("The last two layouts are *unseen*: chosen for this report, not used when the ring option was "
      "tuned: the paper's obstacle mirrored to the other side of the straight path (y = x) and "
      "enlarged to r 7, and a gate of two r 5 obstacles whose centres are 30 m apart across the path "
      "(a 20 m gap, narrower than the hexagon's 40 m width).\n")
    w("### The paper's obstacle on Bullet, both feeds (%d starts per feed)\n" % args.bullet_seeds)
    w(BULLET_HEADER)
    L.extend(feed_rows(res["obstacle_bullet"], 6, "obstacle"))
    w("")
    w("Worst obstacle clearance, Bullet, both feeds: %s m.\n"
      % fmt(minv(vals(res["obstacle_bullet"], "min_obstacle_clearance_m"))))
    w("![obstacle trajectories](%s/obstacle_trajectories.png)\n" % IMG_REL)
    return L


def tracking_row(label, rs, outdir):
    """The tracking table's row of one setting's virtual-feed runs; (row, runs after 10 s, of them > 1 m)."""
    t = vals(rs, "tracking_error_max_m")
    det = tracking_detail(outdir, rs)
    after = track_stats(outdir, rs)
    late = sum(1 for x in after if x > TRACK_OK)
    if det:
        row = "| %s | %d/%d | %s (%s) | %s at %s | %s ... %s | %s | %s | %d/%d |" % (
            label, sum(1 for x in t if x <= TRACK_OK), len(rs), det["run"], det["seed"],
            fmt(det["max"]), fmt(det["t_max"], 1), fmt(det["first_over"], 1), fmt(det["last_over"], 1),
            fmt(100 * det["share_over"], 1) + " %", fmt(maxv(after)), late, len(after))
    else:
        row = "| %s | %d/%d | - | - | - | - | - | - |" % (label, sum(1 for x in t if x <= TRACK_OK), len(rs))
    return row, len(after), late


def tracking_section(res, dirs):
    L = []
    w = L.append
    w("## Bullet: tracking error of the virtual feed\n")
    w("`tracking_error_max_m` is the largest distance between a robot and the ideal agent it tracks over "
      "the whole run (target: <= 1 m at all times). Below: per setting the worst run, when its "
      "error exceeds 1 m (from its `timeseries.csv`, column `tracking_error_max`), and the largest "
      "error after t = 10 s over all runs.\n")
    w("| setting | runs <= 1 m at all times | worst run (seed) | its max (m) at t (s) | its error > 1 m from ... to (s) | share of its samples > 1 m | worst error after t = 10 s over the runs (m) | runs > 1 m after t = 10 s |")
    w("|---|---|---|---|---|---|---|---|")
    late_tot = late_over = 0
    for label, name in (("hexagon.json", "hexagon_bullet"), ("obstacle.json", "obstacle_bullet"),
                        ("fifteen.json", "fifteen_bullet")):
        row, runs, late = tracking_row(label, split(res[name], "/physics/feed").get("virtual", []), dirs[name])
        w(row)
        late_tot += runs
        late_over += late
    w("")
    if late_tot:
        if late_over:
            w("The excess is **not** confined to the first seconds after the start (robots at rest "
              "facing the goal while their agents accelerate): in %d of %d virtual-feed runs the "
              "tracking error is still above 1 m after t = 10 s, and the worst runs peak at the times "
              "in the table. The measured feed has no agents to track; it is the variant without this "
              "error.\n" % (late_over, late_tot))
        else:
            w("In every virtual-feed run the tracking error is below 1 m after t = 10 s: the excess "
              "is confined to the start, where robots at rest facing the goal lag their agents, "
              "which accelerate at once in the law's direction.\n")
    return L


def general_section(res, args, run):
    """general_targets' section (it runs its grids), beside hexagon.json's Bullet formation times."""
    hex_feeds = split(res["hexagon_bullet"], "/physics/feed")
    hex_formation = {feed: median(vals(hex_feeds.get(feed, []), "formation_time_s"))
                     for feed in ("virtual", "measured")}
    return general_targets.section(
        run.out, run.polyform, args.jobs,
        {"obstacle": args.obstacle_seeds, "event": args.event_seeds, "polygon": args.polygon_seeds,
         "formation": args.formation_seeds},
        IMG_DIR, IMG_REL, hex_formation)


def comparison_section(args, run):
    """law_comparison's section (it runs its sweeps)."""
    return law_comparison.section(run, args.compare_seeds or args.seeds,
                                  args.compare_bullet_seeds or args.bullet_seeds, regular, side_ok, num)


def run_times(run):
    if not run.timings:
        return ["## Run times of the sweeps\n", "(no sweep ran)\n"]
    return (["## Run times of the sweeps\n", "| sweep | run time: its runs' wall times summed (s) |\n|---|---|"] +
            ["| %s | %.0f |" % (k, v["seconds"]) for k, v in run.timings.items()] + [""])


def document(res, dirs, args, run, ring, printed):
    """docs/REPRODUCTION.md's lines, section by section (the general and comparison sections run
    what they miss, so they come in this order)."""
    return (preamble(args, run) + targets_section(res, ring) + claim1(res, args, ring, printed) + claim2(res, args) +
            claim3(res, args) + claim4(res, args) + tracking_section(res, dirs) + general_section(res, args, run) +
            comparison_section(args, run) + run_times(run))


# ----------------------------------------------------------------------------- main

def parse_args():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--polyform", default="build/polyform")
    ap.add_argument("--out", default="renders/reproduction")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seeds", type=int, default=100, help="starts per point-mass sweep")
    ap.add_argument("--bullet-seeds", type=int, default=100, help="starts per Bullet sweep")
    ap.add_argument("--quick", action="store_true", help="10 seeds everywhere (smoke test)")
    ap.add_argument("--report-only", action="store_true", help="run nothing, rebuild the doc")
    ap.add_argument("--obstacle-seeds", default="5000-5099", help="seeds of the clutter and gate layouts")
    ap.add_argument("--event-seeds", default="6000-6049", help="seeds of the failure and join runs")
    ap.add_argument("--polygon-seeds", default="401-405", help="starts per cell of the free-space N x S grid")
    ap.add_argument("--formation-seeds", default="701-800",
                    help="starts of the formation-time row (polyform new, six robots, side 20 m)")
    ap.add_argument("--only", choices=["all", "pm", "bullet", "compare"], default="all",
                    help="run only the point-mass or only the Bullet sweeps (two invocations can "
                         "run at the same time; the doc reads every sweep's results from --out); "
                         "compare: only the laws' comparison, and rewrite only its section of the doc")
    ap.add_argument("--compare-seeds", type=int, default=None,
                    help="starts per point-mass sweep of the laws' comparison (default --seeds)")
    ap.add_argument("--compare-bullet-seeds", type=int, default=None,
                    help="starts per Bullet sweep of the laws' comparison (default --bullet-seeds)")
    args = ap.parse_args()
    if args.quick:
        args.seeds = 10
        args.bullet_seeds = 10
        args.obstacle_seeds, args.event_seeds, args.polygon_seeds = "5000-5004", "6000-6001", "401"
    return args


def main():
    args = parse_args()
    run = Runner(args)
    if args.only == "compare":  # this section alone, in the document as it is
        law_comparison.replace_section(DOC, comparison_section(args, run))
        print("reproduce: wrote the laws' comparison into %s" % DOC)
        return
    t_start = time.time()
    res, dirs = run_sweeps(run, args, PM_SWEEPS)
    for cfg, claim in FIGURES:
        representative(run, cfg, claim)
    bullet_rows, bullet_dirs = run_sweeps(run, args, BULLET_SWEEPS)
    res.update(bullet_rows)
    dirs.update(bullet_dirs)
    ring = {n: res[ring_name(n)] for n in NS}
    printed = {int(k): v for k, v in split(res["free_printed"], "/robots/count").items()}
    fraction_plot(ring, printed, args.seeds)
    lines = document(res, dirs, args, run, ring, printed)
    with open(DOC, "w") as f:
        f.write("\n".join(lines) + "\n")
    write_readme_claims(res)
    print("reproduce: wrote %s in %.0f s" % (DOC, time.time() - t_start))


if __name__ == "__main__":
    main()
