#!/usr/bin/env bash
# The newcomer's one command: install the Debian packages, build in Release, run the demo.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
./build/apps/liosam demo --out demo_output
