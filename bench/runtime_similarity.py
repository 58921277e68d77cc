#!/usr/bin/env python3
"""Geometric similarity of the Phi model (docs/runtime.md): a quick study at d_e = 3 mm against
the quick study at the paper's d_e = 6.072 mm, every quantity's dimensionless function compared.

  bench/runtime_similarity.py [--reference DIR] [--scaled DIR] [--porebed build/bin/porebed]

Runs (or reuses, when complete) `porebed study quick` into --reference and the same study at
d_e = 3 mm, with every sigma scaled by 3/6.072 so that both have the same sigma/d_e, into
--scaled. Then, at every sigma/d_e of the study, both models are evaluated at the reference
d_e (`porebed model ... --json`: the 3 mm model made dimensionless and scaled back by d_e^p):
the two fitted functions of a quantity agree when |Q_3 - Q_6.072| <= 2 sqrt(sd_3^2 + sd_6.072^2),
the 2-sd band of the difference of two fitted curves (sd: each fit's delta-method uncertainty),
with a floor of 1e-12 |Q| for the exact fits of the direct quantities. The criterion was fixed
before the studies were run. Prints a table per quantity (largest relative difference, largest
|difference| / band, the sigma/d_e where it is largest) and exits 1 if a quantity falls outside
its band anywhere.
"""
import argparse
import json
import math
import os
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
D_REF, D_SCALED = 6.072e-3, 3e-3
# The paper's sigmas [mm] (the quick preset's).
SIGMAS_MM = [0.0001, 0.001, 0.01, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.65, 0.7,
             0.75, 0.8, 0.85, 0.9, 0.95, 1.0, 1.05, 1.1, 1.15]


def run_study(porebed, what, out):
    """Runs (resumes) a study; a complete folder is only checked, as `porebed study` resumes."""
    print("porebed study %s --out %s" % (what, out), flush=True)
    r = subprocess.run([porebed, "study", what, "--out", out, "--quiet"], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("runtime_similarity: the study failed: " + r.stderr)


def model_values(porebed, model, sigma, d_mean):
    r = subprocess.run([porebed, "model", model, "--sigma", repr(sigma), "--d-mean", repr(d_mean), "--json"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("runtime_similarity: porebed model failed: " + r.stderr)
    return json.loads(r.stdout)["values"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--reference", default=str(ROOT / "build" / "bench-study-quick"))
    ap.add_argument("--scaled", default=str(ROOT / "build" / "bench-study-quick-3mm"))
    ap.add_argument("--porebed", default=str(ROOT / "build" / "bin" / "porebed"))
    args = ap.parse_args()

    run_study(args.porebed, "quick", args.reference)
    scale = D_SCALED / D_REF
    description = {"name": "quick-3mm", "d_mean": D_SCALED, "sigmas": [s * 1e-3 * scale for s in SIGMAS_MM],
                   "sigma_base": 0.05e-3 * scale, "sensitivity_sigmas": [0.6e-3 * scale, 1.15e-3 * scale]}
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(description, f)
        description_file = f.name
    try:
        run_study(args.porebed, description_file, args.scaled)
    finally:
        os.remove(description_file)

    reference = os.path.join(args.reference, "model.json")
    scaled = os.path.join(args.scaled, "model.json")
    rows = {}
    for s_mm in SIGMAS_MM:
        sigma = s_mm * 1e-3  # at the reference d_e: sigma/d_e as in both studies
        a = model_values(args.porebed, reference, sigma, D_REF)
        b = model_values(args.porebed, scaled, sigma, D_REF)
        for key in sorted(set(a) & set(b)):
            va, vb = a[key]["value"], b[key]["value"]
            sa, sb = a[key]["sd"] or 0.0, b[key]["sd"] or 0.0
            band = max(2 * math.sqrt(sa * sa + sb * sb), 1e-12 * abs(va))
            diff = abs(vb - va)
            row = rows.setdefault(key, {"rel": 0.0, "ratio": 0.0, "at": 0.0})
            row["rel"] = max(row["rel"], diff / abs(va) if va else diff)
            if diff / band > row["ratio"]:
                row["ratio"], row["at"] = diff / band, sigma / D_REF
    print("\nquantity (3 mm model against the 6.072 mm model, both at d_e = 6.072 mm):")
    print("%-28s %14s %16s %12s" % ("", "max |rel diff|", "max |diff|/band", "at sigma/d_e"))
    outside = []
    for key, row in rows.items():
        flag = "" if row["ratio"] <= 1 else "  OUTSIDE"
        if flag:
            outside.append(key)
        print("%-28s %14.3e %16.3f %12.4g%s" % (key, row["rel"], row["ratio"], row["at"], flag))
    print("\n%d of %d quantities within their band at every sigma/d_e%s"
          % (len(rows) - len(outside), len(rows), "" if not outside else "; outside: " + ", ".join(outside)))
    return 1 if outside else 0


if __name__ == "__main__":
    sys.exit(main())
