#!/usr/bin/env bash
# Sets up (installs, builds) and solves one scenario end to end:
#   scripts/run.sh scenarios/thesis/b09_uncertainty_1target.yaml [iceplan solve options...]
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -lt 1 ]; then
  echo "usage: scripts/run.sh SCENARIO.yaml [--out DIR] [--set key=value ...] [--quiet]" >&2
  exit 2
fi
scripts/setup.sh
exec build/iceplan solve "$@"
