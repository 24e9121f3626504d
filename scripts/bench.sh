#!/usr/bin/env bash
# Builds in Release and prints the benchmark table of rows B1-B15, B5q, B6q:
#   scripts/bench.sh [--repeat 5] [--rows B2,B9] [--set solver.ipopt.KEY=VALUE]
set -euo pipefail
cd "$(dirname "$0")/.."
ICEPLAN_BUILD_TYPE=Release scripts/setup.sh
exec /usr/bin/python3 scripts/bench.py "$@"
