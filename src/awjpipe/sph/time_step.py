"""The explicit time step: the smaller of the CFL limit cfl h / (c_i + |v_i|), with each
material's own sound speed (longitudinal for solids), and the acceleration limit
cfl_a sqrt(h / |a_i|) over non-kinematic particles (Monaghan, Annu. Rev. Astron.
Astrophys. 30, 1992)."""

import math

from awjpipe.jit import njit


@njit
def time_step(v, acc, c, kinematic, h, cfl, cfl_acc):
    """(dt [s], particle index, criterion: 0 CFL, 1 acceleration)."""
    n, dim = v.shape
    best, who, crit = math.inf, -1, 0
    for i in range(n):
        vv = 0.0
        aa = 0.0
        for d in range(dim):
            vv += v[i, d] ** 2
            aa += acc[i, d] ** 2
        dt = cfl * h / (c[i] + math.sqrt(vv))
        if dt < best:
            best, who, crit = dt, i, 0
        if not kinematic[i] and aa > 0.0:
            dt = cfl_acc * math.sqrt(h / math.sqrt(aa))
            if dt < best:
                best, who, crit = dt, i, 1
    return best, who, crit
