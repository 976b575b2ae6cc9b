"""All numba compilation flags live here, so every kernel is compiled the same way.

`fastmath` is off on purpose: the verification tests compare parallel and serial
runs to 1e-12 and check momentum conservation to round-off, which reassociated
floating-point sums would break.
"""

import os

# Idle OpenMP workers must sleep, not spin: between parallel kernels the main thread
# runs NumPy bookkeeping, and spinning workers halved its speed on 2 cores.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

import numba  # noqa: E402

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
