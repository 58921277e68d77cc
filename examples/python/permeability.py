"""Permeability of a packed bed from its pore network, and the shortest-path tortuosity
(docs/method.md#pore-network).

The bed is a simple cubic lattice of 6 x 6 x 8 spheres of radius 1 mm (centres moved by 0.2 um
so that no four are coplanar) in the box tangent to it, or the bed of a CSV file (x,y,z,r [m],
as generate_bed.py writes). The pore network - the tetrahedra of the regular triangulation of
the spheres and of the box walls - carries a Stokes flow along z; K is compared with Ergun's and
Kozeny-Carman's, and the shortest paths through the network from 20 x 20 start cells on the
inlet wall give a tau map. Prints "key = value unit" lines (SI units); with a folder as the
first argument it also writes network.vtk (pores and throats, for ParaView) there.

Run from the build tree:  PYTHONPATH=<build>/python /usr/bin/python3 permeability.py [folder [bed.csv]]
"""

import math
import os
import sys

import numpy as np

import porebed


def lattice_bed():
    centers, index = [], 0
    for k in range(8):
        for j in range(6):
            for i in range(6):
                index += 1
                centers.append([1e-3 + 2e-3 * i + 2e-7 * math.sin(1.3 * index),
                                1e-3 + 2e-3 * j + 2e-7 * math.sin(2.1 * index),
                                1e-3 + 2e-3 * k + 2e-7 * math.sin(0.7 * index)])
    return porebed.Bed.from_arrays(centers, np.full(len(centers), 1e-3), (12e-3, 12e-3, 16e-3))


def main(folder, csv_path):
    bed = porebed.Bed.read_csv(csv_path) if csv_path else lattice_bed()
    with bed:
        print("bed: %d spheres" % bed.n)
        try:
            result = bed.permeability("z", options={"tau_nx": 20, "tau_ny": 20},
                                      progress=lambda fraction, stage: print("  %-14s %3.0f %%"
                                                                             % (stage, 100 * fraction)))
        except porebed.Error as e:
            print("permeability failed: %s" % e)
            return 1
    with result:
        units = porebed.pore_summary_units()
        print("pore network, flow along %s: %d pores, %d throats"
              % (result.axis, result.pore_count, result.throat_count))
        for key, value in result.summary.items():
            print("  %s = %.10g %s" % (key, value, units[key]))
        tau = result.tau_map  # (tau_nx, tau_ny): tau[i, j] of start cell (i, j), NaN: no path
        print("tau map: shape %s, %d without a path, mean = %.6f 1"
              % (tau.shape, np.count_nonzero(np.isnan(tau)), np.nanmean(tau)))
        pores, throats = result.pores(), result.throats()
        inlet = pores["boundary"] == 1
        print("inlet pores: %d, mean fluid volume %.4g m3; largest throat flux %.4g m3/s"
              % (np.count_nonzero(inlet), np.mean(pores["fluid_volume"][inlet]),
                 np.max(np.abs(throats["flux"]))))
        print("K = %.6g m2, K/K_ergun = %.6f 1, K/K_kozeny_carman = %.6f 1"
              % (result.K, result.K_over_ergun, result.K_over_kozeny_carman))
        if folder is not None:
            path = os.path.join(folder, "network.vtk")
            result.write_vtk(path)
            print("wrote %s" % path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else None,
                  sys.argv[2] if len(sys.argv) > 2 else None))
