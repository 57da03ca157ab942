#!/usr/bin/env bash
# calibrate_roundtrip.sh LGT SCENARIO: `lgt calibrate` on shards collected from a real run
# of SCENARIO fits a temperature on the grid with the least -ln p(best) of its table,
# writes it into a copy of the shipped checkpoint, and the copy is read back: calibrating
# the copy reports that temperature as its own and fits the same one again; `lgt eval`
# runs it; --out that exists is refused without --overwrite.
set -euo pipefail
lgt="$1"; cfg="$2"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$lgt" collect "$cfg" --end 60 -q -o "$out/data" > /dev/null
"$lgt" calibrate "$out/data" -o "$out/cal.pt" --json "$out/cal.json" -q > "$out/first.txt"
grep -q "<- least -ln p(best)" "$out/first.txt"
t="$(python3 - "$out/cal.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
grid = j["grid"]
assert len(grid) == 271, len(grid)
best = min(grid, key=lambda r: r["nll_best"])
assert abs(best["temperature"] - j["temperature"]) < 1e-9, (best, j["temperature"])
assert 0.3 <= j["temperature"] <= 3.0 and j["manifest"]["samples"] > 0
print("%.2f" % j["temperature"])
PY
)"
grep -q "wrote $out/cal.pt (mode_temperature $t)" "$out/first.txt"
"$lgt" calibrate "$out/data" -m "$out/cal.pt" -o "$out/cal.pt" --overwrite -q > "$out/again.txt"
grep -q "(its temperature $t)" "$out/again.txt"
grep -q "(mode_temperature $t)" "$out/again.txt"
"$lgt" eval "$out/data" -m "$out/cal.pt" -p lgt -q | grep -q "^| lgt "
if "$lgt" calibrate "$out/data" -o "$out/cal.pt" -q 2> "$out/err.txt"; then exit 1; fi
grep -q "exists; give --overwrite" "$out/err.txt"
echo "calibrate roundtrip ok (T = $t)"
