#!/usr/bin/env bash
# How the diagnosis fares over many draws of the chaos (docs/diagnosis.md, "Over many draws"):
# recordings of a scenario with one effect concealed, each from another seed, and of the scenario
# as it is, each diagnosed against the scenario. Prints per recording the first-ranked mechanism,
# the verdict, the fitted value with its interval and whether the interval holds the concealed
# value, then the counts. The runs of the scenario itself (ensemble, signatures) are shared
# through one run cache, so each further recording costs only its confirmation, fit and
# verification runs. Run from the repository root after building:
#   bash bench/diagnose-sweep.sh SCENARIO CONCEALED MECHANISM VALUE [SEEDS...]
# e.g. (the CI's tiny flume, a few minutes on two cores):
#   bash bench/diagnose-sweep.sh tests/data/scenarios/tiny.toml tests/data/scenarios/tiny-rolling.toml \
#     rolling_resistance 0.3 71 72 73 74 75 76
# Control recordings use the seeds plus 10 (CONTROLS=0 skips them). Each recording is what a lab
# gives: the force, the first probe's record and the observed deposit (from its summary).
# BENCH_OUT sets the work folder (default bench-sweep), RUN_CACHE the run cache (default
# BENCH_OUT/cache: sweeps of one scenario can share it).
set -euo pipefail
export OMP_WAIT_POLICY=passive
exe=${RAMPART:-build/cli/rampart}
if [ $# -lt 4 ]; then
  sed -n '2,16p' "$0" >&2
  exit 2
fi
scenario=$1 concealed=$2 mechanism=$3 truth=$4
shift 4
seeds=("$@")
[ ${#seeds[@]} -gt 0 ] || seeds=(71 72 73 74 75 76)
out=${BENCH_OUT:-bench-sweep}
mkdir -p "$out"
threads=${THREADS:-$(nproc)}
cache=${RUN_CACHE:-$out/cache}

diagnose() {  # RECORDING_DIR: the diagnosis of a recording with its probe and observed deposit
  python3 -c 'import json, sys; s = json.load(open(sys.argv[1])); json.dump({"deposit_height_m": s["h_deposit_m"], "retained_mass_kg": s["m_retained_kg"]}, open(sys.argv[2], "w"))' \
    "$1/summary.json" "$1/observed.json"
  local probe=()
  for f in "$1"/probe-*.csv; do [ -f "$f" ] && probe=(--probe "$f") && break; done
  "$exe" diagnose "$scenario" "$1/force.csv" "${probe[@]}" --observed "$1/observed.json" --out "$1-diagnosis" \
    --threads "$threads" --quiet --run-cache "$cache" > /dev/null
}

summary() {  # diagnosis.json -> "first verdict value lo hi"
  python3 - "$1" "$mechanism" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
first = d["candidates"][0]["mechanism"] if d.get("candidates") else "-"
s = d.get("selected")
if s and isinstance(s.get("mechanism"), str) and s["mechanism"] == sys.argv[2]:
    (p,) = s["parameters"].values()
    print(first, d["verdict"], p["value"], *p["interval"])
else:
    print(first, d["verdict"], "nan", "nan", "nan")
EOF
}

ranked=0 explained=0 covered=0 quiet=0
printf '%-9s %-6s %-22s %-24s %-10s %s\n' recording seed first verdict fitted interval
for seed in "${seeds[@]}"; do
  rec="$out/concealed-$seed"
  [ -f "$rec/force.csv" ] || "$exe" simulate "$concealed" --seed "$seed" --out "$rec" --threads "$threads" --quiet > /dev/null
  diagnose "$rec"
  read -r first verdict value lo hi < <(summary "$rec-diagnosis/diagnosis.json")
  inside=$(python3 -c "import math;lo,hi,t=$lo,$hi,$truth;print('holds' if lo<=t<=hi else ('-' if math.isnan(lo) else 'misses'))" 2>/dev/null || echo -)
  printf '%-9s %-6s %-22s %-24s %-10.4g %.4g-%.4g %s\n' concealed "$seed" "$first" "$verdict" "$value" "$lo" "$hi" "$inside"
  [ "$first" = "$mechanism" ] && ranked=$((ranked + 1))
  [ "$verdict" = explained ] && explained=$((explained + 1))
  [ "$inside" = holds ] && covered=$((covered + 1))
done
for seed in "${seeds[@]}"; do
  [ "${CONTROLS:-1}" = 0 ] && break
  c=$((seed + 10))
  rec="$out/control-$c"
  [ -f "$rec/force.csv" ] || "$exe" simulate "$scenario" --seed "$c" --out "$rec" --threads "$threads" --quiet > /dev/null
  diagnose "$rec"
  read -r first verdict value lo hi < <(summary "$rec-diagnosis/diagnosis.json")
  printf '%-9s %-6s %-22s %-24s\n' control "$c" "$first" "$verdict"
  [ "$verdict" = no-significant-mismatch ] && quiet=$((quiet + 1))
done
n=${#seeds[@]}
controls="; control: no-significant-mismatch $quiet/$n"
[ "${CONTROLS:-1}" = 0 ] && controls=""
echo "concealed $mechanism = $truth: ranked first $ranked/$n, explained $explained/$n, interval holds the value $covered/$n$controls"
