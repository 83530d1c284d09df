#!/usr/bin/env python3
"""The solids fraction just above the floor, finer than the CPM grid: for
reading the wall layer that the folded mapping cannot see (docs/model.md
section 7a, "wall_gradient").

    /usr/bin/python3 validation/floor_profile.py RUN [RUN ...] [--window T0 T1] [--slab DZ] [--height H]

RUN is a cpmFoam case run (its CFD/post/particles_*.vtk, as validate.py
reads them) of the goldschmidt box (0.015 x 0.15 x 0.45 m). For each run
it prints eps_s, laterally averaged and time averaged over the window, in
slabs of DZ (default 1.25 mm, half a particle diameter) up to H (default
20 mm), with each sphere's exact volume between the slab planes. The
floor cells of the Table 3 grid are 10 mm high, so the first 8 slabs are
the first cell layer. A packing of hard spheres cannot exceed about 0.64
in any slab of a settled bed (DEM's bottom 5 mm average 0.57).
Needs numpy (Debian's python3-numpy).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

try:
    import numpy as np
    from cfdcpm_validation.bed import slab_solids_fraction
    from cfdcpm_validation.readers import read_liggghts_frames
except ImportError as e:
    sys.exit(f"floor_profile.py: {e} (run it with /usr/bin/python3, which has Debian's python3-numpy)")

DT = 2e-4   # the goldschmidt case's LIGGGHTS time step [s]


class GoldschmidtBox:
    hi = (0.015, 0.15, 0.45)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--window", nargs=2, type=float, default=(2.0, 5.0), metavar=("T0", "T1"))
    ap.add_argument("--slab", type=float, default=1.25e-3, help="slab thickness [m]")
    ap.add_argument("--height", type=float, default=0.02, help="top of the profile [m]")
    a = ap.parse_args()
    count = int(round(a.height / a.slab))
    header = " ".join(f"{(k + 0.5) * a.slab * 1e3:5.2f}" for k in range(count))
    print(f"{'run':<28} {'frames':>6}  eps_s at z [mm] = {header}")
    for run in a.runs:
        post = os.path.join(run, "CFD", "post")
        if not os.path.isdir(post):
            sys.exit(f"floor_profile.py: {run}: no CFD/post folder (a cpmFoam case run?)")
        frames = read_liggghts_frames(post, DT, *a.window)
        if not frames:
            sys.exit(f"floor_profile.py: {run}: no particle dumps in the window {a.window[0]}-{a.window[1]} s")
        profile = np.mean([slab_solids_fraction(f, GoldschmidtBox, a.slab)[0][:count] for f in frames], axis=0)
        name = os.path.basename(os.path.dirname(os.path.abspath(run))) or run
        print(f"{name:<28} {len(frames):>6}  {' '.join(f'{v:5.2f}' for v in profile)}")


if __name__ == "__main__":
    main()
