#!/usr/bin/env bash
# scripts/fuzz.sh [SECONDS]: builds the libFuzzer targets of tests/fuzz/ with clang (ASan and
# UBSan on) into build-fuzz/ and runs each for SECONDS (default 30), starting from its committed
# seed corpus (tests/fuzz/corpus/TARGET/; what it finds is kept in BUILD/corpus/TARGET/).
# Prints each target's final stats; exits 1 when any target crashed, leaked or timed out, with
# the input that did it in BUILD/crashes/TARGET/ and the log in BUILD/logs/.
# ICEPLAN_FUZZ_BUILD_DIR=DIR uses another build directory configured with ICEPLAN_FUZZ=ON
# (scripts/test.sh's build-asan/, which also builds the test suite).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
build="${ICEPLAN_FUZZ_BUILD_DIR:-build-fuzz}"
targets=(scenario_fuzz sweep_fuzz plan_directory_fuzz cli_fuzz)
# An input that takes longer than this is a hang, as far as a user waiting for exit 2 is concerned.
per_input_timeout_s=10

scripts/setup.sh --fuzz
if [ ! -f "$build/CMakeCache.txt" ]; then
  launcher=()
  if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  # -O1 and line tables only: a quicker build (CI builds from scratch) that still names the
  # lines of a crash; assertions stay on.
  cmake -S . -B "$build" "${launcher[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DCMAKE_CXX_COMPILER=clang++ \
    -DICEPLAN_FUZZ=ON -DICEPLAN_BUILD_TESTS=OFF >&2
fi
cmake --build "$build" -j "$(nproc)" --target "${targets[@]}" >&2

failed=()
for target in "${targets[@]}"; do
  mkdir -p "$build/corpus/$target" "$build/crashes/$target" "$build/logs"
  log="$build/logs/$target.log"
  echo "fuzz: $target for ${seconds} s" >&2
  if ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}" "$build/fuzz/$target" \
    -max_total_time="$seconds" -timeout="$per_input_timeout_s" -print_final_stats=1 \
    -artifact_prefix="$build/crashes/$target/" \
    "$build/corpus/$target" "tests/fuzz/corpus/$target" >"$log" 2>&1; then
    status=ok
  else
    status=FAILED
    failed+=("$target")
  fi
  done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -1 || true)
  echo "fuzz: $target $status: ${done_line:-no DONE line}" >&2
  grep -E '^stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)' \
    "$log" | sed "s/^/fuzz: $target   /" >&2 || true
  if [ "$status" = FAILED ]; then
    grep -E 'ERROR|SUMMARY|terminate called|what\(\)|Test unit written' "$log" | head -20 >&2 || true
  fi
done
if ((${#failed[@]})); then
  echo "fuzz: FAILED: ${failed[*]} (inputs in $build/crashes/, logs in $build/logs/)" >&2
  exit 1
fi
echo "fuzz: every target ran ${seconds} s without a crash" >&2
