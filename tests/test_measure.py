"""weingarten.measure against exact tensors built from a known frame."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from weingarten.gallery.nets import icosphere, tube
from weingarten.measure import curvature_fit, curvature_ref, principal, quad_cell_stress


@pytest.mark.parametrize("given_normals", [False, True])
def test_principal_values_and_directions_of_tangent_tensors_with_compression(given_normals):
    """sigma = R diag(a, b, 0) R^T with a, b of either sign (a compressive stress is negative):
    principal returns (max(a, b), min(a, b)) and the matching columns of R up to sign, dropping the
    normal R e3 whatever the magnitudes; diag(2, -1, 0) gives (2, -1)."""
    rng = np.random.default_rng(11)
    R = Rotation.random(40, random_state=rng).as_matrix()
    ab = rng.choice([-1.0, 1.0], (40, 2)) * rng.uniform(0.1, 3, (40, 2))  # away from the normal's 0
    ab[0] = [2.0, -1.0]
    ab[1] = [-0.5, -2.0]  # both compressive
    sig = np.einsum("cij,cj,ckj->cik", R[:, :, :2], ab, R[:, :, :2])
    vals, vecs = principal(sig, R[:, :, 2] if given_normals else None)
    hi = np.argmax(ab, axis=1)
    assert np.allclose(vals[:, 0], ab.max(1), atol=1e-12) and np.allclose(
        vals[:, 1], ab.min(1), atol=1e-12
    )
    for c in range(40):
        for k, col in enumerate((hi[c], 1 - hi[c])):
            assert abs(abs(vecs[c, k] @ R[c, :, col]) - 1) < 1e-9
    assert np.allclose(principal(np.diag([2.0, -1.0, 0.0])[None])[0], [[2.0, -1.0]])


@pytest.mark.parametrize("case", ["saddle-irregular", "tube", "sphere-umbilic", "tiny", "strip"])
def test_vectorised_curvature_matches_the_loop(case):
    """measure.curvature (blocks of nodes, padded neighbourhoods, batched normal equations) against
    curvature_ref (the loop with lstsq per node): H, K, kappa to 1e-12 relative; directions up to
    sign where the principal curvatures differ (at an umbilic, a sphere, any direction is
    principal); the same nodes without a fit (fewer than 6 neighbours: the 'tiny' mesh); a strip two
    nodes wide, whose fits are rank-deficient (neighbours on two lines: both take lstsq's
    minimum-norm solution, equal to 1e-9, the rounding amplified by the conditioning).  The uncached
    curvature_fit in blocks of 37 nodes, so that the blocks' seams are crossed."""

    from .nets import irregular_disk

    if case == "saddle-irregular":
        X, T, _ = irregular_disk(8)
        X[:, 2] = X[:, 0] ** 2 - 0.5 * X[:, 1] ** 2 + 0.3 * X[:, 0] * X[:, 1]
    elif case == "tube":
        m = tube(48, 8, 1.0, 1.0, jitter=0.3)
        X, T = m.nodes, m.triangles
    elif case == "sphere-umbilic":
        m = icosphere(3, 2.0)
        X, T = m.nodes, m.triangles
    elif case == "strip":
        X = np.array([[i, j, 0.1 * i * i + 0.05 * j] for i in range(10) for j in range(2)], float)
        T = np.array(
            [
                t
                for i in range(9)
                for t in ([2 * i, 2 * i + 2, 2 * i + 3], [2 * i, 2 * i + 3, 2 * i + 1])
            ]
        )
    else:
        X, T = (
            np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0.2]]),
            np.array([[0, 1, 2], [1, 3, 2]]),
        )
    a, b = curvature_fit(X, T, block=37), curvature_ref(X, T)
    assert np.array_equal(a["ok"], b["ok"])
    ok = b["ok"]
    if case == "tiny":
        assert not ok.any() and np.all(np.isnan(a["H"]))
        return
    tol = {"sphere-umbilic": 1e-7, "strip": 1e-9}.get(
        case, 1e-12
    )  # umbilic: kappa = H +- sqrt(H^2 - K), sqrt of
    assert ok.any()  # round-off; strip: rank-deficient fits
    for k in ("H", "K", "k1", "k2"):
        assert np.abs(a[k][ok] - b[k][ok]).max() <= tol * max(np.abs(b[k][ok]).max(), 1.0), k
    if case not in ("sphere-umbilic", "strip"):
        for k in ("d1", "d2"):
            assert np.abs(np.abs(np.einsum("ij,ij->i", a[k][ok], b[k][ok])) - 1).max() < 1e-9, k


def test_quad_cell_stress_of_a_trapezoid_uses_the_mean_of_its_opposite_sides():
    """Corners (0,0), (2,0), (1.5,1), (0.5,1): a1 = ((p1 - p0) + (p2 - p3)) / 2 = (1.5, 0, 0),
    a2 = ((p3 - p0) + (p2 - p1)) / 2 = (0, 1, 0), |a1 x a2| = 1.5, so sigma = q (a1 a1 + a2 a2) /
    1.5 = q diag(1.5, 2/3, 0), and P = q^2 (P = k^2 for zero-length springs)."""

    X = np.array([[0, 0, 0], [2, 0, 0], [1.5, 1, 0], [0.5, 1, 0]], float)
    sigma, P = quad_cell_stress(X, np.array([[0, 1, 2, 3]]), 3.0)
    assert np.allclose(sigma[0], 3.0 * np.diag([1.5, 2 / 3, 0.0]), rtol=1e-14, atol=1e-15)
    assert np.isclose(P[0], 9.0, rtol=1e-14)
