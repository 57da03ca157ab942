#!/usr/bin/env bash
# The test command: builds (if needed) and runs every test through CTest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${LGT_BUILD_DIR:-$root/build}"
"$root/scripts/build.sh"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
cd "$build"
ctest --output-on-failure -j "${LGT_TEST_JOBS:-2}" --timeout 900 "$@"
