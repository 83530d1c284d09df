#!/usr/bin/python3
"""Time-mean granular temperature maps (metrics version 6, maps/theta_mean) side by side,
with each run's dense-column Theta and centre-over-side ratio (issue 27).

    plot_theta.py OUT.png METRICS.json [METRICS.json ...]
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    out, paths = sys.argv[1], sys.argv[2:]
    runs = [json.load(open(p)) for p in paths]
    missing = [p for p, m in zip(paths, runs) if "theta_mean" not in m["maps"]]
    if missing:
        raise SystemExit(f"plot_theta.py: no maps/theta_mean (metrics before version 6) in {', '.join(missing)}")
    vmax = max(np.max(m["maps"]["theta_mean"]) for m in runs)
    fig, axes = plt.subplots(1, len(runs), figsize=(2.2 * len(runs) + 1, 5), squeeze=False)
    for ax, path, m in zip(axes[0], paths, runs):
        theta = np.array(m["maps"]["theta_mean"])   # (ny, nz)
        dy, dz = m["maps"]["cell_size"]
        im = ax.imshow(np.log10(np.maximum(theta.T, 1e-6)), origin="lower", cmap="magma",
                       extent=[0, theta.shape[0] * dy * 100, 0, theta.shape[1] * dz * 100],
                       vmin=-4.5, vmax=np.log10(vmax), aspect="equal")
        s = m["scalars"]
        ax.set_title(f"{os.path.basename(path).replace('.json', '')}\ndense {s['theta_dense']['value']:.1e}\n"
                     f"centre/side {s['theta_centre_over_side']['value']:.2f}", fontsize=8)
        ax.set_xlabel("y [cm]")
        ax.set_ylim(0, 30)
    axes[0][0].set_ylabel("z [cm]")
    fig.colorbar(im, ax=axes[0].tolist(), label="log10 time-mean Theta [m^2/s^2]", shrink=0.8)
    fig.savefig(out, dpi=110)
    print(f"plot_theta.py: wrote {out}")


if __name__ == "__main__":
    main()
