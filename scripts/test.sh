#!/usr/bin/env bash
# scripts/test.sh [--full] [CTEST ARGS...]
#   scripts/test.sh          sets up (installs, builds) and runs the test suite with ctest: what
#                            to run after a change (a few minutes on a fresh machine).
#   scripts/test.sh --full   the same, then builds the suite once more under AddressSanitizer +
#                            UndefinedBehaviorSanitizer in build-asan/ and runs it there (without
#                            the figure scripts and the code generator's check: Python, not C++),
#                            and last runs every fuzz target for a short smoke (scripts/fuzz.sh,
#                            from the same build). What CI runs (.ci/run).
# Other arguments go to the first ctest. ICEPLAN_TEST_QUICK=1 (older callers) stops after the
# first suite even with --full. Each phase prints its time.
set -euo pipefail
cd "$(dirname "$0")/.."
full=false
if [ "${1:-}" = --full ]; then
  full=true
  shift
fi
if [ "${ICEPLAN_TEST_QUICK:-0}" = 1 ]; then full=false; fi
jobs="$(nproc)"
# Seconds per fuzz target: a smoke on every submission, not a campaign (scripts/fuzz.sh 600).
fuzz_smoke_s=20

phase_start=$SECONDS
phase_done() {
  echo "test.sh: $1 took $((SECONDS - phase_start)) s" >&2
  phase_start=$SECONDS
}

scripts/setup.sh
phase_done "setup and build"
(cd build && ctest --output-on-failure -j "$jobs" "$@")
phase_done "test suite"
if ! "$full"; then exit 0; fi

# One sanitized build serves the suite and the fuzz targets (ICEPLAN_FUZZ: clang, ASan and UBSan,
# any report fatal; a CLI child's report ends it with exit 1, which fails its test): on CI's
# fresh two cores a second library build would not fit the time. -O1 with line tables keeps
# it quick to build and run; assertions stay on (no NDEBUG).
scripts/setup.sh --fuzz
if [ ! -f build-asan/CMakeCache.txt ]; then
  launcher=()
  if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  cmake -S . -B build-asan "${launcher[@]}" -DCMAKE_CXX_COMPILER=clang++ -DICEPLAN_FUZZ=ON \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
    >&2
fi
cmake --build build-asan -j "$jobs" >&2
phase_done "sanitizer build"
(cd build-asan &&
  ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1" UBSAN_OPTIONS="print_stacktrace=1" \
    ctest --output-on-failure -j "$jobs" -E '^figures_from|^codegen_up_to_date$')
phase_done "sanitizer test suite"

ICEPLAN_FUZZ_BUILD_DIR=build-asan scripts/fuzz.sh "$fuzz_smoke_s"
phase_done "fuzz smoke"
