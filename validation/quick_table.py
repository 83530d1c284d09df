#!/usr/bin/env python3
"""One line per metrics file against the DEM reference: the validation
tolerances' differences and a few diagnostics, for screening short runs.

    /usr/bin/python3 validation/quick_table.py RUN.json [RUN.json ...] [--reference DEM.json] [--errors]

Columns: mean bed height and its std (relative to DEM), eps_s(z) RMS,
v_z profiles RMS [m/s], mean bubble diameter (relative), max cell eps_s,
mean pressure drop (relative), written frames with a cell above
eps_max + 0.01, the momentum balance residual / W, and eps_s of the bottom
5 mm slab (the distributor). --errors adds a second line per run with the
error bar of each difference (the combined block error of run and
reference, as the report's). Needs numpy (Debian's python3-numpy).
"""
import argparse
import json
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
from cfdcpm_validation import compare  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--reference", default=os.path.join(here, "reference", "goldschmidt", "dem.json"))
    ap.add_argument("--eps-max", type=float, default=0.64)
    ap.add_argument("--errors", action="store_true", help="a line of error bars under each run")
    args = ap.parse_args()
    ref = json.load(open(args.reference))
    print(f"{'run':34s} {'hbed':>7s} {'hstd':>7s} {'eps_z':>6s} {'v_z':>6s} {'bubble':>7s} {'epsmax':>6s} "
          f"{'dp':>7s} {'frames':>6s} {'resid':>7s} {'bottom':>6s}")
    for path in [args.reference] + args.runs:
        c = json.load(open(path))
        checks = compare.check(c, ref, args.eps_max)
        rows = {r["key"]: r["difference"] for r in checks}
        errors = {r["key"]: r.get("error", float("nan")) for r in checks}
        s = c["scalars"]
        res = s.get("momentum_balance_residual", {}).get("value", float("nan"))
        bottom = c["profiles"]["eps_s_z"]["value"][0]
        print(f"{os.path.basename(path)[:34]:34s} {rows['bed_height_mean']:+7.3f} {rows['bed_height_std']:+7.3f} "
              f"{rows['eps_s_z']:6.3f} {rows['vz_profiles']:6.3f} {rows['bubble_diameter_mean']:+7.3f} "
              f"{s['eps_s_max']['value']:6.3f} {rows['pressure_drop_mean']:+7.3f} "
              f"{s['frames_above_eps_max_tol']['value']:6.0f} {res:+7.3f} {bottom:6.3f}")
        if args.errors and path != args.reference:
            e = errors
            print(f"{'  +-':34s} {e['bed_height_mean']:7.3f} {e['bed_height_std']:7.3f} {e['eps_s_z']:6.3f} "
                  f"{e['vz_profiles']:6.3f} {e['bubble_diameter_mean']:7.3f} {'':6s} {e['pressure_drop_mean']:7.3f}")


if __name__ == "__main__":
    main()
