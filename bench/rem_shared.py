#!/usr/bin/env python3
"""porebed's REM on shared cores: the default thread count against --threads 1 under busy load.

It starts B single-threaded busy processes (B in --loads, default 0,1,2), and under each load times
`porebed_bench_rem N SIGMA_MM 1e-3 THREADS SEED` with THREADS = 0 (the default: OpenMP's choice)
and 1, --repeat times each, interleaved, and prints per load the medians, the default's time over
its quiet one (load 0) and whether the default is at most the --threads 1 time. The goals: the
default within 2.5x of its quiet time, and never slower than --threads 1 under the same load
(exit status 1 when one fails). The busy processes are killed when a load is done, on Ctrl-C or
SIGTERM, die with this script (PR_SET_PDEATHSIG) and end by themselves after --busy-timeout
seconds whatever happens. Standard library only.

  bench/rem_shared.py [--n 10000] [--sigma 1.0] [--seed 1] [--repeat 3] [--loads 0,1,2]
                      [--porebed-bin-dir build/bin] [--busy-timeout 7200]
"""
import argparse
import ctypes
import os
import pathlib
import resource
import signal
import statistics
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
K = 1e-3
GOAL_SLOWDOWN = 2.5  # the default's time under load / its quiet time, at most

# A single-threaded busy loop that ends by itself after its deadline (in seconds from its start).
BUSY_LOOP = "import time\nend = time.monotonic() + {seconds}\nwhile time.monotonic() < end:\n    pass\n"


def die_with_parent():
    """preexec_fn of the children: SIGKILL them when this script dies (Linux prctl)."""
    try:
        ctypes.CDLL(None).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass  # not Linux: the finally block and the deadline remain


def start_busy(count, seconds):
    """Starts `count` busy processes; returns their Popen objects."""
    return [subprocess.Popen([sys.executable, "-c", BUSY_LOOP.format(seconds=seconds)],
                             stdin=subprocess.DEVNULL, preexec_fn=die_with_parent) for _ in range(count)]


def stop_busy(processes):
    """Kills and reaps the busy processes; a warning for any that would not end."""
    for p in processes:
        if p.poll() is None:
            p.kill()
    for p in processes:
        try:
            p.wait(timeout=10)
        except subprocess.TimeoutExpired:
            print(f"warning: busy process {p.pid} did not end", file=sys.stderr)


def cpu_seconds(pid):
    """User + system CPU seconds of a running process (/proc/PID/stat), 0 once it is gone."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    except (OSError, IndexError, ValueError):
        return 0.0


def children_cpu_seconds():
    """CPU seconds of this script's finished children (the porebed runs: the busy processes are
    reaped only at the end of their load)."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def machine_busy_seconds():
    """Busy CPU seconds of the whole machine so far (/proc/stat: all but idle and iowait)."""
    with open("/proc/stat") as f:
        ticks = [int(v) for v in f.readline().split()[1:]]
    return (sum(ticks[:8]) - ticks[3] - ticks[4]) / os.sysconf("SC_CLK_TCK")


def time_run(command, busy, timeout):
    """One porebed_bench_rem run: (its seconds=, the other processes' load during it as a share of
    all cores - the machine's busy time minus porebed's and the busy processes')."""
    start_busy_cpu = sum(cpu_seconds(p.pid) for p in busy)
    start_machine, start_wall, start_own = machine_busy_seconds(), time.monotonic(), children_cpu_seconds()
    result = subprocess.run(command, capture_output=True, text=True, timeout=timeout, preexec_fn=die_with_parent)
    wall = time.monotonic() - start_wall
    others = (machine_busy_seconds() - start_machine - (children_cpu_seconds() - start_own)
              - (sum(cpu_seconds(p.pid) for p in busy) - start_busy_cpu))
    if result.returncode != 0:
        sys.exit(f"{' '.join(command)} failed ({result.returncode}): {result.stdout}{result.stderr}")
    if any(p.poll() is not None for p in busy):
        sys.exit("a busy process ended before the run did: raise --busy-timeout")
    figures = dict(token.split("=", 1) for token in result.stdout.split() if "=" in token)
    return float(figures["seconds"]), int(float(figures["threads"])), max(0.0, others) / (wall * os.cpu_count())


def measure(args, bin_dir, load):
    """Under `load` busy processes: {threads option: [(seconds, threads used, others' load)]}."""
    busy = start_busy(load, args.busy_timeout)
    try:
        time.sleep(0.5 if load else 0)  # let them reach full speed
        runs = {0: [], 1: []}
        for _ in range(args.repeat):
            for threads in (0, 1):  # interleaved, so that a drift of the machine hits both alike
                command = [str(bin_dir / "porebed_bench_rem"), str(args.n), str(args.sigma), str(K),
                           str(threads), str(args.seed)]
                runs[threads].append(time_run(command, busy, args.busy_timeout))
        return runs
    finally:
        stop_busy(busy)


def on_sigterm(signum, frame):
    """SIGTERM and SIGHUP unwind like Ctrl-C, through the finally blocks that kill the load."""
    raise KeyboardInterrupt


def report(results, loads):
    """The table and the two goals; 0 when both hold, 1 otherwise."""
    median = {(load, t): statistics.median(r[0] for r in results[load][t]) for load in loads for t in (0, 1)}
    quiet = median.get((0, 0))
    header = (f"{'load':>4} {'default s':>10} {'threads':>7} {'--threads 1 s':>13} {'default/quiet':>13} "
              f"{'<= ' + str(GOAL_SLOWDOWN) + 'x':>8} {'default <= threads-1':>20} {'others':>7}")
    print("\n" + header)
    print("-" * len(header))
    ok = True
    for load in loads:
        default, single = median[(load, 0)], median[(load, 1)]
        ratio = default / quiet if quiet else float("nan")
        within = quiet is None or ratio <= GOAL_SLOWDOWN
        faster = default <= single
        ok &= within and faster
        others = max(r[2] for t in (0, 1) for r in results[load][t])
        print(f"{load:4d} {default:10.2f} {results[load][0][0][1]:7d} {single:13.2f} {ratio:13.2f} "
              f"{('yes' if within else 'NO') if quiet else 'n/a':>8} {'yes' if faster else 'NO':>20} "
              f"{100 * others:6.0f}%")
    print(f"\ngoals: default within {GOAL_SLOWDOWN}x of its quiet time"
          f"{'' if quiet else ' (no load 0 measured: not checked)'}, and never slower than --threads 1 "
          f"under the same load: {'met' if ok else 'NOT met'}")
    print("(others: the largest share of the machine used by other processes during a run; "
          "above a few percent the figures are disturbed)")
    return 0 if ok else 1


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--n", type=int, default=10000)
    parser.add_argument("--sigma", type=float, default=1.0, help="standard deviation in mm")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--repeat", type=int, default=3, help="runs per load and thread setting (median)")
    parser.add_argument("--loads", default="0,1,2", help="numbers of busy processes")
    parser.add_argument("--porebed-bin-dir", default=str(ROOT / "build/bin"))
    parser.add_argument("--busy-timeout", type=float, default=7200,
                        help="seconds after which busy processes and runs end regardless")
    args = parser.parse_args()
    loads = [int(b) for b in args.loads.split(",")]
    bin_dir = pathlib.Path(args.porebed_bin_dir)
    if not (bin_dir / "porebed_bench_rem").exists():
        sys.exit(f"{bin_dir / 'porebed_bench_rem'} is missing: build porebed first or pass --porebed-bin-dir")
    for signum in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(signum, on_sigterm)

    omp = " ".join(f"{k}={v}" for k, v in sorted(os.environ.items()) if k.startswith(("OMP_", "GOMP_")))
    print(f"REM on shared cores: N = {args.n}, sigma = {args.sigma} mm, k = {K}, seed {args.seed}, median of "
          f"{args.repeat}; {os.cpu_count()} cores{'; ' + omp if omp else ''}")
    results = {}
    try:
        for load in loads:
            results[load] = measure(args, bin_dir, load)
            d = results[load][0]
            print(f"  load {load}: default {[round(r[0], 2) for r in d]} s ({d[0][1]} threads), "
                  f"--threads 1 {[round(r[0], 2) for r in results[load][1]]} s", flush=True)
    except KeyboardInterrupt:
        print("interrupted: busy processes killed", file=sys.stderr)
        return 130
    return report(results, loads)


if __name__ == "__main__":
    sys.exit(main())
