"""The paper's closing question: principal stress directions along principal curvature directions.

"In general the principal curvature and principal membrane stress directions
will differ, but in principle they could be made to coincide by adjusting the 'cutting pattern' of
the zero-length spring net."

Per triangle t of a surface (n the triangle's unit normal):

- the membrane stress sigma_t (3 x 3, tangent, N/m) homogenised from the springs on its edges (each
  shared among the triangles on that edge, as :func:`weingarten.measure.triangle_stress`); an
  isotropic stress T (I - n n) is left out: it commutes with every tangent tensor, so it changes no
  principal direction;
- the second fundamental form b_t (3 x 3, tangent, 1/m) of the quadric fitted by least squares to
  the nodes of the 1-rings of its vertices, in its own frame (second-order accurate: the fold angles
  with centroid offsets are not, they see a quad's two triangles as coplanar on any separable
  quadric, a bias that does not fall with h);
- the misalignment c_t = n . axial(sigma b - b sigma) (N/m^2).  For tangent tensors with principal
  values s1 > s2, k1 > k2 and phi the angle from the first principal curvature direction to the
  first principal stress direction (positive about n), c = (s1 - s2)(k1 - k2) sin(2 phi) / 2: zero
  when the directions coincide, and (the measure's point) zero too where either tensor is isotropic,
  so umbilics and isotropic stress need no special case.

:class:`Alignment` is the quantity sqrt(A_t) c_t over the triangles (a Target of 0 is the
area-weighted sum of c^2), differentiated by the complex step over each triangle's stencil (its
vertices' 1-rings) and, directly, in its three springs' q (c is linear in them).  :func:`angles`
reports phi itself, with the triangles where a direction is undefined.

Examples
--------
A hyperbolic paraboloid of springs twice as stiff along x as along y: the principal stress
directions are x and y, the principal curvature directions the diagonals, so phi is near 45 degrees:

>>> import numpy as np
>>> import weingarten as wg
>>> from weingarten.design import solve
>>> from weingarten.gallery.nets import quad_grid
>>> m = quad_grid(5, 5)  # the square [-1, 1]^2, springs along x (family 0) and y (family 1)
>>> X = m.nodes.copy()
>>> X[:, 2] = 0.3 * X[:, 0] * X[:, 1]  # the hyperbolic paraboloid z = 0.3 x y
>>> net = wg.Net(X, springs=m.edges, q=np.where(m.family == 0, 2.0, 1.0)).fix(m.boundary)
>>> eq = solve(net)  # the hypar is the equilibrium; its curvature directions: the diagonals
>>> from weingarten.design.alignment import angles
>>> phi = angles(eq.X, m.triangles, m.edges, net.q)["phi"]
>>> round(float(np.degrees(np.nanmedian(phi))), 1)
44.7
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps

from weingarten.design.goals import Evaluation, Quantity, complex_step
from weingarten.measure import principal


def stencils(tris, springs, n_nodes, rings: int = 1):
    """Return each triangle's stencil of nodes, their weights, its edges' springs and their shares.

    Parameters
    ----------
    tris : array_like of int, shape (t, 3)
        The triangles (i, j, k).
    springs : array_like of int, shape (m, 2)
        The springs' nodes.
    n_nodes : int
        The number of nodes.
    rings : int, default 1
        The stencil: the ``rings``-rings of the triangle's vertices.

    Returns
    -------
    stencil : numpy.ndarray of int, shape (t, m_st)
        Per triangle: its vertices i, j, k first, then every other node of the ``rings``-rings of
        its vertices, padded with repeats of i (m_st the largest stencil).
    weights : numpy.ndarray, shape (t, m_st)
        1, and 0 on the padding.
    edge_springs : numpy.ndarray of int, shape (t, 3)
        The springs on its edges jk, ki, ij (-1: none).
    shares : numpy.ndarray, shape (t, 3)
        1 / the number of triangles on that edge (0 where there is no spring).

    Examples
    --------
    Two triangles sharing the edge 1-2 (spring 1):

    >>> from weingarten.design.alignment import stencils
    >>> st, w, es, sh = stencils([[0, 1, 2], [1, 3, 2]], [[0, 1], [1, 2], [2, 0], [1, 3]], 4)
    >>> st.tolist(), w.tolist()
    ([[0, 1, 2, 3], [1, 3, 2, 0]], [[1.0, 1.0, 1.0, 1.0], [1.0, 1.0, 1.0, 1.0]])
    >>> es.tolist(), sh.tolist()
    ([[1, 2, 0], [-1, 1, 3]], [[0.5, 1.0, 1.0], [0.0, 0.5, 1.0]])
    """
    tris = np.asarray(tris, np.int64)
    t = len(tris)
    rows = np.repeat(np.arange(t), 3)
    T = sps.csr_matrix((np.ones(3 * t), (rows, tris.ravel())), shape=(t, n_nodes))
    E = np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]])
    A = sps.csr_matrix(
        (np.ones(2 * len(E)), (np.r_[E[:, 0], E[:, 1]], np.r_[E[:, 1], E[:, 0]])),
        shape=(n_nodes, n_nodes),
    ) + sps.identity(n_nodes, format="csr")
    R = sps.identity(n_nodes, format="csr")
    for _ in range(rings):
        R = ((R @ A) > 0).astype(float)
    S = ((T @ R) > 0).tocsr()
    S.sort_indices()
    count = np.diff(S.indptr)
    m = int(count.max())
    st = np.repeat(tris[:, :1], m, axis=1)
    w = np.zeros((t, m))
    st[:, :3] = tris
    w[:, :3] = 1.0
    for e in range(t):
        others = np.setdiff1d(S.indices[S.indptr[e] : S.indptr[e + 1]], tris[e], assume_unique=True)
        st[e, 3 : 3 + len(others)] = others
        w[e, 3 : 3 + len(others)] = 1.0
    count = {}
    for i, j in E:
        key = (min(i, j), max(i, j))
        count[key] = count.get(key, 0) + 1
    sp = {
        (min(int(a), int(b)), max(int(a), int(b))): idx
        for idx, (a, b) in enumerate(np.asarray(springs))
    }
    edge_spring = -np.ones((t, 3), np.int64)
    share = np.zeros((t, 3))
    for e, (i, j, k) in enumerate(tris):
        for a, (u, v) in enumerate(((j, k), (k, i), (i, j))):
            key = (min(u, v), max(u, v))
            if key in sp:
                edge_spring[e, a] = sp[key]
                share[e, a] = 1.0 / count[key]
    return st, w, edge_spring, share


def _cross(a, b):
    return np.stack(
        [
            a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1],
            a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2],
            a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0],
        ],
        axis=-1,
    )


def _norm(a):
    return np.sqrt((a * a).sum(-1))  # complex-step safe (no abs)


def tensors(P, w, qe):
    """Return the stress, second fundamental form, normal and area of triangles from their stencils.

    sigma = sum over the edges of qe l l^T / A (l the edge's vector).  b is the second fundamental
    form of the quadric h = h0 + d u + e v + (A u^2 + 2 B u v + C v^2)/2 fitted by least squares to
    the stencil in the triangle's frame (origin its centroid, axes e1 along its first edge, e2, n):
    [[A, B], [B, C]]/sqrt(1 + d^2 + e^2) in (e1, e2) (second order: the slopes d, e are O(h) in the
    triangle's own plane, so the metric's correction is O(h^2) and left out).  Complex inputs are
    carried through (the complex step).

    Parameters
    ----------
    P : numpy.ndarray, shape (t, m, 3)
        The stencils' positions (m), each triangle's vertices first (real or complex).
    w : numpy.ndarray, shape (t, m)
        The stencils' weights (0 on padding).
    qe : numpy.ndarray, shape (t, 3)
        The force density times the share of the springs on the edges jk, ki, ij (N/m; 0:
        none).

    Returns
    -------
    sigma : numpy.ndarray, shape (t, 3, 3)
        The membrane stress (N/m), tangent.
    b : numpy.ndarray, shape (t, 3, 3)
        The second fundamental form (1/m), tangent.
    n : numpy.ndarray, shape (t, 3)
        The unit normals, along (x_j - x_i) x (x_k - x_i).
    A : numpy.ndarray, shape (t,)
        The areas (m^2).

    Examples
    --------
    A level equilateral triangle of circumradius 0.1 m and six more nodes on the paraboloid
    z = (x^2 + y^2) / 2, whose b is the identity on the tangent plane; equal qe give an isotropic
    stress 2 sqrt(3) qe:

    >>> import numpy as np
    >>> from weingarten.design.alignment import tensors
    >>> a = np.radians([90, 210, 330])
    >>> a6 = np.arange(6) * np.pi / 3
    >>> uv = np.r_[0.1 * np.c_[np.cos(a), np.sin(a)], 0.2 * np.c_[np.cos(a6), np.sin(a6)]]
    >>> P = np.c_[uv, 0.5 * (uv**2).sum(1)][None]
    >>> sig, b, n, A = tensors(P, np.ones((1, 9)), np.ones((1, 3)))
    >>> np.abs(b[0]).round(9).tolist()
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]]
    >>> np.diag(sig[0]).round(6).tolist(), n[0].round(9).tolist()
    ([3.464102, 3.464102, 0.0], [0.0, 0.0, 1.0])
    """
    x = [P[:, a] for a in range(3)]
    c = _cross(x[1] - x[0], x[2] - x[0])
    cn = _norm(c)
    n = c / cn[:, None]
    A = cn / 2
    cen = (x[0] + x[1] + x[2]) / 3
    sig = np.zeros(P.shape[:1] + (3, 3), dtype=P.dtype)
    for a, (u, v) in enumerate(((1, 2), (2, 0), (0, 1))):
        l = x[v] - x[u]
        sig = sig + (qe[:, a] / A)[:, None, None] * l[:, :, None] * l[:, None, :]
    e1 = (x[1] - x[0]) / _norm(x[1] - x[0])[:, None]
    e2 = _cross(n, e1)
    D = P - cen[:, None, :]
    u, v, h = ((D * e[:, None, :]).sum(-1) for e in (e1, e2, n))
    scale = np.sqrt((w * (np.real(u) ** 2 + np.real(v) ** 2)).sum(1) / w.sum(1))
    us, vs = u / scale[:, None], v / scale[:, None]
    M = (
        np.stack([np.ones_like(us), us, vs, 0.5 * us * us, us * vs, 0.5 * vs * vs], 2)
        * w[:, :, None]
    )
    G = np.swapaxes(M, 1, 2) @ M
    coef = np.linalg.solve(G, np.swapaxes(M, 1, 2) @ (h * w)[:, :, None])[:, :, 0]
    d, e = coef[:, 1] / scale, coef[:, 2] / scale
    W = np.sqrt(1 + d * d + e * e)
    bA, bB, bC = (coef[:, k] / scale**2 / W for k in (3, 4, 5))
    b = (
        bA[:, None, None] * e1[:, :, None] * e1[:, None, :]
        + bB[:, None, None] * (e1[:, :, None] * e2[:, None, :] + e2[:, :, None] * e1[:, None, :])
        + bC[:, None, None] * e2[:, :, None] * e2[:, None, :]
    )
    return sig, b, n, A


def misalignment(sig, b, n):
    """Return the misalignment c = n . axial(sigma b - b sigma) of stress and curvature.

    c = (s1 - s2)(k1 - k2) sin(2 phi)/2, phi from the first principal curvature direction to the
    first principal stress direction about n.

    Parameters
    ----------
    sig : numpy.ndarray, shape (t, 3, 3)
        The membrane stresses (N/m), tangent.
    b : numpy.ndarray, shape (t, 3, 3)
        The second fundamental forms (1/m), tangent.
    n : numpy.ndarray, shape (t, 3)
        The unit normals.

    Returns
    -------
    numpy.ndarray, shape (t,)
        The misalignment c (N/m^2).

    Examples
    --------
    Principal stresses 2 and 1 N/m along x and y, principal curvatures 1 and 0 1/m along the
    diagonals: phi = -45 degrees, so c = (2 - 1)(1 - 0) sin(-90 degrees) / 2:

    >>> import numpy as np
    >>> from weingarten.design.alignment import misalignment
    >>> sig = np.diag([2.0, 1.0, 0.0])[None]
    >>> d = np.array([1.0, 1.0, 0.0]) / np.sqrt(2)
    >>> b = np.outer(d, d)[None]
    >>> misalignment(sig, b, np.array([[0.0, 0.0, 1.0]])).round(12).tolist()
    [-0.5]
    """
    C = sig @ b - b @ sig
    w = np.stack([C[:, 2, 1] - C[:, 1, 2], C[:, 0, 2] - C[:, 2, 0], C[:, 1, 0] - C[:, 0, 1]], 1) / 2
    return (w * n).sum(-1)


@dataclass
class Alignment(Quantity):
    """The area-weighted misalignment sqrt(A_t) c_t (N/m) of stress and curvature directions.

    Over the triangles whose stencil has 9 nodes or more: the misalignment of the springs'
    principal stress directions and the principal curvature directions (a Target of 0 is
    (1/2) sum A c^2).

    Attributes
    ----------
    tris : array_like of int, shape (t, 3), or None, default None
        The surface's triangles (None: the net's film triangles).
    triangles : array_like of int or None, default None
        A subset of them by index (None: all).
    rings : int, default 1
        The stencils: the ``rings``-rings of each triangle's vertices.
    unit : str
        'N/m'.

    Raises
    ------
    ValueError
        On evaluation, when there are no triangles, or no selected triangle has a stencil of 9
        nodes or more.

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> from weingarten.design import solve
    >>> from weingarten.gallery.nets import quad_grid
    >>> m = quad_grid(5, 5)  # the square [-1, 1]^2, springs along x (family 0) and y (family 1)
    >>> X = m.nodes.copy()
    >>> X[:, 2] = 0.3 * X[:, 0] * X[:, 1]  # the hyperbolic paraboloid z = 0.3 x y
    >>> net = wg.Net(X, springs=m.edges, q=np.where(m.family == 0, 2.0, 1.0)).fix(m.boundary)
    >>> eq = solve(net)  # the hypar is the equilibrium; its curvature directions: the diagonals
    >>> from weingarten.design.alignment import Alignment
    >>> h = Alignment(tris=m.triangles).evaluate(eq).value
    >>> len(h), round(float(0.5 * h @ h), 6)  # 24 of the 32 triangles; (1/2) sum A c^2
    (24, 0.31144)
    """

    tris: object = None
    triangles: object = None
    rings: int = 1
    unit = "N/m"

    def _setup(self, eq):
        import hashlib

        tris = eq.net.triangles if self.tris is None else np.asarray(self.tris, np.int64)
        sel = None if self.triangles is None else np.asarray(self.triangles, np.int64)
        key = hashlib.sha1(
            b"".join(
                np.ascontiguousarray(a).tobytes()
                for a in (tris, eq.net.springs, np.array([self.rings, eq.net.n_nodes]))
                + (() if sel is None else (sel,))
            )
        ).hexdigest()
        if getattr(self, "_key", None) != key:
            if not len(tris):
                raise ValueError(
                    "Alignment: no triangles (give tris, or a net with film triangles)"
                )
            st, w, es, sh = stencils(tris, eq.net.springs, eq.net.n_nodes, self.rings)
            keep = w.sum(1) >= 9  # a quadric (6 unknowns) fitted to 9 nodes or more
            if sel is not None:
                mask = np.zeros(len(tris), bool)
                mask[sel] = True
                keep &= mask
            if not keep.any():
                raise ValueError(
                    "Alignment: no triangle has a stencil of 9 nodes or more among those selected"
                )
            self._data = (st[keep], w[keep], es[keep], sh[keep])
            self._kept = np.flatnonzero(keep)
            self._key = key
        return self._data

    def evaluate(self, eq):
        """Return sqrt(A) c per triangle, differentiated by the complex step over each stencil.

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.

        Returns
        -------
        Evaluation
            The values (N/m), one per triangle kept (in index order); dmu None.

        Raises
        ------
        ValueError
            When there are no triangles, or no selected triangle has a stencil of 9 nodes or more.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import solve
        >>> from weingarten.gallery.nets import quad_grid
        >>> m = quad_grid(5, 5)  # the square [-1, 1]^2, springs along x (family 0) and y (family 1)
        >>> X = m.nodes.copy()
        >>> X[:, 2] = 0.3 * X[:, 0] * X[:, 1]  # the hyperbolic paraboloid z = 0.3 x y
        >>> net = wg.Net(X, springs=m.edges, q=np.where(m.family == 0, 2.0, 1.0)).fix(m.boundary)
        >>> eq = solve(net)  # the hypar is the equilibrium; its curvature directions: the diagonals
        >>> from weingarten.design.alignment import Alignment
        >>> ev = Alignment(tris=m.triangles, triangles=[6]).evaluate(eq)
        >>> ev.value.shape, ev.dx.shape
        ((1,), (1, 75))
        """
        st, w, es, sh = self._setup(eq)
        qe = np.where(es >= 0, eq.net.q[np.maximum(es, 0)] * sh, 0.0)

        def fun(P):
            sig, b, n, A = tensors(P, w, qe)
            return np.sqrt(A) * misalignment(sig, b, n)

        v, dx = complex_step(fun, eq.X, st)
        return Evaluation(v, dx)

    def direct(self, eq, field):
        """Return d(sqrt(A) c)/dq at fixed x: c is linear in each spring's q (its stress is).

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.
        field : str
            The field's name.

        Returns
        -------
        scipy.sparse.csr_matrix, shape (r, m), or None
            The derivative (one row per triangle kept, nonzero in the springs on its edges); None
            for any field but 'q'.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import solve
        >>> from weingarten.gallery.nets import quad_grid
        >>> m = quad_grid(5, 5)  # the square [-1, 1]^2, springs along x (family 0) and y (family 1)
        >>> X = m.nodes.copy()
        >>> X[:, 2] = 0.3 * X[:, 0] * X[:, 1]  # the hyperbolic paraboloid z = 0.3 x y
        >>> net = wg.Net(X, springs=m.edges, q=np.where(m.family == 0, 2.0, 1.0)).fix(m.boundary)
        >>> eq = solve(net)  # the hypar is the equilibrium; its curvature directions: the diagonals
        >>> from weingarten.design.alignment import Alignment
        >>> d = Alignment(tris=m.triangles).direct(eq, "q")
        >>> d.shape, Alignment(tris=m.triangles).direct(eq, "loads") is None
        ((24, 40), True)
        """
        if field != "q":
            return None
        st, w, es, sh = self._setup(eq)
        P = eq.X[st]
        rows, cols, vals = [], [], []
        for a in range(3):
            qe = np.zeros(es.shape)
            qe[:, a] = sh[:, a]
            sig, b, n, A = tensors(P, w, qe)
            d = np.sqrt(A) * misalignment(sig, b, n)
            ok = es[:, a] >= 0
            rows.append(np.flatnonzero(ok))
            cols.append(es[ok, a])
            vals.append(d[ok])
        return sps.csr_matrix(
            (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
            shape=(len(st), len(eq.net.q)),
        )


def angles(X, tris, springs, q, anisotropy: float = 1e-2, rings: int = 1) -> dict:
    """Return the angle phi between principal stress and curvature directions per triangle.

    Per triangle whose stencil has 9 nodes or more: the angle phi (rad, 0..pi/4) between the
    springs' principal stress directions and the nearest principal curvature direction, its area,
    and where a direction is undefined (|s1 - s2| or |k1 - k2| below ``anisotropy`` times its median
    over the surface: isotropic stress or an umbilic): phi is NaN there.

    Parameters
    ----------
    X : array_like, shape (n, 3)
        The positions (m).
    tris : array_like of int, shape (t, 3)
        The surface's triangles.
    springs : array_like of int, shape (m, 2)
        The springs.
    q : array_like, shape (m,)
        Their force densities (N/m).
    anisotropy : float, default 1e-2
        The relative principal gap below which a direction is undefined.
    rings : int, default 1
        The stencils: the ``rings``-rings of each triangle's vertices.

    Returns
    -------
    dict
        Over the triangles kept: 'triangles' (their indices), 'phi' (rad, NaN where undefined),
        'area' (m^2), 'undefined' (bool), 'c' (the misalignment, N/m^2), 'stress_gap' (|s1 - s2|,
        N/m), 'curvature_gap' (|k1 - k2|, 1/m), 'stress' (N/m) and 'curvature' (1/m) (the
        principal values, shape (r, 2)).

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> from weingarten.design import solve
    >>> from weingarten.gallery.nets import quad_grid
    >>> m = quad_grid(5, 5)  # the square [-1, 1]^2, springs along x (family 0) and y (family 1)
    >>> X = m.nodes.copy()
    >>> X[:, 2] = 0.3 * X[:, 0] * X[:, 1]  # the hyperbolic paraboloid z = 0.3 x y
    >>> net = wg.Net(X, springs=m.edges, q=np.where(m.family == 0, 2.0, 1.0)).fix(m.boundary)
    >>> eq = solve(net)  # the hypar is the equilibrium; its curvature directions: the diagonals
    >>> from weingarten.design.alignment import angles
    >>> out = angles(eq.X, m.triangles, m.edges, net.q)
    >>> len(out["triangles"]), bool(out["undefined"].any())
    (24, False)
    >>> round(float(np.degrees(out["phi"][out["triangles"] == 6][0])), 6)
    45.0
    """
    X = np.asarray(X, float)
    st, w, es, sh = stencils(tris, springs, len(X), rings)
    keep = w.sum(1) >= 9
    st, w, es, sh = st[keep], w[keep], es[keep], sh[keep]
    qe = np.where(es >= 0, np.asarray(q, float)[np.maximum(es, 0)] * sh, 0.0)
    sig, b, n, A = tensors(X[st], w, qe)
    vs, ds = principal(sig, n)
    vb, db = principal(b, n)
    cosang = np.abs(np.einsum("ij,ij->i", ds[:, 0], db[:, 0]))
    phi = np.arccos(np.clip(cosang, 0, 1))
    phi = np.minimum(phi, np.pi / 2 - phi)
    s_gap, k_gap = np.abs(vs[:, 0] - vs[:, 1]), np.abs(vb[:, 0] - vb[:, 1])
    undefined = (s_gap < anisotropy * np.median(s_gap)) | (k_gap < anisotropy * np.median(k_gap))
    return {
        "triangles": np.flatnonzero(keep),
        "phi": np.where(undefined, np.nan, phi),
        "area": A,
        "undefined": undefined,
        "c": misalignment(sig, b, n),
        "stress_gap": s_gap,
        "curvature_gap": k_gap,
        "stress": vs,
        "curvature": vb,
    }
