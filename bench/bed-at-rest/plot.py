#!/usr/bin/env python3
"""Mean particle speed of bench/bed-at-rest.sh's runs against time.

  plot.py WORKDIR [--out FILE.png]

Left: the pour and settling (log.settle, dt = 1e-4). Right: each rest run
(log.LIMITER_DT[_OPTIONS]) from the settled state on, with the 1e-3 m/s bound of
issue 4. Needs numpy and matplotlib (Debian: python3-numpy
python3-matplotlib, for /usr/bin/python3).
"""
import argparse
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "integration"))
from cpm_logs import thermo_rows  # noqa: E402

SETTLE_DT = 1e-4


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("work")
    p.add_argument("--out", default=None, help="default: WORK/bed-at-rest.png")
    args = p.parse_args()
    out = args.out or os.path.join(args.work, "bed-at-rest.png")

    fig, (settle, rest) = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    rows = thermo_rows(os.path.join(args.work, "log.settle"))
    settle.semilogy([r["Step"] * SETTLE_DT for r in rows], [max(r["vmean"], 1e-6) for r in rows], lw=0.8)
    settle.set_title("pour and settle (absolute, dt = 1e-4)")
    settle.set_xlabel("t [s]")
    settle.set_ylabel("mean particle speed [m/s]")
    for path in sorted(glob.glob(os.path.join(args.work, "log.*_*"))):
        limiter, dt, *options = os.path.basename(path)[len("log."):].split("_")   # LIMITER_DT[_OPTIONS]
        rows = thermo_rows(path)
        step0 = rows[0]["Step"]
        t0 = step0 * SETTLE_DT
        rest.semilogy([t0 + (r["Step"] - step0) * float(dt) for r in rows[1:]], [r["vmean"] for r in rows[1:]],
                      lw=0.8, label=f"{limiter}, dt = {dt}" + "".join(f", {o}" for o in options))
    rest.set_title("settled bed, per limiter and time step")
    rest.set_xlabel("t [s]")
    rest.legend(fontsize=7, ncol=2)
    for ax in (settle, rest):
        ax.axhline(1e-3, color="k", ls="--", lw=0.8)
        ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"plot.py: wrote {out}")


if __name__ == "__main__":
    main()
