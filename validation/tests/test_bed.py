"""Solids fraction, bed height, velocity profiles and bubbles on synthetic beds
whose answers are known."""
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
from cfdcpm_validation import bed, bubbles  # noqa: E402
from cfdcpm_validation.readers import Frame  # noqa: E402

BOX = bed.Box((0.015, 0.15, 0.45))
R = 0.00125


def uniform_bed(n, top, rng, box=BOX, radius=R, hole=None):
    """n particle centres uniform in the box up to `top`, clear of the walls;
    hole = (y, z, radius): no centres within that distance (a cylinder through
    the depth)."""
    lo = np.array([radius, radius, radius])
    hi = np.array([box.hi[0] - radius, box.hi[1] - radius, top])
    x = lo + (hi - lo) * rng.random((n, 3))
    if hole is not None:
        y0, z0, rh = hole
        x = x[np.hypot(x[:, 1] - y0, x[:, 2] - z0) > rh]
    m = len(x)
    return Frame(0.0, x, np.zeros((m, 3)), np.full(m, radius), np.ones(m))


class CellSolidsFraction(unittest.TestCase):
    def test_mapping_conserves_the_particle_volume(self):
        f = uniform_bed(20000, 0.3, np.random.default_rng(1))
        eps = bed.cell_solids_fraction(f, BOX, (3, 15, 45))
        vcell = np.prod(np.array(BOX.hi) / (3, 15, 45))
        self.assertAlmostEqual(eps.sum() * vcell / bed.particle_volume(f).sum(), 1.0, places=12)

    def test_uniform_bed_gives_its_solids_fraction_in_the_interior(self):
        rng = np.random.default_rng(2)
        top = 0.2
        n = 40000
        f = uniform_bed(n, top, rng)
        eps = bed.cell_solids_fraction(f, BOX, (3, 15, 45))
        # centres fill [R, W-R] x [R, D-R] x [R, top]; the wall folding keeps
        # the near-wall cells at the bed's value too
        expected = n * (4 / 3) * np.pi * R ** 3 / (BOX.hi[0] * BOX.hi[1] * top)
        interior = eps[:, :, 3:16]   # z = 3-16 cm
        self.assertAlmostEqual(interior.mean() / expected, 1.0, delta=0.03)
        self.assertLess(eps[:, :, 25:].max(), 1e-12)   # nothing above the bed


class SlabsAndBedHeight(unittest.TestCase):
    def test_slab_profile_is_exact_volume(self):
        # one sphere straddling a slab plane: each half in its slab
        f = Frame(0.0, np.array([[0.0075, 0.075, 0.005]]), np.zeros((1, 3)), np.array([R]), np.ones(1))
        prof, z = bed.slab_solids_fraction(f, BOX, 0.005)
        v = (4 / 3) * np.pi * R ** 3 / (BOX.hi[0] * BOX.hi[1] * 0.005)
        self.assertAlmostEqual(prof[0] / v, 0.5, places=12)
        self.assertAlmostEqual(prof[1] / v, 0.5, places=12)
        self.assertAlmostEqual(prof.sum() / v, 1.0, places=12)

    def test_bed_of_known_height_and_solids_fraction(self):
        rng = np.random.default_rng(3)
        for top in (0.15, 0.2134):
            n = int(0.5 * BOX.hi[0] * BOX.hi[1] * top / ((4 / 3) * np.pi * R ** 3))   # eps_s ~ 0.5
            f = uniform_bed(n, top, rng)
            prof, z = bed.slab_solids_fraction(f, BOX, 0.005)
            # the profile falls from eps_s to 0 between top - R and top + R, steepest at top
            self.assertAlmostEqual(bed.bed_height(prof, z), top, delta=0.0015)
            interior = prof[(z > 0.02) & (z < top - 0.02)]
            expected = n * (4 / 3) * np.pi * R ** 3 / (BOX.hi[0] * BOX.hi[1] * (top - R))
            self.assertAlmostEqual(interior.mean() / expected, 1.0, delta=0.02)


    def test_dense_bottom_layer_and_a_bubble_do_not_move_the_surface(self):
        # a bubbling bed's surface spreads the drop from 0.5 to 0 over 3 cm
        # (centred at 20 cm); a layer of 0.85 on the distributor over one of
        # 0.35 (CPM's pile-up) and a void of 0.15 at 8-11 cm are steeper
        z = (np.arange(90) + 0.5) * 0.005
        prof = 0.5 * np.clip((0.215 - z) / 0.03, 0.0, 1.0)
        prof[z < 0.005] = 0.85
        prof[(z > 0.005) & (z < 0.02)] = 0.35
        prof[(z > 0.08) & (z < 0.11)] = 0.15
        self.assertAlmostEqual(bed.bed_height(prof, z), 0.2, delta=0.003)

    def test_particles_outside_the_box_are_counted(self):
        f = Frame(0.0, np.array([[0.0075, 0.075, 0.1], [0.02, 0.2, 0.5], [-0.001, 0.1, 0.1]]), np.zeros((3, 3)),
                  np.full(3, R), np.ones(3))
        self.assertEqual(bed.outside_box(f, BOX), 2)


class VelocityProfile(unittest.TestCase):
    def test_known_profile_across_the_width(self):
        # v_z = V0 cos(2 pi y / W): up in the centre, down at the walls (|V0| = 0.3 m/s)
        rng = np.random.default_rng(4)
        n = 200000
        x = np.column_stack([rng.random(n) * BOX.hi[0], rng.random(n) * BOX.hi[1], 0.05 + 0.02 * rng.random(n)])
        W, V0 = BOX.hi[1], -0.3
        v = np.zeros((n, 3))
        v[:, 2] = V0 * np.cos(2 * np.pi * x[:, 1] / W)
        f = Frame(0.0, x, v, np.full(n, R), np.ones(n))
        count, vz = bed.velocity_profile_sums(f, BOX, 0.06, 0.01, 15)
        got = vz / count
        edges = np.linspace(0, W, 16)
        # the bin average of the cosine
        k = 2 * np.pi / W
        expected = V0 * (np.sin(k * edges[1:]) - np.sin(k * edges[:-1])) / (k * np.diff(edges))
        np.testing.assert_allclose(got, expected, atol=0.01)
        self.assertTrue(np.all(np.abs(x[:, 2][np.abs(x[:, 2] - 0.06) < 0.005] - 0.06) < 0.005))


class Bubbles(unittest.TestCase):
    def test_a_disk_in_a_porosity_map(self):
        ny, nz, h = 30, 90, 0.005
        y = (np.arange(ny) + 0.5) * h
        z = (np.arange(nz) + 0.5) * h
        Y, Z = np.meshgrid(y, z, indexing="ij")
        voidage = np.full((ny, nz), 0.45)
        voidage[Z > 0.3] = 1.0                                 # the freeboard: not a bubble
        voidage[np.hypot(Y - 0.075, Z - 0.12) < 0.03] = 0.95   # a bubble of 6 cm
        found = bubbles.find_bubbles(voidage, h, h)
        self.assertEqual(len(found), 1)
        self.assertAlmostEqual(found[0].diameter, 0.06, delta=0.003)
        self.assertAlmostEqual(found[0].height, 0.12, delta=0.001)
        self.assertAlmostEqual(found[0].width_pos, 0.075, delta=0.001)

    def test_regions_are_four_connected(self):
        m = np.zeros((4, 4), bool)
        m[0, 0] = m[1, 1] = True        # diagonal neighbours: two regions
        m[3, 2] = m[3, 3] = True        # side neighbours: one
        _, count = bubbles.label_regions(m)
        self.assertEqual(count, 3)

    def test_a_void_in_a_particle_bed(self):
        # the whole chain: particles -> cells -> depth average -> bubbles
        rng = np.random.default_rng(5)
        f = uniform_bed(60000, 0.3, rng, hole=(0.075, 0.15, 0.03 + R))
        eps = bed.cell_solids_fraction(f, BOX, (3, 15, 45)).mean(axis=0)
        found = bubbles.find_bubbles(1 - eps, 0.01, 0.01)
        self.assertEqual(len(found), 1)
        # the cells above eps_f 0.8 cover most of the hole (the 1 cm cells blur its edge)
        self.assertAlmostEqual(found[0].diameter, 0.06, delta=0.009)
        self.assertAlmostEqual(found[0].height, 0.15, delta=0.005)

    def test_correlations_at_known_points(self):
        # Werther, h = 0 and 10 cm, U - U_mf = 62.5 cm/s: 0.853 * 18^(1/3) cm, times 1.684^1.21
        self.assertAlmostEqual(bubbles.werther_diameter(0.0, 0.625), 0.02236, delta=2e-5)
        self.assertAlmostEqual(bubbles.werther_diameter(0.10, 0.625), 0.02236 * 1.684 ** 1.21, delta=3e-5)
        # Darton, porous plate, h = 0.2 m, U - U_mf = 0.625 m/s: 0.54 * 0.8286 * 0.2759 / 1.5788
        self.assertAlmostEqual(bubbles.darton_diameter(0.2, 0.625), 0.07821, delta=2e-5)
        self.assertEqual(bubbles.darton_diameter(0.0, 0.625), 0.0)


class CountDispersion(unittest.TestCase):
    """Random places give a dispersion index of 1, a lattice 0."""

    def test_random_places_give_one_and_a_lattice_zero(self):
        rng = np.random.default_rng(3)
        frames = [uniform_bed(36000, 0.2, rng) for _ in range(4)]   # ~40 per cell below 0.2 m
        cells, mean, index = bed.count_dispersion(frames, BOX, (3, 15, 45))
        self.assertGreater(cells, 1000)
        self.assertAlmostEqual(mean, 36000 / (3 * 15 * 20), delta=3.0)
        self.assertAlmostEqual(index, 1.0, delta=0.1)
        # 2 x 3 x 3 centres per 5 x 10 x 10 mm cell, off the cell faces: every count is 18
        g = np.stack(np.meshgrid((np.arange(6) + 0.5) * 0.0025, (np.arange(45) + 0.5) * 0.01 / 3,
                                 (np.arange(60) + 0.5) * 0.01 / 3, indexing="ij"), axis=-1).reshape(-1, 3)
        lattice = Frame(0.0, g, np.zeros_like(g), np.full(len(g), R), np.ones(len(g)))
        cells, mean, index = bed.count_dispersion([lattice], BOX, (3, 15, 45), dense_count=17.0)   # not the top layer
        self.assertGreater(cells, 100)
        self.assertEqual(mean, 18.0)
        self.assertEqual(index, 0.0)


if __name__ == "__main__":
    unittest.main()
