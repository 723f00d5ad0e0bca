#!/usr/bin/env python3
"""The diagnosis scoreboard: what `rampart diagnose` concluded on LIGGGHTS recordings of flume-A
against what each recording conceals (docs/diagnosis.md, "Scoreboard").

  python3 bench/scoreboard.py OUT_DIR [--markdown FILE]

OUT_DIR holds one folder per recording with its diagnosis.json (bench/scoreboard.sh makes them).
What a recording conceals is read only here, to score: from NAME.effect.json beside the recordings
of bench/recordings/liggghts-flume-a (written by bench/liggghts_recording.py), or, for the peer
set, tests/long/peer-labels.json (a copy of ../shared/data/peer/labels.json). The diagnosis never
reads either.

A recording counts as right when the mechanism fitted is the one concealed, and, for a recording
with nothing concealed, when the verdict is `no-significant-mismatch`. "holds" says whether the
fitted interval holds the concealed value, where the two parameters mean the same thing.
"""
import argparse
import collections
import json
import os
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RECORDINGS = os.path.join(ROOT, "bench", "recordings", "liggghts-flume-a")
PEER_LABELS = os.path.join(ROOT, "tests", "long", "peer-labels.json")

# The deck's values (data/peer/SCENARIO.md): a change to one of them is the concealed effect.
DECK_PARTICLE_FRICTION = 0.4


def concealed_from_effect(changed):
    """(mechanism, value or None where the parameters differ in meaning, text) from effect.json's `changed`."""
    found = []
    for key, v in changed.items():
        if key == "particle_friction":
            if v != DECK_PARTICLE_FRICTION:
                found.append(("particle_friction", v, f"particle friction {v:g} (0.4)"))
        elif key == "basal_friction":
            found.append(("basal_friction", v, f"basal friction {v:g} (0.4)"))
        elif key == "sidewall_friction":
            found.append(("sidewall_friction", v, f"side-wall friction {v:g} (frictionless)"))
        elif key == "restitution":
            found.append(("restitution", v, f"restitution {v:g} (0.5)"))
        elif key == "cohesion_energy_density_J_per_m3":
            found.append(("cohesion", v, f"cohesion {v:,.0f} J/m³ (none)".replace(",", " ")))
        elif key.startswith("rolling_resistance_"):
            found.append(("rolling_resistance", v, f"rolling resistance {key.rsplit('_', 1)[1]} {v:g} (none)"))
        elif key == "size_spread":
            found.append(("polydispersity", None, f"five sizes, spread {v:g} (one size)"))
        elif key == "particle_shape":
            found.append(("particle_shape", None, "rigid dimers (spheres)"))
        elif key == "viscous_gamma_kg_per_s":
            found.append(("air_drag", None, f"linear drag γ = {v:g} kg/s (none)"))
        elif key in ("packing", "slope_deg", "diameters_m"):
            pass  # another draw or another scenario, not a concealed effect
        else:
            sys.exit(f"scoreboard: effect.json key {key!r} is not one this script knows")
    if len(found) > 1:
        return [m for m, _, _ in found], None, " + ".join(t for _, _, t in found)
    if not found:
        return None, None, "none (another packing)"
    return found[0]


def label_of(name):
    path = os.path.join(RECORDINGS, name + ".effect.json")
    if os.path.exists(path):
        with open(path) as f:
            return concealed_from_effect(json.load(f)["changed"])
    with open(PEER_LABELS) as f:
        peer = json.load(f)
    if name not in peer:
        sys.exit(f"scoreboard: {name}: neither {path} nor an entry in {PEER_LABELS}")
    m, v = peer[name]["mechanism"], peer[name]["value"]
    if m is None:
        return None, None, f"none ({name})"
    # The deck's value beside the concealed one, as the draws' labels give it (SCENARIO.md).
    deck = {"rolling_resistance": ("rolling resistance", "none"), "sidewall_friction": ("side-wall friction", "frictionless"),
            "basal_friction": ("basal friction", "0.4"), "particle_friction": ("particle friction", "0.4"),
            "restitution": ("restitution", "0.5"), "cohesion": ("cohesion", "none")}
    what, was = deck.get(m, (m.replace("_", " "), "?"))
    return m, v, f"{what} {v:g} ({was}; {name})"


def fmt(v):
    return f"{v:.4g}" if abs(v) < 1000 else f"{v:,.0f}".replace(",", " ")


def row_of(out_dir, name):
    with open(os.path.join(out_dir, name, "diagnosis.json")) as f:
        j = json.load(f)
    mech, val, eff = label_of(name)
    sel = j.get("selected")
    fitted, fit, holds, value = "—", "—", None, "—"
    if sel:
        m = sel["mechanism"]
        fitted = "+".join(m) if isinstance(m, list) else m
        (_, pv), = list(sel["parameters"].items())[:1]
        lo, hi = pv["interval"]
        fit = f"{fmt(pv['value'])} ({fmt(lo)}–{fmt(hi)})"
        value = fmt(pv["value"])
        if val is not None and fitted == mech:
            holds = lo <= val <= hi
    if mech is None:
        right = j["verdict"] == "no-significant-mismatch"
    else:
        right = fitted == ("+".join(mech) if isinstance(mech, list) else mech)
    rivals = ", ".join(r if isinstance(r, str) else r.get("mechanism", "?") for r in (j.get("rivals") or []))
    before, after, floor = j.get("rmse_before_N"), j.get("rmse_after_N"), j.get("rmse_floor_N")
    rmse = f"{before:.3g} → {after:.3g} ({floor:.3g})" if after is not None else f"{before:.3g} ({floor:.3g})"
    return dict(name=name, effect=eff, mech=mech, verdict=j["verdict"], fitted=fitted, fit=fit, value=value, holds=holds,
                right=right, rivals=rivals, rmse=rmse, runs=f"{j['runs']} + {j['runs_reused']} reused, {j['wall_s']:.0f} s")


def table(rows):
    lines = ["| concealed effect (the scenario's value) | recordings | right | fitted values (intervals holding the concealed value) | otherwise |",
             "|---|---|---|---|---|"]
    groups = collections.OrderedDict()
    for r in rows:
        groups.setdefault("none (controls: the peer's and other packings)" if r["mech"] is None else r["effect"], []).append(r)
    for eff, rs in groups.items():
        ok = [r for r in rs if r["right"]]
        wrong = "; ".join(f"{r['name']}: {r['verdict']}" + (f", {r['fitted']} {r['value']}" if r["fitted"] != "—" else "")
                          + (f" ({r['rivals']} named)" if r["rivals"] else "") for r in rs if not r["right"])
        if rs[0]["mech"] is None:
            lines.append(f"| {eff} | {len(rs)} | **{len(ok)}/{len(rs)}** `no-significant-mismatch` | — | {wrong} |")
            continue
        comparable = [r for r in ok if r["holds"] is not None]
        held = f" ({sum(1 for r in comparable if r['holds'])}/{len(comparable)})" if comparable else ""
        lines.append(f"| {eff} | {len(rs)} | **{len(ok)}/{len(rs)}** | {', '.join(r['value'] for r in ok)}{held} | {wrong} |")
    lines += ["", "| recording | concealed | verdict | fitted | value (interval) | RMSE before → after (floor), N | rivals named | runs |",
              "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['name']} | {r['effect']} | {r['verdict']} | {r['fitted']} | {r['fit']} | {r['rmse']} | {r['rivals']} | {r['runs']} |")
    effects = [r for r in rows if r["mech"] is not None]
    controls = [r for r in rows if r["mech"] is None]
    lines += ["", f"Concealed mechanism fitted on {sum(r['right'] for r in effects)} of {len(effects)} recordings with an effect; "
                  f"`no-significant-mismatch` on {sum(r['right'] for r in controls)} of {len(controls)} without one."]
    return "\n".join(lines) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("out_dir")
    p.add_argument("--markdown", help="write the tables here too (atomically)")
    a = p.parse_args()
    names = sorted(n for n in os.listdir(a.out_dir) if os.path.exists(os.path.join(a.out_dir, n, "diagnosis.json")))
    if not names:
        sys.exit(f"scoreboard: {a.out_dir}: no NAME/diagnosis.json")
    peer_first = sorted(names, key=lambda n: (not n.startswith("peer-"), n))
    text = table([row_of(a.out_dir, n) for n in peer_first])
    sys.stdout.write(text)
    if a.markdown:
        fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(a.markdown)) or ".", prefix=".scoreboard.")
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.replace(tmp, a.markdown)


if __name__ == "__main__":
    main()
