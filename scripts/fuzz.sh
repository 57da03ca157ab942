#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang, ASan + UBSan) and runs each for a fixed time
# on a corpus seeded from the bundled files.
#
#   scripts/fuzz.sh [--seconds N] [--seed S] [--build-only] [TARGET ...]
#
# TARGET: net_xml av2_json sumocfg manifest events score_csv shard checkpoint (default: all).
# N: seconds per target (default 60; CI runs 30). S: libFuzzer's random seed (default 0 =
# a new one each run; CI fixes it so that a run can be repeated). The corpus grows in
# $LGT_FUZZ_DIR/corpus/TARGET (default build-fuzz/, the build scripts/sanitize.sh shares);
# inputs that crash, leak, hang or exhaust memory land in $LGT_FUZZ_DIR/crashes/TARGET/.
# Prints one line per target (executions, corpus size, crashes) and exits 1 if any target
# found a crash.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${LGT_FUZZ_DIR:-$root/build-fuzz}"
seconds=60
fuzz_seed=0
build_only=0
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --seed) fuzz_seed="$2"; shift 2 ;;
    --build-only) build_only=1; shift ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
all=(net_xml av2_json sumocfg manifest events score_csv shard checkpoint)
[ ${#targets[@]} -eq 0 ] && targets=("${all[@]}")
for t in "${targets[@]}"; do
  [[ " ${all[*]} " == *" $t "* ]] || { echo "fuzz.sh: unknown target $t (one of: ${all[*]})" >&2; exit 2; }
done

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DLGT_FUZZ=ON \
  -DLGT_BUILD_TESTS=ON -DLGT_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j "${LGT_JOBS:-2}" --target $(printf 'fuzz_%s ' "${targets[@]}")
[ "$build_only" = 1 ] && exit 0

export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
# libsumo and LibTorch are not instrumented; their one-time allocations at start-up are
# not leaks of the reader under test.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/fuzz/lsan.supp:print_suppressions=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export LGT_FUZZ_TMP="${LGT_FUZZ_TMP:-$(mktemp -d /dev/shm/lgt-fuzz.XXXXXX)}"
trap 'rm -rf "$LGT_FUZZ_TMP"' EXIT

seed() {  # seed TARGET FILE...: copies the bundled files into the target's corpus
  local dir="$build/corpus/$1"; shift
  mkdir -p "$dir"
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$dir/seed-$(basename "$(dirname "$f")")-$(basename "$f")"; done
  return 0
}
seed_all() {
  # Inputs that once crashed a target (each also has a unit test) stay in its corpus.
  local r
  for r in "$root"/fuzz/regressions/*/; do seed "$(basename "$r")" "$r"*; done
  seed net_xml "$root"/scenarios/*/*.net.xml "$root"/tests/maps/data/*.net.xml \
    "$root"/tests/scenarios/data/osm_small/*.net.xml
  seed sumocfg "$root"/scenarios/*/*.sumocfg "$root"/tests/cli/data/*.sumocfg
  seed manifest "$root"/scenarios/suites/*.json "$root"/tests/scenarios/data/*.json
  seed events "$root"/scenarios/*/events.json
  local fx="$root/tests/render/data/run_fixture" sc="$build/corpus/score_csv"
  mkdir -p "$sc"
  { cat "$fx/forecasts.csv"; printf -- '----\n'; cat "$fx/truth.csv"; } >"$sc/seed-run_fixture"
  { cat "$fx/forecasts.csv"; printf -- '----\n'; cat "$fx/truth.csv"; printf -- '----\n'
    cat "$fx/tracks.csv"; } >"$sc/seed-run_fixture-tracks"
  for f in "$root"/tests/cli/data/score_*_forecasts.csv; do
    { cat "$f"; printf -- '----\n'; cat "$root/tests/cli/data/score_truth.csv"; } >"$sc/seed-$(basename "$f")"
  done
  # An AV2 map, a shard and a checkpoint come from lgt itself (the normal build).
  local lgt="${LGT:-$root/build/cli/lgt}" gen="$build/seed-gen"
  if [ -x "$lgt" ]; then
    mkdir -p "$gen"
    [ -f "$gen/map.json" ] || "$lgt" map "$root/scenarios/ci_small/ci_small.net.xml" \
      -o "$gen/map.json" >/dev/null 2>&1 || true
    seed av2_json "$gen/map.json"
    if [ ! -d "$gen/shards" ]; then
      "$lgt" collect "$root/scenarios/ci_small/ci_small.sumocfg" --end 18 --period 5 \
        --seeds 1 -o "$gen/shards" -q >/dev/null 2>&1 || true
    fi
    seed shard "$gen"/shards/*/*.lgtds
    # A small checkpoint (D = 8) besides the shipped one: the mutations reach the model
    # options and tensor records many times faster than in a 1.8 MB file.
    if [ ! -f "$gen/tiny.pt" ] && compgen -G "$gen/shards/train/*.lgtds" >/dev/null; then
      "$lgt" train --train "$gen/shards/train" --val "$gen/shards/train" -o "$gen/tiny.pt" \
        --epochs 1 --d-model 8 --heads 2 --lgt-layers 1 >/dev/null 2>&1 || true
    fi
    seed checkpoint "$gen/tiny.pt"
  fi
  seed checkpoint "$root/predictor/models/lgt_default.pt"
}
seed_all

status=0
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t" crashes="$build/crashes/$t"
  mkdir -p "$corpus" "$crashes"
  log="$build/fuzz-$t.log"
  # -timeout: an input that takes 20 s is a hang; -rss_limit_mb: a reader must not need
  # more than 2 GB for any input (memory exhaustion is a finding too).
  max_len=262144
  case "$t" in shard|checkpoint) max_len=4194304 ;; esac  # the seeds are 1-2 MB
  set +e
  "$build/fuzz/fuzz_$t" "$corpus" -max_total_time="$seconds" -seed="$fuzz_seed" -timeout=20 -rss_limit_mb=2048 \
    -max_len="$max_len" -artifact_prefix="$crashes/" -print_final_stats=1 >"$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  found=$(find "$crashes" -type f | wc -l)
  printf 'fuzz %-10s %8s executions in %ss, corpus %5d inputs, %d crash file(s), exit %d\n' \
    "$t" "${execs:-0}" "$seconds" "$(find "$corpus" -type f | wc -l)" "$found" "$rc"
  if [ "$rc" -ne 0 ] || [ "$found" -gt 0 ]; then
    status=1
    echo "fuzz $t: see $log and $crashes/" >&2
    grep -m3 -E 'ERROR|lgt fuzz:|runtime error' "$log" >&2 || true
  fi
done
exit $status
