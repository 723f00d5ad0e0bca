#!/usr/bin/env bash
# A LIGGGHTS-made recording of flume-A with one effect concealed, then its diagnosis: the check of
# docs/diagnosis.md ("LIGGGHTS-made recordings the diagnosis had not seen") for any effect and
# magnitude. Run from the repository root after building (build/cli/rampart):
#
#   bash bench/liggghts-diagnose.sh NAME PACKING NOISE_SEED -- RECORDING_OPTIONS...
#   e.g. bash bench/liggghts-diagnose.sh basal-055 13 31 -- --basal-friction 0.55
#
# RECORDING_OPTIONS are bench/liggghts_recording.py's (--basal-friction, --cohesion, …); PACKING
# and NOISE_SEED pick the LIGGGHTS packing and the load-cell noise (use new ones for a recording
# the diagnosis has not seen). The ensemble and the probe runs do not depend on the recording, so
# every diagnosis shares one run cache (RUN_CACHE, default $BENCH_OUT/run-cache): the first costs
# about 25 minutes on two cores, the next ones 5–15. Prints the effect, the verdict, the mechanism
# ranked first, the fitted value with its interval, and the share of the misfit removed.
#
# Another scenario of the same deck: SCENARIO=FILE and the recording option that makes it, e.g.
#   SCENARIO=bench/scenarios/flume-a-35.toml bash bench/liggghts-diagnose.sh sw-03-35 58 78 -- \
#     --slope 35 --sidewall-friction 0.3
# (a run cache holds each scenario's runs under its own key, so the two may share RUN_CACHE).
set -euo pipefail
if [ $# -lt 4 ] || [ "$4" != "--" ]; then
  echo "usage: bash bench/liggghts-diagnose.sh NAME PACKING NOISE_SEED -- RECORDING_OPTIONS..." >&2
  exit 2
fi
name=$1 packing=$2 noise_seed=$3
shift 4
export OMP_WAIT_POLICY=passive
scenario=${SCENARIO:-flume-a}
exe=${RAMPART:-build/cli/rampart}  # another build: RAMPART=path (its runs are cached under its own key)
out=${BENCH_OUT:-bench-liggghts}
cache=${RUN_CACHE:-$out/run-cache}
mkdir -p "$out"
python3 bench/liggghts_recording.py "$out" "$name" "$@" --packing "$packing" --noise-seed "$noise_seed" --np "$(nproc)"
start=$(date +%s)
"$exe" diagnose "$scenario" "$out/$name.force.csv" --probe "$out/$name.probe.csv" --observed "$out/$name.observed.json" \
  --out "$out/$name-diag" --run-cache "$cache" --quiet > "$out/$name-diag.log"
end=$(date +%s)
python3 - "$out/$name.effect.json" "$out/$name-diag/diagnosis.json" $((end - start)) <<'EOF'
import json, sys
effect = json.load(open(sys.argv[1]))["changed"]
d = json.load(open(sys.argv[2]))
first = d["candidates"][0]["mechanism"] if d["candidates"] else "-"
sel = d.get("selected")
fit = "-"
if sel:
    num = lambda x: "?" if x is None else f"{x:.4g}"  # JSON null: no bound found
    fit = "; ".join(f"{k} {num(v['value'])} ({num(v['interval'][0])}–{num(v['interval'][1])})"
                    for k, v in sel["parameters"].items())
imp = d.get("improvement")
print(f"concealed {effect}: verdict {d['verdict']}, ranked first {first}, fitted {fit}, "
      f"removed {'-' if imp is None else f'{100 * imp:.0f} %'}; {d['runs']} fresh runs, "
      f"{d['runs_reused']} reused, {sys.argv[3]} s wall")
EOF
