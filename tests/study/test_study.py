#!/usr/bin/env python3
"""`porebed study` (issue 6) on a tiny description: all files, resume after a lost or truncated
bed file, SIGKILL and SIGINT mid-run, a folder holding another study, bad descriptions.
Usage: test_study.py PorebedBinary SourceDir"""
import csv
import hashlib
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

POREBED = sys.argv.pop(1)
SOURCE = sys.argv.pop(1)
TINY = os.path.join(SOURCE, "tests", "study", "tiny.json")
TIMING = {"rem_seconds", "ptm_seconds", "permeability_seconds"}
# The closure check's columns of results.csv (docs/study.md): the pore network's, then per closure.
CLOSURES = ["ergun", "kozeny_carman", "kozeny_carman_paper"]
PORE_COLUMNS = ["K", "K_interior", "K_core", "K_wall", "tau_shortest", "tau_shortest_sd", "pore_porosity", "d32"]
CHECK_COLUMNS = (PORE_COLUMNS + ["K_" + c for c in CLOSURES] + ["K_over_" + c for c in CLOSURES]
                 + ["ergun_constant", "kozeny_constant", "kozeny_paper_constant"])


def pore_summary_keys():
    """The keys of pb_permeability's summary, in order (capi/lists/pore_summary.txt)."""
    with open(os.path.join(SOURCE, "capi", "lists", "pore_summary.txt")) as f:
        return [line.split()[1] for line in f if line.strip() and not line.startswith("#")]


def table2(model, p, x):
    """A model of the paper's Table 2 in its printed form."""
    return {"M1": lambda: p[0] + p[1] * x, "M2": lambda: p[0] + p[1] * x + p[2] * x * x,
            "M3": lambda: p[0] + p[1] * x + p[2] * x * x + p[3] * x ** 3,
            "M4": lambda: p[0] + p[1] * math.exp(p[2] * x), "M5": lambda: p[0] + p[1] * x ** p[2],
            "M6": lambda: p[0] + p[1] / x}[model]()


def run(*args, **kwargs):
    return subprocess.run([POREBED, "study", *args], capture_output=True, text=True, **kwargs)


def results(folder):
    """results.csv without its timing columns."""
    with open(os.path.join(folder, "results.csv")) as f:
        rows = list(csv.DictReader(f))
    return [{k: v for k, v in row.items() if k not in TIMING} for row in rows]


def bed_folders(folder):
    return sorted(os.listdir(os.path.join(folder, "beds")))


class Study(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="porebed-study-")
        cls.reference = os.path.join(cls.tmp, "reference")
        r = run(TINY, "--out", cls.reference, "--jobs", "2", "--json")
        assert r.returncode == 0, r.stderr
        cls.summary = json.loads(r.stdout)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def folder(self, name):
        return os.path.join(self.tmp, name)

    def test_writes_every_file(self):
        for name in ["study.json", "results.csv", "fits.json", "sensitivity.csv", "closures.csv", "model.json",
                     "report.html"]:
            self.assertTrue(os.path.isfile(os.path.join(self.reference, name)), name)
        rows = results(self.reference)
        self.assertEqual(len(rows), 5)
        self.assertEqual([r["id"] for r in rows], bed_folders(self.reference))
        for bed in bed_folders(self.reference):
            for name in ["bed.csv", "tau.csv", "tau.svg", "record.json"]:
                self.assertTrue(os.path.isfile(os.path.join(self.reference, "beds", bed, name)), (bed, name))
        with open(os.path.join(self.reference, "fits.json")) as f:
            fits = json.load(f)
        quantities = fits["sets"]["B"]["quantities"]
        for q in ["porosity", "porosity_bbox", "Vs", "Vp", "V", "lc", "Sp", "S0_kozeny", "S0_carman", "tau",
                  "tau_core", "direct_Vs", "direct_S0_carman"]:
            self.assertIn(q, quantities)
            self.assertEqual(len(quantities[q]["x"]), 5)
            self.assertIsNotNone(quantities[q]["best"], q)
            self.assertEqual(len(quantities[q]["models"]), 6)
        # The direct values of the tiny beds are the analytic ones: the indirect V_s of a packed
        # bed equals the direct V_s times the cube of REM's radius scale (ratios are kept).
        for row in rows:
            self.assertAlmostEqual(float(row["direct_porosity"]), 0.45, places=12)
        with open(os.path.join(self.reference, "closures.csv")) as f:
            closure_rows = list(csv.DictReader(f))
        laws = {r["law"] for r in closure_rows}
        self.assertEqual(laws, {"kozeny_carman", "kozeny_carman_paper", "ergun", "network_ergun"})
        # Each row says which tau its law used: S0's whole-bed mean for the one law that takes tau.
        for r in closure_rows:
            self.assertEqual(r["tau_measure"], "S0 tau_mean" if r["law"] == "kozeny_carman_paper" else "none", r)
        self.assertEqual(self.summary["beds"], 5)

    def test_closure_check(self):
        """Every bed's pore-network K and its ratios to the closures (results.csv, record.json, fits.json)."""
        with open(os.path.join(self.reference, "results.csv")) as f:
            rows = list(csv.DictReader(f))
        for column in CHECK_COLUMNS + ["permeability_seconds"]:
            self.assertIn(column, rows[0], column)
        keys = pore_summary_keys()
        self.assertIn("K_over_kozeny_carman", keys)
        for row in rows:
            values = {c: float(row[c]) for c in CHECK_COLUMNS}
            for column, v in values.items():
                self.assertTrue(math.isfinite(v) and v > 0, (row["id"], column, v))
            self.assertGreater(float(row["permeability_seconds"]), 0)
            with open(os.path.join(self.reference, "beds", row["id"], "record.json")) as f:
                record = json.load(f)
            self.assertEqual(record["pore_status"], "PB_OK")
            self.assertEqual(set(record["pore"]), set(keys), "the whole pore summary")
            self.assertGreater(record["seconds"]["permeability"], 0)
            pore = record["pore"]
            self.assertEqual(float(row["K"]), pore["K"])
            # The closures through the C API agree with the library's own ratios (same phi, d32).
            self.assertAlmostEqual(values["K_over_ergun"] / pore["K_over_ergun"], 1, places=12)
            self.assertAlmostEqual(values["K_over_kozeny_carman"] / pore["K_over_kozeny_carman"], 1, places=12)
            # Kozeny-Carman's 180 against Ergun's 150; the paper's form divides K_KC by tau^2 (PTM).
            self.assertAlmostEqual(values["K_kozeny_carman"] / values["K_ergun"], 150 / 180, places=12)
            tau = float(row["tau_mean"])
            self.assertAlmostEqual(values["K_kozeny_carman_paper"] * tau * tau / values["K_kozeny_carman"], 1,
                                   places=12)
            self.assertAlmostEqual(values["ergun_constant"], 150 / values["K_over_ergun"], places=9)
            self.assertAlmostEqual(values["kozeny_constant"], 180 / values["K_over_kozeny_carman"], places=9)
            self.assertAlmostEqual(values["kozeny_paper_constant"], 5 / values["K_over_kozeny_carman_paper"],
                                   places=9)
        with open(os.path.join(self.reference, "fits.json")) as f:
            quantities = json.load(f)["sets"]["B"]["quantities"]
        for q in ["K", "K_interior", "K_core", "tau_shortest", "K_over_ergun", "K_over_kozeny_carman",
                  "K_over_kozeny_carman_paper", "ergun_constant", "kozeny_constant", "kozeny_paper_constant"]:
            self.assertIn(q, quantities)
            self.assertEqual(quantities[q]["source"], "pore", q)
            self.assertEqual(len(quantities[q]["x"]), 5, q)
            self.assertEqual(len(quantities[q]["models"]), 6, q)
            self.assertIsNotNone(quantities[q]["best"], q)
        with open(os.path.join(self.reference, "sensitivity.csv")) as f:
            tabulated = {r["quantity"] for r in csv.DictReader(f)}
        self.assertIn("K", tabulated)
        self.assertNotIn("K_over_ergun", tabulated)

    def test_model_json_gives_the_closures_and_the_fits(self):
        """Issue 15: the model loaded from model.json gives closures.csv (computed from the fits
        directly) at every sigma to 1e-12, its Phi values are the fits', and it names its study."""
        model_path = os.path.join(self.reference, "model.json")
        with open(model_path) as f:
            model = json.load(f)
        self.assertEqual(model["format"], "porebed-phi-model")
        self.assertEqual(model["format_version"], 1)
        with open(os.path.join(self.reference, "study.json"), "rb") as f:
            self.assertEqual(model["source"]["sha256"], hashlib.sha256(f.read()).hexdigest())
        setup = model["setup"]
        self.assertEqual((setup["d_mean"], setup["porosity"], setup["n_particles"], setup["n_fractions"]),
                         (0.006072, 0.45, 600, 101))
        self.assertEqual((setup["set"], setup["expansion_factor"], setup["seeds"], setup["beds"]), ("B", 0.001, 1, 5))
        self.assertEqual((setup["container"], setup["ptm_variant"], setup["pore_walls"]), ("walls", "S0", "slip"))
        with open(os.path.join(self.reference, "fits.json")) as f:
            fits = json.load(f)["sets"]["B"]["quantities"]
        # Every fitted quantity is in the model with its selected model and the fit's points.
        for name, q in fits.items():
            self.assertIn(name, model["quantities"], name)
            self.assertEqual(model["quantities"][name]["model"], q["best"], name)
            self.assertEqual(model["quantities"][name]["points"], len(q["x"]), name)
            n = len(model["quantities"][name]["params"])
            cov = model["quantities"][name]["covariance"]
            self.assertEqual((len(cov), len(cov[0])), (n, n), name)
        with open(os.path.join(self.reference, "closures.csv")) as f:
            closures = list(csv.DictReader(f))
        law_option = {"kozeny_carman": "kozeny-carman", "kozeny_carman_paper": "kozeny-carman-paper",
                      "ergun": "ergun", "network_ergun": "network-ergun"}
        for row in closures:
            sigma = "%.17gmm" % float(row["sigma_mm"])
            r = subprocess.run([POREBED, "closure", "--model", model_path, "--sigma", sigma, "--law",
                                law_option[row["law"]], "--json"], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            got = json.loads(r.stdout)
            for key in ["A", "B", "K", "d", "f"]:
                want = float(row[key])
                self.assertLessEqual(abs(got[key] - want), 1e-12 * abs(want), (row["law"], row["sigma_mm"], key))
            for key in ["porosity", "S0_carman"]:
                self.assertLessEqual(abs(got[key] - float(row[key])), 1e-12 * float(row[key]), (row["sigma_mm"], key))
            r = subprocess.run([POREBED, "model", model_path, "--sigma", sigma, "--json"], capture_output=True,
                               text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            values = json.loads(r.stdout)["values"]
            for key in ["porosity", "S0_carman", "tau"]:  # closures.csv holds these fits' values
                want = float(row[key])
                self.assertLessEqual(abs(values[key]["value"] - want), 1e-12 * abs(want), (row["sigma_mm"], key))
                self.assertGreater(values[key]["sd"], 0, key)
            # The printed parameters in x = sigma/d_mean give every quantity's fit in mm (paper form).
            for name, q in fits.items():
                best = next(m for m in q["models"] if m["model"] == q["best"])
                want = table2(best["model"], best["params"], float(row["sigma_mm"]))
                self.assertLessEqual(abs(values[name]["value"] - want), 1e-9 * abs(want), (name, row["sigma_mm"]))

    def test_model_only_rewrites_the_model_from_the_records(self):
        """`--model-only` on a folder without model.json (as porebed 0.3.0 left it) writes the same file
        without running a bed; an unfinished folder is refused."""
        folder = self.folder("model_only")
        shutil.copytree(self.reference, folder)
        os.remove(os.path.join(folder, "model.json"))
        stamps = {b: os.stat(os.path.join(folder, "beds", b, "record.json")).st_mtime_ns for b in bed_folders(folder)}
        r = run(TINY, "--out", folder, "--model-only")
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(folder, "model.json"), "rb") as a, open(os.path.join(self.reference, "model.json"),
                                                                       "rb") as b:
            self.assertEqual(a.read(), b.read())
        for b, stamp in stamps.items():
            self.assertEqual(os.stat(os.path.join(folder, "beds", b, "record.json")).st_mtime_ns, stamp)
        os.remove(os.path.join(folder, "beds", bed_folders(folder)[2], "record.json"))
        r = run(TINY, "--out", folder, "--model-only")
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("not complete", r.stderr)
        r = run(TINY, "--out", self.folder("nothing_here"), "--model-only")
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("no study", r.stderr)

    def test_older_records_get_only_the_permeability(self):
        """A folder of a porebed before the permeability step: no "permeability" key in study.json, no
        "pore" in the records. The rerun adds the permeability to those beds only (REM is not rerun)."""
        copy = self.folder("older")
        shutil.copytree(self.reference, copy)
        with open(os.path.join(copy, "study.json")) as f:
            study = json.load(f)
        del study["permeability"]
        with open(os.path.join(copy, "study.json"), "w") as f:
            json.dump(study, f)
        beds = bed_folders(copy)
        for bed in beds[:2]:
            path = os.path.join(copy, "beds", bed, "record.json")
            with open(path) as f:
                record = json.load(f)
            for key in ("pore", "pore_status"):
                del record[key]
            del record["seconds"]["permeability"]
            with open(path, "w") as f:
                json.dump(record, f)
        bed_csv = os.path.join(copy, "beds", beds[0], "bed.csv")
        before = os.stat(bed_csv).st_mtime_ns
        r = run(TINY, "--out", copy)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("5 beds, 3 done, 2 to run", r.stderr)
        self.assertEqual(os.stat(bed_csv).st_mtime_ns, before, "bed.csv was not rewritten (REM not rerun)")
        self.assertEqual(results(copy), results(self.reference))
        with open(os.path.join(copy, "study.json")) as f:
            self.assertTrue(json.load(f)["permeability"])

    def test_permeability_can_be_switched_off(self):
        path = os.path.join(self.tmp, "no-permeability.json")
        with open(TINY) as f:
            description = json.load(f)
        description.update({"name": "no-permeability", "sigmas": ["0.1mm", "1.15mm"], "permeability": False})
        with open(path, "w") as f:
            json.dump(description, f)
        folder = self.folder("no-permeability")
        r = run(path, "--out", folder, "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(folder, "results.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 2)
        for row in rows:
            self.assertEqual(row["K"], "nan")
            self.assertEqual(row["K_over_ergun"], "nan")
            with open(os.path.join(folder, "beds", row["id"], "record.json")) as f:
                self.assertNotIn("pore", json.load(f))
        with open(os.path.join(folder, "report.html"), encoding="utf-8") as f:
            self.assertIn("switched off", f.read())
        # The same folder with the permeability on is another study.
        description["permeability"] = True
        with open(path, "w") as f:
            json.dump(description, f)
        r = run(path, "--out", folder, "--quiet")
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("holds another study", r.stderr)

    def test_resumes_lost_and_truncated_beds_only(self):
        copy = self.folder("resume")
        shutil.copytree(self.reference, copy)
        beds = bed_folders(copy)
        os.remove(os.path.join(copy, "beds", beds[1], "record.json"))
        with open(os.path.join(copy, "beds", beds[3], "tau.csv"), "r+") as f:
            f.truncate(100)
        r = run(TINY, "--out", copy)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("5 beds, 3 done, 2 to run", r.stderr)
        self.assertEqual(results(copy), results(self.reference))

    def test_sigkill_then_resume_gives_the_same_results(self):
        folder = self.folder("killed")
        p = subprocess.Popen([POREBED, "study", TINY, "--out", folder, "--jobs", "1", "--quiet"])
        deadline = time.time() + 60
        # kill once at least one bed is done but not all
        while time.time() < deadline:
            done = [b for b in (bed_folders(folder) if os.path.isdir(os.path.join(folder, "beds")) else [])
                    if os.path.isfile(os.path.join(folder, "beds", b, "record.json"))]
            if done or p.poll() is not None:
                break
            time.sleep(0.02)
        p.send_signal(signal.SIGKILL)
        p.wait()
        r = run(TINY, "--out", folder)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(results(folder), results(self.reference))
        leftovers = [name for root, _, names in os.walk(folder) for name in names if ".tmp-" in name]
        self.assertEqual(leftovers, [])

    def test_sigint_stops_cleanly_and_resumes(self):
        folder = self.folder("interrupted")
        p = subprocess.Popen([POREBED, "study", TINY, "--out", folder, "--jobs", "1"], stderr=subprocess.PIPE,
                             text=True)
        time.sleep(0.8)
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=60)
        if p.returncode == 0:
            self.skipTest("the study finished before the signal")
        self.assertEqual(p.returncode, 130, err)
        self.assertIn("run the same command again to resume", err)
        r = run(TINY, "--out", folder)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(results(folder), results(self.reference))

    def test_refuses_another_study_and_bad_folders(self):
        other = self.folder("other")
        shutil.copytree(self.reference, other)
        with open(os.path.join(self.tmp, "other.json"), "w") as f:
            json.dump({"name": "other", "sigmas": ["0.2mm"], "n_particles": 600, "porosity": 0.45}, f)
        r = run(os.path.join(self.tmp, "other.json"), "--out", other)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("holds another study", r.stderr)
        a_file = os.path.join(self.tmp, "a-file")
        open(a_file, "w").close()
        for out in [os.path.join(a_file, "study"), "/proc/porebed-study"]:
            r = run(TINY, "--out", out)
            self.assertNotEqual(r.returncode, 0, out)
            self.assertIn("output folder", r.stderr)
            self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)

    def test_bad_descriptions_name_the_key(self):
        cases = [({"sigmas": ["0.1mm", "2mm"]}, "sigmas"), ({"nonsense": 1}, "nonsense"),
                 ({"seeds": [1.5]}, "seeds"), ({"ptm_grid": [10]}, "ptm_grid"), ({"porosity": 1.2}, "porosity"),
                 ({"rem": {"expansion_factor_typo": 1}}, "expansion_factor_typo"),
                 ({"permeability": 1}, "permeability"), ({"ptm_grid": [20000, 2]}, "ptm_grid")]
        for i, (description, needle) in enumerate(cases):
            path = os.path.join(self.tmp, "bad%d.json" % i)
            with open(path, "w") as f:
                json.dump(dict(description, n_particles=600, porosity=description.get("porosity", 0.45)), f)
            r = run(path, "--out", self.folder("bad%d" % i), "--quiet")
            self.assertNotEqual(r.returncode, 0, description)
            self.assertIn(needle, r.stderr, description)
        r = run("nonexistent-preset", "--out", self.folder("bad"))
        self.assertIn("neither a preset", r.stderr)


if __name__ == "__main__":
    unittest.main()
