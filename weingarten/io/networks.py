"""Force-density networks from COMPAS JSON files (compas_fd, jax_fdm), read without COMPAS.

A COMPAS ``Network`` (or ``Graph``) serialises as ``{"dtype": ..., "data": {...}}`` whose data holds
``default_node_attributes``, ``default_edge_attributes``, ``node`` (key -> attributes) and ``edge``
(u -> v -> attributes).  jax_fdm's ``FDNetwork`` and compas_fd's networks keep the coordinates in
``x``, ``y``, ``z`` (m), the loads in ``px``, ``py``, ``pz`` (N), the force density in ``q`` (N/m;
negative for a strut) and the supports in ``is_support`` (jax_fdm) or ``is_anchor`` (compas_fd).
:func:`read_network` turns such a file into a :class:`~weingarten.net.Net` of zero-length springs
with those loads and supports, so a peer's test case runs here unchanged.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from weingarten.net import Net

#: the data keys of a COMPAS network, and those among them this reader needs
DATA_KEYS = {
    "attributes",
    "default_node_attributes",
    "default_edge_attributes",
    "node",
    "edge",
    "max_node",
    "adjacency",
    "dna",
    "dea",
}
NEEDED = ("node", "edge")
#: a node's attributes this reader uses; others (reactions, residuals, neighbours) are outputs
COORDS, LOADS, SUPPORTS = ("x", "y", "z"), ("px", "py", "pz"), ("is_support", "is_anchor")


@dataclass
class Network:
    """What :func:`read_network` returns.

    Attributes
    ----------
    net : weingarten.Net
        The net: one zero-length spring of force density q per edge, the loads, the supports fixed.
    keys : list
        The file's node keys, in the net's node order (sorted as integers where they are).
    edges : numpy.ndarray, shape (m, 2)
        The edges as the file's node keys, in the net's spring order.
    source : str
        The file read.

    Examples
    --------
    >>> from weingarten.io.networks import network_from_dict
    >>> nw = network_from_dict({"node": {"0": {"is_support": True}, "1": {"x": 1.0}},
    ...                         "edge": {"0": {"1": {"q": -2.0}}}})
    >>> nw.edges.tolist(), nw.net.q.tolist(), nw.source
    ([['0', '1']], [-2.0], '<dict>')
    """

    net: Net
    keys: list
    edges: np.ndarray
    source: str


def _number(value, where) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"{where}: {value!r} is not a finite number")
    return float(value)


def network_from_dict(obj: dict, source: str = "<dict>") -> Network:
    """Build the net of a COMPAS network's JSON object (as :func:`read_network`).

    Parameters
    ----------
    obj : dict
        ``{"dtype": ..., "data": {...}}`` or the data itself.
    source : str, default '<dict>'
        Where it came from (in error messages).

    Returns
    -------
    Network
        The net, the node keys and edges in its order.

    Raises
    ------
    ValueError
        When a data key is unknown, ``node`` or ``edge`` is missing, an edge names no node or is a
        loop or repeated, a coordinate, load or force density is not a finite number, q is 0, or
        no node is a support.

    Examples
    --------
    Two supports and one loaded node between them, hung by two ties of q = 1 N/m:

    >>> from weingarten.io.networks import network_from_dict
    >>> data = {"default_node_attributes": {"x": 0.0, "y": 0.0, "z": 0.0, "pz": 0.0,
    ...                                     "is_support": False},
    ...         "default_edge_attributes": {"q": 1.0},
    ...         "node": {"0": {"is_support": True}, "1": {"x": 1.0, "pz": -1.0},
    ...                  "2": {"x": 2.0, "is_support": True}},
    ...         "edge": {"0": {"1": {}}, "1": {"2": {}}}}
    >>> nw = network_from_dict(data)
    >>> nw.keys, nw.net.springs.tolist(), nw.net.q.tolist()
    (['0', '1', '2'], [[0, 1], [1, 2]], [1.0, 1.0])
    >>> import weingarten as wg
    >>> wg.solve_linear(nw.net).nodes[1].round(12).tolist()
    [1.0, 0.0, -0.5]
    >>> network_from_dict({"node": {}, "edge": {}, "vertices": {}})
    Traceback (most recent call last):
    ...
    ValueError: <dict>: unknown data key 'vertices' (a COMPAS network's data has adjacency, ...)
    """
    data = obj.get("data", obj) if isinstance(obj, dict) else None
    if not isinstance(data, dict):
        raise ValueError(f"{source}: not a COMPAS network (a JSON object with 'data')")
    for k in data:
        if k not in DATA_KEYS:
            raise ValueError(
                f"{source}: unknown data key {k!r} (a COMPAS network's data has "
                f"{', '.join(sorted(DATA_KEYS))})"
            )
    for k in NEEDED:
        if k not in data:
            raise ValueError(f"{source}: no {k!r} in the network's data")
    dn = data.get("default_node_attributes") or data.get("dna") or {}
    de = data.get("default_edge_attributes") or data.get("dea") or {}
    nodes = data["node"]
    keys = list(nodes)
    if all(str(k).lstrip("-").isdigit() for k in keys):
        keys.sort(key=int)
    index = {str(k): i for i, k in enumerate(keys)}
    X = np.zeros((len(keys), 3))
    P = np.zeros((len(keys), 3))
    fixed = []
    for i, k in enumerate(keys):
        a = {**dn, **(nodes[k] or {})}
        for j, c in enumerate(COORDS):
            X[i, j] = _number(a.get(c, 0.0), f"{source}: node {k!r} coordinate {c}")
        for j, c in enumerate(LOADS):
            P[i, j] = _number(a.get(c, 0.0), f"{source}: node {k!r} load {c}")
        if any(a.get(s) for s in SUPPORTS):
            fixed.append(i)
    if not fixed:
        raise ValueError(f"{source}: no node is a support (is_support or is_anchor)")
    E, Q, seen = [], [], set()
    for u, row in data["edge"].items():
        for v, attrs in (row or {}).items():
            for w in (u, v):
                if str(w) not in index:
                    raise ValueError(f"{source}: edge ({u}, {v}) names no node {w!r}")
            e = (index[str(u)], index[str(v)])
            if e[0] == e[1] or frozenset(e) in seen:
                kind = "a loop" if e[0] == e[1] else "repeated"
                raise ValueError(f"{source}: edge ({u}, {v}) is {kind}")
            seen.add(frozenset(e))
            q = _number({**de, **(attrs or {})}.get("q", 1.0), f"{source}: edge ({u}, {v}) q")
            if q == 0.0:
                raise ValueError(f"{source}: edge ({u}, {v}) has q = 0 (no member)")
            E.append(e)
            Q.append(q)
    if not E:
        raise ValueError(f"{source}: the network has no edge")
    net = Net(X, springs=np.array(E, np.int64), q=np.array(Q), loads=P).fix(fixed)
    return Network(net, keys, np.array([[keys[a], keys[b]] for a, b in E], dtype=object), source)


def read_network(path) -> Network:
    """Read a force-density network from a COMPAS JSON file (compas_fd, jax_fdm).

    Parameters
    ----------
    path : str or pathlib.Path
        The JSON file (e.g. ``FDNetwork.to_json`` of jax_fdm, or a COMPAS ``Network``'s JSON).

    Returns
    -------
    Network
        The net of zero-length springs (q per edge, loads, supports fixed), the node keys and edges.

    Raises
    ------
    ValueError
        When the file is not JSON or not a network (:func:`network_from_dict`).

    Examples
    --------
    >>> import json, tempfile, pathlib
    >>> from weingarten.io.networks import read_network
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "net.json"
    >>> _ = f.write_text(json.dumps({"dtype": "compas.datastructures/Network", "data": {
    ...     "node": {"0": {"is_anchor": True}, "1": {"x": 1.0, "pz": -1.0},
    ...              "2": {"x": 2.0, "is_anchor": True}},
    ...     "edge": {"0": {"1": {"q": 1.0}}, "1": {"2": {"q": 1.0}}}}}))
    >>> len(read_network(f).net.nodes)
    3
    """
    path = Path(path)
    try:
        obj = json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise ValueError(f"{path}: not a readable JSON file ({exc})") from None
    return network_from_dict(obj, str(path))
