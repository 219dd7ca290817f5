"""Discrete measurements on a relaxed net, for holding it to the closed forms of ``derivations/``.

The functions::

    quad_metric          a_11, a_22, a_12 of each quadrilateral cell of a coordinate net (per unit
                         parameter step), and its diagonal lengths: (3), (9), (10)
    quad_cell_stress     the membrane stress of each cell of zero-length springs and its principal
                         stress product P (claim discrete-zls-cell-product: P = q^2)
    triangle_stress      the homogenised membrane stress of triangles or patches of triangles from
                         spring forces plus isotropic film stress: (12)
    principal            principal values and directions of (c, 3, 3) tangent tensors; M and P
    curvature            per-node mean and Gaussian curvature, principal curvatures and directions,
                         from a quadric fitted over each node's two-ring (second order on smooth
                         meshes); sign convention of derivations/: H = -1/R on a sphere with outward
                         normal
    grid_forms           a_ab, b_ab at the cells of a structured (i, j) grid, per unit index
                         step; the geodesic torsion b_12 / sqrt(a_11 a_22) of the coordinate
                         lines (Joachimsthal)
    weingarten_residual  2TH + 2SK + p (Appendix D)
    direction_angle      angle between two tangent line fields (modulo pi)
    trace_lines          streamlines of a tangent line field across a triangulated surface
                         (principal-stress trajectories)

Units: positions m, stresses N/m, curvatures 1/m.

Examples
--------
>>> import numpy as np
>>> X = np.array([[0, 0, 0], [2, 0, 0], [2, 1, 0], [0, 1, 0]], float)  # a 2 m x 1 m cell
>>> quads = np.array([[0, 1, 2, 3]])
>>> from weingarten.measure import quad_cell_stress
>>> sigma, P = quad_cell_stress(X, quads, q=3.0)
>>> P.round(6).tolist()  # P = q^2
[9.0]
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp


def quad_metric(X, quads, h1: float = 1.0, h2: float = 1.0) -> dict:
    """Return a_11, a_22, a_12 at each quadrilateral cell, and its diagonals.

    The cells are quads (c, 4) = (p0, p1, p2, p3): p0-p1 and p3-p2 along theta1 (step h1), p0-p3 and
    p1-p2 along theta2 (step h2).  The metric comes from the cell's mid-line vectors a1 = r_,1,
    a2 = r_,2 (second order at the cell centre); (3), (9), (10).

    Parameters
    ----------
    X : array_like, shape (n, 3)
        The positions (m).
    quads : numpy.ndarray of int, shape (c, 4)
        The cells' corners (p0, p1, p2, p3).
    h1, h2 : float, default 1.0
        The parameter steps along theta1 and theta2.

    Returns
    -------
    dict
        ``a11``, ``a22``, ``a12`` (c,): the metric (m^2 per unit theta^2); ``d02``, ``d13`` (c,):
        the diagonals' lengths (m); ``a1``, ``a2`` (c, 3): the mid-line vectors (m per unit theta).

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0, 0, 0], [2, 0, 0], [2, 1, 0], [0, 1, 0]], float)  # a 2 m x 1 m cell
    >>> quads = np.array([[0, 1, 2, 3]])
    >>> from weingarten.measure import quad_metric
    >>> m = quad_metric(X, quads)
    >>> m["a11"], m["a22"], m["a12"], m["d02"].round(6)
    (array([4.]), array([1.]), array([0.]), array([2.236068]))
    >>> quad_metric(X, quads, h1=2.0)["a11"]
    array([1.])
    """
    X = np.asarray(X, float)
    p0, p1, p2, p3 = (X[quads[:, k]] for k in range(4))
    a1 = 0.5 * ((p1 - p0) + (p2 - p3)) / h1
    a2 = 0.5 * ((p3 - p0) + (p2 - p1)) / h2
    return {
        "a11": np.einsum("ij,ij->i", a1, a1),
        "a22": np.einsum("ij,ij->i", a2, a2),
        "a12": np.einsum("ij,ij->i", a1, a2),
        "d02": np.linalg.norm(p2 - p0, axis=1),
        "d13": np.linalg.norm(p3 - p1, axis=1),
        "a1": a1,
        "a2": a2,
    }


def quad_cell_stress(X, quads, q):
    """Return the membrane stress of cells of zero-length springs, and its stress product P.

    The cells are quads (c, 4) = (p0, p1, p2, p3) counter-clockwise, the edges p0-p1 and p3-p2 along
    theta1, p0-p3 and p1-p2 along theta2; sigma = q (a1 a1 + a2 a2) / |a1 x a2| from the cell's
    mid-line vectors (claim discrete-zls-cell-product: P = q^2).

    Parameters
    ----------
    X : array_like, shape (n, 3)
        The positions (m).
    quads : numpy.ndarray of int, shape (c, 4)
        The cells' corners (p0, p1, p2, p3).
    q : float or array_like, shape (c,)
        The springs' tension coefficient (N/m), one or one per cell.

    Returns
    -------
    sigma : numpy.ndarray, shape (c, 3, 3)
        The stress tensor of each cell (N/m).
    P : numpy.ndarray, shape (c,)
        Its principal stress product (N^2/m^2).

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0, 0, 0], [2, 0, 0], [2, 1, 0], [0, 1, 0]], float)  # a 2 m x 1 m cell
    >>> quads = np.array([[0, 1, 2, 3]])
    >>> from weingarten.measure import quad_cell_stress
    >>> sigma, P = quad_cell_stress(X, quads, 1.0)
    >>> sigma[0].diagonal().tolist(), P.tolist()
    ([2.0, 0.5, 0.0], [1.0])
    """
    X = np.asarray(X, float)
    p0, p1, p2, p3 = (X[quads[:, k]] for k in range(4))
    a1 = 0.5 * ((p1 - p0) + (p2 - p3))
    a2 = 0.5 * ((p3 - p0) + (p2 - p1))
    c = np.cross(a1, a2)
    cn = np.linalg.norm(c, axis=1)
    q = np.broadcast_to(np.asarray(q, float), (len(quads),))
    sig = (
        q[:, None, None]
        * (a1[:, :, None] * a1[:, None, :] + a2[:, :, None] * a2[:, None, :])
        / cn[:, None, None]
    )
    return sig, invariants(sig)[1]


def invariants(sig):
    """Return (M, P) of tangent tensors: the mean stress and the product of the principal values.

    M = trace / 2; P = the second invariant (tr^2 - tr sigma^2)/2, the product of the two in-plane
    principal values.

    Parameters
    ----------
    sig : numpy.ndarray, shape (c, 3, 3)
        The tensors (N/m), tangent to the surface.

    Returns
    -------
    M : numpy.ndarray, shape (c,)
        The mean stress (N/m).
    P : numpy.ndarray, shape (c,)
        The stress product (N^2/m^2).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.measure import invariants
    >>> invariants(np.diag([2.0, 0.5, 0.0])[None])
    (array([1.25]), array([1.]))
    """
    tr = np.trace(sig, axis1=1, axis2=2)
    tr2 = np.einsum("cij,cji->c", sig, sig)
    return 0.5 * tr, 0.5 * (tr * tr - tr2)


def _triangle_normals(X, tris):
    c = np.cross(X[tris[:, 1]] - X[tris[:, 0]], X[tris[:, 2]] - X[tris[:, 0]])
    A = 0.5 * np.linalg.norm(c, axis=1)
    return c / (2 * A[:, None]), A


def triangle_stress(X, tris, springs=None, q=None, T=None, groups=None):
    """Return the homogenised membrane stress of groups of triangles (default: each triangle alone).

    (12)::

        sigma_G = [sum over springs e on the edges of G's triangles of (share of e in G) q_e l_e l_e
                   + sum_t T_t A_t (I - n_t n_t)] / sum_t A_t,

    each spring shared equally among the triangles on its edge (springs that are no triangle's edge
    are ignored).

    Parameters
    ----------
    X : array_like, shape (n, 3)
        The positions (m).
    tris : array_like, shape (t, 3)
        The triangles.
    springs : array_like, shape (m, 2), optional
        The springs.
    q : float or array_like, shape (m,), optional
        Their tension coefficients (N/m), with springs.
    T : float or array_like, shape (t,), optional
        The triangles' isotropic stress (N/m).
    groups : list of array_like, optional
        Triangle index arrays, one per group.

    Returns
    -------
    numpy.ndarray, shape (g, 3, 3)
        The stress of each group (N/m); (t, 3, 3), one per triangle, without groups.

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0, 0, 0], [2, 0, 0], [2, 1, 0], [0, 1, 0]], float)  # a 2 m x 1 m cell
    >>> quads = np.array([[0, 1, 2, 3]])
    >>> from weingarten.measure import triangle_stress
    >>> tris = np.array([[0, 1, 2], [0, 2, 3]])
    >>> triangle_stress(X, tris, T=1.0)[0].diagonal().tolist()  # a film alone: T (I - n n)
    [1.0, 1.0, 0.0]
    >>> s = triangle_stress(X, tris, springs=[[0, 2]], q=1.0, T=1.0, groups=[[0, 1]])
    >>> s[0].round(6).tolist()  # the diagonal spring's q l l over the cell's area, plus T
    [[3.0, 1.0, 0.0], [1.0, 1.5, 0.0], [0.0, 0.0, 0.0]]
    """
    X = np.asarray(X, float)
    tris = np.asarray(tris, np.int64)
    nt = len(tris)
    n, A = _triangle_normals(X, tris)
    per = np.zeros((nt, 3, 3))
    if T is not None:
        T = np.broadcast_to(np.asarray(T, float), (nt,))
        per += (T * A)[:, None, None] * (np.eye(3)[None] - n[:, :, None] * n[:, None, :])
    if springs is not None and len(springs):
        springs = np.asarray(springs, np.int64)
        q = np.broadcast_to(np.asarray(q, float), (len(springs),))
        te = np.sort(np.concatenate([tris[:, [a, (a + 1) % 3]] for a in range(3)]), axis=1)
        owner = np.tile(np.arange(nt), 3)
        key = te[:, 0] * (len(X) + 1) + te[:, 1]
        s = np.sort(springs, axis=1)
        skey = s[:, 0] * (len(X) + 1) + s[:, 1]
        order = np.argsort(skey)
        pos = np.searchsorted(skey[order], key)
        pos = np.minimum(pos, len(skey) - 1)
        hit = skey[order][pos] == key
        e_of = np.where(hit, order[pos], -1)
        share = np.bincount(e_of[hit], minlength=len(springs)).astype(float)
        l = X[springs[:, 1]] - X[springs[:, 0]]
        ll = q[:, None, None] * l[:, :, None] * l[:, None, :]
        k = np.flatnonzero(hit)
        np.add.at(per, owner[k], ll[e_of[k]] / share[e_of[k]][:, None, None])
    if groups is None:
        return per / A[:, None, None]
    return np.stack([per[g].sum(axis=0) / A[g].sum() for g in groups])


def cut_force(net, X, inside, groups=("films", "folds")) -> np.ndarray:
    """Return the force that the rest of the net exerts on the nodes ``inside`` through groups.

    The sum of those groups' nodal forces over the inside nodes.  The members entirely inside add
    nothing (a film triangle's and a fold's forces sum to zero), so this is the force transmitted
    across the cut, from which a stress resultant is read (N/m, divided by the cut's length).

    Parameters
    ----------
    net : Net
        The net.
    X : array_like, shape (n, 3)
        The positions (m).
    inside : array_like
        The inside nodes: a boolean mask (n,) or indices.
    groups : tuple of str, default ("films", "folds")
        The groups whose members transmit the force (those the net does not have are skipped).

    Returns
    -------
    numpy.ndarray, shape (3,)
        The force (N).

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0.2]])
    >>> tris = np.array([[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]])  # a pyramid, apex 4
    >>> from weingarten.net import Net
    >>> from weingarten.measure import cut_force
    >>> film = Net(X, triangles=tris, triangle_stress=1.0)
    >>> cut_force(film, X, [4]).round(6).tolist()  # the film pulls the apex down
    [0.0, 0.0, -0.742781]
    >>> cut_force(film, X, np.ones(5, bool)).round(6).tolist()  # every member inside
    [0.0, 0.0, 0.0]
    """
    F = sum(net.groups[g].forces_ref(X) for g in groups if g in net.groups)
    return np.asarray(F)[inside].sum(axis=0)


def principal(sig, normals=None):
    """Return the principal values (descending) and directions of tangent tensors.

    The eigenvector of the smallest |eigenvalue| (the normal) is left out, or, where normals are
    given, the eigenvector most nearly along the normal.

    Parameters
    ----------
    sig : numpy.ndarray, shape (c, 3, 3)
        The symmetric tensors (e.g. stresses, N/m).
    normals : numpy.ndarray, shape (c, 3), optional
        The surface's normals.

    Returns
    -------
    values : numpy.ndarray, shape (c, 2)
        The in-plane principal values, descending.
    directions : numpy.ndarray, shape (c, 2, 3)
        Their unit directions (up to sign).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.measure import principal
    >>> values, directions = principal(np.diag([0.5, 2.0, 0.0])[None])
    >>> values.tolist(), np.abs(directions).tolist()
    ([[2.0, 0.5]], [[[0.0, 1.0, 0.0], [1.0, 0.0, 0.0]]])
    """
    w, V = np.linalg.eigh(sig)
    if normals is None:
        drop = np.argmin(np.abs(w), axis=1)
    else:
        drop = np.argmax(np.abs(np.einsum("cij,ci->cj", V, normals)), axis=1)
    keep = np.array([[1, 2], [0, 2], [0, 1]])[drop]
    vals = np.take_along_axis(w, keep, 1)
    vecs = np.stack([V[np.arange(len(w)), :, keep[:, k]] for k in range(2)], 1)
    o = np.argsort(-vals, axis=1)
    return np.take_along_axis(vals, o, 1), np.take_along_axis(vecs, o[:, :, None], 1)


def vertex_normals(X, tris):
    """Return area-weighted vertex normals (orientation from the triangles' (x_j-x_i) x (x_k-x_i)).

    Parameters
    ----------
    X : numpy.ndarray, shape (n, 3)
        The positions (m).
    tris : numpy.ndarray of int, shape (t, 3)
        The triangles.

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        The unit normals (zero at nodes on no triangle).

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0.2]])
    >>> tris = np.array([[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]])  # a pyramid, apex 4
    >>> from weingarten.measure import vertex_normals
    >>> N = vertex_normals(X, tris)
    >>> N[4].tolist(), N[0].round(5).tolist()
    ([0.0, 0.0, 1.0], [-0.19245, -0.19245, 0.96225])
    """
    c = np.cross(X[tris[:, 1]] - X[tris[:, 0]], X[tris[:, 2]] - X[tris[:, 0]])
    N = np.zeros_like(X)
    for k in range(3):
        np.add.at(N, tris[:, k], c)
    nn = np.linalg.norm(N, axis=1)
    nn[nn == 0] = 1.0
    return N / nn[:, None]


def _rings(tris, n, rings):
    e = np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]])
    Adj = sp.coo_matrix(
        (np.ones(2 * len(e)), (np.r_[e[:, 0], e[:, 1]], np.r_[e[:, 1], e[:, 0]])), shape=(n, n)
    ).tocsr()
    Adj.data[:] = 1.0
    R = Adj.copy()
    for _ in range(rings - 1):
        R = R + R @ Adj
    R = R.tocsr()
    R.data[:] = 1.0
    return R


_CURVATURE_CACHE: dict = {}


def _digest(*arrays) -> bytes:
    import hashlib

    h = hashlib.blake2b(digest_size=16)
    for a in arrays:
        a = np.ascontiguousarray(a)
        h.update(str((a.dtype, a.shape)).encode())
        h.update(a.tobytes())
    return h.digest()


def curvature(X, tris, rings: int = 2, normals=None, block: int = 65536) -> dict:
    """Return :func:`curvature_fit`, computed once per input.

    A scene's checks and its output fields ask for the same positions' curvature, and the second
    call returns copies of the first's arrays (one entry is kept, keyed by a hash of the inputs).

    Parameters
    ----------
    X : array_like, shape (n, 3)
        The positions (m).
    tris : array_like, shape (t, 3)
        The triangles.
    rings : int, default 2
        The neighbourhood fitted: the nodes within this many edges.
    normals : array_like, shape (n, 3), optional
        The nodes' normals, the fits' h axes (default: :func:`vertex_normals`).
    block : int, default 65536
        Nodes per vectorised block (:func:`curvature_fit`).

    Returns
    -------
    dict
        ``H``, ``K``, ``k1``, ``k2`` (n,): mean and Gaussian curvature (1/m, 1/m^2) and the
        principal curvatures, k1 >= k2 (1/m); ``d1``, ``d2`` (n, 3): their directions (unit, up to
        sign); ``normal`` (n, 3): the normals used; ``ok`` (n,): False where the neighbourhood has
        fewer than 6 nodes (H etc. are NaN there).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.topology import triangulate
    >>> u = np.linspace(-0.5, 0.5, 5)
    >>> x, y = (a.ravel() for a in np.meshgrid(u, u, indexing="ij"))
    >>> X = np.c_[x, y, np.sqrt(4.0 - x**2 - y**2)]  # a cap of the sphere R = 2 m, 5 x 5 nodes
    >>> quads = [[5 * i + j, 5 * i + j + 5, 5 * i + j + 6, 5 * i + j + 1]
    ...          for i in range(4) for j in range(4)]
    >>> _, T, _ = triangulate(X, quads)
    >>> from weingarten.measure import curvature
    >>> c = curvature(X, T)
    >>> round(float(c["H"][12]), 3), round(float(c["K"][12]), 3)  # -1/R and 1/R^2 at the centre
    (-0.507, 0.257)
    """
    X = np.asarray(X, float)
    tris = np.asarray(tris, np.int64)
    key = _digest(
        X, tris, np.asarray(rings), np.zeros(0) if normals is None else np.asarray(normals, float)
    )
    if key not in _CURVATURE_CACHE:
        _CURVATURE_CACHE.clear()
        _CURVATURE_CACHE[key] = curvature_fit(X, tris, rings, normals, block)
    return {k: v.copy() for k, v in _CURVATURE_CACHE[key].items()}


def curvature_fit(X, tris, rings: int = 2, normals=None, block: int = 65536) -> dict:
    """Return per-node curvature from a quadric fitted to each node's neighbourhood.

    The quadric h = d u + e v + (A u^2 + 2 B u v + C v^2)/2 is fitted by least squares to the node's
    ``rings``-ring in its tangent frame (u, v, h); then the Monge-patch forms
    I = [[1+d^2, de], [de, 1+e^2]], II = [[A, B], [B, C]]/sqrt(1+d^2+e^2) give H = tr(I^-1 II)/2,
    K = det II / det I, kappa1 >= kappa2 and their directions (unit, 3-D).  Sign convention of
    ``derivations/``: H = -1/R on a sphere with outward normal.

    Vectorised over blocks of nodes (neighbourhoods padded to the largest, the padding weighted 0;
    the 5 x 5 normal equations of the scaled fit solved together; nodes whose fit is rank-deficient
    or ill-conditioned take lstsq on their own rows, the minimum-norm solution, as
    :func:`curvature_ref` does); :func:`curvature_ref` is the loop it is tested against.

    Parameters
    ----------
    X : array_like, shape (n, 3)
        The positions (m).
    tris : array_like, shape (t, 3)
        The triangles.
    rings : int, default 2
        The neighbourhood fitted: the nodes within this many edges.
    normals : array_like, shape (n, 3), optional
        The nodes' normals, the fits' h axes (default: :func:`vertex_normals`).
    block : int, default 65536
        The number of nodes fitted together.

    Returns
    -------
    dict
        ``H``, ``K``, ``k1``, ``k2`` (n,): mean and Gaussian curvature (1/m, 1/m^2) and the
        principal curvatures, k1 >= k2 (1/m); ``d1``, ``d2`` (n, 3): their directions (unit, up to
        sign); ``normal`` (n, 3): the normals used; ``ok`` (n,): False where the neighbourhood has
        fewer than 6 nodes (H etc. are NaN there).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.topology import triangulate
    >>> u = np.linspace(-0.5, 0.5, 5)
    >>> x, y = (a.ravel() for a in np.meshgrid(u, u, indexing="ij"))
    >>> X = np.c_[x, y, np.sqrt(4.0 - x**2 - y**2)]  # a cap of the sphere R = 2 m, 5 x 5 nodes
    >>> quads = [[5 * i + j, 5 * i + j + 5, 5 * i + j + 6, 5 * i + j + 1]
    ...          for i in range(4) for j in range(4)]
    >>> _, T, _ = triangulate(X, quads)
    >>> from weingarten.measure import curvature_fit
    >>> c = curvature_fit(X, T)
    >>> int(c["ok"].sum()), round(float(c["k1"][12]), 3), round(float(c["k2"][12]), 3)
    (21, -0.507, -0.507)
    """
    X = np.asarray(X, float)
    tris = np.asarray(tris, np.int64)
    n = len(X)
    N = vertex_normals(X, tris) if normals is None else np.asarray(normals, float)
    R = _rings(tris, n, rings)
    R.setdiag(0)
    R.eliminate_zeros()
    R = R.tocsr()
    R.sort_indices()
    count = np.diff(R.indptr)
    out = {k: np.full(n, np.nan) for k in ("H", "K", "k1", "k2")}
    out["d1"] = np.full((n, 3), np.nan)
    out["d2"] = np.full((n, 3), np.nan)
    out["normal"] = N
    ok = count >= 6
    todo = np.flatnonzero(ok)
    for s0 in range(0, len(todo), block):
        I_ = todo[s0 : s0 + block]
        m = int(count[I_].max())
        pos = np.arange(m)[None, :]
        valid = pos < count[I_][:, None]
        idx = np.where(
            valid, R.indices[np.minimum(R.indptr[I_][:, None] + pos, len(R.indices) - 1)], 0
        )
        nv = N[I_]
        ref = np.where((np.abs(nv[:, 0]) < 0.9)[:, None], [1.0, 0, 0], [0, 1.0, 0])
        t1 = np.cross(nv, ref)
        t1 /= np.linalg.norm(t1, axis=1)[:, None]
        t2 = np.cross(nv, t1)
        D = X[idx] - X[I_][:, None, :]
        u, v, h = ((D @ t[:, :, None])[:, :, 0] for t in (t1, t2, nv))
        w = valid.astype(float)
        scale = np.sqrt((w * (u * u + v * v)).sum(axis=1) / count[I_])
        us, vs = u / scale[:, None], v / scale[:, None]
        M = np.stack([us, vs, 0.5 * us * us, us * vs, 0.5 * vs * vs], 2) * w[:, :, None]
        Mt = M.transpose(0, 2, 1)
        G = Mt @ M
        rhs = Mt @ (h * w)[:, :, None]
        # nodes whose fit is rank-deficient or ill-conditioned (e.g. neighbours on two lines) take
        # lstsq on their own rows, as curvature_ref does (its minimum-norm solution); the rest the
        # normal equations together
        sv = np.linalg.svd(G, compute_uv=False)
        weak = ~(sv[:, -1] > 1e-10 * sv[:, 0])
        coef = np.zeros((len(I_), 5))
        good = ~weak
        if good.any():
            coef[good] = np.linalg.solve(G[good], rhs[good])[:, :, 0]
        for k in np.flatnonzero(weak):
            rows = valid[k]
            coef[k] = np.linalg.lstsq(M[k][rows], h[k][rows], rcond=None)[0]
        d, e = coef[:, 0] / scale, coef[:, 1] / scale
        A, B, C = (coef[:, k] / scale**2 for k in (2, 3, 4))
        W = np.sqrt(1 + d * d + e * e)
        i11, i12, i22 = 1 + d * d, d * e, 1 + e * e
        b11, b12, b22 = A / W, B / W, C / W
        det_i = i11 * i22 - i12 * i12
        s11, s12 = (i22 * b11 - i12 * b12) / det_i, (i22 * b12 - i12 * b22) / det_i  # S = I^-1 II
        s21, s22 = (i11 * b12 - i12 * b11) / det_i, (i11 * b22 - i12 * b12) / det_i
        H = 0.5 * (s11 + s22)
        K = (b11 * b22 - b12 * b12) / det_i
        root = np.sqrt(np.maximum(H * H - (s11 * s22 - s12 * s21), 0.0))
        k1, k2 = H + root, H - root
        ru, rv = t1 + d[:, None] * nv, t2 + e[:, None] * nv
        dirs = []
        for kk in (k1, k2):
            a = np.stack(
                [s12, kk - s11], 1
            )  # (S - k I) v = 0, from either row, the better conditioned
            b = np.stack([kk - s22, s21], 1)
            V = np.where((np.linalg.norm(a, axis=1) >= np.linalg.norm(b, axis=1))[:, None], a, b)
            flat = np.linalg.norm(V, axis=1) <= 1e-300  # umbilic: any direction; the frame's own
            V[flat] = [1.0, 0.0] if kk is k1 else [0.0, 1.0]
            dvec = V[:, :1] * ru + V[:, 1:] * rv
            dirs.append(dvec / np.linalg.norm(dvec, axis=1)[:, None])
        out["H"][I_], out["K"][I_], out["k1"][I_], out["k2"][I_] = H, K, k1, k2
        out["d1"][I_], out["d2"][I_] = dirs
    out["ok"] = ok
    return out


def curvature_ref(X, tris, rings: int = 2, normals=None) -> dict:
    """Return per-node curvature by the obvious loop over nodes: the reference of :func:`curvature`.

    One numpy lstsq per node: the quadric h = d u + e v + (A u^2 + 2 B u v + C v^2)/2 fitted by
    least squares to the node's ``rings``-ring in its tangent frame (u, v, h), then the Monge-patch
    forms I = [[1+d^2, de], [de, 1+e^2]], II = [[A, B], [B, C]]/sqrt(1+d^2+e^2): H = tr(I^-1 II)/2,
    K = det II / det I, kappa1 >= kappa2 and their directions (unit, 3-D).

    Parameters
    ----------
    X : array_like, shape (n, 3)
        The positions (m).
    tris : array_like, shape (t, 3)
        The triangles.
    rings : int, default 2
        The neighbourhood fitted: the nodes within this many edges.
    normals : array_like, shape (n, 3), optional
        The nodes' normals, the fits' h axes (default: :func:`vertex_normals`).

    Returns
    -------
    dict
        ``H``, ``K``, ``k1``, ``k2`` (n,): mean and Gaussian curvature (1/m, 1/m^2) and the
        principal curvatures, k1 >= k2 (1/m); ``d1``, ``d2`` (n, 3): their directions (unit, up to
        sign); ``normal`` (n, 3): the normals used; ``ok`` (n,): False where the neighbourhood has
        fewer than 6 nodes (H etc. are NaN there).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.topology import triangulate
    >>> u = np.linspace(-0.5, 0.5, 5)
    >>> x, y = (a.ravel() for a in np.meshgrid(u, u, indexing="ij"))
    >>> X = np.c_[x, y, np.sqrt(4.0 - x**2 - y**2)]  # a cap of the sphere R = 2 m, 5 x 5 nodes
    >>> quads = [[5 * i + j, 5 * i + j + 5, 5 * i + j + 6, 5 * i + j + 1]
    ...          for i in range(4) for j in range(4)]
    >>> _, T, _ = triangulate(X, quads)
    >>> from weingarten.measure import curvature_fit, curvature_ref
    >>> ref, fit = curvature_ref(X, T), curvature_fit(X, T)
    >>> bool(np.allclose(ref["H"], fit["H"], equal_nan=True))
    True
    """
    X = np.asarray(X, float)
    tris = np.asarray(tris, np.int64)
    n = len(X)
    N = vertex_normals(X, tris) if normals is None else np.asarray(normals, float)
    R = _rings(tris, n, rings)
    out = {k: np.full(n, np.nan) for k in ("H", "K", "k1", "k2")}
    out["d1"] = np.full((n, 3), np.nan)
    out["d2"] = np.full((n, 3), np.nan)
    out["normal"] = N
    ok = np.zeros(n, bool)
    for i in range(n):
        nb = R.indices[R.indptr[i] : R.indptr[i + 1]]
        nb = nb[nb != i]
        if len(nb) < 6:
            continue
        nv = N[i]
        t1 = np.cross(nv, [1.0, 0, 0] if abs(nv[0]) < 0.9 else [0, 1.0, 0])
        t1 /= np.linalg.norm(t1)
        t2 = np.cross(nv, t1)
        D = X[nb] - X[i]
        u, v, h = D @ t1, D @ t2, D @ nv
        M = np.stack([u, v, 0.5 * u * u, u * v, 0.5 * v * v], 1)
        scale = np.sqrt(np.mean(u * u + v * v))
        Ms = M / np.array([scale, scale, scale**2, scale**2, scale**2])
        coef, *_ = np.linalg.lstsq(Ms, h, rcond=None)
        d, e, A, B, C = coef / np.array([scale, scale, scale**2, scale**2, scale**2])
        W = np.sqrt(1 + d * d + e * e)
        I = np.array([[1 + d * d, d * e], [d * e, 1 + e * e]])
        II = np.array([[A, B], [B, C]]) / W
        S = np.linalg.solve(I, II)
        w, V = np.linalg.eig(S)
        w, V = w.real, V.real
        o = np.argsort(-w)
        w, V = w[o], V[:, o]
        ru, rv = t1 + d * nv, t2 + e * nv
        dirs = [V[0, k] * ru + V[1, k] * rv for k in range(2)]
        out["H"][i] = 0.5 * np.trace(S)
        out["K"][i] = np.linalg.det(II) / np.linalg.det(I)
        out["k1"][i], out["k2"][i] = w
        out["d1"][i] = dirs[0] / np.linalg.norm(dirs[0])
        out["d2"][i] = dirs[1] / np.linalg.norm(dirs[1])
        ok[i] = True
    out["ok"] = ok
    return out


def grid_forms(X, idx) -> dict:
    """Return the first and second fundamental forms at the cell centres of a structured grid.

    The centres are at (i + 1/2, j + 1/2), per unit index step: theta1 = i, theta2 = j.  a_ab comes
    from the cell's mid-line vectors and b_12 = n . r_,12 from the cell's four corners (both second
    order at the centre); b_11, b_22 from the nodes' second differences averaged over the cell's
    corners (one-sided, first order, in the boundary rows and columns).  n = a_1 x a_2 / |.|.

    Parameters
    ----------
    X : array_like, shape (n, 3)
        The positions (m).
    idx : array_like of int, shape (n1, n2)
        The node index of grid point (i, j); n1, n2 >= 3.

    Returns
    -------
    dict
        ``a``, ``b`` (n1-1, n2-1, 2, 2): a_ab (m^2) and b_ab (m); ``normal`` (n1-1, n2-1, 3); ``k1``
        = b_11/a_11, ``k2`` = b_22/a_22 (the normal curvatures along the coordinate lines, 1/m) and
        ``tau`` = b_12 / sqrt(a_11 a_22) (1/m): the geodesic torsion of the coordinate lines where
        they are orthogonal, zero along a principal curvature line (Joachimsthal).

    Raises
    ------
    ValueError
        For fewer than 3 x 3 grid points.

    Examples
    --------
    A 3 x 3 grid on the cylinder of radius 2 m, i around it (0.1 rad steps), j along its axis:

    >>> import numpy as np
    >>> from weingarten.measure import grid_forms
    >>> phi, z = np.meshgrid([0.0, 0.1, 0.2], [0.0, 0.5, 1.0], indexing="ij")
    >>> X = np.c_[2 * np.cos(phi.ravel()), 2 * np.sin(phi.ravel()), z.ravel()]
    >>> g = grid_forms(X, np.arange(9).reshape(3, 3))
    >>> g["k1"].round(3).tolist(), g["k2"].tolist(), g["tau"].round(6).tolist()
    ([[-0.499, -0.499], [-0.499, -0.499]], [[0.0, 0.0], [0.0, 0.0]], [[0.0, 0.0], [0.0, 0.0]])
    """
    P = np.asarray(X, float)[np.asarray(idx)]
    if P.shape[0] < 3 or P.shape[1] < 3:
        raise ValueError(f"grid_forms needs at least 3 x 3 grid points, got {P.shape[:2]}")
    x1 = 0.5 * ((P[1:, :-1] - P[:-1, :-1]) + (P[1:, 1:] - P[:-1, 1:]))
    x2 = 0.5 * ((P[:-1, 1:] - P[:-1, :-1]) + (P[1:, 1:] - P[1:, :-1]))
    x12 = P[1:, 1:] - P[1:, :-1] - P[:-1, 1:] + P[:-1, :-1]
    d11 = np.empty_like(P)
    d11[1:-1] = P[2:] - 2 * P[1:-1] + P[:-2]
    d11[0], d11[-1] = d11[1], d11[-2]
    d22 = np.empty_like(P)
    d22[:, 1:-1] = P[:, 2:] - 2 * P[:, 1:-1] + P[:, :-2]
    d22[:, 0], d22[:, -1] = d22[:, 1], d22[:, -2]
    corners = lambda F: 0.25 * (F[:-1, :-1] + F[1:, :-1] + F[:-1, 1:] + F[1:, 1:])
    n = np.cross(x1, x2)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    dot = lambda u, v: np.einsum("...k,...k->...", u, v)
    a11, a12, a22 = dot(x1, x1), dot(x1, x2), dot(x2, x2)
    b11, b12, b22 = dot(n, corners(d11)), dot(n, x12), dot(n, corners(d22))
    a = np.stack([np.stack([a11, a12], -1), np.stack([a12, a22], -1)], -2)
    b = np.stack([np.stack([b11, b12], -1), np.stack([b12, b22], -1)], -2)
    return {
        "a": a,
        "b": b,
        "normal": n,
        "k1": b11 / a11,
        "k2": b22 / a22,
        "tau": b12 / np.sqrt(a11 * a22),
    }


def weingarten_residual(H, K, T, S, p):
    """Return 2TH + 2SK + p (N/m^2): zero on a linear Weingarten surface of Appendix D.

    Parameters
    ----------
    H : float or numpy.ndarray
        The mean curvature (1/m).
    K : float or numpy.ndarray
        The Gaussian curvature (1/m^2).
    T : float or numpy.ndarray
        The isotropic stress (N/m).
    S : float or numpy.ndarray
        The fold tension (N).
    p : float or numpy.ndarray
        The pressure (N/m^2).

    Returns
    -------
    float or numpy.ndarray
        The residual (N/m^2) of (D4).

    Examples
    --------
    A sphere of radius 2 m (H = -1/R, K = 1/R^2) under p = 2T/R - 2S/R^2:

    >>> from weingarten.measure import weingarten_residual
    >>> weingarten_residual(H=-0.5, K=0.25, T=1.0, S=0.5, p=0.75)
    0.0
    """
    return 2 * T * H + 2 * S * K + p


def direction_angle(d, e, normals=None):
    """Return the angle between tangent line fields d and e (sign-free: modulo pi).

    Computed as atan2(|d x e|, |d . e|), so accurate at both 0 and pi/2.

    Parameters
    ----------
    d, e : array_like, shape (c, 3)
        The directions (any lengths, either sign).
    normals : array_like, shape (c, 3), optional
        Not used.

    Returns
    -------
    numpy.ndarray, shape (c,)
        The angles (rad), in [0, pi/2].

    Examples
    --------
    >>> from weingarten.measure import direction_angle
    >>> direction_angle([[1, 0, 0], [1, 0, 0]], [[1, 1, 0], [-1, 0, 0]]).round(6).tolist()
    [0.785398, 0.0]
    """
    d = np.asarray(d, float)
    e = np.asarray(e, float)
    # atan2(|d x e|, |d . e|): accurate at both 0 and pi/2 (arccos of the cosine loses half the
    # digits near 0)
    return np.arctan2(np.linalg.norm(np.cross(d, e), axis=1), np.abs(np.einsum("ij,ij->i", d, e)))


def trace_lines(
    X, tris, field, seeds, max_steps: int = 10000, strength=None, min_strength: float = 0.02
):
    """Return streamlines of a line field across a triangulated surface.

    Principal-stress trajectories, for example.  A line starts in each seed triangle at its
    centroid, crosses a triangle straight along the field (projected into the triangle's plane),
    leaves it through an edge into the neighbour across that edge, keeps the sign that continues its
    direction, and goes both ways from its seed.  A line stops at the boundary, where the field
    vanishes, and (when ``strength`` is given, e.g. the principal-stress difference over the largest
    principal stress) in triangles where the field is not defined to better than ``min_strength``
    (an isotropic stress has no principal directions).  It also stops where a ray finds no exit,
    grazes (an exit more than twice the triangle's longest side away) or leaves off the edge segment
    by round-off.

    Parameters
    ----------
    X : array_like, shape (n, 3)
        The positions (m).
    tris : array_like, shape (t, 3)
        The triangles.
    field : numpy.ndarray, shape (t, 3)
        One tangent direction per triangle (sign-free).
    seeds : iterable of int
        The triangles to start in.
    max_steps : int, default 10000
        The most triangles a line crosses each way.
    strength : numpy.ndarray, shape (t,), optional
        How well the field is defined in each triangle.
    min_strength : float, default 0.02
        The least strength a line continues through.

    Returns
    -------
    list of numpy.ndarray
        One (k, 3) polyline (m) per seed.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.measure import trace_lines
    >>> X = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], float)  # the unit square
    >>> tris = np.array([[0, 1, 2], [0, 2, 3]])
    >>> (line,) = trace_lines(X, tris, np.array([[1.0, 0, 0], [1.0, 0, 0]]), seeds=[1])
    >>> line[:, :2].round(6).tolist()  # across both triangles at y = 2/3
    [[0.0, 0.666667], [0.333333, 0.666667], [0.666667, 0.666667], [1.0, 0.666667]]
    """
    X = np.asarray(X, float)
    tris = np.asarray(tris, np.int64)
    nrm, _ = _triangle_normals(X, tris)
    te = np.sort(np.concatenate([tris[:, [a, (a + 1) % 3]] for a in range(3)]), axis=1)
    owner = np.tile(np.arange(len(tris)), 3)
    side = np.repeat(np.arange(3), len(tris))
    nbr = -np.ones((len(tris), 3), np.int64)
    order = np.lexsort((te[:, 1], te[:, 0]))
    ts, ow, sd = te[order], owner[order], side[order]
    same = np.flatnonzero(np.all(ts[1:] == ts[:-1], axis=1))
    nbr[ow[same], sd[same]] = ow[same + 1]
    nbr[ow[same + 1], sd[same + 1]] = ow[same]

    def walk(t, p, sgn):
        pts = [p]
        dprev = None
        for _ in range(max_steps):
            if strength is not None and not strength[t] >= min_strength:
                break
            d = field[t] - np.dot(field[t], nrm[t]) * nrm[t]
            nd = np.linalg.norm(d)
            if nd == 0:
                break
            d = d / nd
            if dprev is None:
                d = sgn * d
            elif np.dot(d, dprev) < 0:
                d = -d
            # exit through the edge where the ray p + s d meets it first (s > 0)
            best, s_best = -1, np.inf
            for a in range(3):
                P, Q = X[tris[t, a]], X[tris[t, (a + 1) % 3]]
                m = np.cross(nrm[t], Q - P)  # inward edge normal (ccw triangle)
                den = np.dot(d, m)
                if den < -1e-14:
                    s = np.dot(P - p, m) / den
                    if 1e-12 < s < s_best:
                        best, s_best = a, s
            diam = max(np.linalg.norm(X[tris[t, a]] - X[tris[t, (a + 1) % 3]]) for a in range(3))
            if (
                best < 0 or s_best > 2.0 * diam
            ):  # no exit, or a grazing ray: stop rather than leave the surface
                break
            P, Q = X[tris[t, best]], X[tris[t, (best + 1) % 3]]
            e = p + s_best * d
            u = np.dot(e - P, Q - P) / np.dot(Q - P, Q - P)
            if not (-1e-9 <= u <= 1 + 1e-9):  # the exit lies off the edge segment: round-off, stop
                break
            p = e
            pts.append(p)
            dprev = d
            t = nbr[t, best]
            if t < 0:
                break
        return pts

    lines = []
    for t0 in seeds:
        c = X[tris[t0]].mean(axis=0)
        fwd = walk(t0, c, 1.0)
        bwd = walk(t0, c, -1.0)
        lines.append(np.array(bwd[::-1] + fwd[1:]))
    return lines


def film_area(X, tris) -> float:
    """Return the area (m^2) of the polyhedral surface of the triangles.

    A measure of a film that does not depend on where its nodes sit on it.

    Parameters
    ----------
    X : array_like, shape (n, 3)
        The positions (m).
    tris : array_like, shape (t, 3)
        The triangles.

    Returns
    -------
    float
        The area (m^2).

    Examples
    --------
    >>> from weingarten.measure import film_area
    >>> film_area([[0, 0, 0], [2, 0, 0], [2, 1, 0], [0, 1, 0]], [[0, 1, 2], [0, 2, 3]])
    2.0
    """
    X = np.asarray(X, float)
    t = np.asarray(tris, np.int64)
    return float(
        0.5
        * np.linalg.norm(np.cross(X[t[:, 1]] - X[t[:, 0]], X[t[:, 2]] - X[t[:, 0]]), axis=1).sum()
    )


def section_radius(X, tris, z: float = 0.0) -> float:
    """Return the radius (m) of the circle with the area of the surface's section at height z.

    The polygon in which the plane cuts the polyhedral surface has its area about the z axis summed
    from the cut segments' triangles with the origin: the neck radius of a film of revolution about
    the z axis, independent of where its nodes sit.

    Parameters
    ----------
    X : array_like, shape (n, 3)
        The positions (m).
    tris : array_like, shape (t, 3)
        The triangles.
    z : float, default 0.0
        The plane's height (m).

    Returns
    -------
    float
        The radius (m); NaN where the plane misses the surface.

    Examples
    --------
    An octagonal tube of radius 1 m, from z = 0 to 1 m:

    >>> import numpy as np
    >>> from weingarten.measure import section_radius
    >>> th = np.arange(8) * np.pi / 4
    >>> ring = np.c_[np.cos(th), np.sin(th), np.zeros(8)]
    >>> X = np.concatenate([ring, ring + [0, 0, 1]])
    >>> tris = [[k, (k + 1) % 8, 8 + (k + 1) % 8] for k in range(8)]
    >>> tris += [[k, 8 + (k + 1) % 8, 8 + k] for k in range(8)]
    >>> round(section_radius(X, tris, z=0.5), 6)  # sqrt(area of the octagon / pi)
    0.94885
    >>> section_radius(X, tris, z=2.0)
    nan
    """
    X = np.asarray(X, float)
    t = np.asarray(tris, np.int64)
    d = X[:, 2] - z
    pts = []
    for u, v in ((0, 1), (1, 2), (2, 0)):
        a, b = t[:, u], t[:, v]
        cross = (d[a] < 0) != (d[b] < 0)
        s = np.where(cross, d[a] / np.where(cross, d[a] - d[b], 1.0), 0.0)
        pts.append((cross, X[a] + s[:, None] * (X[b] - X[a])))
    hit = np.stack([c for c, _ in pts], 1)
    two = hit.sum(axis=1) == 2
    if not two.any():
        return float("nan")
    P = np.stack([p for _, p in pts], 1)[two]  # (k, 3 edges, 3)
    H = hit[two]
    first = np.argmax(H, axis=1)
    second = 2 - np.argmax(H[:, ::-1], axis=1)
    p, q = P[np.arange(len(P)), first], P[np.arange(len(P)), second]
    area = 0.5 * np.abs(p[:, 0] * q[:, 1] - p[:, 1] * q[:, 0]).sum()
    return float(np.sqrt(area / np.pi))
