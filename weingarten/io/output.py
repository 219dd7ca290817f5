"""Writers of relaxed nets: ``.json``, ``.obj`` and ``.vtu``.

``.json`` holds the solver's result format plus measured fields, ``.obj`` the nodes, springs as
``l`` lines and triangles as ``f`` faces, and ``.vtu`` (via meshio) per-node and per-cell data for
ParaView.  Every writer goes through a temporary file and a rename, so a failed write never leaves
a half-written file at the destination.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

FORMATS = (".json", ".obj", ".vtu")


def result_dict(result, net) -> dict:
    """Return the ``weingarten-result`` JSON object of a solver's result (format version 1).

    Parameters
    ----------
    result : weingarten.result.Result
        The result of :func:`~weingarten.solvers.relax.relax` (or another solver).
    net : weingarten.net.Net
        The net that was solved, stored under ``"net"`` (:meth:`~weingarten.net.Net.to_dict`).

    Returns
    -------
    dict
        JSON-able: ``format``, ``version``, the run's stop (``converged``, ``reason``,
        ``iterations``, ``seconds``, ``residual``, ...), the state and its fields as lists
        (``nodes``, ``residuals``, ``reactions``, ``spring_forces``, ...), the groups'
        ``members``, the ``solver`` and its ``stats``, and the ``net``.

    Examples
    --------
    >>> import weingarten as wg
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
    >>> net.loads[4] = [0, 0, -1.0]
    >>> result = wg.newton(net)
    >>> from weingarten.io.output import result_dict
    >>> d = result_dict(result, net)
    >>> d["format"], d["version"], d["converged"], d["spring_forces"]
    ('weingarten-result', 1, True, [0.75, 0.75, 0.75, 0.75])
    """
    r = result
    return {
        "format": "weingarten-result",
        "version": 1,
        "converged": r.converged,
        "reason": r.reason,
        "iterations": r.iterations,
        "seconds": r.seconds,
        "residual": r.residual,
        "reference_force": r.reference_force,
        "worst_node": r.worst_node,
        "nodes": r.nodes.tolist(),
        "residuals": r.residuals.tolist(),
        "reactions": None if r.reactions is None else r.reactions.tolist(),
        "spring_forces": r.spring_forces.tolist(),
        "spring_lengths": r.spring_lengths.tolist(),
        "triangle_stress": r.triangle_stress.tolist(),
        "features": list(r.features),
        "pressure": r.pressure,
        "bar_forces": None if r.bar_forces is None else r.bar_forces.tolist(),
        "force_residual": r.force_residual,
        "constraint_error": r.constraint_error,
        "best_iteration": r.best_iteration,
        "final_nodes": None if r.final_nodes is None else r.final_nodes.tolist(),
        "members": {
            k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in r.members.items()
        },
        "solver": r.solver,
        "stats": {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in r.stats.items()},
        "net": net.to_dict(),
    }


def check_path(path) -> Path:
    """Check an output path before any work is done.

    Parameters
    ----------
    path : str or os.PathLike
        The output file: ``.json``, ``.obj`` or ``.vtu``.

    Returns
    -------
    pathlib.Path
        The path.

    Raises
    ------
    ValueError
        For an unknown suffix, a parent directory that does not exist (or is not a directory), a
        path that is a directory, or ``.vtu`` without meshio.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from weingarten.io.output import check_path
    >>> tmp = tempfile.TemporaryDirectory()
    >>> check_path(Path(tmp.name) / "out.json").name
    'out.json'
    >>> check_path(Path(tmp.name) / "out.txt")
    Traceback (most recent call last):
    ...
    ValueError: ...out.txt: unknown output format '.txt'; use one of .json, .obj, .vtu
    >>> tmp.cleanup()
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in FORMATS:
        raise ValueError(
            f"{path}: unknown output format {suffix or '(no suffix)'!r}; "
            f"use one of {', '.join(FORMATS)}"
        )
    parent = path.parent if str(path.parent) else Path(".")
    if not parent.is_dir():
        raise ValueError(f"{path}: the directory {parent} does not exist")
    if path.is_dir():
        raise ValueError(f"{path} is a directory")
    if suffix == ".vtu":
        try:
            import meshio  # noqa: F401
        except ImportError:
            raise ValueError("writing .vtu needs meshio: pip install 'weingarten[plots]'") from None
    return path


def _atomic(path: Path, write):
    path = Path(path)
    tmp = path.with_name(f".{path.stem}.tmp{os.getpid()}{path.suffix}")
    try:
        write(tmp)
        tmp.replace(path)
    except OSError as exc:  # the message names the destination, never the temporary file
        raise OSError(f"could not write {path}: {exc.strerror or exc}") from None
    finally:
        if tmp.exists():
            tmp.unlink()
    return path


def _clean(a):
    a = np.asarray(a, float)
    return np.where(np.isfinite(a), a, np.nan)


def write(
    path,
    nodes,
    springs=None,
    triangles=None,
    node_data=None,
    cell_data=None,
    doc=None,
    line_data=None,
) -> Path:
    """Write a net to a file, ``.json``, ``.obj`` or ``.vtu`` by its suffix.

    ``.json``: ``doc`` with ``"nodes"`` (unless ``doc`` has them) and ``"fields"``:
    ``{"node": node_data, "cell": cell_data}``, each flattened, non-finite values as null.
    ``.obj``: the nodes (``v``, 17 significant digits), the springs (``l``) and the triangles
    (``f``).  ``.vtu``: the springs as line cells and the triangles as triangle cells (vertex
    cells when there are neither), ``node_data`` as point data, ``cell_data`` and ``line_data``
    as cell data, non-finite values as NaN; a VTU field covers every cell, so a triangle field
    reads NaN on the lines and a line field NaN on the triangles.

    Parameters
    ----------
    path : str or os.PathLike
        The output file.
    nodes : array_like, shape (n, 3)
        The node positions (m).
    springs : array_like, shape (s, 2), optional
        The lines (node indices); default none.
    triangles : array_like, shape (t, 3), optional
        The triangles (node indices); default none.
    node_data : dict, optional
        ``{name: (n,) or (n, 3) array}``, per node.
    cell_data : dict, optional
        ``{name: (t,) array}``, per triangle.
    doc : dict, optional
        A JSON-able dict merged into the ``.json`` output (e.g. :func:`result_dict` plus a
        scene's checks).
    line_data : dict, optional
        ``{name: (s,) array}``, per line (spring); ``.vtu`` only.

    Returns
    -------
    pathlib.Path
        The path written.

    Raises
    ------
    ValueError
        For an unknown suffix, or ``.vtu`` without meshio.
    OSError
        If the file cannot be written (the message names the destination).

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from weingarten.io.output import write
    >>> tmp = tempfile.TemporaryDirectory()
    >>> X = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    >>> path = write(Path(tmp.name) / "net.obj", X, springs=[[0, 1]], triangles=[[0, 1, 2]])
    >>> print(path.read_text())
    # weingarten relaxed net
    v 0 0 0
    v 1 0 0
    v 0 1 0
    l 1 2
    f 1 2 3
    >>> import json
    >>> path = write(Path(tmp.name) / "net.json", X, node_data={"z": [0.0, 0.5, float("nan")]})
    >>> json.loads(path.read_text())["fields"]
    {'node': {'z': [0.0, 0.5, None]}, 'cell': {}}
    >>> tmp.cleanup()
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in FORMATS:
        raise ValueError(
            f"{path}: unknown output format {suffix!r}; use one of {', '.join(FORMATS)}"
        )
    X = np.asarray(nodes, float)
    springs = np.zeros((0, 2), np.int64) if springs is None else np.asarray(springs, np.int64)
    triangles = np.zeros((0, 3), np.int64) if triangles is None else np.asarray(triangles, np.int64)
    node_data = node_data or {}
    cell_data = cell_data or {}
    if suffix == ".json":
        d = dict(doc or {})
        d.setdefault("nodes", X.tolist())
        d["fields"] = {
            "node": {
                k: [None if not np.isfinite(x) else float(x) for x in np.ravel(v)]
                for k, v in node_data.items()
            },
            "cell": {
                k: [None if not np.isfinite(x) else float(x) for x in np.ravel(v)]
                for k, v in cell_data.items()
            },
        }
        return _atomic(path, lambda t: t.write_text(json.dumps(d)))
    if suffix == ".obj":

        def w(t):
            with open(t, "w") as fh:
                fh.write("# weingarten relaxed net\n")
                for x in X:
                    fh.write(f"v {x[0]:.17g} {x[1]:.17g} {x[2]:.17g}\n")
                for i, j in springs:
                    fh.write(f"l {i + 1} {j + 1}\n")
                for i, j, k in triangles:
                    fh.write(f"f {i + 1} {j + 1} {k + 1}\n")

        return _atomic(path, w)
    try:
        import meshio
    except ImportError as exc:
        raise ValueError(
            "writing .vtu needs meshio: pip install meshio (or the 'plots' extra)"
        ) from exc
    cells, cdata = [], {}
    if len(springs):
        cells.append(("line", springs))
    if len(triangles):
        cells.append(("triangle", triangles))
    line_data = line_data or {}
    for name in set(cell_data) | set(line_data):
        blocks = []
        for kind, c in cells:
            src = cell_data if kind == "triangle" else line_data
            v = np.asarray(src[name], float) if name in src else np.full(len(c), np.nan)
            blocks.append(_clean(v))
        cdata[name] = blocks
    mesh = meshio.Mesh(
        X,
        cells or [("vertex", np.arange(len(X))[:, None])],
        point_data={k: _clean(v) for k, v in node_data.items()},
        cell_data=cdata,
    )
    return _atomic(path, lambda t: meshio.write(t, mesh, file_format="vtu", compression=None))


def net_fields(net, result) -> tuple:
    """Return the fields of a relaxed net for a ``.vtu``: per node, line element and triangle.

    Parameters
    ----------
    net : weingarten.net.Net
        The net that was solved.
    result : weingarten.result.Result
        Its result (positions, residuals, reactions, member forces).

    Returns
    -------
    blocks : list of numpy.ndarray
        One (e, 2) block of node indices per kind of line element present: springs, cables,
        bars, elastic bars, in that order.
    triangles : numpy.ndarray, shape (t, 3)
        The net's triangles.
    node_data : dict
        Per node: ``residual``, ``reaction`` and ``load`` ((n, 3), N), ``residual_norm``
        (|residual|, N) and ``fixed`` (0/1 per coordinate, (n, 3)).
    line_data : dict
        ``kind`` (0 springs, 1 cables, 2 bars, 3 elastic bars), ``force`` (N, NaN where not
        known), ``length`` (m) and ``q`` = force/length (N/m): each a list of one array per block.
    triangle_data : dict
        Per triangle: ``T``, the isotropic stress (N/m; NaN where not known), and ``area``
        (m^2); empty without triangles.

    Examples
    --------
    >>> import weingarten as wg
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
    >>> net.loads[4] = [0, 0, -1.0]
    >>> result = wg.newton(net)
    >>> from weingarten.io.output import net_fields
    >>> blocks, triangles, node, lines, tris = net_fields(net, result)
    >>> [b.tolist() for b in blocks], triangles.shape, tris
    ([[[0, 4], [1, 4], [2, 4], [3, 4]]], (0, 3), {})
    >>> node["reaction"][0].round(6).tolist(), lines["length"][0].round(6).tolist()
    ([-0.5, -0.5, 0.25], [0.75, 0.75, 0.75, 0.75])
    """
    X = result.nodes
    node = {
        "residual": result.residuals,
        "residual_norm": np.linalg.norm(result.residuals, axis=1),
        "reaction": result.reactions,
        "load": net.loads,
        "fixed": net.fixed.astype(np.int8),
    }
    blocks, ldata = [], {"kind": [], "force": [], "length": [], "q": []}
    kinds = (
        ("springs", "springs", lambda: result.spring_forces),
        ("cables", "cables", lambda: net.cable_tension),
        ("bars", "bars", lambda: result.bar_forces),
        ("elastic_bars", "elastic_bars", lambda: result.elastic_bar_forces),
    )
    for code, (group, field, force) in enumerate(kinds):
        g = net.group(group)
        if g is None or not len(g):
            continue
        e = np.asarray(getattr(net, field), np.int64)
        L = np.linalg.norm(X[e[:, 1]] - X[e[:, 0]], axis=1)
        F = force()
        F = np.full(len(e), np.nan) if F is None or len(F) != len(e) else np.asarray(F, float)
        blocks.append(e)
        ldata["kind"].append(np.full(len(e), code, float))
        ldata["force"].append(F)
        ldata["length"].append(L)
        with np.errstate(divide="ignore", invalid="ignore"):
            ldata["q"].append(F / L)
    tri = net.triangles
    tdata = {}
    if len(tri):
        T = result.triangle_stress
        tdata = {
            "T": np.asarray(T, float) if len(T) == len(tri) else np.full(len(tri), np.nan),
            "area": 0.5
            * np.linalg.norm(
                np.cross(X[tri[:, 1]] - X[tri[:, 0]], X[tri[:, 2]] - X[tri[:, 0]]), axis=1
            ),
        }
    return blocks, tri, node, ldata, tdata


def write_result(path, net, result, extra_node=None) -> Path:
    """Write a relaxed net: ``.json``, ``.obj`` or ``.vtu`` by the path's suffix.

    ``.json``: the weingarten-result object (:func:`result_dict`).  ``.obj``: the geometry (the
    line elements as ``l`` lines, the triangles as ``f`` faces).  ``.vtu``: every per-node and
    per-element field of :func:`net_fields` and a point field ``converged`` (1 or 0: meshio's
    VTU writer drops field data); each line field is defined on every line cell, each triangle
    field on every triangle; a VTU field covers every cell, so a line field reads NaN on the
    triangles and the other way round.

    Parameters
    ----------
    path : str or os.PathLike
        The output file (checked by :func:`check_path`).
    net : weingarten.net.Net
        The net that was solved.
    result : weingarten.result.Result
        Its result.
    extra_node : dict, optional
        More point fields for a ``.vtu``, ``{name: (n,) or (n, 3) array}``.

    Returns
    -------
    pathlib.Path
        The path written.

    Raises
    ------
    ValueError
        From :func:`check_path`: an unknown suffix, a missing directory, ``.vtu`` without meshio.
    OSError
        If the file cannot be written.

    Examples
    --------
    >>> import weingarten as wg
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
    >>> net.loads[4] = [0, 0, -1.0]
    >>> result = wg.newton(net)
    >>> import json, tempfile
    >>> from pathlib import Path
    >>> from weingarten.io.output import write_result
    >>> tmp = tempfile.TemporaryDirectory()
    >>> path = write_result(Path(tmp.name) / "hung.json", net, result)
    >>> d = json.loads(path.read_text())
    >>> d["format"], d["converged"], d["nodes"][4]
    ('weingarten-result', True, [0.5, 0.5, -0.25])
    >>> print(write_result(Path(tmp.name) / "hung.obj", net, result).read_text().splitlines()[5:7])
    ['v 0.5 0.5 -0.25', 'l 1 5']
    >>> tmp.cleanup()
    """
    path = check_path(path)
    suffix = path.suffix.lower()
    if suffix == ".json":
        return write(path, result.nodes, doc=result_dict(result, net))
    if suffix == ".obj":
        lines = net_fields(net, result)[0]
        return write(path, result.nodes, np.concatenate(lines) if lines else None, net.triangles)
    import meshio

    blocks, tri, node, ldata, tdata = net_fields(net, result)
    node.update(extra_node or {})
    cells = [("line", b) for b in blocks] + ([("triangle", tri)] if len(tri) else [])
    cdata = {}
    for name, parts in ldata.items():
        if parts:
            cdata[name] = [_clean(p) for p in parts] + (
                [np.full(len(tri), np.nan)] if len(tri) else []
            )
    for name, v in tdata.items():
        cdata[name] = [np.full(len(b), np.nan) for b in blocks] + [_clean(v)]
    if not cells:
        cells = [("vertex", np.arange(len(result.nodes))[:, None])]
        cdata = {}
    # meshio's VTU writer drops field data: the run's state is a constant point field (1 converged,
    # 0 not)
    node["converged"] = np.full(len(result.nodes), int(result.converged), np.int8)
    mesh = meshio.Mesh(
        result.nodes, cells, point_data={k: _clean(v) for k, v in node.items()}, cell_data=cdata
    )
    return _atomic(path, lambda t: meshio.write(t, mesh, file_format="vtu", compression=None))
