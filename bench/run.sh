#!/usr/bin/env bash
# Builds Rampart (Release) and runs the engine benchmark: settled bed, flume-A on 1 and 2
# threads, the Jiang clumps, the cost per particle-step from 2 000 to 200 000 particles, and peak memory.
#   bash bench/run.sh [all|bed|flume|clumps|scaling]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh >/dev/null
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target bench_engine >/dev/null
build/bench/bench_engine "${1:-all}"
