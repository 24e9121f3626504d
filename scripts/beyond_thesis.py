#!/usr/bin/env python3
"""Beyond the thesis (issue 6): runs the three experiments and writes their tables.

  scripts/beyond_thesis.py [--cli build/iceplan] [--out out/beyond] [--only online,grid,guess]
                           [--tables-only]

1. online: the thesis's online scenarios (targets every 1 s and every 10 s, wind 5 m/s from the
   north) flown twice: with the thesis's planner assumptions (stationary targets, no wind) and
   with the predictive ones (planner.targets = constant_velocity, planner.wind = known).
2. grid: the grid sweep scenarios/sweeps/grid_spacing.sweep.yaml (2x2 and 3x3, 25-100 m).
3. guess: rows B1-B15 solved from the RK4 straight-flight start and from the collocation start.

Writes scenarios/thesis/beyond_the_thesis.md (generated: never edit it by hand), which
scripts/thesis_table.py embeds in scenarios/thesis/README.md. Every solve gets a 10 s CPU
budget so that the tables do not depend on how loaded the machine is; iterations and outcomes
are what they compare, wall times are indicative only.
"""

import argparse
import csv
import json
import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TABLE = os.path.join(REPO, "scenarios", "thesis", "beyond_the_thesis.md")

ONLINE = [  # scenario stem, what the thesis reports (section 4.10)
    ("mpc_targets_1s", "4.10.2, Fig. 4.9: closest ~10 m to berg-a (t = 8 s), ~5 m to berg-b "
     "(t = 13 s)"),
    ("mpc_targets_10s", "4.10.6, Fig. 4.10: 2 m from the last reported positions, but the true "
     "bergs up to ~8.8 m away"),
    ("mpc_wind", "4.10.7, Fig. 4.11: the first plan flown open loop ends 150 m south; the MPC "
     "flight passes near berg-a, then berg-b (no distances given)"),
]
VARIANTS = [  # name, --set overrides
    ("thesis", ["planner.targets=stationary", "planner.wind=none"]),
    ("predictive", ["planner.targets=constant_velocity", "planner.wind=known"]),
]
GUESS_ROWS = [
    ("B1", "b01_quadratic_1target_t05"), ("B2", "b02_quadratic_1target_t1"),
    ("B3", "b03_quadratic_1target_t2"), ("B4", "b04_quadratic_1target_t5"),
    ("B5", "b05_quadratic_1target_s60_exact"), ("B5q", "b05q_quadratic_1target_s60_bfgs"),
    ("B6", "b06_quadratic_4targets_exact"), ("B6q", "b06q_quadratic_4targets_bfgs"),
    ("B7", "b07_norm_4targets"), ("B8", "b08_exponential_4targets"),
    ("B9", "b09_uncertainty_1target"), ("B10", "b10_uncertainty_2targets_k003"),
    ("B11", "b11_uncertainty_2targets_k002"), ("B12", "b12_uncertainty_2targets_k002_s60"),
    ("B13", "b13_uncertainty_4targets_s30"), ("B14", "b14_uncertainty_4targets_s60"),
    ("B15", "b15_uncertainty_9targets"),
]
GUESSES = ["straight", "collocation"]
BUDGET = "mpc.max_cpu_time_s=10"


def run(cmd):
    print("  $ " + " ".join(cmd), file=sys.stderr)
    done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode not in (0, 3):
        sys.exit(f"beyond_thesis: {' '.join(cmd)} exited {done.returncode}:\n{done.stderr[-2000:]}")
    return done.returncode


def load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"beyond_thesis: cannot read {path}: {e} (run without --tables-only first)")


def scenario(stem):
    return os.path.join(REPO, "scenarios", "thesis", stem + ".yaml")


def run_online(cli, out):
    for stem, _ in ONLINE:
        for variant, sets in VARIANTS:
            cmd = [cli, "mpc", scenario(stem), "--quiet", "--out", os.path.join(out, stem, variant)]
            for s in sets + [BUDGET]:
                cmd += ["--set", s]
            run(cmd)


def run_guess(cli, out):
    for row, stem in GUESS_ROWS:
        for guess in GUESSES:
            run([cli, "solve", scenario(stem), "--quiet", "--out",
                 os.path.join(out, "guess", f"{row}_{guess}"), "--set", f"initial_guess={guess}"])


def run_grid(cli, out):
    run([cli, "batch", os.path.join(REPO, "scenarios", "sweeps", "grid_spacing.sweep.yaml"),
         "--out", os.path.join(out, "grid")])


def online_table(out):
    lines = [
        "### Online planning: the thesis's assumptions against predictive ones",
        "",
        "Each online scenario flown twice in the same simulated world (drifting targets, wind): "
        "with the thesis's planner model (targets stationary at their last reported position, no "
        "wind) and with the predictive one (`planner: {targets: constant_velocity, wind: known}`: "
        "the drift extrapolated from the last report, the wind in the position rates). "
        "Distances are to the targets' true positions along the flown path; overflights are "
        "separate entries within 5 m; U is the true-model uncertainty integrated over the flight "
        "(`int U dt`, lower is better). Solves budgeted 10 s CPU so the flight does not depend on "
        "machine load.",
        "",
        "| scenario | thesis reports | planner | target | min distance m (t s) | overflights | "
        "int U dt | failed solves |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for stem, thesis in ONLINE:
        for variant, _ in VARIANTS:
            s = load_json(os.path.join(out, stem, variant, "summary.json"))
            for i, t in enumerate(s["targets"]):
                lines.append(
                    f"| {stem if i == 0 and variant == 'thesis' else ''} "
                    f"| {thesis if i == 0 and variant == 'thesis' else ''} "
                    f"| {variant if i == 0 else ''} | {t['name']} "
                    f"| {t['min_distance_m']:.1f} ({t['min_distance_t_s']:.1f}) "
                    f"| {t['overflights']} | {t['uncertainty_integral']:.0f} "
                    f"| {s['failures'] if i == 0 else ''} |")
    return lines


def grid_table(out):
    path = os.path.join(out, "grid", "summary.csv")
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"beyond_thesis: cannot read {path}: {e}")
    if not rows:
        sys.exit(f"beyond_thesis: {path} has no rows")
    lines = [
        "### Zones as target grids: was 2x2 the limit?",
        "",
        "The uncertainty objective of row B15 (60 segments of 1 s, k = 0.03, gamma = 150) over "
        "square grids from (100, 100) m (`scenarios/sweeps/grid_spacing.sweep.yaml`). "
        "A grid point counts as overflown when the planned path passes within 5 m of it; "
        "U is the uncertainty of the point integrated over the plan, summed over the grid.",
        "",
        "| grid | spacing m | status | iterations | points overflown | worst min distance m "
        "| sum int U dt | RK4 deviation m |",
        "|---|---|---|---|---|---|---|---|",
    ]

    def key(r):
        size, spacing = r["targets"].split("_")
        return size, float(spacing.rstrip("m"))

    for r in sorted(rows, key=key):
        size, spacing = key(r)
        overflown = int(r["targets_overflown"])
        points = int(size[0]) * int(size[2])
        lines.append(
            f"| {size} | {spacing:g} | {r['status']} | {r['iterations']} | {overflown} of {points} "
            f"| {float(r['min_distance_worst_m']):.1f} "
            f"| {float(r['uncertainty_integral_total_s']):.0f} "
            f"| {float(r['rk4_max_position_deviation_m']):.2g} |")
    return lines


def guess_table(out):
    lines = [
        "### The initial point: RK4 straight flight against the collocation's own straight flight",
        "",
        "Rows B1-B15 solved from `initial_guess: straight` (RK4, thesis 3.9: defects of the order "
        "of the RK4/Hermite-Simpson difference) and from `initial_guess: collocation` (Newton on "
        "each segment's Hermite-Simpson defect: all defects zero). Iterations are the measure; "
        "wall ms is indicative (shared machine).",
        "",
        "| row | straight: status | iterations | wall ms | objective | collocation: status "
        "| iterations | wall ms | objective |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    totals = {g: 0 for g in GUESSES}
    fewer = 0
    for row, _ in GUESS_ROWS:
        cells = [row]
        its = {}
        for guess in GUESSES:
            s = load_json(os.path.join(out, "guess", f"{row}_{guess}", "summary.json"))
            solver = s.get("solver", s)
            its[guess] = int(solver["iterations"])
            totals[guess] += its[guess]
            cells += [solver["status"], str(its[guess]), f"{1e3 * float(solver['wall_time_s']):.0f}",
                      f"{float(solver['objective_value']):.6g}"]
        fewer += its["collocation"] < its["straight"]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", f"Total iterations: straight {totals['straight']}, collocation "
              f"{totals['collocation']}; the collocation start needs fewer on {fewer} of "
              f"{len(GUESS_ROWS)} rows."]
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cli", default=os.path.join(REPO, "build", "iceplan"))
    parser.add_argument("--out", default=os.path.join(REPO, "out", "beyond"))
    parser.add_argument("--only", default="online,grid,guess")
    parser.add_argument("--tables-only", action="store_true", help="do not run, only tabulate")
    args = parser.parse_args()
    parts = args.only.split(",")
    unknown = set(parts) - {"online", "grid", "guess"}
    if unknown:
        sys.exit(f"beyond_thesis: --only: unknown part(s) {', '.join(sorted(unknown))}; "
                 "expected online, grid, guess")
    runners = {"online": run_online, "grid": run_grid, "guess": run_guess}
    tables = {"online": online_table, "grid": grid_table, "guess": guess_table}
    if not args.tables_only:
        for part in parts:
            runners[part](args.cli, args.out)
    lines = ["<!-- Generated by scripts/beyond_thesis.py; do not edit. -->",
             "## Beyond the thesis", ""]
    for part in ["online", "grid", "guess"]:
        lines += tables[part](args.out) + [""]
    tmp = TABLE + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(lines))
    os.replace(tmp, TABLE)
    print(f"beyond_thesis: wrote {os.path.relpath(TABLE, REPO)}", file=sys.stderr)


if __name__ == "__main__":
    main()
