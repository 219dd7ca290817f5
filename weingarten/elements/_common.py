"""Small numba helpers shared by the kernels.

The kernels work on flat arrays: positions and forces of n nodes are ``(3n,)`` float64 arrays and a
node i is addressed by its offset ``i3 = 3 i``.
"""

from __future__ import annotations

import numpy as np

from weingarten._numba import jit


@jit
def add_axial(f, i3, j3, t, dx, dy, dz):
    """Add t (dx, dy, dz) to node i and subtract it from node j (an equal and opposite axial pair).

    Parameters
    ----------
    f : numpy.ndarray, shape (3n,)
        Flat nodal forces (N), updated in place.
    i3 : int
        Offset 3 i of node i in the flat arrays.
    j3 : int
        Offset 3 j of node j in the flat arrays.
    t : float
        Scale of the pair: the member's tension over its length (N/m) when (dx, dy, dz) is
        the vector x_j - x_i (m).
    dx, dy, dz : float
        Components of the member's vector (m).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements._common import add_axial
    >>> f = np.zeros(6)
    >>> add_axial(f, 0, 3, 2.0, 1.0, 0.0, 0.5)
    >>> f.tolist()
    [2.0, 0.0, 1.0, -2.0, 0.0, -1.0]
    """
    f[i3] += t * dx
    f[i3 + 1] += t * dy
    f[i3 + 2] += t * dz
    f[j3] -= t * dx
    f[j3 + 1] -= t * dy
    f[j3 + 2] -= t * dz


@jit
def edge_lengths(x, i3, j3, k3):
    """Return the side lengths' sums and the longest side of the triangle i, j, k.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    i3, j3, k3 : int
        Offsets 3 i, 3 j, 3 k of the triangle's nodes in x.

    Returns
    -------
    l2 : float
        Sum of the squared side lengths (m^2).
    ls : float
        Sum of the side lengths (m).
    lmax : float
        The longest side (m).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements._common import edge_lengths
    >>> x = np.array([0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 4.0, 0.0])
    >>> [round(float(v), 6) for v in edge_lengths(x, 0, 3, 6)]
    [50.0, 12.0, 5.0]
    """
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
    """Return two unit vectors orthogonal to the unit direction d and to each other.

    The first is d x a normalised, with a the coordinate axis along which d has its smallest
    component; the second is d x n1.

    Parameters
    ----------
    dx, dy, dz : float
        Components of the unit direction d.

    Returns
    -------
    n1x, n1y, n1z : float
        The first unit normal.
    n2x, n2y, n2z : float
        The second unit normal (of unit length when d is a unit vector).

    Examples
    --------
    >>> from weingarten.elements._common import line_normals
    >>> [float(v) for v in line_normals(0.0, 0.0, 1.0)]
    [0.0, 1.0, 0.0, -1.0, 0.0, 0.0]
    """
    ax, ay, az = (
        (1.0, 0.0, 0.0)
        if abs(dx) <= min(abs(dy), abs(dz))
        else ((0.0, 1.0, 0.0) if abs(dy) <= abs(dz) else (0.0, 0.0, 1.0))
    )
    n1x, n1y, n1z = dy * az - dz * ay, dz * ax - dx * az, dx * ay - dy * ax
    s = np.sqrt(n1x * n1x + n1y * n1y + n1z * n1z)
    n1x, n1y, n1z = n1x / s, n1y / s, n1z / s
    return n1x, n1y, n1z, dy * n1z - dz * n1y, dz * n1x - dx * n1z, dx * n1y - dy * n1x
