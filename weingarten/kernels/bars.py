"""Length constraints (bars): a bar i-j of prescribed length L0 carries the tension t + kb (L - L0),
where t is a Lagrange multiplier (augmented Lagrangian, Uzawa): whenever the relaxation has converged
for the current t but some length is off by more than the tolerance, t <- t + kb (L - L0) and the
relaxation continues -- 'if a cable of an equal mesh net is too long we increase the tension'.
At that (equilibrium) moment kb is also raised to 10 |t|/L0 if smaller, so that the outer iteration
contracts by about a factor 10 whatever the tension.  At convergence the lengths equal L0 (to the
tolerance) and t + kb (L - L0) is the bar force (N)."""
from __future__ import annotations

import numpy as np

from .._numba import jit
from ._common import add_axial


@jit
def _len(x, i3, j3):
    dx, dy, dz = x[j3] - x[i3], x[j3 + 1] - x[i3 + 1], x[j3 + 2] - x[i3 + 2]
    return dx, dy, dz, np.sqrt(dx * dx + dy * dy + dz * dz)


@jit
def bar_forces(x, bi, bj, L0, kb, tb, f):
    for e in range(bi.shape[0]):
        i3, j3 = 3 * bi[e], 3 * bj[e]
        dx, dy, dz, L = _len(x, i3, j3)
        add_axial(f, i3, j3, (tb[e] + kb[e] * (L - L0[e])) / L, dx, dy, dz)


@jit
def bar_stiffness(x, bi, bj, L0, kb, tb, kd):
    for e in range(bi.shape[0]):
        dx, dy, dz, L = _len(x, 3 * bi[e], 3 * bj[e])
        kk = 2.0 * (kb[e] + abs(tb[e] + kb[e] * (L - L0[e])) / L)
        kd[bi[e]] += kk
        kd[bj[e]] += kk


@jit
def bar_max_force(x, bi, bj, L0, kb, tb):
    out = 0.0
    for e in range(bi.shape[0]):
        L = _len(x, 3 * bi[e], 3 * bj[e])[3]
        v = abs(tb[e] + kb[e] * (L - L0[e]))
        if v > out:
            out = v
    return out


@jit
def bar_update(x, bi, bj, L0, kb, tb):
    """The multiplier step t <- t + kb (L - L0) at an equilibrium of the inner relaxation; then
    kb >= 10 |t| / L0, so that the penalty keeps pace with the bar's geometric stiffness."""
    for e in range(bi.shape[0]):
        L = _len(x, 3 * bi[e], 3 * bj[e])[3]
        tb[e] += kb[e] * (L - L0[e])
        k_min = 10.0 * abs(tb[e]) / L0[e]
        if kb[e] < k_min:
            kb[e] = k_min


@jit
def bar_error(x, bi, bj, L0):
    """max |L - L0| / L0."""
    out = 0.0
    for e in range(bi.shape[0]):
        L = _len(x, 3 * bi[e], 3 * bj[e])[3]
        v = abs(L - L0[e]) / L0[e]
        if v > out:
            out = v
    return out


def bar_forces_ref(X, bars, L0, kb, tb):
    """numpy reference: (n, 3) forces of bars with tension tb + kb (L - L0)."""
    X = np.asarray(X, float)
    d = X[bars[:, 1]] - X[bars[:, 0]]
    L = np.linalg.norm(d, axis=1)
    t = ((np.asarray(tb) + np.asarray(kb) * (L - np.asarray(L0))) / L)[:, None] * d
    f = np.zeros_like(X)
    np.add.at(f, bars[:, 0], t)
    np.add.at(f, bars[:, 1], -t)
    return f
