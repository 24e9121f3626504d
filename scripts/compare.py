#!/usr/bin/python3
"""Figures of an `iceplan batch` directory: the runs' paths and their yardstick metrics.

    /usr/bin/python3 scripts/compare.py BATCH_DIR [--out DIR] [--format png]

Reads BATCH_DIR/summary.csv (and batch.json for the axis names) and each run's
waypoints.csv and summary.json, and writes into DIR (default BATCH_DIR/figures):

  paths_<target set>.png  one per target set (the `targets` axis, or all runs): the planned
                          paths overlaid, one colour per objective, one panel per combination
                          of the other axes; targets drawn with their overflight radius.
  metrics.png             bar charts of the yardstick metrics, runs grouped by the non-objective
                          axes, one colour per objective.

Uses Debian's python3 with numpy, pandas and matplotlib (not a virtualenv's python3).
"""

import argparse
import json
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

OBJECTIVE_COLOURS = {
    "quadratic": "tab:blue",
    "norm": "tab:orange",
    "exponential": "tab:green",
    "uncertainty": "tab:red",
}
OBJECTIVE_ORDER = list(OBJECTIVE_COLOURS)

# (column, title); units are in the column names.
METRICS = [
    ("min_distance_worst_m", "worst closest approach [m]"),
    ("min_distance_mean_m", "mean closest approach [m]"),
    ("targets_overflown", "targets overflown"),
    ("overflights_total", "overflights (all targets)"),
    ("uncertainty_integral_total_s", "uncertainty integral, sum [U s]"),
    ("uncertainty_final_total", "final uncertainty, sum [U]"),
    ("accel_effort_m2ps4", "sum a^2 [m^2/s^4]"),
    ("bank_effort_rad2", "sum phi^2 [rad^2]"),
    ("path_length_m", "path length [m]"),
    ("iterations", "Ipopt iterations"),
    ("solve_wall_ms", "solve wall time [ms]"),
    ("rk4_max_position_deviation_m", "RK4 deviation [m]"),
]


def fail(message):
    print(f"compare.py: error: {message}", file=sys.stderr)
    sys.exit(2)


def axis_names(batch_dir, table):
    """The sweep's axes, in file order: from batch.json, else the columns before `objective`."""
    manifest = batch_dir / "batch.json"
    if manifest.exists():
        with open(manifest) as f:
            return [axis["name"] for axis in json.load(f).get("axes", [])]
    columns = list(table.columns)
    return columns[columns.index("run_dir") + 1 : columns.index("objective")]


def objective_colour(objective):
    return OBJECTIVE_COLOURS.get(objective, "tab:gray")


def configuration(row, axes):
    """The run's values of the given axes, as a label ("segments=30, k=0.02")."""
    return ", ".join(f"{a}={row[a]}" for a in axes) if axes else "all runs"


def read_targets(run_dir):
    path = run_dir / "summary.json"
    if not path.exists():
        return [], None
    with open(path) as f:
        summary = json.load(f)
    return summary.get("targets", []), summary.get("overflight_radius_m")


def draw_paths(batch_dir, table, axes, out_dir, fmt):
    written = []
    set_axis = "targets" if "targets" in axes else None
    kind_axis = next((a for a in axes if a in ("kind", "objective.kind")), None)
    other = [a for a in axes if a not in (kind_axis, set_axis)]
    groups = table.groupby(set_axis, sort=False) if set_axis else [("all", table)]
    for set_name, runs in groups:
        panels = list(dict.fromkeys(configuration(row, other) for _, row in runs.iterrows()))
        cols = min(3, len(panels))
        rows = math.ceil(len(panels) / cols)
        fig, grid = plt.subplots(rows, cols, figsize=(5.0 * cols, 4.6 * rows), squeeze=False)
        for ax in grid.flat[len(panels) :]:
            ax.set_visible(False)
        for panel, ax in zip(panels, grid.flat):
            drawn_targets = False
            for _, row in runs.iterrows():
                if configuration(row, other) != panel:
                    continue
                run_dir = batch_dir / row["run_dir"]
                waypoints = run_dir / "waypoints.csv"
                solved = row.get("outcome") == "solved"
                name = row[kind_axis] if kind_axis else row["objective"]
                label = name + ("" if solved else f" ({row.get('outcome')})")
                if waypoints.exists():
                    path = pd.read_csv(waypoints)
                    ax.plot(path["east_m"], path["north_m"], marker=".", markersize=3,
                            linewidth=1.4, color=objective_colour(row["objective"]),
                            linestyle="-" if solved else "--", label=label)
                if not drawn_targets:
                    targets, radius = read_targets(run_dir)
                    for t in targets:
                        ax.plot(t["east_m"], t["north_m"], "kx", markersize=8)
                        if radius:
                            ax.add_patch(plt.Circle((t["east_m"], t["north_m"]), radius,
                                                    fill=False, color="k", linewidth=0.6))
                    drawn_targets = bool(targets)
            ax.set_title(panel, fontsize=9)
            ax.set_xlabel("east [m]")
            ax.set_ylabel("north [m]")
            ax.set_aspect("equal", adjustable="datalim")
            ax.grid(True, linewidth=0.3)
            ax.legend(fontsize=8, loc="best")
        fig.suptitle(f"Planned paths, target set {set_name}\n(x: targets, circles: overflight radius)",
                     fontsize=10)
        fig.tight_layout()
        path = out_dir / f"paths_{set_name}.{fmt}"
        fig.savefig(path, dpi=120)
        plt.close(fig)
        written.append(path)
    return written


def draw_metrics(table, axes, out_dir, fmt):
    other = [a for a in axes if a not in ("kind", "objective.kind")]
    configs = list(dict.fromkeys(configuration(row, other) for _, row in table.iterrows()))
    objectives = [o for o in OBJECTIVE_ORDER if o in set(table["objective"])]
    objectives += [o for o in dict.fromkeys(table["objective"]) if o not in objectives]
    metrics = [(c, t) for c, t in METRICS if c in table.columns]
    cols = 3
    rows = math.ceil(len(metrics) / cols)
    width = max(4.5, 0.35 * len(configs) * max(len(objectives), 1) + 1.5)
    fig, grid = plt.subplots(rows, cols, figsize=(width * cols, 3.4 * rows), squeeze=False)
    for ax in grid.flat[len(metrics) :]:
        ax.set_visible(False)
    bar = 0.8 / max(len(objectives), 1)
    for (column, title), ax in zip(metrics, grid.flat):
        values = pd.to_numeric(table[column], errors="coerce")
        for i, objective in enumerate(objectives):
            xs, hs = [], []
            for x, config in enumerate(configs):
                mask = (table["objective"] == objective) & (
                    table.apply(lambda r: configuration(r, other), axis=1) == config)
                v = values[mask]
                if len(v) and not math.isnan(v.iloc[0]):
                    xs.append(x + (i - (len(objectives) - 1) / 2) * bar)
                    hs.append(v.iloc[0])
            ax.bar(xs, hs, width=bar, color=objective_colour(objective), label=objective)
        ax.set_title(title, fontsize=9)
        ax.set_xticks(range(len(configs)))
        ax.set_xticklabels(configs, rotation=30, ha="right", fontsize=7)
        ax.grid(True, axis="y", linewidth=0.3)
    grid.flat[0].legend(fontsize=8)
    fig.suptitle("Yardstick metrics (the same for every objective)")
    fig.tight_layout()
    path = out_dir / f"metrics.{fmt}"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return [path]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("batch", help="batch output directory (or its summary.csv)")
    parser.add_argument("--out", help="figure directory (default BATCH/figures)")
    parser.add_argument("--format", default="png", help="image format (default png)")
    args = parser.parse_args()

    batch = Path(args.batch)
    summary = batch if batch.suffix == ".csv" else batch / "summary.csv"
    batch_dir = summary.parent
    if not summary.exists():
        fail(f"{summary} does not exist: run `iceplan batch` first")
    table = pd.read_csv(summary, dtype=str, keep_default_na=False)
    if table.empty:
        fail(f"{summary} has no runs")
    for column in ("run_dir", "objective"):
        if column not in table.columns:
            fail(f"{summary} is not an iceplan batch summary (no column {column})")
    axes = axis_names(batch_dir, table)
    out_dir = Path(args.out) if args.out else batch_dir / "figures"
    out_dir.mkdir(parents=True, exist_ok=True)
    written = draw_paths(batch_dir, table, axes, out_dir, args.format)
    written += draw_metrics(table, axes, out_dir, args.format)
    for path in written:
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
