#!/usr/bin/env bash
# Installs what iceplan needs from Debian's packages (only the missing ones), then configures
# and builds into build/ (CLI at build/iceplan). Idempotent; safe to run before every command.
# `scripts/setup.sh --fuzz` installs clang and libFuzzer as well and builds nothing
# (scripts/fuzz.sh builds its own build-fuzz/).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config
  coinor-libipopt-dev libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  libgtest-dev libgeographiclib-dev
  python3 python3-sympy python3-numpy python3-pandas python3-matplotlib python3-yaml
)
fuzz=false
if [ "${1:-}" = --fuzz ]; then
  fuzz=true
  packages+=(clang libfuzzer-14-dev libclang-rt-14-dev)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q >&2
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends \
    "${missing[@]}" >&2
fi

if "$fuzz"; then exit 0; fi

build_type="${ICEPLAN_BUILD_TYPE:-Release}"
if [ ! -f build/CMakeCache.txt ]; then
  launcher=()
  # ccache, where a developer installed it, makes rebuilds cheap; CI's fresh machine has none.
  if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  cmake -S . -B build -DCMAKE_BUILD_TYPE="$build_type" "${launcher[@]}" >&2
fi
cmake --build build -j "$(nproc)" >&2
