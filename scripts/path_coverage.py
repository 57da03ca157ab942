#!/usr/bin/env python3
"""How often a sample's true 6 s endpoint lies near one of its candidate paths: the reach of
the LGT lane decoder on a dataset (a mode can leave its path by at most 2 m).

    scripts/path_coverage.py [--every N] SHARD.lgtds ...

Reads dataset shards of format versions 3 to 8 (lgt collect; they differ in the number of
values per path after the seven read here) and prints per shard the number of
samples looked at (every Nth, default 10), the mean number of candidate paths, the share
of samples whose endpoint is more than 1, 2 and 4 m from every path, and how often the
own-lane path has a red or amber light, or another vehicle, within 50 m ahead.
"""
import argparse, json, math, struct


def samples(path, every):
    data = open(path, 'rb').read()
    if data[:8] != b'LGTDSHRD':
        raise SystemExit(f'{path}: not an lgt dataset shard')
    version, n = struct.unpack_from('<II', data, 8)
    if version not in (3, 4, 5, 6, 7, 8):
        raise SystemExit(f'{path}: format version {version}, this script reads versions 3 to 8')
    head = json.loads(data[16:16 + n])
    pos = 16 + n
    for i in range(head['count']):
        length = struct.unpack_from('<I', data, pos)[0]
        rec = data[pos + 4:pos + 4 + length]
        pos += 4 + length + 8
        if i % every:
            continue
        p = 4 + struct.unpack_from('<I', rec, 0)[0] + 24  # meta JSON, frame
        A, T, L, P, H = struct.unpack_from('<5i', rec, p)
        p += 20 + 4 * (A * T * 8 + L * P * 11 + L)
        p += 4 + 10 * struct.unpack_from('<I', rec, p)[0]  # relations
        p += 4 + 5 * struct.unpack_from('<I', rec, p)[0]   # lateral marks
        end = struct.unpack_from('<2f', rec, p + 8 * (H - 1))
        p += 8 * H
        M, N = struct.unpack_from('<II', rec, p)
        p += 12
        pts = struct.unpack_from(f'<{M * N * 4}f', rec, p)
        # The own-lane path's first seven values: kind, offset, prior, stop distance and
        # aspect, leader distance and speed (versions 4 to 8 append more).
        info = struct.unpack_from('<7f', rec, p + 4 * M * N * 4) if M else (0.0,) * 3 + (1e9,) * 4
        yield end, [[(pts[(m * N + k) * 4], pts[(m * N + k) * 4 + 1]) for k in range(N)]
                    for m in range(M)], info


def distance(q, line):
    best = math.inf
    for (ax, ay), (bx, by) in zip(line, line[1:]):
        dx, dy = bx - ax, by - ay
        t = max(0.0, min(1.0, ((q[0] - ax) * dx + (q[1] - ay) * dy) / max(dx * dx + dy * dy, 1e-9)))
        best = min(best, math.hypot(ax + t * dx - q[0], ay + t * dy - q[1]))
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--every', type=int, default=10)
    ap.add_argument('shards', nargs='+')
    a = ap.parse_args()
    print('shard | n | paths per sample | endpoint > 1 m | > 2 m | > 4 m from every path'
          ' | light within 50 m | leader within 50 m')
    for shard in a.shards:
        d, paths, light, leader = [], 0, 0, 0
        for end, lines, own in samples(shard, a.every):
            d.append(min(distance(end, l) for l in lines) if lines else math.inf)
            paths += len(lines)
            light += own[4] > 0 and own[3] < 50
            leader += own[5] < 50
        n = max(len(d), 1)
        share = lambda r: sum(x > r for x in d) / n
        print(f'{shard} | {len(d)} | {paths / n:.2f} | {share(1):.3f} | {share(2):.3f} |'
              f' {share(4):.3f} | {light / n:.3f} | {leader / n:.3f}')

if __name__ == '__main__':
    main()
