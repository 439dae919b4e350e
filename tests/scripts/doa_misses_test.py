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


def make_sequence(folder, sources, frames):
    """sources: {id: (azimuth_deg, range_m, speed_m_s)}; every source sounds in every frame."""
    for source, (_, _, speed) in sources.items():
        write(os.path.join(folder, 'objects', f'{source}.txt'),
              ['# timestamp tx ty tz qx qy qz qw'] +
              [f'{k / 30.0} {speed * k / 30.0} {source} 0.18 0 0 0 1' for k in range(200)])
    write(os.path.join(folder, 'doa_groundtruth.txt'),
          ['# timestamp source_id azimuth_deg elevation_deg range_m'] +
          [f'{HOP_S * k:.3f} {source} {az} 0 {r}' for k in range(1, frames + 1)
           for source, (az, r, _) in sources.items()])


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


def table_row(output, name):
    line = next(line for line in output.splitlines() if line.startswith(f'| {name} |'))
    return [cell.strip() for cell in line.strip('|').split('|')][1:]


class DoaMisses(unittest.TestCase):
    def test_counts_found_directions_by_level_and_separation(self):
        with tempfile.TemporaryDirectory() as folder:
            # source 2 drives at half the speed of source 1 at the same range: 6.02 dB quieter
            make_sequence(folder, {1: (0.0, 1.0, 0.5), 2: (90.0, 1.0, 0.25)}, frames=500)
            doa = os.path.join(folder, 'doa.txt')
            write(doa, ['# timestamp_s azimuth_deg weight'] +
                  [f'{HOP_S * k:.3f} 1.0 0.2' for k in range(1, 501)] +
                  [f'{HOP_S * k:.3f} 95.0 0.05' for k in range(1, 501, 2)] +   # every other frame
                  [f'{HOP_S * k:.3f} 180.0 0.05' for k in range(1, 501, 5)])  # false alarms
            result = run(folder, doa)
            self.assertEqual(result.returncode, 0, result.stderr)
            # frames from 1.008 s on: k = 126..500, 375 frames of two sources
            self.assertEqual(table_row(result.stdout, 'loudest'), ['375', '100.0'])
            self.assertEqual(table_row(result.stdout, '-6 to -10 dB'), ['375', '49.9'])  # the 187 odd k
            self.assertEqual(table_row(result.stdout, '≥ 60°'), ['750', '74.9'])
            self.assertIn('74.9 % of 750 true directions', result.stdout)

    def test_one_peak_finds_one_of_two_close_sources(self):
        with tempfile.TemporaryDirectory() as folder:
            make_sequence(folder, {1: (0.0, 1.0, 0.3), 2: (10.0, 1.0, 0.3)}, frames=250)
            doa = os.path.join(folder, 'doa.txt')
            write(doa, [f'{HOP_S * k:.3f} 5.0 0.2' for k in range(1, 251)])
            result = run(folder, doa)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertEqual(table_row(result.stdout, '< 15°'), ['250', '50.0'])
            # outside the gate nothing is found
            result = run(folder, doa, '--gate', '4')
            self.assertEqual(table_row(result.stdout, '< 15°'), ['250', '0.0'])

    def test_bad_input_names_the_file_and_line_and_exits_with_2(self):
        with tempfile.TemporaryDirectory() as folder:
            make_sequence(folder, {1: (0.0, 1.0, 0.3)}, frames=10)
            doa = os.path.join(folder, 'doa.txt')
            write(doa, ['# timestamp_s azimuth_deg weight', '0.008 north 0.2'])
            result = run(folder, doa)
            self.assertEqual(result.returncode, 2)
            self.assertIn(f"{doa}:2: expected 'timestamp_s azimuth_deg weight'", result.stderr)
            result = run(folder, os.path.join(folder, 'missing.txt'))
            self.assertEqual(result.returncode, 2)
            self.assertIn('missing.txt: No such file or directory', result.stderr)
            write(os.path.join(folder, 'doa_groundtruth.txt'), ['0.008 7 0 0 1'])
            result = run(folder, doa)
            self.assertEqual(result.returncode, 2)
            self.assertIn('source 7 at t = 0.008 has no objects/<id>.txt', result.stderr)


if __name__ == '__main__':
    unittest.main()
