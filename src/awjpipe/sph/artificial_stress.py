"""Artificial stress against the tensile instability in solids (Gray, Monaghan and
Swift, CMAME 190, 2001; Monaghan, JCP 159, 2000):

    R_i = -eps sigma'_k / rho_i^2  along each principal direction k where the principal
          stress sigma'_k is tensile, 0 where it is compressive,
    dv_i/dt += sum_j m_j (R_i + R_j) f_ij^n grad_i W_ij,   f_ij = W(r_ij) / W(dx),

between particles of one solid, with the material's `artificial_stress` (eps) and
n = sph.artificial_stress_exponent. The work it does is booked on its own.
"""

from awjpipe.jit import njit, pjit, prange
from awjpipe.materials import params as P
from awjpipe.sph.kernels import shape_w
from awjpipe.sph.tensor import principal_2d, set_zero, symmetric_eigen3


@pjit
def artificial_stress(table, mat, rho, p, s, dim, R, work, vecs):
    """R of every particle [Pa / (kg/m^3)^2]; `work` and `vecs` are (N, 3, 3) scratch for
    the 3D eigen-decomposition."""
    for i in prange(rho.shape[0]):
        set_zero(R, i)
        eps = table[mat[i], P.ART_STRESS]
        if eps == 0.0:
            continue
        scale = -eps / (rho[i] * rho[i])
        if dim == 2:
            s1, s2, cs, sn = principal_2d(s[i, 0, 0] - p[i], s[i, 1, 1] - p[i], s[i, 0, 1])
            r1 = scale * s1 if s1 > 0.0 else 0.0
            r2 = scale * s2 if s2 > 0.0 else 0.0
            R[i, 0, 0] = cs * cs * r1 + sn * sn * r2
            R[i, 1, 1] = sn * sn * r1 + cs * cs * r2
            R[i, 0, 1] = cs * sn * (r1 - r2)
            R[i, 1, 0] = R[i, 0, 1]
        else:
            sigma = work[i]
            vec = vecs[i]
            for a in range(3):
                for b in range(3):
                    sigma[a, b] = s[i, a, b] - (p[i] if a == b else 0.0)
            symmetric_eigen3(sigma, vec)
            for k in range(3):
                if sigma[k, k] > 0.0:
                    rk = scale * sigma[k, k]
                    for a in range(3):
                        for b in range(3):
                            R[i, a, b] += rk * vec[a, k] * vec[b, k]


@njit
def _ipow(x, n):
    out = 1.0
    for _ in range(n):
        out *= x
    return out


@njit(inline="always")
def artificial_stress_pair(R, i, j, dx0, dx1, dx2, kid, q, w_norm, w_dx, exponent, dim):
    """(R_i + R_j) f_ij^n x_ij: with F_ij, the pair's acceleration term per m_j."""
    fn = _ipow(shape_w(kid, q) * w_norm / w_dx, exponent)
    g0 = ((R[i, 0, 0] + R[j, 0, 0]) * dx0 + (R[i, 0, 1] + R[j, 0, 1]) * dx1) * fn
    g1 = ((R[i, 1, 0] + R[j, 1, 0]) * dx0 + (R[i, 1, 1] + R[j, 1, 1]) * dx1) * fn
    g2 = 0.0
    if dim == 3:
        g0 += (R[i, 0, 2] + R[j, 0, 2]) * dx2 * fn
        g1 += (R[i, 1, 2] + R[j, 1, 2]) * dx2 * fn
        g2 = ((R[i, 2, 0] + R[j, 2, 0]) * dx0 + (R[i, 2, 1] + R[j, 2, 1]) * dx1
              + (R[i, 2, 2] + R[j, 2, 2]) * dx2) * fn
    return g0, g1, g2
