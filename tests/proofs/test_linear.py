"""weingarten.proofs: the proved bounds of linear nets against 50-digit mpmath solutions.

The reference is the exact equilibrium of the net's float64 data, solved by mpmath at 50 digits
(``mp.lu_solve`` of L_FF x = b_F - L_FH x_H): every proved bound must hold against it, entry by
entry, and be tight (the proved error within 1 % of the true one, so a bound halved, or one that
drops its rounding term, fails).  On nets too large for mpmath, the direct solve's own proved
bound stands in: |X - X_direct| <= errors(X) + errors(X_direct).
"""

import mpmath as mp
import numpy as np
import pytest

import weingarten as wg
from tests.nets import delaunay, grid
from weingarten.proofs import prove_linear, why_not_proved
from weingarten.solvers.direct import laplacian

mp.mp.dps = 50


def _exact(net):
    """The net's exact equilibrium at 50 digits: (n, 3) of mpf."""
    L = laplacian(net).toarray()
    X = [[mp.mpf(float(x)) for x in row] for row in net.nodes]
    for c in range(3):
        F = np.flatnonzero(~net.fixed[:, c])
        if not len(F):
            continue
        H = np.flatnonzero(net.fixed[:, c])
        A = mp.matrix([[mp.mpf(float(L[i, j])) for j in F] for i in F])
        b = mp.matrix(
            [
                mp.mpf(float(net.loads[i, c]))
                - mp.fsum(mp.mpf(float(L[i, j])) * X[j][c] for j in H)
                for i in F
            ]
        )
        x = mp.lu_solve(A, b)
        for k, i in enumerate(F):
            X[i][c] = x[k]
    return X


def _error(X, exact):
    return np.array(
        [
            [float(abs(mp.mpf(float(X[i, c])) - exact[i][c])) for c in range(3)]
            for i in range(len(X))
        ]
    )


def _laplacian_is_exact(net):
    """Whether L's entries (sums of q) are exact in float64: then the mpmath reference solves the
    net's own data (q = 1 on a grid, or any q whose row sums are exact)."""
    L = laplacian(net).toarray()
    edges = net.springs
    diag = np.zeros(net.n_nodes, dtype=object)
    for (a, b), q in zip(edges.tolist(), net.q.tolist()):
        diag[a] += mp.mpf(q)
        diag[b] += mp.mpf(q)
    return all(mp.mpf(float(L[i, i])) == diag[i] for i in range(net.n_nodes))


NETS = {
    "grid 8": lambda: grid(8)[0],
    "grid 8, q over three decades": lambda: _decades(grid(8)[0]),
    "delaunay 40, q over three decades": lambda: _decades(delaunay(40, seed=2)[0]),
}


def _decades(net):
    rng = np.random.default_rng(1)
    net.q[:] = 2.0 ** rng.integers(-10, 0, len(net.q))  # powers of 2: L's sums exact
    return net


@pytest.mark.parametrize("name", list(NETS))
@pytest.mark.parametrize("tol", [1e-4, 1e-8])
def test_the_exact_equilibrium_is_inside_the_proved_bounds_and_they_are_tight(name, tol):
    net = NETS[name]()
    assert _laplacian_is_exact(net)  # so the reference's L is the net's
    exact = _exact(net)
    X = wg.relax(net, tol=tol, method="dr").nodes
    p = prove_linear(net, X)
    err = _error(X, exact)
    assert np.all(err <= p.errors) and err.max() <= p.error_max
    assert np.linalg.norm(err) <= p.error_2 <= p.error_2_spectral * (1 + 1e-12)
    assert np.linalg.norm(err) <= p.residual_2 / p.lambda_low
    assert p.error_max <= 1.01 * err.max() and p.error_2 <= 1.01 * np.linalg.norm(err), (
        p.error_max / err.max(),
        p.error_2 / np.linalg.norm(err),
    )
    lam = np.linalg.eigvalsh(laplacian(net).toarray()[np.ix_(*[~net.fixed[:, 0]] * 2)])[0]
    assert lam * (1 - 1e-3) <= p.lambda_low <= lam * (1 + 1e-12)


@pytest.mark.parametrize("name", list(NETS))
def test_the_direct_solve_is_proved_to_its_rounding(name):
    """The direct solve's state: its proved error is rounding-sized (below 1e-13 of the net's
    size) and holds against the 50-digit solution."""
    net = NETS[name]()
    exact = _exact(net)
    X = wg.solve_linear(net).nodes
    p = prove_linear(net, X)
    assert np.all(_error(X, exact) <= p.errors)
    assert p.error_max <= 1e-13 * np.ptp(net.nodes, axis=0).max()


def test_a_state_whose_computed_residual_is_zero_is_still_bounded_by_its_rounding():
    """One free node between two springs, its place chosen so that the computed force is exactly
    0 while the exact force is not: the exact equilibrium differs from X, and only the residual's
    rounding term (weingarten.rounding) covers the difference."""
    rng = np.random.default_rng(5)
    for _ in range(500):
        x, a, q1 = rng.uniform(0.1, 1.0), rng.uniform(-1, 0), rng.uniform(0.5, 2)
        b = x - q1 * (a - x)
        net = wg.Net([[a, 0, 0], [x, 0, 0], [b, 0, 0]], springs=[[1, 0], [1, 2]], q=[q1, 1.0])
        net = net.fix([0, 2])
        f = q1 * (a - x) + (b - x)
        exact = (mp.mpf(q1) * mp.mpf(a) + mp.mpf(b)) / (mp.mpf(q1) + 1)
        if f == 0.0 and exact != mp.mpf(x):
            p = prove_linear(net, net.nodes)
            assert float(abs(exact - mp.mpf(x))) <= p.errors[1, 0]
            return
    pytest.fail("no case found where the computed force is 0 and the exact one is not")


def test_a_larger_net_against_the_direct_solve_and_its_own_proof():
    net, _ = grid(61)
    Xd = wg.solve_linear(net).nodes
    X = wg.relax(net, tol=1e-6, method="dr").nodes
    p, pd = prove_linear(net, X), prove_linear(net, Xd)
    diff = np.abs(X - Xd)
    assert np.all(diff <= p.errors + pd.errors)
    assert p.error_max <= 1.01 * diff.max() + pd.error_max


def test_nets_outside_the_proof_say_why():
    net, _ = grid(5)
    net.q[3] = -0.5
    assert "strut" in why_not_proved(net) and prove_linear(net, net.nodes) is None
    film = wg.Net.from_mesh(
        np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0.1]]),
        [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]],
        springs="none",
        film=1.0,
    ).fix([0, 1, 2, 3])
    assert "films" in why_not_proved(film)


def test_a_state_that_moves_a_held_coordinate_is_refused():
    net, _ = grid(5)
    X = net.nodes.copy()
    X[0, 2] += 1e-9
    with pytest.raises(ValueError, match="held coordinate z"):
        prove_linear(net, X)


def test_results_of_springs_nets_carry_a_proved_certificate():
    net, _ = grid(11)
    r = wg.relax(net, tol=1e-6)
    c = r.certificate
    assert c.proved and c.kind.startswith("proved") and c.stable
    assert c.bound == c.proof.error_2 and np.isfinite(c.max_error)
