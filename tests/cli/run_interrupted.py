#!/usr/bin/env python3
"""run_interrupted.py LGT SUMOCFG OUT: `lgt run` stopped by a signal (issue 11.9).

SIGTERM and SIGINT while the run grades: exit 143 / 130, a complete run folder whose
metrics.json says "interrupted": true over the forecasts graded so far (graded.csv has
exactly those rows), and no temporary file left. SIGKILL: no final file at all, and the
next run into the folder removes the stale temporaries and runs. Two signals: exit at once.
A signal during the counterfactual (the undriven run after a driven one): exit 143, every
graded forecast kept, "interrupted_during": "counterfactual" and no undriven comparison.
"""
import glob
import json
import os
import shutil
import signal
import subprocess
import sys
import time

lgt, cfg, out = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)


def start(folder, *extra):
    # A session of its own: the signal goes to this run only.
    return subprocess.Popen([lgt, "run", cfg, "-p", "cv", "--scale", "2", "-q", "-o", folder,
                             *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)


def wait_for_grades(proc, folder, timeout_s=120, min_bytes=4096):
    """Until graded rows reach the disk (the temporary graded.csv outgrows min_bytes)."""
    deadline = time.time() + timeout_s
    while time.time() < deadline:
        if proc.poll() is not None:
            sys.exit("run ended (exit %d) before the signal; stderr:\n%s"
                     % (proc.returncode, proc.stderr.read()))
        tmp = glob.glob(os.path.join(folder, "graded.csv.tmp.*"))
        if tmp and os.path.getsize(tmp[0]) > min_bytes:
            return
        time.sleep(0.05)
    proc.kill()
    sys.exit("no graded rows within %d s" % timeout_s)


def temporaries(folder):
    return [f for f in os.listdir(folder) if ".tmp." in f]


for sig, code in ((signal.SIGTERM, 143), (signal.SIGINT, 130)):
    folder = os.path.join(out, sig.name)
    proc = start(folder)
    wait_for_grades(proc, folder)
    proc.send_signal(sig)
    stdout, stderr = proc.communicate(timeout=120)
    assert proc.returncode == code, (sig.name, proc.returncode, stderr)
    assert "interrupted by %s" % sig.name in stderr, stderr
    assert "results: " in stdout, stdout
    with open(os.path.join(folder, "metrics.json")) as f:
        metrics = json.load(f)
    man = metrics["manifest"]
    assert man["interrupted"] is True and man["interrupted_by"] == sig.name, man
    count = metrics["overall"]["count"]
    assert count > 0, metrics["overall"]
    assert 0 < man["simulated_s"] < 300, man["simulated_s"]  # stopped before the end
    with open(os.path.join(folder, "graded.csv")) as f:
        rows = sum(1 for _ in f) - 1
    assert rows == count, (rows, count)
    assert metrics["unscorable"]["run_ended"] > 0, metrics["unscorable"]
    assert not temporaries(folder), temporaries(folder)
    print("%s: exit %d, %d forecasts graded by t=%.1f s, folder complete"
          % (sig.name, code, count, man["simulated_s"]))

# SIGKILL: nothing final is written; the next run into the folder cleans up and runs.
folder = os.path.join(out, "SIGKILL")
proc = start(folder)
wait_for_grades(proc, folder)
proc.kill()
proc.communicate(timeout=60)
left = sorted(os.listdir(folder))
assert left and all(".tmp." in f for f in left), left
assert not os.path.exists(os.path.join(folder, "graded.csv")), left
rerun = subprocess.run([lgt, "run", cfg, "-p", "cv", "--end", "20", "-q", "-o", folder],
                       capture_output=True, text=True, timeout=120)
assert rerun.returncode == 0, rerun.stderr
assert not temporaries(folder), temporaries(folder)
with open(os.path.join(folder, "metrics.json")) as f:
    assert json.load(f)["manifest"]["interrupted"] is False
print("SIGKILL: left only %d temporary file(s); the next run removed them" % len(left))

# A second signal exits at once: while 200 pictures wait to be drawn, nothing is finished.
# Enough rows first (~100 bytes each) that 200 pictures are due: with the first few dozen
# graded, their pictures were drawn and the folder finished before a second signal that a
# loaded machine delayed.
folder = os.path.join(out, "twice")
proc = start(folder, "--snapshots", "--snapshot-worst", "200", "--snapshot-size", "512")
wait_for_grades(proc, folder, min_bytes=65536)
proc.send_signal(signal.SIGTERM)
time.sleep(0.05)
proc.send_signal(signal.SIGTERM)
proc.communicate(timeout=60)
assert proc.returncode == 143, proc.returncode
assert not os.path.exists(os.path.join(folder, "metrics.json"))
assert not os.path.exists(os.path.join(folder, "graded.csv"))
print("two signals: exit 143 at once, no final file written")

# During the counterfactual: the graded run is whole, the undriven comparison is not made.
folder = os.path.join(out, "counterfactual")
proc = subprocess.Popen([lgt, "run", cfg, "-p", "cv", "--scale", "2", "--drive-share", "0.2",
                         "--drive-mode", "follow", "-o", folder], stdout=subprocess.PIPE,
                        stderr=subprocess.PIPE, start_new_session=True)
seen = b""
deadline = time.time() + 300
while b"the counterfactual:" not in seen:
    chunk = proc.stderr.read1(4096)
    if not chunk or time.time() > deadline:
        proc.kill()
        sys.exit("no counterfactual announced; stderr:\n" + seen.decode(errors="replace"))
    seen += chunk
proc.send_signal(signal.SIGTERM)
stdout, stderr = proc.communicate(timeout=120)
stderr = (seen + stderr).decode(errors="replace")
assert proc.returncode == 143, (proc.returncode, stderr[-2000:])
assert "during the counterfactual" in stderr, stderr[-2000:]
with open(os.path.join(folder, "metrics.json")) as f:
    metrics = json.load(f)
man = metrics["manifest"]
assert man["interrupted"] is True and man["interrupted_during"] == "counterfactual", man
assert man["simulated_s"] >= 299, man["simulated_s"]  # the graded run reached its end
assert man["drive_realism"]["undriven"] is None, man["drive_realism"]
assert not temporaries(folder), temporaries(folder)
with open(os.path.join(folder, "report.html")) as f:
    assert "Interrupted during the counterfactual" in f.read()
print("SIGTERM during the counterfactual: exit 143, %d forecasts graded, no undriven run"
      % metrics["overall"]["count"])
print("interrupted runs ok")
