#!/usr/bin/env python3
"""`porebed tortuosity FILE`: the docs/method.md#command-line contract, files, variants and errors."""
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
    """A jittered simple-cubic lattice of 6 x 6 x 10 spheres of radius 1 mm at 2 mm."""
    rows, i = [], 0
    for k in range(10):
        for j in range(6):
            for m in range(6):
                i += 1
                rows.append((2e-3 * m + 1e-3 + 5e-5 * math.sin(1.3 * i), 2e-3 * j + 1e-3 + 5e-5 * math.sin(2.1 * i),
                             2e-3 * k + 1e-3 + 5e-5 * math.sin(0.7 * i), 1e-3))
    if duplicate:
        rows.append(rows[5])
    with open(path, "w") as f:
        f.write("x,y,z,r\n")
        for row in rows:
            f.write(",".join(repr(v) for v in row) + "\n")


class Tortuosity(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.bed = os.path.join(self.tmp.name, "bed.csv")
        lattice_csv(self.bed)

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.tmp.name, name)

    def test_json_contract_and_files(self):
        r = run("tortuosity", self.bed, "--grid", "7x5", "--json", "--quiet", "--map", self.path("tau.csv"),
                "--heatmap", self.path("tau.svg"), "--paths", self.path("paths.vtk"))
        self.assertEqual(r.returncode, 0, r.stderr)
        d = json.loads(r.stdout)
        for key in ["tau_mean", "tau_sd", "tau_min", "tau_max", "paths_ok", "paths_failed", "distinct_paths",
                    "seconds", "tau_core_mean", "variant", "grid"]:
            self.assertIn(key, d)
        self.assertEqual(d["grid"], [7, 5])
        self.assertEqual(d["paths_ok"] + d["paths_failed"], 35)
        self.assertEqual(d["variant"], "S0")
        self.assertTrue(d["tau_min"] <= d["tau_mean"] <= d["tau_max"])
        with open(self.path("tau.csv")) as f:
            lines = f.read().splitlines()
        self.assertEqual(lines[1], "i,j,x,y,z,tau,status,path_id")
        taus = [float(line.split(",")[5]) for line in lines[2:]]
        self.assertEqual(len(taus), 35)
        ok = [t for t in taus if not math.isnan(t)]
        self.assertAlmostEqual(sum(ok) / len(ok), d["tau_mean"], places=12)
        with open(self.path("tau.svg")) as f:
            svg = f.read()
        self.assertIn("<svg", svg)
        self.assertEqual(svg.count("<rect") - 64 - 1, 35)  # one cell per start point, bar, frame
        with open(self.path("paths.vtk")) as f:
            self.assertEqual(f.readline().strip(), "# vtk DataFile Version 3.0")

    def test_human_output_variants_and_axes(self):
        r = run("tortuosity", self.bed, "--grid", "4x4", "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("tau_mean", r.stdout)
        means = {}
        for variant in ["S0", "S2", "S4", "V3"]:
            r = run("tortuosity", self.bed, "--grid", "4x4", "--variant", variant, "--json", "--quiet")
            self.assertEqual(r.returncode, 0, r.stderr)
            means[variant] = json.loads(r.stdout)["tau_mean"]
        self.assertNotEqual(means["S0"], means["S2"])  # the rule sets really differ
        for axis in ["x", "y", "z"]:
            r = run("tortuosity", self.bed, "--grid", "3x3", "--axis", axis, "--json", "--quiet")
            self.assertEqual(r.returncode, 0, r.stderr)
        r = run("tortuosity", self.bed, "--grid", "3x3", "--set", "step_guard=3", "--margin", "1mm", "--json",
                "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)

    def test_errors_are_one_line(self):
        duplicate = self.path("duplicate.csv")
        lattice_csv(duplicate, duplicate=True)
        cases = [
            (["tortuosity", "/nonexistent/bed.csv"], "/nonexistent/bed.csv"),
            (["tortuosity", self.bed, "--grid", "0x10"], "nx = 0"),
            (["tortuosity", self.bed, "--grid", "10by10"], "--grid"),
            (["tortuosity", self.bed, "--axis", "w"], "--axis"),
            (["tortuosity", self.bed, "--variant", "S9"], "S9"),
            (["tortuosity", self.bed, "--set", "nonsense=1"], "nonsense"),
            (["tortuosity", self.bed, "--heatmap", self.path("x.png")], ".svg"),
            (["tortuosity", self.bed, "--margin", "1m"], "margin"),
            (["tortuosity", duplicate], "same centre"),
        ]
        for args, needle in cases:
            r = run(*args, "--quiet")
            self.assertNotEqual(r.returncode, 0, args)
            self.assertIn(needle, r.stderr, args)
            self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)


if __name__ == "__main__":
    unittest.main()
