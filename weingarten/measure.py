"""Discrete measurements on a relaxed net (more in later issues).

``quad_cell_stress``: the membrane stress of each quadrilateral cell of zero-length springs,
sigma = q (a1 a1 + a2 a2)/|a1 x a2| with a1, a2 the cell's mid-line vectors (claim
discrete-zls-cell-product), and its principal-stress product P (N^2/m^2), which equals q^2 for
any deformation.
"""
from __future__ import annotations

import numpy as np


def quad_cell_stress(X, quads, q):
    """(sigma (c, 3, 3) N/m, P (c,) N^2/m^2) for cells quads (c, 4) = (p0, p1, p2, p3) counter-clockwise,
    the edges p0-p1 and p3-p2 along theta1, p0-p3 and p1-p2 along theta2; q scalar or (c,) N/m."""
    X = np.asarray(X, float)
    p0, p1, p2, p3 = (X[quads[:, k]] for k in range(4))
    a1 = 0.5 * ((p1 - p0) + (p2 - p3))
    a2 = 0.5 * ((p3 - p0) + (p2 - p1))
    c = np.cross(a1, a2)
    cn = np.linalg.norm(c, axis=1)
    q = np.broadcast_to(np.asarray(q, float), (len(quads),))
    sig = q[:, None, None] * (a1[:, :, None] * a1[:, None, :] + a2[:, :, None] * a2[:, None, :]) / cn[:, None, None]
    tr = np.trace(sig, axis1=1, axis2=2)
    tr2 = np.einsum("cij,cji->c", sig, sig)
    return sig, 0.5 * (tr * tr - tr2)
