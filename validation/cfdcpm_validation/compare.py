"""CPM-SS against DEM: the tolerances of the validation issue, checked.

Each check compares the metric of a candidate run (CPM-SS) with the reference
(DEM) and says whether the difference is within the tolerance; the combined
error bar of the two is reported beside it, so a reader sees whether a miss
is beyond the noise. docs/validation.md lists the tolerances and their reasons.
"""
import numpy as np

# (key, what, kind, tolerance): rel = |a - b| / |b|; rms = RMS of a profile
# difference; bound = a <= eps_max + tolerance (the candidate alone).
TOLERANCES = [
    ("bed_height_mean", "mean bed height", "rel", 0.03),
    ("bed_height_std", "bed-height std", "rel", 0.15),
    ("eps_s_z", "eps_s(z)", "rms", 0.02),
    ("vz_profiles", "v_z profiles", "rms", 0.05),
    ("bubble_diameter_mean", "mean bubble diameter", "rel", 0.15),
    ("eps_s_max", "max cell eps_s", "bound", 0.01),
    ("pressure_drop_mean", "mean pressure drop", "rel", 0.02),
]


def _profile_rms(a, b, zmax=None):
    """RMS difference of two profiles on the same points (NaN points dropped)."""
    x = np.array(a["z"] if "z" in a else a["y"], float)
    va = np.array([np.nan if v is None else v for v in a["value"]], float)
    vb = np.array([np.nan if v is None else v for v in b["value"]], float)
    ea = np.array([np.nan if v is None else v for v in a.get("error", [np.nan] * len(va))], float)
    eb = np.array([np.nan if v is None else v for v in b.get("error", [np.nan] * len(vb))], float)
    if len(va) != len(vb):
        return float("nan"), float("nan")
    ok = np.isfinite(va) & np.isfinite(vb)
    if zmax is not None:
        ok &= x <= zmax
    if not ok.any():
        return float("nan"), float("nan")
    rms = float(np.sqrt(np.mean((va[ok] - vb[ok]) ** 2)))
    err = float(np.sqrt(np.nanmean(ea[ok] ** 2 + eb[ok] ** 2)))
    return rms, err


SLACK = 1e-12   # a difference exactly at its bound holds, whatever the rounding


def check(candidate, reference, eps_max):
    """Rows: dict(key, what, candidate, reference, difference, error, tolerance, ok, note)."""
    rows = []
    cs, rs = candidate["scalars"], reference["scalars"]
    # eps_s(z) is compared over the bed and its splash zone: up to 1.5 x the
    # reference bed height (above it both are ~0 and would dilute the RMS)
    zmax = 1.5 * rs["bed_height_mean"]["value"]
    for key, what, kind, tol in TOLERANCES:
        row = {"key": key, "what": what, "kind": kind, "tolerance": tol}
        if kind == "rel":
            a, b = cs.get(key), rs.get(key)
            if a is None or b is None:
                row.update(candidate=None, reference=None, difference=None, error=None, ok=False,
                           note="missing from " + ("the candidate" if a is None else "the reference"))
            else:
                diff = (a["value"] - b["value"]) / abs(b["value"]) if b["value"] else float("nan")
                err = np.hypot(a["error"], b["error"]) / abs(b["value"]) if b["value"] else float("nan")
                fa, fb = np.isfinite(a["value"]), np.isfinite(b["value"])
                if fa and fb:
                    ok, note = bool(abs(diff) <= tol + SLACK), "relative"
                elif not fa and not fb:
                    ok, note = None, "not measurable in either run (no bubbles?)"
                else:   # measured in one run only: e.g. bubbles in DEM and none in CPM
                    ok, note = False, "measured in one run only"
                row.update(candidate=a, reference=b, difference=diff, error=err, ok=ok, note=note)
        elif kind == "rms":
            if key == "eps_s_z":
                rms, err = _profile_rms(candidate["profiles"]["eps_s_z"], reference["profiles"]["eps_s_z"], zmax)
                note = f"slabs up to {zmax:.3f} m"
            else:
                keys = sorted(k for k in reference["profiles"] if k.startswith("vz_"))
                vals = [_profile_rms(candidate["profiles"][k], reference["profiles"][k])
                        if k in candidate["profiles"] else (float("nan"), float("nan")) for k in keys]
                # a height without data in either run makes the whole check fail (NaN)
                rms = float(np.max([v[0] for v in vals])) if vals else float("nan")
                err = float(np.max([v[1] for v in vals])) if vals else float("nan")
                note = "largest over the heights"
            row.update(candidate=None, reference=None, difference=rms, error=err,
                       ok=bool(np.isfinite(rms) and rms <= tol + SLACK), note=note)
        else:   # bound
            a = cs["eps_s_max"]
            limit = eps_max + tol
            row.update(candidate=a, reference=rs["eps_s_max"], difference=a["value"] - limit, error=float("nan"),
                       ok=bool(a["value"] <= limit + SLACK), note=f"candidate <= eps_max + {tol} = {limit:.2f}")
        rows.append(row)
    return rows


def reference_precision(reference):
    """Point 4 of the validation issue: the reference's error bars against half
    the tolerances. Rows: (what, error, half tolerance, ok)."""
    rs = reference["scalars"]
    out = []
    for key, what, kind, tol in TOLERANCES:
        if kind == "rel" and key in rs:
            rel = rs[key]["error"] / abs(rs[key]["value"]) if rs[key]["value"] else float("nan")
            out.append((what, rel, tol / 2, bool(np.isfinite(rel) and rel <= tol / 2)))
        elif key == "eps_s_z":
            e = np.array([np.nan if v is None else v for v in reference["profiles"]["eps_s_z"]["error"]], float)
            z = np.array(reference["profiles"]["eps_s_z"]["z"])
            sel = z <= 1.5 * rs["bed_height_mean"]["value"]
            rms = float(np.sqrt(np.nanmean(e[sel] ** 2)))
            out.append((what, rms, tol / 2, bool(rms <= tol / 2)))
        elif key == "vz_profiles":
            errs = [np.array([np.nan if v is None else v for v in p["error"]], float)
                    for k, p in reference["profiles"].items() if k.startswith("vz_")]
            rms = max(float(np.sqrt(np.nanmean(e ** 2))) for e in errs) if errs else float("nan")
            out.append((what, rms, tol / 2, bool(np.isfinite(rms) and rms <= tol / 2)))
    return out


# Metrics that say what a run cost or count events, not how the flow looks:
# left out of the equivalence of two versions of the same model.
NOT_FLOW = {"wall_per_simulated_s", "cpu_per_simulated_s", "particles_outside_box", "cells_above_eps_max",
            "frames_above_eps_max_tol"}


def equivalence(new, old, sigmas=2.0):
    """Two runs of the same model (a faster version against the slow one):
    every flow metric with error bars in both, the difference against the
    combined error bar sqrt(e_new^2 + e_old^2). Rows: dict(key, new, old,
    difference, error, ratio, ok) with ok = |difference| <= sigmas * error;
    profiles give the RMS difference against the RMS combined error."""
    rows = []
    for key, a in new["scalars"].items():
        b = old["scalars"].get(key)
        if key in NOT_FLOW or b is None:
            continue
        diff = a["value"] - b["value"]
        err = float(np.hypot(a["error"], b["error"]))
        ratio = abs(diff) / err if np.isfinite(err) and err > 0 else float("nan")
        rows.append({"key": key, "unit": a.get("unit", ""), "new": a["value"], "old": b["value"],
                     "difference": diff, "error": err, "ratio": ratio,
                     "ok": bool(np.isfinite(ratio) and ratio <= sigmas + SLACK) if np.isfinite(err) else None})
    for key in ("eps_s_z", "vz_6cm", "vz_12cm"):
        if key in new["profiles"] and key in old["profiles"]:
            rms, err = _profile_rms(new["profiles"][key], old["profiles"][key])
            ratio = rms / err if np.isfinite(err) and err > 0 else float("nan")
            rows.append({"key": key + " (RMS)", "unit": "", "new": float("nan"), "old": float("nan"),
                         "difference": rms, "error": err, "ratio": ratio,
                         "ok": bool(np.isfinite(ratio) and ratio <= sigmas + SLACK)})
    return rows
