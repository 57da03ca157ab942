#!/usr/bin/env python3
"""Writes results/lgt_eval.md and results/lgt_eval.json from `lgt eval --json` output and the
training checkpoint's header (training wall time, throughput, per-epoch validation)."""
import json, struct, sys

def checkpoint_header(path):
    with open(path, 'rb') as f:
        data = f.read(1 << 20)
    assert data[:8] == b'LGTCKPT\0', path
    n = struct.unpack_from('<Q', data, 12)[0]
    return json.loads(data[20:20 + n])

def main(eval_json, ckpt, out_md, out_json, train_cmd, eval_cmd):
    ev = json.load(open(eval_json))
    hdr = checkpoint_header(ckpt)
    st = hdr['train_state']
    ev['training'] = {'command': train_cmd, 'checkpoint': ckpt, 'model_options': hdr['model_options'],
                      'feature_options': hdr['feature_options'], 'train_state': st}
    ev['eval_command'] = eval_cmd
    with open(out_json + '.tmp', 'w') as f:
        json.dump(ev, f, indent=2)
    import os
    os.replace(out_json + '.tmp', out_json)
    cols = ['b_min_fde6', 'min_ade6', 'min_fde6', 'mr6', 'min_ade1', 'min_fde1', 'mr1']
    names = ['b-minFDE6', 'minADE6', 'minFDE6', 'MR6', 'minADE1', 'minFDE1', 'MR1']
    L = []
    L.append('# LGT open-loop evaluation (held-out networks)\n')
    L.append(f"Test set: {', '.join(ev['manifest']['data'])}, {ev['manifest']['samples']} samples "
             f"(every {ev['manifest'].get('every', 1)}th sample of each shard). Networks never seen in training: "
             "roundabout, lefthand, random_net (seed 11, demand scale 1.0 and 1.5).\n")
    L.append('| predictor | samples | ' + ' | '.join(names) + ' |')
    L.append('|---|---:|' + '---:|' * len(names))
    for p, r in ev['predictors'].items():
        o = r['overall']
        L.append(f"| {p} | {o['count']} | " + ' | '.join(f"{o[c]:.3f}" for c in cols) + ' |')
    L.append('\nPaper (AV2 test, RTX 4090, full-size model): b-minFDE6 2.57, minADE6 0.95, minFDE6 1.94, '
             'MR6 0.30, minADE1 2.39, minFDE1 6.19, MR1 0.69 — a different dataset; not comparable.\n')
    L.append('## By scenario (minFDE6 / minFDE1 / MR6)\n')
    L.append('| predictor | scenario | n | minFDE6 | minFDE1 | MR6 |')
    L.append('|---|---|---:|---:|---:|---:|')
    for p, r in ev['predictors'].items():
        for s, o in r.get('by_scenario', {}).items():
            L.append(f"| {p} | {s} | {o['count']} | {o['min_fde6']:.3f} | {o['min_fde1']:.3f} | {o['mr6']:.3f} |")
    L.append('\n## Training\n')
    L.append(f"Command: `{train_cmd}`\n")
    L.append(f"- training wall time {st['elapsed_s']/60:.1f} min (forward/backward/step only; loading the shards "
             f"and per-epoch validation not included), {st['epochs_done']} epochs, {st['samples_seen']} samples seen, "
             f"**{st['samples_per_s']:.0f} samples/s** (batch {st['batch_size']}, 2 threads, shared 2-core CPU)")
    L.append(f"- {st['train_samples']} training samples (train/ shards, --keep-fraction), validation subset "
             f"{st['val_samples']} samples of val/ (seed-3 runs of the training networks)")
    L.append(f"- stopped by the time budget: {st['stopped_by_time']}; shipped weights = best validation minFDE6 "
             f"({st['best_val_min_fde6']:.3f} m)\n")
    L.append('| epoch | lr | train loss | val minADE6 | val minFDE6 | val MR6 | val minFDE1 | samples/s | trained min |')
    L.append('|---:|---:|---:|---:|---:|---:|---:|---:|---:|')
    for e in st['history']:
        L.append(f"| {e['epoch']} | {e['lr']:.0e} | {e['train_loss']:.3f} | {e['val_min_ade6']:.3f} | "
                 f"{e['val_min_fde6']:.3f} | {e['val_mr6']:.3f} | {e['val_min_fde1']:.3f} | "
                 f"{e['samples_per_s']:.0f} | {e['elapsed_s']/60:.1f} |")
    L.append(f"\nEval command: `{eval_cmd}`\n")
    with open(out_md + '.tmp', 'w') as f:
        f.write('\n'.join(L) + '\n')
    os.replace(out_md + '.tmp', out_md)

if __name__ == '__main__':
    main(*sys.argv[1:7])
