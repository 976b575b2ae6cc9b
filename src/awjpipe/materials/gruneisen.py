"""Mie-Grueneisen equation of state in the LS-DYNA (*EOS_GRUNEISEN) form.

mu = rho/rho0 - 1, E = internal energy per unit REFERENCE volume [J/m^3]:
  compressed (mu > 0):
    p = rho0 C^2 mu [1 + (1 - g0/2) mu - (a/2) mu^2]
        / [1 - (S1 - 1) mu - S2 mu^2/(mu + 1) - S3 mu^3/(mu + 1)^2]^2 + (g0 + a mu) E
  expanded (mu <= 0):
    p = rho0 C^2 mu + (g0 + a mu) E
The paper's Eq. 12 prints S3 mu^3/(1 + mu); the squared (mu + 1) is the form that
reproduces the Hugoniot (docs/physics.md sec. 3).
"""

import math

from awjpipe.jit import njit


@njit
def cold_pressure(rho0, C, S1, S2, S3, g0, a, mu):
    """Energy-independent part of p [Pa]."""
    if mu <= 0.0:
        return rho0 * C * C * mu
    num = rho0 * C * C * mu * (1.0 + (1.0 - 0.5 * g0) * mu - 0.5 * a * mu * mu)
    den = 1.0 - (S1 - 1.0) * mu - S2 * mu * mu / (mu + 1.0) - S3 * mu**3 / (mu + 1.0) ** 2
    return num / (den * den)


@njit
def gruneisen_pressure(rho0, C, S1, S2, S3, g0, a, mu, E):
    """p(mu, E) [Pa], E in J/m^3 of reference volume."""
    return cold_pressure(rho0, C, S1, S2, S3, g0, a, mu) + (g0 + a * mu) * E


@njit
def gruneisen_sound_speed(rho0, C, S1, S2, S3, g0, a, mu, E, p):
    """Isentropic sound speed [m/s]: c^2 = (dp/drho)_E + (p/rho^2) (dp/de)_rho.

    The mu-derivative of the cold curve is a central difference; c is floored at
    C/2 so an expanded state never makes the step larger than at rest.
    """
    dmu = 1e-7
    dpdmu = (cold_pressure(rho0, C, S1, S2, S3, g0, a, mu + dmu)
             - cold_pressure(rho0, C, S1, S2, S3, g0, a, mu - dmu)) / (2.0 * dmu) + a * E
    rho = rho0 * (1.0 + mu)
    c2 = dpdmu / rho0 + (g0 + a * mu) * rho0 * p / (rho * rho)
    return math.sqrt(max(c2, 0.25 * C * C))


def hugoniot_state(C, S1, S2, S3, up):
    """Shock speed Us [m/s], compression mu and eta = up/Us for particle speed up.

    Solves Us = C + S1 up + S2 up (up/Us) + S3 up (up/Us)^2 by fixed-point iteration.
    """
    us = C + S1 * up
    for _ in range(200):
        eta = up / us
        us_new = C + S1 * up + S2 * up * eta + S3 * up * eta * eta
        if abs(us_new - us) < 1e-13 * abs(us):
            us = us_new
            break
        us = us_new
    eta = up / us
    return us, eta / (1.0 - eta), eta
