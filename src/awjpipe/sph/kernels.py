"""SPH smoothing kernels W(r, h) with compact support 2h, in 2D and 3D.

- cubic spline (Monaghan & Lattanzio 1985): normalisation 10/(7 pi h^2) in 2D,
  1/(pi h^3) in 3D;
- Wendland C2 (Wendland 1995; Dehnen & Aly 2012 for the SPH scaling):
  W = alpha (1 - q/2)^4 (2q + 1), alpha = 7/(4 pi h^2) in 2D, 21/(16 pi h^3) in 3D.

`kernel_grad_factor` returns F with grad_i W_ij = (x_i - x_j) F(r), so the pair
loops never divide by r. Lengths in m, W in 1/m^dim.
"""

import math

from awjpipe.jit import njit
from awjpipe.sph.choices import CUBIC_SPLINE, KERNELS

SUPPORT = 2.0  # support radius in units of h, both kernels


def kernel_id(name: str) -> int:
    """Integer id of a kernel by name; ValueError names the allowed values."""
    if name not in KERNELS:
        raise ValueError(f"sph.kernel: unknown kernel {name!r}; allowed: {sorted(KERNELS)}")
    return KERNELS[name]


@njit
def norm(kid, h, dim):
    """Normalisation sigma_d / h^dim [1/m^dim]."""
    if kid == CUBIC_SPLINE:
        sigma = 10.0 / (7.0 * math.pi) if dim == 2 else 1.0 / math.pi
    else:
        sigma = 7.0 / (4.0 * math.pi) if dim == 2 else 21.0 / (16.0 * math.pi)
    return sigma / h**dim


@njit
def shape_w(kid, q):
    """W h^dim / sigma_d as a function of q = r/h."""
    if q >= 2.0:
        return 0.0
    if kid == CUBIC_SPLINE:
        if q < 1.0:
            shape = 1.0 - 1.5 * q * q + 0.75 * q * q * q
        else:
            t = 2.0 - q
            shape = 0.25 * t * t * t
    else:
        t = 1.0 - 0.5 * q
        t2 = t * t
        shape = t2 * t2 * (2.0 * q + 1.0)
    return shape


@njit
def shape_f(kid, q):
    """(dW/dq) / q in the units of shape_w; F = norm / h^2 * shape_f."""
    if q >= 2.0:
        return 0.0
    if kid == CUBIC_SPLINE:
        if q < 1.0:
            dwdq_over_q = -3.0 + 2.25 * q
        else:
            t = 2.0 - q
            dwdq_over_q = -0.75 * t * t / q
    else:
        t = 1.0 - 0.5 * q
        dwdq_over_q = -5.0 * t * t * t
    return dwdq_over_q


@njit
def kernel_w(kid, r, h, dim):
    """W(r, h) [1/m^dim]."""
    return norm(kid, h, dim) * shape_w(kid, r / h)


@njit
def kernel_grad_factor(kid, r, h, dim):
    """F(r) = (dW/dr) / r [1/m^(dim+2)], so that grad_i W_ij = x_ij F."""
    return norm(kid, h, dim) / (h * h) * shape_f(kid, r / h)
