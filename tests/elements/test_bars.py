"""Length constraints (bars) by an augmented-Lagrangian multiplier: exact statics."""

import numpy as np

import weingarten as wg
from tests.nets import grid


def test_bar_and_spring_reach_the_exact_position_and_tension():
    a, L0, q = np.array([3.0, 1.0, 0.5]), 1.2, 2.0
    net = wg.Net(
        nodes=[[0, 0, 0], [0.5, 0.5, 0.0], a], springs=[[1, 2]], q=[q], bars=[[0, 1]], bar_length=L0
    )
    net.fix([0, 2])
    r = wg.relax(net, tol=1e-12)
    x = L0 * a / np.linalg.norm(a)
    assert r.converged, r.summary()
    assert np.allclose(r.nodes[1], x, atol=1e-10)
    assert abs(r.bar_lengths[0] - L0) < 1e-11
    assert abs(r.bar_forces[0] - q * np.linalg.norm(a - x)) < 1e-9 * q


def test_two_bar_chain_under_a_central_load():
    span, L0, P = 1.0, 0.8, 3.0
    net = wg.Net(
        nodes=[[-span / 2, 0, 0], [0.05, 0, -0.1], [span / 2, 0, 0]],
        bars=[[0, 1], [1, 2]],
        bar_length=L0,
        bar_stiffness=50.0,
    )
    net.fix([0, 2])
    net.loads[1] = [0, 0, -P]
    r = wg.relax(net, tol=1e-12)
    h = np.sqrt(L0**2 - (span / 2) ** 2)
    T = P / (2 * h / L0)
    assert r.converged, r.summary()
    assert np.allclose(r.nodes[1], [0, 0, -h], atol=1e-10)
    assert np.allclose(r.bar_forces, T, rtol=1e-9)


def test_equal_mesh_net_hangs_with_every_bar_at_its_length():
    """An equal-mesh (Tchebychev) net of bars under nodal weights, boundary fixed: all lengths
    equal."""
    net0, _ = grid(7, saddle=False)
    h = 2 / 6
    held = net0.fixed.all(axis=1)
    inner = ~(
        held[net0.springs[:, 0]] & held[net0.springs[:, 1]]
    )  # bars between two supports cannot stretch
    net = wg.Net(
        nodes=net0.nodes,
        bars=net0.springs[inner],
        bar_length=h * 1.05,
        bar_stiffness=20.0,
        fixed=net0.fixed,
    )
    free = ~net.fixed.any(axis=1)
    net.loads[free, 2] = -0.1
    r = wg.relax(net, tol=1e-11)
    assert r.converged, r.summary()
    assert np.abs(r.bar_lengths / (h * 1.05) - 1).max() < 1e-10
    assert r.nodes[:, 2].min() < -0.05


def test_bar_between_two_supports_of_the_wrong_length_is_rejected():
    import pytest

    net = wg.Net(nodes=[[0, 0, 0], [1, 0, 0]], bars=[[0, 1]], bar_length=1.2).fix([0, 1])
    with pytest.raises(
        ValueError, match=r"bar 0 joins the fixed nodes 0 and 1, 1 m apart, but must be 1.2 m long"
    ):
        net.validate()
