#!/usr/bin/env bash
# Regenerates the built-in suite deterministically and runs every method on it: the tables of
# the README (ATE per sequence, speed, DOA) and build/reproduce/report/report.html.
# Resumable: finished sequences and cached runs are reused.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

doaslam=build/apps/doaslam
out=${DOASLAM_REPRODUCE_DIR:-build/reproduce}
suite=(sp1 sp2 sp3 sp4 sp5 mo1 mo2 mo3 mo4 static silent crowded)
methods=${DOASLAM_METHODS:-vo,vo+doa,doaslam,doaslam+depth,vo+oracle,vo+doa:srp-phat,vo+doa:music}
mkdir -p "$out/suite"

for name in "${suite[@]}"; do
  if [[ -d $out/suite/$name ]]; then
    echo "== $name: already generated"
  else
    echo "== simulating $name"
    "$doaslam" simulate "$name" -o "$out/suite/$name"
  fi
done

echo
echo "== leaderboard: ${#suite[@]} sequences x ($methods)"
"$doaslam" leaderboard "$out/suite" --methods "$methods" -o "$out/report"

tum=../shared/data/tum_fr1_xyz_120
if [[ -d $tum ]]; then
  echo
  echo "== VO on the real TUM fr1/xyz slice"
  "$doaslam" run "$tum" --method vo -o "$out/tum_fr1_xyz_120.traj.txt"
  "$doaslam" eval ate "$tum/groundtruth.txt" "$out/tum_fr1_xyz_120.traj.txt"
fi
