#!/usr/bin/env python3
"""The realism table of issue 13: each predictor driving 20 % of the vehicles (follow mode)
on bundled scenarios, against the same vehicles undriven (lgt run's counterfactual) and the
vehicles SUMO drove in the same run.

Usage: scripts/drive_realism.py OUT_DIR [--lgt BINARY] [--scenarios a,b,c]
       [--predictors lgt,lane,cv] [--share 0.2] [--mode follow] [--end SECONDS]

Runs `lgt run SCENARIO -p P --drive-share S --drive-mode M -j 1 -q -o OUT_DIR/<scenario>-<p>`
(skipping runs whose metrics.json exists) and prints a markdown table built from their
metrics.json files."""
import argparse
import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
LABELS = {"driven": "driven", "undriven": "the same, undriven", "sumo": "SUMO's, same run"}


def run(lgt, scenario, predictor, a, out):
    if (out / "metrics.json").exists():
        return
    cfg = ROOT / "scenarios" / scenario / f"{scenario}.sumocfg"
    cmd = [lgt, "run", str(cfg), "-p", predictor, "--drive-share", str(a.share),
           "--drive-mode", a.mode, "-j", "1", "-q", "--overwrite", "-o", str(out)]
    if a.end:
        cmd += ["--end", str(a.end)]
    print("drive_realism:", " ".join(cmd), file=sys.stderr, flush=True)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


def pct(v):
    return "-" if v is None else f"{100 * v:.2f} %"


def num(v, fmt):
    return "-" if v is None else format(v, fmt)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=pathlib.Path)
    ap.add_argument("--lgt", default=str(ROOT / "build" / "cli" / "lgt"))
    ap.add_argument("--scenarios", default="default,grid_signalized,arterial")
    ap.add_argument("--predictors", default="lgt,lane,cv")
    ap.add_argument("--share", type=float, default=0.2)
    ap.add_argument("--mode", default="follow")
    ap.add_argument("--end", type=float, default=0.0)
    a = ap.parse_args()
    rows = []
    for scenario in a.scenarios.split(","):
        for p in a.predictors.split(","):
            out = a.out / f"{scenario}-{p}"
            run(a.lgt, scenario, p, a, out)
            m = json.loads((out / "metrics.json").read_text())["manifest"]
            rows.append((scenario, p, m))
    print("| scenario | driver | group | vehicles | km | collisions / km | braking > 4.5 | "
          "jerk > 8.37 | yaw rate > 0.95 | TTC < 1.5 s | standing | off-road | progress | "
          "speed W1 (m/s) | accel W1 (m/s²) |")
    print("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for scenario, p, m in rows:
        r = m["drive_realism"]
        vs = r.get("against_undriven") or {}
        for group in ("driven", "undriven", "sumo"):
            g = r.get(group)
            if g is None:
                continue
            first = group == "driven"
            print(f"| {scenario if first else ''} | {p if first else ''} | "
                  f"{LABELS[group]} | "
                  f"{len(m['driven']) if first else ''} | {g['km']:.1f} | "
                  f"{num(g['collisions_per_km'], '.2f')} | {pct(g['hard_brake_share'])} | "
                  f"{pct(g['jerk_share'])} | {pct(g['yaw_rate_share'])} | "
                  f"{pct(g['low_ttc_share'])} | {pct(g['standstill_share'])} | "
                  f"{pct(g['off_road_share'])} | "
                  f"{num(vs.get('progress_ratio'), '.3f') if first else ''} | "
                  f"{num(vs.get('speed_w1_mps'), '.2f') if first else ''} | "
                  f"{num(vs.get('accel_w1_mps2'), '.2f') if first else ''} |")
    print()
    print("| scenario | driver | run wall (s) | counterfactual wall (s) |")
    print("|---|---|---:|---:|")
    for scenario, p, m in rows:
        print(f"| {scenario} | {p} | {m['wall_s']:.1f} | "
              f"{m['timing_s'].get('counterfactual', 0.0):.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
