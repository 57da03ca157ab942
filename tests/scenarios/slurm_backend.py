#!/usr/bin/env python3
"""--backend slurm on a real single-node Slurm cluster (scripts/slurm_local.sh, Debian's
slurm-wlm and munge), started here and shut down at the end, also when a check fails.

usage: slurm_backend.py LGT SOURCE_DIR WORK
Exit 77 (skipped) when slurm-wlm or munge is not installed or we are not root.

Checks: a suite through Slurm gives the same summary.json as the local backend; a failing
run is listed with its stderr; SIGTERM to a Slurm suite cancels the pending task, stops the
running one (exit 143, nothing left in the queue) and --resume finishes it; lgt collect
through Slurm writes byte-identical shards; scripts/slurm_train.sbatch trains with 2
ranks to identical weights; --dry-run only writes the job script."""
import filecmp
import os
import pathlib
import re
import shutil
import signal
import subprocess
import sys
import time

lgt, src, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
data = src / "tests" / "scenarios" / "data"
for tool in ("munged", "slurmctld", "slurmd", "sbatch", "squeue"):
    if not (shutil.which(tool) or os.path.exists("/usr/sbin/" + tool)):
        print(f"skipped: {tool} not installed (Debian's slurm-wlm and munge)")
        sys.exit(77)
if os.geteuid() != 0:
    print("skipped: the local cluster's daemons run as root")
    sys.exit(77)

shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
cluster = work / "cluster"
cluster_script = src / "scripts" / "slurm_local.sh"
env = dict(os.environ, SLURM_CONF=str(cluster / "slurm.conf"))
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what, flush=True)
    if not ok:
        failures.append(what)


def lgt_cmd(*args, timeout=300):
    p = subprocess.run([lgt, *map(str, args)], env=env, capture_output=True, text=True,
                       timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def queue_empty():
    q = subprocess.run(["squeue", "-h"], env=env, capture_output=True, text=True)
    return q.returncode == 0 and q.stdout.strip() == ""


subprocess.run([cluster_script, "start", cluster], check=True, timeout=60)
try:
    manifest = data / "tiny_suite.json"
    code, out, err = lgt_cmd("suite", manifest, "-j", 2, "-o", work / "local")
    check(code == 0, f"local suite exit 0 (got {code}: {err[-500:]})")
    code, out, err = lgt_cmd("suite", manifest, "--backend", "slurm", "-j", 2, "--poll", 0.3,
                             "-o", work / "slurm")
    check(code == 0, f"slurm suite exit 0 (got {code}: {err[-800:]})")
    check("as one Slurm array job" in err and "running" in err, "slurm suite reports the queue")
    check(filecmp.cmp(work / "local" / "summary.json", work / "slurm" / "summary.json",
                      shallow=False), "summary.json identical for the local and slurm backends")
    check(queue_empty(), "nothing left in the queue")

    code, out, err = lgt_cmd("suite", data / "failing_suite.json", "--backend", "slurm",
                             "--poll", 0.3, "-o", work / "failing")
    check(code == 1, f"a failed Slurm task fails the suite (exit {code})")
    check("FAILED broken-cv-s1-x1 (exit code 2)" in err and "missing.net.xml" in err,
          "the failed task is listed with its stderr")

    # SIGTERM while the long run is running and nothing else is left, then --resume.
    cmd = [lgt, "suite", str(data / "interrupt_suite.json"), "--backend", "slurm", "-j", "1",
           "--poll", "0.3", "-o", str(work / "interrupted")]
    p = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True)
    runs = work / "interrupted" / "runs"
    deadline = time.time() + 120
    while time.time() < deadline and p.poll() is None:  # the long run has graded rows
        tmp = list((runs / "default-cv-s1-x2").glob("graded.csv.tmp.*"))
        if (runs / "ci_small-cv-s1-x2" / "metrics.json").exists() and tmp \
                and tmp[0].stat().st_size > 4096:
            break
        time.sleep(0.05)
    p.send_signal(signal.SIGTERM)
    out, err = p.communicate(timeout=120)
    check(p.returncode == 143, f"SIGTERM: the Slurm suite exits 143 (got {p.returncode})")
    check("no summary written" in err, "SIGTERM: no summary")
    check(queue_empty(), "SIGTERM: no task left in the queue")
    metrics = runs / "default-cv-s1-x2" / "metrics.json"
    check(metrics.exists() and '"interrupted": true' in metrics.read_text(),
          "SIGTERM reached the running task: its run folder is marked interrupted")
    code, out, err = lgt_cmd("suite", data / "interrupt_suite.json", "--backend", "slurm",
                             "--poll", 0.3, "--resume", "-o", work / "interrupted")
    check(code == 0 and "1 of 2 runs already finished" in err,
          f"--resume keeps the finished run and runs the other (exit {code}: {err[-500:]})")

    # lgt collect: the same shards through Slurm as in this process.
    coll = ["collect", "ci_small", "roundabout", "--seeds", "1,2", "--val-seeds", "2",
            "--end", "30"]
    code, out, err = lgt_cmd(*coll, "-q", "-o", work / "collect_local")
    check(code == 0, f"local collect exit 0 ({code})")
    code, out, err = lgt_cmd(*coll, "--backend", "slurm", "--poll", 0.3, "-o",
                             work / "collect_slurm")
    check(code == 0 and "by 4 Slurm tasks, 0 failed" in out, f"slurm collect ({code}: {err[-500:]})")
    shards = sorted(p.relative_to(work / "collect_local")
                    for p in (work / "collect_local").rglob("*.lgtds"))
    check(len(shards) == 4, f"4 shards collected ({len(shards)})")
    for s in shards:
        check(filecmp.cmp(work / "collect_local" / s, work / "collect_slurm" / s, shallow=False),
              f"shard {s} identical")

    # scripts/slurm_train.sbatch: a 2-rank data-parallel training as one srun step.
    train_args = ["--train", work / "collect_local" / "train", work / "collect_local" / "val",
                  "--val",
                  work / "collect_local" / "val", "--epochs", "1", "--batch", "16",
                  "--d-model", "16", "--log-every", "0", "--max-val-samples", "50"]
    p = subprocess.run(["sbatch", "--wait", "--ntasks=2", "--ntasks-per-node=2",
                        "--cpus-per-task=1", f"--output={work}/train-%j.log",
                        src / "scripts" / "slurm_train.sbatch",
                        *map(str, train_args), "-o", str(work / "train" / "lgt.pt")],
                       env=dict(env, LGT=lgt), capture_output=True, text=True, timeout=300)
    logs = "".join(f.read_text() for f in work.glob("train-*.log"))
    ranks = set(re.findall(r"train: rank (\d): parameter hash ([0-9a-f]+)", logs))
    check(p.returncode == 0 and len(ranks) == 2 and len({h for _, h in ranks}) == 1
          and (work / "train" / "lgt.pt").exists(),
          f"slurm_train.sbatch: 2 ranks, identical weights, a checkpoint ({p.returncode}: "
          f"{p.stderr[-300:]}{logs[-800:]})")

    code, out, err = lgt_cmd("suite", manifest, "--backend", "slurm", "--dry-run", "--partition",
                             "local", "--sbatch-arg=--comment=lgt-test", "-o", work / "dry")
    script = work / "dry" / "slurm" / "job.sbatch"
    text = script.read_text() if script.exists() else ""
    check(code == 0 and "sbatch" in out, f"--dry-run exit 0 and prints the sbatch command ({code})")
    check("#SBATCH --array=0-7\n" in text and "#SBATCH --partition=local" in text
          and "#SBATCH --comment=lgt-test" in text, "--dry-run's job script")
    check(not (work / "dry" / "summary.json").exists() and queue_empty(),
          "--dry-run submitted nothing")
    code, out, err = lgt_cmd("suite", manifest, "--partition", "x", "-o", work / "nobackend")
    check(code == 2 and "--partition is an option of --backend slurm" in err,
          f"a Slurm option without --backend slurm is bad input ({code})")
finally:
    subprocess.run([cluster_script, "stop", cluster], timeout=60)

if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("slurm backend ok")
