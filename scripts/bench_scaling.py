#!/usr/bin/env python3
"""Cost per iteration against the horizon length S and the number of targets K, per linear solver.

Issue 11's scaling goals: in S the time per iteration must stay linear (B9's model, S = 60 to
1920), and in K (the zone-grid example, 1, 4, 9, 16, 25 targets) it should grow far less than
the cube of the stage block (2K + 10 rows). Every configuration runs 40 iterations
(solver.max_iter=40, so each does the same amount of algorithm) with each linear solver,
interleaved run by run, --repeat times; the table gives the minimum over the repeats of the
solve's wall ms per iteration (summary.json wall_time_s / iterations: the minimum is the least
disturbed by a shared machine), the factorizations per iteration, ms per factorization, and the
growth against the first configuration of the same solver. Timing belongs here, never in tests.

    scripts/bench_scaling.py [--repeat 3] [--solvers structured,mumps] [--what s,k,field]

`field` (issue 20's goal: linear in K): K = 10, 20, 40 bergs spread over a 3 km square (seeded),
a 10-minute horizon of S = 600 one-second segments on the uniform mesh, each with
solver.target_windows false (every berg in every stage) and true (each in its window).
"""
import random
import argparse
import json
import os
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
S_SCENARIO = os.path.join(REPO, "scenarios", "thesis", "b09_uncertainty_1target.yaml")
K_SCENARIO = os.path.join(REPO, "scenarios", "examples", "uncertainty_zone_grid.yaml")
S_VALUES = [60, 120, 240, 480, 960, 1920]
GRID_SIDES = [1, 2, 3, 4, 5]  # K = side^2 targets


def solve(cli, scenario, sets, out_dir):
    cmd = [cli, "solve", scenario, "--quiet", "--out", out_dir]
    for s in sets + ["solver.max_iter=40", "solver.ipopt.print_level=0"]:
        cmd += ["--set", s]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode not in (0, 3):  # 3: not optimal (here: the 40-iteration limit)
        sys.exit("bench_scaling: %s failed (exit %d): %s" % (" ".join(cmd), proc.returncode,
                                                             proc.stderr))
    with open(os.path.join(out_dir, "summary.json")) as f:
        return json.load(f)


def factorizations(summary):
    ls = summary.get("linear_solver", {})
    return ls.get("structured_factorizations", 0) + ls.get("mumps_factorizations", 0)


FIELD_K = [10, 20, 40]


def field_scenario(k, tmp):
    """K bergs over a 3 km square ahead of the UAV, the same seed for every K's first bergs."""
    rng = random.Random(20)
    bergs = [(rng.uniform(200, 3000), rng.uniform(-1500, 1500)) for _ in range(max(FIELD_K))]
    lines = ["name: field-k%d" % k,
             "horizon: {segments: 600, segment_length_s: 1.0, mesh: uniform}",
             "uav:", "  start: {north_m: 0.0, east_m: 0.0, speed_mps: 18.0, heading_rad: 0.0}",
             "targets:"]
    lines += ["  - {name: berg-%02d, north_m: %.1f, east_m: %.1f}" % (i, n, e)
              for i, (n, e) in enumerate(bergs[:k])]
    lines += ["uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}",
              "objective:", "  kind: uncertainty", "  weights: {target: 10.0, accel: 1.0, bank: 0.1}"]
    path = os.path.join(tmp, "field_k%d.yaml" % k)
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def table(title, label, configs, scenario, solvers, repeat, cli, tmp):
    print("### " + title)
    print("| %s | solver | variables | ms/iter (min) | growth | fact/iter | ms/fact |" % label)
    print("|---|---|---|---|---|---|---|")
    first = {}
    for config in configs:
        name, sets = config[0], config[1]
        config_scenario = config[2] if len(config) > 2 else scenario
        best = {}
        for i in range(repeat):  # interleaved: load drifts hit every solver alike
            for solver in solvers:
                out = os.path.join(tmp, "%s_%s_%d" % (name.replace(" ", "_"), solver, i))
                r = solve(cli, config_scenario, sets + ["solver.linear_solver=" + solver], out)
                per_iteration = 1e3 * r["wall_time_s"] / max(1, r["iterations"])
                if solver not in best or per_iteration < best[solver][0]:
                    best[solver] = (per_iteration, r)
        for solver in solvers:
            per_iteration, r = best[solver]
            first.setdefault(solver, per_iteration)
            fact = max(1, factorizations(r))
            print("| %s | %s | %d | %.3f | %.1fx | %.2f | %.3f |" % (
                name, solver, r["num_variables"], per_iteration,
                per_iteration / first[solver], fact / max(1, r["iterations"]),
                1e3 * r["linear_solver"]["factorization_wall_time_s"] / fact))
            sys.stdout.flush()
    print()


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cli", default=os.path.join(REPO, "build", "iceplan"))
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--solvers", default="structured,mumps")
    parser.add_argument("--what", default="s,k", help="s (horizon length), k (targets) or both")
    args = parser.parse_args()
    solvers = args.solvers.split(",")
    with tempfile.TemporaryDirectory() as tmp:
        if "s" in args.what.split(","):
            configs = [("S = %d" % s, ["horizon.segments=%d" % s]) for s in S_VALUES]
            table("Horizon length S (B9's model, 1 target)", "S", configs, S_SCENARIO, solvers,
                  args.repeat, args.cli, tmp)
        if "k" in args.what.split(","):
            configs = [("K = %d" % (n * n), ["targets[0].grid.rows=%d" % n,
                                             "targets[0].grid.cols=%d" % n]) for n in GRID_SIDES]
            table("Targets K (the zone-grid example, S = 40)", "K", configs, K_SCENARIO, solvers,
                  args.repeat, args.cli, tmp)
        if "field" in args.what.split(","):
            configs = []
            for k in FIELD_K:
                path = field_scenario(k, tmp)
                for windows in ("false", "true"):
                    configs.append(("K = %d, windows %s" % (k, windows),
                                    ["solver.target_windows=" + windows], path))
            table("A field: K bergs over 3 km, S = 600 of 1 s (growth against K = 10 without "
                  "windows)", "K", configs, None, solvers, args.repeat, args.cli, tmp)


if __name__ == "__main__":
    main()
