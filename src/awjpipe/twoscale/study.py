"""Speed against error of the two-scale model (the study's `two_scale` key;
`snakemake speed_vs_error`).

- `point_stage`: one variant (its impact table, settings) -> point.json: eta
  calibrated on its own settings, as the pipeline does, then case B's pits at the
  calibration time; per angle the depth, width, deepest point's x and removed volume,
  and the cost (the library's wall time plus the evolution's, 2 cores).
- `table_stage`: all points -> two_scale_table.csv: each metric's relative error
  against the reference (finest) variant at the same angle (the deepest point's x
  over the reference pit's width), the largest (the Pareto error), the Pareto front
  per angle and, for the default variant, whether depth, width and removed volume are
  within 10 %.
"""

import json
import time
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

from awjpipe.analysis.speed_vs_error import pareto_front
from awjpipe.config.compose import compose_config
from awjpipe.io.atomic import atomic_path, timing_path, write_json
from awjpipe.twoscale.pits import evolve_stage
from awjpipe.twoscale.stages import calibrate_stage

METRICS = ("max_depth", "width", "x_deepest", "removed_volume")
TARGET = 0.10


def variant_config(fidelity, variant):
    """The resolved config of a two-scale study variant (plan.two_scale_study_plan's):
    the study's fidelity, the variant's overrides of its library (fidelity, sph, scene
    and impact keys, so composed on the impact scene) and its evolution's CFL."""
    return compose_config(["scene=impact", f"fidelity={fidelity}", *variant["overrides"],
                           f"process.cfl={variant['cfl']}"])


def point_stage(table, footprints, cfg, point_path):
    out = Path(point_path).parent
    t0 = time.perf_counter()
    cal = calibrate_stage(footprints, table, cfg["process"], cfg["fidelity"], cfg["analysis"],
                          out / "calibration.json")
    rows = []
    for fp in footprints:
        run = out / "runs" / Path(fp).stem
        ds = evolve_stage(fp, table, out / "calibration.json", cfg["process"], cfg["fidelity"],
                          cfg["analysis"], "B", run / "profiles.nc", run / "profiles.csv")
        last = ds.isel(snapshot=-1)
        rows.append({"angle_deg": ds.attrs["angle_deg"],
                     **{k: float(last[f"{k}_two_scale"]) for k in METRICS[:3]},
                     "removed_volume": float(last["eroded_mass_two_scale"])
                     / ds.attrs["coating_density_kg_m3"]})
    with xr.open_dataset(table, engine="h5netcdf") as lib:
        spacings = int(lib.attrs["grain_spacings"])
    library_wall = json.loads(timing_path(table).read_text())["library_wall_time_s"]
    write_json(point_path, {"eta": cal["eta"], "library_wall_time_s": library_wall,
                            "evolution_wall_time_s": time.perf_counter() - t0,
                            "grain_spacings": spacings, "solid": cfg["sph"]["solid"],
                            "process_dx_m": cfg["fidelity"]["process_dx"],
                            "process_dx_3d_m": cfg["fidelity"]["process_dx_3d"],
                            "cfl": cfg["process"]["cfl"], "angles": rows})


def table_stage(point_paths, settings, csv_path):
    rows = []
    for path in point_paths:
        point = json.loads(Path(path).read_text())
        variant = Path(path).parent.name
        cost = point["library_wall_time_s"] + point["evolution_wall_time_s"]
        for angle in point["angles"]:
            rows.append({"variant": variant, **{k: v for k, v in point.items() if k != "angles"},
                         "wall_time_s": cost, **angle})
    t = pd.DataFrame(rows)
    ref = t[t["variant"] == settings["reference"]].set_index("angle_deg")
    for key in METRICS:
        target = t["angle_deg"].map(ref[key])
        scale = t["angle_deg"].map(ref["width"]) if key == "x_deepest" else target.abs()
        t[f"{key}_rel_error"] = (t[key] - target).abs() / scale.where(scale > 0)
    errors = t[[f"{k}_rel_error" for k in METRICS]]
    t["pareto_error"] = errors.max(axis=1)
    t["is_reference"] = t["variant"] == settings["reference"]
    t["is_default"] = t["variant"] == settings["default"]
    t["on_pareto_front"] = False
    for _, group in t[~t["is_reference"]].groupby("angle_deg"):
        t.loc[group.index, "on_pareto_front"] = pareto_front(group["wall_time_s"],
                                                             group["pareto_error"])
    gated = t[[f"{k}_rel_error" for k in ("max_depth", "width", "removed_volume")]].max(axis=1)
    t[f"within_{TARGET:.0%}"] = np.where(t["is_reference"], "reference",
                                         np.where(gated < TARGET, "holds", "does not hold"))
    with atomic_path(csv_path) as tmp:
        t.to_csv(tmp, index=False)
    return t
