#!/usr/bin/env bash
# The end-to-end demo: set-up if needed, then every stage of the pipeline that this build has.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

doaslam=build/apps/doaslam
out=${DOASLAM_DEMO_DIR:-build/demo}
mkdir -p "$out"
has() { "$doaslam" --help | grep -qE "^  $1( |$)"; }
step() { printf '\n== %s\n' "$*"; }

tum=../shared/data/tum_fr1_xyz_120
if [[ -d $tum ]]; then
  step "a real TUM RGB-D slice: doaslam info $tum"
  "$doaslam" info "$tum"
fi

if has rir; then
  step "room impulse responses of the Azure Kinect array in a 6x5x3 m room (T60 0.4 s)"
  "$doaslam" rir --room 6,5,3 --source 4,3.5,1.2 --t60 0.4 --fs 16000 \
    --mics "3,2.5,1;3,2.54,1;3.0346,2.52,1;3.0346,2.48,1;3,2.46,1;2.9654,2.48,1;2.9654,2.52,1" \
    -o "$out/rir.wav"
  echo "wrote $out/rir.wav"
fi

missing=()
for cmd in simulate doa run eval leaderboard bench; do has "$cmd" || missing+=("$cmd"); done
if ((${#missing[@]})); then
  step "not in this build yet: ${missing[*]}"
  echo "The full demo (simulate mo1, run every method, print the leaderboard) needs these commands."
fi
