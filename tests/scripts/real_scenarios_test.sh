#!/usr/bin/env bash
# real_scenarios_test.sh LGT BUILDER: scripts/real_scenarios.sh builds rw_rilsa1 (the
# smallest real network) into a temporary folder, a rerun skips it, `lgt collect` on the
# built sumocfg writes a shard with samples, and scripts/path_coverage.py reads that shard.  Exits 77 (CTest SKIP_RETURN_CODE) when
# sumo-tools is not installed: the builder cannot be tested then, which must not pass.
set -euo pipefail
lgt="$1"; builder="$2"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
net="$SUMO_HOME/tools/sumolib/scenario/scenarios/RealWorld/RiLSA_example1/rilsa1.net.xml"
if [[ ! -f $net ]]; then
    echo "SKIP: sumo-tools not installed ($net not found; apt-get install sumo-tools)"
    exit 77
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

rc=0; "$builder" "$tmp/scen" rilsa1 2> "$tmp/build.log" || rc=$?
[[ $rc -eq 0 ]] || { cat "$tmp/build.log"; fail "builder exited $rc"; }
cfg="$tmp/scen/rw_rilsa1/rw_rilsa1.sumocfg"
[[ -f $cfg ]] || fail "$cfg not written"
"$builder" "$tmp/scen" rw_rilsa1 2> "$tmp/rebuild.log"
grep -q "exists, skipped" "$tmp/rebuild.log" || { cat "$tmp/rebuild.log"; fail "rerun did not skip"; }

rc=0; "$lgt" collect "$cfg" --end 60 -o "$tmp/data" -q > "$tmp/collect.out" 2> "$tmp/collect.err" || rc=$?
[[ $rc -eq 0 ]] || { cat "$tmp/collect.out" "$tmp/collect.err"; fail "lgt collect exited $rc"; }
shard="$tmp/data/train/rw_rilsa1-s1-x1.lgtds"
[[ -s $shard ]] || { ls -R "$tmp/data"; fail "no shard $shard"; }
n="$(sed -n 's/.*rw_rilsa1-s1-x1\.lgtds: \([0-9]*\) samples.*/\1/p' "$tmp/collect.err")"
[[ ${n:-0} -gt 0 ]] || { cat "$tmp/collect.err"; fail "shard has no samples"; }
# scripts/path_coverage.py reads the shard this build writes (it once refused any version
# but 3): one row for the shard, every sample counted, at least one path per sample.
cover="$(dirname "$builder")/path_coverage.py"
row="$(python3 "$cover" --every 1 "$shard" | tail -n 1)" || fail "path_coverage.py failed"
[[ $row == "$shard | $n | "* ]] || fail "path_coverage.py: expected '$shard | $n | ...', got '$row'"
paths="$(echo "$row" | cut -d'|' -f3 | tr -d ' ')"
awk -v p="$paths" 'BEGIN { exit !(p >= 1) }' || fail "path_coverage.py: $paths paths per sample"
echo "real scenarios ok: rw_rilsa1 built, rerun skipped, $n samples in 60 s, path coverage read"
