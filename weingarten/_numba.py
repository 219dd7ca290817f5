"""Numba flags, set in one place for every kernel and generated closed form.

``cache=True`` so a warm cache makes a fresh process fast; ``fastmath`` off (IEEE semantics: the
closed forms are compared with mpmath at 50 digits); ``nogil`` so a sweep may use threads;
``error_model='numpy'`` so a division by zero gives inf/nan (caught by the callers' checks) instead
of raising inside compiled code.

Cache invalidation: numba keys a function's disk cache on its own source file only, so a cached
caller does not notice a change in a kernel it calls from another file (the generated drivers call
the kernels, the kernels call the generated closed forms).  Every function decorated here therefore
caches under ``<base>/weingarten-<hash>``, where the hash covers all of the package's compiled
sources (the element groups' kernels, generated closed forms, this file): any change gives a fresh
cache.  ``<base>`` is ``$NUMBA_CACHE_DIR`` when set, else ``~/.cache/weingarten/numba``.  The cache
directory is set only while our functions are decorated; numba's global configuration is left as
it was.

Examples
--------
>>> from weingarten import _numba
>>> sorted(_numba.JIT_OPTIONS.items())
[('cache', True), ('error_model', 'numpy'), ('fastmath', False), ('nogil', True)]
>>> _numba.CACHE_DIR.endswith("weingarten-" + _numba.sources_hash())
True
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import numba
from numba.core import config as _config

JIT_OPTIONS = dict(cache=True, fastmath=False, nogil=True, error_model="numpy")

_PKG = Path(__file__).resolve().parent


def sources_hash() -> str:
    """Return the hash of the package's compiled sources, the name of their numba cache.

    The SHA-256 of the names and bytes of ``_numba.py``, the element groups' modules
    (``elements/*.py``) and the generated sources (``_generated/*.py``), in sorted order.

    Returns
    -------
    str
        The first 16 hexadecimal digits of the digest.

    Examples
    --------
    >>> from weingarten._numba import sources_hash
    >>> h = sources_hash()
    >>> len(h), set(h) <= set("0123456789abcdef")
    (16, True)
    """
    h = hashlib.sha256()
    files = sorted(
        [_PKG / "_numba.py", *(_PKG / "elements").glob("*.py"), *(_PKG / "_generated").glob("*.py")]
    )
    for f in files:
        h.update(f.name.encode())
        h.update(f.read_bytes())
    return h.hexdigest()[:16]


CACHE_DIR = str(
    Path(os.environ.get("NUMBA_CACHE_DIR") or Path.home() / ".cache" / "weingarten" / "numba")
    / f"weingarten-{sources_hash()}"
)


def jit(fn=None, **overrides):
    """Compile with ``numba.njit`` and the project's options (usable bare or with overrides).

    The function is compiled with :data:`JIT_OPTIONS` updated by ``overrides``, and caches under
    :data:`CACHE_DIR` (numba's own cache directory is restored afterwards).

    Parameters
    ----------
    fn : callable, optional
        The function to compile (``@jit``); None when called with overrides (``@jit(cache=False)``).
    **overrides
        Options of ``numba.njit`` that replace those of :data:`JIT_OPTIONS`.

    Returns
    -------
    callable
        The compiled dispatcher of ``fn``, or, when ``fn`` is None, a decorator that compiles.

    Examples
    --------
    >>> from weingarten._numba import jit
    >>> @jit(cache=False)
    ... def twice(x):
    ...     return 2.0 * x
    >>> twice(1.5)
    3.0
    """
    opts = {**JIT_OPTIONS, **overrides}

    def deco(f):
        old = _config.CACHE_DIR
        _config.CACHE_DIR = CACHE_DIR
        try:
            return numba.njit(**opts)(f)
        finally:
            _config.CACHE_DIR = old

    return deco if fn is None else deco(fn)
