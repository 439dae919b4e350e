#!/usr/bin/env bash
# The end-to-end demo: set-up if needed, then one simulated experiment in the paper's style:
# scenario mo1 (20 s: an AGV carries the sensor while a second AGV drives through its view),
# every method on it, the leaderboard in the terminal and an HTML report.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

build=${DOASLAM_BUILD_DIR:-build}
doaslam=$build/apps/doaslam
out=${DOASLAM_DEMO_DIR:-$build/demo}
methods=${DOASLAM_DEMO_METHODS:-vo,vo+doa,doaslam,doaslam+depth,vo+oracle,vo+doa:srp-phat}
mkdir -p "$out"

if [[ ! -d $out/mo1 ]]; then
  echo "== simulating mo1 (20 s, 640x480 RGB-D at 30 Hz, 7-mic audio at 16 kHz)"
  "$doaslam" simulate mo1 --duration 20 -o "$out/mo1"
fi
"$doaslam" info "$out/mo1"

echo
echo "== running $methods"
"$doaslam" leaderboard "$out/mo1" --methods "$methods" -o "$out/report"
