"""Johnson-Holmquist JH-2 ceramic model (Johnson & Holmquist 1994), as LS-DYNA
*MAT_JOHNSON_HOLMQUIST_CERAMICS (MAT_110) and OpenRadioss law 79 implement it
(docs/physics.md sec. 2). Paper Eqs. 3-11, Table 1.

Normalised by PHEL and sigma_HEL = 1.5 (HEL - PHEL):
  intact     s_i* = A (P* + T*)^N (1 + C ln eps_rate*)      (0 for P* + T* <= 0)
  fractured  s_f* = min(B (P*)^M (1 + C ln eps_rate*), SFMAX) (0 for P* <= 0)
  current    s*   = s_i* - D (s_i* - s_f*)
  damage     D   += d eps_p / eps_f,  eps_f = max(D1 (P* + T*)^D2, EFMIN)
  pressure   P    = K1 mu + K2 mu^2 + K3 mu^3 + dP (mu > 0), K1 mu + dP (mu <= 0),
             P >= -T (1 - D)
  bulking    dP  <- -K1 mu + sqrt((K1 mu + dP)^2 + 2 beta K1 dU), dU = U(D_old) - U(D_new),
             U = sigma^2 / (6 G), only while D grows in compression
  FS < 0: fail when P* + T* < 0; FS > 0: fail at plastic strain FS; FS = 0: never.
The rate factor is 1 for eps_rate* = eps_rate / EPSI <= 1.
"""

import math

from awjpipe.jit import njit
from awjpipe.materials import params as P
from awjpipe.materials.elastic import radial_return, von_mises


@njit
def rate_factor(C, eps_rate, epsi):
    """1 + C ln(eps_rate/EPSI), and 1 below the reference rate."""
    r = eps_rate / epsi
    if r <= 1.0:
        return 1.0
    return 1.0 + C * math.log(r)


@njit
def intact_strength(A, N, p_star, t_star, rate):
    """Normalised intact strength s_i* [-]."""
    x = p_star + t_star
    if x <= 0.0:
        return 0.0
    return A * x**N * rate


@njit
def fractured_strength(B, M, p_star, rate, sfmax):
    """Normalised fractured strength s_f* [-], capped at SFMAX."""
    if p_star <= 0.0:
        return 0.0
    return min(B * p_star**M * rate, sfmax)


@njit
def fracture_strain(D1, D2, p_star, t_star, efmin):
    """Plastic strain to fracture [-], floored at EFMIN (instant failure in tension)."""
    x = p_star + t_star
    if x <= 0.0:
        return efmin
    return max(D1 * x**D2, efmin)


@njit
def bulking_pressure(K1, mu, dp_old, beta, du):
    """New bulking pressure dP [Pa] after releasing elastic energy du [J/m^3]."""
    return -K1 * mu + math.sqrt((K1 * mu + dp_old) ** 2 + 2.0 * beta * K1 * du)


@njit
def polynomial_pressure(K1, K2, K3, mu):
    """P(mu) [Pa] without bulking: cubic in compression, linear in tension."""
    if mu > 0.0:
        return K1 * mu + K2 * mu * mu + K3 * mu**3
    return K1 * mu


@njit
def strength(prm, p_star, damage, rate):
    """Current yield stress sigma_eq [Pa] at normalised pressure and damage."""
    t_star = prm[P.JH_T] / prm[P.JH_PHEL]
    si = intact_strength(prm[P.JH_A], prm[P.JH_N], p_star, t_star, rate)
    sf = fractured_strength(prm[P.JH_B], prm[P.JH_M], p_star, rate, prm[P.JH_SFMAX])
    return (si - damage * (si - sf)) * prm[P.JH_SIGMA_HEL]


@njit
def jh2_update(prm, mu, s, damage, dp, eps_p, eps_rate, commit):
    """One JH-2 material-point update; s [Pa] (trial deviatoric stress) is returned in place.

    Returns (pressure, damage, bulking pressure, plastic strain); failure by FS sets
    D = 1. With commit False (a predictor stage) the history is left unchanged.
    """
    G = prm[P.SHEAR]
    K1 = prm[P.K1]
    phel = prm[P.JH_PHEL]
    t_star = prm[P.JH_T] / phel
    rate = rate_factor(prm[P.JH_C], eps_rate, prm[P.JH_EPSI])
    p_trial = polynomial_pressure(K1, prm[P.K2], prm[P.K3], mu) + dp
    p_star = p_trial / phel
    y_old = strength(prm, p_star, damage, rate)
    deps = radial_return(s, y_old, G)
    if commit:
        d_new = damage
        if deps > 0.0:
            eps_f = fracture_strain(prm[P.JH_D1], prm[P.JH_D2], p_star, t_star, prm[P.JH_EFMIN])
            d_new = min(damage + deps / eps_f, 1.0)
        eps_p += deps
        fs = prm[P.JH_FS]
        if (fs < 0.0 and p_star + t_star < 0.0) or (fs > 0.0 and eps_p >= fs):
            d_new = 1.0
        if d_new > damage:
            y_new = strength(prm, p_star, d_new, rate)
            if mu > 0.0 and prm[P.JH_BETA] > 0.0:
                du = (y_old * y_old - y_new * y_new) / (6.0 * G)
                dp = bulking_pressure(K1, mu, dp, prm[P.JH_BETA], max(du, 0.0))
            if von_mises(s) > y_new:
                radial_return(s, y_new, G)
            damage = d_new
    pressure = polynomial_pressure(K1, prm[P.K2], prm[P.K3], mu) + dp
    pressure = max(pressure, -prm[P.JH_T] * (1.0 - damage))
    return pressure, damage, dp, eps_p
