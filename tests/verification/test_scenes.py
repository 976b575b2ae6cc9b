"""Verification scenes against their closed forms, run exactly as `awjpipe-run` runs
them (same configs, same stage function); each writes metrics.json."""

import json

import pytest

from awjpipe.cli import run_scene
from awjpipe.checks import ConfigError

# the kernel-corrected formulation with hourglass damping (docs/model.md, "Kernel-corrected solids")
CORRECTED = ["sph=corrected"]
# ... with a frictionless water-solid viscosity (docs/model.md, "Water sliding over the coating")
FRICTIONLESS = ["sph=corrected_frictionless"]
# total-Lagrangian solids (docs/model.md, "Total-Lagrangian solids")
TOTAL_LAGRANGIAN = ["sph=total_lagrangian"]
QUADRATIC = [*TOTAL_LAGRANGIAN, "sph.tl_gradient=quadratic"]
# the AWJ and impact scenes': total-Lagrangian solids, frictionless water-solid viscosity
# (docs/decisions/0030, 0031)
AWJ_NUMERICS = ["sph=total_lagrangian_frictionless"]


def _run(compose, tmp_path, overrides):
    result = run_scene(compose(overrides), tmp_path)
    on_disk = json.loads((tmp_path / "metrics.json").read_text())
    assert on_disk["metrics"].keys() == result["metrics"].keys()
    return result["metrics"]


@pytest.mark.parametrize("target, speed, closed_form", [
    ("rigid", 300.0, 650e6), pytest.param("zro2", 300.0, 607e6, marks=pytest.mark.slow),
    ("rigid", 150.0, 276e6), pytest.param("zro2", 150.0, 261e6, marks=pytest.mark.slow),
])
def test_water_hammer_plateau(compose, tmp_path, target, speed, closed_form):
    m = _run(compose, tmp_path, ["scene=water_hammer", f"scene.target={target}",
                                 f"scene.speed={speed}"])
    plateau = m["plateau_pressure"]
    assert plateau["target"] == pytest.approx(closed_form, rel=2e-3)  # docs/physics.md sec. 4
    assert abs(plateau["measured"] - plateau["target"]) <= 0.10 * plateau["target"]
    assert m["peak_pressure"]["measured"] >= plateau["measured"]


@pytest.mark.slow
def test_elastic_bar_wave_speed(compose, tmp_path):
    m = _run(compose, tmp_path, ["scene=elastic_bar"])["wave_speed"]
    assert m["target"] == pytest.approx(6641.0, abs=1.0)
    assert abs(m["measured"] - m["target"]) <= 0.03 * m["target"]


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason=(
    "known miss of the default numerics: +24 % at 8 layers, +13.6 % at 16 (free surfaces "
    "and zero-energy modes); sph=corrected passes at 16 layers (next test, docs/verification.md)"))
def test_oscillating_plate_period_default_numerics(compose, tmp_path):
    m = _run(compose, tmp_path, ["scene=oscillating_plate"])["period"]
    assert m["target"] == pytest.approx(0.254, abs=5e-4)
    assert abs(m["measured"] - m["target"]) <= 0.05 * m["target"]


@pytest.mark.slow
def test_oscillating_plate_period(compose, tmp_path):
    """Kernel-corrected SPH with hourglass damping at 16 layers; a tenth of GMS's
    artificial stress is kept against the slow growth of a mode that took energy from
    the plate with none (peak tip deflection down 27 % in 1.5 periods)."""
    m = _run(compose, tmp_path, ["scene=oscillating_plate", *CORRECTED, "scene.layers=16",
                                 "scene.materials.plate.artificial_stress=0.1"])["period"]
    assert m["target"] == pytest.approx(0.254, abs=5e-4)
    assert abs(m["measured"] - m["target"]) <= 0.05 * m["target"]


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason=(
    "known miss of the total-Lagrangian solid: +8.9 % at 8 layers, +4.8 % at 12, +3.2 % at "
    "16 with tl_hourglass = 1 (docs/verification.md)"))
def test_oscillating_plate_period_total_lagrangian(compose, tmp_path):
    m = _run(compose, tmp_path, ["scene=oscillating_plate", *TOTAL_LAGRANGIAN])["period"]
    assert abs(m["measured"] - m["target"]) <= 0.05 * m["target"]


@pytest.mark.slow
def test_oscillating_plate_period_converges_with_awj_numerics(compose, tmp_path):
    """The AWJ and impact runs' numerics: the quadratic reference gradient sees the
    bending strain to the plate's faces, within 5 % at 8 layers and 2 % at 16, the error
    falling as the layers double (+3.96 and +1.88 %, docs/verification.md)."""
    plate = compose(["scene=oscillating_plate", *AWJ_NUMERICS])["sph"]
    assert compose(["case=B"])["sph"] == plate == compose(["scene=impact"])["sph"]
    error = {}
    for layers in (8, 16):
        (tmp_path / str(layers)).mkdir()
        m = _run(compose, tmp_path / str(layers), ["scene=oscillating_plate",
                                                   *AWJ_NUMERICS, f"scene.layers={layers}"])
        error[layers] = (m["period"]["measured"] - m["period"]["target"]) / m["period"]["target"]
    assert abs(error[8]) <= 0.05 and abs(error[16]) <= 0.02, error
    assert abs(error[16]) < abs(error[8]), error


@pytest.mark.slow
@pytest.mark.parametrize("numerics", [[], CORRECTED, TOTAL_LAGRANGIAN, QUADRATIC],
                         ids=["standard", "corrected", "total_lagrangian", "quadratic"])
def test_rings_rebound_whole(compose, tmp_path, numerics):
    m = _run(compose, tmp_path, ["scene=rings", *numerics])
    assert m["first_rebound_time"]["passed"]
    assert m["min_pair_distance"]["measured"] >= 0.3
    assert m["fragments_per_ring"]["measured"] == [1, 1]
    assert m["energy_budget"]["measured"] <= 0.05


def test_jh2_point_drivers(compose, tmp_path):
    m = _run(compose, tmp_path, ["scene=jh2_point"])
    failed = [k for k, v in m.items() if not v["passed"]]
    assert failed == []
    assert m["uniaxial_yield_axial_stress"]["rel_error"] < 0.01
    assert m["hydrostatic_pressure"]["rel_error"] < 1e-9


def _slip_passes(compose, tmp_path, numerics):
    m = _run(compose, tmp_path, ["scene=slip", *numerics])
    assert m["peak_block_stress"]["target"] == 0.0 and m["damaged_particles"]["target"] == 0
    return m["peak_block_stress"]["passed"] and m["damaged_particles"]["passed"]


@pytest.mark.parametrize("numerics", [AWJ_NUMERICS, FRICTIONLESS],
                         ids=["total_lagrangian_frictionless", "corrected_frictionless"])
def test_slip_leaves_the_block_unloaded(compose, tmp_path, numerics):
    """Inviscid water sliding at 300 m/s over JH-2 ZrO2: no damage, and the block's
    stress under a tenth of the dynamic pressure (0.083 q measured with the AWJ scene's
    numerics, 0.086 q with the flow scene's updated-Lagrangian coating)."""
    assert _slip_passes(compose, tmp_path, numerics)


@pytest.mark.xfail(strict=True, reason=(
    "known defect of the default numerics: 31 q peak stress and 127 particles fractured "
    "(water velocities in the coating's continuity, and the pair viscosity's friction)"))
def test_slip_leaves_the_block_unloaded_default_numerics(compose, tmp_path):
    assert _slip_passes(compose, tmp_path, [])


@pytest.mark.xfail(strict=True, reason=(
    "the pair viscosity's friction: 6.7 q peak stress (no damage) with sph=corrected"))
def test_slip_leaves_the_block_unloaded_corrected_numerics(compose, tmp_path):
    assert _slip_passes(compose, tmp_path, CORRECTED)


# the AWJ scene's one-particle grain: alumina with pressure only, and no tension
PRESSURE_ONLY_ALUMINA = ["scene.flyer=abrasive", "scene.materials.abrasive.strength=none",
                         "+scene.materials.abrasive.pressure_cutoff=0.0"]


@pytest.mark.slow
@pytest.mark.parametrize("numerics, flyer, c_flyer, rho_flyer", [
    ([], [], 6641.0, 5850.0), ([], PRESSURE_ONLY_ALUMINA, 9003.0, 3420.0),
    (FRICTIONLESS, [], 6641.0, 5850.0), (FRICTIONLESS, PRESSURE_ONLY_ALUMINA, 9003.0, 3420.0),
    (TOTAL_LAGRANGIAN, [], 6641.0, 5850.0),
], ids=["default-zro2", "default-pressure_only_alumina", "corrected_frictionless-zro2",
        "corrected_frictionless-pressure_only_alumina", "total_lagrangian-zro2"])
def test_spall_plate_impact(compose, tmp_path, numerics, flyer, c_flyer, rho_flyer):
    """A 200 um flyer strikes a 600 um ZrO2 target at 50 m/s as a separate body: the
    stress crosses the contact at the impedance match (0.97 GPa ZrO2 on ZrO2, the
    acoustic v Z_f Z_t / (Z_f + Z_t) to 0.5 %), the rear face reaches twice the
    particle speed, and JH-2 fractures only where the reflected tension meets the
    pulse's tail, d c_t / c_f below the rear face. Under sph=corrected with M_i over
    the own material only, the ZrO2 flyer's stress crossed 30 % low."""
    m = _run(compose, tmp_path, ["scene=spall", *flyer, *numerics])
    z_f, z_t = rho_flyer * c_flyer, 5850.0 * 6641.0
    assert m["impact_stress"]["target"] == pytest.approx(50.0 * z_f * z_t / (z_f + z_t), rel=1e-2)
    assert m["impact_stress"]["rel_error"] <= 0.05
    assert m["rear_face_speed"]["rel_error"] <= 0.05
    assert abs(m["spall_plane_depth"]["measured"] - 200e-6 * 6641.0 / c_flyer) <= 2 * 10e-6
    assert m["fractured_without_tension"]["measured"] == 0


@pytest.mark.parametrize("overrides, key", [
    (["scene.speed=200"], "scene.speed"),
    (["scene.flyer=abrasive", "scene.materials.abrasive.density=8000.0"],
     "scene.materials.abrasive"),
    (["scene.materials.zro2.strength=elastic"], "scene.materials.zro2.strength"),
])
def test_spall_refuses_what_its_closed_form_does_not_cover(compose, tmp_path, overrides, key):
    """An impact above the HEL, a flyer of higher impedance than the target (it would
    not leave after one reverberation), a target that cannot spall."""
    with pytest.raises(ConfigError, match=key):
        run_scene(compose(["scene=spall", *overrides]), tmp_path)


@pytest.mark.slow
def test_taylor_anvil_final_length_and_foot(compose, tmp_path):
    """Johnson-Cook copper in the SPH loop against the Taylor test (scenes/verification/taylor.py), with
    the kernel-corrected numerics and Balsara's switch: the plain viscosity, felt as
    strength in the plastic flow, makes the rod 16 % too long at 12 spacings across
    (docs/verification.md, "Taylor anvil")."""
    result = run_scene(compose(["scene=taylor", *CORRECTED, "sph.av_switch=balsara"]),
                       tmp_path)
    m = result["metrics"]
    assert m["final_length"]["target"] == pytest.approx(16.2e-3)
    assert m["foot_diameter"]["target"] == pytest.approx(13.5e-3)
    assert (m["final_length"]["tolerance"], m["foot_diameter"]["tolerance"]) == (0.12, 0.15)
    assert result["kinetic_energy_left"] < 0.01          # it has stopped
    for name in ("final_length", "foot_diameter"):
        assert m[name]["rel_error"] <= m[name]["tolerance"], name
