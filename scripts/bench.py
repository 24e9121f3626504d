#!/usr/bin/env python3
"""Benchmark of the reference rows B1-B15, B5q, B6q of docs/formulation.md.

Runs `iceplan solve --quiet` REPEAT times per row and prints one table: status, iterations,
objective, median wall ms of the solve (OptimizeTNLP, from summary.json), ms per iteration,
and the share of the solve spent in function evaluations (Ipopt's CPU accounting and our own
wall timer). Also prints the thesis's iterations / CPU s and the CasADi reference where
docs/formulation.md gives one. Timing belongs here, never in tests.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

ROWS = [  # row, scenario file stem, thesis iterations, thesis CPU s
    ("B1", "b01_quadratic_1target_t05", 145, 0.421),
    ("B2", "b02_quadratic_1target_t1", 193, 0.733),
    ("B3", "b03_quadratic_1target_t2", 266, 0.857),
    ("B4", "b04_quadratic_1target_t5", 370, 1.325),
    ("B5", "b05_quadratic_1target_s60_exact", 307, 1.567),
    ("B5q", "b05q_quadratic_1target_s60_bfgs", 145, 0.847),
    ("B6", "b06_quadratic_4targets_exact", 306, 1.530),
    ("B6q", "b06q_quadratic_4targets_bfgs", 644, 4.103),
    ("B7", "b07_norm_4targets", 258, 1.139),
    ("B8", "b08_exponential_4targets", 176, 0.820),
    ("B9", "b09_uncertainty_1target", 102, 0.366),
    ("B10", "b10_uncertainty_2targets_k003", 134, 0.645),
    ("B11", "b11_uncertainty_2targets_k002", 247, 1.047),
    ("B12", "b12_uncertainty_2targets_k002_s60", 266, 1.799),
    ("B13", "b13_uncertainty_4targets_s30", 90, 0.495),
    ("B14", "b14_uncertainty_4targets_s60", 243, 2.239),
    ("B15", "b15_uncertainty_9targets", 332, 6.642),
]
CASADI = {"B2": (304, 310), "B9": (232, 230), "B12": (790, 1500), "B14": (547, 1300),
          "B15": (773, 4200)}  # iterations, wall ms (docs/formulation.md, medians of 3)


def solve(cli, scenario, out_dir, extra):
    cmd = [cli, "solve", scenario, "--quiet", "--out", out_dir] + extra
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode not in (0, 3):
        sys.exit("bench: %s failed (exit %d): %s" % (" ".join(cmd), proc.returncode, proc.stderr))
    with open(os.path.join(out_dir, "summary.json")) as f:
        return json.load(f)


def factorizations(summary):
    ls = summary.get("linear_solver", {})
    return ls.get("structured_factorizations", 0) + ls.get("mumps_factorizations", 0)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cli", default=os.path.join(REPO, "build", "iceplan"),
                        help="iceplan binary; several, comma-separated, are interleaved too (e.g. "
                             "a saved build before a change and the current one)")
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--rows", default="", help="comma-separated subset, e.g. B2,B9")
    parser.add_argument("--solvers", default="structured,mumps",
                        help="linear solvers to compare, interleaved run by run (solver.linear_solver)")
    parser.add_argument("--set", action="append", default=[], help="passed to iceplan solve --set")
    args = parser.parse_args()
    wanted = set(args.rows.split(",")) if args.rows else None
    clis = args.cli.split(",")
    # A candidate is a (binary, linear solver) pair, named by the solver alone for one binary.
    candidates = [(cli, s) for cli in clis for s in args.solvers.split(",")]
    def label(cli, s):
        return s if len(clis) == 1 else "%s@%s" % (s, os.path.relpath(cli, REPO))
    solvers = [label(cli, s) for cli, s in candidates]
    extra = [a for s in args.set for a in ("--set", s)]

    header = ("row", "solver", "status", "iter", "objective", "fact/iter", "ms/fact", "ms/iter",
              "wall ms", "fn-eval % (wall)", "vs " + solvers[-1], "vs CasADi", "fallback")
    print("| " + " | ".join(header) + " |")
    print("|" + "|".join("---" for _ in header) + "|")
    ratios = {s: [] for s in solvers}
    casadi_ratios = {s: [] for s in solvers}
    with tempfile.TemporaryDirectory() as tmp:
        for row, stem, thesis_iter, thesis_s in ROWS:
            if wanted and row not in wanted:
                continue
            scenario = os.path.join(REPO, "scenarios", "thesis", stem + ".yaml")
            runs = {s: [] for s in solvers}
            for i in range(args.repeat):  # interleaved: load drifts hit every solver alike
                for k, (cli, linear_solver) in enumerate(candidates):
                    out = os.path.join(tmp, "%s_%d_%d" % (row, k, i))
                    runs[solvers[k]].append(solve(cli, scenario, out, extra + [
                        "--set", "solver.linear_solver=" + linear_solver]))
            wall = {s: statistics.median(r["wall_time_s"] * 1e3 for r in runs[s]) for s in solvers}
            for s in solvers:
                last = runs[s][-1]
                it = max(1, last["iterations"])
                fact = factorizations(last)
                fact_ms = statistics.median(
                    1e3 * r["linear_solver"]["factorization_wall_time_s"] / max(1, factorizations(r))
                    for r in runs[s])
                fn_wall_share = 100 * statistics.median(
                    r["evaluation_wall_time_s"] / r["wall_time_s"] for r in runs[s])
                ratio = wall[s] / wall[solvers[-1]]
                ratios[s].append(ratio)
                casadi = CASADI.get(row)
                vs_casadi = ""
                if casadi:
                    casadi_ratios[s].append(wall[s] / casadi[1])
                    vs_casadi = "%.2f (%d it / %d ms)" % (wall[s] / casadi[1], casadi[0], casadi[1])
                ls = last.get("linear_solver", {})
                print("| %s | %s | %s | %d | %.6g | %.2f | %.3f | %.3f | %.1f | %.1f | %.2f | %s | %s |" % (
                    row, s, last["status_message"], last["iterations"], last["objective_value"],
                    fact / it, fact_ms, wall[s] / it, wall[s], fn_wall_share, ratio, vs_casadi,
                    ls.get("fallback_reason", "") if ls.get("fell_back_to_mumps") else ""))
                sys.stdout.flush()
    for s in solvers:
        if ratios[s]:
            print("%s: geometric mean of wall time vs %s %.3f over %d rows; vs CasADi %s" % (
                s, solvers[-1], statistics.geometric_mean(ratios[s]), len(ratios[s]),
                "%.3f over %d rows" % (statistics.geometric_mean(casadi_ratios[s]), len(casadi_ratios[s]))
                if casadi_ratios[s] else "-"))


if __name__ == "__main__":
    main()
