#!/usr/bin/env bash
# Wall time of a full diagnosis of one LIGGGHTS recording of flume-A (docs/benchmarks.md),
# cold (no run cache), and with --quick given as the second argument. Run from the repository
# root after building (build/cli/rampart): bash bench/diagnose.sh [peer-01|peer-02|peer-control] [--quick]
set -euo pipefail
export OMP_WAIT_POLICY=passive
exe=build/cli/rampart
rec=${1:-peer-02}
shift || true
out=${BENCH_OUT:-bench-diagnose}
mkdir -p "$out"
start=$(date +%s%N)
"$exe" diagnose flume-a "data/peer/$rec.force.csv" --probe "data/peer/$rec.probe.csv" --observed "data/peer/$rec.observed.json" \
  --out "$out/$rec${1:+-quick}" --no-run-cache --quiet "$@" | grep -E "runs \(|verdict:"
end=$(date +%s%N)
ms=$(( (end - start) / 1000000 ))
printf 'diagnose %s%s: %d.%03d s wall (%s cores)\n' "$rec" "${1:+ $1}" $((ms / 1000)) $((ms % 1000)) "$(nproc)"
