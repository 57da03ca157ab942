#!/usr/bin/env python3
"""Table II of the paper from `lgt eval --json` files: one row per ablation, the mean over
the seeds with their range in brackets.

Usage: scripts/ablation_table.py RUNS_DIR [--store FILE.json]

RUNS_DIR holds abl_<row>[_s<seed>]/eval.json, as written by scripts/lgt_ablation.sh. With
--store, every run found in RUNS_DIR is written into FILE.json (keyed by row and seed,
replacing an earlier entry of the same run) and the table is made from FILE.json, so seeds
trained on different machines or days end up in one table."""
import argparse
import json
import pathlib
import sys

ROWS = [("full", "LGT (full)"),
        ("no_rpe_bias", "w/o B (`--no-rpe-bias`)"),
        ("no_spd", "w/o D_inter, D_outer (`--no-spd`)"),
        ("no_local_attention", "w/o local attention (`--no-local-attention`)")]
COLS = [("b_min_fde6", "b-minFDE6"), ("min_ade6", "minADE6"), ("min_fde6", "minFDE6"),
        ("mr6", "MR6"), ("min_ade1", "minADE1"), ("min_fde1", "minFDE1"), ("mr1", "MR1")]


def runs_in(runs):
    """{(row, seed): overall metrics} of every finished run in RUNS_DIR."""
    found = {}
    for row, _ in ROWS:
        for d in sorted(runs.glob(f"abl_{row}*")):
            suffix = d.name[len(f"abl_{row}"):]
            if suffix == "":
                seed = 1
            elif suffix.startswith("_s") and suffix[2:].isdigit():
                seed = int(suffix[2:])
            else:
                continue  # another row whose name starts like this one
            f = d / "eval.json"
            if f.exists():
                overall = json.loads(f.read_text())["predictors"]["lgt"]["overall"]
                found[(row, seed)] = {k: overall[k] for k, _ in COLS}
    return found


def read_store(path):
    if not path.exists():
        return {}
    doc = json.loads(path.read_text())
    return {(r["row"], r["seed"]): r["metrics"] for r in doc["runs"]}


def write_store(path, entries, sources):
    runs = []
    for (row, seed), metrics in sorted(entries.items()):
        runs.append({"row": row, "seed": seed, "metrics": metrics,
                     "source": sources.get((row, seed), "")})
    doc = {"format": "lgt-ablation-runs", "runs": runs}
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(doc, indent=1) + "\n")
    tmp.replace(path)


def table(entries):
    lines = ["| row | seeds | " + " | ".join(c for _, c in COLS) + " |",
             "|---|---:|" + "---:|" * len(COLS)]
    for row, name in ROWS:
        got = [m for (r, _), m in sorted(entries.items()) if r == row]
        seeds = ",".join(str(s) for (r, s) in sorted(entries) if r == row)
        if not got:
            lines.append(f"| {name} | — |" + " — |" * len(COLS))
            continue
        cells = []
        for key, _ in COLS:
            vals = [m[key] for m in got]
            mean = sum(vals) / len(vals)
            spread = f" ({min(vals):.3f}-{max(vals):.3f})" if len(vals) > 1 else ""
            cells.append(f"{mean:.3f}{spread}")
        lines.append(f"| {name} | {seeds} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", type=pathlib.Path)
    ap.add_argument("--store", type=pathlib.Path)
    args = ap.parse_args()
    if not args.runs.is_dir():
        print(f"error: ablation_table.py: {args.runs}: no such folder", file=sys.stderr)
        return 2
    found = runs_in(args.runs)
    entries = found
    if args.store:
        try:
            entries = read_store(args.store)
            old_sources = {(r["row"], r["seed"]): r.get("source", "")
                           for r in json.loads(args.store.read_text())["runs"]} \
                if args.store.exists() else {}
        except (json.JSONDecodeError, KeyError, TypeError) as e:
            print(f"error: ablation_table.py: {args.store}: not an ablation store ({e})",
                  file=sys.stderr)
            return 2
        sources = dict(old_sources)
        for key, metrics in found.items():
            entries[key] = metrics
            sources[key] = str(args.runs / (f"abl_{key[0]}" + ("" if key[1] == 1 else f"_s{key[1]}")) / "eval.json")
        write_store(args.store, entries, sources)
    print(table(entries))
    return 0


if __name__ == "__main__":
    sys.exit(main())
