#!/usr/bin/env bash
# Sets everything up and runs the whole test suite (ctest).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install.sh
cd build
ctest --output-on-failure -j "$(nproc)"
