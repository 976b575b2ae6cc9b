"""Richardson extrapolation, the Pareto front and the damage depth of the speed-vs-error
study."""

import math

import numpy as np
import pytest

from awjpipe import CONF_DIR
from awjpipe.analysis.profiles import Snapshot
from awjpipe.analysis.speed_vs_error import (damage_depth, pareto_front, richardson,
                                             table_stage, verification_columns)
from awjpipe.scenes.parts.geometry import lattice
from awjpipe.checks import ConfigError
from awjpipe.config.compose import compose_config
from awjpipe.plan import numerics_overrides, study_plan


def test_richardson_recovers_order_and_limit():
    exact, c = 3.0, 0.7
    values = [exact + c * h**2 for h in (4.0, 2.0, 1.0)]     # second order
    p, value = richardson(*values)
    assert abs(p - 2.0) < 1e-12 and abs(value - exact) < 1e-12


def test_richardson_refuses_non_converging_ladders():
    assert all(math.isnan(v) for v in richardson(1.0, 2.0, 1.5))   # oscillating
    assert all(math.isnan(v) for v in richardson(1.0, 1.5, 2.5))   # diverging


def test_damage_depth_follows_the_fracture_from_the_surface_not_the_bottom():
    """A block 20 x 15 spacings; a fractured column 4 spacings deep under the surface and a
    fractured bottom row: the depth is the column's."""
    dx = 1.0e-5
    xz = lattice([-10 * dx, -15 * dx], [10 * dx, 0.0], dx)
    column = (np.abs(xz[:, 0]) < dx) & (xz[:, 1] > -4 * dx)
    bottom = xz[:, 1] < -14 * dx
    damage = np.where(column | bottom, 1.0, 0.3)
    snap = Snapshot(np.column_stack([xz, np.zeros(len(xz))]), np.zeros(len(xz), int),
                    damage, np.ones(len(xz)), 0.0, 2, coating=0)
    assert damage_depth(snap, dx) == pytest.approx(3.5 * dx)
    # with the column joined to the bottom row the fracture runs through the block
    damage[np.abs(xz[:, 0]) < dx] = 1.0
    assert damage_depth(snap, dx) == pytest.approx(14.5 * dx)
    assert damage_depth(Snapshot(snap.position, snap.material, np.zeros(len(xz)),
                                 snap.density, 0.0, 2, 0), dx) == 0.0


def test_pareto_front():
    cost = [1.0, 2.0, 3.0, 4.0, 2.5]
    error = [0.5, 0.2, 0.3, 0.1, np.nan]
    assert pareto_front(cost, error).tolist() == [True, True, False, True, False]


def test_verification_takes_a_runs_numerics_and_only_the_materials_a_scene_has():
    awj = compose_config(["case=B", "sph=corrected_frictionless", "sph.cfl=0.6"])["sph"]
    overrides = ["fidelity.dx=1e-5", "sph.cfl=0.6", "scene.standoff=2e-4",
                 "scene.materials.water.density_diffusion=0.0",
                 "scene.materials.abrasive.strength=elastic"]
    assert numerics_overrides(awj, ["scene=water_hammer"], overrides) == [
        "sph.cfl=0.6", "sph.gradient_correction=true", "sph.hourglass=1.0",
        "sph.interface_viscosity=normal", "scene.materials.water.density_diffusion=0.0"]
    assert numerics_overrides(compose_config(["scene=slip"])["sph"], ["scene=slip"]) == []


def test_study_plan_shares_verification_runs_between_spacings():
    plan = study_plan(CONF_DIR / "study" / "test.yaml")
    by_variant = {p["variant"]: p["verification"]["elastic_bar"] for p in plan["points"]}
    assert by_variant["dx_20um"] == by_variant["test"] == by_variant["dx_5um"]
    assert len({by_variant["test"], by_variant["cfl_0.15"],
                by_variant["no_artificial_viscosity"]}) == 3
    assert len(plan["verification"]) == 3
    # the AWJ scene's numerics reach the bar (its own default is the plain one)
    assert plan["verification"][by_variant["cfl_0.15"]]["overrides"] == [
        "scene=elastic_bar", "sph.cfl=0.15", "sph.gradient_correction=true",
        "sph.hourglass=1.0", "sph.interface_viscosity=normal", "sph.solid=total_lagrangian",
        "sph.tl_gradient=quadratic"]


def test_verification_columns():
    checks = {"a": {"metrics": {"wave_speed": {"rel_error": 0.01}, "arrival": {"measured": 1}}},
              "b": {"stopped": "step 3: ...", "metrics": {}}}
    assert verification_columns({"bar": "a", "hammer": "b"}, checks) == {
        "verify_bar_status": "ok", "verify_bar_wave_speed_rel_error": 0.01,
        "verify_hammer_status": "stopped"}


@pytest.mark.parametrize("edit, key", [
    ("verificaton:\n  elastic_bar: [scene=elastic_bar]\n", "study.verificaton"),
    ("verification:\n  elastic_bar: scene=elastic_bar\n", "study.verification.elastic_bar"),
])
def test_study_config_errors_name_the_key(tmp_path, edit, key):
    text = (CONF_DIR / "study" / "test.yaml").read_text().replace(
        "verification:\n  elastic_bar: [scene=elastic_bar]\n", edit)
    (tmp_path / "bad.yaml").write_text(text)
    with pytest.raises(ConfigError, match=rf"^{key}: "):
        study_plan(tmp_path / "bad.yaml")


def test_figure_is_drawn_where_no_relative_error_exists(tmp_path):
    """At an angle where the finest run has no pit and no damage every error is NaN:
    the panel says so instead of failing on a log axis with no data."""
    import pandas as pd
    from awjpipe.plots.verification import speed_vs_error
    rows = [{"variant": v, "angle_deg": a, "status": "ok", "wall_time_s": w,
             "is_reference": v == "fine", "is_default": v == "coarse", "reference": "fine",
             "pareto_error": e if a == 90.0 else math.nan, "pareto_comparable": True,
             "on_pareto_front": v != "fine"}
            for a in (30.0, 90.0) for v, w, e in (("coarse", 1.0, 0.5), ("fine", 10.0, 0.0))]
    pd.DataFrame(rows).to_csv(tmp_path / "table.csv", index=False)
    speed_vs_error(tmp_path / "table.csv", tmp_path / "figure.png")
    assert (tmp_path / "figure.png").stat().st_size > 1000


def test_table_measures_another_scene_against_its_own_finest_run(tmp_path):
    """A spacing ladder of the study's scene (damaged mass 3 + 0.7 dx^2), a seed variant
    of the default 10 % off, and a one-grain ladder (5 + dx) with its own reference: the
    grain runs are measured against their finest run, stay off the Pareto front and get
    the Richardson limit of their own ladder; the summary states the seed scatter."""
    import json
    import pandas as pd
    values = {"coarse": (4.0, 3.0 + 0.7 * 16), "mid": (2.0, 3.0 + 0.7 * 4), "fine": (1.0, 3.7),
              "mid_seed_2": (2.0, 1.1 * (3.0 + 0.7 * 4)),
              "grain_4": (4.0, 9.0), "grain_2": (2.0, 7.0), "grain_1": (1.0, 6.0)}
    points, paths = [], []
    for name, (dx, mass) in values.items():
        grain = name.startswith("grain")
        points.append({"variant": name, "angle_deg": 90.0, "overrides": "",
                       "ladder": "single_grain" if grain else
                       "seed" if "seed" in name else "spacing",
                       "baseline": "grain_1" if grain else "mid" if "seed" in name else "fine",
                       "reference": "grain_1" if grain else "fine"})
        paths.append(tmp_path / f"{name}.json")
        paths[-1].write_text(json.dumps({
            "status": "ok", "wall_time_s": 1.0 / dx**3, "dim": 2, "dx_m": dx,
            "nozzle_diameter_m": 2e-4, "max_depth": 0.0, "width": 0.0, "x_deepest": 0.0,
            "eroded_mass": 0.0, "damage_depth": 1e-5, "damaged_mass": mass}))
    study = {"name": "t", "reference": "fine", "default": "mid"}
    t = table_stage(points, study, paths, tmp_path / "out").set_index("variant")
    assert t.loc["grain_2", "damaged_mass_rel_error_vs_reference"] == pytest.approx(1.0 / 6.0)
    assert t.loc["mid", "damaged_mass_rel_error_vs_reference"] == pytest.approx(2.1 / 3.7)
    assert not t.loc[["grain_4", "grain_2", "grain_1"], "pareto_comparable"].any()
    assert t.loc[["coarse", "mid", "mid_seed_2"], "pareto_comparable"].all()
    assert t.loc["grain_4", "damaged_mass_richardson"] == pytest.approx(5.0)
    assert t.loc["mid_seed_2", "damaged_mass_richardson"] == pytest.approx(3.0)
    summary = pd.read_csv(tmp_path / "out" / "summary.csv")
    assert summary["seed_runs"].tolist() == [1]
    assert summary["damaged_mass_seed_scatter"].iloc[0] == pytest.approx(0.1)
    from awjpipe.plots.verification import convergence
    convergence(tmp_path / "out" / "table.csv", tmp_path / "convergence.png")
    assert (tmp_path / "convergence.png").stat().st_size > 1000
