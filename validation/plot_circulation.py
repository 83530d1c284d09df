#!/usr/bin/env python3
"""Issue 22's circulation figure from metrics files: at each velocity
height, the mean v_z at the left wall, in the centre and at the right wall,
and the circulation (centre minus both walls), with error bars, one bar per
run (docs/validation.md).

    /usr/bin/python3 validation/plot_circulation.py OUT.png NAME=METRICS.json [NAME=METRICS.json ...]

METRICS.json: what `validate.py metrics` writes, or a reference such as
validation/reference/goldschmidt/dem.json. Needs numpy and matplotlib
(Debian's python3-numpy, python3-matplotlib).
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))


def main(argv):
    if len(argv) < 2 or any("=" not in a for a in argv[1:]):
        sys.exit(__doc__)
    try:
        from cfdcpm_validation import report
    except ImportError as e:
        sys.exit(f"plot_circulation.py: {e} (run it with /usr/bin/python3, which has Debian's numpy and matplotlib)")
    columns = []
    for arg in argv[1:]:
        name, path = arg.split("=", 1)
        try:
            with open(path) as f:
                data = json.load(f)
        except (OSError, ValueError) as e:
            sys.exit(f"plot_circulation.py: {path}: {e}")
        columns.append((name, data.get("metrics", data)))
    report.plot_circulation(columns, argv[0])
    print(f"plot_circulation.py: wrote {argv[0]}")


if __name__ == "__main__":
    main(sys.argv[1:])
