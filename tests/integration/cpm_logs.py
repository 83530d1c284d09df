"""Readers shared by the test checkers: LIGGGHTS thermo logs and fix cpm's
legacy VTK cell files. Standard library only."""
import sys


def thermo_rows(path):
    """One dict per thermo row, over every run in a LIGGGHTS log (repeated
    headers, 'Loop time' lines and other output are skipped)."""
    rows, header = [], None
    with open(path) as f:
        for line in f:
            words = line.split()
            if words and words[0] == "Step":
                header = words
                continue
            if header is None:
                continue
            if words and words[0] == "Loop":
                header = None
                continue
            if len(words) != len(header):
                continue
            try:
                rows.append(dict(zip(header, (float(w) for w in words))))
            except ValueError:
                continue
    if not rows:
        sys.exit(f"no thermo rows in {path}")
    return rows


def thermo_column(path, name, first_step=float("-inf")):
    """Values of one thermo column for rows with step >= first_step."""
    rows = [r for r in thermo_rows(path) if r["Step"] >= first_step]
    if not rows:
        sys.exit(f"no thermo rows with step >= {first_step} in {path}")
    with_name = [r for r in rows if name in r]   # a script may change thermo_style between runs
    if not with_name:
        sys.exit(f"no thermo column '{name}' in {path} (have: {' '.join(rows[-1])})")
    return [r[name] for r in with_name]


def _is_number(word):
    try:
        float(word)
        return True
    except ValueError:
        return False


def read_vtk(path):
    """(cells per axis, {field name: flat list of values}) of a cell file."""
    dims, fields, values = None, {}, None
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "DIMENSIONS":
                dims = [int(x) - 1 for x in w[1:4]]
            elif w[0] in ("SCALARS", "VECTORS"):
                values = []
                fields[w[1]] = values
            elif w[0] in ("LOOKUP_TABLE", "FIELD", "CELL_DATA"):
                continue
            elif len(w) == 4 and w[3] == "double" and not _is_number(w[0]):   # FIELD array header
                values = []
                fields[w[0]] = values
            elif values is not None:
                values.extend(float(x) for x in w)
    if not fields:
        sys.exit(f"no cell fields in {path}")
    return dims, fields
