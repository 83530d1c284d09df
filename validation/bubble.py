#!/usr/bin/python3
"""Injected bubbles in the Table 3 bed at minimum fluidisation: CPM against DEM
on the same grid (issue 27's elementary tests; docs/validation.md, "Injected bubbles").

The bed of cases/goldschmidt (24,750 beads of 2.5 mm, 3 x 15 x 45 cells of
5 x 10 x 10 mm) settles for SETTLE s at the inlet velocity U_mf = 1.25 m/s
(Table 3's 1.875 m/s is 1.5 U_mf). Then a jet of JET_VELOCITY through 1 cm
wide strips of the distributor, the whole depth, for JET_TIME s, injects
one bubble (centre: y 7-8 cm; wall: y 0-1 cm) or two (pair: y 4-5 and
10-11 cm). The mesh is the same uniform 3 x 15 x 45 grid in blocks split at
the jet edges. Particles are written every 0.025 s.

    bubble.py run OUT [--case centre wall pair] [--mode cpm dem] [--cpm 'fix cpm keywords']
                      [--label NAME] [--jobs 2] [--jet-velocity 5] [--jet-time 0.05]
    bubble.py report OUT [--markdown] [--paths]

`run` makes OUT/<label>-<case>/ with validation/run-part.sh (a finished run
is not run again). `report` tracks each bubble from the depth-averaged
porosity map (cells with eps_f > 0.8, bubbles.py): per frame after the
injection, the bubbles' area-equivalent diameter, height and position
across the width; it prints the size at 8 cm above the distributor, the
rise velocity between 5 and 15 cm against Davidson's 0.711 sqrt(g D_b), the
lateral drift over that rise and, for the pair, whether and where the two
merge.
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))
from cfdcpm_validation import bed, bubbles, readers  # noqa: E402

U_MF, JET_VELOCITY, JET_TIME, SETTLE = 1.25, 5.0, 0.05, 1.0
END = float(__import__("os").environ.get("CFDCPM_BUBBLE_END", 1.6))   # (the tests shorten it)
JETS = {"centre": [(0.07, 0.08)], "wall": [(0.0, 0.01)], "pair": [(0.04, 0.05), (0.10, 0.11)]}
BOX, CELLS = (0.015, 0.15, 0.45), (3, 15, 45)
HEADER = "FoamFile { version 2.0; format ascii; class %s; object %s; }\n"


def block_mesh(jets):
    """blockMeshDict text: the 3 x 15 x 45 grid in blocks split at the jet edges (y in mm)."""
    edges = sorted({0, 150} | {round(1000 * y) for jet in jets for y in jet})
    vertices, blocks, inlet, jet_faces = [], [], [], []
    for y in edges:
        vertices += [f"(0 {y} 0)", f"(15 {y} 0)", f"(15 {y} 450)", f"(0 {y} 450)"]
    outlet, walls = [], []
    for b, (y0, y1) in enumerate(zip(edges[:-1], edges[1:])):
        v0, v1 = 4 * b, 4 * (b + 1)   # corners at y0: 0 (x0 z0), 1 (x1 z0), 2 (x1 z1), 3 (x0 z1)
        # hex order: (x0 y0 z0) (x1 y0 z0) (x1 y1 z0) (x0 y1 z0), then the same at z1
        blocks.append(f"hex ({v0} {v0 + 1} {v1 + 1} {v1} {v0 + 3} {v0 + 2} {v1 + 2} {v1 + 3}) "
                      f"(3 {(y1 - y0) // 10} 45) simpleGrading (1 1 1)")
        bottom = f"({v0} {v1} {v1 + 1} {v0 + 1})"
        is_jet = any(abs(1000 * j0 - y0) < 1e-6 and abs(1000 * j1 - y1) < 1e-6 for j0, j1 in jets)
        (jet_faces if is_jet else inlet).append(bottom)
        outlet.append(f"({v0 + 3} {v0 + 2} {v1 + 2} {v1 + 3})")
        walls += [f"({v0} {v0 + 3} {v1 + 3} {v1})", f"({v0 + 1} {v1 + 1} {v1 + 2} {v0 + 2})"]
    walls += ["(0 1 2 3)", f"({4 * (len(edges) - 1)} {4 * (len(edges) - 1) + 3} {4 * (len(edges) - 1) + 2} "
              f"{4 * (len(edges) - 1) + 1})"]
    return (HEADER % ("dictionary", "blockMeshDict") + "scale 0.001;\n"
            f"vertices ({' '.join(vertices)});\nblocks ({' '.join(blocks)});\nboundary\n(\n"
            f"    inlet  {{ type patch; faces ({' '.join(inlet)}); }}\n"
            f"    jet    {{ type patch; faces ({' '.join(jet_faces)}); }}\n"
            f"    outlet {{ type patch; faces ({' '.join(outlet)}); }}\n"
            f"    walls  {{ type wall; faces ({' '.join(walls)}); }}\n);\n")


def fields():
    """0/U, 0/p, 0/voidfraction with the jet patch: U_mf, then JET_VELOCITY for JET_TIME."""
    t0, t1 = SETTLE, SETTLE + JET_TIME
    table = (f"((0 (0 0 {U_MF})) ({t0} (0 0 {U_MF})) ({t0 + 1e-4:.4f} (0 0 {JET_VELOCITY})) "
             f"({t1} (0 0 {JET_VELOCITY})) ({t1 + 1e-4:.4f} (0 0 {U_MF})) (100 (0 0 {U_MF})))")
    u = (HEADER % ("volVectorField", "U") + "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\n"
         "boundaryField\n{\n"
         f"    inlet  {{ type fixedValue; value uniform (0 0 {U_MF}); }}\n"
         f"    jet    {{ type uniformFixedValue; uniformValue table {table}; value uniform (0 0 {U_MF}); }}\n"
         "    outlet { type pressureInletOutletVelocity; value uniform (0 0 0); }\n"
         "    walls  { type noSlip; }\n}\n")
    p = (HEADER % ("volScalarField", "p") + "dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\n"
         "boundaryField\n{\n    \"(inlet|jet)\" { type zeroGradient; }\n"
         "    outlet { type fixedValue; value uniform 0; }\n    walls { type zeroGradient; }\n}\n")
    eps = (HEADER % ("volScalarField", "voidfraction") + "dimensions [0 0 0 0 0 0 0];\ninternalField uniform 1;\n"
           "boundaryField\n{\n    \"(inlet|jet)\" { type fixedValue; value uniform 1; }\n"
           "    outlet { type zeroGradient; }\n    walls { type zeroGradient; }\n}\n")
    return {"U": u, "p": p, "voidfraction": eps}


def make_case(folder, case, cpm_keywords):
    src = folder / "case"
    if src.exists():
        shutil.rmtree(src)
    shutil.copytree(ROOT / "cases" / "goldschmidt", src)
    cfd = src / "CFD"
    (cfd / "system" / "blockMeshDict").write_text(block_mesh(JETS[case]))
    (cfd / "0").mkdir(exist_ok=True)
    for name, text in fields().items():
        (cfd / "0" / name).write_text(text)
    params = cfd / "constant" / "caseParameters"
    params.write_text(params.read_text().replace("inletVelocity 1.875;", f"inletVelocity {U_MF};"))
    for script, every in (("in.liggghts_cpm", 125), ("in.liggghts_dem", 2500)):
        path = src / "DEM" / script
        text = path.read_text()
        text = text.replace("dump            particles all custom/vtk 250 ", f"dump            particles all custom/vtk {every} ")
        text = text.replace("dump            particles all custom/vtk 5000 ", f"dump            particles all custom/vtk {every} ")
        if script == "in.liggghts_cpm" and cpm_keywords:
            text = text.replace("vtk 2500 post/cpm_cells", f"vtk 2500 post/cpm_cells {cpm_keywords}")
        path.write_text(text)
    return src


def run_one(out, label, case, mode, cpm_keywords):
    folder = out / f"{label}-{case}"
    folder.mkdir(parents=True, exist_ok=True)
    src = make_case(folder, case, cpm_keywords if mode == "cpm" else "")
    env = dict(os.environ)
    build = Path(env.get("CFDCPM_BUILD_DIR", ROOT / "build"))
    env.update(PATH=f"{build / 'bin'}:{env['PATH']}", WM_PROJECT_DIR=env.get("WM_PROJECT_DIR", "/usr/share/openfoam"),
               CFDCPM_CASES_COMMON=str(ROOT / "cases" / "common"), CFDCPM_SCRIPTS=str(ROOT / "scripts"),
               OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    print(f"bubble: {folder.name} ({mode}) ...", file=sys.stderr, flush=True)
    with open(folder / "run-part.log", "w") as log:
        rc = subprocess.call(["bash", str(HERE / "run-part.sh"), str(folder / "run"), str(src), "cpmfoam", mode,
                              "--end", f"{END:g}"], stdout=log, stderr=subprocess.STDOUT, env=env)
    if rc != 0:
        raise SystemExit(f"bubble: {folder} failed; see {folder}/run-part.log")
    (folder / "run.json").write_text(json.dumps({"label": label, "case": case, "mode": mode,
                                                 "keywords": cpm_keywords, "jet_velocity": JET_VELOCITY,
                                                 "jet_time": JET_TIME}))
    print(f"bubble: {folder.name} done", file=sys.stderr)


def track(run_dir, mode):
    """Bubbles per frame after the injection: [(t, [Bubble, ...]), ...]."""
    script = run_dir / "DEM" / f"in.liggghts_{mode}"
    dt = readers.liggghts_timestep(script)
    frames = readers.read_liggghts_frames(run_dir / "CFD" / "post", dt, t_from=SETTLE, t_to=END)
    box = bed.Box(BOX)
    dy, dz = BOX[1] / CELLS[1], BOX[2] / CELLS[2]
    out = []
    for f in frames:
        eps = bed.cell_solids_fraction(f, box, np.array(CELLS)).mean(axis=0)   # (ny, nz), depth-averaged
        found = [b for b in bubbles.find_bubbles(1.0 - eps, dy, dz) if b.height < 0.30]
        out.append((f.time, found))
    return out


def summarise(tracked, case):
    """Size at 8 cm, rise velocity over 5-15 cm, lateral drift, and for the pair the merging."""
    # follow the lowest-born bubble path: in each frame the bubble nearest the previous one
    path, prev = [], None
    for t, bs in tracked:
        if not bs:
            continue
        if prev is None:
            cand = [b for b in bs if b.height < 0.08]
            if not cand:
                continue
            b = min(cand, key=lambda b: b.height)
        else:
            b = min(bs, key=lambda b: math.hypot(b.height - prev.height, b.width_pos - prev.width_pos))
            if math.hypot(b.height - prev.height, b.width_pos - prev.width_pos) > 0.06:
                break   # lost it (erupted)
        path.append((t, b))
        prev = b
    res = {"frames_tracked": len(path)}
    if len(path) < 3:
        return res
    t = np.array([p[0] for p in path])
    h = np.array([p[1].height for p in path])
    y = np.array([p[1].width_pos for p in path])
    d = np.array([p[1].diameter for p in path])
    sel = (h >= 0.05) & (h <= 0.15)
    if sel.sum() >= 2:
        slope = np.polyfit(t[sel], h[sel], 1)[0]
        db = float(np.mean(d[sel]))
        res.update(rise_velocity=float(slope), diameter=db, davidson=0.711 * math.sqrt(9.81 * db),
                   drift=float(y[sel][-1] - y[sel][0]), y_start=float(y[sel][0]), y_end=float(y[sel][-1]))
    k = int(np.argmin(np.abs(h - 0.08)))
    res["diameter_8cm"] = float(d[k])
    res["height_max"] = float(h.max())
    if case == "pair":
        # the frames where two bubbles are seen below 25 cm, then one: merged, and where
        two = [t0 for t0, bs in tracked if len([b for b in bs if b.height < 0.25]) >= 2]
        merged = [(t0, bs) for t0, bs in tracked if two and t0 > max(two) and bs]
        res["two_seen_until"] = float(max(two)) if two else None
        if merged:
            b = max(merged[0][1], key=lambda b: b.diameter)
            res.update(merged_at=float(merged[0][0]), merged_y=b.width_pos, merged_height=b.height)
    return res


def main():
    global JET_VELOCITY, JET_TIME
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run")
    r.add_argument("out", type=Path)
    r.add_argument("--case", nargs="+", default=list(JETS), choices=list(JETS))
    r.add_argument("--mode", nargs="+", default=["cpm", "dem"], choices=["cpm", "dem"])
    r.add_argument("--cpm", default="")
    r.add_argument("--label", default=None)
    r.add_argument("--jobs", type=int, default=2)
    r.add_argument("--jet-velocity", type=float, default=JET_VELOCITY, help="the jet's gas velocity [m/s]")
    r.add_argument("--jet-time", type=float, default=JET_TIME, help="how long the jet blows [s]")
    p = sub.add_parser("report")
    p.add_argument("out", type=Path)
    p.add_argument("--markdown", action="store_true")
    p.add_argument("--paths", action="store_true",
                   help="also every frame's bubbles after the injection: height, position across the width, diameter")
    args = ap.parse_args()
    if args.command == "run":
        JET_VELOCITY, JET_TIME = args.jet_velocity, args.jet_time
        with ThreadPoolExecutor(max_workers=args.jobs) as pool:
            futures = [pool.submit(run_one, args.out, args.label or m, c, m, args.cpm)
                       for m in args.mode for c in args.case]
            for f in futures:
                f.result()
        return
    rows = []
    for meta in sorted(args.out.glob("*/run.json")):
        info = json.loads(meta.read_text())
        tracked = track(meta.parent / "run", info["mode"])
        if args.paths:
            print(f"== {meta.parent.name}")
            for t, bs in tracked:
                print(f"{t:.3f} " + " ".join(f"[h {100 * b.height:.1f} y {100 * b.width_pos:.1f} d {100 * b.diameter:.1f}]"
                                             for b in bs))
        res = summarise(tracked, info["case"])
        res.update(info)
        rows.append(res)
    (args.out / "bubbles.json").write_text(json.dumps(rows, indent=1))
    head = ["run", "case", "D_b at 8 cm [cm]", "D_b 5-15 cm [cm]", "rise [m/s]", "Davidson [m/s]",
            "drift 5-15 cm [cm]", "merged at [s], y [cm]"]
    print("| " + " | ".join(head) + " |\n|" + "---|" * len(head))
    for r in rows:
        def f(key, scale=1.0, fmt="{:.2f}"):
            return fmt.format(r[key] * scale) if r.get(key) is not None else "-"
        merged = f"{r['merged_at']:.3f}, {100 * r['merged_y']:.1f}" if r.get("merged_at") else "-"
        print(f"| {r['label']} | {r['case']} | {f('diameter_8cm', 100, '{:.1f}')} | {f('diameter', 100, '{:.1f}')} | "
              f"{f('rise_velocity')} | {f('davidson')} | {f('drift', 100, '{:+.1f}')} | {merged} |")


if __name__ == "__main__":
    main()
