"""A user's own mesh: reading it, and the rules that turn it into a :class:`~weingarten.net.Net`.

    mesh = read_mesh("roof.obj")        # OBJ (quads, n-gons, lines), COMPAS mesh JSON, or any
                                        # format meshio reads (PLY, OFF, STL, VTU, Gmsh, ...)
    net = Net.from_mesh(mesh.vertices, mesh.faces, springs="edges", q=1.0)
    net.fix(boundary(mesh.faces))

Faces are polygons (lists of vertex indices, 3 or more, in order).  Film triangles come from them
(:func:`triangulate`): a triangle is kept, a quad is split along its shorter diagonal, an n-gon
(n > 4) is fanned from its first vertex (``"fan"``, the default), or every face of 4 or more
vertices gets a new node at its centroid joined to each side (``"centroid"``, which keeps a
non-convex n-gon's triangles inside it).  Springs go on the edges of the faces (``"edges"``), on
those of the quads only (``"quad-edges"``), on the quads' diagonals (``"diagonals"``: the 45-degree
net of Figure 15) or nowhere (``"none"``).  Units are those of the file (m).

Selections (node indices, for ``Net.fix``, loads and slides): :func:`boundary`,
:func:`boundary_loops`, :func:`on_plane`, :func:`in_box`, :func:`nearest`.  Loads (N per node, (n,
3)): :func:`area_load` (per unit area, lumped from the faces: own weight on a springs-only net),
:func:`length_load` (per unit length of given edges).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from weingarten.net import net_from_mesh, per_item
from weingarten.topology import (
    SPRING_RULES,
    as_faces,
    boundary,
    boundary_edges,
    boundary_loops,
    drop_unused,
    face_edges,
    fan_triangles,
    inconsistent_pair,
    orient,
    orient_faces,
    spring_edges,
    triangulate,
    unique_edges,
)


@dataclass
class SurfaceMesh:
    """A surface mesh as read from a file: vertices, polygon faces, lines and per-face data.

    Attributes
    ----------
    vertices : numpy.ndarray, shape (n, 3)
        The vertex positions (m: the units of the file).
    faces : list of numpy.ndarray
        The faces: polygons, each an int64 array of 3 or more vertex indices, in order.
    lines : numpy.ndarray, shape (m, 2)
        Edges given as such (OBJ ``l`` records, meshio line cells), int64; default none.
    source : str
        The file the mesh was read from; default ``""``.
    face_data : dict
        Per-face attributes by name, (f,) arrays: meshio's cell data of the face cells; an OBJ's
        ``g`` / ``o`` group of each face as ``"group"`` (strings).  Default empty.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.io.meshes import SurfaceMesh
    >>> X = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.0]])
    >>> mesh = SurfaceMesh(X, [np.array([0, 1, 2, 3])])
    >>> mesh.n_vertices, mesh.lines.shape, mesh.face_data
    (4, (0, 2), {})
    """

    vertices: np.ndarray
    faces: list
    lines: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), np.int64))
    source: str = ""
    face_data: dict = field(default_factory=dict)

    @property
    def n_vertices(self) -> int:
        """The number of vertices.

        Returns
        -------
        int
            The number of rows of ``vertices``.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.io.meshes import SurfaceMesh
        >>> SurfaceMesh(np.zeros((5, 3)), []).n_vertices
        5
        """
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
    return SurfaceMesh(
        np.array(V, float).reshape(-1, 3), F, np.array(L, np.int64).reshape(-1, 2), str(path), fd
    )


def _compas(path: Path) -> SurfaceMesh:
    try:
        import compas
        from compas.datastructures import Mesh
    except ImportError:
        raise ValueError(
            f"{path}: reading a COMPAS mesh needs compas: pip install 'weingarten[compas]'"
        ) from None
    obj = compas.json_load(str(path))
    if not isinstance(obj, Mesh):
        raise ValueError(f"{path}: a COMPAS JSON file of a {type(obj).__name__}, not a Mesh")
    V, F = obj.to_vertices_and_faces()
    return SurfaceMesh(
        np.array(V, float).reshape(-1, 3), [np.array(f, np.int64) for f in F], source=str(path)
    )


def _meshio(path: Path) -> SurfaceMesh:
    try:
        import meshio
    except ImportError:
        raise ValueError(
            f"{path}: reading {path.suffix} needs meshio: pip install 'weingarten[plots]'"
        ) from None
    try:
        m = meshio.read(str(path))
    except Exception as exc:  # meshio raises its own ReadError, KeyError, ... for unreadable files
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
            raise ValueError(
                f"{path}: cells of type {block.type!r} are not "
                f"a surface (triangles, quads, polygons, lines)"
            )
    X = np.asarray(m.points, float)
    if X.shape[1] == 2:
        X = np.c_[X, np.zeros(len(X))]
    face_data = {k: np.concatenate(v) for k, v in data.items() if sum(len(a) for a in v) == len(F)}
    return SurfaceMesh(
        X, F, np.concatenate(L) if L else np.zeros((0, 2), np.int64), str(path), face_data
    )


def read_mesh(path) -> SurfaceMesh:
    """Read a surface mesh from a file.

    The format follows the suffix: ``.obj`` (``v``, ``f`` and ``l`` records; quads and n-gons;
    ``v/vt/vn`` and negative indices; ``g`` / ``o`` groups as the face data ``"group"``),
    ``.json`` (a COMPAS mesh, through ``compas``), anything else through meshio (PLY, OFF, STL,
    VTU, Gmsh, ...: its triangle, quad and polygon cells are the faces, its line cells the lines,
    its numeric per-cell data of the faces the face data; 2-D points get z = 0).

    Parameters
    ----------
    path : str or os.PathLike
        The mesh file.

    Returns
    -------
    SurfaceMesh
        The vertices, faces, lines and face data, ``source`` the path.

    Raises
    ------
    ValueError
        Naming the file (and for an OBJ the line) when it does not exist, cannot be read (a
        malformed record, an index to no vertex, a missing ``compas`` or ``meshio``, cells that
        are not a surface), is a weingarten net (read it with :func:`~weingarten.net.load_net`),
        or holds no vertices or no faces and lines.  A ``.json`` file that is not JSON raises
        :class:`json.JSONDecodeError`, a ValueError.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from weingarten.io.meshes import read_mesh
    >>> tmp = tempfile.TemporaryDirectory()
    >>> path = Path(tmp.name) / "roof.obj"
    >>> _ = path.write_text('''
    ... v 0 0 0
    ... v 1 0 0
    ... v 1 1 0
    ... v 0 1 0
    ... g roof
    ... f 1/1 2/2 3/3 4/4
    ... l -4 -2
    ... ''')
    >>> mesh = read_mesh(path)
    >>> mesh.n_vertices, [f.tolist() for f in mesh.faces], mesh.lines.tolist()
    (4, [[0, 1, 2, 3]], [[0, 2]])
    >>> mesh.face_data["group"].tolist()
    ['roof']
    >>> _ = path.write_text("f 1 2 3")
    >>> read_mesh(path)
    Traceback (most recent call last):
    ...
    ValueError: ...roof.obj, line 1: an index refers to no vertex defined before it ('f 1 2 3')
    >>> tmp.cleanup()
    """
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


def face_values(mesh: SurfaceMesh, name: str, value):
    """Return the per-face values a problem gives for ``name`` (film, weight, pressure, ...).

    Parameters
    ----------
    mesh : SurfaceMesh
        The mesh whose faces take the values.
    name : str
        The quantity's name, for the messages.
    value : float, str, dict or array_like
        A number (returned as a float); ``"attribute:KEY"``, the mesh's numeric face data KEY;
        a mapping ``{group: value}`` over the faces' ``"group"`` (an OBJ's ``g`` / ``o`` names),
        every group named; or an array (returned as it is).

    Returns
    -------
    float or numpy.ndarray, shape (f,)
        The number, or one float per face.

    Raises
    ------
    ValueError
        For a string other than ``"attribute:KEY"``, an attribute the mesh does not have (naming
        the nearest one) or that is not numeric, a table on a mesh without groups, or a table
        that misses a group or names one the mesh does not have.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.io.meshes import SurfaceMesh, face_values
    >>> X = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0.2]])
    >>> faces = [np.array(f) for f in ([0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4])]
    >>> mesh = SurfaceMesh(X, faces, face_data={"group": np.array(["a", "a", "b", "b"], object)})
    >>> face_values(mesh, "film", 0.5), face_values(mesh, "film", {"a": 1, "b": 2}).tolist()
    (0.5, [1.0, 1.0, 2.0, 2.0])
    >>> face_values(mesh, "film", {"a": 1})
    Traceback (most recent call last):
    ...
    ValueError: film: no value for the faces of group 'b' (the groups: a, b)
    """
    len(mesh.faces)
    if isinstance(value, str):
        kind, _, key = value.partition(":")
        if kind != "attribute":
            raise ValueError(
                f"{name}: a number, 'attribute:KEY' or a table of groups, got {value!r}"
            )
        if key not in mesh.face_data:
            import difflib

            near = difflib.get_close_matches(key, list(mesh.face_data), n=1)
            raise ValueError(
                f"{name}: the mesh has no face attribute {key!r}"
                + (f" (did you mean {near[0]!r}?)" if near else "")
                + f"; it has: {', '.join(mesh.face_data) or 'none'}"
            )
        v = np.asarray(mesh.face_data[key])
        if v.dtype == object:
            raise ValueError(
                f"{name}: face attribute {key!r} is not "
                f"numeric (a table {{group: value}} maps names)"
            )
        return v.astype(float)
    if isinstance(value, dict):
        groups = mesh.face_data.get("group")
        if groups is None:
            raise ValueError(
                f"{name}: a table of groups needs faces in named groups (OBJ g or o records)"
            )
        missing = sorted(set(groups.tolist()) - set(value))
        if missing:
            raise ValueError(
                f"{name}: no value for the faces of group {missing[0]!r} (the groups: "
                f"{', '.join(sorted(set(groups.tolist())))})"
            )
        extra = sorted(set(value) - set(groups.tolist()))
        if extra:
            raise ValueError(f"{name}: the mesh has no group {extra[0]!r}")
        return np.array([float(value[g]) for g in groups])
    return value if np.ndim(value) else float(value)


# ---------------------------------------------------------------------- selections
def on_plane(X, normal, point, tol: float = 1e-9) -> np.ndarray:
    """Return the nodes on a plane, within a tolerance relative to the mesh's size.

    Parameters
    ----------
    X : array_like, shape (n, 3)
        The node positions (m).
    normal : array_like, shape (3,)
        The plane's normal (any non-zero length).
    point : array_like, shape (3,)
        A point of the plane (m).
    tol : float, default 1e-9
        The largest distance from the plane, as a fraction of the largest extent of the nodes'
        bounding box.

    Returns
    -------
    numpy.ndarray, shape (k,)
        The indices of the nodes on the plane, ascending.

    Raises
    ------
    ValueError
        If the normal is not a non-zero 3-vector.

    Examples
    --------
    >>> from weingarten.io.meshes import on_plane
    >>> X = [[0, 0, 0], [3, 0, 0], [2, 1, 0], [1, 1, 0]]
    >>> on_plane(X, [0, 1, 0], [0, 1, 0]).tolist()
    [2, 3]
    """
    X = np.asarray(X, float)
    n = np.asarray(normal, float)
    if n.shape != (3,) or not np.linalg.norm(n) > 0:
        raise ValueError(f"on_plane: the normal must be a non-zero 3-vector, got {normal!r}")
    d = (X - np.asarray(point, float)) @ (n / np.linalg.norm(n))
    size = max(float(np.ptp(X, axis=0).max()), 1e-300)
    return np.flatnonzero(np.abs(d) <= tol * size)


def in_box(X, lo, hi) -> np.ndarray:
    """Return the nodes inside an axis-aligned box, its faces included.

    Parameters
    ----------
    X : array_like, shape (n, 3)
        The node positions (m).
    lo : array_like, shape (3,)
        The box's lowest corner (m).
    hi : array_like, shape (3,)
        The box's highest corner (m).

    Returns
    -------
    numpy.ndarray, shape (k,)
        The indices of the nodes with lo <= x <= hi in every coordinate, ascending.

    Raises
    ------
    ValueError
        If ``lo`` or ``hi`` is not a 3-vector.

    Examples
    --------
    >>> from weingarten.io.meshes import in_box
    >>> X = [[0, 0, 0], [3, 0, 0], [2, 1, 0], [1, 1, 0]]
    >>> in_box(X, [0.5, -1, -1], [2.5, 2, 1]).tolist()
    [2, 3]
    """
    X = np.asarray(X, float)
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    if lo.shape != (3,) or hi.shape != (3,):
        raise ValueError(f"in_box: lo and hi are 3-vectors, got {lo.tolist()}, {hi.tolist()}")
    return np.flatnonzero(np.all((X >= lo) & (X <= hi), axis=1))


def nearest(X, points) -> np.ndarray:
    """Return the node nearest to each given point, in the order given.

    Parameters
    ----------
    X : array_like, shape (n, 3)
        The node positions (m).
    points : array_like, shape (k, 3) or (3,)
        The points (m); one point may be given as a 3-vector.

    Returns
    -------
    numpy.ndarray, shape (k,)
        The index (int64) of the node nearest to each point.

    Raises
    ------
    ValueError
        If the points are not 3-vectors.

    Examples
    --------
    >>> from weingarten.io.meshes import nearest
    >>> X = [[0, 0, 0], [3, 0, 0], [2, 1, 0], [1, 1, 0]]
    >>> nearest(X, [[2.9, 0.1, 0], [0, 0.2, 0]]).tolist(), nearest(X, [1, 1, 1]).tolist()
    ([1, 0], [3])
    """
    from scipy.spatial import cKDTree

    P = np.atleast_2d(np.asarray(points, float))
    if P.shape[1] != 3:
        raise ValueError(f"nearest: points are (k, 3), got shape {P.shape}")
    return cKDTree(np.asarray(X, float)).query(P)[1].astype(np.int64)


# ---------------------------------------------------------------------- loads
def _direction(d, what):
    d = np.asarray(d, float)
    if d.shape != (3,) or not np.all(np.isfinite(d)) or not np.linalg.norm(d) > 0:
        raise ValueError(
            f"{what}: the direction must be a finite, non-zero 3-vector, got {d.tolist()}"
        )
    return d / np.linalg.norm(d)


def area_load(X, faces, w: float, direction=(0.0, 0.0, -1.0), lumping: str = "equal") -> np.ndarray:
    """Return the nodal forces of a load per unit area of the faces.

    These are fixed loads at these positions; a film group's ``triangle_weight`` follows the
    geometry instead.  Both lumpings sum to w times the area.

    Parameters
    ----------
    X : array_like, shape (n, 3)
        The node positions (m).
    faces : array_like
        The faces: an (f, k) integer array or a sequence of vertex-index sequences.
    w : float
        The load per unit area (N/m^2).
    direction : array_like, shape (3,), default (0, 0, -1)
        The load's direction (normalised; default downwards: own weight).
    lumping : {"equal", "dual"}, default "equal"
        ``"equal"``: each face's share w A / k on its k vertices (A the area of the triangles
        joining its sides to its centroid); ``"dual"``: each vertex takes the part of each face
        nearer to it (the quadrilateral of the vertex, its two side midpoints and the centroid:
        the tributary area compas_fd's self-weight calculator lumps).

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        The nodal forces (N).

    Raises
    ------
    ValueError
        If the direction is not a finite, non-zero 3-vector or ``lumping`` is unknown.

    Examples
    --------
    A trapezoid of area 2 m^2 under 1 N/m^2:

    >>> from weingarten.io.meshes import area_load
    >>> X = [[0, 0, 0], [3, 0, 0], [2, 1, 0], [1, 1, 0]]
    >>> area_load(X, [[0, 1, 2, 3]], 1.0)[:, 2].tolist()
    [-0.5, -0.5, -0.5, -0.5]
    >>> F = area_load(X, [[0, 1, 2, 3]], 1.0, lumping="dual")
    >>> F[:, 2].round(6).tolist(), round(float(F[:, 2].sum()), 6)
    ([-0.625, -0.625, -0.375, -0.375], -2.0)
    """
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
        else:
            # each side's half of its centroid triangle to each of its two ends (the barycentric
            # dual cell)
            half = 0.25 * np.linalg.norm(np.cross(Q - P, c - P), axis=1)
            np.add.at(out, f, (w * half)[:, None] * d)
            np.add.at(out, np.roll(f, -1), (w * half)[:, None] * d)
    return out


def length_load(X, edges, w: float, direction=(0.0, 0.0, -1.0)) -> np.ndarray:
    """Return the nodal forces of a load per unit length of the given edges, half on each end.

    Parameters
    ----------
    X : array_like, shape (n, 3)
        The node positions (m).
    edges : array_like, shape (m, 2)
        The loaded edges (node indices).
    w : float
        The load per unit length (N/m).
    direction : array_like, shape (3,), default (0, 0, -1)
        The load's direction (normalised; default downwards).

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        The nodal forces (N).

    Raises
    ------
    ValueError
        If the direction is not a finite, non-zero 3-vector.

    Examples
    --------
    >>> from weingarten.io.meshes import length_load
    >>> X = [[0, 0, 0], [3, 0, 0], [2, 1, 0], [1, 1, 0]]
    >>> length_load(X, [[0, 1], [1, 2]], 2.0, direction=(0, -1, 0))[:, 1].round(6).tolist()
    [-3.0, -4.414214, -1.414214, 0.0]
    """
    X = np.asarray(X, float)
    e = np.asarray(edges, np.int64).reshape(-1, 2)
    d = _direction(direction, "length_load")
    L = np.linalg.norm(X[e[:, 1]] - X[e[:, 0]], axis=1)
    out = np.zeros_like(X)
    np.add.at(out, e[:, 0], 0.5 * w * L[:, None] * d)
    np.add.at(out, e[:, 1], 0.5 * w * L[:, None] * d)
    return out


__all__ = [
    "SurfaceMesh",
    "read_mesh",
    "face_values",
    "on_plane",
    "in_box",
    "nearest",
    "area_load",
    "length_load",
    # the topology and the mesh rules, offered here beside the readers (defined in
    # weingarten.topology and weingarten.net)
    "SPRING_RULES",
    "as_faces",
    "boundary",
    "boundary_edges",
    "boundary_loops",
    "drop_unused",
    "face_edges",
    "fan_triangles",
    "inconsistent_pair",
    "orient",
    "orient_faces",
    "spring_edges",
    "triangulate",
    "unique_edges",
    "net_from_mesh",
    "per_item",
]
