#!/usr/bin/env python3
"""Writes results/lgt_eval.md and results/lgt_eval.json from the LGT evaluation outputs:

    lgt_results.py EVAL_JSON CHECKPOINT RUNS_DIR OUT_MD OUT_JSON HEADER_TEXT [APPENDIX_MD]

EVAL_JSON   `lgt eval --json` on the held-out shards (open loop; LGT and the baselines)
CHECKPOINT  the training checkpoint (its header holds the training history)
RUNS_DIR    closed-loop `lgt run` folders named <scenario>-<predictor> (metrics.json each),
            and optionally <scenario>-<predictor>-s<seed> for runs at other seeds (a table
            per scenario across its seeds: the spread of one run's figures)
HEADER_TEXT markdown put under the title: date, commit and the commands that made the inputs
APPENDIX_MD a markdown file appended at the end (earlier measurements worth keeping)

After the tables it writes the issue's targets for the held-out networks, each computed from
the same numbers: LGT against the better baseline per network and per manoeuvre class with
more than 200 samples, MR6, minFDE1 / MR1 against lane following, and the plausibility
limits against the truth and lane following.
"""
import json, os, re, statistics, struct, sys

COLS = ['b_min_fde6', 'min_ade6', 'min_fde6', 'mr6', 'min_ade1', 'min_fde1', 'mr1']
NAMES = ['b-minFDE6', 'minADE6', 'minFDE6', 'MR6', 'minADE1', 'minFDE1', 'MR1']
MANEUVERS = ['keep_lane', 'lane_change', 'junction_straight', 'turn_left', 'turn_right']


def checkpoint_header(path):
    with open(path, 'rb') as f:
        data = f.read(1 << 20)
    assert data[:8] == b'LGTCKPT\0', path
    n = struct.unpack_from('<Q', data, 12)[0]
    return json.loads(data[20:20 + n])


def fmt(v, pct=False):
    if v is None:
        return '-'
    return f'{100 * v:.1f}%' if pct else f'{v:.3f}'


def table1(rows):
    """rows: [(label, count, summary)] -> markdown lines of Table I's columns."""
    out = ['| | n | ' + ' | '.join(NAMES) + ' |', '|---|---:|' + '---:|' * len(NAMES)]
    for label, s in rows:
        out.append(f"| {label} | {s['count']} | " + ' | '.join(fmt(s[c]) for c in COLS) + ' |')
    return out


def plaus_rows(rows):
    out = ['| | n | acc > 10 m/s² @0.1 s | @0.5 s | yaw | off-road | wiggle mean / median (rad) |',
           '|---|---:|---:|---:|---:|---:|---:|']
    for label, s in rows:
        out.append(f"| {label} | {s['count']} | {fmt(s['accel_share_10hz'], True)} | "
                   f"{fmt(s['accel_share_2hz'], True)} | {fmt(s['yaw_share'], True)} | "
                   f"{fmt(s['off_road_share'], True)} | {fmt(s['wiggle_mean_rad'])} / "
                   f"{fmt(s['wiggle_median_rad'])} |")
    return out


def gain(lgt, base):
    return f'{100 * (1 - lgt / base):+.0f}%' if base > 0 else '-'


def targets(ev, runs):
    """The issue's targets on the held-out networks -> markdown lines (open and closed loop)."""
    preds = ev['predictors']
    scen_names = sorted(preds['lgt'].get('by_scenario', {}))
    # Every place a target is checked: (label, {predictor: summary}, plausibility or None).
    opened = [(s, {p: preds[p]['by_scenario'][s] for p in preds},
               {p: preds[p]['plausibility_by_scenario'].get(s) for p in preds})
              for s in scen_names]
    closed = [(s, {p: r['overall'] for p, r in by.items()},
               {p: r['plausibility'] for p, r in by.items()})
              for s, by in sorted(runs.items()) if 'lgt' in by]

    def vs_baseline(places, key):
        cells, ok = [], True
        for s, m, _ in places:
            b = min(m[p][key] for p in m if p != 'lgt')
            good = m['lgt'][key] <= 0.7 * b
            ok &= good
            cells.append(f"{s} {m['lgt'][key]:.2f} vs {b:.2f} ({gain(m['lgt'][key], b)})"
                         + ('' if good else ' **no**'))
        return ', '.join(cells), ok

    def classes(groups):
        cells, ok = [], True
        for s, by in groups:
            for mnv, lg in by['lgt'].items():
                if lg['count'] <= 200:
                    continue
                for key in ['min_fde6', 'b_min_fde6']:
                    b = min(by[p][mnv][key] for p in by if p != 'lgt' and mnv in by[p])
                    if lg[key] > 0.7 * b:
                        ok = False
                        cells.append(f"**{s}{mnv} {key} {lg[key]:.2f} vs {b:.2f} "
                                     f"({gain(lg[key], b)})**")
        return ('every class yes' if ok else '; '.join(cells)), ok

    def vs_lane(places, key, fmtv):
        cells, ok = [], True
        for s, m, _ in places:
            good = m['lgt'][key] < m['lane'][key]
            ok &= good
            cells.append(f"{s} {fmtv(m['lgt'][key])} vs {fmtv(m['lane'][key])}"
                         + ('' if good else ' **no**'))
        return ', '.join(cells), ok

    def mr6(places):
        cells = [f"{s} {m['lgt']['mr6']:.3f}" + ('' if m['lgt']['mr6'] <= 0.2 else ' **no**')
                 for s, m, _ in places]
        return ', '.join(cells), all(m['lgt']['mr6'] <= 0.2 for _, m, _ in places)

    def plaus(places, test, show):
        cells, ok = [], True
        for s, _, pl in places:
            lg, tr = pl['lgt']['modes'], pl['lgt']['truth']
            lane = pl['lane']['modes'] if pl.get('lane') else None
            good = test(lg, tr, lane)
            ok &= good
            cells.append(f'{s} {show(lg, tr, lane)}' + ('' if good else ' **no**'))
        return ', '.join(cells), ok

    def p100(v):
        return f'{100 * v:.1f} %'

    def off_road(modes):
        if not modes:
            return '-'
        # The count too: shares of a few modes in 10^5 all print as 0.00 %.
        n = round(modes['off_road_share'] * modes['off_road_count'])
        return f"{100 * modes['off_road_share']:.4f} % ({n} of {modes['off_road_count']})"

    rows = [
        ('minFDE6 ≥ 30 % below the better baseline, each network',
         vs_baseline(opened, 'min_fde6'), vs_baseline(closed, 'min_fde6')),
        ('b-minFDE6 ≥ 30 % below, each network',
         vs_baseline(opened, 'b_min_fde6'), vs_baseline(closed, 'b_min_fde6')),
        ('the same for every manoeuvre class with > 200 samples',
         classes([('', {p: preds[p]['by_maneuver'] for p in preds})]),
         classes([(f'{s} ', {p: r.get('by_maneuver', {}) for p, r in by.items()})
                  for s, by in sorted(runs.items()) if 'lgt' in by])),
        ('minFDE1 below lane following', vs_lane(opened, 'min_fde1', lambda v: f'{v:.2f}'),
         vs_lane(closed, 'min_fde1', lambda v: f'{v:.2f}')),
        ('MR1 below lane following', vs_lane(opened, 'mr1', lambda v: f'{v:.3f}'),
         vs_lane(closed, 'mr1', lambda v: f'{v:.3f}')),
        ('MR6 ≤ 0.20', mr6(opened), mr6(closed)),
    ]
    wig = (lambda lg, tr, _: lg['wiggle_mean_rad'] <= 2 * tr['wiggle_mean_rad'],
           lambda lg, tr, _: f"{lg['wiggle_mean_rad']:.3f} vs {tr['wiggle_mean_rad']:.3f}")
    acc = (lambda lg, tr, _: lg['accel_share_10hz'] <= tr['accel_share_10hz'] + 0.05 and
           lg['accel_share_2hz'] <= tr['accel_share_2hz'] + 0.05,
           lambda lg, tr, _: f"{p100(lg['accel_share_10hz'])} / {p100(lg['accel_share_2hz'])} vs "
                             f"{p100(tr['accel_share_10hz'])} / {p100(tr['accel_share_2hz'])}")
    off = (lambda lg, tr, lane: lane is None or lg['off_road_share'] <= lane['off_road_share'],
           lambda lg, tr, lane: f"{off_road(lg)} vs {off_road(lane)}")
    for label, (test, show) in [('wiggle ≤ 2 x truth', wig),
                                ('acceleration shares (0.1 s / 0.5 s) ≤ truth + 5 points', acc),
                                ('off-road share of all modes ≤ lane following\'s', off)]:
        rows.append((label, plaus(opened, test, show), plaus(closed, test, show)))
    out = ['| target | open loop (`lgt eval`) | closed loop (`lgt run`) | met |',
           '|---|---|---|---|']
    for label, (o, ook), (c, cok) in rows:
        out.append(f"| {label} | {o} | {c} | {'yes' if ook and cok else '**no**'} |")
    return out


def across_seeds(seeds):
    """One table per scenario: LGT's figures and its gain over the better baseline at each
    seed, then their mean and standard deviation (and MR6 pooled over all forecasts)."""
    L = ['\n## Closed loop across seeds (`lgt run --seed S`, whole scenario)\n',
         'The same scenario and demand, SUMO seeded differently: how much one run\'s figures '
         'move. Gains as above (against the better of lane following and constant velocity, '
         'at the same seed).\n']
    for scen, by_seed in sorted(seeds.items()):
        rows = []
        for seed, by in sorted(by_seed.items()):
            if 'lgt' not in by:
                continue
            lg = by['lgt']['overall']
            base = [by[p]['overall'] for p in ['lane', 'cv'] if p in by]
            # The least gain over the better baseline of any manoeuvre class with more than
            # 200 forecasts, minFDE6 or b-minFDE6 (the target asks 30 %).
            least = None
            for mnv, v in by['lgt'].get('by_maneuver', {}).items():
                others = [by[p]['by_maneuver'][mnv] for p in ['lane', 'cv']
                          if mnv in by.get(p, {}).get('by_maneuver', {})]
                if v['count'] <= 200 or not others:
                    continue
                for key in ['min_fde6', 'b_min_fde6']:
                    g = 1 - v[key] / min(o[key] for o in others)
                    if least is None or g < least[0]:
                        least = (g, mnv)
            rows.append((seed, lg, base, by.get('lane', {}).get('overall'), least))
        if not rows:
            continue
        L.append(f'\n**{scen}**\n')
        L.append('| seed | n | b-minFDE6 | minFDE6 | MR6 | minFDE1 | MR1 | minFDE6 gain | '
                 'b-minFDE6 gain | least gain of a class > 200 | lane minFDE1 / MR1 |')
        L.append('|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|')
        for seed, lg, base, lane, least in rows:
            g6 = gain(lg['min_fde6'], min(b['min_fde6'] for b in base)) if base else '-'
            gb = gain(lg['b_min_fde6'], min(b['b_min_fde6'] for b in base)) if base else '-'
            ln = f"{lane['min_fde1']:.3f} / {lane['mr1']:.3f}" if lane else '-'
            lc = f'{100 * least[0]:+.0f}% ({least[1]})' if least else '-'
            L.append(f"| {seed} | {lg['count']} | {lg['b_min_fde6']:.3f} | {lg['min_fde6']:.3f} | "
                     f"{lg['mr6']:.4f} | {lg['min_fde1']:.3f} | {lg['mr1']:.3f} | {g6} | {gb} | "
                     f"{lc} | {ln} |")
        if len(rows) > 1:
            def spread(key, digits):
                v = [r[1][key] for r in rows]
                return f'{statistics.mean(v):.{digits}f} ± {statistics.stdev(v):.{digits}f}'
            n = sum(r[1]['count'] for r in rows)
            pooled = sum(r[1]['mr6'] * r[1]['count'] for r in rows) / n
            L.append(f"| mean ± sd ({len(rows)} seeds) | {n} | {spread('b_min_fde6', 3)} | "
                     f"{spread('min_fde6', 3)} | {spread('mr6', 4)} | {spread('min_fde1', 3)} | "
                     f"{spread('mr1', 3)} | | | | |")
            met = sum(1 for r in rows if r[1]['mr6'] <= 0.2)
            L.append(f"\nMR6 ≤ 0.20 at {met} of {len(rows)} seeds; pooled over the {n} forecasts "
                     f"MR6 {pooled:.4f}.")
    return L


def main(eval_json, ckpt, runs_dir, out_md, out_json, header, appendix=None):
    ev = json.load(open(eval_json))
    hdr = checkpoint_header(ckpt)
    st = hdr['train_state']
    runs, seeds = {}, {}
    for d in sorted(os.listdir(runs_dir)):
        m = os.path.join(runs_dir, d, 'metrics.json')
        if os.path.exists(m):
            seeded = re.fullmatch(r'(.+)-([^-]+)-s(\d+)', d)
            if seeded:
                scen, pred, seed = seeded.group(1), seeded.group(2), int(seeded.group(3))
                seeds.setdefault(scen, {}).setdefault(seed, {})[pred] = json.load(open(m))
            else:
                scen, pred = d.rsplit('-', 1)
                runs.setdefault(scen, {})[pred] = json.load(open(m))
    preds = list(ev['predictors'])
    L = ['# LGT on held-out real road networks\n', header.strip() + '\n']

    L.append('## Open loop (`lgt eval`, held-out shards)\n')
    L.append(f"{ev['manifest']['samples']} samples (every {ev['manifest'].get('every', 1)}th of "
             f"each shard of {', '.join(ev['manifest']['data'])}).\n")
    L += table1([(p, ev['predictors'][p]['overall']) for p in preds])
    scen_names = sorted(ev['predictors'][preds[0]].get('by_scenario', {}))
    for s in scen_names:
        L.append(f'\n**{s}**\n')
        L += table1([(p, ev['predictors'][p]['by_scenario'][s]) for p in preds])
    if 'lgt' in preds:
        L.append("\nHow much lower LGT's error is than the better baseline's (negative = LGT is worse):\n")
        L.append('| scenario | minFDE6 | b-minFDE6 | minFDE1 vs lane |')
        L.append('|---|---:|---:|---:|')
        for s in ['(all)'] + scen_names:
            get = (lambda p: ev['predictors'][p]['overall']) if s == '(all)' else \
                (lambda p: ev['predictors'][p]['by_scenario'][s])
            base = [get(p) for p in preds if p != 'lgt']
            lg = get('lgt')
            L.append(f"| {s} | {gain(lg['min_fde6'], min(b['min_fde6'] for b in base))} | "
                     f"{gain(lg['b_min_fde6'], min(b['b_min_fde6'] for b in base))} | "
                     f"{gain(lg['min_fde1'], get('lane')['min_fde1']) if 'lane' in preds else '-'} |")

    turns = [t for t in ['straight', 'turn_left', 'turn_right', 'stationary']
             if t in ev['predictors'][preds[0]].get('by_maneuver', {})]
    if turns:
        L.append('\n**By manoeuvre** (from the true future alone: the direction of its last metre against the heading at t0, '
                 'a turn beyond 45 degrees; shards record no lanes along the future)\n')
        L += table1([(f'{t} · {p}', ev['predictors'][p]['by_maneuver'][t])
                     for t in turns for p in preds if t in ev['predictors'][p].get('by_maneuver', {})])
    L.append('\n### Plausibility (open loop; definitions in docs/formats.md)\n')
    rows = []
    for p in preds:
        pl = ev['predictors'][p]['plausibility']
        rows += [(f'{p}, all modes', pl['modes']), (f'{p}, most probable', pl['top_mode'])]
    rows.append(('truth', ev['predictors'][preds[0]]['plausibility']['truth']))
    L += plaus_rows(rows)
    for s in scen_names:
        rows = []
        for p in preds:
            pl = ev['predictors'][p].get('plausibility_by_scenario', {}).get(s)
            if pl:
                rows.append((f'{p}, all modes', pl['modes']))
        pl = ev['predictors'][preds[0]].get('plausibility_by_scenario', {}).get(s)
        if pl:
            rows.append(('truth', pl['truth']))
            L.append(f'\n**{s}**\n')
            L += plaus_rows(rows)

    L.append('\n### Calibration (open loop)\n')
    L.append('Modes binned by predicted probability: mean p -> how often a mode of the bin was '
             'the min-FDE mode (count). ECE = count-weighted |mean p - frequency|.\n')
    for p in preds:
        c = ev['predictors'][p]['calibration']
        bins = ' · '.join(f"{b['mean_p']:.2f}→{b['best_freq']:.2f} ({b['count']})"
                          for b in c['bins'] if b['count'] > 0)
        L.append(f"- **{p}**: ECE {c['ece']:.3f}; most probable mode: mean p {c['top_mean_p']:.2f}, "
                 f"the best one {c['top_best_freq']:.2f} of the time. Bins: {bins}")

    if runs:
        L.append('\n## Closed loop (`lgt run`, whole scenario, seed 42)\n')
        for scen, by_pred in sorted(runs.items()):
            order = [p for p in ['lgt', 'lane', 'cv'] if p in by_pred]
            L.append(f'\n**{scen}**\n')
            rows = [(p, by_pred[p]['overall']) for p in order]
            for mnv in MANEUVERS:
                for p in order:
                    s = by_pred[p].get('by_maneuver', {}).get(mnv)
                    if s:
                        rows.append((f'{mnv} · {p}', s))
            L += table1(rows)
            L.append('')
            prow = []
            for p in order:
                prow.append((f'{p}, all modes', by_pred[p]['plausibility']['modes']))
            prow.append(('truth', by_pred[order[0]]['plausibility']['truth']))
            L += plaus_rows(prow)

    if seeds:
        L += across_seeds(seeds)

    L.append('\n## Training\n')
    ranks = st.get('world_size', 1)
    share = f" (rank 0's share of {ranks} data-parallel ranks)" if ranks > 1 else ''
    batch = f"{st['batch_size']} per rank" if ranks > 1 else f"{st['batch_size']}"
    L.append(f"- {st['train_samples']} training samples{share}, validation subset "
             f"{st['val_samples']}; {st['epochs_done']} epochs, {st['samples_seen']} samples seen in "
             f"{st['elapsed_s'] / 60:.1f} min of training (forward/backward/step; loading and "
             f"validation not included): **{st['samples_per_s']:.0f} samples/s**, batch "
             f"{batch}; stopped by the time budget: {st['stopped_by_time']}")
    L.append(f"- shipped weights = best validation brier-minFDE6 "
             f"({st.get('best_val_b_min_fde6', float('nan')):.3f} m)\n")
    L.append('| epoch | lr | train loss | val b-minFDE6 | val minFDE6 | val MR6 | val minFDE1 | '
             'samples/s | trained min |')
    L.append('|---:|---:|---:|---:|---:|---:|---:|---:|---:|')
    for e in st['history']:
        L.append(f"| {e['epoch']} | {e['lr']:.0e} | {e['train_loss']:.3f} | "
                 f"{e.get('val_b_min_fde6', 0):.3f} | {e['val_min_fde6']:.3f} | {e['val_mr6']:.3f} | "
                 f"{e['val_min_fde1']:.3f} | {e['samples_per_s']:.0f} | {e['elapsed_s'] / 60:.1f} |")

    if 'lgt' in preds and 'lane' in preds:
        L.append("\n## Against the issue's targets (held-out networks)\n")
        L.append("Percentages: how much lower LGT's error is than the baseline's, as above "
                 "(negative = higher).\n")
        L += targets(ev, runs)
    if appendix:
        L.append('\n' + open(appendix).read().strip())

    ev['training'] = {'checkpoint': ckpt, 'model_options': hdr['model_options'],
                      'feature_options': hdr['feature_options'], 'train_state': st}
    ev['closed_loop'] = runs
    if seeds:
        # The figures the table shows, per seed and predictor (the whole metrics.json of 30
        # runs would be four times the rest of this file).
        keep = ['overall', 'by_maneuver', 'by_history']
        ev['closed_loop_seeds'] = {
            scen: {str(seed): {p: {k: r[k] for k in keep if k in r} |
                               {'command': r['manifest'].get('command'),
                                'git_revision': r['manifest'].get('git_revision')}
                               for p, r in by.items()}
                   for seed, by in by_seed.items()}
            for scen, by_seed in seeds.items()}
    for path, text in [(out_json, json.dumps(ev, indent=1)), (out_md, '\n'.join(L) + '\n')]:
        with open(path + '.tmp', 'w') as f:
            f.write(text)
        os.replace(path + '.tmp', path)


if __name__ == '__main__':
    if len(sys.argv) not in (7, 8):
        sys.exit(__doc__)
    main(*sys.argv[1:])
