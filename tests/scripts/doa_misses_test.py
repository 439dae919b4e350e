#!/usr/bin/env python3
"""Tests of scripts/doa_misses.py on small hand-made sequences (Python standard library only)."""
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(__file__), '..', '..', 'scripts', 'doa_misses.py')
HOP_S = 0.008


def write(path, lines):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, 'w', encoding='utf-8') as f:
        f.write('\n'.join(lines) + '\n')


def make_sequence(folder, sources, frames, found):
    """sources: {id: (azimuth_deg, range_m, speed_m_s)}, every one sounding in every frame;
    found(source, k) whether frame k's direction of source has an estimate. Writes the objects
    and the matches file `doaslam eval doa --matches` would write; returns its path."""
    for source, (_, _, speed) in sources.items():
        write(os.path.join(folder, 'objects', f'{source}.txt'),
              ['# timestamp tx ty tz qx qy qz qw'] +
              [f'{k / 30.0} {speed * k / 30.0} {source} 0.18 0 0 0 1' for k in range(200)])
    matches = os.path.join(folder, 'matches.txt')
    write(matches, ['# timestamp source_id azimuth_deg elevation_deg range_m estimate_deg'] +
          [f'{HOP_S * k:.6f} {source} {az} 0 {r} {az + 1.0 if found(source, k) else "-"}'
           for k in range(1, frames + 1) for source, (az, r, _) in sources.items()])
    return matches


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


def table_row(output, name):
    line = next(line for line in output.splitlines() if line.startswith(f'| {name} |'))
    return [cell.strip() for cell in line.strip('|').split('|')][1:]


class DoaMisses(unittest.TestCase):
    def test_counts_found_directions_by_level_and_separation(self):
        with tempfile.TemporaryDirectory() as folder:
            # source 2 drives at half the speed of source 1 at the same range: 6.02 dB quieter;
            # it is found in odd frames only
            matches = make_sequence(folder, {1: (0.0, 1.0, 0.5), 2: (90.0, 1.0, 0.25)}, 500,
                                    lambda source, k: source == 1 or k % 2 == 1)
            result = run(folder, matches)
            self.assertEqual(result.returncode, 0, result.stderr)
            # frames from 1.008 s on: k = 126..500, 375 frames of two sources
            self.assertEqual(table_row(result.stdout, 'loudest'), ['375', '100.0'])
            self.assertEqual(table_row(result.stdout, '-6 to -10 dB'), ['375', '49.9'])  # the 187 odd k
            self.assertEqual(table_row(result.stdout, '≥ 60°'), ['750', '74.9'])
            self.assertIn('74.9 % of 750 true directions', result.stdout)

    def test_close_sources_count_as_crowded_and_from_leaves_out_the_warm_up(self):
        with tempfile.TemporaryDirectory() as folder:
            # 10° apart and equally loud (both count as the loudest); source 2 is found only
            # in the first 100 frames
            matches = make_sequence(folder, {1: (0.0, 1.0, 0.3), 2: (10.0, 1.0, 0.3)}, 250,
                                    lambda source, k: source == 1 or k <= 100)
            result = run(folder, matches, '--from', '0')
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertEqual(table_row(result.stdout, '< 15°'), ['500', '70.0'])
            self.assertEqual(table_row(result.stdout, 'loudest'), ['500', '70.0'])
            # from 0.808 s on (k = 101..250) source 2 is never found
            result = run(folder, matches, '--from', '0.8')
            self.assertEqual(table_row(result.stdout, '< 15°'), ['300', '50.0'])
            result = run(folder, matches, '--from', '5')
            self.assertEqual(result.returncode, 2)
            self.assertIn('no true direction from 5.008 s on (--from 5.0)', result.stderr)

    def test_a_lone_robot_has_no_other_robot_near_it(self):
        with tempfile.TemporaryDirectory() as folder:
            # one sounding robot (the mo scenes' AGV), found in every frame
            matches = make_sequence(folder, {1: (30.0, 2.0, 0.4)}, 250, lambda source, k: True)
            result = run(folder, matches)
            self.assertEqual(result.returncode, 0, result.stderr)
            # frames from 1.008 s on: k = 126..250
            self.assertEqual(table_row(result.stdout, 'no other robot sounding'), ['125', '100.0'])
            self.assertEqual(table_row(result.stdout, 'loudest'), ['125', '100.0'])

    def test_bad_input_names_the_file_and_line_and_exits_with_2(self):
        with tempfile.TemporaryDirectory() as folder:
            matches = make_sequence(folder, {1: (0.0, 1.0, 0.3)}, 10, lambda source, k: True)
            write(matches, ['# timestamp source_id azimuth_deg elevation_deg range_m estimate_deg',
                            '0.008 1 0 0 1 north'])
            result = run(folder, matches)
            self.assertEqual(result.returncode, 2)
            self.assertIn(f"{matches}:2: expected 'timestamp source_id azimuth_deg elevation_deg "
                          "range_m estimate_deg|-'", result.stderr)
            result = run(folder, os.path.join(folder, 'missing.txt'))
            self.assertEqual(result.returncode, 2)
            self.assertIn('missing.txt: No such file or directory', result.stderr)
            write(matches, ['0.008 7 0 0 1 -'])
            result = run(folder, matches)
            self.assertEqual(result.returncode, 2)
            self.assertIn('source 7 at t = 0.008 has no objects/<id>.txt', result.stderr)


if __name__ == '__main__':
    unittest.main()
