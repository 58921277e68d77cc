#!/usr/bin/env python3
"""Long validation of the Path Tracking Method on porebed's own REM beds (issue 4).

For N = 10 000, d_e = 6.072 mm, phi_e = 0.413, k = 1e-3 and three seeds, it generates (once,
cached) the beds for sigma in {0.1, 0.6, 1.15} mm, runs `porebed tortuosity` (100 x 100) with
every rule set, and prints per variant and sigma the mean over seeds of tau (whole bed, the
paper's measure) and of tau_core (the bed without its bottom and top 10 %), their standard
deviation over seeds, the worst failure share, the paper's Eq. 20, and the sigma trend
tau(1.15) / tau(0.1) - 1 with its standard error. Standard library only.

  bench/ptm_validation.py [--porebed build/bin/porebed] [--cache build/validation-beds]
                          [--n 10000] [--seeds 1,2,3] [--sigmas 0.1,0.6,1.15]
                          [--variants S0,S2,S4,V3] [--set key=value ...]
"""
import argparse
import json
import math
import pathlib
import statistics
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent


def eq20(sigma_mm):
    """The paper's Eq. 20 (test A): tau = 1.208 + 0.006 exp(1.54 sigma), sigma in mm."""
    return 1.208 + 0.006 * math.exp(1.54 * sigma_mm)


def run(command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"{' '.join(command)} failed: {result.stderr.strip()}")
    return json.loads(result.stdout)


def bed_file(args, sigma, seed):
    path = pathlib.Path(args.cache) / f"bed_n{args.n}_s{sigma}_seed{seed}.csv"
    if not path.exists():
        path.parent.mkdir(parents=True, exist_ok=True)
        print(f"  generating {path.name} ...", file=sys.stderr, flush=True)
        report = run([args.porebed, "bed", "generate", "--n", str(args.n), "--sigma", f"{sigma}mm",
                      "--seed", str(seed), "--k", "1e-3", "--porosity", "0.413", "--quiet", "--json",
                      "--out", str(path)])
        if report["status"] != "PB_OK":
            sys.exit(f"REM did not converge for sigma {sigma} seed {seed}: {report['message']}")
    return path


def mean_sd(values):
    return statistics.mean(values), (statistics.stdev(values) if len(values) > 1 else 0.0)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--porebed", default=str(ROOT / "build/bin/porebed"))
    parser.add_argument("--cache", default=str(ROOT / "build/validation-beds"))
    parser.add_argument("--n", type=int, default=10000)
    parser.add_argument("--seeds", default="1,2,3")
    parser.add_argument("--sigmas", default="0.1,0.6,1.15")
    parser.add_argument("--variants", default="S0,S2,S4,V3")
    parser.add_argument("--set", action="append", default=[], help="extra PTM option key=value")
    args = parser.parse_args()
    seeds = [int(s) for s in args.seeds.split(",")]
    sigmas = [float(s) for s in args.sigmas.split(",")]
    variants = args.variants.split(",")

    beds = {(sigma, seed): bed_file(args, sigma, seed) for sigma in sigmas for seed in seeds}
    print(f"PTM validation: N = {args.n}, d_e = 6.072 mm, phi_e = 0.413, k = 1e-3, seeds {args.seeds}, "
          f"100 x 100 paths; mean +- sd over seeds")
    header = f"{'variant':7} {'sigma':>6} {'tau (whole bed)':>17} {'tau_core':>17} {'failed':>7} {'Eq. 20':>7}"
    print(header)
    print("-" * len(header))
    trends = {}
    for variant in variants:
        extra = [item for kv in args.set for item in ("--set", kv)]
        rows = {}
        for sigma in sigmas:
            results = [run([args.porebed, "tortuosity", str(beds[(sigma, seed)]), "--variant", variant,
                            "--json", "--quiet", *extra]) for seed in seeds]
            tau = mean_sd([r["tau_mean"] for r in results])
            core = mean_sd([r["tau_core_mean"] for r in results])
            failed = max(r["paths_failed"] / r["paths"] for r in results)
            rows[sigma] = (tau, core)
            print(f"{variant:7} {sigma:6.2f} {tau[0]:9.4f} +- {tau[1]:.4f} {core[0]:9.4f} +- {core[1]:.4f} "
                  f"{100 * failed:6.2f}% {eq20(sigma):7.4f}")
        lo, hi = min(sigmas), max(sigmas)
        n = len(seeds)
        for name, k in (("tau", 0), ("tau_core", 1)):
            (a, sa), (b, sb) = rows[lo][k], rows[hi][k]
            change = b / a - 1
            error = math.sqrt((sa / a) ** 2 + (sb / b) ** 2) / math.sqrt(n)  # standard error of the change
            trends[(variant, name)] = (change, error)
    paper = eq20(max(sigmas)) / eq20(min(sigmas)) - 1
    print(f"\nsigma trend tau({max(sigmas)}) / tau({min(sigmas)}) - 1 (paper Eq. 20: {100 * paper:+.2f} %):")
    for (variant, name), (change, error) in trends.items():
        verdict = "rises" if change > 2 * error else ("falls" if change < -2 * error else "no significant trend")
        print(f"  {variant:4} {name:9} {100 * change:+6.2f} % +- {100 * error:.2f} %  {verdict}")


if __name__ == "__main__":
    main()
