"""Instructions per SPH step, counted by valgrind's callgrind: repeatable on a shared
machine, where wall times are not.

For each size and dimension, the elastic ZrO2 block of benchmarks/throughput.py runs
under `valgrind --tool=callgrind` twice, for k and 2k steps after one untimed step, on
one thread. The difference of the two totals is k steps' instructions: the start-up
(Python, numba's cache load, the first step) cancels. Reports instructions per step
and per particle-step, and the exponent of instructions per step against N.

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


def one(dim, size, steps):
    """Run inside valgrind: a block of `size` particles, one step, then `steps` steps."""
    sys.path.insert(0, str(REPO / "benchmarks"))
    from throughput import DX, elastic_block

    from awjpipe.sph.numerics import Numerics
    from awjpipe.sph.solver import Solver
    pt, mats = elastic_block(dim, size)
    solver = Solver(pt, mats, DX, Numerics(threads=1))
    for _ in range(1 + steps):
        solver.step()
    print(f"particles {solver.particles.n}")


# one thread, generic code, and a fixed hash seed so the start-up is the same in both runs
ENV = {**os.environ, "NUMBA_NUM_THREADS": "1", "NUMBA_CPU_NAME": "generic", "PYTHONHASHSEED": "0"}


def instructions(dim, size, steps):
    """(total instructions, particles) of one run under callgrind."""
    one_run = [sys.executable, __file__, "--one", str(dim), str(int(size)), str(steps)]
    subprocess.run(one_run, check=True, capture_output=True, env=ENV)   # fills the cache
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "callgrind.out"
        proc = subprocess.run(
            ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", *one_run],
            capture_output=True, text=True, env=ENV)
        if proc.returncode:
            raise RuntimeError(proc.stderr[-3000:])
        total = int(re.search(r"^(?:summary|totals): (\d+)", out.read_text(), re.M).group(1))
        particles = int(re.search(r"particles (\d+)", proc.stdout).group(1))
    return total, particles


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=float, nargs="+", default=[1e3, 1e4, 1e5])
    ap.add_argument("--dims", type=int, nargs="+", default=[2, 3])
    ap.add_argument("--steps", type=int, default=10)
    ap.add_argument("--one", type=int, nargs=3, help=argparse.SUPPRESS)
    ap.add_argument("--out", type=Path, default=REPO / "results/benchmarks/callgrind_step.json")
    args = ap.parse_args()
    if args.one:
        one(*args.one)
        return 0
    rows = []
    for dim in args.dims:
        for size in args.sizes:
            short, n = instructions(dim, size, args.steps)
            long, _ = instructions(dim, size, 2 * args.steps)
            if long <= short:
                raise RuntimeError(f"{dim}D n={n}: {2 * args.steps} steps counted {long} "
                                   f"instructions, {args.steps} steps {short}: the start-up "
                                   "differed between the runs (a compile inside valgrind?)")
            per_step = (long - short) / args.steps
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
