#!/usr/bin/python3
"""Writes a syntactically valid iceplan output directory (docs/outputs.md) without solving.

    make_fake_outdir.py OUTDIR [--segments 30] [--segment-length 1.0] [--no-uncertainty]
                               [--drift] [--name NAME]

The path is a plausible turn: start at the origin at 11.2 m/s heading 1.0 rad, accelerate
for 3 s, decelerate for 3 s, then hold a 25 deg bank, so the UAV flies a circle. It is
integrated with RK4 (T/100 steps, zero-order-hold inputs) and sampled at the nodes; the
"RK4 re-simulation" flies a 2 % stronger bank, so it visibly departs from the plan. Target
berg-a sits on the path at node 12 (overflown), berg-b near the circle's centre (missed).
With --drift berg-b drifts north-east. Uncertainty (k = 0.05, b = 5, gamma = 100, U(0) = 100)
is integrated along the path unless --no-uncertainty (then the objective is quadratic).
For developing scripts/figures.py only: none of these numbers are a solution of anything.
"""

import argparse
import json
import math
import os

G = 9.81


def inputs_at(t):
    accel = 1.0 if t < 3.0 else (-1.0 if t < 6.0 else 0.0)
    bank = math.radians(25.0) if t >= 2.0 else math.radians(25.0) * t / 2.0
    return accel, bank


def f(x, u, bank_scale):
    n, e, v, psi = x
    a, phi = u
    return [v * math.cos(psi), v * math.sin(psi), a, G * math.tan(phi * bank_scale) / v]


def fly(t_end, h, bank_scale=1.0):
    """RK4 with the inputs held over each step; returns [(t, [N, E, V, psi])...]."""
    x = [0.0, 0.0, 11.2, 1.0]
    out = [(0.0, list(x))]
    steps = int(round(t_end / h))
    for i in range(steps):
        t = i * h
        u = inputs_at(t)
        k1 = f(x, u, bank_scale)
        k2 = f([xi + 0.5 * h * ki for xi, ki in zip(x, k1)], u, bank_scale)
        k3 = f([xi + 0.5 * h * ki for xi, ki in zip(x, k2)], u, bank_scale)
        k4 = f([xi + h * ki for xi, ki in zip(x, k3)], u, bank_scale)
        x = [xi + h / 6.0 * (a + 2 * b + 2 * c + d) for xi, a, b, c, d in zip(x, k1, k2, k3, k4)]
        out.append(((i + 1) * h, list(x)))
    return out


def write_csv(path, header, rows):
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as fh:
        fh.write(",".join(header) + "\n")
        for r in rows:
            fh.write(",".join(v if isinstance(v, str) else repr(v) for v in r) + "\n")
    os.replace(tmp, path)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("outdir")
    p.add_argument("--segments", type=int, default=30)
    p.add_argument("--segment-length", type=float, default=1.0)
    p.add_argument("--no-uncertainty", action="store_true")
    p.add_argument("--drift", action="store_true")
    p.add_argument("--name", default="fake-circle")
    a = p.parse_args()
    S, T = a.segments, a.segment_length
    os.makedirs(a.outdir, exist_ok=True)

    sub = 10  # fine steps per node-to-node interval of the simulation output (T/10)
    fine = fly(S * T, T / 100.0)
    nodes = [fine[j * 100] for j in range(S + 1)]
    sim = fly(S * T, T / 100.0, bank_scale=1.02)
    sim_rows = [sim[i * (100 // sub)] for i in range(S * sub + 1)]

    j_a = min(12, S)
    na, ea = nodes[j_a][1][0], nodes[j_a][1][1]
    # centre of the steady circle: the last node's position offset by the turn radius
    n_l, e_l, v_l, psi_l = nodes[-1][1]
    r = v_l * v_l / (G * math.tan(math.radians(25.0)))
    nb, eb = n_l - r * math.sin(psi_l) + 3.0, e_l + r * math.cos(psi_l) + 2.0
    drift_b = (1.0, 0.5) if a.drift else (0.0, 0.0)
    targets = [
        {"name": "berg-a", "north_m": round(na, 3), "east_m": round(ea, 3),
         "drift_north_mps": 0.0, "drift_east_mps": 0.0},
        {"name": "berg-b", "north_m": round(nb, 3), "east_m": round(eb, 3),
         "drift_north_mps": drift_b[0], "drift_east_mps": drift_b[1]},
    ]
    for tg in targets:
        d = [math.hypot(x[0] - tg["north_m"] - tg["drift_north_mps"] * t,
                        x[1] - tg["east_m"] - tg["drift_east_mps"] * t) for t, x in nodes]
        j = min(range(len(d)), key=d.__getitem__)
        tg["min_distance_m"] = d[j]
        tg["min_distance_t_s"] = nodes[j][0]

    write_csv(os.path.join(a.outdir, "waypoints.csv"),
              ["node", "t_s", "north_m", "east_m", "speed_mps", "heading_rad"],
              [[str(j), t, x[0], x[1], x[2], x[3]] for j, (t, x) in enumerate(nodes)])
    write_csv(os.path.join(a.outdir, "inputs.csv"), ["node", "t_s", "accel_mps2", "bank_rad"],
              [[str(j), t, *inputs_at(t)] for j, (t, _) in enumerate(nodes)])
    write_csv(os.path.join(a.outdir, "simulation.csv"),
              ["t_s", "north_m", "east_m", "speed_mps", "heading_rad"],
              [[t, *x] for t, x in sim_rows])

    if not a.no_uncertainty:
        k, b, gamma = 0.05, 5.0, 100.0
        us = []
        for tg in targets:
            u, col, h = 100.0, [100.0], T / 100.0
            for i in range(1, len(fine)):
                t0, x0 = fine[i - 1]
                rho = math.hypot(x0[0] - tg["north_m"] - tg["drift_north_mps"] * t0,
                                 x0[1] - tg["east_m"] - tg["drift_east_mps"] * t0)
                beta = b * math.exp(-k * rho)
                u = u + h * (u * (0.0 - beta) + gamma)  # explicit Euler is plenty for a fake
                if i % 100 == 0:
                    col.append(u)
            us.append(col)
        write_csv(os.path.join(a.outdir, "uncertainty.csv"),
                  ["node", "t_s"] + ["U_" + tg["name"] for tg in targets],
                  [[str(j), nodes[j][0]] + [c[j] for c in us] for j in range(S + 1)])

    dev = max(math.hypot(sim[j * 100][1][0] - x[0], sim[j * 100][1][1] - x[1])
              for j, (_, x) in enumerate(nodes))
    K = 0 if a.no_uncertainty else len(targets)
    summary = {
        "iceplan_version": "0.1.0",
        "scenario": a.name,
        "scenario_file": "tests/figures/fake.yaml",
        "objective": "quadratic" if a.no_uncertainty else "uncertainty",
        "weights": {"target": 100.0, "accel": 10.0, "bank": 1.0},
        "hessian": "exact",
        "horizon": {"segments": S, "segment_length_s": T},
        "start": {"north_m": 0.0, "east_m": 0.0, "speed_mps": 11.2, "heading_rad": 1.0},
        "status": "Solve_Succeeded",
        "status_message": "Optimal Solution Found",
        "solved": True,
        "iterations": 42,
        "objective_value": 12345.6,
        "max_constraint_violation": 1e-12,
        "wall_time_s": 0.05,
        "ipopt_cpu_time_s": 0.04,
        "function_evaluation_cpu_time_s": 0.01,
        "num_variables": (S + 1) * (6 + K),
        "num_constraints": S * (4 + K),
        "jacobian_nonzeros": 0,
        "hessian_nonzeros": 0,
        "rk4_max_position_deviation_m": dev,
        "targets": targets,
        "wind": {"north_mps": 0.0, "east_mps": 0.0},
    }
    tmp = os.path.join(a.outdir, "summary.json.tmp")
    with open(tmp, "w", encoding="utf-8") as fh:
        json.dump(summary, fh, indent=2)
        fh.write("\n")
    os.replace(tmp, os.path.join(a.outdir, "summary.json"))
    print(f"wrote fake output directory {a.outdir}")


if __name__ == "__main__":
    main()
