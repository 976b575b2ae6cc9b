"""Which approach the artificial viscosity of a fluid-solid pair acts on
(sph.interface_viscosity).

`pair` is Monaghan's form on v_ij . x_ij. Across an interface that slips it acts as a
friction, which an inviscid fluid does not exert: water sliding at 300 m/s over ZrO2
sends a shear wave of about 230 MPa into it (the `slip` scene). `normal` keeps only the
approach along the interface normal n, v_ij . x_ij -> (v_ij . n)(x_ij . n), and pushes
along n only. n is the direction of c_i + c_j, c = sum_k V_k grad W over neighbours k of
the solid's material (its colour gradient at both particles, so the pair's n is one and
momentum stays exact). It falls back to `pair` where |c_i + c_j| h < 0.05 (no surface),
where the solid's own particles fill less than MIN_FILL of its support (a body a few
particles across: a 2 x 2 elastic grain let water through with `normal` there), and
where the fluid particle lies less than MIN_HEIGHT h above the solid one along n (it
has sunk into the surface layer: sliding between two surface particles, it closed on
one undamped to 0.097 spacings in a 60 deg AWJ run). `none` leaves only the pressure
to keep the two apart.
"""

import math

from awjpipe.jit import njit
from awjpipe.sph.choices import INTERFACE_NONE, INTERFACE_NORMAL

MIN_FILL = 0.35   # `normal` needs a solid whose own particles fill this much of its support
MIN_HEIGHT = 0.4  # h; ... and a fluid particle this far above the solid one along n


@njit(inline="always")
def interface_approach(kind, solid_i, ms, colour, fill_s, i, j, h, dx0, dx1, dx2, dv0, dv1,
                       dv2, vr):
    """(u0, u1, u2, vr_av): the direction the viscosity pushes along and the approach it
    acts on, for a fluid-solid pair whose solid has material `ms` and fill `fill_s`."""
    if kind == INTERFACE_NONE:
        return dx0, dx1, dx2, 0.0
    if kind == INTERFACE_NORMAL:
        m0 = colour[i, ms, 0] + colour[j, ms, 0]
        m1 = colour[i, ms, 1] + colour[j, ms, 1]
        m2 = colour[i, ms, 2] + colour[j, ms, 2]
        size = math.sqrt(m0 * m0 + m1 * m1 + m2 * m2)
        if size * h > 0.05 and fill_s >= MIN_FILL:
            m0, m1, m2 = m0 / size, m1 / size, m2 / size
            xn = dx0 * m0 + dx1 * m1 + dx2 * m2
            # height of the fluid particle above the solid one (n points into the solid)
            above = xn if solid_i else -xn
            if above > MIN_HEIGHT * h:
                return xn * m0, xn * m1, xn * m2, (dv0 * m0 + dv1 * m1 + dv2 * m2) * xn
    return dx0, dx1, dx2, vr
