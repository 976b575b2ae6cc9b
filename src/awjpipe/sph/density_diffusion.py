"""delta-SPH density diffusion within one fluid (Molteni and Colagrossi, Comput. Phys.
Commun. 180, 2009):

    drho_i/dt += delta h c0 sum_j V_j psi_ij . grad_i W_ij,
    psi_ij = 2 (rho_j - rho_i) x_ji / r^2

With grad_i W_ij = F x_ij, psi_ij . grad_i W_ij = -2 (rho_j - rho_i) F, so the pair
sum is of V_j (rho_j - rho_i) F. It acts between particles of one material, with the
material's `density_diffusion` (delta) and reference sound speed (c0).
"""

from awjpipe.jit import njit


@njit(inline="always")
def diffusion_pair(vol_j, rho_i, rho_j, F):
    """Pair j's share of sum_j V_j (rho_j - rho_i) F [kg/m^3/m^2]."""
    return vol_j * (rho_j - rho_i) * F


@njit(inline="always")
def diffusion_rate(delta, h, c0, pair_sum):
    """The diffusion's share of -drho_i/dt [kg/m^3/s]."""
    return 2.0 * delta * h * c0 * pair_sum
