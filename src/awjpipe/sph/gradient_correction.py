"""The kernel-gradient correction of solids (sph.gradient_correction) and the pre-pass
that the pair pass needs first.

Velocity gradient of a solid, from neighbours of its own material only (a fluid sliding
past does not shear the solid's surface, and a grain of another solid is a separate
body: with L over all solids the coating's strain rate saw an alumina grain 2h away,
before it struck, and that alone fractured ZrO2 under elastic grains):

    L_i = sum_j V_j (v_j - v_i) (x) B_i grad_i W_ij

B = I is standard SPH. With the correction, B_i = M_i^-1,
M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij (Randles and Libersky, CMAME 139, 1996;
Bonet and Lok, CMAME 180, 1999), used in L, in the stress forces between solids and in
the solids' continuity (continuity.py): L is then exact for a linear velocity field up
to a free surface. M_i spans the solids of every body, and the contact's forces and
compression use B_i too, so two bodies pressed together at one stress are in
equilibrium as one body is; only L, the strain rate, stays each body's own. (With M_i
over its own material and the contact uncorrected, the `spall` scene's impact stress
crossed the contact 30 % low.) Where a solid's own particles do not span M_i (a grain
of one or two particles) they resolve no strain: L_i = 0, B_i = I.
"""

import math

import numba
import numpy as np

from awjpipe.jit import axes, njit, pjit, prange
from awjpipe.materials import params as P
from awjpipe.sph.kernels import SUPPORT, norm, shape_f
from awjpipe.sph.neighbours import phase_count, phase_members
from awjpipe.sph.tensor import add_outer, invert_or_identity, set_identity, set_zero


def solid_gradients(state, nb, table, opt, grad):
    """Before the pair pass, for the options that need every particle's gradient there:
    grad.L of each solid from its neighbours of the same material; grad.minv = M_i^-1
    over its solid neighbours (the identity unless `opt.correct`, for fluids, and where M
    over its own material, in the scratch grad.m_own, is near singular; grad.own_gradient
    is true where it is not, so L_i is the solid's own); and, with `opt.with_colour`, for
    every particle the gradient of each solid material m's colour function,
    colour_i,m = sum_j V_j grad_i W_ij over neighbours j of material m [1/m] (it points into
    that solid near its surface), and for each solid grad.fill, the fraction of its kernel
    support that particles of its own material fill (on a 2D lattice with hdx 1.3: 0.99
    inside, 0.61 on a flat surface, 0.38 at a square corner, 0.19 in a grain of 2 x 2).

    Each pair is evaluated once, at its lower index, over the stripes one colour at a time
    as in equations.pair_rates, so the sums do not depend on the thread count."""
    # arrays one by one into the parallel kernel (numba issues #5872, #7135: see
    # equations.pair_rates)
    _gradient_loop(state.x, state.v, state.mass, state.rho, state.mat, nb.nbr, nb.nnb,
                   nb.stripes, nb.colours, table, opt.kid, opt.h, opt.correct, opt.with_colour,
                   *grad, numba.get_num_threads(), axes(state.x))


@pjit
def _gradient_loop(x, v, mass, rho, mat,                      # of fields.PairState
                   nbr, nnb, stripes, colours, table,         # fields.Neighbours, table
                   kid, h, correct, with_colour,              # of fields.pair_options
                   minv, m_own, L, own_gradient, colour, fill,   # fields.Gradients
                   groups, axes):   # jit.axes
    n = x.shape[0]
    dim = len(axes)
    inv_h = 1.0 / h
    f_norm = norm(kid, h, dim) * inv_h * inv_h
    radius = SUPPORT * h
    support = math.pi * radius**2 if dim == 2 else 4.0 / 3.0 * math.pi * radius**3
    solid = np.empty(n, np.bool_)
    vol = np.empty(n)
    own = np.zeros(n)   # volume of a solid's own material in its support [m^3] (m^2 in 2D)
    for i in prange(n):
        solid[i] = table[mat[i], P.STRENGTH] != P.STRENGTH_NONE
        vol[i] = mass[i] / rho[i]
        for m in range(colour.shape[1]):
            for a in range(3):
                colour[i, m, a] = 0.0
        set_zero(minv, i)
        set_zero(m_own, i)
        set_zero(L, i)
    for phase in range(phase_count(colours)):
        members, starts = phase_members(stripes, colours, nnb, phase, groups)
        for g in prange(groups):
            for t in range(starts[g], starts[g + 1]):
                i = members[t]
                solid_i, mat_i, vol_i = solid[i], mat[i], vol[i]
                xi0, xi1 = x[i, 0], x[i, 1]
                vi0, vi1 = v[i, 0], v[i, 1]
                xi2 = x[i, 2] if dim == 3 else 0.0
                vi2 = v[i, 2] if dim == 3 else 0.0
                takes_j = solid_i or with_colour
                for slot in range(nnb[i]):
                    j = nbr[i, slot]   # j > i: the solver's half list
                    solid_j = solid[j]
                    to_i = solid_j and takes_j
                    to_j = solid_i and (solid_j or with_colour)
                    if not (to_i or to_j):
                        continue
                    mat_j = mat[j]
                    same = mat_j == mat_i
                    dx0 = xi0 - x[j, 0]
                    dx1 = xi1 - x[j, 1]
                    dx2 = xi2 - x[j, 2] if dim == 3 else 0.0
                    q = math.sqrt(dx0 * dx0 + dx1 * dx1 + dx2 * dx2) * inv_h
                    if with_colour and q < SUPPORT and same:
                        own[i] += vol[j]   # both are solids of one material
                        own[j] += vol_i
                    F = f_norm * shape_f(kid, q)
                    if F == 0.0:
                        continue
                    dv0 = vi0 - v[j, 0]
                    dv1 = vi1 - v[j, 1]
                    dv2 = vi2 - v[j, 2] if dim == 3 else 0.0
                    if to_i:
                        _add_side(i, mat_j, -vol[j] * F, 1.0, solid_i, same, correct,
                                  with_colour, dx0, dx1, dx2, dv0, dv1, dv2, dim, minv, m_own,
                                  L, colour)
                    if to_j:
                        _add_side(j, mat_i, -vol_i * F, -1.0, solid_j, same, correct,
                                  with_colour, dx0, dx1, dx2, dv0, dv1, dv2, dim, minv, m_own,
                                  L, colour)
    for i in prange(n):
        own_gradient[i] = False
        if not (solid[i] or with_colour):
            set_identity(minv, i)
            continue
        fill[i] = (own[i] + vol[i]) / support if solid[i] and with_colour else 0.0
        own_gradient[i] = correct and solid[i] and invert_or_identity(m_own, i, dim)
        if own_gradient[i]:
            invert_or_identity(minv, i, dim)
        else:
            set_identity(minv, i)
        if correct and solid[i]:
            for a in range(3):
                r0, r1, r2 = L[i, a, 0], L[i, a, 1], L[i, a, 2]
                for b in range(3):
                    L[i, a, b] = (r0 * minv[i, 0, b] + r1 * minv[i, 1, b]
                                  + r2 * minv[i, 2, b]) if own_gradient[i] else 0.0


@njit(inline="always")
def _add_side(a, m_other, g, sign, solid_a, same, correct, with_colour, dx0, dx1, dx2, dv0, dv1,
              dv2, dim, minv, m_own, L, colour):
    """One side's share of a pair: g = -V_other F; sign = +1 seen from i, -1 from j."""
    if with_colour:
        colour[a, m_other, 0] -= sign * g * dx0
        colour[a, m_other, 1] -= sign * g * dx1
        if dim == 3:
            colour[a, m_other, 2] -= sign * g * dx2
    if not solid_a:
        return
    if correct:
        # M over every solid neighbour: where another body touches, it fills the support
        add_outer(minv, a, g, dx0, dx1, dx2, dx0, dx1, dx2, dim)
    if not same:
        return
    if correct:
        add_outer(m_own, a, g, dx0, dx1, dx2, dx0, dx1, dx2, dim)
    add_outer(L, a, g, dv0, dv1, dv2, dx0, dx1, dx2, dim)
