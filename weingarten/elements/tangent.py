"""Tangential regularisation of soap films: film nodes move along their normals only.

A mesh of zero-length springs acting in the tangent plane alone keeps the triangles sound.

A pure soap film (triangles of isotropic stress T and nothing else) has no tangential stiffness:
the area gradient of a node moves it along the surface as readily as across it, so the triangles of
an irregular mesh slide, shear and collapse (the discrete area minimiser of a fixed connectivity has
degenerate triangles) and the relaxation stalls or diverges.  The continuum surface is fixed by the
normal component of the force balance alone (2TH + p = 0: the tangential balance of an isotropic
stress is the stress law, T constant or T(z)), so at a regularised node ``i`` the force is replaced
by

    f_i  <-  (f_i . n_i) n_i  +  (I - n_i n_i^T) g_i,      g_i = sum_j q_t (x_j - x_i),

with n_i the unit normal of the node (the direction of its volume gradient sum_t c_t / 6 over its
triangles, the direction a pressure pushes it) and g_i the force of zero-length springs of tension
coefficient q_t on the triangle edges at i.  Equilibrium is then: the normal balance of the film
(its surface) and the tangential balance of the springs (where the nodes sit on it: a discrete
harmonic map, which keeps triangles from folding over).  The surface is the film's; the node
distribution on it is the springs'.  The springs carry no force of the structure: they appear in no
reaction, member force or Result field other than ``film_tangent_nodes``.

Which nodes: ``relax(film_tangent="auto")`` (the default) regularises every interior node of a film
in tension (T > 0) touched by no other element (springs, cables, bars, elastic bars, folds),
carrying no load, free in every coordinate and not sliding on a surface (:func:`film_only_nodes`);
where springs or other members meet a node its tangential position is part of the answer and it
keeps its full force balance.  ``film_tangent="off"`` regularises none;
``net.regularise_film(nodes)`` chooses them by hand.  Newton takes the same regularised nodes
(``newton(film_tangent="auto")``): its residual is the projected force
(:meth:`FilmTangent.project_ref`) and its Jacobian the projected one
(:func:`tangent_project_jacobian`, exact, non-symmetric: this is not a gradient system), so both
solvers reach one equilibrium.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sps

from weingarten._numba import jit
from weingarten.elements.base import ProjectionGroup, Snippets, first_bad
from weingarten.topology import unique_edges


@jit
def tangent_project(x, f, gm, gt, ge, gq, nrm, g, n0, flag):
    """Project the forces of the regularised nodes (gm[i] = 1) in place.

    At each of them f_i <- (f_i . n_i) n_i + (I - n_i n_i^T) g_i (module docstring).  A node whose
    triangles have all collapsed has no normal: its force is set to NaN (seen as a failure).

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    f : numpy.ndarray, shape (3n,)
        Flat total nodal forces (N), projected in place.
    gm : numpy.ndarray of uint8, shape (n,)
        1 at the regularised nodes.
    gt : numpy.ndarray of int64, shape (3t,)
        The film's triangles, flat.
    ge : numpy.ndarray of int64, shape (2e,)
        The regularising edges, flat.
    gq : numpy.ndarray, shape (e,)
        Their tension coefficients q_t (N/m).
    nrm : numpy.ndarray, shape (3n,)
        Scratch for the node normals (sum of the triangles' c = (x_j - x_i) x (x_k - x_i)).
    g : numpy.ndarray, shape (3n,)
        Scratch for the springs' force.
    n0 : numpy.ndarray, shape (3n,) or (0,)
        The nodes' normals at the start; when empty the pinch is not checked.
    flag : numpy.ndarray of int64, shape (1,)
        Set to that node + 1 where a node's normal has turned against n0 (the film passing through
        itself, as at a pinching neck), if it is still 0.

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> X = [[0.2, 0, 0.3], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]
    >>> T = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]
    >>> net = wg.Net(X, triangles=T, triangle_stress=1.0).regularise_film([0])
    >>> g = net.group("film_tangent")
    >>> from weingarten.elements.tangent import tangent_project
    >>> p = g.pack()
    >>> x, f = net.nodes.ravel().copy(), np.zeros(15)
    >>> f[:3] = [1.0, 2.0, 3.0]
    >>> args = [p[k] for k in ("gm", "gt", "ge", "gq", "gnrm", "gg", "gn0", "gflag")]
    >>> tangent_project(x, f, *args)
    >>> np.round(f[:3], 6).tolist(), int(p["gflag"][0])
    ([-0.8, 0.0, 3.0], 0)
    """
    for a in range(nrm.shape[0]):
        nrm[a] = 0.0
        g[a] = 0.0
    for e in range(gt.shape[0] // 3):
        i3, j3, k3 = 3 * gt[3 * e], 3 * gt[3 * e + 1], 3 * gt[3 * e + 2]
        ux, uy, uz = x[j3] - x[i3], x[j3 + 1] - x[i3 + 1], x[j3 + 2] - x[i3 + 2]
        vx, vy, vz = x[k3] - x[i3], x[k3 + 1] - x[i3 + 1], x[k3 + 2] - x[i3 + 2]
        cx, cy, cz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
        for n3 in (i3, j3, k3):
            nrm[n3] += cx
            nrm[n3 + 1] += cy
            nrm[n3 + 2] += cz
    for e in range(gq.shape[0]):
        i3, j3 = 3 * ge[2 * e], 3 * ge[2 * e + 1]
        for c in range(3):
            d = gq[e] * (x[j3 + c] - x[i3 + c])
            g[i3 + c] += d
            g[j3 + c] -= d
    for i in range(gm.shape[0]):
        if gm[i] == 0:
            continue
        i3 = 3 * i
        s = np.sqrt(nrm[i3] ** 2 + nrm[i3 + 1] ** 2 + nrm[i3 + 2] ** 2)
        if not (s > 0.0):
            for c in range(3):
                f[i3 + c] = (
                    np.nan
                )  # a node whose triangles have all collapsed: no normal (seen as a failure)
            continue
        nx, ny, nz = nrm[i3] / s, nrm[i3 + 1] / s, nrm[i3 + 2] / s
        if n0.shape[0] and flag[0] == 0 and nx * n0[i3] + ny * n0[i3 + 1] + nz * n0[i3 + 2] < 0.0:
            flag[0] = i + 1
        fn = f[i3] * nx + f[i3 + 1] * ny + f[i3 + 2] * nz
        gn = g[i3] * nx + g[i3 + 1] * ny + g[i3 + 2] * nz
        f[i3] = fn * nx + g[i3] - gn * nx
        f[i3 + 1] = fn * ny + g[i3 + 1] - gn * ny
        f[i3 + 2] = fn * nz + g[i3 + 2] - gn * nz


@jit
def tangent_stiffness(gm, ge, gq, kd):
    """Add the regularising springs' stiffness q_t at their regularised end nodes into kd.

    As zero-length springs: half the Gershgorin row sum; at regularised nodes only (elsewhere they
    exert nothing).

    Parameters
    ----------
    gm : numpy.ndarray of uint8, shape (n,)
        1 at the regularised nodes.
    ge : numpy.ndarray of int64, shape (2e,)
        The regularising edges, flat.
    gq : numpy.ndarray, shape (e,)
        Their tension coefficients q_t (N/m).
    kd : numpy.ndarray, shape (n,)
        Per-node stiffness bound (N/m), added to in place.

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> X = [[0.2, 0, 0.3], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]
    >>> T = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]
    >>> net = wg.Net(X, triangles=T, triangle_stress=1.0).regularise_film([0])
    >>> g = net.group("film_tangent")
    >>> from weingarten.elements.tangent import tangent_stiffness
    >>> p = g.pack()
    >>> kd = np.zeros(5)
    >>> tangent_stiffness(p["gm"], p["ge"], p["gq"], kd)
    >>> kd.tolist()
    [4.0, 0.0, 0.0, 0.0, 0.0]
    """
    for e in range(gq.shape[0]):
        i, j = ge[2 * e], ge[2 * e + 1]
        if gm[i]:
            kd[i] += gq[e]
        if gm[j]:
            kd[j] += gq[e]


def tangent_project_ref(X, f, mask, triangles, edges, q):
    """Return the projected forces (numpy reference of :func:`tangent_project`).

    Parameters
    ----------
    X : array_like, shape (n, 3)
        Nodal positions (m).
    f : array_like, shape (n, 3)
        The unprojected total nodal forces (N).
    mask : array_like of bool, shape (n,)
        True at the regularised nodes.
    triangles : array_like of int, shape (t, 3)
        The film's triangles.
    edges : array_like of int, shape (e, 2)
        The regularising springs.
    q : float or array_like, shape (e,)
        Their tension coefficients q_t (N/m).

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        The projected forces (N): the rows of the other nodes are f's.

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0.2, 0, 0.3], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]])
    >>> T = np.array([[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]])
    >>> E = np.array([[0, 1], [0, 2], [0, 3], [0, 4]])
    >>> mask = np.array([True, False, False, False, False])
    >>> from weingarten.elements.tangent import tangent_project_ref
    >>> f = np.zeros((5, 3))
    >>> f[0] = [1.0, 2.0, 3.0]
    >>> np.round(tangent_project_ref(X, f, mask, T, E, 1.0)[0], 6).tolist()
    [-0.8, 0.0, 3.0]
    """
    X, f = np.asarray(X, float), np.array(f, float)
    t = np.asarray(triangles, np.int64).reshape(-1, 3)
    c = np.cross(X[t[:, 1]] - X[t[:, 0]], X[t[:, 2]] - X[t[:, 0]])
    nrm = np.zeros_like(X)
    for k in range(3):
        np.add.at(nrm, t[:, k], c)
    e = np.asarray(edges, np.int64).reshape(-1, 2)
    d = np.broadcast_to(np.asarray(q, float), (len(e),))[:, None] * (X[e[:, 1]] - X[e[:, 0]])
    g = np.zeros_like(X)
    np.add.at(g, e[:, 0], d)
    np.add.at(g, e[:, 1], -d)
    sel = np.flatnonzero(np.asarray(mask, bool))
    with np.errstate(invalid="ignore", divide="ignore"):
        n = nrm[sel] / np.linalg.norm(nrm[sel], axis=1)[:, None]
    fn = np.einsum("ij,ij->i", f[sel], n)
    gn = np.einsum("ij,ij->i", g[sel], n)
    f[sel] = fn[:, None] * n + g[sel] - gn[:, None] * n
    return f


def tangent_project_jacobian(X, f, J, mask, triangles, edges, q):
    """Return d/dx of the projected force of :func:`tangent_project_ref`.

    Given the unprojected forces f and their Jacobian J = df/dx at X.  At a regularised node i, with
    m_i the sum of the area vectors c_t of its triangles, n = m_i/|m_i|, P = I - n n^T, g_i the
    springs' force and h = f_i - g_i, the projected force g_i + n n^T h has the derivative

        dg_i + n n^T (df_i - dg_i) + [(n . h) P + n (P h)^T] dm_i / |m_i|,

    with dm_i the sum of dc = a x db - b x da over its triangles (c = a x b, a = x_j - x_i,
    b = x_k - x_i in the triangle's own order); the rows of the other nodes keep J's.

    Parameters
    ----------
    X : array_like, shape (n, 3)
        Nodal positions (m).
    f : array_like, shape (n, 3)
        The unprojected total nodal forces (N).
    J : scipy.sparse.spmatrix, shape (3n, 3n)
        Their Jacobian (N/m).
    mask : array_like of bool, shape (n,)
        True at the regularised nodes.
    triangles : array_like of int, shape (t, 3)
        The film's triangles.
    edges : array_like of int, shape (e, 2)
        The regularising springs.
    q : float or array_like, shape (e,)
        Their tension coefficients q_t (N/m).

    Returns
    -------
    scipy.sparse.csr_matrix, shape (3n, 3n)
        The Jacobian of the projected forces (N/m), non-symmetric.

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0.2, 0, 0.3], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]])
    >>> T = np.array([[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]])
    >>> E = np.array([[0, 1], [0, 2], [0, 3], [0, 4]])
    >>> mask = np.array([True, False, False, False, False])
    >>> from weingarten.elements.base import fd_jacobian
    >>> from weingarten.elements.films import Films
    >>> from weingarten.elements.tangent import tangent_project_jacobian, tangent_project_ref
    >>> film = Films(5, triangles=T, triangle_stress=1.0)
    >>> Jp = tangent_project_jacobian(X, film.forces_ref(X), film.jacobian(X), mask, T, E, 1.0)
    >>> F = lambda Y: tangent_project_ref(Y, film.forces_ref(Y), mask, T, E, 1.0)
    >>> bool(abs(Jp - fd_jacobian(F, X, T)).max() < 1e-6)
    True
    """
    X, f = np.asarray(X, float), np.asarray(f, float)
    n = len(X)
    sel = np.flatnonzero(np.asarray(mask, bool))
    J = sps.csr_matrix(J)
    if not len(sel):
        return J
    t = np.asarray(triangles, np.int64).reshape(-1, 3)
    e = np.asarray(edges, np.int64).reshape(-1, 2)
    qe = np.broadcast_to(np.asarray(q, float), (len(e),))
    # the springs' force and Jacobian -(L (x) I3), L the graph Laplacian of q_t on the regularising
    # edges
    d = qe[:, None] * (X[e[:, 1]] - X[e[:, 0]])
    g = np.zeros_like(X)
    np.add.at(g, e[:, 0], d)
    np.add.at(g, e[:, 1], -d)
    L = sps.csr_matrix(
        (
            np.concatenate([qe, qe, -qe, -qe]),
            (
                np.concatenate([e[:, 0], e[:, 1], e[:, 0], e[:, 1]]),
                np.concatenate([e[:, 1], e[:, 0], e[:, 0], e[:, 1]]),
            ),
        ),
        shape=(n, n),
    )
    G = sps.kron(L, sps.identity(3), format="csr")
    # dm/dx: d c / d x_i = [b]x - [a]x, d c / d x_j = -[b]x, d c / d x_k = [a]x, on the rows of all
    # three nodes
    a, b = X[t[:, 1]] - X[t[:, 0]], X[t[:, 2]] - X[t[:, 0]]

    def cross_matrix(v):  # (t, 3, 3): [v]x w = v x w
        z = np.zeros(len(v))
        return np.stack(
            [
                np.stack([z, -v[:, 2], v[:, 1]], 1),
                np.stack([v[:, 2], z, -v[:, 0]], 1),
                np.stack([-v[:, 1], v[:, 0], z], 1),
            ],
            1,
        )

    Ca, Cb = cross_matrix(a), cross_matrix(b)
    r3, c3 = np.arange(3)[None, :, None], np.arange(3)[None, None, :]
    rows, cols, vals = [], [], []
    for owner in range(3):
        for col, B in ((0, Cb - Ca), (1, -Cb), (2, Ca)):
            rows.append((3 * t[:, owner, None, None] + r3 + 0 * c3).ravel())
            cols.append((3 * t[:, col, None, None] + c3 + 0 * r3).ravel())
            vals.append(B.ravel())
    M = sps.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(3 * n, 3 * n)
    )
    m = _node_normals(X, t)[sel]
    s = np.linalg.norm(m, axis=1)
    nn = m / s[:, None]
    h = f[sel] - g[sel]
    hn = np.einsum("ij,ij->i", h, nn)
    P = np.eye(3)[None] - nn[:, :, None] * nn[:, None, :]
    Bn = _block_rows(sel, nn[:, :, None] * nn[:, None, :], n)  # n n^T
    Bw = _block_rows(
        sel,
        (hn[:, None, None] * P + nn[:, :, None] * (h - hn[:, None] * nn)[:, None, :])
        / s[:, None, None],
        n,
    )
    keep = np.ones(3 * n)
    keep[(3 * sel[:, None] + np.arange(3)).ravel()] = 0.0
    S = sps.diags(1.0 - keep)
    return (sps.diags(keep) @ J + S @ G + Bn @ (J - G) + Bw @ M).tocsr()


def _node_normals(X, t):
    """Return the sums m_i of the area vectors of each node's triangles.

    m (n, 3): at each node, the sum of c = (x_j - x_i) x (x_k - x_i) over its triangles t (m, 3).
    """
    c = np.cross(X[t[:, 1]] - X[t[:, 0]], X[t[:, 2]] - X[t[:, 0]])
    m = np.zeros_like(X)
    for k in range(3):
        np.add.at(m, t[:, k], c)
    return m


def _block_rows(sel, B, n):
    """Return a (3n x 3n) sparse matrix of 3 x 3 blocks on the diagonal.

    The blocks B (k, 3, 3) sit at the nodes sel (k,).
    """
    r = 3 * sel[:, None, None] + np.arange(3)[None, :, None] + 0 * np.arange(3)[None, None, :]
    c = 3 * sel[:, None, None] + np.arange(3)[None, None, :] + 0 * np.arange(3)[None, :, None]
    return sps.csr_matrix((B.ravel(), (r.ravel(), c.ravel())), shape=(3 * n, 3 * n))


def tangent_project_columns(X, B, mask, triangles):
    """Return B with the rows of each regularised node i replaced by n n^T B_i.

    See :meth:`FilmTangent.project_columns`.

    Parameters
    ----------
    X : array_like, shape (n, 3)
        Nodal positions (m).
    B : scipy.sparse.spmatrix, shape (3n, k)
        Force columns (N per unit of each unknown).
    mask : array_like of bool, shape (n,)
        True at the regularised nodes.
    triangles : array_like of int, shape (t, 3)
        The film's triangles.

    Returns
    -------
    scipy.sparse.csr_matrix, shape (3n, k)
        The projected columns.

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0.2, 0, 0.3], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]])
    >>> T = np.array([[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]])
    >>> E = np.array([[0, 1], [0, 2], [0, 3], [0, 4]])
    >>> mask = np.array([True, False, False, False, False])
    >>> import scipy.sparse as sps
    >>> from weingarten.elements.tangent import tangent_project_columns
    >>> B = sps.csr_matrix(np.ones((15, 1)))
    >>> tangent_project_columns(X, B, mask, T).toarray()[:6, 0].tolist()
    [0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
    """
    X = np.asarray(X, float)
    n = len(X)
    sel = np.flatnonzero(np.asarray(mask, bool))
    m = _node_normals(X, np.asarray(triangles, np.int64).reshape(-1, 3))[sel]
    nn = m / np.linalg.norm(m, axis=1)[:, None]
    keep = np.ones(3 * n)
    keep[(3 * sel[:, None] + np.arange(3)).ravel()] = 0.0
    return (sps.diags(keep) @ B + _block_rows(sel, nn[:, :, None] * nn[:, None, :], n) @ B).tocsr()


def film_only_nodes(net, allow: tuple = ()) -> np.ndarray:
    """Return the nodes ``film_tangent="auto"`` regularises.

    They are the interior nodes of the film (every edge at them shared by two triangles: a free film
    edge has no equilibrium of its own and keeps its full balance), on triangles in tension only
    (T > 0 at the start; under the own-weight law, T(z) at the centroids), not on weighted triangles
    of constant T, carrying no nodal load, touched by no other element, free in every coordinate (a
    node held in some is a support sliding on a plane: its in-plane balance is the film's) and not
    sliding.

    Parameters
    ----------
    net : weingarten.net.Net
        The net.
    allow : tuple of str, default ()
        Names of further groups whose elements do not disqualify a node (besides the films, the
        film tangent and the volume).

    Returns
    -------
    numpy.ndarray of int64, shape (k,)
        The nodes, sorted.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.elements.tangent import film_only_nodes
    >>> X = [[0.2, 0, 0.3], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]
    >>> T = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]
    >>> film_only_nodes(wg.Net(X, triangles=T, triangle_stress=1.0)).tolist()
    [0]
    >>> film_only_nodes(wg.Net(X, triangles=T, triangle_stress=1.0).fix(0, "z")).tolist()
    []
    """
    n = net.n_nodes
    tri = net.triangles
    if not len(tri):
        return np.zeros(0, np.int64)
    films = net.group("films")
    on_film = np.zeros(n, bool)
    on_film[tri.ravel()] = True
    bad = net.fixed.any(axis=1) | np.any(
        net.loads != 0, axis=1
    )  # a load's tangential part is the node's own
    for g in net.groups.values():
        if g.NAME in ("films", "film_tangent", "volume", *allow) or not len(g):
            continue
        bad[np.asarray(g.index, np.int64).ravel()] = True
    if not np.any(on_film & ~bad):  # (cheap first: a film covered by springs, say)
        return np.zeros(0, np.int64)
    tension = films.stress(net.nodes) > 0  # under the own-weight law: T(z) at the centroids now
    bad[tri[~tension].ravel()] = True
    if not films.stress_law.varies:  # a weight's tangential part needs T(z) to balance it
        bad[tri[films.triangle_weight != 0].ravel()] = True
    e = np.sort(np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]]), axis=1)
    key = e[:, 0] * np.int64(n) + e[:, 1]
    u, count = np.unique(key, return_counts=True)
    edge_bad = u[count != 2]  # on a free edge (or a non-manifold one)
    bad[edge_bad // n] = True
    bad[edge_bad % n] = True
    return np.flatnonzero(on_film & ~bad)


class FilmTangent(ProjectionGroup):
    """The regularised film nodes: a projection group.

    Constructed as ``FilmTangent(n_nodes, tangent_nodes=..., tangent_q=...)``
    (:class:`~weingarten.elements.base.Group`), usually by ``Net.regularise_film(nodes, q)``; the
    net then calls :meth:`finalise`, which the driver arrays and the references need.

    Attributes
    ----------
    tangent_nodes : numpy.ndarray of int64, shape (k,)
        The regularised nodes.
    tangent_q : float
        q_t (N/m) of the regularising springs; 0: the films' mean |T| (or |T0| of an own-weight
        law, or 1 N/m).

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> X = [[0.2, 0, 0.3], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]
    >>> T = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]
    >>> net = wg.Net(X, triangles=T, triangle_stress=1.0).regularise_film([0])
    >>> g = net.group("film_tangent")
    >>> g, g.result_fields(net.nodes, None)
    (<FilmTangent: 1 regularised film node>, {'film_tangent_nodes': 1})
    """

    NAME = "film_tangent"
    LABEL = "regularised film node"
    INDEX = ("tangent_nodes", 0)
    PARAMS = {
        "tangent_q": 0.0
    }  # q_t (N/m) of the regularising springs; 0: the films' mean |T| (or 1 N/m)
    FEATURES = ("film-tangent",)
    ARGS = ("gm", "gt", "ge", "gq", "gnrm", "gg", "gn0", "gflag")
    LAPLACIAN = True
    STATE = ("gflag",)
    RESULT = {"film_tangent_nodes": 0}

    def finalise(self, net):
        """Gather what the projection needs from the net: triangles, edges, q_t, start normals.

        The regularising springs are the triangles' edges with a regularised end; q_t is
        ``tangent_q``, or when that is 0 the films' mean |T| (|T0| of an own-weight law, else 1
        N/m).

        Parameters
        ----------
        net : weingarten.net.Net
            The net (its triangles, stresses and nodes).

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> X = [[0.2, 0, 0.3], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]
        >>> T = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]
        >>> net = wg.Net(X, triangles=T, triangle_stress=1.0).regularise_film([0])
        >>> g = net.group("film_tangent")
        >>> g.finalise(net)
        >>> g.pack()["ge"].tolist()
        [0, 1, 0, 2, 0, 3, 0, 4]
        """
        self._tri = np.ascontiguousarray(net.triangles.reshape(-1).astype(np.int64))
        self._n = net.n_nodes
        tri = net.triangles
        e = unique_edges(tri)
        mask = np.zeros(net.n_nodes, bool)
        mask[self.tangent_nodes] = True
        e = e[mask[e].any(axis=1)] if len(e) else e
        self._edges = np.ascontiguousarray(e.reshape(-1).astype(np.int64))
        q = float(self.tangent_q)
        if not q > 0:
            T = np.abs(net.triangle_stress) if len(tri) else np.zeros(0)
            law = getattr(net.group("films"), "stress_law", None)
            q = (
                float(T.mean())
                if len(T) and T.mean() > 0
                else (abs(law.T0) if law is not None and law.varies and law.T0 else 1.0)
            )
        self._q = q
        self._mask = mask.view(np.uint8) if mask.dtype == bool else mask
        self._n0 = np.ascontiguousarray(self._normals(net.nodes).reshape(-1))

    def validate(self, net):
        """Check q_t >= 0 and that every regularised node is on a film triangle.

        Parameters
        ----------
        net : weingarten.net.Net
            The net (its triangles).

        Raises
        ------
        ValueError
            For a negative q_t, or a regularised node on no film triangle.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]
        >>> net = wg.Net(X, triangles=[[0, 1, 2]], triangle_stress=1.0).regularise_film([3])
        >>> net.group("film_tangent").validate(net)
        Traceback (most recent call last):
        ...
        ValueError: regularised film node 3 is on no film triangle
        """
        if not self.tangent_q >= 0:
            raise ValueError(
                f"film tangent: q_t must be >= 0 N/m (0: the "
                f"films' mean stress), got {self.tangent_q}"
            )
        on_film = np.zeros(net.n_nodes, bool)
        on_film[net.triangles.ravel()] = True
        bad = ~on_film[self.tangent_nodes]
        if bad.any():
            raise ValueError(
                f"regularised film node {int(self.tangent_nodes[first_bad(bad)])} is on no film "
                f"triangle"
            )

    def edges(self):
        """Return no node pairs: the regularised nodes join nothing (their triangles do).

        Returns
        -------
        numpy.ndarray of int64, shape (0, 2)
            Empty.

        Examples
        --------
        >>> from weingarten.elements.tangent import FilmTangent
        >>> FilmTangent(3, tangent_nodes=[0]).edges().shape
        (0, 2)
        """
        return np.zeros((0, 2), np.int64)

    JSON_KEYS = ("film_tangent",)

    def to_json(self):
        """Return the JSON key ``film_tangent``: the nodes and q_t.

        Returns
        -------
        dict
            ``{"film_tangent": {"nodes": [i, ...], "q": q_t}}``.

        Examples
        --------
        >>> from weingarten.elements.tangent import FilmTangent
        >>> FilmTangent(3, tangent_nodes=[0, 2], tangent_q=0.5).to_json()
        {'film_tangent': {'nodes': [0, 2], 'q': 0.5}}
        """
        return {"film_tangent": {"nodes": self.tangent_nodes.tolist(), "q": float(self.tangent_q)}}

    @classmethod
    def from_json(cls, d, nodes):
        """Return the regularised nodes of a net's JSON object, or None without them.

        Parameters
        ----------
        d : dict
            The net's JSON object (``film_tangent``: ``{"nodes": [i, ...], "q": q_t}``).
        nodes : numpy.ndarray, shape (n, 3)
            The net's nodal positions (m) (their number is used).

        Returns
        -------
        FilmTangent or None
            The group, or None when ``film_tangent`` is absent.

        Raises
        ------
        ValueError
            When ``film_tangent`` is not a dict of ``nodes`` and ``q``.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.tangent import FilmTangent
        >>> FilmTangent.from_json({"film_tangent": {"nodes": [1]}}, np.zeros((3, 3))).tangent_nodes
        array([1])
        """
        item = d.get("film_tangent")
        if item is None:
            return None
        if not isinstance(item, dict) or set(item) - {"nodes", "q"}:
            raise ValueError("film_tangent: expected {'nodes': [i, ...], 'q': q_t}")
        return cls(
            len(nodes), tangent_nodes=item.get("nodes", []), tangent_q=float(item.get("q", 0.0))
        )

    def pack(self):
        """Return the driver's arrays of the projection (after :meth:`finalise`).

        Returns
        -------
        dict of str to numpy.ndarray
            ``gm`` (uint8 mask (n,)), ``gt`` (flat triangles), ``ge`` (flat regularising edges),
            ``gq`` (q_t per edge, N/m), ``gnrm`` and ``gg`` (scratch (3n,)), ``gn0`` (the start
            normals (3n,), a copy) and ``gflag`` (the pinch flag (1,)).

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> X = [[0.2, 0, 0.3], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]
        >>> T = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]
        >>> net = wg.Net(X, triangles=T, triangle_stress=1.0).regularise_film([0])
        >>> g = net.group("film_tangent")
        >>> p = g.pack()
        >>> p["gm"].tolist(), p["gq"].tolist()
        ([1, 0, 0, 0, 0], [1.0, 1.0, 1.0, 1.0])
        """
        gq = np.full(len(self._edges) // 2, self._q)
        return {
            "gm": self._mask.astype(np.uint8),
            "gt": self._tri,
            "ge": self._edges,
            "gq": gq,
            "gnrm": np.zeros(3 * self._n),
            "gg": np.zeros(3 * self._n),
            "gn0": self._n0.copy(),
            "gflag": np.zeros(1, np.int64),
        }

    @classmethod
    def snippets(cls, features):
        """Return the driver lines: the springs' stiffness and the projection of each step.

        Parameters
        ----------
        features : tuple of str
            The net's features (the projection has one code path).

        Returns
        -------
        weingarten.elements.base.Snippets
            Calls of :func:`tangent_stiffness` and :func:`tangent_project`.

        Examples
        --------
        >>> from weingarten.elements.tangent import FilmTangent
        >>> FilmTangent.snippets(("film-tangent",)).stiffness
        ['    tangent_stiffness(gm, ge, gq, kd)']
        """
        return Snippets(
            imports=["from weingarten.elements.tangent import tangent_project, tangent_stiffness"],
            stiffness=["    tangent_stiffness(gm, ge, gq, kd)"],
            project=["        tangent_project(x, f, gm, gt, ge, gq, gnrm, gg, gn0, gflag)"],
        )

    def _normals(self, X):
        tri = self._tri.reshape(-1, 3)
        c = (
            np.cross(X[tri[:, 1]] - X[tri[:, 0]], X[tri[:, 2]] - X[tri[:, 0]])
            if len(tri)
            else np.zeros((0, 3))
        )
        n = np.zeros_like(X)
        for k in range(3):
            np.add.at(n, tri[:, k], c)
        return n

    def prepare(self, drv, x, f, packed, args):
        """Set the start normals of the pinch check from the positions the relaxation starts at.

        Those are x0 when given.

        Parameters
        ----------
        drv : module
            The compiled relaxation driver (not used).
        x : numpy.ndarray, shape (3n,)
            Flat nodal positions (m) the relaxation starts from.
        f : numpy.ndarray, shape (3n,)
            The flat force work array (not used).
        packed : dict of str to numpy.ndarray
            The driver's arrays (``gn0`` is written).
        args : tuple of numpy.ndarray
            The driver's argument list (not used).

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> X = [[0.2, 0, 0.3], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]
        >>> T = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]
        >>> net = wg.Net(X, triangles=T, triangle_stress=1.0).regularise_film([0])
        >>> g = net.group("film_tangent")
        >>> p = g.pack()
        >>> g.prepare(None, np.zeros(15), None, p, ())
        >>> p["gn0"][:3].tolist()
        [0.0, 0.0, 0.0]
        >>> g.prepare(None, net.nodes.ravel(), None, p, ())
        >>> p["gn0"][:3].tolist()
        [0.0, 0.0, 4.0]
        """
        packed["gn0"][:] = self._normals(x.reshape(-1, 3)).reshape(-1)

    def project_final(self, x, f, packed, im):
        """Project the forces at the returned state (:func:`tangent_project`, no pinch check).

        Parameters
        ----------
        x : numpy.ndarray, shape (3n,)
            Flat nodal positions (m).
        f : numpy.ndarray, shape (3n,)
            Flat total nodal forces (N), projected in place.
        packed : dict of str to numpy.ndarray
            The driver's arrays (their scratch arrays are copied, not written).
        im : numpy.ndarray, shape (3n,)
            Inverse masses per coordinate (not used).

        Returns
        -------
        dict
            {} (the projection adds no Result field here).

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> X = [[0.2, 0, 0.3], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]
        >>> T = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]
        >>> net = wg.Net(X, triangles=T, triangle_stress=1.0).regularise_film([0])
        >>> g = net.group("film_tangent")
        >>> f = np.zeros(15)
        >>> f[:3] = [1.0, 2.0, 3.0]
        >>> g.project_final(net.nodes.ravel(), f, g.pack(), np.ones(15))
        {}
        >>> np.round(f[:3], 6).tolist()
        [-0.8, 0.0, 3.0]
        """
        tangent_project(
            x,
            f,
            packed["gm"],
            packed["gt"],
            packed["ge"],
            packed["gq"],
            packed["gnrm"].copy(),
            packed["gg"].copy(),
            np.zeros(0),
            np.zeros(1, np.int64),
        )
        return {}

    PINCH = "the film pinches: {what}"

    def _areas(self, X):
        t = self._tri.reshape(-1, 3)
        return 0.5 * np.linalg.norm(
            np.cross(X[t[:, 1]] - X[t[:, 0]], X[t[:, 2]] - X[t[:, 0]]), axis=1
        )

    def watch(self, X, X_start, packed, policy, stop=None, iteration=0):
        """Return a sign of the film pinching, or None.

        Two signs: a triangle shrunk below ``policy.film_collapse`` of its starting area, or, when
        the run is about to stop as stalled or at the cap, the film's area still falling steadily
        (by more than 0.1 % over the last stall window, every chunk lower than the one before) while
        the residual is not.  A regularised node whose normal turned against its start (the driver's
        flag) is one too.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            The current nodal positions (m).
        X_start : numpy.ndarray, shape (n, 3)
            The positions the relaxation started at (m).
        packed : dict of str to numpy.ndarray
            The driver's arrays (the flag ``gflag``).
        policy : weingarten.solvers.stopping.StopPolicy
            The stopping thresholds (``film_collapse``, the stall window).
        stop : str, optional
            The kind of the stop about to be accepted (``"stalled"``, ``"cap"``, ...), or None.
        iteration : int, default 0
            The iteration count at X (the film's area is recorded per iteration; a smaller count
            starts a new record).

        Returns
        -------
        str or None
            The reason (the film pinches: ...), or None.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> X = [[0.2, 0, 0.3], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]
        >>> T = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]
        >>> net = wg.Net(X, triangles=T, triangle_stress=1.0).regularise_film([0])
        >>> g = net.group("film_tangent")
        >>> X2 = net.nodes.copy()
        >>> X2[1] = [0.201, 0.0, 0.3]
        >>> g.watch(net.nodes, net.nodes, g.pack(), wg.StopPolicy()) is None
        True
        >>> g.watch(X2, net.nodes, g.pack(), wg.StopPolicy(), iteration=100)
        'the film pinches: triangle 0 (nodes [0, 1, 2]) shrank to 0.0012 of its starting area ...'
        """
        t = self._tri.reshape(-1, 3)
        if not len(t):
            return None
        a1, a0 = self._areas(X), self._areas(X_start)
        hist = self.__dict__.setdefault("_area_history", [])
        if hist and iteration <= hist[-1][0]:
            hist.clear()  # a new relaxation
        hist.append((iteration, float(a1.sum())))
        if packed["gflag"][0]:
            i = int(packed["gflag"][0]) - 1
            return self.PINCH.format(
                what=f"the normal of node {i} turned against its start (the film passed through "
                f"itself)"
            )
        bad = a1 < policy.film_collapse * a0
        if bad.any():
            e = first_bad(bad)
            return self.PINCH.format(
                what=f"triangle {e} (nodes {t[e].tolist()}) shrank to {a1[e] / a0[e]:.2g} of its "
                f"starting area ({int(bad.sum())} triangles below {policy.film_collapse:g})"
            )
        if stop in ("stalled", "cap"):
            window = policy.window(self.n_nodes)
            recent = [a for i, a in hist if i >= iteration - window]
            if (
                len(recent) >= 3
                and all(b < a for a, b in zip(recent, recent[1:]))
                and recent[-1] < (1 - 1e-3) * recent[0]
            ):
                return self.PINCH.format(
                    what=f"its area kept falling ({100 * (1 - recent[-1] / recent[0]):.2g} % over "
                    f"the last {window} iterations) while the residual did not"
                )
        return None

    def diagnose(self, X, X_start, packed):
        """Return the film pinching after a non-finite step, or None.

        A triangle shrunk below 1e-2 of its starting area is the film pinching (the normal of a
        regularised node whose triangles all collapsed is then undefined).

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
            The first such triangle, or None.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> X = [[0.2, 0, 0.3], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]
        >>> T = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]
        >>> net = wg.Net(X, triangles=T, triangle_stress=1.0).regularise_film([0])
        >>> g = net.group("film_tangent")
        >>> g.diagnose(net.nodes, net.nodes, g.pack()) is None
        True
        """
        a1, a0 = self._areas(X), self._areas(X_start)
        bad = a1 < 1e-2 * a0
        if bad.any():
            e = first_bad(bad)
            t = self._tri.reshape(-1, 3)
            return self.PINCH.format(
                what=f"triangle {e} (nodes {t[e].tolist()}) shrank to {a1[e] / a0[e]:.2g} of its "
                f"starting area"
            )
        return None

    def result_fields(self, X, packed):
        """Return the number of regularised nodes.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Final nodal positions (m) (not used).
        packed : dict of str to numpy.ndarray or None
            The driver's arrays, or None (not used).

        Returns
        -------
        dict
            ``film_tangent_nodes`` (int).

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> X = [[0.2, 0, 0.3], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]
        >>> T = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]
        >>> net = wg.Net(X, triangles=T, triangle_stress=1.0).regularise_film([0])
        >>> g = net.group("film_tangent")
        >>> g.result_fields(net.nodes, None)
        {'film_tangent_nodes': 1}
        """
        return {"film_tangent_nodes": len(self)}

    def project_ref(self, X, f):
        """Return the projected forces at X of the unprojected total f (Newton's residual).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        f : numpy.ndarray, shape (n, 3)
            The unprojected total nodal forces (N).

        Returns
        -------
        numpy.ndarray, shape (n, 3)
            The projected forces (N) (:func:`tangent_project_ref`).

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> X = [[0.2, 0, 0.3], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]
        >>> T = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]
        >>> net = wg.Net(X, triangles=T, triangle_stress=1.0).regularise_film([0])
        >>> g = net.group("film_tangent")
        >>> f = np.zeros((5, 3))
        >>> f[0] = [1.0, 2.0, 3.0]
        >>> np.round(g.project_ref(net.nodes, f)[0], 6).tolist()
        [-0.8, 0.0, 3.0]
        """
        return tangent_project_ref(X, f, self._mask.astype(bool), self._tri, self._edges, self._q)

    def project_jacobian(self, X, f, J):
        """Return d/dx of :meth:`project_ref` given f and J = df/dx.

        The exact Jacobian of :func:`tangent_project_jacobian`.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        f : numpy.ndarray, shape (n, 3)
            The unprojected total nodal forces (N).
        J : scipy.sparse.spmatrix, shape (3n, 3n)
            Their Jacobian (N/m).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 3n)
            The Jacobian of the projected forces (N/m).

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> X = [[0.2, 0, 0.3], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]
        >>> T = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]
        >>> net = wg.Net(X, triangles=T, triangle_stress=1.0).regularise_film([0])
        >>> g = net.group("film_tangent")
        >>> film = net.group("films")
        >>> X = net.nodes
        >>> g.project_jacobian(X, film.forces_ref(X), film.jacobian(X)).shape
        (15, 15)
        """
        return tangent_project_jacobian(
            X, f, J, self._mask.astype(bool), self._tri, self._edges, self._q
        )

    def project_columns(self, X, B):
        """Return columns B of forces linear in some unknowns, projected.

        E.g. a multiplier's (dc/dx)^T: at a regularised node only their normal part n n^T B_i
        remains (the springs do not depend on them).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        B : scipy.sparse.spmatrix, shape (3n, k)
            The columns (N per unit of each unknown).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, k)
            The projected columns (:func:`tangent_project_columns`).

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> X = [[0.2, 0, 0.3], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]
        >>> T = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]
        >>> net = wg.Net(X, triangles=T, triangle_stress=1.0).regularise_film([0])
        >>> g = net.group("film_tangent")
        >>> import scipy.sparse as sps
        >>> B = sps.csr_matrix(np.ones((15, 1)))
        >>> g.project_columns(net.nodes, B).toarray()[:3, 0].tolist()
        [0.0, 0.0, 1.0]
        """
        return tangent_project_columns(X, B, self._mask.astype(bool), self._tri)
