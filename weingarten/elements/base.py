"""The element-group base class: what every group of a :class:`~weingarten.net.Net` provides.

A group is one kind of element (zero-length springs, film triangles, folds, ...) and holds
everything about it: its fields (dtypes and units), construction, JSON in and out, validation, its
edges for the support graph, the driver snippets that call its numba kernels, its numpy reference
forces, its Jacobian for Newton, and the fields it adds to a :class:`~weingarten.result.Result`.  A
new group is one new module in ``weingarten/elements/`` defining a subclass, and one line in
``weingarten.elements.ORDERED``.

Field kinds
    index   the element's node indices, int64 (m, width) (width 0: (m,), one node per element)
    values  per-element values, broadcast from a scalar, float64 (m,) or (m, width) (dtype may be
            int64)
    params  anything else (laws, a target volume), normalised by the group's ``_params``

Driver snippets (:class:`Snippets`) are source lines the generated relaxation driver pastes into its
functions; they may use the group's ``ARGS`` (the flat arrays ``pack`` returns, by name) and the
driver's own names: ``x``, ``f``, ``v`` (flat (3n,) positions, forces, velocities), ``kd`` (per-node
stiffness bound), ``mf`` (largest member force), ``im`` (inverse masses per coordinate, 0 where
held), ``tol_len``, ``ok`` (set False in ``outer`` to refuse convergence and restart after a
multiplier update) and ``{args}`` (the driver's whole argument list).

The kinds of group (:class:`ForceGroup`, :class:`ConstraintGroup`, :class:`ReactionGroup`,
:class:`ProjectionGroup`) name the methods a concrete group of the kind must implement; a group
class that lacks one is refused when it is defined.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np
import scipy.sparse as sps


# ---------------------------------------------------------------------- array normalisation
def as_float_array(name, a, shape_tail):
    """Return a float64 copy of a of shape (n, *shape_tail).

    The copy is never a view of the caller's array: changing that array afterwards does not change
    the net.  An empty input becomes an empty array of shape ``(0, *shape_tail)``.

    Parameters
    ----------
    name : str
        The field's name, for the error messages.
    a : array_like
        The numbers, e.g. nodal positions (m) or loads (N).
    shape_tail : tuple of int
        The shape of one row, e.g. ``(3,)``.

    Returns
    -------
    numpy.ndarray, shape (n, *shape_tail)
        A C-contiguous float64 copy of a.

    Raises
    ------
    ValueError
        When a is not numbers, or its shape is not (n, *shape_tail).

    Examples
    --------
    >>> from weingarten.elements.base import as_float_array
    >>> a = as_float_array("nodes", [[0, 0, 1], [1, 0, 0]], (3,))
    >>> a.dtype.name, a.shape
    ('float64', (2, 3))
    >>> as_float_array("nodes", [1, 2], (3,))
    Traceback (most recent call last):
    ...
    ValueError: nodes: expected shape (n, 3), got (2,)
    """
    try:
        arr = np.array(a, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name}: expected numbers, got {a!r:.80}") from exc
    if arr.size == 0:
        arr = arr.reshape((0,) + shape_tail)
    if arr.ndim != 1 + len(shape_tail) or arr.shape[1:] != shape_tail:
        raise ValueError(
            f"{name}: expected shape (n, {', '.join(map(str, shape_tail))}), got {arr.shape}"
        )
    return np.ascontiguousarray(arr)


def as_index_array(name, a, width):
    """Return int64 node indices of shape (m, width), or (m,) for width 0.

    Integral values of a float array are accepted; the range of the indices is not checked here
    (:meth:`Group.check_range` does that).

    Parameters
    ----------
    name : str
        The index field's name, for the error messages.
    a : array_like
        The node indices, (m, width) or, for width 0, any shape (flattened).
    width : int
        Nodes per element (2 for springs, 3 for triangles, 4 for folds, 0 for one node each).

    Returns
    -------
    numpy.ndarray of int64, shape (m, width) or (m,)
        A C-contiguous copy of the indices (zeros of shape (0, width) or (0,) when a is empty).

    Raises
    ------
    ValueError
        When the shape is not (m, width), or an index is not finite or not an integer.

    Examples
    --------
    >>> from weingarten.elements.base import as_index_array
    >>> as_index_array("springs", [[0, 1], [1, 2.0]], 2).tolist()
    [[0, 1], [1, 2]]
    >>> as_index_array("springs", [[0, 1.5]], 2)
    Traceback (most recent call last):
    ...
    ValueError: springs: element 0 has a non-integer node index
    """
    arr = np.asarray(a)
    shape = (0,) if width == 0 else (0, width)
    if arr.size == 0:
        return np.zeros(shape, dtype=np.int64)
    if width == 0:
        arr = arr.reshape(-1)
    elif arr.ndim != 2 or arr.shape[1] != width:
        raise ValueError(f"{name}: expected shape (n, {width}), got {arr.shape}")
    if not np.issubdtype(arr.dtype, np.integer):
        fl = arr.astype(float)
        bad = ~np.isfinite(fl) | (fl != np.round(fl))
        if bad.any():
            e = int(np.argmax(bad.reshape(len(arr), -1).any(axis=1)))
            raise ValueError(f"{name}: element {e} has a non-integer node index")
    return np.ascontiguousarray(arr.astype(np.int64))


def per_element(name, value, count, width=0, dtype=np.float64):
    """Return one value per element, broadcast from a scalar (or from one row when width > 0).

    The result is a copy, never a view of the caller's array.

    Parameters
    ----------
    name : str
        The field's name, for the error messages.
    value : scalar or array_like
        A scalar, one row of ``width`` values, or one value (row) per element.
    count : int
        The number of elements m.
    width : int, default 0
        Values per element (0: one scalar each).
    dtype : numpy.dtype, default numpy.float64
        The dtype of the result.

    Returns
    -------
    numpy.ndarray, shape (count,) or (count, width)
        The values, C-contiguous.

    Raises
    ------
    ValueError
        When value is neither a scalar (a row) nor one value (row) per element.

    Examples
    --------
    >>> from weingarten.elements.base import per_element
    >>> per_element("q", 2.0, 3).tolist()
    [2.0, 2.0, 2.0]
    >>> per_element("slide_params", [0, 0, 1, 0], 2, width=4).tolist()
    [[0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 1.0, 0.0]]
    >>> per_element("q", [1.0, 2.0], 3)
    Traceback (most recent call last):
    ...
    ValueError: q: expected one value or 3 values, got shape (2,)
    """
    arr = np.array(value, dtype=dtype)
    shape = (count,) if width == 0 else (count, width)
    if arr.ndim == 0 or (width and arr.shape == (width,)):
        return np.ascontiguousarray(np.broadcast_to(arr, shape).copy())
    if arr.shape != shape:
        what = "one value" if width == 0 else f"one row of {width}"
        raise ValueError(
            f"{name}: expected {what} or {count} "
            f"{'values' if width == 0 else 'rows'}, got shape {arr.shape}"
        )
    return np.ascontiguousarray(arr)


def json_rows(d: dict, key: str, form: str):
    """Return the rows of d[key] as a float array (m, width), or None when it is absent.

    None also when the rows are empty.

    Parameters
    ----------
    d : dict
        A net's JSON object.
    key : str
        The key of the rows, e.g. ``"springs"``.
    form : str
        The form of one row, e.g. ``"[i, j, q]"``; its number of commas plus one is the width.

    Returns
    -------
    numpy.ndarray or None
        The rows, float64 of shape (m, width), or None.

    Raises
    ------
    ValueError
        Naming the key and the form expected, when the rows do not fit it.

    Examples
    --------
    >>> from weingarten.elements.base import json_rows
    >>> json_rows({"springs": [[0, 1, 2.5], [1, 2, 1.0]]}, "springs", "[i, j, q]").tolist()
    [[0.0, 1.0, 2.5], [1.0, 2.0, 1.0]]
    >>> json_rows({}, "springs", "[i, j, q]") is None
    True
    >>> json_rows({"springs": [[0, 1]]}, "springs", "[i, j, q]")
    Traceback (most recent call last):
    ...
    ValueError: springs: expected [[i, j, q], ...]
    """
    rows = d.get(key, [])
    if not len(rows):
        return None
    width = form.count(",") + 1
    try:
        return np.asarray(rows, dtype=float).reshape(-1, width)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{key}: expected [{form}, ...]") from exc


def check_keys(d: dict, known, where: str = ""):
    """Raise a ValueError for the first key of d not in known.

    A format that silently dropped a misspelt key would relax a net without its loads and call it
    converged; the message names the key and the nearest known one (or lists the known keys).

    Parameters
    ----------
    d : dict
        A JSON object.
    known : iterable of str
        The keys it may hold.
    where : str, default ""
        A prefix for the message (e.g. ``"volume: "``).

    Raises
    ------
    ValueError
        For the first unknown key: "unknown key 'load' (did you mean 'loads'?)".

    Examples
    --------
    >>> from weingarten.elements.base import check_keys
    >>> check_keys({"loads": []}, ["nodes", "loads"])
    >>> check_keys({"load": []}, ["nodes", "loads"])
    Traceback (most recent call last):
    ...
    ValueError: unknown key 'load' (did you mean 'loads'?)
    """
    import difflib

    known = list(known)
    for k in d:
        if k not in known:
            near = difflib.get_close_matches(str(k), known, n=1, cutoff=0.6)
            hint = (
                f" (did you mean {near[0]!r}?)" if near else f" (known: {', '.join(sorted(known))})"
            )
            raise ValueError(f"{where}unknown key {k!r}{hint}")


def first_bad(mask) -> int:
    """Return the index of the first True of a boolean mask over elements.

    Parameters
    ----------
    mask : array_like of bool, shape (m,) or (m, k)
        The mask; a row of a 2-D mask counts as True when any of its entries is.

    Returns
    -------
    int
        The index of the first element flagged (0 when none is).

    Examples
    --------
    >>> from weingarten.elements.base import first_bad
    >>> first_bad([False, True, True])
    1
    >>> first_bad([[False, False], [False, True]])
    1
    """
    m = np.asarray(mask)
    return int(np.argmax(m if m.ndim == 1 else m.any(axis=1)))


def degenerate_triangles(a, b, c, rel=1e-12):
    """Return which triangles are degenerate, with their areas and longest sides.

    A triangle is degenerate when its area is at most rel x (longest side)^2.

    Parameters
    ----------
    a, b, c : numpy.ndarray, shape (k, 3)
        The triangles' vertices (m).
    rel : float, default 1e-12
        The relative threshold.

    Returns
    -------
    mask : numpy.ndarray of bool, shape (k,)
        True for the degenerate triangles.
    area : numpy.ndarray, shape (k,)
        Their areas (m^2).
    lmax : numpy.ndarray, shape (k,)
        Their longest sides (m).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.base import degenerate_triangles
    >>> a = np.zeros((2, 3))
    >>> b = np.array([[1.0, 0, 0], [1.0, 0, 0]])
    >>> c = np.array([[0.0, 1, 0], [2.0, 0, 0]])
    >>> mask, area, lmax = degenerate_triangles(a, b, c)
    >>> mask.tolist(), area.tolist(), np.round(lmax, 6).tolist()
    ([False, True], [0.5, 0.0], [1.414214, 2.0])
    """
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    lmax = np.maximum.reduce(
        [
            np.linalg.norm(b - a, axis=1),
            np.linalg.norm(c - b, axis=1),
            np.linalg.norm(a - c, axis=1),
        ]
    )
    return area <= rel * np.maximum(lmax, np.finfo(float).tiny) ** 2, area, lmax


def point_rows_gradient(G, nodes, n_nodes) -> sps.csr_matrix:
    """Return dc/dx of k constraint rows each on one node, a sparse (k, 3n) matrix.

    Parameters
    ----------
    G : array_like, shape (k, 3)
        The gradient of each row at its node (row r: G[r] at node nodes[r]).
    nodes : array_like of int, shape (k,)
        The node of each row.
    n_nodes : int
        The number of nodes n of the net.

    Returns
    -------
    scipy.sparse.csr_matrix, shape (k, 3 n_nodes)
        The gradient.

    Examples
    --------
    >>> from weingarten.elements.base import point_rows_gradient
    >>> point_rows_gradient([[0.0, 0.0, 1.0]], [1], 2).toarray().tolist()
    [[0.0, 0.0, 0.0, 0.0, 0.0, 1.0]]
    """
    k = len(nodes)
    return sps.csr_matrix(
        (
            np.asarray(G).ravel(),
            (np.repeat(np.arange(k), 3), (3 * np.asarray(nodes)[:, None] + np.arange(3)).ravel()),
        ),
        shape=(k, 3 * n_nodes),
    )


def axial_jacobian(n, i, j, X, tension, dtension_dL):
    """Return d f / d x, sparse (3n, 3n), of axial members i-j with tension t(L).

    The force on i of member i-j is t (x_j - x_i)/L; the member stiffness is
    k = dt/dL e e^T + (t/L)(I - e e^T) (e the unit vector from i to j), with the signs of a spring:
    -k on the diagonal blocks (i, i) and (j, j), +k on (i, j) and (j, i).

    Parameters
    ----------
    n : int
        The number of nodes.
    i, j : numpy.ndarray of int, shape (m,)
        The members' end nodes.
    X : numpy.ndarray, shape (n, 3)
        Nodal positions (m).
    tension : float or numpy.ndarray, shape (m,)
        The tensions t (N), broadcast to the members.
    dtension_dL : float or numpy.ndarray, shape (m,)
        Their derivatives dt/dL (N/m) (0 for a constant tension, EA/L0 for an elastic bar).

    Returns
    -------
    scipy.sparse.csr_matrix, shape (3n, 3n)
        The Jacobian (N/m).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.base import axial_jacobian
    >>> X = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
    >>> J = axial_jacobian(2, np.array([0]), np.array([1]), X, 4.0, 10.0).toarray()
    >>> J[0].tolist(), J[1].tolist()
    ([-10.0, 0.0, 0.0, 10.0, 0.0, 0.0], [0.0, -2.0, 0.0, 0.0, 2.0, 0.0])
    """
    d = X[j] - X[i]
    L = np.linalg.norm(d, axis=1)
    e = d / L[:, None]
    t, dt = np.broadcast_to(tension, L.shape), np.broadcast_to(dtension_dL, L.shape)
    k = (dt - t / L)[:, None, None] * e[:, :, None] * e[:, None, :] + (t / L)[
        :, None, None
    ] * np.eye(3)
    rows, cols, vals = [], [], []
    for a, b, s in ((i, i, -1.0), (j, j, -1.0), (i, j, 1.0), (j, i, 1.0)):
        r = (3 * a[:, None, None] + np.arange(3)[None, :, None]) + 0 * np.arange(3)[None, None, :]
        c = (3 * b[:, None, None] + np.arange(3)[None, None, :]) + 0 * np.arange(3)[None, :, None]
        rows.append(r.ravel())
        cols.append(c.ravel())
        vals.append((s * k).ravel())
    return sps.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(3 * n, 3 * n)
    )


def element_columns(n_nodes, nodes, vectors) -> sps.csr_matrix:
    """Return d f / d theta, sparse (3n, m), of a field theta the forces are linear in.

    A unit of element e's value puts the force vectors[e, a] on node nodes[e, a].

    Parameters
    ----------
    n_nodes : int
        The number of nodes n.
    nodes : array_like of int, shape (m, a) or (m,)
        The nodes each element acts on.
    vectors : array_like, shape (m, a, 3)
        The force on each of them per unit of the element's value.

    Returns
    -------
    scipy.sparse.csr_matrix, shape (3 n_nodes, m)
        One column per element.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.base import element_columns
    >>> V = np.array([[[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]]])
    >>> element_columns(2, [[0, 1]], V).toarray().ravel().tolist()
    [1.0, 0.0, 0.0, -1.0, 0.0, 0.0]
    """
    nodes = np.asarray(nodes).reshape(len(nodes), -1)
    m, a = nodes.shape
    V = np.asarray(vectors, float).reshape(m, a, 3)
    rows = (3 * nodes[:, :, None] + np.arange(3)).ravel()
    cols = np.repeat(np.arange(m), 3 * a)
    return sps.csr_matrix((V.ravel(), (rows, cols)), shape=(3 * n_nodes, m))


def fd_jacobian(forces, X, stencils, h=None):
    """Return d f / d x, sparse (3n, 3n), by central differences of a force function.

    The nodes of one colour of a greedy distance-2 colouring of the element stencils are perturbed
    together, so the cost is a few force evaluations per colour; only the entries between nodes that
    share an element (and each node's own) are kept.

    Parameters
    ----------
    forces : callable
        ``forces(X) -> (n, 3)`` nodal forces (N) at positions X (n, 3).
    X : numpy.ndarray, shape (n, 3)
        Nodal positions (m).
    stencils : numpy.ndarray of int, shape (m, k)
        The nodes of each element.
    h : float, optional
        The step (m); default 1e-6 times the net's largest extent.

    Returns
    -------
    scipy.sparse.csr_matrix, shape (3n, 3n)
        The Jacobian (N/m).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.base import fd_jacobian
    >>> from weingarten.elements.springs import Springs
    >>> g = Springs(2, springs=[[0, 1]], q=2.0)
    >>> X = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    >>> J = fd_jacobian(g.forces_ref, X, g.springs)
    >>> bool(abs(J - g.jacobian(X)).max() < 1e-6)
    True
    """
    n = len(X)
    k = stencils.shape[1]
    rows = np.repeat(stencils, k, axis=1).ravel()
    cols = np.tile(stencils, (1, k)).ravel()
    A = sps.csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(n, n))
    A = ((A + sps.identity(n)) != 0).astype(np.int8).tocsr()
    A2 = (A @ A).tocsr()
    colour = -np.ones(n, dtype=np.int64)
    for i in np.unique(stencils):
        used = set(colour[A2.indices[A2.indptr[i] : A2.indptr[i + 1]]].tolist())
        c = 0
        while c in used:
            c += 1
        colour[i] = c
    h = h or 1e-6 * max(np.ptp(X, axis=0).max(), 1e-300)
    rows, cols, vals = [], [], []
    for c in range(colour.max() + 1):
        members = np.flatnonzero(colour == c)
        for d in range(3):
            Xp, Xm = X.copy(), X.copy()
            Xp[members, d] += h
            Xm[members, d] -= h
            df = (forces(Xp) - forces(Xm)) / (2 * h)
            for b in members:
                nb = A.indices[A.indptr[b] : A.indptr[b + 1]]
                for e in range(3):
                    rows.append(3 * nb + e)
                    cols.append(np.full(len(nb), 3 * b + d))
                    vals.append(df[nb, e])
    if not rows:
        return sps.csr_matrix((3 * n, 3 * n))
    return sps.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(3 * n, 3 * n)
    )


# ---------------------------------------------------------------------- driver snippets
@dataclass
class Snippets:
    """Source lines a group contributes to the generated driver (see the module docstring).

    Each attribute is a list of source lines (str), pasted as they are into one place of the
    driver's source; the indentation each place needs is part of the lines.

    Attributes
    ----------
    imports : list of str
        Import lines, e.g. ``"from weingarten.elements.x import a, b"``.
    forces : list of str
        Lines of ``forces(x, f, ...)`` that accumulate the group's forces into f (indented 4).
    stiffness : list of str
        Lines of ``masses(...)`` that accumulate the per-node stiffness bound into kd (indented 4).
    maxforce : list of str
        Lines of ``max_member_force(...)`` that update mf, the largest member force (indented 4).
    project : list of str
        Lines run after the forces of each step, removing constraint reactions (indented 8).
    correct : list of str
        Lines run after the position update, restoring the constraints (indented 8).
    outer : list of str
        Lines run at force equilibrium: a multiplier update sets ``ok = False`` (indented 12).

    Examples
    --------
    >>> from weingarten.elements.base import Snippets
    >>> s = Snippets(forces=["    f[0] += 1.0"])
    >>> s.forces, s.project
    (['    f[0] += 1.0'], [])
    """

    imports: list = field(default_factory=list)  # "from weingarten.elements.x import a, b"
    forces: list = field(default_factory=list)  # in forces(x, f, ...), indented 4
    stiffness: list = field(default_factory=list)  # in masses(...), accumulate into kd, indented 4
    maxforce: list = field(default_factory=list)  # in max_member_force(...), update mf, indented 4
    project: list = field(
        default_factory=list
    )  # after forces in each step: remove constraint reactions, indented 8
    correct: list = field(
        default_factory=list
    )  # after the position update: restore the constraints, indented 8
    outer: list = field(
        default_factory=list
    )  # at force equilibrium: a multiplier update sets ok = False, indented 12


#: each driver hole's indentation (the lines of a hole start there, deeper lines nest under them)
SNIPPET_INDENT = {
    "forces": 4,
    "stiffness": 4,
    "maxforce": 4,
    "project": 8,
    "correct": 8,
    "outer": 12,
}


def check_snippets(name: str, snippets: Snippets) -> None:
    """Check a group's driver snippets against the driver's holes.

    Parameters
    ----------
    name : str
        The group's name (for the message).
    snippets : Snippets
        What the group's ``snippets(FEATURES)`` returns.

    Raises
    ------
    TypeError
        When an import line is not ``from weingarten.<module> import <names>``, or a hole's first
        line is not at that hole's indentation (:data:`SNIPPET_INDENT`), or a line is shallower.

    Examples
    --------
    >>> check_snippets("demo", Snippets(forces=["    spring_forces(x, si, sj, q, f)"]))
    >>> check_snippets("demo", Snippets(forces=["spring_forces(x, si, sj, q, f)"]))
    Traceback (most recent call last):
    ...
    TypeError: element group 'demo': its forces snippet starts at column 0, not 4
    """
    for line in snippets.imports:
        if not (line.startswith("from weingarten.") and " import " in line):
            raise TypeError(
                f"element group {name!r}: its import snippet {line!r} is not "
                "'from weingarten.<module> import <names>'"
            )
    for hole, indent in SNIPPET_INDENT.items():
        lines = [ln for chunk in getattr(snippets, hole) for ln in chunk.split("\n") if ln.strip()]
        if not lines:
            continue
        first = len(lines[0]) - len(lines[0].lstrip())
        shallow = min(len(ln) - len(ln.lstrip()) for ln in lines)
        if first != indent or shallow < indent:
            raise TypeError(
                f"element group {name!r}: its {hole} snippet starts at column "
                f"{min(first, shallow)}, not {indent}"
            )


# ---------------------------------------------------------------------- the group base class
def required(method):
    """Mark a base-class method as one a concrete group of the kind must implement.

    Parameters
    ----------
    method : callable
        The method (a function, before ``classmethod`` wraps it).

    Returns
    -------
    callable
        The same method, with the attribute ``required = True``; a subclass that overrides it
        defines a method without the mark.

    Examples
    --------
    >>> from weingarten.elements.base import required
    >>> def pack(self):
    ...     raise NotImplementedError
    >>> required(pack).required
    True
    """
    method.required = True
    return method


class Group:
    """One kind of element: the contract every element group implements.

    Subclasses set the class attributes and override what they provide; the kinds
    (:class:`ForceGroup`, :class:`ConstraintGroup`, :class:`ReactionGroup`,
    :class:`ProjectionGroup`) say which methods a concrete group must implement (``REQUIRES``), and
    a group class with a ``NAME`` that lacks one of them (or ``pack`` and ``snippets`` when it has
    ``FEATURES``, ``to_json`` and ``from_json`` when it has ``JSON_KEYS``) is a TypeError when it is
    defined.

    An instance holds the group's fields as attributes: the index field (node indices), the
    per-element values and the parameters.  Positions X are (n, 3) arrays (m), the driver's x (3n,)
    flat ones; forces are in N.

    Parameters
    ----------
    n_nodes : int
        The number of nodes of the net (indices run over 0..n_nodes-1).
    **kw
        The group's fields by name (:meth:`fields`): the index field (default: no elements), the
        per-element values (a scalar or one per element; absent, None or empty: the default of
        ``VALUES``) and the parameters (default: those of ``PARAMS``).

    Attributes
    ----------
    NAME : str
        The registry key, e.g. ``"springs"`` (empty for a kind or a helper base).
    LABEL : str
        The word for one element in messages (``"spring"``).
    INDEX : tuple of (str, int)
        The name of the index field and its width (nodes per element; 0: one node, shape (m,)).
    VALUES : dict
        Per-element value fields: name -> (default, width, dtype, unit and meaning).
    PARAMS : dict
        Parameter fields: name -> default (normalised by ``_params``).
    FEATURES : tuple of str
        The features (driver code paths) this group may contribute, in driver order.
    ARGS : tuple of str
        The driver arguments, in order (:meth:`pack` returns exactly these names).
    STATE : tuple of str
        The arguments the driver mutates that a replay must restore (the bars' multipliers).
    PROJECT_WRITES : tuple of str
        The arguments :meth:`project_final` writes (a trial projection copies them).
    RESULT : dict
        The Result fields the group adds -> their value when the group is absent.
    REQUIRES : tuple of str
        The methods a concrete group of this kind must implement.
    JSON_KEYS : tuple of str
        The keys of a net's JSON object this group reads (and writes).
    DERIVATIVES : dict
        The fields (per-element values or law parameters ``"law.attr"``) whose force or constraint
        derivative the group gives, name -> unit: the parameters inverse design may vary.
    LAPLACIAN : bool
        Its stiffness is, to leading order, a weighted graph Laplacian of the net's edges (the
        groups Newton-Krylov's multigrid preconditioner covers: those with
        :meth:`laplacian_weights`, and those riding on them).
    n_nodes : int
        The number of nodes of the net.

    Raises
    ------
    TypeError
        When a keyword is not one of the group's fields.
    ValueError
        When a field's value does not normalise (a non-integer index, a wrong shape).

    Examples
    --------
    >>> from weingarten.elements.springs import Springs
    >>> g = Springs(3, springs=[[0, 1], [1, 2]], q=2.0)
    >>> g, g.q.tolist()
    (<Springs: 2 springs>, [2.0, 2.0])
    >>> Springs(3, spring=[[0, 1]])
    Traceback (most recent call last):
    ...
    TypeError: springs: unknown fields ['spring']
    """

    NAME: ClassVar[str] = ""  # registry key, e.g. "springs"
    LABEL: ClassVar[str] = ""  # the word for one element in messages ("spring")
    INDEX: ClassVar[tuple] = ("", 2)  # (name of the index field, width)
    VALUES: ClassVar[dict] = {}  # name -> (default, width, dtype, unit/doc)
    PARAMS: ClassVar[dict] = {}  # name -> default (normalised by _params)
    FEATURES: ClassVar[tuple] = ()  # the features this group may contribute, in driver order
    ARGS: ClassVar[tuple] = ()  # the driver arguments (pack() returns exactly these names)
    STATE: ClassVar[tuple] = ()  # arguments the driver mutates that a replay must restore
    PROJECT_WRITES: ClassVar[
        tuple
    ] = ()  # arguments project_final writes (a trial projection copies them)
    RESULT: ClassVar[dict] = {}  # Result fields it adds -> their value when the group is absent
    #: the methods a concrete group of this kind must implement (checked when the class is defined)
    REQUIRES: ClassVar[tuple] = ()

    def __init_subclass__(cls, **kw):
        """Check that a concrete group class implements what its kind requires.

        A class without a ``NAME`` (a kind or a helper base) is not checked.

        Parameters
        ----------
        **kw
            Passed on to ``object.__init_subclass__``.

        Raises
        ------
        TypeError
            Naming the methods still marked :func:`required` (those of ``REQUIRES``, ``pack`` and
            ``snippets`` when the class has ``FEATURES``, ``to_json`` and ``from_json`` when it has
            ``JSON_KEYS``).
        """
        super().__init_subclass__(**kw)
        if not cls.NAME:  # a kind or a helper base, not a group
            return
        need = list(cls.REQUIRES)
        if cls.FEATURES:  # driver code: the arrays and the snippets
            need += ["pack", "snippets"]
        if cls.JSON_KEYS:
            need += ["to_json", "from_json"]
        missing = [
            m for m in dict.fromkeys(need) if getattr(getattr(cls, m, None), "required", False)
        ]
        if missing:
            raise TypeError(
                f"element group {cls.NAME!r} ({cls.__name__}, a {cls.kind()}) does not implement "
                f"{', '.join(missing)}"
            )
        if cls.FEATURES:
            check_snippets(cls.NAME, cls.snippets(cls.FEATURES))

    @classmethod
    def kind(cls) -> str:
        """Return the group's kind: the name of the first kind base class it derives from.

        Returns
        -------
        str
            ``"ReactionGroup"``, ``"ConstraintGroup"``, ``"ProjectionGroup"``, ``"ForceGroup"``, or
            ``"Group"`` when it derives from none.

        Examples
        --------
        >>> from weingarten.elements.bars import Bars
        >>> from weingarten.elements.slides import Slides
        >>> from weingarten.elements.springs import Springs
        >>> Springs.kind(), Bars.kind(), Slides.kind()
        ('ForceGroup', 'ConstraintGroup', 'ReactionGroup')
        """
        for base in cls.__mro__:
            if base in KINDS:
                return base.__name__
        return "Group"

    # -------------------------------------------------------------- construction
    def __init__(self, n_nodes: int, **kw):
        unknown = set(kw) - set(self.fields())
        if unknown:
            raise TypeError(f"{self.NAME}: unknown fields {sorted(unknown)}")
        self.n_nodes = int(n_nodes)
        name, width = self.INDEX
        object.__setattr__(self, name, as_index_array(name, kw.get(name, ()), width))
        m = len(getattr(self, name))
        for v, (default, w, dtype, _) in self.VALUES.items():
            val = kw.get(v)
            if val is None or (np.size(val) == 0 and m > 0 and not isinstance(val, (int, float))):
                val = default
            object.__setattr__(self, v, per_element(v, val, m, w, dtype))
        self._params({p: kw.get(p, d) for p, d in self.PARAMS.items()})

    def _params(self, params: dict):
        for k, v in params.items():
            object.__setattr__(self, k, copy.deepcopy(v))

    @classmethod
    def fields(cls) -> tuple:
        """Return the names of the group's fields: the index field, the values, the parameters.

        Returns
        -------
        tuple of str
            The keyword arguments the constructor takes (and the net's attributes the group owns).

        Examples
        --------
        >>> from weingarten.elements.elastic_bars import ElasticBars
        >>> ElasticBars.fields()
        ('elastic_bars', 'elastic_length', 'elastic_EA')
        """
        return (cls.INDEX[0], *cls.VALUES, *cls.PARAMS)

    def set(self, name, value):
        """Change one field.

        A new index field re-broadcasts the per-element values whose length no longer fits (from
        their first value, or their default when empty), so ``a.folds, a.fold_S = F, S`` works; a
        value field is broadcast to the elements; a parameter is normalised by ``_params``.

        Parameters
        ----------
        name : str
            The field's name.
        value : object
            Its new value (node indices, per-element values or a parameter).

        Raises
        ------
        AttributeError
            When the group has no field of that name.

        Examples
        --------
        >>> from weingarten.elements.springs import Springs
        >>> g = Springs(3, springs=[[0, 1]], q=2.0)
        >>> g.set("springs", [[0, 1], [1, 2]])
        >>> g.q.tolist()
        [2.0, 2.0]
        """
        if name == self.INDEX[0]:
            object.__setattr__(self, name, as_index_array(name, value, self.INDEX[1]))
            m = len(getattr(self, name))
            for v, (default, w, dtype, _) in self.VALUES.items():
                cur = getattr(self, v)
                if len(cur) != m:
                    fill = cur[0] if len(cur) else default
                    object.__setattr__(self, v, per_element(v, fill, m, w, dtype))
        elif name in self.VALUES:
            default, w, dtype, _ = self.VALUES[name]
            object.__setattr__(self, name, per_element(name, value, len(self), w, dtype))
        elif name in self.PARAMS:
            self._params({name: value})
        else:
            raise AttributeError(f"{self.NAME} has no field {name!r}")

    def __len__(self) -> int:
        """Return the number of elements (rows of the index field)."""
        return len(getattr(self, self.INDEX[0]))

    @property
    def index(self) -> np.ndarray:
        """The index field: the elements' node indices.

        Returns
        -------
        numpy.ndarray of int64, shape (m, width) or (m,)
            The array named by ``INDEX[0]``.

        Examples
        --------
        >>> from weingarten.elements.springs import Springs
        >>> Springs(3, springs=[[0, 1], [1, 2]], q=1.0).index.tolist()
        [[0, 1], [1, 2]]
        """
        return getattr(self, self.INDEX[0])

    def features(self) -> tuple:
        """Return the features (driver code paths) this group needs now.

        Returns
        -------
        tuple of str
            A subset of ``FEATURES`` in its order; () means no driver code at all (the base class:
            all of ``FEATURES`` when there are elements, else none).

        Examples
        --------
        >>> from weingarten.elements.springs import Springs
        >>> Springs(2, springs=[[0, 1]], q=1.0).features(), Springs(2).features()
        (('springs',), ())
        """
        return self.FEATURES if len(self) else ()

    def finalise(self, net):
        """Set the defaults that need the rest of the net, after construction.

        Called by the net when it is built and again when it is validated (e.g. the bars' penalty,
        by default scaled by the springs); the base class does nothing.

        Parameters
        ----------
        net : weingarten.net.Net
            The net the group belongs to.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> net = wg.Net(np.eye(3), springs=[[0, 1]], q=3.0, bars=[[1, 2]], bar_length=1.5)
        >>> net.group("bars").bar_stiffness.tolist()
        [300.0]
        """

    # ------------------------------------------------------------- validation and the support graph
    def check_range(self, n):
        """Check that every node index lies in 0..n-1.

        Parameters
        ----------
        n : int
            The number of nodes of the net.

        Raises
        ------
        ValueError
            Naming the first element that refers to a node out of range.

        Examples
        --------
        >>> from weingarten.elements.springs import Springs
        >>> Springs(3, springs=[[0, 1]], q=1.0).check_range(3)
        >>> Springs(3, springs=[[0, 5]], q=1.0).check_range(3)
        Traceback (most recent call last):
        ...
        ValueError: spring 0 refers to node 5 but the net has 3 nodes (0..2)
        """
        el = self.index
        if not len(el):
            return
        out = (el < 0) | (el >= n)
        if out.any():
            e = first_bad(out)
            bad = el[e][out[e]] if el.ndim == 2 else [el[e]]
            raise ValueError(
                f"{self.LABEL} {e} refers to node {int(bad[0])} "
                f"but the net has {n} nodes (0..{n - 1})"
            )

    def validate(self, net):
        """Check the group's elements against the net.

        The base class checks nothing; a group raises for the first element that is wrong (a spring
        joining a node to itself, a degenerate triangle, a node off the surface it slides on, ...).

        Parameters
        ----------
        net : weingarten.net.Net
            The net the group belongs to (its nodes, supports and other groups).

        Raises
        ------
        ValueError
            Naming the element and what is wrong.

        Examples
        --------
        >>> import weingarten as wg
        >>> net = wg.Net([[0, 0, 0], [1, 0, 0]], springs=[[0, 1]], q=0.0)
        >>> net.group("springs").validate(net)
        Traceback (most recent call last):
        ...
        ValueError: spring 0 has tension coefficient q = 0 (a spring of no force: leave it out; ...)
        """

    def edges(self) -> np.ndarray:
        """Return the node pairs this group joins, for the support graph.

        A connected part of the support graph needs a support.  The base class joins the first node
        of each element to each of its others (none when the index field has one node per element).

        Returns
        -------
        numpy.ndarray of int64, shape (e, 2)
            The node pairs.

        Examples
        --------
        >>> from weingarten.elements.springs import Springs
        >>> Springs(3, springs=[[0, 1], [1, 2]], q=1.0).edges().tolist()
        [[0, 1], [1, 2]]
        """
        el = self.index
        if el.ndim == 2 and el.shape[1] >= 2 and len(el):
            return np.concatenate([el[:, [0, k]] for k in range(1, el.shape[1])])
        return np.zeros((0, 2), np.int64)

    def held_directions(self, net):
        """Return the directions in which this group holds nodes (the support check).

        Constraints that hold a node in some directions (a node sliding on a plane: its normal)
        count as supports in those directions; the base class holds none.

        Parameters
        ----------
        net : weingarten.net.Net
            The net the group belongs to.

        Returns
        -------
        list of tuple of (int, numpy.ndarray)
            ``(node, direction (3,))`` pairs, the directions of unit length.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> net = wg.Net(np.eye(3), springs=[[0, 1]], q=1.0)
        >>> net.group("springs").held_directions(net)
        []
        """
        return []

    # -------------------------------------------------------------- JSON
    JSON_KEYS: ClassVar[tuple] = ()  # the keys of a net's JSON object this group reads (and writes)

    @required
    def to_json(self) -> dict:
        """Return the group's entries of a net's JSON object.

        Required of a group with ``JSON_KEYS``; the base class raises NotImplementedError.

        Returns
        -------
        dict
            The keys of ``JSON_KEYS`` the group writes, with JSON-ready values (lists, floats).

        Raises
        ------
        NotImplementedError
            In the base class.

        Examples
        --------
        >>> from weingarten.elements.springs import Springs
        >>> Springs(2, springs=[[0, 1]], q=2.0).to_json()
        {'springs': [[0, 1, 2.0]]}
        """
        raise NotImplementedError

    @classmethod
    @required
    def from_json(cls, d: dict, nodes):
        """Return the group read from a net's JSON object, or None when its keys are absent.

        Required of a group with ``JSON_KEYS``; the base class raises NotImplementedError.

        Parameters
        ----------
        d : dict
            The net's JSON object.
        nodes : numpy.ndarray, shape (n, 3)
            The net's nodal positions (m).

        Returns
        -------
        Group or None
            The group, or None.

        Raises
        ------
        NotImplementedError
            In the base class.
        ValueError
            In a group, when its entries are malformed.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.springs import Springs
        >>> Springs.from_json({"springs": [[0, 1, 2.0]]}, np.zeros((2, 3)))
        <Springs: 1 spring>
        >>> Springs.from_json({}, np.zeros((2, 3))) is None
        True
        """
        raise NotImplementedError

    # -------------------------------------------------------------- the driver
    @required
    def pack(self) -> dict:
        """Return the driver's flat arrays, by name.

        Required of a group with ``FEATURES``; the base class raises NotImplementedError.

        Returns
        -------
        dict of str to numpy.ndarray
            Exactly the names of ``ARGS``; the arrays the driver mutates are fresh copies.

        Raises
        ------
        NotImplementedError
            In the base class.

        Examples
        --------
        >>> from weingarten.elements.springs import Springs
        >>> p = Springs(3, springs=[[0, 1], [1, 2]], q=2.0).pack()
        >>> list(p), p["sj"].tolist()
        (['si', 'sj', 'q'], [1, 2])
        """
        raise NotImplementedError

    @classmethod
    @required
    def snippets(cls, features) -> Snippets:
        """Return the source lines this group contributes to the generated driver.

        Required of a group with ``FEATURES``; the base class raises NotImplementedError.

        Parameters
        ----------
        features : tuple of str
            The net's features (the snippets of those of this group's ``FEATURES`` present).

        Returns
        -------
        Snippets
            The lines, using the names of ``ARGS`` and the driver's own names (module docstring).

        Raises
        ------
        NotImplementedError
            In the base class.

        Examples
        --------
        >>> from weingarten.elements.springs import Springs
        >>> Springs.snippets(("springs",)).forces
        ['    spring_forces(x, si, sj, q, f)']
        """
        raise NotImplementedError

    def prepare(self, drv, x, f, packed, args):
        """Prepare the driver's arrays before the first masses.

        E.g. the slides' reactions, whose curvature enters the masses; the base class does nothing.

        Parameters
        ----------
        drv : module
            The compiled relaxation driver (its ``forces(x, f, *args)``, ``masses``, ...).
        x : numpy.ndarray, shape (3n,)
            Flat nodal positions (m) the relaxation starts from.
        f : numpy.ndarray, shape (3n,)
            The flat force work array (N), which may be overwritten.
        packed : dict of str to numpy.ndarray
            The driver's arrays by name (:meth:`pack` of every active group).
        args : tuple of numpy.ndarray
            The driver's argument list after its own (the packed arrays in driver order).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.springs import Springs
        >>> g = Springs(2, springs=[[0, 1]], q=1.0)
        >>> packed = g.pack()
        >>> g.prepare(None, np.zeros(6), np.zeros(6), packed, tuple(packed.values()))
        """

    def project_final(self, x, f, packed, im) -> dict:
        """Remove this group's constraint reactions from the forces at the returned state.

        Parameters
        ----------
        x : numpy.ndarray, shape (3n,)
            Flat nodal positions (m).
        f : numpy.ndarray, shape (3n,)
            Flat total nodal forces (N), modified in place.
        packed : dict of str to numpy.ndarray
            The driver's arrays by name (those of ``PROJECT_WRITES`` are written).
        im : numpy.ndarray, shape (3n,)
            Inverse masses per coordinate, 0 where held.

        Returns
        -------
        dict
            The Result fields that come of it (the volume's pressure); {} in the base class.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.springs import Springs
        >>> g = Springs(2, springs=[[0, 1]], q=1.0)
        >>> g.project_final(np.zeros(6), np.ones(6), g.pack(), np.ones(6))
        {}
        """
        return {}

    # -------------------------------------------------------------- references (numpy), Newton
    @required
    def forces_ref(self, X) -> np.ndarray:
        """Return the nodal forces at positions X (numpy reference).

        A constraint's force is its multiplier's (zero here).  Required of a :class:`ForceGroup`;
        the base class raises NotImplementedError.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        numpy.ndarray, shape (n, 3)
            The group's force on each node (N).

        Raises
        ------
        NotImplementedError
            In the base class.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.springs import Springs
        >>> X = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
        >>> Springs(2, springs=[[0, 1]], q=2.0).forces_ref(X).tolist()
        [[2.0, 0.0, 0.0], [-2.0, 0.0, 0.0]]
        """
        raise NotImplementedError(f"element group {self.NAME!r} has no reference forces")

    @required
    def jacobian(self, X) -> sps.csr_matrix:
        """Return d f / d x at X, the Jacobian of :meth:`forces_ref`.

        Required of a :class:`ForceGroup`; the base class raises NotImplementedError.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 3n)
            The Jacobian (N/m), rows and columns in the flat order 3 i + c.

        Raises
        ------
        NotImplementedError
            In the base class.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.springs import Springs
        >>> X = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
        >>> Springs(2, springs=[[0, 1]], q=2.0).jacobian(X).toarray()[0].tolist()
        [-2.0, 0.0, 0.0, 2.0, 0.0, 0.0]
        """
        raise NotImplementedError(f"element group {self.NAME!r} has no Jacobian")

    def no_forces(self, X) -> np.ndarray:
        """Return the forces_ref of a pure constraint: zero (its force is its multiplier's).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m) (not used).

        Returns
        -------
        numpy.ndarray, shape (n, 3)
            Zeros (N).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> Bars(2, bars=[[0, 1]], bar_length=1.0).no_forces(np.zeros((2, 3))).shape
        (2, 3)
        """
        return np.zeros((self.n_nodes, 3))

    def no_jacobian(self, X) -> sps.csr_matrix:
        """Return the jacobian of a pure constraint: a zero sparse matrix.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m) (not used).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 3n)
            Zero (N/m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> J = Bars(2, bars=[[0, 1]], bar_length=1.0).no_jacobian(np.zeros((2, 3)))
        >>> J.shape, J.nnz
        ((6, 6), 0)
        """
        return sps.csr_matrix((3 * self.n_nodes, 3 * self.n_nodes))

    #: the fields (per-element values or law parameters) whose force or constraint derivative the
    #: group gives, name -> unit: the parameters inverse design may vary (weingarten.design)
    DERIVATIVES: ClassVar[dict] = {}

    def force_derivative(self, X, name) -> sps.csr_matrix:
        """Return d f / d (field ``name``) at X.

        The derivative of the group's nodal forces with respect to each element's value of the field
        (one column per element), or to a law parameter (one column).  The base class has none.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        name : str
            A field of ``DERIVATIVES`` (a law parameter as ``"law.attr"``).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, m)
            The derivative (N per unit of the field), m = :meth:`field_size`.

        Raises
        ------
        ValueError
            When the group has no derivative with respect to name.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.cables import Cables
        >>> g = Cables(2, cables=[[0, 1]], cable_tension=3.0)
        >>> g.force_derivative(np.eye(2, 3), "q")
        Traceback (most recent call last):
        ...
        ValueError: element group 'cables' has no derivative with respect to 'q' (it has: ...)
        """
        raise ValueError(
            f"element group {self.NAME!r} has no derivative with respect to {name!r} "
            f"(it has: {', '.join(self.DERIVATIVES) or 'none'})"
        )

    def constraint_derivative(self, X, name) -> sps.csr_matrix:
        """Return d c / d (field ``name``) of a constraint group's equations.

        Zero unless the field enters the equations (the base class: zero).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        name : str
            A field of ``DERIVATIVES``.

        Returns
        -------
        scipy.sparse.csr_matrix, shape (k, m)
            The derivative, k the number of constraint rows and m = :meth:`field_size`.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.elastic_bars import ElasticBars
        >>> g = ElasticBars(2, elastic_bars=[[0, 1]], elastic_length=1.0, elastic_EA=10.0)
        >>> g.constraint_derivative(np.eye(2, 3), "elastic_EA").shape
        (0, 1)
        """
        return sps.csr_matrix((len(self.constraint_values(X)), self.field_size(name)))

    def field_size(self, name) -> int:
        """Return the number of values of a field (a law parameter: 1).

        Parameters
        ----------
        name : str
            A per-element value field or a law parameter ``"law.attr"``.

        Returns
        -------
        int
            The number of elements for a value field, else 1.

        Examples
        --------
        >>> from weingarten.elements.springs import Springs
        >>> g = Springs(3, springs=[[0, 1], [1, 2]], q=1.0)
        >>> g.field_size("q")
        2
        """
        return len(self) if name in self.VALUES else 1

    def field_values(self, name) -> np.ndarray:
        """Return the field's current values as a float array (a copy).

        Parameters
        ----------
        name : str
            A per-element value field or a law parameter ``"law.attr"``.

        Returns
        -------
        numpy.ndarray
            The values, shape (m,) (or (m, width)); a law parameter has shape (1,).

        Examples
        --------
        >>> from weingarten.elements.films import Films
        >>> law = {"kind": "own-weight", "T0": 1.0, "w": 0.5}
        >>> g = Films(3, triangles=[[0, 1, 2]], stress_law=law)
        >>> g.field_values("stress_law.w").tolist(), g.field_values("triangle_stress").tolist()
        ([0.5], [0.0])
        """
        if name in self.VALUES:
            return np.asarray(getattr(self, name), float).copy()
        law, attr = name.split(".")
        return np.array([float(getattr(getattr(self, law), attr))])

    def set_field_values(self, name, values):
        """Set a field (or a law parameter) from a float array of field_size values.

        Parameters
        ----------
        name : str
            A per-element value field or a law parameter ``"law.attr"``.
        values : array_like
            The new values (:meth:`field_size` of them; a law parameter takes the first).

        Examples
        --------
        >>> from weingarten.elements.springs import Springs
        >>> g = Springs(3, springs=[[0, 1], [1, 2]], q=1.0)
        >>> g.set_field_values("q", [3.0, 4.0])
        >>> g.q.tolist()
        [3.0, 4.0]
        """
        if name in self.VALUES:
            self.set(name, np.asarray(values, float))
            return
        import dataclasses

        law, attr = name.split(".")
        self._params(
            {
                law: dataclasses.replace(
                    getattr(self, law), **{attr: float(np.asarray(values).reshape(-1)[0])}
                )
            }
        )

    def max_force_ref(self, X) -> float:
        """Return the largest member force at X: the scale of the residual.

        Required of a :class:`ForceGroup`; the base class (a constraint, a projection) returns 0.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        float
            The largest member force (N).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.slides import Slides
        >>> Slides(2).add(0, "plane", [0, 0, 1, 0]).max_force_ref(np.zeros((2, 3)))
        0.0
        """
        return 0.0

    #: its stiffness is, to leading order, a weighted graph Laplacian of the net's edges (the groups
    #: Newton-Krylov's multigrid preconditioner covers: those with :meth:`laplacian_weights`, and
    #: those riding on them)
    LAPLACIAN: ClassVar[bool] = False

    def laplacian_weights(self, X):
        """Return this group's share of the preconditioner's graph Laplacian, or None.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        tuple of numpy.ndarray or None
            ``(edges (e, 2), weights (e,))``, the weights in N/m; None in the base class.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> Bars(2, bars=[[0, 1]], bar_length=1.0).laplacian_weights(np.eye(2, 3)) is None
        True
        """
        return None

    def linear(self) -> bool:
        """Return whether its forces are linear in the positions with a constant stiffness.

        The direct solve takes a net whose active groups are all linear.

        Returns
        -------
        bool
            False in the base class.

        Examples
        --------
        >>> from weingarten.elements.cables import Cables
        >>> from weingarten.elements.springs import Springs
        >>> Springs(2, springs=[[0, 1]], q=1.0).linear(), Cables(2, cables=[[0, 1]]).linear()
        (True, False)
        """
        return False

    def stiffness_weights(self):
        """Return a linear group's stiffness as a weighted graph, or None.

        The group's nodal forces are -L X (per coordinate) for the graph Laplacian L of these
        edges and weights: what the direct and multilevel solves assemble.

        Returns
        -------
        tuple of numpy.ndarray or None
            ``(edges (e, 2), weights (e,))``, the weights in N/m, signed (a strut's negative);
            None in the base class (a group without such a stiffness: nonlinear, or constraints).

        Examples
        --------
        >>> from weingarten.elements.bars import Bars
        >>> Bars(2, bars=[[0, 1]], bar_length=1.0).stiffness_weights() is None
        True
        """
        return None

    def why_nonlinear(self) -> str | None:
        """Return why the direct solve cannot take this group, where more can be said than that.

        Returns
        -------
        str or None
            The reason (e.g. slides: a sphere); None: the direct solve's general message.

        Examples
        --------
        >>> from weingarten.elements.cables import Cables
        >>> Cables(2, cables=[[0, 1]]).why_nonlinear() is None
        True
        """
        return None

    def result_fields(self, X, packed: dict | None) -> dict:
        """Return the Result fields this group adds at the final positions X.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            The final nodal positions (m).
        packed : dict of str to numpy.ndarray or None
            The driver's arrays after a relaxation, or None for a solver that has none.

        Returns
        -------
        dict
            Result field name -> value (the keys of ``RESULT``); {} in the base class.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.cables import Cables
        >>> Cables(2, cables=[[0, 1]], cable_tension=1.0).result_fields(np.eye(2, 3), None)
        {}
        """
        return {}

    # -------------------------------------------------------------- constraints (CONSTRAINT = True)
    def constraint_values(self, X) -> np.ndarray:
        """Return the constraint values c(X): zero where the constraints are met.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        numpy.ndarray, shape (k,)
            One value per constraint row; none (k = 0) in the base class.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.springs import Springs
        >>> Springs(2, springs=[[0, 1]], q=1.0).constraint_values(np.eye(2, 3)).shape
        (0,)
        """
        return np.zeros(0)

    def constraint_gradient(self, X) -> sps.csr_matrix:
        """Return the constraint gradient dc/dx.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (k, 3n)
            One row per constraint; none in the base class.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.springs import Springs
        >>> Springs(2, springs=[[0, 1]], q=1.0).constraint_gradient(np.eye(2, 3)).shape
        (0, 6)
        """
        return sps.csr_matrix((0, 3 * self.n_nodes))

    def constraint_hessian(self, X, mu) -> sps.csr_matrix:
        """Return sum_k mu_k d^2 c_k / dx^2.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        mu : numpy.ndarray, shape (k,)
            The multipliers of the constraint rows.

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 3n)
            The weighted Hessian; zero in the base class.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.springs import Springs
        >>> H = Springs(2, springs=[[0, 1]], q=1.0).constraint_hessian(np.eye(2, 3), np.zeros(0))
        >>> H.shape, H.nnz
        ((6, 6), 0)
        """
        return sps.csr_matrix((3 * self.n_nodes, 3 * self.n_nodes))

    def constraint_scale(self, X) -> np.ndarray:
        """Return the natural size of each constraint row, the scale of Newton's merit function.

        m for positions (the base class: the net's largest extent for every row); bars their length,
        the volume itself.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        numpy.ndarray, shape (k,)
            One positive size per constraint row, in the rows' unit.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.slides import Slides
        >>> g = Slides(2).add(0, "plane", [0, 0, 1, 0])
        >>> g.constraint_scale(np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])).tolist()
        [2.0]
        """
        return np.full(
            len(self.constraint_values(X)),
            max(float(np.ptp(X, axis=0).max()), np.finfo(float).tiny),
        )

    def constraint_error(self, X) -> float:
        """Return the largest constraint violation, relative, 0 when met.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        float
            The violation relative to the constraint's size (bars: max |L - L0|/L0); 0.0 in the base
            class.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.springs import Springs
        >>> Springs(2, springs=[[0, 1]], q=1.0).constraint_error(np.eye(2, 3))
        0.0
        """
        return 0.0

    def monitor_error(self, x, packed) -> float:
        """Return the constraint_error during a relaxation, called once per chunk.

        Parameters
        ----------
        x : numpy.ndarray, shape (3n,)
            Flat nodal positions (m).
        packed : dict of str to numpy.ndarray
            The driver's arrays by name (not used by the base class).

        Returns
        -------
        float
            The relative constraint violation (:meth:`constraint_error` of x as (n, 3)).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.slides import Slides
        >>> g = Slides(2).add(0, "plane", [0, 0, 1, 0])
        >>> x = np.array([0.0, 0.0, 0.1, 2.0, 0.0, 0.0])
        >>> round(g.monitor_error(x, g.pack()), 6)
        0.05
        """
        return self.constraint_error(x.reshape(-1, 3))

    def multiplier_fields(self, X, mu) -> dict:
        """Return the Result fields of Newton's multipliers mu.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        mu : numpy.ndarray, shape (k,)
            The multipliers of the group's constraint rows, equilibrium f + (dc/dx)^T mu = 0.

        Returns
        -------
        dict
            Result field name -> value (bar forces, the pressure); {} in the base class.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.slides import Slides
        >>> Slides(2).add(0, "plane", [0, 0, 1, 0]).multiplier_fields(np.zeros((2, 3)), [1.0])
        {}
        """
        return {}

    def multiplier_max_force(self, X, mu) -> float:
        """Return the largest member force the multipliers carry, for the residual's scale.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        mu : numpy.ndarray, shape (k,)
            The multipliers of the group's constraint rows.

        Returns
        -------
        float
            The largest member force (N) (bar tensions); 0.0 in the base class (a reaction is no
            member force).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.slides import Slides
        >>> Slides(2).add(0, "plane", [0, 0, 1, 0]).multiplier_max_force(np.zeros((2, 3)), [5.0])
        0.0
        """
        return 0.0

    # -------------------------------------------------------------- failures
    def diagnose(self, X, X_start, packed) -> str | None:
        """Return what broke at the last finite state of a diverged run, or None.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            The last finite nodal positions (m).
        X_start : numpy.ndarray, shape (n, 3)
            The positions the run started at (m).
        packed : dict of str to numpy.ndarray
            The driver's arrays by name.

        Returns
        -------
        str or None
            A sentence naming the element that broke (a collapsed spring, a triangle turned inside
            out), or None; None in the base class.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.cables import Cables
        >>> g = Cables(2, cables=[[0, 1]], cable_tension=1.0)
        >>> g.diagnose(np.eye(2, 3), np.eye(2, 3), g.pack()) is None
        True
        """
        return None

    def watch(self, X, X_start, packed, policy, stop=None, iteration=0) -> str | None:
        """Return a reason to stop a relaxation as diverged, or None.

        Called after every chunk of a relaxation, and before its convergence, stall or cap is
        accepted (``stop`` is then that stop's kind), e.g. to catch a regularised film pinching.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            The current nodal positions (m).
        X_start : numpy.ndarray, shape (n, 3)
            The positions the relaxation started at (m).
        packed : dict of str to numpy.ndarray
            The driver's arrays by name.
        policy : weingarten.solvers.stopping.StopPolicy
            The stopping thresholds.
        stop : str, optional
            The kind of the stop about to be accepted (``"converged"``, ``"stalled"``, ``"cap"``),
            or None after an ordinary chunk.
        iteration : int, default 0
            The iteration count at X.

        Returns
        -------
        str or None
            The reason, or None; None in the base class.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.elements.springs import Springs
        >>> g = Springs(2, springs=[[0, 1]], q=1.0)
        >>> g.watch(np.eye(2, 3), np.eye(2, 3), g.pack(), wg.StopPolicy()) is None
        True
        """
        return None

    def compression_note(self) -> str | None:
        """Return a word on what this group pushes with, or None.

        Used in the message of a relaxation that diverged because no equilibrium holds the net.

        Returns
        -------
        str or None
            E.g. ``"film triangles in compression (T < 0)"``; None in the base class.

        Examples
        --------
        >>> from weingarten.elements.springs import Springs
        >>> Springs(2, springs=[[0, 1]], q=1.0).compression_note() is None
        True
        """
        return None

    # -------------------------------------------------------------- misc
    def __repr__(self):
        """Return ``<Class: m labels>``, e.g. ``<Springs: 2 springs>``."""
        return f"<{type(self).__name__}: {len(self)} {self.LABEL}{'s' if len(self) != 1 else ''}>"


# ---------------------------------------------------------------------- the kinds
class ForceGroup(Group):
    """Elements that put forces on the nodes (springs, films, folds, cables, elastic bars).

    A force group implements its reference forces (:meth:`Group.forces_ref`), their Jacobian
    (:meth:`Group.jacobian`) and the largest member force (:meth:`max_force_ref`).

    Constructed as a :class:`Group`: ``Kind(n_nodes, **fields)``.

    Examples
    --------
    >>> from weingarten.elements.base import ForceGroup
    >>> from weingarten.elements.springs import Springs
    >>> issubclass(Springs, ForceGroup), ForceGroup.REQUIRES
    (True, ('forces_ref', 'jacobian', 'max_force_ref'))
    """

    REQUIRES = ("forces_ref", "jacobian", "max_force_ref")

    @required
    def max_force_ref(self, X) -> float:
        """Return the largest member force at X: the scale of the residual.

        Required of a force group (it raises NotImplementedError here).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        float
            The largest member force (N).

        Raises
        ------
        NotImplementedError
            In the kind itself.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.springs import Springs
        >>> X = np.array([[0.0, 0.0, 0.0], [3.0, 4.0, 0.0]])
        >>> Springs(2, springs=[[0, 1]], q=-2.0).max_force_ref(X)
        10.0
        """
        raise NotImplementedError


class ConstraintGroup(Group):
    """Equations c(x) = 0 held by multipliers whose forces are members' (bars: their tensions).

    The rows enter Newton's KKT system; the group's own forces are its multipliers', so
    :meth:`forces_ref` and :meth:`jacobian` are zero.  A constraint group implements
    :meth:`constraint_values`, :meth:`constraint_gradient`, :meth:`constraint_hessian` and
    :meth:`constraint_error`.

    Constructed as a :class:`Group`: ``Kind(n_nodes, **fields)``.

    Examples
    --------
    >>> from weingarten.elements.bars import Bars
    >>> from weingarten.elements.base import ConstraintGroup
    >>> issubclass(Bars, ConstraintGroup)
    True
    """

    REQUIRES = (
        "constraint_values",
        "constraint_gradient",
        "constraint_hessian",
        "constraint_error",
    )

    def forces_ref(self, X) -> np.ndarray:
        """Return zero forces: a constraint's force is its multiplier's.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        numpy.ndarray, shape (n, 3)
            Zeros (N).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> Bars(2, bars=[[0, 1]], bar_length=1.0).forces_ref(np.eye(2, 3)).tolist()
        [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]
        """
        return self.no_forces(X)

    def jacobian(self, X) -> sps.csr_matrix:
        """Return a zero Jacobian: a constraint's force is its multiplier's.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 3n)
            Zero (N/m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> Bars(2, bars=[[0, 1]], bar_length=1.0).jacobian(np.eye(2, 3)).nnz
        0
        """
        return self.no_jacobian(X)

    @required
    def constraint_values(self, X) -> np.ndarray:
        """Return c(X): zero where the constraints are met.

        Required of a constraint group (it raises NotImplementedError here).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        numpy.ndarray, shape (k,)
            One value per constraint row (m for lengths and positions, m^3 for a volume).

        Raises
        ------
        NotImplementedError
            In the kind itself.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> X = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
        >>> Bars(2, bars=[[0, 1]], bar_length=1.5).constraint_values(X).tolist()
        [0.5]
        """
        raise NotImplementedError

    @required
    def constraint_gradient(self, X) -> sps.csr_matrix:
        """Return dc/dx, the gradient of the constraint rows.

        Required of a constraint group (it raises NotImplementedError here).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (k, 3n)
            One row per constraint.

        Raises
        ------
        NotImplementedError
            In the kind itself.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> X = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
        >>> Bars(2, bars=[[0, 1]], bar_length=1.5).constraint_gradient(X).toarray().tolist()
        [[-1.0, 0.0, 0.0, 1.0, 0.0, 0.0]]
        """
        raise NotImplementedError

    @required
    def constraint_hessian(self, X, mu) -> sps.csr_matrix:
        """Return sum_k mu_k d^2 c_k / dx^2.

        Required of a constraint group (it raises NotImplementedError here).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        mu : numpy.ndarray, shape (k,)
            The multipliers of the constraint rows.

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 3n)
            The weighted Hessian.

        Raises
        ------
        NotImplementedError
            In the kind itself.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> X = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
        >>> H = Bars(2, bars=[[0, 1]], bar_length=1.5).constraint_hessian(X, np.array([4.0]))
        >>> H.toarray()[1].tolist()
        [0.0, 2.0, 0.0, 0.0, -2.0, 0.0]
        """
        raise NotImplementedError

    @required
    def constraint_error(self, X) -> float:
        """Return the largest constraint violation, relative, 0 when met.

        Required of a constraint group (it raises NotImplementedError here).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        float
            The violation relative to the constraint's size (bars: max |L - L0|/L0).

        Raises
        ------
        NotImplementedError
            In the kind itself.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> X = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
        >>> round(Bars(2, bars=[[0, 1]], bar_length=1.6).constraint_error(X), 6)
        0.25
        """
        raise NotImplementedError


class ReactionGroup(ConstraintGroup):
    """Constraints whose multipliers are support reactions, not members' forces.

    Nodes sliding on planes, lines, spheres and curves; a prescribed volume, whose multiplier is the
    pressure.  A relaxation projects their reactions out of the force at every step; it does not
    monitor their error per chunk as it does the bars' (:meth:`Group.monitor_error`).

    Constructed as a :class:`Group`: ``Kind(n_nodes, **fields)``.

    Examples
    --------
    >>> from weingarten.elements.base import ConstraintGroup, ReactionGroup
    >>> from weingarten.elements.volume import Volume
    >>> issubclass(Volume, ReactionGroup), issubclass(ReactionGroup, ConstraintGroup)
    (True, True)
    """


class ProjectionGroup(Group):
    """A transformation of the other groups' total force, with no forces of its own.

    The regularised film nodes: their force balance is the film's along the normal and the
    regularising springs' in the tangent plane.  It is held to its numpy reference
    :meth:`project_ref` and its Jacobian :meth:`project_jacobian`; :meth:`project_columns` projects
    force columns linear in the multipliers.

    Constructed as a :class:`Group`: ``Kind(n_nodes, **fields)``.

    Examples
    --------
    >>> from weingarten.elements.base import ProjectionGroup
    >>> from weingarten.elements.tangent import FilmTangent
    >>> issubclass(FilmTangent, ProjectionGroup), ProjectionGroup.REQUIRES
    (True, ('project_ref', 'project_jacobian', 'project_columns'))
    """

    REQUIRES = ("project_ref", "project_jacobian", "project_columns")

    def forces_ref(self, X) -> np.ndarray:
        """Raise: a projection has no reference forces of its own.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Raises
        ------
        NotImplementedError
            Always: it projects the others' forces (:meth:`project_ref`, :meth:`project_jacobian`).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.tangent import FilmTangent
        >>> FilmTangent(3, tangent_nodes=[0]).forces_ref(np.eye(3))
        Traceback (most recent call last):
        ...
        NotImplementedError: element group 'film_tangent' has no reference forces of its own: ...
        """
        raise NotImplementedError(
            f"element group {self.NAME!r} has no reference forces of its own: it projects "
            "the others' (project_ref, project_jacobian)"
        )

    @required
    def project_ref(self, X, f) -> np.ndarray:
        """Return the total force f at X as the relaxation sees it (Newton's residual).

        Required of a projection group (it raises NotImplementedError here).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        f : numpy.ndarray, shape (n, 3)
            The unprojected total nodal forces (N).

        Returns
        -------
        numpy.ndarray, shape (n, 3)
            The projected forces (N).

        Raises
        ------
        NotImplementedError
            In the kind itself.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]
        >>> T = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]
        >>> net = wg.Net(X, triangles=T, triangle_stress=1.0).regularise_film([0])
        >>> f = np.zeros((5, 3))
        >>> f[0] = [1.0, 2.0, 3.0]
        >>> net.group("film_tangent").project_ref(net.nodes, f)[0].tolist()
        [0.0, 0.0, 3.0]
        """
        raise NotImplementedError

    @required
    def project_jacobian(self, X, f, J) -> sps.csr_matrix:
        """Return d/dx of :meth:`project_ref` given f and J = df/dx.

        Required of a projection group (it raises NotImplementedError here).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        f : numpy.ndarray, shape (n, 3)
            The unprojected total nodal forces (N).
        J : scipy.sparse.spmatrix, shape (3n, 3n)
            Their Jacobian df/dx (N/m).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 3n)
            The Jacobian of the projected forces (N/m).

        Raises
        ------
        NotImplementedError
            In the kind itself.

        Examples
        --------
        >>> import numpy as np
        >>> import scipy.sparse as sps
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]
        >>> T = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]
        >>> net = wg.Net(X, triangles=T, triangle_stress=1.0).regularise_film([0])
        >>> J = net.group("film_tangent").project_jacobian(net.nodes, np.zeros((5, 3)), sps.eye(15))
        >>> J.shape
        (15, 15)
        """
        raise NotImplementedError

    @required
    def project_columns(self, X, B) -> sps.csr_matrix:
        """Return columns B of forces linear in some unknowns, projected.

        E.g. a multiplier's (dc/dx)^T.  Required of a projection group (it raises
        NotImplementedError here).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        B : scipy.sparse.spmatrix, shape (3n, k)
            The columns (N per unit of each unknown).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, k)
            The projected columns.

        Raises
        ------
        NotImplementedError
            In the kind itself.

        Examples
        --------
        >>> import numpy as np
        >>> import scipy.sparse as sps
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]
        >>> T = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]
        >>> net = wg.Net(X, triangles=T, triangle_stress=1.0).regularise_film([0])
        >>> B = sps.csr_matrix(np.ones((15, 1)))
        >>> net.group("film_tangent").project_columns(net.nodes, B).toarray()[:3, 0].tolist()
        [0.0, 0.0, 1.0]
        """
        raise NotImplementedError


#: the kinds a group's class derives from (its ``kind()``)
KINDS = (ReactionGroup, ConstraintGroup, ProjectionGroup, ForceGroup)
