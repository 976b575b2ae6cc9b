"""The absorbing end (scenes/verification/absorbing.py): a plane pulse leaves a bar
through Lysmer-Kuhlemeyer dashpots with a reflection under 5 %, where a clamped end,
the control, reflects it whole."""

import pytest

from awjpipe.cli import run_scene

FRICTIONLESS = "sph=corrected_frictionless"   # the former AWJ numerics, the flow scene's
IMPACT = "sph=total_lagrangian_frictionless"   # the impact patch's and the AWJ scene's


def _reflection(compose, tmp_path, overrides):
    result = run_scene(compose(["scene=absorbing", *overrides]), tmp_path)
    return result["metrics"]["reflection"], result


@pytest.mark.slow
@pytest.mark.parametrize("numerics", [
    "sph=default",
    IMPACT,
    pytest.param(FRICTIONLESS, marks=pytest.mark.xfail(strict=True, reason=(
        "measured: R between -0.041 (at the gauge) and -0.057 (the attenuation-corrected "
        "bound) for a 20-layer pulse, -0.031 / -0.037 for 40 layers: the face is softer "
        "than the dashpot matches (probably the corrected gradient's free-surface force)"))),
])
def test_an_absorbing_end_reflects_under_5_percent(compose, tmp_path, material, numerics):
    r, result = _reflection(compose, tmp_path, [numerics])
    assert r["target"] == 0.0
    assert abs(r["measured"]) < 0.05
    assert abs(result["reflection_at_gauge"]) <= abs(r["measured"])   # the lower bound
    # most of the pulse left through the dashpots, and no more than the piston put in:
    # rho c_L int v^2 dt over the bar's width, v0^2 sin^4 integrating to 3 tau / 8
    scene = compose(["scene=absorbing"])["scene"]
    dx = scene["dx"]
    pulse = (material("zro2").density * scene["piston_speed"] ** 2 * 3.0 / 8.0
             * scene["pulse"] * dx * scene["width"] * dx)
    assert 0.5 < result["dashpot_work_j_per_m"] / pulse < 1.0


@pytest.mark.slow
@pytest.mark.parametrize("numerics", ["sph=default", IMPACT, FRICTIONLESS])
def test_a_clamped_end_reflects_the_pulse_whole(compose, tmp_path, numerics):
    r, result = _reflection(compose, tmp_path, [numerics, "scene.end=clamped"])
    assert abs(r["measured"] - 1.0) < 0.1
    assert result["dashpot_work_j_per_m"] == 0.0
    # the correction for the pulse's loss on its way is what brings the reflection to 1
    assert result["reflection_at_gauge"] < 0.85
