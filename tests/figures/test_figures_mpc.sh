#!/usr/bin/env bash
# Tests the online-planning kinds of scripts/figures.py and the online table of
# scripts/thesis_table.py on the output of `iceplan mpc`.
#
#   tests/figures/test_figures_mpc.sh [OUTDIR]
#
# OUTDIR: an `iceplan mpc ... --compare-cold` output directory (flown.csv, open_loop.csv,
# plans.csv, mpc_log.csv with cold_* columns, summary.json), copied, never modified. Without it,
# tests/figures/mpc_small.yaml is flown into a temporary directory by $ICEPLAN_BIN (the iceplan
# binary; required then). Checks:
#   1. every mpc kind renders, chosen (--kinds) and by default (the directory is recognised as
#      mpc output); every PNG exists, is non-empty and not blank (more than one colour)
#   2. a directory without mpc_log.csv exits non-zero naming mpc_log.csv, writing no figure
#   3. flown.csv without a target's column exits non-zero naming the column; a mpc_log.csv
#      without the fallback column likewise
#   4. the cold_* columns are optional: a log without them still renders mpc_solve
#   5. --manifest mode renders mpc entries; thesis_table.py puts them in the online table
# Prints every failure; exits 1 if any. Uses Debian's python3 (override: ICEPLAN_PYTHON).
set -u

# shellcheck source=common.sh
. "$(dirname "$0")/common.sh"
KINDS="mpc_path mpc_distance mpc_solve mpc_uncertainty"

if [ $# -ge 1 ]; then
  [ -d "$1" ] || { echo "FAIL: $1 is not a directory"; exit 1; }
  cp -r "$1" "$tmp/run" || { echo "FAIL: cannot copy $1"; exit 1; }
  echo "testing on a copy of $1"
elif [ -n "${ICEPLAN_BIN:-}" ]; then
  "$ICEPLAN_BIN" mpc "$here/mpc_small.yaml" --compare-cold --quiet --out "$tmp/run" >/dev/null \
    || { echo "FAIL: $ICEPLAN_BIN mpc $here/mpc_small.yaml"; exit 1; }
  echo "testing on a flight of tests/figures/mpc_small.yaml"
else
  echo "FAIL: give an iceplan mpc output directory, or set ICEPLAN_BIN to fly one"; exit 1
fi
for f in flown.csv open_loop.csv plans.csv mpc_log.csv summary.json; do
  [ -f "$tmp/run/$f" ] || { echo "FAIL: $tmp/run has no $f (not iceplan mpc output?)"; exit 1; }
done


# Removes a column from a CSV in place: drop_column FILE COLUMN
drop_column() {
  "$PY" - "$1" "$2" <<'EOF'
import csv, sys
path, col = sys.argv[1], sys.argv[2]
rows = list(csv.reader(open(path, newline="")))
i = rows[0].index(col)
with open(path, "w", newline="") as f:
    csv.writer(f, lineterminator="\n").writerows([r[:i] + r[i + 1:] for r in rows])
EOF
}

# ---- 1. every mpc kind ------------------------------------------------------------------------
if out=$("$PY" "$FIG" "$tmp/run" --out "$tmp/figs" --kinds "${KINDS// /,}" 2>&1); then
  expected=()
  for k in $KINDS; do expected+=("$tmp/figs/run_$k.png"); done
  if msg=$(check_pngs "${expected[@]}"); then
    pass "--kinds: ${#expected[@]} PNGs non-empty and not blank ($KINDS)"
  else
    fail "--kinds: bad PNGs:"$'\n'"$msg"
  fi
  for k in $KINDS; do
    grep -q "run_$k.png" <<<"$out" || fail "figures.py did not print the file it wrote for $k"
  done
else
  fail "figures.py --kinds on a valid mpc directory exited non-zero:"$'\n'"$out"
fi
if out=$("$PY" "$FIG" "$tmp/run" --out "$tmp/figs_default" 2>&1); then
  expected=()
  for k in $KINDS; do expected+=("$tmp/figs_default/run_$k.png"); done
  if msg=$(check_pngs "${expected[@]}"); then
    pass "default kinds of an mpc directory: $KINDS"
  else
    fail "default kinds: bad PNGs:"$'\n'"$msg"
  fi
  unexpected=$(ls "$tmp/figs_default" | grep -v '^run_mpc_' || true)
  [ -z "$unexpected" ] || fail "default kinds of an mpc directory wrote offline kinds: $unexpected"
else
  fail "figures.py with default kinds on a valid mpc directory exited non-zero:"$'\n'"$out"
fi
if "$PY" "$FIG" "$tmp/run" --out "$tmp/figs_svg" --kinds mpc_path,mpc_solve --format svg >/dev/null 2>&1 \
    && [ -s "$tmp/figs_svg/run_mpc_path.svg" ] && [ -s "$tmp/figs_svg/run_mpc_solve.svg" ]; then
  pass "--format svg"
else
  fail "--format svg did not write non-empty run_mpc_path.svg and run_mpc_solve.svg"
fi

# ---- 2. missing mpc_log.csv -------------------------------------------------------------------
cp -r "$tmp/run" "$tmp/nolog" && rm "$tmp/nolog/mpc_log.csv"
for kinds in mpc_solve default; do
  args=(--kinds mpc_solve); [ "$kinds" = default ] && args=()
  out=$("$PY" "$FIG" "$tmp/nolog" --out "$tmp/figs_nolog_$kinds" "${args[@]}" 2>&1); rc=$?
  if [ $rc -eq 0 ]; then
    fail "missing mpc_log.csv ($kinds kinds): exit status 0"
  elif ! grep -q "missing mpc_log.csv" <<<"$out"; then
    fail "missing mpc_log.csv ($kinds kinds): message does not name the file: $out"
  elif [ -n "$(ls -A "$tmp/figs_nolog_$kinds" 2>/dev/null)" ]; then
    fail "missing mpc_log.csv ($kinds kinds): figures were written anyway: $(ls "$tmp/figs_nolog_$kinds")"
  else
    pass "missing mpc_log.csv ($kinds kinds) -> exit $rc: $out"
  fi
done

# ---- 3. missing columns -----------------------------------------------------------------------
target=$("$PY" -c 'import json,sys; print(json.load(open(sys.argv[1]))["targets"][-1]["name"])' \
         "$tmp/run/summary.json")
for spec in "flown.csv:${target}_north_m:mpc_distance" "mpc_log.csv:fallback:mpc_solve" \
            "plans.csv:east_m:mpc_path"; do
  IFS=: read -r file col kind <<<"$spec"
  d="$tmp/nocol_${col}"
  cp -r "$tmp/run" "$d"
  drop_column "$d/$file" "$col" || { fail "could not remove $col from $file"; continue; }
  out=$("$PY" "$FIG" "$d" --out "$tmp/figs_nocol" --kinds "$kind" 2>&1); rc=$?
  if [ $rc -eq 0 ]; then
    fail "$file without $col: exit status 0"
  elif ! grep -q "$file: missing column $col" <<<"$out"; then
    fail "$file without $col: message does not name the column: $out"
  else
    pass "$file without $col -> exit $rc: $out"
  fi
done

# ---- 4. a log without the cold_* columns ------------------------------------------------------
cp -r "$tmp/run" "$tmp/nocold"
for col in cold_status cold_iterations cold_solve_wall_ms; do
  grep -q "$col" "$tmp/nocold/mpc_log.csv" && drop_column "$tmp/nocold/mpc_log.csv" "$col"
done
if "$PY" "$FIG" "$tmp/nocold" --out "$tmp/figs_nocold" --kinds mpc_solve >/dev/null 2>&1 \
    && msg=$(check_pngs "$tmp/figs_nocold/nocold_mpc_solve.png"); then
  pass "mpc_log.csv without cold_* columns renders mpc_solve"
else
  fail "mpc_log.csv without cold_* columns: mpc_solve not rendered ${msg:-}"
fi

# ---- 5. manifest mode and thesis_table.py -----------------------------------------------------
mroot="$tmp/repo/scenarios/thesis"
mkdir -p "$mroot"
cat >"$mroot/flown.yaml" <<EOF
name: flown
output: $tmp/run
mpc: {duration_s: 6.0}
EOF
cat >"$mroot/unflown.yaml" <<EOF
name: unflown
output: $tmp/does-not-exist
mpc: {duration_s: 6.0}
EOF
cat >"$mroot/manifest.yaml" <<EOF
overflight_radius_m: 5.0
discussion: test discussion text
entries:
  - {id: figM_1a, caption: path, scenario: scenarios/thesis/flown.yaml, kinds: [mpc_path],
     thesis_says: "an online quote",
     thesis_closest: {$target: {m: 1000.0, t_s: 3.0, to: reported}}}
  - {id: figM_1b, caption: two kinds, scenario: scenarios/thesis/flown.yaml,
     kinds: [mpc_distance, mpc_solve], thesis_says: "solve quote",
     thesis_solve_s: [1.0, 0.7], thesis_crashed_after_steps: 5}
  - {id: figM_2, scenario: scenarios/thesis/unflown.yaml, kinds: [mpc_path], thesis_says: "not flown"}
EOF
if out=$(cd "$tmp" && "$PY" "$FIG" --manifest "$mroot/manifest.yaml" --out "$tmp/mfigs" 2>&1); then
  if msg=$(check_pngs "$tmp/mfigs/figM_1a.png" "$tmp/mfigs/figM_1b_mpc_distance.png" \
                      "$tmp/mfigs/figM_1b_mpc_solve.png"); then
    pass "--manifest: figM_1a.png, figM_1b_mpc_distance.png, figM_1b_mpc_solve.png"
  else
    fail "--manifest: bad PNGs:"$'\n'"$msg"
  fi
  grep -q "skipped figM_2" <<<"$out" || fail "--manifest: unflown entry not reported as skipped: $out"
else
  fail "--manifest with mpc entries exited non-zero:"$'\n'"$out"
fi
if out=$(cd "$tmp" && "$PY" "$TABLE" --manifest "$mroot/manifest.yaml" --out "$tmp/README.md" 2>&1); then
  steps=$("$PY" -c 'import json,sys; print(json.load(open(sys.argv[1]))["steps"])' "$tmp/run/summary.json")
  missing=""
  grep -q "^## Online planning" "$tmp/README.md" || missing="$missing [online section]"
  grep -q "^| \*\*figM_1a\*\* | .*| $steps / " "$tmp/README.md" \
    || missing="$missing [figM_1a online row with $steps steps, marked DIFFERS]"
  grep -q "closest to $target's last reported position" "$tmp/README.md" \
    || missing="$missing [figM_1a closest-approach difference]"
  grep -q "^| \*\*figM_1b\*\* | .*crashed after 5 solves" "$tmp/README.md" \
    || missing="$missing [figM_1b thesis crash]"
  grep -q "^| figM_2 | .*| not run |" "$tmp/README.md" || missing="$missing [figM_2 not run]"
  if [ -z "$missing" ]; then pass "thesis_table.py online table"; else fail "README lacks:$missing"; fi
else
  fail "thesis_table.py with mpc entries exited non-zero:"$'\n'"$out"
fi

finish "mpc figure"
