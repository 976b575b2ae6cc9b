"""The explicit time step: the smaller of the CFL limit cfl h / (c_i + |v_i|) and the
acceleration limit cfl_a sqrt(h / |a_i|) over non-kinematic particles (Monaghan, Annu.
Rev. Astron. Astrophys. 30, 1992).

c_i is each material's own sound speed: longitudinal, sqrt(c_b^2 + 4 G / (3 rho)), for a
solid, and with sph.strain_free_speed = bulk (the default) the bulk speed c_b for a
solid whose velocity gradient L is zero by construction, so that its deviatoric stress
cannot change: no shear wave crosses it, and only its EOS stiffness answers its
neighbours.
L is zero by construction for a solid particle with no particle of its own material in
its support (a one-particle grain, a fragment: equations.py takes L from pairs of one
material), and with sph.gradient_correction wherever its own particles do not span M_i
(gradient_correction.py: grains of a few particles).
"""

import math

import numba

from awjpipe.jit import axes, njit, pjit, prange
from awjpipe.materials import params as P
from awjpipe.sph.kernels import SUPPORT
from awjpipe.sph.neighbours import phase_count, phase_members


def mark_strain_free(x, mat, nb, table, own_gradient, correct, h, out):
    """out[i] = True for a solid particle whose L is zero by construction; own_gradient
    and correct as the last rates evaluation left them (fields.Gradients,
    sph.gradient_correction); nb the solver's half list and its stripes
    (fields.Neighbours)."""
    _mark_strain_free(x, mat, nb.nbr, nb.nnb, nb.stripes, nb.colours, table, own_gradient,
                      correct, h, out, numba.get_num_threads(), axes(x))


@pjit
def _mark_strain_free(x, mat, nbr, nnb, stripes, colours, table, own_gradient, correct, h, out,
                      groups, axes):
    n = x.shape[0]
    dim = len(axes)   # jit.axes
    radius2 = (SUPPORT * h) ** 2
    for i in prange(n):
        solid = table[mat[i], P.STRENGTH] != P.STRENGTH_NONE
        out[i] = solid and (not own_gradient[i] if correct else True)
    if correct:
        return
    # without the correction, a solid with a particle of its own material in its support
    # resolves strain; a listed pair of one material clears both. The stripes one colour
    # at a time, as in equations.pair_rates, so that no two threads write one particle.
    for phase in range(phase_count(colours)):
        members, starts = phase_members(stripes, colours, nnb, phase, groups)
        for g in prange(groups):
            for t in range(starts[g], starts[g + 1]):
                i = members[t]
                for k in range(nnb[i]):
                    j = nbr[i, k]
                    if mat[j] != mat[i] or not (out[i] or out[j]):
                        continue
                    r2 = 0.0
                    for d in range(dim):
                        r2 += (x[i, d] - x[j, d]) ** 2
                    if r2 < radius2:
                        out[i] = False
                        out[j] = False


# a pass of its own: with the neighbour scan inlined in this loop it took 8x as long
@njit
def time_step(v, acc, rho, c, mat, kinematic, strain_free, table, h, cfl, cfl_acc):
    """(dt [s], particle index, criterion: 0 CFL, 1 acceleration); strain_free from
    mark_strain_free."""
    n, dim = v.shape
    best, who, crit = math.inf, -1, 0
    for i in range(n):
        vv = 0.0
        aa = 0.0
        for d in range(dim):
            vv += v[i, d] ** 2
            aa += acc[i, d] ** 2
        signal = c[i]
        if strain_free[i]:
            shear = 4.0 * table[mat[i], P.SHEAR] / (3.0 * rho[i])
            signal = math.sqrt(max(c[i] * c[i] - shear, 0.0))
        dt = cfl * h / (signal + math.sqrt(vv))
        if dt < best:
            best, who, crit = dt, i, 0
        if not kinematic[i] and aa > 0.0:
            dt = cfl_acc * math.sqrt(h / math.sqrt(aa))
            if dt < best:
                best, who, crit = dt, i, 1
    return best, who, crit
