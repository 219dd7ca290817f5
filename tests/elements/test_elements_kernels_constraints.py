"""Cables, bars, sliding and volume kernels against their numpy references (ordinary and
degenerate)."""

import numpy as np
import pytest

from tests.nets import icosphere
from weingarten.elements import bars as kb
from weingarten.elements import cables as kc
from weingarten.elements import slides as kk
from weingarten.elements import volume as kv

RNG = np.random.default_rng(11)


def test_cable_kernel_matches_reference():
    X = RNG.normal(size=(30, 3))
    c = np.array([[i, (i + 7) % 30] for i in range(30)])
    T = RNG.normal(size=30)
    f = np.zeros(90)
    kc.cable_forces(X.ravel(), c[:, 0].copy(), c[:, 1].copy(), T, f)
    assert np.abs(f.reshape(-1, 3) - kc.cable_forces_ref(X, c, T)).max() < 1e-13


@pytest.mark.parametrize(
    "stretch", [1.0, 1e-9]
)  # 1e-9: bars almost at their length (tiny differences)
def test_bar_kernel_matches_reference(stretch):
    X = RNG.normal(size=(30, 3))
    b = np.array([[i, (i + 5) % 30] for i in range(30)])
    L = np.linalg.norm(X[b[:, 1]] - X[b[:, 0]], axis=1)
    L0 = L * (1 + stretch * RNG.normal(size=30) * 0.1)
    k, t = RNG.uniform(1, 100, 30), RNG.normal(size=30)
    f = np.zeros(90)
    kb.bar_forces(X.ravel(), b[:, 0].copy(), b[:, 1].copy(), L0, k, t, f)
    assert np.abs(f.reshape(-1, 3) - kb.bar_forces_ref(X, b, L0, k, t)).max() < 1e-12


def test_slide_projection_matches_reference_with_two_constraints_per_node():
    X = RNG.normal(size=(6, 3))
    nodes = np.array([0, 1, 1, 3, 4, 4])
    kinds = np.array([0, 0, 1, 1, 0, 0])
    n1 = np.array([1.0, 2, 2]) / 3
    params = np.array(
        [
            [*n1, 0.0],
            [0, 0, 1, 0.0],
            [0.1, 0.2, 0.3, 1.0],
            [0, 0, 0, 2.0],
            [1, 0, 0, 0.0],
            [1, 1e-14, 0, 0.0],
        ]
    )  # the last pair: nearly parallel normals (degenerate)
    params[5, :3] /= np.linalg.norm(params[5, :3])
    params = np.pad(
        params, ((0, 0), (0, kk.WIDTH - 4))
    )  # six parameters per entry (a line needs six)
    f = RNG.normal(size=(6, 3))
    ref = kk.slide_project_ref(X, f, nodes, kinds, params)
    g = f.ravel().copy()
    kk.slide_project_forces(X.ravel(), nodes, kinds, params.ravel().copy(), np.zeros(6), g)
    assert np.abs(g.reshape(-1, 3) - ref).max() < 1e-12


def test_volume_gradient_matches_reference_and_finite_differences():
    X, F = icosphere(1)
    X = X * (1 + 0.1 * RNG.random((len(X), 1)))
    g = np.zeros(X.size)
    im = np.ones(X.size)
    V = kv.volume_and_gradient(X.ravel(), F[:, 0].copy(), F[:, 1].copy(), F[:, 2].copy(), im, g)
    assert abs(V - kv.volume_ref(X, F)) < 1e-14 * V
    ref = kv.volume_gradient_ref(X, F)
    assert np.abs(g.reshape(-1, 3) - ref).max() < 1e-14
    h = 1e-6
    for a, c in [(0, 0), (5, 2), (17, 1)]:
        d = np.zeros_like(X)
        d[a, c] = h
        fd = (kv.volume_ref(X + d, F) - kv.volume_ref(X - d, F)) / (2 * h)
        assert abs(fd - ref[a, c]) < 1e-8


def test_slide_correction_matches_reference_for_general_normals():
    """Planes with normals having all three components, spheres off the origin and skew lines: the
    numba correction (closest point, normal velocity removed) against slide_correct_ref, and every
    gap closed."""
    n = 12
    X, v = RNG.normal(size=(n, 3)), RNG.normal(size=(n, 3))
    nodes = np.arange(n)
    kinds = np.array([kk.PLANE, kk.SPHERE, kk.LINE] * 4)
    params = np.zeros((n, kk.WIDTH))
    for e in range(n):
        u = RNG.normal(size=3)
        u /= np.linalg.norm(u)
        if kinds[e] == kk.PLANE:
            params[e, :4] = [*u, RNG.normal()]
        elif kinds[e] == kk.SPHERE:
            params[e, :4] = [*RNG.normal(size=3), RNG.uniform(0.5, 2)]
        else:
            params[e] = [*RNG.normal(size=3), *u]
    Xr, vr = kk.slide_correct_ref(X, v, nodes, kinds, params)
    x, w = X.ravel().copy(), v.ravel().copy()
    kk.slide_correct(x, w, nodes, kinds, params.ravel().copy())
    assert np.abs(x.reshape(-1, 3) - Xr).max() < 1e-12
    assert np.abs(w.reshape(-1, 3) - vr).max() < 1e-12
    gaps = [kk.BY_CODE[int(t)].gap(Xr[i], params[i]) for i, t in zip(nodes, kinds)]
    assert np.abs(gaps).max() < 1e-12
    assert np.abs(x.reshape(-1, 3) - X).min() > 0  # every node moved (none started on its surface)


@pytest.mark.parametrize("case", ["ordinary", "collapsed-node"])
def test_film_tangent_projection_matches_reference(case):
    """tangent_project (numba) against tangent_project_ref (numpy): the normal part of the film
    force plus the tangential part of the regularising springs at the regularised nodes, the other
    nodes untouched; a node whose triangles have all collapsed has no normal, and the kernel marks
    it non-finite (a failure the driver sees)."""
    from weingarten.elements import tangent as kt

    X, F = icosphere(1)
    X = X * (1 + 0.1 * RNG.random((len(X), 1)))
    e = np.unique(
        np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1), axis=0
    )
    q = RNG.uniform(0.5, 2, len(e))
    mask = RNG.random(len(X)) < 0.6
    mask[0] = True
    if case == "collapsed-node":
        X[F[F[:, 0] == 0][:, 1:]] = X[0]  # every neighbour of node 0 on top of it: no normal there
    f = RNG.normal(size=X.shape)
    ref = kt.tangent_project_ref(X, f, mask, F, e, q)
    g = f.ravel().copy()
    flag = np.zeros(1, np.int64)
    kt.tangent_project(
        X.ravel(),
        g,
        mask.astype(np.uint8),
        F.ravel().copy(),
        e.ravel().copy(),
        q,
        np.zeros(X.size),
        np.zeros(X.size),
        -X.ravel().copy(),
        flag,
    )
    # start normals given opposite (outward, then inward): the first regularised node with a normal
    # is flagged
    assert flag[0] - 1 == np.flatnonzero(mask & np.isfinite(ref).all(axis=1))[0]
    g = g.reshape(-1, 3)
    ok = np.isfinite(ref).all(axis=1)
    if case == "collapsed-node":
        assert not ok[0]  # the reference has no normal at node 0 either
    assert np.abs(g[ok] - ref[ok]).max() < 1e-12
    assert np.array_equal(np.isfinite(g).all(axis=1), ok)
    assert np.array_equal(g[~mask], f[~mask])
    if (
        case == "ordinary"
    ):  # the projected force: the film's normal part and the springs' tangential part
        assert ok.all()


@pytest.mark.parametrize("case", ["ordinary", "at-a-vertex", "off-the-ends", "closed-wrap"])
def test_curve_kernels_match_reference(case):
    """curve_project_forces and curve_correct (numba) against the numpy references that try every
    segment: the tangential part of the force at the nearest segment, the nearest point and the
    tangential velocity; a node exactly at a polyline vertex (two segments equally near), nodes
    beyond the curve's ends (clamped to them), and on a second, closed curve (offsets co[1] != 0) a
    node at its first vertex, where the last segment meets the first (the wrap-around), pushed
    either way."""
    from weingarten.elements import curves as kc

    P = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [2, 1.5, 0.5]])
    Q = np.array(
        [[3, 0, 0], [4, 0, 0], [4, 1, 0], [3, 1, 0], [3, 0, 0.0]]
    )  # closed: repeats its first
    X = RNG.normal(size=(7, 3)) * 0.3 + [1, 0.5, 0]
    X[5], X[6] = Q[0], Q[2] + [0.1, 0.2, 0.0]
    if case == "at-a-vertex":
        X[2] = P[1]
    elif case == "off-the-ends":
        X[1], X[3] = [-1.0, 0.2, 0.1], [3.0, 2.0, 1.0]
    nodes = np.array([1, 2, 3, 5, 6])
    cid = np.array([0, 0, 0, 1, 1])
    f, v = RNG.normal(size=X.shape), RNG.normal(size=X.shape)
    if case == "closed-wrap":
        f[5] = [-1.0, 0.3, 0.2]  # out of the first segment (+x), into the last one (which runs -y)
    curves = [P if c == 0 else Q for c in cid]
    cp, co = np.concatenate([P, Q]).ravel().copy(), np.array([0, len(P), len(P) + len(Q)])
    g = f.ravel().copy()
    cr = np.zeros(len(nodes))
    kc.curve_project_forces(X.ravel(), nodes, cid, cp, co, cr, g)
    ref = kc.curve_project_ref(X, f, nodes, curves)
    assert np.abs(g.reshape(-1, 3) - ref).max() < 1e-13
    assert np.allclose(cr, np.linalg.norm(f[nodes] - ref[nodes], axis=1), atol=1e-13)
    if case == "closed-wrap":  # at the closing vertex: the force's part along the last segment
        assert np.abs(ref[5] - [0, 0.3, 0]).max() < 1e-14
    x, w = X.ravel().copy(), v.ravel().copy()
    kc.curve_correct(x, w, nodes, cid, cp, co)
    Xr, vr = kc.curve_correct_ref(X, v, nodes, curves)
    assert (
        np.abs(x.reshape(-1, 3) - Xr).max() < 1e-14 and np.abs(w.reshape(-1, 3) - vr).max() < 1e-13
    )
