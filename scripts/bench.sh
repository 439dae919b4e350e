#!/usr/bin/env bash
# Runs every Google Benchmark program (medians of 3 repetitions) and writes
# bench/results/latest.json (all results with machine facts) and bench/results/latest.md.
# `scripts/bench.sh --smoke` runs each benchmark once with a minimal time (used by the tests).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

out=bench/results
mkdir -p "$out"
benches=(doa_bench vo_bench sim_bench render_bench)
if [[ ${1:-} == --smoke ]]; then
  for b in "${benches[@]}"; do
    build/bench/$b --benchmark_min_time=0.001 >"$out/$b.smoke.log" 2>&1 ||
      { cat "$out/$b.smoke.log"; echo "bench: $b failed" >&2; exit 1; }
    echo "bench: $b ran"
  done
  exit 0
fi

for b in "${benches[@]}"; do
  echo "== $b"
  build/bench/$b --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_out="$out/$b.json.tmp" --benchmark_out_format=json
  mv "$out/$b.json.tmp" "$out/$b.json"
done

python3 - "$out" "${benches[@]}" <<'PY'
import json, os, platform, subprocess, sys, datetime
out, names = sys.argv[1], sys.argv[2:]
cpu = next((l.split(':', 1)[1].strip() for l in open('/proc/cpuinfo') if l.startswith('model name')), '?')
compiler = subprocess.run(['c++', '--version'], capture_output=True, text=True).stdout.splitlines()[0]
machine = {'cpu': cpu, 'cores': os.cpu_count(), 'compiler': compiler, 'build': 'Release',
           'date': datetime.datetime.now().isoformat(timespec='seconds'), 'kernel': platform.release()}
rows, merged = [], {'machine': machine, 'benchmarks': []}
for n in names:
    data = json.load(open(f'{out}/{n}.json'))
    for b in data['benchmarks']:
        if b.get('aggregate_name') != 'median':
            continue
        merged['benchmarks'].append(dict(b, program=n))
        extra = ', '.join(f'{k} {b[k]:.4g}' for k in b if k in ('items_per_second', 'rtf', 'us_per_bin'))
        rows.append(f"| {n} | {b['run_name']} | {b['real_time']:.4g} {b['time_unit']} | {b['cpu_time']:.4g} {b['time_unit']} | {b.get('label', '')} {extra} |")
tmp = f'{out}/latest.json.tmp'
json.dump(merged, open(tmp, 'w'), indent=1)
os.replace(tmp, f'{out}/latest.json')
md = [f"Benchmarks, median of 3, {machine['date']}, {cpu}, {machine['cores']} cores, {compiler}", '',
      '| program | benchmark | real time | CPU time | notes |', '|---|---|---:|---:|---|'] + rows
open(f'{out}/latest.md', 'w').write('\n'.join(md) + '\n')
print('\n'.join(md))
PY
