#!/usr/bin/env bash
# The threaded code under ThreadSanitizer, in its own build (build-tsan/): the two-thread fusion
# pipeline and its DOA queue, the runner's image look-ahead, leaderboard --jobs, the scenario
# audio beside the renderer, the RIR and array-synthesis workers. Not part of scripts/test.sh:
# the build and the runs take about half an hour on 2 cores. Extra arguments go to ctest.
# The --realtime tests are left out: they assert sensor-rate behaviour, which TSan's slowdown
# (5-15x) breaks. A report fails its test (exit code 66); tests/tsan.supp lists the third-party
# internals that are not ours to fix.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/sanitized_build.sh
scripts/setup.sh

build=${DOASLAM_BUILD_DIR:-build}-tsan
sanitized_build "$build" RelWithDebInfo thread \
  "tsan: building the threaded tests with ThreadSanitizer" core_tests sim_tests apps_tests doaslam
TSAN_OPTIONS="suppressions=$PWD/tests/tsan.supp halt_on_error=1 second_deadlock_stack=1" \
  ctest --test-dir "$build" --output-on-failure -j "$(nproc)" \
  -R '^(core/FusionPipeline|sim/(ArraySynthesis|Rir)|apps/(RunCli|LeaderboardCli|BenchCli))[./]' \
  -E 'Realtime' "$@"
