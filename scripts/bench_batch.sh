#!/usr/bin/env bash
# Throughput of `iceplan batch` at different --jobs on one sweep, and the overhead of a run
# beyond its solve (process start, scenario load, NLP build, RK4 scoring, writing files).
#
#   scripts/bench_batch.sh [SWEEP] [--jobs "1 2"] [--repeat N] [--out DIR]
#
# SWEEP defaults to scenarios/sweeps/bench_24.sweep.yaml (24 runs). Each jobs value is run
# --repeat times (default 1); wall and batch overhead are medians over the repeats, the per-run
# means are of the last repeat. ICEPLAN=path overrides the binary (default build/iceplan).
# Prints the machine's CPUs and load, then one table row per jobs value:
#   runs, jobs, wall s, runs/s, speedup (against the first jobs value),
#   mean run ms (start to exit of a child), mean solve ms (Ipopt, summary.json wall_time_s),
#   mean overhead ms (run minus solve), batch overhead s (wall minus the runs' time / jobs).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cli="${ICEPLAN:-$root/build/iceplan}"
sweep="$root/scenarios/sweeps/bench_24.sweep.yaml"
jobs_list="1 2"
repeat=1
out="$root/out/bench_batch"
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs_list="$2"; shift 2 ;;
    --repeat) repeat="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) sweep="$1"; shift ;;
  esac
done
[ -x "$cli" ] || { echo "bench_batch.sh: no iceplan binary at $cli (build first)" >&2; exit 2; }
mkdir -p "$out"

now() { date +%s.%N; }
calc() { awk "BEGIN { printf \"%.6f\", $1 }"; }

# Mean of a column of summary.csv (by header name).
column_mean() {
  awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next }
                        c && $c != "" { s += $c; n++ } END { if (n) printf "%.1f", s / n; else print "-" }' "$1"
}
column_sum() {
  awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next }
                        c && $c != "" { s += $c } END { printf "%.3f", s / 1000 }' "$1"
}
median() { tr ' ' '\n' | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

# What the numbers depend on: the machine and how busy it was.
echo "# $(basename "$sweep"), $(nproc) CPUs available, load average $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-5s %-5s %-8s %-7s %-8s %-12s %-13s %-16s %-18s\n' runs jobs wall_s runs/s speedup \
  mean_run_ms mean_solve_ms mean_overhead_ms batch_overhead_s
base_wall=""
for jobs in $jobs_list; do
  walls=""
  overheads=""
  dir="$out/jobs$jobs"
  csv="$dir/summary.csv"
  for r in $(seq 1 "$repeat"); do
    start=$(now)
    status=0
    "$cli" batch "$sweep" --jobs "$jobs" --out "$dir" >/dev/null 2>"$out/jobs$jobs.log" || status=$?
    end=$(now)
    if [ "$status" -ne 0 ]; then
      echo "bench_batch.sh: iceplan batch --jobs $jobs exited $status (see $out/jobs$jobs.log)" >&2
    fi
    [ -f "$csv" ] || { echo "bench_batch.sh: no $csv (see $out/jobs$jobs.log)" >&2; exit 2; }
    wall_r=$(calc "$end - $start")
    walls="$walls $wall_r"
    overheads="$overheads $(calc "$wall_r - $(column_sum "$csv" run_wall_ms) / $jobs")"
  done
  wall=$(echo $walls | median)
  runs=$(($(wc -l <"$csv") - 1))
  [ -n "$base_wall" ] || base_wall="$wall"
  # Medians over the repeats; the per-run means are of the last repeat.
  printf '%-5s %-5s %-8.2f %-7.2f %-8.2f %-12s %-13s %-16s %-18.2f\n' "$runs" "$jobs" "$wall" \
    "$(calc "$runs / $wall")" "$(calc "$base_wall / $wall")" \
    "$(column_mean "$csv" run_wall_ms)" "$(column_mean "$csv" solve_wall_ms)" \
    "$(column_mean "$csv" overhead_ms)" "$(echo $overheads | median)"
done
