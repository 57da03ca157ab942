#!/usr/bin/env python3
"""train_interrupted.py LGT SUMOCFG OUT: `lgt train` stopped by SIGTERM.

The run saves what it trained (no validation, at once), exits 143, and `--resume` accepts
the checkpoint it left; `lgt eval` grades the shards with it (by manoeuvre and by how long
each vehicle had been seen too). A tiny dataset is collected first (the scenario's first 60 s).
"""
import os
import shutil
import signal
import subprocess
import sys
import time

lgt, cfg, out = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
data, ckpt = os.path.join(out, "data"), os.path.join(out, "t.pt")
subprocess.run([lgt, "collect", cfg, "--seeds", "1", "--end", "60", "-q", "-o", data],
               check=True, stdout=subprocess.DEVNULL)

train = [lgt, "train", "--data", data, "-o", ckpt, "-j", "1", "--d-model", "16",
         "--log-every", "1", "--max-val-samples", "50"]
proc = subprocess.Popen(train + ["--epochs", "100000"], stdout=subprocess.PIPE,
                        stderr=subprocess.PIPE, text=True, start_new_session=True)
deadline = time.time() + 120
lines = []
for line in proc.stderr:  # until training has started
    lines.append(line)
    if line.startswith("epoch ") or time.time() > deadline:
        break
if proc.poll() is not None or not lines[-1].startswith("epoch "):
    proc.kill()
    sys.exit("training did not start:\n" + "".join(lines))
time.sleep(0.5)
proc.send_signal(signal.SIGTERM)
stdout, stderr = proc.communicate(timeout=120)
assert proc.returncode == 143, (proc.returncode, stderr[-2000:])
assert "lgt train: interrupted" in stderr, stderr[-2000:]
assert "interrupted; --resume continues" in stdout, stdout
assert os.path.exists(ckpt), os.listdir(out)
assert not [f for f in os.listdir(out) if ".tmp." in f], os.listdir(out)
# The checkpoint resumes: a budget already used up returns at once, exit 0.
r = subprocess.run(train + ["--resume", "--epochs", "100000", "--max-minutes", "1e-9"],
                   capture_output=True, text=True, timeout=300)
assert r.returncode == 0, (r.returncode, r.stderr[-2000:])
assert "resume: " in r.stderr, r.stderr[-2000:]
# The shards evaluate (open loop), by manoeuvre too, with the checkpoint left behind.
ev = os.path.join(out, "eval.json")
r = subprocess.run([lgt, "eval", os.path.join(data, "train"), "-m", ckpt, "-p", "lgt,lane,cv",
                    "-q", "--json", ev], capture_output=True, text=True, timeout=300)
assert r.returncode == 0, (r.returncode, r.stderr[-2000:])
assert "by manoeuvre" in r.stdout, r.stdout
import json
report = json.load(open(ev))
assert "by how long the vehicle had been seen" in r.stdout, r.stdout
for name in ("lgt", "lane", "cv"):
    by = report["predictors"][name]["by_maneuver"]
    assert sum(v["count"] for v in by.values()) == report["manifest"]["samples"], by
    seen = report["predictors"][name]["by_history"]
    assert set(seen) <= {"under_2s", "2s_to_full", "full"}, seen
    assert sum(v["count"] for v in seen.values()) == report["manifest"]["samples"], seen
# In the first minute some vehicles are sampled within 2 s of entering.
assert "under_2s" in report["predictors"]["lgt"]["by_history"], report["predictors"]["lgt"]
print("interrupted training ok")
