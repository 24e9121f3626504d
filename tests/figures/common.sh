# Sourced by the figure-script tests: paths, a scratch directory removed on exit, failure
# counting and the PNG check. Defines here, repo, PY, FIG, TABLE, tmp, fail, pass, check_pngs
# and finish (prints the verdict and exits 1 on any failure).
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

# finish WHAT: "all WHAT checks passed", or the count of failures and exit 1.
finish() {
  if [ $failures -ne 0 ]; then
    echo "$failures check(s) FAILED"
    exit 1
  fi
  echo "all $1 checks passed"
}
