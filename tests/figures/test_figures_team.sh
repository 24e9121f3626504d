#!/usr/bin/env bash
# Tests the team kinds of scripts/figures.py on the output of `iceplan solve` for a scenario
# with `uavs:` (team_summary.json and one file set per UAV).
#
#   tests/figures/test_figures_team.sh [OUTDIR]
#
# OUTDIR: a team plan's output directory, copied, never modified. Without it,
# tests/figures/team_small.yaml is solved into a temporary directory by $ICEPLAN_BIN (the
# iceplan binary; required then). Checks:
#   1. by default a team directory renders exactly the team kinds (team_paths, team_uncertainty,
#      team_separation); every PNG exists, is non-empty and not blank; svg is written too
#   2. each UAV's directory still renders as a one-UAV plan (every offline kind)
#   3. a one-UAV kind on the team directory, and a team kind on a UAV's directory, exit 2
#      naming team_summary.json, writing no figure
#   4. a UAV without simulation.csv exits 2 naming its file; team_summary.json with a bad
#      observed_by, or without uavs, exits 2 naming the key; no figure is written
#   5. --manifest mode renders a team entry
#   6. the team_summary.json keys figures.py reads (TEAM_OBJECTS) are ones iceplan writes
# Prints every failure; exits 1 if any. Uses Debian's python3 (override: ICEPLAN_PYTHON).
set -u

# shellcheck source=common.sh
. "$(dirname "$0")/common.sh"
KINDS="team_paths team_uncertainty team_separation"

if [ $# -ge 1 ]; then
  [ -d "$1" ] || { echo "FAIL: $1 is not a directory"; exit 1; }
  cp -r "$1" "$tmp/run" || { echo "FAIL: cannot copy $1"; exit 1; }
  echo "testing on a copy of $1"
elif [ -n "${ICEPLAN_BIN:-}" ]; then
  "$ICEPLAN_BIN" solve "$here/team_small.yaml" --quiet --out "$tmp/run" >/dev/null \
    || { echo "FAIL: $ICEPLAN_BIN solve $here/team_small.yaml"; exit 1; }
  echo "testing on a plan of tests/figures/team_small.yaml"
else
  echo "FAIL: give a team plan's output directory, or set ICEPLAN_BIN to solve one"; exit 1
fi
[ -f "$tmp/run/team_summary.json" ] || { echo "FAIL: $tmp/run has no team_summary.json"; exit 1; }
uavs=$("$PY" -c 'import json,sys; print(" ".join(u["directory"] for u in json.load(open(sys.argv[1]))["uavs"]))' \
       "$tmp/run/team_summary.json") || { echo "FAIL: team_summary.json has no uavs[].directory"; exit 1; }
for u in $uavs; do
  for f in waypoints.csv simulation.csv uncertainty.csv summary.json; do
    [ -f "$tmp/run/$u/$f" ] || { echo "FAIL: $tmp/run/$u has no $f"; exit 1; }
  done
done

# Edits a JSON file in place: edit_json FILE PYTHON-STATEMENT (on s, the file's object)
edit_json() {
  "$PY" - "$1" "$2" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
exec(sys.argv[2])
json.dump(s, open(sys.argv[1], "w"))
EOF
}

# expect_error WHAT DIR MESSAGE FIGURES-ARGS...: figures.py exits 2 with MESSAGE, writing nothing
expect_error() {
  local what=$1 dir=$2 message=$3 out rc figs="$tmp/figs_err_$RANDOM"
  shift 3
  out=$("$PY" "$FIG" "$dir" --out "$figs" "$@" 2>&1); rc=$?
  if [ $rc -ne 2 ]; then
    fail "$what: exit status $rc, not 2: $out"
  elif ! grep -qF -- "$message" <<<"$out"; then
    fail "$what: message lacks '$message': $out"
  elif [ -n "$(ls -A "$figs" 2>/dev/null)" ]; then
    fail "$what: figures were written anyway: $(ls "$figs")"
  else
    pass "$what -> exit 2: $out"
  fi
}

# ---- 1. the team kinds ------------------------------------------------------------------------
if out=$("$PY" "$FIG" "$tmp/run" --out "$tmp/figs" 2>&1); then
  expected=()
  for k in $KINDS; do expected+=("$tmp/figs/run_$k.png"); done
  if msg=$(check_pngs "${expected[@]}"); then
    pass "default kinds of a team directory: ${#expected[@]} PNGs non-empty and not blank ($KINDS)"
  else
    fail "team kinds: bad PNGs:"$'\n'"$msg"
  fi
  for k in $KINDS; do
    grep -q "run_$k.png" <<<"$out" || fail "figures.py did not print the file it wrote for $k"
  done
  unexpected=$(ls "$tmp/figs" | grep -v '^run_team_' || true)
  [ -z "$unexpected" ] || fail "default kinds of a team directory wrote other kinds: $unexpected"
else
  fail "figures.py on a valid team directory exited non-zero:"$'\n'"$out"
fi
if "$PY" "$FIG" "$tmp/run" --out "$tmp/figs_svg" --kinds team_paths,team_separation --format svg \
      >/dev/null 2>&1 \
    && [ -s "$tmp/figs_svg/run_team_paths.svg" ] && [ -s "$tmp/figs_svg/run_team_separation.svg" ]; then
  pass "--kinds team_paths,team_separation --format svg"
else
  fail "--format svg did not write non-empty run_team_paths.svg and run_team_separation.svg"
fi

# ---- 2. each UAV's directory as a one-UAV plan -----------------------------------------------
for u in $uavs; do
  if out=$("$PY" "$FIG" "$tmp/run/$u" --out "$tmp/figs_uav" 2>&1); then
    expected=()
    for k in path path_vs_sim inputs states uncertainty distance; do expected+=("$tmp/figs_uav/${u}_$k.png"); done
    [ -f "$tmp/run/$u/route.csv" ] && expected+=("$tmp/figs_uav/${u}_field.png")
    if msg=$(check_pngs "${expected[@]}"); then
      pass "UAV $u as a one-UAV plan: ${#expected[@]} PNGs"
    else
      fail "UAV $u as a one-UAV plan: bad PNGs:"$'\n'"$msg"
    fi
  else
    fail "figures.py on UAV directory $u exited non-zero:"$'\n'"$out"
  fi
done

# ---- 3. kinds of the other sort -----------------------------------------------------------------
first=${uavs%% *}
expect_error "one-UAV kind on the team directory" "$tmp/run" "team_summary.json): path is drawn for one UAV" \
  --kinds path
expect_error "team kind on a UAV's directory" "$tmp/run/$first" "missing team_summary.json" \
  --kinds team_paths

# ---- 4. broken team directories -----------------------------------------------------------------
last=${uavs##* }
cp -r "$tmp/run" "$tmp/nosim" && rm "$tmp/nosim/$last/simulation.csv"
expect_error "UAV $last without simulation.csv" "$tmp/nosim" "$last: missing simulation.csv"
cp -r "$tmp/run" "$tmp/badby"
edit_json "$tmp/badby/team_summary.json" 's["targets"][0]["observed_by"] = "alpha"' \
  || fail "could not edit team_summary.json"
expect_error "observed_by not a list" "$tmp/badby" \
  "team_summary.json: targets[0].observed_by: not a list of strings"
cp -r "$tmp/run" "$tmp/nouavs"
edit_json "$tmp/nouavs/team_summary.json" 's.pop("uavs")' || fail "could not edit team_summary.json"
expect_error "team_summary.json without uavs" "$tmp/nouavs" "team_summary.json: missing field uavs"

# ---- 5. manifest mode ---------------------------------------------------------------------------
mroot="$tmp/repo/scenarios/thesis"
mkdir -p "$mroot"
cat >"$mroot/team.yaml" <<EOF
name: team
output: $tmp/run
EOF
cat >"$mroot/manifest.yaml" <<EOF
entries:
  - {id: figT_1, caption: team, scenario: scenarios/thesis/team.yaml,
     kinds: [team_paths, team_uncertainty]}
EOF
if out=$(cd "$tmp" && "$PY" "$FIG" --manifest "$mroot/manifest.yaml" --out "$tmp/mfigs" 2>&1) \
    && msg=$(check_pngs "$tmp/mfigs/figT_1_team_paths.png" "$tmp/mfigs/figT_1_team_uncertainty.png"); then
  pass "--manifest: figT_1_team_paths.png, figT_1_team_uncertainty.png"
else
  fail "--manifest with a team entry:"$'\n'"$out ${msg:-}"
fi

# ---- 6. the team_summary.json keys figures.py reads ---------------------------------------------
check_team_keys_written "$tmp/run/team_summary.json" TEAM_OBJECTS

finish "team figure"
