#!/usr/bin/env bash
# Runs every Google Benchmark program (medians of 3 repetitions) and `doaslam bench` end to end on
# the simulated mo1, and writes bench/results/latest.json (all results with machine facts) and
# bench/results/latest.md.
#   scripts/bench.sh --smoke    every benchmark (scaling sweeps included) once with a minimal time,
#                               and `doaslam bench` on 1 s of mo1 (used by scripts/test.sh)
#   scripts/bench.sh --scaling  the BM_Scaling* sweeps only (medians of 3) into
#                               bench/results/scaling.json, plotted by scripts/plot_scaling.py into
#                               docs/images/perf_*.svg and summarised in bench/results/scaling.md
# DOASLAM_BUILD_DIR selects the build folder (default build/).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

build=${DOASLAM_BUILD_DIR:-build}
out=bench/results
mkdir -p "$out"
benches=(doa_bench vo_bench fusion_bench sim_bench render_bench)
mode=${1:-}
if [[ $# -gt 1 || ! $mode =~ ^(|--smoke|--scaling)$ ]]; then
  echo "bench.sh: unknown arguments '$*' (expected nothing, --smoke or --scaling)" >&2
  exit 2
fi

if [[ $mode == --smoke ]]; then
  for b in "${benches[@]}"; do
    "$build/bench/$b" --benchmark_min_time=0.001 >"$out/$b.smoke.log" 2>&1 ||
      { cat "$out/$b.smoke.log"; echo "bench: $b failed" >&2; exit 1; }
    echo "bench: $b ran"
  done
  "$build/apps/doaslam" bench --scenario mo1 --duration 1 --json >"$out/doaslam_bench.smoke.log" 2>&1 ||
    { cat "$out/doaslam_bench.smoke.log"; echo "bench: doaslam bench failed" >&2; exit 1; }
  echo "bench: doaslam bench ran"
  exit 0
fi

# medians of 3 of the benchmarks matching $1 in each of "${programs[@]}", into $out/<program>$2.json
run_programs() {
  local filter=$1 suffix=$2
  for b in "${programs[@]}"; do
    echo "== $b ($filter)"
    "$build/bench/$b" --benchmark_filter="$filter" --benchmark_repetitions=3 \
      --benchmark_report_aggregates_only=true \
      --benchmark_out="$out/$b$suffix.json.tmp" --benchmark_out_format=json
    mv "$out/$b$suffix.json.tmp" "$out/$b$suffix.json"
  done
}

# merge OUT_JSON SUFFIX E2E_JSON: the programs' medians with machine facts (and the `doaslam bench`
# JSON unless E2E_JSON is empty) into OUT_JSON and a Markdown table beside it
merge() {
  python3 - "$out" "$build/CMakeCache.txt" "$@" "${programs[@]}" <<'PY'
import json, os, platform, subprocess, sys, datetime
out, cache, target, suffix, e2e, names = (sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4],
                                          sys.argv[5], sys.argv[6:])
cpu = next((l.split(':', 1)[1].strip() for l in open('/proc/cpuinfo') if l.startswith('model name')), '?')
# the build measured: its compiler and build type from its CMake cache
entries = dict(l.rstrip('\n').split('=', 1) for l in open(cache)
               if '=' in l and not l.startswith(('#', '//')))
cxx = entries.get('CMAKE_CXX_COMPILER:FILEPATH', entries.get('CMAKE_CXX_COMPILER:STRING', 'c++'))
compiler = subprocess.run([cxx, '--version'], capture_output=True, text=True).stdout.splitlines()[0]
machine = {'cpu': cpu, 'cores': os.cpu_count(), 'compiler': compiler,
           'build': entries.get('CMAKE_BUILD_TYPE:STRING', '?'),
           'date': datetime.datetime.now().isoformat(timespec='seconds'), 'kernel': platform.release(),
           'load_average_1min': os.getloadavg()[0]}
rows, merged = [], {'machine': machine, 'benchmarks': []}
for n in names:
    data = json.load(open(f'{out}/{n}{suffix}.json'))
    for b in data['benchmarks']:
        if b.get('aggregate_name') != 'median':
            continue
        merged['benchmarks'].append(dict(b, program=n))
        extra = ', '.join(f'{k} {b[k]:.4g}' for k in b if k in ('items_per_second', 'rtf', 'us_per_bin', 'features'))
        rows.append(f"| {n} | {b['run_name']} | {b['real_time']:.4g} {b['time_unit']} | {b['cpu_time']:.4g} {b['time_unit']} | {b.get('label', '')} {extra} |")
md = [f"Benchmarks, median of 3, {machine['date']}, {cpu}, {machine['cores']} cores, {compiler}, "
      f"load {machine['load_average_1min']:.2f}", '',
      '| program | benchmark | real time | CPU time | notes |', '|---|---|---:|---:|---|'] + rows
if e2e:
    r = merged['end_to_end'] = json.load(open(e2e))
    md += ['', f"`doaslam bench --scenario mo1`: {r['sequence']['images']} images", '']
    if r['doa']:
        md.append(f"- DOA {r['doa']['method']}, 1 thread: {r['doa']['output_rate_hz']:.1f} frames/s of audio, "
                  f"real-time factor {r['doa']['real_time_factor']:.3f}")
    md.append(f"- VO, 1 thread: {r['vo']['frames_per_s']:.1f} frames/s (odometry only)")
    if r['pipeline']:
        md.append(f"- doaslam pipeline, 3 threads: {r['pipeline']['frames_per_s']:.1f} frames/s "
                  f"({r['pipeline']['times_real_time']:.2f}x real time)")
    md.append(f"- peak resident memory {r['memory']['peak_rss_mib']:.0f} MiB")
tmp = f'{target}.tmp'
json.dump(merged, open(tmp, 'w'), indent=1)
os.replace(tmp, target)
base = os.path.splitext(target)[0]
open(f'{base}.md.tmp', 'w').write('\n'.join(md) + '\n')
os.replace(f'{base}.md.tmp', f'{base}.md')
print('\n'.join(md))
PY
}

if [[ $mode == --scaling ]]; then
  programs=(doa_bench vo_bench sim_bench)  # fusion_bench and render_bench have no sweep
  run_programs Scaling .scaling
  merge "$out/scaling.json" .scaling ""
  # the exponent table goes under the merged table; the file is complete only after the rename
  cp "$out/scaling.md" "$out/scaling.md.tmp"
  python3 scripts/plot_scaling.py "$out/scaling.json" docs/images | tee -a "$out/scaling.md.tmp"
  mv "$out/scaling.md.tmp" "$out/scaling.md"
  exit 0
fi

programs=("${benches[@]}")
run_programs -Scaling ""
echo "== doaslam bench --scenario mo1"
"$build/apps/doaslam" bench --scenario mo1 --json >"$out/doaslam_bench.json.tmp"
mv "$out/doaslam_bench.json.tmp" "$out/doaslam_bench.json"
merge "$out/latest.json" "" "$out/doaslam_bench.json"
