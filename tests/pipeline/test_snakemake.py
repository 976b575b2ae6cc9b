"""The whole DAG at the test fidelity, the report, the default dry-run plan, and
what touching one case's config reruns."""

import json
import os
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from awjpipe import scene_registry
from awjpipe.plan import impact_plan, plan
from conftest import REPO, planned_jobs, snakemake, workdir
FIGURES = ["pit_top_view", "profiles_by_angle", "depth_vs_vz", "profiles_by_concentration", "profiles_in_time",
           "erosion_rate_vs_angle", "verification_summary", "impact_library"]
MODELS = ["sph_paper", "sph_physical", "two_scale", "two_scale_nozzle"]


def _shown(png):
    """What a figure shows (plots/figures.shown), from beside its PNG."""
    return json.loads(png.with_suffix(".shown.json").read_text())["axes"]


@pytest.mark.slow
def test_whole_dag_produces_figures_and_claims(pipeline):
    out, _ = pipeline
    for name in FIGURES:
        png = out / "test" / "figures" / f"{name}.png"
        assert png.stat().st_size > 1000
        plotted = [ax for ax in _shown(png)
                   if ax["lines"] or ax["images"] or ax["collections"] or ax["bars"]["count"]]
        assert plotted, name
        for ax in plotted:   # every axis with data names its quantity and unit
            assert "[" in ax["xlabel"] + ax["ylabel"], (name, ax["title"])
    claims = pd.read_csv(out / "test" / "report" / "claims.csv")
    assert len(claims) == 9
    for model in MODELS:
        assert set(claims[f"verdict_{model}"]) <= {"holds", "does not hold"}
        assert claims[f"measured_{model}"].str.len().min() > 0
    # the two-scale model makes pits at experiment time where SPH direct makes none
    depth = claims.set_index("claim").loc["depth rises with angle"]
    assert "no pit" in depth["measured_sph_physical"]
    assert "no pit" not in depth["measured_two_scale"]
    summary = pd.read_csv(out / "test" / "two_scale" / "summary.csv").set_index("quantity")
    assert float(summary.loc["eta", "value"]) > 0
    # the footprint's sensitivity table: the pipeline's (tracked) footprint, then the
    table = pd.read_csv(out / "test" / "two_scale" / "sensitivity.csv")
    # variants the test fidelity runs, each with its own eta, and the footprint coupled
    # to the growing pit under the tracked footprint's eta, with the datum it reaches
    assert list(table["variant"]) == ["tracked (pipeline)", "nozzle", "coupled_2_stages"]
    assert (table["eta"] > 0).all() and table["eta"].nunique() == 2
    assert table["eta"].iloc[2] == table["eta"].iloc[0]
    assert table["datum_reached_m"].iloc[2] > 0
    assert table["crossing_separation_m"].notna().all()
    # the bootstrap draws carried to the verdicts: each claim's fraction of the draws
    uncertainty = pd.read_csv(out / "test" / "two_scale" / "uncertainty.csv")
    claim_rows = uncertainty[uncertainty["kind"] == "claim"]
    assert len(claim_rows) == 9 and (claim_rows["draws"] == 3).all()
    assert claim_rows["holds_fraction"].between(0, 1).all()
    assert set(claims["draws_two_scale"]) == {3}
    assert claims["holds_fraction_two_scale"].between(0, 1).all()
    eta = uncertainty.set_index("quantity").loc["eta"]
    assert float(eta["p2_5"]) <= float(eta["median"]) <= float(eta["p97_5"])
    # the report's throughput: each AWJ run of the cases (the 3D run is not in `all`),
    # then the impact library as a whole; the rates are the runs' own measurements
    speed = pd.read_csv(out / "test" / "report" / "throughput.csv")
    awj, library = speed.iloc[:-1], speed.iloc[-1]
    runs = plan("test", [1])["cases"]
    assert len(awj) == len({run for case in "ABC" for run, _ in runs[case]})
    assert (awj["dim"] == 2).all() and (awj["threads"] == 1).all()
    assert library["run"] == "impact library"
    assert library["runs"] == len({p["run_id"] for p in impact_plan("test")["points"]})
    assert (speed["particle_steps_per_s"] > 0).all()


@pytest.mark.slow
def test_the_verification_figure_has_a_bar_for_each_metric(pipeline):
    out, _ = pipeline
    (ax,) = _shown(out / "test" / "figures" / "verification_summary.png")
    metrics = json.loads((out / "verification" / "jh2_point" / "metrics.json").read_text())
    errors = [max(m["rel_error"], 1e-16) for m in metrics["metrics"].values() if "rel_error" in m]
    assert ax["bars"]["count"] == len(errors) and ax["xscale"] == "log"
    assert ax["bars"]["widths"] == pytest.approx([min(errors), max(errors)])
    assert set(ax["yticklabels"]) == {f"jh2_point: {k}" for k, m in metrics["metrics"].items()
                                      if "rel_error" in m}


@pytest.mark.slow
def test_the_erosion_figure_shows_the_fitted_rates_and_the_model(pipeline):
    out, _ = pipeline
    axes = _shown(out / "test" / "figures" / "erosion_rate_vs_angle.png")
    sources = [out / "test" / "two_scale" / "analysis" / "erosion_fit.nc",
               out / "test" / "analysis" / "physical" / "erosion_fit.nc"]
    assert len(axes) == 2
    for ax, path in zip(axes, sources):
        with xr.open_dataset(path) as ds:
            points = next(line for line in ax["lines"] if line["points"] == ds.sizes["angle"])
            assert points["x"] == pytest.approx([float(ds["angle"].min()),
                                                 float(ds["angle"].max())])
            assert points["y"] == pytest.approx([float(ds["rate_mean"].min()),
                                                 float(ds["rate_mean"].max())])
            model = next(line for line in ax["lines"] if line["label"].startswith("Zeng-Kim"))
            assert model["y"] == pytest.approx([float(ds["rate_model_curve"].min()),
                                                float(ds["rate_model_curve"].max())])
        assert ax["xlabel"].startswith("incidence angle") and "[kg/s]" in ax["ylabel"]


def _line(ax, label):
    return next(line for line in ax["lines"] if line["label"] == label)


def _range(values, scale=1.0):
    """The finite values' range, as a figure draws them (plots/figures.shown)."""
    values = np.asarray(values, float).ravel() * scale
    values = values[np.isfinite(values)]
    return [values.min(), values.max()]


@pytest.mark.slow
def test_the_profile_depth_and_library_figures_show_their_data(pipeline):
    """Each figure's plotted series read back against the file it was drawn from: the
    profiles by angle and by concentration (two-scale, one line per value at the last
    time), in time (one line per time), depth against V_z (the fitted depths), the 90°
    pit's top view and sections, and the impact library (removal per speed)."""
    out, _ = pipeline
    figures, two = out / "test" / "figures", out / "test" / "two_scale"
    profiles = _shown(figures / "profiles_by_angle.png")[0]
    with xr.open_dataset(two / "cases" / "B" / "scaled.nc") as ds:
        angles = np.unique(ds["angle"].values)
        assert len([line for line in profiles["lines"] if line["label"].endswith("°")]) \
            == len(angles)
        for angle in angles:
            runs = np.nonzero(ds["angle"].values == angle)[0]
            mean = ds["height_two_scale"].isel(run=runs, snapshot=-1).mean("run")
            line = _line(profiles, f"{angle:g}°")
            assert line["y"] == pytest.approx(_range(mean, 1e6))
            assert line["x"] == pytest.approx(_range(ds["x_experiment"], 1e6))
    assert "[µm]" in profiles["xlabel"] and "[µm]" in profiles["ylabel"]
    by_concentration = _shown(figures / "profiles_by_concentration.png")[0]
    with xr.open_dataset(two / "cases" / "A" / "scaled.nc") as ds:
        for c in np.unique(ds["concentration"].values):
            runs = np.nonzero(ds["concentration"].values == c)[0]
            mean = ds["height_two_scale"].isel(run=runs, snapshot=-1).mean("run")
            line = _line(by_concentration, f"{100 * c:g} % abrasive")
            assert line["y"] == pytest.approx(_range(mean, 1e6))
    in_time = _shown(figures / "profiles_in_time.png")[0]
    with xr.open_dataset(two / "cases" / "C" / "scaled.nc") as ds:
        ds = ds.isel(run=0)
        for k in range(ds.sizes["snapshot"]):
            snap = ds.isel(snapshot=k)
            line = next(line for line in in_time["lines"]
                        if line["label"].startswith(f"{float(snap['time']) / 60.0:.2f} min,"))
            assert line["y"] == pytest.approx(_range(snap["height_two_scale"], 1e6))
    depth = _shown(figures / "depth_vs_vz.png")[0]
    with xr.open_dataset(two / "analysis" / "erosion_fit.nc") as ds:
        vz = float(ds.attrs.get("speed_m_s", 300.0)) * np.sin(np.radians(ds["angle"].values))
        # the errorbar's data line (its label is the container's); the fit has 100 points
        points = next(line for line in depth["lines"] if line["points"] == ds.sizes["angle"])
        assert points["x"] == pytest.approx(_range(vz))
        assert points["y"] == pytest.approx(_range(ds["depth_mean"], 1e6))
    run = next(r for r, point in plan("test", [1])["cases"]["B"] if point["angle_deg"] == 90.0)
    top, section, sph = _shown(figures / "pit_top_view.png")[:3]
    with xr.open_dataset(two / "cases" / "B" / "runs" / run / "profiles.nc") as ds:
        last = ds.isel(snapshot=-1)
        assert top["images"][0]["values"] == pytest.approx(_range(last["top_view_depth"], 1e6))
        line = _line(section, "section y = 0 (1D scheme)")
        assert line["y"] == pytest.approx(_range(last["height_two_scale"], 1e6))
        assert f"{float(last['max_depth_two_scale']) * 1e6:.0f} µm" in section["title"]
    with xr.open_dataset(out / "test" / "cases" / "B" / "runs" / run / "profiles.nc") as ds:
        line = _line(sph, "physical criterion")
        assert line["y"] == pytest.approx(_range(ds["height_physical"].isel(snapshot=-1), 1e6))
    library = _shown(figures / "impact_library.png")[0]
    with xr.open_dataset(two / "impact_table.nc") as ds:
        crit = ds.attrs["criterion"]
        for j in range(ds.sizes["speed"]):
            mean = _range(ds["removal_ratio_mean"].sel(criterion=crit).isel(speed=j))
            assert any(line["points"] == ds.sizes["angle"] and line["y"] == pytest.approx(mean)
                       for line in library["lines"]), j


@pytest.mark.slow
def test_the_strip_target_writes_the_map_and_its_figure(pipeline):
    """`snakemake strip` after `all`: the process map of case B's footprints, nothing
    of `all` rerun, and its figure."""
    out, cfg = pipeline
    assert set(planned_jobs(snakemake("strip", "-n", *cfg))) == {"strip_angle", "strip_map",
                                                                 "strip_map_figure", "strip"}
    snakemake("strip", "--cores", "2", *cfg)
    table = pd.read_csv(out / "test" / "two_scale" / "strip" / "strip.csv")
    angles = {p["angle_deg"] for _, p in plan("test", [1])["cases"]["B"]}
    assert set(table["angle_deg"]) == angles and set(table["map"]) == {"speed", "step_over"}
    assert len(table) == len(angles) * 16
    # the map's figure shows strip.nc: passes and Ra per angle on both axes, the section
    panels = _shown(out / "test" / "figures" / "strip_map.png")
    with xr.open_dataset(out / "test" / "two_scale" / "strip" / "strip.nc") as ds:
        for k, (name, factor) in enumerate((("passes_to_strip", 1.0), ("ra_at_strip_m", 1e6))):
            for col, axis in enumerate(("speed", "step_over")):
                ax = panels[3 * k + col]
                for a in ds["angle"].values:
                    line = _line(ax, f"{a:g}°")
                    assert line["y"] == pytest.approx(
                        _range(ds[f"{name}_by_{axis}"].sel(angle=a), factor))
        section = panels[2]
        for a in ds["angle"].values:
            assert _line(section, f"{a:g}°")["y"] == pytest.approx(
                _range(ds["section"].sel(angle=a), 1e6))
        assert _line(section, "top coat's base")["y"][0] == pytest.approx(
            -ds.attrs["coating_thickness_m"] * 1e6)


def test_report_is_generated(pipeline, study, tmp_path):
    _, cfg = pipeline
    report = tmp_path / "report.html"
    snakemake("all", "speed_vs_error", "--cores", "1", *cfg, "study=conf/study/test.yaml",
              "--report", str(report))
    assert report.stat().st_size > 10_000
    names = ["speed_vs_error.png", "table.csv", "reductions.csv", "summary.csv", "claims.csv",
             "error_budget.csv", "error_budget_verdicts.csv"]
    for name in names + [f"{f}.png" for f in FIGURES]:
        assert name in report.read_text(errors="ignore"), name


@pytest.fixture(scope="module")
def study(pipeline):
    out, cfg = pipeline
    snakemake("speed_vs_error", "--cores", "2", *cfg, "study=conf/study/test.yaml")
    return out / "study" / "test"


@pytest.mark.slow
def test_speed_vs_error_study_table_and_figure(study):
    t = pd.read_csv(study / "table.csv")
    assert sorted(t["variant"]) == sorted(["dx_20um", "test", "dx_5um", "cfl_0.15",
                                           "no_artificial_viscosity"])
    stopped = t[t["status"] != "ok"]
    assert list(stopped["variant"]) == ["no_artificial_viscosity"]
    assert "pair_distance_floor" in stopped["message"].iloc[0]
    ok = t[t["status"] == "ok"]
    assert (ok["wall_time_s"] > 0).all() and (ok["particle_steps"] > 0).all()
    ref = t[t["is_reference"]].iloc[0]
    for col in [c for c in t if c.endswith("_rel_error_vs_reference")]:
        assert not (ref[col] > 0)                          # 0 or undefined against itself
    assert t["is_default"].sum() == 1 and ok["on_pareto_front"].any()
    # finer spacing costs more
    spacing = ok[ok["ladder"] == "spacing"].sort_values("dx_m")
    assert spacing["wall_time_s"].is_monotonic_decreasing
    import xarray as xr
    with xr.open_dataset(study / "table.nc", engine="h5netcdf") as ds:
        assert ds.sizes["point"] == len(t)
    reductions = pd.read_csv(study / "reductions.csv")
    assert set(reductions["fidelity"]) >= {"draft", "standard", "test"}
    assert reductions[reductions["fidelity"] == "test"]["measured"].all()
    # the figure's points are the table's: per angle the variants that ran, off the reference
    for ax, angle in zip(_shown(study / "speed_vs_error.png"), sorted(t["angle_deg"].unique())):
        g = ok[(ok["angle_deg"] == angle) & ~ok["is_reference"] & ok["pareto_comparable"]]
        points = next(c for c in ax["collections"] if c["label"] == "variant")
        assert points["points"] == len(g)
        assert points["x"] == pytest.approx(_range(g["wall_time_s"]))
    # the convergence figure: per metric the spacing ladder's runs against dx
    spacing_90 = spacing[spacing["angle_deg"] == 90.0]
    for ax, (key, scale) in zip(_shown(study / "convergence.png"),
                                (("damage_depth", 1e6), ("damaged_mass", 1.0))):
        line = next(ln for ln in ax["lines"] if ln["label"].startswith("spacing, 90 deg"))
        assert line["points"] == len(spacing_90)
        assert line["x"] == pytest.approx(_range(spacing_90["dx_m"], 1e6))
        assert line["y"] == pytest.approx(_range(spacing_90[key], scale))
        assert ax["xlabel"] == "particle spacing dx [µm]" and ax["ylabel"].startswith(
            key.replace("_", " "))
    summary = pd.read_csv(study / "summary.csv")
    assert list(summary["variant"]) == ["test"] and summary["wall_time_s"].iloc[0] > 0
    # the verification scene with each variant's numerics: spacings share the default's
    bar = "verify_elastic_bar_wave_speed_rel_error"
    by_variant = t.set_index("variant")
    assert by_variant.loc["dx_20um", bar] == by_variant.loc["test", bar] < 0.03
    assert by_variant.loc["cfl_0.15", bar] != by_variant.loc["test", bar]
    assert summary[bar].iloc[0] == by_variant.loc["test", bar]
    # the two-scale chain per variant, one of them on updated-Lagrangian impacts
    two = pd.read_csv(study / "two_scale_table.csv")
    assert set(two["variant"]) == {"ts_test", "ts_fine", "ts_updated"}
    solid = two.groupby("variant")["solid"].first()
    assert solid["ts_updated"] == "updated" and solid["ts_test"] == "total_lagrangian"
    depth = two.groupby("variant")["max_depth"].mean()
    assert depth["ts_updated"] > 0 and depth["ts_updated"] != depth["ts_test"]
    for ax, angle in zip(_shown(study / "two_scale_speed_vs_error.png"),
                         sorted(two["angle_deg"].unique())):
        g = two[(two["angle_deg"] == angle) & ~two["is_reference"]]
        points = next(c for c in ax["collections"] if c["label"] == "variant")
        assert points["points"] == len(g)
        assert points["x"] == pytest.approx(_range(g["wall_time_s"]))
        assert points["y"] == pytest.approx(_range(g["pareto_error"].clip(lower=1e-4)))
        assert f"{angle:g}°" in ax["title"]


@pytest.mark.slow
def test_error_budget_of_the_removal_law_and_its_verdicts(pipeline, study):
    """V(alpha)'s budget at every library angle, and the default choice's central draw
    is the pipeline's own: the same library gives the same eta and the same verdicts."""
    budget = pd.read_csv(study / "error_budget.csv")
    assert budget["angle_deg"].tolist() == [30.0, 60.0, 90.0]
    assert (budget["seeds"] == 2).all() and (budget["removal_ratio_mean"] > 0).all()
    assert (budget["seeds_sem_pct"] > 0).all() and (budget["solid_change_pct"] != 0).any()
    verdicts = pd.read_csv(study / "error_budget_verdicts.csv").set_index("choice")
    assert list(verdicts.index) == ["default", "solid"]
    out, _ = pipeline
    draws = pd.read_csv(out / "test" / "two_scale" / "uncertainty" / "draws.csv")
    own = draws[draws["draw"] == 0].iloc[0]
    assert verdicts.loc["default", "eta"] == pytest.approx(own["eta"], rel=1e-9)
    claims = [c for c in draws if c.startswith("holds: ")]
    for claim in claims:
        expected = "holds" if own[claim] else "does not hold"
        assert verdicts.loc["default", claim[len("holds: "):]] == expected, claim
    assert verdicts.loc["solid", "eta"] != verdicts.loc["default", "eta"]


@pytest.mark.slow
def test_default_study_dry_run_lists_every_variant(tmp_path):
    jobs = planned_jobs(snakemake("speed_vs_error", "-n", "--config", f"out={tmp_path}"))
    # 28 variants x 2 angles; both figures of the report
    assert jobs["study_run"] == 56 and jobs["study_point"] == 56 and jobs["study_table"] == 1
    assert jobs["study_figure"] == jobs["study_convergence_figure"] == 1
    # the error budget: one table, and the central draw of its five choices' libraries
    assert jobs["study_error_budget"] == jobs["study_error_budget_verdicts"] == 1
    assert jobs["study_verdicts"] == 5


def replace_once(text, old, new):
    assert text.count(old) == 1, old
    return text.replace(old, new)


def plan_after_edit(cfg, path, edit, target="all"):
    """The dry-run plan of `target` with one file of the working copy edited (its bytes
    through `edit`), then restored. Its conf/ is its own; src/ is the repository's."""
    path = workdir(cfg) / path
    original, stat = path.read_bytes(), path.stat()
    try:
        path.write_bytes(edit(original))
        return planned_jobs(snakemake(target, "-n", *cfg))
    finally:
        path.write_bytes(original)
        os.utime(path, ns=(stat.st_atime_ns, stat.st_mtime_ns))


@pytest.mark.slow
def test_editing_one_case_reruns_only_its_chain(pipeline):
    """An edit that leaves the physics alone (a comment) reruns case A's analysis and
    the figures that use it; the shared simulations stay. (Snakemake compares
    checksums, so a bare `touch` reruns nothing at all.)"""
    _, cfg = pipeline
    assert planned_jobs(snakemake("all", "-n", *cfg)) == {}
    jobs = plan_after_edit(cfg, "conf/case/A.yaml", lambda text: text + b"# edited by test\n")
    assert jobs == {"profiles": 2, "scale": 1, "claims": 1, "profiles_by_concentration": 1,
                    "all": 1}


@pytest.mark.slow
def test_editing_the_3d_duration_reruns_only_the_3d_run(pipeline):
    """The 3D SPH run is its own target (`sph_3d`): `all` does not wait for it."""
    _, cfg = pipeline
    jobs = plan_after_edit(cfg, "conf/fidelity/test.yaml",
                           lambda text: replace_once(text, b"duration_3d: 3.0e-7", b"duration_3d: 2.0e-7"))
    assert jobs == {}
    jobs = plan_after_edit(cfg, "conf/fidelity/test.yaml",
                           lambda text: replace_once(text, b"duration_3d: 3.0e-7", b"duration_3d: 2.0e-7"),
                           target="sph_3d")
    assert jobs == {"setup": 1, "simulate": 1, "profiles": 1, "sph_3d": 1}


@pytest.mark.slow
def test_editing_one_verification_scene_reruns_only_that_scene(pipeline):
    """A comment added: Snakemake reruns on it, and a checkpointed run on another test
    worker meanwhile sees the same code digest (source_files.code_digest)."""
    _, cfg = pipeline
    jobs = plan_after_edit(cfg, "src/awjpipe/scenes/verification/jh2_point.py",
                           lambda text: text + b"# edited by test\n")
    assert jobs == {"verify": 1, "verification_summary": 1, "all": 1}


@pytest.mark.slow
def test_editing_the_analysis_reruns_no_simulation(pipeline):
    _, cfg = pipeline
    jobs = plan_after_edit(cfg, "conf/analysis/default.yaml",
                           lambda text: replace_once(text, b"depth_threshold: 10.0e-6",
                                                     b"depth_threshold: 20.0e-6"))
    assert jobs["profiles"] == 7 and jobs["claims"] == 1
    assert not {"setup", "simulate", "verify", "impact_run"} & set(jobs)


@pytest.mark.slow
def test_editing_the_process_scale_reruns_only_the_two_scale_stages(pipeline):
    """A new calibration datum reruns the calibration and what reads eta: no SPH run,
    no impact run, no SPH profile."""
    _, cfg = pipeline
    jobs = plan_after_edit(cfg, "conf/process/default.yaml",
                           lambda text: replace_once(text, b"depth_m: 120.0e-6", b"depth_m: 100.0e-6"))
    assert jobs["calibrate"] == 1 and jobs["evolve"] == 7 and jobs["claims"] == 1
    assert jobs["footprint_variant"] == 1 and jobs["footprint_sensitivity"] == 1
    assert jobs["coupled_evolve"] == 5 and jobs["coupled_point"] == 1   # B's 4 and C's run
    assert jobs["uncertainty_part"] == 1 and jobs["uncertainty"] == 1
    assert not {"simulate", "impact_run", "profiles", "impact_table", "verify", "flow_run",
                "track"} & set(jobs)


@pytest.mark.slow
def test_default_dry_run_lists_every_target(tmp_path):
    text = snakemake("all", "-n", "--config", f"out={tmp_path}")
    # the local defaults are read: they keep the scheduler from waking every second
    assert "Using workflow specific profile profiles/default" in text
    jobs = planned_jobs(text)
    assert jobs["simulate"] == 5 and jobs["verify"] == len(scene_registry.names("verification")) and jobs["setup"] == 5
    # the impact library: 6 angles x 3 speeds x 3 seeds, 2 sizes x 3 angles, 3 sequences
    # x 3 seeds
    assert jobs["impact_run"] == 54 + 6 + 9 and jobs["evolve"] == 7 and jobs["footprint"] == 5
    # the tracked footprint: one flow run and one tracking per angle, and the five
    # footprints of the sensitivity table beside the pipeline's
    assert jobs["flow_run"] == 4 and jobs["track"] == 4 and jobs["footprint_variant"] == 5
    # the coupled row: case B's four points and case C's one, each with its later flows
    assert jobs["coupled_evolve"] == 5 and jobs["coupled_point"] == 1
    # the central bootstrap draw and 30 resampled ones, 8 to a job
    assert jobs["uncertainty_part"] == 4 and jobs["uncertainty"] == 1
    for name in FIGURES:
        assert f"standard/figures/{name}.png" in text


def test_snakemake_lint_finds_nothing():
    proc = subprocess.run([sys.executable, "-m", "snakemake", "--lint"], cwd=REPO,
                          capture_output=True, text=True, timeout=300)
    text = proc.stdout + proc.stderr
    assert proc.returncode == 0 and "Lints for" not in text, text


def test_the_reports_first_page_names_every_model_of_the_claims_table():
    from awjpipe.analysis.claims import MODELS
    text = (REPO / "workflow" / "report" / "workflow.rst").read_text()
    for column in MODELS:
        assert f"``{column}``" in text, column
    assert "two-scale" in text.lower() and "η" in text


def test_a_misspelt_or_out_of_range_config_is_refused():
    for setting, message in (("fidelty=draft", "'fidelty' was unexpected"),
                             ("fidelity=bogus", "'bogus' is not one of"),
                             ("seeds=1,x", "does not match"),
                             ("benchmarks=fast", "'fast' is not one of"),
                             ("verification=rings,taylor", "verification: allowed 'all'"),
                             ("job_stop_margin_s=soon", "is not valid under any of the given"),
                             ("job_runtime_min=1 job_stop_margin_s=40",
                              "job_stop_margin_s: allowed auto or (0, 40) s under "
                              "job_runtime_min=1, got 40")):
        proc = subprocess.run([sys.executable, "-m", "snakemake", "-n", "all", "--config",
                               *setting.split()], cwd=REPO, capture_output=True, text=True,
                              timeout=120)
        assert proc.returncode != 0 and message in proc.stdout + proc.stderr, setting


def test_building_the_dag_does_not_import_numba():
    """The Snakefile's imports stay light, so that `snakemake -n` does not load the SPH core."""
    code = ("import sys, awjpipe.plan, awjpipe.config.compose; "
            "sys.exit('numba' in sys.modules)")
    assert subprocess.run([sys.executable, "-c", code], cwd=REPO).returncode == 0
