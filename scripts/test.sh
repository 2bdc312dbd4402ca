#!/usr/bin/env bash
# The whole test suite: install packages, build, run every unit and integration test (ctest),
# run the unit tests of the lower layers again under ASan + UBSan, then fuzz the PointCloud2
# decoder for a bounded time. CI runs exactly this (.ci/run); each step prints its wall time.
set -euo pipefail
cd "$(dirname "$0")/.."
step() {
  local start=$SECONDS
  "$@"
  echo "test.sh: '$*' took $((SECONDS - start)) s"
}
step bash scripts/install_deps.sh
step bash scripts/build.sh
step ctest --test-dir build --output-on-failure -j2 --timeout 900
# Sanitized (Clang, build-asan/): core, io, output, imu, frontend, registration, odometry and
# graph, and the pipeline's parts, only their libraries and tests (the whole sanitized build is
# 2000 CPU-s). Slowest first: graph_test, imu_test and registration_test take about 50, 50 and 40
# CPU-s to run.
step bash scripts/sanitize.sh graph_test imu_test registration_test io_test io_fuzz_replay_test \
  frontend_test odometry_test output_test core_test pipeline_parts_test
if [ -f scripts/fuzz_pointcloud2.sh ]; then
  step bash scripts/fuzz_pointcloud2.sh "${LIOSAM_FUZZ_SECONDS:-60}"
fi
