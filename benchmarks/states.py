"""The scene states the benchmarks time: the solver of a short scene run, the AWJ state
of case B at 60 deg, or awjpipe's side of each pair beside PySPH."""

import time
from tempfile import TemporaryDirectory

from awjpipe.cli import run_scene
from awjpipe.config.compose import compose_config
from awjpipe.sph import solver as solver_module

# the AWJ state profiled: case B at standard fidelity, 60 deg, run to AWJ_DURATION [s]
AWJ_OVERRIDES = ["case=B", "fidelity=standard", "scene.angle=60"]
AWJ_DURATION = 3e-7

# awjpipe's side of each pair beside PySPH (suite/vs_pysph.py), run briefly before the
# timed steps
PEER_PROBLEMS = {
    "rings": ["scene=rings", "scene.dx=5.0e-4", "sph.hdx=1.5", "scene.duration=1.0e-7"],
    "awj": ["case=B", "fidelity=standard", "fidelity.block_depth=3.0e-4",
            "fidelity.duration=5.0e-8"]}


# one grain impact of the library at standard fidelity (90 deg, 300 m/s), kept at its end
IMPACT_OVERRIDES = ["scene=impact", "fidelity=standard", "scene.angle=90"]
STATES = ("awj", "rings", "impact")


def state_overrides(name):
    """The overrides of a named state: "awj", the AWJ state profiled, "rings",
    awjpipe's side of the rings pair beside PySPH, or "impact", a library impact."""
    if name == "awj":
        return [*AWJ_OVERRIDES, f"fidelity.duration={AWJ_DURATION}"]
    if name == "impact":
        return list(IMPACT_OVERRIDES)
    return PEER_PROBLEMS[name]


def solver_after(overrides):
    """(solver, wall time of the run [s]) of a scene run with `overrides`."""
    kept = {}
    run_until = solver_module.Solver.run_until

    def keep(self, t_end, callback=None):
        kept["solver"] = self
        return run_until(self, t_end, callback)

    solver_module.Solver.run_until = keep
    try:
        with TemporaryDirectory() as out:
            t0 = time.perf_counter()
            run_scene(compose_config(overrides), out)
            wall = time.perf_counter() - t0
    finally:
        solver_module.Solver.run_until = run_until
    return kept["solver"], wall
