#!/usr/bin/python3
"""Homogeneous cooling: CPM against our DEM and Haff's law (docs/model.md section 7d).

A closed box, no gas, no gravity; 14^3 beads of 2.5 mm (rho 2526) on a
simple cubic lattice filling the box at the packing asked for; Gaussian
velocities of 0.0577 m/s per component (the inputs of issue 27,
shared/experiments/cooling/, at three packings). The translational kinetic
energy KE(t) is read from LIGGGHTS' thermo output.

    cooling.py run OUT [--mode cpm dem] [--eps 0.2 0.35 0.5] [--mu 0 0.35]
                       [--cpm 'fix cpm keywords'] [--label NAME] [--jobs 2] [--end 0.5]
    cooling.py report OUT [--markdown] [--reference DIR] [--check CPM_LABEL --tolerance 0.2 [--check-eps EPS ...]]

`run` writes OUT/<label>-eps<eps>-mu<mu>/in.cooling and runs it with
build/bin/liggghts (one per core; a run with a DONE file is not run again)
and writes its KE(t) to result.json. `report` prints, for every packing
and friction, KE(0)/KE(end) of each run, Haff's law with Carnahan-Starling's
g0 and e (mu 0) or Jenkins & Zhang's e_eff (mu > 0), and what the DEM runs
measure: Haff's tau fitted to sqrt(KE0/KE) - 1 = t / tau and from it the
effective (1 - e^2) g0 and, at the Carnahan-Starling g0, e_eff.
--check exits 3 when a CPM run's KE ratio is further than --tolerance
(relative) from DEM's at the same packing and friction (at the packings
--check-eps lists, all by default). --reference adds the DEM results of
another folder (validation/reference/cooling: the committed ones) to OUT's.
"""
import argparse
import json
import math
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DIAMETER, DENSITY, SIGMA, PER_SIDE = 2.5e-3, 2526.0, 0.0577, 14
RESTITUTION, YOUNG, POISSON = 0.97, 5.0e6, 0.45   # the Table 3 DEM's contact parameters
DEM_DT, CPM_DT = 1e-5, 2e-4


def box_length(eps):
    """Edge of the cube that PER_SIDE^3 beads fill at solids fraction eps."""
    volume = PER_SIDE ** 3 * math.pi / 6 * DIAMETER ** 3
    return (volume / eps) ** (1.0 / 3.0)


MELT_STEPS = 5000   # 0.05 s of nearly elastic DEM: tens of collisions per bead at each packing


def script(mode, eps, mu, cpm_keywords, end, melt=None, e=RESTITUTION):
    """The cooling run; mode 'melt' is the nearly elastic, frictionless DEM run
    that turns the lattice into a hard-sphere fluid and writes its positions
    (melt.dump), which the runs with melt= (that dump) start from."""
    L = box_length(eps)
    a = L / PER_SIDE
    if a <= DIAMETER:
        raise SystemExit(f"cooling: eps {eps} is beyond a simple cubic lattice of touching beads (0.524)")
    dt = CPM_DT if mode == "cpm" else DEM_DT
    steps = MELT_STEPS if mode == "melt" else int(round(end / dt))
    every = max(1, int(round(0.01 / dt)))
    if mode == "melt":
        mu, restitution = 0.0, 0.99
    else:
        restitution = e
    lines = [
        "# homogeneous cooling (validation/cooling.py): no gas, no gravity",
        "atom_style sphere", "atom_modify map array", "boundary f f f", "newton off",
        "communicate single vel yes", "units si", "processors 1 1 1",
        f"region domain block 0 {L:.9g} 0 {L:.9g} 0 {L:.9g} units box", "create_box 1 domain",
        "neighbor 0.0005 bin", "neigh_modify delay 0",
        f"lattice sc {a:.9g} origin 0.5 0.5 0.5",
        f"region fill block 0 {L:.9g} 0 {L:.9g} 0 {L:.9g} units box", "create_atoms 1 region fill",
    ]
    if melt:   # the melted positions of the same atoms (ids as create_atoms gave them)
        lines.append(f"read_dump {melt} {MELT_STEPS} x y z radius box no")
    lines += [
        f"set atom * diameter {DIAMETER} density {DENSITY}",
        f"variable vx atom normal(0.0,{SIGMA},15485863)",
        f"variable vy atom normal(0.0,{SIGMA},32452843)",
        f"variable vz atom normal(0.0,{SIGMA},49979687)",
        "velocity all set v_vx v_vy v_vz",
    ]
    if mode in ("dem", "melt"):
        lines += [
            f"fix m1 all property/global youngsModulus peratomtype {YOUNG}",
            f"fix m2 all property/global poissonsRatio peratomtype {POISSON}",
            f"fix m3 all property/global coefficientRestitution peratomtypepair 1 {restitution}",
            f"fix m4 all property/global coefficientFriction peratomtypepair 1 {mu}",
            "pair_style gran model hertz tangential history", "pair_coeff * *",
        ]
        for k, (axis, at) in enumerate([(x, v) for x in "xyz" for v in (0.0, L)]):
            lines.append(f"fix w{k} all wall/gran model hertz tangential history primitive type 1 {axis}plane {at:.9g}")
        lines.append("fix integrate all nve/sphere")
    else:
        # the particles' friction sets section 7d's e_eff; fix cpm refuses it
        # where no intra-cell collision option reads it (the paper's scheme)
        intra_cell = "dissipation collisional" in cpm_keywords or "collisional_" in cpm_keywords
        friction = f"friction {mu} " if intra_cell else ""
        lines.append(f"fix cpm all cpm cells 4 4 4 stress ss restitution {e} eps_max 0.64 "
                     f"wall all {e} {mu} 0 {friction}{cpm_keywords}".rstrip())
    lines += [f"timestep {dt}", "thermo_style custom step time atoms ke", f"thermo {every}",
              "thermo_modify norm no", f"run {steps}"]
    if mode == "melt":
        lines.append("write_dump all custom melt.dump id type x y z radius modify sort id")
    return "\n".join(lines) + "\n"


def read_thermo(log):
    """(time, ke) rows of the thermo block 'Step Time Atoms KinEng'."""
    rows, inside = [], False
    for line in Path(log).read_text().splitlines():
        words = line.split()
        if words[:4] == ["Step", "Time", "Atoms", "KinEng"]:
            inside = True
            continue
        if inside:
            try:
                rows.append((float(words[1]), float(words[3])))
            except (ValueError, IndexError):
                inside = False
    return rows


def melted_start(out, eps):
    """The melt run of this packing (run once, then reused): its dump's path."""
    folder = out / f"melt-eps{eps:g}"
    text = script("melt", eps, 0.0, "", 0.0)
    if not ((folder / "DONE").exists() and (folder / "in.cooling").read_text() == text):
        liggghts(folder, text)
        (folder / "DONE").write_text("melt\n")
    return (folder / "melt.dump").resolve()


def liggghts(folder, text):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "in.cooling").write_text(text)
    (folder / "DONE").unlink(missing_ok=True)
    exe = os.environ.get("CFDCPM_LIGGGHTS", str(ROOT / "build" / "bin" / "liggghts"))
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    print(f"cooling: {folder.name} ...", file=sys.stderr, flush=True)
    with open(folder / "screen.txt", "w") as screen:
        rc = subprocess.call(["mpirun", "-np", "1", exe, "-in", "in.cooling", "-log", "log.liggghts"],
                             cwd=folder, stdout=screen, stderr=subprocess.STDOUT, env=env)
    if rc != 0:
        raise SystemExit(f"cooling: {folder} failed (exit {rc}); see {folder}/screen.txt")


def run_one(out, label, mode, eps, mu, cpm_keywords, end, start, e=RESTITUTION):
    folder = out / (f"{label}-eps{eps:g}-mu{mu:g}" + ("" if e == RESTITUTION else f"-e{e:g}"))
    melt = melted_start(out, eps) if start == "melted" else None
    text = script(mode, eps, mu, cpm_keywords, end, melt, e)
    if (folder / "DONE").exists() and (folder / "in.cooling").read_text() == text:
        return folder
    liggghts(folder, text)
    rows = read_thermo(folder / "log.liggghts")
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    result = {"label": label, "mode": mode, "eps": eps, "mu": mu, "restitution": e, "keywords": cpm_keywords,
              "commit": commit, "start": start,
              "box": box_length(eps), "particles": PER_SIDE ** 3, "time": [r[0] for r in rows],
              "ke": [r[1] for r in rows]}
    (folder / "result.json").write_text(json.dumps(result, indent=1))
    (folder / "DONE").write_text(f"commit {commit}\n")
    print(f"cooling: {folder.name} done, KE(0)/KE(end) {rows[0][1] / rows[-1][1]:.3g}", file=sys.stderr)
    return folder


def carnahan_starling(eps):
    return (1 - eps / 2) / (1 - eps) ** 3


def jenkins_zhang(e, mu):
    return max(0.0, e - 1.5 * mu * math.exp(-3 * mu))


def haff_ratio(eps, e, t):
    """KE(0)/KE(t) of Haff's law: 1/tau = 4 (1 - e^2) g0 eps sqrt(Theta0) / (d sqrt(pi))."""
    inv_tau = 4 * (1 - e * e) * carnahan_starling(eps) * eps * SIGMA / (DIAMETER * math.sqrt(math.pi))
    return (1 + t * inv_tau) ** 2


def fitted_tau(result):
    """Least-squares tau of sqrt(KE0/KE) - 1 = t / tau through the origin."""
    t, ke = result["time"], result["ke"]
    y = [math.sqrt(ke[0] / k) - 1 for k in ke]
    return sum(a * a for a in t) / max(sum(a * b for a, b in zip(t, y)), 1e-300)


def load(out):
    """result.json of every run folder of out, or out's *.json (a reference folder)."""
    paths = sorted(Path(out).glob("*/result.json")) + sorted(Path(out).glob("*.json"))   # (melt runs have none)
    return [json.loads(path.read_text()) for path in paths]


def report(args):
    results = load(args.out)
    if args.reference:
        have = {(r["label"], r["eps"], r["mu"], r.get("restitution", RESTITUTION)) for r in results}
        results += [r for r in load(args.reference) if r["label"] == "dem" and
                    (r["label"], r["eps"], r["mu"], r.get("restitution", RESTITUTION)) not in have]
    if not results:
        raise SystemExit(f"cooling: no result.json under {args.out}")
    for r in results:
        r.setdefault("restitution", RESTITUTION)
    labels = sorted({r["label"] for r in results}, key=lambda s: (s != "dem", s))
    keys = sorted({(r["eps"], r["mu"], r["restitution"]) for r in results})
    by = {(r["label"], r["eps"], r["mu"], r["restitution"]): r for r in results}
    sep = " | " if args.markdown else "  "
    head = ["eps_s", "mu", "e", "Haff (JZ e_eff)"] + list(labels) + \
        ["DEM tau [s]", "DEM (1-e^2) g0", "DEM e_eff (CS g0)"]
    rows, failures, end = [], [], 0.0
    for eps, mu, e in keys:
        any_r = next(r for r in results if (r["eps"], r["mu"], r["restitution"]) == (eps, mu, e))
        end = any_r["time"][-1]
        row = [f"{eps:g}", f"{mu:g}", f"{e:g}", f"{haff_ratio(eps, jenkins_zhang(e, mu), end):.3g}"]
        dem = by.get(("dem", eps, mu, e))
        for lab in labels:
            r = by.get((lab, eps, mu, e))
            if r is None:
                row.append("")
                continue
            ratio = r["ke"][0] / r["ke"][-1]
            cell = f"{ratio:.3g}"
            if dem and lab != "dem":
                dem_ratio = dem["ke"][0] / dem["ke"][-1]
                cell += f" ({100 * (ratio / dem_ratio - 1):+.0f}%)"
                checked = not args.check_eps or any(abs(eps - x) < 1e-9 for x in args.check_eps)
                if args.check == lab and checked and abs(ratio / dem_ratio - 1) > args.tolerance:
                    failures.append(f"{lab} eps {eps:g} mu {mu:g} e {e:g}: {ratio:.3g} against DEM's {dem_ratio:.3g}")
            row.append(cell)
        if dem:
            tau = fitted_tau(dem)
            # 1/tau = a sqrt(Theta0)/2, a = 8 (1 - e^2) g0 eps / (d sqrt(pi))
            one_minus_e2_g0 = DIAMETER * math.sqrt(math.pi) / (4 * eps * SIGMA * tau)
            e_eff2 = 1 - one_minus_e2_g0 / carnahan_starling(eps)
            row += [f"{tau:.3g}", f"{one_minus_e2_g0:.3g}", f"{math.sqrt(e_eff2):.3f}" if e_eff2 > 0 else "n/a"]
        else:
            row += ["", "", ""]
        rows.append(row)
    if args.markdown:
        print("| " + " | ".join(head) + " |")
        print("|" + "---|" * len(head))
        for row in rows:
            print("| " + " | ".join(row) + " |")
    else:
        widths = [max(len(x) for x in col) for col in zip(head, *rows)]
        for row in [head] + rows:
            print(sep.join(x.ljust(w) for x, w in zip(row, widths)))
    print(f"\nKE(0)/KE({end:.3g} s), translational; (%) against DEM at the same eps_s, mu and e. "
          "Haff: Carnahan-Starling g0 with Jenkins & Zhang's e_eff (e itself at mu 0).")
    if failures:
        print("cooling: outside the tolerance of " + f"{100 * args.tolerance:.0f}%:\n  " + "\n  ".join(failures))
        return 3
    if args.check:
        where = "" if not args.check_eps else " at eps_s " + ", ".join(f"{x:g}" for x in args.check_eps)
        print(f"cooling: every {args.check} run{where} within {100 * args.tolerance:.0f}% of DEM")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run")
    r.add_argument("out", type=Path)
    r.add_argument("--mode", nargs="+", default=["cpm", "dem"], choices=["cpm", "dem"])
    r.add_argument("--eps", nargs="+", type=float, default=[0.2, 0.35, 0.5])
    r.add_argument("--mu", nargs="+", type=float, default=[0.0, 0.35])
    r.add_argument("--cpm", default="", help="fix cpm keywords added to the CPM runs")
    r.add_argument("--label", default=None, help="name of the CPM runs (default cpm)")
    r.add_argument("--jobs", type=int, default=2)
    r.add_argument("--end", type=float, default=0.5)
    r.add_argument("--restitution", type=float, default=RESTITUTION, help="e of the contacts and walls")
    r.add_argument("--start", choices=["melted", "lattice"], default="melted",
                   help="melted (default): from the positions of 0.05 s of nearly elastic DEM, a hard-sphere "
                        "fluid; lattice: from the simple cubic lattice itself (issue 27's first inputs)")
    p = sub.add_parser("report")
    p.add_argument("out", type=Path)
    p.add_argument("--markdown", action="store_true")
    p.add_argument("--check", default=None)
    p.add_argument("--tolerance", type=float, default=0.2)
    p.add_argument("--check-eps", type=float, nargs="+", default=None)
    p.add_argument("--reference", type=Path, default=None)
    args = parser.parse_args()
    if args.command == "report":
        sys.exit(report(args))
    jobs = [(m, e, mu) for m in args.mode for e in args.eps for mu in args.mu]
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        if args.start == "melted":   # each packing's melt once, before the runs that start from it
            list(pool.map(lambda e: melted_start(args.out, e), args.eps))
        futures = [pool.submit(run_one, args.out, "dem" if m == "dem" else (args.label or "cpm"), m, e, mu,
                               args.cpm, args.end, args.start, args.restitution) for m, e, mu in jobs]
        for f in futures:
            f.result()


if __name__ == "__main__":
    main()
