#!/usr/bin/env python3
"""Physics checks on one fix cpm run (thermo log and cell files).

  check_cpm_run.py freefall LOG --dt DT --g G [--column vzcm] [--rtol 1e-9] [--report-only]
      the centre-of-mass acceleration, from successive thermo rows of the
      COM velocity column, equals G (signed) to rtol at every row.
  check_cpm_run.py pour LOG CELLS.vtk --eps-max E [--margin 0.02] [--interior-lo 0.55]
                   [--interior-margin 0.01] [--natoms N]
      at no thermo row max cell eps_s (column cpm[1], as LIGGGHTS prints f_cpm[1]) exceeds E + margin;
      the atom count never changes; the interior mean eps_s of the settled
      bed in CELLS.vtk lies in [interior-lo, E + interior-margin].
  check_cpm_run.py rest LOG --column vmean --from STEP [--to STEP] [--scale S] --below 1e-3
      the column (times S) stays below the bound for every row with
      STEP_from <= step <= STEP_to (e.g. a mean displacement divided by its
      time window: --column dmean --scale 2 for 0.5 s).
  check_cpm_run.py cylinder LOG --radius R --particle-radius r --eps-max E [--margin 0.03]
                   [--packing-lo 0.55] [--settled-speed 2e-3]
      a bed settling in a closed cylinder (tests/inputs/in.cylinder_settle):
      the atom count never changes; at every row the largest distance from
      the axis (column rmax) is at most R - r and the lowest centre (zmin)
      at least r (the walls hold); max cell packing (cpm[1]) at most E +
      margin after the start; at the last row the mean speed (vmean) is
      below the settled speed and the packing from the bed's height,
      N pi/6 d^3 / (pi R^2 2 zmean), lies in [packing-lo, E + margin].
STEP, and {settled} in CELLS.vtk, may be "settled": the step of the log line
"bed settled at step N" that tests/inputs/in.pour prints (its absence, or a
"NOT settled" line, fails the check).
Only the standard library is used.
"""
import argparse
import math
import os
import re
import sys

from cpm_logs import read_vtk, thermo_rows


def column(rows, name):
    if name not in rows[0]:
        sys.exit(f"check_cpm_run.py: no thermo column '{name}' (have: {' '.join(rows[0])})")
    return [r[name] for r in rows]


def fail(msg):
    sys.exit("check_cpm_run.py: FAILED: " + msg)


def freefall(args):
    rows = thermo_rows(args.log)
    steps, v = column(rows, "Step"), column(rows, args.column)
    worst = 0.0
    for i in range(1, len(rows)):
        if steps[i] == steps[i - 1]:
            continue
        a = (v[i] - v[i - 1]) / ((steps[i] - steps[i - 1]) * args.dt)
        worst = max(worst, abs(a - args.g) / abs(args.g))
    print(f"centre-of-mass acceleration: largest relative deviation from g = {worst:.3e} "
          f"over {len(rows) - 1} intervals")
    if not args.report_only and worst > args.rtol:
        fail(f"{worst:.3e} > {args.rtol:g}")
    print("check_cpm_run.py: OK")


def interior_mean_eps(path, dense=0.3):
    """Mean eps_s over the bed's interior: cells at least one cell away from
    the side walls and the floor, and two cells below the top of the bed
    (the highest layer holding a cell with eps_s > dense). In a direction
    with fewer than 3 cells every cell counts."""
    (nx, ny, nz), fields = read_vtk(path)
    eps = fields["eps_s"]
    at = lambda i, j, k: eps[i + nx * (j + ny * k)]
    top = max((k for k in range(nz) for j in range(ny) for i in range(nx) if at(i, j, k) > dense), default=-1)
    if top < 0:
        fail(f"no bed in {path}: no cell with eps_s > {dense}")
    xs = range(1, nx - 1) if nx >= 3 else range(nx)
    ys = range(1, ny - 1) if ny >= 3 else range(ny)
    zs = range(1, top - 1)
    cells = [at(i, j, k) for k in zs for j in ys for i in xs]
    if not cells:
        fail(f"bed in {path} too shallow for an interior (top layer {top})")
    return sum(cells) / len(cells), len(cells), top


def settled_step(log):
    """N of the "bed settled at step N" line of the log."""
    with open(log) as f:
        text = f.read()
    found = re.search(r"^in\.pour: bed settled at step (\d+)", text, re.M)
    if not found:
        not_settled = re.search(r"^in\.pour: bed NOT settled.*$", text, re.M)
        fail(f"the bed did not settle: {not_settled.group(0) if not_settled else 'no settled line in ' + log}")
    return int(found.group(1))


def step_value(text):
    """argparse type of --from/--to: a step number or 'settled'."""
    if text == "settled":
        return text
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is neither a step number nor 'settled'")


def step_argument(log, value):
    return float(settled_step(log)) if value == "settled" else value


def pour(args):
    if "{settled}" in args.cells:
        args.cells = args.cells.format(settled=settled_step(args.log))
    if not os.path.isfile(args.cells):
        fail(f"no cell file {args.cells} (the fix writes one every 'vtk N' steps)")
    rows = thermo_rows(args.log)
    max_eps, atoms = column(rows, "cpm[1]"), column(rows, "Atoms")
    worst = max(max_eps)
    worst_step = rows[max_eps.index(worst)]["Step"]
    print(f"max cell eps_s over {len(rows)} output steps: {worst:.4f} (step {worst_step:.0f}); "
          f"limit {args.eps_max + args.margin:.4f}")
    ok = True
    if worst > args.eps_max + args.margin:
        print(f"check_cpm_run.py: FAILED: max cell eps_s {worst:.4f} > {args.eps_max + args.margin:.4f}")
        ok = False
    n0 = args.natoms if args.natoms else atoms[0]
    if any(a != n0 for a in atoms):
        print(f"check_cpm_run.py: FAILED: atom count changed from {n0:.0f} (min {min(atoms):.0f})")
        ok = False
    else:
        print(f"atom count constant: {n0:.0f}")
    mean, n, top = interior_mean_eps(args.cells)
    hi = args.eps_max + args.interior_margin
    print(f"settled bed: interior mean eps_s = {mean:.4f} over {n} cells (bed top layer {top}); "
          f"required [{args.interior_lo}, {hi:.4f}]")
    if not args.interior_lo <= mean <= hi:
        print("check_cpm_run.py: FAILED: interior mean eps_s out of range")
        ok = False
    if not ok:
        sys.exit(1)
    print("check_cpm_run.py: OK")


def rest(args):
    args.first_step = step_argument(args.log, args.first_step)
    args.last_step = step_argument(args.log, args.last_step)
    all_rows = thermo_rows(args.log)
    if not any(args.column in r for r in all_rows):
        fail(f"no thermo column '{args.column}' in {args.log} (have: {' '.join(all_rows[-1])})")
    # rows of the runs that print the column (a run boundary repeats its step)
    rows = [r for r in all_rows if args.first_step <= r["Step"] <= args.last_step and args.column in r]
    if not rows:
        fail(f"no thermo rows with {args.column} and {args.first_step:.0f} <= step <= {args.last_step:.0f}")
    values = [args.scale * v for v in column(rows, args.column)]
    print(f"{args.scale:g} x {args.column} for steps {args.first_step:.0f}..{rows[-1]['Step']:.0f}: "
          f"max {max(values):.3e}, last {values[-1]:.3e}; bound {args.below:g}")
    if max(values) >= args.below:
        fail(f"{args.column} reaches {max(values):.3e} >= {args.below:g}")
    print("check_cpm_run.py: OK")


def cylinder(args):
    rows = thermo_rows(args.log)
    ok = True
    atoms = column(rows, "Atoms")
    if any(a != atoms[0] for a in atoms):
        print(f"check_cpm_run.py: FAILED: atom count changed from {atoms[0]:.0f} (min {min(atoms):.0f})")
        ok = False
    rmax, zmin = max(column(rows, "rmax")), min(column(rows, "zmin"))
    print(f"largest distance from the axis {rmax:.6g} m (wall: {args.radius - args.particle_radius:.6g}); "
          f"lowest centre {zmin:.6g} m (floor: {args.particle_radius:.6g})")
    if rmax > args.radius - args.particle_radius + 1e-9 or zmin < args.particle_radius - 1e-9:
        print("check_cpm_run.py: FAILED: a particle crossed a wall")
        ok = False
    packing = max(column(rows[1:], "cpm[1]"))
    print(f"max cell packing after the start {packing:.4f} (limit {args.eps_max + args.margin:.4f})")
    if packing > args.eps_max + args.margin:
        print("check_cpm_run.py: FAILED: over-packed")
        ok = False
    last = rows[-1]
    volume = last["Atoms"] * math.pi / 6.0 * (2.0 * args.particle_radius) ** 3
    from_height = volume / (math.pi * args.radius ** 2 * 2.0 * last["zmean"])
    print(f"last row (step {last['Step']:.0f}): mean speed {last['vmean']:.3e} m/s (settled below "
          f"{args.settled_speed:g}); packing from the bed's height {from_height:.4f} (required "
          f"[{args.packing_lo}, {args.eps_max + args.margin:.4f}])")
    if last["vmean"] >= args.settled_speed:
        print("check_cpm_run.py: FAILED: the bed has not settled")
        ok = False
    if not args.packing_lo <= from_height <= args.eps_max + args.margin:
        print("check_cpm_run.py: FAILED: the settled bed's packing is out of range")
        ok = False
    if not ok:
        sys.exit(1)
    print("check_cpm_run.py: OK")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="mode", required=True)
    f = sub.add_parser("freefall")
    f.add_argument("log")
    f.add_argument("--dt", type=float, required=True)
    f.add_argument("--g", type=float, required=True)
    f.add_argument("--column", default="vzcm")
    f.add_argument("--rtol", type=float, default=1e-9)
    f.add_argument("--report-only", action="store_true")
    q = sub.add_parser("pour")
    q.add_argument("log")
    q.add_argument("cells")
    q.add_argument("--eps-max", type=float, default=0.64)
    q.add_argument("--margin", type=float, default=0.02)
    q.add_argument("--interior-lo", type=float, default=0.55)
    q.add_argument("--interior-margin", type=float, default=0.01)
    q.add_argument("--natoms", type=float, default=0)
    r = sub.add_parser("rest")
    r.add_argument("log")
    r.add_argument("--column", default="vmean")
    r.add_argument("--from", dest="first_step", type=step_value, default=0.0, help="a step, or 'settled'")
    r.add_argument("--to", dest="last_step", type=step_value, default=float("inf"), help="a step, or 'settled'")
    r.add_argument("--scale", type=float, default=1.0)
    r.add_argument("--below", type=float, default=1e-3)
    c = sub.add_parser("cylinder")
    c.add_argument("log")
    c.add_argument("--radius", type=float, required=True)
    c.add_argument("--particle-radius", type=float, required=True)
    c.add_argument("--eps-max", type=float, default=0.64)
    c.add_argument("--margin", type=float, default=0.03)
    c.add_argument("--packing-lo", type=float, default=0.55)
    c.add_argument("--settled-speed", type=float, default=2e-3)
    args = p.parse_args()
    {"freefall": freefall, "pour": pour, "rest": rest, "cylinder": cylinder}[args.mode](args)


if __name__ == "__main__":
    main()
