#!/usr/bin/env bash
# Installs the Debian packages doaslam needs (only those missing), configures and builds into
# build/ (DOASLAM_BUILD_DIR; DOASLAM_WERROR=ON adds -Werror; extra arguments go to cmake).
# Idempotent: with nothing to do it prints two status lines.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make pkg-config libeigen3-dev libopencv-dev libfftw3-dev libsndfile1-dev
  libsamplerate0-dev libmujoco-dev libosmesa6-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libceres-dev chromium python3)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  # through env: sudo resets the environment
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
    --no-install-recommends "${missing[@]}" >/dev/null
fi

build_dir=${DOASLAM_BUILD_DIR:-build}
jobs=$(nproc)
log="$build_dir/build.log"
mkdir -p "$build_dir"
# configured every time (seconds when nothing changed), so the options always hold, and a
# configure that failed before is retried rather than leaving a cache without a Makefile
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DDOASLAM_BUILD_BENCH=ON \
  -DDOASLAM_WERROR="${DOASLAM_WERROR:-OFF}" "$@" >"$log" 2>&1 || { cat "$log"; exit 1; }
echo "setup: building in $build_dir with $jobs jobs (log $log)"
if ! cmake --build "$build_dir" -j "$jobs" >"$log" 2>&1; then
  { grep -E "error|Error" -A4 "$log" || tail -40 "$log"; } | head -60
  echo "setup: build failed; full log in $log" >&2
  exit 1
fi
echo "setup: packages present, build in $build_dir up to date"
