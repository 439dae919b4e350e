#!/usr/bin/env bash
# Set-up if needed, then every test: the full suite, and the parser tests again under ASan+UBSan.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/sanitized_build.sh
scripts/setup.sh

build=${DOASLAM_BUILD_DIR:-build}
jobs=$(nproc)
ctest --test-dir "$build" --output-on-failure -j "$jobs" "$@"

# every benchmark once, so none of them rots
scripts/bench.sh --smoke

# the file-format parsers face untrusted input: run their tests (fuzz included) under sanitizers,
# in a Debug build: assertions (ours and Eigen's) stay on, and at -O0 the sanitized build takes
# about half the compile time of -O2 (3.8 against 7.2 min on 2 cores, 2026-12-14)
asan_dir=$build-asan
sanitized_build "$asan_dir" Debug address,undefined \
  "test: building the dataset tests with ASan+UBSan" dataset_tests
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir "$asan_dir" --output-on-failure -j "$jobs" -R '^dataset/'
