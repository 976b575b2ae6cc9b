"""All numba compilation flags live here, so every kernel is compiled the same way.

`fastmath` is off on purpose: the verification tests compare parallel and serial
runs to 1e-12 and check momentum conservation to round-off, which reassociated
floating-point sums would break.

The compiled kernels are cached in a directory named by a hash of the jitted
packages' source (sph/, materials/ and this file): numba invalidates a cached function
when its own file changes, not when a function or constant it uses from another
module does, and the pair loop calls one module per term. A user's NUMBA_CACHE_DIR
takes precedence.
"""

import hashlib
import os
from pathlib import Path

# Idle OpenMP workers sleep at once, not spin: between parallel kernels the main thread
# runs NumPy bookkeeping, and spinning workers halved its speed on 2 cores (small scenes
# on 2 threads took twice as long, two 2-thread runs side by side 4.5x). Waking a
# sleeping worker costs about 90 us per parallel kernel, which a 2D run of ~1e4
# particles alone on its cores wins back with GOMP_SPINCOUNT=300000 (docs/performance.md).
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

import numba  # noqa: E402


def _source_cache_dir():
    root = Path(__file__).parent
    digest = hashlib.sha256()
    for path in sorted([root / "jit.py", *root.glob("sph/*.py"), *root.glob("materials/*.py")]):
        digest.update(path.relative_to(root).as_posix().encode() + path.read_bytes())
    return root / "__pycache__" / f"numba-{digest.hexdigest()[:16]}"


if not numba.config.CACHE_DIR:
    numba.config.CACHE_DIR = str(_source_cache_dir())

_FLAGS = dict(cache=True, fastmath=False, error_model="numpy", nogil=True)


def njit(*args, **kwargs):
    """Serial jitted function with the project's flags."""
    opts = {**_FLAGS, **kwargs}
    if args and callable(args[0]):
        return numba.njit(**opts)(args[0])
    return numba.njit(*args, **opts)


def pjit(func):
    """Parallel (prange) jitted function with the project's flags."""
    return numba.njit(parallel=True, **_FLAGS)(func)


prange = numba.prange


def axes(x):
    """(0,) * x.shape[1], for a kernel that sets dim = len(axes): a tuple's length is
    part of its numba type, so the kernel is compiled once for 2D and once for 3D, with
    its tests of dim folded and its loops over the axes unrolled. (From x.shape[1], dim
    is a run-time number; in 2D the AWJ step then counted 8 % more instructions,
    docs/performance.md.)"""
    return (0,) * x.shape[1]


def flag(on):
    """(0,) for True, () for False: a switch whose value is part of a kernel's numba type,
    as `axes` is, so the kernel is compiled once each way and the branches it settles
    fold away with the arrays they read."""
    return (0,) if on else ()
