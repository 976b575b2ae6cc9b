"""Instructions per SPH step, counted by valgrind's callgrind: repeatable on a shared
machine, where wall times are not.

For each size and dimension, the elastic ZrO2 block of benchmarks/throughput.py runs
under `valgrind --tool=callgrind`, on one thread: one untimed step, then k steps and 2k
steps, each interval cut out by `callgrind_control` from inside the run (zero the
counters before the k steps, dump after them, dump again after the 2k). The difference
of the two dumps is k steps' instructions, counted in one process: the start-up
(Python, numba's cache load, a compile, the first step) is in neither dump, and the
cost of the two control calls cancels. Reports instructions per step and per
particle-step, and the exponent of instructions per step against N.

    python benchmarks/callgrind_step.py [--sizes 1e3 1e4 1e5] [--dims 2 3] [--steps 10]

Under valgrind the CPU looks different to LLVM, so numba would miss its cache and
compile inside valgrind (more than 10 min for the first, 1e3-particle, run). Both the
native warm-up that fills the cache and the counted runs therefore compile for
NUMBA_CPU_NAME=generic: the counts are those of generic x86-64 code, not of the
host-tuned code a normal run uses, and are for comparing versions of awjpipe with each
other.
"""

import argparse
import json
import math
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]


def control(flag):
    """callgrind_control on this process: -z zeroes the counters, -d dumps them."""
    subprocess.run(["callgrind_control", flag, str(os.getpid())], check=True,
                   capture_output=True, timeout=120)


def one(dim, size, steps, counted):
    """A block of `size` particles: one step, then `steps` and 2 x `steps` steps, each
    interval dumped when `counted` (the run inside valgrind)."""
    sys.path.insert(0, str(REPO / "benchmarks"))
    from throughput import DX, elastic_block

    from awjpipe.sph.numerics import Numerics
    from awjpipe.sph.solver import Solver
    pt, mats = elastic_block(dim, size)
    solver = Solver(pt, mats, DX, Numerics(threads=1))
    solver.step()
    if counted:
        control("-z")
    for k in (steps, 2 * steps):
        for _ in range(k):
            solver.step()
        if counted:
            control("-d")
    print(f"particles {solver.particles.n}")


# one thread, generic code, a fixed hash seed, and no OpenBLAS threads: callgrind counts
# every thread, and OpenBLAS's spin after a BLAS call of over 10 000 elements (see
# docs/performance.md, "The second thread and NumPy's BLAS")
ENV = {**os.environ, "NUMBA_NUM_THREADS": "1", "NUMBA_CPU_NAME": "generic", "PYTHONHASHSEED": "0",
       "OPENBLAS_NUM_THREADS": "1"}


def instructions_per_step(dim, size, steps):
    """(instructions per step, particles) from the two dumps of one run under callgrind."""
    one_run = [sys.executable, __file__, "--one", str(dim), str(int(size)), str(steps)]
    subprocess.run([*one_run, "0"], check=True, capture_output=True, env=ENV)  # fills the cache
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "callgrind.out"
        proc = subprocess.run(
            ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", *one_run, "1"],
            capture_output=True, text=True, env=ENV)
        if proc.returncode:
            raise RuntimeError(proc.stderr[-3000:])
        short, long = (int(re.search(r"^summary: (\d+)", Path(f"{out}.{part}").read_text(),
                                     re.M).group(1)) for part in (1, 2))
        particles = int(re.search(r"particles (\d+)", proc.stdout).group(1))
    if long <= short:
        raise RuntimeError(f"{dim}D n={particles}: {2 * steps} steps counted {long} "
                           f"instructions, {steps} steps {short}")
    return (long - short) / steps, particles


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=float, nargs="+", default=[1e3, 1e4, 1e5])
    ap.add_argument("--dims", type=int, nargs="+", default=[2, 3])
    ap.add_argument("--steps", type=int, default=10)
    ap.add_argument("--one", type=int, nargs=4, help=argparse.SUPPRESS)
    ap.add_argument("--out", type=Path, default=REPO / "results/benchmarks/callgrind_step.json")
    args = ap.parse_args()
    if args.one:
        one(*args.one[:3], counted=bool(args.one[3]))
        return 0
    rows = []
    for dim in args.dims:
        for size in args.sizes:
            per_step, n = instructions_per_step(dim, size, args.steps)
            rows.append({"dim": dim, "particles": n, "instructions_per_step": per_step,
                         "instructions_per_particle_step": per_step / n})
            print(f"{dim}D n={n:>7d} instructions/step={per_step:.4g} "
                  f"per particle-step={per_step / n:.0f}", flush=True)
        pts = [(r["particles"], r["instructions_per_step"]) for r in rows if r["dim"] == dim]
        if len(pts) > 1:
            slope = np.polyfit(np.log([p[0] for p in pts]), np.log([p[1] for p in pts]), 1)[0]
            print(f"{dim}D exponent of instructions/step against N: {slope:.3f}")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({"steps": args.steps, "rows": rows}, indent=1))
    return 0 if all(math.isfinite(r["instructions_per_step"]) for r in rows) else 1


if __name__ == "__main__":
    raise SystemExit(main())
