#!/usr/bin/env python3
"""How random the particles' places are in the dense phase, against the
max eps_s metric: for reading the over-packing of CPM (docs/model.md
section 7a).

    /usr/bin/python3 validation/packing_statistics.py RUN [RUN ...] [--window T0 T1] [--every K]
    /usr/bin/python3 validation/packing_statistics.py --random [--eps 0.6] [--frames 61]

RUN is a cpmFoam case run (its CFD/post/particles_*.vtk, as validate.py
reads them), on the goldschmidt grid (3 x 15 x 45 of 0.015 x 0.15 x 0.45 m).

For each run: the dispersion index var(N)/mean(N) of the particle counts N
of dense cells (home cell of the centre), each taken against the mean of
its 8 neighbours in the same depth layer (so that the bed's large-scale
structure drops out; the variance of N - mean of 8 independent counts is
var (1 + 1/8)); a dense cell is one whose 8 neighbours average more than 30
particles (eps_s > 0.5). Particles placed independently at
random give 1; hard spheres, whose volume keeps them apart, far less.

--random: the largest cell eps_s over the cells and frames (the metric
`eps_s_max` of validate.py) that independent random places give for a
bed of uniform mean eps_s, 0.2 m deep, over as many frames as a 2-5 s window
(the centres fill the whole depth, so that each depth layer's mapped mean
is eps_s).
Needs numpy (Debian's python3-numpy).
"""
import argparse
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
from cfdcpm_validation import bed, readers  # noqa: E402
from validate import particle_mode  # noqa: E402   (the run's particleMode, as validate.py reads it)

BOX = bed.Box((0.015, 0.15, 0.45))
CELLS = np.array((3, 15, 45))
def random_max(eps, frames, seed=1):
    """Largest mapped cell eps_s of independent uniform places, over frames.
    The centres fill the whole depth, walls included: with the walls' fold
    the mapped mean is then eps in every depth layer (centres kept r off the
    front and back walls would raise the middle layer to about 1.2 eps)."""
    rng = np.random.default_rng(seed)
    r = 0.00125
    depth = 0.2
    n = int(eps * BOX.hi[0] * BOX.hi[1] * depth / (4.0 / 3.0 * np.pi * r ** 3))
    top = int(depth / (BOX.hi[2] / CELLS[2])) - 1   # leave the bed's top layer out
    largest, means = 0.0, []
    for _ in range(frames):
        pos = np.stack([rng.uniform(0.0, BOX.hi[0], n), rng.uniform(0.0, BOX.hi[1], n),
                        rng.uniform(0.0, depth, n)], axis=1)
        fr = readers.Frame(0.0, pos, np.zeros_like(pos), np.full(n, r), np.ones(n))
        cells = bed.cell_solids_fraction(fr, BOX, CELLS)[:, :, 1:top]
        largest = max(largest, cells.max())
        means.append(cells.mean(axis=(1, 2)))
    return n, largest, np.mean(means, axis=0)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="*")
    ap.add_argument("--window", nargs=2, type=float, default=(2.0, 5.0), metavar=("T0", "T1"))
    ap.add_argument("--every", type=int, default=2, help="every K-th dump (default 2)")
    ap.add_argument("--random", action="store_true")
    ap.add_argument("--eps", type=float, default=0.6)
    ap.add_argument("--frames", type=int, default=61)
    args = ap.parse_args()
    if args.random:
        n, largest, layers = random_max(args.eps, args.frames)
        print(f"random places, mean eps_s {args.eps}, {n} particles, {args.frames} frames: "
              f"largest cell eps_s {largest:.3f} (mean of the depth layers "
              + ", ".join(f"{m:.3f}" for m in layers) + ")")
    if not args.runs and not args.random:
        ap.error("give RUN folders or --random")
    for run in args.runs:
        try:
            mode = particle_mode(os.path.join(run, "CFD", "constant", "couplingProperties"))
            dt = readers.liggghts_timestep(os.path.join(run, "DEM", f"in.liggghts_{mode}"))
            frames = readers.read_liggghts_frames(os.path.join(run, "CFD", "post"), dt, *args.window,
                                                  every=args.every)
        except readers.ValidationInputError as e:
            sys.exit(f"packing_statistics.py: {e}")
        cells, mean, index = bed.count_dispersion(frames, BOX, CELLS)
        print(f"{run}: {len(frames)} frames, {cells} dense cell-frames, mean count {mean:.1f}, "
              f"dispersion index {index:.2f}")


if __name__ == "__main__":
    main()
