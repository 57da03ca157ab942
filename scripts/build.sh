#!/usr/bin/env bash
# Configures and builds lgt into build/ (Release with debug info, Ninja, -j2).
# LGT_WERROR=ON (CI) makes every compiler warning an error.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${LGT_BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLGT_WERROR="${LGT_WERROR:-OFF}" >/dev/null
cmake --build "$build" -j "${LGT_JOBS:-2}"
