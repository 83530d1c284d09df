#!/usr/bin/python3
"""DEM's constitutive law on the Table 3 bed (docs/model.md section 7d).

Reads the dumps of validation/dem-stress-run.sh (each particle's position,
velocity, radius and contact virial from LIGGGHTS' compute stress/atom
pair) over a time window and reduces them per 1 x 1 cm column of the
3 x 15 x 45 grid (the depth folded) and written frame to eps_s, Theta about
the column's linear velocity field (Theta_fit) and about its mean, and the
contact pressure p = -sum (S_xx + S_yy + S_zz) / (3 V). Then, per eps_s bin:
the medians of Theta and p, and of the ratio p / (2 rho_p eps_s^2 Theta_fit)
= (1 + e) g0 that kinetic theory's collisional pressure predicts, against
Carnahan-Starling's and Lun's g0 with Table 3's e and the cooling's e_eff.

    constitutive.py RUN_CFD_POST [--window 2 5] [--out DIR] [--dt 1e-5]

writes DIR/constitutive.json (the binned table) and DIR/constitutive.png and
prints the table (markdown).
"""
import argparse
import glob
import json
import math
import os
import re
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cfdcpm_validation import granular  # noqa: E402

BOX = (0.015, 0.15, 0.45)
NY, NZ = 15, 45
RHO_P, E, E_EFF, EPS_MAX = 2526.0, 0.97, 0.730, 0.64


def read_dump(path):
    with open(path) as f:
        for _ in range(9):
            header = f.readline()
        data = np.loadtxt(f)
    cols = header.split()[2:]
    return {name: data[:, k] for k, name in enumerate(cols)}


def cs(eps):
    return (1 - eps / 2) / (1 - eps) ** 3


def lun(eps):
    return (1 - np.minimum(eps, EPS_MAX - 1e-6) / EPS_MAX) ** (-2.5 * EPS_MAX)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("post", type=Path, help="the run's CFD/post folder with stress_<step>.txt")
    ap.add_argument("--window", type=float, nargs=2, default=[2.0, 5.0])
    ap.add_argument("--dt", type=float, default=1e-5, help="LIGGGHTS time step [s]")
    ap.add_argument("--out", type=Path, default=Path("."))
    args = ap.parse_args()
    files = sorted(glob.glob(str(args.post / "stress_*.txt")), key=lambda p: int(re.findall(r"(\d+)\.txt$", p)[0]))
    frames = [(int(re.findall(r"(\d+)\.txt$", p)[0]) * args.dt, p) for p in files]
    frames = [(t, p) for t, p in frames if args.window[0] - 1e-9 <= t <= args.window[1] + 1e-9]
    if not frames:
        raise SystemExit(f"constitutive: no stress dumps in {args.post} within {args.window}")
    eps, th_fit, th_mean, p = [], [], [], []
    for t, path in frames:
        d = read_dump(path)
        x = np.stack([d["x"], d["y"], d["z"]], axis=1)
        v = np.stack([d["vx"], d["vy"], d["vz"]], axis=1)
        virial = np.stack([d[f"c_contactStress[{k}]"] for k in range(1, 7)], axis=1)
        st = granular.column_statistics(x, v, d["radius"], BOX, NY, NZ, virial=virial)
        good = st["count"] >= granular.MIN_COUNT
        eps.append(st["eps"][good])
        th_fit.append(st["theta_fit"][good])
        th_mean.append(st["theta_mean"][good])
        p.append(st["p_contact"][good])
    eps, th_fit, th_mean, p = (np.concatenate(a) for a in (eps, th_fit, th_mean, p))
    bins = np.arange(0.30, 0.6501, 0.05)
    rows = []
    for lo, hi in zip(bins[:-1], bins[1:]):
        sel = (eps >= lo) & (eps < hi) & (th_fit > 0)
        if sel.sum() < 5:
            continue
        em = float(np.median(eps[sel]))
        ratio = p[sel] / (2 * RHO_P * eps[sel] ** 2 * th_fit[sel])
        rows.append({"eps_lo": float(lo), "eps_hi": float(hi), "samples": int(sel.sum()), "eps_median": em,
                     "theta_fit_median": float(np.median(th_fit[sel])),
                     "theta_mean_median": float(np.median(th_mean[sel])),
                     "p_contact_median": float(np.median(p[sel])),
                     "measured_1pe_g0": float(np.median(ratio)),
                     "cs_1pe_g0": (1 + E) * cs(em), "cs_1peff_g0": (1 + E_EFF) * cs(em),
                     "lun_1pe_g0": float((1 + E) * lun(em))})
    args.out.mkdir(parents=True, exist_ok=True)
    out = {"window": args.window, "frames": len(frames), "column_frames": int(len(eps)), "rows": rows,
           "source": str(args.post), "grid": f"{NY} x {NZ} columns of 1 x 1 cm, depth folded"}
    (args.out / "constitutive.json").write_text(json.dumps(out, indent=1))
    print(f"DEM constitutive law, {len(frames)} frames over {args.window[0]:g}-{args.window[1]:g} s, "
          f"{len(eps)} column-frames with >= {granular.MIN_COUNT} particles\n")
    print("| eps_s | samples | Theta_fit median [m^2/s^2] | Theta about the mean | p_contact median [Pa] "
          "| p / (2 rho eps^2 Theta_fit) | (1+e) g0, CS | (1+e_eff) g0, CS | (1+e) g0, Lun |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['eps_lo']:.2f}-{r['eps_hi']:.2f} | {r['samples']} | {r['theta_fit_median']:.2e} | "
              f"{r['theta_mean_median']:.2e} | {r['p_contact_median']:.3g} | {r['measured_1pe_g0']:.3g} | "
              f"{r['cs_1pe_g0']:.3g} | {r['cs_1peff_g0']:.3g} | {r['lun_1pe_g0']:.3g} |")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        sel = th_fit > 0
        ax[0].scatter(eps[sel], (p / (2 * RHO_P * eps ** 2 * np.maximum(th_fit, 1e-30)))[sel], s=1, alpha=0.2,
                      color="grey", label="column-frames")
        em = np.array([r["eps_median"] for r in rows])
        ax[0].plot(em, [r["measured_1pe_g0"] for r in rows], "ko-", label="DEM, median per bin")
        e_axis = np.linspace(0.3, 0.62, 50)
        ax[0].plot(e_axis, (1 + E) * cs(e_axis), "b-", label="(1+e) g0, Carnahan-Starling")
        ax[0].plot(e_axis, (1 + E) * lun(e_axis), "r--", label="(1+e) g0, Lun")
        ax[0].set_yscale("log")
        ax[0].set_ylim(0.1, 1e4)
        ax[0].set_xlabel("eps_s of the column")
        ax[0].set_ylabel("p_contact / (2 rho_p eps_s^2 Theta_fit)")
        ax[0].legend(fontsize=7)
        ax[1].plot(em, [r["theta_fit_median"] for r in rows], "ko-", label="Theta about the linear fit")
        ax[1].plot(em, [r["theta_mean_median"] for r in rows], "ks--", label="Theta about the mean")
        ax[1].set_yscale("log")
        ax[1].set_xlabel("eps_s of the column")
        ax[1].set_ylabel("median Theta [m^2/s^2]")
        ax[1].legend(fontsize=7)
        fig.suptitle(f"DEM, Table 3 bed, {args.window[0]:g}-{args.window[1]:g} s")
        fig.tight_layout()
        fig.savefig(args.out / "constitutive.png", dpi=110)
    except ImportError:
        print("constitutive: no matplotlib (Debian's python3-matplotlib): no figure", file=sys.stderr)


if __name__ == "__main__":
    main()
