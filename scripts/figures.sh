#!/usr/bin/env bash
# One command for the thesis: solves every scenario of scenarios/thesis/ (two at a time),
# regenerates every figure into figures/ and the comparison table scenarios/thesis/README.md.
#   scripts/figures.sh [--format png|pdf|svg] [--jobs N]
set -euo pipefail
cd "$(dirname "$0")/.."
format=png
jobs=$(nproc)
while [ $# -gt 0 ]; do
  case "$1" in
    --format) format="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    *) echo "usage: scripts/figures.sh [--format png|pdf|svg] [--jobs N]" >&2; exit 2 ;;
  esac
done
scripts/setup.sh

mapfile -t scenarios < <(find scenarios/thesis -maxdepth 1 -name '*.yaml' ! -name manifest.yaml | sort)
echo "figures: solving ${#scenarios[@]} scenarios, $jobs at a time" >&2
start=$(date +%s)
# A scenario whose solve does not converge (exit 3) still has outputs to draw; only bad
# input (exit 2) or a crash stops the run.
printf '%s\n' "${scenarios[@]}" | xargs -P "$jobs" -I{} sh -c '
  build/iceplan solve "$1" --quiet > /dev/null; code=$?
  case $code in 0) echo "  solved  $1" ;; 3) echo "  FAILED  $1 (solver; outputs written)" ;;
    *) echo "  ERROR   $1 (exit $code)"; exit 255 ;; esac' _ {} >&2
echo "figures: solved in $(($(date +%s) - start)) s" >&2

/usr/bin/python3 scripts/figures.py --manifest scenarios/thesis/manifest.yaml --out figures --format "$format"
/usr/bin/python3 scripts/thesis_table.py
echo "figures: done in $(($(date +%s) - start)) s: figures/ and scenarios/thesis/README.md" >&2
