"""weingarten.solvers.factor and solve_linear's factorisations: CHOLMOD where installed and
the matrix definite, SuperLU otherwise, each against scipy's spsolve; one factorisation per distinct
set of free coordinates."""

import numpy as np
import pytest
import scipy.sparse as sps
from scipy.sparse.linalg import spsolve

import weingarten as wg
from tests.nets import grid
from weingarten.solvers.direct import laplacian
from weingarten.solvers.factor import factorise, have_cholmod

needs_cholmod = pytest.mark.skipif(
    not have_cholmod(),
    reason="scikit-sparse (CHOLMOD) is not installed: the "
    "optional extra 'cholmod', which needs SuiteSparse (libsuitesparse-dev); without it "
    "factorise never takes this path, and the SuperLU cases here still run",
)


def _laplacian_2d(n):
    L = sps.diags([-np.ones(n - 1), 2 * np.ones(n), -np.ones(n - 1)], [-1, 0, 1])
    return (sps.kron(sps.identity(n), L) + sps.kron(L, sps.identity(n))).tocsc()


@pytest.mark.parametrize(
    "backend", ["superlu", pytest.param("cholmod", marks=needs_cholmod), "auto"]
)
@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_factor_solves_definite_matrices(backend, sign):
    """A definite Laplacian (and its negative: a net of struts) with three right-hand sides, against
    spsolve."""
    A = sign * _laplacian_2d(30)
    b = np.random.default_rng(0).normal(size=(A.shape[0], 3))
    f = factorise(A, symmetric=True, backend=backend)
    ref = np.stack([spsolve(A, b[:, k]) for k in range(3)], 1)
    assert np.abs(f.solve(b) - ref).max() < 1e-11 * np.abs(ref).max()
    assert np.abs(f.solve(b[:, 0]) - ref[:, 0]).max() < 1e-11 * np.abs(ref).max()
    assert f.backend == (
        "cholmod" if backend == "auto" and have_cholmod() else backend.replace("auto", "superlu")
    )
    assert 0 < f.pivot_ratio() <= 1


def test_indefinite_matrix_goes_to_superlu():
    A = _laplacian_2d(10).tolil()
    A[0, 0] = -3.0
    A = A.tocsc()
    b = np.arange(A.shape[0], dtype=float)
    f = factorise(A, symmetric=True)
    assert f.backend == "superlu"
    assert np.abs(A @ f.solve(b) - b).max() < 1e-10 * np.abs(b).max()
    if have_cholmod():
        with pytest.raises(ValueError, match="not positive"):
            factorise(A, symmetric=True, backend="cholmod")
    with pytest.raises(ValueError, match="backend is one of"):
        factorise(A, backend="umfpack")


def test_non_symmetric_matrix_is_not_given_to_cholmod():
    """By default a matrix is not taken to be symmetric: CHOLMOD, which reads one triangle, never
    sees it."""
    A = sps.csc_matrix(np.array([[4.0, 1, 0], [3, 5, 1], [0, 1, 6]]))
    f = factorise(A)
    assert f.backend == "superlu"
    assert np.abs(A @ f.solve(np.ones(3)) - 1).max() < 1e-14


def test_singular_matrix_is_refused_or_flagged():
    """A Laplacian with no held node (a floating net) is singular: SuperLU raises, or the pivot
    ratio says so."""
    n = 20
    A = sps.diags(
        [-np.ones(n - 1), np.r_[1, 2 * np.ones(n - 2), 1], -np.ones(n - 1)], [-1, 0, 1]
    ).tocsc()
    try:
        f = factorise(A, symmetric=True)
    except RuntimeError:
        return
    assert f.pivot_ratio() < 1e-13


@pytest.mark.parametrize("held", ["all", "z-only"])
def test_solve_linear_factorises_once_per_set_of_free_coordinates(held):
    """The grid held on its boundary in all three coordinates: one factorisation for x, y and z;
    some interior nodes held in z only as well: two (x and y share one). The positions equal a
    per-coordinate spsolve."""
    net = grid(21)[0]
    if held == "z-only":
        net.fixed[[100, 150, 220], 2] = True
        net.nodes[[100, 150, 220], 2] = 0.3
    r = wg.solve_linear(net)
    X = r.nodes
    assert r.stats["factorisations"] == (1 if held == "all" else 2)
    assert r.stats["backend"] == ("cholmod" if have_cholmod() else "superlu")
    import copy
    import pickle

    r2 = pickle.loads(pickle.dumps(r))
    assert (
        r2.stats["backend"] == r.stats["backend"]
        and np.array_equal(r2.nodes, X)
        and copy.deepcopy(r).stats["factorisations"] == r.stats["factorisations"]
    )
    Lp = laplacian(net).tocsc()
    for c in range(3):
        F = np.flatnonzero(~net.fixed[:, c])
        H = np.flatnonzero(net.fixed[:, c])
        ref = spsolve(Lp[F][:, F].tocsc(), net.loads[F, c] - Lp[F][:, H] @ net.nodes[H, c])
        assert np.abs(X[F, c] - ref).max() < 1e-12
    Xs = wg.solve_linear(net, backend="superlu").nodes
    assert np.abs(X - Xs).max() < 1e-12
