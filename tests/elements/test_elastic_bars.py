"""Elastic bars (weingarten/elements/elastic_bars.py, tension EA (L - L0)/L0): the exact two-bar
truss, a space truss against the direct linearised solve, the kernels against their numpy reference,
and bad input."""

import mpmath as mp
import numpy as np
import pytest
import scipy.sparse as sps
from scipy.sparse.linalg import spsolve

import weingarten as wg
from tests.solvers.test_newton import space_truss
from weingarten.elements import elastic_bars as eb


def two_bar_truss(a, h0, EA, P):
    """Supports at (-a, 0, 0), (a, 0, 0), apex at (0, 0, h0), bars at rest, a load P (N) down on the
    apex."""
    L0 = float(np.hypot(a, h0))
    net = wg.Net(
        nodes=[[-a, 0, 0], [0, 0, h0], [a, 0, 0]],
        elastic_bars=[[0, 1], [1, 2]],
        elastic_length=L0,
        elastic_EA=EA,
    )
    net.loads[1, 2] = -P
    return net.fix([0, 2]).fix(1, "y")


def apex_height(a, h0, EA, P):
    """The apex height z of the loaded truss at 50 digits: vertical balance -2 t z / L - P = 0 with
    t = EA (L - L0)/L0, L = sqrt(a^2 + z^2), on the branch that starts at z = h0 (mpmath
    findroot)."""
    with mp.workdps(50):
        a_, h_, EA_, P_ = (mp.mpf(v) for v in (a, h0, EA, P))
        L0 = mp.sqrt(a_**2 + h_**2)

        def balance(z):
            L = mp.sqrt(a_**2 + z**2)
            return -2 * EA_ * (L - L0) / L0 * z / L - P_

        return mp.findroot(balance, h_)


@pytest.mark.parametrize("P", [0.01, 0.5, 2.0])
def test_two_bar_truss_matches_the_exact_apex_height(P):
    """Loads below the snap-through load (about 3.8 N here): the apex stays on the branch it started
    on. tol 1e-11: t = EA (L - L0)/L0 loses log10(L0/(L - L0)) digits to the difference, 4 at P =
    0.01."""
    a, h0, EA = 1.0, 0.5, 100.0
    net = two_bar_truss(a, h0, EA, P)
    z = apex_height(a, h0, EA, P)
    r = wg.relax(net, tol=1e-11)
    rn = wg.newton(net, tol=1e-11)
    assert r.converged and rn.converged, (r.summary(), rn.summary())
    for X in (r.nodes, rn.nodes):
        assert abs(X[1, 2] - float(z)) < 1e-10 * h0 and abs(X[1, 0]) < 1e-10 * h0
    L = np.hypot(a, float(z))
    t_exact = -P * L / (2 * float(z))  # compression: the bars push the apex up
    assert np.allclose(r.elastic_bar_forces, t_exact, rtol=1e-9, atol=0)
    assert np.all(r.elastic_bar_forces < 0)


def test_space_truss_approaches_the_linearised_solve_at_first_order_in_the_load():
    """u from relax against u_lin = K^-1 P with K = sum (EA/L0) e e^T at the unloaded geometry (the
    bars at rest carry no tension, so there is no geometric stiffness): the difference is the
    geometric nonlinearity, O(P) relative to u -- it halves when the load halves."""
    errs, loads = [], (0.04, 0.02, 0.01)
    for P in loads:
        net = space_truss(5, EA=100.0, P=P)
        g = net.group("elastic_bars")
        K = -g.jacobian(net.nodes)  # = sum (EA/L0) e e^T blocks at rest (t = 0)
        free = np.flatnonzero(~net.fixed.reshape(-1))
        u_lin = np.zeros(3 * net.n_nodes)
        u_lin[free] = spsolve(sps.csc_matrix(K[free][:, free]), net.loads.reshape(-1)[free])
        r = wg.relax(net, tol=1e-11)
        assert r.converged, r.summary()
        u = (r.nodes - net.nodes).reshape(-1)
        errs.append(np.abs(u - u_lin).max() / np.abs(u_lin).max())
    order = np.polyfit(np.log(loads), np.log(errs), 1)[0]
    assert 0.9 < order < 1.1, (order, errs)
    assert errs[-1] < 1e-3, errs


def test_kernels_match_reference_in_tension_compression_and_near_rest():
    rng = np.random.default_rng(9)
    X = rng.normal(size=(20, 3))
    b = np.array([[i, (i + 3) % 20] for i in range(20)])
    L = np.linalg.norm(X[b[:, 1]] - X[b[:, 0]], axis=1)
    for stretch in (rng.uniform(0.5, 1.5, 20), 1 + 1e-12 * rng.normal(size=20)):
        L0, EA = L / stretch, rng.uniform(1, 1e3, 20)
        f = np.zeros(60)
        eb.elastic_bar_forces(X.ravel(), b[:, 0].copy(), b[:, 1].copy(), L0, EA, f)
        ref = eb.elastic_bar_forces_ref(X, b, L0, EA)
        assert (
            np.abs(f.reshape(-1, 3) - ref).max() < 1e-12 * max(np.abs(ref).max(), 1e-300) + 1e-300
        )
        t = EA * (L - L0) / L0
        assert np.isclose(
            eb.elastic_bar_max_force(X.ravel(), b[:, 0].copy(), b[:, 1].copy(), L0, EA),
            np.abs(t).max(),
            rtol=1e-12,
        )


@pytest.mark.parametrize(
    "kw, message",
    [
        (dict(elastic_EA=-5.0), "elastic bar 0 has axial stiffness EA = -5.0"),
        (dict(elastic_EA=0.0), "elastic bar 0 has axial stiffness EA = 0.0"),
        (dict(elastic_length=np.nan), "elastic bar 0 has rest length L0 = nan"),
        (dict(elastic_bars=[[0, 0]]), "elastic bar 0 joins node 0 to itself"),
    ],
)
def test_bad_elastic_bars_are_named(kw, message):
    base = dict(elastic_bars=[[0, 1]], elastic_length=1.0, elastic_EA=10.0)
    net = wg.Net(nodes=[[0, 0, 0], [1, 0, 0]], **{**base, **kw}).fix(0)
    with pytest.raises(ValueError, match=message):
        net.validate()
