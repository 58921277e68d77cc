#!/usr/bin/env python3
"""The pressure drop of porousSimpleFoam's two porous zones against porebed's closure.

OpenFOAM's DarcyForchheimer source is S = -(nu d + |U| f/2) U (kinematic, p/rho), so in this
one-dimensional channel at the superficial velocity U the kinematic pressure falls by
(nu d_i U + f_i U^2/2) per metre inside zone i and stays flat in the free fluid. Checked on the
converged p field of the case on 100 and on 200 cells (run_case.sh):
- inside each zone, away from its ends (4 cells), the gradient equals the zone's
  nu d U + f U^2/2 to 1e-5: the coefficients porebed wrote are the ones OpenFOAM applies;
- the total drop across the bed (the plateau before it) converges to the sum over the zones at
  first order in the cell size: OpenFOAM's momentum interpolation smears each jump of d and f over
  a few cells and loses part of the drop there (2.5 % on 100 cells, 1.2 % on 200); the error must
  halve with the cells (ratio 1.6 .. 2.6) and the Richardson extrapolation 2 p(200) - p(100) must
  be within 0.5 % of the closure's drop.
Usage: check.py WORK_DIR (as written by run_case.sh)"""
import json
import os
import re
import sys

NU, U, L = 1.00380685233420e-06, 0.01, 1.0
ZONES = {"upstream": (0.25, 0.5), "downstream": (0.5, 0.75)}


def last_time(case):
    times = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.]+", d) and d != "0"]
    if not times:
        sys.exit("check FAIL: no solution written in %s" % case)
    return max(times, key=float)


def read_p(case):
    path = os.path.join(case, last_time(case), "p")
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\((.*?)\)\s*;", text, re.S)
    if not m:
        sys.exit("check FAIL: no nonuniform internalField in %s" % path)
    values = [float(v) for v in m.group(2).split()]
    assert len(values) == int(m.group(1))
    return values


def slope(xs, ys):
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def main(work):
    zones = {z["zone"]: z for z in json.load(open(os.path.join(work, "zones.json")))["zones"]}
    gradient = {name: NU * zones[name]["d"] * U + 0.5 * zones[name]["f"] * U * U for name in ZONES}
    total = sum(gradient[name] * (hi - lo) for name, (lo, hi) in ZONES.items())
    failed = False
    plateau = {}
    for cells in (100, 200):
        p = read_p(os.path.join(work, "cells%d" % cells))
        dx = L / len(p)
        centres = [(i + 0.5) * dx for i in range(len(p))]
        for name, (lo, hi) in ZONES.items():
            inside = [i for i, x in enumerate(centres) if lo + 4 * dx < x < hi - 4 * dx]
            measured = -slope([centres[i] for i in inside], [p[i] for i in inside])
            error = measured / gradient[name] - 1
            print("%d cells, zone %-10s sigma %.3g mm: d = %.8g 1/m^2, f = %.8g 1/m; -dp/dx = %.8g m/s^2 "
                  "(OpenFOAM) vs %.8g (closure), error %+.1e" % (cells, name, zones[name]["sigma"] * 1e3,
                                                                 zones[name]["d"], zones[name]["f"], measured,
                                                                 gradient[name], error))
            failed |= abs(error) > 1e-5
        plateau[cells] = p[0]
        print("%d cells: drop over the bed %.8g m^2/s^2 (OpenFOAM) vs %.8g (closure), error %+.2e"
              % (cells, p[0], total, p[0] / total - 1))
    ratio = (plateau[100] - total) / (plateau[200] - total)
    extrapolated = 2 * plateau[200] - plateau[100]
    print("error ratio 100/200 cells %.2f (first order: 2); Richardson 2 p(200) - p(100) = %.8g, error %+.2e"
          % (ratio, extrapolated, extrapolated / total - 1))
    failed |= not 1.6 <= ratio <= 2.6 or abs(extrapolated / total - 1) > 5e-3
    if failed:
        print("check FAIL: OpenFOAM's pressure drop does not follow porebed's closure")
        return 1
    print("check ok")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
