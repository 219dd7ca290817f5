"""Net: nodes, supports and loads, plus the element groups present; validation; JSON in and out.

Units: positions in m, tension coefficients q in N/m, isotropic stress T in N/m, weight w and
pressure p in N/m^2, nodal loads in N.

The element groups (:mod:`weingarten.elements`: springs, films, folds, cables, bars, slides,
volume, ...) each own their fields; ``Net(nodes, springs=..., q=..., triangles=...,
triangle_stress=...)`` hands every keyword to the group that owns it, and ``net.q`` or
``net.triangles`` read (and set) the group's field (an empty array where the group is absent).

JSON format (``"format": "weingarten-net"``, ``"version": 1``)::

    {
      "format": "weingarten-net", "version": 1,
      "nodes": [[x, y, z], ...],
      "fixed": [i, ...] or [[i, "xz"], ...],   fully fixed nodes, or fixed in some coordinates
      "loads": [[i, fx, fy, fz], ...],         prescribed nodal forces
      "springs": [[i, j, q], ...],             zero-length springs, q > 0 (ties) or q < 0 (struts)
      "triangles": [[i, j, k], ...],           soap-film triangles
      "triangle_stress": T or [T, ...],        isotropic stress per triangle (tension +)
      "triangle_weight": w or [w, ...],        own weight per unit area (downwards, -z)
      "triangle_pressure": p or [p, ...],      pressure along the triangle normal
                                               (x_j-x_i) x (x_k-x_i)
      "stress_law": {"kind": "constant"} or
                    {"kind": "own-weight", "T0": .., "w": .., "z0": ..}:
                                               T(z) = T0 + w (z - z0) at the triangle's centroid
      "pressure_law": {"kind": "constant"} or
                      {"kind": "hydrostatic", "p0": .., "gamma": .., "z0": ..}:
                                               p(z) = p0 + gamma (z - z0) at the centroid
                                               (a fill, Figures 9-10)
      "folds": [[i, j, k, l], ...],            Appendix D folds: edge i-j between triangles
                                               (i,j,k), (j,i,l)
      "fold_S": S or [S, ...],                 tension S theta along each fold (N)
      "cables": [[i, j, T], ...],              constant-tension cable segments (N), nodes slide
                                               along them
      "bars": [[i, j, L0], ...],               length constraints (m), tension a multiplier
      "bar_stiffness": kb or [kb, ...],        augmented-Lagrangian penalty (N/m), default
                                               100 x max q; raised to 10 |t|/L0 as the
                                               multiplier t grows
      "elastic_bars": [[i, j, L0, EA], ...],   elastic bars: tension EA (L - L0)/L0 (N)
      "slide": [{"node": i, "plane": [nx, ny, nz, d]},
                {"node": i, "sphere": [cx, cy, cz, r]},
                {"node": i, "line": [px, py, pz, dx, dy, dz]}, ...],
      "curves": [{"points": [[x, y, z], ...], "nodes": [i, ...]}, ...],
                                               nodes sliding on polylines (closed ones repeat
                                               the first point)
      "volume": {"triangles": [[i, j, k], ...] or "all", "target": V0}
                                               prescribed enclosed volume (m^3); the pressure
                                               is its multiplier
    }

Examples
--------
>>> import weingarten as wg
>>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
>>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0)
>>> net.fix([0, 1, 2, 3])
<Net: 5 nodes, 4 springs>
>>> d = net.to_dict()
>>> d["fixed"], d["springs"][0]
([0, 1, 2, 3], [0, 4, 1.0])
>>> wg.Net.from_dict(d).fixed.sum()  # held coordinates
np.int64(12)
"""

from __future__ import annotations

import difflib
import json
from pathlib import Path

import numpy as np

from weingarten.elements import FEATURES, FIELD_OWNER, GROUPS
from weingarten.elements.base import as_float_array, as_index_array, check_keys
from weingarten.elements.folds import folds_from_triangles

# public names too: weingarten.StressLaw, weingarten.PressureLaw
from weingarten.elements.laws import PressureLaw, StressLaw  # noqa: F401
from weingarten.elements.slides import normalise, plane_params
from weingarten.elements.tangent import FilmTangent, film_only_nodes
from weingarten.elements.volume import Volume
from weingarten.topology import as_faces, orient_faces, spring_edges, triangulate

FORMAT = "weingarten-net"
VERSION = 1
#: every key a net's JSON object may hold (the groups' JSON_KEYS and the net's own); any other is an
#: error
JSON_KEYS = ("format", "version", "nodes", "fixed", "loads") + tuple(
    k for g in GROUPS.values() for k in g.JSON_KEYS
)

# shape aliases (documentation): Nodes (n, 3) float64; Springs (m, 2) int64; Triangles (t, 3) int64
_EMPTY: dict = {}  # one empty instance per group class: the value of a field of an absent group


def coordinate_indices(coords, where: str) -> list[int]:
    """Return the columns (0, 1, 2) of the coordinates named by ``coords``, checked.

    Parameters
    ----------
    coords : str
        Letters of 'xyz', each at most once (e.g. 'z', 'xy').
    where : str
        What the coordinates belong to, for the error message.

    Returns
    -------
    list of int
        The columns, in the order given.

    Raises
    ------
    ValueError
        For coords that are not a string, empty, with a letter other than x, y and z, or with a
        letter twice (a typo: 'zz' would otherwise name z once and say nothing).

    Examples
    --------
    >>> from weingarten.net import coordinate_indices
    >>> coordinate_indices("zx", "fix")
    [2, 0]
    >>> coordinate_indices("zz", "goal 'positions'")
    Traceback (most recent call last):
    ...
    ValueError: goal 'positions': coords 'zz' names z twice; give each of x, y, z at most once
    """
    if not isinstance(coords, str) or not coords:
        raise ValueError(f"{where}: coords must be letters of 'xyz', got {coords!r}")
    bad = sorted(set(coords) - set("xyz"))
    if bad:
        raise ValueError(
            f"{where}: coords {coords!r} has {', '.join(map(repr, bad))}; only x, y and z are "
            f"coordinates"
        )
    twice = sorted({c for c in coords if coords.count(c) > 1})
    if twice:
        raise ValueError(
            f"{where}: coords {coords!r} names {', '.join(twice)} twice; give each of x, y, z at "
            f"most once"
        )
    return ["xyz".index(c) for c in coords]


def _empty(owner: str):
    if owner not in _EMPTY:
        _EMPTY[owner] = GROUPS[owner](0)
    return _EMPTY[owner]


class Net:
    """A form-finding model: nodes, supports (fixed coordinates) and loads, plus its element groups.

    The groups' fields are given by name as keywords (``springs``, ``q``, ``triangles``,
    ``triangle_stress``, ``folds``, ``cables``, ``bars``, ...: :mod:`weingarten.elements`), and read
    and set as attributes; a field of a group the net does not have reads as that group's empty
    value. A group is kept when it has elements or features.

    Parameters
    ----------
    nodes : array_like, shape (n, 3)
        The node positions (m).
    fixed : array_like of bool, shape (n, 3), optional
        The held coordinates (copied; default: none).
    loads : array_like, shape (n, 3), optional
        Prescribed nodal forces (N; default: zero).
    groups : iterable of Group, default ()
        Element groups already built (as :meth:`from_dict` builds them).
    **fields
        The groups' fields by name.

    Attributes
    ----------
    nodes : numpy.ndarray, shape (n, 3)
        The node positions (m).
    fixed : numpy.ndarray of bool, shape (n, 3)
        The held coordinates.
    loads : numpy.ndarray, shape (n, 3)
        The nodal loads (N).
    groups : dict
        The element groups present, by name, in driver order.

    Raises
    ------
    ValueError
        For nodes, fixed or loads that are not numbers of shape (n, 3), or a group's field that is
        malformed.
    TypeError
        For a keyword that is no group's field (with the nearest field's name).

    Examples
    --------
    >>> import weingarten as wg
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0)
    >>> net
    <Net: 5 nodes, 4 springs>
    >>> net.q, net.triangles.shape  # a field of an absent group: its empty value
    (array([1., 1., 1., 1.]), (0, 3))
    """

    def __init__(self, nodes, fixed=None, loads=None, groups=(), **fields):
        d = self.__dict__
        d["nodes"] = as_float_array("nodes", nodes, (3,))
        n = len(self.nodes)
        fx = (
            np.zeros((n, 3), bool) if fixed is None else np.array(fixed, dtype=bool)
        )  # a copy: fix() writes
        if fx.shape != (n, 3):
            raise ValueError(f"fixed: expected a (n, 3) mask for {n} nodes, got shape {fx.shape}")
        d["fixed"] = np.ascontiguousarray(fx)
        ld = np.zeros((n, 3)) if loads is None else as_float_array("loads", loads, (3,))
        if ld.shape != (n, 3):
            raise ValueError(f"loads: expected shape ({n}, 3), got {ld.shape}")
        d["loads"] = ld
        d["groups"] = {}
        by_group: dict = {}
        for k, v in fields.items():
            owner = FIELD_OWNER.get(k)
            if owner is None:
                near = difflib.get_close_matches(k, list(FIELD_OWNER), n=1)
                raise TypeError(
                    f"Net() got an unexpected keyword argument {k!r}"
                    + (f" (did you mean {near[0]!r}?)" if near else "")
                )
            by_group.setdefault(owner, {})[k] = v
        for g in groups:
            self.groups[g.NAME] = g
        for name, cls in GROUPS.items():
            if name in by_group:
                g = cls(n, **by_group[name])
                if len(g) or g.features():
                    self.groups[name] = g
        self._sort()
        for g in list(self.groups.values()):
            g.finalise(self)

    def _sort(self):
        self.__dict__["groups"] = {k: self.groups[k] for k in GROUPS if k in self.groups}

    # ------------------------------------------------------------------ the groups' fields
    def __getattr__(self, name):
        """Return a group's field, or a copy of its empty value where the group is absent.

        Raises
        ------
        AttributeError
            For a name that is no group's field.
        """
        groups = self.__dict__.get("groups")
        owner = FIELD_OWNER.get(name)
        if groups is None or owner is None:
            raise AttributeError(f"'Net' object has no attribute {name!r}")
        g = groups.get(owner)
        if g is None:
            v = getattr(_empty(owner), name)
            return v.copy() if isinstance(v, np.ndarray) else v
        return getattr(g, name)

    def __setattr__(self, name, value):
        """Set a group's field (creating the group where it is absent), or an ordinary attribute."""
        owner = FIELD_OWNER.get(name)
        if owner is None:
            object.__setattr__(self, name, value)
            return
        self.group(owner, create=True).set(name, value)

    def group(self, name: str, create: bool = False):
        """Return the element group of that name.

        Parameters
        ----------
        name : str
            The group's name (``"springs"``, ``"films"``, ``"bars"``, ...).
        create : bool, default False
            Create a new, empty group when the net has none.

        Returns
        -------
        Group or None
            The group; None when absent and not created.

        Raises
        ------
        KeyError
            With ``create``, for a name that is no group's.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0)
        >>> net.group("springs")
        <Springs: 4 springs>
        >>> print(net.group("films"))
        None
        >>> net.group("bars", create=True)
        <Bars: 0 bars>
        """
        g = self.groups.get(name)
        if g is None and create:
            g = GROUPS[name](self.n_nodes)
            self.groups[name] = g
            self._sort()
            g.finalise(self)
        return g

    def update(self, **fields) -> Net:
        """Set fields of one or more groups together (e.g. ``folds=F, fold_S=S``).

        Parameters
        ----------
        **fields
            The fields by name, as for :class:`Net`.

        Returns
        -------
        Net
            The net itself.

        Raises
        ------
        TypeError
            For a name that is no group's field (before any field is set).

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0)
        >>> net.update(q=[1.0, 2.0, 3.0, 4.0]).q
        array([1., 2., 3., 4.])
        """
        for k in fields:
            if k not in FIELD_OWNER:
                raise TypeError(f"update: unknown field {k!r}")
        for k, v in fields.items():
            setattr(self, k, v)
        return self

    # ------------------------------------------------------------------ construction helpers
    @property
    def n_nodes(self) -> int:
        """The number of nodes.

        Returns
        -------
        int
            The number of rows of ``nodes``.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0)
        >>> net.n_nodes
        5
        """
        return len(self.nodes)

    def fix(self, nodes, coords: str = "xyz") -> Net:
        """Hold the given nodes in the given coordinates ('xyz', 'z', 'xy', ...).

        Parameters
        ----------
        nodes : int or array_like of int
            The nodes to hold.
        coords : str, default 'xyz'
            The coordinates held, from 'x', 'y' and 'z'.

        Returns
        -------
        Net
            The net itself.

        Raises
        ------
        ValueError
            For a node out of range, or ``coords`` not letters of 'xyz' each at most once
            (:func:`coordinate_indices`).

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0)
        >>> net.fix([0, 1, 2, 3]).fix(4, "z").fixed[4].tolist()
        [False, False, True]
        """
        cols = coordinate_indices(coords, "fix")
        idx = np.atleast_1d(np.asarray(nodes, dtype=np.int64))
        self._check_nodes("fixed", idx)
        for c in cols:
            self.fixed[idx, c] = True
        return self

    def _slide(self, nodes, kind, params) -> Net:
        idx = np.atleast_1d(np.asarray(nodes, dtype=np.int64))
        self._check_nodes("slide", idx)
        self.group("slides", create=True).add(idx, kind, normalise(kind, params))
        return self

    def slide_on_plane(self, nodes, normal, point) -> Net:
        """Let the nodes slide on the plane through ``point`` with normal ``normal`` (Figure 16).

        Parameters
        ----------
        nodes : int or array_like of int
            The sliding nodes.
        normal : array_like, shape (3,)
            The plane's normal (any non-zero length).
        point : array_like, shape (3,)
            A point on the plane (m).

        Returns
        -------
        Net
            The net itself.

        Raises
        ------
        ValueError
            For a node out of range, or a normal that is not a finite non-zero 3-vector.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0)
        >>> net.slide_on_plane([0, 1], normal=[0, 0, 2], point=[0, 0, 0])
        <Net: 5 nodes, 4 springs, 2 slide constraints>
        >>> net.features
        ('springs', 'slide')
        """
        return self._slide(nodes, "plane", plane_params(normal, point))

    def slide_on_sphere(self, nodes, centre, radius) -> Net:
        """Let the nodes slide on the sphere |x - centre| = radius.

        Parameters
        ----------
        nodes : int or array_like of int
            The sliding nodes.
        centre : array_like, shape (3,)
            The sphere's centre (m).
        radius : float
            Its radius (m), > 0.

        Returns
        -------
        Net
            The net itself.

        Raises
        ------
        ValueError
            For a centre that is not a finite 3-vector, a radius that is not finite and positive, or
            a node out of range.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0)
        >>> net.slide_on_sphere(4, centre=[0.5, 0.5, 1.0], radius=1.0)
        <Net: 5 nodes, 4 springs, 1 slide constraints>
        """
        c = np.asarray(centre, float)
        if (
            c.shape != (3,)
            or not np.all(np.isfinite(c))
            or not (np.isfinite(radius) and radius > 0)
        ):
            raise ValueError(
                f"slide_on_sphere: need a finite centre and "
                f"a radius > 0, got {centre!r}, {radius!r}"
            )
        return self._slide(nodes, "sphere", [*c, float(radius)])

    def slide_on_curve(self, nodes, points, closed: bool = False) -> Net:
        """Let the nodes slide along the polyline through ``points``.

        Parameters
        ----------
        nodes : int or array_like of int
            The sliding nodes.
        points : array_like, shape (k, 3)
            The polyline's points (m), k >= 2.
        closed : bool, default False
            Close the polyline back to its first point.

        Returns
        -------
        Net
            The net itself.

        Raises
        ------
        ValueError
            For a node out of range, points that are not (k, 3) finite numbers with k >= 2, or a
            segment of zero length.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0)
        >>> net.slide_on_curve([0, 1], [[0, 0, 0], [1, 0, 0], [1, 1, 0]])
        <Net: 5 nodes, 4 springs, 2 curve constraints>
        """
        idx = np.atleast_1d(np.asarray(nodes, dtype=np.int64))
        self._check_nodes("slide_on_curve", idx)
        self.group("curves", create=True).add(idx, points, closed)
        return self

    def slide_on_line(self, nodes, point, direction) -> Net:
        """Let the nodes slide along the straight line through ``point`` along ``direction``.

        Parameters
        ----------
        nodes : int or array_like of int
            The sliding nodes.
        point : array_like, shape (3,)
            A point on the line (m).
        direction : array_like, shape (3,)
            The line's direction (any non-zero length).

        Returns
        -------
        Net
            The net itself.

        Raises
        ------
        ValueError
            For a point or direction that is not a 3-vector (or not finite, or a zero direction), or
            a node out of range.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0)
        >>> net.slide_on_line(4, point=[0.5, 0.5, 0], direction=[0, 0, 1]).slide_nodes
        array([4])
        """
        p, d = np.asarray(point, float), np.asarray(direction, float)
        if p.shape != (3,) or d.shape != (3,):
            raise ValueError(
                f"slide_on_line: point and direction are 3-vectors, got {point!r}, {direction!r}"
            )
        return self._slide(nodes, "line", [*p, *d])

    @classmethod
    def from_mesh(
        cls,
        vertices,
        faces,
        springs: str = "edges",
        q=1.0,
        film=None,
        weight=None,
        pressure=None,
        folds=None,
        triangulation: str = "fan",
        lines=None,
        orient: bool = False,
    ) -> Net:
        """Return a net from a polygon mesh, nothing held yet.

        Nothing is held: :mod:`weingarten.io.meshes` has the selections and loads.  The springs join
        the faces' vertices by rule; film, weight, pressure and folds put triangles on the faces
        (:func:`weingarten.topology.triangulate`).

        Parameters
        ----------
        vertices : array_like, shape (n, 3)
            The mesh's vertices (m).
        faces : array_like
            Sequences of 3 or more vertex indices (or an (f, k) array of faces of one size).
        springs : {'edges', 'quad-edges', 'diagonals', 'none'}, default 'edges'
            Which springs: every side of a face, once; the sides of the quads; the quads' diagonals;
            none (:func:`weingarten.topology.spring_edges`).
        q : float, array_like or tuple, default 1.0
            Tension coefficient (N/m): a number, one per spring (in
            :func:`~weingarten.topology.spring_edges` order; with ``lines``, the sorted union), or
            ``("length", q0)``: q0 L / mean L.
        film : float or array_like, optional
            Isotropic stress T (N/m) of film triangles on the faces, one number or one per face.
        weight : float or array_like, optional
            Own weight w (N/m^2) per unit area, downwards, following the geometry, one number or one
            per face (film triangles with T = 0 where ``film`` is not given: own weight on a
            springs-only net).
        pressure : float or array_like, optional
            Pressure p (N/m^2) along each face's normal (its vertex order), one number or one per
            face.
        folds : float or array_like, optional
            Tension S (N) of Appendix D folds on every interior edge of the triangles, one number or
            one per fold.
        triangulation : {'fan', 'centroid'}, default 'fan'
            'fan': quads along the shorter diagonal, n-gons fanned from their first vertex;
            'centroid': faces of 4 or more vertices split about a new node at their centroid (needs
            ``film``).
        lines : array_like, shape (l, 2), optional
            Extra spring edges (OBJ ``l`` records).
        orient : bool, default False
            Orient the faces consistently first (each connected part following its first face).

        Returns
        -------
        Net
            The net (its nodes: the vertices, then any centroid nodes).

        Raises
        ------
        ValueError
            For vertices not of shape (n, 3); a face of fewer than 3 vertices, or referring to a
            vertex the mesh does not have (lines too); vertices on no face or line (nothing would
            hold them: drop them first, :func:`weingarten.topology.drop_unused`);
            ``triangulation='centroid'`` without ``film`` (the centroid nodes would be held by
            nothing); a value per item of the wrong count (:func:`per_item`); an unknown spring
            rule, or an unknown triangulation where triangles are made. With ``orient``: faces that
            cannot be oriented consistently (:func:`weingarten.topology.orient`).

        Examples
        --------
        >>> from weingarten.net import Net
        >>> V = [[0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0], [1, 1, 0], [2, 1, 0]]
        >>> quads = [[0, 1, 4, 3], [1, 2, 5, 4]]
        >>> Net.from_mesh(V, quads)
        <Net: 6 nodes, 7 springs>
        >>> Net.from_mesh(V, quads, springs="none", film=1.0, folds=0.1)
        <Net: 6 nodes, 4 triangles, 3 folds>
        """
        faces = orient_faces(faces) if orient else as_faces(faces)
        return net_from_mesh(
            vertices, faces, springs, q, film, weight, pressure, folds, triangulation, lines
        )

    def regularise_film(self, nodes=None, q: float = 0.0) -> Net:
        """Move these film nodes along their normals only, held in their tangent planes by springs.

        Zero-length springs of tension coefficient q act in the nodes' tangent planes to keep the
        triangles sound (:mod:`weingarten.elements.tangent`); the net's ``film_tangent`` group is
        replaced.

        Parameters
        ----------
        nodes : array_like of int, optional
            The nodes; default: those ``relax(film_tangent="auto")`` picks (touched by film
            triangles and nothing else, free, not sliding:
            :func:`weingarten.elements.tangent.film_only_nodes`).
        q : float, default 0.0
            The tangent springs' tension coefficient (N/m); 0: the films' mean stress.

        Returns
        -------
        Net
            The net itself.

        Raises
        ------
        ValueError
            For a node out of range.

        Examples
        --------
        >>> from weingarten.net import Net
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0.2]]
        >>> T = [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]]
        >>> film = Net(X, triangles=T, triangle_stress=1.0)
        >>> film.fix([0, 1, 2, 3]).regularise_film()
        <Net: 5 nodes, 4 triangles, 1 regularised film nodes>
        >>> film.tangent_nodes
        array([4])
        """
        idx = (
            film_only_nodes(self)
            if nodes is None
            else np.atleast_1d(np.asarray(nodes, dtype=np.int64))
        )
        self._check_nodes("regularise_film", idx)
        self.groups["film_tangent"] = FilmTangent(
            self.n_nodes, tangent_nodes=np.unique(idx), tangent_q=float(q)
        )
        self._sort()
        self.groups["film_tangent"].finalise(self)
        return self

    def copy(self) -> Net:
        """Return a deep copy (nodes, supports, loads and every group).

        Returns
        -------
        Net
            The copy.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0)
        >>> other = net.copy().update(q=[2.0, 2.0, 2.0, 2.0])
        >>> net.q, other.q
        (array([1., 1., 1., 1.]), array([2., 2., 2., 2.]))
        """
        import copy

        return copy.deepcopy(self)

    def enclose_volume(self, triangles=None, target=None) -> Net:
        """Prescribe the volume enclosed by ``triangles``; the pressure is its Lagrange multiplier.

        Parameters
        ----------
        triangles : array_like, shape (t, 3), optional
            The enclosing triangles (default: the net's film triangles, consistently oriented).
        target : float, optional
            The volume (m^3); default: the current volume.

        Returns
        -------
        Net
            The net itself.

        Raises
        ------
        ValueError
            When there are no triangles, or the target is not finite or is zero.

        Examples
        --------
        >>> from weingarten.net import Net
        >>> X = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]
        >>> T = [[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]]  # a tetrahedron, outward normals
        >>> net = Net(X, triangles=T, triangle_stress=1.0).enclose_volume()
        >>> round(float(net.volume_target), 6)  # m^3
        0.166667
        """
        tri = self.triangles if triangles is None else triangles
        self.groups["volume"] = Volume.enclose(self.n_nodes, self.nodes, tri, target)
        self._sort()
        return self

    def _check_nodes(self, what, idx):
        bad = (idx < 0) | (idx >= self.n_nodes)
        if np.any(bad):
            raise ValueError(
                f"{what}: node {int(idx[np.argmax(bad)])} is "
                f"out of range (the net has {self.n_nodes} nodes)"
            )

    @property
    def features(self) -> tuple[str, ...]:
        """The element groups and loads present: the solver compiles code for these only.

        Returns
        -------
        tuple of str
            The features of the groups, plus ``"loads"`` when a nodal load is not zero, in driver
            order.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0)
        >>> net.features
        ('springs',)
        >>> net.loads[4] = [0, 0, -1.0]
        >>> net.features
        ('springs', 'loads')
        """
        present = {f for g in self.groups.values() for f in g.features()}
        if np.any(self.loads != 0):
            present.add("loads")
        return tuple(f for f in FEATURES if f in present)

    def active_groups(self) -> list:
        """Return the groups that need driver code (in driver order).

        Returns
        -------
        list of Group
            The groups with features.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0)
        >>> net.active_groups()
        [<Springs: 4 springs>]
        """
        return [g for g in self.groups.values() if g.features()]

    # ------------------------------------------------------------------ validation
    def validate(self) -> Net:
        """Check the net: raise ValueError naming what is wrong; return the net when sound.

        The groups' defaults that need the rest of the net (fields set after construction) are
        filled in first.  Every connected part of the net must be held in every direction it moves
        in, by fixed coordinates or by constraints (otherwise it is a mechanism).

        Returns
        -------
        Net
            The net itself.

        Raises
        ------
        ValueError
            For a net without nodes, a non-finite coordinate or load, an element out of range or
            unsound (the groups' own checks), or a part of the net that nothing holds (in some
            direction).

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0)
        >>> try:
        ...     net.validate()
        ... except ValueError as exc:
        ...     print(exc)
        nodes [0, 1, 2, 3, 4] form a part of the net that nothing holds it (a mechanism):
        fix at least one of its nodes
        >>> net.fix([0, 1, 2, 3]).validate()
        <Net: 5 nodes, 4 springs>
        """
        n = self.n_nodes
        if n == 0:
            raise ValueError("the net has no nodes")
        bad = ~np.isfinite(self.nodes)
        if bad.any():
            i = int(np.argmax(bad.any(axis=1)))
            raise ValueError(f"node {i} has a non-finite coordinate {self.nodes[i].tolist()}")
        for g in self.groups.values():
            g.check_range(n)
            g.finalise(
                self
            )  # defaults that need the rest of the net (fields set after construction)
        for g in self.groups.values():
            if len(g) or g.features():
                g.validate(self)
        if not np.all(np.isfinite(self.loads)):
            i = int(np.argmax(~np.isfinite(self.loads).all(axis=1)))
            raise ValueError(f"node {i} has a non-finite load {self.loads[i].tolist()}")
        self._check_support()
        return self

    def _check_support(self):
        """Check that every connected part has a support, in each free direction it moves in."""
        from scipy.sparse import coo_matrix
        from scipy.sparse.csgraph import connected_components

        n = self.n_nodes
        edges = [e for e in (g.edges() for g in self.groups.values()) if len(e)]
        if edges:
            e = np.concatenate(edges)
            g = coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(n, n))
            ncomp, label = connected_components(g, directed=False)
        else:
            ncomp, label = n, np.arange(n)
        # A part is held in every direction when its fixed coordinates cover x, y and z (vectorised:
        # a per-part count of fixed coordinates); only the others need the directions their
        # constraints hold.
        held = np.stack(
            [np.bincount(label, weights=self.fixed[:, c], minlength=ncomp) > 0 for c in range(3)],
            axis=1,
        )
        todo = np.flatnonzero(~held.all(axis=1))
        if not len(todo):
            return
        held_dirs: dict = {}
        for g in self.groups.values():
            for i, d in g.held_directions(self):
                held_dirs.setdefault(int(label[i]), []).append(
                    d / max(np.linalg.norm(d), np.finfo(float).tiny)
                )
        eye = np.eye(3)
        for comp in todo:
            dirs = [eye[c] for c in range(3) if held[comp, c]] + held_dirs.get(int(comp), [])
            members = np.flatnonzero(label == comp)
            head = members[:5].tolist()
            more = "" if len(members) <= 5 else f" and {len(members) - 5} more"
            if not dirs:
                raise ValueError(
                    f"nodes {head}{more} form a part of the net that nothing holds it (a "
                    f"mechanism): fix at least one of its nodes"
                )
            M = np.einsum("ki,kj->ij", np.array(dirs), np.array(dirs))
            w_, vec = np.linalg.eigh(M)
            if w_[0] <= 1e-12 * w_[-1]:
                e = vec[:, 0]
                where = (
                    "xyz"[int(np.argmax(np.abs(e)))]
                    if np.abs(e).max() > 0.999
                    else f"direction {np.round(e, 3).tolist()}"
                )
                raise ValueError(
                    f"nodes {head}{more} form a part of the net that nothing holds it in {where} "
                    f"(a mechanism): fix at least one of its nodes in {where}"
                )

    # ------------------------------------------------------------------ JSON
    def to_dict(self) -> dict:
        """Return the net as a JSON object (the module docstring's format).

        Returns
        -------
        dict
            ``format``, ``version``, ``nodes`` and ``fixed``; ``loads`` where there are any; and the
            fields of every group that has elements or features.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0)
        >>> d = net.fix(0).to_dict()
        >>> d["format"], d["version"], d["fixed"], d["springs"][1]
        ('weingarten-net', 1, [0], [1, 4, 1.0])
        """
        d = {"format": FORMAT, "version": VERSION, "nodes": self.nodes.tolist()}
        fixed = []
        for i in np.flatnonzero(self.fixed.any(axis=1)):
            cols = "".join(c for c, f in zip("xyz", self.fixed[i]) if f)
            fixed.append(int(i) if cols == "xyz" else [int(i), cols])
        d["fixed"] = fixed
        nz = np.flatnonzero(np.any(self.loads != 0, axis=1))
        if len(nz):
            d["loads"] = [[int(i), *map(float, self.loads[i])] for i in nz]
        for g in self.groups.values():
            if len(g) or g.features():
                d.update(g.to_json())
        return d

    def to_json(self, path) -> Path:
        """Write the net to a JSON file (:meth:`to_dict`).

        Parameters
        ----------
        path : str or os.PathLike
            The file to write.

        Returns
        -------
        pathlib.Path
            The path written.

        Examples
        --------
        >>> import tempfile
        >>> from pathlib import Path
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0)
        >>> with tempfile.TemporaryDirectory() as tmp:
        ...     path = net.fix([0, 1, 2, 3]).to_json(Path(tmp) / "net.json")
        ...     print(path.name, wg.load_net(path))
        net.json <Net: 5 nodes, 4 springs>
        """
        path = Path(path)
        path.write_text(json.dumps(self.to_dict()))
        return path

    @classmethod
    def from_dict(cls, d: dict) -> Net:
        """Return the net of a JSON object (the module docstring's format).

        Parameters
        ----------
        d : dict
            The object; ``format`` and ``version`` may be left out.

        Returns
        -------
        Net
            The net (not validated: :meth:`validate`).

        Raises
        ------
        ValueError
            For an object that is not a dict, another format, a version that is not a positive
            integer or is newer than this library reads, an unknown key, no ``nodes``, or malformed
            ``fixed``, ``loads`` or group rows.

        Examples
        --------
        >>> from weingarten.net import Net
        >>> net = Net.from_dict({"nodes": [[0, 0, 0], [1, 0, 0]], "fixed": [0, [1, "yz"]],
        ...                      "springs": [[0, 1, 2.0]], "loads": [[1, 1.0, 0, 0]]})
        >>> net, net.fixed[1].tolist(), net.loads[1].tolist()
        (<Net: 2 nodes, 1 springs>, [False, True, True], [1.0, 0.0, 0.0])
        >>> try:
        ...     Net.from_dict({"nodes": [[0, 0, 0]], "spring": []})
        ... except ValueError as exc:
        ...     print(exc)
        unknown key 'spring' (did you mean 'springs'?)
        """
        if not isinstance(d, dict):
            raise ValueError(f"a net is a JSON object, got {type(d).__name__}")
        if d.get("format", FORMAT) != FORMAT:
            raise ValueError(f"format: expected {FORMAT!r}, got {d.get('format')!r}")
        version = d.get("version", VERSION)
        if not isinstance(version, int) or isinstance(version, bool) or version < 1:
            raise ValueError(f"version: expected a positive integer, got {version!r}")
        if version > VERSION:
            raise ValueError(
                f"this net is format version {version}, newer than this library reads ({VERSION}): "
                f"upgrade weingarten"
            )
        check_keys(d, JSON_KEYS)
        if "nodes" not in d:
            raise ValueError("missing key 'nodes'")
        nodes = as_float_array("nodes", d["nodes"], (3,))
        groups = [
            g for g in (cls_.from_json(d, nodes) for cls_ in GROUPS.values()) if g is not None
        ]
        net = cls(nodes=nodes, groups=groups)
        for item in d.get("fixed", []):
            if isinstance(item, (list, tuple)):
                if len(item) != 2 or not isinstance(item[1], str) or set(item[1]) - set("xyz"):
                    raise ValueError(f"fixed: expected i or [i, 'xyz'], got {item!r}")
                net.fix(int(item[0]), item[1])
            else:
                net.fix(int(item))
        for item in d.get("loads", []):
            if not isinstance(item, (list, tuple)) or len(item) != 4:
                raise ValueError(f"loads: expected [i, fx, fy, fz], got {item!r}")
            i = int(item[0])
            net._check_nodes("loads", np.array([i]))
            net.loads[i] += np.asarray(item[1:], dtype=float)
        return net

    def __repr__(self):
        """Return ``<Net: n nodes, ...>`` with the size of each group."""
        parts = ", ".join(f"{len(g)} {g.LABEL}s" for g in self.groups.values())
        return f"<Net: {self.n_nodes} nodes{', ' + parts if parts else ''}>"


def load_net(path) -> Net:
    """Read a net from a JSON file (the format of :mod:`weingarten.net`).

    Parameters
    ----------
    path : str or os.PathLike
        The file.

    Returns
    -------
    Net
        The net (not validated).

    Raises
    ------
    ValueError
        When the file is not JSON, or not a valid net (with the reason).
    OSError
        When the file cannot be read.

    Examples
    --------
    >>> import json, tempfile
    >>> from pathlib import Path
    >>> import weingarten as wg
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     path = Path(tmp) / "net.json"
    ...     _ = path.write_text(json.dumps({"nodes": [[0, 0, 0], [1, 0, 0]], "fixed": [0, 1]}))
    ...     print(wg.load_net(path))
    <Net: 2 nodes>
    """
    try:
        d = json.loads(Path(path).read_text())
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path} is not JSON: {exc.msg} at line {exc.lineno}") from exc
    return Net.from_dict(d)


def per_item(name, value, count, lengths=None):
    """Return one value per item from a scalar, an array of count values, or ``("length", v0)``.

    Parameters
    ----------
    name : str
        The quantity's name, for the error messages.
    value : float, array_like or tuple
        One number for every item, ``count`` numbers, or ``("length", v0)``: v0 times each item's
        length over the mean length.
    count : int
        The number of items.
    lengths : numpy.ndarray, shape (count,), optional
        The items' lengths (m), needed by ``("length", v0)``.

    Returns
    -------
    numpy.ndarray, shape (count,)
        The values (a new array).

    Raises
    ------
    ValueError
        For ``("length", v0)`` without lengths, or an array of another shape than (count,).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.net import per_item
    >>> per_item("q", 2.0, 3)
    array([2., 2., 2.])
    >>> per_item("q", ("length", 1.0), 2, lengths=np.array([1.0, 3.0]))
    array([0.5, 1.5])
    """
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


def net_from_mesh(
    vertices,
    faces,
    springs: str = "edges",
    q=1.0,
    film=None,
    weight=None,
    pressure=None,
    folds=None,
    triangulation: str = "fan",
    lines=None,
):
    """Return the net of :meth:`Net.from_mesh` (see there), from faces already oriented.

    Parameters
    ----------
    vertices : array_like, shape (n, 3)
        The mesh's vertices (m).
    faces : array_like
        Sequences of 3 or more vertex indices (or an (f, k) array of faces of one size).
    springs : {'edges', 'quad-edges', 'diagonals', 'none'}, default 'edges'
        Which springs: every side of a face, once; the sides of the quads; the quads' diagonals;
        none (:func:`weingarten.topology.spring_edges`).
    q : float, array_like or tuple, default 1.0
        Tension coefficient (N/m): a number, one per spring (in
        :func:`~weingarten.topology.spring_edges` order; with ``lines``, the sorted union), or
        ``("length", q0)``: q0 L / mean L.
    film : float or array_like, optional
        Isotropic stress T (N/m) of film triangles on the faces, one number or one per face.
    weight : float or array_like, optional
        Own weight w (N/m^2) per unit area, downwards, following the geometry, one number or one per
        face (film triangles with T = 0 where ``film`` is not given: own weight on a springs-only
        net).
    pressure : float or array_like, optional
        Pressure p (N/m^2) along each face's normal (its vertex order), one number or one per face.
    folds : float or array_like, optional
        Tension S (N) of Appendix D folds on every interior edge of the triangles, one number or one
        per fold.
    triangulation : {'fan', 'centroid'}, default 'fan'
        'fan': quads along the shorter diagonal, n-gons fanned from their first vertex; 'centroid':
        faces of 4 or more vertices split about a new node at their centroid (needs ``film``).
    lines : array_like, shape (l, 2), optional
        Extra spring edges (OBJ ``l`` records).

    Returns
    -------
    Net
        The net (its nodes: the vertices, then any centroid nodes), nothing held.

    Raises
    ------
    ValueError
        For vertices not of shape (n, 3); a face of fewer than 3 vertices, or referring to a vertex
        the mesh does not have (lines too); vertices on no face or line (nothing would hold them:
        drop them first, :func:`weingarten.topology.drop_unused`); ``triangulation='centroid'``
        without ``film`` (the centroid nodes would be held by nothing); a value per item of the
        wrong count (:func:`per_item`); an unknown spring rule, or an unknown triangulation where
        triangles are made.

    Examples
    --------
    >>> from weingarten.net import Net
    >>> V = [[0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0], [1, 1, 0], [2, 1, 0]]
    >>> quads = [[0, 1, 4, 3], [1, 2, 5, 4]]
    >>> from weingarten.net import net_from_mesh
    >>> net = net_from_mesh(V, quads, springs="diagonals", q=("length", 2.0), weight=0.5)
    >>> net, net.q, net.triangle_stress
    (<Net: 6 nodes, 4 springs, 4 triangles>, array([2., 2., 2., 2.]), array([0., 0., 0., 0.]))
    """
    X = np.asarray(vertices, float)
    if X.ndim != 2 or X.shape[1] != 3:
        raise ValueError(f"vertices: expected shape (n, 3), got {X.shape}")
    faces = as_faces(faces)
    for k, f in enumerate(faces):
        if len(f) < 3:
            raise ValueError(f"face {k} has {len(f)} vertices (a face needs 3 or more)")
        if f.min() < 0 or f.max() >= len(X):
            raise ValueError(
                f"face {k} refers to vertex {int(f.max() if f.max() >= len(X) else f.min())} but "
                f"the mesh has {len(X)} vertices"
            )
    if lines is not None and len(lines):
        lines = as_index_array("lines", lines, 2)
        out = (lines < 0) | (lines >= len(X))
        if out.any():
            k = int(np.argmax(out.any(axis=1)))
            raise ValueError(
                f"line {k} refers to vertex {int(lines[k][out[k]][0])} "
                f"but the mesh has {len(X)} vertices"
            )
    used = np.zeros(len(X), bool)
    for f in faces:
        used[f] = True
    if lines is not None and len(lines):
        used[lines.ravel()] = True
    if not used.all():
        bad = np.flatnonzero(~used)
        raise ValueError(
            f"vertices {bad[:5].tolist()}{f' and {len(bad) - 5} more' if len(bad) > 5 else ''} are "
            f"on no face or line (nothing would hold them); drop them first: "
            f"weingarten.io.meshes.drop_unused"
        )
    E = spring_edges(faces, springs)
    if lines is not None and len(lines):
        E = np.unique(
            np.sort(np.concatenate([E.reshape(-1, 2), np.asarray(lines, np.int64)]), axis=1), axis=0
        )
    kw = {}
    if len(E):
        L = np.linalg.norm(X[E[:, 1]] - X[E[:, 0]], axis=1)
        kw.update(springs=E, q=per_item("q", q, len(E), L))
    need_tri = film is not None or weight is not None or pressure is not None or folds is not None
    if need_tri and triangulation == "centroid" and film is None:
        raise ValueError(
            "triangulation='centroid' needs film: its new centroid nodes are held by the film's "
            "triangles alone (with weight or pressure only, nothing would hold them); use 'fan' or "
            "give film=T"
        )
    if need_tri:
        X, tri, owner = triangulate(X, faces, triangulation)
        per_face = lambda name, v: per_item(name, v, len(faces))[owner]  # noqa: E731
        kw.update(
            triangles=tri, triangle_stress=per_face("film", film if film is not None else 0.0)
        )
        if weight is not None:
            kw["triangle_weight"] = per_face("weight", weight)
        if pressure is not None:
            kw["triangle_pressure"] = per_face("pressure", pressure)
    net = Net(nodes=X, **kw)
    if folds is not None:
        fo = folds_from_triangles(net.triangles)
        net.update(folds=fo, fold_S=per_item("folds", folds, len(fo)))
    return net
