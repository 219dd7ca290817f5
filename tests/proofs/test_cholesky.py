"""weingarten.proofs.cholesky: proved lower bounds on lambda_min against 50-digit eigenvalues.

Matrices whose smallest eigenvalue is known exactly or at 50 digits (mpmath): the bound holds and
is within the shift of it; an indefinite matrix proves nothing; and, the twin that needs the
rounding term, a matrix whose Cholesky factorisation of A - sigma I succeeds in float64 although
sigma exceeds lambda_min (the rounding hides it): the bound stays below lambda_min.
"""

import mpmath as mp
import numpy as np
import pytest
import scipy.sparse as sps

from weingarten.proofs.cholesky import DENSE, SHIFT, lambda_min_lower

mp.mp.dps = 50


@pytest.mark.parametrize("n", [5, 200, DENSE + 500])
def test_the_path_laplacian_s_lambda_min_is_bounded_below_and_within_the_shift(n):
    """tridiag(-1, 2, -1): lambda_min = 2 - 2 cos(pi / (n + 1)); above DENSE, CHOLMOD (where it is
    installed: a skip says so otherwise)."""
    if n > DENSE:
        pytest.importorskip(
            "sksparse.cholmod",
            reason="scikit-sparse (the cholmod extra) is not installed: above DENSE unknowns the "
            "proof factorises with CHOLMOD only (without it lambda_min_lower proves nothing there, "
            "by design, and says so), so this size has no factorisation to check",
        )
    A = sps.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(n, n), format="csc")
    exact = 2 - 2 * mp.cos(mp.pi / (n + 1))
    low, how = lambda_min_lower(A, float(exact))
    assert mp.mpf(low) <= exact and low >= SHIFT * float(exact) * (1 - 1e-2), (low, how)


def test_an_indefinite_matrix_proves_nothing():
    low, how = lambda_min_lower(sps.diags([3.0, -1e-3, 2.0]).tocsc(), 1.0)
    assert low == -np.inf and "not positive definite" in how


def test_a_shift_past_lambda_min_that_rounding_hides_is_caught_by_the_rounding_term():
    """Nearly singular 3 x 3 matrices (lambda_min about 1e-16, at 50 digits by mpmath): for the
    first few where the float Cholesky of A - sigma I succeeds with sigma = 1.5 lambda_min (the
    rounding hides the indefiniteness), a bound without its rounding term would be sigma >
    lambda_min; the proved bound stays below lambda_min."""
    rng = np.random.default_rng(1)
    found = 0
    for _ in range(5000):
        B = rng.standard_normal((3, 3))
        A = B @ B.T
        w, V = np.linalg.eigh(A)
        A = A - (w[0] - 1e-15 * rng.uniform(0.5, 2)) * np.outer(V[:, 0], V[:, 0])
        A = 0.5 * (A + A.T)
        ev = mp.eigsy(mp.matrix(A.tolist()))[0]
        exact = min(ev[i] for i in range(3))
        if exact <= 0:
            continue
        try:
            np.linalg.cholesky(A - 1.5 * float(exact) * np.eye(3))
        except np.linalg.LinAlgError:
            continue
        low, _ = lambda_min_lower(sps.csc_matrix(A), 1.5 * float(exact) / SHIFT)
        assert mp.mpf(low) <= exact
        found += 1
        if found == 3:
            return
    pytest.fail("no matrix found whose shifted float Cholesky hides the indefiniteness")


def test_a_matrix_that_is_not_symmetric_is_refused():
    with pytest.raises(ValueError, match="not exactly symmetric"):
        lambda_min_lower(sps.csc_matrix(np.array([[2.0, 1.0], [1.0 + 1e-15, 2.0]])), 1.0)
