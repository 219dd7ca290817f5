"""Net generators: the topologies the paper's scenes are built from.

Every generator returns a :class:`Mesh`: node positions (m), the edges that become springs, the
cells used by the measurements (quadrilaterals of a coordinate net, triangles for curvature and soap
film), the boundary nodes and, for coordinate nets, the surface coordinates (theta1, theta2) of each
node and the family (0: a theta1 line, 1: a theta2 line) of each edge.

    quad_grid         n1 x n2 grid of a rectangle in (theta1, theta2), with optional holes,
                      optionally rotated by 45 degrees (the springs along the rectangle's diagonals,
                      Figure 15)
    triangular_net    equilateral triangles (three spring families)
    hexagonal_net     the honeycomb (the dual of the triangular net)
    gabriel_net       random points joined by their Gabriel graph (Figure 12)
    ring_net          rings around a surface of revolution (the radial solution of (8))
    disk_film         a triangulated disk (soap films)
    equilateral_disk  the equilateral lattice clipped to a disk
    icosphere         a geodesic sphere (closed films, Appendix D)
    tube              a triangulated cylinder between two rings (the catenoid film), optionally
                      jittered
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import Delaunay

from weingarten.net import Net


@dataclass
class Mesh:
    """Topology and geometry of a generated net.

    Attributes
    ----------
    nodes : numpy.ndarray, shape (n, 3)
        The node positions (m).
    edges : numpy.ndarray, shape (e, 2)
        The edges that become springs (node indices, int64).
    triangles : numpy.ndarray, shape (t, 3)
        Triangles for curvature and soap film (int64); default none.
    quads : numpy.ndarray, shape (c, 4)
        The quadrilaterals of a coordinate net (int64); default none.
    boundary : numpy.ndarray, shape (b,)
        The boundary nodes (int64); default none.
    uv : numpy.ndarray, shape (n, 2) or None
        For coordinate nets, the surface coordinates (theta1, theta2) of each node.
    family : numpy.ndarray, shape (e,) or None
        For coordinate nets, the family of each edge: 0 a theta1 line, 1 a theta2 line.

    Examples
    --------
    >>> from weingarten.gallery.nets import quad_grid
    >>> m = quad_grid(3, 3)
    >>> m.nodes.shape, m.edges.shape, m.quads.shape, m.triangles.shape, m.boundary.shape
    ((9, 3), (12, 2), (4, 4), (8, 3), (8,))
    """

    nodes: np.ndarray
    edges: np.ndarray
    triangles: np.ndarray = field(default_factory=lambda: np.zeros((0, 3), np.int64))
    quads: np.ndarray = field(default_factory=lambda: np.zeros((0, 4), np.int64))
    boundary: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    uv: np.ndarray | None = None
    family: np.ndarray | None = None

    @property
    def n_nodes(self) -> int:
        """The number of nodes.

        Returns
        -------
        int
            The number of rows of ``nodes``.

        Examples
        --------
        >>> from weingarten.gallery.nets import quad_grid
        >>> quad_grid(3, 4).n_nodes
        12
        """
        return len(self.nodes)

    def interior(self) -> np.ndarray:
        """Return the nodes that are not on the boundary.

        Returns
        -------
        numpy.ndarray, shape (k,)
            Their indices, ascending.

        Examples
        --------
        >>> from weingarten.gallery.nets import quad_grid
        >>> quad_grid(3, 4).interior().tolist()
        [5, 6]
        """
        mask = np.ones(self.n_nodes, bool)
        mask[self.boundary] = False
        return np.flatnonzero(mask)

    def near_boundary(self, rings: int) -> np.ndarray:
        """Return the mask of the nodes on or near the boundary.

        Near: within ``rings`` edges of a boundary node, where one-sided stencils, such as the
        quadric-fit curvature, lose their order.

        Parameters
        ----------
        rings : int
            How many edges away from the boundary a node may be (0: the boundary only).

        Returns
        -------
        numpy.ndarray, shape (n,)
            True at the boundary nodes and at every node within ``rings`` edges of one.

        Examples
        --------
        >>> from weingarten.gallery.nets import quad_grid
        >>> m = quad_grid(5, 5)
        >>> int(m.near_boundary(0).sum()), int(m.near_boundary(1).sum())
        (16, 24)
        """
        nb = np.zeros(self.n_nodes, bool)
        nb[self.boundary] = True
        for _ in range(rings):
            nb[self.edges[nb[self.edges].any(axis=1)].ravel()] = True
        return nb

    def spring_net(self, q=1.0) -> Net:
        """Return a net of zero-length springs on the edges; nothing fixed yet.

        Parameters
        ----------
        q : float or array_like, shape (e,), default 1.0
            The springs' tension coefficient (N/m), one for all or one per edge.

        Returns
        -------
        weingarten.net.Net
            The net: a copy of the nodes, a spring on each edge.

        Examples
        --------
        >>> from weingarten.gallery.nets import quad_grid
        >>> net = quad_grid(3, 3).spring_net(q=2.0)
        >>> net.n_nodes, len(net.springs), float(net.q[0]), bool(net.fixed.any())
        (9, 12, 2.0, False)
        """
        q = np.broadcast_to(np.asarray(q, float), (len(self.edges),)).copy()
        return Net(nodes=self.nodes.copy(), springs=self.edges.copy(), q=q)


def _compact(nodes, keep, edges, quads, tris, uv, family):
    """Drop the nodes not in keep (and every element touching them); renumber."""
    new = -np.ones(len(nodes), np.int64)
    new[keep] = np.arange(int(keep.sum()))

    def sel(a):
        if len(a) == 0:
            return a, np.zeros(0, bool)
        ok = np.all(keep[a], axis=1)
        return new[a[ok]], ok

    e, ok = sel(edges)
    q, _ = sel(quads)
    t, _ = sel(tris)
    return (
        nodes[keep],
        e,
        q,
        t,
        (uv[keep] if uv is not None else None),
        (family[ok] if family is not None else None),
    )


def _boundary_from_edges(n, edges, cells):
    """Return the nodes on an edge used by exactly one cell.

    ``cells`` are (c, k) polygons.
    """
    k = cells.shape[1]
    ce = np.concatenate([cells[:, [a, (a + 1) % k]] for a in range(k)])
    ce = np.sort(ce, axis=1)
    u, cnt = np.unique(ce, axis=0, return_counts=True)
    b = np.unique(u[cnt == 1])
    return b.astype(np.int64)


def quad_grid(
    n1: int, n2: int, extent=((-1.0, 1.0), (-1.0, 1.0)), holes=(), rotate45: bool = False
) -> Mesh:
    """Return a grid of n1 x n2 nodes on a rectangle, z = 0.

    The coordinate lines are theta1 = x and theta2 = y (family 0 the edges along x, 1 along y);
    each quad is also split into two triangles.  The boundary is the rim of the cells (every node
    where there are no cells) plus every node on the rectangle's sides.

    Parameters
    ----------
    n1, n2 : int
        The numbers of nodes along x and y (at least 2 each).
    extent : tuple, default ((-1.0, 1.0), (-1.0, 1.0))
        The rectangle ((x0, x1), (y0, y1)) (m).
    holes : sequence of callable, default ()
        Each ``hole(x, y)`` returns the bool mask of the points inside an opening; the nodes
        inside are removed (with their springs and cells), and so are the springs then on no
        cell and the nodes on no spring; the rim of each opening joins the boundary.
    rotate45 : bool, default False
        Cover the same rectangle by a grid whose lines run at +-45 degrees: the nodes of the
        n1 x n2 grid with i + j even (node spacing h sqrt 2 along the lines for a grid of
        spacing h), the coordinate lines theta1 = (x + y)/sqrt 2, theta2 = (y - x)/sqrt 2
        (Figure 15's "spring grid rotated by 45 degrees").

    Returns
    -------
    Mesh
        The nodes, edges, quads, triangles, boundary, ``uv`` (theta1, theta2) and ``family``.

    Raises
    ------
    ValueError
        If n1 or n2 is less than 2.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.gallery.nets import quad_grid
    >>> m = quad_grid(3, 3)
    >>> m.nodes[4].tolist(), m.quads[0].tolist(), m.family.tolist()
    ([0.0, 0.0, 0.0], [0, 3, 4, 1], [0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1])
    >>> r = quad_grid(5, 5, rotate45=True)
    >>> r.n_nodes, len(r.edges), len(r.quads), len(r.boundary)
    (13, 16, 4, 12)
    >>> h = quad_grid(5, 5, holes=[lambda x, y: np.hypot(x, y) < 0.1])
    >>> h.n_nodes, len(h.quads), len(h.boundary)
    (24, 12, 24)
    """
    if n1 < 2 or n2 < 2:
        raise ValueError(f"quad_grid needs at least 2 x 2 nodes, got {n1} x {n2}")
    (x0, x1), (y0, y1) = extent
    if not rotate45:
        xs, ys = np.linspace(x0, x1, n1), np.linspace(y0, y1, n2)
        X, Y = np.meshgrid(xs, ys, indexing="ij")
        idx = np.arange(n1 * n2).reshape(n1, n2)
        e1 = np.stack([idx[:-1, :].ravel(), idx[1:, :].ravel()], 1)
        e2 = np.stack([idx[:, :-1].ravel(), idx[:, 1:].ravel()], 1)
        quads = np.stack(
            [
                idx[:-1, :-1].ravel(),
                idx[1:, :-1].ravel(),
                idx[1:, 1:].ravel(),
                idx[:-1, 1:].ravel(),
            ],
            1,
        )
        uv = np.stack([X.ravel(), Y.ravel()], 1)
    else:
        # the checkerboard lattice (i + j even) of spacing h; lines along (1, 1) and (-1, 1)
        hx, hy = (x1 - x0) / (n1 - 1), (y1 - y0) / (n2 - 1)
        I, J = np.meshgrid(np.arange(n1), np.arange(n2), indexing="ij")
        on = (I + J) % 2 == 0
        idx = -np.ones((n1, n2), np.int64)
        idx[on] = np.arange(int(on.sum()))
        X, Y = x0 + hx * I[on], y0 + hy * J[on]

        def pairs(di, dj):
            a = idx[max(0, -di) : n1 - max(0, di), max(0, -dj) : n2 - max(0, dj)]
            b = idx[max(0, di) : n1 - max(0, -di) or None, max(0, dj) : n2 - max(0, -dj) or None]
            m = (a >= 0) & (b >= 0)
            return np.stack([a[m], b[m]], 1)

        e1, e2 = pairs(1, 1), pairs(-1, 1)
        q = []
        for i in range(n1):
            for j in range(n2):
                if idx[i, j] < 0:
                    continue
                c = [(i, j), (i + 1, j + 1), (i, j + 2), (i - 1, j + 1)]
                if all(0 <= a < n1 and 0 <= b < n2 for a, b in c):
                    q.append([idx[a, b] for a, b in c])
        quads = np.array(q, np.int64).reshape(-1, 4)
        uv = np.stack([(X + Y) / np.sqrt(2), (Y - X) / np.sqrt(2)], 1)
    nodes = np.stack([X.ravel(), Y.ravel(), np.zeros(X.size)], 1)
    edges = np.concatenate([e1, e2]).astype(np.int64)
    family = np.concatenate([np.zeros(len(e1), np.int64), np.ones(len(e2), np.int64)])
    tris = (
        np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
        if len(quads)
        else np.zeros((0, 3), np.int64)
    )
    keep = np.ones(len(nodes), bool)
    for hole in holes:
        keep &= ~np.asarray(hole(nodes[:, 0], nodes[:, 1]), bool)
    nodes, edges, quads, tris, uv, family = _compact(nodes, keep, edges, quads, tris, uv, family)
    # drop springs that belong to no cell (dangling after a hole is cut)
    if len(quads) and len(holes):
        qe = np.sort(np.concatenate([quads[:, [a, (a + 1) % 4]] for a in range(4)]), axis=1)
        qset = {tuple(r) for r in qe}
        ok = np.array([tuple(r) in qset for r in np.sort(edges, axis=1)])
        edges, family = edges[ok], family[ok]
        used = np.zeros(len(nodes), bool)
        used[edges.ravel()] = True
        if not used.all():
            nodes, edges, quads, tris, uv, family = _compact(
                nodes, used, edges, quads, tris, uv, family
            )
    boundary = (
        _boundary_from_edges(len(nodes), edges, quads) if len(quads) else np.arange(len(nodes))
    )
    span = max(x1 - x0, y1 - y0)
    on_side = (
        (np.abs(nodes[:, 0] - x0) < 1e-9 * span)
        | (np.abs(nodes[:, 0] - x1) < 1e-9 * span)
        | (np.abs(nodes[:, 1] - y0) < 1e-9 * span)
        | (np.abs(nodes[:, 1] - y1) < 1e-9 * span)
    )
    boundary = np.union1d(boundary, np.flatnonzero(on_side)).astype(np.int64)
    return Mesh(
        nodes=nodes,
        edges=edges,
        triangles=tris,
        quads=quads,
        boundary=boundary,
        uv=uv,
        family=family,
    )


def _from_triangulation(pts, tris):
    tris = np.asarray(tris, np.int64)
    p = pts[tris]
    cr = (p[:, 1, 0] - p[:, 0, 0]) * (p[:, 2, 1] - p[:, 0, 1]) - (p[:, 1, 1] - p[:, 0, 1]) * (
        p[:, 2, 0] - p[:, 0, 0]
    )
    tris[cr < 0] = tris[cr < 0][:, [0, 2, 1]]  # counter-clockwise: normals +z
    e = np.unique(
        np.sort(np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]]), axis=1), axis=0
    )
    nodes = np.concatenate([pts, np.zeros((len(pts), 1))], 1)
    return nodes, e, tris


def triangular_net(n1: int, n2: int, h: float = 1.0) -> Mesh:
    """Return a net of equilateral triangles: n1 nodes per row, n2 rows, odd rows offset by h/2.

    Three spring families; the triangles are counter-clockwise (normals +z), z = 0, and the
    boundary is the nodes on an edge of one triangle.

    Parameters
    ----------
    n1 : int
        The nodes per row (at least 2).
    n2 : int
        The rows (at least 2).
    h : float, default 1.0
        The triangles' side (m).

    Returns
    -------
    Mesh
        The nodes, the triangles' edges, the triangles and the boundary.

    Raises
    ------
    ValueError
        If n1 or n2 is less than 2.

    Examples
    --------
    >>> from weingarten.gallery.nets import triangular_net
    >>> t = triangular_net(3, 2)
    >>> t.n_nodes, len(t.edges), len(t.triangles)
    (6, 9, 4)
    >>> t.nodes[3].round(6).tolist()
    [1.5, 0.866025, 0.0]
    """
    if n1 < 2 or n2 < 2:
        raise ValueError(f"triangular_net needs at least 2 x 2 nodes, got {n1} x {n2}")
    I, J = np.meshgrid(np.arange(n1), np.arange(n2), indexing="ij")
    pts = np.stack([h * (I + 0.5 * (J % 2)), h * np.sqrt(3) / 2 * J], -1).reshape(-1, 2)
    nodes, e, tris = _from_triangulation(pts, Delaunay(pts).simplices)
    # Delaunay of a lattice can add slivers on the hull: keep triangles with all sides ~ h
    L = np.linalg.norm(nodes[tris] - nodes[np.roll(tris, 1, axis=1)], axis=2)
    tris = tris[np.all(L < 1.01 * h, axis=1)]
    e = np.unique(
        np.sort(np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]]), axis=1), axis=0
    )
    return Mesh(
        nodes=nodes, edges=e, triangles=tris, boundary=_boundary_from_edges(len(nodes), e, tris)
    )


def equilateral_disk(rings: int, a: float = 1.0) -> Mesh:
    """Return the equilateral triangular lattice clipped to a disk, centred on a node.

    Its (jagged) rim is the boundary.

    Parameters
    ----------
    rings : int
        The number of lattice spacings in the radius: the side is a/rings.
    a : float, default 1.0
        The disk's radius (m): the nodes with r <= a are kept.

    Returns
    -------
    Mesh
        The nodes (z = 0), edges, triangles and boundary.

    Examples
    --------
    >>> from weingarten.gallery.nets import equilateral_disk
    >>> d = equilateral_disk(1)
    >>> d.n_nodes, len(d.triangles), d.nodes[2].tolist(), d.boundary.tolist()
    (7, 6, [0.0, 0.0, 0.0], [0, 1, 3, 4, 5, 6])
    """
    h = a / rings
    k = 2 * rings + 3
    t = triangular_net(k, int(np.ceil(k * 2 / np.sqrt(3))) + 1, h)
    X = t.nodes - t.nodes[np.argmin(np.linalg.norm(t.nodes - t.nodes.mean(axis=0), axis=1))]
    keep = np.linalg.norm(X[:, :2], axis=1) <= a * (1 + 1e-9)
    X, e, _, tri, _, _ = _compact(
        X, keep, t.edges, np.zeros((0, 4), np.int64), t.triangles, None, None
    )
    return Mesh(nodes=X, edges=e, triangles=tri, boundary=_boundary_from_edges(len(X), e, tri))


def hexagonal_net(n1: int, n2: int, h: float = 1.0) -> Mesh:
    """Return a honeycomb: the centroids of a triangular net's triangles, joined across its edges.

    The honeycomb is the dual of :func:`triangular_net` (n1, n2, h sqrt 3); its boundary is the
    nodes of fewer than 3 edges.  It has no triangles or quads.

    Parameters
    ----------
    n1, n2 : int
        The size of the triangular net (nodes per row, rows; at least 2 each).
    h : float, default 1.0
        The hexagons' side (m).

    Returns
    -------
    Mesh
        The nodes (z = 0), edges and boundary.

    Raises
    ------
    ValueError
        If n1 or n2 is less than 2 (from :func:`triangular_net`).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.gallery.nets import hexagonal_net
    >>> m = hexagonal_net(3, 3)
    >>> m.n_nodes, len(m.edges), m.boundary.tolist()
    (8, 8, [0, 1, 2, 4, 6, 7])
    >>> L = np.linalg.norm(m.nodes[m.edges[:, 1]] - m.nodes[m.edges[:, 0]], axis=1)
    >>> bool(np.allclose(L, 1.0))
    True
    """
    t = triangular_net(n1, n2, h * np.sqrt(3))
    c = t.nodes[t.triangles].mean(axis=1)
    te = np.sort(np.concatenate([t.triangles[:, [a, (a + 1) % 3]] for a in range(3)]), axis=1)
    owner = np.tile(np.arange(len(t.triangles)), 3)
    order = np.lexsort((te[:, 1], te[:, 0]))
    te, owner = te[order], owner[order]
    same = np.all(te[1:] == te[:-1], axis=1)
    edges = np.stack([owner[:-1][same], owner[1:][same]], 1).astype(np.int64)
    deg = np.bincount(edges.ravel(), minlength=len(c))
    return Mesh(nodes=c, edges=edges, boundary=np.flatnonzero(deg < 3))


def gabriel_edges(pts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return the Gabriel graph's edges and the Delaunay triangles of 2-D points.

    A Delaunay edge is kept when no point lies inside the circle on it as diameter, i.e. when the
    angles opposite it are all < 90 degrees.

    Parameters
    ----------
    pts : numpy.ndarray, shape (n, 2)
        The points (m).

    Returns
    -------
    edges : numpy.ndarray, shape (e, 2)
        The Gabriel graph's edges (int64, i < j, sorted).
    triangles : numpy.ndarray, shape (t, 3)
        The Delaunay triangles (scipy's simplices, in its orientation).

    Examples
    --------
    The unit square's diagonal is opposite two right angles: it is dropped.

    >>> import numpy as np
    >>> from weingarten.gallery.nets import gabriel_edges
    >>> edges, triangles = gabriel_edges(np.array([[0, 0], [1, 0], [0, 1], [1, 1.0]]))
    >>> edges.tolist(), len(triangles)
    ([[0, 1], [0, 2], [1, 3], [2, 3]], 2)
    """
    tri = Delaunay(pts).simplices
    keep = {}
    for t in tri:
        for a in range(3):
            i, j, k = t[a], t[(a + 1) % 3], t[(a + 2) % 3]
            key = (min(i, j), max(i, j))
            obtuse = np.dot(pts[i] - pts[k], pts[j] - pts[k]) <= 0.0  # angle at k >= 90 degrees
            keep[key] = keep.get(key, True) and not obtuse
    e = np.array(sorted(k for k, v in keep.items() if v), np.int64)
    return e, tri


def gabriel_net(
    n_points: int, seed: int = 0, extent=((0.0, 1.0), (0.0, 1.0)), boundary_per_side: int = 0
) -> Mesh:
    """Return random points joined by their Gabriel graph (Figure 12).

    Points are placed evenly on each side of the rectangle, so that the net has a clean boundary
    to hold; they come first and are the boundary.  The random points are uniform in the
    rectangle's middle 96 % in each direction.

    Parameters
    ----------
    n_points : int
        The number of random points.
    seed : int, default 0
        The seed of :func:`numpy.random.default_rng`.
    extent : tuple, default ((0.0, 1.0), (0.0, 1.0))
        The rectangle ((x0, x1), (y0, y1)) (m).
    boundary_per_side : int, default 0
        The points on each side; 0: max(4, int(sqrt(n_points))).

    Returns
    -------
    Mesh
        The nodes (z = 0), the Gabriel edges, the Delaunay triangles (counter-clockwise) and the
        boundary.

    Examples
    --------
    >>> from weingarten.gallery.nets import gabriel_net
    >>> g = gabriel_net(5, boundary_per_side=2)
    >>> g.n_nodes, g.boundary.tolist()
    (13, [0, 1, 2, 3, 4, 5, 6, 7])
    """
    rng = np.random.default_rng(seed)
    (x0, x1), (y0, y1) = extent
    m = boundary_per_side or max(4, int(np.sqrt(n_points)))
    s = np.linspace(0, 1, m, endpoint=False)
    side = np.concatenate(
        [
            np.stack([x0 + (x1 - x0) * s, np.full(m, y0)], 1),
            np.stack([np.full(m, x1), y0 + (y1 - y0) * s], 1),
            np.stack([x1 - (x1 - x0) * s, np.full(m, y1)], 1),
            np.stack([np.full(m, x0), y1 - (y1 - y0) * s], 1),
        ]
    )
    inner = np.stack(
        [
            x0 + (x1 - x0) * (0.02 + 0.96 * rng.random(n_points)),
            y0 + (y1 - y0) * (0.02 + 0.96 * rng.random(n_points)),
        ],
        1,
    )
    pts = np.concatenate([side, inner])
    e, tri = gabriel_edges(pts)
    nodes, _, tri = _from_triangulation(pts, tri)
    return Mesh(nodes=nodes, edges=e, triangles=tri, boundary=np.arange(len(side)))


def ring_net(n_around: int, n_along: int, theta2_max: float = 1.0) -> Mesh:
    """Return rings around the z axis, placed on the unit cylinder.

    For a surface of revolution (the radial solution of (8)): node k of a ring is at theta1 =
    2 pi k / n_around around, the rings at theta2 (= z) evenly in [-theta2_max, theta2_max].
    Family 0 edges run around (theta1 lines), family 1 along (theta2 lines); the first and last
    rings are the boundary.

    Parameters
    ----------
    n_around : int
        The nodes per ring (at least 3).
    n_along : int
        The rings (at least 3).
    theta2_max : float, default 1.0
        The last ring's theta2 (m on the unit cylinder).

    Returns
    -------
    Mesh
        The nodes, edges, quads, triangles (each quad split), boundary, ``uv`` and ``family``.

    Raises
    ------
    ValueError
        If n_around or n_along is less than 3.

    Examples
    --------
    >>> from weingarten.gallery.nets import ring_net
    >>> r = ring_net(4, 3, theta2_max=0.5)
    >>> r.n_nodes, len(r.edges), len(r.quads), r.boundary.tolist()
    (12, 20, 8, [0, 1, 2, 3, 8, 9, 10, 11])
    >>> r.nodes[1].round(6).tolist(), r.uv[1].round(6).tolist()
    ([0.0, 1.0, -0.5], [1.570796, -0.5])
    """
    if n_around < 3 or n_along < 3:
        raise ValueError(
            f"ring_net needs n_around >= 3 and n_along >= 3, got {n_around}, {n_along}"
        )
    t1 = 2 * np.pi * np.arange(n_around) / n_around
    t2 = np.linspace(-theta2_max, theta2_max, n_along)
    T1, T2 = np.meshgrid(t1, t2)  # rows: rings
    idx = np.arange(n_along * n_around).reshape(n_along, n_around)
    around = np.stack([idx.ravel(), np.roll(idx, -1, axis=1).ravel()], 1)
    along = np.stack([idx[:-1].ravel(), idx[1:].ravel()], 1)
    quads = np.stack(
        [
            idx[:-1].ravel(),
            np.roll(idx, -1, axis=1)[:-1].ravel(),
            np.roll(idx, -1, axis=1)[1:].ravel(),
            idx[1:].ravel(),
        ],
        1,
    )
    nodes = np.stack([np.cos(T1).ravel(), np.sin(T1).ravel(), T2.ravel()], 1)
    return Mesh(
        nodes=nodes,
        edges=np.concatenate([around, along]),
        triangles=np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]]),
        quads=quads,
        boundary=np.concatenate([idx[0], idx[-1]]),
        uv=np.stack([T1.ravel(), T2.ravel()], 1),
        family=np.concatenate([np.zeros(len(around), np.int64), np.ones(len(along), np.int64)]),
    )


def annulus(n_rings: int, r0: float, a: float) -> Mesh:
    """Return a triangulated annulus r0 <= r <= a, z = 0.

    n_rings + 1 concentric rings of spacing h = (a - r0)/n_rings, about 2 pi r / h nodes (at least
    6) on ring r, alternate rings turned by half a step (near-equilateral triangles),
    Delaunay-triangulated, counter-clockwise (normals +z).

    Parameters
    ----------
    n_rings : int
        The number of ring spacings (at least 1).
    r0 : float
        The inner radius (m).
    a : float
        The outer radius (m).

    Returns
    -------
    Mesh
        The nodes, edges, triangles, the boundary (both rims: ring 0 inside, ring n_rings
        outside) and ``uv``, each node's (angle (rad), ring index).

    Raises
    ------
    ValueError
        Unless 0 < r0 < a and n_rings >= 1.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.gallery.nets import annulus
    >>> m = annulus(2, 0.5, 1.0)
    >>> m.n_nodes, len(m.triangles), len(m.boundary)
    (57, 76, 38)
    >>> np.unique(np.linalg.norm(m.nodes, axis=1).round(6)).tolist()
    [0.5, 0.75, 1.0]
    """
    if not (0 < r0 < a) or n_rings < 1:
        raise ValueError(
            f"annulus needs 0 < r0 < a and n_rings >= 1, "
            f"got r0 = {r0}, a = {a}, n_rings = {n_rings}"
        )
    h = (a - r0) / n_rings
    pts, ring, ang = [], [], []
    for k in range(n_rings + 1):
        r = r0 + k * h
        m = max(6, int(round(2 * np.pi * r / h)))
        t = 2 * np.pi * (np.arange(m) + 0.5 * (k % 2)) / m
        pts += list(zip(r * np.cos(t), r * np.sin(t)))
        ring += [k] * m
        ang += list(t)
    pts, ring = np.array(pts), np.array(ring, np.int64)
    tri = Delaunay(pts).simplices
    tri = tri[np.linalg.norm(pts[tri].mean(axis=1), axis=1) > r0]  # not across the hole
    nodes, e, tri = _from_triangulation(pts, tri)
    return Mesh(
        nodes=nodes,
        edges=e,
        triangles=tri,
        boundary=np.flatnonzero((ring == 0) | (ring == n_rings)),
        uv=np.stack([np.array(ang), ring.astype(float)], 1),
    )


def disk_film(n_rings: int, a: float = 1.0) -> Mesh:
    """Return a triangulated disk: concentric rings, 6 k nodes on ring k, z = 0.

    Parameters
    ----------
    n_rings : int
        The number of rings around the centre node.
    a : float, default 1.0
        The disk's radius (m).

    Returns
    -------
    Mesh
        The 1 + 3 n_rings (n_rings + 1) nodes, the edges, the Delaunay triangles
        (counter-clockwise) and the boundary (the nodes at radius a).

    Examples
    --------
    >>> from weingarten.gallery.nets import disk_film
    >>> d = disk_film(2)
    >>> d.n_nodes, len(d.triangles), len(d.boundary)
    (19, 24, 12)
    """
    pts = [[0.0, 0.0]]
    for k in range(1, n_rings + 1):
        m = 6 * k
        t = 2 * np.pi * np.arange(m) / m
        pts += list(zip(a * k / n_rings * np.cos(t), a * k / n_rings * np.sin(t)))
    pts = np.array(pts)
    nodes, e, tri = _from_triangulation(pts, Delaunay(pts).simplices)
    boundary = np.flatnonzero(np.isclose(np.linalg.norm(pts, axis=1), a))
    return Mesh(nodes=nodes, edges=e, triangles=tri, boundary=boundary)


def icosphere(subdivisions: int = 1, R: float = 1.0) -> Mesh:
    """Return a geodesic sphere: the icosahedron, each triangle split in four per subdivision.

    The new nodes are projected onto the sphere; the triangles are oriented outward
    ((x_j - x_i) x (x_k - x_i) outward).  There is no boundary.

    Parameters
    ----------
    subdivisions : int, default 1
        The number of subdivisions: 10 4^s + 2 nodes and 20 4^s triangles.
    R : float, default 1.0
        The sphere's radius (m).

    Returns
    -------
    Mesh
        The nodes, edges and triangles.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.gallery.nets import icosphere
    >>> m = icosphere(1, R=2.0)
    >>> m.n_nodes, len(m.edges), len(m.triangles)
    (42, 120, 80)
    >>> bool(np.allclose(np.linalg.norm(m.nodes, axis=1), 2.0))
    True
    """
    t = (1 + 5**0.5) / 2
    V = [
        [-1, t, 0],
        [1, t, 0],
        [-1, -t, 0],
        [1, -t, 0],
        [0, -1, t],
        [0, 1, t],
        [0, -1, -t],
        [0, 1, -t],
        [t, 0, -1],
        [t, 0, 1],
        [-t, 0, -1],
        [-t, 0, 1],
    ]
    F = [
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ]
    V = [list(np.array(v) / np.linalg.norm(v)) for v in V]
    for _ in range(subdivisions):
        mid = {}

        def m(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                p = np.array(V[a]) + np.array(V[b])
                V.append(list(p / np.linalg.norm(p)))
                mid[key] = len(V) - 1
            return mid[key]

        F = [
            f
            for a, b, c in F
            for f in (
                [a, m(a, b), m(c, a)],
                [b, m(b, c), m(a, b)],
                [c, m(c, a), m(b, c)],
                [m(a, b), m(b, c), m(c, a)],
            )
        ]
    X = R * np.array(V)
    F = np.array(F, np.int64)
    c = np.cross(X[F[:, 1]] - X[F[:, 0]], X[F[:, 2]] - X[F[:, 0]])
    flip = np.einsum("ij,ij->i", c, X[F].mean(axis=1)) < 0
    F[flip] = F[flip][:, [0, 2, 1]]
    e = np.unique(
        np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1), axis=0
    )
    return Mesh(nodes=X, edges=e, triangles=F)


def tube(
    n_around: int, n_along: int, R: float = 1.0, h: float = 1.0, jitter: float = 0.0, seed: int = 0
) -> Mesh:
    """Return a triangulated cylinder between the rings z = -h/2 and z = h/2 (the catenoid film).

    n_along + 1 rings of n_around nodes, each quad split along the same diagonal; the triangles
    are oriented outward.  The boundary is both end rings.

    Parameters
    ----------
    n_around : int
        The nodes per ring (at least 3).
    n_along : int
        The spacings along the axis (at least 1).
    R : float, default 1.0
        The radius (m).
    h : float, default 1.0
        The length (m).
    jitter : float, default 0.0
        In [0, 1): moves each node by up to jitter/2 of a spacing around and along at random (the
        end rings' nodes only around): an irregular mesh.
    seed : int, default 0
        The seed of :func:`numpy.random.default_rng` for the jitter.

    Returns
    -------
    Mesh
        The nodes, edges, triangles and boundary.

    Raises
    ------
    ValueError
        Unless n_around >= 3, n_along >= 1, 0 <= jitter < 1, R > 0 and h > 0.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.gallery.nets import tube
    >>> t = tube(6, 2, jitter=0.3)
    >>> t.n_nodes, len(t.triangles), len(t.boundary)
    (18, 24, 12)
    >>> bool(np.allclose(np.hypot(t.nodes[:, 0], t.nodes[:, 1]), 1.0))
    True
    >>> sorted(set(t.nodes[t.boundary, 2].tolist()))
    [-0.5, 0.5]
    """
    if n_around < 3 or n_along < 1 or not (0 <= jitter < 1) or not (R > 0 and h > 0):
        raise ValueError(
            f"tube needs n_around >= 3, n_along >= 1, 0 <= jitter < 1, R > 0, h > 0; got "
            f"{n_around}, {n_along}, {jitter}, {R}, {h}"
        )
    rng = np.random.default_rng(seed)
    th = 2 * np.pi * np.arange(n_around) / n_around
    z = np.linspace(-h / 2, h / 2, n_along + 1)
    T, Z = np.meshgrid(th, z, indexing="ij")
    if jitter:
        T = T + jitter * (2 * np.pi / n_around) * (rng.random(T.shape) - 0.5)
        dz = jitter * (h / n_along) * (rng.random(Z.shape) - 0.5)
        dz[:, [0, -1]] = 0.0
        Z = Z + dz
    X = np.stack([R * np.cos(T).ravel(), R * np.sin(T).ravel(), Z.ravel()], 1)
    idx = np.arange(n_around * (n_along + 1)).reshape(n_around, n_along + 1)
    a, b = idx[:, :-1], np.roll(idx, -1, axis=0)[:, :-1]
    c, d = np.roll(idx, -1, axis=0)[:, 1:], idx[:, 1:]
    tri = np.concatenate(
        [
            np.stack([a.ravel(), b.ravel(), c.ravel()], 1),
            np.stack([a.ravel(), c.ravel(), d.ravel()], 1),
        ]
    )
    e = np.unique(
        np.sort(np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]]), axis=1), axis=0
    )
    return Mesh(
        nodes=X,
        edges=e,
        triangles=tri.astype(np.int64),
        boundary=np.concatenate([idx[:, 0], idx[:, -1]]),
    )
