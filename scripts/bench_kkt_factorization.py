#!/usr/bin/env python3
"""Milliseconds per KKT factorization, structured against MUMPS (and builds against each other).

Solves each scenario with every (binary, linear solver) candidate, interleaved run by run so that
load drifts hit all alike, and prints per candidate the median over --repeat runs of
summary.json's linear_solver.factorization_wall_time_s divided by its factorizations, the
min, and the ratio of the last candidate's (MUMPS by default) median to it. Default scenarios:
the online MPC problem (mpc_targets_1s: S = 30, K = 2, a 422-row KKT) and row B15.
Timing belongs here, never in tests.

  scripts/bench_kkt_factorization.py --cli OLD/iceplan,build/iceplan --repeat 3
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIOS = ["scenarios/thesis/mpc_targets_1s.yaml", "scenarios/thesis/b15_uncertainty_9targets.yaml"]


def ms_per_factorization(cli, scenario, solver, out_dir):
    cmd = [cli, "solve", scenario, "--quiet", "--out", out_dir, "--set",
           "solver.linear_solver=" + solver]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode not in (0, 3):
        sys.exit("bench: %s failed (exit %d): %s" % (" ".join(cmd), proc.returncode, proc.stderr))
    with open(os.path.join(out_dir, "summary.json")) as f:
        ls = json.load(f)["linear_solver"]
    count = ls.get("structured_factorizations", 0) + ls.get("mumps_factorizations", 0)
    return 1e3 * ls["factorization_wall_time_s"] / max(1, count), count


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cli", default=os.path.join(REPO, "build", "iceplan"),
                        help="comma-separated iceplan binaries (each runs the structured solver)")
    parser.add_argument("--mumps-cli", default="", help="binary for the MUMPS runs (default: "
                        "the last --cli)")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--scenarios", default=",".join(SCENARIOS))
    args = parser.parse_args()
    clis = args.cli.split(",")
    candidates = [(cli, "structured") for cli in clis]
    candidates.append((args.mumps_cli or clis[-1], "mumps"))
    names = ["structured@%s" % os.path.relpath(c, REPO) if len(clis) > 1 else "structured"
             for c, _ in candidates[:-1]] + ["mumps"]
    print("| scenario | candidate | factorizations | ms/factorization median | min | MUMPS / this |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for scenario in args.scenarios.split(","):
            path = scenario if os.path.isabs(scenario) else os.path.join(REPO, scenario)
            runs = {name: [] for name in names}
            counts = {}
            for i in range(args.repeat):
                for k, (cli, solver) in enumerate(candidates):
                    ms, count = ms_per_factorization(cli, path, solver,
                                                     os.path.join(tmp, "%d_%d" % (k, i)))
                    runs[names[k]].append(ms)
                    counts[names[k]] = count
            reference = statistics.median(runs["mumps"])
            for name in names:
                median = statistics.median(runs[name])
                print("| %s | %s | %d | %.4f | %.4f | %.2f |" % (
                    os.path.basename(scenario), name, counts[name], median, min(runs[name]),
                    reference / median))
                sys.stdout.flush()


if __name__ == "__main__":
    main()
