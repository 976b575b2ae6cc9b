"""Speed against error (conf/study/*.yaml, `snakemake speed_vs_error`).

- `point_stage`: one variant's run directory -> point.json: its cost (wall time,
  steps, particle-steps) and the final-snapshot pit metrics (physical criterion), or,
  when the guards stopped it (stopped.json), the message. A stopped run is a result
  of the study (that choice is unstable), not a failed job.
- `table_stage`: all points -> table.csv / table.nc: per point the relative error of
  each metric against the reference (finest) run and against the variant's baseline
  at the same angle, the largest of them (the Pareto error), Pareto-front membership
  and a Richardson estimate of the converged value from the three finest spacings;
  plus reductions.csv: each reduction the fidelity levels name (conf/fidelity
  `reductions`) beside the error its study variant measured, and summary.csv: the
  default fidelity's errors, Pareto membership and the 10 % verdict per angle, beside
  the seed scatter (the largest error of a `seed` variant against the default: which
  grains the draw sends). A variant of another scene (one grain, no drawn abrasive) is
  measured against the finest run of that scene (its `reference`), stays off the
  Pareto front and has its own Richardson estimate from its ladder.
  Each point also carries the errors of the study's verification scenes run with
  its numerics (`verification_columns`).

Relative errors are |f - f_ref| / |f_ref|; where the reference value is 0 (no pit:
width and eroded mass vanish when nothing is removed) the relative error is
undefined (NaN) and the absolute error is reported instead. A pit is a maximum depth
above the analysis depth threshold (10 um): shallower "depths" are surface noise of
a fraction of a spacing, so depth and the deepest point's x have no relative error
unless both runs have a pit. The deepest point's x has no natural scale of its own:
its error is |x - x_ref| / nozzle diameter.
"""

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

from awjpipe.analysis.profiles import link_graph
from awjpipe.analysis.stages import profiles_stage, read_snapshots
from awjpipe.io.atomic import atomic_path, write_json
from awjpipe.sph.neighbours import cluster_labels

METRICS = {  # name: (units, long name)
    "max_depth": ("m", "maximum pit depth (physical criterion)"),
    "width": ("m", "pit width (physical criterion)"),
    "x_deepest": ("m", "x of the deepest point"),
    "eroded_mass": ("kg/m in 2D, kg in 3D", "eroded coating mass"),
    "damage_depth": ("m", "depth of the deepest fully damaged (D = 1) coating particle "
                     "joined to the surface through fully damaged coating"),
    "damaged_mass": ("kg/m in 2D, kg in 3D", "coating mass weighted by damage D"),
}
MASS_METRICS = ("eroded_mass", "damaged_mass")   # 2D and 3D masses are not comparable


def damage_depth(snap, dx):
    """Depth below the original surface (z = 0) [m] of the deepest coating particle with
    D = 1 that a chain of D = 1 coating particles (links of 1.5 dx) joins to one in the
    top 1.5 dx. Fracture the stress waves open elsewhere (at the clamped bottom under a
    normal jet) is not the jet's damage front."""
    up = snap.dim - 1
    broken = (snap.material == snap.coating) & (snap.damage >= 1.0)
    if not broken.any():
        return 0.0
    link = 1.5 * dx
    _, xs, nbr, nnb = link_graph(snap.position[broken, : snap.dim], link)
    labels = cluster_labels(xs, nbr, nnb, link)
    z = xs[:, up]
    joined = np.isin(labels, labels[z > -link])
    return float(max(0.0, -z[joined].min())) if joined.any() else 0.0


def point_stage(run_dir, analysis_cfg, point_path, profiles_dir):
    """point.json of one variant's run directory (awjpipe-simulate --record-stop), with
    the run's profiles in profiles_dir."""
    run_dir, profiles_dir = Path(run_dir), Path(profiles_dir)
    profiles_dir.mkdir(parents=True, exist_ok=True)   # empty for a stopped run
    if (run_dir / "stopped.json").is_file():
        message = json.loads((run_dir / "stopped.json").read_text())["message"]
        write_json(point_path, {"status": "stopped", "message": message})
        return
    run = json.loads((run_dir / "run.json").read_text())
    last = profiles_stage(run_dir, analysis_cfg, profiles_dir / "profiles.nc",
                          profiles_dir / "profiles.csv").isel(snapshot=-1)
    point = {"status": "ok", "wall_time_s": run["wall_time_s"], "steps": run["steps"],
             "particle_steps": run["particle_steps_per_s"] * run["wall_time_s"],
             "particles": run["particles"], "dim": run["dim"], "dx_m": run["dx_m"],
             "nozzle_diameter_m": run["nozzle_diameter_m"],
             "simulated_duration_s": run["simulated_duration_s"],
             "min_pair_distance_dx": run["diagnostics"]["min_pair_distance_dx"],
             "energy_closure_rel_error": run["energy_J"]["closure_rel_error"],
             "damage_depth": damage_depth(read_snapshots(run_dir / "particles.h5")[-1],
                                          run["dx_m"]),
             "damaged_mass": run["damage_weighted_coating_mass_kg"]}
    for key in ("max_depth", "width", "x_deepest", "eroded_mass"):
        point[key] = float(last[f"{key}_physical"])
    write_json(point_path, point)


def _rel(value, ref):
    if not (math.isfinite(value) and math.isfinite(ref)) or ref == 0.0:
        return math.nan
    return abs(value - ref) / abs(ref)


def richardson(coarse, medium, fine, ratio=2.0):
    """(order p, extrapolated value) from three values at spacings r^2 h, r h, h;
    NaN when the differences do not shrink monotonically."""
    d1, d2 = medium - coarse, fine - medium
    if d1 == 0.0 or d2 == 0.0 or d1 * d2 < 0.0 or abs(d2) >= abs(d1):
        return math.nan, math.nan
    p = math.log(abs(d1) / abs(d2)) / math.log(ratio)
    return p, fine + d2 / (ratio**p - 1.0)


def pareto_front(cost, error):
    """True for points no other point beats in both cost and error (NaN error: off)."""
    cost, error = np.asarray(cost, float), np.asarray(error, float)
    on = np.isfinite(error) & np.isfinite(cost)
    front = np.zeros(len(cost), bool)
    for i in np.nonzero(on)[0]:
        better = on & (cost <= cost[i]) & (error <= error[i]) & ((cost < cost[i]) | (error < error[i]))
        front[i] = not better.any()
    return front


def table_stage(plan_points, study, point_paths, out_dir, reductions=None,
                depth_threshold=10e-6, checks=None):
    """table.csv, table.nc, reductions.csv and summary.csv from the points of one
    study plan; `depth_threshold` [m] is the shallowest pit; `checks` maps each
    verification id of the plan to its metrics.json content."""
    out_dir = Path(out_dir)
    rows = []
    for point, path in zip(plan_points, point_paths):
        row = {k: v for k, v in point.items() if k != "verification"}
        row.update(verification_columns(point.get("verification") or {}, checks or {}))
        rows.append({**row, **json.loads(Path(path).read_text())})
    t = pd.DataFrame(rows)
    for key in [*METRICS, "dim", "dx_m", "nozzle_diameter_m", "wall_time_s", "message"]:
        if key not in t:
            t[key] = np.nan
    ok = t["status"] == "ok"
    t["is_default"] = t["variant"] == study["default"]
    t["is_reference"] = t["variant"] == t["reference"]
    by_variant = t[ok].set_index(["variant", "angle_deg"])

    def other(row, against, key):
        name = row["reference"] if against == "reference" else row["baseline"]
        return by_variant[key].get((name, row["angle_deg"]), math.nan)

    for key in METRICS:
        for against in ("reference", "baseline"):
            rel, absolute = [], []
            for _, row in t.iterrows():
                value, target = (row[key] if row["status"] == "ok" else math.nan,
                                 other(row, against, key))
                if key in MASS_METRICS and row["dim"] != other(row, against, "dim"):
                    value = math.nan
                pits = (row["max_depth"] > depth_threshold
                        and other(row, against, "max_depth") > depth_threshold)
                if key == "x_deepest":
                    rel.append(abs(value - target) / row["nozzle_diameter_m"] if pits
                               else math.nan)
                elif key == "max_depth":
                    rel.append(_rel(value, target) if pits else math.nan)
                else:
                    rel.append(_rel(value, target))
                absolute.append(abs(value - target))
            t[f"{key}_rel_error_vs_{against}"] = rel
            t[f"{key}_abs_error_vs_{against}"] = absolute
    errors = t[[f"{k}_rel_error_vs_reference" for k in METRICS]]
    t["pareto_error"] = errors.max(axis=1, skipna=True)
    t["pareto_error_metrics"] = errors.notna().apply(
        lambda r: ",".join(k for k, v in zip(METRICS, r) if v), axis=1)
    # the front compares like with like: runs of the study's scene and of the reference's
    # dimension (a 3D run's masses are per run, a 2D run's per metre: fewer metrics)
    study_ref = ok & (t["variant"] == study["reference"])
    ref_dim = t.loc[study_ref, "dim"]
    t["pareto_comparable"] = (ok & (t["reference"] == study["reference"])
                              & (t["dim"] == (ref_dim.iloc[0] if len(ref_dim) else np.nan)))
    t["on_pareto_front"] = False
    for angle, group in t[t["pareto_comparable"]].groupby("angle_deg"):
        t.loc[group.index, "on_pareto_front"] = pareto_front(group["wall_time_s"],
                                                             group["pareto_error"])
    t = _richardson_columns(t)
    out_dir.mkdir(parents=True, exist_ok=True)
    with atomic_path(out_dir / "table.csv") as tmp:
        t.to_csv(tmp, index=False)
    ds = xr.Dataset.from_dataframe(t.drop(columns=["overrides", "message"], errors="ignore")
                                   .rename_axis("point"))
    for key, (units, long_name) in METRICS.items():
        ds[key].attrs.update(units=units, long_name=long_name)
    ds.attrs.update(study=study["name"], reference=study["reference"], default=study["default"],
                    depth_threshold_m=depth_threshold,
                    note="relative errors are NaN where the reference value is 0, and for "
                         "depth and x_deepest unless both runs have a pit deeper than "
                         "depth_threshold_m")
    with atomic_path(out_dir / "table.nc") as tmp:
        ds.to_netcdf(tmp, engine="h5netcdf")
    _reductions_table(t, reductions or {}, out_dir / "reductions.csv")
    _default_summary(t, out_dir / "summary.csv", study["default"])
    return t


def verification_columns(verification, checks):
    """verify_<scene>_status and verify_<scene>_<metric>_rel_error of one point, from
    the verification runs with its numerics ({scene: verification id})."""
    columns = {}
    for scene, check in sorted(verification.items()):
        result = checks[check]
        columns[f"verify_{scene}_status"] = "stopped" if "stopped" in result else "ok"
        for name, m in sorted(result.get("metrics", {}).items()):
            if "rel_error" in m:
                columns[f"verify_{scene}_{name}_rel_error"] = m["rel_error"]
    return columns


def _default_summary(t, path, default, target=0.10):
    """Per angle: the default fidelity's errors against the finest run, its place on
    the Pareto front, whether depth, width and eroded mass are within `target`
    (undefined where the finest run has no pit: relative error NaN), and the seed
    scatter: the largest error against the default of a run that differs only in
    its seed (NaN without such runs)."""
    rows = []
    for _, row in t[t["is_default"]].iterrows():
        errors = {k: row[f"{k}_rel_error_vs_reference"] for k in METRICS}
        seeds = t[(t["ladder"] == "seed") & (t["baseline"] == default)
                  & (t["angle_deg"] == row["angle_deg"])]
        scatter = {f"{k}_seed_scatter": seeds[f"{k}_rel_error_vs_baseline"].max()
                   for k in METRICS}
        gated = [errors[k] for k in ("max_depth", "width", "eroded_mass")]
        verdict = ("undefined (no pit in this run or the finest)" if any(np.isnan(gated)) else
                   "holds" if max(gated) < target else "does not hold")
        rows.append({"angle_deg": row["angle_deg"], "variant": row["variant"],
                     "status": row["status"], "wall_time_s": row["wall_time_s"],
                     "on_pareto_front": bool(row["on_pareto_front"]),
                     **{f"{k}_rel_error": v for k, v in errors.items()},
                     f"depth_width_eroded_mass_within_{target:.0%}": verdict,
                     "seed_runs": len(seeds), **scatter,
                     **{c: row[c] for c in t.columns if c.startswith("verify_")}})
    with atomic_path(path) as tmp:
        pd.DataFrame(rows).to_csv(tmp, index=False)


def _richardson_columns(t):
    """Richardson estimate per angle and metric from the three finest 2D spacings of the
    ladder that holds each reference run, given to every row measured against it."""
    for key in METRICS:
        t[f"{key}_richardson"] = math.nan
        t[f"{key}_richardson_order"] = math.nan
    ok = t["status"] == "ok"
    for reference in t["reference"].unique():
        ladder = t.loc[t["variant"] == reference, "ladder"].iloc[0]
        spacing = t[ok & (t["ladder"] == ladder) & (t["reference"] == reference)]
        for angle, group in spacing.groupby("angle_deg"):
            g = group.sort_values("dx_m", ascending=False).tail(3)
            dx = g["dx_m"].to_numpy()
            if len(g) < 3 or not np.allclose(dx[:-1] / dx[1:], 2.0, rtol=1e-6):
                continue
            rows = (t["angle_deg"] == angle) & (t["reference"] == reference)
            for key in METRICS:
                p, value = richardson(*g[key].to_numpy())
                t.loc[rows, f"{key}_richardson"] = value
                t.loc[rows, f"{key}_richardson_order"] = p
    return t


def _reductions_table(t, reductions, path):
    """Each fidelity's named reductions with the error its study variant measured."""
    rows = []
    for fidelity, named in sorted(reductions.items()):
        for variant, text in (named or {}).items():
            hit = t[t["variant"] == variant]
            for _, row in (hit.iterrows() if len(hit) else [(None, None)]):
                rows.append({"fidelity": fidelity, "reduction": text, "variant": variant,
                             "angle_deg": None if row is None else row["angle_deg"],
                             "measured": row is not None and row["status"] == "ok",
                             **{f"{k}_rel_error_vs_{against}":
                                (None if row is None else row[f"{k}_rel_error_vs_{against}"])
                                for against in ("reference", "baseline") for k in METRICS}})
    with atomic_path(path) as tmp:
        pd.DataFrame(rows).to_csv(tmp, index=False)
