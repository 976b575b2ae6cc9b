"""Continuity: the density rate of each particle.

In the form that stays accurate across density ratios (each particle uses its own
density; e.g. Monaghan 2005, Colagrossi and Landrini 2003):

    drho_i/dt = rho_i sum_j V_j (v_i - v_j) . grad_i W_ij,   V_j = m_j / rho_j

over all neighbours. A fluid sliding over a solid then puts its tangential velocity
jump, which is not the solid's strain, into the solid's density rate (the `slip`
scene), so with sph.gradient_correction a solid whose own particles span M_i takes
its continuity from its own body, as -rho_i tr L_i (exact up to a free surface), plus
the corrected form above over the neighbours of other solid bodies: their approach is
the contact's compression, which neither body's own L sees. A lone particle (a
one-particle grain) keeps the all-neighbour form.
"""

from awjpipe.jit import njit


@njit(inline="always")
def continuity_pair(own_gradient_i, contact, vol_j, vr, dv0, dv1, dv2, b0, b1, b2, F):
    """Pair j's share of sum_j V_j (v_i - v_j) . grad_i W_ij [1/s]; vr = v_ij . x_ij,
    grad_i W_ij = F x_ij, and b = M_i^-1 x_ij is the corrected direction."""
    if not own_gradient_i:
        return vol_j * vr * F
    if contact:
        return vol_j * (dv0 * b0 + dv1 * b1 + dv2 * b2) * F
    return 0.0


@njit(inline="always")
def density_rate(rho_i, div, L, i, own_gradient_i, diffusion_rate):
    """drho_i/dt [kg/m^3/s] from the pair sum `div`, the own body's -tr L_i where it
    spans, and the density diffusion's rate."""
    if own_gradient_i:
        div -= L[i, 0, 0] + L[i, 1, 1] + L[i, 2, 2]   # corrected, own body's velocities
    return rho_i * div - diffusion_rate
