"""Solids fraction on a grid and in height slabs, bed height, velocity profiles.

All of it is computed from particle positions, the same way for every mode
(DEM, CPM, MP-PIC), so that a difference between modes is a difference in the
flow and not in the estimator (docs/validation.md, "Metrics").
"""
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Box:
    """The bed: lo = 0, hi = (depth, width, height) [m]."""
    hi: tuple

    def size(self, axis):
        return self.hi[axis]


def particle_volume(frame):
    return frame.weight * (4.0 / 3.0) * np.pi * frame.radius ** 3


def cell_solids_fraction(frame, box, cells):
    """eps_s per cell, (nx, ny, nz), from trilinear (cloud-in-cell) weights
    with the ghost weights folded back at the walls: the mapping of the model
    itself (eq. 18 with folding at walls, docs/cpm-core.md "Choices" 1), so its
    eps_max constraint is checked with its own measure.
    Sum of eps_s * V_cell = total particle volume."""
    cells = np.asarray(cells)
    h = np.array(box.hi, float) / cells
    s = frame.position / h - 0.5
    i0 = np.floor(s).astype(int)
    f = s - i0
    vol = particle_volume(frame)
    out = np.zeros(np.prod(cells))
    for corner in range(8):
        w = vol.copy()
        idx = []
        for a in range(3):
            up = (corner >> a) & 1
            w *= f[:, a] if up else 1.0 - f[:, a]
            i = np.clip(i0[:, a] + up, 0, cells[a] - 1)   # fold: a ghost cell mirrors the wall cell
            idx.append(i)
        flat = (idx[0] * cells[1] + idx[1]) * cells[2] + idx[2]
        np.add.at(out, flat, w)
    return out.reshape(cells) / np.prod(h)


def count_dispersion(frames, box, cells, dense_count=30.0):
    """The dispersion index var(N) / mean(N) of the particle counts N of
    dense cells (home cell of the centre), each against the mean of its 8
    neighbours in the same depth layer (x), so that the bed's large-scale
    structure drops out: for independent counts, N minus that mean has the
    variance var(N) (1 + 1/8). A cell is dense when its 8 neighbours average
    more than dense_count. Independent random places give 1; a lattice 0.
    Counts are of particles (weights), so for MP-PIC parcels of weight w the
    index of random parcels is w, not 1.
    Returns (dense cell-frames, mean count, index); index is nan for fewer
    than 10 dense cell-frames."""
    cells = np.asarray(cells)
    h = np.array(box.hi, float) / cells
    diffs, means = [], []
    for fr in frames:
        home = np.clip(np.floor(fr.position / h).astype(int), 0, cells - 1)
        n = np.zeros(cells)
        np.add.at(n, (home[:, 0], home[:, 1], home[:, 2]), fr.weight)
        for j in range(1, cells[1] - 1):
            for k in range(1, cells[2] - 1):
                others = (n[:, j - 1:j + 2, k - 1:k + 2].sum(axis=(1, 2)) - n[:, j, k]) / 8.0
                dense = others > dense_count
                diffs.extend(n[dense, j, k] - others[dense])
                means.extend(others[dense])
    diffs, means = np.array(diffs), np.array(means)
    if len(diffs) < 10:
        return len(diffs), float("nan"), float("nan")
    return len(diffs), means.mean(), diffs.var() / (1.0 + 1.0 / 8.0) / means.mean()


def slab_solids_fraction(frame, box, dz):
    """Laterally averaged eps_s in horizontal slabs of thickness dz, with each
    sphere's exact volume between the slab planes (no binning of centres)."""
    nz = int(round(box.hi[2] / dz))
    edges = np.arange(nz + 1) * dz
    r = frame.radius
    zc = frame.position[:, 2]
    w = frame.weight

    def below(zp, sel):   # volume of the spheres `sel` below the planes zp
        rr = r[sel]
        u = np.clip(zp - zc[sel], -rr, rr)
        return w[sel] * np.pi * (rr ** 2 * u - u ** 3 / 3.0 + 2.0 / 3.0 * rr ** 3)

    out = np.zeros(nz)
    first = np.clip(np.floor((zc - r) / dz).astype(int), 0, nz - 1)
    last = np.clip(np.floor((zc + r) / dz).astype(int), 0, nz - 1)
    for k in range(int((last - first).max()) + 1 if len(zc) else 0):
        slab = first + k
        ok = slab <= last
        lo, hi = edges[slab[ok]], edges[slab[ok] + 1]
        np.add.at(out, slab[ok], below(hi, ok) - below(lo, ok))
    area = box.hi[0] * box.hi[1]
    return out / (area * dz), 0.5 * (edges[:-1] + edges[1:])


def box_smooth(y, width):
    """Moving average over `width` samples (odd), edges by shrinking windows."""
    if width <= 1:
        return np.asarray(y, float)
    k = np.ones(width)
    num = np.convolve(y, k, mode="same")
    den = np.convolve(np.ones(len(y)), k, mode="same")
    return num / den


def bed_height(profile, z, smooth=3):
    """Height of the largest porosity gradient d eps_f/dz = -d eps_s/dz of a
    solids-fraction profile (smoothed over `smooth` slabs), refined by a
    parabola through the largest centred difference and its neighbours.

    The search starts at the median height of the solids (half the particle
    volume lies below it): the bed surface is always above it, while a dense
    layer on the distributor or the lower edge of a bubble, whose gradients
    can be as large, lies below it in a bubbling bed."""
    p = box_smooth(np.asarray(profile, float), smooth)
    grad = -np.gradient(p, z)
    cumulative = np.cumsum(np.asarray(profile, float))
    if cumulative[-1] <= 0:
        return float("nan")
    start = int(np.searchsorted(cumulative, 0.5 * cumulative[-1]))
    k = start + int(np.argmax(grad[start:]))
    if 0 < k < len(z) - 1:
        a, b, c = grad[k - 1:k + 2]
        denom = a - 2 * b + c
        shift = 0.5 * (a - c) / denom if denom < 0 else 0.0
        return float(z[k] + np.clip(shift, -0.5, 0.5) * (z[1] - z[0]))
    return float(z[k])


def outside_box(frame, box):
    """Number of particle centres outside the box (they would be folded into
    the wall cells, so they are counted and reported instead of hidden)."""
    x = frame.position
    return int(np.sum(np.any((x < 0) | (x > np.array(box.hi)), axis=1)))


def velocity_profile_sums(frame, box, height, dz, ny):
    """Per width bin (ny bins across y), for the particles whose centres are in
    the slab |z - height| < dz/2: (sum of weights, sum of weight * v_z)."""
    z = frame.position[:, 2]
    sel = np.abs(z - height) < 0.5 * dz
    j = np.clip((frame.position[sel, 1] / box.hi[1] * ny).astype(int), 0, ny - 1)
    count = np.bincount(j, weights=frame.weight[sel], minlength=ny)
    vz = np.bincount(j, weights=frame.weight[sel] * frame.velocity[sel, 2], minlength=ny)
    return count, vz
