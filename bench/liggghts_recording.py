#!/usr/bin/env python3
"""A LIGGGHTS 3.8 recording of flume-A with one effect concealed, in the form of the peer set.

Runs data/peer/liggghts-in.flume (the deck of data/peer/SCENARIO.md) with the changes asked for,
then writes what a lab hands over, as the peer recordings are (SCENARIO.md §6):
  NAME.force.csv     t_s,F_total_N,F_cell1_N..F_cell4_N, 1 ms means, 0.05 N of white Gaussian
                     noise added to every column independently (--noise-sd; 0 writes them as computed)
  NAME.probe.csv     t_s,v_mean_mps,h_flow_m,n_particles every 10 ms, as recorded
  NAME.observed.json deposit height (max z + r over 1.28 <= x < 1.30 m) and retained mass
                     (x < 1.30 m) at t = 2.5 s
  NAME.effect.json   what was changed (for the one who diagnoses it afterwards, not for Rampart)

  python3 bench/liggghts_recording.py OUT_DIR NAME [--particle-friction MU] [--basal-friction MU]
      [--sidewall-friction MU] [--restitution E] [--cohesion K_J_per_m3] [--rolling-epsd2 MU_R]
      [--rolling-cdt MU_R] [--size-spread W] [--shape dimer [--dimer-distance F]] [--viscous GAMMA_kg_per_s] [--slope DEG] [--packing N]
      [--noise-seed N] [--noise-sd N] [--np RANKS]

--size-spread W inserts five equally numerous diameters d·(1 + W·k/2), k = -2..2 (LIGGGHTS-PUBLIC
3.8 templates take one constant radius each), by count as the deck does: the count and the mean
diameter are kept, the mass rises by the mean of (1 + W·k/2)^3.

--shape dimer replaces every sphere by a rigid dimer (LIGGGHTS's `fix multisphere`): two equal
spheres of radius a whose centres lie f·a apart (--dimer-distance f, 0 < f <= 2; default 1), the
union's volume (the two spheres less their lens, π(4a + fa)(2a − fa)²/12) the deck's sphere's, so
the count (8000) and the mass are kept; the insertion box is
raised to z = 0.30 m, as the dimers' bounding spheres (1.5a) need twice the room. LIGGGHTS gives
each member atom the body's mass, so the retained mass counts each body once.

--viscous GAMMA adds LAMMPS's `fix viscous`, a force −γ·v on every grain from insertion on (γ in
kg/s, the same for every grain): the one drag a LIGGGHTS-PUBLIC deck has without a CFD coupling.

--slope DEG tilts the chute to another angle (the deck's gravity g·(sin θ, 0, −cos θ), SCENARIO.md §1:
30°): not a concealed effect but another scenario, to diagnose with a scenario file of that slope
(bench/scenarios/flume-a-35.toml for 35°). It is written to NAME.effect.json as `slope_deg`.

--packing N draws another packing (the insertion seeds of the deck, shifted to the N-th primes
after them); the deck's own is N = 0. Needs the Debian package `liggghts` (installed if missing,
as bench/compare_liggghts.sh does). A benchmark tool: the diagnosis never runs LIGGGHTS.
"""
import argparse
import json
import math
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DECK = os.path.join(ROOT, "data", "peer", "liggghts-in.flume")
MESH = os.path.join(ROOT, "data", "peer", "liggghts-barrier.stl")
DT_S = 4e-5
TYPES = 4  # 1 particles, 2 base, 3 side walls, 4 barrier/gate/back wall


def is_prime(n):
    if n < 2:
        return False
    f = 2
    while f * f <= n:
        if n % f == 0:
            return False
        f += 1
    return True


def next_prime(n, k):
    """The k-th prime after n (k = 0: n itself)."""
    while k > 0:
        n += 1
        if is_prime(n):
            k -= 1
    return n


def matrix_line(name, values):
    flat = " ".join(f"{values[i][j]:.10g}" for i in range(TYPES) for j in range(TYPES))
    return f"fix {name} all property/global {{}} peratomtypepair {TYPES} {flat}"


def edit_deck(text, a):
    effect = {}
    # Friction matrix of the deck: 0.4 particle-particle and particle-base, 0 elsewhere.
    mu = [[0.0] * TYPES for _ in range(TYPES)]
    mu[0][0] = 0.4
    mu[0][1] = mu[1][0] = 0.4
    if a.particle_friction is not None:
        mu[0][0] = a.particle_friction
        effect["particle_friction"] = a.particle_friction
    if a.basal_friction is not None:
        mu[0][1] = mu[1][0] = a.basal_friction
        effect["basal_friction"] = a.basal_friction
    if a.sidewall_friction is not None:
        mu[0][2] = mu[2][0] = a.sidewall_friction
        effect["sidewall_friction"] = a.sidewall_friction
    text = re.sub(r"^fix m4 all property/global coefficientFriction .*$",
                  matrix_line("m4", mu).format("coefficientFriction"), text, flags=re.M)
    if a.restitution is not None:
        e = [[a.restitution] * TYPES for _ in range(TYPES)]
        text = re.sub(r"^fix m3 all property/global coefficientRestitution .*$",
                      matrix_line("m3", e).format("coefficientRestitution"), text, flags=re.M)
        effect["restitution"] = a.restitution
    extra = []
    pair_models, wall_models = "", ""
    if a.cohesion is not None:
        # Between particles only, as Rampart's cohesion candidate: the walls get no cohesion model.
        k = [[0.0] * TYPES for _ in range(TYPES)]
        k[0][0] = a.cohesion
        extra.append(matrix_line("m5", k).format("cohesionEnergyDensity"))
        pair_models += " cohesion sjkr"
        effect["cohesion_energy_density_J_per_m3"] = a.cohesion
    rolling = None
    if a.rolling_epsd2 is not None:
        rolling = ("epsd2", a.rolling_epsd2)
    if a.rolling_cdt is not None:
        rolling = ("cdt", a.rolling_cdt)
    if rolling:
        # Every contact, particles and walls alike (LIGGGHTS asks for the model on each wall fix).
        r = [[rolling[1]] * TYPES for _ in range(TYPES)]
        extra.append(matrix_line("m6", r).format("coefficientRollingFriction"))
        pair_models += f" rolling_friction {rolling[0]}"
        wall_models += f" rolling_friction {rolling[0]}"
        effect[f"rolling_resistance_{rolling[0]}"] = rolling[1]
    if extra:
        text = re.sub(r"^(fix m4 all property/global coefficientFriction .*)$",
                      lambda m: m.group(1) + "\n" + "\n".join(extra), text, count=1, flags=re.M)
    text = re.sub(r"^pair_style gran model hertz tangential history$",
                  "pair_style gran model hertz tangential history" + pair_models, text, flags=re.M)
    text = re.sub(r"(wall/gran model hertz tangential history)", r"\1" + wall_models, text)
    if a.size_spread is not None:
        line = re.search(r"^fix pts1 all particletemplate/sphere (\d+) atom_type 1 density constant (\S+) radius constant (\S+)$",
                         text, flags=re.M)
        r0, seed0 = float(line.group(3)), int(line.group(1))
        radii = [r0 * (1.0 + a.size_spread * k / 2.0) for k in (-2, -1, 0, 1, 2)]
        templates = [f"fix pts{i + 1} all particletemplate/sphere {next_prime(seed0, 100 * i)} atom_type 1 "
                     f"density constant {line.group(2)} radius constant {r:.10g}" for i, r in enumerate(radii)]
        text = text.replace(line.group(0), "\n".join(templates), 1)
        text = re.sub(r"^(fix pdd1 all particledistribution/discrete/numberbased \d+) 1 pts1 1.0$",
                      lambda m: m.group(1) + " 5 " + " ".join(f"pts{i + 1} 0.2" for i in range(5)), text, count=1, flags=re.M)
        effect["size_spread"] = a.size_spread
        effect["diameters_m"] = [2 * r for r in radii]
    if a.shape == "dimer":
        line = re.search(r"^fix pts1 all particletemplate/sphere (\d+) atom_type 1 density constant (\S+) radius constant (\S+)$",
                         text, flags=re.M)
        if not line:
            sys.exit("liggghts_recording: --shape dimer needs the deck's one sphere template (not with --size-spread)")
        r0, f = float(line.group(3)), a.dimer_distance
        # union volume / a³, two spheres less their lens (π(4 + f)(2 − f)²/12 for radius 1)
        union = 8.0 * math.pi / 3.0 - math.pi * (4.0 + f) * (2.0 - f) ** 2 / 12.0
        a_m = (4.0 * math.pi * r0 ** 3 / 3.0 / union) ** (1.0 / 3.0)
        text = text.replace(line.group(0),
                            f"fix pts1 all particletemplate/multisphere {line.group(1)} atom_type 1 density constant {line.group(2)} "
                            f"nspheres 2 ntry 1000000 spheres {-f * a_m / 2:.10g} 0 0 {a_m:.10g} {f * a_m / 2:.10g} 0 0 {a_m:.10g} type 1", 1)
        text, n1 = re.subn(r"^fix integr all nve/sphere$", "fix integr all multisphere", text, flags=re.M)
        text, n2 = re.subn(r"^(region rins block 0.001 0.299 0.001 0.079 0.001) 0.135 units box$", r"\1 0.30 units box", text, flags=re.M)
        if n1 != 1 or n2 != 1:
            sys.exit("liggghts_recording: --shape dimer: the deck's integrator or insertion region was not found")
        effect["particle_shape"] = {"dimer_sphere_radius_m": a_m, "centre_distance_m": f * a_m, "count_and_mass": "kept"}
    if a.viscous is not None:
        text = re.sub(r"^(fix integr all nve/sphere)$", lambda m: m.group(1) + f"\nfix visc all viscous {a.viscous:.10g}",
                      text, count=1, flags=re.M)
        effect["viscous_gamma_kg_per_s"] = a.viscous
    if a.slope is not None:
        th = math.radians(a.slope)
        text, n = re.subn(r"^fix gravi all gravity 9.81 vector .*$",
                          f"fix gravi all gravity 9.81 vector {math.sin(th):.12f} 0.0 {-math.cos(th):.12f}", text, flags=re.M)
        if n != 1:
            sys.exit("liggghts_recording: the deck's gravity line was not found")
        effect["slope_deg"] = a.slope
    if a.packing:
        for seed in re.findall(r"\b(15485863|32452843|49979687)\b", text):
            text = text.replace(seed, str(next_prime(int(seed), a.packing)), 1)
        effect["packing"] = a.packing
    return text, effect


def read_raw(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            rows.append([float(x) for x in line.split()])
    return rows


def read_dump(path):
    with open(path) as f:
        lines = f.read().splitlines()
    i = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS")))
    cols = lines[i].split()[2:]
    return [dict(zip(cols, map(float, l.split()))) for l in lines[i + 1:] if l.strip()]


def write_atomic(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("out_dir")
    p.add_argument("name")
    for flag in ("particle-friction", "basal-friction", "sidewall-friction", "restitution", "cohesion",
                 "rolling-epsd2", "rolling-cdt", "size-spread", "viscous"):
        p.add_argument("--" + flag, type=float)
    p.add_argument("--shape", choices=["dimer"], help="grains as rigid dimers of the sphere's volume (fix multisphere)")
    p.add_argument("--dimer-distance", type=float, default=1.0, help="the dimer's centre distance over its spheres' radius")
    p.add_argument("--slope", type=float, help="chute angle in degrees (the deck's is 30)")
    p.add_argument("--packing", type=int, default=0)
    p.add_argument("--noise-seed", type=int, default=1)
    p.add_argument("--noise-sd", type=float, default=0.05, help="load-cell noise in N (0: none, for ensemble statistics)")
    p.add_argument("--np", type=int, default=1)
    a = p.parse_args()
    if a.size_spread is not None and not 0.0 <= a.size_spread < 1.0:
        p.error(f"--size-spread {a.size_spread}: the smallest diameter d·(1 - W) must stay positive; allowed 0 <= W < 1")
    if a.slope is not None and not 0.0 < a.slope < 90.0:
        p.error(f"--slope {a.slope}: the chute angle in degrees; allowed 0 < DEG < 90")
    if not 0.0 < a.dimer_distance <= 2.0:
        p.error(f"--dimer-distance {a.dimer_distance}: the centre distance over the radius; allowed 0 < F <= 2")
    if not a.noise_sd >= 0.0:
        p.error(f"--noise-sd {a.noise_sd}: the load-cell noise in N; allowed >= 0")
    if a.viscous is not None and not a.viscous > 0.0:
        p.error(f"--viscous {a.viscous}: a damping coefficient in kg/s; allowed > 0")
    if shutil.which("liggghts") is None:
        sudo = [] if os.geteuid() == 0 else ["sudo"]
        subprocess.run(sudo + ["apt-get", "install", "-y", "-qq", "liggghts"], check=True,
                       env=dict(os.environ, DEBIAN_FRONTEND="noninteractive"), stdout=subprocess.DEVNULL)
    with open(DECK) as f:
        deck, effect = edit_deck(f.read(), a)
    work = tempfile.mkdtemp(prefix="liggghts-")
    write_atomic(os.path.join(work, "in.flume"), deck)
    shutil.copy(MESH, os.path.join(work, "barrier.stl"))
    cmd = ["liggghts", "-in", "in.flume", "-log", "log.liggghts"]
    if a.np > 1:
        deck = deck.replace("create_box", "processors 1 2 1\ncreate_box", 1)
        write_atomic(os.path.join(work, "in.flume"), deck)
        cmd = ["mpirun", "--allow-run-as-root", "-np", str(a.np)] + cmd
    run = subprocess.run(cmd, cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if run.returncode != 0 or not os.path.exists(os.path.join(work, "state_062500.dump")):
        sys.exit(f"liggghts_recording: LIGGGHTS failed in {work} (see log.liggghts): {run.stderr[-400:]}")

    os.makedirs(a.out_dir, exist_ok=True)
    base = os.path.join(a.out_dir, a.name)
    rng = random.Random(a.noise_seed)
    force = read_raw(os.path.join(work, "force.raw"))
    lines = ["t_s,F_total_N,F_cell1_N,F_cell2_N,F_cell3_N,F_cell4_N"]
    for row in force:
        step, cols = row[0], row[1:6]
        if step <= 0:
            continue
        noisy = [c + rng.gauss(0.0, a.noise_sd) if a.noise_sd > 0.0 else c for c in cols]
        lines.append(f"{step * DT_S:.3f}," + ",".join(f"{v:.5f}" for v in noisy))
    write_atomic(base + ".force.csv", "\n".join(lines) + "\n")

    probe = read_raw(os.path.join(work, "probe.raw"))
    plines = ["t_s,v_mean_mps,h_flow_m,n_particles"]
    for step, n, vsum, top in probe:
        n_i = int(round(n))
        v = vsum / n if n_i > 0 else 0.0
        h = top if n_i > 0 else 0.0
        plines.append(f"{step * DT_S:.3f},{v:.6g},{h:.6g},{n_i}")
    write_atomic(base + ".probe.csv", "\n".join(plines) + "\n")

    atoms = read_dump(os.path.join(work, "state_062500.dump"))
    deposit = max((q["z"] + q["radius"] for q in atoms if 1.28 <= q["x"] < 1.30), default=0.0)
    members = 2 if a.shape == "dimer" else 1  # a multisphere body's atoms each carry the body's mass
    retained = sum(q["mass"] for q in atoms if q["x"] < 1.30) / members
    write_atomic(base + ".observed.json", json.dumps({"deposit_height_m": deposit, "retained_mass_kg": retained}, indent=1) + "\n")
    write_atomic(base + ".effect.json", json.dumps({"liggghts": "3.8.0 (Debian)", "changed": effect,
                                                     "noise_sd_N": a.noise_sd, "noise_seed": a.noise_seed}, indent=1) + "\n")
    shutil.rmtree(work)
    print(f"{base}: {len(lines) - 1} force rows, {len(plines) - 1} probe rows, deposit {deposit:.4f} m, retained {retained:.4f} kg")


if __name__ == "__main__":
    main()
