#!/usr/bin/env bash
# The diagnosis scoreboard (docs/diagnosis.md, "Scoreboard"): `rampart diagnose` on LIGGGHTS
# recordings of flume-A — the peer set in data/peer and the draws in
# bench/recordings/liggghts-flume-a — then bench/scoreboard.py scores the verdicts against what
# each recording conceals. Run from the repository root after building (build/cli/rampart):
#
#   bash bench/scoreboard.sh [NAME...]     # default: every recording of both folders
#
# SCOREBOARD_OUT (default bench-scoreboard) holds NAME/diagnosis.json and scoreboard.md; a
# recording whose diagnosis.json is there already is not diagnosed again (remove the folder, or
# SCOREBOARD_AGAIN=1). The ensembles and the signatures do not depend on the recording, so every
# diagnosis shares one run cache (SCOREBOARD_RUN_CACHE, default $SCOREBOARD_OUT/run-cache): the
# first pays for them, the others reuse them. Cold, all 49 take 9–13 hours on two cores; the
# seven controls alone, after any other, about a minute each.
set -euo pipefail
export OMP_WAIT_POLICY=passive
exe=${RAMPART:-build/cli/rampart}
out=${SCOREBOARD_OUT:-bench-scoreboard}
cache=${SCOREBOARD_RUN_CACHE:-$out/run-cache}
draws=bench/recordings/liggghts-flume-a
[ -x "$exe" ] || { echo "scoreboard: $exe: not built (cmake --build build), or set RAMPART" >&2; exit 2; }
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  names=(peer-control peer-01 peer-02)
  for f in "$draws"/*.force.csv; do names+=("$(basename "$f" .force.csv)"); done
fi
mkdir -p "$out"
for n in "${names[@]}"; do
  if [ -f "data/peer/$n.force.csv" ]; then dir=data/peer; elif [ -f "$draws/$n.force.csv" ]; then dir=$draws; else
    echo "scoreboard: $n: no $n.force.csv in data/peer or $draws" >&2; exit 2
  fi
  if [ -f "$out/$n/diagnosis.json" ] && [ -z "${SCOREBOARD_AGAIN:-}" ]; then continue; fi
  start=$(date +%s)
  rc=0
  "$exe" diagnose flume-a "$dir/$n.force.csv" --probe "$dir/$n.probe.csv" --observed "$dir/$n.observed.json" \
    --out "$out/$n" --run-cache "$cache" --quiet > "$out/$n.log" 2>&1 || rc=$?
  echo "$n: rc $rc, $(( $(date +%s) - start )) s ($(grep -m1 -o 'verdict: .*' "$out/$n.log" || echo 'no verdict'))"
  [ $rc -eq 0 ] || { echo "scoreboard: $n failed, see $out/$n.log" >&2; exit $rc; }
done
python3 bench/scoreboard.py "$out" --markdown "$out/scoreboard.md"
