"""Shared by the grid scripts (polygon_grid.py, obstacle_grid.py, event_grid.py): seed ranges,
the options every grid has, running a grid's jobs in parallel, one run of what `polyform new`
writes, the judgements of a run's metrics, and the markdown table and main every grid prints."""
import concurrent.futures as cf
import json
import os
import subprocess

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def seed_range(text):
    """'301-305' -> [301, ..., 305]; '7' -> [7]."""
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi or lo) + 1))


def add_common(ap, out_name):
    """--jobs, --polyform and --out (renders/<out_name> by default)."""
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--polyform", default=os.path.join(REPO, "build", "polyform"))
    ap.add_argument("--out", default=os.path.join(REPO, "renders", out_name))


def run_cells(cells, seeds, jobs, run_one):
    """run_one(*cell, seed) for every cell and seed, `jobs` at a time; {cell: [results]}."""
    work = [cell + (seed,) for cell in cells for seed in seeds]
    with cf.ThreadPoolExecutor(jobs) as ex:
        results = list(ex.map(lambda j: run_one(*j), work))
    by_cell = {}
    for job, r in zip(work, results):
        by_cell.setdefault(job[:-1], []).append(r)
    return by_cell


def run_new(polyform, out_root, name, new_args, edit):
    """The metrics of run <out_root>/<name>. Unless it has them already: the experiment that
    `polyform new NEW_ARGS` prints, changed by edit(doc) and with rendering off, is written to
    <name>.json beside it and run."""
    out = os.path.join(out_root, name)
    if not os.path.exists(os.path.join(out, "metrics.json")):
        made = subprocess.run([polyform, "new"] + new_args, check=True, capture_output=True, text=True)
        doc = json.loads(made.stdout)
        edit(doc)
        doc["render"] = {"enabled": False}
        os.makedirs(out_root, exist_ok=True)
        config = out + ".json"
        with open(config, "w") as f:
            json.dump(doc, f)
        subprocess.run([polyform, "run", config, "--quiet", "--out", out], check=True)
    with open(os.path.join(out, "metrics.json")) as f:
        return json.load(f)


def regular(m, k, side):
    """The run ends as one regular k-gon: error <= 0.02, side within 2 %."""
    return (m["shape_final"] == f"{k}+0" and m["polygon_error_final"] <= 0.02 and
            abs(m["polygon_side_final_m"] - side) <= 0.02 * side)


def contact(m):
    """The run had a robot-robot or robot-obstacle contact."""
    return (m.get("robot_contacts") or 0) + (m.get("obstacle_contacts") or 0) > 0


def tracking(within, runs, worst):
    """'within/runs (worst)' for the virtual feed's tracking, '-' where there is none."""
    return "-" if worst is None else f"{within}/{runs} ({worst:.2f})"


def markdown(header, rows):
    """Markdown lines of a table: the header's cells, the rule, one line per row of cells."""
    return (["| " + " | ".join(header) + " |", "|" + "---|" * len(header)] +
            ["| " + " | ".join(str(c) for c in row) + " |" for row in rows])


def column_table(columns, rows):
    """markdown() of a table given as [(header, cell(row) -> text)], one line per row."""
    return markdown([h for h, _ in columns], [[cell(r) for _, cell in columns] for r in rows])


def field(header, key=None):
    """A column of a stats() row's value KEY (the header by default) as it prints."""
    return (header, lambda r: f"{r[key or header]}")


def of_runs(header, key):
    """A column 'KEY/runs' of a stats() row."""
    return (header, lambda r: f"{r[key]}/{r['runs']}")


# Columns more than one grid's table has, of its stats() rows.
N = field("N", "n")
FEED = field("feed")
CONTACT = ("runs with a contact", lambda r: "-" if r["contact"] is None else str(r["contact"]))
CLOSEST = ("closest pair (m)", lambda r: f"{r['closest']:.2f}")
CLOSER_THAN_3 = ("runs closer than 3 m", lambda r: f"{r['closer_than_3']}")
TRACKING = ("runs tracking <= 1 m (worst, m)", lambda r: tracking(r["track_within_1m"], r["runs"], r["track_worst"]))


def main(parser, stats, columns):
    """A grid script's main: the table of the cells its options ask for, printed."""
    print("\n".join(column_table(columns, stats(parser().parse_args()))), flush=True)
