"""Stages of the two-scale model, each a pure function of (settings, input files) to
output files (docs/two-scale.md):

- `footprint_stage`: an AWJ run (run.json, config.yaml) -> footprint.nc: the grain
  arrivals, the Gaussian flux fitted to them and the abrasive mass flow under both
  readings of the concentration;
- `calibrate_stage`: the calibration case's footprints and impact_table.nc ->
  calibration.json: the efficiency eta that meets the named datum;
- `evolve_stage`: a footprint, the table and eta -> profiles.nc in the schema of the
  SPH profiles (criterion `two_scale`, experiment time and length), so the scaling,
  fit, claims and figure stages read it as they read the SPH's.
"""

import functools
import json
import math
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr
from omegaconf import OmegaConf

from awjpipe import __version__
from awjpipe.analysis.claims import crossings
from awjpipe.analysis.stages import InputError, analysis_settings
from awjpipe.config.checks import ConfigError, choice, integer, known_keys, number
from awjpipe.io.atomic import atomic_path, write_json
from awjpipe.io.datasets import read_dataset
from awjpipe.twoscale.evolution import Grid, Hamiltonian, Jet, evolve
from awjpipe.twoscale.footprint import (READINGS, abrasive_mass_flow, arrival_samples,
                                        effective_removal, footprint, nozzle_footprint)
from awjpipe.twoscale.library import removal_law

MODEL = "two_scale"
SOURCES = ("nozzle", "sph")
DATUMS = ("crossing_depth", "max_depth")
PROCESS_KEYS = {"footprint", "half_width", "cfl", "shadowing", "surface_3d",
                "coating_thickness", "calibration"}


def process_settings(cfg):
    """Validated process settings (conf/process), one-line errors naming the key."""
    cfg = dict(cfg)
    unknown = sorted(set(cfg) - PROCESS_KEYS)
    if unknown:
        raise ConfigError(f"process.{unknown[0]}: unknown key; allowed: {sorted(PROCESS_KEYS)}")
    cal = dict(cfg.get("calibration") or {})
    out = {**footprint_settings(cfg.get("footprint")),
           "half_width": number(cfg, "half_width", "process", low=0, low_open=True),
           "cfl": number(cfg, "cfl", "process", low=0, high=1, low_open=True),
           "shadowing": bool(cfg.get("shadowing", True)),
           "surface_3d": bool(cfg.get("surface_3d", True)),
           "coating_thickness": number(cfg, "coating_thickness", "process", low=0,
                                       low_open=True),
           "datum": choice(cal, "datum", "process.calibration", set(DATUMS)),
           "calibration_case": str(cal.get("case", "B")),
           "datum_time": number(cal, "time_s", "process.calibration", low=0, low_open=True),
           "datum_depth": number(cal, "depth_m", "process.calibration", low=0, low_open=True),
           "datum_angle": number(cal, "angle_deg", "process.calibration", low=0, high=90,
                                 default=90.0),
           "datum_source": str(cal.get("source", ""))}
    return out


def footprint_settings(cfg):
    """Validated process.footprint settings."""
    fp = dict(cfg or {})
    known_keys(fp, {"source", "reading", "min_arrivals"}, "process.footprint")
    return {"source": choice(fp, "source", "process.footprint", set(SOURCES)),
            "reading": choice(fp, "reading", "process.footprint", set(READINGS)),
            "min_arrivals": integer(fp, "min_arrivals", "process.footprint", low=2)}



def footprint_stage(run_dir, footprint_cfg, out_path):
    """footprint.nc of one AWJ run directory (footprint_cfg: process.footprint)."""
    st = footprint_settings(footprint_cfg)
    run_dir = Path(run_dir)
    for name in ("run.json", "config.yaml"):
        if not (run_dir / name).is_file():
            raise InputError(f"{run_dir / name}: missing")
    run = json.loads((run_dir / "run.json").read_text())
    mats = OmegaConf.to_container(OmegaConf.load(run_dir / "config.yaml"))["scene"]["materials"]
    if "grain_arrivals" not in run:
        raise InputError(f"{run_dir / 'run.json'}: has no grain_arrivals (made by an older "
                         "awjpipe; rerun the simulation)")
    r, speed, delta = arrival_samples(run["grain_arrivals"], run["angle_deg"])
    sph = footprint(r, speed, delta, run["speed_m_s"], run["nozzle_diameter_m"],
                    st["min_arrivals"])
    fp = sph if st["source"] == "sph" else nozzle_footprint(run["speed_m_s"],
                                                            run["nozzle_diameter_m"], "")
    flows = {reading: abrasive_mass_flow(run["concentration"], reading, run["speed_m_s"],
                                         run["nozzle_diameter_m"], mats["abrasive"]["density"],
                                         mats["water"]["density"]) for reading in READINGS}
    ds = xr.Dataset(coords={"arrival": ("arrival", np.arange(len(r)))})
    ds["r"] = ("arrival", r, {"units": "m", "long_name": "distance from the jet axis in its "
                              "plane, toward +x"})
    ds["speed"] = ("arrival", speed, {"units": "m/s", "long_name": "impact speed"})
    ds["delta"] = ("arrival", delta, {"units": "deg", "long_name": "impact angle minus the "
                                      "jet's angle"})
    ds["sample_speed"] = ("sample", fp["speeds"], {"units": "m/s", "long_name":
                                                   "speeds the process scale averages over"})
    ds["sample_delta"] = ("sample", fp["deltas"], {"units": "deg"})
    ds.attrs.update(code_version=__version__, run=Path(run_dir).name, source=fp["source"],
                    arrivals=sph["arrivals"], abrasive_in=run["count_in"]["abrasive"],
                    sigma_m=fp["sigma_m"], sigma_se_m=fp["sigma_se_m"], r0_m=fp["r0_m"],
                    sph_source=sph["source"], sph_sigma_m=sph["sigma_m"],
                    sph_sigma_se_m=sph["sigma_se_m"], sph_r0_m=sph["r0_m"],
                    angle_deg=run["angle_deg"], concentration=run["concentration"],
                    seed=run["seed"], speed_m_s=run["speed_m_s"],
                    nozzle_diameter_m=run["nozzle_diameter_m"],
                    abrasive_density_kg_m3=mats["abrasive"]["density"],
                    coating_density_kg_m3=run["coating_density_kg_m3"],
                    **{f"abrasive_mass_flow_{k}_kg_s": v for k, v in flows.items()},
                    reading=st["reading"], simulated_duration_s=run["simulated_duration_s"],
                    sph_dx_m=run["dx_m"])
    with atomic_path(out_path) as tmp:
        ds.to_netcdf(tmp, engine="h5netcdf")
    return ds


@dataclass
class Process:
    """What one evolution needs: the jet, its Hamiltonian and the grid."""
    jet: Jet
    hamiltonian: Hamiltonian
    grain_volume: float
    mass_flow: float
    coating_density: float


def process_model(fp, table, st):
    """Process (grain flux, removal per grain in m^3, ...) of one footprint dataset."""
    law, diameter = removal_law(table)
    grain_volume = math.pi * diameter**3 / 6.0
    alpha, ratio = effective_removal(law, fp["sample_speed"].values, fp["sample_delta"].values)
    removal = _Interpolated(alpha, ratio * grain_volume)
    mass_flow = fp.attrs[f"abrasive_mass_flow_{st['reading']}_kg_s"]
    grain_mass = fp.attrs["abrasive_density_kg_m3"] * grain_volume
    jet = Jet(fp.attrs["angle_deg"], mass_flow / grain_mass, fp.attrs["sigma_m"], fp.attrs["r0_m"])
    return Process(jet, Hamiltonian(removal, fp.attrs["angle_deg"]), grain_volume, mass_flow,
                   fp.attrs["coating_density_kg_m3"])


class _Interpolated:
    """V(alpha_deg) by linear interpolation of a fine table."""

    def __init__(self, alpha, values):
        self.alpha, self.values = np.asarray(alpha), np.asarray(values)

    def __call__(self, alpha_deg):
        return np.interp(alpha_deg, self.alpha, self.values)


def section_grid(st, dx):
    n = int(round(2.0 * st["half_width"] / dx))
    return Grid((np.arange(n) + 0.5) * dx - st["half_width"])


def calibrate_stage(footprint_paths, table, process_cfg, fidelity, analysis_cfg, out_path):
    """calibration.json: eta meeting the datum on the calibration case's section profiles."""
    st = process_settings(process_cfg)
    threshold = analysis_settings(analysis_cfg)["threshold"]
    models = [process_model(read_dataset(p), table, st) for p in footprint_paths]
    grid = section_grid(st, number(fidelity, "process_dx", "fidelity", low=0, low_open=True))
    t = st["datum_time"]

    @functools.cache   # the solver's last eta is measured again for its crossings
    def measure(eta):
        depths = [-evolve(grid, m.jet, m.hamiltonian, eta, [t], cfl=st["cfl"],
                          shadowing=st["shadowing"])[0][0] for m in models]
        depths = [np.maximum(d, 0.0) for d in depths]
        if st["datum"] == "max_depth":
            angles = [m.jet.angle_deg for m in models]
            if st["datum_angle"] not in angles:
                raise ConfigError(f"process.calibration.angle_deg: allowed one of the case's "
                                  f"angles {angles}, got {st['datum_angle']}")
            return float(depths[angles.index(st["datum_angle"])].max()), []
        found = []
        for i in range(len(depths)):
            for j in range(i + 1, len(depths)):
                for xc in crossings(grid.x, depths[i], depths[j], threshold):
                    found.append((xc, float(np.interp(xc, grid.x, depths[i]))))
        return (float(np.mean([d for _, d in found])) if found else math.nan), found

    t0 = time.perf_counter()
    eta, history = _solve_eta(measure, st["datum_depth"])
    value, found = measure(eta)
    result = {"eta": eta, "datum": st["datum"], "datum_depth_m": st["datum_depth"],
              "datum_time_s": t, "datum_source": st["datum_source"], "achieved_m": value,
              "crossings_x_m": [x for x, _ in found], "crossings_depth_m": [d for _, d in found],
              "iterations": history, "wall_time_s": time.perf_counter() - t0,
              "case": st["calibration_case"], "footprint": st["source"],
              "reading": st["reading"], "footprints": [str(p) for p in footprint_paths]}
    write_json(out_path, result)
    return result


def _solve_eta(measure, target, tol=1e-6, iterations=60):
    """eta with measure(eta) = target to `tol` (relative), the datum growing with eta
    (deeper pits everywhere): a bracket in log eta, then the Illinois method (regula
    falsi that halves the residual of an end kept twice in a row: Dowell and Jarratt,
    BIT 11, 1971) on log measure against log eta. The datum is close to a power of eta,
    so a few steps do what bisection took 21 for; while the lower end's value is
    undefined (no crossing yet) the step bisects."""
    lo, hi = 1e-16, None
    eta, history = 1e-9, []
    f_lo = math.nan   # log(measure / target) at lo, weighted by the Illinois halvings
    for _ in range(40):
        value = measure(eta)[0]
        history.append([eta, value])
        if math.isfinite(value) and value >= target:
            hi, f_hi = eta, math.log(value / target)
            break
        lo, f_lo = eta, _log_ratio(value, target)
        eta *= 10.0
    if hi is None:
        raise InputError(f"calibration: the datum ({target * 1e6:g} um) is not reached for eta "
                         f"up to {eta:.3g} (no crossing of the calibration case's profiles?)")
    if f_hi < tol:
        return hi, history
    replaced = None   # the end the last step replaced
    for _ in range(iterations):
        if hi / lo - 1.0 < tol:
            break
        a, b = math.log(lo), math.log(hi)
        u = b - f_hi * (b - a) / (f_hi - f_lo) if math.isfinite(f_lo) else 0.5 * (a + b)
        mid = math.exp(min(max(u, a + 1e-3 * (b - a)), b - 1e-3 * (b - a)))
        value = measure(mid)[0]
        history.append([mid, value])
        residual = _log_ratio(value, target)
        if math.isfinite(residual) and abs(residual) < tol:
            return mid, history
        if math.isfinite(value) and value >= target:
            hi, f_hi = mid, residual
            f_lo *= 0.5 if replaced == "hi" else 1.0
            replaced = "hi"
        else:
            lo, f_lo = mid, residual
            f_hi *= 0.5 if replaced == "lo" else 1.0
            replaced = "lo"
    return math.sqrt(lo * hi), history


def _log_ratio(value, target):
    """log(value / target); NaN where the value is undefined or not positive."""
    return math.log(value / target) if math.isfinite(value) and value > 0.0 else math.nan
