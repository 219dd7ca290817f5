"""Sparse factorisations for the direct reference: CHOLMOD when it is installed and the
matrix is positive definite, SuperLU otherwise.

CHOLMOD (SuiteSparse, through scikit-sparse: the optional extra ``cholmod``; scikit-sparse 0.4 builds against
SuiteSparse 5, 0.5 needs SuiteSparse 7) is a supernodal Cholesky factorisation: on the q-weighted Laplacians of
springs-only nets it is the fastest direct solver this machine has.  A net with struts (q < 0) or of mixed sign
is not positive definite; CHOLMOD refuses it and SuperLU (scipy's LU with partial pivoting) takes it.  A negative
definite matrix (every q < 0: a funicular arch) is factorised as its negative.

:func:`factorise` returns a :class:`Factor` whose ``solve`` takes one right-hand side or several (columns) and
whose ``backend`` says which solver it is.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps
from scipy.sparse.linalg import splu

BACKENDS = ("auto", "cholmod", "superlu")


def have_cholmod() -> bool:
    """True when scikit-sparse's CHOLMOD can be imported."""
    try:
        import sksparse.cholmod  # noqa: F401
    except ImportError:
        return False
    return True


@dataclass
class Factor:
    """A factorised square sparse matrix A: ``solve(b)`` returns A^-1 b (b of shape (n,) or (n, k)).
    backend: 'cholmod' or 'superlu'; sign: -1 where the negative of A was factorised (CHOLMOD of a negative
    definite matrix); :meth:`pivot_ratio`: the smallest over the largest |pivot| (SuperLU's U diagonal, or
    CHOLMOD's D of L D L^T), a measure of how near singular A is."""

    backend: str
    _impl: object
    sign: float = 1.0

    def pivot_ratio(self) -> float:
        d = np.abs(self._impl.D() if self.backend == "cholmod" else self._impl.U.diagonal())
        return float(d.min() / d.max()) if len(d) and d.max() > 0 else 0.0

    def solve(self, b):
        b = np.asarray(b, float)
        if self.backend == "cholmod":
            x = self._impl(b)
        else:
            x = self._impl.solve(b)
        return x if self.sign > 0 else -x


def _cholmod(A, sign):
    from sksparse.cholmod import CholmodNotPositiveDefiniteError, cholesky

    try:
        f = cholesky((sign * A).tocsc(), mode="supernodal")  # L L^T: refuses what is not definite
    except CholmodNotPositiveDefiniteError:
        return None
    return Factor("cholmod", f, sign)


def factorise(A, symmetric: bool = False, backend: str = "auto") -> Factor:
    """Factorise the square sparse matrix A.  ``symmetric``: the caller knows A is symmetric (CHOLMOD may take it:
    it reads one triangle only, so a non-symmetric A said to be symmetric would be solved wrongly); backend:
    'auto' (CHOLMOD when installed and A is definite, SuperLU otherwise), 'cholmod' (ValueError when it is not
    installed or A is not definite) or 'superlu'.  SuperLU's RuntimeError on an exactly singular A propagates."""
    if backend not in BACKENDS:
        raise ValueError(f"factorise: backend is one of {', '.join(BACKENDS)}, not {backend!r}")
    A = sps.csc_matrix(A)
    if backend in ("auto", "cholmod") and symmetric and have_cholmod():
        diag = A.diagonal()
        sign = -1.0 if len(diag) and np.all(diag < 0) else 1.0
        f = _cholmod(A, sign)
        if f is not None:
            return f
        if backend == "cholmod":
            raise ValueError(
                "factorise: CHOLMOD refuses the matrix: it is not positive (or negative) definite"
            )
    elif backend == "cholmod":
        raise ValueError(
            "factorise: backend 'cholmod' needs scikit-sparse (the optional extra 'cholmod')"
            if symmetric
            else "factorise: CHOLMOD takes symmetric matrices only"
        )
    return Factor("superlu", splu(A))
