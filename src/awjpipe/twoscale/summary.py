"""summary.csv of the two-scale model for the report: one row per quantity, with its
unit and what it compares with (docs/two-scale.md).

- eta beside Zeng-Kim's C (fitted to the two-scale rates, to SPH direct's, and the
  paper's 0.0065): how far the raw JH-2 fracture volume per impact is from removal;
- the coating removed per kilogram of abrasive at case B's last time, under the
  reading of the concentration the model used and the other one;
- the paper's time and length factors as outputs: the time factor is t_exp / t_sph,
  where t_sph is the time SPH direct's erosion rate (its paper criterion: its physical
  one erodes nothing) would need to remove the two-scale section's cross-section; the
  length factor is the two-scale width over SPH direct's (paper criterion), and the
  experiment's crossing points' separation over the two-scale profiles';
- the law and the footprint each angle used, the 3D centreline against the section,
  and the evolution's cost.
"""

import json
from pathlib import Path

import numpy as np
import pandas as pd

from awjpipe.analysis.stages import erosion_rate
from awjpipe.io.atomic import atomic_path, timing_path
from awjpipe.io.datasets import read_dataset

EXPERIMENT_CROSSING_SEPARATION = 900e-6   # m: (1600 - 700) um, paper sec. 3.1


def summary_stage(calibration, table, two_b, sph_b, two_fit, sph_fit, two_profiles, window,
                  out_path):
    cal = json.loads(Path(calibration).read_text())
    lib, two, sph = read_dataset(table), read_dataset(two_b), read_dataset(sph_b)
    zk_two, zk_sph = read_dataset(two_fit), read_dataset(sph_fit)
    rows = [("eta", cal["eta"], "1", f"fitted to {cal['datum']} = {cal['datum_depth_m'] * 1e6:g} "
             f"um at {cal['datum_time_s']:g} s ({cal['datum_source']}); achieved "
             f"{cal['achieved_m'] * 1e6:.3f} um"),
            ("zeng_kim_C_two_scale", zk_two.attrs["C_fitted"], "1",
             f"fitted to the two-scale rates, R^2 = {zk_two.attrs['r_squared']:.3f}"),
            ("zeng_kim_C_sph_direct", zk_sph.attrs["C_fitted"], "1",
             "fitted to SPH direct's rates (physical criterion, simulated time)"),
            ("zeng_kim_C_paper", 0.0065, "1", "the paper's, fitted to its SPH rates"),
            ("law", lib.attrs["law"], "-", f"V90 = {lib.attrs['V90']:.3g} +- "
             f"{lib.attrs['V90_std']:.2g}, n = {lib.attrs['n']:.3g} +- {lib.attrs['n_std']:.2g}, "
             f"k = {lib.attrs['k']:.3g} +- {lib.attrs['k_std']:.2g}, R^2 = "
             f"{lib.attrs['r_squared']:.3f} (power law; criterion {lib.attrs['criterion']})")]
    for path in two_profiles:
        p = read_dataset(path)
        a = p.attrs["angle_deg"]
        tag = f"case {p.attrs['case']}, {a:g} deg, {100 * p.attrs['concentration']:g} %"
        last = p.isel(snapshot=-1)
        per_kg = float(last["removal_per_abrasive_mass"])
        other = "mass" if p.attrs["reading"] == "number" else "number"
        per_kg_other = (per_kg * p.attrs["abrasive_mass_flow_kg_s"]
                        / p.attrs[f"abrasive_mass_flow_{other}_kg_s"])
        rows.append((f"removal_per_kg_abrasive[{tag}]", per_kg, "kg/kg",
                     f"at {float(last['time']):g} s, reading '{p.attrs['reading']}'; "
                     f"{per_kg_other:.3g} per kg under the '{other}' reading (same pits, "
                     f"calibrated eta)"))
        rows.append((f"footprint[{tag}]", p.attrs["sigma_m"], "m",
                     f"sigma of q(r) used: {p.attrs['footprint_source']}, offset "
                     f"{p.attrs['offset_m'] * 1e6:.1f} um; the SPH arrivals': "
                     f"{p.attrs['sph_footprint']}"))
        if "height_3d_centreline" in p:
            ratio = float(-last["height_3d_centreline"].min()) / max(
                float(last["max_depth_two_scale"]), 1e-300)
            rows.append((f"centreline_over_section[{tag}]", ratio, "1",
                         "3D surface's deepest point at y = 0 / the section's"))
        wall = json.loads(timing_path(path).read_text())
        rows.append((f"evolution_wall_time[{tag}]", wall["wall_time_section_s"]
                     + wall["wall_time_3d_s"], "s",
                     f"section {p.attrs['steps']} steps, 3D {p.attrs['steps_3d']} steps; "
                     f"max slope {p.attrs['max_slope']:.2f}, overhang {p.attrs['overhang']}, "
                     f"bond coat reached {p.attrs['reaches_bond_coat']}"))
    for k, angle in enumerate(two["angle"].values):
        t_exp = float(two["time"].values[-1])
        area = float(two.isel(run=k, snapshot=-1)[["eroded_area_left_two_scale",
                                                    "eroded_area_right_two_scale"]]
                     .to_array().sum())
        s = sph.isel(run=int(np.nonzero(sph["angle"].values == angle)[0][0]))
        rate = erosion_rate(s.assign_attrs(run=""), window, "paper") / float(
            two.attrs["coating_density_kg_m3"])
        # undefined (NaN) where SPH direct erodes nothing under the paper's criterion
        factor = t_exp * rate / area if rate > 0 and area > 0 else np.nan
        rows.append((f"time_factor[{angle:g} deg]", factor, "1",
                     "t_exp / the SPH time to remove the two-scale cross-section at SPH "
                     "direct's rate (paper criterion); the paper's 4.4e3"))
        w_sph = float(s.isel(snapshot=-1)["width_paper"])
        w_two = float(two.isel(run=k, snapshot=-1)["width_two_scale"])
        rows.append((f"length_factor[{angle:g} deg]", w_two / w_sph if w_sph > 0 else np.nan,
                     "1", "two-scale width / SPH direct's (paper criterion); the paper's 2.5"))
    left = [x for x in cal["crossings_x_m"] if x < 0]
    right = [x for x in cal["crossings_x_m"] if x > 0]
    if left and right:
        separation = float(np.mean(right) - np.mean(left))
        rows.append(("length_factor_from_crossings", EXPERIMENT_CROSSING_SEPARATION / separation,
                     "1", f"the experiment's crossings 900 um apart (700 and 1600 um) over the "
                     f"two-scale profiles' ({separation * 1e6:.0f} um, mean of each side); the "
                     f"paper's 2.5"))
    table_out = pd.DataFrame(rows, columns=["quantity", "value", "unit", "note"])
    with atomic_path(out_path) as tmp:
        table_out.to_csv(tmp, index=False)
    return table_out
