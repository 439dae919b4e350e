#!/usr/bin/env python3
"""Which sounding robots a localiser finds: detection rate by loudness and by angular crowding.

usage: doa_misses.py SEQ MATCHES_TXT [--from S]

SEQ is a simulated sequence (objects/<id>.txt), MATCHES_TXT every true direction with the peak
assigned to it, from `doaslam eval doa SEQ doa.txt --matches MATCHES_TXT` on the peaks of
`doaslam doa SEQ --sources robots -o doa.txt` (one-to-one per frame, Hungarian method, within
eval's gate). Frames before --from (1 s after the first) are left out, the localiser's warm-up.
A robot's direct-path level is taken as its speed over its range (its noise amplitude scales
with speed, ALGORITHMS.md §7.4; the direct path falls as 1/r), in dB relative to the loudest
robot sounding in that frame. Prints Markdown tables; bad input exits with 2 naming the file and
line. Python standard library only.
"""
import argparse
import bisect
import collections
import math
import os
import sys

LEVEL_BINS = [('loudest', 0.0, math.inf), ('0 to -3 dB', -3.0, 0.0), ('-3 to -6 dB', -6.0, -3.0),
              ('-6 to -10 dB', -10.0, -6.0), ('below -10 dB', -math.inf, -10.0)]
SEPARATION_BINS = [('< 15°', 0.0, 15.0), ('15–30°', 15.0, 30.0), ('30–60°', 30.0, 60.0),
                   ('≥ 60°', 60.0, math.inf), ('no other robot sounding', math.inf, math.inf)]


def fail(message):
    print(f'doa_misses.py: {message}', file=sys.stderr)
    sys.exit(2)


def data_rows(path, columns, expected, missing_last=False):
    """The numbers of every data line of PATH (at least COLUMNS of them); with MISSING_LAST the
    last of them may be '-', read as None."""
    with open(path, encoding='utf-8') as f:
        for number, line in enumerate(f, 1):
            if not line.strip() or line.startswith('#'):
                continue
            cells = line.split()[:columns]
            try:
                row = [None if missing_last and k == columns - 1 and v == '-' else float(v)
                       for k, v in enumerate(cells)]
            except ValueError:
                row = []
            if len(row) < columns or not all(v is None or math.isfinite(v) for v in row):
                fail(f"{path}:{number}: expected '{expected}'")
            yield row


def read_speeds(seq):
    """Speed of every object at its pose timestamps, by central differences."""
    speeds = {}
    folder = os.path.join(seq, 'objects')
    for name in sorted(os.listdir(folder)):
        if not name.endswith('.txt'):
            continue
        path = os.path.join(folder, name)
        rows = list(data_rows(path, 4, 'timestamp tx ty tz qx qy qz qw'))
        t_s = [r[0] for r in rows]
        if not name[:-4].isdigit() or not rows or any(b <= a for a, b in zip(t_s, t_s[1:])):
            fail(f'{path}: expected objects/<integer id>.txt with poses at increasing timestamps')
        speed = [0.0] * len(rows)
        for k in range(1, len(rows) - 1):
            speed[k] = math.dist(rows[k + 1][1:], rows[k - 1][1:]) / (t_s[k + 1] - t_s[k - 1])
        if len(rows) > 2:
            speed[0], speed[-1] = speed[1], speed[-2]
        speeds[int(name[:-4])] = (t_s, speed)
    return speeds


def angle_deg(a, b):
    return abs((a - b + 180.0) % 360.0 - 180.0)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('seq')
    parser.add_argument('matches_txt')
    parser.add_argument('--from', dest='from_s', type=float, default=1.0,
                        help='seconds after the first frame (default 1)')
    args = parser.parse_args()
    try:
        report(args)
    except OSError as error:
        fail(f'{error.filename}: {error.strerror}')


def report(args):
    speeds = read_speeds(args.seq)
    frames = collections.defaultdict(list)  # t_s -> [(source id, azimuth_deg, range_m, found)]
    for t_s, source, azimuth_deg, _, range_m, estimate_deg in data_rows(
            args.matches_txt, 6,
            'timestamp source_id azimuth_deg elevation_deg range_m estimate_deg|-', True):
        if int(source) not in speeds or range_m <= 0.0:
            fail(f'{args.matches_txt}: source {int(source)} at t = {t_s} has no '
                 f'objects/<id>.txt in {args.seq} or a range of {range_m} m')
        frames[t_s].append((int(source), azimuth_deg, range_m, estimate_deg is not None))
    if not frames:
        fail(f'{args.matches_txt}: no true direction')
    start_s = min(frames) + args.from_s

    found_by_level, count_by_level = collections.Counter(), collections.Counter()
    found_by_sep, count_by_sep = collections.Counter(), collections.Counter()
    for t_s, sources in frames.items():
        if t_s < start_s:
            continue
        level_db = {}
        for source, _, range_m, _ in sources:
            times, speed = speeds[source]
            k = min(bisect.bisect_left(times, t_s), len(times) - 1)
            level_db[source] = 20.0 * math.log10(max(speed[k], 1e-6) / range_m)
        loudest_db = max(level_db.values())
        for source, az, _, found in sources:
            relative_db = level_db[source] - loudest_db
            level = next(name for name, lo, hi in LEVEL_BINS
                         if (name == 'loudest' and relative_db == 0.0) or lo <= relative_db < hi)
            others = [angle_deg(az, az2) for s2, az2, _, _ in sources if s2 != source]
            separation = min(others) if others else math.inf
            sep = next(name for name, lo, hi in SEPARATION_BINS
                       if lo <= separation < hi or separation == lo)
            for counts, hits, key in ((count_by_level, found_by_level, level),
                                      (count_by_sep, found_by_sep, sep)):
                counts[key] += 1
                hits[key] += found

    total = sum(count_by_level.values())
    if not total:
        fail(f'{args.matches_txt}: no true direction from {start_s} s on (--from {args.from_s})')
    found_share = 100.0 * sum(found_by_level.values()) / total
    print(f'{os.path.basename(os.path.normpath(args.seq))}: {found_share:.1f} % of {total} true '
          f'directions found\n')
    for title, bins, counts, hits in (('level against the loudest', LEVEL_BINS, count_by_level,
                                       found_by_level),
                                      ('nearest other robot', SEPARATION_BINS, count_by_sep,
                                       found_by_sep)):
        print(f'| {title} | true directions | found (%) |\n|---|---:|---:|')
        for name, _, _ in bins:
            if counts[name]:
                print(f'| {name} | {counts[name]} | {100.0 * hits[name] / counts[name]:.1f} |')
        print()


if __name__ == '__main__':
    main()
