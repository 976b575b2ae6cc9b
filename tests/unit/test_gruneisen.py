"""Mie-Grueneisen EOS on the Hugoniot and at rest (docs/physics.md sec. 3)."""

import pytest

from awjpipe.materials import params as P
from awjpipe.materials.gruneisen import (gruneisen_pressure, gruneisen_sound_speed,
                                         hugoniot_state)


def _eos_args(mat):
    r = mat.row
    return (r[P.RHO0], r[P.GR_C], r[P.GR_S1], r[P.GR_S2], r[P.GR_S3], r[P.GR_GAMMA0], r[P.GR_A])


@pytest.mark.parametrize("name, up, us_check, p_check", [
    ("water", 150.0, 1839.9, 276.0e6),
    ("water", 300.0, 2166.8, 650.0e6),
    ("abrasive", 300.0, 8110.9, 8.32e9),
])
def test_pressure_on_hugoniot_is_rho0_us_up(material, name, up, us_check, p_check):
    args = _eos_args(material(name))
    rho0, C, S1, S2, S3 = args[:5]
    us, mu, eta = hugoniot_state(C, S1, S2, S3, up)
    p_h = rho0 * us * up
    e_h = 0.5 * p_h * eta  # Rankine-Hugoniot energy per reference volume
    assert gruneisen_pressure(*args, mu, e_h) == pytest.approx(p_h, rel=1e-9)
    assert us == pytest.approx(us_check, abs=0.05)   # docs/physics.md sec. 3, printed to 0.1 m/s
    assert p_h == pytest.approx(p_check, rel=2e-3)


def test_water_300_compression_check_value(material):
    r = material("water").row
    _, mu, _ = hugoniot_state(r[P.GR_C], r[P.GR_S1], r[P.GR_S2], r[P.GR_S3], 300.0)
    assert mu == pytest.approx(0.16070, abs=5e-6)


def test_expanded_branch_is_linear_and_sound_speed_at_rest(material):
    args = _eos_args(material("water"))
    rho0, C = args[0], args[1]
    assert gruneisen_pressure(*args, -0.01, 0.0) == pytest.approx(rho0 * C * C * -0.01, rel=1e-12)
    assert gruneisen_pressure(*args, -0.01, 2.0e5) == pytest.approx(
        rho0 * C * C * -0.01 + args[5] * 2.0e5, rel=1e-12)
    assert gruneisen_sound_speed(*args, 0.0, 0.0, 0.0) == pytest.approx(C, rel=1e-6)
