"""compare.equivalence (validate.py equivalence): two runs of the same model
agree when their metrics differ by less than the combined error bars, and a
shift beyond them is flagged."""
import copy
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
from cfdcpm_validation import compare  # noqa: E402


def metrics():
    scalar = lambda v, e, unit="m": {"value": v, "error": e, "unit": unit, "method": "test"}   # noqa: E731
    profile = {"z": [0.01, 0.02, 0.03], "value": [0.6, 0.5, 0.1], "error": [0.01, 0.01, 0.01]}
    return {"scalars": {"bed_height_mean": scalar(0.18, 0.003), "pressure_drop_mean": scalar(2100.0, 20.0, "Pa"),
                        "eps_s_max": scalar(0.66, float("nan"), "-"),
                        "cpu_per_simulated_s": scalar(80.0, 1.0, "s")},
            "profiles": {"eps_s_z": profile}, "provenance": {"commit": "x"}}


class Equivalence(unittest.TestCase):
    def rows(self, new, old):
        return {r["key"]: r for r in compare.equivalence(new, old)}

    def test_identical_runs_agree(self):
        rows = self.rows(metrics(), metrics())
        self.assertTrue(rows["bed_height_mean"]["ok"])
        self.assertEqual(rows["bed_height_mean"]["ratio"], 0.0)
        self.assertTrue(rows["eps_s_z (RMS)"]["ok"])

    def test_a_shift_within_two_combined_error_bars_agrees_and_one_beyond_does_not(self):
        combined = (2 * 0.003 ** 2) ** 0.5
        for shift, ok in ((1.9 * combined, True), (2.1 * combined, False)):
            new = metrics()
            new["scalars"]["bed_height_mean"]["value"] += shift
            row = self.rows(new, metrics())["bed_height_mean"]
            self.assertAlmostEqual(row["ratio"], shift / combined)
            self.assertEqual(row["ok"], ok)

    def test_a_profile_shifted_by_three_error_bars_is_flagged(self):
        new = copy.deepcopy(metrics())
        new["profiles"]["eps_s_z"]["value"] = [v + 0.03 * 2 ** 0.5 for v in new["profiles"]["eps_s_z"]["value"]]
        row = self.rows(new, metrics())["eps_s_z (RMS)"]
        self.assertAlmostEqual(row["ratio"], 3.0)
        self.assertFalse(row["ok"])

    def test_costs_are_left_out_and_metrics_without_error_bars_are_not_judged(self):
        rows = self.rows(metrics(), metrics())
        self.assertNotIn("cpu_per_simulated_s", rows)
        self.assertIsNone(rows["eps_s_max"]["ok"])


if __name__ == "__main__":
    unittest.main()
