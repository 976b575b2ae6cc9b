"""The paper's conclusions, each checked against this run's data (final snapshot
unless stated), once per model (MODELS): SPH direct under the paper's density
criterion, SPH direct under the physical one, and the two-scale model at experiment
time. Every verdict is computed here.

A claim about a pit's shape needs a pit: where the pits it compares are no deeper
than the analysis depth threshold (10 um by default), the claim does not hold and
the row says so, rather than ranking sub-threshold depths that are surface noise."""

import json

import numpy as np
import pandas as pd
from awjpipe.io.atomic import atomic_path
from awjpipe.io.datasets import read_dataset


def _by(ds, coord, var):
    last = ds.isel(snapshot=-1)
    keys = np.unique(ds[coord].values)
    return keys, np.array([float(last[var].values[ds[coord].values == k].mean()) for k in keys])


def _row(claim, holds, measured):
    return {"claim": claim, "verdict": "holds" if holds else "does not hold", "measured": measured}


MODELS = {  # claims column: (files' model, criterion)
    "sph_paper": ("sph", "paper"),           # SPH direct, the paper's density criterion
    "sph_physical": ("sph", "physical"),     # SPH direct, D = 1 and detached
    "two_scale": ("two_scale", "two_scale"),  # the two-scale model at experiment time
    # ... with the ballistic footprint from the nozzle, where the pipeline's is tracked
    "two_scale_nozzle": ("two_scale_nozzle", "two_scale"),
}


def evaluate(case_a, case_b, case_c, fit, criterion="physical"):
    """The claims' verdicts under one criterion (a model's profiles and its fit)."""
    a, b, c, f = (read_dataset(p) for p in (case_a, case_b, case_c, fit))
    threshold = float(b.attrs.get("depth_threshold_m", 10e-6))
    rows = []
    angles, depth = _by(b, "angle", f"max_depth_{criterion}")
    _, width = _by(b, "angle", f"width_{criterion}")
    um = lambda v: ", ".join(f"{x * 1e6:.1f}" for x in v)  # noqa: E731

    def shape_row(claim, holds, measured, depths):
        if np.max(depths) <= threshold:
            return _row(claim, False, f"no pit deeper than {threshold * 1e6:g} µm; {measured}")
        return _row(claim, holds, measured)

    rows.append(shape_row("depth rises with angle", bool(np.all(np.diff(depth) > 0)),
                          f"depth [µm] at {', '.join(f'{x:g}' for x in angles)} deg: "
                          f"{um(depth)}", depth))
    rows.append(shape_row("width falls with angle", bool(np.all(np.diff(width) < 0)),
                          f"width [µm]: {um(width)}", depth))
    cc = c.isel(run=0)
    d_t, w_t = cc[f"max_depth_{criterion}"].values, cc[f"width_{criterion}"].values
    rows.append(shape_row("depth and width grow with time (case C)",
                          bool(np.all(np.diff(d_t) >= 0) and np.all(np.diff(w_t) >= 0)
                               and d_t[-1] > d_t[0]),
                          f"depth [µm]: {um(d_t)}; width [µm]: {um(w_t)}", d_t))
    x_deep = cc[f"x_deepest_{criterion}"].values
    rows.append(shape_row("at 30 deg the deepest point moves toward the jet side (+x)",
                          bool(x_deep[-1] > x_deep[0]), f"x of deepest point [µm]: {um(x_deep)}",
                          d_t))
    ratio = float(cc[f"right_left_ratio_{criterion}"].values[-1])
    rows.append(shape_row("at 30 deg the jet side erodes about 1.5 times the other",
                          bool(np.isfinite(ratio) and 1.2 <= ratio <= 1.8),
                          f"right/left eroded cross-section: {ratio:.2f}", d_t))
    conc, d_c = _by(a, "concentration", f"max_depth_{criterion}")
    _, w_c = _by(a, "concentration", f"width_{criterion}")
    rows.append(shape_row("3 % abrasive gives a wider and deeper pit than 1 %",
                          bool(d_c[-1] > d_c[0] and w_c[-1] > w_c[0]),
                          f"depth [µm] {um(d_c)}, width [µm] {um(w_c)} at concentrations "
                          f"{', '.join(f'{x:g}' for x in conc)}", d_c))
    r2 = f.attrs.get("depth_fit_r_squared", float("nan"))
    rows.append(shape_row("depth follows a 2nd-order fit in V_z", bool(r2 > 0.9),
                          f"R² = {r2:.3f}", depth))
    rate = f["rate_mean"].values
    rows.append(_row("erosion rate rises with angle, as the fitted model does",
                     bool(np.all(np.diff(rate) > 0)),
                     f"rate [kg/s] {', '.join(f'{r:.3g}' for r in rate)}; fitted C = "
                     f"{f.attrs['C_fitted']:.3g} (paper 0.0065), R² = {f.attrs['r_squared']:.3f}"))
    rows.append(_crossing_row(b, criterion))
    return pd.DataFrame(rows)


def evaluate_models(files):
    """One verdict and one measurement column per model of MODELS; `files` maps each
    model's file set ("sph", "two_scale") to its (case A, case B, case C, fit) paths,
    the fit taken under that column's criterion where the mapping gives one per
    column (key "<column>"); a model with no files has no column."""
    table = None
    for column, (source, criterion) in MODELS.items():
        paths = files.get(column) or files.get(source)
        if paths is None:   # a model the run did not compute
            continue
        result = evaluate(*paths, criterion=criterion).rename(
            columns={"verdict": f"verdict_{column}", "measured": f"measured_{column}"})
        table = result if table is None else table.merge(result, on="claim", sort=False)
    return table


def crossings(x, d_a, d_b, threshold):
    """x where two depth profiles cross, inside the pit (either deeper than threshold)."""
    diff = d_a - d_b
    inside = np.maximum(d_a, d_b) > threshold
    out = []
    # between successive points where the profiles differ (a touch at a grid point counts)
    signed = np.nonzero(inside & (diff != 0.0))[0]
    for k, m in zip(signed[:-1], signed[1:]):
        if diff[k] * diff[m] < 0 and inside[k:m + 1].all():
            out.append(x[k] - diff[k] * (x[m] - x[k]) / (diff[m] - diff[k]))
    return out


PAPER_CROSSINGS_M = ((700e-6, 120e-6), (1600e-6, 120e-6))   # paper sec. 3.1, (x, depth)


def _crossing_row(b, criterion, tolerance=0.25):
    """Paper sec. 3.1: the profiles of all angles "coincide at coordinates around
    (700 um, 120 um), and (1600 um, 120 um)", a point on each flank. Holds when every
    pair of final profiles crosses on both sides of the jet axis and each crossing lies
    within `tolerance` of the paper's point: its depth within 25 % of 120 um, its x
    within 25 % of the points' separation (900 um) of the paper's point, taken
    relative to the midpoint of the two (the paper's x has another origin)."""
    claim = "profiles cross near a transition angle around 45 deg"
    last = b.isel(snapshot=-1)
    x = b["x_experiment"].values
    depth = np.maximum(-last[f"height_{criterion}"].values, 0.0)   # (run, x)
    angles = b["angle"].values
    threshold = float(b.attrs.get("depth_threshold_m", 10e-6))
    flat = [f"{a:g}" for a, d in sorted(zip(angles, depth), key=lambda p: p[0])
            if d.max() <= threshold]
    if flat:
        return _row(claim, False, f"no pit deeper than {threshold * 1e6:g} µm at "
                                  f"{', '.join(flat)} deg: no profiles to cross")
    (x_left, d_left), (x_right, d_right) = PAPER_CROSSINGS_M
    half = 0.5 * (x_right - x_left)
    target = {"left": (-half, d_left), "right": (half, d_right)}
    sides = {"left": [], "right": []}
    missing = []
    for i in range(len(angles)):
        for j in range(i + 1, len(angles)):
            xs = np.array(crossings(x, depth[i], depth[j], threshold))
            for side, sel in (("left", xs < 0), ("right", xs > 0)):
                if sel.any():
                    xc = float(xs[sel][0])
                    sides[side].append((xc, float(np.interp(xc, x, depth[i]))))
                else:
                    missing.append(f"{angles[i]:g}/{angles[j]:g} {side}")
    near = all(abs(xc - target[s][0]) <= tolerance * 2 * half
               and abs(dc - target[s][1]) <= tolerance * target[s][1]
               for s in sides for xc, dc in sides[s])
    holds = not missing and near
    text = "; ".join(f"{s}: crossings at (x, depth) = "
                     f"{', '.join(f'({xc * 1e6:.0f}, {dc * 1e6:.0f})' for xc, dc in sides[s])} µm"
                     f" (paper ({target[s][0] * 1e6:+.0f}, {target[s][1] * 1e6:.0f}) µm about "
                     f"the midpoint)" for s in sides)
    if missing:
        text += f"; pairs that do not cross: {', '.join(missing)}"
    return _row(claim, holds, text + f"; tolerance {tolerance:.0%} of depth and separation")


def with_fractions(table, fractions, column="two_scale"):
    """The table with, for one column's model, the fraction of bootstrap draws in which
    each claim holds and the number of draws ({claim: (fraction, draws)})."""
    table = table.copy()
    table[f"holds_fraction_{column}"] = [fractions[c][0] if c in fractions else np.nan
                                         for c in table["claim"]]
    table[f"draws_{column}"] = [fractions[c][1] if c in fractions else 0 for c in table["claim"]]
    return table


def _cell(r, column):
    text = r[f"verdict_{column}"]
    if f"holds_fraction_{column}" in r and r[f"draws_{column}"] > 0:
        text += (f" (holds in {100 * r[f'holds_fraction_{column}']:.0f} % of "
                 f"{r[f'draws_{column}']} draws)")
    return f"{text}: {r[f'measured_{column}']}"


def write_claims(table, csv_path, rst_path):
    with atomic_path(csv_path) as tmp:
        table.to_csv(tmp, index=False)
    columns = [c[len("verdict_"):] for c in table.columns if c.startswith("verdict_")]
    lines = ["Paper conclusions against this run, one verdict per model", "=" * 56, "",
             ".. list-table::", "   :header-rows: 1", "", "   * - claim"]
    lines += [f"     - {c}" for c in columns]
    for _, r in table.iterrows():
        lines.append(f"   * - {r['claim']}")
        lines += [f"     - {_cell(r, c)}" for c in columns]
    with atomic_path(rst_path) as tmp:
        tmp.write_text("\n".join(lines) + "\n")
    return json.loads(table.to_json(orient="records"))
