#!/usr/bin/env python3
"""A bed packed by real LIGGGHTS, read by porebed (docs/bed-files.md).

A few hundred spheres are poured into a walled box by LIGGGHTS (granular Hertz contacts, gravity,
a short run) and dumped with `dump custom ... id type x y z radius`. `porebed bed convert` must
give back every sphere of the dump's last frame exactly as its text says, in the dump's order,
and the dump's box as the container; `porebed bed props` must read the dump too. Then the bed
goes back as a LAMMPS data file that LIGGGHTS reads (read_data) and dumps again with 17 digits:
porebed must read the same bed, bit for bit.
Exits 77 (ctest: skipped) when the `liggghts` command is not installed.
Usage: test_liggghts_bed.py PATH_TO_POREBED
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

POREBED = sys.argv[1] if len(sys.argv) > 1 else "porebed"
SKIP = 77

# Box [0, 10 mm] x [0, 10 mm] x [0, 20 mm] with six granular walls; 300 spheres of 0.5 mm radius
# inserted in a region inside it, then 2000 steps of 10 us under gravity. SI units (metres).
INPUT = """\
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region domain block 0 0.01 0 0.01 0 0.02 units box
create_box 1 domain
neighbor 0.0004 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.3
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history
pair_coeff * *
timestep 1e-5
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix wx0 all wall/gran model hertz tangential history primitive type 1 xplane 0.0
fix wx1 all wall/gran model hertz tangential history primitive type 1 xplane 0.01
fix wy0 all wall/gran model hertz tangential history primitive type 1 yplane 0.0
fix wy1 all wall/gran model hertz tangential history primitive type 1 yplane 0.01
fix wz0 all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix wz1 all wall/gran model hertz tangential history primitive type 1 zplane 0.02
fix pts1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.0005
fix pdd1 all particledistribution/discrete 32452843 1 pts1 1.0
region bc block 0.001 0.009 0.001 0.009 0.001 0.019 units box
fix ins all insert/pack seed 32452867 distributiontemplate pdd1 insert_every once overlapcheck yes all_in yes particles_in_region 300 region bc
fix integr all nve/sphere
run 1
dump dmp all custom 500 bed.dump id type x y z radius
run 2000
"""


# LIGGGHTS reads a data file porebed wrote and dumps it straight back with 17 digits, in id order.
READ_BACK = """\
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
read_data bed.data
neighbor 0.0004 bin
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.3
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history
pair_coeff * *
timestep 1e-5
dump back all custom 1 back.dump id type x y z radius
dump_modify back sort id format "%d %d %.17g %.17g %.17g %.17g"
run 0
"""


def last_frame(path):
    """(box bounds [(lo, hi)] * 3, boundary flags, rows [(x, y, z, r)]) of the dump's last frame,
    read here independently of porebed."""
    with open(path) as f:
        lines = f.read().splitlines()
    start = max(i for i, line in enumerate(lines) if line.startswith("ITEM: TIMESTEP"))
    frame = lines[start:]
    n = int(frame[3])
    flags = frame[4].split()[3:]
    box = [tuple(float(v) for v in frame[5 + a].split()) for a in range(3)]
    columns = frame[8].split()[2:]
    rows = []
    for line in frame[9:9 + n]:
        values = dict(zip(columns, line.split()))
        rows.append(tuple(float(values[k]) for k in ("x", "y", "z", "radius")))
    return box, flags, rows


def check(condition, message):
    if not condition:
        print("FAIL: " + message)
        sys.exit(1)


def main():
    liggghts = shutil.which("liggghts")
    if liggghts is None:
        print("liggghts is not installed: skipped")
        return SKIP
    with tempfile.TemporaryDirectory() as tmp:
        with open(os.path.join(tmp, "in.pack"), "w") as f:
            f.write(INPUT)
        r = subprocess.run([liggghts, "-in", "in.pack", "-log", "log.liggghts"], cwd=tmp, capture_output=True,
                           text=True, timeout=600)
        dump = os.path.join(tmp, "bed.dump")
        check(r.returncode == 0 and os.path.exists(dump), "LIGGGHTS failed:\n" + r.stdout[-2000:] + r.stderr[-2000:])
        box, flags, rows = last_frame(dump)
        check(len(rows) == 300, "LIGGGHTS dumped %d spheres, not 300" % len(rows))
        check(flags == ["ff", "ff", "ff"], "boundary flags %s" % flags)

        out = os.path.join(tmp, "bed.csv")
        r = subprocess.run([POREBED, "bed", "convert", dump, out, "--length-unit", "m", "--json"],
                           capture_output=True, text=True)
        check(r.returncode == 0, "porebed bed convert: " + r.stderr)
        info = json.loads(r.stdout)
        check(info["n"] == 300, "porebed read %d spheres" % info["n"])
        check(info["container"] == [hi - lo for lo, hi in box], "container %s vs box %s" % (info["container"], box))
        check(info["origin"] == [lo for lo, _ in box], "origin %s vs box %s" % (info["origin"], box))
        check(not info["periodic_x"] and not info["periodic_y"], "walls expected")
        with open(out) as f:
            spheres = [tuple(float(v) for v in line.split(",")) for line in f.read().splitlines()[3:]]
        check(len(spheres) == len(rows), "CSV has %d spheres" % len(spheres))
        for i, (s, d) in enumerate(zip(spheres, rows)):
            # The box starts at 0, so the shift is exact: the same doubles as the dump's text.
            expected = (d[0] - box[0][0], d[1] - box[1][0], d[2] - box[2][0], d[3])
            check(s == expected, "sphere %d: porebed %s, dump %s" % (i, s, d))

        r = subprocess.run([POREBED, "bed", "props", dump, "--length-unit", "m", "--json", "--samples", "100000"],
                           capture_output=True, text=True)
        check(r.returncode == 0, "porebed bed props: " + r.stderr)
        props = json.loads(r.stdout)
        check(props["n"] == 300, "props n = %s" % props["n"])
        check(abs(props["V_box"] - 2e-6) < 1e-18, "V_box = %s" % props["V_box"])
        # Poured under gravity for 20 ms: the spheres sit in the lower part of the box, at most
        # slightly overlapping (Hertz contacts of a soft material).
        check(props["overlap_max"] < 0.2, "overlap_max = %s" % props["overlap_max"])
        # The other way: porebed's data file starts a LIGGGHTS run, whose dump is porebed's bed.
        data = os.path.join(tmp, "bed.data")
        r = subprocess.run([POREBED, "bed", "convert", out, data, "--out-length-unit", "m"], capture_output=True,
                           text=True)
        check(r.returncode == 0, "porebed bed convert to data: " + r.stderr)
        with open(os.path.join(tmp, "in.read"), "w") as f:
            f.write(READ_BACK)
        r = subprocess.run([liggghts, "-in", "in.read", "-log", "log.read"], cwd=tmp, capture_output=True, text=True,
                           timeout=600)
        check(r.returncode == 0, "LIGGGHTS read_data failed:\n" + r.stdout[-2000:] + r.stderr[-2000:])
        again = os.path.join(tmp, "again.csv")
        r = subprocess.run([POREBED, "bed", "convert", os.path.join(tmp, "back.dump"), again, "--length-unit", "m"],
                           capture_output=True, text=True)
        check(r.returncode == 0, "porebed bed convert of LIGGGHTS's dump: " + r.stderr)
        with open(out) as a, open(again) as b:
            check(a.read() == b.read(), "porebed -> data -> LIGGGHTS -> dump -> porebed changed the bed")
    print("ok: 300 spheres packed by LIGGGHTS read back exactly, and back through LIGGGHTS's read_data")
    return 0


if __name__ == "__main__":
    sys.exit(main())
