"""The step of two source trees of awjpipe, timed in turns: a wall-time comparison
that holds on a shared machine whose speed drifts within a minute.

Each tree gets a worker process that reaches a state of benchmarks/investigations/awj_passes.py (the
AWJ state it profiles, or with --state rings awjpipe's side of the rings pair of
benchmarks/suite/vs_pysph.py) with its own code (both workers at once, untimed), then waits.
The workers then take turns: in each round one runs `--steps` steps, timed, then the
other, in an order that alternates between rounds, while the other sleeps. A round's
ratio compares the two trees within a few hundred milliseconds of each other, so the
drift cancels in it; the report is the median and the quartiles of the ratios, and each
tree's median step.

    python -m benchmarks.investigations.step_ab OLD_TREE NEW_TREE [--rounds 40] [--steps 10]
        [--state awj|rings|impact] [--threads 1] [--old-overrides ...] [--new-overrides ...]

The same tree twice with other overrides per side compares two numerics, e.g. the
solid formulations: `step_ab . . --state impact --new-overrides sph.solid=total_lagrangian`.

A tree is a checkout of this repository (e.g. `git worktree add /tmp/old COMMIT`); its
package is imported from TREE/src, on --threads numba threads, and reaches the state
through this checkout's benchmarks/investigations/awj_passes.py (5da93b9 and later have what that
imports). Each turn waits PAUSE_S first: an idle OpenMP worker spins for a few ms after
its side's turn (libgomp's default, src/awjpipe/jit.py) and then sleeps, so the turns do
not overlap.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from benchmarks.states import STATES

# s: longer than an idle worker's spin (300 000 of them outlast a 10 ms gap, not a 30 ms one)
PAUSE_S = 0.1

REPO = Path(__file__).resolve().parents[2]

# the worker reaches the state with this checkout's benchmarks/states.py and the tree's
# package (-P: the tree's own folder, its cwd, stays off the path)
WORKER = r"""
import sys, time
from benchmarks.states import solver_after, state_overrides
solver, _ = solver_after(state_overrides(sys.argv[1]) + sys.argv[2:])
print("ready", solver.particles.n, flush=True)
for line in sys.stdin:
    steps = int(line)
    t0 = time.perf_counter()
    for _ in range(steps):
        solver.step()
    print(time.perf_counter() - t0, flush=True)
"""


def worker(tree, state, threads, overrides=()):
    tree = Path(tree).resolve()
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(tree / "src"), str(REPO)]),
           "NUMBA_NUM_THREADS": str(threads), "OPENBLAS_NUM_THREADS": "1",
           "PYTHONWARNINGS": "ignore"}
    err = tempfile.TemporaryFile("w+")   # kept for failures; a pipe could fill and block
    proc = subprocess.Popen([sys.executable, "-P", "-c", WORKER, state, *overrides],
                            cwd=tree, env=env, text=True, stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, stderr=err)
    proc.err = err
    return proc


def reply(proc, tree, what):
    """The worker's next line; if it died instead, its stderr's tail, as the exit message."""
    line = proc.stdout.readline()
    if not line:
        proc.wait()
        proc.err.seek(0)
        raise SystemExit(f"{tree}: the worker stopped before {what} (exit {proc.returncode}):\n"
                         f"{proc.err.read()[-2000:]}")
    return line


def timed(proc, tree, steps):
    """Wall time [s] of `steps` steps in worker `proc`."""
    time.sleep(PAUSE_S)
    proc.stdin.write(f"{steps}\n")
    proc.stdin.flush()
    return float(reply(proc, tree, "its steps"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", help="source tree A (the reference)")
    ap.add_argument("new", help="source tree B")
    ap.add_argument("--rounds", type=int, default=40)
    ap.add_argument("--steps", type=int, default=10, help="steps per turn")
    ap.add_argument("--state", choices=STATES, default="awj")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--old-overrides", nargs="*", default=[], help="Hydra overrides of side A")
    ap.add_argument("--new-overrides", nargs="*", default=[], help="Hydra overrides of side B")
    ap.add_argument("--out", type=Path, default=Path("results/benchmarks/step_ab.json"))
    args = ap.parse_args()
    procs = [worker(args.old, args.state, args.threads, args.old_overrides),
             worker(args.new, args.state, args.threads, args.new_overrides)]
    counts = []
    trees = (args.old, args.new)
    for tree, proc in zip(trees, procs):
        words = reply(proc, tree, f"the {args.state} state").split()
        if words[0] != "ready":
            raise SystemExit(f"{tree}: the worker did not reach the {args.state} state")
        counts.append(int(words[1]))
    times = ([], [])
    for r in range(args.rounds):
        for side in ((0, 1) if r % 2 == 0 else (1, 0)):
            times[side].append(timed(procs[side], trees[side], args.steps) / args.steps)
        print(f"round {r + 1}/{args.rounds}: {1e3 * times[0][-1]:.2f} / "
              f"{1e3 * times[1][-1]:.2f} ms", file=sys.stderr, flush=True)
    for proc in procs:
        proc.stdin.close()
        proc.wait()
    ratios = sorted(a / b for a, b in zip(*times))
    q1, median, q3 = statistics.quantiles(ratios, n=4)
    result = {"old": str(args.old), "new": str(args.new), "state": args.state,
              "old_overrides": args.old_overrides, "new_overrides": args.new_overrides,
              "threads": args.threads, "particles": counts,
              "rounds": args.rounds, "steps_per_turn": args.steps,
              "median_step_ms": [1e3 * statistics.median(t) for t in times],
              "ratio_median": median, "ratio_quartiles": [q1, q3]}
    print(f"particles {counts[0]} / {counts[1]}; median step "
          f"{result['median_step_ms'][0]:.2f} / {result['median_step_ms'][1]:.2f} ms; "
          f"old / new per round: median {median:.3f} (quartiles {q1:.3f}-{q3:.3f}), "
          f"{args.rounds} rounds of {args.steps} steps ({args.state}, {args.threads} "
          f"thread{'s' if args.threads > 1 else ''})")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
