#!/usr/bin/env python3
"""Compare the output of two runs (for example np=1 and np=2).

  compare_runs.py vtk A.vtk B.vtk [--rtol 1e-10]
      every cell value of every field in two fix cpm cell files agrees to
      rtol, relative to the field's largest magnitude (so cells near zero
      are judged against the field's scale, not their own).
  compare_runs.py thermo LOG_A LOG_B --column NAME [--from STEP] [--rtol R]
      the time average of a thermo column over steps >= STEP agrees to R
      (relative), for statistics that only agree within sampling noise.
Only the standard library is used.
"""
import argparse
import sys


def read_vtk_fields(path):
    """{name: [values]} of the CELL_DATA scalars and vectors of a legacy file."""
    fields, name, values = {}, None, None
    with open(path) as f:
        for line in f:
            words = line.split()
            if not words:
                continue
            if words[0] in ("SCALARS", "VECTORS"):
                name, values = words[1], []
                fields[name] = values
            elif words[0] == "LOOKUP_TABLE":
                continue
            elif values is not None:
                values.extend(float(w) for w in words)
    if not fields:
        sys.exit(f"compare_runs.py: no cell fields in {path}")
    return fields


def compare_vtk(a, b, rtol):
    fa, fb = read_vtk_fields(a), read_vtk_fields(b)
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


def read_thermo_column(path, column, first_step):
    values, header = [], None
    with open(path) as f:
        for line in f:
            words = line.split()
            if words and words[0] == "Step":
                header = words
                continue
            if header is None or len(words) != len(header):
                if words and words[0] == "Loop":
                    header = None
                continue
            try:
                row = [float(w) for w in words]
            except ValueError:
                continue
            if column not in header:
                sys.exit(f"compare_runs.py: no column {column} in {path} (columns: {' '.join(header)})")
            if row[0] >= first_step:
                values.append(row[header.index(column)])
    if not values:
        sys.exit(f"compare_runs.py: no thermo rows with step >= {first_step} in {path}")
    return values


def compare_thermo(a, b, column, first_step, rtol):
    va, vb = read_thermo_column(a, column, first_step), read_thermo_column(b, column, first_step)
    ma, mb = sum(va) / len(va), sum(vb) / len(vb)
    rel = abs(ma - mb) / max(abs(ma), abs(mb), 1e-300)
    print(f"{column}: mean {ma:.6g} ({len(va)} rows) vs {mb:.6g} ({len(vb)} rows): relative difference {rel:.3e}")
    if rel > rtol:
        sys.exit(f"compare_runs.py: FAILED: {rel:.3e} > {rtol:g}")
    print("compare_runs.py: OK")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("mode", choices=["vtk", "thermo"])
    p.add_argument("a")
    p.add_argument("b")
    p.add_argument("--rtol", type=float, default=1e-10)
    p.add_argument("--column")
    p.add_argument("--from", dest="first_step", type=float, default=0)
    args = p.parse_args()
    if args.mode == "vtk":
        compare_vtk(args.a, args.b, args.rtol)
    else:
        if not args.column:
            p.error("thermo needs --column")
        compare_thermo(args.a, args.b, args.column, args.first_step, args.rtol)


if __name__ == "__main__":
    main()
