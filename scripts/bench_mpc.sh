#!/usr/bin/env bash
# Hot start of the online planner: per-step solve time and iterations of the warm-started steps
# against the same steps solved cold, on the 2-target, S = 30 scenario of thesis 4.10.2 and on
# the wind scenario of 4.11. Builds in Release first.
#
#   scripts/bench_mpc.sh [--recipes SPEC,SPEC,...] [--solvers structured,mumps] [--budget-s B]
#                        [SCENARIO...]
#
# One row per linear solver (solver.linear_solver, default both) and recipe.
# SPEC: "default" (default_warm_start_recipe() in src/mpc/warm_start.cpp) or "key=value;..." with keys
# mult=0|1, mu=<mu_init>, push=<warm_start_*_push/frac>, margin=<clamp>, guess=copy|translate|
# rollout (bench/mpc_warm_start.cpp). Timing is wall time on a shared machine: read medians.
set -euo pipefail
cd "$(dirname "$0")/.."
recipes="default"
solvers="structured,mumps"
budget=10
scenarios=()
while [ $# -gt 0 ]; do
  case "$1" in
    --recipes) recipes="$2"; shift 2 ;;
    --solvers) solvers="$2"; shift 2 ;;
    --budget-s) budget="$2"; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) scenarios+=("$1"); shift ;;
  esac
done
[ ${#scenarios[@]} -gt 0 ] || scenarios=(scenarios/thesis/mpc_targets_1s.yaml scenarios/thesis/mpc_hotstart.yaml)
ICEPLAN_BUILD_TYPE=Release scripts/setup.sh
for scenario in "${scenarios[@]}"; do
  build/bench_mpc_warm_start "$scenario" --recipes "$recipes" --solvers "$solvers" \
    --budget-s "$budget"
  echo
done
