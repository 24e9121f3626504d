#!/usr/bin/env bash
# Tests the team flight kinds of scripts/figures.py on the output of `iceplan mpc` for a
# scenario with `uavs:` (team_summary.json with "command": "mpc" and one online file set per
# UAV: flown.csv, open_loop.csv, plans.csv, mpc_log.csv, summary.json).
#
#   tests/figures/test_figures_team_mpc.sh [OUTDIR]
#
# OUTDIR: a team flight's output directory, copied, never modified. Without it,
# tests/data/mpc/two_uavs.yaml is flown into a temporary directory by $ICEPLAN_BIN (the iceplan
# binary; required then). Checks:
#   1. by default a team flight renders exactly the team flight kinds (team_mpc_paths,
#      team_mpc_separation, team_mpc_uncertainty); every PNG exists, is non-empty and not
#      blank; svg is written too
#   2. each UAV's directory still renders as a one-UAV flight (every online kind)
#   3. a one-UAV kind or a team plan's kind on the team directory, and a team flight kind on a
#      UAV's directory, exit 2 naming team_summary.json, writing no figure
#   4. a UAV without flown.csv or mpc_log.csv, a flown.csv without a target's U column, an
#      mpc_log.csv without fallback, a bad inject_uav_failures_at_steps or plans_lost: exit 2
#      naming the file and the column or key; no figure is written
#   5. without "command" the team is still recognised as a flight (flown.csv in every UAV's
#      directory)
#   6. fallbacks and a lost plan (written into a copy's mpc_log.csv and team_summary.json) are
#      drawn: team_mpc_paths and team_mpc_separation render and differ from the flight's own
#   7. --manifest mode renders a team flight entry
#   8. the team_summary.json keys figures.py reads (TEAM_MPC_OBJECTS) are ones iceplan mpc writes
# Prints every failure; exits 1 if any. Uses Debian's python3 (override: ICEPLAN_PYTHON).
set -u

# shellcheck source=common.sh
. "$(dirname "$0")/common.sh"
KINDS="team_mpc_paths team_mpc_separation team_mpc_uncertainty"
MPC_KINDS="mpc_path mpc_distance mpc_solve mpc_uncertainty"

if [ $# -ge 1 ]; then
  [ -d "$1" ] || { echo "FAIL: $1 is not a directory"; exit 1; }
  cp -r "$1" "$tmp/run" || { echo "FAIL: cannot copy $1"; exit 1; }
  echo "testing on a copy of $1"
elif [ -n "${ICEPLAN_BIN:-}" ]; then
  "$ICEPLAN_BIN" mpc "$repo/tests/data/mpc/two_uavs.yaml" --quiet --out "$tmp/run" >/dev/null \
    || { echo "FAIL: $ICEPLAN_BIN mpc $repo/tests/data/mpc/two_uavs.yaml"; exit 1; }
  echo "testing on a flight of tests/data/mpc/two_uavs.yaml"
else
  echo "FAIL: give a team flight's output directory, or set ICEPLAN_BIN to fly one"; exit 1
fi
[ -f "$tmp/run/team_summary.json" ] || { echo "FAIL: $tmp/run has no team_summary.json"; exit 1; }
uavs=$("$PY" -c 'import json,sys; print(" ".join(u["directory"] for u in json.load(open(sys.argv[1]))["uavs"]))' \
       "$tmp/run/team_summary.json") || { echo "FAIL: team_summary.json has no uavs[].directory"; exit 1; }
for u in $uavs; do
  for f in flown.csv open_loop.csv plans.csv mpc_log.csv summary.json; do
    [ -f "$tmp/run/$u/$f" ] || { echo "FAIL: $tmp/run/$u has no $f (not iceplan mpc output?)"; exit 1; }
  done
done
first=${uavs%% *}
last=${uavs##* }
[ "$first" != "$last" ] || { echo "FAIL: $tmp/run is a team of one UAV (two or more needed)"; exit 1; }

# Edits a JSON file in place: edit_json FILE PYTHON-STATEMENT (on s, the file's object)
edit_json() {
  "$PY" - "$1" "$2" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
exec(sys.argv[2])
json.dump(s, open(sys.argv[1], "w"))
EOF
}

# Edits a CSV in place: edit_csv FILE PYTHON-STATEMENT (on rows, a list of dicts by column, and
# columns, the header)
edit_csv() {
  "$PY" - "$1" "$2" <<'EOF'
import csv, sys
with open(sys.argv[1], newline="") as f:
    reader = csv.DictReader(f)
    columns, rows = list(reader.fieldnames), list(reader)
exec(sys.argv[2])
with open(sys.argv[1], "w", newline="") as f:
    writer = csv.DictWriter(f, columns, lineterminator="\n", extrasaction="ignore")
    writer.writeheader()
    writer.writerows(rows)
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

# expect_team_kinds WHAT DIR FIGS: figures.py with the default kinds writes exactly the team
# flight kinds' PNGs, DIR's name_<kind>.png, non-empty and not blank
expect_team_kinds() {
  local what=$1 dir=$2 figs=$3 out msg stem expected=() unexpected
  stem=$(basename "$dir")
  if out=$("$PY" "$FIG" "$dir" --out "$figs" 2>&1); then
    for k in $KINDS; do expected+=("$figs/${stem}_$k.png"); done
    if msg=$(check_pngs "${expected[@]}"); then
      pass "$what: ${#expected[@]} PNGs non-empty and not blank ($KINDS)"
    else
      fail "$what: bad PNGs:"$'\n'"$msg"
    fi
    for k in $KINDS; do
      grep -q "${stem}_$k.png" <<<"$out" || fail "$what: figures.py did not print the file it wrote for $k"
    done
    unexpected=$(ls "$figs" | grep -v "^${stem}_team_mpc_" || true)
    [ -z "$unexpected" ] || fail "$what: wrote other kinds: $unexpected"
  else
    fail "$what: figures.py exited non-zero:"$'\n'"$out"
  fi
}

# ---- 1. the team flight kinds ---------------------------------------------------------------
expect_team_kinds "default kinds of a team flight" "$tmp/run" "$tmp/figs"
if "$PY" "$FIG" "$tmp/run" --out "$tmp/figs_svg" --kinds team_mpc_paths,team_mpc_separation \
      --format svg >/dev/null 2>&1 \
    && [ -s "$tmp/figs_svg/run_team_mpc_paths.svg" ] && [ -s "$tmp/figs_svg/run_team_mpc_separation.svg" ]; then
  pass "--kinds team_mpc_paths,team_mpc_separation --format svg"
else
  fail "--format svg did not write non-empty run_team_mpc_paths.svg and run_team_mpc_separation.svg"
fi

# ---- 2. each UAV's directory as a one-UAV flight ---------------------------------------------
for u in $uavs; do
  if out=$("$PY" "$FIG" "$tmp/run/$u" --out "$tmp/figs_uav" 2>&1); then
    expected=()
    for k in $MPC_KINDS; do expected+=("$tmp/figs_uav/${u}_$k.png"); done
    if msg=$(check_pngs "${expected[@]}"); then
      pass "UAV $u as a one-UAV flight: ${#expected[@]} PNGs ($MPC_KINDS)"
    else
      fail "UAV $u as a one-UAV flight: bad PNGs:"$'\n'"$msg"
    fi
  else
    fail "figures.py on UAV directory $u exited non-zero:"$'\n'"$out"
  fi
done

# ---- 3. kinds of the other sort -----------------------------------------------------------------
expect_error "one-UAV kind on the team directory" "$tmp/run" \
  "team_summary.json, iceplan mpc): mpc_path is drawn for one UAV" --kinds mpc_path
expect_error "a team plan's kind on the team flight" "$tmp/run" \
  "team_summary.json, iceplan mpc): team_paths is drawn for a team plan (iceplan solve)" --kinds team_paths
expect_error "team flight kind on a UAV's directory" "$tmp/run/$first" "missing team_summary.json" \
  --kinds team_mpc_paths

# ---- 4. broken team flights ---------------------------------------------------------------------
cp -r "$tmp/run" "$tmp/noflown" && rm "$tmp/noflown/$last/flown.csv"
expect_error "UAV $last without flown.csv" "$tmp/noflown" "$last: missing flown.csv" \
  --kinds team_mpc_separation
cp -r "$tmp/run" "$tmp/nolog" && rm "$tmp/nolog/$last/mpc_log.csv"
expect_error "UAV $last without mpc_log.csv" "$tmp/nolog" "$last: missing mpc_log.csv"
target=$("$PY" -c 'import json,sys; print(json.load(open(sys.argv[1]))["targets"][-1]["name"])' \
         "$tmp/run/team_summary.json")
cp -r "$tmp/run" "$tmp/nou"
edit_csv "$tmp/nou/$first/flown.csv" "columns.remove('U_$target')" || fail "could not edit flown.csv"
expect_error "flown.csv without U_$target" "$tmp/nou" "$first/flown.csv: missing column U_$target" \
  --kinds team_mpc_uncertainty
cp -r "$tmp/run" "$tmp/nofallback"
edit_csv "$tmp/nofallback/$last/mpc_log.csv" "columns.remove('fallback')" || fail "could not edit mpc_log.csv"
expect_error "mpc_log.csv without fallback" "$tmp/nofallback" "$last/mpc_log.csv: missing column fallback" \
  --kinds team_mpc_paths
cp -r "$tmp/run" "$tmp/badinject"
edit_json "$tmp/badinject/team_summary.json" \
  "s['inject_uav_failures_at_steps'] = {'$last': 'step 3'}" || fail "could not edit team_summary.json"
expect_error "inject_uav_failures_at_steps not a list" "$tmp/badinject" \
  "team_summary.json: inject_uav_failures_at_steps.$last: not a list of numbers"
cp -r "$tmp/run" "$tmp/badlost"
edit_json "$tmp/badlost/team_summary.json" "s['uavs'][1]['plans_lost'] = 'one'" \
  || fail "could not edit team_summary.json"
expect_error "plans_lost not a number" "$tmp/badlost" "team_summary.json: uavs[1].plans_lost: not a number"

# ---- 5. recognised without "command" ------------------------------------------------------------
cp -r "$tmp/run" "$tmp/nocommand"
edit_json "$tmp/nocommand/team_summary.json" 's.pop("command", None)' || fail "could not edit team_summary.json"
expect_team_kinds "without \"command\" (flown.csv in every UAV's directory)" "$tmp/nocommand" "$tmp/figs_nocommand"

# ---- 6. fallbacks and a lost plan drawn ---------------------------------------------------------
# The last UAV falls back at step 1 (straight and level) and loses its plan at step 2 (flies its
# previous one), as iceplan mpc writes them; the first UAV keeps its previous plan at step 2.
cp -r "$tmp/run" "$tmp/fallbacks"
edit_csv "$tmp/fallbacks/$last/mpc_log.csv" '
for r in rows:
    r["fallback"] = {"1": "straight_level", "2": "previous_plan"}.get(r["step"], r["fallback"])' \
  && edit_csv "$tmp/fallbacks/$first/mpc_log.csv" '
for r in rows:
    r["fallback"] = "previous_plan" if r["step"] == "2" else r["fallback"]' \
  && edit_json "$tmp/fallbacks/team_summary.json" "
s['inject_uav_failures_at_steps'] = {'$last': [2]}
for u in s['uavs']:
    u.update({'fallbacks_previous_plan': 1, 'plans_lost': int(u['name'] == '$last'),
              'fallbacks_straight_level': int(u['name'] == '$last')})" \
  || fail "could not write the fallbacks"
if out=$("$PY" "$FIG" "$tmp/fallbacks" --out "$tmp/figs_fallbacks" \
           --kinds team_mpc_paths,team_mpc_separation 2>&1); then
  for k in team_mpc_paths team_mpc_separation; do
    png="$tmp/figs_fallbacks/fallbacks_$k.png"
    if ! msg=$(check_pngs "$png"); then
      fail "with fallbacks: bad PNG:"$'\n'"$msg"
    elif cmp -s "$png" "$tmp/figs/run_$k.png"; then
      fail "with fallbacks: $k is the same image as without (no fallback drawn)"
    else
      pass "with fallbacks and a lost plan: $k renders, unlike the flight's own"
    fi
  done
else
  fail "figures.py on a team flight with fallbacks exited non-zero:"$'\n'"$out"
fi

# ---- 7. manifest mode ---------------------------------------------------------------------------
mroot="$tmp/repo/scenarios/thesis"
mkdir -p "$mroot"
cat >"$mroot/team_flight.yaml" <<EOF
name: team-flight
output: $tmp/run
EOF
cat >"$mroot/manifest.yaml" <<EOF
entries:
  - {id: figTM_1, caption: team flight, scenario: scenarios/thesis/team_flight.yaml,
     kinds: [team_mpc_paths, team_mpc_uncertainty]}
EOF
if out=$(cd "$tmp" && "$PY" "$FIG" --manifest "$mroot/manifest.yaml" --out "$tmp/mfigs" 2>&1) \
    && msg=$(check_pngs "$tmp/mfigs/figTM_1_team_mpc_paths.png" "$tmp/mfigs/figTM_1_team_mpc_uncertainty.png"); then
  pass "--manifest: figTM_1_team_mpc_paths.png, figTM_1_team_mpc_uncertainty.png"
else
  fail "--manifest with a team flight entry:"$'\n'"$out ${msg:-}"
fi

# ---- 8. the team_summary.json keys figures.py reads ---------------------------------------------
check_team_keys_written "$tmp/run/team_summary.json" TEAM_MPC_OBJECTS

finish "team flight figure"
