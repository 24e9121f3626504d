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


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cli", default=os.path.join(REPO, "build", "iceplan"))
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--rows", default="", help="comma-separated subset, e.g. B2,B9")
    parser.add_argument("--set", action="append", default=[], help="passed to iceplan solve --set")
    args = parser.parse_args()
    wanted = set(args.rows.split(",")) if args.rows else None
    extra = [a for s in args.set for a in ("--set", s)]

    header = ("row", "status", "iter", "objective", "wall ms", "ms/iter", "fn-eval % (Ipopt CPU)",
              "fn-eval % (wall)", "thesis iter / s", "CasADi iter / ms")
    print("| " + " | ".join(header) + " |")
    print("|" + "|".join("---" for _ in header) + "|")
    with tempfile.TemporaryDirectory() as tmp:
        for row, stem, thesis_iter, thesis_s in ROWS:
            if wanted and row not in wanted:
                continue
            scenario = os.path.join(REPO, "scenarios", "thesis", stem + ".yaml")
            runs = [solve(args.cli, scenario, os.path.join(tmp, "%s_%d" % (row, i)), extra)
                    for i in range(args.repeat)]
            wall_ms = statistics.median(r["wall_time_s"] * 1e3 for r in runs)
            last = runs[-1]
            cpu_total = last["ipopt_cpu_time_s"] + last["function_evaluation_cpu_time_s"]
            fn_cpu_share = 100 * last["function_evaluation_cpu_time_s"] / cpu_total if cpu_total else 0
            fn_wall_share = 100 * statistics.median(
                r["evaluation_wall_time_s"] / r["wall_time_s"] for r in runs)
            casadi = CASADI.get(row)
            print("| %s | %s | %d | %.6g | %.1f | %.3f | %.1f | %.1f | %d / %.3f | %s |" % (
                row, last["status_message"], last["iterations"], last["objective_value"], wall_ms,
                wall_ms / max(1, last["iterations"]), fn_cpu_share, fn_wall_share, thesis_iter,
                thesis_s, "%d / %d" % casadi if casadi else ""))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
