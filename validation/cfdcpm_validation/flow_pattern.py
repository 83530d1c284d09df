"""The bubbling bed's circulation and wall zone (issue 22), from what a
metrics dict already holds: the v_z profiles across the width and the
time-averaged, depth-averaged solids-fraction map. So the committed DEM
reference (validation/reference/), which cannot be reduced again, gives them
too.

The windows are fractions of the width W (Table 3: W = 15 cm, 1 cm cells):

- side walls: y < 2/15 W and y > W - 2/15 W (2 cm at each wall: cells 0, 1
  and 13, 14 of 15);
- centre: W/3 < y < 2W/3 (5-10 cm: cells 5-9);
- the map rows: cell centres at 2 cm < z < 15 cm (rows 2-14 of 45), above
  the distributor's dense layer and below the bed surface.

A cell belongs to a window when its centre does. Error bars: the mean of a
window's cells gets sqrt(sum e_i^2) / n from the cells' block errors, and a
difference of two windows the two combined in quadrature. That takes the
cells as independent; neighbouring cells see the same bubbles, so the error
of a mean can be up to sqrt(n) larger (fully correlated cells give the mean
of the e_i) and the difference's smaller (centre and walls move together).
It is a rough scale for the noise, not a bound.
"""
import numpy as np

WALL_FRACTION = 2.0 / 15.0        # of the width, at each side wall
CENTRE = (1.0 / 3.0, 2.0 / 3.0)   # of the width
ROWS_Z = (0.02, 0.15)             # z of the map rows of the wall-zone contrast [m]


def _array(values):
    return np.array([np.nan if v is None else v for v in values], float)


def windows(y, width):
    """Boolean masks (left wall, centre, right wall) of cell centres y."""
    y = np.asarray(y, float)
    wall = WALL_FRACTION * width
    return y < wall, (y > CENTRE[0] * width) & (y < CENTRE[1] * width), y > width - wall


def _scalar(value, error, method):
    return {"value": float(value), "error": float(error), "unit": "m/s", "method": method}


def window_mean(values, errors, sel):
    """(mean, error) of the finite values in sel: the error is sqrt(sum e^2) / n
    (NaN when a cell used has no error); (NaN, NaN) when no cell has data."""
    ok = sel & np.isfinite(values)
    n = int(ok.sum())
    if n == 0:
        return float("nan"), float("nan")
    return float(values[ok].mean()), float(np.sqrt(np.sum(errors[ok] ** 2)) / n)


def circulation(profile):
    """The circulation of one v_z profile (a metrics dict's profiles["vz_..."]):
    dict of scalars centre, left, right, walls (both sides together) and
    circulation = centre - walls, and cells: the indices of each window."""
    y = np.asarray(profile["y"], float)
    v = _array(profile["value"])
    e = _array(profile.get("error", [None] * len(v)))
    width = float(y[0] + y[-1]) if len(y) else 0.0   # cell mids dy/2 ... W - dy/2
    left, centre, right = windows(y, width)
    walls = left | right
    out = {"cells": {"left": np.flatnonzero(left).tolist(), "centre": np.flatnonzero(centre).tolist(),
                     "right": np.flatnonzero(right).tolist()}}
    for name, sel, what in (("centre", centre, "mean v_z of the centre cells"),
                            ("left", left, "mean v_z of the cells at the y = 0 wall"),
                            ("right", right, "mean v_z of the cells at the y = W wall"),
                            ("walls", walls, "mean v_z of the cells at both side walls")):
        out[name] = _scalar(*window_mean(v, e, sel), what + "; block errors in quadrature")
    c, w = out["centre"], out["walls"]
    out["circulation"] = _scalar(c["value"] - w["value"], np.hypot(c["error"], w["error"]),
                                 "centre minus side walls; errors in quadrature")
    return out


def velocity_heights(m):
    """The v_z profile keys of a metrics dict, lowest height first."""
    keys = [k for k in m.get("profiles", {}) if k.startswith("vz_")]
    return sorted(keys, key=lambda k: m["profiles"][k].get("height", float(k[3:-2]) / 100))


def contrast_of_map(eps_map, dy, dz):
    """(contrast, side mean, centre mean, rows, side columns, centre columns) of a
    (ny, nz) solids-fraction map: the mean over the side-wall columns minus the
    mean over the centre columns, over the rows with ROWS_Z[0] < z < ROWS_Z[1]."""
    eps = np.asarray(eps_map, float)
    ny, nz = eps.shape
    y = (np.arange(ny) + 0.5) * dy
    z = (np.arange(nz) + 0.5) * dz
    left, centre, right = windows(y, ny * dy)
    side = left | right
    rows = (z > ROWS_Z[0]) & (z < ROWS_Z[1])
    if not (rows.any() and side.any() and centre.any()):
        return float("nan"), float("nan"), float("nan"), rows, side, centre
    a = float(np.mean(eps[np.ix_(side, rows)]))
    b = float(np.mean(eps[np.ix_(centre, rows)]))
    return a - b, a, b, rows, side, centre


def wall_zone_contrast(m):
    """The wall-zone contrast of a metrics dict, as a scalar: its value from
    the map; its error the block error that metrics.py (version 5 on) stores
    in scalars["wall_zone_contrast"], NaN for older files (the map has none).
    None when the dict has no map."""
    maps = m.get("maps", {})
    if "eps_s_mean" not in maps or "cell_size" not in maps:
        return None
    dy, dz = maps["cell_size"]
    value, side, centre, rows, _, _ = contrast_of_map(maps["eps_s_mean"], dy, dz)
    stored = m.get("scalars", {}).get("wall_zone_contrast")
    err = stored["error"] if stored else float("nan")
    z = (np.flatnonzero(rows) + 0.5) * dz
    return {"value": value, "error": float(err), "unit": "-", "side": side, "centre": centre,
            "method": f"eps_s side walls - centre, rows z = {z.min() * 100:.1f}-{z.max() * 100:.1f} cm"
                      if len(z) else "no rows"}
