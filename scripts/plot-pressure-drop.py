#!/usr/bin/env python3
"""Plot a cpmFoam pressure-drop history (postProcessing/pressureDrop.dat).

  plot-pressure-drop.py DAT [--mass M --area A] [--from T] [--out FILE.png]

Draws the pressure drop over time, its running time average from --from on,
and, given the bed mass and the cross-section, the bed weight per area that a
fluidised bed should carry. Needs numpy and matplotlib (Debian:
python3-numpy python3-matplotlib, for /usr/bin/python3).
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dat")
    p.add_argument("--mass", type=float, help="bed mass [kg]")
    p.add_argument("--area", type=float, help="bed cross-section [m^2]")
    p.add_argument("--from", dest="t0", type=float, default=None, help="start of the time average [s]")
    p.add_argument("--out", default="pressureDrop.png")
    args = p.parse_args()

    data = np.loadtxt(args.dat, comments="#")
    t, dp = data[:, 0], data[:, 1]
    t0 = args.t0 if args.t0 is not None else t[0] + 0.5 * (t[-1] - t[0])
    late = t >= t0
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(t, dp, lw=0.6, color="0.4", label="pressure drop")
    if late.any():
        mean = dp[late].mean()
        ax.axhline(mean, color="C0", lw=1.5, label=f"mean over t >= {t0:.2g} s: {mean:.0f} Pa")
    if args.mass and args.area:
        weight = args.mass * 9.81 / args.area
        ax.axhline(weight, color="C3", ls="--", lw=1.5, label=f"bed weight / area: {weight:.0f} Pa")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("pressure drop inlet - outlet [Pa]")
    ax.legend(loc="best", framealpha=0.9)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"plot-pressure-drop.py: wrote {args.out}")


if __name__ == "__main__":
    main()
