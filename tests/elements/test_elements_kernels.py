"""Every numba kernel against its slow numpy reference, on ordinary and degenerate inputs."""

import numpy as np
import pytest

from weingarten import closed_forms as cf
from weingarten.elements import films as kt
from weingarten.elements import springs as ks


def rel_err(a, b):
    return np.abs(a - b).max() / max(np.abs(b).max(), 1e-300)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_spring_forces_match_reference(seed):
    rng = np.random.default_rng(seed)
    n, m = 50, 200
    x = rng.normal(size=(n, 3))
    s = rng.integers(0, n, size=(m, 2))
    s = s[s[:, 0] != s[:, 1]]
    q = 10.0 ** rng.uniform(-3, 3, len(s))
    f = np.zeros(3 * n)
    ks.spring_forces(x.ravel(), s[:, 0].copy(), s[:, 1].copy(), q, f)
    assert rel_err(f.reshape(-1, 3), ks.spring_forces_ref(x, s, q)) < 1e-14


def test_spring_forces_degenerate_coincident_nodes():
    x = np.array([[1.0, 2, 3], [1.0, 2, 3]])
    f = np.zeros(6)
    ks.spring_forces(x.ravel(), np.array([0]), np.array([1]), np.array([5.0]), f)
    assert np.all(f == 0) and np.all(ks.spring_forces_ref(x, np.array([[0, 1]]), [5.0]) == 0)
    assert ks.spring_max_force(x.ravel(), np.array([0]), np.array([1]), np.array([5.0])) == 0.0


def _tris(rng, n=40, needle=False):
    x = rng.normal(size=(3 * n, 3))
    if needle:  # aspect ratios up to 1e6: the third vertex almost on the first side
        x[2::3] = 0.5 * (x[0::3] + x[1::3]) + 1e-6 * rng.normal(size=(n, 3))
    tri = np.arange(3 * n).reshape(n, 3)
    return x, tri


@pytest.mark.parametrize("needle", [False, True])
def test_triangle_kernels_match_reference(needle):
    rng = np.random.default_rng(3)
    x, tri = _tris(rng, needle=needle)
    t = len(tri)
    T, w, p = rng.normal(size=t), rng.uniform(0, 2, t), rng.normal(size=t)
    f = np.zeros(x.size)
    ti, tj, tk = (tri[:, c].copy() for c in range(3))
    kt.triangle_stress_forces(x.ravel(), ti, tj, tk, T, f)
    kt.weight_forces(x.ravel(), ti, tj, tk, w, f)
    kt.pressure_forces(x.ravel(), ti, tj, tk, p, f)
    ref = kt.triangle_forces_ref(x, tri, T, w, p)
    assert rel_err(f.reshape(-1, 3), ref) < (1e-13 if not needle else 1e-8)


def test_isotropic_stress_force_is_half_opposite_side():
    # the paper's statement: magnitude T |opposite side| / 2, perpendicular to it, in the plane
    x = np.array([[0.0, 0, 0], [3.0, 0, 0], [1.0, 2.0, 0]])
    f = np.zeros(9)
    kt.triangle_stress_forces(
        x.ravel(), np.array([0]), np.array([1]), np.array([2]), np.array([2.0]), f
    )
    f = f.reshape(3, 3)
    for i, (j, k) in enumerate(((1, 2), (2, 0), (0, 1))):
        e = x[k] - x[j]
        assert np.isclose(np.linalg.norm(f[i]), 2.0 * np.linalg.norm(e) / 2, rtol=1e-14)
        assert abs(f[i] @ e) < 1e-14 and f[i, 2] == 0
    assert np.abs(f.sum(axis=0)).max() < 1e-14
    assert np.abs(np.cross(x, f).sum(axis=0)).max() < 1e-13


def test_rigid_motion_gives_no_force_change():
    rng = np.random.default_rng(5)
    x, tri = _tris(rng, 10)
    th = 0.7
    Rz = np.array([[np.cos(th), -np.sin(th), 0], [np.sin(th), np.cos(th), 0], [0, 0, 1]])
    T = rng.normal(size=len(tri))
    f1 = kt.triangle_forces_ref(x, tri, T)
    f2 = kt.triangle_forces_ref(x @ Rz.T + [1, 2, 3], tri, T)
    assert rel_err(f2, f1 @ Rz.T) < 1e-13


def test_own_weight_stress_law_matches_closed_form():
    rng = np.random.default_rng(6)
    x, tri = _tris(rng, 20)
    T = np.zeros(len(tri))
    kt.own_weight_stress(x.ravel(), *(tri[:, c].copy() for c in range(3)), 1.5, 0.3, -0.2, T)
    zc = x[tri, 2].mean(axis=1)
    assert np.allclose(T, [cf.soap_T(z, 1.5, 0.3, -0.2) for z in zc], rtol=0, atol=1e-15)


def test_generated_triangle_gradient_against_finite_differences():
    rng = np.random.default_rng(7)
    p = rng.normal(size=9)
    area = lambda v: 0.5 * np.linalg.norm(np.cross(v[3:6] - v[0:3], v[6:9] - v[0:3]))  # noqa: E731
    g = np.array(cf.triangle_area_gradient(*p))
    h = 1e-6
    fd = np.array(
        [(area(p + h * np.eye(9)[c]) - area(p - h * np.eye(9)[c])) / (2 * h) for c in range(3)]
    )
    assert np.abs(g - fd).max() < 1e-9
