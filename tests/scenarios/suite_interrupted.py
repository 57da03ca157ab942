#!/usr/bin/env python3
"""suite_interrupted.py LGT MANIFEST WORK: `lgt suite` and signals (issue 11.9).

The manifest has a short run (ci_small) and a long one (default); -j 1 runs them in turn.
SIGTERM while the long one runs: the suite forwards it, waits, exits 143, writes no summary
and leaves no process of its session behind; the long run's folder is complete and marked
interrupted. `--resume` keeps the finished run untouched and runs only the other.
SIGKILL of the suite: its running child still gets SIGTERM (it dies with its parent),
writes its interrupted folder, and no process is left.
"""
import glob
import json
import os
import shutil
import signal
import subprocess
import sys
import time

lgt, manifest, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
SHORT, LONG = "ci_small-cv-s1-x2", "default-cv-s1-x2"


def proc_stats():
    """(pid, [state, ppid, pgrp, session, ...]) of every live process."""
    for stat in glob.glob("/proc/[0-9]*/stat"):
        try:
            with open(stat) as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        yield int(stat.split("/")[2]), fields


def session_members(sid):
    """Pids of live processes in session `sid` (zombies included: not yet reaped).

    Not counted: llvm-symbolizer, which the sanitizer runtime of an instrumented build
    (scripts/sanitize.sh) starts at exit to symbolize its suppressed leak reports and
    leaves to init; it is no process of lgt's (a plain build never starts one)."""
    return [pid for pid, fields in proc_stats()
            if int(fields[3]) == sid and command(pid) != "llvm-symbolizer"]


def command(pid):
    try:
        with open("/proc/%d/comm" % pid) as f:
            return f.read().strip()
    except OSError:
        return ""


def describe(pids):
    """pid (command) state, parent for a message."""
    out = []
    for pid in pids:
        try:
            with open("/proc/%d/stat" % pid) as f:
                text = f.read()
            comm = text[text.index("(") + 1:text.rindex(")")]
            fields = text.rsplit(")", 1)[1].split()
            out.append("%d (%s) state %s, parent %s" % (pid, comm, fields[0], fields[1]))
        except OSError:
            out.append("%d (gone)" % pid)
    return "; ".join(out)


def children_of(pid):
    return [child for child, fields in proc_stats() if int(fields[1]) == pid]


def start_suite(folder, *extra):
    return subprocess.Popen([lgt, "suite", manifest, "-j", "1", "-o", folder, *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)


def wait_for_long_run(proc, folder, timeout_s=180):
    """Until the short run has finished and the long one has graded rows on disk."""
    deadline = time.time() + timeout_s
    while time.time() < deadline:
        if proc.poll() is not None:
            sys.exit("suite ended (exit %d) before the signal:\n%s"
                     % (proc.returncode, proc.stderr.read()))
        done = os.path.exists(os.path.join(folder, "runs", SHORT, "metrics.json"))
        tmp = glob.glob(os.path.join(folder, "runs", LONG, "graded.csv.tmp.*"))
        if done and tmp and os.path.getsize(tmp[0]) > 4096:
            return
        time.sleep(0.05)
    proc.kill()
    sys.exit("the long run graded nothing within %d s" % timeout_s)


def load(path):
    with open(path) as f:
        return json.load(f)


# SIGTERM: forwarded, waited for, nothing left running, no summary.
a = os.path.join(work, "a")
suite = start_suite(a)
wait_for_long_run(suite, a)
runs = children_of(suite.pid)
assert len(runs) == 1, runs  # -j 1: the long run
suite.send_signal(signal.SIGTERM)
_, err = suite.communicate(timeout=120)
assert suite.returncode == 143, (suite.returncode, err)
assert "interrupted by SIGTERM: 1 of 2 runs finished, no summary written" in err, err
left = session_members(suite.pid)
assert not left, "processes of the suite's session still there: %s" % describe(left)
assert not os.path.exists(os.path.join(a, "summary.json"))
short = load(os.path.join(a, "runs", SHORT, "metrics.json"))
assert short["manifest"]["interrupted"] is False
long_run = load(os.path.join(a, "runs", LONG, "metrics.json"))
assert long_run["manifest"]["interrupted"] is True, long_run["manifest"]
assert long_run["overall"]["count"] > 0
assert not glob.glob(os.path.join(a, "runs", "*", "*.tmp.*"))
short_mtime = os.stat(os.path.join(a, "runs", SHORT, "metrics.json")).st_mtime_ns
print("SIGTERM: exit 143, run %d stopped after %d graded forecasts, no process left"
      % (runs[0], long_run["overall"]["count"]))

# --resume: the finished run is kept as it is, the interrupted one runs again.
resumed = subprocess.run([lgt, "suite", manifest, "-j", "1", "--resume", "-o", a],
                         capture_output=True, text=True, timeout=300)
assert resumed.returncode == 0, resumed.stderr
assert "--resume: 1 of 2 runs already finished, 1 to run" in resumed.stderr, resumed.stderr
assert os.stat(os.path.join(a, "runs", SHORT, "metrics.json")).st_mtime_ns == short_mtime
assert load(os.path.join(a, "runs", LONG, "metrics.json"))["manifest"]["interrupted"] is False
summary = load(os.path.join(a, "summary.json"))
assert [r["status"] for r in summary["runs"]] == ["ok", "ok"], summary["runs"]
timing = load(os.path.join(a, "timing.json"))
assert timing["runs"][SHORT]["resumed"] is True and timing["runs"][LONG]["resumed"] is False
print("--resume: kept %s, ran %s, summary of both" % (SHORT, LONG))

# SIGKILL of the suite: the run it leaves gets SIGTERM and finishes its folder.
c = os.path.join(work, "c")
suite = start_suite(c)
wait_for_long_run(suite, c)
suite.kill()
suite.communicate(timeout=60)
deadline = time.time() + 120
while session_members(suite.pid) and time.time() < deadline:
    time.sleep(0.1)
left = session_members(suite.pid)
assert not left, "orphaned after SIGKILL of the suite: %s" % describe(left)
long_run = load(os.path.join(c, "runs", LONG, "metrics.json"))
assert long_run["manifest"]["interrupted"] is True, long_run["manifest"]
assert long_run["manifest"]["interrupted_by"] == "SIGTERM"
print("SIGKILL of the suite: its run stopped with it and wrote its folder")
print("suite interruption ok")
