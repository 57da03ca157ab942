#!/usr/bin/env bash
# score_roundtrip.sh LGT RUN_DIR: `lgt score` on a run's forecasts.csv + truth.csv must
# reproduce the run's overall minFDE6 / minADE6 / count (to the CSV's 1 mm precision).
set -euo pipefail
lgt="$1"; run="$2"
out="$(mktemp -d)"
"$lgt" score "$run/forecasts.csv" "$run/truth.csv" -o "$out" -q
python3 - "$run/metrics.json" "$out/metrics.json" <<'PY'
import json, sys
a = json.load(open(sys.argv[1]))["overall"]; b = json.load(open(sys.argv[2]))["overall"]
assert a["count"] == b["count"] and a["count"] > 0, (a["count"], b["count"])
for k in ("min_fde6", "min_ade6", "b_min_fde6", "mr6", "min_fde1"):
    assert abs(a[k] - b[k]) < 2e-3, (k, a[k], b[k])
print("roundtrip ok:", a["count"], "forecasts, minFDE6", round(a["min_fde6"], 3))
PY
rm -rf "$out"
