"""One function per figure of the report. Every axis names its quantity, unit and
scale (simulation or experiment); ensembles show their spread."""

import json
import math

import matplotlib
import matplotlib.ticker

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


# the experiment's profiles of every angle cross at about (700, 120) and (1600, 120) um
# (paper sec. 3.1), drawn about their midpoint; its jet side erodes about 1.5 times the
# other (sec. 3.3)
EXPERIMENT_CROSSINGS_UM = ((-450.0, -120.0), (450.0, -120.0))
EXPERIMENT_RIGHT_LEFT = 1.5


def _profile_axes(ax, title, scale="experiment"):
    ax.set_xlabel("x at experiment scale [µm]" if scale == "experiment"
                  else "x sim x length factor [µm]")
    ax.set_ylabel(f"surface height, {scale} scale [µm]")
    ax.set_title(title, fontsize=9)
    ax.axhline(0.0, color="0.7", lw=0.8)
    ax.legend(fontsize=7)


def _mark_crossings(ax):
    xs, zs = zip(*EXPERIMENT_CROSSINGS_UM)
    ax.plot(xs, zs, "kx", ms=8, label="experiment's crossings (sec. 3.1), about their midpoint")


def _two_panels(width=9.5):
    """The two-scale model's panel and a small one for SPH direct."""
    fig, (ax, small) = plt.subplots(1, 2, figsize=(width, 3.8),
                                    gridspec_kw={"width_ratios": [3, 1.3]})
    return fig, ax, small


def _sph_panel(ax, ds, by, label):
    """SPH direct at the last snapshot: physical criterion solid, the paper's dashed."""
    for n, value in enumerate(np.unique(ds[by].values)):
        sel = ds.isel(run=np.nonzero(ds[by].values == value)[0], snapshot=-1)
        for crit, style in (("physical", "-"), ("paper", "--")):
            ax.plot(ds["x_experiment"] * UM, sel[f"height_{crit}"].mean("run") * UM, style,
                    color=f"C{n}", lw=0.9, label=f"{label(value)}, {crit}" if n == 0 or
                    crit == "physical" else None)
    t = float(ds["time"].values[-1]) * 1e6
    _profile_axes(ax, f"SPH direct ({t:.2f} µs simulated)", scale="simulation")
    ax.legend(fontsize=5)


LABELS = {"deg": lambda v: f"{v:g}°", "percent": lambda v: f"{100 * v:g} % abrasive"}


def profiles_by(data, out, by, label, title):
    """Final profiles of a case, one line per value of `by` (mean over seeds): the
    two-scale model at experiment time with the experiment's crossings marked, and SPH
    direct in a small panel; data = [two-scale scaled.nc, SPH scaled.nc]."""
    label = LABELS[label]
    two, sph = _open(data[0]), _open(data[1])
    fig, ax, small = _two_panels()
    for value in np.unique(two[by].values):
        sel = two.isel(run=np.nonzero(two[by].values == value)[0], snapshot=-1)
        h = sel["height_two_scale"]
        mean = h.mean("run")
        ax.plot(two["x_experiment"] * UM, mean * UM, label=label(value))
        if sel.sizes["run"] > 1:
            ax.fill_between(two["x_experiment"] * UM, (mean - h.std("run")) * UM,
                            (mean + h.std("run")) * UM, alpha=0.2)
    if by == "angle":
        _mark_crossings(ax)
    t_min = float(two["time"].values[-1]) / 60.0
    _jet_arrow(ax, float(two["angle"].values.min()))
    _profile_axes(ax, f"{title}: two-scale model at {t_min:.2f} min")
    _sph_panel(small, sph, by, label)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def profiles_in_time(data, out):
    """Case C: the two-scale profile at each experiment time with its deepest point
    marked and the right/left ratio beside the paper's 1.5; SPH direct small."""
    two, sph = _open(data[0]).isel(run=0), _open(data[1])
    fig, ax, small = _two_panels()
    for k in range(two.sizes["snapshot"]):
        snap = two.isel(snapshot=k)
        line, = ax.plot(two["x_experiment"] * UM, snap["height_two_scale"] * UM,
                        label=f"{float(snap['time']) / 60.0:.2f} min, right/left "
                              f"{float(snap['right_left_ratio_two_scale']):.2f}")
        ax.plot(float(snap["x_deepest_two_scale"]) * UM,
                -float(snap["max_depth_two_scale"]) * UM, "v", color=line.get_color())
    _jet_arrow(ax, float(two["angle"]))
    _profile_axes(ax, f"Case C, 30°, 1 %: two-scale model (v = deepest point; the paper's "
                      f"right/left is {EXPERIMENT_RIGHT_LEFT:g})")
    ds = sph.isel(run=0)
    for k in range(ds.sizes["snapshot"]):
        snap = ds.isel(snapshot=k)
        small.plot(ds["x_experiment"] * UM, snap["height_physical"] * UM, lw=0.9,
                   label=f"{float(snap['time']) * 1e6:.2f} µs")
    _profile_axes(small, "SPH direct (physical criterion)", scale="simulation")
    small.legend(fontsize=5)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def depth_vs_vz(data, out):
    """Depth against V_z = v sin(alpha) with the 2nd-order fit: two-scale (experiment
    time) and, on its own axis, SPH direct; data = [two-scale fit, SPH fit]."""
    fig, axes = plt.subplots(1, 2, figsize=(8.5, 3.5))
    for ax, path, name, scale in ((axes[0], data[0], "two-scale", "experiment"),
                                  (axes[1], data[1], "SPH direct (physical)", "simulation")):
        ds = _open(path)
        vz = float(ds.attrs.get("speed_m_s", 300.0)) * np.sin(np.radians(ds["angle"].values))
        ax.errorbar(vz, ds["depth_mean"] * UM, yerr=ds["depth_std"] * UM, fmt="o", label=name)
        if "depth_fit_coefficients" in ds.attrs:
            c = json.loads(ds.attrs["depth_fit_coefficients"])
            grid = np.linspace(vz.min(), vz.max(), 100)
            ax.plot(grid, (c[0] + c[1] * grid + c[2] * grid**2) * UM,
                    label=f"2nd-order fit, R² = {ds.attrs['depth_fit_r_squared']:.3f}")
        ax.set_xlabel("vertical velocity component V_z = v sin α [m/s]")
        ax.set_ylabel(f"max pit depth, {scale} scale [µm]")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def erosion_rate_vs_angle(data, out):
    """Erosion rate against angle with the Zeng-Kim model fitted to it: the two-scale
    rates (experiment time) and, on their own axis, SPH direct's."""
    fig, axes = plt.subplots(1, 2, figsize=(9.5, 3.6), gridspec_kw={"width_ratios": [3, 2]})
    for ax, path, name, unit in ((axes[0], data[0], "two-scale (3D removed volume)",
                                  "experiment time"),
                                 (axes[1], data[1], "SPH direct (2D rate x nozzle diameter)",
                                  "simulation time")):
        ds = _open(path)
        ax.errorbar(ds["angle"], ds["rate_mean"], yerr=ds["rate_std"], fmt="o", label=name)
        ax.plot(ds["angle_curve"], ds["rate_model_curve"], "-",
                label=f"Zeng-Kim, C = {ds.attrs['C_fitted']:.3g} (paper 0.0065), "
                      f"β: {ds.attrs['beta_reading']}")
        ax.set_xlabel("incidence angle α from the surface [deg]")
        ax.set_ylabel(f"erosion rate, {unit} [kg/s]")
        ax.legend(fontsize=6)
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


def pit_top_view(data, out):
    """Figure 3: the 90 deg pit seen from above and in cross-section, from the two-scale
    model's 3D surface at experiment time, and SPH direct's 90 deg run in a small panel;
    data = [two-scale profiles.nc (case B, 90 deg), SPH profiles.nc (case B, 90 deg)]."""
    two, sph = _open(data[0]), _open(data[1])
    last, sph_last = two.isel(snapshot=-1), sph.isel(snapshot=-1)
    fig, axes = plt.subplots(1, 3, figsize=(14, 4), gridspec_kw={"width_ratios": [1.2, 1.6, 1]})
    x, y = two["x3"].values * UM, two["y"].values * UM
    img = axes[0].imshow((last["top_view_depth"].values * UM).T, origin="lower",
                         extent=[x[0], x[-1], y[0], y[-1]], cmap="viridis", vmin=0.0)
    fig.colorbar(img, ax=axes[0], label="pit depth [µm]")
    axes[0].set_xlabel("x, experiment scale [µm]")
    axes[0].set_ylabel("y, experiment scale [µm]")
    axes[0].set_title("two-scale: top view", fontsize=9)
    ax = axes[1]
    ax.plot(two["x"] * UM, last["height_two_scale"] * UM, label="section y = 0 (1D scheme)")
    ax.plot(two["x3"] * UM, last["height_3d_centreline"] * UM, "--",
            label="3D surface at y = 0 (2D scheme)")
    _jet_arrow(ax, 90.0)
    _profile_axes(ax, f"two-scale cross-section, max depth "
                      f"{float(last['max_depth_two_scale']) * UM:.0f} µm")
    for crit, style in (("physical", "-"), ("paper", "--")):
        axes[2].plot(sph["x_experiment"] * UM, sph_last[f"height_{crit}"] * UM, style,
                     label=f"{crit} criterion")
    _profile_axes(axes[2], f"SPH direct, 2D, {float(sph_last['time']) * 1e6:.2f} µs",
                  scale="simulation")
    fig.suptitle(f"90° pit, 1 % abrasive, at {float(last['time']) / 60:.2f} min of experiment "
                 f"(two-scale); SPH direct at dx = {sph.attrs['dx_m'] * UM:g} µm; the 3D SPH "
                 f"run is `snakemake sph_3d`", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def impact_library(table_nc, out):
    """The impact library: removal ratio against angle per speed (mean and spread over
    seeds) with the fitted law and the law used; the criteria at the reference speed;
    the sequence's removal per impact; the grain-size sensitivity."""
    ds = _open(table_nc)
    crit = ds.attrs["criterion"]
    fig, axes = plt.subplots(1, 4, figsize=(17, 3.8))
    ax = axes[0]
    for j, v in enumerate(ds["speed"].values):
        sel = ds.sel(criterion=crit).isel(speed=j)
        ax.errorbar(ds["angle"], sel["removal_ratio_mean"], yerr=sel["removal_ratio_std"],
                    fmt="o", color=f"C{j}", label=f"{v:g} m/s")
        ax.plot(ds["angle"], ds["law_power"].isel(speed=j), ":", color=f"C{j}")
        ax.plot(ds["angle"], ds["law_values"].isel(speed=j), "-", color=f"C{j}", lw=0.8)
    ax.set_title(f"{crit}; dotted: power law, k = {ds.attrs['k']:.2f}, n = {ds.attrs['n']:.2f}, "
                 f"R² = {ds.attrs['r_squared']:.2f}\nsolid: the law used ({ds.attrs['law']})",
                 fontsize=7)
    ax = axes[1]
    j_ref = int(np.argmin(np.abs(ds["speed"].values - ds.attrs["v_ref_m_s"])))
    for c in ds["criterion"].values:
        sel = ds.sel(criterion=c).isel(speed=j_ref)
        ax.errorbar(ds["angle"], sel["removal_ratio_mean"], yerr=sel["removal_ratio_std"],
                    fmt="o-", ms=3, label=str(c))
    ax.set_title(f"criteria at {ds['speed'].values[j_ref]:g} m/s", fontsize=8)
    for ax in axes[:2]:
        ax.set_xlabel("local impact angle α [deg]")
        ax.set_ylabel("removal per impact / grain cross-section [-]")
        ax.legend(fontsize=7)
    ax = axes[2]
    if "sequence_removal" in ds:
        for k, a in enumerate(ds["sequence_angle"].values):
            applied = "applied" if ds["sequence_factor_applied"].values[k] else "not applied"
            ratio = float(ds["sequence_steady"][k]) / max(float(ds["sequence_first"][k]), 1e-300)
            ax.plot(ds["impact_k"], ds["sequence_removal"].isel(sequence_angle=k), "o-",
                    label=f"{a:g}°: steady/first {ratio:.2f} ({applied})")
        ax.legend(fontsize=6)
    ax.set_xlabel("impact k on one patch")
    ax.set_ylabel("rubble flushed after impact k / grain cross-section [-]")
    ax.set_title("repeated impacts (rubble flushed between)", fontsize=8)
    ax = axes[3]
    if "size_ratio_mean" in ds:
        for k, a in enumerate(ds["size_angle"].values):
            ax.errorbar(ds["size"] * UM, ds["size_ratio_mean"].isel(size_angle=k),
                        yerr=ds["size_ratio_std"].isel(size_angle=k), fmt="o-", label=f"{a:g}°")
        ax.legend(fontsize=7)
    ax.set_xlabel("grain diameter [µm]")
    ax.set_ylabel("removal per impact / grain cross-section [-]")
    ax.set_title(f"grain size (grain resolved by {int(ds.attrs['grain_spacings'])} spacings)",
                 fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def two_scale_speed_vs_error(table_csv, out, floor=1e-4):
    """The two-scale study: wall time against the largest relative error vs the finest
    variant, one panel per angle; Pareto front joined, default starred."""
    import pandas as pd
    t = pd.read_csv(table_csv)
    angles = sorted(t["angle_deg"].unique())
    fig, axes = plt.subplots(1, len(angles), figsize=(4.2 * len(angles), 3.8), squeeze=False)
    for ax, angle in zip(axes[0], angles):
        g = t[(t["angle_deg"] == angle) & ~t["is_reference"]]
        err = g["pareto_error"].clip(lower=floor)
        ax.scatter(g["wall_time_s"], err, s=18, label="variant")
        for _, row in g.iterrows():
            ax.annotate(row["variant"], (row["wall_time_s"], max(row["pareto_error"], floor)),
                        fontsize=6, xytext=(3, 2), textcoords="offset points")
        front = g[g["on_pareto_front"]].sort_values("wall_time_s")
        ax.step(front["wall_time_s"], front["pareto_error"].clip(lower=floor), where="post",
                color="tab:orange", label="Pareto front")
        d = g[g["is_default"]]
        ax.scatter(d["wall_time_s"], d["pareto_error"].clip(lower=floor), marker="*", s=160,
                   c="tab:red", zorder=3, label="default fidelity")
        ax.axhline(0.10, color="grey", ls=":", label="10 %")
        ax.set_xscale("log")
        ax.set_yscale("log")
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.set_xlabel("summed wall time of its runs [s] (library + evolution)")
        ax.set_ylabel("largest relative error vs finest [-]")
        ax.set_title(f"two-scale, case B, {angle:g}°", fontsize=9)
        ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
