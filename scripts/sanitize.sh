#!/usr/bin/env bash
# Builds liosam with AddressSanitizer + UndefinedBehaviorSanitizer into ./build-asan (or
# $LIOSAM_ASAN_BUILD_DIR) and runs tests there; any sanitizer report fails the run.
#   scripts/sanitize.sh              every target; every test (ctest) but those below
#   scripts/sanitize.sh TARGET...    only these test executables and the libraries they link;
#                                    each runs whole, in one process, two at a time in the
#                                    order given (list the slowest first)
# CI (scripts/test.sh) runs the unit tests of the lower layers the second way. One process per
# executable, not ctest's one per test: under ASan each process start and LeakSanitizer's
# exit scan cost about 0.3 CPU-s, and tests that share a fixture build it once (the lower
# layers' tests: 95 CPU-s as whole executables, about 200 CPU-s under ctest).
# Clang (needed for the fuzzer anyway): its sanitized build costs half of GCC's CPU time
# (measured on registration/scan_matcher_test.cpp: GCC -O1 ASan+UBSan 70 s, Clang 29-35 s,
# Release GCC -O3 18-22 s). -O1 with line tables (readable stack traces, assertions on);
# UBSan built with -fno-sanitize-recover so its first finding aborts the test, ASan halts on
# its first error, LeakSanitizer reports leaks at exit.
# Not run here (they run in the Release ctest): the `robustness` label (end-to-end runs of
# a simulated campus), ros_node (a ROS master and rosbag play in real time), and the
# end-to-end runs of simulated recordings (test suites named *Sim, OfflineRunTest,
# DeterminismUnderLoad, and LoopClosure, whose keyframes come from simulated scans through
# the front end and the scan matcher: 116 of graph_test's 133 s under ASan): the same code
# as the unit tests, at 5-20x their Release time here.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${LIOSAM_ASAN_BUILD_DIR:-build-asan}
targets=("$@")
ctest_exclude='^ros_node$|^[A-Za-z]*Sim\.|^OfflineRunTest\.|^DeterminismUnderLoad\.|^LoopClosure\.'
gtest_exclude='*Sim.*:OfflineRunTest.*:DeterminismUnderLoad.*:LoopClosure.*'  # the same suites

export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1

cmake -S . -B "$build_dir" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_CXX_FLAGS="-fno-sanitize-recover=undefined" \
  -DLIOSAM_SANITIZE=ON -DLIOSAM_BUILD_BENCHMARKS=OFF >/dev/null
if ((${#targets[@]} == 0)); then
  cmake --build "$build_dir" -j"$(nproc)"
  ctest --test-dir "$build_dir" --output-on-failure -j2 --timeout 900 -LE robustness \
    -E "$ctest_exclude"
  exit 0
fi

cmake --build "$build_dir" -j"$(nproc)" --target "${targets[@]}"
# One test executable, its output kept in BUILD_DIR/NAME.log and shown when it fails.
run_test() {
  local exe log
  exe=$(find "$build_dir/src" -name "$1" -type f -perm -u+x -print -quit)
  [ -n "$exe" ] || { echo "sanitize.sh: no test executable '$1' in $build_dir" >&2; return 1; }
  log="$build_dir/$1.log"
  if timeout 900 "$exe" --gtest_filter="-$gtest_exclude" >"$log" 2>&1; then
    echo "sanitize.sh: $1 passed ($(grep -c '^\[       OK \]' "$log") tests)"
  else
    cat "$log"
    echo "sanitize.sh: $1 FAILED (log: $log)" >&2
    return 1
  fi
}
export -f run_test
export build_dir gtest_exclude
printf '%s\n' "${targets[@]}" | xargs -P2 -I{} bash -c 'run_test "$1"' _ {}
