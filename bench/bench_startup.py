#!/usr/bin/env python3
"""Start-up time of lgt commands, with LibTorch loaded lazily (as lgt runs) and with it
loaded at start-up (LD_PRELOAD of liblgt_torch.so: what every command paid when lgt linked
LibTorch directly). Both are timed in one run, interleaved, so the ratio holds however busy
the machine is.

  bench/bench_startup.py [LGT] [REPS]     (default build/cli/lgt, 20)

Prints the median, min and max wall time of each case and the ratio of the medians.
"""
import os
import pathlib
import statistics
import subprocess
import shutil
import sys
import tempfile
import time


def main():
    root = pathlib.Path(__file__).resolve().parent.parent
    lgt = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else root / "build/cli/lgt").resolve()
    reps = int(sys.argv[2]) if len(sys.argv) > 2 else 20
    lib = next((p for p in (lgt.parent / "liblgt_torch.so", lgt.parent.parent / "lib/liblgt_torch.so",
                            lgt.parent.parent / "lib/lgt/liblgt_torch.so") if p.exists()), None)
    if lib is None:
        sys.exit(f"error: bench_startup.py: no liblgt_torch.so beside {lgt}")
    env = dict(os.environ, SUMO_HOME=os.environ.get("SUMO_HOME", "/usr/share/sumo"))
    net = str(root / "scenarios/ci_small/ci_small.net.xml")
    cfg = str(root / "scenarios/ci_small/ci_small.sumocfg")
    tmp = tempfile.mkdtemp(prefix="lgt-startup-")
    commands = {
        "lgt --version": ["--version"],
        "lgt map ci_small.net.xml": ["map", net, "-o", os.path.join(tmp, "map.json")],
        "lgt run ci_small -p cv --end 5": ["run", cfg, "-p", "cv", "--end", "5", "-q",
                                           "--overwrite", "-o", os.path.join(tmp, "run")],
    }
    times = {}
    for _ in range(reps):
        for name, args in commands.items():
            for mode, extra in (("lazy", {}), ("LibTorch at start-up", {"LD_PRELOAD": str(lib)})):
                start = time.perf_counter()
                subprocess.run([str(lgt), *args], env=dict(env, **extra), check=True,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                times.setdefault((name, mode), []).append(time.perf_counter() - start)
    shutil.rmtree(tmp, ignore_errors=True)
    print(f"{lgt}, {reps} repetitions, interleaved")
    print("| command | lazy (median, min-max) | LibTorch at start-up | ratio |")
    print("|---|---:|---:|---:|")
    for name in commands:
        lazy, eager = times[(name, "lazy")], times[(name, "LibTorch at start-up")]
        cell = lambda v: (f"{statistics.median(v) * 1e3:.0f} ms ({min(v) * 1e3:.0f}-"
                          f"{max(v) * 1e3:.0f})")
        print(f"| `{name}` | {cell(lazy)} | {cell(eager)} | "
              f"{statistics.median(eager) / statistics.median(lazy):.2f} |")


if __name__ == "__main__":
    main()
