"""The jet's water flow over the coating, time-averaged on a grid: the carrier flow
through which the two-scale model tracks its grains (docs/footprint.md, "The flow").

A water-only jet (the AWJ scene's inlet and outflow, concentration 0) strikes the
coating's surface z = h(x): flat, or a pit profile given as points (`scene.surface`,
linear between them, flat beyond). The coating is elastic ZrO2 (`elastic_layers`
spacings thick under the surface, on `fidelity.wall_layers` clamped ones), not the
AWJ runs' JH-2: the flow is wanted, not the erosion, and a coating that erodes during
the averaging window would make the average unsteady; the stagnation pressure (rho
U^2 / 2 = 45 MPa at 300 m/s) strains it by about 2e-4, a tenth of a nanometre over a
spacing. It is not rigid (kinematic) because a kinematic particle carries no
pressure here, and the jet pushed its water into such a bed (at 60 deg the run
stopped on the pair-distance guard with water half a spacing inside it). The
water-solid numerics are the AWJ runs' (corrected gradients, the frictionless
interface viscosity: `sph=corrected_frictionless`), so the water slides over the
coating as it does there; at that strain the coating's formulation does not reach the
flow, so it stays updated-Lagrangian (docs/decisions/0031).

The spacing and the simulated duration are the fidelity's (`flow_dx`,
`flow_duration`). From `average_from` x the duration on, every `sample_every` steps,
each water particle adds its velocity and pressure to the averaging cell (`cell`
spacings square) it lies in. The stored field is the water's mean in each cell (u, w [m/s], p [Pa]) and the
time fraction of the cell that water fills, `water_fraction` = particles sampled x
dx^2 / (cell area x samples), 1 in a cell that is always full at the reference
density. The window's two halves are kept apart, so `steadiness` can say how much
the average moved between them.
"""

import math
import time
from pathlib import Path

import numpy as np
import xarray as xr

from awjpipe import __version__
from awjpipe.checks import ConfigError, integer, number
from awjpipe.io.atomic import atomic_path, write_json
from awjpipe.io.checkpoint import Checkpoint
from awjpipe.io.progress import Progress
from awjpipe.scenes.parts.common import layers, make_solver, materials, run_summary, scene_keys
from awjpipe.scenes.parts.geometry import lattice
from awjpipe.scenes.parts.inlet import JetInlet
from awjpipe.scenes.parts.outflow import Outflow
from awjpipe.sph.particles import Particles

KEYS = {"angle", "speed", "nozzle_diameter", "standoff", "prefill_gap", "half_width",
        "surface", "elastic_layers", "average_from", "sample_every", "cell", "outflow_every"}
MATERIALS = ["water", "zro2"]
WATER, COATING = range(2)
FIELDS = ("u", "w", "p")


def read_config(cfg):
    """Validated flow settings (one-line errors naming the key)."""
    scene, fid = cfg["scene"], dict(cfg.get("fidelity") or {})
    scene_keys(scene, KEYS)
    s = {
        "angle": number(scene, "angle", "scene", low=0, high=90, low_open=True),
        "speed": number(scene, "speed", "scene", low=0, high=2000, low_open=True),
        "nozzle_diameter": number(scene, "nozzle_diameter", "scene", low=0, low_open=True),
        "standoff": number(scene, "standoff", "scene", low=0, low_open=True),
        "prefill_gap": number(scene, "prefill_gap", "scene", low=0),
        "half_width": number(scene, "half_width", "scene", low=0, low_open=True),
        "elastic_layers": integer(scene, "elastic_layers", "scene", low=3, high=1000),
        "average_from": number(scene, "average_from", "scene", low=0, high=1, high_open=True),
        "sample_every": integer(scene, "sample_every", "scene", low=1),
        "cell": number(scene, "cell", "scene", low=1, high=20),
        "outflow_every": integer(scene, "outflow_every", "scene", low=1, default=10),
        "dim": int(fid.get("dim", 2)),
        "dx": number(fid, "flow_dx", "fidelity", low=0, low_open=True),
        "duration": number(fid, "flow_duration", "fidelity", low=0, low_open=True),
        "wall_layers": layers(fid, "wall_layers", prefix="fidelity", default=3),
    }
    if s["dim"] != 2:
        raise ConfigError(f"fidelity.dim: allowed 2 for scene flow (a section through the "
                          f"jet's axis), got {s['dim']}")
    if s["nozzle_diameter"] / s["dx"] < 3:
        raise ConfigError(f"fidelity.flow_dx: allowed (0, {s['nozzle_diameter'] / 3:.4g}] m "
                          f"for at least 3 particles across the nozzle, got {s['dx']:g}")
    s["surface_x"], s["surface_h"] = surface_points(scene.get("surface"), s["half_width"])
    return s


def surface_points(surface, half_width):
    """(x [m], h [m]) of `scene.surface` ({x_m: [...], h_m: [...]}, x increasing), or a
    flat surface for null."""
    if surface is None:
        return np.array([-half_width, half_width]), np.zeros(2)
    if not isinstance(surface, dict) or set(surface) != {"x_m", "h_m"}:
        raise ConfigError(f"scene.surface: allowed null or {{x_m: [...], h_m: [...]}}, got "
                          f"{surface!r:.80}")
    x, h = (np.asarray(surface[k], float) for k in ("x_m", "h_m"))
    if x.ndim != 1 or x.shape != h.shape or x.size < 2 or np.any(np.diff(x) <= 0):
        raise ConfigError("scene.surface.x_m: allowed at least 2 increasing values, as many "
                          f"as scene.surface.h_m, got {x.size} and {h.size}")
    if not (np.all(np.isfinite(h)) and np.all(h <= 0.0)):
        raise ConfigError(f"scene.surface.h_m: allowed finite values <= 0 (a pit below the "
                          f"original surface), got max {np.max(h):g}")
    return x, h


def build_bed(s, coating, water):
    """The coating at rest below z = h(x) over |x| <= the half width: the lattice points
    within `elastic_layers` spacings of the surface (the distance to it, so a pit's
    steep wall is as thick as its floor), then `wall_layers` clamped (kinematic) ones,
    clamped too beyond the half width. Deeper coating is left out: no water reaches
    it, and a deep pit would otherwise fill its whole depth with particles. A pit
    starts full of water at rest, on the same lattice: the steady flow keeps it full,
    and a jet filling an empty pit hammered its first water into the corners of the
    lattice's stepped surface (two water particles met, and the runs stopped on the
    pair-distance guard at 1.2-2.1 us)."""
    dx, wall = s["dx"], s["wall_layers"] * s["dx"]
    skin = s["elastic_layers"] * dx
    bottom = float(s["surface_h"].min()) - skin
    lo = [-s["half_width"] - wall, bottom - wall]
    hi = [s["half_width"] + wall, 0.0]
    x = lattice(lo, hi, dx)
    below = x[:, 1] < np.interp(x[:, 0], s["surface_x"], s["surface_h"])
    depth = np.where(below, surface_distance(x, s["surface_x"], s["surface_h"], lo[0], hi[0],
                                             dx / 8.0), 0.0)
    solid = below & (depth <= skin + wall)
    clamped = (depth[solid] > skin) | (np.abs(x[solid, 0]) > s["half_width"])
    pool = x[~below & (np.abs(x[:, 0]) <= s["half_width"])]
    return Particles.concatenate([
        Particles.create(x[solid], np.zeros_like(x[solid]), coating.density * dx**2,
                         coating.density, COATING, kinematic=clamped),
        Particles.create(pool, np.zeros_like(pool), water.density * dx**2, water.density,
                         WATER)])


def surface_distance(points, sx, sh, x_lo, x_hi, step):
    """Distance [m] of each point to the surface z = h(x) over [x_lo, x_hi], to within
    `step` / 2 [m] (the surface sampled every `step` along x and along its steep
    parts)."""
    xs = np.concatenate([[x_lo], np.asarray(sx, float), [x_hi]])
    hs = np.concatenate([[sh[0]], np.asarray(sh, float), [sh[-1]]])
    lengths = np.hypot(np.diff(xs), np.diff(hs))
    counts = np.maximum(np.ceil(lengths / step).astype(int), 1)
    frac = np.concatenate([np.arange(n) / n for n in counts] + [[1.0]])
    seg = np.concatenate([np.full(n, k) for k, n in enumerate(counts)] + [[len(counts) - 1]])
    samples = np.stack([xs[seg] + frac * np.diff(xs)[seg], hs[seg] + frac * np.diff(hs)[seg]], 1)
    out = np.empty(len(points))
    for start in range(0, len(points), 2048):   # bounded memory
        chunk = points[start:start + 2048]
        d2 = ((chunk[:, None, :] - samples[None, :, :]) ** 2).sum(axis=-1)
        out[start:start + 2048] = np.sqrt(d2.min(axis=1))
    return out


class FlowAverage:
    """Sums of the water's velocity and pressure per cell, in the window's two halves."""

    def __init__(self, lo, hi, cell, t_start, t_end):
        self.lo, self.cell = np.asarray(lo, float), cell
        self.shape = tuple(int(math.ceil((h - l) / cell)) for l, h in zip(lo, hi))
        self.t_start, self.t_mid = t_start, 0.5 * (t_start + t_end)
        self.count = np.zeros((2,) + self.shape)
        self.sums = {f: np.zeros((2,) + self.shape) for f in FIELDS}
        self.samples = np.zeros(2, np.int64)

    def record(self, t, x, v, p):
        half = int(t >= self.t_mid)
        idx = np.floor((x - self.lo) / self.cell).astype(np.int64)
        inside = np.all((idx >= 0) & (idx < np.array(self.shape)), axis=1)
        flat = np.ravel_multi_index(idx[inside].T, self.shape)
        size = int(np.prod(self.shape))
        self.count[half] += np.bincount(flat, minlength=size).reshape(self.shape)
        for f, values in zip(FIELDS, (v[inside, 0], v[inside, 1], p[inside])):
            self.sums[f][half] += np.bincount(flat, values, minlength=size).reshape(self.shape)
        self.samples[half] += 1

    def centres(self, axis):
        return self.lo[axis] + (np.arange(self.shape[axis]) + 0.5) * self.cell

    def means(self, halves):
        """{field: mean over the halves' samples (NaN where no water came)}, water_fraction."""
        count = self.count[halves].sum(axis=0)
        with np.errstate(invalid="ignore", divide="ignore"):
            out = {f: np.where(count > 0, self.sums[f][halves].sum(axis=0) / count, np.nan)
                   for f in FIELDS}
        return out, count


def steadiness(first, second, fraction, speed, full=0.5):
    """Largest and mean |change| of the velocity between the window's halves, as a
    fraction of the jet speed, over the cells that water fills at least `full` of the
    time in both halves."""
    sel = (fraction[0] >= full) & (fraction[1] >= full)
    if not sel.any():
        return math.nan, math.nan
    change = np.hypot(first["u"] - second["u"], first["w"] - second["w"])[sel] / speed
    return float(change.max()), float(change.mean())


def run(cfg, outdir):
    s = read_config(cfg)
    outdir = Path(outdir)
    mats = materials(cfg["scene"], MATERIALS)
    dx = s["dx"]
    bed = build_bed(s, mats[COATING], mats[WATER])
    inlet = JetInlet(dim=2, dx=dx, speed=s["speed"], diameter=s["nozzle_diameter"],
                     angle_deg=s["angle"], standoff=s["standoff"], concentration=0.0,
                     seed=0, water=(WATER, mats[WATER].density), abrasive=(WATER, 0.0),
                     first_pid=bed.n, prefill_gap=s["prefill_gap"])
    top = float(inlet.centre[-1] + np.abs(inlet.cross_section[:, -1]).max())
    margin = 5 * dx
    half = s["half_width"] + s["wall_layers"] * dx + margin
    bottom = float(bed.x[:, 1].min()) - margin
    outflow = Outflow([-half, bottom], [half, top + margin], [m.name for m in mats],
                      side_edge=s["half_width"], jet_materials=[WATER])
    solver = make_solver(cfg, bed, mats, dx, outdir)
    cell = s["cell"] * dx
    t_start = s["average_from"] * s["duration"]
    average = FlowAverage([-s["half_width"], math.floor(bottom / cell) * cell],
                          [s["half_width"], top], cell, t_start, s["duration"])
    progress = Progress(s["duration"], label=f"flow {s['angle']:g} deg")
    # what the run changes as it goes, and so what a checkpoint holds
    live = {"solver": solver, "inlet": inlet, "outflow": outflow, "average": average,
            "wall_s": 0.0}   # wall time of the processes before this one
    checkpoint = Checkpoint.of_run(outdir, cfg)

    def step_hook(sv):
        new = live["inlet"].emit(sv.t, sv.particles.x)
        if new is not None:
            sv.add(new)
        if sv.steps % s["outflow_every"] == 0:
            live["outflow"].apply(sv)
        if sv.t >= t_start and sv.steps % s["sample_every"] == 0:
            p = sv.particles
            water = p.mat == WATER
            live["average"].record(sv.t, p.x[water], p.v[water], p.p[water])
        progress.update(sv.t, sv.steps)
        checkpoint.poll(lambda: {**live, "wall_s": live["wall_s"] + time.perf_counter() - wall0})

    wall0 = time.perf_counter()
    with checkpoint:
        try:
            saved = checkpoint.load()
            if saved is None:
                step_hook(solver)
            else:
                solver.resume(saved.pop("solver"))
                live.update(saved)
            solver.run_until(s["duration"], step_hook)
        finally:
            progress.close()
    wall = live["wall_s"] + time.perf_counter() - wall0
    inlet, outflow, average = live["inlet"], live["outflow"], live["average"]
    ds = flow_dataset(s, average, mats[WATER].density)
    with atomic_path(outdir / "flow.nc") as tmp:
        ds.to_netcdf(tmp, engine="h5netcdf")
    report = run_summary(solver, wall)
    report.update({"scene": "flow", "angle_deg": s["angle"], "speed_m_s": s["speed"],
                   "dx_m": dx, "duration_s": s["duration"], "average_from_s": t_start,
                   "samples": average.samples.tolist(),
                   "steadiness_max": ds.attrs["steadiness_max"],
                   "steadiness_mean": ds.attrs["steadiness_mean"],
                   "mass_in_kg": inlet.mass_in["water"], "mass_out_kg": dict(outflow.mass_out),
                   "particle_steps_per_s": solver.particle_steps / wall if wall > 0 else 0.0})
    write_json(outdir / "run.json", report)
    checkpoint.remove()
    return {"metrics": {}, "run": report}


def flow_dataset(s, average, rho_water):
    """flow.nc: the window's mean field, its halves and how steady it is."""
    dx = s["dx"]
    whole, count = average.means([0, 1])
    halves = [average.means([k]) for k in (0, 1)]
    fraction = [c * dx**2 / (average.cell**2 * max(n, 1))
                for (_, c), n in zip(halves, average.samples)]
    worst, mean = steadiness(halves[0][0], halves[1][0], fraction, s["speed"])
    dims = ("z", "x")
    ds = xr.Dataset(coords={
        "x": ("x", average.centres(0), {"units": "m", "long_name": "x, cell centre (jet from +x)"}),
        "z": ("z", average.centres(1), {"units": "m", "long_name": "height, cell centre"}),
        "half": ("half", [1, 2], {"long_name": "half of the averaging window"}),
        "surface_x": ("surface_point", s["surface_x"], {"units": "m"}),
    })
    ds["surface_h"] = ("surface_point", s["surface_h"],
                       {"units": "m", "long_name": "coating surface height at surface_x"})
    for f, unit, name in (("u", "m/s", "water velocity along x"),
                          ("w", "m/s", "water velocity along z"), ("p", "Pa", "water pressure")):
        ds[f] = (dims, whole[f].T, {"units": unit, "long_name": f"time-mean {name}"})
        ds[f"{f}_halves"] = (("half",) + dims, np.stack([h[0][f].T for h in halves]),
                             {"units": unit, "long_name": f"{name}, mean of each half"})
    samples = max(int(average.samples.sum()), 1)
    ds["water_fraction"] = (dims, (count * dx**2 / (average.cell**2 * samples)).T,
                            {"units": "1", "long_name": "time fraction of the cell water fills"})
    ds.attrs.update(code_version=__version__, angle_deg=s["angle"], speed_m_s=s["speed"],
                    nozzle_diameter_m=s["nozzle_diameter"], standoff_m=s["standoff"],
                    dx_m=dx, cell_m=average.cell, duration_s=s["duration"],
                    average_from_s=average.t_start, samples=samples,
                    water_density_kg_m3=rho_water, half_width_m=s["half_width"],
                    steadiness_max=worst, steadiness_mean=mean,
                    steadiness_note="|change of the mean velocity between the window's halves| "
                                    "/ jet speed, over cells water fills >= half the time")
    return ds
