"""Linear Weingarten form-finding by optimisation (Appendix D).

Appendix D: triangles of isotropic stress T (N/m), folds of tension coefficient S (N) and a pressure
p (N/m^2) are in equilibrium on a surface with 2TH + 2SK + p = 0, and "the practicalities of linear
Weingarten form-finding" are left "for further research".  The fold-element relaxation (scenes
``weingarten-patch``, ``weingarten-sphere``) is one way; this module is the other: the shape that
minimises the residual of the relation itself.

Each free node i moves along a fixed unit direction d_i (the vertical over a plan, the radius of a
sphere): x_i = x0_i + s_i d_i, so the shape has one unknown per node and no tangential gauge.  At
each free node a quadric h = a u + b v + (A u^2 + 2 B u v + C v^2)/2 is fitted by least squares to
its stencil (its 1-ring; its 2-ring where the 1-ring has fewer than 5 other nodes) in the frame (t1,
t2, d_i), the node's own offset held at 0, as :func:`weingarten.measure.curvature_fit` does with d_i
for the normal; then (Monge patch, normal along +d_i)

    H = ((1 + b^2) A - 2 a b B + (1 + a^2) C) / (2 W^3),
    K = (A C - B^2) / W^4,   W^2 = 1 + a^2 + b^2,

and the residual r_i = 2T H_i + 2S K_i + p (the generated ``linear_weingarten_residual``).  The
residuals (and, at
a prescribed enclosed volume V0, (V - V0)/V0 with p an unknown) are driven to zero by Newton's
method (the system is square: one residual per unknown) with a backtracking line search on their sum
of squares (Levenberg-Marquardt's step where J is exactly singular), the steps by sparse LU.  The
Jacobian is exact: the complex step over each node's stencil (the fit's normal equations are solved
without conjugation, so the step is analytic).  The fitted H and K are second-order accurate where a
node's stencil is symmetric to O(h) (a lattice, or its smooth image), first-order where it is not (a
mesh's seams); the shapes of the tests converge at the observed order 2.

Examples
--------
A flat square film held at its edges under T = 1 N/m and p = 1 N/m^2 bulges to a surface of mean
curvature -p/(2T) (along +z):

>>> import numpy as np
>>> from weingarten.gallery.nets import quad_grid
>>> m = quad_grid(5, 5)  # the square [-1, 1]^2 (z = 0), 25 nodes, 16 held on its edges
>>> from weingarten.design.linear_weingarten import form_find_linear_weingarten
>>> res = form_find_linear_weingarten(m.nodes, m.triangles, m.boundary, T=1.0, S=0.0, p=1.0)
>>> res.message, round(float(res.nodes[12, 2]), 6)  # the centre's rise (m)
('converged', 0.295887)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps

from weingarten.elements.volume import volume_gradient_ref, volume_ref
from weingarten.measure import _rings
from weingarten.result import Result

__all__ = [
    "LinearWeingartenResult",
    "LinearWeingartenSystem",
    "linear_weingarten_stencils",
    "linear_weingarten_residuals",
    "form_find_linear_weingarten",
]

_STEP = 1e-30  # the complex step (m): f(x + i h) = f(x) + i h f'(x) + O(h^2), no cancellation


@dataclass(kw_only=True)
class LinearWeingartenResult(Result):
    """The shape of a linear Weingarten form-finding: a :class:`~weingarten.result.Result`.

    The relation 2TH + 2SK + p = 0 is the membrane's normal equilibrium per unit area (Appendix D),
    so this Result's residuals are pressures, not nodal forces: ``residuals`` is (2TH + 2SK + p)
    d_i (N/m^2) at each free node (d_i its direction of motion; zero at the held nodes),
    ``reference_force`` the scale |p| + |T| / L + |S| / L^2 (N/m^2) that ``residual`` (the largest
    |2TH + 2SK + p| over it, or the volume's relative gap where larger) is measured against, and
    ``reactions`` is None: the relation has no support forces.  ``pressure`` is p, found as the
    volume's multiplier at a prescribed volume; ``reason`` ('converged', ...) also reads as
    ``message``; ``history['residual']`` is the largest |residual| after each step (N/m^2).

    Attributes
    ----------
    curvature_residual : numpy.ndarray, shape (n,)
        2TH + 2SK + p (N/m^2) at the free nodes, NaN at the held ones.
    volume : float or None
        The enclosed volume (m^3) of a closed surface (a prescribed volume); None otherwise.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.gallery.nets import quad_grid
    >>> m = quad_grid(5, 5)  # the square [-1, 1]^2 (z = 0), 25 nodes, 16 held on its edges
    >>> from weingarten.design.linear_weingarten import form_find_linear_weingarten
    >>> res = form_find_linear_weingarten(m.nodes, m.triangles, m.boundary, T=1.0, S=0.0, p=1.0)
    >>> res.iterations, len(res.history["residual"]), res.volume is None
    (4, 4, True)
    >>> int(np.isnan(res.curvature_residual).sum()), res.reactions is None, res.pressure
    (16, True, 1.0)
    """

    curvature_residual: np.ndarray
    volume: float | None = None
    solver: str = "form_find_linear_weingarten"

    @property
    def message(self) -> str:
        """How the Newton iteration stopped: ``reason``.

        Returns
        -------
        str
            'converged', 'iteration cap' or why it stalled.

        Examples
        --------
        >>> from weingarten.gallery.nets import quad_grid
        >>> from weingarten.design.linear_weingarten import form_find_linear_weingarten
        >>> m = quad_grid(5, 5)
        >>> form_find_linear_weingarten(m.nodes, m.triangles, m.boundary, T=1.0, S=0.0,
        ...                             p=1.0).message
        'converged'
        """
        return self.reason

    @property
    def max_residual(self) -> float:
        """The largest |2TH + 2SK + p| over the free nodes (N/m^2).

        Returns
        -------
        float
            The largest |residual|, the held nodes' NaN left out.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.gallery.nets import quad_grid
        >>> m = quad_grid(5, 5)  # the square [-1, 1]^2 (z = 0), 25 nodes, 16 held on its edges
        >>> from weingarten.design.linear_weingarten import form_find_linear_weingarten
        >>> res = form_find_linear_weingarten(m.nodes, m.triangles, m.boundary, T=1.0, S=0.0, p=1.0)
        >>> bool(res.max_residual <= 1e-10 * 1.5)  # tol times |p| + |T| / L
        True
        """
        return float(np.nanmax(np.abs(self.curvature_residual)))


def linear_weingarten_stencils(tris, n, free):
    """Return each free node's stencil and its weights.

    The stencil: the node first, then its 1-ring (its 2-ring where the 1-ring has fewer than 5 other
    nodes), sorted, padded with repeats of the node.

    Parameters
    ----------
    tris : array_like of int, shape (t, 3)
        The triangles.
    n : int
        The number of nodes.
    free : numpy.ndarray of bool, shape (n,)
        The free nodes.

    Returns
    -------
    stencil : numpy.ndarray of int, shape (N, m)
        One row per free node, in order (m the largest stencil).
    weights : numpy.ndarray, shape (N, m)
        1, and 0 on the padding.

    Raises
    ------
    ValueError
        When a free node has fewer than 5 other nodes in its 2-ring (the quadric fit needs 5).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.gallery.nets import quad_grid
    >>> m = quad_grid(5, 5)  # the square [-1, 1]^2 (z = 0), 25 nodes, 16 held on its edges
    >>> from weingarten.design.linear_weingarten import linear_weingarten_stencils
    >>> free = ~np.isin(np.arange(25), m.boundary)
    >>> st, w = linear_weingarten_stencils(m.triangles, 25, free)
    >>> st.shape, st[0].tolist()  # node 6 and its six neighbours
    ((9, 7), [6, 0, 1, 5, 7, 11, 12])
    """
    tris = np.asarray(tris, np.int64)
    R1 = _rings(tris, n, 1)
    R2 = _rings(tris, n, 2)
    rows = []
    for i in np.flatnonzero(free):
        nb = R1.indices[R1.indptr[i] : R1.indptr[i + 1]]
        nb = nb[nb != i]
        if len(nb) < 5:
            nb = R2.indices[R2.indptr[i] : R2.indptr[i + 1]]
            nb = nb[nb != i]
        if len(nb) < 5:
            raise ValueError(
                f"form_find_linear_weingarten: free node {i} has {len(nb)} "
                f"nodes in its 2-ring; the quadric fit needs 5"
            )
        rows.append(np.r_[i, np.sort(nb)])
    m = max(len(r) for r in rows)
    st = np.array([np.r_[r, np.full(m - len(r), r[0])] for r in rows], np.int64)
    w = np.array([np.r_[np.ones(len(r)), np.zeros(m - len(r))] for r in rows])
    return st, w


def _frames(d):
    ref = np.where((np.abs(d[:, 0]) < 0.9)[:, None], [1.0, 0, 0], [0, 1.0, 0])
    t1 = np.cross(d, ref)
    t1 /= np.linalg.norm(t1, axis=1)[:, None]
    return t1, np.cross(d, t1)


def _design(Xg, w, t1, t2, scale):
    """Return (M (N, m, 5), D (N, m, 3)): the quadric's design matrix and the stencils' offsets.

    M is the weighted least-squares design matrix of the quadric over each stencil's plane (u, v
    scaled by ``scale``), D the stencil's offsets from its node.
    """
    D = Xg - Xg[:, :1]
    u = np.einsum("nmk,nk->nm", D, t1) / scale[:, None]
    v = np.einsum("nmk,nk->nm", D, t2) / scale[:, None]
    return np.stack([u, v, 0.5 * u * u, u * v, 0.5 * v * v], 2) * w[:, :, None], D


def _fit_HK(Xg, w, d, t1, t2, scale):
    """Return H, K of the quadric fitted to the gathered stencils Xg (N, m, 3) in the frames.

    Xg real or complex.
    """
    M, D = _design(Xg, w, t1, t2, scale)
    h = np.einsum("nmk,nk->nm", D, d)
    Mt = M.transpose(0, 2, 1)
    c = np.linalg.solve(Mt @ M, Mt @ (h * w)[:, :, None])[:, :, 0]
    a, b = c[:, 0] / scale, c[:, 1] / scale
    A, B, C = (c[:, k] / scale**2 for k in (2, 3, 4))
    W2 = 1 + a * a + b * b
    H = ((1 + b * b) * A - 2 * a * b * B + (1 + a * a) * C) / (2 * W2**1.5)
    K = (A * C - B * B) / (W2 * W2)
    return H, K


def _check_fits(X, st, w, t1, t2, scale, fi):
    """Raise ValueError naming the first free node whose quadric fit is singular.

    Its stencil's nodes on two lines, say.
    """
    M, _ = _design(X[st], w, t1, t2, scale)
    sv = np.linalg.svd(M.transpose(0, 2, 1) @ M, compute_uv=False)
    bad = np.flatnonzero(~(sv[:, -1] > 1e-10 * sv[:, 0]))
    if len(bad):
        raise ValueError(
            f"form_find_linear_weingarten: the quadric fit at free node {fi[bad[0]]} is singular "
            "(its stencil of "
            f"{int(w[bad[0]].sum())} nodes does not determine a quadric over its plane: nodes on "
            f"two lines, or the direction of motion in the surface's plane)"
        )


def linear_weingarten_residuals(X, tris, free, directions, T, S, p, stencil=None):
    """Return the residuals r_i = 2T H_i + 2S K_i + p (N/m^2) at the free nodes.

    H and K from the quadric fits in the frames of the (normalised) directions.  Real positions (the
    Jacobian's complex step goes through :class:`LinearWeingartenSystem`).

    Parameters
    ----------
    X : array_like, shape (n, 3)
        The positions (m).
    tris : array_like of int, shape (t, 3)
        The triangles.
    free : array_like of bool, shape (n,), or array_like of int
        The free nodes: a mask or indices.
    directions : array_like, shape (n, 3)
        Each node's direction (the fit's normal; H is signed with the normal along it).
    T : float
        The isotropic stress (N/m).
    S : float
        The fold tension coefficient (N).
    p : float
        The pressure (N/m^2).
    stencil : tuple of numpy.ndarray, optional
        The stencils and weights of :func:`linear_weingarten_stencils`, when the caller has them.

    Returns
    -------
    numpy.ndarray, shape (N,)
        The residuals (N/m^2) at the free nodes, in order.

    Raises
    ------
    ValueError
        When a free node's stencil is too small (:func:`linear_weingarten_stencils`).

    Examples
    --------
    On the paraboloid z = (x^2 + y^2)/2 the apex has H = 1 and K = 1 (1/m, 1/m^2):

    >>> import numpy as np
    >>> from weingarten.gallery.nets import quad_grid
    >>> m = quad_grid(5, 5)  # the square [-1, 1]^2 (z = 0), 25 nodes, 16 held on its edges
    >>> from weingarten.design.linear_weingarten import linear_weingarten_residuals
    >>> X = m.nodes.copy()
    >>> X[:, 2] = 0.5 * (X[:, 0] ** 2 + X[:, 1] ** 2)
    >>> free = ~np.isin(np.arange(25), m.boundary)
    >>> up = np.tile([0.0, 0.0, 1.0], (25, 1))
    >>> r_H = linear_weingarten_residuals(X, m.triangles, free, up, T=1.0, S=0.0, p=0.0)  # 2 H
    >>> r_K = linear_weingarten_residuals(X, m.triangles, free, up, T=0.0, S=1.0, p=0.0)  # 2 K
    >>> round(float(r_H[4]), 9), round(float(r_K[4]), 9)  # node 12, the apex
    (2.0, 2.0)
    """
    X = np.asarray(X, float)
    fr = np.asarray(free)
    if fr.dtype != bool:
        mask = np.zeros(len(X), bool)
        mask[fr.astype(np.int64)] = True
        fr = mask
    free = fr
    st, w = linear_weingarten_stencils(tris, len(X), free) if stencil is None else stencil
    d = np.asarray(directions, float)[free]
    d = d / np.linalg.norm(d, axis=1)[:, None]
    t1, t2 = _frames(d)
    scale = _scale(X, st, w, t1, t2)
    H, K = _fit_HK(X[st], w, d, t1, t2, scale)
    return 2 * T * H + 2 * S * K + p


def _scale(X, st, w, t1, t2):
    """Return each stencil's rms distance from its node over the plane (m): the fit's unit."""
    M, _ = _design(X[st], w, t1, t2, np.ones(len(st)))
    u, v = M[:, :, 0], M[:, :, 1]
    return np.sqrt((u * u + v * v).sum(axis=1) / w[:, 1:].sum(axis=1))


class LinearWeingartenSystem:
    """The residuals of :func:`form_find_linear_weingarten` as functions of the unknowns z.

    z: the free nodes' offsets s along their directions (m), then p at a prescribed volume.  The
    residuals are scaled by ``ref`` (N/m^2): :meth:`residual` and its exact sparse :meth:`jacobian`
    (complex step).  Built (and its input checked) by :func:`form_find_linear_weingarten`.

    Parameters
    ----------
    nodes : array_like, shape (n, 3)
        The start (m).
    triangles : array_like of int, shape (t, 3)
        The triangles.
    fixed : array_like of bool, shape (n,), or array_like of int
        The held nodes: a mask or indices.
    T : float
        The isotropic stress (N/m).
    S : float
        The fold tension coefficient (N).
    p : float
        The pressure (N/m^2); the start of the unknown p at a prescribed volume.
    directions : array_like, shape (n, 3), optional
        Each free node's direction of motion (default +z), normalised.
    volume : float, optional
        A prescribed enclosed volume V0 (m^3).

    Attributes
    ----------
    X0 : numpy.ndarray, shape (n, 3)
        The start (m).
    free : numpy.ndarray of bool, shape (n,)
        The free nodes.
    fi : numpy.ndarray of int, shape (nf,)
        Their indices.
    nf : int
        Their number.
    d : numpy.ndarray, shape (nf, 3)
        Their unit directions.
    closed : bool
        Whether the volume is prescribed (p then the last unknown).
    ref : float
        The residuals' scale (N/m^2): |p| (where p is given) + |T| / L + |S| / L^2, L the largest
        extent of the start.
    z0 : numpy.ndarray, shape (nf,) or (nf + 1,)
        The start of the unknowns: zero offsets (and p).

    Raises
    ------
    ValueError
        When the nodes are not a finite (n, 3) array, T, S or p is not finite, the triangles are
        not (t, 3) indices of the nodes, the fixed mask has the wrong shape, every node is held, no
        node is held and no volume is prescribed, the volume is not positive, the directions are
        not (n, 3) or a free node's is zero or not finite, a stencil is too small or its quadric
        fit singular, or T = S = 0 (and p = 0 where p is given).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.gallery.nets import quad_grid
    >>> m = quad_grid(5, 5)  # the square [-1, 1]^2 (z = 0), 25 nodes, 16 held on its edges
    >>> from weingarten.design.linear_weingarten import LinearWeingartenSystem
    >>> sysm = LinearWeingartenSystem(m.nodes, m.triangles, m.boundary, T=1.0, S=0.0, p=1.0)
    >>> sysm.nf, sysm.ref, sysm.closed  # ref = |p| + |T| / 2 m
    (9, 1.5, False)
    """

    def __init__(self, nodes, triangles, fixed, T, S, p, directions=None, volume=None):
        X0 = np.array(nodes, float)
        n = len(X0)
        if X0.ndim != 2 or X0.shape[1] != 3:
            raise ValueError(f"form_find_linear_weingarten: nodes must be (n, 3), got {X0.shape}")
        bad = np.flatnonzero(~np.isfinite(X0).all(axis=1))
        if len(bad):
            raise ValueError(
                f"form_find_linear_weingarten: node {bad[0]} has a non-finite coordinate "
                f"{X0[bad[0]]}"
            )
        for name, val in (("T", T), ("S", S), ("p", p)):
            if not np.isfinite(val):
                raise ValueError(f"form_find_linear_weingarten: {name} = {val} is not finite")
        tris = np.asarray(triangles, np.int64)
        if (
            tris.ndim != 2
            or tris.shape[1] != 3
            or (len(tris) and (tris.min() < 0 or tris.max() >= n))
        ):
            raise ValueError(
                f"form_find_linear_weingarten: triangles must be (t, 3) indices of the {n} nodes"
            )
        mask = np.zeros(n, bool)
        fx = np.asarray(fixed)
        if fx.dtype == bool:
            if fx.shape != (n,):
                raise ValueError(
                    f"form_find_linear_weingarten: the fixed mask has shape {fx.shape}, the net "
                    f"{n} nodes"
                )
            mask[:] = fx
        else:
            mask[fx.astype(np.int64)] = True
        free = ~mask
        if not free.any():
            raise ValueError("form_find_linear_weingarten: every node is held; nothing to find")
        if volume is None and not mask.any():
            raise ValueError(
                "form_find_linear_weingarten: a surface with no held node needs a prescribed volume"
            )
        if volume is not None and not volume > 0:
            raise ValueError(
                f"form_find_linear_weingarten: the prescribed volume {volume} must be positive"
            )
        dirs = (
            np.tile([0.0, 0.0, 1.0], (n, 1)) if directions is None else np.array(directions, float)
        )
        if dirs.shape != (n, 3):
            raise ValueError(
                f"form_find_linear_weingarten: directions must be (n, 3) = ({n}, 3), got "
                f"{dirs.shape}"
            )
        nd = np.linalg.norm(dirs, axis=1)
        if np.any(~(nd[free] > 0)):
            i = np.flatnonzero(free & ~(nd > 0))[0]
            raise ValueError(
                f"form_find_linear_weingarten: free node {i} has a zero or non-finite direction "
                f"{dirs[i]}"
            )
        dirs[free] /= nd[free, None]
        self.X0, self.tris, self.free, self.dirs = X0, tris, free, dirs
        self.T, self.S, self.p, self.volume = float(T), float(S), float(p), volume
        self.st, self.w = linear_weingarten_stencils(tris, n, free)
        self.fi = np.flatnonzero(free)
        self.col = -np.ones(n, np.int64)
        self.col[self.fi] = np.arange(len(self.fi))
        self.d = dirs[self.fi]
        self.t1, self.t2 = _frames(self.d)
        self.scale = _scale(X0, self.st, self.w, self.t1, self.t2)
        self.nf = len(self.fi)
        _check_fits(X0, self.st, self.w, self.t1, self.t2, self.scale, self.fi)
        self.closed = volume is not None
        size = float(np.ptp(X0, axis=0).max())
        # the residuals' scale: |p| counts where p is given, not where it is the volume's unknown
        # (its start)
        self.ref = (0.0 if volume is not None else abs(p)) + abs(T) / size + abs(S) / size**2
        if not self.ref > 0:
            raise ValueError(
                "form_find_linear_weingarten: T = S = 0"
                + ("" if volume is not None else " and p = 0")
                + ": nothing determines the surface"
            )
        self.z0 = np.r_[np.zeros(self.nf), [p] if self.closed else []]

    def shape(self, z):
        """Return the positions at z: the start plus each free node's offset along its direction.

        Parameters
        ----------
        z : numpy.ndarray, shape (nf,) or (nf + 1,)
            The unknowns.

        Returns
        -------
        numpy.ndarray, shape (n, 3)
            The positions (m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.gallery.nets import quad_grid
        >>> m = quad_grid(5, 5)  # the square [-1, 1]^2 (z = 0), 25 nodes, 16 held on its edges
        >>> from weingarten.design.linear_weingarten import LinearWeingartenSystem
        >>> sysm = LinearWeingartenSystem(m.nodes, m.triangles, m.boundary, T=1.0, S=0.0, p=1.0)
        >>> sysm.shape(np.full(9, 0.1))[12].tolist()
        [0.0, 0.0, 0.1]
        """
        X = self.X0.copy()
        X[self.fi] += z[: self.nf, None] * self.d
        return X

    def curvatures(self, z):
        """Return the fitted mean and Gaussian curvatures at the free nodes.

        Parameters
        ----------
        z : numpy.ndarray, shape (nf,) or (nf + 1,)
            The unknowns.

        Returns
        -------
        H : numpy.ndarray, shape (nf,)
            The mean curvatures (1/m), signed with the normal along the direction.
        K : numpy.ndarray, shape (nf,)
            The Gaussian curvatures (1/m^2).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.gallery.nets import quad_grid
        >>> m = quad_grid(5, 5)  # the square [-1, 1]^2 (z = 0), 25 nodes, 16 held on its edges
        >>> from weingarten.design.linear_weingarten import LinearWeingartenSystem
        >>> sysm = LinearWeingartenSystem(m.nodes, m.triangles, m.boundary, T=1.0, S=0.0, p=1.0)
        >>> H, K = sysm.curvatures(np.zeros(9))  # the flat start
        >>> float(np.abs(H).max()), float(np.abs(K).max())
        (0.0, 0.0)
        """
        return _fit_HK(self.shape(z)[self.st], self.w, self.d, self.t1, self.t2, self.scale)

    def pressure(self, z) -> float:
        """Return p at z: its unknown at a prescribed volume, else the given p.

        Parameters
        ----------
        z : numpy.ndarray, shape (nf,) or (nf + 1,)
            The unknowns.

        Returns
        -------
        float
            The pressure (N/m^2).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.gallery.nets import quad_grid
        >>> m = quad_grid(5, 5)  # the square [-1, 1]^2 (z = 0), 25 nodes, 16 held on its edges
        >>> from weingarten.design.linear_weingarten import LinearWeingartenSystem
        >>> sysm = LinearWeingartenSystem(m.nodes, m.triangles, m.boundary, T=1.0, S=0.0, p=1.0)
        >>> sysm.pressure(sysm.z0)
        1.0
        """
        return float(z[self.nf]) if self.closed else self.p

    def residual(self, z):
        """Return the scaled residuals (2TH + 2SK + p) / ref at z, and (V - V0)/V0 when closed.

        Parameters
        ----------
        z : numpy.ndarray, shape (nf,) or (nf + 1,)
            The unknowns.

        Returns
        -------
        numpy.ndarray, shape (nf,) or (nf + 1,)
            The residuals (dimensionless), one per unknown.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.gallery.nets import quad_grid
        >>> m = quad_grid(5, 5)  # the square [-1, 1]^2 (z = 0), 25 nodes, 16 held on its edges
        >>> from weingarten.design.linear_weingarten import LinearWeingartenSystem
        >>> sysm = LinearWeingartenSystem(m.nodes, m.triangles, m.boundary, T=1.0, S=0.0, p=1.0)
        >>> (sysm.residual(sysm.z0) * sysm.ref).round(12).tolist()  # flat: p everywhere
        [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
        """
        X = self.shape(z)
        H, K = _fit_HK(X[self.st], self.w, self.d, self.t1, self.t2, self.scale)
        r = (2 * self.T * H + 2 * self.S * K + self.pressure(z)) / self.ref
        if not self.closed:
            return r
        return np.r_[r, (volume_ref(X, self.tris) - self.volume) / self.volume]

    def jacobian(self, z) -> sps.csr_matrix:
        """Return the exact Jacobian of :meth:`residual`, by the complex step over each stencil.

        Parameters
        ----------
        z : numpy.ndarray, shape (nf,) or (nf + 1,)
            The unknowns.

        Returns
        -------
        scipy.sparse.csr_matrix, shape (nf, nf) or (nf + 1, nf + 1)
            The derivative of the residuals with respect to z (1/m, and 1/(N/m^2) in p's column).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.gallery.nets import quad_grid
        >>> m = quad_grid(5, 5)  # the square [-1, 1]^2 (z = 0), 25 nodes, 16 held on its edges
        >>> from weingarten.design.linear_weingarten import LinearWeingartenSystem
        >>> sysm = LinearWeingartenSystem(m.nodes, m.triangles, m.boundary, T=1.0, S=0.0, p=1.0)
        >>> J = sysm.jacobian(sysm.z0)
        >>> J.shape, J.nnz
        ((9, 9), 41)
        """
        st, w, nf = self.st, self.w, self.nf
        X = self.shape(z)
        Xg = X[st].astype(complex)
        rows, cols, vals = [], [], []
        for k in range(st.shape[1]):
            use = (w[:, k] > 0) & self.free[st[:, k]]
            if not use.any():
                continue
            Xk = Xg.copy()
            Xk[:, k] += 1j * _STEP * self.dirs[st[:, k]]
            H, K = _fit_HK(Xk, w, self.d, self.t1, self.t2, self.scale)
            dr = (2 * self.T * H.imag + 2 * self.S * K.imag) / _STEP / self.ref
            rows.append(np.flatnonzero(use))
            cols.append(self.col[st[use, k]])
            vals.append(dr[use])
        rows, cols, vals = np.concatenate(rows), np.concatenate(cols), np.concatenate(vals)
        J = sps.csr_matrix((vals, (rows, cols)), shape=(nf, nf))
        if not self.closed:
            return J
        Jp = sps.csr_matrix(np.ones((nf, 1)) / self.ref)
        gv = (
            np.einsum("ij,ij->i", volume_gradient_ref(X, self.tris)[self.fi], self.d) / self.volume
        )[None, :]
        return sps.vstack([sps.hstack([J, Jp]), sps.csr_matrix(np.c_[gv, 0.0])]).tocsr()


def form_find_linear_weingarten(
    nodes,
    triangles,
    fixed,
    T: float,
    S: float,
    p: float = 0.0,
    directions=None,
    volume: float | None = None,
    tol: float = 1e-10,
    max_iterations: int = 100,
) -> LinearWeingartenResult:
    """Find the surface through the held nodes with 2TH + 2SK + p = 0 at every free node.

    Newton's method on the residuals (one per free node, and the volume's gap at a prescribed
    volume) with a backtracking line search on their sum of squares.  Stops when the largest
    |residual| is at most ``tol`` relative to |p| + |T| / L + |S| / L^2 (L the net's largest extent;
    |p| left out where p is the volume's unknown; the volume's gap relative to V0).

    Parameters
    ----------
    nodes : array_like, shape (n, 3)
        The start (m): the free nodes move along ``directions`` from there.
    triangles : array_like of int, shape (t, 3)
        The triangles.
    fixed : array_like of bool, shape (n,), or array_like of int
        The held nodes: a mask or indices.
    T : float
        Appendix D's isotropic stress (N/m).
    S : float
        Appendix D's fold tension coefficient (N).
    p : float, default 0.0
        The pressure (N/m^2); at a prescribed volume its start.
    directions : array_like, shape (n, 3), optional
        Each free node's direction of motion (default +z: the surface a graph over its plan; H is
        signed with the normal along it).
    volume : float, optional
        A prescribed enclosed volume (m^3) of a closed, outward-oriented surface, p then being
        found as its multiplier.
    tol : float, default 1e-10
        The tolerance on the largest |residual|, relative to the scale above.
    max_iterations : int, default 100
        The most Newton steps.

    Returns
    -------
    LinearWeingartenResult
        The shape, its residuals, p, the volume and how it converged.

    Raises
    ------
    ValueError
        When the input is not valid (see :class:`LinearWeingartenSystem`).
    RuntimeError
        When it does not converge, with the evaluations, the residual and the worst node.

    Examples
    --------
    A closed icosphere (42 nodes, radius 1 m) inflated to 1.2 times its volume under T = 1 N/m,
    each node moving along its radius; p is found:

    >>> from weingarten.gallery.nets import icosphere
    >>> from weingarten.design.linear_weingarten import form_find_linear_weingarten
    >>> from weingarten.elements.volume import volume_ref
    >>> ico = icosphere(1)
    >>> V0 = 1.2 * volume_ref(ico.nodes, ico.triangles)
    >>> res = form_find_linear_weingarten(ico.nodes, ico.triangles, [], T=1.0, S=0.0,
    ...                                   directions=ico.nodes, volume=V0)
    >>> res.message, round(res.volume / V0, 9), round(res.pressure, 6)
    ('converged', 1.0, 2.05871)
    """
    import time

    from scipy.sparse.linalg import splu

    sysm = LinearWeingartenSystem(nodes, triangles, fixed, T, S, p, directions, volume)
    nf, ref = sysm.nf, sysm.ref
    history = []
    z = sysm.z0.copy()
    t0 = time.perf_counter()
    r = sysm.residual(z)
    phi = float(r @ r)
    its, message = 0, "iteration cap"
    while its < max_iterations:
        if np.abs(r).max() <= tol:
            message = "converged"
            break
        J = sysm.jacobian(z)
        its += 1
        try:  # square: Newton's step
            step = -splu(J.tocsc()).solve(r)
        except (
            RuntimeError
        ):  # exactly singular: Levenberg-Marquardt's step, damped at rounding level
            JT = J.T.tocsc()
            N = (JT @ J).tocsc()
            N = N + sps.diags(1e-12 * N.diagonal().max() * np.ones(N.shape[0]), format="csc")
            step = -splu(N).solve(JT @ r)
        t = 1.0
        while True:  # backtracking on the sum of squares (Newton's step: a descent direction)
            z_new = z + t * step
            try:
                r_new = sysm.residual(z_new)
                phi_new = float(r_new @ r_new)
            except np.linalg.LinAlgError:  # a stencil folded flat by too long a step: shorten it
                phi_new = np.inf
            if not np.isfinite(phi_new):
                phi_new = np.inf
            if phi_new <= (1 - 1e-4 * t) * phi or t < 1e-6:
                break
            t *= 0.5
        if not phi_new < phi:
            message = f"stalled (no decrease along the Newton step at iteration {its})"
            break
        z, r, phi = z_new, r_new, phi_new
        history.append(float(np.abs(r[:nf]).max()) * ref)
    if message == "iteration cap" and np.abs(r).max() <= tol:  # the last step converged
        message = "converged"
    seconds = time.perf_counter() - t0
    X = sysm.shape(z)
    pp = sysm.pressure(z)
    res = np.full(len(X), np.nan)
    res[sysm.fi] = r[:nf] * ref
    worst = int(sysm.fi[np.argmax(np.abs(res[sysm.fi]))])
    vol = volume_ref(X, sysm.tris) if sysm.closed else None
    gap = abs(vol - volume) / volume if sysm.closed else 0.0
    residuals = np.zeros_like(X)
    residuals[sysm.fi] = res[sysm.fi, None] * sysm.d
    relative = float(np.abs(res[sysm.fi]).max()) / ref
    out = LinearWeingartenResult(
        nodes=X,
        residuals=residuals,
        reactions=None,
        converged=message == "converged",
        reason=message,
        iterations=its,
        seconds=seconds,
        residual=max(relative, gap),
        reference_force=ref,
        worst_node=worst,
        resets=0,
        features=(),
        history={"iteration": np.arange(1, len(history) + 1), "residual": np.asarray(history)},
        members={"pressure": pp},
        force_residual=relative,
        constraint_error=gap,
        curvature_residual=res,
        volume=vol,
    )
    if not (out.max_residual <= tol * ref) or gap > tol:
        raise RuntimeError(
            f"form_find_linear_weingarten: not converged after {its} Newton iterations: max |2TH + "
            "2SK + p| = "
            f"{out.max_residual:.3g} N/m^2 at node {worst} (tolerance {tol * ref:.3g}), volume "
            f"gap {gap:.3g}; {message}"
        )
    return out
