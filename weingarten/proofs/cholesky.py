"""A proved lower bound on the smallest eigenvalue of a symmetric floating-point matrix.

Rump's way (*Verification of positive definiteness*, BIT 46, 2006): if the floating-point Cholesky
factorisation of A - sigma I runs to completion, giving R, then R^T R = A - sigma I + Delta with
|Delta| <= gamma(n + 1) |R^T| |R| entrywise (Demmel; Higham, *Accuracy and Stability of Numerical
Algorithms*, Theorem 10.3, for any order of the inner products, blocked or not), so for every unit
x, x^T (A - sigma I) x >= -||Delta||_2 >= -gamma(n + 1) ||R||_F^2, and

    lambda_min(A) >= sigma - gamma(n + 1) ||R||_F^2 - (the rounding of forming A - sigma I).

A positive result proves A positive definite.  The factorisation is LAPACK's dense Cholesky up to
DENSE unknowns and CHOLMOD's supernodal one (an LL^T, permuted: the eigenvalues are the same)
above, where scikit-sparse is installed; without it a large matrix is not proved.

Examples
--------
>>> import scipy.sparse as sps
>>> from weingarten.proofs.cholesky import lambda_min_lower
>>> A = sps.diags([2.0, 3.0, 5.0]).tocsc()
>>> low, how = lambda_min_lower(A, 2.0)
>>> bool(1.79 < low < 2.0), how
(True, 'dense Cholesky (LAPACK) of A - 1.8 I')
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sps

from weingarten.rounding import ETA, U, down, gamma, up

#: the largest matrix factorised dense (LAPACK) for the proof
DENSE = 3000
#: sigma is this fraction of the estimate of lambda_min (the margin the rounding term needs)
SHIFT = 0.9


def _cholmod():
    try:  # an optional dependency (the cholmod extra), imported where it is needed
        from sksparse.cholmod import CholmodError, cholesky
    except ImportError:
        return None, None
    return cholesky, CholmodError


def lambda_min_lower(A, estimate: float) -> tuple[float, str]:
    """Return a proved lower bound on the smallest eigenvalue of the symmetric A, and how.

    Parameters
    ----------
    A : scipy.sparse matrix, shape (n, n)
        The matrix, symmetric (its entries as given, taken as exact).
    estimate : float
        An estimate of lambda_min (> 0): sigma = SHIFT * estimate.

    Returns
    -------
    low : float
        The bound: lambda_min(A) >= low; -inf where nothing was proved.
    how : str
        The factorisation used, or why nothing was proved.

    Raises
    ------
    ValueError
        When A is not square or not exactly symmetric.

    Examples
    --------
    An indefinite matrix: the factorisation of A - sigma I fails, nothing is proved.

    >>> import scipy.sparse as sps
    >>> from weingarten.proofs.cholesky import lambda_min_lower
    >>> lambda_min_lower(sps.diags([1.0, -1.0]).tocsc(), 1.0)
    (-inf, 'the Cholesky factorisation of A - 0.9 I failed: not positive definite')
    """
    A = sps.csc_matrix(A, dtype=float)
    n = A.shape[0]
    if A.shape != (n, n):
        raise ValueError(f"lambda_min_lower: A is {A.shape}, not square")
    if (abs(A - A.T)).nnz and abs(A - A.T).max() != 0:
        raise ValueError("lambda_min_lower: A is not exactly symmetric")
    if not (estimate > 0 and np.isfinite(estimate)):
        return float("-inf"), f"no positive estimate of lambda_min ({estimate})"
    sigma = SHIFT * float(estimate)
    S = (A - sigma * sps.identity(n, format="csc")).tocsc()
    # forming A - sigma I rounds each diagonal entry once: at most u |entry| + eta
    shift_error = up(U * float(np.abs(S.diagonal()).max(initial=0.0)) + ETA)
    if n <= DENSE:
        try:
            R = np.linalg.cholesky(S.toarray())
        except np.linalg.LinAlgError:
            return float("-inf"), (
                f"the Cholesky factorisation of A - {sigma:.3g} I failed: not positive definite"
            )
        frob2 = float(np.sum(R * R))
        how = f"dense Cholesky (LAPACK) of A - {sigma:.3g} I"
    else:
        cholesky, error = _cholmod()
        if cholesky is None:
            return float("-inf"), (
                f"{n} unknowns, above the dense limit {DENSE}, and no CHOLMOD "
                "(pip install 'weingarten[cholmod]')"
            )
        try:
            f = cholesky(S, mode="supernodal")
        except error:
            return float("-inf"), (
                f"the Cholesky factorisation of A - {sigma:.3g} I failed: not positive definite"
            )
        L = f.L()
        frob2 = float(np.sum(L.data * L.data))
        how = f"CHOLMOD supernodal Cholesky of A - {sigma:.3g} I"
    # ||R||_F^2 computed with relative error gamma(nnz + 1) at most
    frob2 = up(frob2 * up(1.0 + gamma(n * n + 1 if n <= DENSE else L.nnz + 1)))
    low = down(down(sigma - up(gamma(n + 1) * frob2)) - shift_error)
    return float(low), how
