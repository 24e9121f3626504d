#!/usr/bin/env python3
"""What a multi-start buys: the best objective over k starts against the CPU and wall time spent.

Local optima of the NLP lie far apart (B3: 1.16e6 from the straight-flight start against
CasADi's 8.58e5 from the same one), so k starts solved in parallel processes, the best plan
kept, may pay. Per row this solves the default start once and two pools of other starts:

  perturbed  the UAV's start speed and heading times (1 + r), |r| log-uniform in
             [1e-12, 1e-6] with a random sign (seeded; bench_iterations.py's helpers): the
             same shape, only rounding differs
  shaped     `iceplan solve --start-index i`, i = 1 .. 16: a turn at the bank bound to another
             heading (+-22.5 .. 180 degrees) first, then straight flight (src/nlp/initial_guess)

A multi-start of k is the default start plus k - 1 others. From each pool, DRAWS seeded draws
of k - 1 starts give the best objective's median and range per k (so a row costs the pools'
solves, not a run per draw); "ladder" is the shaped starts in their fixed order 1 .. k - 1 (what
a deterministic `solver.starts: k` would solve). A start counts when it passed (exit 0: Optimal
or Acceptable). Objectives are printed relative to the default start's, (J - J0) / |J0|: -35% is
a plan 35% cheaper. "hit" is the share of draws reaching the best objective any start of the row found
(within 0.1%).

Cost: CPU seconds (user + system of the child processes, wait4's rusage) summed over the k
starts of the ladder; wall seconds of the ladder's k processes run as the multi-start would run
them, at most --jobs at a time, one ladder at a time and nothing else of this script running.
Wall is bounded below by CPU / 2 on this 2-core machine and inflated by whatever else runs
(the load average is printed).

    scripts/bench_starts.py [--rows B3,B9] [--pool 16] [--draws 20] [--jobs 2] [--raw FILE]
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
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench import REPO  # noqa: E402
from bench_iterations import perturbed, wanted_rows  # noqa: E402  (the one list of rows)

KS = (1, 2, 4, 8)
SHAPED_STARTS = 16  # iceplan's kMaxAlternativeStarts
PASSED = ("Solve_Succeeded", "Solved_To_Acceptable_Level")
HIT_TOLERANCE = 1e-3


def run(cli, scenario, out_dir, extra):
    """One `iceplan solve`: its summary's status and objective, CPU s (rusage) and wall s."""
    cmd = [cli, "solve", scenario, "--quiet", "--out", out_dir] + extra
    start = time.monotonic()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    wall = time.monotonic() - start
    record = {"exit": proc.returncode, "cpu_s": usage.ru_utime + usage.ru_stime, "wall_s": wall,
              "status": "no summary", "objective": None, "iterations": None}
    try:
        with open(os.path.join(out_dir, "summary.json")) as f:
            summary = json.load(f)
        record.update(status=summary["status"], objective=summary["objective_value"],
                      iterations=summary["iterations"])
    except (OSError, ValueError, KeyError):
        pass
    record["passed"] = proc.returncode == 0 and record["status"] in PASSED
    return record


def best(runs):
    values = [r["objective"] for r in runs if r["passed"]]
    return min(values) if values else None


def relative(value, base):
    # By |base|: lower is better for negative objectives (B8's exponential) too.
    return "-" if value is None or base is None else "%+.1f%%" % (100 * (value - base) / abs(base))


def spread(values, base):
    values = [v for v in values if v is not None]
    if not values:
        return "-"
    return "%s [%s, %s]" % (relative(statistics.median(values), base), relative(min(values), base),
                            relative(max(values), base))


def draws_of(base_run, pool, k, draws, rng):
    """Best objective of the default start plus k - 1 starts drawn from the pool, per draw."""
    if k == 1:
        return [best([base_run])]
    return [best([base_run] + rng.sample(pool, min(k - 1, len(pool)))) for _ in range(draws)]


def hit_share(values, target):
    hits = sum(1 for v in values if v is not None and v <= target + HIT_TOLERANCE * abs(target))
    return "%d/%d" % (hits, len(values))


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cli", default=os.path.join(REPO, "build", "iceplan"))
    parser.add_argument("--rows", default="", help="comma-separated subset, e.g. B3,B9")
    parser.add_argument("--pool", type=int, default=16, help="perturbed starts per row")
    parser.add_argument("--draws", type=int, default=20, help="seeded draws per k")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--jobs", type=int, default=2, help="processes at a time")
    parser.add_argument("--raw", default="", help="also write every run as one JSON line here")
    args = parser.parse_args()
    wanted = set(args.rows.split(",")) if args.rows else None

    objective_rows, cost_rows = [], []
    totals = {k: [0.0, 0.0] for k in KS}  # CPU s, wall s of the ladder over all rows
    with tempfile.TemporaryDirectory() as tmp, \
            concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for row, scenario, speed, heading, speed_bounds, rng in wanted_rows(wanted, args.seed):

            def noise():
                return rng.choice((-1, 1)) * 10 ** rng.uniform(-12, -6)

            perturbed_sets = [["--set", "uav.start.speed_mps=%.17g" % perturbed(speed, noise(),
                                                                                 speed_bounds),
                               "--set", "uav.start.heading_rad=%.17g" % perturbed(heading,
                                                                                  noise())]
                              for _ in range(args.pool)]
            shaped_sets = [["--start-index", str(i)] for i in range(1, SHAPED_STARTS + 1)]
            jobs = [("default", [])] + [("perturbed", s) for s in perturbed_sets] + \
                [("shaped", s) for s in shaped_sets]
            futures = [pool.submit(run, args.cli, scenario, os.path.join(tmp, "%s_%d" % (row, n)),
                                   extra) for n, (_, extra) in enumerate(jobs)]
            runs = [f.result() for f in futures]
            if args.raw:
                with open(args.raw, "a") as raw:
                    for (kind, extra), r in zip(jobs, runs):
                        raw.write(json.dumps(dict(r, row=row, kind=kind, args=extra)) + "\n")
            base_run = runs[0]
            perturbed_runs = runs[1:1 + args.pool]
            shaped_runs = runs[1 + args.pool:]
            base = best([base_run])
            overall = best(runs)

            draw_rng = random.Random("%s-draws-%d" % (row, args.seed))
            cells = [row, "%.6g%s" % (base_run["objective"] or float("nan"),
                                      "" if base_run["passed"] else " (" + base_run["status"] + ")"),
                     relative(overall, base)]
            for name, pool_runs in (("perturbed", perturbed_runs), ("shaped", shaped_runs)):
                for k in KS[1:]:
                    values = draws_of(base_run, pool_runs, k, args.draws, draw_rng)
                    cells.append("%s, hit %s" % (spread(values, base), hit_share(values, overall)))
            ladder = [best([base_run] + shaped_runs[:k - 1]) for k in KS[1:]]
            cells.append(" / ".join(relative(v, base) for v in ladder))
            cells.append("%d/%d/%d" % (int(base_run["passed"]),
                                       sum(r["passed"] for r in perturbed_runs),
                                       sum(r["passed"] for r in shaped_runs)))
            objective_rows.append(cells)

            # The ladder's wall time, run as the multi-start would run it, nothing else running.
            cost = [row]
            for k in KS:
                ladder_sets = [[]] + shaped_sets[:k - 1]
                start = time.monotonic()
                with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as ladder_pool:
                    ladder_runs = list(ladder_pool.map(
                        lambda n_extra: run(args.cli, scenario,
                                            os.path.join(tmp, "%s_ladder%d_%d" % (row, k,
                                                                                 n_extra[0])),
                                            n_extra[1]), enumerate(ladder_sets)))
                wall = time.monotonic() - start
                cpu = sum(r["cpu_s"] for r in ladder_runs)
                totals[k][0] += cpu
                totals[k][1] += wall
                cost.append("%.2f / %.2f" % (cpu, wall))
            cost_rows.append(cost)
            print("%s done (load %.1f)" % (row, os.getloadavg()[0]), file=sys.stderr)

    header = ["row", "default start: objective", "best of all starts"] + \
        ["perturbed k=%d" % k for k in KS[1:]] + ["shaped k=%d" % k for k in KS[1:]] + \
        ["shaped ladder k=2 / 4 / 8", "passed default/perturbed/shaped"]
    print("Best objective of k starts relative to the default start (median [min, max] over %d "
          "draws; hit: draws within %g%% of the row's best)\n" % (args.draws, 100 * HIT_TOLERANCE))
    print("| " + " | ".join(header) + " |")
    print("|" + "|".join("---" for _ in header) + "|")
    for cells in objective_rows:
        print("| " + " | ".join(cells) + " |")
    header = ["row"] + ["k=%d CPU s / wall s" % k for k in KS]
    print("\nCost of the shaped ladder: CPU s (sum over the k processes) / wall s (at most %d at "
          "a time; load average %.1f at the end)\n" % (args.jobs, os.getloadavg()[0]))
    print("| " + " | ".join(header) + " |")
    print("|" + "|".join("---" for _ in header) + "|")
    for cells in cost_rows:
        print("| " + " | ".join(cells) + " |")
    print("| all rows | " + " | ".join("%.1f / %.1f" % tuple(totals[k]) for k in KS) + " |")
    if totals[1][0] > 0:
        print("\nrelative to k=1 over all rows: " + ", ".join(
            "k=%d CPU %.2fx wall %.2fx" % (k, totals[k][0] / totals[1][0],
                                            totals[k][1] / totals[1][1]) for k in KS))


if __name__ == "__main__":
    main()
