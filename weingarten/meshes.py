"""A user's own mesh: reading it, and the rules that turn it into a :class:`~weingarten.net.Net`.

    mesh = read_mesh("roof.obj")                  # OBJ (quads, n-gons, lines), COMPAS mesh JSON, or any format
                                                  # meshio reads (PLY, OFF, STL, VTU, Gmsh, ...)
    net = Net.from_mesh(mesh.vertices, mesh.faces, springs="edges", q=1.0)
    net.fix(boundary(mesh.faces))

Faces are polygons (lists of vertex indices, 3 or more, in order).  Film triangles come from them
(:func:`triangulate`): a triangle is kept, a quad is split along its shorter diagonal, an n-gon (n > 4) is fanned
from its first vertex (``"fan"``, the default), or every face of 4 or more vertices gets a new node at its centroid
joined to each side (``"centroid"``, which keeps a non-convex n-gon's triangles inside it).  Springs go on the
edges of the faces (``"edges"``), on those of the quads only (``"quad-edges"``), on the quads' diagonals
(``"diagonals"``: the 45-degree net of Figure 15) or nowhere (``"none"``).  Units are those of the file (m).

Selections (node indices, for ``Net.fix``, loads and slides): :func:`boundary`, :func:`boundary_loops`,
:func:`on_plane`, :func:`in_box`, :func:`nearest`.  Loads (N per node, (n, 3)): :func:`area_load` (per unit area,
lumped from the faces: own weight on a springs-only net), :func:`length_load` (per unit length of given edges).
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


@dataclass
class SurfaceMesh:
    """vertices (n, 3) m; faces: polygons (each an int64 array of 3 or more vertex indices); lines (m, 2): edges
    given as such (OBJ ``l`` records, meshio line cells); face_data: per-face attributes by name, (f,) arrays
    (meshio's cell data of the face cells; an OBJ's ``g`` / ``o`` group of each face as ``"group"``, strings)."""
    vertices: np.ndarray
    faces: list
    lines: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), np.int64))
    source: str = ""
    face_data: dict = field(default_factory=dict)

    @property
    def n_vertices(self) -> int:
        return len(self.vertices)


# ---------------------------------------------------------------------- reading
def _obj(path: Path) -> SurfaceMesh:
    V, F, L, G = [], [], [], []
    group = ""
    for no, line in enumerate(path.read_text().splitlines(), 1):
        parts = line.split("#", 1)[0].split()
        if not parts:
            continue
        tag, rest = parts[0], parts[1:]
        try:
            if tag in ("g", "o"):
                group = " ".join(rest)
            elif tag == "v":
                V.append([float(t) for t in rest[:3]])
                if len(rest) < 3:
                    raise ValueError("a vertex needs x y z")
            elif tag in ("f", "l"):
                idx = [int(t.split("/")[0]) for t in rest]
                idx = [i - 1 if i > 0 else len(V) + i for i in idx]
                if any(i < 0 or i >= len(V) for i in idx):
                    raise ValueError("an index refers to no vertex defined before it")
                if tag == "f":
                    if len(idx) < 3:
                        raise ValueError("a face needs 3 or more vertices")
                    F.append(np.array(idx, np.int64))
                    G.append(group)
                else:
                    L += [[a, b] for a, b in zip(idx[:-1], idx[1:])]
        except ValueError as exc:
            raise ValueError(f"{path}, line {no}: {exc} ({line.strip()[:60]!r})") from None
    fd = {"group": np.array(G, dtype=object)} if any(G) else {}
    return SurfaceMesh(np.array(V, float).reshape(-1, 3), F, np.array(L, np.int64).reshape(-1, 2), str(path), fd)


def _compas(path: Path) -> SurfaceMesh:
    try:
        import compas
        from compas.datastructures import Mesh
    except ImportError:
        raise ValueError(f"{path}: reading a COMPAS mesh needs compas: pip install 'weingarten[compas]'") from None
    obj = compas.json_load(str(path))
    if not isinstance(obj, Mesh):
        raise ValueError(f"{path}: a COMPAS JSON file of a {type(obj).__name__}, not a Mesh")
    V, F = obj.to_vertices_and_faces()
    return SurfaceMesh(np.array(V, float).reshape(-1, 3), [np.array(f, np.int64) for f in F], source=str(path))


def _meshio(path: Path) -> SurfaceMesh:
    try:
        import meshio
    except ImportError:
        raise ValueError(f"{path}: reading {path.suffix} needs meshio: pip install 'weingarten[plots]'") from None
    try:
        m = meshio.read(str(path))
    except Exception as exc:        # meshio raises its own ReadError, KeyError, ... for unreadable files
        raise ValueError(f"{path}: meshio could not read it: {exc}") from None
    F, L, data = [], [], {}
    for b, block in enumerate(m.cells):
        if block.type in ("triangle", "quad") or block.type.startswith("polygon"):
            F += [np.asarray(c, np.int64) for c in block.data]
            for name, blocks in m.cell_data.items():
                v = np.asarray(blocks[b])
                if v.ndim == 1:
                    data.setdefault(name, []).append(v.astype(float))
        elif block.type == "line":
            L.append(np.asarray(block.data, np.int64))
        elif block.type != "vertex":
            raise ValueError(f"{path}: cells of type {block.type!r} are not a surface (triangles, quads, polygons, lines)")
    X = np.asarray(m.points, float)
    if X.shape[1] == 2:
        X = np.c_[X, np.zeros(len(X))]
    face_data = {k: np.concatenate(v) for k, v in data.items() if sum(len(a) for a in v) == len(F)}
    return SurfaceMesh(X, F, np.concatenate(L) if L else np.zeros((0, 2), np.int64), str(path), face_data)


def read_mesh(path) -> SurfaceMesh:
    """Read a surface mesh: ``.obj`` (v, f and l records; quads and n-gons; ``v/vt/vn`` and negative indices),
    ``.json`` (a COMPAS mesh, through ``compas``), anything else through meshio.  ValueError naming the file
    (and the line) when it cannot be read or holds no surface."""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"{path}: no such file")
    suffix = path.suffix.lower()
    if suffix == ".obj":
        mesh = _obj(path)
    elif suffix == ".json":
        head = json.loads(path.read_text())
        if isinstance(head, dict) and head.get("format") == "weingarten-net":
            raise ValueError(f"{path} is a weingarten net: read it with load_net (the CLI's --net)")
        mesh = _compas(path)
    else:
        mesh = _meshio(path)
    if not len(mesh.vertices):
        raise ValueError(f"{path}: no vertices")
    if not mesh.faces and not len(mesh.lines):
        raise ValueError(f"{path}: no faces or lines")
    return mesh


# ---------------------------------------------------------------------- topology
def as_faces(faces) -> list:
    """Faces as a list of int64 arrays (from an (f, k) array or a list of sequences)."""
    if isinstance(faces, np.ndarray) and faces.ndim == 2:
        return [np.asarray(f, np.int64) for f in faces]
    return [np.asarray(f, np.int64).ravel() for f in faces]


def face_edges(faces) -> np.ndarray:
    """Every side of every face, (s, 2) in face order (an interior edge appears twice, once each way)."""
    if isinstance(faces, np.ndarray) and faces.ndim == 2:        # faces of one size (triangles): at once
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
                raise ValueError(f"the faces are oriented inconsistently (node {int(a)} starts two boundary edges): "
                                 f"orient them first (Net.from_mesh(orient=True), 'orient = true' in a problem)")
            raise ValueError(f"node {int(a)} is on two boundary loops (a non-manifold vertex): select its loops by hand")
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
            pair = ([f[0], f[1], f[2]], [f[0], f[2], f[3]]) if d02 <= d13 else ([f[0], f[1], f[3]], [f[1], f[2], f[3]])
            tris += [np.array(t) for t in pair]
            owner += [k, k]
        else:
            for m in range(1, n - 1):
                tris.append(np.array([f[0], f[m], f[m + 1]]))
                owner.append(k)
    Xn = np.concatenate([X, np.array(extra).reshape(-1, 3)]) if extra else X.copy()
    return Xn, np.array(tris, np.int64).reshape(-1, 3), np.array(owner, np.int64)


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


def face_values(mesh: SurfaceMesh, name: str, value):
    """Per-face values for ``name`` (film, weight, ...): a number; "attribute:KEY" (the mesh's numeric face data
    KEY); or a mapping {group: value} over the faces' ``group`` (an OBJ's g / o names), every group named."""
    n = len(mesh.faces)
    if isinstance(value, str):
        kind, _, key = value.partition(":")
        if kind != "attribute":
            raise ValueError(f"{name}: a number, 'attribute:KEY' or a table of groups, got {value!r}")
        if key not in mesh.face_data:
            import difflib
            near = difflib.get_close_matches(key, list(mesh.face_data), n=1)
            raise ValueError(f"{name}: the mesh has no face attribute {key!r}"
                             + (f" (did you mean {near[0]!r}?)" if near else "")
                             + f"; it has: {', '.join(mesh.face_data) or 'none'}")
        v = np.asarray(mesh.face_data[key])
        if v.dtype == object:
            raise ValueError(f"{name}: face attribute {key!r} is not numeric (a table {{group: value}} maps names)")
        return v.astype(float)
    if isinstance(value, dict):
        groups = mesh.face_data.get("group")
        if groups is None:
            raise ValueError(f"{name}: a table of groups needs faces in named groups (OBJ g or o records)")
        missing = sorted(set(groups.tolist()) - set(value))
        if missing:
            raise ValueError(f"{name}: no value for the faces of group {missing[0]!r} (the groups: "
                             f"{', '.join(sorted(set(groups.tolist())))})")
        extra = sorted(set(value) - set(groups.tolist()))
        if extra:
            raise ValueError(f"{name}: the mesh has no group {extra[0]!r}")
        return np.array([float(value[g]) for g in groups])
    return value if np.ndim(value) else float(value)


# ---------------------------------------------------------------------- selections
def on_plane(X, normal, point, tol: float = 1e-9) -> np.ndarray:
    """Nodes within tol (relative to the mesh size) of the plane through point with the given normal."""
    X = np.asarray(X, float)
    n = np.asarray(normal, float)
    if n.shape != (3,) or not np.linalg.norm(n) > 0:
        raise ValueError(f"on_plane: the normal must be a non-zero 3-vector, got {normal!r}")
    d = (X - np.asarray(point, float)) @ (n / np.linalg.norm(n))
    size = max(float(np.ptp(X, axis=0).max()), 1e-300)
    return np.flatnonzero(np.abs(d) <= tol * size)


def in_box(X, lo, hi) -> np.ndarray:
    """Nodes with lo <= x <= hi in every coordinate (m)."""
    X = np.asarray(X, float)
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    if lo.shape != (3,) or hi.shape != (3,):
        raise ValueError(f"in_box: lo and hi are 3-vectors, got {lo.tolist()}, {hi.tolist()}")
    return np.flatnonzero(np.all((X >= lo) & (X <= hi), axis=1))


def nearest(X, points) -> np.ndarray:
    """The node nearest to each given point ((k, 3) m), in the order given."""
    from scipy.spatial import cKDTree
    P = np.atleast_2d(np.asarray(points, float))
    if P.shape[1] != 3:
        raise ValueError(f"nearest: points are (k, 3), got shape {P.shape}")
    return cKDTree(np.asarray(X, float)).query(P)[1].astype(np.int64)


# ---------------------------------------------------------------------- loads
def _direction(d, what):
    d = np.asarray(d, float)
    if d.shape != (3,) or not np.all(np.isfinite(d)) or not np.linalg.norm(d) > 0:
        raise ValueError(f"{what}: the direction must be a finite, non-zero 3-vector, got {d.tolist()}")
    return d / np.linalg.norm(d)


def area_load(X, faces, w: float, direction=(0.0, 0.0, -1.0), lumping: str = "equal") -> np.ndarray:
    """Nodal forces (n, 3) N of a load w (N/m^2) per unit area of the faces along ``direction`` (default
    downwards: own weight).  ``lumping="equal"``: each face's share w A / k on its k vertices (A the area of the
    triangles joining its sides to its centroid); ``"dual"``: each vertex takes the part of each face nearer to it
    (the quadrilateral of the vertex, its two side midpoints and the centroid: the tributary area compas_fd's
    self-weight calculator lumps).  Both sum to w times the area.  Fixed loads at these positions; a film group's
    ``triangle_weight`` follows the geometry instead."""
    X = np.asarray(X, float)
    d = _direction(direction, "area_load")
    if lumping not in ("equal", "dual"):
        raise ValueError(f"area_load: lumping must be 'equal' or 'dual', got {lumping!r}")
    out = np.zeros_like(X)
    for f in as_faces(faces):
        c = X[f].mean(axis=0)
        P, Q = X[f], X[np.roll(f, -1)]
        if lumping == "equal":
            A = 0.5 * np.linalg.norm(np.cross(P - c, Q - c), axis=1).sum()
            np.add.at(out, f, (w * A / len(f)) * d)
        else:       # each side's half of its centroid triangle to each of its two ends (the barycentric dual cell)
            half = 0.25 * np.linalg.norm(np.cross(Q - P, c - P), axis=1)
            np.add.at(out, f, (w * half)[:, None] * d)
            np.add.at(out, np.roll(f, -1), (w * half)[:, None] * d)
    return out


def length_load(X, edges, w: float, direction=(0.0, 0.0, -1.0)) -> np.ndarray:
    """Nodal forces (n, 3) N of a load w (N/m) per unit length of the given edges ((m, 2)), half on each end."""
    X = np.asarray(X, float)
    e = np.asarray(edges, np.int64).reshape(-1, 2)
    d = _direction(direction, "length_load")
    L = np.linalg.norm(X[e[:, 1]] - X[e[:, 0]], axis=1)
    out = np.zeros_like(X)
    np.add.at(out, e[:, 0], 0.5 * w * L[:, None] * d)
    np.add.at(out, e[:, 1], 0.5 * w * L[:, None] * d)
    return out


# ---------------------------------------------------------------------- the net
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


def per_item(name, value, count, lengths=None):
    """A scalar, an array of count values, or ``("length", v0)`` (v0 times length / mean length) as count values."""
    if isinstance(value, (tuple, list)) and len(value) == 2 and value[0] == "length":
        if lengths is None:
            raise ValueError(f"{name}: 'length' applies to edges only")
        return float(value[1]) * lengths / lengths.mean()
    arr = np.asarray(value, float)
    if arr.ndim == 0:
        return np.full(count, float(arr))
    if arr.shape != (count,):
        raise ValueError(f"{name}: expected one value or {count} values, got shape {arr.shape}")
    return arr.copy()


def net_from_mesh(vertices, faces, springs: str = "edges", q=1.0, film=None, weight=None, pressure=None,
                  folds=None, triangulation: str = "fan", lines=None):
    """The Net of ``Net.from_mesh`` (see there)."""
    from .net import Net
    X = np.asarray(vertices, float)
    if X.ndim != 2 or X.shape[1] != 3:
        raise ValueError(f"vertices: expected shape (n, 3), got {X.shape}")
    faces = as_faces(faces)
    for k, f in enumerate(faces):
        if len(f) < 3:
            raise ValueError(f"face {k} has {len(f)} vertices (a face needs 3 or more)")
        if f.min() < 0 or f.max() >= len(X):
            raise ValueError(f"face {k} refers to vertex {int(f.max() if f.max() >= len(X) else f.min())} but the mesh "
                             f"has {len(X)} vertices")
    if lines is not None and len(lines):
        from .elements.base import as_index_array
        lines = as_index_array("lines", lines, 2)
        out = (lines < 0) | (lines >= len(X))
        if out.any():
            k = int(np.argmax(out.any(axis=1)))
            raise ValueError(f"line {k} refers to vertex {int(lines[k][out[k]][0])} but the mesh has {len(X)} vertices")
    used = np.zeros(len(X), bool)
    for f in faces:
        used[f] = True
    if lines is not None and len(lines):
        used[lines.ravel()] = True
    if not used.all():
        bad = np.flatnonzero(~used)
        raise ValueError(f"vertices {bad[:5].tolist()}{' and %d more' % (len(bad) - 5) if len(bad) > 5 else ''} are on no "
                         f"face or line (nothing would hold them); drop them first: weingarten.meshes.drop_unused")
    E = spring_edges(faces, springs)
    if lines is not None and len(lines):
        E = np.unique(np.sort(np.concatenate([E.reshape(-1, 2), np.asarray(lines, np.int64)]), axis=1), axis=0)
    kw = {}
    if len(E):
        L = np.linalg.norm(X[E[:, 1]] - X[E[:, 0]], axis=1)
        kw.update(springs=E, q=per_item("q", q, len(E), L))
    need_tri = film is not None or weight is not None or pressure is not None or folds is not None
    if need_tri and triangulation == "centroid" and film is None:
        raise ValueError("triangulation='centroid' needs film: its new centroid nodes are held by the film's triangles "
                         "alone (with weight or pressure only, nothing would hold them); use 'fan' or give film=T")
    if need_tri:
        X, tri, owner = triangulate(X, faces, triangulation)
        per_face = lambda name, v: per_item(name, v, len(faces))[owner]       # noqa: E731
        kw.update(triangles=tri, triangle_stress=per_face("film", film if film is not None else 0.0))
        if weight is not None:
            kw["triangle_weight"] = per_face("weight", weight)
        if pressure is not None:
            kw["triangle_pressure"] = per_face("pressure", pressure)
    net = Net(nodes=X, **kw)
    if folds is not None:
        from .elements.folds import folds_from_triangles
        fo = folds_from_triangles(net.triangles)
        net.update(folds=fo, fold_S=per_item("folds", folds, len(fo)))
    return net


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
    lone = np.ones(len(shared), bool)                     # the edge is used by exactly these two triangles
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
    from collections import defaultdict, deque
    by_edge = defaultdict(list)
    for k, (a, b, c) in enumerate(t):
        for u, v in ((a, b), (b, c), (c, a)):
            by_edge[(min(u, v), max(u, v))].append(k)
    for key, ks in by_edge.items():
        if len(ks) > 2:
            raise ValueError(f"edge {list(key)} is shared by {len(ks)} triangles {ks}: not a surface")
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
                        raise ValueError(f"triangles {k} and {m} cannot be oriented consistently (a non-orientable "
                                         f"surface)")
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
