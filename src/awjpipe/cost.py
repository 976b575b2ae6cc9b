"""What an SPH run will cost before it runs: particles, steps, memory and wall time, from
its resolved config and the throughput measured on the AWJ runs (docs/decisions/0009-measured-constants.md).

- particles: the AWJ block with its walls, (W/dx + 2 n_w)^(dim-1) (D/dx + n_w), plus the
  jet column that has left the nozzle by the end, A_nozzle/dx^(dim-1) x (standoff +
  v T)/dx (an upper bound: the outflow removes water that has spread); the impact
  patch, (12 g + 2 n_w)(5 g + n_w) for g spacings across the grain, plus the grain,
  pi g^2 / 4, and its carrier, the band w (1/2 + w) g^2 behind it (w = carrier_width);
- steps: the simulated time over the CFL step cfl h / (c + v), c the fastest material's
  longitudinal sound speed at rest (with sph.strain_free_speed = bulk, the default, the
  bulk speed of grains too small to resolve strain) and v the jet's speed
  (sph/time_step.py);
- wall time: particles x steps / the measured particle-steps per second of the
  dimension, divided on 2 or more threads by the measured 1->2 thread speed-up (in 2D
  the second thread loses; nothing past two was measured);
- the time limit: twice the wall time, at least MIN_RUNTIME_MIN, which also covers the
  kernels' compile on a cold numba cache;
- memory: a base for Python, numba and the I/O plus bytes per particle measured by
  benchmarks/suite/scaling.py, doubled for headroom.

Snakemake reads it (no numba is imported) to ask a cluster for each run's time and
memory, and a dry run prints the estimate per job.
"""

import math
import warnings

from awjpipe.checks import ConfigError
from awjpipe.materials.library import material_from_config

# particle-steps/s of one AWJ run on one thread, and the speed-up of a second thread,
# from run.json's particle_steps_per_s (the runs and their numbers: decision 0009)
THROUGHPUT = {2: 4.19e5, 3: 7.38e4}
TWO_THREAD_SPEEDUP = {2: 3.17e5 / 4.19e5, 3: (1.32e5 + 1.41e5) / (7.63e4 + 7.46e4)}
BYTES_PER_PARTICLE = {2: 813, 3: 1387}   # benchmarks/suite/scaling.py at 1e6 particles
BASE_MEMORY_MB = 600                     # one awjpipe-simulate process before its arrays
MIN_RUNTIME_MIN = 10                     # a cluster's queue pays off above this anyway
JOB_START_S = 20    # a SLURM job's Snakemake start-up and kernel load, before the run steps


def _grain_resolves_strain(cells_across, sph):
    """Whether a grain this many spacings across has a velocity gradient: a lone particle
    never does, and with the gradient correction a grain of 2 x 2 does not span M either
    (3 x 3 does: tests/unit/test_solver.py)."""
    return cells_across >= (3 if sph["gradient_correction"] else 2)


def _fastest_sound_speed(scene, grain_cells, sph):
    strain_free = (sph["strain_free_speed"] == "bulk"
                   and not _grain_resolves_strain(grain_cells, sph))
    with warnings.catch_warnings():   # the run itself reports a material's inconsistencies
        warnings.simplefilter("ignore")
        materials = {name: material_from_config(name, m)
                     for name, m in scene["materials"].items()}
    return max(m.bulk_speed if strain_free and name == "abrasive" else m.longitudinal_speed
               for name, m in materials.items())


def _awj_size(cfg):
    fid, scene = cfg["fidelity"], cfg["scene"]
    dim, dx, walls = int(fid["dim"]), float(fid["dx"]), int(fid["wall_layers"])
    block = ((fid["block_width"] / dx + 2 * walls) ** (dim - 1)
             * (fid["block_depth"] / dx + walls))
    radius = 0.5 * scene["nozzle_diameter"] / dx
    cross = 2 * radius if dim == 2 else math.pi * radius ** 2
    column = cross * (scene["standoff"] + scene["speed"] * fid["duration"]) / dx
    return dim, dx, block + column, float(fid["duration"]), int(scene["abrasive_size"])


def _impact_size(cfg):
    fid, scene = cfg["fidelity"], cfg["scene"]
    g, d = int(fid["grain_spacings"]), float(scene["grain_diameter"])
    walls = int(fid["wall_layers"]) if scene.get("boundary", "absorbing") == "clamped" else 0
    patch = (scene["patch_width"] * g + 2 * walls) * (scene["patch_depth"] * g + walls)
    w = scene["carrier_width"]
    grain_and_carrier = math.pi / 4 * g ** 2 + w * (0.5 + w) * g ** 2   # the band behind it
    normal_speed = scene["speed"] * math.sin(math.radians(scene["angle"]))
    duration = scene["duration"] * d / normal_speed * int(scene["impacts"])
    return 2, d / g, patch + grain_and_carrier, duration, g


SIZES = {"awj": _awj_size, "impact": _impact_size}


def estimate(cfg, threads=1):
    """{particles, steps, wall_h, mem_mb, runtime_min} of a run's resolved config on
    `threads` threads; None for a scene without a size model."""
    size = SIZES.get(cfg["scene"]["name"])
    if size is None:
        return None
    dim, dx, particles, duration, grain_cells = size(cfg)
    sph = cfg["sph"]
    signal = _fastest_sound_speed(cfg["scene"], grain_cells, sph) + cfg["scene"]["speed"]
    dt = sph["cfl"] * sph["hdx"] * dx / signal
    steps = duration / dt
    speedup = 1.0 if threads < 2 else TWO_THREAD_SPEEDUP[dim]
    wall_s = particles * steps / (THROUGHPUT[dim] * speedup)
    mem_mb = BASE_MEMORY_MB + 2 * particles * BYTES_PER_PARTICLE[dim] / 1e6
    return {"particles": int(particles), "steps": int(math.ceil(steps)), "wall_h": wall_s / 3600,
            "mem_mb": int(math.ceil(mem_mb)),
            "runtime_min": int(max(MIN_RUNTIME_MIN, math.ceil(2 * wall_s / 60)))}


def stop_margin_s(limit_min, given="auto"):
    """How long before a job's time limit of `limit_min` minutes a run checkpoints and
    stops [s]: `given` (job_stop_margin_s), or for "auto" 5 min, or a quarter of a short
    limit (the Snakemake in the job takes seconds to end after the run). A site whose
    checkpoints take long to write raises it; it must leave the job time to step."""
    if given == "auto":
        return min(300.0, 15.0 * limit_min)
    most = 60.0 * limit_min - JOB_START_S
    try:
        margin = float(given)
    except (TypeError, ValueError):
        margin = math.nan
    if not 0 < margin < most:
        raise ConfigError(f"job_stop_margin_s: allowed auto or (0, {most:g}) s under "
                          f"job_runtime_min={limit_min:g}, got {given!r}")
    return margin


def jobs_under_limit(est, limit_min, margin_s="auto"):
    """SLURM jobs a run takes where a job may last `limit_min` minutes: each steps for
    the limit less its start-up (JOB_START_S) and its stop margin (stop_margin_s of
    `margin_s`), and together they cover twice the estimated wall time, as a run's own
    time limit does."""
    if limit_min < 1:
        raise ConfigError(f"job_runtime_min: allowed 0 or at least 1 min, got {limit_min}")
    stepping_min = limit_min - (JOB_START_S + stop_margin_s(limit_min, margin_s)) / 60
    return max(1, math.ceil(2 * est["wall_h"] * 60 / stepping_min))


def threads_for(cfg):
    """Threads a run asks a cluster for: 3D runs 2 (the second thread pays more there),
    2D runs 1 (two 2D runs side by side beat one on two threads)."""
    return 2 if int(cfg["fidelity"]["dim"]) == 3 else 1


def describe(est, threads):
    """One line for a dry run: what the estimate is and where it comes from."""
    return (f"{est['particles']:.2g} particles x {est['steps']} steps: {est['wall_h']:.2g} h "
            f"on {threads} thread{'s' * (threads > 1)}, {est['mem_mb']} MB")
