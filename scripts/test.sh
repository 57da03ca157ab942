#!/usr/bin/env bash
# The test command: builds (if needed) and runs every test through CTest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${LGT_BUILD_DIR:-$root/build}"
"$root/scripts/build.sh"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
# Without a policy every test program would exec itself once more to set it
# (core/omp_policy.h), which doubled the suite's time; the tests of that step unset it.
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-PASSIVE}"
cd "$build"
ctest --output-on-failure -j "${LGT_TEST_JOBS:-2}" --timeout 900 "$@"
