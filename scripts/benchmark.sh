#!/usr/bin/env bash
# Builds (Release) and runs the benchmarks, printing the figures recorded in
# doc/performance.md together with the machine they ran on.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install.sh
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(free -g | awk '/Mem:/{print $2}') GiB"
echo "date: $(date -u +%Y-%m-%d)  commit: $(git rev-parse --short HEAD 2> /dev/null || echo none)"
echo
./build/benchmark_law prm/benchmarks/law.prm
