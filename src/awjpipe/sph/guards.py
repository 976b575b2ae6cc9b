"""The guard against non-finite state: the first particle and field that is NaN or Inf
(or a density that is not positive) stops the run (solver.Solver names it)."""

import math

from awjpipe.jit import njit

FIELDS_CHECKED = ("position", "velocity", "density", "internal energy", "pressure",
                   "deviatoric stress")


@njit
def first_nonfinite(x, v, rho, e, p, s):
    """(particle index, index into FIELDS_CHECKED) of the first non-finite value, or
    (-1, -1)."""
    n, dim = x.shape
    for i in range(n):
        for d in range(dim):
            if not math.isfinite(x[i, d]):
                return i, 0
            if not math.isfinite(v[i, d]):
                return i, 1
        if not math.isfinite(rho[i]) or rho[i] <= 0.0:
            return i, 2
        if not math.isfinite(e[i]):
            return i, 3
        if not math.isfinite(p[i]):
            return i, 4
        for a in range(3):
            for b in range(3):
                if not math.isfinite(s[i, a, b]):
                    return i, 5
    return -1, -1
