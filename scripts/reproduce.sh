#!/usr/bin/env bash
# Regenerates the built-in suite deterministically and runs every method on it: the tables of
# the README (ATE per sequence, speed, DOA) and build/reproduce/report/report.html.
# Resumable: finished sequences and cached runs are reused.
#
#   scripts/reproduce.sh                        the built-in suite, each scenario at its own seed
#   scripts/reproduce.sh --extra-seeds 101,102  also every scenario at seeds 101 and 102 (other
#                                               noise realisations: <name>-seed101, ...); the
#                                               leaderboard adds the median ATE over the seeds
set -euo pipefail
cd "$(dirname "$0")/.."

extra_seeds=()
while (($#)); do
  case $1 in
    --extra-seeds)
      [[ $# -ge 2 && $2 =~ ^[0-9]+(,[0-9]+)*$ ]] || {
        echo "reproduce.sh: --extra-seeds needs a comma-separated list of seeds, e.g. 101,102" >&2
        exit 2
      }
      IFS=, read -ra extra_seeds <<<"$2"
      shift 2
      ;;
    *)
      echo "reproduce.sh: unknown argument '$1' (expected --extra-seeds LIST)" >&2
      exit 2
      ;;
  esac
done

scripts/setup.sh

build=${DOASLAM_BUILD_DIR:-build}
doaslam=$build/apps/doaslam
out=${DOASLAM_REPRODUCE_DIR:-$build/reproduce}
suite=(sp1 sp2 sp3 sp4 sp5 mo1 mo2 mo3 mo4 static silent crowded)
methods=${DOASLAM_METHODS:-vo,vo+doa,doaslam,doaslam+depth,vo+oracle,vo+doa:srp-phat,vo+doa:music}
mkdir -p "$out/suite"

# simulate NAME FOLDER [--seed S]
simulate() {
  local name=$1 folder=$2
  shift 2
  if [[ -d $out/suite/$folder ]]; then
    echo "== $folder: already generated (delete $out/suite/$folder to simulate it again)"
  else
    echo "== simulating $folder"
    "$doaslam" simulate "$name" "$@" -o "$out/suite/$folder"
  fi
}
count=0
for name in "${suite[@]}"; do
  simulate "$name" "$name"
  count=$((count + 1))
  for seed in "${extra_seeds[@]}"; do
    simulate "$name" "$name-seed$seed" --seed "$seed"
    count=$((count + 1))
  done
done

echo
echo "== leaderboard: $count sequences x ($methods)"
"$doaslam" leaderboard "$out/suite" --methods "$methods" -o "$out/report"

tum=../shared/data/tum_fr1_xyz_120
if [[ -d $tum ]]; then
  echo
  echo "== VO on the real TUM fr1/xyz slice"
  "$doaslam" run "$tum" --method vo -o "$out/tum_fr1_xyz_120.traj.txt"
  "$doaslam" eval ate "$tum/groundtruth.txt" "$out/tum_fr1_xyz_120.traj.txt"
else
  echo
  echo "== the TUM fr1/xyz slice is not at $tum: its VO row is left out"
fi
