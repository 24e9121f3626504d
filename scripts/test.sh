#!/usr/bin/env bash
# Sets up (installs, builds) and runs the whole test suite with ctest; then builds the suite once
# more under AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/ and runs it there
# (without the figure tests and the code generator's check: Python, not C++), and last runs
# every fuzz target for a short smoke (scripts/fuzz.sh). Arguments go to the first ctest.
# ICEPLAN_TEST_QUICK=1 runs the first suite only.
set -euo pipefail
cd "$(dirname "$0")/.."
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
if [ "${ICEPLAN_TEST_QUICK:-0}" = 1 ]; then exit 0; fi

# -O1 keeps the sanitized suite fast enough; assertions stay on (no NDEBUG); any report of
# either sanitizer fails the test that triggered it (a CLI child's report ends it with exit 1).
if [ ! -f build-asan/CMakeCache.txt ]; then
  launcher=()
  if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  cmake -S . -B build-asan "${launcher[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >&2
fi
cmake --build build-asan -j "$jobs" >&2
phase_done "sanitizer build"
(cd build-asan &&
  ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1" UBSAN_OPTIONS="print_stacktrace=1" \
    ctest --output-on-failure -j "$jobs" -E 'figures|codegen_up_to_date')
phase_done "sanitizer test suite"

scripts/fuzz.sh "$fuzz_smoke_s"
phase_done "fuzz smoke"
