#!/usr/bin/env python3
"""`porebed fit` and `porebed closure`: the docs/method.md#command-line contract."""
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

POREBED = sys.argv.pop(1) if len(sys.argv) > 1 else "porebed"


def run(*args):
    return subprocess.run([POREBED, *args], capture_output=True, text=True)


class FitCommand(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rows = json.loads(run("direct", "--json").stdout)["rows"]
        cls.dir = tempfile.TemporaryDirectory()
        cls.csv = os.path.join(cls.dir.name, "direct.csv")
        with open(cls.csv, "w") as f:
            f.write("# direct properties of the paper's beds\nsigma_mm,S0_carman,lc\n")
            for r in rows:
                f.write(f"{r['sigma'] * 1e3!r},{r['S0_carman']!r},{r['lc']!r}\n")

    def test_named_family_reproduces_table3(self):
        r = run("fit", self.csv, "--x", "sigma_mm", "--y", "S0_carman", "--family", "M4", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        out = json.loads(r.stdout)
        self.assertEqual(out["best"], "M4")
        (m4,) = out["models"]
        for key in ["model", "params", "stderr", "rss", "aic", "aicc", "weight", "whiteness_zeta", "white"]:
            self.assertIn(key, m4)
        p = m4["params"]  # Table 3: 1002.89 - 12.962 exp(1.58 sigma)
        self.assertLess(abs(p[0] / 1002.89 - 1), 5e-4)
        self.assertLess(abs(p[1] / -12.962 - 1), 5e-3)
        self.assertLess(abs(p[2] / 1.58 - 1), 1e-2)

    def test_all_models_and_table(self):
        out = json.loads(run("fit", self.csv, "--x", "sigma_mm", "--y", "lc", "--json").stdout)
        self.assertEqual(len(out["models"]), 6)
        self.assertEqual(out["best"], "M3")
        r = run("fit", self.csv, "--x", "sigma_mm", "--y", "lc")
        self.assertIn("selected by AIC: M3", r.stdout)

    def test_bad_files_name_the_line(self):
        bad = os.path.join(self.dir.name, "bad.csv")
        with open(bad, "w") as f:
            f.write("x,y\n1,2\n2,oops\n")
        r = run("fit", bad, "--x", "x", "--y", "y")
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("bad.csv:3", r.stderr)
        r = run("fit", self.csv, "--x", "sigma_mm", "--y", "nope")
        self.assertIn("no column 'nope'", r.stderr)
        r = run("fit", self.csv, "--x", "sigma_mm", "--y", "lc", "--family", "M9")
        self.assertNotEqual(r.returncode, 0)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1)


class ClosureCommand(unittest.TestCase):
    def test_ergun_json(self):
        r = run("closure", "--law", "ergun", "--porosity", "0.413", "--diameter", "6.072mm", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        out = json.loads(r.stdout)
        for key in ["A", "B", "K", "d", "f"]:
            self.assertIn(key, out)
        self.assertLess(abs(out["d"] / 1.99e7 - 1), 5e-3)   # issue 5: d ~ 1.99e7 1/m^2
        self.assertLess(abs(out["f"] / 4.80e3 - 1), 5e-3)   # f ~ 4.80e3 1/m
        self.assertAlmostEqual(out["K"] * out["A"], 1.0, places=12)

    def test_openfoam_entry(self):
        r = run("closure", "--diameter", "6.072mm", "--openfoam", "--zone", "bed", "--cell-zone", "packing")
        self.assertEqual(r.returncode, 0, r.stderr)
        text = r.stdout
        self.assertRegex(text, r"type\s+DarcyForchheimer;")
        self.assertRegex(text, r"cellZone\s+packing;")
        self.assertEqual(text.count("{"), text.count("}"))
        d = re.search(r"\bd\s+\(([^)]*)\);", text).group(1).split()
        f = re.search(r"\bf\s+\(([^)]*)\);", text).group(1).split()
        self.assertEqual(len(set(d)), 1)
        self.assertLess(abs(float(f[0]) / 4.80e3 - 1), 5e-3)

    def test_distribution_and_paper_form(self):
        out = json.loads(run("closure", "--law", "kozeny-carman-paper", "--d-mean", "6.072mm",
                             "--sigma", "0.6mm", "--json").stdout)
        self.assertGreater(out["d32"], 6.072e-3)
        self.assertAlmostEqual(out["tau"], 1.208 + 0.006 * 2.718281828459045 ** (1.54 * 0.6), places=12)
        self.assertIn("Eq. 20", out["tau_source"])  # every closure says which tau it used
        given = json.loads(run("closure", "--law", "kozeny-carman-paper", "--diameter", "6mm", "--tau", "1.3",
                               "--json").stdout)
        self.assertEqual(given["tau_source"], "--tau 1.3 (given)")
        ergun = json.loads(run("closure", "--diameter", "6mm", "--json").stdout)
        self.assertTrue(ergun["tau_source"].startswith("none"), ergun["tau_source"])
        self.assertIn("tau: none", run("closure", "--diameter", "6mm").stdout)

    def test_bad_input(self):
        for args, word in [(["--porosity", "1.5", "--diameter", "6mm"], "porosity"),
                           (["--diameter", "-6mm"], "d"), (["--sigma", "1mm"], "--d-mean"),
                           (["--diameter", "6mm", "--mu", "0"], "mu"),
                           (["--diameter", "6mm", "--openfoam", "--zone", "a;b"], "zone_name")]:
            r = run("closure", *args)
            self.assertNotEqual(r.returncode, 0, args)
            self.assertIn(word, r.stderr)
            self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
