#!/usr/bin/env python3
"""Table II of the paper from `lgt eval --json` files: one row per ablation, one column
group per seed plus the mean. Usage: scripts/ablation_table.py RUNS_DIR (holding
abl_<row>[_s<seed>]/eval.json, as written by the commands in results/lgt_ablation.md)."""
import json
import pathlib
import sys

ROWS = [("full", "LGT (full)"),
        ("no_rpe_bias", "w/o B (`--no-rpe-bias`)"),
        ("no_spd", "w/o D_inter, D_outer (`--no-spd`)"),
        ("no_local_attention", "w/o local attention (`--no-local-attention`)")]
COLS = [("b_min_fde6", "b-minFDE6"), ("min_ade6", "minADE6"), ("min_fde6", "minFDE6"),
        ("mr6", "MR6"), ("min_ade1", "minADE1"), ("min_fde1", "minFDE1"), ("mr1", "MR1")]


def load(runs, row, seed):
    d = runs / (f"abl_{row}" + ("" if seed == 1 else f"_s{seed}"))
    f = d / "eval.json"
    if not f.exists():
        return None
    return json.loads(f.read_text())["predictors"]["lgt"]["overall"]


def main():
    runs = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "data/runs")
    print("| row | seeds | " + " | ".join(c for _, c in COLS) + " |")
    print("|---|---:|" + "---:|" * len(COLS))
    for row, name in ROWS:
        got = [m for m in (load(runs, row, s) for s in (1, 2)) if m is not None]
        if not got:
            print(f"| {name} | 0 |" + " — |" * len(COLS))
            continue
        cells = []
        for key, _ in COLS:
            vals = [m[key] for m in got]
            mean = sum(vals) / len(vals)
            spread = f" ({min(vals):.3f}-{max(vals):.3f})" if len(vals) > 1 else ""
            cells.append(f"{mean:.3f}{spread}")
        print(f"| {name} | {len(got)} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
