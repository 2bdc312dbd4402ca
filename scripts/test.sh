#!/usr/bin/env bash
# The whole test suite: install packages, build, run every unit and integration test (ctest),
# then fuzz the PointCloud2 decoder for a bounded time. CI runs exactly this (.ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j2 --timeout 900
if [ -f scripts/fuzz_pointcloud2.sh ]; then
  bash scripts/fuzz_pointcloud2.sh "${LIOSAM_FUZZ_SECONDS:-60}"
fi
