#!/usr/bin/env bash
# One command for the thesis: solves every offline scenario of scenarios/thesis/ (two at a time),
# flies every online-planning one (a scenario with an `mpc:` section, the mpc_*.yaml files, one
# at a time), regenerates every figure into figures/ and the comparison table
# scenarios/thesis/README.md.
#   scripts/figures.sh [--format png|pdf|svg] [--jobs N] [--iceplan BIN]
# --iceplan BIN uses that iceplan binary as it is (no scripts/setup.sh, no build); default: set up
# and build into build/ and use build/iceplan.
set -euo pipefail
cd "$(dirname "$0")/.."
format=png
jobs=$(nproc)
iceplan=""
while [ $# -gt 0 ]; do
  case "$1" in
    --format) format="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --iceplan) iceplan="$2"; shift 2 ;;
    *) echo "usage: scripts/figures.sh [--format png|pdf|svg] [--jobs N] [--iceplan BIN]" >&2; exit 2 ;;
  esac
done
if [ -z "$iceplan" ]; then
  scripts/setup.sh
  iceplan=build/iceplan
fi
[ -x "$iceplan" ] || { echo "figures: $iceplan is not an executable" >&2; exit 2; }
export ICEPLAN_BIN="$iceplan"

# Online flights compare against the thesis's --compare-cold figure (Fig. 4.12) where listed.
compare_cold=(scenarios/thesis/mpc_hotstart.yaml)

solve=() fly=()
while IFS= read -r f; do
  if grep -q '^mpc:' "$f"; then fly+=("$f"); else solve+=("$f"); fi
done < <(find scenarios/thesis -maxdepth 1 -name '*.yaml' ! -name manifest.yaml | sort)
start=$(date +%s)

# The flights first and one at a time: their solves run against a CPU budget per step and
# Fig. 4.12 plots their wall times, so nothing else of ours runs beside them. A flight always
# completes (failed solves fly a fallback, logged); only bad input (exit 2) or a crash stops.
echo "figures: flying ${#fly[@]} online-planning scenarios, one at a time" >&2
for f in "${fly[@]}"; do
  extra=()
  for c in "${compare_cold[@]}"; do [ "$f" = "$c" ] && extra+=(--compare-cold); done
  code=0
  "$iceplan" mpc "$f" --quiet "${extra[@]}" > /dev/null || code=$?
  case $code in
    0) echo "  flown   $f ${extra[*]}" >&2 ;;
    *) echo "  ERROR   $f (exit $code)" >&2; exit 1 ;;
  esac
done
echo "figures: flown in $(($(date +%s) - start)) s" >&2

echo "figures: solving ${#solve[@]} scenarios, $jobs at a time" >&2
# A scenario whose solve does not converge (exit 3) still has outputs to draw; only bad
# input (exit 2) or a crash stops the run.
printf '%s\n' "${solve[@]}" | xargs -P "$jobs" -I{} sh -c '
  "$ICEPLAN_BIN" solve "$1" --quiet > /dev/null; code=$?
  case $code in 0) echo "  solved  $1" ;; 3) echo "  FAILED  $1 (solver; outputs written)" ;;
    *) echo "  ERROR   $1 (exit $code)"; exit 255 ;; esac' _ {} >&2
echo "figures: solved and flown in $(($(date +%s) - start)) s" >&2

/usr/bin/python3 scripts/figures.py --manifest scenarios/thesis/manifest.yaml --out figures --format "$format"
/usr/bin/python3 scripts/thesis_table.py
echo "figures: done in $(($(date +%s) - start)) s: figures/ and scenarios/thesis/README.md" >&2
