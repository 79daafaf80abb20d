"""Shared by the grid scripts (polygon_grid.py, obstacle_grid.py, event_grid.py): seed ranges,
the options every grid has, and running a grid's jobs in parallel."""
import concurrent.futures as cf
import os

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


def tracking(within, runs, worst):
    """'within/runs (worst)' for the virtual feed's tracking, '-' where there is none."""
    return "-" if worst is None else f"{within}/{runs} ({worst:.2f})"
