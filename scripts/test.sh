#!/usr/bin/env bash
# The test command: sets up and builds (scripts/setup.sh), then runs the whole CTest suite.
# GPU tests skip with a reason where no CUDA device exists.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
"$here/scripts/setup.sh" "$build"
cd "$build"
ctest --output-on-failure -j "$(nproc)" --timeout 1200
