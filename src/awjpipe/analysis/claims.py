"""The paper's conclusions, each checked against this run's data (physical
criterion, final snapshot unless stated). Every verdict is computed here."""

import json

import numpy as np
import pandas as pd
import xarray as xr

from awjpipe.io.atomic import atomic_path


def _open(path):
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        return ds.load()


def _by(ds, coord, var):
    last = ds.isel(snapshot=-1)
    keys = np.unique(ds[coord].values)
    return keys, np.array([float(last[var].values[ds[coord].values == k].mean()) for k in keys])


def _row(claim, holds, measured):
    return {"claim": claim, "verdict": "holds" if holds else "does not hold", "measured": measured}


def evaluate(case_a, case_b, case_c, fit):
    a, b, c, f = (_open(p) for p in (case_a, case_b, case_c, fit))
    rows = []
    angles, depth = _by(b, "angle", "max_depth_physical")
    _, width = _by(b, "angle", "width_physical")
    um = lambda v: ", ".join(f"{x * 1e6:.1f}" for x in v)  # noqa: E731
    rows.append(_row("depth rises with angle", bool(np.all(np.diff(depth) > 0)),
                     f"depth [µm] at {', '.join(f'{x:g}' for x in angles)} deg: {um(depth)}"))
    rows.append(_row("width falls with angle", bool(np.all(np.diff(width) < 0)),
                     f"width [µm]: {um(width)}"))
    cc = c.isel(run=0)
    d_t, w_t = cc["max_depth_physical"].values, cc["width_physical"].values
    rows.append(_row("depth and width grow with time (case C)",
                     bool(np.all(np.diff(d_t) >= 0) and np.all(np.diff(w_t) >= 0)
                          and d_t[-1] > d_t[0]),
                     f"depth [µm]: {um(d_t)}; width [µm]: {um(w_t)}"))
    x_deep = cc["x_deepest_physical"].values
    rows.append(_row("at 30 deg the deepest point moves toward the jet side (+x)",
                     bool(x_deep[-1] > x_deep[0]), f"x of deepest point [µm]: {um(x_deep)}"))
    ratio = float(cc["right_left_ratio_physical"].values[-1])
    rows.append(_row("at 30 deg the jet side erodes about 1.5 times the other",
                     bool(np.isfinite(ratio) and 1.2 <= ratio <= 1.8),
                     f"right/left eroded cross-section: {ratio:.2f}"))
    conc, d_c = _by(a, "concentration", "max_depth_physical")
    _, w_c = _by(a, "concentration", "width_physical")
    rows.append(_row("3 % abrasive gives a wider and deeper pit than 1 %",
                     bool(d_c[-1] > d_c[0] and w_c[-1] > w_c[0]),
                     f"depth [µm] {um(d_c)}, width [µm] {um(w_c)} at concentrations "
                     f"{', '.join(f'{x:g}' for x in conc)}"))
    r2 = f.attrs.get("depth_fit_r_squared", float("nan"))
    rows.append(_row("depth follows a 2nd-order fit in V_z", bool(r2 > 0.9), f"R² = {r2:.3f}"))
    rate = f["rate_mean"].values
    rows.append(_row("erosion rate rises with angle, as the fitted model does",
                     bool(np.all(np.diff(rate) > 0)),
                     f"rate [kg/s] {', '.join(f'{r:.3g}' for r in rate)}; fitted C = "
                     f"{f.attrs['C_fitted']:.3g} (paper 0.0065), R² = {f.attrs['r_squared']:.3f}"))
    rows.append({"claim": "profiles cross near a transition angle around 45 deg",
                 "verdict": "not evaluated", "measured": "no crossing test implemented yet"})
    return pd.DataFrame(rows)


def write_claims(table, csv_path, rst_path):
    with atomic_path(csv_path) as tmp:
        table.to_csv(tmp, index=False)
    lines = ["Paper conclusions against this run", "=" * 34, "",
             ".. list-table::", "   :header-rows: 1", "",
             "   * - claim", "     - verdict", "     - measured"]
    for _, r in table.iterrows():
        lines += [f"   * - {r['claim']}", f"     - {r['verdict']}", f"     - {r['measured']}"]
    with atomic_path(rst_path) as tmp:
        tmp.write_text("\n".join(lines) + "\n")
    return json.loads(table.to_json(orient="records"))
