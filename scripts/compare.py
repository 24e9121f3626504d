#!/usr/bin/python3
"""Figures of an `iceplan batch` directory: the runs' paths and their yardstick metrics.

    /usr/bin/python3 scripts/compare.py BATCH_DIR [--out DIR] [--format png]

Reads BATCH_DIR/summary.csv (and batch.json for the axes) and each run's waypoints.csv,
simulation.csv and summary.json, and writes into DIR (default BATCH_DIR/figures):

  paths_<target set>.png  one per target set (the `targets` axis, or all runs): the planned
                          paths overlaid, one colour per objective (or, in a sweep with no
                          objective axis, per value of its last axis), one panel per
                          combination of the other axes. Targets are drawn with their name and
                          overflight radius; each legend entry carries the run's yardstick.
  metrics.png             bar charts of the yardstick metrics, one group of bars per
                          combination of the other axes, one colour as in the paths; hatched
                          bars are runs that did not solve.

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
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402
from summary_keys import FILE as SUMMARY_FILE  # noqa: E402
from summary_keys import Horizon, Start, Summary, Target  # noqa: E402

OBJECTIVE_COLOURS = {
    "quadratic": "tab:blue",
    "norm": "tab:orange",
    "exponential": "tab:green",
    "uncertainty": "tab:red",
}
OTHER_COLOURS = [f"C{i}" for i in range(10)]  # a sweep without an objective axis

LOWER = "lower is better"
HIGHER = "higher is better"
# (column, title, hint, whole numbers); units are in the column names.
METRICS = [
    ("uncertainty_integral_total_s", "uncertainty integral, sum over targets [U s]", LOWER, False),
    ("uncertainty_final_total", "final uncertainty, sum over targets [U]", LOWER, False),
    ("min_distance_worst_m", "worst closest approach [m]", LOWER, False),
    ("min_distance_mean_m", "mean closest approach [m]", LOWER, False),
    ("targets_overflown", "targets overflown", HIGHER, True),
    ("overflights_total", "overflights, all targets", HIGHER, True),
    ("accel_effort_m2ps4", "control effort: sum a^2 [m^2/s^4]", LOWER, False),
    ("bank_effort_rad2", "control effort: sum phi^2 [rad^2]", LOWER, False),
    ("path_length_m", "path length [m]", None, False),
    ("rk4_max_position_deviation_m", "RK4 deviation from the plan [m]", LOWER, False),
    ("iterations", "Ipopt iterations", LOWER, True),
    ("solve_wall_ms", "solve wall time [ms] (timing: varies)", LOWER, False),
]
MAX_LABELLED_BARS = 40  # value labels on the bars up to this many bars a panel


def fail(message):
    print(f"compare.py: error: {message}", file=sys.stderr)
    sys.exit(2)


def read_axes(batch_dir, table):
    """The sweep's axes in file order as (key_path, column name)."""
    manifest = batch_dir / "batch.json"
    if manifest.exists():
        with open(manifest) as f:
            axes = [(a["key_path"], a["name"]) for a in json.load(f).get("axes", [])]
        return [(k, n) for k, n in axes if n in table.columns]
    columns = list(table.columns)
    names = columns[columns.index("run_dir") + 1 : columns.index("objective")]
    return [("objective.kind" if n == "kind" else n, n) for n in names]


class Roles:
    """Which axis splits figures (target set), which colours lines, which make panels."""

    def __init__(self, axes, table):
        names = [n for _, n in axes]
        self.target_set = next((n for k, n in axes if k == "targets"), None)
        kind = next((n for k, n in axes if k == "objective.kind"), None)
        rest = [n for n in names if n not in (kind, self.target_set)]
        if kind is not None:
            self.colour = kind
        elif rest:
            self.colour = rest[-1]
        else:
            self.colour = None
        self.panels = [n for n in rest if n != self.colour]
        self.key_paths = {k for k, _ in axes}
        values = list(dict.fromkeys(table[self.colour])) if self.colour else ["all"]
        self.colour_values = values
        self.by_objective = kind is not None

    def colour_of(self, row):
        if self.by_objective:
            return OBJECTIVE_COLOURS.get(row["objective"], "tab:gray")
        if self.colour is None:
            return OBJECTIVE_COLOURS.get(row["objective"], "tab:gray")
        index = self.colour_values.index(row[self.colour])
        return OTHER_COLOURS[index % len(OTHER_COLOURS)]

    def label_of(self, row):
        if self.colour is None:
            return row["objective"]
        value = row[self.colour]
        return value if self.by_objective else f"{self.colour}={value}"

    def legend_entries(self, table):
        entries = []
        for value in self.colour_values:
            row = table[table[self.colour] == value].iloc[0] if self.colour else table.iloc[0]
            entries.append(Patch(color=self.colour_of(row), label=self.label_of(row)))
        return entries


def configuration(row, axes):
    """The run's values of the given axes, as a label ("segments=30, k=0.02")."""
    return ", ".join(f"{a}={row[a]}" for a in axes)


def constants(runs, roles):
    """What the runs of a panel share that no axis varies: horizon and Hessian."""
    first = runs.iloc[0]
    parts = [] if roles.by_objective else [f"{first['objective']} objective"]
    if "horizon.segments" not in roles.key_paths:
        parts.append(f"{first['horizon_segments']} segments")
    if "horizon.segment_length_s" not in roles.key_paths:
        parts.append(f"T = {first['horizon_segment_length_s']} s")
    if "solver.hessian" not in roles.key_paths:
        parts.append(f"{first['hessian']} Hessian")
    return ", ".join(parts)


def number(row, column):
    try:
        return float(row[column])
    except (KeyError, ValueError):
        return math.nan


def yardstick_text(row):
    """The legend's short yardstick of a run."""
    parts = []
    integral = number(row, "uncertainty_integral_total_s")
    if not math.isnan(integral):
        parts.append(rf"$\Sigma\int U\,dt$ = {integral:.0f} U s")
    worst = number(row, "min_distance_worst_m")
    if not math.isnan(worst):
        parts.append(f"worst closest approach {worst:.1f} m")
    passes = number(row, "overflights_total")
    if not math.isnan(passes):
        parts.append(f"{int(passes)} overflight{'' if passes == 1 else 's'}")
    return ", ".join(parts)


def read_json(path):
    if not path.exists():
        return None
    with open(path) as f:
        return json.load(f)


def draw_targets(ax, summary, horizon_s):
    radius = summary.get(Summary.OVERFLIGHT_RADIUS_M)
    for t in summary.get(Summary.TARGETS, []):
        n, e = t[Target.NORTH_M], t[Target.EAST_M]
        ax.plot(e, n, "kx", markersize=8, zorder=5)
        if radius:
            ax.add_patch(plt.Circle((e, n), radius, fill=False, color="k", linewidth=0.7,
                                    zorder=5))
        vn, ve = t.get(Target.DRIFT_NORTH_MPS, 0.0), t.get(Target.DRIFT_EAST_MPS, 0.0)
        if vn or ve:  # its drift over the horizon
            ax.annotate("", xy=(e + ve * horizon_s, n + vn * horizon_s), xytext=(e, n),
                        arrowprops={"arrowstyle": "->", "color": "k", "linestyle": "--"})
        ax.annotate(t[Target.NAME], (e, n), xytext=(6, 6), textcoords="offset points", fontsize=8)


def draw_run(ax, run_dir, row, roles):
    solved = row.get("outcome") == "solved"
    colour = roles.colour_of(row)
    style = "-" if solved else "--"
    label = roles.label_of(row) + ("" if solved else f" ({row.get('outcome')})")
    yardstick = yardstick_text(row)
    if yardstick:
        label += f": {yardstick}"
    nodes = run_dir / "waypoints.csv"
    flight = run_dir / "simulation.csv"
    if not nodes.exists():
        ax.plot([], [], color=colour, linestyle=style, label=label + " (no path)")
        return
    waypoints = pd.read_csv(nodes)
    if flight.exists():  # the plan's inputs flown by RK4: the curve between the nodes
        simulated = pd.read_csv(flight)
        ax.plot(simulated["east_m"], simulated["north_m"], color=colour, linestyle=style,
                linewidth=1.5, label=label)
        ax.plot(waypoints["east_m"], waypoints["north_m"], ".", color=colour, markersize=3.5)
    else:
        ax.plot(waypoints["east_m"], waypoints["north_m"], marker=".", markersize=3.5,
                color=colour, linestyle=style, linewidth=1.5, label=label)
    ax.plot(waypoints["east_m"].iloc[-1], waypoints["north_m"].iloc[-1], "o", color=colour,
            markersize=5, markeredgecolor="k", markeredgewidth=0.5)


def draw_paths(batch_dir, table, roles, out_dir, fmt):
    written = []
    if roles.target_set:
        groups = table.groupby(roles.target_set, sort=False)
    else:
        groups = [("all", table)]
    for set_name, runs in groups:
        panels = list(dict.fromkeys(configuration(row, roles.panels)
                                    for _, row in runs.iterrows()))
        cols = min(3, len(panels))
        rows = math.ceil(len(panels) / cols)
        fig, grid = plt.subplots(rows, cols, figsize=(6.4 * cols, 7.0 * rows), squeeze=False)
        for ax in grid.flat[len(panels):]:
            ax.set_visible(False)
        for panel, ax in zip(panels, grid.flat):
            in_panel = runs[[configuration(r, roles.panels) == panel for _, r in runs.iterrows()]]
            drawn_targets = False
            start = None
            for _, row in in_panel.iterrows():
                run_dir = batch_dir / row["run_dir"]
                draw_run(ax, run_dir, row, roles)
                summary = read_json(run_dir / SUMMARY_FILE)
                if summary and not drawn_targets:
                    horizon = summary[Summary.HORIZON]
                    draw_targets(ax, summary,
                                 horizon[Horizon.SEGMENTS] * horizon[Horizon.SEGMENT_LENGTH_S])
                    start = summary.get(Summary.START)
                    drawn_targets = True
            if start:
                ax.plot(start[Start.EAST_M], start[Start.NORTH_M], "k^", markersize=8, zorder=6)
                ax.annotate("start", (start[Start.EAST_M], start[Start.NORTH_M]), xytext=(6, -10),
                            textcoords="offset points", fontsize=8)
            title = "\n".join(t for t in (constants(in_panel, roles), panel) if t)
            ax.set_title(title, fontsize=9)
            ax.set_xlabel("east [m]")
            ax.set_ylabel("north [m]")
            ax.set_aspect("equal", adjustable="datalim")
            ax.grid(True, linewidth=0.3)
            ax.legend(fontsize=7.5, loc="upper center", bbox_to_anchor=(0.5, -0.11),
                      frameon=False)
        fig.suptitle(f"Planned paths, target set {set_name}" if roles.target_set
                     else "Planned paths", fontsize=11)
        fig.text(0.5, 0.005,
                 "line: the plan's inputs flown by RK4; dots: its nodes; filled circle: the end; "
                 "triangle: the start\nx: a target, circle around it: the overflight radius",
                 ha="center", va="bottom", fontsize=7.5, color="0.3")
        fig.tight_layout(rect=(0, 0.04, 1, 1))
        path = out_dir / f"paths_{set_name}.{fmt}"
        fig.savefig(path, dpi=120)
        plt.close(fig)
        written.append(path)
    return written


def draw_metrics(table, roles, out_dir, fmt):
    group_axes = ([roles.target_set] if roles.target_set else []) + roles.panels
    group_of = [configuration(row, group_axes) or "all runs" for _, row in table.iterrows()]
    groups = list(dict.fromkeys(group_of))
    colour_values = roles.colour_values
    colour_of_row = [row[roles.colour] if roles.colour else "all" for _, row in table.iterrows()]
    metrics = [m for m in METRICS if m[0] in table.columns]
    cols = 3
    rows = math.ceil(len(metrics) / cols)
    bars = len(groups) * len(colour_values)
    width = max(5.0, 0.32 * bars + 1.5)
    fig, grid = plt.subplots(rows, cols, figsize=(width * cols, 3.6 * rows), squeeze=False)
    for ax in grid.flat[len(metrics):]:
        ax.set_visible(False)
    bar = 0.8 / max(len(colour_values), 1)
    long_labels = max(len(g) for g in groups) > 14
    for (column, title, hint, whole), ax in zip(metrics, grid.flat):
        values = pd.to_numeric(table[column], errors="coerce")
        for i, value in enumerate(colour_values):
            offset = (i - (len(colour_values) - 1) / 2) * bar
            for x, group in enumerate(groups):
                hits = [r for r in range(len(table))
                        if group_of[r] == group and colour_of_row[r] == value]
                if not hits:
                    continue
                r = hits[0]
                row = table.iloc[r]
                v = values.iloc[r]
                if math.isnan(v):
                    ax.text(x + offset, 0, "n/a", ha="center", va="bottom", fontsize=6,
                            rotation=90)
                    continue
                solved = row.get("outcome") == "solved"
                ax.bar(x + offset, v, width=bar, color=roles.colour_of(row),
                       hatch=None if solved else "///", edgecolor="k" if not solved else None,
                       linewidth=0.5)
                if bars <= MAX_LABELLED_BARS:
                    text = f"{v:.0f}" if whole or abs(v) >= 100 else f"{v:.3g}"
                    ax.text(x + offset, v, text, ha="center", va="bottom", fontsize=6)
        ax.set_title(title + (f" ({hint})" if hint else ""), fontsize=9)
        ax.set_xticks(range(len(groups)))
        ax.set_xticklabels(groups, rotation=30 if long_labels else 0,
                           ha="right" if long_labels else "center", fontsize=8)
        ax.margins(y=0.12)
        if not (values < 0).any():  # counts, distances, efforts: from zero, even when all zero
            ax.set_ylim(bottom=0, top=max(ax.get_ylim()[1], 1.0 if whole else 0.0))
        if whole:
            ax.yaxis.set_major_locator(MaxNLocator(integer=True))
        ax.grid(True, axis="y", linewidth=0.3)
    legend = roles.legend_entries(table)
    if not table["outcome"].eq("solved").all():
        legend.append(Patch(facecolor="white", edgecolor="k", hatch="///", label="not solved"))
    fig.legend(handles=legend, loc="upper center", ncol=len(legend), fontsize=9,
               bbox_to_anchor=(0.5, 0.975))
    fig.suptitle("Yardstick metrics: every run measured the same way, whatever its objective "
                 "(uncertainty: the scenario's model flown along the plan)", fontsize=10, y=0.998)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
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
    for column in ("run_dir", "objective", "outcome"):
        if column not in table.columns:
            fail(f"{summary} is not an iceplan batch summary (no column {column})")
    roles = Roles(read_axes(batch_dir, table), table)
    out_dir = Path(args.out) if args.out else batch_dir / "figures"
    out_dir.mkdir(parents=True, exist_ok=True)
    written = draw_paths(batch_dir, table, roles, out_dir, args.format)
    written += draw_metrics(table, roles, out_dir, args.format)
    for path in written:
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
