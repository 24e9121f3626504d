#!/usr/bin/env python3
"""Warm steps of the online planner with two (or more) iceplan builds, run alternately.

    scripts/bench_mpc_builds.py BUILD_A/iceplan,BUILD_B/iceplan [--scenario S] [--reps 8]

Flies `iceplan mpc SCENARIO` with each binary in turn, REPS times, and prints per binary the
median and p95 of the hot-started steps' solve time (mpc_log.csv) and their iterations, and the
median over steps of the per-step time ratio to the first binary (meaningful when both take the
same iterations, e.g. builds that differ only in speed). Alternating runs share the load drift
of a busy machine; timing belongs here, never in tests.
"""

import argparse
import csv
import os
import statistics
import subprocess
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def percentile(values, q):
    values = sorted(values)
    return values[min(len(values) - 1, int(round(q * (len(values) - 1))))]


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("clis", help="comma-separated iceplan binaries")
    parser.add_argument("--scenario",
                        default=os.path.join(REPO, "scenarios", "thesis", "mpc_targets_1s.yaml"))
    parser.add_argument("--reps", type=int, default=8)
    parser.add_argument("--set", action="append", default=[], help="passed to iceplan mpc --set")
    args = parser.parse_args()
    clis = args.clis.split(",")
    extra = [a for s in args.set for a in ("--set", s)]
    steps = {c: [] for c in clis}  # per rep: [(ms, iterations)] of the warm steps
    with tempfile.TemporaryDirectory() as tmp:
        for rep in range(args.reps):
            for k, cli in enumerate(clis):
                out = os.path.join(tmp, "%d_%d" % (rep, k))
                subprocess.run([cli, "mpc", args.scenario, "--quiet", "--out", out] + extra,
                               check=True, capture_output=True)
                with open(os.path.join(out, "mpc_log.csv")) as f:
                    steps[cli].append([(float(r["solve_wall_ms"]), int(r["iterations"]))
                                       for r in csv.DictReader(f) if r["warm_start"] == "1"])
    first = clis[0]
    print("| build | warm steps | ms median | ms p95 | iterations median | iterations p95 | "
          "per-step ratio to %s |" % os.path.relpath(first, REPO))
    print("|---|---|---|---|---|---|---|")
    for cli in clis:
        ms = [m for rep in steps[cli] for m, _ in rep]
        its = [i for rep in steps[cli] for _, i in rep]
        ratios = [b[0] / a[0] for ra, rb in zip(steps[first], steps[cli]) for a, b in zip(ra, rb)]
        print("| %s | %d | %.2f | %.2f | %g | %g | %.3f |" % (
            os.path.relpath(cli, REPO), len(ms), statistics.median(ms), percentile(ms, 0.95),
            statistics.median(its), percentile(its, 0.95), statistics.median(ratios)))


if __name__ == "__main__":
    main()
