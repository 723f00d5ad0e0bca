#!/usr/bin/env bash
# Wall time of the design runs of docs/benchmarks.md: the README's default (the quick
# innsbruck-proto-40, 3 seeds) and, with --accurate, innsbruck-proto-40-accurate (h_f/d >= 4;
# hours). Run from the repository root after building (build/cli/rampart).
set -euo pipefail
export OMP_WAIT_POLICY=passive
exe=build/cli/rampart
out=${BENCH_OUT:-bench-design}
mkdir -p "$out"
case_name=innsbruck-proto-40
extra=()
if [[ "${1:-}" == "--accurate" ]]; then case_name=innsbruck-proto-40-accurate; extra=(--seeds "${2:-3}"); fi
start=$(date +%s%N)
"$exe" design "$case_name" "${extra[@]}" --out "$out/$case_name" --quiet --report "$out/$case_name-report.pdf"
end=$(date +%s%N)
ms=$(( (end - start) / 1000000 ))
printf '%s: %d.%03d s wall (%s cores)\n' "$case_name" $((ms / 1000)) $((ms % 1000)) "$(nproc)"
