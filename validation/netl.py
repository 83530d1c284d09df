#!/usr/bin/python3
"""The NETL case's figures (spec Table 4, cases/netl; docs/validation.md,
"NETL"). Needs numpy (Debian's python3-numpy, for /usr/bin/python3).

  netl.py CFD_DIR [--window T0 T1] [-o FILE.json]

From one run folder (cases/netl/CFD after ./Allrun cpm|dem):
  - the time-averaged pressure drop against the bed weight over the area
    (postProcessing/pressureDrop.dat);
  - the bed height: the largest porosity gradient of the time-averaged
    solids fraction of the particle dumps (post/particles_*.vtk), as for
    Table 3;
  - the paper's velocity probe: the time-averaged vertical particle
    velocity at z = 0.0762 m in five 0.0457 x 0.0457 m bins across the
    width, in the 3 mm next to the front wall (the LIGGGHTS scripts' sums,
    postProcessing/frontWallVz.<start step>.dat; a resumed run starts a new
    file, rows are taken once by step): sum of v_z over sum of counts, the
    number average over the window;
  - the wall seconds per simulated second (log.cpmFoam).
"""
import argparse
import glob
import json
import math
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)

from cfdcpm_validation import bed, readers   # noqa: E402
from cfdcpm_validation.readers import ValidationInputError   # noqa: E402

G = 9.81
BOX = (0.075, 0.23, 1.2)
PARTICLES, DIAMETER, RHO_P = 95000, 0.003256, 1131.0
WEIGHT_OVER_AREA = PARTICLES * RHO_P * math.pi / 6 * DIAMETER ** 3 * G / (BOX[0] * BOX[1])
BIN_CENTRES = [0.00075 + 0.0457 * (k + 0.5) for k in range(5)]   # [m] across the width


class Box:
    hi = BOX


def probe_rows(cfd):
    """{step: [sum vz, count] * 5} over every frontWallVz.*.dat, each step once."""
    # by start step (a resumed run's file replaces the rows it repeats)
    files = sorted(glob.glob(os.path.join(cfd, "postProcessing", "frontWallVz.*.dat")),
                   key=lambda p: int(os.path.basename(p).split(".")[1]))
    if not files:
        raise ValidationInputError(f"{cfd}/postProcessing: no frontWallVz.<step>.dat (cases/netl's scripts write it)")
    rows = {}
    for path in files:
        with open(path) as f:
            for line in f:
                if line.startswith("#") or not line.strip():
                    continue
                w = line.split()
                rows[int(w[0])] = [float(x) for x in w[1:11]]
    return rows


def probe_velocity(cfd, dt, window):
    rows = probe_rows(cfd)
    sums = np.zeros(5)
    counts = np.zeros(5)
    used = 0
    for step, values in rows.items():
        if window[0] - 1e-9 <= step * dt <= window[1] + 1e-9:
            sums += values[0::2]
            counts += values[1::2]
            used += 1
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(counts > 0, sums / counts, np.nan), counts, used


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("cfd")
    p.add_argument("--window", type=float, nargs=2, default=(2.0, 20.0))
    p.add_argument("-o", "--out")
    a = p.parse_args(argv)
    cfd = a.cfd
    mode_script = None
    with open(os.path.join(cfd, "constant", "couplingProperties")) as f:
        for line in f:
            if line.split()[:1] == ["particleMode"]:
                mode_script = os.path.join(cfd, "..", "DEM", "in.liggghts_" + line.split()[1].rstrip(";"))
    if mode_script is None:
        raise ValidationInputError(f"{cfd}/constant/couplingProperties: no particleMode")
    dt = readers.liggghts_timestep(mode_script)

    t, dp, _ = readers.read_pressure_drop(os.path.join(cfd, "postProcessing", "pressureDrop.dat"))
    sel = (t >= a.window[0]) & (t <= a.window[1])
    if not sel.any():
        raise ValidationInputError(f"no pressure-drop rows in the window {a.window}")
    mean_dp = float(dp[sel].mean())

    frames = readers.read_liggghts_frames(os.path.join(cfd, "post"), dt, *a.window)
    profiles = [bed.slab_solids_fraction(fr, Box, 0.015) for fr in frames]
    height = None   # no dump in the window (every 0.5 s in CPM mode)
    if profiles:
        height = bed.bed_height(np.mean([prof for prof, _ in profiles], axis=0), profiles[0][1])
    vz, counts, samples = probe_velocity(cfd, dt, a.window)
    wall, span = readers.wall_per_simulated_second(os.path.join(cfd, "log.cpmFoam"), *a.window)

    out = {
        "window": list(a.window),
        "pressure_drop": mean_dp,
        "weight_over_area": WEIGHT_OVER_AREA,
        "pressure_drop_relative": mean_dp / WEIGHT_OVER_AREA - 1,
        "bed_height": height,
        "frames": len(frames),
        "probe_bin_centres": BIN_CENTRES,
        "probe_vz": [None if not np.isfinite(v) else float(v) for v in vz],
        "probe_particle_samples": [float(c) for c in counts],
        "probe_samples": samples,
        "wall_per_simulated_second": wall,
    }
    print(f"netl.py: window {a.window[0]}-{a.window[1]} s")
    print(f"  pressure drop {mean_dp:.1f} Pa, bed weight / area {WEIGHT_OVER_AREA:.1f} Pa "
          f"({100 * out['pressure_drop_relative']:+.1f}%)")
    print(f"  bed height {'-' if height is None else f'{height:.3f}'} m over {len(frames)} dumps")
    print("  v_z at z = 0.0762 m, front wall [m/s]: "
          + "  ".join(f"y={y:.3f}: {v if v is None else round(v, 3)}" for y, v in zip(BIN_CENTRES, out["probe_vz"]))
          + f"  ({samples} samples)")
    print(f"  {wall:.1f} s wall per simulated s (t = {span[0]}-{span[1]} s)")
    if a.out:
        with open(a.out, "w") as f:
            json.dump(out, f, indent=1)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except ValidationInputError as e:
        sys.exit(f"netl.py: {e}")
