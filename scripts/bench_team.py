#!/usr/bin/env python3
"""Several UAVs on one field (uavs:): the field rows flown by 1, 2 and 3 UAVs from one launch point.

Per row and team size: status, iterations and wall time; targets observed (a flight within 1/k)
and overflown (within 5 m) by the team, each counted once; the team's flown sum of int U dt; the
coverage time (when the last observed target was first observed); the worst flown deviation; and
the closest two UAVs came along the RK4 flights after launch, against separation_m.

    scripts/bench_team.py [--rows f06] [--uavs 1,2,3] [--horizon-s 360] [--cli build/iceplan]
    scripts/bench_team.py --per-iteration [--rows f06] [--segments 120]

--per-iteration instead solves each team size on the same uniform mesh (S segments of the
row's T, every target on every node: no windows, no visit rows) for a fixed number of
iterations and prints Ipopt's time per iteration against one UAV's. Timing claims belong here,
not in tests: wall times are this machine's at the moment of the run.
"""

import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

import yaml

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIELD = os.path.join(REPO, "scenarios", "field")
NAMES = ["alpha", "bravo", "charlie"]
SEPARATION_M = 30.0


def team_sets(scenario_path, num_uavs):
    """--set overrides turning a one-UAV field row into a team launched from its start."""
    with open(scenario_path) as f:
        start = yaml.safe_load(f)["uav"]["start"]
    if num_uavs == 1:
        return []
    entries = ", ".join("{name: %s, start: {north_m: %r, east_m: %r, speed_mps: %r, heading_rad: %r}}"
                        % (NAMES[u], start["north_m"], start["east_m"], start["speed_mps"],
                           start["heading_rad"]) for u in range(num_uavs))
    return ["uav=null", "uavs=[%s]" % entries, "separation_m=%r" % SEPARATION_M]


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def first_observations(flights, targets):
    """Per target, the earliest time any flight (rows t_s, north_m, east_m) is within 1/k."""
    first = {}
    for t in targets:
        footprint = t["sensor_footprint_m"]
        for rows in flights:
            for r in rows:
                time = float(r["t_s"])
                n = t["north_m"] + t.get("drift_north_mps", 0.0) * time
                e = t["east_m"] + t.get("drift_east_mps", 0.0) * time
                if math.hypot(float(r["north_m"]) - n, float(r["east_m"]) - e) <= footprint:
                    first[t["name"]] = min(first.get(t["name"], time), time)
                    break
    return first


def separation_after_launch(flights):
    """The closest two flights come once every pair has been SEPARATION_M apart (after launch)."""
    closest = math.inf
    for a in range(len(flights)):
        for b in range(a + 1, len(flights)):
            parted = False
            for ra, rb in zip(flights[a], flights[b]):
                d = math.hypot(float(ra["north_m"]) - float(rb["north_m"]),
                               float(ra["east_m"]) - float(rb["east_m"]))
                parted = parted or d >= SEPARATION_M
                if parted:
                    closest = min(closest, d)
    return closest


def solve(cli, scenario, sets, workdir):
    out = tempfile.mkdtemp(dir=workdir)
    os.rmdir(out)
    cmd = [cli, "solve", scenario, "--out", out, "--quiet", "--set", "solver.ipopt.print_level=0"]
    for s in sets:
        cmd += ["--set", s]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    return out, proc


def row(cli, scenario, num_uavs, extra, workdir):
    out, proc = solve(cli, scenario, team_sets(scenario, num_uavs) + extra, workdir)
    team_path = os.path.join(out, "team_summary.json")
    single_path = os.path.join(out, "summary.json")
    if num_uavs > 1 and os.path.exists(team_path):
        with open(team_path) as f:
            team = json.load(f)
        dirs = [os.path.join(out, u["directory"]) for u in team["uavs"]]
        with open(os.path.join(dirs[0], "summary.json")) as f:
            first = json.load(f)
        result = {"status": team["status"], "iterations": team["iterations"],
                  "wall_s": team["wall_time_s"], "observed": team["team"]["observed"],
                  "overflown": team["team"]["overflown"],
                  "integral": team["team"]["uncertainty_integral"],
                  "deviation_m": team["team"]["rk4_max_position_deviation_m"],
                  "violated": team["team"]["separation_violated"]}
        targets = first["targets"]
    elif os.path.exists(single_path):
        with open(single_path) as f:
            single = json.load(f)
        dirs = [out]
        result = {"status": single["status"], "iterations": single["iterations"],
                  "wall_s": single["wall_time_s"], "observed": single["field"]["observed"],
                  "overflown": single["field"]["overflown"],
                  "integral": single["field"]["uncertainty_integral"],
                  "deviation_m": single["rk4_max_position_deviation_m"], "violated": False}
        targets = single["targets"]
    else:
        return {"error": (proc.stderr or proc.stdout).strip()[-300:]}
    flights = [read_csv(os.path.join(d, "simulation.csv")) for d in dirs]
    first = first_observations(flights, targets)
    result["targets"] = len(targets)
    result["coverage_s"] = max(first.values()) if first else math.nan
    result["closest_m"] = separation_after_launch(flights) if len(flights) > 1 else math.nan
    return result


def per_iteration(cli, scenario, num_uavs, segments, workdir):
    with open(scenario) as f:
        length = float(yaml.safe_load(f)["horizon"]["segment_length_s"])
    sets = team_sets(scenario, num_uavs) + [
        "horizon.mesh=uniform", "horizon.segments=%d" % segments,
        "solver.target_windows=false", "objective.observe_routed=false", "solver.max_iter=40",
        "horizon.segment_length_s=%r" % min(length, 1.0)]
    out, proc = solve(cli, scenario, sets, workdir)
    path = os.path.join(out, "team_summary.json" if num_uavs > 1 else "summary.json")
    if num_uavs > 1:
        path = os.path.join(out, "alpha", "summary.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        s = json.load(f)
    iterations = max(1, s["iterations"])
    return {"iterations": s["iterations"],
            "ipopt_per_iteration_ms": 1000.0 * s["ipopt_cpu_time_s"] / iterations,
            "evaluation_per_iteration_ms": 1000.0 * s["function_evaluation_cpu_time_s"] / iterations,
            "wall_per_iteration_ms": 1000.0 * s["wall_time_s"] / iterations,
            "variables": s["num_variables"]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rows", default="f06", help="comma-separated field row prefixes")
    parser.add_argument("--uavs", default="1,2,3")
    parser.add_argument("--horizon-s", type=float, default=0.0,
                        help="cut every row's horizon to this (0: the row's own)")
    parser.add_argument("--cli", default=os.path.join(REPO, "build", "iceplan"))
    parser.add_argument("--per-iteration", action="store_true")
    parser.add_argument("--segments", type=int, default=120)
    args = parser.parse_args()
    files = sorted(f for f in os.listdir(FIELD) if f.endswith(".yaml"))
    rows = [f for f in files if any(f.startswith(p) for p in args.rows.split(","))]
    sizes = [int(n) for n in args.uavs.split(",")]
    with tempfile.TemporaryDirectory() as workdir:
        if args.per_iteration:
            print("| row | UAVs | variables | iterations | Ipopt ms/it | eval ms/it | wall ms/it | x one |")
            print("|---|---|---|---|---|---|---|---|")
            for name in rows:
                base = None
                for n in sizes:
                    r = per_iteration(args.cli, os.path.join(FIELD, name), n, args.segments, workdir)
                    if r is None:
                        print("| %s | %d | failed |" % (name[:3], n))
                        continue
                    base = base or r["wall_per_iteration_ms"]
                    print("| %s | %d | %d | %d | %.1f | %.1f | %.1f | %.2f |" % (
                        name[:3], n, r["variables"], r["iterations"], r["ipopt_per_iteration_ms"],
                        r["evaluation_per_iteration_ms"], r["wall_per_iteration_ms"],
                        r["wall_per_iteration_ms"] / base))
                    sys.stdout.flush()
            return 0
        print("| row | horizon | UAVs | status | it | wall s | observed | overflown | coverage s |"
              " sum int U dt | flown dev m | closest m (after launch) | separation |")
        print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        for name in rows:
            scenario = os.path.join(FIELD, name)
            extra = []
            with open(scenario) as f:
                horizon = yaml.safe_load(f)["horizon"]
            horizon_s = horizon["segments"] * horizon["segment_length_s"]
            if args.horizon_s > 0:
                horizon_s = args.horizon_s
                extra.append("horizon.segments=%d" % round(horizon_s / horizon["segment_length_s"]))
            for n in sizes:
                r = row(args.cli, scenario, n, extra, workdir)
                if "error" in r:
                    print("| %s | %g s | %d | error: %s |" % (name[:3], horizon_s, n, r["error"]))
                    continue
                print("| %s | %g s | %d | %s | %d | %.1f | %d/%d | %d | %.0f | %.4g | %.2f | %s | %s |" % (
                    name[:3], horizon_s, n, r["status"], r["iterations"], r["wall_s"],
                    r["observed"], r["targets"], r["overflown"], r["coverage_s"], r["integral"],
                    r["deviation_m"], "-" if n == 1 else "%.1f" % r["closest_m"],
                    "-" if n == 1 else ("VIOLATED" if r["violated"] else "kept")))
                sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
