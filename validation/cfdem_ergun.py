#!/usr/bin/python3
"""CFDEM's ErgunTestMPI, run by scripts/run-cfdem-tutorial.sh, against its
two references (issue 29; docs/cfdem-keywords.md, "CFDEM's tutorials with
their own scripts"):

  validation/cfdem_ergun.py WORK [--fixed 0.02 0.055] [--fluidised 0.08 0.1]

- the fixed bed (inlet ramp below minimum fluidisation): the pressure drop
  of the patch values (CFD/postProcessing/pressureDrop.dat) against Ergun's
  law with the bed's own mean voidage and height: eps_f the mean of the gas'
  voidfraction over the cells below the bed's top layer, L = V_s / ((1 -
  eps_f) A), at the inlet's superficial velocity of that time (0/U's table);
  Koch & Hill's drag law (the file's) beside it;
- the fluidised bed: the mean pressure drop against the buoyant weight of
  the particles over the cross-section, N V_p (rho_p - rho_f) g / A (A the
  mesh's volume over its height).

Every number comes from the case's own files: the particles (count from
cpmFoam's log, radius and density from DEM/in.liggghts_init), rho_f from
0/rho, nu from constant/transportProperties, g from constant/g. Prints a
table; exits 1 when the fixed bed is more than 5% from Ergun or the
fluidised bed more than 4% from the weight (the issue's tolerances).
"""
import argparse
import math
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np


def number_after(text, key):
    m = re.search(rf"\b{key}\s+(?:constant\s+)?([0-9.eE+-]+)", text)
    if not m:
        sys.exit(f"cfdem_ergun.py: no '{key}' value found")
    return float(m.group(1))


def internal_field(path, vector=False):
    text = path.read_text()
    if vector:
        m = re.search(r"internalField\s+nonuniform\s+List<vector>\s*\n?\d+\s*\((.*?)\n\)\s*;", text, re.S)
        return np.array([[float(v) for v in x.split()] for x in re.findall(r"\(([^()]*)\)", m.group(1))])
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*\n?\d+\s*\(([^)]*)\)", text)
    return np.array(m.group(1).split(), float)


def inlet_velocity(cfd):
    """The superficial velocity of 0/U's inlet table, as a function of t."""
    text = (cfd / "0" / "U").read_text()
    inlet = text[text.index("inlet"):]
    m = re.search(r"table\s*\((.*?)\n\s*\)\s*;", inlet, re.S)
    rows = re.findall(r"\(\s*([0-9.eE+-]+)\s*\(\s*[0-9.eE+-]+\s+[0-9.eE+-]+\s+([0-9.eE+-]+)\s*\)\s*\)", m.group(1))
    t, u = np.array(rows, float).T
    return lambda time: float(np.interp(time, t, u))


# OpenFOAM's utilities need WM_PROJECT_DIR (Debian's package: /usr/share/openfoam)
FOAM_ENV = dict(os.environ, WM_PROJECT_DIR=os.environ.get("WM_PROJECT_DIR", "/usr/share/openfoam"))


def run(cfd, *command):
    subprocess.run(command, cwd=cfd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, env=FOAM_ENV)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("work", type=Path)
    ap.add_argument("--fixed", nargs=2, type=float, default=[0.02, 0.055])
    ap.add_argument("--fluidised", nargs=2, type=float, default=[0.08, 0.1])
    ap.add_argument("--time", default="0.03", help="the time whose voidfraction gives the bed's voidage")
    args = ap.parse_args()
    cfd = args.work / "CFD"
    log = (cfd / "log.cpmFoam") if (cfd / "log.cpmFoam").exists() else None
    logs = [log] if log else sorted(args.work.glob("log_*"))
    count = None
    for f in logs:
        found = re.findall(r"particles (\d+) \(lost", f.read_text())
        count = int(found[-1]) if found else count
    if count is None:
        sys.exit("cfdem_ergun.py: no particle count in cpmFoam's log")
    init = (args.work / "DEM" / "in.liggghts_init").read_text()
    radius, rho_p = number_after(init, "radius"), number_after(init, "density")
    rho_f = number_after((cfd / "0" / "rho").read_text(), "internalField\\s+uniform")
    nu = float(re.search(r"\bnu\s+(?:nu\s*\[[^]]*\]\s*)?([0-9.eE+-]+)", (cfd / "constant" / "transportProperties").read_text()).group(1))
    g = np.array(re.search(r"value\s*\(([^)]*)\)", (cfd / "constant" / "g").read_text()).group(1).split(), float)
    mu, d = nu * rho_f, 2 * radius

    if not (cfd / args.time / "voidfraction").exists():
        run(cfd, "reconstructPar", "-time", args.time)
    if not (cfd / args.time / "C").exists():
        run(cfd, "postProcess", "-func", "writeCellCentres", "-time", args.time)
    eps = internal_field(cfd / args.time / "voidfraction")
    centres = internal_field(cfd / args.time / "C", vector=True)
    volume = None
    for line in subprocess.run(["checkMesh"], cwd=cfd, capture_output=True, text=True, env=FOAM_ENV).stdout.splitlines():
        if "Total volume" in line:
            volume = float(re.search(r"Total volume = ([0-9.]+(?:[eE][+-]?[0-9]+)?)", line).group(1))
    height = centres[:, 2].max() + (centres[:, 2].max() - centres[:, 2].min()) / (len(np.unique(np.round(centres[:, 2], 9))) - 1) / 2
    area = volume / height
    # the bed: the cell layers below the first layer whose mean voidfraction passes 0.6, less that layer's neighbour
    layers = np.unique(np.round(centres[:, 2], 9))
    means = [eps[np.abs(centres[:, 2] - z) < 1e-9].mean() for z in layers]
    top = next(i for i, m in enumerate(means) if m > 0.6)
    inside = centres[:, 2] < layers[max(top - 1, 1)] - 1e-9
    eps_bed = float(eps[inside].mean())
    solids = count * 4.0 / 3.0 * math.pi * radius ** 3
    length = solids / ((1 - eps_bed) * area)

    data = np.loadtxt(cfd / "postProcessing" / "pressureDrop.dat", comments="#")
    t, dp = data[:, 0], data[:, 2]
    u_of = inlet_velocity(cfd)
    phi = 1 - eps_bed
    rows, worst = [], 0.0
    for k in np.where((t >= args.fixed[0] - 1e-12) & (t <= args.fixed[1] + 1e-12))[0]:
        u = u_of(t[k])
        ergun = length * (150 * phi ** 2 / eps_bed ** 3 * mu * u / d ** 2 + 1.75 * phi / eps_bed ** 3 * rho_f * u ** 2 / d)
        re_p = rho_f * u * d / mu
        koch_hill = 18 * mu * phi * (10 * phi / eps_bed ** 3 + 0.5 * (0.0673 + 0.212 * phi + 0.0232 / eps_bed ** 5) * re_p) * u / d ** 2 * length
        rows.append((t[k], u, dp[k], ergun, koch_hill))
        worst = max(worst, abs(dp[k] / ergun - 1))
    weight = solids * (rho_p - rho_f) * float(np.linalg.norm(g)) / area
    fl = (t >= args.fluidised[0] - 1e-12) & (t <= args.fluidised[1] + 1e-12)
    fluidised = float(dp[fl].mean())

    print(f"ErgunTestMPI ({args.work}): {count} particles of d = {d:g} m, rho_p {rho_p:g}, rho_f {rho_f:g} kg/m^3, "
          f"mu {mu:g} Pa s; mesh {volume:.5g} m^3 over {height:.4g} m (A = {area:.5g} m^2)")
    print(f"bed: mean voidage {eps_bed:.4f} over the cells below z = {layers[max(top - 1, 1)]:.4g} m (t = {args.time} s), "
          f"height {length * 1000:.2f} mm")
    print("| t [s] | U [m/s] | dp [Pa] | Ergun [Pa] | dp / Ergun - 1 | Koch-Hill [Pa] | dp / Koch-Hill - 1 |")
    print("|---|---|---|---|---|---|---|")
    for row in rows[:: max(1, len(rows) // 8)]:
        tt, u, p, e, kh = row
        print(f"| {tt:.4f} | {u:.4f} | {p:.2f} | {e:.2f} | {100 * (p / e - 1):+.1f}% | {kh:.2f} | {100 * (p / kh - 1):+.1f}% |")
    mean_e = np.mean([r[2] / r[3] - 1 for r in rows])
    mean_kh = np.mean([r[2] / r[4] - 1 for r in rows])
    print(f"fixed bed {args.fixed[0]:g}-{args.fixed[1]:g} s ({len(rows)} steps): dp / Ergun - 1 {100 * mean_e:+.1f}% on the mean,"
          f" largest |.| {100 * worst:.1f}% (tolerance 5%); dp / Koch-Hill - 1 {100 * mean_kh:+.1f}% on the mean")
    print(f"fluidised {args.fluidised[0]:g}-{args.fluidised[1]:g} s: mean dp {fluidised:.2f} Pa, buoyant weight over A "
          f"{weight:.2f} Pa ({100 * (fluidised / weight - 1):+.1f}%; tolerance 4%)")
    sys.exit(0 if worst <= 0.05 and abs(fluidised / weight - 1) <= 0.04 else 1)


if __name__ == "__main__":
    main()
