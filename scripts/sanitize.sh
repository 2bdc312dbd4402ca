#!/usr/bin/env bash
# Builds liosam with AddressSanitizer + UndefinedBehaviorSanitizer into ./build-asan (or
# $LIOSAM_ASAN_BUILD_DIR) and runs the tests there; any sanitizer report fails the run.
#   scripts/sanitize.sh
# Clang (needed for the fuzzer anyway): its sanitized build costs half of GCC's CPU time
# (measured on registration/scan_matcher_test.cpp: GCC -O1 ASan+UBSan 70 s, Clang 29-35 s,
# Release GCC -O3 18-22 s). -O1 with line tables (readable stack traces, assertions on);
# UBSan built with -fno-sanitize-recover so its first finding aborts the test, ASan halts on
# its first error, LeakSanitizer reports leaks at exit.
# Not run here (they run in the Release ctest): the `robustness` label (17 end-to-end runs of
# a simulated campus), ros_node (a ROS master and rosbag play in real time), and the
# end-to-end runs of simulated recordings (test suites named *Sim, OfflineRunTest,
# DeterminismUnderLoad): the same code as the unit tests, at 5-20x their Release time here.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${LIOSAM_ASAN_BUILD_DIR:-build-asan}
exclude='^ros_node$|^[A-Za-z]*Sim\.|^OfflineRunTest\.|^DeterminismUnderLoad\.'

export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1

cmake -S . -B "$build_dir" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_CXX_FLAGS="-fno-sanitize-recover=undefined" \
  -DLIOSAM_SANITIZE=ON -DLIOSAM_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
ctest --test-dir "$build_dir" --output-on-failure -j2 --timeout 900 -LE robustness -E "$exclude"
