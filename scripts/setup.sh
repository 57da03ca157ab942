#!/usr/bin/env bash
# One command from a fresh Debian 12 machine: install packages, build, run the bundled
# default scenario end to end (lgt run). Results land in ./lgt-results/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
"${LGT_BUILD_DIR:-$root/build}/cli/lgt" run
