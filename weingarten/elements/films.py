"""Soap-film triangles ("Numerical strategy"): constant-strain triangles with an isotropic stress.

The stress T (N/m, tension +) is constant or follows the own-weight law T(z); own weight w and
pressure p (N/m^2) are constant or follow the hydrostatic law p(z)
(:mod:`weingarten.elements.laws`).

The force on node i from the isotropic stress is -T grad_i(area) = -T c x (x_k - x_j)/(2|c|), the
generated closed form ``triangle_area_gradient`` (claim discrete-triangle-force): T times half the
opposite side, perpendicular to it in the triangle's plane.  Weight w A/3 acts on each node in -z; a
pressure p along c = (x_j - x_i) x (x_k - x_i) gives p c/6 per node, the exact gradient of p times
the enclosed volume on a closed surface (claim discrete-pressure-lumping).

The kernels take the triangles as three flat index arrays ti, tj, tk (t,) and the positions x
(3n,) flat.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sps

from weingarten._generated.closed_forms import soap_T, triangle_area_gradient
from weingarten._numba import jit
from weingarten.elements._common import edge_lengths
from weingarten.elements.base import (
    ForceGroup,
    Snippets,
    degenerate_triangles,
    element_columns,
    fd_jacobian,
    first_bad,
)
from weingarten.elements.laws import PressureLaw, StressLaw, hydrostatic_p
from weingarten.topology import inconsistent_pair, unique_edges


@jit
def _tri(x, ti, tj, tk, e):
    i3, j3, k3 = 3 * ti[e], 3 * tj[e], 3 * tk[e]
    return (x[i3], x[i3 + 1], x[i3 + 2], x[j3], x[j3 + 1], x[j3 + 2], x[k3], x[k3 + 1], x[k3 + 2])


@jit
def _centroid_z(x, ti, tj, tk, e):
    return (x[3 * ti[e] + 2] + x[3 * tj[e] + 2] + x[3 * tk[e] + 2]) / 3.0


@jit
def own_weight_stress(x, ti, tj, tk, T0, w, z0, T):
    """Write T(z) = T0 + w (z - z0) at each triangle's centroid into T.

    The stress of a soap film under its own weight (closed form ``soap_T``).

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    ti, tj, tk : numpy.ndarray of int64, shape (t,)
        The triangles' nodes.
    T0 : float
        The stress at z0 (N/m).
    w : float
        The film's weight per unit area (N/m^2).
    z0 : float
        The reference height (m).
    T : numpy.ndarray, shape (t,)
        The stresses (N/m), written in place.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.films import own_weight_stress
    >>> x = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.3])
    >>> T = np.zeros(1)
    >>> own_weight_stress(x, np.array([0]), np.array([1]), np.array([2]), 1.0, 2.0, 0.0, T)
    >>> np.round(T, 6).tolist()
    [1.2]
    """
    for e in range(ti.shape[0]):
        T[e] = soap_T(_centroid_z(x, ti, tj, tk, e), T0, w, z0)


@jit
def hydrostatic_pressure(x, ti, tj, tk, p0, gamma, z0, p):
    """Write p(z) = p0 + gamma (z - z0) at each triangle's centroid into p.

    The pressure of a fill of unit weight gamma (N/m^3).

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    ti, tj, tk : numpy.ndarray of int64, shape (t,)
        The triangles' nodes.
    p0 : float
        The pressure at z0 (N/m^2).
    gamma : float
        The fill's unit weight (N/m^3).
    z0 : float
        The reference height (m).
    p : numpy.ndarray, shape (t,)
        The pressures (N/m^2), written in place.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.films import hydrostatic_pressure
    >>> x = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.3])
    >>> p = np.zeros(1)
    >>> hydrostatic_pressure(x, np.array([0]), np.array([1]), np.array([2]), 1.0, 10.0, 0.0, p)
    >>> np.round(p, 6).tolist()
    [2.0]
    """
    for e in range(ti.shape[0]):
        p[e] = hydrostatic_p(_centroid_z(x, ti, tj, tk, e), p0, gamma, z0)


@jit
def _cross_area(x, ti, tj, tk, e):
    i3, j3, k3 = 3 * ti[e], 3 * tj[e], 3 * tk[e]
    ux, uy, uz = x[j3] - x[i3], x[j3 + 1] - x[i3 + 1], x[j3 + 2] - x[i3 + 2]
    vx, vy, vz = x[k3] - x[i3], x[k3 + 1] - x[i3 + 1], x[k3 + 2] - x[i3 + 2]
    cx, cy, cz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
    return cx, cy, cz, 0.5 * np.sqrt(cx * cx + cy * cy + cz * cz)


@jit
def hydrostatic_stiffness(x, ti, tj, tk, gamma, kd):
    """Add the stiffness of the hydrostatic law's dependence on height into kd.

    d(p c/6)/dz_j = gamma c/18 for the three nodes j, a row sum |gamma| A/3 at each node.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    ti, tj, tk : numpy.ndarray of int64, shape (t,)
        The triangles' nodes.
    gamma : float
        The fill's unit weight (N/m^3).
    kd : numpy.ndarray, shape (n,)
        Per-node stiffness bound (N/m), added to in place.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0])
    >>> ti, tj, tk = np.array([0]), np.array([1]), np.array([2])
    >>> from weingarten.elements.films import hydrostatic_stiffness
    >>> kd = np.zeros(3)
    >>> hydrostatic_stiffness(x, ti, tj, tk, 6.0, kd)
    >>> np.round(kd, 6).tolist()
    [1.0, 1.0, 1.0]
    """
    for e in range(ti.shape[0]):
        A = _cross_area(x, ti, tj, tk, e)[3]
        kk = abs(gamma) * A / 3.0
        kd[ti[e]] += kk
        kd[tj[e]] += kk
        kd[tk[e]] += kk


@jit
def triangle_stress_forces(x, ti, tj, tk, T, f):
    """Accumulate -T grad(area) on the three nodes of every triangle into f.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    ti, tj, tk : numpy.ndarray of int64, shape (t,)
        The triangles' nodes.
    T : numpy.ndarray, shape (t,)
        Isotropic stresses (N/m).
    f : numpy.ndarray, shape (3n,)
        Flat nodal forces (N), added to in place.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0])
    >>> ti, tj, tk = np.array([0]), np.array([1]), np.array([2])
    >>> from weingarten.elements.films import triangle_stress_forces
    >>> f = np.zeros(9)
    >>> triangle_stress_forces(x, ti, tj, tk, np.array([1.0]), f)
    >>> (np.round(f, 6) + 0.0).reshape(3, 3).tolist()
    [[0.5, 0.5, 0.0], [-0.5, 0.0, 0.0], [0.0, -0.5, 0.0]]
    """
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
def weight_forces(x, ti, tj, tk, w, f):
    """Accumulate the own weight w (N/m^2), lumped as w A/3 downwards (-z) on each node, into f.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    ti, tj, tk : numpy.ndarray of int64, shape (t,)
        The triangles' nodes.
    w : numpy.ndarray, shape (t,)
        Weights per unit area (N/m^2).
    f : numpy.ndarray, shape (3n,)
        Flat nodal forces (N), added to in place.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0])
    >>> ti, tj, tk = np.array([0]), np.array([1]), np.array([2])
    >>> from weingarten.elements.films import weight_forces
    >>> f = np.zeros(9)
    >>> weight_forces(x, ti, tj, tk, np.array([3.0]), f)
    >>> np.round(f[2::3], 6).tolist()
    [-0.5, -0.5, -0.5]
    """
    for e in range(ti.shape[0]):
        cx, cy, cz, A = _cross_area(x, ti, tj, tk, e)
        fz = w[e] * A / 3.0
        f[3 * ti[e] + 2] -= fz
        f[3 * tj[e] + 2] -= fz
        f[3 * tk[e] + 2] -= fz


@jit
def pressure_forces(x, ti, tj, tk, p, f):
    """Accumulate the pressure forces p c/6 = p A n/3 on each node into f.

    The pressure p (N/m^2) acts along c = (x_j - x_i) x (x_k - x_i).

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    ti, tj, tk : numpy.ndarray of int64, shape (t,)
        The triangles' nodes.
    p : numpy.ndarray, shape (t,)
        Pressures (N/m^2).
    f : numpy.ndarray, shape (3n,)
        Flat nodal forces (N), added to in place.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0])
    >>> ti, tj, tk = np.array([0]), np.array([1]), np.array([2])
    >>> from weingarten.elements.films import pressure_forces
    >>> f = np.zeros(9)
    >>> pressure_forces(x, ti, tj, tk, np.array([6.0]), f)
    >>> np.round(f[2::3], 6).tolist()
    [1.0, 1.0, 1.0]
    """
    for e in range(ti.shape[0]):
        cx, cy, cz, A = _cross_area(x, ti, tj, tk, e)
        s = p[e] / 6.0
        for n3 in (3 * ti[e], 3 * tj[e], 3 * tk[e]):
            f[n3] += s * cx
            f[n3 + 1] += s * cy
            f[n3 + 2] += s * cz


@jit
def triangle_stiffness(x, ti, tj, tk, T, w, p, kd):
    """Add the per-node stiffness bound of each triangle into kd.

    The bound is |T| (l0^2 + l1^2 + l2^2)/(4A) + |p| (l0 + l1 + l2)/3 + |w| lmax/2.  The first term
    is the geometric stiffness of the isotropic stress (sqrt(3)|T| on an equilateral triangle,
    growing as the triangle flattens), the second that of a follower pressure, the third that of the
    own-weight stress law dT/dz = w.  It bounds the largest eigenvalue of the triangle's exact
    Jacobian (measured sup 1.001 of it, on needles: tests/elements/test_base.py), half the
    leapfrog limit of 2; it is not a Gershgorin row sum, which it exceeds 1.5 times on an
    equilateral triangle.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    ti, tj, tk : numpy.ndarray of int64, shape (t,)
        The triangles' nodes.
    T : numpy.ndarray, shape (t,)
        Isotropic stresses (N/m).
    w : numpy.ndarray, shape (t,)
        Weights per unit area (N/m^2).
    p : numpy.ndarray, shape (t,)
        Pressures (N/m^2).
    kd : numpy.ndarray, shape (n,)
        Per-node stiffness bound (N/m), added to in place.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0])
    >>> ti, tj, tk = np.array([0]), np.array([1]), np.array([2])
    >>> from weingarten.elements.films import triangle_stiffness
    >>> kd = np.zeros(3)
    >>> one, zero = np.array([1.0]), np.array([0.0])
    >>> triangle_stiffness(x, ti, tj, tk, one, zero, zero, kd)
    >>> np.round(kd, 6).tolist()
    [2.0, 2.0, 2.0]
    """
    for e in range(ti.shape[0]):
        cx, cy, cz, A = _cross_area(x, ti, tj, tk, e)
        l2, ls, lmax = edge_lengths(x, 3 * ti[e], 3 * tj[e], 3 * tk[e])
        kk = abs(T[e]) * l2 / (4.0 * A) + abs(p[e]) * ls / 3.0 + abs(w[e]) * lmax / 2.0
        kd[ti[e]] += kk
        kd[tj[e]] += kk
        kd[tk[e]] += kk


@jit
def triangle_max_force(x, ti, tj, tk, T, w, p):
    """Return the largest nodal force of any triangle: |T| lmax/2, w A/3 or |p| A/3.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    ti, tj, tk : numpy.ndarray of int64, shape (t,)
        The triangles' nodes.
    T : numpy.ndarray, shape (t,)
        Isotropic stresses (N/m).
    w : numpy.ndarray, shape (t,)
        Weights per unit area (N/m^2).
    p : numpy.ndarray, shape (t,)
        Pressures (N/m^2).

    Returns
    -------
    float
        The largest force (N); 0.0 without triangles.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0])
    >>> ti, tj, tk = np.array([0]), np.array([1]), np.array([2])
    >>> from weingarten.elements.films import triangle_max_force
    >>> one, zero = np.array([1.0]), np.array([0.0])
    >>> round(triangle_max_force(x, ti, tj, tk, one, zero, zero), 6)
    0.707107
    """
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
    """Return the stress, weight and pressure forces of film triangles (numpy reference).

    Parameters
    ----------
    x : array_like, shape (n, 3) or (3n,)
        Nodal positions (m).
    tri : numpy.ndarray of int, shape (t, 3)
        The triangles' nodes i, j, k.
    T : float or array_like, shape (t,), default 0.0
        Isotropic stresses (N/m).
    w : float or array_like, shape (t,), default 0.0
        Weights per unit area (N/m^2).
    p : float or array_like, shape (t,), default 0.0
        Pressures (N/m^2) along (x_j - x_i) x (x_k - x_i).

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        The nodal forces (N).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.films import triangle_forces_ref
    >>> x = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    >>> f = triangle_forces_ref(x, np.array([[0, 1, 2]]), T=1.0, p=6.0)
    >>> (np.round(f, 6) + 0.0).tolist()
    [[0.5, 0.5, 1.0], [-0.5, 0.0, 1.0], [0.0, -0.5, 1.0]]
    """
    x = np.asarray(x, float).reshape(-1, 3)
    t = len(tri)
    T, w, p = (np.broadcast_to(np.asarray(v, float), (t,)) for v in (T, w, p))
    f = np.zeros_like(x)
    xi, xj, xk = x[tri[:, 0]], x[tri[:, 1]], x[tri[:, 2]]
    c = np.cross(xj - xi, xk - xi)
    cn = np.linalg.norm(c, axis=1)
    for node, (a, b) in zip(range(3), ((xj, xk), (xk, xi), (xi, xj))):
        grad = np.cross(c, b - a) / (2 * cn[:, None])  # grad of area wrt this vertex
        np.add.at(f, tri[:, node], -T[:, None] * grad)
        np.add.at(f, tri[:, node], np.stack([0 * w, 0 * w, -w * cn / 6], axis=1))
        np.add.at(f, tri[:, node], p[:, None] * c / 6)
    return f


def _skew(v):
    """[v]x (k, 3, 3): [v]x u = v x u."""
    z = np.zeros(len(v))
    return np.stack(
        [
            np.stack([z, -v[:, 2], v[:, 1]], 1),
            np.stack([v[:, 2], z, -v[:, 0]], 1),
            np.stack([-v[:, 1], v[:, 0], z], 1),
        ],
        1,
    )


def triangle_jacobian(X, tri, T, w, p, law_w=0.0, law_gamma=0.0):
    """Return d f / d x of film triangles, exact (claim discrete-triangle-stiffness).

    With c = (x_j - x_i) x (x_k - x_i), e_a the side opposite vertex a in cyclic order
    (e_i = x_k - x_j) and g_a = c x e_a / (2|c|) = grad_a(area):  d c/d x_b = [e_b]x,
    d e_a/d x_b = +I (b after a's successor), -I (b a's successor), and

      stress    -T d g_a/d x_b
                  = -T ( -[e_a]x [e_b]x + [c]x d e_a/d x_b - 2 g_a (c^T [e_b]x)/|c| ) / (2|c|)
      weight    -(w/3) e_z g_b^T
      pressure  (p/6) [e_b]x
      laws      -g_a (law_w/3) e_z^T (T = T0 + w (z_c - z0)) and
                (c/6)(gamma/3) e_z^T (p = p0 + gamma (z_c - z0)),

    each a 3 x 3 block from vertex b to vertex a.

    Parameters
    ----------
    X : array_like, shape (n, 3)
        Nodal positions (m).
    tri : array_like of int, shape (t, 3)
        The triangles' nodes.
    T : float or array_like, shape (t,)
        Isotropic stresses per triangle (N/m).
    w : float or array_like, shape (t,)
        Weights per unit area (N/m^2).
    p : float or array_like, shape (t,)
        Pressures (N/m^2).
    law_w : float, default 0.0
        The own-weight stress law's slope w (N/m^2); 0: constant stress.
    law_gamma : float, default 0.0
        The hydrostatic law's slope gamma (N/m^3); 0: constant pressure.

    Returns
    -------
    scipy.sparse.csr_matrix, shape (3n, 3n)
        The Jacobian (N/m).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.base import fd_jacobian
    >>> from weingarten.elements.films import triangle_forces_ref, triangle_jacobian
    >>> X = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.2, 1.0, 0.3]])
    >>> tri = np.array([[0, 1, 2]])
    >>> J = triangle_jacobian(X, tri, 2.0, 0.5, 1.0)
    >>> Jfd = fd_jacobian(lambda Y: triangle_forces_ref(Y, tri, 2.0, 0.5, 1.0), X, tri)
    >>> bool(abs(J - Jfd).max() < 1e-6)
    True
    """
    X = np.asarray(X, float)
    tri = np.asarray(tri, np.int64)
    t = len(tri)
    T, w, p = (np.broadcast_to(np.asarray(v, float), (t,)) for v in (T, w, p))
    x = [X[tri[:, a]] for a in range(3)]
    c = np.cross(x[1] - x[0], x[2] - x[0])
    cn = np.linalg.norm(c, axis=1)
    e = [x[(a + 2) % 3] - x[(a + 1) % 3] for a in range(3)]
    g = [np.cross(c, e[a]) / (2 * cn[:, None]) for a in range(3)]
    Se = [_skew(v) for v in e]
    Sc = _skew(c)
    ez = np.array([0.0, 0.0, 1.0])
    rows, cols, vals = [], [], []
    for a in range(3):
        for b in range(3):
            de = 1.0 if b == (a + 2) % 3 else (-1.0 if b == (a + 1) % 3 else 0.0)
            cb = np.einsum("ti,tij->tj", c, Se[b])  # c^T [e_b]x
            dg = (
                -Se[a] @ Se[b] + de * Sc - 2 * g[a][:, :, None] * cb[:, None, :] / cn[:, None, None]
            ) / (2 * cn[:, None, None])
            blk = -T[:, None, None] * dg
            blk = blk - (w / 3)[:, None, None] * ez[None, :, None] * g[b][:, None, :]
            blk = blk + (p / 6)[:, None, None] * Se[b]
            if law_w:
                blk = blk - (law_w / 3) * g[a][:, :, None] * ez[None, None, :]
            if law_gamma:
                blk = blk + (law_gamma / 18) * c[:, :, None] * ez[None, None, :]
            r = 3 * tri[:, a][:, None, None] + np.arange(3)[None, :, None]
            cc = 3 * tri[:, b][:, None, None] + np.arange(3)[None, None, :]
            rows.append(np.broadcast_to(r, blk.shape).ravel())
            cols.append(np.broadcast_to(cc, blk.shape).ravel())
            vals.append(blk.ravel())
    n3 = 3 * len(X)
    return sps.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n3, n3)
    )


class Films(ForceGroup):
    """Soap-film triangles of isotropic stress, own weight and pressure: a force group.

    Constructed as ``Films(n_nodes, triangles=..., triangle_stress=..., triangle_weight=...,
    triangle_pressure=..., stress_law=..., pressure_law=...)``
    (:class:`~weingarten.elements.base.Group`); a law may be given as a
    :class:`~weingarten.elements.laws.StressLaw` (:class:`~weingarten.elements.laws.PressureLaw`) or
    a dict of its fields.  A film's area Hessian is T times a surface Laplacian to leading order
    (``LAPLACIAN``).

    Attributes
    ----------
    triangles : numpy.ndarray of int64, shape (t, 3)
        The triangles' nodes i, j, k.
    triangle_stress : numpy.ndarray, shape (t,)
        Isotropic stress T (N/m), tension + (used under the constant stress law).
    triangle_weight : numpy.ndarray, shape (t,)
        Own weight w per unit area (N/m^2), downwards.
    triangle_pressure : numpy.ndarray, shape (t,)
        Pressure p (N/m^2) along (x_j - x_i) x (x_k - x_i) (used under the constant pressure law).
    stress_law : weingarten.elements.laws.StressLaw
        How the stress is set (default constant).
    pressure_law : weingarten.elements.laws.PressureLaw
        How the pressure is set (default constant).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.films import Films
    >>> g = Films(3, triangles=[[0, 1, 2]], triangle_stress=1.0, triangle_weight=3.0)
    >>> X = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    >>> g.features(), np.round(g.forces_ref(X)[:, 2], 6).tolist()
    (('triangle-stress', 'weight'), [-0.5, -0.5, -0.5])
    """

    NAME = "films"
    LABEL = "triangle"
    INDEX = ("triangles", 3)
    VALUES = {
        "triangle_stress": (0.0, 0, np.float64, "isotropic stress T (N/m), tension +"),
        "triangle_weight": (0.0, 0, np.float64, "own weight w per unit area (N/m^2), downwards"),
        "triangle_pressure": (
            0.0,
            0,
            np.float64,
            "pressure p (N/m^2) along (x_j - x_i) x (x_k - x_i)",
        ),
    }
    PARAMS = {"stress_law": StressLaw(), "pressure_law": PressureLaw()}
    FEATURES = (
        "triangle-stress",
        "own-weight-stress",
        "weight",
        "pressure",
        "hydrostatic-pressure",
    )
    ARGS = ("ti", "tj", "tk", "T", "w", "p", "law", "plaw")
    #: a film's area Hessian is T times a surface Laplacian to leading order
    LAPLACIAN = True
    RESULT = {"triangle_stress": np.zeros(0)}

    def _params(self, params):
        if "stress_law" in params:
            self.stress_law = StressLaw.of(params["stress_law"])
        if "pressure_law" in params:
            self.pressure_law = PressureLaw.of(params["pressure_law"])

    def features(self):
        """Return the film's features: the code paths its stress, weight and pressure need.

        ``own-weight-stress`` under the own-weight law, else ``triangle-stress`` where some T is not
        zero; ``weight`` where some w is not zero; ``hydrostatic-pressure`` under the hydrostatic
        law, else ``pressure`` where some p is not zero.

        Returns
        -------
        tuple of str
            The features, in the order of ``FEATURES``; () without triangles.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.films import Films
        >>> X = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        >>> law = {"kind": "hydrostatic", "gamma": 10.0}
        >>> Films(3, triangles=[[0, 1, 2]], triangle_stress=1.0, pressure_law=law).features()
        ('triangle-stress', 'hydrostatic-pressure')
        """
        if not len(self):
            return ()
        f = set()
        if self.stress_law.kind == "own-weight":
            f.add("own-weight-stress")
        elif np.any(self.triangle_stress != 0):
            f.add("triangle-stress")
        if np.any(self.triangle_weight != 0):
            f.add("weight")
        if self.pressure_law.kind == "hydrostatic":
            f.add("hydrostatic-pressure")
        elif np.any(self.triangle_pressure != 0):
            f.add("pressure")
        return tuple(x for x in self.FEATURES if x in f)

    # -------------------------------------------------------------- laws, once
    def stress(self, X):
        """Return T per triangle at positions X: the stress law or the constant values.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m) (their centroid heights enter the law).

        Returns
        -------
        numpy.ndarray, shape (t,)
            The stresses (N/m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.films import Films
        >>> X = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        >>> law = {"kind": "own-weight", "T0": 1.0, "w": 3.0}
        >>> g = Films(3, triangles=[[0, 1, 2]], stress_law=law)
        >>> np.round(g.stress(X + [0.0, 0.0, 0.5]), 6).tolist()
        [2.5]
        """
        return self.stress_law.at(X[self.triangles, 2].mean(axis=1), self.triangle_stress)

    def pressure(self, X):
        """Return p per triangle at positions X: the pressure law or the constant values.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m) (their centroid heights enter the law).

        Returns
        -------
        numpy.ndarray, shape (t,)
            The pressures (N/m^2).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.films import Films
        >>> X = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        >>> g = Films(3, triangles=[[0, 1, 2]], triangle_pressure=2.0)
        >>> g.pressure(X).tolist()
        [2.0]
        """
        return self.pressure_law.at(X[self.triangles, 2].mean(axis=1), self.triangle_pressure)

    # -------------------------------------------------------------- validation
    def validate(self, net):
        """Check the triangles' nodes, values, orientation and shape.

        Their nodes must be distinct, their values finite, and no triangle degenerate.  The
        orientation is checked when a pressure acts (its direction follows the vertex order).

        Parameters
        ----------
        net : weingarten.net.Net
            The net (its nodes).

        Raises
        ------
        ValueError
            For a triangle repeating a node, a non-finite stress, weight or pressure, two triangles
            oriented inconsistently under a pressure, or a degenerate triangle.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [2, 0, 0]]
        >>> net = wg.Net(X, triangles=[[0, 1, 2]], triangle_stress=1.0)
        >>> net.group("films").validate(net)
        Traceback (most recent call last):
        ...
        ValueError: triangle 0 (nodes [0, 1, 2]) is degenerate: area 0 m^2 for a longest side of 2 m
        """
        tr = self.triangles
        rep = (tr[:, 0] == tr[:, 1]) | (tr[:, 1] == tr[:, 2]) | (tr[:, 0] == tr[:, 2])
        if rep.any():
            e = int(np.argmax(rep))
            raise ValueError(f"triangle {e} repeats a node {tr[e].tolist()}")
        for name in self.VALUES:
            v = getattr(self, name)
            if not np.all(np.isfinite(v)):
                e = int(np.argmax(~np.isfinite(v)))
                raise ValueError(f"triangle {e} has a non-finite {name.split('_')[1]} ({v[e]})")
        if "pressure" in self.features() or "hydrostatic-pressure" in self.features():
            pair = inconsistent_pair(tr, self.pressure(net.nodes))
            if pair is not None:
                a, b = pair
                raise ValueError(
                    f"triangles {a} (nodes {tr[a].tolist()}) and {b} (nodes {tr[b].tolist()}) are "
                    f"oriented inconsistently: a pressure pushes along (x_j - x_i) x (x_k - x_i), "
                    f"so they push to opposite sides (for pressures of the same sign); reorder "
                    f"them (weingarten.io.meshes.orient, or Net.from_mesh(orient=True)), or give "
                    f"the one a pressure of the other sign"
                )
        x = net.nodes
        bad, area, lmax = degenerate_triangles(x[tr[:, 0]], x[tr[:, 1]], x[tr[:, 2]])
        if bad.any():
            e = int(np.argmax(bad))
            raise ValueError(
                f"triangle {e} (nodes {tr[e].tolist()}) is degenerate: area {area[e]:.3g} m^2 for "
                f"a longest side of {lmax[e]:.3g} m"
            )

    def edges(self):
        """Return the three sides of every triangle (shared sides once per triangle).

        Returns
        -------
        numpy.ndarray of int64, shape (3t, 2)
            The node pairs i-j, j-k and k-i of the triangles.

        Examples
        --------
        >>> from weingarten.elements.films import Films
        >>> Films(3, triangles=[[0, 1, 2]]).edges().tolist()
        [[0, 1], [1, 2], [2, 0]]
        """
        t = self.triangles
        return np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])

    # -------------------------------------------------------------- JSON
    JSON_KEYS = (
        "triangles",
        "triangle_stress",
        "triangle_weight",
        "triangle_pressure",
        "stress_law",
        "pressure_law",
    )

    def to_json(self):
        """Return the film as JSON keys: triangles, its values and the laws that vary.

        A value field that is the same on every triangle is written as one number.

        Returns
        -------
        dict
            ``triangles``, ``triangle_stress``, ``triangle_weight``, ``triangle_pressure`` and, when
            not constant, ``stress_law`` and ``pressure_law`` (their fields).

        Examples
        --------
        >>> from weingarten.elements.films import Films
        >>> Films(3, triangles=[[0, 1, 2]], triangle_stress=2.0).to_json()
        {'triangles': [[0, 1, 2]], 'triangle_stress': 2.0, 'triangle_weight': 0.0,
         'triangle_pressure': 0.0}
        """
        d = {"triangles": self.triangles.tolist()}
        for name in self.VALUES:
            v = getattr(self, name)
            d[name] = float(v[0]) if len(v) and np.all(v == v[0]) else v.tolist()
        for law in ("stress_law", "pressure_law"):
            if getattr(self, law).varies:
                d[law] = getattr(self, law).as_dict()
        return d

    @classmethod
    def from_json(cls, d, nodes):
        """Return the film of a net's JSON object, or None without triangles.

        Parameters
        ----------
        d : dict
            The net's JSON object (``triangles`` and the film's other keys).
        nodes : numpy.ndarray, shape (n, 3)
            The net's nodal positions (m) (their number is used).

        Returns
        -------
        Films or None
            The group, or None when ``triangles`` is absent or empty.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.films import Films
        >>> d = {"triangles": [[0, 1, 2]], "stress_law": {"kind": "own-weight", "T0": 1.0}}
        >>> Films.from_json(d, np.zeros((3, 3))).stress_law.kind
        'own-weight'
        """
        if not len(d.get("triangles", [])):
            return None
        kw = {
            k: d[k]
            for k in (
                "triangle_stress",
                "triangle_weight",
                "triangle_pressure",
                "stress_law",
                "pressure_law",
            )
            if k in d
        }
        return cls(len(nodes), triangles=d["triangles"], **kw)

    # -------------------------------------------------------------- the driver
    def pack(self):
        """Return the driver's arrays of the film.

        Returns
        -------
        dict of str to numpy.ndarray
            ``ti``, ``tj``, ``tk`` (nodes), ``T`` (N/m) and ``p`` (N/m^2) (copies: the laws write
            them), ``w`` (N/m^2), ``law`` = [T0, w, z0] and ``plaw`` = [p0, gamma, z0].

        Examples
        --------
        >>> from weingarten.elements.films import Films
        >>> law = {"kind": "hydrostatic", "p0": 2.0}
        >>> p = Films(3, triangles=[[0, 1, 2]], pressure_law=law).pack()
        >>> list(p), p["plaw"].tolist()
        (['ti', 'tj', 'tk', 'T', 'w', 'p', 'law', 'plaw'], [2.0, 0.0, 0.0])
        """
        t = self.triangles
        c = np.ascontiguousarray
        sl, pl = self.stress_law, self.pressure_law
        return {
            "ti": c(t[:, 0]),
            "tj": c(t[:, 1]),
            "tk": c(t[:, 2]),
            "T": self.triangle_stress.copy(),
            "w": self.triangle_weight,
            "p": self.triangle_pressure.copy(),
            "law": np.array([sl.T0, sl.w, sl.z0]),
            "plaw": np.array([pl.p0, pl.gamma, pl.z0]),
        }

    @classmethod
    def snippets(cls, features):
        """Return the driver lines of the film's features.

        The laws are evaluated at the current positions before the forces, the stiffness (the masses
        need the stress and pressure there) and the largest force (whatever the last force
        evaluation left in T and p).

        Parameters
        ----------
        features : tuple of str
            The net's features (``triangle-stress``, ``own-weight-stress``, ``weight``,
            ``pressure``, ``hydrostatic-pressure``).

        Returns
        -------
        weingarten.elements.base.Snippets
            The calls of this module's kernels the features need.

        Examples
        --------
        >>> from weingarten.elements.films import Films
        >>> Films.snippets(("weight",)).forces
        ['    weight_forces(x, ti, tj, tk, w, f)']
        """
        names = ["triangle_stiffness", "triangle_max_force"]
        forces, stiff, laws = [], [], []
        if "triangle-stress" in features:
            names.append("triangle_stress_forces")
            forces.append("    triangle_stress_forces(x, ti, tj, tk, T, f)")
        if "own-weight-stress" in features:  # the masses need the stress of the current positions
            names += ["triangle_stress_forces", "own_weight_stress"]
            law = "    own_weight_stress(x, ti, tj, tk, law[0], law[1], law[2], T)"
            forces += [law, "    triangle_stress_forces(x, ti, tj, tk, T, f)"]
            stiff.append(law)
            laws.append(law)
        if "weight" in features:
            names.append("weight_forces")
            forces.append("    weight_forces(x, ti, tj, tk, w, f)")
        if "pressure" in features:
            names.append("pressure_forces")
            forces.append("    pressure_forces(x, ti, tj, tk, p, f)")
        if "hydrostatic-pressure" in features:  # ... and the pressure
            names += ["pressure_forces", "hydrostatic_pressure", "hydrostatic_stiffness"]
            law = "    hydrostatic_pressure(x, ti, tj, tk, plaw[0], plaw[1], plaw[2], p)"
            forces += [law, "    pressure_forces(x, ti, tj, tk, p, f)"]
            stiff += [law, "    hydrostatic_stiffness(x, ti, tj, tk, plaw[1], kd)"]
            laws.append(law)
        stiff.append("    triangle_stiffness(x, ti, tj, tk, T, w, p, kd)")
        return Snippets(
            imports=[f"from weingarten.elements.films import {', '.join(sorted(set(names)))}"],
            forces=forces,
            stiffness=stiff,
            # the laws at the current positions first: the largest force is that of the stress and
            # pressure there, whatever the last force evaluation left in T and p
            maxforce=laws + ["    mf = max(mf, triangle_max_force(x, ti, tj, tk, T, w, p))"],
        )

    # -------------------------------------------------------------- references, Newton
    def forces_ref(self, X):
        """Return the film's nodal forces at X, the laws evaluated there.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        numpy.ndarray, shape (n, 3)
            The forces (N) (:func:`triangle_forces_ref`).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.films import Films
        >>> X = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        >>> f = Films(3, triangles=[[0, 1, 2]], triangle_pressure=6.0).forces_ref(X)
        >>> np.round(f[:, 2], 6).tolist()
        [1.0, 1.0, 1.0]
        """
        return triangle_forces_ref(
            X, self.triangles, self.stress(X), self.triangle_weight, self.pressure(X)
        )

    def jacobian(self, X):
        """Return d f / d x at X, exact: :func:`triangle_jacobian`.

        The claim discrete-triangle-stiffness; the laws' slopes enter when the laws vary.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 3n)
            The Jacobian (N/m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.films import Films
        >>> X = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        >>> Films(3, triangles=[[0, 1, 2]], triangle_stress=1.0).jacobian(X).shape
        (9, 9)
        """
        X = np.asarray(X, float)
        return triangle_jacobian(
            X,
            self.triangles,
            self.stress(X),
            self.triangle_weight,
            self.pressure(X),
            self.stress_law.w if self.stress_law.varies else 0.0,
            self.pressure_law.gamma if self.pressure_law.varies else 0.0,
        )

    def jacobian_fd(self, X):
        """Return d f / d x by central differences (the reference tests hold triangle_jacobian to).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 3n)
            The Jacobian (N/m) (:func:`~weingarten.elements.base.fd_jacobian`).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.films import Films
        >>> X = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        >>> g = Films(3, triangles=[[0, 1, 2]], triangle_stress=1.0, triangle_pressure=2.0)
        >>> bool(abs(g.jacobian(X) - g.jacobian_fd(X)).max() < 1e-6)
        True
        """
        return fd_jacobian(self.forces_ref, np.asarray(X, float), self.triangles)

    DERIVATIVES = {
        "triangle_stress": "N/m",
        "triangle_weight": "N/m^2",
        "triangle_pressure": "N/m^2",
        "stress_law.T0": "N/m",
        "stress_law.w": "N/m^2",
        "pressure_law.p0": "N/m^2",
        "pressure_law.gamma": "N/m^3",
    }

    def _unit_forces(self, X):
        """Return the forces of a unit T, w and p per triangle and vertex, and the centroid heights.

        The forces (t, 3, 3) are those of a unit T (-grad A), of a unit w (-A/3 e_z) and of a unit p
        (c/6); the centroid heights are (t,).
        """
        X = np.asarray(X, float)
        t = self.triangles
        xi, xj, xk = X[t[:, 0]], X[t[:, 1]], X[t[:, 2]]
        c = np.cross(xj - xi, xk - xi)
        cn = np.linalg.norm(c, axis=1)
        gT = np.stack(
            [-np.cross(c, b - a) / (2 * cn[:, None]) for a, b in ((xj, xk), (xk, xi), (xi, xj))],
            axis=1,
        )
        gw = np.zeros_like(gT)
        gw[:, :, 2] = -(cn / 6)[:, None]
        gp = np.repeat((c / 6)[:, None, :], 3, axis=1)
        return gT, gw, gp, X[t, 2].mean(axis=1)

    def force_derivative(self, X, name):
        """Return d f / d (T, w or p of each triangle), or of a law's parameter (one column).

        The film's forces are linear in each: -T grad A, -w A/3 e_z and p c/6 per vertex; under the
        laws T = T0 + w (z_c - z0) and p = p0 + gamma (z_c - z0).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        name : str
            A field of ``DERIVATIVES``: ``triangle_stress``, ``triangle_weight``,
            ``triangle_pressure``, ``stress_law.T0``, ``stress_law.w``, ``pressure_law.p0`` or
            ``pressure_law.gamma``.

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, t) or (3n, 1)
            One column per triangle, or one for a law parameter.

        Raises
        ------
        ValueError
            For a name not in ``DERIVATIVES``, a constant value the law in force does not use, or a
            parameter of a law the films do not follow.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.films import Films
        >>> X = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        >>> g = Films(3, triangles=[[0, 1, 2]], triangle_weight=1.0)
        >>> D = g.force_derivative(X, "triangle_weight").toarray()
        >>> np.round(D[2::3, 0], 6).tolist()
        [-0.166667, -0.166667, -0.166667]
        """
        if name not in self.DERIVATIVES:
            return super().force_derivative(X, name)
        sl, pl = self.stress_law, self.pressure_law
        if (name == "triangle_stress" and sl.varies) or (name == "triangle_pressure" and pl.varies):
            law = "stress_law" if name == "triangle_stress" else "pressure_law"
            raise ValueError(
                f"films: {name} is not used under the {getattr(self, law).kind} {law} (vary the "
                f"law's parameters instead)"
            )
        if (
            name.startswith("stress_law")
            and not sl.varies
            or name.startswith("pressure_law")
            and not pl.varies
        ):
            raise ValueError(
                f"films: {name} is a parameter of a law the films do not follow (kind constant)"
            )
        gT, gw, gp, zc = self._unit_forces(X)
        g = {"triangle_stress": gT, "triangle_weight": gw, "triangle_pressure": gp}.get(name)
        if g is not None:
            return element_columns(self.n_nodes, self.triangles, g)
        g, z0 = (gT, sl.z0) if name.startswith("stress_law") else (gp, pl.z0)
        scale = np.ones(len(self)) if name.endswith((".T0", ".p0")) else zc - z0
        col = element_columns(self.n_nodes, self.triangles, g * scale[:, None, None])
        return sps.csr_matrix(col.sum(axis=1))

    def laplacian_weights(self, X):
        """Return the triangles' edges, each once, weighted by the films' mean |T|.

        The weight is the mean of |triangle_stress| (N/m), or 1 N/m when that is not positive.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m) (not used).

        Returns
        -------
        edges : numpy.ndarray of int64, shape (e, 2)
            The edges, i < j.
        weights : numpy.ndarray, shape (e,)
            Their weights (N/m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.films import Films
        >>> X = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        >>> e, w = Films(3, triangles=[[0, 1, 2]], triangle_stress=2.0).laplacian_weights(X)
        >>> e.tolist(), w.tolist()
        ([[0, 1], [0, 2], [1, 2]], [2.0, 2.0, 2.0])
        """
        e = unique_edges(self.triangles)
        T = np.abs(self.triangle_stress)
        t = float(T.mean()) if len(T) and T.mean() > 0 else 1.0
        return e, np.full(len(e), t)

    def max_force_ref(self, X):
        """Return the largest nodal force of any triangle at X: |T| lmax/2, w A/3 or |p| A/3.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        float
            The largest force (N).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.films import Films
        >>> X = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        >>> round(Films(3, triangles=[[0, 1, 2]], triangle_pressure=6.0).max_force_ref(X), 6)
        1.0
        """
        t = self.triangles
        L = np.stack(
            [np.linalg.norm(X[t[:, (m + 1) % 3]] - X[t[:, m]], axis=1) for m in range(3)], 1
        ).max(1)
        A = 0.5 * np.linalg.norm(np.cross(X[t[:, 1]] - X[t[:, 0]], X[t[:, 2]] - X[t[:, 0]]), axis=1)
        return float(
            max(
                (np.abs(self.stress(X)) * L / 2).max(),
                (np.abs(self.triangle_weight) * A / 3).max(),
                (np.abs(self.pressure(X)) * A / 3).max(),
            )
        )

    def result_fields(self, X, packed):
        """Return the triangles' stress T (N/m): the law's at X, or the driver's.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Final nodal positions (m).
        packed : dict of str to numpy.ndarray or None
            The driver's arrays (their ``T``), or None.

        Returns
        -------
        dict
            ``triangle_stress`` (t,) (N/m), a copy.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.films import Films
        >>> X = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        >>> g = Films(3, triangles=[[0, 1, 2]], triangle_stress=2.0)
        >>> g.result_fields(X, None)["triangle_stress"].tolist()
        [2.0]
        """
        return {
            "triangle_stress": np.asarray(self.stress(X), float).copy()
            if packed is None
            else packed["T"].copy()
        }

    # -------------------------------------------------------------- failures
    def diagnose(self, X, X_start, packed):
        """Return which triangle turned inside out or collapsed (a film pinching), or None.

        A triangle is inverted when its normal points against its starting one, collapsed when its
        area is at most 1e-6 of its starting area.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            The last finite nodal positions (m).
        X_start : numpy.ndarray, shape (n, 3)
            The positions the run started at (m).
        packed : dict of str to numpy.ndarray
            The driver's arrays (not used).

        Returns
        -------
        str or None
            The first such triangle and how many there are; None when there is none.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.films import Films
        >>> X = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        >>> g = Films(3, triangles=[[0, 1, 2]], triangle_stress=1.0)
        >>> g.diagnose(X * [1.0, -1.0, 1.0], X, None)
        'triangle 0 (nodes [0, 1, 2]) turned inside out (1 triangles inverted)'
        """
        t = self.triangles
        c1 = np.cross(X[t[:, 1]] - X[t[:, 0]], X[t[:, 2]] - X[t[:, 0]])
        c0 = np.cross(X_start[t[:, 1]] - X_start[t[:, 0]], X_start[t[:, 2]] - X_start[t[:, 0]])
        a1, a0 = np.linalg.norm(c1, axis=1), np.linalg.norm(c0, axis=1)
        flipped = np.einsum("ij,ij->i", c1, c0) < 0
        collapsed = a1 <= 1e-6 * a0
        if flipped.any():
            e = first_bad(flipped)
            return (
                f"triangle {e} (nodes {t[e].tolist()}) turned inside out ({int(flipped.sum())} "
                f"triangles inverted)"
            )
        if collapsed.any():
            e = first_bad(collapsed)
            return (
                f"triangle {e} (nodes {t[e].tolist()}) collapsed: area {0.5 * a1[e]:.3g} m^2 from "
                f"{0.5 * a0[e]:.3g} m^2 ({int(collapsed.sum())} triangles; a film pinching to a "
                f"neck)"
            )
        return None

    def compression_note(self):
        """Return what the film pushes with: compression (T < 0) or a pressure, or None.

        Returns
        -------
        str or None
            ``"film triangles in compression (T < 0)"`` when some T is negative (or the own-weight
            law has T0 < 0 or a weight), ``"a pressure larger than the film can hold"`` when a
            pressure acts, else None.

        Examples
        --------
        >>> from weingarten.elements.films import Films
        >>> Films(3, triangles=[[0, 1, 2]], triangle_stress=-1.0).compression_note()
        'film triangles in compression (T < 0)'
        """
        if np.any(self.triangle_stress < 0) or (
            self.stress_law.varies and (self.stress_law.T0 < 0 or self.stress_law.w)
        ):
            return "film triangles in compression (T < 0)"
        if np.any(self.triangle_pressure != 0) or self.pressure_law.varies:
            return "a pressure larger than the film can hold"
        return None
