"""Soap-film triangles: isotropic stress T (N/m, tension +), own weight w and pressure p (N/m^2).

The force on node i from the isotropic stress is -T grad_i(area) = -T c x (x_k - x_j)/(2|c|),
the generated closed form ``triangle_area_gradient`` (claim discrete-triangle-force): T times
half the opposite side, perpendicular to it in the triangle's plane.  Weight w A/3 acts on each
node in -z; a pressure p along c = (x_j - x_i) x (x_k - x_i) gives p c/6 per node, the exact
gradient of p times the enclosed volume on a closed surface (claim discrete-pressure-lumping).
"""
from __future__ import annotations

import numpy as np

from .._generated.closed_forms import triangle_area_gradient
from .._numba import jit
from ._common import edge_lengths


@jit
def _tri(x, ti, tj, tk, e):
    i3, j3, k3 = 3 * ti[e], 3 * tj[e], 3 * tk[e]
    return (x[i3], x[i3 + 1], x[i3 + 2], x[j3], x[j3 + 1], x[j3 + 2], x[k3], x[k3 + 1], x[k3 + 2])


@jit
def own_weight_stress(x, ti, tj, tk, T0, w, z0, T):
    """T(z) = T0 + w (z - z0) at each triangle's centroid (soap film under own weight)."""
    for e in range(ti.shape[0]):
        zc = (x[3 * ti[e] + 2] + x[3 * tj[e] + 2] + x[3 * tk[e] + 2]) / 3.0
        T[e] = T0 + w * (zc - z0)


@jit
def hydrostatic_pressure(x, ti, tj, tk, p0, gamma, z0, p):
    """p(z) = p0 + gamma (z - z0) at each triangle's centroid (a fill of unit weight gamma, N/m^3)."""
    for e in range(ti.shape[0]):
        zc = (x[3 * ti[e] + 2] + x[3 * tj[e] + 2] + x[3 * tk[e] + 2]) / 3.0
        p[e] = p0 + gamma * (zc - z0)


@jit
def hydrostatic_stiffness(x, ti, tj, tk, gamma, kd):
    """Stiffness of the law's dependence on height: d(p c/6)/dz_j = gamma c/18 for the three nodes j,
    a row sum |gamma| A/3 at each node."""
    for e in range(ti.shape[0]):
        A = _cross_area(x, ti, tj, tk, e)[3]
        kk = abs(gamma) * A / 3.0
        kd[ti[e]] += kk
        kd[tj[e]] += kk
        kd[tk[e]] += kk


@jit
def triangle_stress_forces(x, ti, tj, tk, T, f):
    """Accumulate -T grad(area) on the three nodes of every triangle."""
    for e in range(ti.shape[0]):
        xi, yi, zi, xj, yj, zj, xk, yk, zk = _tri(x, ti, tj, tk, e)
        Te = T[e]
        gi = triangle_area_gradient(xi, yi, zi, xj, yj, zj, xk, yk, zk)
        gj = triangle_area_gradient(xj, yj, zj, xk, yk, zk, xi, yi, zi)
        gk = triangle_area_gradient(xk, yk, zk, xi, yi, zi, xj, yj, zj)
        i3, j3, k3 = 3 * ti[e], 3 * tj[e], 3 * tk[e]
        for c in range(3):
            f[i3 + c] -= Te * gi[c]
            f[j3 + c] -= Te * gj[c]
            f[k3 + c] -= Te * gk[c]


@jit
def _cross_area(x, ti, tj, tk, e):
    i3, j3, k3 = 3 * ti[e], 3 * tj[e], 3 * tk[e]
    ux, uy, uz = x[j3] - x[i3], x[j3 + 1] - x[i3 + 1], x[j3 + 2] - x[i3 + 2]
    vx, vy, vz = x[k3] - x[i3], x[k3 + 1] - x[i3 + 1], x[k3 + 2] - x[i3 + 2]
    cx, cy, cz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
    return cx, cy, cz, 0.5 * np.sqrt(cx * cx + cy * cy + cz * cz)


@jit
def weight_forces(x, ti, tj, tk, w, f):
    """Own weight w (N/m^2) lumped as w A/3 downwards (-z) on each node."""
    for e in range(ti.shape[0]):
        cx, cy, cz, A = _cross_area(x, ti, tj, tk, e)
        fz = w[e] * A / 3.0
        f[3 * ti[e] + 2] -= fz
        f[3 * tj[e] + 2] -= fz
        f[3 * tk[e] + 2] -= fz


@jit
def pressure_forces(x, ti, tj, tk, p, f):
    """Pressure p (N/m^2) along c = (x_j - x_i) x (x_k - x_i): p c/6 = p A n/3 on each node."""
    for e in range(ti.shape[0]):
        cx, cy, cz, A = _cross_area(x, ti, tj, tk, e)
        s = p[e] / 6.0
        for n3 in (3 * ti[e], 3 * tj[e], 3 * tk[e]):
            f[n3] += s * cx
            f[n3 + 1] += s * cy
            f[n3 + 2] += s * cz


@jit
def triangle_stiffness(x, ti, tj, tk, T, w, p, kd):
    """Per-node stiffness bound: |T| (l0^2 + l1^2 + l2^2)/(4A) + |p| (l0 + l1 + l2)/3 + |w| lmax/2.

    The first term is the geometric stiffness of the isotropic stress (sqrt(3)|T| on an equilateral
    triangle, growing as the triangle flattens), the second that of a follower pressure, the third that
    of the own-weight stress law dT/dz = w."""
    for e in range(ti.shape[0]):
        cx, cy, cz, A = _cross_area(x, ti, tj, tk, e)
        l2, ls, lmax = edge_lengths(x, 3 * ti[e], 3 * tj[e], 3 * tk[e])
        kk = abs(T[e]) * l2 / (4.0 * A) + abs(p[e]) * ls / 3.0 + abs(w[e]) * lmax / 2.0
        kd[ti[e]] += kk
        kd[tj[e]] += kk
        kd[tk[e]] += kk


@jit
def triangle_max_force(x, ti, tj, tk, T, w, p):
    """Largest nodal force of any triangle: |T| lmax/2, w A/3 or |p| A/3 (N)."""
    out = 0.0
    for e in range(ti.shape[0]):
        cx, cy, cz, A = _cross_area(x, ti, tj, tk, e)
        lmax = edge_lengths(x, 3 * ti[e], 3 * tj[e], 3 * tk[e])[2]
        v = max(abs(T[e]) * lmax / 2.0, abs(w[e]) * A / 3.0, abs(p[e]) * A / 3.0)
        if v > out:
            out = v
    return out


# ---------------------------------------------------------------------- numpy references
def triangle_forces_ref(x, tri, T=0.0, w=0.0, p=0.0):
    """numpy reference of stress, weight and pressure forces: (n, 3) for x of shape (n, 3)."""
    x = np.asarray(x, float).reshape(-1, 3)
    t = len(tri)
    T, w, p = (np.broadcast_to(np.asarray(v, float), (t,)) for v in (T, w, p))
    f = np.zeros_like(x)
    xi, xj, xk = x[tri[:, 0]], x[tri[:, 1]], x[tri[:, 2]]
    c = np.cross(xj - xi, xk - xi)
    cn = np.linalg.norm(c, axis=1)
    for node, (a, b) in zip(range(3), ((xj, xk), (xk, xi), (xi, xj))):
        grad = np.cross(c, b - a) / (2 * cn[:, None])          # grad of area wrt this vertex
        np.add.at(f, tri[:, node], -T[:, None] * grad)
        np.add.at(f, tri[:, node], np.stack([0 * w, 0 * w, -w * cn / 6], axis=1))
        np.add.at(f, tri[:, node], p[:, None] * c / 6)
    return f
