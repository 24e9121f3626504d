#!/usr/bin/env python3
"""Iterations as distributions: every reference row from N perturbed starts per candidate setting.

The NLP is rounding-sensitive (docs/formulation.md): a 1e-15 relative change of the start can
double Ipopt's iteration count or change the local optimum, so one run per row says little.
Each start here perturbs the UAV's start speed and heading by a seeded relative noise
(default 1e-12), which moves the straight-flight initial point by as much, through `--set`.
(A start at a speed bound is perturbed into the bounds.)
Per row and candidate the table gives the median and range of iterations, of KKT
factorizations and of the objective, how many runs reached Optimal, Acceptable or something
else (a failed run, e.g. Restoration_Failed, or no summary at all), and the median number of
targets overflown (within the overflight radius) by the re-simulated plan.

    scripts/bench_iterations.py [--starts 20] [--rows B2,B9] [--jobs 2]
        [--candidate NAME=key=value,key=value ...]

Candidates default to Ipopt's defaults and mu_strategy adaptive with each of its oracles.
With solver.coarse_to_fine the iterations and factorizations are both solves' totals.
After the table, one line per candidate against the first (the baseline), by the rule the
default is decided by: rows with fewer median iterations, rows whose median objective is worse
(by more than --objective-tolerance, relative), rows with fewer median overflown targets.
Timing does not enter the decision; this prints counts and objectives only.
"""

import argparse
import concurrent.futures
import json
import os
import random
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench import REPO, ROWS  # noqa: E402  (the one list of reference rows)

DEFAULT_CANDIDATES = [
    ("defaults", []),
    ("adaptive/quality-function", ["solver.ipopt.mu_strategy=adaptive",
                                   "solver.ipopt.mu_oracle=quality-function"]),
    ("adaptive/loqo", ["solver.ipopt.mu_strategy=adaptive", "solver.ipopt.mu_oracle=loqo"]),
    ("adaptive/probing", ["solver.ipopt.mu_strategy=adaptive", "solver.ipopt.mu_oracle=probing"]),
]


def start_of(scenario_path):
    """The start speed and heading of a scenario file, and the speed bounds."""
    import yaml  # python3-yaml, installed by scripts/setup.sh
    with open(scenario_path) as f:
        uav = yaml.safe_load(f)["uav"]
    start = uav["start"]
    bounds = uav.get("bounds", {}).get("speed_mps", [float("-inf"), float("inf")])
    return float(start["speed_mps"]), float(start["heading_rad"]), (float(bounds[0]),
                                                                     float(bounds[1]))


def perturbed(value, relative, bounds=(float("-inf"), float("inf"))):
    """value * (1 + relative), mirrored to value * (1 - relative) when that leaves the bounds
    (the thesis rows start AT the stall speed, the lower bound: iceplan rejects a start
    below it with exit 2, which would drop half the runs)."""
    v = value * (1 + relative)
    if not bounds[0] <= v <= bounds[1]:
        v = value * (1 - relative)
    return v


def wanted_rows(wanted, seed):
    """Each reference row in `wanted` (all when empty): its name, scenario file, start speed and
    heading, speed bounds, and a random generator seeded by the row and `seed`."""
    for row, stem, _, _ in ROWS:
        if wanted and row not in wanted:
            continue
        scenario = os.path.join(REPO, "scenarios", "thesis", stem + ".yaml")
        speed, heading, speed_bounds = start_of(scenario)
        yield row, scenario, speed, heading, speed_bounds, random.Random("%s-%d" % (row, seed))


def factorizations(summary):
    ls = summary.get("linear_solver", {})
    return ls.get("structured_factorizations", 0) + ls.get("mumps_factorizations", 0)


def run(cli, scenario, out_dir, sets):
    cmd = [cli, "solve", scenario, "--quiet", "--out", out_dir]
    for s in sets:
        cmd += ["--set", s]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode not in (0, 3):
        return None
    with open(os.path.join(out_dir, "summary.json")) as f:
        return json.load(f)


def spread(values, fmt):
    if not values:
        return "-"
    return (fmt + " [" + fmt + ", " + fmt + "]") % (statistics.median(values), min(values),
                                                    max(values))


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cli", default=os.path.join(REPO, "build", "iceplan"))
    parser.add_argument("--starts", type=int, default=20)
    parser.add_argument("--noise", type=float, default=1e-12, help="relative start perturbation")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--rows", default="")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--raw", default="", help="also write every run as one JSON line here")
    parser.add_argument("--objective-tolerance", type=float, default=1e-6,
                        help="relative difference of median objectives that counts as worse")
    parser.add_argument("--candidate", action="append", default=[],
                        help="NAME=key=value,key=value (repeatable); replaces the defaults")
    args = parser.parse_args()
    candidates = DEFAULT_CANDIDATES
    if args.candidate:
        candidates = []
        for c in args.candidate:
            name, _, sets = c.partition("=")
            candidates.append((name, [s for s in sets.split(",") if s]))
    wanted = set(args.rows.split(",")) if args.rows else None

    header = ("row", "candidate", "optimal/acceptable/other", "iterations med [min, max]",
              "factorizations med [min, max]", "objective med [min, max]", "overflown targets")
    print("| " + " | ".join(header) + " |")
    print("|" + "|".join("---" for _ in header) + "|")
    totals = {name: [] for name, _ in candidates}
    medians = {name: {} for name, _ in candidates}  # row -> (iterations, objective, overflown)
    unsolved = {name: 0 for name, _ in candidates}
    with tempfile.TemporaryDirectory() as tmp, \
            concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for row, scenario, speed, heading, speed_bounds, rng in wanted_rows(wanted, args.seed):
            starts = [(perturbed(speed, args.noise * rng.uniform(-1, 1), speed_bounds),
                       perturbed(heading, args.noise * rng.uniform(-1, 1)))
                      for _ in range(args.starts)]
            for name, sets in candidates:
                futures = []
                for i, (v, psi) in enumerate(starts):
                    run_sets = sets + ["uav.start.speed_mps=%.17g" % v,
                                       "uav.start.heading_rad=%.17g" % psi]
                    out = os.path.join(tmp, "%s_%s_%d" % (row, name.replace("/", "_"), i))
                    futures.append(pool.submit(run, args.cli, scenario, out, run_sets))
                runs = [f.result() for f in futures]
                done = [r for r in runs if r is not None]
                if args.raw:
                    with open(args.raw, "a") as raw:
                        for (v, psi), r in zip(starts, runs):
                            raw.write(json.dumps({
                                "row": row, "candidate": name, "speed_mps": v,
                                "heading_rad": psi,
                                "status": r["status"] if r else "failed",
                                "iterations": r["iterations"] if r else None,
                                "objective": r["objective_value"] if r else None,
                                "factorizations": factorizations(r) if r else None,
                                "coarse_iterations": r.get("coarse_to_fine", {}).get(
                                    "coarse_iterations") if r else None,
                                "overflown_targets": sum(
                                    1 for t in r["targets"] if t["overflights"] > 0)
                                if r else None}) + "\n")
                optimal = sum(1 for r in done if r["status"] == "Solve_Succeeded")
                acceptable = sum(1 for r in done if r["status"] == "Solved_To_Acceptable_Level")
                iterations = [r["iterations"] for r in done]
                totals[name] += iterations
                counts = [factorizations(r) for r in done]
                objectives = [r["objective_value"] for r in done]
                overflown = [sum(1 for t in r["targets"] if t["overflights"] > 0) for r in done]
                unsolved[name] += len(runs) - optimal - acceptable
                if done:
                    medians[name][row] = (statistics.median(iterations),
                                          statistics.median(objectives),
                                          statistics.median(overflown))
                print("| %s | %s | %d/%d/%d of %d | %s | %s | %s | %s |" % (
                    row, name, optimal, acceptable, len(runs) - optimal - acceptable, len(runs),
                    spread(iterations, "%d"),
                    spread(counts, "%d"), spread(objectives, "%.4g"),
                    "%g of %d" % (statistics.median(overflown), len(done[0]["targets"]))
                    if done else "-"))
                sys.stdout.flush()
    for name, its in totals.items():
        if its:
            print("%s: total iterations %d, median per run %g" % (name, sum(its),
                                                                  statistics.median(its)))
    print_decision(candidates, medians, totals, unsolved, args.objective_tolerance)


def print_medians(candidates, medians):
    """One line per row, one column per candidate: median iterations / objective / overflown."""
    print()
    print("| row | " + " | ".join(name for name, _ in candidates) + " |")
    print("|---|" + "|".join("---" for _ in candidates) + "|")
    rows = [row for row, _, _, _ in ROWS if any(row in medians[name] for name, _ in candidates)]
    for row in rows:
        cells = []
        for name, _ in candidates:
            m = medians[name].get(row)
            cells.append("%g / %.4g / %g" % m if m else "-")
        print("| %s | %s |" % (row, " | ".join(cells)))


def print_decision(candidates, medians, totals, unsolved, tolerance):
    """Each candidate against the first, row by row on the medians."""
    base = candidates[0][0]
    print_medians(candidates, medians)
    print()
    header = ("candidate", "total iterations (vs %s)" % base, "sum of row medians",
              "rows fewer / more iterations", "rows median objective worse",
              "rows fewer overflown", "runs not solved")
    print("| " + " | ".join(header) + " |")
    print("|" + "|".join("---" for _ in header) + "|")
    for name, _ in candidates:
        rows = [r for r in medians[name] if r in medians[base]]
        fewer = sum(1 for r in rows if medians[name][r][0] < medians[base][r][0])
        more = sum(1 for r in rows if medians[name][r][0] > medians[base][r][0])
        worse = [r for r in rows if medians[name][r][1] >
                 medians[base][r][1] + tolerance * abs(medians[base][r][1])]
        lost = [r for r in rows if medians[name][r][2] < medians[base][r][2]]
        total, base_total = sum(totals[name]), sum(totals[base])
        print("| %s | %d (%.3f) | %g | %d / %d | %s | %s | %d |" % (
            name, total, total / base_total if base_total else float("nan"),
            sum(medians[name][r][0] for r in rows), fewer, more,
            "%d (%s)" % (len(worse), ", ".join(worse)) if worse else "0",
            "%d (%s)" % (len(lost), ", ".join(lost)) if lost else "0", unsolved[name]))


if __name__ == "__main__":
    main()
