#!/usr/bin/env python3
"""Which sounding robots a localiser finds: detection rate by loudness and by angular crowding.

usage: doa_misses.py SEQ DOA_TXT [--gate DEG] [--from S]

SEQ is a simulated sequence (doa_groundtruth.txt, objects/<id>.txt), DOA_TXT the peaks of
`doaslam doa SEQ --sources robots -o DOA_TXT`. Every true direction of an audio frame is matched
to at most one peak of the DOA frame at the same time (within 4 ms), greedily, nearest pairs
first, within the gate (30° by default). `doaslam eval doa` assigns by the Hungarian method, which
can match a few more: on the built-in sp1, sp2 and sp4 with --from 0 this finds 41.6, 32.6 and
35.8 % of the true directions, eval doa 41.9, 33.2 and 35.8 %. Frames before --from (1 s) are
left out, the localiser's warm-up. A robot's direct-path level is taken as its speed over its
range (its noise amplitude scales with speed, ALGORITHMS.md §7.4; the direct path falls as 1/r),
in dB relative to the loudest robot sounding in that frame. Prints Markdown tables; bad input
exits with 2 naming the file and line. Python standard library only.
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
                   ('≥ 60°', 60.0, math.inf)]


def fail(message):
    print(f'doa_misses.py: {message}', file=sys.stderr)
    sys.exit(2)


def data_rows(path, columns, expected):
    """The numbers of every data line of PATH (at least COLUMNS of them)."""
    with open(path, encoding='utf-8') as f:
        for number, line in enumerate(f, 1):
            if not line.strip() or line.startswith('#'):
                continue
            try:
                row = [float(v) for v in line.split()[:columns]]
            except ValueError:
                row = []
            if len(row) < columns or not all(math.isfinite(v) for v in row):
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
    parser.add_argument('doa_txt')
    parser.add_argument('--gate', type=float, default=30.0, help='degrees (default 30)')
    parser.add_argument('--from', dest='from_s', type=float, default=1.0,
                        help='seconds after the first audio frame (default 1)')
    args = parser.parse_args()
    try:
        report(args)
    except OSError as error:
        fail(f'{error.filename}: {error.strerror}')


def report(args):
    speeds = read_speeds(args.seq)
    truths = collections.defaultdict(list)  # t_s -> [(source id, azimuth_deg, range_m)]
    truth_path = os.path.join(args.seq, 'doa_groundtruth.txt')
    for t_s, source, azimuth_deg, _, range_m in data_rows(
            truth_path, 5, 'timestamp source_id azimuth_deg elevation_deg range_m'):
        if int(source) not in speeds or range_m <= 0.0:
            fail(f'{truth_path}: source {int(source)} at t = {t_s} has no objects/<id>.txt '
                 f'or a range of {range_m} m')
        truths[t_s].append((int(source), azimuth_deg, range_m))
    peaks = collections.defaultdict(list)
    for t_s, azimuth_deg in data_rows(args.doa_txt, 2, 'timestamp_s azimuth_deg weight'):
        peaks[t_s].append(azimuth_deg)
    if not truths:
        fail(f'{truth_path}: no sounding source')
    peak_times = sorted(peaks)
    start_s = min(truths) + args.from_s

    found_by_level, count_by_level = collections.Counter(), collections.Counter()
    found_by_sep, count_by_sep = collections.Counter(), collections.Counter()
    for t_s, sources in truths.items():
        if t_s < start_s:
            continue
        j = bisect.bisect_left(peak_times, t_s - 0.004)
        frame_peaks = []
        while j < len(peak_times) and peak_times[j] <= t_s + 0.004:
            frame_peaks += peaks[peak_times[j]]
            j += 1
        level_db = {}
        for source, _, range_m in sources:
            times, speed = speeds[source]
            k = min(bisect.bisect_left(times, t_s), len(times) - 1)
            level_db[source] = 20.0 * math.log10(max(speed[k], 1e-6) / range_m)
        loudest_db = max(level_db.values())
        pairs = sorted((angle_deg(p, az), i, source) for i, p in enumerate(frame_peaks)
                       for source, az, _ in sources)
        used, found = set(), set()
        for distance, i, source in pairs:
            if distance <= args.gate and i not in used and source not in found:
                used.add(i)
                found.add(source)
        for source, az, _ in sources:
            relative_db = level_db[source] - loudest_db
            level = next(name for name, lo, hi in LEVEL_BINS
                         if (name == 'loudest' and relative_db == 0.0) or lo <= relative_db < hi)
            others = [angle_deg(az, az2) for s2, az2, _ in sources if s2 != source]
            separation = min(others) if others else math.inf
            sep = next(name for name, lo, hi in SEPARATION_BINS if lo <= separation < hi)
            for counts, hits, key in ((count_by_level, found_by_level, level),
                                      (count_by_sep, found_by_sep, sep)):
                counts[key] += 1
                hits[key] += source in found

    total = sum(count_by_level.values())
    found_share = 100.0 * sum(found_by_level.values()) / total
    print(f'{os.path.basename(os.path.normpath(args.seq))}: {found_share:.1f} % of {total} true '
          f'directions found (gate {args.gate:g}°)\n')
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
