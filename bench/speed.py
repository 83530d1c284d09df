#!/usr/bin/python3
"""The table of bench/speed.sh: wall and CPU seconds per simulated second of
MPPICFoam, DEM and CPM over their windows, the ratios, CPM's split, peak RSS.
  speed.py OUT --mppic T0 T1 --dem T0 T1 --cpm T0 T1
CPM's split comes from cpmFoam's own log (cumulative shares at the window's
ends): the particle step with fix cpm's phases and the rest of LIGGGHTS, the
two coupling directions, the gas solver with its momentum predictor and
pressure correctors."""
import argparse
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "validation"))
from cfdcpm_validation import readers  # noqa: E402

PROGRESS = re.compile(r"cpmFoam: t = ([0-9.eE+-]+) s, (\d+) coupling steps, [0-9.eE+-]+ steps/s, "
                      r"([0-9.eE+-]+) s wall per simulated s.*particles (\d+)")
SPLIT = re.compile(r"cpmFoam: wall time split: particles \(LIGGGHTS\) ([0-9.eE+-]+)%, gas to particles "
                   r"([0-9.eE+-]+)%, particles to gas ([0-9.eE+-]+)%, gas solver and output ([0-9.eE+-]+)%"
                   r"(?: \(momentum ([0-9.eE+-]+)%, pressure ([0-9.eE+-]+)%\))?")
PARTICLE_SPLIT = re.compile(r"cpmFoam: particle step split \(fix cpm on rank 0\):(.*)")
PART = re.compile(r" ([^,]+?) ([0-9.eE+-]+)%,?")
PARTS = ["particle step (LIGGGHTS)", "gas to particles", "particles to gas", "gas solver and output"]
GAS_PARTS = ["momentum predictor", "pressure correctors"]


def split_at(log):
    """{t: (steps, particles, [(name, seconds since the start, depth)])} from the progress lines:
    depth 0 the four parts of a coupling step, depth 1 the parts of the particle step
    (fix cpm's phases, listed under it) and of the gas solver (listed last)."""
    out, last = {}, None
    with open(log, errors="replace") as f:
        for line in f:
            m = PROGRESS.search(line)
            if m:
                last = (float(m.group(1)), int(m.group(2)), float(m.group(3)), int(m.group(4)))
                continue
            s, ps = SPLIT.search(line), PARTICLE_SPLIT.search(line)
            if s and last:
                t, steps, per_s, particles = last
                wall = per_s * t
                g = [float(x) / 100 * wall if x is not None else None for x in s.groups()]
                rows = [(n, v, 0) for n, v in zip(PARTS, g[:4])]
                rows += [(n, v, 1) for n, v in zip(GAS_PARTS, g[4:6]) if v is not None]
                out[round(t, 6)] = (steps, particles, rows, wall)
            elif ps and last and round(last[0], 6) in out:
                steps, particles, rows, wall = out[round(last[0], 6)]
                inner = [(n.strip(), float(v) / 100 * wall, 1) for n, v in PART.findall(ps.group(1))]
                out[round(last[0], 6)] = (steps, particles, rows[:1] + inner + rows[1:], wall)
    return {t: v[:3] for t, v in out.items()}


def cpm_split(log, t0, t1):
    table = split_at(log)
    a, b = table.get(round(t0, 6)), table.get(round(t1, 6))
    if not a or not b:
        return None
    steps = b[0] - a[0]
    before = {name: sec for name, sec, _ in a[2]}
    # a part logged only at the window's end (older log lines at its start) has no window value
    rows = [(name, sec - before[name], depth) for name, sec, depth in b[2] if name in before]
    return steps, b[1], rows


LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on \d+ procs(?: \([^)]*\))? for (\d+) steps with (\d+) atoms")
PHASES = re.compile(r"^dry-bed phases: (.*)$")
MEMORY = re.compile(r"fix cpm: memory [0-9.]+ MiB on rank 0 \(([0-9.]+) bytes per local particle, ([0-9.]+) per window cell, "
                    r"(\d+) of the grid's \d+ cells in its window\)")
DRY_PHASES = ["kick drift walls", "cell sums", "cell fields", "kick collision walls"]


def dry_bed(log):
    """(particles, cells, ns per particle-step of the timed run, [ns of each fix cpm phase],
    bytes per particle, bytes per cell) of a bench/speed/in.dry-bed log, or None."""
    loops, phases, memory = [], [], None
    with open(log, errors="replace") as f:
        for line in f:
            m = LOOP.search(line)
            if m:
                loops.append((float(m.group(1)), int(m.group(2)), int(m.group(3))))
            p = PHASES.search(line)
            if p:
                phases.append([float(x) for x in p.group(1).split()])
            q = MEMORY.search(line)
            if q:
                memory = (float(q.group(1)), float(q.group(2)), int(q.group(3)))
    if len(loops) < 2 or len(phases) < 2 or memory is None:
        return None
    seconds, steps, particles = loops[-1]
    scale = 1e9 / (steps * particles)
    parts = [(b - a) * scale for a, b in zip(phases[-2], phases[-1])]
    return particles, memory[2], seconds * scale, parts, memory[0], memory[1]


def print_dry(out):
    rows = []
    for name in sorted(os.listdir(out)):
        m = re.fullmatch(r"dry-(\d+)\.log", name)
        if m:
            r = dry_bed(os.path.join(out, name))
            if r:
                rows.append((r, rss(os.path.join(out, f"dry-{m.group(1)}.rss"))))
    if not rows:
        return
    rows.sort(key=lambda x: x[0][0])
    print("\ndry fix cpm bed (no gas, Table 3's cells and particles per cell), ns per particle-step over"
          " 50 steps after 50:")
    head = ["particles", "cells", "total"] + DRY_PHASES + ["rest", "B/particle", "B/cell", "RSS MiB"]
    print(" ".join(f"{h:>{max(len(h), 9)}}" for h in head))
    for (particles, cells, total, parts, per_particle, per_cell), mem in rows:
        vals = [f"{particles:>9d}", f"{cells:>9d}", f"{total:>9.1f}"] + \
               [f"{v:>{max(len(n), 9)}.1f}" for n, v in zip(DRY_PHASES, parts)] + \
               [f"{total - sum(parts):>9.1f}", f"{per_particle:>10.0f}", f"{per_cell:>9.0f}", f"{mem:>9.0f}"]
        print(" ".join(vals))
    totals = [r[0][2] for r in rows]
    print(f"largest / smallest ns per particle-step: {max(totals) / min(totals):.2f} (goal: at most 1.20)")


def print_mesh_paths(out, window, mode="dem"):
    """speed.sh --mesh-paths (--cpm-mesh-paths): DEM with divided (CPM, fix cpm on its grid or on the mesh)
    on the uniform fast path and on the general path."""
    logs = {k: os.path.join(out, k, "CFD", "log.cpmFoam") for k in (mode + "-uniform", mode + "-general")}
    if not all(os.path.exists(log) for log in logs.values()):
        return
    what = "DEM on Table 3's mesh with divided" if mode == "dem" else \
        "CPM on Table 3's mesh (fix cpm cells 3 15 45, or mesh with its six planes)"
    print(f"\n{what}, the two mesh paths (issue 29), over {window[0]:g}-{window[1]:g} s:")
    print(f"{'path':<22} {'wall s/sim s':>13} {'coupling s/sim s':>17} {'coupling ns/particle-step':>26}"
          f" {'particle step s/sim s':>22}")
    cost = {}
    for k, log in logs.items():
        wall, _ = readers.wall_per_simulated_second(log, *window)
        table = split_at(log)
        a, b = table.get(round(window[0], 6)), table.get(round(window[1], 6))
        coupling = ns = particle = float("nan")
        if a and b:   # gas to particles + particles to gas, from the cumulative split
            seconds = lambda row, parts: sum(sec for name, sec, depth in row[2] if depth == 0 and name in parts)
            coupling = (seconds(b, PARTS[1:3]) - seconds(a, PARTS[1:3])) / (window[1] - window[0])
            ns = (seconds(b, PARTS[1:3]) - seconds(a, PARTS[1:3])) / ((b[0] - a[0]) * b[1]) * 1e9
            particle = (seconds(b, PARTS[:1]) - seconds(a, PARTS[:1])) / (window[1] - window[0])
        cost[k] = (wall, coupling, particle)
        print(f"{k:<22} {wall:>13.1f} {coupling:>17.2f} {ns:>26.1f} {particle:>22.2f}")
    (wu, cu, pu), (wg, cg, pg) = cost[mode + "-uniform"], cost[mode + "-general"]
    print(f"general / fast path: wall {wg / wu:.2f}x, coupling {cg / cu:.2f}x, particle step {pg / pu:.2f}x"
          f" (goal: at most 1.5x)")


def rss(path):
    try:
        with open(path) as f:
            return int(f.read().split()[-1]) / 1024.0
    except (OSError, ValueError, IndexError):
        return float("nan")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("out")
    for k in ("mppic", "dem", "cpm"):
        p.add_argument("--" + k, type=float, nargs=2, required=True)
    a = p.parse_args()
    logs = {"mppic": os.path.join(a.out, "mppic", "log.MPPICFoam"),
            "dem": os.path.join(a.out, "dem", "CFD", "log.cpmFoam"),
            "cpm": os.path.join(a.out, "cpm", "CFD", "log.cpmFoam")}
    names = {"mppic": "MPPICFoam (tutorial)", "dem": "goldschmidt DEM", "cpm": "goldschmidt CPM"}
    rows = {}
    for k, log in logs.items():
        if not os.path.exists(log):
            continue   # not run (speed.sh --runs)
        t0, t1 = getattr(a, k)
        wall, span = readers.wall_per_simulated_second(log, t0, t1)
        cpu, _ = readers.wall_per_simulated_second(log, t0, t1, which="ExecutionTime")
        rows[k] = (wall, cpu, span, rss(os.path.join(a.out, k + ".rss")))
    print(f"\n{'run':<22} {'window [s]':>11} {'wall s/sim s':>13} {'CPU s/sim s':>12} {'peak RSS [MiB]':>15}")
    for k, (wall, cpu, span, mem) in rows.items():
        print(f"{names[k]:<22} {span[0]:>5g}-{span[1]:<5g} {wall:>13.1f} {cpu:>12.1f} {mem:>15.0f}")
    with_log = os.path.join(a.out, "cpm-with", "CFD", "log.cpmFoam")
    if "cpm" in rows and os.path.exists(with_log):   # speed.sh --cpm-with: the same CPM with keywords added
        wall, span = readers.wall_per_simulated_second(with_log, *a.cpm)
        cpu, _ = readers.wall_per_simulated_second(with_log, *a.cpm, which="ExecutionTime")
        keywords = open(os.path.join(a.out, "cpm-with.keywords")).read().strip()
        print(f"{'goldschmidt CPM with':<22} {span[0]:>5g}-{span[1]:<5g} {wall:>13.1f} {cpu:>12.1f} "
              f"{rss(os.path.join(a.out, 'cpm-with.rss')):>15.0f}   (fix cpm ... {keywords})")
        print(f"  its cost over the default CPM: wall {wall / rows['cpm'][0]:.3f}x, CPU {cpu / rows['cpm'][1]:.3f}x")
    print_mesh_paths(a.out, a.dem)
    print_mesh_paths(a.out, a.cpm, "cpm")
    if all(k in rows for k in logs):
        cw, cc = rows["cpm"][0], rows["cpm"][1]
        print(f"\nratios (wall): MPPICFoam / CPM {rows['mppic'][0] / cw:.1f}x, DEM / CPM {rows['dem'][0] / cw:.1f}x;"
              f" (CPU): {rows['mppic'][1] / cc:.1f}x, {rows['dem'][1] / cc:.1f}x")
    if "cpm" not in rows:
        print_dry(a.out)
        return
    s = cpm_split(logs["cpm"], *a.cpm)
    if s:
        steps, particles, rows = s
        print(f"\nCPM split over {a.cpm[0]:g}-{a.cpm[1]:g} s ({steps} fluid steps, {particles} particles):")
        print(f"{'part':<48} {'share':>7} {'ns per particle-step':>21} {'ms per fluid step':>18}")
        total = sum(sec for _, sec, depth in rows if depth == 0)
        for name, sec, depth in rows:
            label = ("  " * depth) + name
            print(f"{label:<48} {sec / total:>7.1%} {sec / (steps * particles) * 1e9:>21.1f} {sec / steps * 1e3:>18.3f}")
    else:
        print("\nCPM split: no progress lines at the window's ends in the log (logInterval?)")
    print_dry(a.out)


if __name__ == "__main__":
    main()
