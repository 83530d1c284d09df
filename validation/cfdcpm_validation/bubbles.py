"""Bubbles of a depth-averaged porosity map, and bubble-size correlations.

The paper's protocol (docs/validation.md, "Bubbles"): a cell with gas fraction
above 0.8 belongs to a bubble; bubbles are 4-connected regions of such cells
in the (width, height) plane; the diameter of a bubble is that of the circle
of the same area. Regions that reach the top row of the map are the freeboard
(or a bubble erupting into it) and are not bubbles.
"""
from collections import deque
from dataclasses import dataclass

import numpy as np

BUBBLE_THRESHOLD = 0.8   # eps_f above which a cell is gas (the paper's value)
G = 9.81


@dataclass
class Bubble:
    diameter: float   # area-equivalent [m]
    height: float     # centroid above the distributor [m]
    width_pos: float  # centroid across the width [m]
    cells: int


def label_regions(mask):
    """4-connected regions of a 2D boolean array: (labels, count); 0 = none."""
    ny, nz = mask.shape
    labels = np.zeros(mask.shape, int)
    count = 0
    for j0 in range(ny):
        for k0 in range(nz):
            if not mask[j0, k0] or labels[j0, k0]:
                continue
            count += 1
            labels[j0, k0] = count
            todo = deque([(j0, k0)])
            while todo:
                j, k = todo.popleft()
                for jj, kk in ((j + 1, k), (j - 1, k), (j, k + 1), (j, k - 1)):
                    if 0 <= jj < ny and 0 <= kk < nz and mask[jj, kk] and not labels[jj, kk]:
                        labels[jj, kk] = count
                        todo.append((jj, kk))
    return labels, count


def find_bubbles(voidage_map, dy, dz, threshold=BUBBLE_THRESHOLD):
    """Bubbles of a (ny, nz) porosity map with cells dy x dz [m]."""
    labels, count = label_regions(voidage_map > threshold)
    out = []
    for lab in range(1, count + 1):
        j, k = np.nonzero(labels == lab)
        if (k == voidage_map.shape[1] - 1).any():
            continue   # connected to the top: freeboard
        area = len(j) * dy * dz
        out.append(Bubble(float(np.sqrt(4.0 * area / np.pi)), float((k.mean() + 0.5) * dz),
                          float((j.mean() + 0.5) * dy), len(j)))
    return out


def darton_diameter(height, excess_velocity, orifice_area=0.0):
    """Darton, LaNauze, Davidson & Harrison (1977), Trans. IChemE 55, 274:
    D_b = 0.54 (U - U_mf)^0.4 (h + 4 sqrt(A_0))^0.8 g^-0.2, SI units; A_0 is
    the distributor area per orifice, effectively 0 for a porous plate."""
    return 0.54 * excess_velocity ** 0.4 * (np.asarray(height, float) + 4.0 * np.sqrt(orifice_area)) ** 0.8 / G ** 0.2


def werther_diameter(height, excess_velocity):
    """Werther's correlation as given in Kunii & Levenspiel, Fluidization
    Engineering (1991), eq. 6.6 (Werther 1978):
    d_b [cm] = 0.853 [1 + 0.272 (U - U_mf) [cm/s]]^(1/3) (1 + 0.0684 h [cm])^1.21.
    Returned in m, for h and U - U_mf in SI units."""
    u_cm = 100.0 * excess_velocity
    h_cm = 100.0 * np.asarray(height, float)
    return 0.01 * 0.853 * (1.0 + 0.272 * u_cm) ** (1.0 / 3.0) * (1.0 + 0.0684 * h_cm) ** 1.21
