"""The relaxation problem: a mesh, the rules that make it a net, and the run's options.

The CLI's ``--mesh`` flags and the ``--problem`` file are the same dictionary.

A problem file is TOML (``.toml``) or JSON (``.json``); paths in it are relative to the file::

    mesh = "roof.obj"                  # OBJ, COMPAS mesh JSON, or any format meshio reads
    springs = "edges"                  # edges | quad-edges | diagonals | none
    q = 1.0                            # N/m, or "length:1.0" (q0 L / mean L)
    film = 1.0                         # isotropic stress T of film triangles on the faces (N/m);
                                       # film, weight and pressure may also be "attribute:KEY"
                                       # (the mesh's face data KEY) or a table {group = value}
                                       # over an OBJ's g / o groups
    weight = 0.2                       # own weight per unit area (N/m^2), downwards, following the
                                       # geometry
    pressure = 0.5                     # along each face's normal (N/m^2)
    folds = 0.1                        # S (N) on the interior edges (Appendix D)
    triangulation = "fan"              # fan | centroid
    orient = false                     # orient the faces consistently first
    fix = ["boundary"]                 # rules (below); "RULE@xz" holds only those coordinates
    cables = ["loop:1=0.5"]            # a boundary loop as an edge cable of tension 0.5 N
    slide = ["loop:0=plane:0,0,1,0,0,0"]  # nodes sliding (moved onto it first): plane:n;p as 6
                                       # numbers, sphere:cx,cy,cz,r, line:px,py,pz,dx,dy,dz,
                                       # curve:x,y,z;x,y,z;...[;closed]
    point_loads = [[0, 0, 1, 0, 0, -2]]   # at the node nearest to (x, y, z): force (fx, fy, fz) N
    area_load = 0.1                    # a fixed load per unit area (N/m^2, -z), lumped at the
                                       # mesh's positions
    out = "roof.vtu"                   # .json, .obj or .vtu
    picture = "roof"                   # roof.png and roof.svg
    [relax]                            # relax() options: tol, max_iterations, damping, viscous,
    tol = 1e-10                        # stall_window, chunk, film_tangent

Vertices of the file on no face or line are dropped (``nodes:`` rules still count the file's
vertices). Node rules: ``boundary`` (every boundary node), ``loop:K`` (the K-th boundary loop, 0 the
longest), ``box:x0,y0,z0,x1,y1,z1``, ``plane:nx,ny,nz,px,py,pz`` (nodes on the plane through p with
normal n), ``nearest:x,y,z[;x,y,z...]``, ``nodes:i,j,...``.  Every key and rule is checked: a
misspelt one is an error that names it and the nearest known one.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from weingarten.elements.base import check_keys
from weingarten.elements.curves import nearest_ref
from weingarten.io import meshes
from weingarten.net import Net

KEYS = (
    "mesh",
    "springs",
    "q",
    "film",
    "weight",
    "pressure",
    "folds",
    "triangulation",
    "orient",
    "fix",
    "cables",
    "slide",
    "point_loads",
    "area_load",
    "out",
    "picture",
    "relax",
    "keep_partial",
)
SURFACES = ("plane", "sphere", "line", "curve")
RELAX_KEYS = (
    "tol",
    "max_iterations",
    "damping",
    "viscous",
    "stall_window",
    "chunk",
    "film_tangent",
)
RULES = ("boundary", "loop", "box", "plane", "nearest", "nodes")


def read(path) -> dict:
    """Read a problem file (TOML or JSON, by its suffix) into a dict.

    Parameters
    ----------
    path : str or os.PathLike
        The problem file, ``.toml`` or ``.json`` (the keys in the module docstring).

    Returns
    -------
    dict
        The problem, its keys checked; a relative ``mesh``, ``out`` or ``picture`` path is made
        relative to the file's directory (the path joined to it).

    Raises
    ------
    ValueError
        If the file does not exist, its suffix is neither ``.toml`` nor ``.json``, it does not
        parse, it is not a table, or a key is unknown (the message names the nearest known one).

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from weingarten.io import relax_problem
    >>> tmp = tempfile.TemporaryDirectory()
    >>> path = Path(tmp.name) / "roof.toml"
    >>> _ = path.write_text('''
    ... mesh = "roof.obj"
    ... q = 2.0
    ... fix = ["boundary"]
    ... [relax]
    ... tol = 1e-9
    ... ''')
    >>> d = relax_problem.read(path)
    >>> d["mesh"] == str(Path(tmp.name) / "roof.obj"), d["q"], d["fix"], d["relax"]
    (True, 2.0, ['boundary'], {'tol': 1e-09})
    >>> _ = path.write_text('fixed = ["boundary"]')
    >>> relax_problem.read(path)
    Traceback (most recent call last):
    ...
    ValueError: ...roof.toml: unknown key 'fixed' (did you mean 'fix'?)
    >>> tmp.cleanup()
    """
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"{path}: no such file")
    suffix = path.suffix.lower()
    if suffix not in (".toml", ".json"):
        raise ValueError(f"{path}: a problem file is .toml or .json")
    import tomllib

    try:
        d = tomllib.loads(path.read_text()) if suffix == ".toml" else json.loads(path.read_text())
    except (json.JSONDecodeError, tomllib.TOMLDecodeError) as exc:
        raise ValueError(f"{path}: {exc}") from None
    if not isinstance(d, dict):
        raise ValueError(f"{path}: expected a table of keys")
    check_keys(d, KEYS, f"{path}: ")
    for k in ("mesh", "out", "picture"):
        if k in d and isinstance(d[k], str):
            d[k] = str((path.parent / d[k]) if not Path(d[k]).is_absolute() else d[k])
    return d


def _numbers(text, count, rule):
    try:
        v = [float(t) for t in text.split(",")]
    except ValueError:
        raise ValueError(f"rule {rule!r}: expected {count} numbers separated by commas") from None
    if len(v) != count:
        raise ValueError(f"rule {rule!r}: expected {count} numbers, got {len(v)}")
    return v


def select(rule: str, X, faces, renumber=None) -> np.ndarray:
    """Return the nodes a node rule names.

    The rules (module docstring): ``boundary``, ``loop:K`` (the K-th boundary loop, 0 the
    longest), ``box:x0,y0,z0,x1,y1,z1``, ``plane:nx,ny,nz,px,py,pz``,
    ``nearest:x,y,z[;x,y,z...]`` and ``nodes:i,j,...``.

    Parameters
    ----------
    rule : str
        The rule, ``NAME`` or ``NAME:ARGUMENTS``.
    X : numpy.ndarray, shape (n, 3)
        The node positions (m).
    faces : list of array_like
        The faces (polygons of node indices), for ``boundary`` and ``loop:K``.
    renumber : numpy.ndarray, shape (v,), optional
        For ``nodes:``: ``renumber[i]`` is the net's node of the file's vertex i (-1 where the
        vertex was dropped, being on no face or line); the indices of ``nodes:`` are then the
        file's.  Default: the indices are the nodes'.

    Returns
    -------
    numpy.ndarray, shape (k,)
        The selected nodes (int64), at least one.

    Raises
    ------
    ValueError
        For an unknown rule (naming the nearest one), malformed arguments, a loop or a node out
        of range, a ``nodes:`` vertex that was dropped, or a rule that selects no node.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.io.relax_problem import select
    >>> X = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0.2]])
    >>> faces = [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]]
    >>> select("boundary", X, faces).tolist(), select("nearest:0.6,0.5,0", X, faces).tolist()
    ([0, 1, 2, 3], [4])
    >>> select("box:0,0,0,1,0,0", X, faces).tolist(), select("nodes:0,2", X, faces).tolist()
    ([0, 1], [0, 2])
    >>> select("boundry", X, faces)
    Traceback (most recent call last):
    ...
    ValueError: unknown node rule 'boundry' (did you mean 'boundary'?); the rules are ...
    """
    import difflib

    name, _, arg = str(rule).partition(":")
    name = name.strip()
    if name not in RULES:
        near = difflib.get_close_matches(name, RULES, n=1)
        raise ValueError(
            f"unknown node rule {name!r}"
            + (f" (did you mean {near[0]!r}?)" if near else "")
            + f"; the rules are {', '.join(RULES)}"
        )
    if name == "boundary":
        out = meshes.boundary(faces)
    elif name == "loop":
        loops = meshes.boundary_loops(faces)
        try:
            k = int(arg)
        except ValueError:
            raise ValueError(f"rule {rule!r}: expected loop:K with K an integer") from None
        if not 0 <= k < len(loops):
            raise ValueError(
                f"rule {rule!r}: the mesh has {len(loops)} boundary loops (0..{len(loops) - 1})"
            )
        out = loops[k]
    elif name == "box":
        v = _numbers(arg, 6, rule)
        out = meshes.in_box(X, v[:3], v[3:])
    elif name == "plane":
        v = _numbers(arg, 6, rule)
        out = meshes.on_plane(X, v[:3], v[3:])
    elif name == "nearest":
        out = meshes.nearest(X, [_numbers(p, 3, rule) for p in arg.split(";")])
    else:
        try:
            out = np.array([int(t) for t in arg.split(",")], np.int64)
        except ValueError:
            raise ValueError(f"rule {rule!r}: expected nodes:i,j,... with integers") from None
        size = len(X) if renumber is None else len(renumber)
        if out.min() < 0 or out.max() >= size:
            raise ValueError(f"rule {rule!r}: node out of range (the mesh has {size} vertices)")
        if renumber is not None:
            if np.any(renumber[out] < 0):
                raise ValueError(
                    f"rule {rule!r}: vertex {int(out[np.argmax(renumber[out] < 0)])} is on no face "
                    f"or line"
                )
            out = renumber[out]
    if not len(out):
        raise ValueError(f"rule {rule!r} selects no node")
    return np.asarray(out, np.int64)


def _slide(net, nodes, kind, arg, item):
    """Move the nodes onto the surface (nearest points), then let them slide on it."""
    if kind == "curve":
        parts = [p for p in arg.split(";") if p.strip()]
        closed = bool(parts) and parts[-1].strip() == "closed"
        pts = np.array([_numbers(p, 3, item) for p in (parts[:-1] if closed else parts)]).reshape(
            -1, 3
        )
        if len(pts) < 2 or np.any(np.linalg.norm(np.diff(pts, axis=0), axis=1) == 0):
            raise ValueError(
                f"slide {item!r}: a curve needs 2 or more points, no two in a row equal"
            )
        P = np.concatenate([pts, pts[:1]]) if closed else pts
        for i in nodes:
            net.nodes[i] = nearest_ref(net.nodes[i], P)[2]
        net.slide_on_curve(nodes, pts, closed=closed)
        return
    v = _numbers(arg, {"plane": 6, "sphere": 4, "line": 6}[kind], item)
    X = net.nodes
    if kind in ("plane", "line") and not np.linalg.norm(v[:3] if kind == "plane" else v[3:]) > 0:
        raise ValueError(
            f"slide {item!r}: the {'normal' if kind == 'plane' else 'direction'} must be non-zero"
        )
    if kind == "sphere" and (not v[3] > 0 or np.any(np.linalg.norm(X[nodes] - v[:3], axis=1) == 0)):
        raise ValueError(
            f"slide {item!r}: a sphere needs a radius > 0 and no selected node at its centre"
        )
    if kind == "plane":
        n = np.asarray(v[:3]) / np.linalg.norm(v[:3])
        X[nodes] -= ((X[nodes] - v[3:]) @ n)[:, None] * n
        net.slide_on_plane(nodes, v[:3], v[3:])
    elif kind == "sphere":
        c = np.asarray(v[:3])
        d = X[nodes] - c
        X[nodes] = c + v[3] * d / np.linalg.norm(d, axis=1)[:, None]
        net.slide_on_sphere(nodes, c, v[3])
    else:
        p, t = np.asarray(v[:3]), np.asarray(v[3:]) / np.linalg.norm(v[3:])
        X[nodes] = p + ((X[nodes] - p) @ t)[:, None] * t
        net.slide_on_line(nodes, p, t)


def build(d: dict):
    """Build the net and the relaxation options of a problem dict.

    The mesh is read (:func:`~weingarten.io.meshes.read_mesh`), the vertices on no face or line
    dropped and, with ``orient``, the faces oriented consistently; the net is made by
    :meth:`~weingarten.net.Net.from_mesh` (``springs``, ``q``, ``film``, ``weight``,
    ``pressure``, ``folds``, ``triangulation``, the mesh's lines).  Then, in this order: the
    ``fix`` rules (``RULE@xz`` holds only those coordinates), the ``cables`` (``loop:K=T``: the
    K-th boundary loop as an edge cable of tension T, N), the ``slide`` rules (the nodes moved
    onto the surface first), the ``point_loads`` (each added to the node nearest to its point)
    and the ``area_load`` (N/m^2 along -z, lumped at the nodes' positions, a fixed load).

    Parameters
    ----------
    d : dict
        The problem (the keys in the module docstring, as :func:`read` returns them); ``mesh``
        is required.

    Returns
    -------
    net : weingarten.net.Net
        The net.
    options : dict
        The ``[relax]`` table: keyword arguments of :func:`~weingarten.solvers.relax.relax`.

    Raises
    ------
    ValueError
        For an unknown key or ``[relax]`` option, no ``mesh``, a mesh that cannot be read, a
        ``q`` string other than ``"length:q0"``, coordinates other than x, y, z in a ``fix``
        rule, a malformed cable, slide or point load, an unknown surface, or a rule that fails
        (:func:`select`).

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from weingarten.io import relax_problem
    >>> tmp = tempfile.TemporaryDirectory()
    >>> mesh = Path(tmp.name) / "square.obj"
    >>> _ = mesh.write_text('''
    ... v 0 0 0
    ... v 1 0 0
    ... v 1 1 0
    ... v 0 1 0
    ... v 0.5 0.5 0.2
    ... f 1 2 5
    ... f 2 3 5
    ... f 3 4 5
    ... f 4 1 5
    ... ''')
    >>> d = {"mesh": str(mesh), "q": 1.0, "fix": ["boundary"],
    ...      "point_loads": [[0.5, 0.5, 0, 0, 0, -1.0]], "relax": {"tol": 1e-9}}
    >>> net, options = relax_problem.build(d)
    >>> net.n_nodes, len(net.springs), net.fixed.all(axis=1).tolist()
    (5, 8, [True, True, True, True, False])
    >>> net.loads[4].tolist(), options
    ([0.0, 0.0, -1.0], {'tol': 1e-09})
    >>> tmp.cleanup()
    """
    check_keys(d, KEYS)
    if "mesh" not in d:
        raise ValueError("a problem needs a mesh")
    m = meshes.read_mesh(d["mesh"])
    V, F, L, old = meshes.drop_unused(
        m.vertices, m.faces, m.lines
    )  # stray vertices of the file: dropped
    new = -np.ones(len(m.vertices), np.int64)
    new[old] = np.arange(len(old))
    if d.get("orient"):  # the selections below see the oriented faces too
        F = meshes.orient_faces(F)
    m = meshes.SurfaceMesh(V, F, L, m.source, m.face_data)
    per_face = {
        k: meshes.face_values(m, k, d[k])
        for k in ("film", "weight", "pressure")
        if d.get(k) is not None
    }
    q = d.get("q", 1.0)
    if isinstance(q, str):
        kind, _, v = q.partition(":")
        if kind != "length":
            raise ValueError(f"q: a number or 'length:q0', got {q!r}")
        q = ("length", float(v or 1.0))
    net = Net.from_mesh(
        m.vertices,
        m.faces,
        springs=d.get("springs", "edges"),
        q=q,
        film=per_face.get("film"),
        weight=per_face.get("weight"),
        pressure=per_face.get("pressure"),
        folds=d.get("folds"),
        triangulation=d.get("triangulation", "fan"),
        lines=m.lines,
    )
    X, faces = net.nodes, m.faces
    fix = d.get("fix", [])
    for rule in [fix] if isinstance(fix, str) else fix:
        rule, _, coords = str(rule).partition("@")
        coords = coords or "xyz"
        if set(coords) - set("xyz"):
            raise ValueError(f"fix {rule}@{coords}: the coordinates are some of x, y, z")
        net.fix(select(rule, X, faces, new), coords)
    cab = d.get("cables", [])
    edges, tension = [], []
    for item in [cab] if isinstance(cab, str) else cab:
        rule, _, T = str(item).partition("=")
        if not rule.startswith("loop:") or not T:
            raise ValueError(
                f"cables: expected 'loop:K=T' (a boundary "
                f"loop as a cable of tension T N), got {item!r}"
            )
        loop = select(rule, X, faces)
        edges.append(np.stack([loop, np.roll(loop, -1)], 1))
        tension.append(np.full(len(loop), float(T)))
    if edges:
        net.update(cables=np.concatenate(edges), cable_tension=np.concatenate(tension))
    sl = d.get("slide", [])
    for item in [sl] if isinstance(sl, str) else sl:
        rule, _, surf = str(item).partition("=")
        kind, _, arg = surf.partition(":")
        if kind not in SURFACES:
            import difflib

            near = difflib.get_close_matches(kind, SURFACES, n=1)
            raise ValueError(
                f"slide {item!r}: unknown surface {kind!r}"
                + (f" (did you mean {near[0]!r}?)" if near else "")
                + "; expected RULE=plane:..., sphere:..., line:... or curve:..."
            )
        nodes = select(rule, X, faces, new)
        _slide(net, nodes, kind, arg, item)
    for item in d.get("point_loads", []):
        v = np.asarray(item, float)
        if v.shape != (6,):
            raise ValueError(f"point_loads: expected [x, y, z, fx, fy, fz], got {item!r}")
        net.loads[meshes.nearest(X, v[:3])[0]] += v[3:]
    if d.get("area_load"):
        net.loads[:] += meshes.area_load(X, faces, float(d["area_load"]))
    opts = dict(d.get("relax", {}))
    check_keys(opts, RELAX_KEYS, "relax: ")
    return net, opts
