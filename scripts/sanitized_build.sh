# Sourced by test.sh and tsan.sh: sanitized_build DIR BUILD_TYPE SANITIZERS WHAT TARGET...
# configures DIR with -DDOASLAM_SANITIZE=SANITIZERS (no benchmarks) and builds the targets, the
# log in DIR/build.log; on failure it prints the errors and exits 1.
sanitized_build() {
  local dir=$1 build_type=$2 sanitizers=$3 what=$4
  shift 4
  mkdir -p "$dir"
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE="$build_type" -DDOASLAM_SANITIZE="$sanitizers" \
    -DDOASLAM_BUILD_BENCH=OFF -DDOASLAM_WERROR="${DOASLAM_WERROR:-OFF}" >"$dir/build.log" 2>&1 ||
    { cat "$dir/build.log"; exit 1; }
  echo "$what in $dir (log $dir/build.log)"
  cmake --build "$dir" -j "$(nproc)" --target "$@" >"$dir/build.log" 2>&1 ||
    { { grep -E "error" -A4 "$dir/build.log" || tail -40 "$dir/build.log"; } | head -40
      exit 1; }
}
