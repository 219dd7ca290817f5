"""Mesh topology: edges, boundaries, orientation, triangulation and the spring rules of faces.

Faces are polygons: lists of vertex indices (3 or more, in order), or an (f, k) integer array of
faces of one size.  Nothing here reads a file or builds a net (:mod:`weingarten.io.meshes` reads
users' files, :func:`weingarten.net.net_from_mesh` builds nets); only :func:`triangulate` looks at
coordinates (a quad's shorter diagonal, a face's centroid).  The spring rules
(:data:`SPRING_RULES`, :func:`spring_edges`): 'edges' (every side of a face, once), 'quad-edges'
(the sides of the quads), 'diagonals' (the quads' two diagonals) and 'none'.

Examples
--------
>>> from weingarten import topology
>>> quads = [[0, 1, 4, 3], [1, 2, 5, 4]]  # two quads side by side: nodes 0 1 2 / 3 4 5
>>> topology.unique_edges(quads).tolist()
[[0, 1], [0, 3], [1, 2], [1, 4], [2, 5], [3, 4], [4, 5]]
>>> [loop.tolist() for loop in topology.boundary_loops(quads)]
[[0, 1, 2, 5, 4, 3]]
"""

from __future__ import annotations

from collections import defaultdict, deque

import numpy as np


def as_faces(faces) -> list:
    """Return faces as a list of int64 arrays (from an (f, k) array or a list of sequences).

    Parameters
    ----------
    faces : array_like
        An (f, k) integer array of faces of one size, or a sequence of sequences of vertex indices.

    Returns
    -------
    list of numpy.ndarray
        One 1-D int64 array of vertex indices per face.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.topology import as_faces
    >>> [f.tolist() for f in as_faces(np.array([[0, 1, 2], [0, 2, 3]]))]
    [[0, 1, 2], [0, 2, 3]]
    >>> [f.dtype.name for f in as_faces([[0, 1, 2, 3], (1, 4, 2)])]
    ['int64', 'int64']
    """
    if isinstance(faces, np.ndarray) and faces.ndim == 2:
        return [np.asarray(f, np.int64) for f in faces]
    return [np.asarray(f, np.int64).ravel() for f in faces]


def face_edges(faces) -> np.ndarray:
    """Return every side of every face, in face order.

    An interior edge appears twice, once each way.

    Parameters
    ----------
    faces : array_like
        The faces: an (f, k) integer array or a sequence of vertex-index sequences.

    Returns
    -------
    numpy.ndarray, shape (s, 2)
        The directed sides (int64), face by face, each face's in its vertex order.

    Examples
    --------
    >>> from weingarten.topology import face_edges
    >>> face_edges([[0, 1, 2], [0, 2, 3]]).tolist()
    [[0, 1], [1, 2], [2, 0], [0, 2], [2, 3], [3, 0]]
    """
    if isinstance(faces, np.ndarray) and faces.ndim == 2:  # faces of one size (triangles): at once
        F = faces.astype(np.int64)
        return np.stack([F, np.roll(F, -1, axis=1)], 2).reshape(-1, 2)
    faces = as_faces(faces)
    if not faces:
        return np.zeros((0, 2), np.int64)
    return np.concatenate([np.stack([f, np.roll(f, -1)], 1) for f in faces])


def unique_edges(faces) -> np.ndarray:
    """Return the edges of the faces, each once, with i < j, sorted.

    Parameters
    ----------
    faces : array_like
        The faces: an (f, k) integer array or a sequence of vertex-index sequences.

    Returns
    -------
    numpy.ndarray, shape (e, 2)
        The edges (int64), lexicographically sorted.

    Examples
    --------
    >>> from weingarten.topology import unique_edges
    >>> unique_edges([[0, 1, 2], [0, 2, 3]]).tolist()
    [[0, 1], [0, 2], [0, 3], [1, 2], [2, 3]]
    """
    e = np.sort(face_edges(faces), axis=1)
    if not len(e):
        return e
    n = int(e.max()) + 1
    key = np.unique(e[:, 0] * np.int64(n) + e[:, 1])
    return np.stack([key // n, key % n], 1)


def fan_triangles(faces) -> np.ndarray:
    """Return each face fanned from its first vertex, in the face's orientation.

    For orientation checks; :func:`triangulate` makes the film's triangles.

    Parameters
    ----------
    faces : array_like
        The faces: an (f, k) integer array or a sequence of vertex-index sequences.

    Returns
    -------
    numpy.ndarray, shape (t, 3)
        The triangles (int64), ``k - 2`` per face of ``k`` vertices, oriented as their face.

    Examples
    --------
    >>> from weingarten import topology
    >>> quads = [[0, 1, 4, 3], [1, 2, 5, 4]]  # two quads side by side: nodes 0 1 2 / 3 4 5
    >>> topology.fan_triangles(quads).tolist()
    [[0, 1, 4], [0, 4, 3], [1, 2, 5], [1, 5, 4]]
    """
    tri = [f[[0, m, m + 1]] for f in as_faces(faces) for m in range(1, len(f) - 1)]
    return np.array(tri, np.int64).reshape(-1, 3)


def boundary_edges(faces) -> np.ndarray:
    """Return the directed sides used by one face only: the boundary, in the faces' orientation.

    Parameters
    ----------
    faces : array_like
        The faces: an (f, k) integer array or a sequence of vertex-index sequences.

    Returns
    -------
    numpy.ndarray, shape (b, 2)
        The boundary sides (int64) in face order, each as its face traverses it.

    Examples
    --------
    >>> from weingarten import topology
    >>> quads = [[0, 1, 4, 3], [1, 2, 5, 4]]  # two quads side by side: nodes 0 1 2 / 3 4 5
    >>> topology.boundary_edges(quads).tolist()
    [[0, 1], [4, 3], [3, 0], [1, 2], [2, 5], [5, 4]]
    """
    e = face_edges(faces)
    if not len(e):
        return e
    s = np.sort(e, axis=1)
    u, inv, count = np.unique(s, axis=0, return_inverse=True, return_counts=True)
    return e[count[inv.ravel()] == 1]


def boundary(faces) -> np.ndarray:
    """Return the nodes on the boundary (sorted).

    Parameters
    ----------
    faces : array_like
        The faces: an (f, k) integer array or a sequence of vertex-index sequences.

    Returns
    -------
    numpy.ndarray, shape (b,)
        The indices of the nodes on a side used by one face only.

    Examples
    --------
    >>> from weingarten.topology import boundary
    >>> boundary([[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]).tolist()  # a fan about node 0
    [1, 2, 3, 4]
    """
    return np.unique(boundary_edges(faces))


def boundary_loops(faces) -> list:
    """Return the boundary as closed loops of nodes in order, longest first.

    A hole's rim is a loop of its own.  Each loop follows the faces' orientation.

    Parameters
    ----------
    faces : array_like
        The faces: an (f, k) integer array or a sequence of vertex-index sequences.

    Returns
    -------
    list of numpy.ndarray
        One int64 array of node indices per loop, longest first.

    Raises
    ------
    ValueError
        Where a node starts two boundary edges (the faces are oriented inconsistently, or the node
        is a non-manifold vertex on two loops), or a boundary does not close.

    Examples
    --------
    >>> from weingarten import topology
    >>> quads = [[0, 1, 4, 3], [1, 2, 5, 4]]  # two quads side by side: nodes 0 1 2 / 3 4 5
    >>> [loop.tolist() for loop in topology.boundary_loops(quads)]
    [[0, 1, 2, 5, 4, 3]]
    """
    e = boundary_edges(faces)
    nxt = {}
    for a, b in e:
        if a in nxt:
            if inconsistent_pair(fan_triangles(faces)) is not None:
                raise ValueError(
                    f"the faces are oriented inconsistently (node {int(a)} starts two boundary "
                    f"edges): orient them first (Net.from_mesh(orient=True), 'orient = true' in a "
                    f"problem)"
                )
            raise ValueError(
                f"node {int(a)} is on two boundary loops (a "
                f"non-manifold vertex): select its loops by hand"
            )
        nxt[int(a)] = int(b)
    loops, seen = [], set()
    for start in list(nxt):
        if start in seen:
            continue
        loop, i = [], start
        while i not in seen:
            seen.add(i)
            loop.append(i)
            i = nxt.get(i)
            if i is None:
                raise ValueError(f"the boundary through node {loop[-1]} does not close")
        loops.append(np.array(loop, np.int64))
    return sorted(loops, key=len, reverse=True)


def drop_unused(vertices, faces, lines=None):
    """Return the mesh without the vertices no face or line uses, renumbered.

    Parameters
    ----------
    vertices : array_like, shape (n, 3)
        The vertex positions (m).
    faces : array_like
        The faces: an (f, k) integer array or a sequence of vertex-index sequences.
    lines : array_like, shape (l, 2), optional
        Line segments (pairs of vertex indices), kept and renumbered too.

    Returns
    -------
    vertices : numpy.ndarray, shape (m, 3)
        The used vertices (m), in their old order.
    faces : list of numpy.ndarray
        The faces in the new numbering.
    lines : numpy.ndarray, shape (l, 2)
        The lines in the new numbering (empty when none were given).
    old : numpy.ndarray, shape (m,)
        ``old[k]`` is the old index of new vertex ``k``.

    Examples
    --------
    >>> from weingarten.topology import drop_unused
    >>> X = [[9, 9, 9], [0, 0, 0], [1, 0, 0], [0, 1, 0]]  # vertex 0 is on no face
    >>> V, F, L, old = drop_unused(X, [[1, 2, 3]])
    >>> V.shape, [f.tolist() for f in F], L.shape, old.tolist()
    ((3, 3), [[0, 1, 2]], (0, 2), [1, 2, 3])
    """
    X = np.asarray(vertices, float)
    faces = as_faces(faces)
    used = np.zeros(len(X), bool)
    for f in faces:
        used[f] = True
    L = np.zeros((0, 2), np.int64) if lines is None else np.asarray(lines, np.int64).reshape(-1, 2)
    used[L.ravel()] = True
    new = -np.ones(len(X), np.int64)
    new[used] = np.arange(int(used.sum()))
    return X[used], [new[f] for f in faces], new[L], np.flatnonzero(used)


SPRING_RULES = ("edges", "quad-edges", "diagonals", "none")


def spring_edges(faces, rule: str = "edges") -> np.ndarray:
    """Return the spring edges of the faces by rule.

    Parameters
    ----------
    faces : array_like
        The faces: an (f, k) integer array or a sequence of vertex-index sequences.
    rule : {'edges', 'quad-edges', 'diagonals', 'none'}, default 'edges'
        'edges': every side of a face, once; 'quad-edges': the sides of the faces of four vertices;
        'diagonals': the two diagonals of each quad; 'none': no springs.

    Returns
    -------
    numpy.ndarray, shape (e, 2)
        The spring edges (int64), i < j, sorted.

    Raises
    ------
    ValueError
        For an unknown rule.

    Examples
    --------
    >>> from weingarten import topology
    >>> quads = [[0, 1, 4, 3], [1, 2, 5, 4]]  # two quads side by side: nodes 0 1 2 / 3 4 5
    >>> topology.spring_edges(quads, "diagonals").tolist()
    [[0, 4], [1, 3], [1, 5], [2, 4]]
    >>> topology.spring_edges(quads, "none").shape
    (0, 2)
    """
    faces = as_faces(faces)
    if rule == "edges":
        return unique_edges(faces)
    if rule == "quad-edges":
        return unique_edges([f for f in faces if len(f) == 4])
    if rule == "diagonals":
        q = [f for f in faces if len(f) == 4]
        if not q:
            return np.zeros((0, 2), np.int64)
        Q = np.array(q)
        return np.unique(np.sort(np.concatenate([Q[:, [0, 2]], Q[:, [1, 3]]]), axis=1), axis=0)
    if rule == "none":
        return np.zeros((0, 2), np.int64)
    raise ValueError(f"springs: unknown rule {rule!r}; use one of {', '.join(SPRING_RULES)}")


def inconsistent_pair(triangles, sign=None):
    """Return two triangles sharing an edge whose pushes disagree, or None.

    A pair disagrees when the triangles (the only two on their edge) traverse it in the same
    direction (opposite normals) with pressures of the same sign, or in opposite directions with
    opposite signs. Triangles of sign 0 and edges of three or more triangles (a foam's Plateau
    borders) are not compared.

    Parameters
    ----------
    triangles : array_like, shape (t, 3)
        The triangles' vertex indices.
    sign : array_like, shape (t,), optional
        The sign of each triangle's pressure (default: all +1).

    Returns
    -------
    tuple of int or None
        (a, b), a < b: the first such pair (in edge order), or None when all agree.

    Examples
    --------
    >>> from weingarten.topology import inconsistent_pair
    >>> print(inconsistent_pair([[0, 1, 2], [0, 2, 3]]))  # edge 0-2 traversed both ways
    None
    >>> inconsistent_pair([[0, 1, 2], [0, 3, 2]])  # edge 0-2 traversed the same way twice
    (0, 1)
    >>> inconsistent_pair([[0, 1, 2], [0, 2, 3]], sign=[1, -1])
    (0, 1)
    """
    t = np.asarray(triangles, np.int64).reshape(-1, 3)
    if not len(t):
        return None
    sg = np.ones(len(t)) if sign is None else np.sign(np.asarray(sign, float))
    e = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
    owner = np.tile(np.arange(len(t)), 3)
    key = np.sort(e, axis=1)
    order = np.lexsort((key[:, 1], key[:, 0]))
    e, key, owner = e[order], key[order], owner[order]
    shared = np.all(key[1:] == key[:-1], axis=1)
    lone = np.ones(len(shared), bool)  # the edge is used by exactly these two triangles
    lone[1:] &= ~shared[:-1]
    lone[:-1] &= ~shared[1:]
    k = np.flatnonzero(shared & lone)
    a, b = owner[k], owner[k + 1]
    same_dir = np.all(e[k] == e[k + 1], axis=1)
    both = (sg[a] != 0) & (sg[b] != 0)
    bad = both & (same_dir == (sg[a] == sg[b]))
    if bad.any():
        j = int(np.argmax(bad))
        return int(min(a[j], b[j])), int(max(a[j], b[j]))
    return None


def orient(triangles) -> np.ndarray:
    """Return the triangles consistently oriented (shared edges traversed in opposite directions).

    Each connected part follows its first triangle; a triangle is reversed by swapping its last two
    vertices.

    Parameters
    ----------
    triangles : array_like, shape (t, 3)
        The triangles' vertex indices.

    Returns
    -------
    numpy.ndarray, shape (t, 3)
        The triangles (int64), some reversed.

    Raises
    ------
    ValueError
        For an edge shared by three or more triangles (not a surface), or a part that cannot be
        oriented (a non-orientable surface, such as a Moebius strip).

    Examples
    --------
    >>> from weingarten.topology import orient
    >>> orient([[0, 1, 2], [0, 3, 2]]).tolist()
    [[0, 1, 2], [0, 2, 3]]
    """
    t = np.array(triangles, np.int64).reshape(-1, 3)
    by_edge = defaultdict(list)
    for k, (a, b, c) in enumerate(t):
        for u, v in ((a, b), (b, c), (c, a)):
            by_edge[(min(u, v), max(u, v))].append(k)
    for key, ks in by_edge.items():
        if len(ks) > 2:
            raise ValueError(
                f"edge {list(key)} is shared by {len(ks)} triangles {ks}: not a surface"
            )
    done = np.zeros(len(t), bool)

    def has(k, u, v):
        a, b, c = t[k]
        return (a, b) == (u, v) or (b, c) == (u, v) or (c, a) == (u, v)

    for s in range(len(t)):
        if done[s]:
            continue
        done[s] = True
        queue = deque([s])
        while queue:
            k = queue.popleft()
            a, b, c = t[k]
            for u, v in ((a, b), (b, c), (c, a)):
                for m in by_edge[(min(u, v), max(u, v))]:
                    if m == k:
                        continue
                    if not done[m]:
                        if has(m, u, v):
                            t[m] = t[m][[0, 2, 1]]
                        done[m] = True
                        queue.append(m)
                    elif has(m, u, v):
                        raise ValueError(
                            f"triangles {k} and {m} cannot be oriented consistently (a "
                            f"non-orientable surface)"
                        )
    return t


def orient_faces(faces) -> list:
    """Return the polygon faces consistently oriented, each connected part following its first face.

    A face is reversed where :func:`orient` reverses the triangles of its fan.

    Parameters
    ----------
    faces : array_like
        The faces: an (f, k) integer array or a sequence of vertex-index sequences.

    Returns
    -------
    list of numpy.ndarray
        The faces (int64), some in reversed vertex order.

    Raises
    ------
    ValueError
        As :func:`orient`: an edge of three faces' fans, or a non-orientable surface.

    Examples
    --------
    >>> from weingarten.topology import orient_faces
    >>> [f.tolist() for f in orient_faces([[0, 1, 4, 3], [1, 4, 5, 2]])]
    [[0, 1, 4, 3], [2, 5, 4, 1]]
    """
    faces = as_faces(faces)
    if not faces:
        return faces
    tri = fan_triangles(faces)
    owner = np.repeat(np.arange(len(faces)), [len(f) - 2 for f in faces])
    ok = orient(tri)
    flip = {int(o) for o, a, b in zip(owner, tri, ok) if not np.array_equal(a, b)}
    return [f[::-1].copy() if k in flip else f for k, f in enumerate(faces)]


def triangulate(vertices, faces, method: str = "fan"):
    """Return the triangles of polygon faces, with the faces they came from.

    Triangles are kept; quads are split along the shorter diagonal (0-2 on a tie); n-gons are fanned
    from their first vertex (``"fan"``), or every face of 4 or more vertices is split about a new
    node at its centroid (``"centroid"``; the new nodes are appended to the vertices).

    Parameters
    ----------
    vertices : array_like, shape (n, 3)
        The vertex positions (m).
    faces : array_like
        The faces: an (f, k) integer array or a sequence of vertex-index sequences.
    method : {'fan', 'centroid'}, default 'fan'
        How faces of more than three vertices are split.

    Returns
    -------
    vertices : numpy.ndarray, shape (n + c, 3)
        The vertices (m), with the c centroid nodes appended (a copy).
    triangles : numpy.ndarray, shape (t, 3)
        The triangles (int64), oriented as their faces.
    owner : numpy.ndarray, shape (t,)
        The face of each triangle.

    Raises
    ------
    ValueError
        For an unknown method, a face of fewer than 3 vertices, or a face that repeats a vertex.

    Examples
    --------
    >>> from weingarten.topology import triangulate
    >>> X = [[0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0], [1, 1, 0], [2, 1, 0]]
    >>> V, T, owner = triangulate(X, [[0, 1, 4, 3], [1, 2, 5, 4]])
    >>> T.tolist(), owner.tolist()
    ([[0, 1, 4], [0, 4, 3], [1, 2, 5], [1, 5, 4]], [0, 0, 1, 1])
    >>> V, T, owner = triangulate(X, [[0, 1, 4, 3]], method="centroid")
    >>> V[6].tolist(), T.tolist()
    ([0.5, 0.5, 0.0], [[0, 1, 6], [1, 4, 6], [4, 3, 6], [3, 0, 6]])
    """
    if method not in ("fan", "centroid"):
        raise ValueError(f"triangulate: method must be 'fan' or 'centroid', got {method!r}")
    X = np.asarray(vertices, float)
    extra, tris, owner = [], [], []
    for k, f in enumerate(as_faces(faces)):
        n = len(f)
        if n < 3:
            raise ValueError(f"face {k} has {n} vertices (a face needs 3 or more)")
        if len(set(f.tolist())) != n:
            raise ValueError(f"face {k} repeats a vertex {f.tolist()}")
        if n == 3:
            tris.append(f)
            owner.append(k)
        elif method == "centroid":
            c = len(X) + len(extra)
            extra.append(X[f].mean(axis=0))
            for a, b in zip(f, np.roll(f, -1)):
                tris.append(np.array([a, b, c]))
                owner.append(k)
        elif n == 4:
            d02 = np.linalg.norm(X[f[2]] - X[f[0]])
            d13 = np.linalg.norm(X[f[3]] - X[f[1]])
            pair = (
                ([f[0], f[1], f[2]], [f[0], f[2], f[3]])
                if d02 <= d13
                else ([f[0], f[1], f[3]], [f[1], f[2], f[3]])
            )
            tris += [np.array(t) for t in pair]
            owner += [k, k]
        else:
            for m in range(1, n - 1):
                tris.append(np.array([f[0], f[m], f[m + 1]]))
                owner.append(k)
    Xn = np.concatenate([X, np.array(extra).reshape(-1, 3)]) if extra else X.copy()
    return Xn, np.array(tris, np.int64).reshape(-1, 3), np.array(owner, np.int64)
