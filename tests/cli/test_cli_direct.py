#!/usr/bin/env python3
"""`porebed direct`: the docs/method.md#command-line contract (table, --json keys, units, errors)."""
import json
import math
import subprocess
import sys
import unittest

POREBED = sys.argv.pop(1) if len(sys.argv) > 1 else "porebed"


def run(*args):
    return subprocess.run([POREBED, *args], capture_output=True, text=True)


class DirectCommand(unittest.TestCase):
    def test_default_is_the_papers_25_sigmas(self):
        r = run("direct", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        out = json.loads(r.stdout)
        rows = out["rows"]
        self.assertEqual(len(rows), 25)
        for key in ["sigma", "n_particles", "Vs", "Vp", "V", "lc", "Sp", "S0_kozeny", "S0_carman"]:
            self.assertIn(key, rows[0])
        self.assertAlmostEqual(rows[0]["sigma"], 1e-7, delta=1e-20)
        self.assertAlmostEqual(rows[-1]["sigma"], 1.15e-3, delta=1e-18)
        self.assertEqual(out["units"]["Vs"], "m^3")
        # Table 3 of the paper: V_s(sigma) = 0.001166 + 9.3e-5 sigma^2 (sigma in mm), 0.3 %.
        for row in rows:
            s = row["sigma"] * 1e3
            self.assertLess(abs(row["Vs"] / (0.001166 + 9.3e-5 * s * s) - 1), 0.003)
            self.assertEqual(row["n_particles"], 9951)

    def test_units_on_lengths(self):
        a = json.loads(run("direct", "--sigma", "0.6mm", "--json").stdout)["rows"][0]
        b = json.loads(run("direct", "--sigma", "0.0006", "--d-mean", "0.006072", "--json").stdout)["rows"][0]
        c = json.loads(run("direct", "--sigma", "600um", "--json").stdout)["rows"][0]
        self.assertEqual(a, b)
        self.assertEqual(a["Vs"], c["Vs"])
        self.assertTrue(math.isclose(a["lc"], (a["V"] / 2) ** (1 / 3), rel_tol=1e-14))

    def test_human_table(self):
        r = run("direct", "--sigma", "0.6mm", "1.15mm")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("S0_C[1/m]", r.stdout)
        self.assertEqual(len(r.stdout.strip().splitlines()), 4)

    def test_bad_input_gives_one_line_and_nonzero_status(self):
        for args, word in [(["--sigma", "-1mm"], "sigma"), (["--porosity", "1.2"], "porosity"),
                           (["--nf", "0"], "n_fractions"), (["--n", "0"], "n_particles"),
                           (["--sigma", "2mm"], "PB_PSD_TRUNCATE"), (["--sigma", "3furlongs"], "unit"),
                           (["--d-mean", "-6mm"], "d_mean")]:
            r = run("direct", *args)
            self.assertNotEqual(r.returncode, 0, args)
            self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
            self.assertIn(word, r.stderr)
            self.assertEqual(r.stdout, "")


if __name__ == "__main__":
    unittest.main(verbosity=2)
