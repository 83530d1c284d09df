"""Error bars and frequencies on signals whose answers are known."""
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
from cfdcpm_validation import statistics  # noqa: E402


def ar1(phi, n, rng, mean=0.0):
    """x_k = phi x_{k-1} + noise, unit stationary variance."""
    e = rng.standard_normal(n) * np.sqrt(1 - phi ** 2)
    x = np.empty(n)
    x[0] = rng.standard_normal()
    for k in range(1, n):
        x[k] = phi * x[k - 1] + e[k]
    return x + mean


class AutocorrelationTime(unittest.TestCase):
    def test_white_noise_has_tau_one_half(self):
        x = np.random.default_rng(1).standard_normal(100000)
        self.assertAlmostEqual(statistics.integrated_autocorrelation_time(x), 0.5, delta=0.03)

    def test_ar1_tau_is_the_analytic_one(self):
        # rho(k) = phi^k: tau_int = 1/2 + phi/(1-phi) = (1+phi)/(2(1-phi))
        phi = 0.8
        x = ar1(phi, 200000, np.random.default_rng(2))
        exact = (1 + phi) / (2 * (1 - phi))
        self.assertAlmostEqual(statistics.integrated_autocorrelation_time(x), exact, delta=0.1 * exact)

    def test_error_of_the_mean_covers_the_scatter_of_means(self):
        # 200 independent AR(1) series: the reported error must match the
        # observed scatter of their means (within 15 %), and white-noise
        # error bars would be 3x too small here.
        rng = np.random.default_rng(3)
        phi, n = 0.8, 4000
        means, errors = [], []
        for _ in range(200):
            m, e, _ = statistics.mean_with_error(ar1(phi, n, rng, mean=5.0))
            means.append(m)
            errors.append(e)
        scatter = np.std(means, ddof=1)
        exact = np.sqrt((1 + phi) / (1 - phi) / n)
        self.assertAlmostEqual(np.mean(means), 5.0, delta=3 * exact / np.sqrt(200))
        self.assertAlmostEqual(np.mean(errors), exact, delta=0.15 * exact)
        self.assertAlmostEqual(scatter, exact, delta=0.15 * exact)


class Blocks(unittest.TestCase):
    def test_block_estimate_of_the_mean_of_white_noise(self):
        x = np.random.default_rng(4).standard_normal(60000) + 2.0
        mean, err, values = statistics.block_estimate(lambda s: x[s].mean(), len(x), 6)
        self.assertEqual(len(values), 6)
        self.assertAlmostEqual(float(mean), 2.0, delta=4 * 1 / np.sqrt(60000))
        # std of 6 block means estimates 1/sqrt(10000); its error/sqrt(6) the mean's
        self.assertAlmostEqual(float(err), 1 / np.sqrt(60000), delta=0.6 / np.sqrt(60000))

    def test_profile_blocks_are_elementwise(self):
        x = np.tile(np.arange(3.0), (12, 1))   # constant profile 0, 1, 2
        mean, err, _ = statistics.block_estimate(lambda s: x[s].mean(axis=0), 12, 4)
        np.testing.assert_allclose(mean, [0, 1, 2])
        np.testing.assert_allclose(err, 0, atol=1e-15)

    def test_a_single_block_has_no_error(self):
        _, err, _ = statistics.block_estimate(lambda s: 1.0, 10, 1)
        self.assertTrue(np.isnan(err))


class Frequency(unittest.TestCase):
    def test_sine_in_noise(self):
        dt = 0.01
        t = np.arange(0, 30, dt)
        x = 2230 + 300 * np.sin(2 * np.pi * 1.7 * t) + 100 * np.random.default_rng(5).standard_normal(len(t))
        self.assertAlmostEqual(statistics.dominant_frequency(x, dt), 1.7, delta=0.02)

    def test_below_fmin_is_ignored(self):
        dt = 0.05
        t = np.arange(0, 40, dt)
        x = 5 * np.sin(2 * np.pi * 0.05 * t) + np.sin(2 * np.pi * 2.5 * t)   # a slow drift and the signal
        self.assertAlmostEqual(statistics.dominant_frequency(x, dt, fmin=0.2), 2.5, delta=0.03)


if __name__ == "__main__":
    unittest.main()
