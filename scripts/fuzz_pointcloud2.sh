#!/usr/bin/env bash
# Fuzzes the PointCloud2 decoder with libFuzzer for SECONDS (default 60):
#   scripts/fuzz_pointcloud2.sh 300
# Builds src/liosam/io/fuzz_pointcloud2.cpp and the decoder sources with clang++
# -fsanitize=fuzzer,address,undefined into $FUZZ_DIR (default build-fuzz/), seeds the corpus with
# small valid clouds, and exits non-zero when the fuzzer finds a crash, a sanitizer report or a
# broken decoder promise (the reproducer is left in $FUZZ_DIR as crash-*).
# Needs Debian's clang and libclang-rt-dev (libFuzzer runtime): apt-get install -y clang libclang-rt-dev
set -euo pipefail

SECONDS_TO_RUN="${1:-60}"
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
FUZZ_DIR="${FUZZ_DIR:-$ROOT/build-fuzz}"
CXX="${FUZZ_CXX:-clang++}"
IO="$ROOT/src/liosam/io"

if ! command -v "$CXX" >/dev/null; then
  echo "fuzz_pointcloud2.sh: $CXX not found (apt-get install -y clang libclang-rt-dev)" >&2
  exit 2
fi
mkdir -p "$FUZZ_DIR/corpus"

includes=(-I"$ROOT/src" -isystem /usr/include/eigen3)
"$CXX" -std=c++17 -O1 -g -fno-omit-frame-pointer \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  "${includes[@]}" \
  "$IO/fuzz_pointcloud2.cpp" "$IO/fuzz_cloud_bytes.cpp" "$IO/pointcloud2_decoder.cpp" \
  "$IO/point_field.cpp" "$IO/point_time.cpp" \
  -lfmt -lrostime -lcpp_common \
  -o "$FUZZ_DIR/fuzz_pointcloud2"

# Seeds (format in fuzz_cloud_bytes.hpp): 2 points of float32 x,y,z; and 2 points of
# x,y,z,intensity float32 + ring uint16 + time float32 (Velodyne), point_step 22.
{ # (printf writes NUL bytes itself; a shell variable could not hold them)
  printf '\x00\x03\x00\x00\x07\x01\x01\x04\x07\x01\x02\x08\x07\x01\x01\x02\x00\x0c\x00\x0a\x00\x00\x00'
  printf '\x00\x00\x80\x3f%.0s' 1 2 3 4 5 6
} >"$FUZZ_DIR/corpus/seed_xyz"
{
  printf '\x00\x06\x00\x00\x07\x01\x01\x04\x07\x01\x02\x08\x07\x01\x03\x0c\x07\x01'
  printf '\x05\x10\x04\x01\x08\x12\x07\x01\x01\x02\x00\x16\x00\x0a\x00\x00\x00'
  printf '\x00\x00\x80\x3f\x00\x00\x00\x40\x00\x00\x40\x40\x00\x00\x20\x41\x03\x00\x0a\xd7\x23\x3c%.0s' 1 2
} >"$FUZZ_DIR/corpus/seed_velodyne"

cd "$FUZZ_DIR"
set +e
./fuzz_pointcloud2 -max_total_time="$SECONDS_TO_RUN" -max_len=8192 -timeout=10 \
  -rss_limit_mb=2048 -print_final_stats=1 corpus
status=$?
set -e
if [ "$status" -ne 0 ]; then
  echo "fuzz_pointcloud2.sh: the fuzzer failed (exit $status); reproducers: $FUZZ_DIR/crash-*" >&2
fi
exit "$status"
