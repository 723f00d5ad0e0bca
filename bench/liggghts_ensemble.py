#!/usr/bin/env python3
"""A LIGGGHTS 3.8 ensemble of flume-A: the statistics of several packings, as data/peer/noise-floor.json.

Runs bench/liggghts_recording.py once per packing (without load-cell noise) with the recording
options given (none: the deck as it is; --particle-friction 0.6: the deck with that friction …),
and writes the mean, sample standard deviation and count of the quantities of data/peer/SCENARIO.md
§6 over the runs, plus the time of the 20 ms peak (`peak_time_20ms_avg_s`, which §6 does not
list: the diagnosis reads the peak's time there), to OUT_JSON (written whole or not at all).
These are the targets of the validation rows that check Rampart's response to a parameter
against LIGGGHTS's (data/validation.toml).

  python3 bench/liggghts_ensemble.py OUT_JSON [--packings 101-107] [--jobs 2] -- RECORDING_OPTIONS...
  e.g. python3 bench/liggghts_ensemble.py data/reference/liggghts-flume-a-particle-friction-0.6.json \
         -- --particle-friction 0.6

Each run is one LIGGGHTS process (--np 1), --jobs of them at a time: about a minute each on this
machine, two at a time. The per-run values are kept in the file (`values`), so a reader can
check any statistic.
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RECORDER = os.path.join(ROOT, "bench", "liggghts_recording.py")


def read_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
        return header, [[float(x) for x in line.split(",")] for line in f if line.strip()]


def quantities(prefix):
    """SCENARIO.md §6, from one recording written without noise."""
    _, force = read_csv(prefix + ".force.csv")
    t = [r[0] for r in force]
    total = [r[1] for r in force]
    n = len(total)
    # 20-sample centred moving average: samples i − 10 … i + 9, truncated at the ends (the window
    # Rampart's summary uses, design/src/signal.cpp).
    smooth = []
    for i in range(n):
        lo, hi = max(0, i - 10), min(n, i + 10)
        smooth.append(sum(total[lo:hi]) / (hi - lo))
    i_peak = max(range(n), key=lambda i: total[i])
    i_smooth = max(range(n), key=lambda i: smooth[i])
    arrival = next((t[i] for i in range(n) if total[i] > 1.0), None)
    if arrival is None:
        sys.exit(f"liggghts_ensemble: {prefix}.force.csv never exceeds 1 N: no arrival (§6)")
    late = [r for r in force if 2.2 < r[0] <= 2.5 + 1e-9]
    header, probe = read_csv(prefix + ".probe.csv")
    iv, ih, ic = header.index("v_mean_mps"), header.index("h_flow_m"), header.index("n_particles")
    before = [r for r in probe if r[ic] >= 5 and r[0] < arrival]
    with open(prefix + ".observed.json") as f:
        observed = json.load(f)
    return {
        "peak_force_N": total[i_peak],
        "peak_time_s": t[i_peak],
        "peak_force_20ms_avg_N": smooth[i_smooth],
        "peak_time_20ms_avg_s": t[i_smooth],
        "arrival_time_s": arrival,
        "late_mean_force_N": sum(r[1] for r in late) / len(late),
        "deposit_height_m": observed["deposit_height_m"],
        "retained_mass_kg": observed["retained_mass_kg"],
        "probe_v_before_impact_mps": sum(r[iv] for r in before) / len(before) if before else math.nan,
        "probe_h_before_impact_m": sum(r[ih] for r in before) / len(before) if before else math.nan,
        "late_mean_cell_forces_N": [sum(r[2 + c] for r in late) / len(late) for c in range(4)],
    }


def packings(text):
    lo, _, hi = text.partition("-")
    try:
        first, last = int(lo), int(hi or lo)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}': allowed FIRST-LAST or one number, e.g. 101-107")
    if first < 0 or last < first:
        raise argparse.ArgumentTypeError(f"'{text}': allowed 0 <= FIRST <= LAST")
    return list(range(first, last + 1))


def main():
    argv = sys.argv[1:]
    extra = []
    if "--" in argv:
        k = argv.index("--")
        argv, extra = argv[:k], argv[k + 1:]
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("out_json")
    p.add_argument("--packings", type=packings, default=packings("101-107"))
    p.add_argument("--jobs", type=int, default=2)
    a = p.parse_args(argv)
    if len(a.packings) < 2:
        p.error("--packings: at least two, for a standard deviation")
    if a.jobs < 1:
        p.error(f"--jobs {a.jobs}: allowed >= 1")
    work = tempfile.mkdtemp(prefix="liggghts-ensemble-")

    def run(k):
        name = f"run-{k}"
        cmd = [sys.executable, RECORDER, work, name, *extra, "--packing", str(k), "--noise-sd", "0", "--np", "1"]
        done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if done.returncode != 0:
            sys.exit(f"liggghts_ensemble: packing {k} failed (runs so far kept in {work}): {done.stderr[-400:]}")
        return os.path.join(work, name)

    with ThreadPoolExecutor(max_workers=a.jobs) as pool:
        prefixes = list(pool.map(run, a.packings))
    runs = [quantities(x) for x in prefixes]
    with open(prefixes[0] + ".effect.json") as f:
        effect = json.load(f)
    out = {"about": ("LIGGGHTS 3.8 (Debian) ensemble of flume-A, data/peer/SCENARIO.md, made by bench/liggghts_ensemble.py: "
                     f"{len(runs)} packings ({a.packings[0]}–{a.packings[-1]}, bench/liggghts_recording.py --packing), "
                     "no load-cell noise; quantities of SCENARIO.md §6 (peak_time_20ms_avg_s: the time of the 20 ms peak)"),
           "changed": effect.get("changed", {}), "recording_options": extra, "packings": a.packings}
    for key in runs[0]:
        if isinstance(runs[0][key], list):
            cols = list(zip(*(r[key] for r in runs)))
            out[key] = {"mean": [statistics.mean(c) for c in cols], "sd": [statistics.stdev(c) for c in cols],
                        "n": len(runs), "values": [r[key] for r in runs]}
        else:
            v = [r[key] for r in runs]
            out[key] = {"mean": statistics.mean(v), "sd": statistics.stdev(v), "n": len(v), "values": v}
    tmp = a.out_json + ".tmp"
    with open(tmp, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    os.replace(tmp, a.out_json)
    for x in prefixes:
        for ext in (".force.csv", ".probe.csv", ".observed.json", ".effect.json"):
            os.remove(x + ext)
    os.rmdir(work)
    print(f"wrote {a.out_json}: {len(runs)} runs")


if __name__ == "__main__":
    main()
