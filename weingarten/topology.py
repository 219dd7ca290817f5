"""Mesh topology: edges, boundaries, orientation, triangulation and the spring rules of polygon faces.

Faces are polygons: lists of vertex indices (3 or more, in order), or an (f, k) integer array of faces of one
size.  Nothing here reads a file or builds a net (:mod:`weingarten.io.meshes` reads users' files,
:func:`weingarten.net.net_from_mesh` builds nets); only :func:`triangulate` looks at coordinates (a quad's
shorter diagonal, a face's centroid).
"""

from __future__ import annotations

from collections import defaultdict, deque

import numpy as np


def as_faces(faces) -> list:
    """Faces as a list of int64 arrays (from an (f, k) array or a list of sequences)."""
    if isinstance(faces, np.ndarray) and faces.ndim == 2:
        return [np.asarray(f, np.int64) for f in faces]
    return [np.asarray(f, np.int64).ravel() for f in faces]


def face_edges(faces) -> np.ndarray:
    """Every side of every face, (s, 2) in face order (an interior edge appears twice, once each way)."""
    if isinstance(faces, np.ndarray) and faces.ndim == 2:  # faces of one size (triangles): at once
        F = faces.astype(np.int64)
        return np.stack([F, np.roll(F, -1, axis=1)], 2).reshape(-1, 2)
    faces = as_faces(faces)
    if not faces:
        return np.zeros((0, 2), np.int64)
    return np.concatenate([np.stack([f, np.roll(f, -1)], 1) for f in faces])


def unique_edges(faces) -> np.ndarray:
    """The edges of the faces, each once, (e, 2) with i < j, sorted."""
    e = np.sort(face_edges(faces), axis=1)
    if not len(e):
        return e
    n = int(e.max()) + 1
    key = np.unique(e[:, 0] * np.int64(n) + e[:, 1])
    return np.stack([key // n, key % n], 1)


def fan_triangles(faces) -> np.ndarray:
    """Each face fanned from its first vertex, (t, 3): the triangles' orientation is the face's (for orientation
    checks; :func:`triangulate` makes the film's triangles)."""
    tri = [f[[0, m, m + 1]] for f in as_faces(faces) for m in range(1, len(f) - 1)]
    return np.array(tri, np.int64).reshape(-1, 3)


def boundary_edges(faces) -> np.ndarray:
    """Directed sides used by one face only (the mesh's boundary, in the faces' orientation)."""
    e = face_edges(faces)
    if not len(e):
        return e
    s = np.sort(e, axis=1)
    u, inv, count = np.unique(s, axis=0, return_inverse=True, return_counts=True)
    return e[count[inv.ravel()] == 1]


def boundary(faces) -> np.ndarray:
    """The nodes on the boundary (sorted)."""
    return np.unique(boundary_edges(faces))


def boundary_loops(faces) -> list:
    """The boundary as closed loops of nodes in order, longest first (a hole's rim is a loop of its own)."""
    e = boundary_edges(faces)
    nxt = {}
    for a, b in e:
        if a in nxt:
            if inconsistent_pair(fan_triangles(faces)) is not None:
                raise ValueError(
                    f"the faces are oriented inconsistently (node {int(a)} starts two boundary edges): "
                    f"orient them first (Net.from_mesh(orient=True), 'orient = true' in a problem)"
                )
            raise ValueError(
                f"node {int(a)} is on two boundary loops (a non-manifold vertex): select its loops by hand"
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
    """(vertices, faces, lines, old) without the vertices no face or line uses, renumbered; old[k] is the old
    index of new vertex k."""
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
    """The spring edges (e, 2) of the faces by rule (module docstring)."""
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
    """(a, b) two triangles sharing an edge (used by exactly these two) whose pushes disagree, or None: traversing
    it in the same direction (opposite normals) with pressures of the same sign, or in opposite directions with
    opposite signs.  ``sign`` (t,): the sign of each triangle's pressure (default all +1); triangles of sign 0 and
    edges of three or more triangles (a foam's Plateau borders) are not compared."""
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
    """The triangles consistently oriented (shared edges traversed in opposite directions), each connected part
    following its first triangle; ValueError for a non-orientable part (a Moebius strip) or an edge of 3 triangles."""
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
                            f"triangles {k} and {m} cannot be oriented consistently (a non-orientable "
                            f"surface)"
                        )
    return t


def orient_faces(faces) -> list:
    """The polygon faces consistently oriented (each connected part following its first face): a face is
    reversed where :func:`orient` reverses the triangles of its fan."""
    faces = as_faces(faces)
    if not faces:
        return faces
    tri = fan_triangles(faces)
    owner = np.repeat(np.arange(len(faces)), [len(f) - 2 for f in faces])
    ok = orient(tri)
    flip = {int(o) for o, a, b in zip(owner, tri, ok) if not np.array_equal(a, b)}
    return [f[::-1].copy() if k in flip else f for k, f in enumerate(faces)]


def triangulate(vertices, faces, method: str = "fan"):
    """(vertices, triangles (t, 3), face of each triangle) from polygon faces (module docstring): triangles kept,
    quads split along the shorter diagonal, n-gons fanned (``"fan"``) or split about a new centroid node
    (``"centroid"``, for faces of 4 or more vertices; the new nodes are appended to the vertices)."""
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
