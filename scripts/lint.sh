#!/usr/bin/env bash
# The code checks CI runs (after scripts/test.sh has built build/):
#   1. clang-format --dry-run -Werror on every C++ file in git (.clang-format);
#   2. clang-tidy with the repository's .clang-tidy, every warning an error, on every
#      source file of the libraries and the CLI (the two that include LibTorch,
#      predictor/torch/lgt_model.cpp and lgt_runtime.cpp, take 1-2 min each: they go first).
#
#   scripts/lint.sh [--format-only] [FILE ...]   (files: check only these)
# Exits 1 on a finding, printing each one.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${LGT_BUILD_DIR:-$root/build}"
cd "$root"
format_only=0
files=()
for a in "$@"; do
  case "$a" in
    --format-only) format_only=1 ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "lint.sh: unknown option $a (see --help)" >&2; exit 2 ;;
    *) files+=("$a") ;;
  esac
done
if [ ${#files[@]} -eq 0 ]; then
  mapfile -t files < <(git ls-files '*.cpp' '*.h')
fi

status=0
if ! clang-format --dry-run -Werror "${files[@]}"; then
  echo "lint: clang-format: the files above are not formatted (clang-format -i FILE)" >&2
  status=1
fi
[ "$format_only" = 1 ] && exit $status

[ -f "$build/compile_commands.json" ] || { echo "lint: no $build/compile_commands.json: run scripts/build.sh first" >&2; exit 2; }
tidy=()
for f in "${files[@]}"; do
  case "$f" in
    core/src/*.cpp|maps/src/*.cpp|sim/src/*.cpp|render/src/*.cpp|render/loop/src/*.cpp|\
    scenarios/src/*.cpp|predictor/src/*.cpp|predictor/torch/*.cpp|cli/src/*.cpp) ;;
    *) continue ;;
  esac
  case "$f" in
    predictor/torch/lgt_model.cpp|predictor/torch/lgt_runtime.cpp) tidy=("$f" "${tidy[@]}") ;;
    *) tidy+=("$f") ;;
  esac
done
if [ ${#tidy[@]} -eq 0 ]; then
  # Only files clang-tidy does not check (tests, headers): without one, it prints its usage.
  [ $status = 0 ] && echo "lint: clang-format clean (${#files[@]} files), no file for clang-tidy"
  exit $status
fi
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
# Two at a time; --quiet drops the "N warnings generated" (system headers) lines.
if ! printf '%s\n' "${tidy[@]}" | xargs -P "${LGT_JOBS:-2}" -n 1 \
    clang-tidy -p "$build" --quiet --warnings-as-errors='*' >"$log" 2>/dev/null; then
  grep -E "(warning|error):" "$log" | sort -u >&2 || cat "$log" >&2
  echo "lint: clang-tidy found the problems above (in ${#tidy[@]} files)" >&2
  status=1
else
  echo "lint: clang-format clean (${#files[@]} files), clang-tidy clean (${#tidy[@]} files)"
fi
exit $status
