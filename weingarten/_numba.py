"""numba flags, set in one place for every kernel and generated closed form.

cache=True so a warm cache makes a fresh process fast; fastmath off (IEEE semantics:
the closed forms are compared with mpmath at 50 digits); nogil so a sweep may use
threads; error_model='numpy' so a division by zero gives inf/nan (caught by the
callers' checks) instead of raising inside compiled code.
"""
from __future__ import annotations

import numba

JIT_OPTIONS = dict(cache=True, fastmath=False, nogil=True, error_model="numpy")


def jit(fn=None, **overrides):
    """``numba.njit`` with the project's options (usable bare or with overrides)."""
    opts = {**JIT_OPTIONS, **overrides}
    if fn is None:
        return lambda f: numba.njit(**opts)(f)
    return numba.njit(**opts)(fn)
