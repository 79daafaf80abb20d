#!/usr/bin/env python3
"""Plot a polyform run's polygon error and minimum distances from its CSV files.

    polyform run configs/obstacle.json --model point-mass --no-render --out /tmp/obs
    python3 examples/analyse_run.py /tmp/obs            # writes /tmp/obs-analysis.png

Reads timeseries.csv (and contacts.csv, when the run has one) with pandas (columns:
docs/outputs.md) and draws, against time, the polygon error (log scale, with the 0.05
threshold under which the formation counts as formed) and the smallest robot-robot distance
and obstacle clearance, with matplotlib's Agg backend (no display needed).
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # headless: before pyplot is imported
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

FORMED_POLYGON_ERROR = 0.05  # metrics.json's formation threshold (src/sim/recorder.hpp)


def formation_time(series: pd.DataFrame) -> float | None:
    """First sample time after which the polygon error stays <= the threshold to the end."""
    formed = series["polygon_error"] <= FORMED_POLYGON_ERROR  # NaN (fewer than 3 robots) is not formed
    if not formed.iloc[-1]:
        return None
    last_unformed = (~formed).to_numpy().nonzero()[0]
    start = 0 if len(last_unformed) == 0 else last_unformed[-1] + 1
    return float(series["t"].iloc[start])


def analyse(run: pathlib.Path, out: pathlib.Path) -> dict:
    series = pd.read_csv(run / "timeseries.csv")
    contacts_path = run / "contacts.csv"
    contacts = pd.read_csv(contacts_path) if contacts_path.exists() else pd.DataFrame(columns=["t"])
    has_obstacles = series["min_obstacle_clearance"].notna().any()

    fig, (ax_error, ax_distance) = plt.subplots(2, 1, sharex=True, figsize=(9, 6.5), constrained_layout=True)
    ax_error.semilogy(series["t"], series["polygon_error"], color="tab:blue", label="polygon error")
    ax_error.axhline(FORMED_POLYGON_ERROR, color="grey", linestyle="--", label=f"formed ({FORMED_POLYGON_ERROR})")
    formed_at = formation_time(series)
    if formed_at is not None:
        ax_error.axvline(formed_at, color="tab:green", linestyle=":", label=f"formed at {formed_at:.1f} s")
    ax_error.set_ylabel("polygon error")
    ax_error.legend(loc="upper right")
    ax_error.set_title(f"{run.name}: formation")

    ax_distance.plot(series["t"], series["min_robot_distance"], color="tab:orange", label="closest robot pair (m)")
    if has_obstacles:
        ax_distance.plot(series["t"], series["min_obstacle_clearance"], color="tab:brown",
                         label="obstacle clearance (m)")
    for t in contacts["t"]:
        ax_distance.axvline(t, color="red", alpha=0.3, linewidth=0.8)
    ax_distance.axhline(0.0, color="black", linewidth=0.6)
    ax_distance.set_xlabel("t (s)")
    ax_distance.set_ylabel("distance (m)")
    ax_distance.legend(loc="upper right")
    fig.savefig(out, dpi=100)
    plt.close(fig)

    return {
        "formed_at_s": formed_at,
        "min_robot_distance_m": float(series["min_robot_distance"].min()),
        "min_obstacle_clearance_m": float(series["min_obstacle_clearance"].min()) if has_obstacles else None,
        "contacts": len(contacts),
    }


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=pathlib.Path, help="a run's output folder (holds timeseries.csv)")
    parser.add_argument("--out", type=pathlib.Path,
                        help="the PNG to write (default RUN-analysis.png beside the run's folder: a run "
                             "refuses to replace a folder that holds files it did not write)")
    args = parser.parse_args(argv)
    if not (args.run / "timeseries.csv").exists():
        print(f"analyse_run.py: {args.run} holds no timeseries.csv (not a run's output folder)", file=sys.stderr)
        return 2
    run = args.run.resolve()
    out = args.out or run.with_name(run.name + "-analysis.png")
    summary = analyse(args.run, out)
    formed = f"formed at {summary['formed_at_s']:.1f} s" if summary["formed_at_s"] is not None else "never formed"
    clearance = summary["min_obstacle_clearance_m"]
    print(f"{args.run}: {formed}, closest pair {summary['min_robot_distance_m']:.2f} m"
          + (f", obstacle clearance {clearance:.2f} m" if clearance is not None else "")
          + f", {summary['contacts']} contacts; wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
