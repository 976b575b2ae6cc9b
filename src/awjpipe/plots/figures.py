"""One function per figure of the report. Every axis names its quantity, unit and
scale (simulation or experiment); ensembles show their spread."""

import json
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402

UM = 1e6


def _open(path):
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        return ds.load()


def _jet_arrow(ax, angle_deg):
    a = np.radians(angle_deg)
    ax.annotate("", xy=(0.5, 0.95), xytext=(0.5 + 0.12 * np.cos(a), 0.95 + 0.12 * np.sin(a)),
                xycoords="axes fraction", arrowprops={"arrowstyle": "->", "color": "k"})
    ax.text(0.52 + 0.12 * np.cos(a), 0.93, "jet", transform=ax.transAxes, fontsize=8)


def _profile_axes(ax, title):
    ax.set_xlabel("x at experiment scale [µm] (x sim x length factor)")
    ax.set_ylabel("surface height, simulation scale [µm]")
    ax.set_title(title)
    ax.axhline(0.0, color="0.7", lw=0.8)
    ax.legend(fontsize=8)


LABELS = {"deg": lambda v: f"{v:g}°", "percent": lambda v: f"{100 * v:g} % abrasive"}


def profiles_by(scaled_nc, out, by, label, title, criterion="physical"):
    """Final-snapshot profiles of a case, one line per value of `by` (mean over seeds);
    `label` names a formatter in LABELS."""
    label = LABELS[label]
    ds = _open(scaled_nc)
    fig, ax = plt.subplots(figsize=(6, 3.5))
    for value in np.unique(ds[by].values):
        sel = ds.isel(run=np.nonzero(ds[by].values == value)[0], snapshot=-1)
        h = sel[f"height_{criterion}"]
        mean = h.mean("run")
        ax.plot(ds["x_experiment"] * UM, mean * UM, label=label(value))
        if sel.sizes["run"] > 1:
            ax.fill_between(ds["x_experiment"] * UM, (mean - h.std("run")) * UM,
                            (mean + h.std("run")) * UM, alpha=0.2)
    _jet_arrow(ax, float(ds["angle"].values.min()))
    _profile_axes(ax, title)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def profiles_in_time(scaled_nc, out, criterion="physical"):
    """Case C: the profile at each snapshot with its deepest point marked."""
    ds = _open(scaled_nc).isel(run=0)
    fig, ax = plt.subplots(figsize=(6, 3.5))
    for k in range(ds.sizes["snapshot"]):
        snap = ds.isel(snapshot=k)
        t_min = float(snap["time_experiment"]) / 60.0
        line, = ax.plot(ds["x_experiment"] * UM, snap[f"height_{criterion}"] * UM,
                        label=f"{t_min:.2f} min (sim {float(snap['time']) * 1e6:.2f} µs)")
        ax.plot(float(snap[f"x_deepest_{criterion}"]) * ds.attrs.get("length_factor", 1) * UM,
                -float(snap[f"max_depth_{criterion}"]) * UM, "v", color=line.get_color())
    _jet_arrow(ax, float(ds["angle"]))
    _profile_axes(ax, "Pit profiles in time, 30°, 1 % (case C); v = deepest point")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def depth_vs_vz(fit_nc, out):
    ds = _open(fit_nc)
    vz = 300.0 * np.sin(np.radians(ds["angle"].values))
    fig, ax = plt.subplots(figsize=(4.5, 3.5))
    ax.errorbar(vz, ds["depth_mean"] * UM, yerr=ds["depth_std"] * UM, fmt="o", label="SPH")
    if "depth_fit_coefficients" in ds.attrs:
        c = json.loads(ds.attrs["depth_fit_coefficients"])
        grid = np.linspace(vz.min(), vz.max(), 100)
        ax.plot(grid, (c[0] + c[1] * grid + c[2] * grid**2) * UM,
                label=f"2nd-order fit, R² = {ds.attrs['depth_fit_r_squared']:.3f}")
    ax.set_xlabel("vertical velocity component V_z = v sin α [m/s]")
    ax.set_ylabel("max pit depth, simulation scale [µm]")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def erosion_rate_vs_angle(fit_nc, out):
    ds = _open(fit_nc)
    fig, ax = plt.subplots(figsize=(4.5, 3.5))
    ax.errorbar(ds["angle"], ds["rate_mean"], yerr=ds["rate_std"], fmt="o",
                label="SPH (2D rate x nozzle diameter)")
    ax.plot(ds["angle_curve"], ds["rate_model_curve"], "-",
            label=f"Zeng-Kim, C = {ds.attrs['C_fitted']:.3g} (paper 0.0065), "
                  f"β: {ds.attrs['beta_reading']}")
    ax.set_xlabel("incidence angle α from the surface [deg]")
    ax.set_ylabel("erosion rate, simulation time [kg/s]")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def verification_summary(metrics_paths, out):
    names, errors, passed = [], [], []
    for path in metrics_paths:
        data = json.loads(open(path).read())
        for key, m in data["metrics"].items():
            if "rel_error" in m:
                names.append(f"{data['scene']}: {key}")
                errors.append(max(m["rel_error"], 1e-16))
                passed.append(m["passed"])
    fig, ax = plt.subplots(figsize=(7.5, 0.35 * len(names) + 1.4))
    ax.barh(names, errors, color=["tab:green" if p else "tab:red" for p in passed])
    ax.set_xscale("log")
    ax.set_xlabel("relative error against the closed form [-], or the value itself where\n"
                  "the closed form is 0 (slip: q, particles); green: within tolerance")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def speed_vs_error(table_csv, out, floor=1e-4):
    """Wall time against the largest relative error vs the finest run, one panel per
    angle; Pareto front joined, default fidelity starred, stopped runs as x at the top.
    Only the runs of the default's scene (variants of another scene, e.g. one grain,
    are in `convergence`)."""
    import pandas as pd
    t = pd.read_csv(table_csv)
    t = t[t["reference"] == t.loc[t["is_default"], "reference"].iloc[0]]
    angles = sorted(t["angle_deg"].unique())
    fig, axes = plt.subplots(1, len(angles), figsize=(5.5 * len(angles), 4.5), squeeze=False)
    for ax, angle in zip(axes[0], angles):
        g = t[t["angle_deg"] == angle]
        ok = (g["status"] == "ok") & ~g["is_reference"]
        err = g["pareto_error"].clip(lower=floor)
        same = ok & g["pareto_comparable"]
        ax.scatter(g.loc[same, "wall_time_s"], err[same], c="tab:blue", s=18, label="variant")
        other = ok & ~g["pareto_comparable"]
        ax.scatter(g.loc[other, "wall_time_s"], err[other], marker="s", facecolors="none",
                   edgecolors="tab:blue", s=30,
                   label="other dimension (depth metrics only, off the front)")
        front = g[ok & g["on_pareto_front"]].sort_values("wall_time_s")
        ax.step(front["wall_time_s"], front["pareto_error"].clip(lower=floor), where="post",
                color="tab:orange", label="Pareto front")
        for _, row in g[ok].iterrows():
            ax.annotate(row["variant"], (row["wall_time_s"], max(row["pareto_error"], floor)),
                        fontsize=6, xytext=(3, 2), textcoords="offset points")
        default = g[g["is_default"] & (g["status"] == "ok")]
        ax.scatter(default["wall_time_s"], default["pareto_error"].clip(lower=floor), marker="*",
                   s=160, c="tab:red", zorder=3, label="default fidelity")
        ref = g[g["is_reference"] & (g["status"] == "ok")]
        for w in ref["wall_time_s"]:
            ax.axvline(w, color="grey", ls=":", label="reference (finest) run")
        stopped = g[g["status"] != "ok"]
        if len(stopped):
            top = float(err[ok].max()) * 2 if ok.any() else 1.0
            left = float(g.loc[ok, "wall_time_s"].min()) if ok.any() else 1.0
            ax.scatter([left] * len(stopped), [top] * len(stopped), marker="x", c="k",
                       label="stopped by the guards: " + ", ".join(stopped["variant"]))
        if not np.isfinite(g.loc[ok, "pareto_error"]).any():
            # the finest run has no pit and no damage here: no relative error exists
            ax.text(0.5, 0.5, "no relative error defined:\nthe finest run has no pit and no "
                    "damage at this angle", transform=ax.transAxes, ha="center", fontsize=8)
            ax.set_ylim(floor, 10.0)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time on 2 cores [s]")
        ax.set_ylabel(f"largest relative error vs finest run [-] (floor {floor:g})")
        ax.set_title(f"{angle:g} deg, 1 % abrasive (simulation scale)", fontsize=9)
        ax.legend(fontsize=6, loc="lower left")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def convergence(table_csv, out, metrics=("damage_depth", "damaged_mass")):
    """Each spacing ladder of the study (the default's scene and, e.g., one grain of
    fixed size): `metrics` of the final snapshot against the particle spacing, per
    angle, with the runs that differ only in their seed as open circles; the Richardson
    estimate (where three spacings allow one) dashed."""
    import pandas as pd
    t = pd.read_csv(table_csv)
    ladder_of = dict(zip(t["variant"], t["ladder"]))
    seeds = t[(t["ladder"] == "seed") & (t["status"] == "ok")]
    t = t[t["ladder"].isin(t.loc[t["is_reference"], "ladder"]) & (t["dim"] != 3)]
    fig, axes = plt.subplots(1, len(metrics), figsize=(5.5 * len(metrics) + 3.5, 4.2),
                             squeeze=False)
    for ax, key in zip(axes[0], metrics):
        scale, unit = (UM, "µm") if key.endswith("depth") else (1.0, "kg/m")
        for n, ((ladder, angle), g) in enumerate(t.groupby(["ladder", "angle_deg"])):
            stopped = g.loc[g["status"] != "ok", "variant"]
            g = g[g["status"] == "ok"].sort_values("dx_m")
            label = f"{ladder}, {angle:g} deg" + (
                f" (stopped by the guards: {', '.join(stopped)})" if len(stopped) else "")
            line, = ax.plot(g["dx_m"] * UM, g[key] * scale, "o-", color=f"C{n}", label=label)
            # the same run with other grains drawn: the seed scatter
            other = seeds[(seeds["baseline"].map(ladder_of) == ladder)
                          & (seeds["angle_deg"] == angle)]
            ax.scatter(other["dx_m"] * UM, other[key] * scale, facecolors="none",
                       edgecolors=line.get_color(), s=40,
                       label="  other seeds" if len(other) else None)
            extrapolated = g[f"{key}_richardson"].iloc[0] if len(g) else math.nan
            if np.isfinite(extrapolated):
                ax.axhline(extrapolated * scale, color=line.get_color(), ls="--", lw=0.8)
        ax.set_xscale("log", base=2)
        ticks = sorted(t["dx_m"].dropna().unique() * UM)
        ax.set_xticks(ticks, [f"{v:g}" for v in ticks])
        ax.set_xlabel("particle spacing dx [µm]")
        ax.set_ylabel(f"{key.replace('_', ' ')} [{unit}]")
        ax.set_title(f"{key.replace('_', ' ')} at the last snapshot; dashed: Richardson",
                     fontsize=9)
    axes[0][-1].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def pit_top_view(profiles_nc, out, criterion="physical"):
    """Figure 3: the 90 deg pit of a 3D run at its last snapshot, seen from above (depth
    and surface damage) and in cross-section through the jet axis (y = 0)."""
    ds = _open(profiles_nc)
    last = ds.isel(snapshot=-1)
    x, y = ds["x"].values * UM, ds["y"].values * UM
    extent = [x[0], x[-1], y[0], y[-1]]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    for ax, var, label, cmap in ((axes[0], "top_view_depth", "pit depth [µm]", "viridis"),
                                 (axes[1], "top_view_damage", "surface damage D [-]", "magma")):
        scale = UM if var == "top_view_depth" else 1.0
        img = ax.imshow((last[var].values * scale).T, origin="lower", extent=extent, cmap=cmap,
                        vmin=0.0, vmax=None if var == "top_view_depth" else 1.0)
        fig.colorbar(img, ax=ax, label=label)
        ax.set_xlabel("x, simulation scale [µm]")
        ax.set_ylabel("y, simulation scale [µm]")
        ax.set_title(f"top view: {label.split(' [')[0]}", fontsize=9)
    ax = axes[2]
    ax.plot(ds["x_experiment"] * UM, last[f"height_{criterion}"] * UM, label=f"surface ({criterion} criterion)")
    _jet_arrow(ax, 90.0)
    _profile_axes(ax, f"cross-section at y = 0, max depth "
                      f"{float(last[f'max_depth_{criterion}']) * UM:.1f} µm")
    fig.suptitle(f"90° pit, 1 % abrasive, 3D at dx = {ds.attrs['dx_m'] * UM:g} µm, "
                 f"{float(last['time']) * 1e6:.2f} µs simulated "
                 f"(~{float(last['time_experiment']) / 60:.2f} min of experiment)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
