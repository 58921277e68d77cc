#!/usr/bin/env python3
"""report.html of `porebed study` (docs/study.md; cli/study/study_report.cpp).

Usage: test_report.py PorebedBinary [STUDY_DIR]
Without STUDY_DIR it runs `porebed study tests/study/tiny.json --out TMP` first. Checks: every
section, figure and table is there (id attributes) with a caption naming the paper's figure, every
inline <svg> is well-formed XML, nothing points outside the file (no http:, no src=, no scripts),
the paper's values in the tables are those of tests/data/paper-published.json, the header counts
the beds that are done; and, when chromium is installed, that a headless Chromium renders it
(DOM dump with every figure, and a screenshot)."""
import html
import html.parser
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

POREBED = sys.argv.pop(1) if len(sys.argv) > 1 else "porebed"
STUDY_DIR = sys.argv.pop(1) if len(sys.argv) > 1 and not sys.argv[1].startswith("-") else None
HERE = os.path.dirname(os.path.abspath(__file__))
TINY = os.path.join(HERE, "tiny.json")
PAPER = os.path.join(HERE, "..", "data", "paper-published.json")

# id -> the paper's figure or table its caption must name (None: beyond the paper).
FIGURES = {
    "fig-psd": "Fig. 4", "fig-dmean": "Fig. 6", "fig-porosity": "Fig. 7", "fig-lc": "Fig. 8",
    "fig-porosity-bbox": "Fig. 9", "fig-Vs": "Fig. 10", "fig-Vp": "Fig. 11", "fig-V": "Fig. 12",
    "fig-Sp": "Fig. 13", "fig-S0-kozeny": "Fig. 14", "fig-S0-carman": "Fig. 15", "fig-tau-maps": "Fig. 16",
    "fig-tau": "Fig. 17", "fig-tau-maps-seeds": "Fig. 18", "fig-tau-phi": "Fig. 19", "fig-tau-core": None,
    "fig-tau-shortest": None, "fig-closure-check": None,
}
TABLES = {"tab-fits": None, "tab-direct": "Table 3", "tab-table4": "Table 4", "tab-sensitivity": "Table 5",
          "tab-porosity": None, "tab-correlations": None, "tab-closures": None, "tab-closure-check": None}
SECTIONS = ["summary", "sec-psd", "sec-indirect", "sec-tau", "sec-fits", "sec-table4", "sec-sensitivity",
            "sec-closures", "sec-closure-check", "closure-verdict", "tau-verdict", "sec-aic", "tab-aic"]
# The closures of the closure check (results.csv K_over_<key>) and their names in the report.
CLOSURES = {"ergun": "Ergun (150)", "kozeny_carman": "Kozeny\u2013Carman (180)",
            "kozeny_carman_paper": "paper's Kozeny\u2013Carman"}
# Figures that are charts of data (one <svg class="chart"> at least); the map figures hold tau.svg.
CHARTS = [k for k in FIGURES if not k.startswith("fig-tau-maps")]


class Element:
    def __init__(self, tag, attrs, parent):
        self.tag, self.attrs, self.parent, self.children, self.text = tag, dict(attrs), parent, [], ""

    def iter(self):
        yield self
        for c in self.children:
            yield from c.iter()

    def all_text(self):
        return self.text + "".join(c.all_text() for c in self.children)


class Tree(html.parser.HTMLParser):
    """A small DOM of the report (HTML5 void elements handled)."""
    VOID = {"meta", "br", "hr", "img", "input", "link", "area", "base", "col", "source", "wbr"}

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.root = Element("#root", [], None)
        self.cur = self.root

    def handle_starttag(self, tag, attrs):
        e = Element(tag, attrs, self.cur)
        self.cur.children.append(e)
        if tag not in self.VOID:
            self.cur = e

    def handle_startendtag(self, tag, attrs):
        self.cur.children.append(Element(tag, attrs, self.cur))

    def handle_endtag(self, tag):
        e = self.cur
        while e is not None and e.tag != tag:
            e = e.parent
        if e is not None and e.parent is not None:
            self.cur = e.parent

    def handle_data(self, data):
        self.cur.text += data


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


class Report(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="porebed-report-")
        if STUDY_DIR:
            cls.dir = STUDY_DIR
        else:
            cls.dir = os.path.join(cls.tmp, "tiny")
            r = subprocess.run([POREBED, "study", TINY, "--out", cls.dir], capture_output=True, text=True, timeout=1800)
            assert r.returncode == 0, f"porebed study failed ({r.returncode}): {r.stderr}"
        cls.path = os.path.join(cls.dir, "report.html")
        assert os.path.exists(cls.path), f"{cls.path}: no report"
        with open(cls.path, encoding="utf-8") as f:
            cls.html = f.read()
        tree = Tree()
        tree.feed(cls.html)
        cls.root = tree.root
        cls.by_id = {}
        for e in cls.root.iter():
            if "id" in e.attrs:
                cls.by_id.setdefault(e.attrs["id"], []).append(e)
        with open(PAPER) as f:
            cls.paper = json.load(f)
        with open(os.path.join(cls.dir, "study.json")) as f:
            cls.study = json.load(f)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def test_document(self):
        self.assertTrue(self.html.startswith("<!DOCTYPE html>"))
        self.assertIn('<meta charset="utf-8">', self.html)
        self.assertIn("<style>", self.html)
        self.assertIn(self.study["name"], self.html)
        self.assertFalse([f for f in os.listdir(self.dir) if f.startswith("report.html.tmp")], "temporary file left")

    def test_every_section_figure_and_table(self):
        for id_ in SECTIONS + list(FIGURES) + list(TABLES):
            self.assertIn(id_, self.by_id, f"no element with id {id_}")
        dup = {k: len(v) for k, v in self.by_id.items() if len(v) > 1}
        self.assertFalse(dup, f"ids used twice: {dup}")
        for id_, label in FIGURES.items():
            fig = self.by_id[id_][0]
            self.assertEqual(fig.tag, "figure", id_)
            caps = [e for e in fig.iter() if e.tag == "figcaption"]
            self.assertEqual(len(caps), 1, f"{id_}: one figcaption")
            if label:
                self.assertIn(label + " (paper)", caps[0].all_text(), f"{id_}: the caption names {label}")
        for id_, label in TABLES.items():
            tab = self.by_id[id_][0]
            self.assertEqual(tab.tag, "table", id_)
            if label:
                cap = [e for e in tab.iter() if e.tag == "caption"]
                self.assertTrue(cap and label in cap[0].all_text(), f"{id_}: the caption names {label}")

    def test_charts_have_data(self):
        for id_ in CHARTS:
            svgs = [e for e in self.by_id[id_][0].iter() if e.tag == "svg"]
            self.assertTrue(svgs, f"{id_}: no chart")
            marks = [e for s in svgs for e in s.iter() if e.tag in ("circle", "rect", "polygon", "path")]
            self.assertGreater(len(marks), 5, f"{id_}: an empty chart")
        maps = [e for e in self.by_id["fig-tau-maps"][0].iter() if e.tag == "svg"]
        self.assertEqual(len(maps), 2, "Fig. 16: two tau maps (sigma near 0.1 and 1.1 mm)")
        for m in maps:
            self.assertIn("taumap", m.attrs.get("class", ""))
            self.assertIn("viewbox", m.attrs, "a tau map scales (viewBox)")

    def test_svg_well_formed(self):
        svgs = re.findall(r"<svg\b.*?</svg>", self.html, re.S)
        self.assertGreaterEqual(len(svgs), len(CHARTS) + 2)
        for i, s in enumerate(svgs):
            self.assertNotIn("<svg", s[4:], f"svg {i}: nested svg")
            self.assertFalse(s.lstrip().startswith("<?xml"))
            try:
                ET.fromstring(s)
            except ET.ParseError as e:
                self.fail(f"svg {i} is not well-formed XML: {e}: {s[:160]}")

    def test_self_contained(self):
        low = self.html.lower()
        for bad in ("http:", "https:", "src=", "<script", "<link", "<iframe", "<object", "<embed", "url(", "@import",
                    "<?xml"):
            self.assertNotIn(bad, low, f"report contains {bad!r}")
        for e in self.root.iter():
            href = e.attrs.get("href") or e.attrs.get("xlink:href")
            if href is not None:
                self.assertTrue(href.startswith("#"), f"link out of the page: {href}")
                self.assertIn(href[1:], self.by_id, f"link to a missing id: {href}")

    def published(self, key):
        """Values of paper-published.json named by a data-paper key of the report."""
        parts = key.split(".")
        group = parts[0]
        if group in ("indirect_set_A", "table3_direct"):
            return self.paper[group][parts[1]]["params"]
        if group == "table4_rel_error_pct":
            return [self.paper[group][parts[1]][["mean", "max"].index(parts[2])]]
        if group == "table5_sensitivity_x1e-2":
            return [self.paper[group][parts[1]][int(parts[2])]]
        if group == "porosity_relative_error_pct":
            return [self.paper[group][parts[1]][parts[2]][["min", "max"].index(parts[3])]]
        self.fail(f"unknown paper key {key}")

    def test_paper_values_are_the_published_ones(self):
        cells = [e for e in self.root.iter() if "data-paper" in e.attrs]
        keys = set()
        for e in cells:
            key = e.attrs["data-paper"]
            keys.add(key)
            shown = [float(v) for v in e.attrs["data-values"].split()]
            want = self.published(key)
            self.assertEqual(len(shown), len(want), key)
            for a, b in zip(shown, want):
                self.assertAlmostEqual(a, b, delta=1e-12 * max(1.0, abs(b)), msg=key)
        # Every published function, Table 4 and Table 5 entry the run can be set against is there.
        for name in ("porosity_dem_eq11", "lc_eq12", "porosity_pathfinder_eq13", "Vs_eq14", "Vp_eq15", "V_eq16",
                     "Sp_eq17", "S0_kozeny_eq18", "S0_carman_eq19", "tau_eq20"):
            self.assertIn("indirect_set_A." + name, keys)
        for name in self.paper["table3_direct"]:
            self.assertIn("table3_direct." + name, keys)
        for name in self.paper["table4_rel_error_pct"]:
            if name != "columns":
                self.assertIn(f"table4_rel_error_pct.{name}.mean", keys)
        sens = [s * 1e3 if isinstance(s, (int, float)) else None for s in self.study.get("sensitivity_sigmas", [])]
        if any(s is not None and abs(s - 0.6) < 1e-9 for s in sens):
            for name in self.paper["table5_sensitivity_x1e-2"]:
                if name != "columns":
                    self.assertIn(f"table5_sensitivity_x1e-2.{name}.0", keys)

    def test_header_counts_the_beds(self):
        beds = os.path.join(self.dir, "beds")
        done = sum(os.path.exists(os.path.join(beds, b, "record.json")) for b in os.listdir(beds))
        expected = len(self.study["sigmas"]) * len(self.study["seeds"]) * len(self.study["expansion_factors"])
        summary = self.by_id["summary"][0].all_text()
        self.assertIn(f"{done} of {expected}", summary)
        self.assertIn("time in the beds", summary)

    def test_aic_table_marks_the_selected_models(self):
        with open(os.path.join(self.dir, "fits.json")) as f:
            fits = json.load(f)
        rows = [e for e in self.by_id["tab-aic"][0].iter() if e.tag == "tr"]
        selected = [r for r in rows if "selected" in r.attrs.get("class", "")]
        n_best = sum(1 for s in fits["sets"].values() for q in s["quantities"].values() if q.get("best"))
        self.assertEqual(len(selected), n_best)
        models = sum(len(q.get("models", [])) for s in fits["sets"].values() for q in s["quantities"].values())
        self.assertGreaterEqual(len(rows), models)

    def test_closure_check(self):
        """Section 8: the figure of K/K_closure (with the line at 1), the table with one row per closure
        and set (plus "all" with several sets), the best closure (smallest RMS of ln K/K_closure over
        the beds of results.csv) marked and named in the verdict."""
        import csv
        import math
        with open(os.path.join(self.dir, "results.csv")) as f:
            rows = list(csv.DictReader(f))
        sets = sorted({r["set"] for r in rows})
        rms = {}
        for key in CLOSURES:
            logs = [math.log(float(r["K_over_" + key])) for r in rows
                    if r.get("K_over_" + key, "nan") not in ("nan", "") and float(r["K_over_" + key]) > 0]
            if logs:
                rms[key] = math.sqrt(sum(x * x for x in logs) / len(logs))
        section = self.by_id["sec-closure-check"][0]
        self.assertIn(self.by_id["fig-closure-check"][0], list(section.iter()))
        svgs = [e for e in self.by_id["fig-closure-check"][0].iter() if e.tag == "svg"]
        self.assertEqual(len(svgs), 1)
        fig_html = re.search(r'<figure id="fig-closure-check">.*?</figure>', self.html, re.S).group(0)
        chart = ET.fromstring(re.search(r"<svg\b.*?</svg>", fig_html, re.S).group(0))
        legend = "".join(chart.itertext())
        for name in CLOSURES.values():
            if rms:
                self.assertIn(name, legend)
        self.assertIn("K = K", legend, "the line at 1 is in the legend")
        table = self.by_id["tab-closure-check"][0]
        body = [r for r in table.iter() if r.tag == "tr" and not any(c.tag == "th" for c in r.children)]
        groups = len(sets) + (1 if len(sets) > 1 else 0)
        self.assertEqual(len(body), len(CLOSURES) * groups)
        selected = [r for r in body if "selected" in r.attrs.get("class", "")]
        verdict = re.search(r'<p id="closure-verdict">(.*?)</p>', self.html, re.S).group(1)
        verdict = html.unescape(re.sub(r"<[^>]+>", "", verdict))
        if not rms:
            self.assertEqual(selected, [])
            return
        self.assertEqual(len(selected), 1, "one best closure")
        best = min(rms, key=rms.get)
        starred = [r for r in body if "\u2605" in r.all_text()]
        self.assertEqual(len(starred), 1)
        self.assertIn(CLOSURES[best], starred[0].all_text())
        self.assertIn(CLOSURES[best], verdict.split("predicts")[0], "the verdict names the best closure")
        self.assertIn("%.3g" % rms[best], verdict.replace("\u2212", "-"))

    def test_tau_verdict(self):
        """Section 3 says plainly which two tau measures porebed reports, that the paper's rise of tau
        with sigma is not an acceptance criterion, and how each measure changes over the run's beds:
        the change of a least-squares line over the sigma range, +- two standard errors."""
        import csv
        import math
        with open(os.path.join(self.dir, "results.csv")) as f:
            rows = list(csv.DictReader(f))
        main = "A" if any(r["set"] == "A" for r in rows) else rows[0]["set"]
        rows = [r for r in rows if r["set"] == main]
        self.assertIn(self.by_id["tau-verdict"][0], list(self.by_id["sec-tau"][0].iter()))
        text = re.search(r'<p id="tau-verdict">(.*?)</p>', self.html, re.S).group(1)
        text = html.unescape(re.sub(r"<[^>]+>", "", text))
        self.assertIn("is not an acceptance criterion", text)
        self.assertIn("Neither measure is chosen because of its trend", text)
        for name, column in [("\u03c4\u0304", "tau_mean"), ("\u03c4core", "tau_core_mean")]:
            pairs = [(float(r["sigma_mm"]), float(r[column])) for r in rows if math.isfinite(float(r[column]))]
            x = [p[0] for p in pairs]
            y = [p[1] for p in pairs]
            mx, my = sum(x) / len(x), sum(y) / len(y)
            sxx = sum((a - mx) ** 2 for a in x)
            slope = sum((a - mx) * (b - my) for a, b in zip(x, y)) / sxx
            said = re.search(re.escape(name) + r" changes by ([+-][0-9.]+)(?: \u00b1 ([0-9.]+))?: it ([a-z ]+)",
                             text)
            self.assertIsNotNone(said, (name, text))
            span = max(x) - min(x)
            self.assertAlmostEqual(float(said.group(1)), slope * span, delta=6e-5)
            if len(x) >= 3:
                ssr = sum((b - my - slope * (a - mx)) ** 2 for a, b in zip(x, y))
                se = math.sqrt(ssr / (len(x) - 2) / sxx)
                self.assertAlmostEqual(float(said.group(2)), 2 * se * span, delta=6e-5)
                word = "rises" if slope > 2 * se else "falls" if slope < -2 * se else "shows no trend"
                self.assertTrue(said.group(3).startswith(word), (said.group(3), word))

    def test_chromium_renders_it(self):
        browser = chromium()
        if not browser:
            self.skipTest("chromium is not installed: rendering not checked (apt-get install chromium)")
        url = "file://" + os.path.abspath(self.path)
        flags = ["--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--no-first-run",
                 "--user-data-dir=" + os.path.join(self.tmp, "chromium-profile")]
        r = subprocess.run([browser, *flags, "--dump-dom", url], capture_output=True, text=True, timeout=180)
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        dom = r.stdout
        for id_ in SECTIONS + list(FIGURES) + list(TABLES):
            self.assertIn(f'id="{id_}"', dom, f"rendered DOM lacks {id_}")
        self.assertEqual(dom.count("<svg"), self.html.count("<svg"), "every svg survives parsing")
        self.assertIn("<figcaption>", dom)
        shot = os.path.join(self.tmp, "report.png")
        r = subprocess.run([browser, *flags, "--window-size=1400,4000", "--screenshot=" + shot, url],
                           capture_output=True, text=True, timeout=180)
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        with open(shot, "rb") as f:
            png = f.read()
        self.assertTrue(png.startswith(b"\x89PNG"), "a PNG screenshot")
        self.assertGreater(len(png), 20000, "the screenshot shows something")


if __name__ == "__main__":
    unittest.main(verbosity=2)
