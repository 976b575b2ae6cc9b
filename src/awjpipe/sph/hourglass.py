"""Hourglass damping between solid particles of one body (sph.hourglass = zeta).

The collocated SPH gradient cannot see zero-energy (zigzag) modes. This term damps
the relative velocity that the mean gradient does not explain, as a Morris-type
viscosity nu = zeta c h on the residual; penalising the departure from the linear
field follows Ganzenmueller (CMAME 286, 2015):

    dv_i/dt += sum_j 2 m_j zeta c_ij h / rho_ij (r^2 / (r^2 + eta^2)) e_ij F_ij,
    e_ij = v_i - v_j - (L_i + L_j) x_ij / 2,   grad_i W_ij = F_ij x_ij

It is zero for a linear velocity field; what it dissipates is booked with the
viscosity.
"""

from awjpipe.jit import njit


@njit(inline="always")
def hourglass_pair(L, i, j, dv0, dv1, dv2, dx0, dx1, dx2, r2, eta2, h, c_i, c_j, rho_i, rho_j,
                   zeta, dim):
    """(k, e0, e1, e2): the damping coefficient k [1/(m^2 s) per F] and the residual e
    [m/s]; the pair's acceleration term is m_j k e F_ij."""
    e0 = dv0 - 0.5 * ((L[i, 0, 0] + L[j, 0, 0]) * dx0 + (L[i, 0, 1] + L[j, 0, 1]) * dx1
                      + (L[i, 0, 2] + L[j, 0, 2]) * dx2)
    e1 = dv1 - 0.5 * ((L[i, 1, 0] + L[j, 1, 0]) * dx0 + (L[i, 1, 1] + L[j, 1, 1]) * dx1
                      + (L[i, 1, 2] + L[j, 1, 2]) * dx2)
    e2 = dv2 - 0.5 * ((L[i, 2, 0] + L[j, 2, 0]) * dx0 + (L[i, 2, 1] + L[j, 2, 1]) * dx1
                      + (L[i, 2, 2] + L[j, 2, 2]) * dx2) if dim == 3 else 0.0
    k = zeta * (c_i + c_j) * h * r2 / ((r2 + eta2) * (rho_i + rho_j)) * 2.0
    return k, e0, e1, e2
