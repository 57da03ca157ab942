#!/usr/bin/env python3
"""train_data_parallel.py LGT SUMOCFG OUT: `lgt train --ranks 2` over Gloo on loopback.

1. Both ranks train on copies of the same shard with the same seed, so each step's two
   gradients are equal and their average is the single-process gradient: the 2-rank run
   must end with exactly the weights (parameter hash) and the losses of a single-process
   run on that shard, and both ranks must hold the same weights.
2. On two different shards the ranks still end with identical weights (the gradients are
   averaged), rank 0 alone validates and writes the checkpoint.
3. The 2-rank checkpoint resumes in a single process (--resume works with any world size).
4. SIGTERM to the launcher stops both ranks after an agreed step: exit 143, a checkpoint.
5. Bad rendezvous input is one line and exit 2.
"""
import os
import re
import shutil
import signal
import subprocess
import sys
import time

lgt, cfg, out = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
data = os.path.join(out, "data")
for seed in ("1", "2"):
    subprocess.run([lgt, "collect", cfg, "--seeds", seed, "--end", "45", "-q", "-o", data,
                    "--test", ""], check=True, stdout=subprocess.DEVNULL)
shards = sorted(os.listdir(os.path.join(data, "train")))
assert len(shards) == 2, shards
same = os.path.join(out, "same")
os.makedirs(same)
for name in ("a.lgtds", "b.lgtds"):
    shutil.copy(os.path.join(data, "train", shards[0]), os.path.join(same, name))

common = ["--epochs", "2", "--batch", "16", "--seed", "3", "-j", "1", "--log-every", "0",
          "--d-model", "32", "--max-val-samples", "60", "--val", os.path.join(data, "train",
                                                                              shards[1])]


def train(*args, expect=0):
    p = subprocess.run([lgt, "train", *args, *common], capture_output=True, text=True,
                       timeout=600)
    assert p.returncode == expect, (p.returncode, p.stderr[-3000:])
    return p.stdout + p.stderr


def hashes(text):
    return dict(re.findall(r"train: rank (\d+): parameter hash ([0-9a-f]{16})", text))


def losses(text):
    return [float(x) for x in re.findall(r"epoch \d+ done: loss ([0-9.]+)", text)]


single = train("--train", os.path.join(same, "a.lgtds"), "-o", os.path.join(out, "single.pt"))
ddp_ckpt = os.path.join(out, "ddp.pt")
ddp = train("--train", same, "-o", ddp_ckpt, "--ranks", "2")
rank1 = open(ddp_ckpt + ".rank1.log").read()
h0, h1, hs = hashes(ddp).get("0"), hashes(rank1).get("1"), hashes(single).get("0")
assert h0 and h0 == h1, ("ranks differ", h0, h1)
assert h0 == hs, ("2 ranks on equal shards differ from one process", h0, hs)
ls, ld = losses(single), losses(ddp)
assert len(ls) == 2 and len(ld) == 2, (ls, ld)
assert all(abs(a - b) <= 1e-4 * max(1.0, abs(a)) for a, b in zip(ls, ld)), (ls, ld)
assert "data-parallel: 2 ranks; all-reduce" in ddp, ddp[-1500:]
assert "epoch 2 done" not in rank1, "only rank 0 validates and reports epochs"
print("ok: 2 ranks on equal shards = one process (hash %s, losses %s)" % (h0, ld))

two_ckpt = os.path.join(out, "new_folder", "two.pt")  # the ranks' logs go there too
two = train("--train", os.path.join(data, "train"), "-o", two_ckpt, "--ranks", "2")
t0, t1 = hashes(two).get("0"), hashes(open(two_ckpt + ".rank1.log").read()).get("1")
assert t0 and t0 == t1, ("ranks on different shards differ", t0, t1)
assert "rank 0 of 2: 1 of 2 training shards" in two, two[-1500:]
assert os.path.exists(two_ckpt) and os.path.exists(two_ckpt.replace(".pt", ".best.pt"))
print("ok: 2 ranks on different shards end identical (hash %s)" % t0)

common[1] = "3"  # --epochs 3: one more epoch, in one process
resumed = train("--train", os.path.join(data, "train"), "-o", two_ckpt, "--resume")
assert "resume: " in resumed and "epoch 3 done" in resumed, resumed[-1500:]
print("ok: the 2-rank checkpoint resumes in one process")

common[1] = "100000"
proc = subprocess.Popen([lgt, "train", "--train", os.path.join(data, "train"), "-o",
                         os.path.join(out, "stop.pt"), "--ranks", "2", *common[:8],
                         "--log-every", "1", *common[10:]],
                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                        start_new_session=True)
deadline = time.time() + 120
for line in proc.stderr:
    if line.startswith("epoch ") or time.time() > deadline:
        break
time.sleep(0.5)
proc.send_signal(signal.SIGTERM)
stdout, stderr = proc.communicate(timeout=120)
assert proc.returncode == 143, (proc.returncode, stderr[-2000:])
assert os.path.exists(os.path.join(out, "stop.pt")), os.listdir(out)
assert "interrupted; --resume continues" in stdout, stdout
print("ok: SIGTERM stops both ranks together (exit 143, checkpoint written)")

bad = subprocess.run([lgt, "train", "--train", same, "-o", os.path.join(out, "bad.pt"),
                      "--world-size", "2", "--rank", "0", "--master", "nohostport", *common],
                     capture_output=True, text=True, timeout=60)
assert bad.returncode == 2 and "--master must be HOST:PORT" in bad.stderr, bad.stderr
bad = subprocess.run([lgt, "train", "--train", same, "-o", os.path.join(out, "bad.pt"),
                      "--world-size", "2", "--rank", "2", *common],
                     capture_output=True, text=True, timeout=60)
assert bad.returncode == 2 and "rank 2 is not in world size 2" in bad.stderr, bad.stderr
print("data-parallel training ok")
