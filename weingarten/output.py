"""Writing relaxed nets: ``.json`` (the solver's result format plus measured fields), ``.obj``
(nodes, springs as ``l`` lines, triangles as ``f`` faces) and ``.vtu`` (via meshio, with per-node and
per-cell data for ParaView).  Every writer goes through a temporary file and a rename, so a failed
write never leaves a half-written file at the destination."""
from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

FORMATS = (".json", ".obj", ".vtu")


def result_dict(result, net) -> dict:
    """The ``weingarten-result`` JSON object of a relax() result (format version 1)."""
    r = result
    return {"format": "weingarten-result", "version": 1, "converged": r.converged, "reason": r.reason,
            "iterations": r.iterations, "seconds": r.seconds, "residual": r.residual,
            "reference_force": r.reference_force, "worst_node": r.worst_node,
            "nodes": r.nodes.tolist(), "residuals": r.residuals.tolist(), "reactions": r.reactions.tolist(),
            "spring_forces": r.spring_forces.tolist(), "spring_lengths": r.spring_lengths.tolist(),
            "triangle_stress": r.triangle_stress.tolist(), "features": list(r.features),
            "pressure": r.pressure, "bar_forces": None if r.bar_forces is None else r.bar_forces.tolist(),
            "force_residual": r.force_residual, "constraint_error": r.constraint_error,
            "best_iteration": r.best_iteration,
            "final_nodes": None if r.final_nodes is None else r.final_nodes.tolist(),
            "members": {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in r.members.items()},
            "net": net.to_dict()}


def _atomic(path: Path, write):
    path = Path(path)
    tmp = path.with_name(f".{path.stem}.tmp{os.getpid()}{path.suffix}")
    try:
        write(tmp)
        tmp.replace(path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return path


def _clean(a):
    a = np.asarray(a, float)
    return np.where(np.isfinite(a), a, np.nan)


def write(path, nodes, springs=None, triangles=None, node_data=None, cell_data=None, doc=None) -> Path:
    """Write a net to path (.json, .obj or .vtu by suffix).

    node_data: {name: (n,) or (n, 3)}; cell_data: {name: (t,) per triangle}; doc: a JSON-able dict
    merged into the .json output (e.g. result_dict plus a scene's checks)."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in FORMATS:
        raise ValueError(f"{path}: unknown output format {suffix!r}; use one of {', '.join(FORMATS)}")
    X = np.asarray(nodes, float)
    springs = np.zeros((0, 2), np.int64) if springs is None else np.asarray(springs, np.int64)
    triangles = np.zeros((0, 3), np.int64) if triangles is None else np.asarray(triangles, np.int64)
    node_data = node_data or {}
    cell_data = cell_data or {}
    if suffix == ".json":
        d = dict(doc or {})
        d.setdefault("nodes", X.tolist())
        d["fields"] = {"node": {k: [None if not np.isfinite(x) else float(x) for x in np.ravel(v)]
                                for k, v in node_data.items()},
                       "cell": {k: [None if not np.isfinite(x) else float(x) for x in np.ravel(v)]
                                for k, v in cell_data.items()}}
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
        raise ValueError("writing .vtu needs meshio: pip install meshio (or the 'plots' extra)") from exc
    cells, cdata = [], {}
    if len(springs):
        cells.append(("line", springs))
    if len(triangles):
        cells.append(("triangle", triangles))
    names = set(cell_data)
    for name in names:
        blocks = []
        for kind, c in cells:
            v = np.asarray(cell_data[name], float) if kind == "triangle" else np.full(len(c), np.nan)
            blocks.append(_clean(v))
        cdata[name] = blocks
    mesh = meshio.Mesh(X, cells or [("vertex", np.arange(len(X))[:, None])],
                       point_data={k: _clean(v) for k, v in node_data.items()}, cell_data=cdata)
    return _atomic(path, lambda t: meshio.write(t, mesh, file_format="vtu"))
