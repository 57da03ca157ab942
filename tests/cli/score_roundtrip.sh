#!/usr/bin/env bash
# score_roundtrip.sh LGT RUN_DIR: `lgt score` on a run's forecasts.csv + truth.csv must
# reproduce the run's overall minFDE6 / minADE6 / count (to the CSV's 1 mm precision); with
# the run's tracks.csv and network it also reproduces the run's plausibility figures, and
# both metrics.json files carry the plausibility and calibration fields; with the tracks the
# metrics by history are the run's too.
set -euo pipefail
lgt="$1"; run="$2"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
net="$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["manifest"]["net_file"])' "$run/metrics.json")"
"$lgt" score "$run/forecasts.csv" "$run/truth.csv" -o "$out/plain" -q
"$lgt" score "$run/forecasts.csv" "$run/truth.csv" --tracks "$run/tracks.csv" --net "$net" \
  -o "$out/full" -q > "$out/full.txt"
grep -q "^plausibility .*off-road" "$out/full.txt"
grep -q "^  truth " "$out/full.txt"
grep -q "^calibration: ECE" "$out/full.txt"
python3 - "$run/metrics.json" "$out/plain/metrics.json" "$out/full/metrics.json" <<'PY'
import json, sys
run, plain, full = (json.load(open(p)) for p in sys.argv[1:4])
a, b = run["overall"], plain["overall"]
assert a["count"] == b["count"] and a["count"] > 0, (a["count"], b["count"])
for k in ("min_fde6", "min_ade6", "b_min_fde6", "mr6", "min_fde1"):
    assert abs(a[k] - b[k]) < 2e-3, (k, a[k], b[k])
keys = ("count", "accel_share_10hz", "accel_share_2hz", "yaw_share", "off_road_count",
        "off_road_share", "wiggle_count", "wiggle_mean_rad", "wiggle_median_rad")
for doc in (run, plain, full):
    for entry in ("modes", "top_mode", "truth"):
        assert set(keys) <= set(doc["plausibility"][entry]), (entry, doc["plausibility"][entry])
    assert {"ece", "top_ece", "bins", "top_bins"} <= set(doc["calibration"])
assert run["plausibility"]["limits"]["from_t0_position"] is True
assert plain["plausibility"]["limits"]["from_t0_position"] is False
assert plain["plausibility"]["modes"]["off_road_share"] is None  # no --net
assert run["plausibility"]["truth"]["count"] == a["count"]
# The CSVs keep 1 mm: a flag right at a limit may flip, so allow one trajectory in 500.
for entry in ("modes", "top_mode", "truth"):
    r, f = run["plausibility"][entry], full["plausibility"][entry]
    assert r["count"] == f["count"], (entry, r["count"], f["count"])
    for k in ("accel_share_10hz", "accel_share_2hz", "yaw_share", "off_road_share"):
        assert abs(r[k] - f[k]) <= 2e-3, (entry, k, r[k], f[k])
    assert abs(r["wiggle_mean_rad"] - f["wiggle_mean_rad"]) < 1e-3, (entry, r, f)
assert abs(run["calibration"]["ece"] - full["calibration"]["ece"]) < 1e-3
# With the tracks, the same history groups as the run (its first minute has young vehicles);
# without them, none.
assert len(run["by_history"]) >= 2, run["by_history"]
assert set(run["by_history"]) == set(full["by_history"]), (run["by_history"], full["by_history"])
for h, r in run["by_history"].items():
    f = full["by_history"][h]
    assert r["count"] == f["count"], (h, r["count"], f["count"])
    assert abs(r["min_fde6"] - f["min_fde6"]) < 2e-3, (h, r["min_fde6"], f["min_fde6"])
assert plain["by_history"] == {}, plain["by_history"]
p = run["plausibility"]
print("roundtrip ok:", a["count"], "forecasts, minFDE6", round(a["min_fde6"], 3),
      "; acc@0.1s modes %.3f truth %.3f" % (p["modes"]["accel_share_10hz"],
                                             p["truth"]["accel_share_10hz"]))
PY
