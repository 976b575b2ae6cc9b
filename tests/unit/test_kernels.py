"""Kernel moments by quadrature on a fine lattice, and the gradient factor against a
finite difference of W."""

import numpy as np
import pytest

from awjpipe.sph.kernels import KERNELS, kernel_grad_factor, kernel_w


def _moments(kid, dim, h=1.0, points_per_h=16):
    dx = h / points_per_h
    axis = (np.arange(-2 * points_per_h, 2 * points_per_h) + 0.5) * dx + 0.123 * dx
    grid = np.stack(np.meshgrid(*[axis] * dim, indexing="ij"), -1).reshape(-1, dim)
    r = np.linalg.norm(grid, axis=1)
    w = np.array([kernel_w(kid, ri, h, dim) for ri in r])
    f = np.array([kernel_grad_factor(kid, ri, h, dim) for ri in r])
    vol = dx**dim
    grad = grid * f[:, None]   # grad W(x) = x F(|x|) for the kernel centred at 0
    return (w.sum() * vol, grad.sum(axis=0) * vol,
            np.einsum("na,nb->ab", grid, grad) * vol)


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("kernel", sorted(KERNELS))
def test_kernel_moments(kernel, dim):
    points = 16 if dim == 2 else 8
    zeroth, first, second = _moments(KERNELS[kernel], dim, points_per_h=points)
    assert zeroth == pytest.approx(1.0, abs=2e-3)
    assert np.abs(first).max() < 2e-3
    np.testing.assert_allclose(second, -np.eye(dim), atol=3e-3)


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("kernel", sorted(KERNELS))
def test_gradient_factor_is_dw_dr_over_r(kernel, dim):
    kid, h = KERNELS[kernel], 1.7e-5
    for q in (0.3, 0.9, 1.1, 1.6, 1.95):
        r, dr = q * h, 1e-6 * h
        dwdr = (kernel_w(kid, r + dr, h, dim) - kernel_w(kid, r - dr, h, dim)) / (2 * dr)
        assert kernel_grad_factor(kid, r, h, dim) * r == pytest.approx(dwdr, rel=1e-6)
    assert kernel_w(kid, 2.0 * h, h, dim) == 0.0
    assert kernel_grad_factor(kid, 2.0 * h, h, dim) == 0.0


def test_symmetric_eigen3_matches_numpy():
    from awjpipe.sph.tensor import symmetric_eigen3
    rng = np.random.default_rng(5)
    for _ in range(50):
        a = rng.normal(size=(3, 3))
        a = a + a.T
        if _ % 10 == 0:
            a[0, 1] = a[1, 0] = a[0, 2] = a[2, 0] = 0.0   # partly diagonal already
        work, vec = a.copy(), np.zeros((3, 3))
        symmetric_eigen3(work, vec)
        np.testing.assert_allclose(np.sort(np.diag(work)), np.linalg.eigvalsh(a), atol=1e-12)
        np.testing.assert_allclose(vec @ np.diag(np.diag(work)) @ vec.T, a, atol=1e-12)
