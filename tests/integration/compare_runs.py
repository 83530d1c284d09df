#!/usr/bin/env python3
"""Compare the output of two runs (for example np=1 and np=2).

  compare_runs.py vtk A.vtk B.vtk [--rtol 1e-10]
      every cell value of every field in two fix cpm cell files agrees to
      rtol, relative to the field's largest magnitude (so cells near zero
      are judged against the field's scale, not their own).
  compare_runs.py foam A_FIELD B_FIELD [--rtol 1e-12]
      an OpenFOAM field (its internalField, scalar or vector: the same cell
      order, e.g. a reconstructed parallel run beside a serial one) agrees
      to rtol, relative to its largest magnitude.
  compare_runs.py thermo LOG_A LOG_B --column NAME [--from STEP] [--rtol R] [--sigmas K]
      the time average of a thermo column over steps >= STEP agrees to R
      (relative), or within K standard errors of the difference (from block
      means), for statistics that only agree within sampling noise.
      With --each-row: every row's value agrees to R relative to its own
      magnitude (two paths that must agree to round-off; rows that are 0 in
      both agree).
Only the standard library is used.
"""
import argparse
import re
import sys

from cpm_logs import read_vtk, thermo_column


def compare_vtk(a, b, rtol):
    fa, fb = read_vtk(a)[1], read_vtk(b)[1]
    if sorted(fa) != sorted(fb):
        sys.exit(f"compare_runs.py: different fields: {sorted(fa)} vs {sorted(fb)}")
    worst_all = 0.0
    for name in sorted(fa):
        va, vb = fa[name], fb[name]
        if len(va) != len(vb):
            sys.exit(f"compare_runs.py: field {name}: {len(va)} vs {len(vb)} values")
        scale = max(max(abs(x) for x in va), max(abs(x) for x in vb), 1e-300)
        worst = max(abs(x - y) for x, y in zip(va, vb)) / scale
        worst_all = max(worst_all, worst)
        print(f"{name:12s} max |a-b| / max|a| = {worst:.3e}  (scale {scale:.6g})")
    if worst_all > rtol:
        sys.exit(f"compare_runs.py: FAILED: largest relative difference {worst_all:.3e} > {rtol:g}")
    print(f"compare_runs.py: OK, largest relative difference {worst_all:.3e} <= {rtol:g}")


def foam_values(path):
    """(cells, values) of an internalField; a uniform one is (None, [value...]), as many as the other file's."""
    text = open(path).read()
    u = re.search(r"internalField\s+uniform\s+(\([^)]*\)|[-+0-9.eE]+)\s*;", text)
    if u:
        return None, [float(x) for x in re.findall(r"[-+0-9.eE]+", u.group(1))]
    m = re.search(r"internalField\s+nonuniform\s+List<(scalar|vector)>\s*(\d+)\s*\((.*?)\n\)\s*;", text, re.S)
    if not m:
        sys.exit(f"compare_runs.py: {path}: no nonuniform internalField")
    numbers = [float(x) for x in re.findall(r"[-+0-9.eE]+", m.group(3).replace("(", " ").replace(")", " "))]
    return int(m.group(2)), numbers


def compare_foam(a, b, rtol):
    (na, va), (nb, vb) = foam_values(a), foam_values(b)
    if na is None and nb is not None:   # a uniform field: its value in every cell of the other
        na, va = nb, va * (len(vb) // max(len(va), 1))
    elif nb is None and na is not None:
        nb, vb = na, vb * (len(va) // max(len(vb), 1))
    if na != nb or len(va) != len(vb):
        sys.exit(f"compare_runs.py: {a}: {na} cells, {b}: {nb}")
    worst, scale = largest_relative_difference(va, vb)
    print(f"{a} vs {b}: {na} cells, max |a-b| / max|a| = {worst:.3e} (scale {scale:.6g})")
    if worst > rtol:
        sys.exit(f"compare_runs.py: FAILED: largest relative difference {worst:.3e} > {rtol:g}")
    print(f"compare_runs.py: OK, largest relative difference {worst:.3e} <= {rtol:g}")


def largest_relative_difference(va, vb):
    """The largest |a - b| over the values' largest magnitude, and that magnitude."""
    scale = max(max(abs(x) for x in va), max(abs(x) for x in vb), 1e-300)
    return max(abs(x - y) for x, y in zip(va, vb)) / scale, scale


def block_standard_error(values, blocks=5):
    """Standard error of the mean from the means of consecutive blocks
    (rows of a time series are correlated, so single rows are not)."""
    size = len(values) // blocks
    if size < 1:
        return float("inf")
    means = [sum(values[b * size:(b + 1) * size]) / size for b in range(blocks)]
    m = sum(means) / blocks
    return (sum((x - m) ** 2 for x in means) / (blocks - 1) / blocks) ** 0.5


def compare_thermo_rows(a, b, column, first_step, rtol):
    va, vb = thermo_column(a, column, first_step), thermo_column(b, column, first_step)
    if len(va) != len(vb):
        sys.exit(f"compare_runs.py: FAILED: {len(va)} rows of {column} vs {len(vb)}")
    worst = max((abs(x - y) / max(abs(x), abs(y)) if (x or y) else 0.0) for x, y in zip(va, vb))
    print(f"{column}: {len(va)} rows, largest difference {worst:.3e} of the row's own magnitude")
    if worst > rtol:
        sys.exit(f"compare_runs.py: FAILED: {worst:.3e} > {rtol:g}")
    print("compare_runs.py: OK")


def compare_thermo(a, b, column, first_step, rtol, sigmas):
    va, vb = thermo_column(a, column, first_step), thermo_column(b, column, first_step)
    ma, mb = sum(va) / len(va), sum(vb) / len(vb)
    rel = abs(ma - mb) / max(abs(ma), abs(mb), 1e-300)
    print(f"{column}: mean {ma:.6g} ({len(va)} rows) vs {mb:.6g} ({len(vb)} rows): relative difference {rel:.3e}")
    if rel <= rtol:
        print("compare_runs.py: OK")
        return
    if sigmas > 0:
        se = (block_standard_error(va) ** 2 + block_standard_error(vb) ** 2) ** 0.5
        print(f"  difference {abs(ma - mb):.3e} = {abs(ma - mb) / se:.2f} standard errors (block means); "
              f"allowed {sigmas:g}")
        if abs(ma - mb) <= sigmas * se:
            print("compare_runs.py: OK (within sampling noise)")
            return
    sys.exit(f"compare_runs.py: FAILED: {rel:.3e} > {rtol:g}" + (f" and more than {sigmas:g} standard errors" if sigmas > 0 else ""))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("mode", choices=["vtk", "foam", "thermo"])
    p.add_argument("a")
    p.add_argument("b")
    p.add_argument("--rtol", type=float, default=1e-10)
    p.add_argument("--column")
    p.add_argument("--from", dest="first_step", type=float, default=0)
    p.add_argument("--each-row", action="store_true", help="thermo: every row agrees to rtol")
    p.add_argument("--sigmas", type=float, default=0,
                   help="thermo: also pass when the means differ by at most this many standard errors")
    args = p.parse_args()
    if args.mode == "vtk":
        compare_vtk(args.a, args.b, args.rtol)
    elif args.mode == "foam":
        compare_foam(args.a, args.b, args.rtol)
    else:
        if not args.column:
            p.error("thermo needs --column")
        if args.each_row:
            compare_thermo_rows(args.a, args.b, args.column, args.first_step, args.rtol)
        else:
            compare_thermo(args.a, args.b, args.column, args.first_step, args.rtol, args.sigmas)


if __name__ == "__main__":
    main()
