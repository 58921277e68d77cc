"""Packed-bed closures at run time from a Phi model (docs/runtime.md), as a CFD solver uses them.

The model is the paper's published set A (Sobieski & Lipinski 2019: porosity Eq. 11, S0_carman
Eq. 19, tau Eq. 20, fitted at d_mean = 6.072 mm), or the model file given as the first argument
(e.g. the model.json that `porebed study` writes). For a few zones (d_mean, sigma) it prints
Ergun's closure - OpenFOAM DarcyForchheimer d = A [1/m^2], f = 2B [1/m] and the porosity -, and
for paper-A checks it against Ergun's law at the printed equations (a zone of another d_mean
through geometric similarity: the same sigma/d_mean, S0 scaled by 1/d_mean). Then it computes
the closure of a field of 10 000 cells at once (closure_cells on numpy arrays) and checks it
cell by cell against the single-zone call. Prints "key = value unit" lines (SI units); exits 1
if a check fails.

Run from the build tree:  PYTHONPATH=<build>/python /usr/bin/python3 runtime_closure.py [model.json]
"""

import math
import sys

import numpy as np

import porebed

PAPER_D_MEAN = 6.072e-3                  # m, the d_mean the paper's functions were fitted at
ZONES = [(6.072e-3, 0.1e-3), (6.072e-3, 0.6e-3), (3.0e-3, 0.3e-3), (10.0e-3, 1.5e-3)]  # m
MU, RHO, VELOCITY = 1.0e-3, 998.2, 0.01  # water [Pa s], [kg/m^3]; superficial velocity [m/s]
LAW = porebed.LAW_ERGUN


def paper_ergun(d_mean, sigma):
    """(A, B, porosity) of Ergun's law at the paper's Eqs. 11 and 19 for this zone."""
    s_mm = sigma / d_mean * PAPER_D_MEAN * 1e3   # the paper's sigma [mm] of a similar bed
    porosity = 0.4124 - 0.0005 * s_mm - 0.0013 * s_mm ** 2                 # Eq. 11
    s0 = (1001 - 9.6 * math.exp(2 * s_mm)) * PAPER_D_MEAN / d_mean          # Eq. 19, S0 ~ 1/d
    a, b = porebed.closure_coefficients(LAW, porosity, 6 / s0)
    return a, b, porosity


def close(a, b, rtol=1e-12):
    return abs(a - b) <= rtol * abs(b)


def main(path):
    failed = 0
    model = porebed.PhiModel.load(path) if path else porebed.PhiModel.builtin("paper-A")
    with model:
        x_min, x_max = model.range
        print("model: %s (%s), quantities %s, sigma/d_mean in [%.6g, %.6g]"
              % (model.name, model.origin, ", ".join(model.quantities), x_min, x_max))
        units = porebed.closure_value_units()
        for d_mean, sigma in ZONES:
            c = model.closure(LAW, d_mean, sigma, mu=MU, rho=RHO, velocity=VELOCITY)
            print("zone d_mean = %g m, sigma = %g m:" % (d_mean, sigma))
            for key in ("d", "f", "porosity", "d32", "pressure_gradient"):
                print("  %s = %.10g %s" % (key, c[key], units[key]))
            if model.origin == "builtin:paper-A":
                a, b, porosity = paper_ergun(d_mean, sigma)
                if not (close(c["d"], a) and close(c["f"], 2 * b)
                        and close(c["porosity"], porosity)):
                    print("failed: the closure is not Ergun's at the paper's Eqs. 11 and 19")
                    failed += 1
        c = model.closure(LAW, *ZONES[1], mu=MU, rho=RHO, velocity=VELOCITY)
        print(porebed.openfoam_entry(c["A"], c["B"], "bed", "bedZone").rstrip())

        # A field of cells, each with its own distribution inside the model's range.
        rng = np.random.default_rng(1)
        n = 10000
        d_mean = rng.uniform(2e-3, 8e-3, n)
        sigma = d_mean * rng.uniform(max(x_min, 1e-3), min(x_max, 0.15), n)
        cells = model.closure_cells(LAW, d_mean, sigma)
        print("cells: d in [%.6g, %.6g] 1/m^2, f in [%.6g, %.6g] 1/m, porosity in [%.6g, %.6g] 1"
              % (cells.d.min(), cells.d.max(), cells.f.min(), cells.f.max(),
                 cells.porosity.min(), cells.porosity.max()))
        for i in range(0, n, 997):
            c = model.closure(LAW, d_mean[i], sigma[i], mu=MU, rho=RHO, velocity=VELOCITY)
            if (cells.d[i], cells.f[i], cells.porosity[i]) != (c["d"], c["f"], c["porosity"]):
                print("failed: cell %d differs from the single-zone closure" % i)
                failed += 1
        if np.count_nonzero(cells.flags) or not np.all(np.isfinite(cells.d)):
            print("failed: cells flagged inside the fitted range")
            failed += 1
        # Beyond the fitted range: refused, or computed and flagged with extrapolate=True.
        wide = np.array([0.5, 1.2]) * x_max * PAPER_D_MEAN
        try:
            model.closure_cells(LAW, PAPER_D_MEAN, wide)
            print("failed: a cell outside the fitted range was not refused")
            failed += 1
        except porebed.Error as e:
            print("outside the range: %s" % e.status_name)
        try:
            flagged = model.closure_cells(LAW, PAPER_D_MEAN, wide, extrapolate=True).flags
        except porebed.Error as e:  # a cell's extrapolated values leave the law's domain
            print("extrapolated beyond the law's domain: %s" % e.message)
            flagged = e.report.flags if e.report is not None else np.array([-1, -1])
        print("extrapolated cells: %d of %d" % (np.count_nonzero(
            flagged & porebed.PHI_VALUE_EXTRAPOLATED), wide.size))
        if list(flagged) != [0, porebed.PHI_VALUE_EXTRAPOLATED]:
            print("failed: flags %s" % list(flagged))
            failed += 1
    print("cells: %d ok" % n if not failed else "%d checks failed" % failed)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else None))
