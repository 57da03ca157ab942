#!/usr/bin/env python3
"""What a model of your own costs in the closed loop: the default scenario run by the
built-in constant-velocity baseline, by the same baseline as a TorchScript module
(`-p torchscript:FILE`) and as a Python callable (`lgt.run(cfg, callable)`), and by the
built-in LGT and the same weights exported by scripts/export_lgt.py, alternating in one
Python process, best wall time of each; prints the ratios to the built-in cv and LGT.

Usage: PYTHONPATH=build/python bench/bench_plugins.py [REPS] [END_S]
(needs Debian's python3-torch for the TorchScript module; SUMO_HOME is set if missing)."""
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import time
from typing import Dict, Tuple

import numpy as np

os.environ.setdefault("SUMO_HOME", "/usr/share/sumo")
import lgt  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
CFG = ROOT / "scenarios" / "default" / "default.sumocfg"


def cv_callable(batch):
    agents = batch["agents"]
    v = agents[:, 0, -1, 6:8].astype(np.float64)
    t = np.arange(1, 61) * 0.1
    return v[:, None, None, :] * t[None, None, :, None], np.zeros((agents.shape[0], 1))


def export_cv(path):
    import torch

    class ConstantVelocity(torch.nn.Module):
        def forward(self, batch: Dict[str, torch.Tensor]) -> Tuple[torch.Tensor, torch.Tensor]:
            agents = batch["agents"]
            v = agents[:, 0, -1, 6:8]
            t = torch.arange(1, 61, dtype=agents.dtype) * 0.1
            return v[:, None, None, :] * t[None, None, :, None], torch.zeros(agents.shape[0], 1)

    torch.jit.script(ConstantVelocity()).save(str(path))


def main():
    reps = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    end_s = float(sys.argv[2]) if len(sys.argv) > 2 else 300.0
    with tempfile.TemporaryDirectory() as tmp:
        module = pathlib.Path(tmp) / "cv.pt"
        export_cv(module)
        exported = pathlib.Path(tmp) / "lgt.pt"
        subprocess.run([sys.executable, str(ROOT / "scripts" / "export_lgt.py"), str(exported)],
                       check=True)
        arms = [("cv (built-in)", "cv"), ("TorchScript cv", "torchscript:" + str(module)),
                ("Python callable cv", cv_callable), ("LGT (built-in)", "lgt"),
                ("TorchScript LGT", "torchscript:" + str(exported))]
        best = {name: float("inf") for name, _ in arms}
        counts = {}
        for rep in range(reps):
            for name, predictor in arms:
                t0 = time.perf_counter()
                m = lgt.run(CFG, predictor, end_s=end_s)
                wall = time.perf_counter() - t0
                best[name] = min(best[name], wall)
                counts[name] = (m["overall"]["count"], m["overall"]["min_fde6"])
                print(f"rep {rep + 1}: {name:20s} {wall:6.2f} s", file=sys.stderr, flush=True)
    def base(name):  # each model against its built-in self
        return best["LGT (built-in)" if "LGT" in name else "cv (built-in)"]

    print(f"default scenario, {end_s:.0f} s simulated, best of {reps} (alternating):")
    for name, _ in arms:
        n, fde = counts[name]
        print(f"  {name:20s} {best[name]:6.2f} s  ratio {best[name] / base(name):5.2f}  "
              f"({n} graded, minFDE6 {fde:.4f})")
    print(json.dumps({"reps": reps, "end_s": end_s, "best_s": best,
                      "ratio": {k: v / base(k) for k, v in best.items()}}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
