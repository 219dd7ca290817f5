"""Fold elements (Appendix D): kernel against reference, Schlafli's gradient, the sign of theta."""

import numpy as np
import pytest

import weingarten as wg
from tests.nets import grid, icosphere
from weingarten.elements import folds as kf


def _random_folds(rng, n=30, flatness=1.0):
    X = rng.normal(size=(4 * n, 3))
    X[3::4] = (
        X[0::4] + X[1::4] - X[2::4] + flatness * rng.normal(size=(n, 3))
    )  # l near the flat position
    folds = np.arange(4 * n).reshape(n, 4)
    return X, folds


@pytest.mark.parametrize("flatness", [1.0, 1e-7])
def test_fold_kernel_matches_reference(flatness):
    rng = np.random.default_rng(1)
    X, folds = _random_folds(rng, flatness=flatness)
    S = rng.normal(size=len(folds))
    f = np.zeros(X.size)
    kf.fold_forces(X.ravel(), *(folds[:, c].copy() for c in range(4)), S, f)
    ref = kf.fold_forces_ref(X, folds, S)
    assert np.abs(f.reshape(-1, 3) - ref).max() <= 1e-13 * max(1.0, np.abs(ref).max())
    th = np.zeros(len(folds))
    kf.fold_angles(X.ravel(), *(folds[:, c].copy() for c in range(4)), th)
    assert np.abs(th - kf.fold_angle_ref(X, folds)).max() < 1e-14


@pytest.mark.parametrize("sub", [0, 1])
def test_fold_forces_are_minus_gradient_on_a_closed_polyhedron(sub):
    """By Schlafli, S theta_e (x_j - x_i)/l_e is exactly -grad(S sum l_e theta_e) on a closed
    surface."""
    X, F = icosphere(sub)
    rng = np.random.default_rng(2)
    X = X * (1 + 0.1 * rng.random((len(X), 1)))  # not a regular polyhedron
    folds = kf.folds_from_triangles(F)
    S = 0.7
    energy = lambda Y: (
        S
        * np.sum(
            np.linalg.norm(Y[folds[:, 1]] - Y[folds[:, 0]], axis=1)  # noqa: E731
            * kf.fold_angle_ref(Y, folds)
        )
    )
    h = 1e-6
    grad = np.zeros_like(X)
    for a in range(len(X)):
        for c in range(3):
            d = np.zeros_like(X)
            d[a, c] = h
            grad[a, c] = (energy(X + d) - energy(X - d)) / (2 * h)
    f = kf.fold_forces_ref(X, folds, S)
    assert np.abs(f + grad).max() < 1e-7 * np.abs(f).max()


def test_fold_angle_sign_follows_the_mean_curvature():
    """Outward normals on a convex sphere: the surface bends away from n, theta < 0, and
    (1/2) sum l theta approaches the integral of H dA = -4 pi R (second order)."""
    R = 2.0
    errs = []
    for sub in (1, 2, 3):
        X, F = icosphere(sub, R)
        folds = kf.folds_from_triangles(F)
        th = kf.fold_angle_ref(X, folds)
        assert np.all(th < 0)
        half_sum = 0.5 * np.sum(np.linalg.norm(X[folds[:, 1]] - X[folds[:, 0]], axis=1) * th)
        errs.append(abs(half_sum + 4 * np.pi * R))
    assert errs[1] < errs[0] / 3 and errs[2] < errs[1] / 3, errs


def test_folds_from_triangles_rejects_inconsistent_orientation():
    with pytest.raises(ValueError, match="not consistently oriented"):
        kf.folds_from_triangles([[0, 1, 2], [0, 1, 3]])


def test_springs_triangles_folds_match_newton():
    from weingarten.solvers.newton import newton

    net0, quads = grid(8, saddle=False)
    tri = np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
    c = np.cross(
        net0.nodes[tri[:, 1]] - net0.nodes[tri[:, 0]], net0.nodes[tri[:, 2]] - net0.nodes[tri[:, 0]]
    )
    tri[c[:, 2] < 0] = tri[c[:, 2] < 0][:, [0, 2, 1]]
    net = wg.Net(
        nodes=net0.nodes,
        springs=net0.springs,
        q=net0.q,
        triangles=tri,
        triangle_stress=0.2,
        triangle_pressure=0.05,
        folds=kf.folds_from_triangles(tri),
        fold_S=0.01,
        fixed=net0.fixed,
    )
    assert "folds" in net.features
    r = wg.relax(net, tol=1e-13)
    rn = newton(net, tol=1e-13)
    assert r.converged and rn.converged, (r.summary(), rn.summary())
    assert np.abs(r.nodes - rn.nodes).max() < 1e-9 * 2
    assert np.abs(r.nodes[:, 2]).max() > 1e-3


def test_fold_angles_integrate_the_mean_curvature_at_second_order_on_an_ellipsoid():
    """The fold forces' content on a general smooth surface (not a sphere): sum_e S theta_e l_e -> 2
    S int H dA on the ellipsoid of semi-axes (1, 1.3, 0.7), triangulated by the icosphere mapped
    onto it; int H dA (outward normal, H < 0) by scipy's dblquad of H |r_phi x r_theta| over the
    parametrisation at 1e-13.  Observed order 2.00 (errors 0.31, 0.080, 0.020, 0.0051 at mean edge
    0.59, 0.30, 0.15, 0.077 m)."""
    from scipy.integrate import dblquad

    from weingarten import scenes

    ax = np.array([1.0, 1.3, 0.7])

    def density(ph, th):
        s, c, st, ct = np.sin(ph), np.cos(ph), np.sin(th), np.cos(th)
        r_p, r_t = ax * [c * ct, c * st, -s], ax * [-s * st, s * ct, 0.0]
        r_pp, r_pt, r_tt = (
            ax * [-s * ct, -s * st, -c],
            ax * [-c * st, c * ct, 0.0],
            ax * [-s * ct, -s * st, 0.0],
        )
        N = np.cross(r_p, r_t)
        W = np.linalg.norm(N)
        n = N / W
        E, F, G = r_p @ r_p, r_p @ r_t, r_t @ r_t
        L, M, NN = r_pp @ n, r_pt @ n, r_tt @ n
        return (E * NN - 2 * F * M + G * L) / (2 * (E * G - F * F)) * W

    integral = dblquad(
        lambda th, ph: density(ph, th), 0, np.pi, 0, 2 * np.pi, epsabs=1e-13, epsrel=1e-13
    )[0]
    hs, errs = [], []
    for sub in (1, 2, 3, 4):
        X, F = icosphere(sub)
        X = X * ax
        folds = kf.folds_from_triangles(F)
        L = np.linalg.norm(X[folds[:, 1]] - X[folds[:, 0]], axis=1)
        half_sum = 0.5 * np.sum(L * kf.fold_angle_ref(X, folds))  # (1/2) sum l theta, fold S = 1
        hs.append(L.mean())
        errs.append(abs(half_sum - integral))
    assert integral < 0 and errs[-1] < 1e-3 * abs(integral), (integral, errs)
    assert 1.9 < scenes.observed_order(hs, errs) < 2.1, errs
