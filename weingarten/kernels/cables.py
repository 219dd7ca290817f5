"""Constant-tension cables (the edge cables of Figure 13): each segment i-j carries a tension T_c (N)
whatever its length, so nodes slide freely along the cable: force on i is T_c (x_j - x_i)/L."""
from __future__ import annotations

import numpy as np

from .._numba import jit
from ._common import add_axial


@jit
def cable_forces(x, ci, cj, Tc, f):
    for e in range(ci.shape[0]):
        i3, j3 = 3 * ci[e], 3 * cj[e]
        dx, dy, dz = x[j3] - x[i3], x[j3 + 1] - x[i3 + 1], x[j3 + 2] - x[i3 + 2]
        add_axial(f, i3, j3, Tc[e] / np.sqrt(dx * dx + dy * dy + dz * dz), dx, dy, dz)


@jit
def cable_stiffness(x, ci, cj, Tc, kd):
    """Geometric stiffness T/L of a constant-tension segment: row sum 2|T|/L at each end."""
    for e in range(ci.shape[0]):
        i3, j3 = 3 * ci[e], 3 * cj[e]
        L = np.sqrt((x[j3] - x[i3]) ** 2 + (x[j3 + 1] - x[i3 + 1]) ** 2 + (x[j3 + 2] - x[i3 + 2]) ** 2)
        kk = 2.0 * abs(Tc[e]) / L
        kd[ci[e]] += kk
        kd[cj[e]] += kk


@jit
def cable_max_force(Tc):
    out = 0.0
    for e in range(Tc.shape[0]):
        if abs(Tc[e]) > out:
            out = abs(Tc[e])
    return out


def cable_forces_ref(X, cables, Tc):
    X = np.asarray(X, float)
    d = X[cables[:, 1]] - X[cables[:, 0]]
    t = (np.asarray(Tc, float) / np.linalg.norm(d, axis=1))[:, None] * d
    f = np.zeros_like(X)
    np.add.at(f, cables[:, 0], t)
    np.add.at(f, cables[:, 1], -t)
    return f
