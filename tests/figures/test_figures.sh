#!/usr/bin/env bash
# Tests scripts/figures.py and scripts/thesis_table.py without a solver.
#
#   tests/figures/test_figures.sh [OUTDIR]
#
# OUTDIR: a real iceplan output directory to test on (it is copied, never modified); without
# it, a fake one is written by tests/figures/make_fake_outdir.py. Checks:
#   1. every kind renders; every PNG exists, is non-empty and not blank (more than one colour);
#      pdf and svg are written too
#   2. a directory without waypoints.csv exits 2 naming waypoints.csv, writing no figure
#   3. a CSV without a column exits 2 naming the column (inputs.csv bank_rad, waypoints.csv east_m)
#   4. --manifest mode names files after the entry ids and skips unsolved entries
#   5. thesis_table.py writes a README with every entry's row
#   6. with zones in summary.json (a plan of tests/figures/zones_small.yaml): a zone's value of
#      the wrong type, or a vessel that is not an object, exits 2 naming the file and the key;
#      without the zones, vessel and recovery keys the path kinds still render
# Prints every failure; exits 1 if any. Uses Debian's python3 (override: ICEPLAN_PYTHON).
set -u

# shellcheck source=common.sh
. "$(dirname "$0")/common.sh"

if [ $# -ge 1 ]; then
  [ -d "$1" ] || { echo "FAIL: $1 is not a directory"; exit 1; }
  cp -r "$1" "$tmp/run" || { echo "FAIL: cannot copy $1"; exit 1; }
  echo "testing on a copy of $1"
else
  "$PY" "$here/make_fake_outdir.py" "$tmp/run" >/dev/null || { echo "FAIL: make_fake_outdir.py"; exit 1; }
  echo "testing on a fake output directory"
fi


# ---- 1. all kinds ---------------------------------------------------------------------------
kinds="path path_vs_sim inputs states distance"
[ -f "$tmp/run/uncertainty.csv" ] && kinds="$kinds uncertainty"
if out=$("$PY" "$FIG" "$tmp/run" --out "$tmp/figs" 2>&1); then
  expected=()
  for k in $kinds; do expected+=("$tmp/figs/run_$k.png"); done
  if msg=$(check_pngs "${expected[@]}"); then
    pass "all kinds rendered, ${#expected[@]} PNGs non-empty and not blank ($kinds)"
  else
    fail "bad PNGs:"$'\n'"$msg"
  fi
  for k in $kinds; do
    grep -q "run_$k.png" <<<"$out" || fail "figures.py did not print the file it wrote for $k"
  done
else
  fail "figures.py on a valid output directory exited non-zero:"$'\n'"$out"
fi
for fmt in pdf svg; do
  if "$PY" "$FIG" "$tmp/run" --out "$tmp/figs_$fmt" --kinds path,inputs --format "$fmt" >/dev/null 2>&1 \
      && [ -s "$tmp/figs_$fmt/run_path.$fmt" ] && [ -s "$tmp/figs_$fmt/run_inputs.$fmt" ]; then
    pass "--format $fmt"
  else
    fail "--format $fmt did not write non-empty run_path.$fmt and run_inputs.$fmt"
  fi
done
leftover=$(find "$tmp"/figs* -name '.tmp-*' 2>/dev/null)
[ -z "$leftover" ] || fail "temporary files left behind: $leftover"

# ---- 2. missing waypoints.csv -----------------------------------------------------------------
cp -r "$tmp/run" "$tmp/nowp" && rm "$tmp/nowp/waypoints.csv"
out=$("$PY" "$FIG" "$tmp/nowp" --out "$tmp/figs_nowp" 2>&1); rc=$?
if [ $rc -eq 0 ]; then
  fail "missing waypoints.csv: exit status 0"
elif ! grep -q "waypoints.csv" <<<"$out"; then
  fail "missing waypoints.csv: message does not name the file: $out"
elif [ -n "$(ls -A "$tmp/figs_nowp" 2>/dev/null)" ]; then
  fail "missing waypoints.csv: figures were written anyway: $(ls "$tmp/figs_nowp")"
else
  pass "missing waypoints.csv -> exit $rc: $out"
fi

# ---- 3. missing columns -----------------------------------------------------------------------
for spec in inputs.csv:bank_rad waypoints.csv:east_m; do
  file=${spec%%:*}; col=${spec#*:}
  d="$tmp/nocol_${col}"
  cp -r "$tmp/run" "$d"
  "$PY" - "$d/$file" "$col" <<'EOF' || { fail "could not remove $col from $file"; continue; }
import csv, sys
path, col = sys.argv[1], sys.argv[2]
rows = list(csv.reader(open(path, newline="")))
i = rows[0].index(col)
with open(path, "w", newline="") as f:
    csv.writer(f, lineterminator="\n").writerows([r[:i] + r[i + 1:] for r in rows])
EOF
  out=$("$PY" "$FIG" "$d" --out "$tmp/figs_nocol" 2>&1); rc=$?
  if [ $rc -eq 0 ]; then
    fail "$file without $col: exit status 0"
  elif ! grep -q "$file: missing column $col" <<<"$out"; then
    fail "$file without $col: message does not name the column: $out"
  else
    pass "$file without $col -> exit $rc: $out"
  fi
done

# ---- 4. manifest mode -------------------------------------------------------------------------
mroot="$tmp/repo/scenarios/thesis"
mkdir -p "$mroot"
cat >"$mroot/solved.yaml" <<EOF
name: solved
output: $tmp/run
EOF
cat >"$mroot/unsolved.yaml" <<EOF
name: unsolved
output: $tmp/does-not-exist
EOF
cat >"$mroot/manifest.yaml" <<EOF
overflight_radius_m: 5.0
discussion: test discussion text
entries:
  - {id: figA_1a, caption: two kinds, scenario: scenarios/thesis/solved.yaml, kinds: [path, inputs],
     thesis_says: "a test quote", thesis_iterations: 10, thesis_cpu_s: 0.5}
  - {id: figA_1b, caption: one kind, scenario: scenarios/thesis/solved.yaml, kinds: [path_vs_sim],
     thesis_says: "another quote"}
  - {id: tableA_1, scenario: scenarios/thesis/solved.yaml, kinds: [], thesis_says: "table row"}
  - {id: figA_2, scenario: scenarios/thesis/unsolved.yaml, kinds: [path], thesis_says: "not run"}
EOF
if out=$(cd "$tmp" && "$PY" "$FIG" --manifest "$mroot/manifest.yaml" --out "$tmp/mfigs" 2>&1); then
  if msg=$(check_pngs "$tmp/mfigs/figA_1a_path.png" "$tmp/mfigs/figA_1a_inputs.png" "$tmp/mfigs/figA_1b.png"); then
    pass "--manifest: figA_1a_path.png, figA_1a_inputs.png, figA_1b.png"
  else
    fail "--manifest: bad PNGs:"$'\n'"$msg"
  fi
  grep -q "skipped figA_2" <<<"$out" || fail "--manifest: unsolved entry not reported as skipped: $out"
  [ ! -e "$tmp/mfigs/figA_2.png" ] || fail "--manifest: figure written for an unsolved entry"
  [ ! -e "$tmp/mfigs/tableA_1.png" ] || fail "--manifest: figure written for an entry without kinds"
else
  fail "--manifest exited non-zero:"$'\n'"$out"
fi

# ---- 5. thesis_table.py -----------------------------------------------------------------------
if out=$(cd "$tmp" && "$PY" "$TABLE" --manifest "$mroot/manifest.yaml" --out "$tmp/README.md" 2>&1); then
  missing=""
  for id in figA_1a figA_1b tableA_1 figA_2 "test discussion text" "not run"; do
    grep -q "$id" "$tmp/README.md" || missing="$missing [$id]"
  done
  status=$("$PY" -c 'import json,sys; print(json.load(open(sys.argv[1]))["status"])' "$tmp/run/summary.json")
  grep -q "| figA_1a | .*| $status |" "$tmp/README.md" || missing="$missing [figA_1a row with status $status]"
  if [ -z "$missing" ]; then pass "thesis_table.py README has every row"; else fail "README lacks:$missing"; fi
else
  fail "thesis_table.py exited non-zero:"$'\n'"$out"
fi

# ---- 6. zones, vessel, recovery ----------------------------------------------------------------
has_zones=$("$PY" -c 'import json,sys; print(int("zones" in json.load(open(sys.argv[1]))))' \
            "$tmp/run/summary.json")
if [ "$has_zones" = 1 ]; then
  for spec in 'zones:0:radius_m:"big":zones[0].radius_m: not a number' \
              'zones:0:kind:"keep_off":zones[0].kind: expected one of' \
              'vessel:-:-:[1, 2]:vessel: not an object' \
              'recovery:-:north_m:null:recovery.north_m: not a number'; do
    IFS=: read -r section index key value message <<<"$spec"
    d="$tmp/badzone_${section}_${key}"
    cp -r "$tmp/run" "$d"
    "$PY" - "$d/summary.json" "$section" "$index" "$key" "$value" <<'EOF2' || { fail "could not edit $d"; continue; }
import json, sys
path, section, index, key, value = sys.argv[1:]
s = json.load(open(path))
obj = s[section] if index == "-" else s[section][int(index)]
if key == "-":
    s[section] = json.loads(value)
else:
    obj[key] = json.loads(value)
json.dump(s, open(path, "w"))
EOF2
    out=$("$PY" "$FIG" "$d" --out "$tmp/figs_badzone" --kinds path 2>&1); rc=$?
    if [ $rc -ne 2 ]; then
      fail "summary.json with a bad $section $key: exit status $rc, not 2: $out"
    elif ! grep -qF "summary.json: $message" <<<"$out"; then
      fail "summary.json with a bad $section $key: message does not name the key: $out"
    else
      pass "bad $section $key -> exit 2: $out"
    fi
  done
  cp -r "$tmp/run" "$tmp/nozones"
  "$PY" - "$tmp/nozones/summary.json" <<'EOF2'
import json, sys
s = json.load(open(sys.argv[1]))
for key in ("zones", "vessel", "recovery"):
    s.pop(key, None)
json.dump(s, open(sys.argv[1], "w"))
EOF2
  if "$PY" "$FIG" "$tmp/nozones" --out "$tmp/figs_nozones" --kinds path,path_vs_sim >/dev/null 2>&1 \
      && msg=$(check_pngs "$tmp/figs_nozones/nozones_path.png" "$tmp/figs_nozones/nozones_path_vs_sim.png"); then
    pass "without zones, vessel and recovery the path kinds render"
  else
    fail "without zones, vessel and recovery: path kinds not rendered ${msg:-}"
  fi
fi

finish "figure"
