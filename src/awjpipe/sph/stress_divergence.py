"""The stress divergence: the momentum equation with the full Cauchy stress
sigma = -p I + s,

    dv_i/dt = sum_j m_j (sigma_i b_i + sigma_j b_j) / (rho_i rho_j) F_ij

where grad_i W_ij = F_ij x_ij and b = x_ij in standard SPH. With
sph.gradient_correction, b_i = M_i^-1 x_ij (gradient_correction.py) between solid
particles, so the forces are the same corrected operator as L and the work they do is
exactly the stress power sum_i V_i sigma_i : L_i (the energy stays closed). The
deviatoric part acts where either particle is a solid: within one solid, and between
two solids of different materials, which meet by contact (pressure, both deviatoric
stresses and the viscosity).
"""

from awjpipe.jit import njit


@njit(inline="always")
def pressure_force(p_i, p_j, inv_rr, bi0, bi1, bi2, bj0, bj1, bj2):
    """-(p_i b_i + p_j b_j) / (rho_i rho_j), with inv_rr = 1 / (rho_i rho_j)."""
    return (-(p_i * bi0 + p_j * bj0) * inv_rr, -(p_i * bi1 + p_j * bj1) * inv_rr,
            -(p_i * bi2 + p_j * bj2) * inv_rr)


@njit(inline="always")
def add_deviatoric_force(f0, f1, f2, s, i, j, inv_rr, bi0, bi1, bi2, bj0, bj1, bj2, dim):
    """f + (s_i b_i + s_j b_j) / (rho_i rho_j); the third component only in 3D."""
    f0 += (s[i, 0, 0] * bi0 + s[i, 0, 1] * bi1 + s[j, 0, 0] * bj0 + s[j, 0, 1] * bj1) * inv_rr
    f1 += (s[i, 1, 0] * bi0 + s[i, 1, 1] * bi1 + s[j, 1, 0] * bj0 + s[j, 1, 1] * bj1) * inv_rr
    if dim == 3:
        f0 += (s[i, 0, 2] * bi2 + s[j, 0, 2] * bj2) * inv_rr
        f1 += (s[i, 1, 2] * bi2 + s[j, 1, 2] * bj2) * inv_rr
        f2 += (s[i, 2, 0] * bi0 + s[i, 2, 1] * bi1 + s[i, 2, 2] * bi2
               + s[j, 2, 0] * bj0 + s[j, 2, 1] * bj1 + s[j, 2, 2] * bj2) * inv_rr
    return f0, f1, f2
