"""weingarten.solvers.amg: our own smoothed-aggregation multigrid.  Each numba kernel against
its plain reference (aggregation's three passes in Python, Gauss-Seidel as a triangular solve, the
products and residual against scipy), on ordinary and degenerate matrices (an isolated node, a 1 x 1
matrix, positive off-diagonals of a coarse level); the V-cycle a symmetric preconditioner; the solve
against the direct solve; iterations roughly constant under refinement; refusals."""

import numpy as np
import pytest
import scipy.sparse as sps
from scipy.sparse.linalg import spsolve

from tests.nets import delaunay, grid
from weingarten.solvers import amg
from weingarten.solvers.direct import laplacian


def _free_laplacian(net):
    F = np.flatnonzero(~net.fixed[:, 0])
    return laplacian(net).tocsr()[F][:, F].tocsr()


def _matrices():
    g = _free_laplacian(grid(15)[0])
    d = _free_laplacian(delaunay(400, q_decades=3)[0])
    iso = sps.block_diag(
        [g[:30, :30], sps.identity(1) * 2.0, g[:20, :20]]
    ).tocsr()  # an isolated node
    h = amg.hierarchy(d, max_coarse=10)
    coarse = h.levels[1].A  # off-diagonals of both signs
    return {
        "grid": g,
        "delaunay": d,
        "isolated node": iso,
        "coarse level": coarse,
        "1x1": sps.csr_matrix(np.array([[3.0]])),
    }


@pytest.mark.parametrize("name", ["grid", "delaunay", "isolated node", "coarse level", "1x1"])
@pytest.mark.parametrize("theta", [0.0, 0.25])
def test_aggregate_matches_its_reference(name, theta):
    A = amg.as_csr(_matrices()[name])
    agg = np.empty(A.shape[0], np.int64)
    m = amg.aggregate(A.indptr, A.indices, A.data, A.diagonal(), theta, agg)
    ref, mref = amg.aggregate_ref(A, theta)
    assert m == mref and np.array_equal(agg, ref)
    assert (
        agg.min() == 0 and agg.max() == m - 1 and len(np.unique(agg)) == m
    )  # every aggregate used


@pytest.mark.parametrize("name", ["grid", "delaunay", "isolated node", "coarse level", "1x1"])
def test_kernels_match_their_references(name):
    A = amg.as_csr(_matrices()[name])
    n = A.shape[0]
    rng = np.random.default_rng(1)
    X, B = rng.standard_normal((n, 3)), rng.standard_normal((n, 3))
    for forward in (True, False):
        Y = X.copy()
        amg.gauss_seidel(A.indptr, A.indices, A.data, A.diagonal(), Y, B, forward)
        assert np.allclose(Y, amg.gauss_seidel_ref(A, X, B, forward), rtol=1e-12, atol=1e-12)
        y = X[:, 0].copy()
        amg.gauss_seidel_homogeneous(A.indptr, A.indices, A.data, A.diagonal(), y, forward)
        assert np.allclose(
            y,
            amg.gauss_seidel_ref(A, X[:, :1], np.zeros((n, 1)), forward)[:, 0],
            rtol=1e-12,
            atol=1e-12,
        )
    Y = np.empty((n, 3))
    amg.spmm(A.indptr, A.indices, A.data, X, Y)
    assert np.allclose(Y, A @ X, rtol=1e-13, atol=1e-13)
    Z = B.copy()
    amg.spmm_add(A.indptr, A.indices, A.data, X, Z)
    assert np.allclose(Z, B + A @ X, rtol=1e-13, atol=1e-13)
    amg.residual(A.indptr, A.indices, A.data, X, B, Y)
    assert np.allclose(Y, B - A @ X, rtol=1e-13, atol=1e-13)


def test_vcycle_is_a_symmetric_positive_definite_preconditioner():
    """u . M^-1 v = v . M^-1 u and v . M^-1 v > 0 (what conjugate gradients needs of it)."""
    A = _free_laplacian(delaunay(2000, q_decades=3)[0])
    h = amg.hierarchy(A, max_coarse=50)
    assert len(h.levels) >= 3
    rng = np.random.default_rng(2)
    U, V = rng.standard_normal((A.shape[0], 3)), rng.standard_normal((A.shape[0], 3))
    MU, MV = amg.vcycle(h, U, np.empty_like(U)), amg.vcycle(h, V, np.empty_like(V))
    uv, vu = np.einsum("ij,ij->j", U, MV), np.einsum("ij,ij->j", V, MU)
    assert np.allclose(uv, vu, rtol=1e-10)
    assert np.all(np.einsum("ij,ij->j", V, MV) > 0)


@pytest.mark.parametrize("k", [1, 2, 3])
def test_solve_meets_the_direct_solve(k):
    """1, 2 or 3 right-hand sides (the coordinates) on a Delaunay net of q over 3 decades: each
    column to 1e-12 agrees with spsolve to 1e-9 relative."""
    A = _free_laplacian(delaunay(3000, q_decades=3)[0])
    B = np.random.default_rng(3).standard_normal((A.shape[0], k))
    s = amg.solve(A, B[:, 0] if k == 1 else B, tol=1e-12)
    X = s.X.reshape(len(B), -1)
    ref = spsolve(A.tocsc(), B).reshape(len(B), -1)
    assert np.abs(X - ref).max() < 1e-9 * np.abs(ref).max()
    assert s.relative_residual <= 1e-11 and len(s.iterations) == k


def test_iterations_stay_roughly_constant_under_refinement():
    """Grids 41^2 to 321^2 (64 x the nodes): the CG iterations to 1e-10 within a factor 1.5
    (measured 11, 11, 12, 12 with one Gauss-Seidel sweep each way; pyamg's, two each way, 7, 8, 8,
    10; a one-level method's would grow 8x)."""
    its = []
    for n in (41, 81, 161, 321):
        A = _free_laplacian(grid(n)[0])
        its.append(max(amg.solve(A, np.ones((A.shape[0], 3)), tol=1e-10).iterations))
    assert max(its) <= 1.5 * min(its), its


def test_refusals():
    with pytest.raises(ValueError, match="row 1 has diagonal -1.0"):
        amg.hierarchy(sps.diags([2.0, -1.0, 3.0]).tocsr())
    with pytest.raises(ValueError, match="must be square"):
        amg.hierarchy(sps.csr_matrix(np.ones((2, 3))))
    with pytest.raises(ValueError, match="at most 3"):
        amg.solve(sps.identity(4, format="csr"), np.ones((4, 4)))
    A = _free_laplacian(grid(41)[0])
    with pytest.raises(RuntimeError, match="column [0-2] stopped after 2 iterations"):
        amg.solve(A, np.ones((A.shape[0], 3)), tol=1e-14, max_iterations=2)
