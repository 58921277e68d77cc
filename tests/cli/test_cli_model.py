#!/usr/bin/env python3
"""`porebed model` and `porebed closure --model` (docs/runtime.md): the built-in paper-A against
the paper's Eqs. 11, 19, 20, the OpenFOAM zones, the range policy and the refusals."""
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import unittest

POREBED = sys.argv.pop(1) if len(sys.argv) > 1 else "porebed"
D = 6.072e-3


def run(*args):
    return subprocess.run([POREBED, *args], capture_output=True, text=True)


def porosity_eq11(s):
    return 0.4124 - 0.0005 * s - 0.0013 * s * s


def s0_eq19(s):
    return 1001 - 9.6 * math.exp(2 * s)


def tau_eq20(s):
    return 1.208 + 0.006 * math.exp(1.54 * s)


class ModelCommand(unittest.TestCase):
    def test_info_lists_the_functions(self):
        r = run("model", "paper-A", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        out = json.loads(r.stdout)
        self.assertEqual(out["name"], "paper-A")
        self.assertEqual(out["origin"], "builtin:paper-A")
        self.assertEqual(out["setup"]["d_mean"], D)
        self.assertEqual(out["quantities"]["tau"]["model"], "M4")
        self.assertEqual(len(out["quantities"]), 17)
        r = run("model", "paper-A")
        self.assertIn("S0_carman", r.stdout)
        self.assertIn("sigma in [0.0001, 1.15] mm", r.stdout)

    def test_values_are_the_equations_at_any_d_mean(self):
        for s_mm in [0.1, 0.6, 1.15]:
            for d in [D, 2e-3]:
                sigma = s_mm * 1e-3 * d / D  # the same sigma/d_e
                r = run("model", "paper-A", "--sigma", repr(sigma), "--d-mean", repr(d), "--json")
                self.assertEqual(r.returncode, 0, r.stderr)
                v = json.loads(r.stdout)["values"]
                self.assertAlmostEqual(v["porosity"]["value"] / porosity_eq11(s_mm), 1, places=12)
                self.assertAlmostEqual(v["tau"]["value"] / tau_eq20(s_mm), 1, places=12)
                # S0 ~ 1/d_e (geometric similarity)
                self.assertAlmostEqual(v["S0_carman"]["value"] * d / D / s0_eq19(s_mm), 1, places=12)
                self.assertIsNone(v["tau"]["sd"])  # the paper publishes no uncertainty

    def test_out_of_range_is_refused_unless_extrapolating(self):
        r = run("model", "paper-A", "--sigma", "1.5mm")
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("outside the fitted range", r.stderr)
        r = run("model", "paper-A", "--sigma", "1.5mm", "--extrapolate", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(json.loads(r.stdout)["values"]["porosity"]["extrapolated"])

    def test_missing_and_broken_files(self):
        r = run("model", "/nonexistent/model.json")
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("cannot open", r.stderr)
        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
            f.write('{"format": "porebed-phi-model", "format_version": 1')
        try:
            r = run("model", f.name)
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("not valid JSON", r.stderr)
        finally:
            os.remove(f.name)


class ClosureWithModel(unittest.TestCase):
    def test_ergun_from_paper_a(self):
        r = run("closure", "--model", "paper-A", "--sigma", "0.6mm", "--law", "ergun", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        out = json.loads(r.stdout)
        phi, d32 = porosity_eq11(0.6), 6 / s0_eq19(0.6)
        A = 150 * (1 - phi) ** 2 / (phi ** 3 * d32 ** 2)
        B = 1.75 * (1 - phi) / (phi ** 3 * d32)
        self.assertAlmostEqual(out["A"] / A, 1, places=12)
        self.assertAlmostEqual(out["f"] / (2 * B), 1, places=12)
        self.assertEqual(out["model"], "paper-A")
        self.assertEqual(out["d_mean"], D)
        self.assertFalse(out["extrapolated"])
        r = run("closure", "--model", "paper-A", "--sigma", "0.6mm", "--law", "kozeny-carman-paper", "--json")
        self.assertAlmostEqual(json.loads(r.stdout)["tau"], tau_eq20(0.6), places=12)
        # The closure says which tau it took: the model's whole-bed mean of its PTM rule set (the
        # paper's PathFinder program for paper-A).
        source = json.loads(r.stdout)["tau_source"]
        self.assertTrue(source.startswith("the model's tau(sigma): the PTM whole-bed mean tau of rule set PathFinder"), source)
        self.assertTrue(out["tau_source"].startswith("none"), out["tau_source"])

    def test_zones_write_an_openfoam_dictionary(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "porosityProperties")
            r = run("closure", "--model", "paper-A", "--zones", "upstream:0.2mm,downstream:1.0mm", "--openfoam",
                    "--out", path)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(path) as f:
                text = f.read()
            self.assertIn("FoamFile", text)
            self.assertIn("object      porosityProperties;", text)
            self.assertEqual(len(re.findall(r"type\s+DarcyForchheimer;", text)), 2)
            self.assertTrue(re.search(r"^upstream\s*\{.*?cellZone\s+upstream;", text, re.S | re.M))
            self.assertTrue(re.search(r"^downstream\s*\{.*?cellZone\s+downstream;", text, re.S | re.M))
            self.assertEqual(text.count("{"), text.count("}"))
            self.assertEqual(os.listdir(tmp), ["porosityProperties"])  # atomic: no temporary left
        r = run("closure", "--model", "paper-A", "--zones", "a:0.2mm,b:1.0mm", "--json")
        zones = json.loads(r.stdout)["zones"]
        self.assertEqual([z["zone"] for z in zones], ["a", "b"])
        self.assertAlmostEqual(zones[1]["porosity"], porosity_eq11(1.0), places=12)

    def test_refusals_say_why(self):
        cases = [
            (["--model", "paper-A", "--sigma", "0.6mm", "--porosity", "0.4"], "excludes"),
            (["--model", "paper-A"], "--model needs --sigma"),
            (["--model", "paper-A", "--sigma", "0.6mm", "--zones", "a:0.1mm"], "not both"),
            (["--model", "paper-A", "--zones", "a0.1mm"], "is not name:sigma"),
            (["--model", "paper-A", "--sigma", "0.6mm", "--law", "network-ergun"], "no function for K"),
            (["--model", "paper-B", "--sigma", "0.6mm"], "no function for porosity"),
            (["--law", "network-ergun", "--diameter", "6mm"], "give --model"),
            (["--model", "paper-A", "--sigma", "2mm"], "--extrapolate"),
            (["--model", "paper-A", "--sigma", "0.6mm", "--out", "x"], "give --openfoam"),
            (["--model", "paper-A", "--zones", "bad name:0.1mm", "--openfoam"], "not a valid OpenFOAM name"),
        ]
        for args, needle in cases:
            r = run("closure", *args)
            self.assertNotEqual(r.returncode, 0, args)
            self.assertIn(needle, r.stderr, args)


if __name__ == "__main__":
    unittest.main()
