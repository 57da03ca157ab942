#!/usr/bin/env python3
"""How often a sample's true 6 s endpoint lies near one of its candidate paths: the reach of
the LGT lane decoder on a dataset (a mode can leave its path by at most 2 m).

    scripts/path_coverage.py [--every N] SHARD.lgtds ...

Reads dataset shards of format version 2 (lgt collect) and prints per shard the number of
samples looked at (every Nth, default 10), the mean number of candidate paths, and the
share of samples whose endpoint is more than 1, 2 and 4 m from every path.
"""
import argparse, json, math, struct


def samples(path, every):
    data = open(path, 'rb').read()
    if data[:8] != b'LGTDSHRD':
        raise SystemExit(f'{path}: not an lgt dataset shard')
    version, n = struct.unpack_from('<II', data, 8)
    if version < 2:
        raise SystemExit(f'{path}: format version {version} has no candidate paths')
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
        p += 20 + 4 * (A * T * 8 + L * P * 8 + L)
        p += 4 + 10 * struct.unpack_from('<I', rec, p)[0]  # relations
        p += 4 + 5 * struct.unpack_from('<I', rec, p)[0]   # lateral marks
        end = struct.unpack_from('<2f', rec, p + 8 * (H - 1))
        p += 8 * H
        M, N = struct.unpack_from('<II', rec, p)
        p += 12
        pts = struct.unpack_from(f'<{M * N * 3}f', rec, p)
        yield end, [[(pts[(m * N + k) * 3], pts[(m * N + k) * 3 + 1]) for k in range(N)]
                    for m in range(M)]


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
    print('shard | n | paths per sample | endpoint > 1 m | > 2 m | > 4 m from every path')
    for shard in a.shards:
        d, paths = [], 0
        for end, lines in samples(shard, a.every):
            d.append(min(distance(end, l) for l in lines) if lines else math.inf)
            paths += len(lines)
        n = max(len(d), 1)
        share = lambda r: sum(x > r for x in d) / n
        print(f'{shard} | {len(d)} | {paths / n:.2f} | {share(1):.3f} | {share(2):.3f} | {share(4):.3f}')


if __name__ == '__main__':
    main()
