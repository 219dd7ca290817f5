"""Sparse factorisations for the direct reference: CHOLMOD where it applies, SuperLU otherwise.

CHOLMOD is used when it is installed and the matrix is positive definite, SuperLU otherwise.
CHOLMOD (SuiteSparse, through scikit-sparse: the optional extra ``cholmod``; scikit-sparse 0.4
builds against SuiteSparse 5, 0.5 needs SuiteSparse 7) is a supernodal Cholesky factorisation: on
the q-weighted Laplacians of springs-only nets it is the fastest direct solver this machine has.  A
net with struts (q < 0) or of mixed sign is not positive definite; CHOLMOD refuses it and SuperLU
(scipy's LU with partial pivoting) takes it.  A negative definite matrix (every q < 0: a funicular
arch) is factorised as its negative.

:func:`factorise` returns a :class:`Factor` whose ``solve`` takes one right-hand side or several
(columns) and whose ``backend`` says which solver it is.

Examples
--------
>>> import scipy.sparse as sps
>>> from weingarten.solvers.factor import factorise
>>> f = factorise(sps.csr_matrix([[4.0, -1.0], [-1.0, 2.0]]), symmetric=True)
>>> f.solve([3.0, 1.0]).round(12).tolist()
[1.0, 1.0]
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps
from scipy.sparse.linalg import splu

BACKENDS = ("auto", "cholmod", "superlu")


def have_cholmod() -> bool:
    """Return whether scikit-sparse's CHOLMOD can be imported.

    Returns
    -------
    bool
        True when ``sksparse.cholmod`` imports (the optional extra ``cholmod``), False otherwise.

    Examples
    --------
    >>> from weingarten.solvers.factor import have_cholmod
    >>> isinstance(have_cholmod(), bool)
    True
    """
    try:
        import sksparse.cholmod  # noqa: F401
    except ImportError:
        return False
    return True


@dataclass
class Factor:
    """A factorised square sparse matrix A.

    ``solve(b)`` returns A^-1 b (b of shape (n,) or (n, k)); :meth:`pivot_ratio` is the smallest
    over the largest |pivot| (SuperLU's U diagonal, or CHOLMOD's D of L D L^T), a measure of how
    near singular A is.  Made by :func:`factorise`; the dataclass's fields are the arguments of its
    constructor, in the order listed (the factor object itself, ``_impl``, comes second: a CHOLMOD
    ``Factor`` or a SuperLU object).

    Attributes
    ----------
    backend : str
        'cholmod' or 'superlu': the solver that factorised A.
    sign : float
        -1 where the negative of A was factorised (CHOLMOD of a negative definite matrix), else 1
        (the default).

    Examples
    --------
    >>> import scipy.sparse as sps
    >>> from weingarten.solvers.factor import factorise
    >>> f = factorise(sps.csr_matrix([[4.0, -1.0], [-1.0, 2.0]]), backend="superlu")
    >>> f.backend, f.sign
    ('superlu', 1.0)
    """

    backend: str
    _impl: object
    sign: float = 1.0

    def pivot_ratio(self) -> float:
        """Return the smallest over the largest |pivot|, a measure of how near singular A is.

        The pivots are SuperLU's U diagonal or CHOLMOD's D of L D L^T.

        Returns
        -------
        float
            The ratio min |pivot| / max |pivot|, in [0, 1]; 0.0 for an empty matrix or one whose
            pivots are all zero.

        Examples
        --------
        >>> import scipy.sparse as sps
        >>> from weingarten.solvers.factor import factorise
        >>> round(factorise(sps.diags([4.0, 1.0]), backend="superlu").pivot_ratio(), 12)
        0.25
        """
        d = np.abs(self._impl.D() if self.backend == "cholmod" else self._impl.U.diagonal())
        return float(d.min() / d.max()) if len(d) and d.max() > 0 else 0.0

    def solve(self, b):
        """Return A^-1 b for one right-hand side or several (columns).

        Parameters
        ----------
        b : array_like, shape (n,) or (n, k)
            The right-hand side(s).

        Returns
        -------
        numpy.ndarray, shape (n,) or (n, k)
            The solution x of A x = b, of b's shape (the sign undone where -A was factorised).

        Examples
        --------
        >>> import numpy as np
        >>> import scipy.sparse as sps
        >>> from weingarten.solvers.factor import factorise
        >>> f = factorise(sps.csr_matrix([[4.0, -1.0], [-1.0, 2.0]]), backend="superlu")
        >>> f.solve([3.0, 1.0]).round(12).tolist()
        [1.0, 1.0]
        >>> f.solve(np.array([[3.0, 4.0], [1.0, -1.0]])).round(12).tolist()
        [[1.0, 1.0], [1.0, 0.0]]
        """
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
    """Factorise the square sparse matrix A.

    CHOLMOD is tried only for a matrix said to be symmetric, on A or, where every diagonal entry is
    negative, on -A (``Factor.sign`` = -1).

    Parameters
    ----------
    A : scipy.sparse matrix or array_like, shape (n, n)
        The square matrix (converted to CSC).
    symmetric : bool, default False
        The caller knows A is symmetric: CHOLMOD may take it.  CHOLMOD reads one triangle only, so a
        non-symmetric A said to be symmetric would be solved wrongly.
    backend : {'auto', 'cholmod', 'superlu'}, default 'auto'
        'auto': CHOLMOD when installed, ``symmetric`` and A is definite, SuperLU otherwise;
        'cholmod': CHOLMOD or an error; 'superlu': scipy's SuperLU.

    Returns
    -------
    Factor
        The factorisation; its ``backend`` says which solver made it.

    Raises
    ------
    ValueError
        When ``backend`` is not one of the three; or when it is 'cholmod' and A is not said to be
        symmetric, scikit-sparse is not installed, or CHOLMOD refuses A (not positive or negative
        definite).
    RuntimeError
        SuperLU's, on an exactly singular A (it propagates).

    Examples
    --------
    >>> import scipy.sparse as sps
    >>> from weingarten.solvers.factor import factorise
    >>> A = sps.csr_matrix([[4.0, -1.0], [-1.0, 2.0]])
    >>> f = factorise(A, symmetric=True)
    >>> f.backend in ("cholmod", "superlu")
    True
    >>> f.solve([3.0, 1.0]).round(12).tolist()
    [1.0, 1.0]
    >>> factorise(A, backend="lu")
    Traceback (most recent call last):
    ...
    ValueError: factorise: backend is one of auto, cholmod, superlu, not 'lu'
    """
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
