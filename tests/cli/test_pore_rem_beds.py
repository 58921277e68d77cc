#!/usr/bin/env python3
"""Issue 7's acceptance on porebed's own REM beds: 10 000 spheres, phi = 0.413, sigma = 0.1 and
1.0 mm (d_e = 6.072 mm, k = 1e-3, seed 1): the pore network's K / Ergun lies in [0.9, 1.2].

Generated here (about 30 s a bed), not read from a stored file, so that a change in REM or in the
network shows. Also checked: no-slip lateral walls read less than the default slip walls (the two
bracket the bulk value, docs/pore.md), and the core of the bed, away from the walls, is near
Ergun at the core's own porosity. The band is the issue's; it is not a tolerance fitted to these
beds (they read 1.15-1.19 with slip walls, 0.83-0.86 with no-slip walls)."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

POREBED = sys.argv.pop(1) if len(sys.argv) > 1 else "porebed"


def porebed(*args):
    r = subprocess.run([POREBED, *args], capture_output=True, text=True)
    if r.returncode != 0:
        raise AssertionError(f"porebed {' '.join(args)} failed ({r.returncode}): {r.stderr}")
    return r.stdout


def permeability(bed, *extra):
    return json.loads(porebed("permeability", bed, "--axis", "z", "--tau-grid", "0x0", "--json", "--quiet", *extra))


class RemBeds(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.beds = {}
        for sigma in ("0.1mm", "1.0mm"):
            path = os.path.join(cls.tmp.name, f"rem_{sigma}.csv")
            porebed("bed", "generate", "--n", "10000", "--sigma", sigma, "--porosity", "0.413", "--k", "1e-3",
                    "--seed", "1", "--quiet", "--out", path)
            cls.beds[sigma] = path

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_k_over_ergun_is_in_the_issue_band(self):
        for sigma, bed in self.beds.items():
            with self.subTest(sigma=sigma):
                s = permeability(bed)
                self.assertAlmostEqual(s["porosity"], 0.413, delta=1e-3)
                # Issue 7, acceptance: K / Ergun in [0.9, 1.2] on these beds.
                self.assertGreaterEqual(s["K_over_ergun"], 0.9, s)
                self.assertLessEqual(s["K_over_ergun"], 1.2, s)
                # The core against Ergun at the core's porosity: the closure itself, without the
                # walls' looser layers (0.96-1.08 on 10 000-sphere beds; 1.03 at 100 000).
                self.assertGreaterEqual(s["K_core_over_ergun_core"], 0.85, s)
                self.assertLessEqual(s["K_core_over_ergun_core"], 1.2, s)

    def test_no_slip_walls_read_less_and_leave_the_core_alone(self):
        bed = self.beds["0.1mm"]
        slip = permeability(bed)
        no_slip = permeability(bed, "--option", "slip_walls=0")
        self.assertLess(no_slip["K"], 0.9 * slip["K"])
        self.assertAlmostEqual(no_slip["K_core"] / slip["K_core"], 1.0, delta=0.03)


if __name__ == "__main__":
    unittest.main()
