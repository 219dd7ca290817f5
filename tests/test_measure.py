"""weingarten.measure against exact tensors built from a known frame."""
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from weingarten.measure import principal


@pytest.mark.parametrize("given_normals", [False, True])
def test_principal_values_and_directions_of_tangent_tensors_with_compression(given_normals):
    """sigma = R diag(a, b, 0) R^T with a, b of either sign (a compressive stress is negative): principal returns
    (max(a, b), min(a, b)) and the matching columns of R up to sign, dropping the normal R e3 whatever the
    magnitudes; diag(2, -1, 0) gives (2, -1)."""
    rng = np.random.default_rng(11)
    R = Rotation.random(40, random_state=rng).as_matrix()
    ab = rng.choice([-1.0, 1.0], (40, 2)) * rng.uniform(0.1, 3, (40, 2))   # away from the normal's 0
    ab[0] = [2.0, -1.0]
    ab[1] = [-0.5, -2.0]                        # both compressive
    sig = np.einsum("cij,cj,ckj->cik", R[:, :, :2], ab, R[:, :, :2])
    vals, vecs = principal(sig, R[:, :, 2] if given_normals else None)
    hi = np.argmax(ab, axis=1)
    assert np.allclose(vals[:, 0], ab.max(1), atol=1e-12) and np.allclose(vals[:, 1], ab.min(1), atol=1e-12)
    for c in range(40):
        for k, col in enumerate((hi[c], 1 - hi[c])):
            assert abs(abs(vecs[c, k] @ R[c, :, col]) - 1) < 1e-9
    assert np.allclose(principal(np.diag([2.0, -1.0, 0.0])[None])[0], [[2.0, -1.0]])
