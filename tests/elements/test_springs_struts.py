"""Compression members: springs with q < 0 are struts, as force-density peers accept them (jax_fdm's
arch).  solve_linear and newton take them; relax takes them where the net's stiffness is positive
definite and otherwise refuses, naming the strut and the solvers that can do it.  Held to the exact
discrete arch: with equal loads P at the interior nodes of a chain of n segments with one q < 0, q
(z_{i+1} - 2 z_i + z_{i-1}) = P gives z_i = -P/(2q) i (n - i), a parabola rising (q < 0) above its
supports."""

import numpy as np
import pytest

import weingarten as wg
from tests.nets import grid


def arch(n=10, q=-2.0, P=1.0):
    X = np.c_[np.linspace(0, 1, n + 1), np.zeros(n + 1), np.zeros(n + 1)]
    net = (
        wg.Net(nodes=X, springs=[[i, i + 1] for i in range(n)], q=q)
        .fix([0, n])
        .fix(range(1, n), "xy")
    )
    net.loads[1:n, 2] = -P
    return net


def test_solve_linear_gives_the_exact_funicular_arch():
    n, q, P = 10, -2.0, 1.0
    X = wg.solve_linear(arch(n, q, P)).nodes
    i = np.arange(n + 1)
    assert np.abs(X[:, 2] - (-P / (2 * q)) * i * (n - i)).max() < 1e-13
    assert X[n // 2, 2] > 0  # it rises: a compression arch


def test_newton_agrees_with_the_direct_solve_on_struts():
    net = arch()
    r = wg.newton(net, tol=1e-12)
    assert r.converged and np.abs(r.nodes - wg.solve_linear(net).nodes).max() < 1e-12
    assert np.all(r.spring_forces < 0)  # every member in compression


def test_relax_refuses_an_arch_and_names_the_solvers_that_can():
    with pytest.raises(
        ValueError,
        match=r"spring 0 has tension coefficient q = -2.0 \(a strut; 10 struts\): the net's "
        r"stiffness is not positive definite .*solve_linear.*newton",
    ):
        wg.relax(arch())


def test_relax_accepts_struts_where_the_stiffness_stays_positive_definite():
    """A saddle grid of ties (q = 1) with every tenth spring a weak strut (q = -0.2): the stiffness
    stays positive definite, relax converges (its masses bound |q|) and matches the direct solve."""
    net, _ = grid(12)
    q = net.q.copy()
    q[::10] = -0.2
    net.q = q
    r = wg.relax(net, tol=1e-12)
    assert r.converged, r.summary()
    assert np.abs(r.nodes - wg.solve_linear(net).nodes).max() < 1e-10
    assert np.all(r.spring_forces[::10] < 0)
