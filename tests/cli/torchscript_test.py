#!/usr/bin/env python3
"""torchscript_test.py LGT SUMOCFG OUT: `lgt run -p torchscript:FILE` with modules
exported here from Python (Debian's python3-torch; exit 77 = skipped without it).

1. A scripted constant-velocity module reproduces the built-in cv baseline's metrics (to
   float32 rounding).
2. `lgt eval -p torchscript:FILE` grades it on shards like the built-in cv; its
   `--samples-csv` has a row per predictor and sample whose means are the metrics.
3. A traced three-mode module (0.8x, 1x, 1.2x the speed) is graded with its modes: its
   minFDE6 is at most cv's (one of its modes is cv's), its minFDE1 is cv's (the 1x mode has
   the highest score).
4. Contract violations are one error line and exit 2: the wrong output shape (naming the
   tensor and the expected shape), non-finite values, a file that is no module.
5. A suite manifest takes "torchscript:FILE" (relative to the manifest): the runs and the
   summary name it ts_<stem>, its metrics are cv's, and --resume keeps its runs.
"""
import json
import os
import shutil
import subprocess
import sys
import warnings

try:
    import torch
except ImportError:
    print("skipped: python3-torch is not installed")
    sys.exit(77)
from typing import Dict, Tuple

warnings.filterwarnings("ignore", category=torch.jit.TracerWarning)

lgt, cfg, out = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)


class ConstantVelocity(torch.nn.Module):
    def forward(self, batch: Dict[str, torch.Tensor]) -> Tuple[torch.Tensor, torch.Tensor]:
        agents = batch["agents"]
        v = agents[:, 0, -1, 6:8]
        t = torch.arange(1, 61, dtype=agents.dtype) * 0.1
        return v[:, None, None, :] * t[None, None, :, None], torch.zeros(agents.shape[0], 1)


class ThreeSpeeds(torch.nn.Module):
    def forward(self, batch: Dict[str, torch.Tensor]) -> Tuple[torch.Tensor, torch.Tensor]:
        agents = batch["agents"]
        v = agents[:, 0, -1, 6:8]
        t = torch.arange(1, 61, dtype=agents.dtype) * 0.1
        f = torch.tensor([0.8, 1.0, 1.2])
        traj = v[:, None, None, :] * f[None, :, None, None] * t[None, None, :, None]
        return traj, torch.tensor([[0.0, 1.0, 0.0]]).expand(agents.shape[0], 3)


class WrongShape(torch.nn.Module):
    def forward(self, batch: Dict[str, torch.Tensor]) -> Tuple[torch.Tensor, torch.Tensor]:
        b = batch["agents"].shape[0]
        return torch.zeros(b, 60, 2), torch.zeros(b, 1)


class NotFinite(torch.nn.Module):
    def forward(self, batch: Dict[str, torch.Tensor]) -> Tuple[torch.Tensor, torch.Tensor]:
        b = batch["agents"].shape[0]
        return torch.full((b, 1, 60, 2), float("nan")), torch.zeros(b, 1)


torch.jit.script(ConstantVelocity()).save(os.path.join(out, "cv.pt"))
example = {"agents": torch.zeros(2, 16, 50, 8)}
torch.jit.trace(ThreeSpeeds(), (example,), strict=False).save(os.path.join(out, "three.pt"))
torch.jit.script(WrongShape()).save(os.path.join(out, "wrong.pt"))
torch.jit.script(NotFinite()).save(os.path.join(out, "nan.pt"))
with open(os.path.join(out, "text.pt"), "w") as f:
    f.write("not a module\n")


def run(predictor, name, expect=0):
    p = subprocess.run([lgt, "run", cfg, "-p", predictor, "--end", "60", "-q", "-o",
                        os.path.join(out, name)], capture_output=True, text=True, timeout=300)
    assert p.returncode == expect, (predictor, p.returncode, p.stderr[-2000:])
    if expect != 0:
        return p.stderr
    with open(os.path.join(out, name, "metrics.json")) as f:
        return json.load(f)


cv = run("cv", "cv")
ts = run("torchscript:" + os.path.join(out, "cv.pt"), "ts_cv")
assert ts["manifest"]["predictor"] == "torchscript", ts["manifest"]["predictor"]
assert ts["overall"]["count"] == cv["overall"]["count"] > 0
for k, v in cv["overall"].items():
    if isinstance(v, float):
        assert abs(ts["overall"][k] - v) < 1e-5, (k, ts["overall"][k], v)
print("ok: scripted cv = built-in cv (%d forecasts, minFDE6 %.6f vs %.6f)"
      % (cv["overall"]["count"], ts["overall"]["min_fde6"], cv["overall"]["min_fde6"]))

three = run("torchscript:" + os.path.join(out, "three.pt"), "ts_three")
assert three["overall"]["count"] == cv["overall"]["count"]
assert three["overall"]["min_fde6"] < cv["overall"]["min_fde6"] - 0.01, (three["overall"], cv)
assert abs(three["overall"]["min_fde1"] - cv["overall"]["min_fde1"]) < 1e-5
print("ok: traced 3-mode module graded with its modes (minFDE6 %.3f < cv %.3f)"
      % (three["overall"]["min_fde6"], cv["overall"]["min_fde6"]))

# lgt eval: the module on shards (each sample's own features), next to the built-in cv.
data = os.path.join(out, "data")
subprocess.run([lgt, "collect", cfg, "--end", "45", "-q", "-o", data, "--test", ""], check=True,
               stdout=subprocess.DEVNULL)
ev = os.path.join(out, "eval.json")
rows_csv = os.path.join(out, "samples.csv")
p = subprocess.run([lgt, "eval", os.path.join(data, "train"), "-q", "--json", ev, "-p",
                    "cv,torchscript:" + os.path.join(out, "cv.pt"), "--samples-csv", rows_csv],
                   capture_output=True, text=True, timeout=300)
assert p.returncode == 0, p.stderr[-2000:]
with open(ev) as f:
    preds = json.load(f)["predictors"]
a, b = preds["cv"]["overall"], preds["torchscript:" + os.path.join(out, "cv.pt")]["overall"]
assert a["count"] == b["count"] > 0 and abs(a["min_fde6"] - b["min_fde6"]) < 1e-5, (a, b)
print("ok: lgt eval -p torchscript:cv.pt = cv on %d samples" % a["count"])
import csv
with open(rows_csv) as f:
    rows = list(csv.DictReader(f))
assert len(rows) == 2 * a["count"], (len(rows), a["count"])
for name, summary in preds.items():
    mine = [r for r in rows if r["predictor"] == name]
    assert len(mine) == a["count"], (name, len(mine))
    mean = lambda k: sum(float(r[k]) for r in mine) / len(mine)
    for key, col in (("min_fde6", "min_fde6"), ("mr6", "miss6"), ("min_fde1", "min_fde1")):
        assert abs(mean(col) - summary["overall"][key]) < 1e-3, (name, key, mean(col), summary)
    assert all(r["modes"] == "1" and r["best_rank"] == "1" for r in mine)  # one mode
    # The best mode's end error, along and across the truth, is its minFDE.
    for r in mine[:50]:
        e = (float(r["best_along_m"]) ** 2 + float(r["best_across_m"]) ** 2) ** 0.5
        assert abs(e - float(r["min_fde6"])) < 2e-3, r
print("ok: --samples-csv: %d rows, their means are the metrics" % len(rows))

# lgt suite: the module beside the built-in cv, named after its file.
with open(os.path.join(out, "suite.json"), "w") as f:
    json.dump({"name": "ts", "scenarios": [os.path.abspath(cfg)], "seeds": [1],
               "predictors": ["cv", "torchscript:cv.pt"], "end_s": 40}, f)
suite = os.path.join(out, "suite")
for extra in ([], ["--resume"]):
    p = subprocess.run([lgt, "suite", os.path.join(out, "suite.json"), "-j", "2", "-o", suite]
                       + extra, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, (extra, p.stderr[-2000:])
assert "2 of 2 runs already finished" in p.stderr, p.stderr[-2000:]
with open(os.path.join(suite, "summary.json")) as f:
    overall = json.load(f)["overall"]
assert set(overall) == {"cv", "ts_cv"}, sorted(overall)
assert overall["cv"]["count"] == overall["ts_cv"]["count"] > 0
assert abs(overall["cv"]["min_fde6"] - overall["ts_cv"]["min_fde6"]) < 1e-5, overall
print("ok: lgt suite with torchscript:cv.pt: ts_cv = cv on %d forecasts, resumed"
      % overall["cv"]["count"])

err = run("torchscript:" + os.path.join(out, "wrong.pt"), "ts_wrong", expect=2)
assert "trajectories have shape [" in err and "expected [B, K, 60, 2]" in err, err
assert len(err.strip().splitlines()) == 1, err
err = run("torchscript:" + os.path.join(out, "nan.pt"), "ts_nan", expect=2)
assert "not all finite" in err, err
err = run("torchscript:" + os.path.join(out, "text.pt"), "ts_text", expect=2)
assert "not a TorchScript module" in err, err
err = run("torchscript:" + os.path.join(out, "missing.pt"), "ts_missing", expect=2)
assert "TorchScript module not found" in err, err
assert not os.path.exists(os.path.join(out, "ts_wrong")), "a failed run leaves no folder"
print("torchscript predictors ok")
