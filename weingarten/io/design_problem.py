"""The design problem file (JSON) of ``weingarten design PROBLEM.json --out OUT.vtu``.

A design problem holds the net, what may vary, the goals and constraints, and the optimiser's
options.  Paths in it are relative to the file::

    {
      "net": "arch.json",                a weingarten-net file, or the net object itself, or
      "problem": "roof.toml",            a mesh problem (weingarten relax --problem) for the net
      "parameters": [
        {"field": "q", "elements": "all", "groups": "shared", "lower": -1000, "upper": -0.001},
        {"field": "nodes", "nodes": [0, 12], "coords": "z"}     held coordinates (supports), m
      ],                                 field: q, triangle_stress, fold_S, triangle_pressure,
                                         cable_tension, bar_length, elastic_length, elastic_EA,
                                         stress_law.T0, ..., loads, nodes; elements: "all" or
                                         indices; groups: "shared" (one value), "each" (default)
                                         or one label per element
      "goals": [
        {"kind": "load_path", "weight": 1.0},
        {"kind": "positions", "nodes": [5], "coords": "z", "target": [3.0]},
        {"kind": "lengths", "springs": "all", "target": 1.0},
        {"kind": "forces", "springs": [0, 1], "target": [2.0, 2.0]},
        {"kind": "length_ratios", "pairs": [[0, 1]], "target": 1.0},
        {"kind": "reactions", "nodes": [0], "coords": "z", "target": 5.0},
        {"kind": "planarity", "quads": [[0, 1, 2, 3]]},           target 0 by default
        {"kind": "smoothness", "weight": 0.01},
        {"kind": "shape", "points": [[x, y, z], ...]}             distance to a point cloud
      ],                                 "kind" names a quantity; with "target" (default 0) the
                                         goal is weight/2 sum (h - target)^2, with "minimise": true
                                         it is weight sum h
      "constraints": [{"kind": "forces", "upper": 10.0},
                      {"kind": "positions", "nodes": [5], "coords": "z", "upper": 3.0}],
      "method": "L-BFGS-B", "tol": 1e-12, "max_iterations": 1000
    }
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from weingarten.design import goals as G
from weingarten.design.parameters import Parameter
from weingarten.elements.base import check_keys
from weingarten.io import relax_problem as pb
from weingarten.io.meshes import read_mesh
from weingarten.net import Net, coordinate_indices, load_net

KEYS = (
    "net",
    "problem",
    "parameters",
    "goals",
    "constraints",
    "method",
    "tol",
    "max_iterations",
    "out",
)
PARAMETER_KEYS = ("field", "elements", "nodes", "groups", "coords", "lower", "upper", "name")
QUANTITY_KEYS = ("kind", "nodes", "coords", "springs", "pairs", "quads", "points", "name")
GOAL_KEYS = QUANTITY_KEYS + ("weight", "target", "minimise")
CONSTRAINT_KEYS = QUANTITY_KEYS + ("lower", "upper")
QUANTITIES = {
    "positions": ("nodes", "coords"),
    "lengths": ("springs",),
    "forces": ("springs",),
    "length_ratios": ("pairs",),
    "load_path": (),
    "reactions": ("nodes", "coords"),
    "planarity": ("quads",),
    "smoothness": ("nodes",),
    "shape": ("points", "nodes"),
}


def read(path) -> dict:
    """Read a design problem file (JSON) into a dict.

    The file is not checked beyond being a JSON object; :func:`build` checks its keys.

    Parameters
    ----------
    path : str or os.PathLike
        The design problem file (JSON; the keys in the module docstring).

    Returns
    -------
    dict
        The file's object, with one more key, ``"_dir"``: the file's directory (absolute, as a
        string), against which :func:`build` resolves the paths in it.

    Raises
    ------
    ValueError
        If the file does not exist, is not JSON (the message gives the line), or holds something
        other than a JSON object.

    Examples
    --------
    >>> import json, tempfile
    >>> from pathlib import Path
    >>> from weingarten.io import design_problem
    >>> tmp = tempfile.TemporaryDirectory()
    >>> path = Path(tmp.name) / "problem.json"
    >>> _ = path.write_text(json.dumps({"net": "arch.json", "goals": [{"kind": "load_path"}]}))
    >>> d = design_problem.read(path)
    >>> sorted(d), d["_dir"] == str(path.resolve().parent)
    (['_dir', 'goals', 'net'], True)
    >>> _ = path.write_text("[1, 2]")
    >>> design_problem.read(path)
    Traceback (most recent call last):
    ...
    ValueError: ...: a design problem is a JSON object
    >>> tmp.cleanup()
    """
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"{path}: no such file")
    try:
        d = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path} is not JSON: {exc.msg} at line {exc.lineno}") from exc
    if not isinstance(d, dict):
        raise ValueError(f"{path}: a design problem is a JSON object")
    d["_dir"] = str(path.resolve().parent)
    return d


def _indices(v, what):
    if v is None or (isinstance(v, str) and v == "all"):
        return None
    try:
        return np.asarray(v, np.int64)
    except (TypeError, ValueError):
        raise ValueError(f"{what}: expected 'all' or a list of indices, got {v!r:.60}") from None


def _parameter(item, k) -> Parameter:
    if not isinstance(item, dict) or "field" not in item:
        raise ValueError(f"parameters[{k}]: expected an object with a 'field'")
    check_keys(item, PARAMETER_KEYS, f"parameters[{k}]: ")
    elements = _indices(item.get("nodes", item.get("elements")), f"parameters[{k}]")
    coordinate_indices(item.get("coords", "xyz"), f"parameters[{k}]")
    groups = item.get("groups", "each")
    if not (isinstance(groups, str) and groups in ("shared", "each")) and not isinstance(
        groups, list
    ):
        raise ValueError(
            f"parameters[{k}]: groups is 'shared', 'each' "
            f"or one label per element, got {groups!r:.60}"
        )
    p = Parameter(
        item["field"],
        elements,
        None if groups == "each" else groups,
        item.get("coords", "xyz"),
        item.get("lower"),
        item.get("upper"),
        item.get("name", ""),
    )
    return p


def _quantity(item, where, base):
    kind = item.get("kind")
    if kind not in QUANTITIES:
        import difflib

        near = difflib.get_close_matches(str(kind), list(QUANTITIES), n=1)
        raise ValueError(
            f"{where}: unknown kind {kind!r}"
            + (f" (did you mean {near[0]!r}?)" if near else f" (known: {', '.join(QUANTITIES)})")
        )
    if "coords" in item:  # checked here, so that the message says where
        coordinate_indices(item["coords"], where)
    if kind == "positions":
        return G.Positions(_indices(item.get("nodes"), where), item.get("coords", "xyz"))
    if kind == "lengths":
        return G.Lengths(_indices(item.get("springs"), where))
    if kind == "forces":
        return G.Forces(_indices(item.get("springs"), where))
    if kind == "length_ratios":
        return G.LengthRatios(item.get("pairs"))
    if kind == "load_path":
        return G.LoadPath()
    if kind == "reactions":
        return G.Reactions(_indices(item.get("nodes"), where), item.get("coords", "xyz"))
    if kind == "planarity":
        return G.Planarity(item.get("quads"))
    if kind == "smoothness":
        return G.Smoothness(_indices(item.get("nodes"), where))
    pts = item.get("points")
    if isinstance(pts, str):
        pts = read_mesh(Path(base) / pts).vertices
    return G.DistanceToPoints(pts, _indices(item.get("nodes"), where))


def build(d: dict):
    """Build the net, parameters, goals, constraints and options of a design problem dict.

    The dict is that of :func:`read` (or the same keys given directly; see the module docstring).
    Every key of the problem, of each parameter, goal and constraint is checked.  A goal with
    ``"minimise": true`` (the default for ``load_path``) becomes a
    :class:`~weingarten.design.goals.Minimise` (weight sum h); any other a
    :class:`~weingarten.design.goals.Target` (weight/2 sum (h - target)^2, target 0 by default);
    the weight is 1 and the name the kind unless given.  A constraint becomes a
    :class:`~weingarten.design.goals.Bound` (lower <= h <= upper).

    Parameters
    ----------
    d : dict
        The design problem: exactly one of ``"net"`` (a weingarten-net file, relative to
        ``d["_dir"]``, or the net's dict) and ``"problem"`` (a mesh problem file of
        :mod:`weingarten.io.relax_problem`), ``"parameters"``, ``"goals"``, and optionally
        ``"constraints"``, ``"method"``, ``"tol"``, ``"max_iterations"``, ``"out"``; ``"_dir"``
        (default ``"."``) is the directory of the relative paths.

    Returns
    -------
    net : weingarten.net.Net
        The net to optimise.
    parameters : list of weingarten.design.parameters.Parameter
        What may vary, one per item of ``"parameters"`` (``groups`` ``"each"`` by default).
    goals : list of weingarten.design.goals.Goal
        The goals (``Minimise`` or ``Target``), one per item of ``"goals"``.
    constraints : list of weingarten.design.goals.Bound
        The constraints, one per item of ``"constraints"`` (possibly none).
    options : dict
        The optimiser's options given: ``method``, ``tol``, ``max_iterations``.

    Raises
    ------
    ValueError
        For an unknown key (naming the nearest known one), both or neither of ``"net"`` and
        ``"problem"``, no parameters or no goals, an item that is not an object (a parameter
        without a ``"field"``), ``groups`` other than ``"shared"``, ``"each"`` or a list, an
        unknown goal kind, indices that are neither ``"all"`` nor a list, or a goal with both
        ``"minimise"`` and ``"target"``.

    Examples
    --------
    >>> from weingarten.gallery.design_cases import arch
    >>> from weingarten.io import design_problem
    >>> d = {
    ...     "net": arch(5).to_dict(),
    ...     "parameters": [{"field": "q", "groups": "shared", "lower": -1000, "upper": -0.001}],
    ...     "goals": [{"kind": "load_path"}, {"kind": "positions", "nodes": [2], "coords": "z",
    ...                                       "target": [3.0], "weight": 0.5}],
    ...     "constraints": [{"kind": "forces", "upper": 10.0}],
    ...     "method": "L-BFGS-B",
    ... }
    >>> net, params, goals, constraints, options = design_problem.build(d)
    >>> net.n_nodes, params[0].field, params[0].groups
    (5, 'q', 'shared')
    >>> [(type(g).__name__, g.name, g.weight) for g in goals]
    [('Minimise', 'load_path', 1.0), ('Target', 'positions', 0.5)]
    >>> type(constraints[0]).__name__, constraints[0].upper, options
    ('Bound', 10.0, {'method': 'L-BFGS-B'})
    >>> design_problem.build({"parameters": [], "goals": []})
    Traceback (most recent call last):
    ...
    ValueError: design problem: give 'net' (a net file or object) or 'problem' ..., one of them
    """
    check_keys({k: v for k, v in d.items() if k != "_dir"}, KEYS, "design problem: ")
    base = d.get("_dir", ".")
    if ("net" in d) == ("problem" in d):
        raise ValueError(
            "design problem: give 'net' (a net file or "
            "object) or 'problem' (a mesh problem), one of them"
        )
    if "net" in d:
        net = (
            Net.from_dict(d["net"])
            if isinstance(d["net"], dict)
            else load_net(Path(base) / d["net"])
        )
    else:
        net, _ = pb.build(pb.read(Path(base) / d["problem"]))
    params = []
    for k, item in enumerate(d.get("parameters") or []):
        params.append(_parameter(item, k))
    if not params:
        raise ValueError("design problem: no 'parameters'")
    goals = []
    for k, item in enumerate(d.get("goals") or []):
        if not isinstance(item, dict):
            raise ValueError(f"goals[{k}]: expected an object")
        check_keys(item, GOAL_KEYS, f"goals[{k}]: ")
        if item.get("minimise") and "target" in item:
            raise ValueError(
                f"goals[{k}]: 'minimise' and 'target' together: a goal either minimises its "
                f"quantity or moves it to a target"
            )
        q = _quantity(item, f"goals[{k}]", base)
        w = float(item.get("weight", 1.0))
        name = item.get("name") or f"{item['kind']}"
        if item.get("minimise", item["kind"] == "load_path"):
            goals.append(G.Minimise(q, w, name))
        else:
            t = item.get("target", 0.0)
            goals.append(
                G.Target(q, w, name, np.asarray(t, float).reshape(-1) if np.ndim(t) else float(t))
            )
    if not goals:
        raise ValueError("design problem: no 'goals'")
    constraints = []
    for k, item in enumerate(d.get("constraints") or []):
        if not isinstance(item, dict):
            raise ValueError(f"constraints[{k}]: expected an object")
        check_keys(item, CONSTRAINT_KEYS, f"constraints[{k}]: ")
        constraints.append(
            G.Bound(
                _quantity(item, f"constraints[{k}]", base),
                item.get("lower"),
                item.get("upper"),
                item.get("name") or item["kind"],
            )
        )
    options = {k: d[k] for k in ("method", "tol", "max_iterations") if k in d}
    return net, params, goals, constraints, options
