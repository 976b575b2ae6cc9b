"""Stability on hard cases (conf/hard/*.yaml) at the test fidelity, with the AWJ scene's
default model (a total-Lagrangian coating under frictionless water, elastic one-particle
grains: the model that passes the slip, spall and plate scenes) and with the plain one
(updated-Lagrangian, uncorrected numerics with the pair viscosity, pressure-only grains),
and an unstable run caught by the guards.

Each hard case must finish with no NaN/Inf, its time step above the floor, no jet
particle inside the coating, mass booked to 1e-12, the energy closure within the
case's stated tolerance at every sample, and finite pit metrics.
"""

import json
from pathlib import Path

import h5py
import numpy as np
import pytest

from awjpipe import CONF_DIR
from awjpipe.analysis.stages import profiles_stage
from awjpipe.cli import run_scene
from awjpipe.config.compose import compose_config
from awjpipe.sph.solver import SimulationError

HARD = sorted(p.stem for p in (Path(CONF_DIR) / "hard").glob("*.yaml"))
# the AWJ scene's default, and numerics that fail the slip scene with grains that carry
# only pressure (the AWJ default until 2026-12-13)
MODELS = {"default": [], "plain": ["sph=default", "scene.materials.abrasive.strength=none"]}
_RUNS = {}


@pytest.fixture(scope="module")
def hard_run(tmp_path_factory):
    """Run a hard case once per module: (config, run.json, profiles dataset)."""
    def run(name, model="default"):
        if (name, model) not in _RUNS:
            cfg = compose_config([f"hard={name}", "fidelity=test", *MODELS[model]])
            out = tmp_path_factory.mktemp(f"{name}_{model}")
            run_scene(cfg, out)
            ds = profiles_stage(out, cfg["analysis"], out / "profiles.nc", out / "profiles.csv")
            _RUNS[name, model] = (cfg, json.loads((out / "run.json").read_text()), ds, out)
        return _RUNS[name, model]
    return run


def test_the_suite_has_every_hard_case_of_the_issue():
    assert set(HARD) == {"normal_300", "normal_600", "grazing_10", "abrasive_10", "predamaged",
                         "edge_strike", "long_run", "water_only"}


# every case with both models, but the 20 us long run only with the default (it takes
# 200 s; benchmarks/validation/hard_cases.py measures the plain model's: docs/verification.md, "Stability on hard cases")
CASES = [(name, model) for model in MODELS for name in HARD
         if not (name == "long_run" and model != "default")]


@pytest.mark.slow
@pytest.mark.parametrize("name, model", CASES)
def test_hard_case_is_stable(hard_run, name, model):
    cfg, run, ds, out = hard_run(name, model)
    assert run["simulated_time_s"] == pytest.approx(cfg["fidelity"]["duration"], rel=1e-9)
    assert run["dt_min_s"] > cfg["sph"]["dt_floor"]
    assert run["penetration_count"] == 0
    assert run["mass_balance_rel_error"] <= 1e-12
    tol = cfg["hard"]["energy_tolerance"]
    history = np.array(run["diagnostics"]["energy_error_history"])
    assert len(history) > 0 and np.abs(history[:, 1]).max() <= tol
    assert abs(run["energy_J"]["closure_rel_error"]) <= tol
    assert run["diagnostics"]["min_pair_distance_dx"] >= cfg["sph"]["pair_distance_floor"]
    with h5py.File(out / "particles.h5") as f:
        for snap in f.values():
            for field in ("position", "velocity", "density", "pressure", "damage"):
                assert np.isfinite(snap[field][...]).all()
    for key in ("max_depth", "width", "x_deepest", "eroded_mass"):
        for criterion in ("paper", "physical"):
            assert np.isfinite(ds[f"{key}_{criterion}"].values).all()


@pytest.mark.slow
def test_the_hard_cases_are_what_they_say(hard_run):
    assert hard_run("normal_600")[1]["speed_m_s"] == 600.0
    assert hard_run("grazing_10")[1]["angle_deg"] == 10.0
    counts = hard_run("abrasive_10")[1]["count_in"]
    assert 0.07 < counts["abrasive"] / (counts["abrasive"] + counts["water"]) < 0.13
    assert hard_run("water_only")[1]["count_in"]["abrasive"] == 0
    assert hard_run("long_run")[1]["simulated_time_s"] == pytest.approx(
        10 * compose_config(["fidelity=draft"])["fidelity"]["duration"])
    cfg, run, ds, out = hard_run("edge_strike")
    with h5py.File(out / "particles.h5") as f:
        first = f["snapshot_0000"]
        grain = first["position"][...][first["id"][...] == run["lead_abrasive_id"]][0]
        assert first["material"][...][first["id"][...] == run["lead_abrasive_id"]][0] == 1
    # the lead grain ends at the trench's right wall (x = 0) at the surface, not in the jet
    assert abs(grain[0]) < 2 * run["dx_m"] and abs(grain[-1]) < 2 * run["dx_m"]


@pytest.mark.slow
def test_pre_damaged_coating_starts_and_stays_fractured(hard_run):
    cfg, run, ds, out = hard_run("predamaged")
    with h5py.File(out / "particles.h5") as f:
        snap = f["snapshot_0000"]
        coating = snap["material"][...] == 2
        assert snap["damage"][...][coating].min() == 1.0
    # fractured is not eroded: the block is still there under the jet
    assert float(ds["max_depth_physical"].values[-1]) < 0.5 * run["block_depth_m"]


@pytest.mark.slow
@pytest.mark.parametrize("model", MODELS)
def test_water_only_jet_erodes_no_more_than_with_abrasive(hard_run, model):
    water = hard_run("water_only", model)[1]
    abrasive = hard_run("normal_300", model)[1]
    assert water["eroded_coating_mass_kg"] <= abrasive["eroded_coating_mass_kg"]


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason=(
    "measured: with the plain model the water-only jet damages MORE coating than the 1 % "
    "jet (damage-weighted mass 9.98e-5 vs 9.37e-5 kg/m at test fidelity; 1.47e-4 vs 1.39e-4 / "
    "1.45e-4 at draft, seeds 1 / 2, before the jet left at the block's sides): that damage "
    "is the numerics' (slip scene)"))
def test_plain_water_only_jet_damages_less_than_with_abrasive(hard_run):
    water = hard_run("water_only", "plain")[1]
    abrasive = hard_run("normal_300", "plain")[1]
    assert water["damage_weighted_coating_mass_kg"] < abrasive["damage_weighted_coating_mass_kg"]


@pytest.mark.slow
def test_water_only_jet_damages_less_than_with_abrasive(tmp_path):
    """Over the draft fidelity's 2 us (in 0.3 us no grain has struck yet): water alone
    leaves the coating intact, grains damage it."""
    damaged = {}
    for name in ("water_only", "normal_300"):
        cfg = compose_config([f"hard={name}", "fidelity=test", "fidelity.duration=2.0e-6"])
        run_scene(cfg, tmp_path / name)
        damaged[name] = json.loads((tmp_path / name / "run.json").read_text())[
            "damage_weighted_coating_mass_kg"]
    assert damaged["water_only"] < damaged["normal_300"]


def test_an_unstable_run_is_stopped_by_the_guards(tmp_path):
    """600 m/s with the artificial viscosity off: particles interpenetrate; the pair
    distance guard stops the run, names the particles, and leaves the last good state
    instead of a particles.h5 with garbage in it."""
    cfg = compose_config(["hard=normal_600", "fidelity=test", "sph.av_alpha=0", "sph.av_beta=0"])
    with pytest.raises(SimulationError, match=r"particles \d+ and \d+ are .* dx apart, below "
                                              r"sph.pair_distance_floor"):
        run_scene(cfg, tmp_path)
    assert (tmp_path / "last_good_state.h5").is_file()
    assert not (tmp_path / "particles.h5").exists()
    assert not (tmp_path / "run.json").exists()
    with h5py.File(tmp_path / "last_good_state.h5") as f:
        state = f["snapshot_0000"]
        assert all(np.isfinite(state[k][...]).all() for k in ("position", "velocity", "density"))
