"""Geometric tortuosity of a packed bed by the Path Tracking Method (Sobieski & Lipinski 2019,
sections 2.2.3 and 3.5).

The bed is the small one of generate_bed.py: a Gaussian of d_mean = 6.072 mm and sigma =
0.3 mm, N = 300 requested particles (floor counts), grown by the Radius Expansion Method to
porosity 0.45 (seed 3). On it the Path Tracking Method traces one path from each of the
paper's 100 x 100 start points on the bottom plane up to the top plane, tau = L_p / L_0, with
the default rule set S0; the other rule sets (S2, S4, V3) follow on a 50 x 50 grid, and the
geometric correlations of porebed.tortuosity_correlations() at the bed's porosity for
comparison. Prints "key = value unit" lines (SI units); with a folder as the first argument
it also writes tau_map.csv, tau_map.svg (a heat map like the paper's Fig. 16) and
tau_paths.vtk (the paths, for ParaView) there.

Run from the build tree:  PYTHONPATH=<build>/python /usr/bin/python3 tortuosity.py [folder]
"""

import os
import sys

import numpy as np

import porebed

D_MEAN = 6.072e-3   # m
SIGMA = 0.3e-3      # m
N_PARTICLES = 300
POROSITY = 0.45
REM_OPTIONS = {"expansion_factor": 1e-3, "seed": 3}
NX = NY = 100       # the paper's grid


def make_bed():
    with porebed.Distribution.gaussian(D_MEAN, SIGMA, n_fractions=101, n_particles=N_PARTICLES,
                                       rounding=porebed.COUNTS_FLOOR) as psd:
        bed = porebed.Bed.from_distribution(psd, POROSITY)
    bed.generate(POROSITY, REM_OPTIONS)
    return bed


def main(folder):
    try:
        bed = make_bed()
    except porebed.Error as e:
        print("bed generation failed: %s" % e)
        return 1

    shown = set()

    def progress(fraction, stage):  # now and then on this thread; return True to cancel
        if stage not in shown:
            print("  %-12s %3.0f %%" % (stage, 100 * fraction))
            shown.add(stage)

    with bed:
        porosity = bed.properties()["porosity_box"]
        print("bed: %d spheres, porosity_box = %.6f 1" % (bed.n, porosity))
        try:
            result = bed.tortuosity(NX, NY, variant="S0", progress=progress,
                                    polylines=folder is not None)
        except porebed.Error as e:
            print("tortuosity failed: %s" % e)
            return 1
        with result:
            units = porebed.ptm_summary_units()
            print("Path Tracking Method, %d x %d start points along %s, rule set %s:"
                  % (result.nx, result.ny, result.axis, result.variant))
            for key, value in result.summary.items():
                print("  %s = %.10g %s" % (key, value, units[key]))
            tau = result.tau_map  # (nx, ny): tau[i, j] of start point (i, j), NaN if failed
            print("tau map: shape %s, %d failed (NaN), nanmean = %.10g 1 (= tau_mean)"
                  % (tau.shape, np.count_nonzero(np.isnan(tau)), np.nanmean(tau)))
            paths = result.paths()
            i, j = np.unravel_index(np.nanargmax(tau), tau.shape)
            print("longest path: start point (%d, %d), tau = %.6f 1, L_p = %.6g m, %d steps"
                  % (i, j, tau[i, j], paths["length"][i, j], paths["steps"][i, j]))
            if folder is not None:
                points = result.polyline(i, j)
                print("  its polyline: %d points from z = %.6g m to z = %.6g m"
                      % (len(points), points[0, 2], points[-1, 2]))
                csv_path = os.path.join(folder, "tau_map.csv")
                svg_path = os.path.join(folder, "tau_map.svg")
                vtk_path = os.path.join(folder, "tau_paths.vtk")
                result.write_map_csv(csv_path)
                result.write_heatmap_svg(svg_path)
                result.write_paths_vtk(vtk_path)
                print("wrote %s, %s and %s" % (csv_path, svg_path, vtk_path))

        print("other rule sets (50 x 50 start points):")
        for variant in porebed.ptm_variants():
            with bed.tortuosity(50, 50, variant=variant) as other:
                print("  %s: tau_mean = %.6f 1, tau_sd = %.6f 1, %d ok of %d"
                      % (variant, other.tau_mean, other.tau_sd, other.paths_ok,
                         other.summary["paths"]))

    print("geometric tortuosity correlations at porosity %.4f:" % porosity)
    for c in porebed.tortuosity_correlations():
        if c.kind == "geometric" and c.porosity_min < porosity < c.porosity_max:
            print("  %s = %.6f 1  (%s)" % (c.key, porebed.tortuosity(c.key, porosity), c.formula))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else None))
