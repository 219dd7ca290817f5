"""weingarten.design.springs_adjoint (springs-only nets): the adjoint dg/dq held to central finite
differences of the direct solve, to the forward (direct-differentiation) derivative of the direct
solve, and by its Taylor remainder falling at order 2; a state that is not an equilibrium, a
mechanism and an unsupported net are refused with the reason."""

import numpy as np
import pytest

from tests.nets import grid
from weingarten.design import springs_adjoint as gradients
from weingarten.solvers.direct import solve_linear


def _net(n=6, seed=1):
    net, _ = grid(n)
    rng = np.random.default_rng(seed)
    net.q[:] = rng.uniform(0.5, 2.0, len(net.q))  # N/m
    net.loads[:, 2] = -0.1  # N
    corner_free = np.flatnonzero(net.fixed[:, 0])[1]  # a boundary node free in x and y, held in z
    net.fixed[corner_free, :2] = False
    return net, rng


def _goal(T):
    return (lambda X: float(np.sum((X - T) ** 2))), (lambda X: 2 * (X - T))


def test_adjoint_matches_central_differences_and_the_forward_derivative():
    net, rng = _net()
    X = solve_linear(net).nodes
    g, dg = _goal(X + rng.normal(scale=0.1, size=X.shape))
    G = gradients.adjoint(net, X, dg(X))
    S = gradients.sensitivities(net, X)
    forward = np.einsum("enc,nc->e", S, dg(X))
    assert np.allclose(G, forward, rtol=1e-10, atol=1e-12 * np.abs(G).max())
    h = 1e-6
    for e in rng.choice(len(net.q), 12, replace=False):
        q0 = net.q[e]
        net.q[e] = q0 + h
        gp = g(solve_linear(net).nodes)
        net.q[e] = q0 - h
        gm = g(solve_linear(net).nodes)
        net.q[e] = q0
        assert abs((gp - gm) / (2 * h) - G[e]) <= 1e-6 * max(1.0, abs(G[e])), (
            e,
            (gp - gm) / (2 * h),
            G[e],
        )
    # held coordinates do not move with q
    assert np.all(S[:, net.fixed] == 0.0)


def test_taylor_remainder_falls_at_order_two():
    """|g(q + eps d) - g(q) - eps dg/dq . d| over eps = 1e-1 .. 1e-4: fitted slope 2 (a wrong
    gradient leaves a first-order remainder, slope 1)."""
    net, rng = _net(seed=3)
    X = solve_linear(net).nodes
    g, dg = _goal(X + rng.normal(scale=0.1, size=X.shape))
    G = gradients.adjoint(net, X, dg(X))
    q0, d = net.q.copy(), net.q * rng.normal(scale=0.5, size=len(net.q))
    g0 = g(X)
    eps = np.logspace(-1, -4, 7)
    rem = []
    for ep in eps:
        net.q[:] = q0 + ep * d
        rem.append(abs(g(solve_linear(net).nodes) - g0 - ep * G @ d))
    net.q[:] = q0
    slope = np.polyfit(np.log(eps), np.log(rem), 1)[0]
    assert abs(slope - 2.0) < 0.1, (slope, rem)
    wrong = G * 1.01  # the same test sees a 1 % error in the gradient
    rem_w = [
        abs(g(solve_linear(_with_q(net, q0 + ep * d)).nodes) - g0 - ep * wrong @ d) for ep in eps
    ]
    assert np.polyfit(np.log(eps[-3:]), np.log(rem_w[-3:]), 1)[0] < 1.2


def _with_q(net, q):
    net.q[:] = q
    return net


def test_refuses_what_it_cannot_differentiate():
    net, _ = _net()
    X = solve_linear(net).nodes
    off = X.copy()
    off[20, 2] += 0.05
    with pytest.raises(ValueError, match="not an equilibrium .* at node 20"):
        gradients.adjoint(net, off, np.zeros_like(X))
    bad = X.copy()
    bad[3, 0] = np.nan
    with pytest.raises(ValueError, match="node 3 has a non-finite"):
        gradients.adjoint(net, bad, np.zeros_like(X))
    with pytest.raises(ValueError, match="shape"):
        gradients.adjoint(net, X, np.zeros((3, 3)))
    # a node whose springs all have q = 0 is held by nothing in the coordinates it is free in: a
    # mechanism
    lonely = 21
    touching = np.any(net.springs == lonely, axis=1)
    net.q[touching] = 0.0
    Xm = X.copy()
    with pytest.raises(ValueError, match="node 21 is free in x .*mechanism"):
        gradients.adjoint(net, Xm, np.zeros_like(X), tol=np.inf)
    # a net with a film is not a springs-only net (yet)
    from tests.nets import disk_film
    from weingarten.net import Net

    nodes, tris, rim = disk_film(2)
    film = Net(nodes=nodes, triangles=tris, triangle_stress=1.0).fix(rim)
    with pytest.raises(ValueError, match="springs-only nets"):
        gradients.adjoint(film, film.nodes, np.zeros_like(film.nodes))
