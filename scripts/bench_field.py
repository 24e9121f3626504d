#!/usr/bin/env python3
"""The field rows (scenarios/field/): one table row per scenario and candidate setting.

Per row: status, iterations and wall time of the solve; the flown (RK4) deviation from the
waypoints; targets observed (the flight within 1/k) and overflown (within 5 m) against the
route's visits; the flown sum of int U dt of the plan against that of the route start alone
(the NLP must not be worse than its start); the distance to the vessel at the end when
recovery is asked; and the route's gap to its lower bound.

    scripts/bench_field.py [--rows f01,f03] [--cli build/iceplan] [--jobs 1]
        [--candidate NAME=key=value,key=value ...] [--starts N] [--solvers structured,mumps]

--starts N runs each row N times from seeded perturbations of the start heading (1e-9 rad) to
give distributions (median and range of iterations), as defaults are decided on. Timing claims
belong here, not in tests: wall times are this machine's at the moment of the run.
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

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIELD = os.path.join(REPO, "scenarios", "field")


def run(cli, scenario, sets, workdir):
    out = tempfile.mkdtemp(dir=workdir)
    os.rmdir(out)
    cmd = [cli, "solve", scenario, "--out", out, "--quiet", "--set", "solver.ipopt.print_level=0"]
    for s in sets:
        cmd += ["--set", s]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    path = os.path.join(out, "summary.json")
    if not os.path.exists(path):
        return {"exit": proc.returncode, "error": (proc.stderr or proc.stdout).strip()[-200:]}
    with open(path) as f:
        j = json.load(f)
    j["exit"] = proc.returncode
    return j


def heading_of(path):
    import yaml
    with open(path) as f:
        return float(yaml.safe_load(f)["uav"]["start"]["heading_rad"])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rows", default="", help="comma-separated prefixes (f01,f03); all by default")
    parser.add_argument("--cli", default=os.path.join(REPO, "build", "iceplan"))
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--starts", type=int, default=1)
    parser.add_argument("--solvers", default="structured")
    parser.add_argument("--candidate", action="append", default=[],
                        help="NAME=key=value,key=value (a --set per pair)")
    args = parser.parse_args()

    rows = sorted(f for f in os.listdir(FIELD) if f.endswith(".yaml"))
    if args.rows:
        wanted = args.rows.split(",")
        rows = [r for r in rows if any(r.startswith(w) for w in wanted)]
    candidates = [("defaults", [])]
    if args.candidate:
        candidates = []
        for c in args.candidate:
            name, _, sets = c.partition("=")
            candidates.append((name, [s for s in sets.split(",") if s]))
    solvers = args.solvers.split(",")

    jobs = []
    for row in rows:
        path = os.path.join(FIELD, row)
        heading = heading_of(path)
        rng = random.Random(row)
        for name, sets in candidates:
            for solver in solvers:
                for start in range(args.starts):
                    extra = list(sets) + [f"solver.linear_solver={solver}"]
                    if start > 0:
                        extra.append(f"uav.start.heading_rad={heading * (1 + rng.uniform(-1e-9, 1e-9))!r}")
                    jobs.append((row, name, solver, start, extra))

    results = {}
    with tempfile.TemporaryDirectory() as workdir, \
            concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {pool.submit(run, args.cli, os.path.join(FIELD, row), extra, workdir):
                   (row, name, solver, start) for row, name, solver, start, extra in jobs}
        for future in concurrent.futures.as_completed(futures):
            results[futures[future]] = future.result()

    header = ("row", "cand", "solver", "K", "S", "passes", "status", "iter", "wall_s", "dev_m",
              "obs/route", "over", "intU_plan/start", "home_m", "gap")
    print(" | ".join(header))
    print(" | ".join("---" for _ in header))
    for row in rows:
        for name, _ in candidates:
            for solver in solvers:
                runs = [results[(row, name, solver, s)] for s in range(args.starts)]
                done = [r for r in runs if "status" in r]
                if not done:
                    print(f"{row[:3]} | {name} | {solver} | failed: {runs[0].get('error', '')}")
                    continue
                first = done[0]
                field = first.get("field", {})
                route = first.get("route", {})
                iters = [r["iterations"] for r in done]
                walls = [r["wall_time_s"] for r in done]
                statuses = {}
                for r in done:
                    statuses[r["status"]] = statuses.get(r["status"], 0) + 1
                status = ",".join(f"{k.replace('Solve_Succeeded', 'Optimal').replace('Solved_To_Acceptable_Level', 'Acceptable')}"
                                  + (f"x{v}" if args.starts > 1 else "") for k, v in statuses.items())
                it = (f"{statistics.median(iters):.0f}" if args.starts == 1 else
                      f"{statistics.median(iters):.0f} [{min(iters)}-{max(iters)}]")
                ratio = ""
                if "route_start_uncertainty_integral" in field:
                    ratio = f"{field['uncertainty_integral']:.4g}/{field['route_start_uncertainty_integral']:.4g}"
                else:
                    ratio = f"{field.get('uncertainty_integral', float('nan')):.4g}"
                home = first.get("recovery", {}).get("final_distance_m")
                # horizon.mesh: refined: the segments before -> after, and the passes by kind.
                mesh = first.get("mesh_refinement")
                segments = str(first["horizon"]["segments"])
                passes = "-"
                if mesh:
                    returned = mesh["passes"][mesh["returned_pass"]]
                    segments = f"{mesh['passes'][0]['segments']}->{returned['segments']}"
                    kinds = [p["kind"] for p in mesh["passes"][1:]]
                    passes = (f"{len(kinds)} ({sum('refined' in k for k in kinds)} refined), "
                              f"{mesh['stop_reason']}")
                print(" | ".join([
                    row[:3], name, solver, str(len(first.get("targets", []))),
                    segments, passes, status, it,
                    f"{statistics.median(walls):.2f}",
                    f"{first['rk4_max_position_deviation_m']:.2f}",
                    f"{field.get('observed', '?')}/{field.get('route_visits', '-')}",
                    str(field.get("overflown", "?")), ratio,
                    "-" if home is None else f"{home:.1f}",
                    "-" if not route else f"{route['gap_to_bound']:.2f}"]))


if __name__ == "__main__":
    sys.exit(main())
