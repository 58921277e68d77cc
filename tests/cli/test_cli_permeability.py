#!/usr/bin/env python3
"""`porebed permeability FILE`: the docs/method.md#command-line contract, the VTK file and errors.

The tests of class Permeability need the pore-network core (lib/pore); those of class Errors run
before it."""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

POREBED = sys.argv.pop(1) if len(sys.argv) > 1 else "porebed"


def run(*args):
    return subprocess.run([POREBED, *args], capture_output=True, text=True)


def lattice_csv(path, duplicate=False):
    """A simple-cubic lattice of 6 x 6 x 8 spheres of radius 1 mm at 2 mm in a box tangent to it,
    the centres moved by up to 1e-4 d (deterministic)."""
    rows, i = [], 0
    jitter = 1e-4 * 2e-3
    for k in range(8):
        for j in range(6):
            for m in range(6):
                i += 1
                rows.append((2e-3 * m + 1e-3 + jitter * math.sin(1.3 * i), 2e-3 * j + 1e-3 + jitter * math.sin(2.1 * i),
                             2e-3 * k + 1e-3 + jitter * math.sin(0.7 * i), 1e-3))
    if duplicate:
        rows.append(rows[5])
    with open(path, "w") as f:
        f.write("# container 0.012 0.012 0.016 0 0\nx,y,z,r\n")
        for row in rows:
            f.write(",".join(repr(v) for v in row) + "\n")


class Case(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.bed = os.path.join(self.tmp.name, "bed.csv")
        lattice_csv(self.bed)

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.tmp.name, name)


class Errors(Case):
    def test_help(self):
        r = run("permeability", "--help")
        self.assertEqual(r.returncode, 0, r.stderr)
        for flag in ["--axis", "--json", "--option", "--tau-grid", "--vtk", "--threads"]:
            self.assertIn(flag, r.stdout)
        r = run("--help")
        self.assertIn("permeability", r.stdout)

    def test_errors_are_one_line(self):
        cases = [
            (["permeability", "/nonexistent/bed.csv"], "/nonexistent/bed.csv"),
            (["permeability", self.bed, "--axis", "w"], "--axis"),
            (["permeability", self.bed, "--axis", "xy"], "must be x, y or z"),
            (["permeability", self.bed, "--option", "nonsense=1"], "nonsense"),
            (["permeability", self.bed, "--option", "tolerance"], "--option"),
            (["permeability", self.bed, "--option", "tolerance=abc"], "--option"),
            (["permeability", self.bed, "--option", "tolerance=0"], "tolerance = 0 is out of range"),
            (["permeability", self.bed, "--tau-grid", "10by10"], "--tau-grid"),
            (["permeability", self.bed, "--tau-grid", "10x"], "--tau-grid"),
            (["permeability", self.bed, "--tau-grid", "10x10001"], "tau_ny = 10001"),
            (["permeability", self.bed, "--threads", "2000"], "threads = 2000"),
            (["permeability", self.bed, "--margin", "1parsec"], "--margin"),
        ]
        for args, needle in cases:
            r = run(*args)
            self.assertNotEqual(r.returncode, 0, args)
            self.assertIn(needle, r.stderr, args)
            self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
            self.assertEqual(r.stdout, "", args)

    def test_missing_file_argument(self):
        r = run("permeability")
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("file", r.stderr.lower())


class Permeability(Case):
    def test_json_contract_and_vtk(self):
        vtk = self.path("network.vtk")
        r = run("permeability", self.bed, "--json", "--tau-grid", "5x4", "--vtk", vtk, "--threads", "2")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stderr, "")  # no progress when stderr is not a terminal
        d = json.loads(r.stdout)
        for key in ["K", "K_core", "porosity", "d32", "K_over_ergun", "K_over_kozeny_carman", "tau_shortest",
                    "seconds", "axis", "K_interior", "K_wall", "pores", "throats", "units"]:
            self.assertIn(key, d)
        self.assertEqual(d["axis"], "z")
        self.assertEqual(d["tau_grid"], [5, 4])
        self.assertEqual(d["vtk"], vtk)
        self.assertEqual(d["threads"], 2)
        self.assertGreater(d["K"], 0)
        self.assertTrue(math.isfinite(d["K"]))
        self.assertGreater(d["pores"], 0)
        self.assertGreater(d["throats"], 0)
        self.assertAlmostEqual(d["K_over_ergun"], d["K"] / d["K_ergun"], delta=1e-12 * d["K_over_ergun"])
        self.assertAlmostEqual(d["d32"], 2e-3, delta=1e-15)
        self.assertGreaterEqual(d["tau_shortest"], 1 - 1e-12)
        self.assertEqual(d["units"]["K"], "m2")
        with open(vtk) as f:
            head = [f.readline().rstrip("\n") for _ in range(5)]
        self.assertEqual(head[0], "# vtk DataFile Version 3.0")
        self.assertEqual(head[2:4], ["ASCII", "DATASET POLYDATA"])
        self.assertEqual(head[4], "POINTS %d double" % d["pores"])

    def test_human_output_axes_and_options(self):
        r = run("permeability", self.bed, "--tau-grid", "3x3")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("porebed permeability", r.stdout)
        for key in ["K ", "K_over_ergun", "tau_shortest", "pores"]:
            self.assertIn(key, r.stdout)
        for axis in ["x", "y", "z"]:
            r = run("permeability", self.bed, "--axis", axis, "--tau-grid", "0x0", "--json")
            self.assertEqual(r.returncode, 0, r.stderr)
            d = json.loads(r.stdout)
            self.assertEqual(d["axis"], axis)
            self.assertGreater(d["K"], 0)
            self.assertIsNone(d["tau_shortest"])  # no map: NaN, written as null
        r = run("permeability", self.bed, "--tau-grid", "2x2", "--option", "hydraulic_radius=1", "--option",
                "interior_fraction=0.2", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertGreater(json.loads(r.stdout)["K"], 0)

    def test_bad_beds(self):
        duplicate = self.path("duplicate.csv")
        lattice_csv(duplicate, duplicate=True)
        few = self.path("few.csv")
        with open(few, "w") as f:
            f.write("x,y,z,r\n0.001,0.001,0.001,0.001\n0.003,0.001,0.001,0.001\n0.002,0.003,0.001,0.001\n")
        for path, needle in [(duplicate, "same centre"), (few, "at least 4")]:
            r = run("permeability", path)
            self.assertNotEqual(r.returncode, 0)
            self.assertIn(needle, r.stderr)
            self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)


if __name__ == "__main__":
    unittest.main()
