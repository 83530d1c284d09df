#!/usr/bin/env python3
"""Checks a resumed cpmFoam run against an uninterrupted one (standard
library only; docs/cpmFoam.md, "Restart").

  check_restart.py REF RUN --time T --dt DT --particles N [--identical]
                   [--thermo-every K]

REF and RUN are case folders (holding CFD/), both run to time T with fluid
step DT; RUN was stopped and resumed. Always checked on RUN:
  - its log.cpmFoam says it resumed;
  - postProcessing/pressureDrop.dat has one row per fluid step, DT apart,
    from DT to T, with N particles in every row: no gap, no repeat;
  - the LIGGGHTS thermo rows' steps rise strictly (no repeated row) and
    include every multiple of K (no gap);
  - every particle dump (CFD/dump_*.txt) holds N distinct atom ids, and
    RUN has every dump that REF has.
With --identical, also: the gas fields U, p and phi at T (of every
processor folder), the particles' restart file at T, pressureDrop.dat and
every dump are byte for byte those of REF.
"""
import argparse
import filecmp
import glob
import os
import sys

from cpm_logs import thermo_rows


def fail(msg):
    sys.exit("check_restart.py: FAILED: " + msg)


def time_folders(cfd, t):
    procs = sorted(glob.glob(os.path.join(cfd, "processor[0-9]*")))
    roots = procs if procs else [cfd]
    folders = []
    for root in roots:
        names = [d for d in os.listdir(root) if _is_time(d) and abs(float(d) - t) < 1e-9]
        if len(names) != 1:
            fail(f"{root} has no time folder {t}")
        folders.append(os.path.join(root, names[0]))
    return folders


def _is_time(name):
    try:
        float(name)
        return True
    except ValueError:
        return False


def dp_rows(cfd):
    rows = []
    with open(os.path.join(cfd, "postProcessing", "pressureDrop.dat")) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            w = line.split()
            rows.append((float(w[0]), float(w[-1])))
    return rows


def dump_atoms(path):
    with open(path) as f:
        lines = f.read().splitlines()
    n = int(lines[lines.index("ITEM: NUMBER OF ATOMS") + 1])
    start = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
    ids = {int(l.split()[0]) for l in lines[start:start + n]}
    return n, len(ids)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("ref")
    p.add_argument("run")
    p.add_argument("--time", type=float, required=True)
    p.add_argument("--dt", type=float, required=True)
    p.add_argument("--particles", type=int, required=True)
    p.add_argument("--identical", action="store_true")
    p.add_argument("--thermo-every", type=int, default=0)
    a = p.parse_args()
    ref, run = os.path.join(a.ref, "CFD"), os.path.join(a.run, "CFD")

    with open(os.path.join(run, "log.cpmFoam")) as f:
        if "cpmParticleCloud: resuming at t =" not in f.read():
            fail(f"{run}/log.cpmFoam does not say that the run resumed")

    rows = dp_rows(run)
    steps = round(a.time / a.dt)
    times = [t for t, _ in rows]
    if len(rows) != steps or any(abs(t - (k + 1) * a.dt) > 0.01 * a.dt for k, t in enumerate(times)):
        repeats = len(times) - len(set(times))
        fail(f"pressureDrop.dat has {len(rows)} rows ({repeats} repeated), not one per fluid step ({steps})")
    if any(n != a.particles for _, n in rows):
        fail(f"pressureDrop.dat: the particle count is not {a.particles} in every row")
    print(f"pressureDrop.dat: {len(rows)} rows, {a.dt} s apart, {a.particles} particles in each")

    thermo = [int(r["Step"]) for r in thermo_rows(os.path.join(run, "log.liggghts"))]
    if any(b <= s for s, b in zip(thermo, thermo[1:])):
        fail(f"log.liggghts: thermo steps do not rise strictly: {thermo}")
    if a.thermo_every:
        missing = [s for s in range(0, thermo[-1] + 1, a.thermo_every) if s not in thermo]
        if missing:
            fail(f"log.liggghts: no thermo row at steps {missing[:5]}")
    print(f"log.liggghts: {len(thermo)} thermo rows, steps rising ({thermo[0]} ... {thermo[-1]})")

    ref_dumps = sorted(os.path.basename(d) for d in glob.glob(os.path.join(ref, "dump_*.txt")))
    run_dumps = sorted(os.path.basename(d) for d in glob.glob(os.path.join(run, "dump_*.txt")))
    if not ref_dumps:
        fail(f"{ref} has no dump_*.txt")
    if set(ref_dumps) - set(run_dumps):
        fail(f"dumps missing after the resume: {sorted(set(ref_dumps) - set(run_dumps))[:5]}")
    for d in run_dumps:
        n, distinct = dump_atoms(os.path.join(run, d))
        if n != a.particles or distinct != a.particles:
            fail(f"{d}: {n} atoms, {distinct} distinct ids, not {a.particles}")
    print(f"dumps: {len(run_dumps)}, each with {a.particles} distinct atoms")

    if a.identical:
        pairs = []
        for rf, uf in zip(time_folders(ref, a.time), time_folders(run, a.time)):
            pairs += [(os.path.join(rf, f), os.path.join(uf, f)) for f in ("U", "p", "phi")]
        name = os.path.basename(time_folders(ref, a.time)[0]) + ".liggghts"
        pairs.append((os.path.join(ref, "restart", name), os.path.join(run, "restart", name)))
        pairs.append(tuple(os.path.join(c, "postProcessing", "pressureDrop.dat") for c in (ref, run)))
        pairs += [(os.path.join(ref, d), os.path.join(run, d)) for d in ref_dumps]
        differ = [r for r, u in pairs if not filecmp.cmp(r, u, shallow=False)]
        if differ:
            fail(f"{len(differ)} of {len(pairs)} files differ from the uninterrupted run's: {differ[:4]}")
        print(f"identical to the uninterrupted run: {len(pairs)} files (gas fields, particles, pressure drop, dumps)")
    print("check_restart.py: OK")


if __name__ == "__main__":
    main()
