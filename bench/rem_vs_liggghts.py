#!/usr/bin/env python3
"""porebed's Radius Expansion Method against LIGGGHTS 3.8 on the same bed recipe (standard library).

The paper's setup: N = 10 000 spheres of a Gaussian size distribution (d_e = 6.072 mm, sigma in
{0.1, 1.0} mm, 101 classes), target porosity 0.413 in porebed's l_c x l_c x 2 l_c box, growth
factor k = 1e-3 per step, seeds 1-3. Per sigma and seed it times

  porebed   `porebed_bench_rem N SIGMA_MM 1e-3 0 SEED` (its own seconds=, steps=, ...), and
  LIGGGHTS  bench/liggghts/in.rem on 2 MPI ranks (`mpirun -np 2 liggghts`) with the radii and the
            box of the porebed bed of the same N, sigma and seed (`porebed bed generate`), scaled
            to a random non-overlapping cloud at porosity 0.9 made here with the seed,

one after the other, and prints seconds, steps, porosity and coordination of both, the medians
per sigma and the ratio LIGGGHTS seconds / porebed seconds. bench/liggghts/in.rem says how the
input realises each part of porebed's schedule (docs/rem.md) and what differs.

Without the `liggghts` command it prints why and exits 0, unless POREBED_BENCH_INSTALL=1, when it
runs `apt-get install -y liggghts` first.

  bench/rem_vs_liggghts.py [--n 10000] [--sigmas 0.1,1.0] [--seeds 1,2,3]
                           [--porebed-bin-dir build/bin] [--ranks 2] [--bare-steps 2000]
                           [--keep DIR]
"""
import argparse
import math
import os
import pathlib
import random
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
LIGGGHTS_DIR = ROOT / "bench/liggghts"  # in.rem (the recipe), in.steps (bare steps), model.in (both)

# porebed's REM defaults (lib/rem/rem_options.h, docs/rem.md), shared by both codes.
K = 1e-3                   # growth factor per step
TARGET = 0.413             # porosity that ends growth
INITIAL_POROSITY = 0.9     # of the random cloud
CONTACT_TIME = 1e-3        # t_c [s]
RESTITUTION = 0.5          # e
DENSITY = 2500.0           # kg/m^3
TIMESTEP_SAFETY = 0.5      # dt = safety * 2 / sqrt(13 omega_max^2)
FRICTION_ANGLE = 0.5       # rad, mu = tan(angle)
FRICTION_DECAY = 0.95      # per reduction
FRICTION_ANGLE_MIN = 1e-3  # rad
FRICTION_INTERVAL = 50     # steps
LOAD_UNBALANCED = 0.05
OVERLAP_TARGET = 2e-3      # mean overlap / mean radius that halts growth
OVERLAP_TOLERANCE = 2.5e-3
MAX_OVERLAP_TOLERANCE = 1e-2
SPEED_TOLERANCE = 1e-3
SKIN = 0.3                 # mean radii
MAX_STEPS = 2000000
# LIGGGHTS's Hooke model takes a Young's modulus, a Poisson's ratio and a characteristic velocity
# instead of a stiffness; only the stiffness they give matters (it is calibrated to t_c below).
POISSON = 0.3
CHAR_VELOCITY = 0.1        # m/s; LIGGGHTS wants >= 1e-2 in SI units


def run_checked(command, **kwargs):
    """subprocess.run that exits with the command's output when it fails."""
    result = subprocess.run(command, capture_output=True, text=True, **kwargs)
    if result.returncode != 0:
        sys.exit(f"{' '.join(map(str, command))} failed ({result.returncode}):\n"
                 f"{result.stdout[-3000:]}{result.stderr[-3000:]}")
    return result


class OtherLoad:
    """Measures how busy the machine was with other processes while the block ran: the busy CPU
    time of /proc/stat minus this script's children's CPU time, as a share of all cores. Both
    codes run on every core, so a few percent of other load already slows them (LIGGGHTS's MPI
    ranks, which spin while they wait for each other, most)."""

    @staticmethod
    def busy_seconds():
        with open("/proc/stat") as f:
            ticks = [int(v) for v in f.readline().split()[1:]]
        idle = ticks[3] + ticks[4]  # idle, iowait
        return (sum(ticks[:8]) - idle) / os.sysconf("SC_CLK_TCK")

    @staticmethod
    def children_seconds():
        usage = resource.getrusage(resource.RUSAGE_CHILDREN)
        return usage.ru_utime + usage.ru_stime

    def __enter__(self):
        self.start = (time.monotonic(), self.busy_seconds(), self.children_seconds())
        return self

    def __exit__(self, *exc):
        wall, busy, own = (b - a for a, b in zip(self.start, (time.monotonic(), self.busy_seconds(),
                                                             self.children_seconds())))
        self.share = max(0.0, busy - own) / (wall * os.cpu_count()) if wall > 0 else 0.0
        return False


# ---- LIGGGHTS: finding (or installing) it and how to launch it ------------------------------------

def find_liggghts():
    """Path of the liggghts command; installs the Debian package first when it is missing and
    POREBED_BENCH_INSTALL=1 (the benchmark's own dependency: scripts/install-deps leaves it out).
    None when it is not there."""
    path = shutil.which("liggghts")
    if path is None and os.environ.get("POREBED_BENCH_INSTALL") == "1":
        print("liggghts is not installed: apt-get install -y liggghts (POREBED_BENCH_INSTALL=1)", flush=True)
        sudo = [] if os.geteuid() == 0 else ["sudo"]
        try:
            subprocess.run(sudo + ["apt-get", "install", "-y", "liggghts"], check=False)
        except OSError as error:
            print(f"apt-get install failed: {error}")
        path = shutil.which("liggghts")
    return path


def launcher(liggghts, ranks):
    """The command prefix that runs LIGGGHTS on `ranks` MPI ranks, and a description. A serial
    build (not linked to an MPI library) or a missing mpirun runs on one process."""
    ldd = subprocess.run(["ldd", liggghts], capture_output=True, text=True).stdout
    mpirun = shutil.which("mpirun")
    if "libmpi" not in ldd or mpirun is None or ranks <= 1:
        return [liggghts], "1 process (serial)"
    prefix = [mpirun, "-np", str(ranks)]
    version = subprocess.run([mpirun, "--version"], capture_output=True, text=True)
    if "Open MPI" in version.stdout + version.stderr and os.geteuid() == 0:
        prefix.append("--allow-run-as-root")  # Open MPI refuses root without it
    return prefix + [liggghts], f"{ranks} MPI ranks"


# ---- porebed --------------------------------------------------------------------------------------

def parse_key_values(text):
    """{'seconds': 12.3, 'status': 'PB_OK', ...} from porebed_bench_rem's `key=value` line."""
    values = {}
    for token in text.split():
        if "=" in token:
            key, value = token.split("=", 1)
            try:
                values[key] = float(value.rstrip("mm"))
            except ValueError:
                values[key] = value
    return values


def porebed_bed(bin_dir, n, sigma, seed, folder):
    """(box, spheres) of the porebed bed of this recipe, generated once into `folder`."""
    path = folder / f"porebed_n{n}_s{sigma}_seed{seed}.csv"
    if not path.exists():
        run_checked([str(bin_dir / "porebed"), "bed", "generate", "--n", str(n), "--sigma", f"{sigma}mm",
                     "--seed", str(seed), "--k", str(K), "--porosity", str(TARGET), "--quiet", "--out", str(path)])
    return read_bed_csv(path)


def read_bed_csv(path):
    """The container (lx, ly, lz) and the spheres (x, y, z, r) of a porebed CSV bed
    (docs/bed-files.md)."""
    box, spheres = None, []
    with open(path) as f:
        for line in f:
            if line.startswith("# container"):
                box = tuple(float(v) for v in line.split()[2:5])
            elif line[:1].isdigit() or line[:1] == "-":
                spheres.append(tuple(float(v) for v in line.split(",")))
    if box is None:
        sys.exit(f"{path}: no container line")
    return box, spheres


def time_porebed(bin_dir, n, sigma, seed, folder):
    """porebed_bench_rem's figures for one run (its seconds are pb_rem_run's wall time); its line
    is kept in `folder`."""
    result = run_checked([str(bin_dir / "porebed_bench_rem"), str(n), str(sigma), str(K), "0", str(seed)])
    (folder / f"porebed_n{n}_s{sigma}_seed{seed}_bench.txt").write_text(result.stdout)
    figures = parse_key_values(result.stdout)
    # The growth phase: every step before the relaxation (growth_steps= counts those with k_eff > 0).
    return {"seconds": figures["seconds"], "steps": figures["steps"],
            "growth_steps": figures["steps"] - figures["relax_steps"],
            "porosity": figures["porosity"], "coordination": figures["coordination"],
            "friction": figures["friction"], "threads": figures["threads"], "status": figures["status"],
            "n": figures["N"]}


# ---- The LIGGGHTS side: cloud, contact parameters, run --------------------------------------------

def initial_cloud(radii, box, porosity, seed):
    """Spheres (x, y, z, r): the radii scaled by one factor to the porosity, placed largest first at
    uniformly random non-overlapping positions inside the box, as porebed places its cloud
    (lib/rem/initial_cloud.cpp) but with Python's generator (random.Random(seed)): the same seed
    gives another cloud. A uniform grid of cells of the largest diameter finds the neighbours."""
    volume = box[0] * box[1] * box[2]
    scale = ((1 - porosity) * volume / sum(4 / 3 * math.pi * r ** 3 for r in radii)) ** (1 / 3)
    ordered = sorted((r * scale for r in radii), reverse=True)
    cell = 2 * ordered[0]
    counts = [max(1, int(length / cell)) for length in box]
    sizes = [length / c for length, c in zip(box, counts)]
    grid, spheres = {}, []
    rng = random.Random(seed)
    for r in ordered:
        for _ in range(1000000):
            p = [rng.uniform(r, length - r) for length in box]
            c = [min(cn - 1, int(q / w)) for q, w, cn in zip(p, sizes, counts)]
            if not any((p[0] - s[0]) ** 2 + (p[1] - s[1]) ** 2 + (p[2] - s[2]) ** 2 < (r + s[3]) ** 2
                       for dx in (-1, 0, 1) for dy in (-1, 0, 1) for dz in (-1, 0, 1)
                       for s in grid.get((c[0] + dx, c[1] + dy, c[2] + dz), ())):
                sphere = (p[0], p[1], p[2], r)
                grid.setdefault(tuple(c), []).append(sphere)
                spheres.append(sphere)
                break
        else:
            sys.exit("no room for the initial cloud")
    return spheres


def write_data(path, spheres, box, title):
    """A LAMMPS/LIGGGHTS data file (atom_style granular: id type diameter density x y z)."""
    with open(path, "w") as f:
        f.write(f"{title} (bench/rem_vs_liggghts.py)\n\n")
        f.write(f"{len(spheres)} atoms\n1 atom types\n\n")
        for axis, length in zip("xyz", box):
            f.write(f"0 {length:.17g} {axis}lo {axis}hi\n")
        f.write("\nAtoms # granular\n\n")
        for i, (x, y, z, r) in enumerate(spheres, 1):
            f.write(f"{i} 1 {2 * r:.17g} {DENSITY:.17g} {x:.17g} {y:.17g} {z:.17g}\n")


def hooke_stiffness(reff, meff, yeff, vchar=CHAR_VELOCITY):
    """LIGGGHTS's `model hooke` normal stiffness (normal_model_hooke.h):
    k_n = 16/15 sqrt(R*) Y* (15 m* V^2 / (16 sqrt(R*) Y*))^(1/5)."""
    return 16 / 15 * math.sqrt(reff) * yeff * (15 * meff * vchar ** 2 / (16 * math.sqrt(reff) * yeff)) ** 0.2


def contact_parameters(radii):
    """Young's modulus of the Hooke model and the time step, from the final radii.

    Stiffness: two spheres of the mean final radius get porebed's k_n = m* (pi^2 + ln^2 e) / t_c^2,
    i.e. the contact time t_c; Hooke's damping gives the restitution e exactly for any pair. Hooke's
    k_n grows like R*^(2/5) m*^(1/5), so its contact time grows with the radius (t_c ~ R), where
    porebed's is one t_c for every contact.
    Time step: porebed's criterion dt = safety * 2 / sqrt(13 omega^2) with omega^2 the stiffest
    k_n / m of any sphere - the smallest sphere against a wall (R* = r, m* = m). It scales with
    the radius like t_c; the input rescales it with the mean radius at every chunk."""
    log_e = math.log(RESTITUTION)
    mass = lambda r: 4 / 3 * math.pi * DENSITY * r ** 3
    r_mean = statistics.fmean(radii)
    k_target = mass(r_mean) / 2 * (math.pi ** 2 + log_e ** 2) / CONTACT_TIME ** 2
    yeff = (k_target / hooke_stiffness(r_mean / 2, mass(r_mean) / 2, 1.0)) ** 1.25  # k_n ~ Y*^(4/5)
    youngs = yeff * 2 * (1 - POISSON ** 2)  # Y* = Y / (2 (1 - nu^2)) for one material
    r_min = min(radii)
    omega2 = hooke_stiffness(r_min, mass(r_min), yeff) / mass(r_min)
    dt = TIMESTEP_SAFETY * 2 / math.sqrt(13 * omega2)
    return {"ymod": youngs, "r_ref": r_mean, "dt_ref": dt, "tc_ref": CONTACT_TIME}


def var_options(values):
    """LIGGGHTS -var options from a dict (numbers with 17 digits)."""
    options = []
    for key, value in values.items():
        options += ["-var", key, value if isinstance(value, str) else f"{value:.17g}"]
    return options


def model_variables(box, parameters):
    """The variables of bench/liggghts/model.in but the friction angle."""
    return {"model": str(LIGGGHTS_DIR / "model.in"), "lx": box[0], "ly": box[1], "lz": box[2],
            "ymod": parameters["ymod"], "nu": POISSON, "vchar": CHAR_VELOCITY, "e": RESTITUTION}


def rem_variables(data, box, parameters, out):
    """The -var options of bench/liggghts/in.rem."""
    values = {
        "data": data, "out": out, **model_variables(box, parameters), "rho": DENSITY,
        "dt_ref": parameters["dt_ref"], "r_ref": parameters["r_ref"], "tc_ref": parameters["tc_ref"],
        "k": K, "overlap_target": OVERLAP_TARGET, "target": TARGET,
        "angle0": FRICTION_ANGLE, "decay": FRICTION_DECAY, "angle_min": FRICTION_ANGLE_MIN,
        "unbalanced_max": LOAD_UNBALANCED, "overlap_tol": OVERLAP_TOLERANCE,
        "max_overlap_tol": MAX_OVERLAP_TOLERANCE, "speed_tol": SPEED_TOLERANCE, "skin": SKIN,
        "chunk": FRICTION_INTERVAL, "max_steps": MAX_STEPS, "thermo_every": 5000,
    }
    return var_options(values)


def read_dump(path):
    """Spheres (x, y, z, r) of a one-frame dump (its box bounds have 6 digits only: the box is
    the one LIGGGHTS was given)."""
    with open(path) as f:
        lines = f.read().splitlines()
    n = int(lines[3])
    columns = lines[8].split()[2:]
    index = [columns.index(c) for c in ("x", "y", "z", "radius")]
    return [tuple(float(line.split()[i]) for i in index) for line in lines[9:9 + n]]


def porosity_of(box, spheres):
    """1 - V_s / V of the spheres in the box (lx, ly, lz)."""
    return 1 - sum(4 / 3 * math.pi * s[3] ** 3 for s in spheres) / math.prod(box)


def run_liggghts(command, script, options, folder, log):
    """Runs LIGGGHTS on an input of bench/liggghts; (wall seconds of the process, log text)."""
    argv = command + ["-in", str(LIGGGHTS_DIR / script), "-log", str(log), "-screen", "none",
                      "-echo", "none"] + options
    start = time.monotonic()
    result = subprocess.run(argv, capture_output=True, text=True, cwd=folder)
    seconds = time.monotonic() - start
    text = log.read_text() if log.exists() else ""
    if result.returncode != 0 or "ERROR" in text:
        errors = [line for line in text.splitlines() if "ERROR" in line]
        sys.exit(f"LIGGGHTS failed ({result.returncode}): {' '.join(argv)}\n" + "\n".join(errors[-5:]) +
                 result.stdout[-2000:] + result.stderr[-2000:])
    return seconds, text


def bare_step_cost(command, box, parameters, final, spheres, folder, tag, steps):
    """Microseconds per particle-step of plain LIGGGHTS steps (bench/liggghts/in.steps: model.in
    only, LIGGGHTS's final friction and time step) on porebed's final bed - a packed bed with its
    contacts (LIGGGHTS's own may have lost most of them in its relaxation), or nan for steps = 0."""
    if steps <= 0:
        return float("nan")
    data = folder / f"{tag}_porebed_bed.data"
    write_data(data, spheres, box, "REM bed packed by porebed")
    values = {"data": str(data), **model_variables(box, parameters), "angle0": float(final["friction"]),
              "dt": float(final["timestep"]), "skin_abs": SKIN * statistics.fmean(s[3] for s in spheres),
              "steps": steps}
    _, text = run_liggghts(command, "in.steps", var_options(values), folder, folder / f"{tag}_steps.log")
    loop = float(re.search(r"Loop time of (\S+)", text).group(1))
    return 1e6 * loop / (steps * len(spheres))


def time_liggghts(command, box, porebed_spheres, seed, folder, tag, bare_steps):
    """One LIGGGHTS run of the recipe with the radii of porebed's bed; its wall time is the whole
    mpirun process (start-up, read_data and every run command), `loop_seconds` the sum of
    LIGGGHTS's own loop times."""
    radii = [s[3] for s in porebed_spheres]
    spheres = initial_cloud(radii, box, INITIAL_POROSITY, seed)
    data, dump, log = (folder / f"{tag}{suffix}" for suffix in (".data", ".dump", ".log"))
    write_data(data, spheres, box, f"REM initial cloud, porosity {INITIAL_POROSITY}, seed {seed}")
    parameters = contact_parameters(radii)
    seconds, text = run_liggghts(command, "in.rem", rem_variables(str(data), box, parameters, str(dump)),
                                 folder, log)
    if "FINAL" not in text:
        sys.exit(f"LIGGGHTS ended without its FINAL line; see {log}")
    final = dict(re.findall(r"(\w+) (\S+)", text[text.rindex("FINAL") + 6:].splitlines()[0]))
    relax = re.search(r"PHASE relax after step (\d+) porosity \S+ coordination (\S+)", text)
    packed = read_dump(dump)
    n = len(packed)
    return {"seconds": seconds,
            "loop_seconds": sum(float(t) for t in re.findall(r"Loop time of (\S+)", text)),
            "steps": float(final["steps"]), "growth_steps": float(relax.group(1)) if relax else float("nan"),
            "porosity": porosity_of(box, packed), "coordination": float(final["coordination"]),
            "friction": float(final["friction"]), "n": n, "dt": float(final["timestep"]),
            "status": "converged" if "STATUS converged" in text else "NOT CONVERGED",
            "run_commands": len(re.findall(r"Loop time of", text)),
            "growth_coordination": float(relax.group(2)) if relax else float("nan"),
            "bare_us": bare_step_cost(command, box, parameters, final, porebed_spheres, folder, tag, bare_steps)}


# ---- Report ---------------------------------------------------------------------------------------

def row(code, sigma, seed, r):
    """One line of the table."""
    us = per_particle_step(r) if r["steps"] else float("nan")
    return (f"{code:9} {sigma:5.2f} {seed:4d} {r['seconds']:9.1f} {r['steps']:9.0f} {r['growth_steps']:9.0f} "
            f"{r['porosity']:9.5f} {r['coordination']:6.2f} {r['friction']:8.4f} {us:8.3f}  {r['status']}")


def per_particle_step(r):
    """Microseconds of wall time per sphere and step of a whole run."""
    return 1e6 * r["seconds"] / (r["steps"] * r["n"])


def summary(results, sigmas, seeds):
    """Medians over the seeds per sigma and the wall-time ratio."""
    print("\nmedians over seeds (wall seconds; LIGGGHTS: the whole mpirun process)")
    for sigma in sigmas:
        pbs = [results[(sigma, s)][0] for s in seeds]
        lgs = [results[(sigma, s)][1] for s in seeds]
        median = lambda runs, key: statistics.median(key(r) for r in runs)
        p, l = median(pbs, lambda r: r["seconds"]), median(lgs, lambda r: r["seconds"])
        print(f"  sigma {sigma:.2f} mm: porebed {p:.1f} s, {median(pbs, lambda r: r['steps']):.0f} steps; "
              f"LIGGGHTS {l:.1f} s, {median(lgs, lambda r: r['steps']):.0f} steps")
        print(f"    LIGGGHTS_seconds / porebed_seconds = {l / p:.2f}: porebed is {l / p:.2f}x LIGGGHTS")
        print(f"    per particle-step: porebed {median(pbs, per_particle_step):.3f} us, LIGGGHTS "
              f"{median(lgs, per_particle_step):.3f} us with the recipe's measures, "
              f"{median(lgs, lambda r: r['bare_us']):.3f} us for bare steps on porebed's bed")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--n", type=int, default=10000)
    parser.add_argument("--sigmas", default="0.1,1.0", help="standard deviations in mm")
    parser.add_argument("--seeds", default="1,2,3")
    parser.add_argument("--porebed-bin-dir", default=str(ROOT / "build/bin"))
    parser.add_argument("--ranks", type=int, default=2, help="MPI ranks of LIGGGHTS")
    parser.add_argument("--bare-steps", type=int, default=2000,
                        help="steps of the bare LIGGGHTS step-cost run on the final bed (0: none)")
    parser.add_argument("--keep", help="keep beds, clouds, logs and dumps in this folder")
    args = parser.parse_args()
    sigmas = [float(s) for s in args.sigmas.split(",")]
    seeds = [int(s) for s in args.seeds.split(",")]
    bin_dir = pathlib.Path(args.porebed_bin_dir)

    liggghts = find_liggghts()
    if liggghts is None and os.environ.get("POREBED_BENCH_INSTALL") == "1":
        sys.exit("rem-vs-liggghts: apt-get install -y liggghts did not provide the `liggghts` command")
    if liggghts is None:
        print("rem-vs-liggghts: skipped, the `liggghts` command is not installed "
              "(POREBED_BENCH_INSTALL=1 installs the Debian package liggghts)")
        return 0
    for tool in ("porebed", "porebed_bench_rem"):
        if not (bin_dir / tool).exists():
            sys.exit(f"{bin_dir / tool} is missing: build porebed first or pass --porebed-bin-dir")
    command, how = launcher(liggghts, args.ranks)
    keep = pathlib.Path(args.keep) if args.keep else None
    scratch = tempfile.TemporaryDirectory(prefix="rem_vs_liggghts_") if keep is None else None
    folder = keep if keep is not None else pathlib.Path(scratch.name)
    folder.mkdir(parents=True, exist_ok=True)

    print(f"REM, porebed vs LIGGGHTS: N = {args.n}, d_e = 6.072 mm, phi_e = {TARGET}, k = {K}, "
          f"seeds {args.seeds}; LIGGGHTS on {how} ({liggghts})")
    header = (f"{'code':9} {'sigma':>5} {'seed':>4} {'seconds':>9} {'steps':>9} {'growing':>9} {'porosity':>9} "
              f"{'coord':>6} {'friction':>8} {'us/p-step':>9}  status")
    print("(growing: steps of the growth phase, for LIGGGHTS to the end of its 50-step chunk; coord: final "
          "contacts per sphere; friction: final angle in rad; us/p-step: wall microseconds per sphere and step)")
    print(header)
    print("-" * len(header), flush=True)
    results = {}
    try:
        for sigma in sigmas:
            for seed in seeds:
                box, spheres = porebed_bed(bin_dir, args.n, sigma, seed, folder)
                with OtherLoad() as load:
                    pb = time_porebed(bin_dir, args.n, sigma, seed, folder)
                print(row("porebed", sigma, seed, pb) + f" ({pb['threads']:.0f} threads; other load "
                      f"{100 * load.share:.0f} %)", flush=True)
                with OtherLoad() as load:
                    lg = time_liggghts(command, box, spheres, seed, folder,
                                       f"liggghts_n{args.n}_s{sigma}_seed{seed}", args.bare_steps)
                print(row("LIGGGHTS", sigma, seed, lg) + f" (other load {100 * load.share:.0f} %)")
                print(f"{'':25}loop {lg['loop_seconds']:.1f} s in {lg['run_commands']} run commands, final dt "
                      f"{lg['dt']:.3g} s, coordination {lg['growth_coordination']:.2f} at the end of growth; "
                      f"bare steps {lg['bare_us']:.3f} us/p-step", flush=True)
                results[(sigma, seed)] = (pb, lg)
    finally:
        if scratch is not None:
            scratch.cleanup()

    summary(results, sigmas, seeds)
    return 0


if __name__ == "__main__":
    sys.exit(main())
