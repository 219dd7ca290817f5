"""Small numba helpers shared by the kernels."""

from __future__ import annotations

import numpy as np

from weingarten._numba import jit


@jit
def add_axial(f, i3, j3, t, dx, dy, dz):
    """Add t (dx, dy, dz) to node i and subtract it from node j (an equal and opposite axial pair)."""
    f[i3] += t * dx
    f[i3 + 1] += t * dy
    f[i3 + 2] += t * dz
    f[j3] -= t * dx
    f[j3 + 1] -= t * dy
    f[j3 + 2] -= t * dz


@jit
def edge_lengths(x, i3, j3, k3):
    """(sum of squared side lengths, sum of side lengths, longest side) of the triangle i, j, k."""
    l2 = 0.0
    ls = 0.0
    lmax = 0.0
    for a3, b3 in ((i3, j3), (j3, k3), (k3, i3)):
        s = 0.0
        for c in range(3):
            d = x[b3 + c] - x[a3 + c]
            s += d * d
        ll = np.sqrt(s)
        l2 += s
        ls += ll
        if ll > lmax:
            lmax = ll
    return l2, ls, lmax


@jit
def line_normals(dx, dy, dz):
    """Two unit vectors orthogonal to the unit direction d (and to each other)."""
    ax, ay, az = (
        (1.0, 0.0, 0.0)
        if abs(dx) <= min(abs(dy), abs(dz))
        else ((0.0, 1.0, 0.0) if abs(dy) <= abs(dz) else (0.0, 0.0, 1.0))
    )
    n1x, n1y, n1z = dy * az - dz * ay, dz * ax - dx * az, dx * ay - dy * ax
    s = np.sqrt(n1x * n1x + n1y * n1y + n1z * n1z)
    n1x, n1y, n1z = n1x / s, n1y / s, n1z / s
    return n1x, n1y, n1z, dy * n1z - dz * n1y, dz * n1x - dx * n1z, dx * n1y - dy * n1x
