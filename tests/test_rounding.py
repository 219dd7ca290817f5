"""weingarten.rounding: every bound against exact rational arithmetic (fractions.Fraction).

A float64 is a rational number, so the exact value of what the bounds bound is computable: each
test builds it with Fractions and checks the bound holds, on ordinary data and on data built to
cancel (nodes a millionth apart a million metres out, subnormal terms).  A twin per bound: a case
where the computed value is off (so a bound of zero, or one that drops the rounding term, fails).
"""

from fractions import Fraction as Fr

import numpy as np
import pytest

from weingarten.rounding import (
    ETA,
    Ball,
    U,
    ball_cross,
    ball_dot,
    ball_scatter,
    down,
    edge_forces_enclosure,
    gamma,
    norm2_up,
    up,
)


def test_gamma_bounds_its_rational_value_and_refuses_what_it_cannot_bound():
    for n in (0, 1, 2, 7, 100, 10**6, 2**40):
        exact = Fr(n) * Fr(U) / (1 - Fr(n) * Fr(U))
        assert exact <= Fr(gamma(n)) <= exact * (1 + Fr(1, 10**12)) + 2 * Fr(ETA)
    with pytest.raises(ValueError, match="gamma"):
        gamma(2**52)


def test_up_and_down_step_past_the_value():
    x = np.array([1.0, -3.5, 0.0, 1e-310])
    assert np.all(up(x) > x) and np.all(down(x) < x)
    assert up(1.0, 1) == np.nextafter(1.0, 2.0)


@pytest.mark.parametrize("seed", range(6))
def test_norm2_up_is_at_least_the_exact_norm_and_tight(seed):
    rng = np.random.default_rng(seed)
    v = rng.standard_normal(50) * 10.0 ** rng.integers(-160, 160, 50)
    if seed == 0:
        v = np.full(7, 1e-170)  # squares underflow to subnormals or zero
    bound = norm2_up(v)
    exact_sq = sum(Fr(x) ** 2 for x in v.tolist())
    assert Fr(bound) ** 2 >= exact_sq
    scale = float(np.abs(v).max())
    assert bound <= scale * np.linalg.norm(v / scale) * (1 + 1e-13)


def _exact_forces(X, edges, w, loads):
    n, k = X.shape
    f = [[Fr(loads[i, c]) for c in range(k)] for i in range(n)]
    for (a, b), q in zip(edges.tolist(), w.tolist()):
        for c in range(k):
            t = Fr(q) * (Fr(X[b, c]) - Fr(X[a, c]))
            f[a][c] += t
            f[b][c] -= t
    return f


def _net(seed, n=30, e=90, offset=0.0):
    rng = np.random.default_rng(seed)
    X = offset + rng.uniform(-1, 1, (n, 3)) * (1e-6 if offset else 1.0)
    edges = rng.integers(0, n, (e, 2))
    edges = edges[edges[:, 0] != edges[:, 1]]
    w = 10.0 ** rng.uniform(-3, 3, len(edges))
    loads = rng.standard_normal((n, 3)) * (1e-9 if offset else 1.0)
    return X, edges, w, loads


@pytest.mark.parametrize("offset", [0.0, 1e6])
@pytest.mark.parametrize("seed", range(4))
def test_edge_forces_enclosure_holds_the_exact_forces(seed, offset):
    """Every entry: |exact - computed| <= radius, the radius at most 1e-12 of the terms' sizes
    (no bound vacuous by size); on the cancelling data (offset 1e6 m) the computed forces are
    off, so the radius is needed."""
    X, edges, w, loads = _net(seed, offset=offset)
    f, rad = edge_forces_enclosure(X, edges, w, loads)
    exact = _exact_forces(X, edges, w, loads)
    err = np.array([[abs(exact[i][c] - Fr(f[i, c])) for c in range(3)] for i in range(len(X))])
    assert np.all([e <= Fr(r) for e, r in zip(err.ravel(), rad.ravel())])
    mag = np.abs(loads).copy()
    t = np.abs(w[:, None] * (X[edges[:, 1]] - X[edges[:, 0]]))
    np.add.at(mag, edges[:, 0], t)
    np.add.at(mag, edges[:, 1], t)
    assert np.all(rad <= 1e-12 * mag + 1e-300)
    if offset:
        assert max(err.ravel()) > 0  # the twin: a radius of zero would fail here


def test_edge_forces_enclosure_covers_a_force_that_computes_to_zero():
    """Node 1 between springs to x = a and x = b, b chosen so that the computed force is exactly 0
    while the exact force is not: the radius alone holds the truth."""
    rng = np.random.default_rng(5)
    for _ in range(200):
        x, a, q1, q2 = rng.uniform(0.1, 1.0), rng.uniform(-1, 0), rng.uniform(0.5, 2), 1.0
        b = x - q1 * (a - x) / q2
        X = np.array([[a], [x], [b]])
        f, rad = edge_forces_enclosure(
            X, np.array([[1, 0], [1, 2]]), np.array([q1, q2]), np.zeros((3, 1))
        )
        exact = Fr(q1) * (Fr(a) - Fr(x)) + Fr(q2) * (Fr(b) - Fr(x))
        if f[1, 0] == 0.0 and exact != 0:
            assert abs(exact) <= Fr(rad[1, 0])
            return
    pytest.fail("no case found where the computed force is 0 and the exact one is not")


def _points(b, k=5, rng=None):
    """Rational points of the ball b (scalar): its ends, its midpoint and random ones."""
    m, r = Fr(float(b.mid)), Fr(float(b.rad))
    out = [m - r, m, m + r]
    for t in (rng or np.random.default_rng(0)).uniform(-1, 1, k):
        out.append(m + Fr(float(t)) * r)
    return out


@pytest.mark.parametrize("seed", range(8))
def test_ball_arithmetic_encloses_every_exact_result_of_points_in_its_balls(seed):
    """+, -, *, / of scalar balls, and a cancelling expression: every exact result of rational
    points of the input balls lies within the output ball (checked in Fractions)."""
    rng = np.random.default_rng(seed)
    a = Ball(rng.uniform(-2, 2), abs(rng.uniform(0, 1e-6)) * (seed % 2))
    b = Ball(rng.uniform(0.5, 2), abs(rng.uniform(0, 1e-6)) * (seed % 2))
    for op, f in (
        ("+", lambda x, y: x + y),
        ("-", lambda x, y: x - y),
        ("*", lambda x, y: x * y),
        ("/", lambda x, y: x / y),
    ):
        c = {"+": a + b, "-": a - b, "*": a * b, "/": a / b}[op]
        for x in _points(a, rng=rng):
            for y in _points(b, rng=rng):
                assert abs(f(x, y) - Fr(float(c.mid))) <= Fr(float(c.rad)), op


def test_ball_rounding_is_enclosed_where_the_inputs_are_exact():
    """Radius-0 inputs whose float result is inexact: 0.1 * 3 - 0.3 and 1 / 3; a radius of 0
    (the rounding term dropped) would fail here."""
    c = Ball(0.1) * Ball(3.0) - Ball(0.3)
    exact = Fr(0.1) * 3 - Fr(0.3)
    assert exact != Fr(float(c.mid)) and abs(exact - Fr(float(c.mid))) <= Fr(float(c.rad))
    d = Ball(1.0) / Ball(3.0)
    assert abs(Fr(1, 3) - Fr(float(d.mid))) <= Fr(float(d.rad)) and Fr(float(d.mid)) != Fr(1, 3)


@pytest.mark.parametrize("mid, rad", [(4.0, 0.0), (2.0, 1e-3), (1e-8, 1e-9), (7.0, 6.9)])
def test_ball_sqrt_encloses_the_root_of_every_point(mid, rad):
    s = Ball(mid, rad).sqrt()
    lo, hi = Fr(float(s.mid)) - Fr(float(s.rad)), Fr(float(s.mid)) + Fr(float(s.rad))
    for x in _points(Ball(mid, rad)):
        assert max(lo, Fr(0)) ** 2 <= x <= hi**2


def test_ball_refuses_a_divisor_or_radicand_it_cannot_bound():
    with pytest.raises(ZeroDivisionError):
        Ball(1.0) / Ball(0.0, 1e-3)
    with pytest.raises(ValueError):
        Ball(1e-3, 1e-2).sqrt()


def test_ball_cross_dot_and_scatter_enclose_the_exact_values():
    rng = np.random.default_rng(4)
    u, v = rng.standard_normal((5, 3)), rng.standard_normal((5, 3))
    c = ball_cross(Ball(u), Ball(v))
    d = ball_dot(Ball(u), Ball(v))
    for k in range(5):
        U_, V_ = [Fr(float(t)) for t in u[k]], [Fr(float(t)) for t in v[k]]
        ex = [
            U_[1] * V_[2] - U_[2] * V_[1],
            U_[2] * V_[0] - U_[0] * V_[2],
            U_[0] * V_[1] - U_[1] * V_[0],
        ]
        assert all(abs(ex[i] - Fr(float(c.mid[k, i]))) <= Fr(float(c.rad[k, i])) for i in range(3))
        dot = sum(a * b for a, b in zip(U_, V_))
        assert abs(dot - Fr(float(d.mid[k]))) <= Fr(float(d.rad[k]))
    vals = rng.standard_normal(40) * 10.0 ** rng.integers(-8, 8, 40)
    idx = rng.integers(0, 3, 40)
    s = ball_scatter(idx, Ball(vals), 3)
    for i in range(3):
        exact = sum(Fr(float(x)) for x, j in zip(vals, idx) if j == i)
        assert abs(exact - Fr(float(s.mid[i]))) <= Fr(float(s.rad[i]))
