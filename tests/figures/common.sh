# Sourced by the figure-script tests: paths, a scratch directory removed on exit, failure
# counting and the PNG check. Defines here, repo, PY, FIG, TABLE, tmp, fail, pass, check_pngs,
# check_team_keys_written and finish (prints the verdict and exits 1 on any failure).
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
PY=${ICEPLAN_PYTHON:-/usr/bin/python3}
FIG="$repo/scripts/figures.py"
TABLE="$repo/scripts/thesis_table.py"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/iceplan-figtest.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok:   $*"; }

# Non-empty and more than one colour; prints one line per bad file.
check_pngs() { "$PY" "$here/check_pngs.py" "$@"; }

# check_team_keys_written TEAM_SUMMARY OBJECTS: every key that figures.py's OBJECTS (a list of
# key classes, TEAM_OBJECTS or TEAM_MPC_OBJECTS) reads is in the team_summary.json iceplan wrote.
check_team_keys_written() {
  local out
  if out=$("$PY" - "$repo/scripts" "$1" "$2" "$repo/tests/output" <<'EOF' 2>&1
import json, sys
sys.path.insert(0, sys.argv[1])
sys.path.insert(0, sys.argv[4])
import figures
from check_summary_keys import key_paths  # one reading of a JSON file's key paths

written = key_paths(json.load(open(sys.argv[2])))
missing = [f"{obj.__name__}.{k} ({obj.PATH or 'top level'}: {v!r})"
           for obj in getattr(figures, sys.argv[3])
           for k, v in vars(obj).items() if k.isupper() and k != "PATH" and (obj.PATH, v) not in written]
print("not written: " + ", ".join(missing) if missing else "all written")
sys.exit(1 if missing else 0)
EOF
  ); then
    pass "team_summary.json keys read by figures.py: $out"
  else
    fail "team_summary.json keys read by figures.py: $out"
  fi
}

# finish WHAT: "all WHAT checks passed", or the count of failures and exit 1.
finish() {
  if [ $failures -ne 0 ]; then
    echo "$failures check(s) FAILED"
    exit 1
  fi
  echo "all $1 checks passed"
}
