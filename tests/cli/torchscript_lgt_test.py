#!/usr/bin/env python3
"""torchscript_lgt_test.py LGT SCENARIOS_DIR OUT: the shipped LGT exported as a TorchScript
module (scripts/export_lgt.py) forecasts as the built-in -p lgt does (Debian's
python3-torch; exit 77 = skipped without it).

1. The export of the shipped weights, run with -p torchscript:lgt.pt on ci_small, gives
   -p lgt's metrics and forecasts.csv: the module repeats the network op for op in the same
   LibTorch, so the trajectories are the same floats; only the probabilities pass through
   another softmax (lgt's, in float64, of the module's log-probability scores), which
   renormalises -p lgt's float32 ones. Hence the tolerances: metrics to 1e-6 relative (the
   renormalisation moves a probability by ~1e-7; one forecast graded otherwise moves MR6 by
   1 / count ~ 1e-3, minFDE6 by ~1e-4 or more), forecast points to 1e-3 m (one unit of
   forecasts.csv's last digit), probabilities to 1e-6 (likewise).
2. A file that is not an lgt checkpoint, a truncated one and one with another decoder:
   exit 2 with one error line that says what is wrong.
"""
import csv
import json
import os
import shutil
import struct
import subprocess
import sys

try:
    import torch  # noqa: F401 (only whether it is there)
except ImportError:
    print("skipped: python3-torch is not installed")
    sys.exit(77)

lgt, scenarios, out = sys.argv[1:4]
cfg = os.path.join(scenarios, "ci_small", "ci_small.sumocfg")
root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
export = os.path.join(root, "scripts", "export_lgt.py")
shipped = os.path.join(root, "predictor", "models", "lgt_default.pt")
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)

METRICS = ["min_fde6", "min_ade6", "mr6", "min_fde1", "min_ade1", "mr1", "b_min_fde6"]
METRIC_RTOL = 1e-6
POINT_TOL_M = 1e-3 + 1e-9
PROB_TOL = 1e-6 + 1e-9


def run_export(*args):
    return subprocess.run([sys.executable, export, *args], capture_output=True, text=True,
                          timeout=300)


def run(predictor, name, *extra):
    folder = os.path.join(out, name)
    p = subprocess.run([lgt, "run", cfg, "-p", predictor, *extra, "--end", "120", "-j", "1",
                        "-q", "--save-forecasts", "-o", folder], capture_output=True,
                       text=True, timeout=300)
    assert p.returncode == 0, (predictor, p.returncode, p.stderr[-2000:])
    with open(os.path.join(folder, "metrics.json")) as f:
        return folder, json.load(f)


# 1. The shipped weights, exported (the default checkpoint), against -p lgt.
module = os.path.join(out, "lgt.pt")
p = run_export(module)
assert p.returncode == 0 and os.path.isfile(module), (p.returncode, p.stderr[-2000:])
assert p.stderr == "", p.stderr  # the shipped options match the plugin's scenes: no warning
a_dir, a = run("lgt", "lgt", "-m", shipped)  # the file the export read
b_dir, b = run("torchscript:" + module, "ts")
assert b["manifest"]["predictor"] == "torchscript", b["manifest"]["predictor"]


def compare(group, x, y):
    assert x["count"] == y["count"] > 0, (group, x["count"], y["count"])
    worst = 0.0
    for k in METRICS:
        diff = abs(x[k] - y[k])
        assert diff <= METRIC_RTOL * max(abs(x[k]), 1e-3), (group, k, x[k], y[k])
        worst = max(worst, diff / max(abs(x[k]), 1e-3))
    return worst


worst = compare("overall", a["overall"], b["overall"])
for section in ("by_class", "by_maneuver"):
    assert set(a[section]) == set(b[section]), (section, sorted(a[section]), sorted(b[section]))
    for group in a[section]:
        worst = max(worst, compare(group, a[section][group], b[section][group]))
print("ok: -p torchscript:lgt.pt = -p lgt on %d forecasts (minFDE6 %.6f vs %.6f, largest "
      "relative metric difference %.1e)" % (a["overall"]["count"], a["overall"]["min_fde6"],
                                            b["overall"]["min_fde6"], worst))


def rows(folder):
    with open(os.path.join(folder, "forecasts.csv")) as f:
        return list(csv.reader(f))


ra, rb = rows(a_dir), rows(b_dir)
assert ra[0] == rb[0] and len(ra) == len(rb) > 1, (len(ra), len(rb))
point, prob = 0.0, 0.0
for x, y in zip(ra[1:], rb[1:]):
    assert x[:2] == y[:2], (x[:2], y[:2])  # the same forecast, its modes in the same order
    prob = max(prob, abs(float(x[2]) - float(y[2])))
    point = max(point, max(abs(float(u) - float(v)) for u, v in zip(x[3:], y[3:])))
    assert prob <= PROB_TOL and point <= POINT_TOL_M, (x[:3], y[:3], prob, point)
print("ok: forecasts.csv row by row (%d modes): points within %.3g m, probabilities within "
      "%.1e" % (len(ra) - 1, point, prob))


# 2. Bad input: one error line, exit 2.
def refused(path, expect):
    p = run_export(path, os.path.join(out, "bad.pt"))
    assert p.returncode == 2, (path, p.returncode, p.stderr[-2000:])
    assert len(p.stderr.strip().splitlines()) == 1 and expect in p.stderr, p.stderr
    assert not os.path.exists(os.path.join(out, "bad.pt"))


def fnv1a(data):
    h = 1469598103934665603
    for byte in data:
        h = ((h ^ byte) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


with open(os.path.join(out, "text.pt"), "w") as f:
    f.write("not a checkpoint\n")
refused(os.path.join(out, "text.pt"), "not an lgt checkpoint (bad magic)")
with open(shipped, "rb") as f:
    data = f.read()
with open(os.path.join(out, "truncated.pt"), "wb") as f:
    f.write(data[:len(data) // 2])
refused(os.path.join(out, "truncated.pt"), "truncated")
# The shipped file with "decoder": "kinematic" in its header (and a fresh checksum).
(n,) = struct.unpack_from("<Q", data, 12)
header = json.loads(data[20:20 + n])
header["model_options"]["decoder"] = "kinematic"
head = json.dumps(header).encode()
body = data[:12] + struct.pack("<Q", len(head)) + head + data[20 + n:-8]
with open(os.path.join(out, "kinematic.pt"), "wb") as f:
    f.write(body + struct.pack("<Q", fnv1a(body)))
refused(os.path.join(out, "kinematic.pt"), "decoder 'kinematic': only the lane decoder")
print("ok: a text file, a truncated and a kinematic-decoder checkpoint: exit 2, one line")
print("torchscript lgt ok")
