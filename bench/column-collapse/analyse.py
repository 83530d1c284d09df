#!/usr/bin/env python3
"""Runout and final height of a collapsed column from a LIGGGHTS dump.

  analyse.py final_cpm.dump [final_dem.dump ...]
Runout: the 99.5th percentile of the particle x (a robust front position,
insensitive to a few saltating particles). Final height: the 99.5th
percentile of z among the particles within 20 mm of the wall at x = 0.
Prints one line per file: name runout_m height_m. Standard library only.
"""
import sys


def percentile(values, q):
    s = sorted(values)
    if not s:
        return float("nan")
    k = (len(s) - 1) * q
    lo = int(k)
    hi = min(lo + 1, len(s) - 1)
    return s[lo] + (s[hi] - s[lo]) * (k - lo)


def read_dump(path):
    with open(path) as f:
        lines = f.read().splitlines()
    for n, line in enumerate(lines):
        if line.startswith("ITEM: ATOMS"):
            cols = line.split()[2:]
            rows = [dict(zip(cols, map(float, l.split()))) for l in lines[n + 1:] if l.strip()]
            return rows
    sys.exit(f"analyse.py: no ITEM: ATOMS in {path}")


for path in sys.argv[1:]:
    atoms = read_dump(path)
    runout = percentile([a["x"] for a in atoms], 0.995)
    height = percentile([a["z"] + a["radius"] for a in atoms if a["x"] < 0.02], 0.995)
    print(f"{path} {runout:.4f} {height:.4f} {len(atoms)}")
