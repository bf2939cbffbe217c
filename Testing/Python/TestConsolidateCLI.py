"""End-to-end test of the `consolidate` tool: scan -> evaluate -> JSON parsed and checked.

Run by ctest as: python3 TestConsolidateCLI.py <path-to-consolidate> <scratch-dir>
Uses only the standard library, so any Python 3 runs it.
"""
import json
import math
import os
import subprocess
import sys
import unittest

TOOL = sys.argv.pop(1)
SCRATCH = sys.argv.pop(1)


def run(*args):
    return subprocess.run([TOOL, *args], capture_output=True, text=True, timeout=600)


class ConsolidateCLI(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        os.makedirs(SCRATCH, exist_ok=True)
        cls.scan = os.path.join(SCRATCH, "sphere-scan.ply")
        cls.noise = 0.002
        r = run("scan", "sphere", "-o", cls.scan, "--points", "40000", "--noise", str(cls.noise),
                "--outliers", "0.01", "--seed", "7", "--quiet",
                "--json", os.path.join(SCRATCH, "scan.json"))
        assert r.returncode == 0, r.stderr
        with open(os.path.join(SCRATCH, "scan.json")) as f:
            cls.scan_figures = json.load(f)

    def test_scan_counts(self):
        s = self.scan_figures
        self.assertAlmostEqual(s["surface_points"], 40000, delta=0.05 * 40000)
        self.assertEqual(s["outliers"], round(0.01 * s["surface_points"]))
        self.assertEqual(s["points"], s["surface_points"] + s["outliers"] + s["near_outliers"])

    def test_evaluate_json(self):
        out = os.path.join(SCRATCH, "eval.json")
        r = run("evaluate", self.scan, "--reference", "sphere", "--input", self.scan,
                "--json", out, "--quiet", "--samples", "50000")
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(out) as f:
            e = json.load(f)
        self.assertEqual(set(e), {"points", "accuracy", "outlier_residue", "completeness",
                                  "hole_fill", "uniformity", "chamfer", "border_growth",
                                  "pieces", "reference_pieces"})
        self.assertEqual(set(e["accuracy"]), {"mean", "median", "p95", "max"})
        self.assertEqual(set(e["completeness"]), {"0.005", "0.01", "0.02"})
        self.assertEqual(set(e["uniformity"]), {"nn_cv", "p95_over_median"})
        self.assertEqual(e["points"], self.scan_figures["points"])
        # Gaussian depth noise of sigma along the ray: the median distance to the sphere is about
        # 0.674 sigma (a bit less off the view axis); 1 % uniform outliers barely move a median.
        self.assertGreater(e["accuracy"]["median"], 0.4 * self.noise)
        self.assertLess(e["accuracy"]["median"], 0.8 * self.noise)
        # Outliers uniform in the box: most of them are farther than 1 % from the sphere.
        self.assertGreater(e["outlier_residue"], 0.005)
        self.assertLess(e["outlier_residue"], 0.0105)
        # Two views miss the equator band, so completeness is well below 1 but above a half.
        self.assertGreater(e["completeness"]["0.02"], 0.5)
        self.assertLess(e["completeness"]["0.005"], 0.99)
        # The raw scan evaluated against itself fills none of its own holes.
        self.assertTrue(e["hole_fill"] is None or e["hole_fill"] < 0.01)

    def test_convert_round_trip(self):
        xyz = os.path.join(SCRATCH, "sphere-scan.xyz")
        r = run("convert", self.scan, "-o", xyz, "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(xyz) as f:
            lines = [l for l in f if l.strip() and not l.startswith("#")]
        self.assertEqual(len(lines), self.scan_figures["points"])

    def test_wlop_then_outliers(self):
        particles = os.path.join(SCRATCH, "particles.ply")
        r = run("wlop", self.scan, "-o", particles, "--iterations", "5", "--quiet",
                "--json", os.path.join(SCRATCH, "wlop.json"))
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(SCRATCH, "wlop.json")) as f:
            w = json.load(f)
        self.assertEqual(w["points_in"], self.scan_figures["points"])
        self.assertEqual(w["particles"], round(0.05 * w["points_in"]))
        self.assertLessEqual(w["iterations"], 5)
        self.assertAlmostEqual(w["support_radius"], 2 * w["average_spacing"], places=9)
        cleaned = os.path.join(SCRATCH, "cleaned.ply")
        r = run("outliers", particles, "-o", cleaned, "--quiet",
                "--json", os.path.join(SCRATCH, "outliers.json"))
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(SCRATCH, "outliers.json")) as f:
            o = json.load(f)
        self.assertEqual(o["points_in"], w["particles"])
        self.assertEqual(o["points_out"] + o["removed"], o["points_in"])
        self.assertGreater(o["removed"], 0)  # the scan holds 1 % uniform outliers

    def test_bad_usage_exit_2(self):
        self.assertEqual(run("scan").returncode, 2)
        self.assertEqual(run("scan", "sphere", "-o", "x.ply", "--views", "zero").returncode, 2)
        self.assertEqual(run("scan", "sphere", "-o", "x.ply", "--bogus", "1").returncode, 2)
        self.assertEqual(run("nosuchcommand").returncode, 2)
        self.assertEqual(run("evaluate", self.scan).returncode, 2)  # no --reference

    def test_bad_input_exit_1(self):
        missing = run("evaluate", os.path.join(SCRATCH, "missing.ply"), "--reference", "sphere")
        self.assertEqual(missing.returncode, 1)
        self.assertIn("missing.ply", missing.stderr)
        bad = os.path.join(SCRATCH, "two-numbers.xyz")
        with open(bad, "w") as f:
            f.write("0 0 0\n1 2\n")
        r = run("convert", bad, "-o", os.path.join(SCRATCH, "never.ply"))
        self.assertEqual(r.returncode, 1)
        self.assertIn("two-numbers.xyz", r.stderr)
        self.assertIn("line 2", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(SCRATCH, "never.ply")))
        self.assertEqual(run("scan", "nosuchshape", "-o", "x.ply").returncode, 1)
        # An output folder that cannot be created is bad input, not a crash.
        blocker = os.path.join(SCRATCH, "a-file")
        with open(blocker, "w") as f:
            f.write("x")
        r = run("demo", "--out", os.path.join(blocker, "sub"), "--points", "1000", "--quiet")
        self.assertEqual(r.returncode, 1, r.stderr)

    def test_help(self):
        for cmd in ("scan", "evaluate", "convert", "outliers", "wlop", "demo"):
            r = run(cmd, "--help")
            self.assertEqual(r.returncode, 0)
            self.assertIn("usage: consolidate " + cmd, r.stdout)


if __name__ == "__main__":
    unittest.main(verbosity=2)
