"""Nodes sliding on curves: polylines (m) given by their vertices, open or closed.

A node on a curve moves along it freely (a frictionless bead), its reaction normal to the curve.

At every step the node's force is reduced to its component along the tangent t of the curve's
segment nearest to the node (the reaction is the rest), and after the position update the node is
put back on the curve at its nearest point (every segment of its curve searched: the bead passes
polyline vertices).  For Newton the constraint rows are the two normals of that segment,
N (x - p) = 0 (a polyline is piecewise straight: no Hessian).
``Net.slide_on_curve(nodes, points, closed=False)`` adds them; a node may be on one curve only, and
not also on a plane, line or sphere (:mod:`weingarten.elements.slides`).

The kernels take the curves flat: ``cp`` the vertices of every curve, one after the other (3p,),
``co`` (c + 1,) the offsets of each curve's first vertex, ``cn`` (k,) the nodes, ``cc`` (k,) the
curve of each node and ``cr`` (k,) their reactions (N).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sps

from weingarten._numba import jit
from weingarten.elements._common import line_normals
from weingarten.elements.base import (
    ReactionGroup,
    Snippets,
    check_keys,
    first_bad,
    point_rows_gradient,
)


@jit
def _nearest(x, i3, c, cp, co):
    """Return the point of curve c nearest x_i.

    As (segment start s, parameter u in [0, 1], squared distance).
    """
    best, bs, bu = np.inf, co[c], 0.0
    for s in range(co[c], co[c + 1] - 1):
        a3, b3 = 3 * s, 3 * (s + 1)
        dx, dy, dz = cp[b3] - cp[a3], cp[b3 + 1] - cp[a3 + 1], cp[b3 + 2] - cp[a3 + 2]
        px, py, pz = x[i3] - cp[a3], x[i3 + 1] - cp[a3 + 1], x[i3 + 2] - cp[a3 + 2]
        dd = dx * dx + dy * dy + dz * dz
        u = (px * dx + py * dy + pz * dz) / dd if dd > 0.0 else 0.0
        u = min(max(u, 0.0), 1.0)
        ex, ey, ez = px - u * dx, py - u * dy, pz - u * dz
        d2 = ex * ex + ey * ey + ez * ez
        if d2 < best:
            best, bs, bu = d2, s, u
    return bs, bu, best


@jit
def _tangent(cp, s):
    a3, b3 = 3 * s, 3 * (s + 1)
    dx, dy, dz = cp[b3] - cp[a3], cp[b3 + 1] - cp[a3 + 1], cp[b3 + 2] - cp[a3 + 2]
    n = np.sqrt(dx * dx + dy * dy + dz * dz)
    return dx / n, dy / n, dz / n


@jit
def _segment_for(x, i3, c, cp, co, fx, fy, fz):
    """Return (segment, hold): the segment the bead at x_i moves along under the force f.

    It is the nearest segment, except at a vertex of the polyline, where it is the segment the force
    points into (hold = True when it points out of both: the bead rests at the corner, the whole
    force a reaction).
    """
    s, u, d2 = _nearest(x, i3, c, cp, co)
    first, last = co[c], co[c + 1] - 2  # the curve's first and last segment
    closed = True
    for k in range(3):
        if cp[3 * first + k] != cp[3 * (last + 1) + k]:
            closed = False
    a, b = -1, -1  # the segments meeting at the vertex, a before b
    if u >= 1.0:
        a, b = s, (s + 1 if s < last else (first if closed else -1))
    elif u <= 0.0:
        a, b = (s - 1 if s > first else (last if closed else -1)), s
    if a < 0 and b < 0:
        return s, False
    if b >= 0:
        tx, ty, tz = _tangent(cp, b)
        if fx * tx + fy * ty + fz * tz > 0.0:
            return b, False
    if a >= 0:
        tx, ty, tz = _tangent(cp, a)
        if fx * tx + fy * ty + fz * tz < 0.0:
            return a, False
    return s, True


@jit
def curve_project_forces(x, cn, cc, cp, co, cr, f):
    """Keep the tangential part (f . t) t of each curve node's force.

    t is the direction of the segment the node moves along (the nearest one; at a vertex the one the
    force points into, none when it points out of both).

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    cn : numpy.ndarray of int64, shape (k,)
        The curve nodes.
    cc : numpy.ndarray of int64, shape (k,)
        The curve of each node.
    cp : numpy.ndarray, shape (3p,)
        The curves' vertices, flat (m).
    co : numpy.ndarray of int64, shape (c + 1,)
        The offset of each curve's first vertex in cp (in vertices), and the total.
    cr : numpy.ndarray, shape (k,)
        The reactions (N), written in place: the size of the removed (normal) part.
    f : numpy.ndarray, shape (3n,)
        Flat nodal forces (N), projected in place.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.curves import Curves
    >>> g = Curves(1).add(0, [[0, 0, 0], [1, 0, 0], [1, 1, 0]])
    >>> p = g.pack()
    >>> from weingarten.elements.curves import curve_project_forces
    >>> a = (p["cn"], p["cc"], p["cp"], p["co"], p["cr"])
    >>> x, f = np.array([0.5, 0.2, 0.0]), np.array([1.0, 2.0, 3.0])
    >>> curve_project_forces(x, *a, f)
    >>> f.tolist(), np.round(p["cr"], 6).tolist()
    ([1.0, 0.0, 0.0], [3.605551])
    >>> x, f = np.array([1.0, 0.0, 0.0]), np.array([1.0, -1.0, 0.0])
    >>> curve_project_forces(x, *a, f)
    >>> f.tolist()
    [0.0, 0.0, 0.0]
    """
    for e in range(cn.shape[0]):
        i3 = 3 * cn[e]
        s, hold = _segment_for(x, i3, cc[e], cp, co, f[i3], f[i3 + 1], f[i3 + 2])
        tx, ty, tz = _tangent(cp, s)
        ft = 0.0 if hold else f[i3] * tx + f[i3 + 1] * ty + f[i3 + 2] * tz
        rx, ry, rz = f[i3] - ft * tx, f[i3 + 1] - ft * ty, f[i3 + 2] - ft * tz
        cr[e] = np.sqrt(rx * rx + ry * ry + rz * rz)
        f[i3], f[i3 + 1], f[i3 + 2] = ft * tx, ft * ty, ft * tz


@jit
def curve_correct(x, v, cn, cc, cp, co):
    """Move each curve node to its nearest point on the curve; keep its velocity's tangential part.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m), corrected in place.
    v : numpy.ndarray, shape (3n,)
        Flat nodal velocities (m/s), projected in place.
    cn : numpy.ndarray of int64, shape (k,)
        The curve nodes.
    cc : numpy.ndarray of int64, shape (k,)
        The curve of each node.
    cp : numpy.ndarray, shape (3p,)
        The curves' vertices, flat (m).
    co : numpy.ndarray of int64, shape (c + 1,)
        The offset of each curve's first vertex in cp (in vertices), and the total.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.curves import Curves
    >>> g = Curves(1).add(0, [[0, 0, 0], [1, 0, 0], [1, 1, 0]])
    >>> p = g.pack()
    >>> from weingarten.elements.curves import curve_correct
    >>> x, v = np.array([0.5, 0.2, 0.1]), np.array([1.0, 1.0, 1.0])
    >>> curve_correct(x, v, p["cn"], p["cc"], p["cp"], p["co"])
    >>> x.tolist(), v.tolist()
    ([0.5, 0.0, 0.0], [1.0, 0.0, 0.0])
    """
    for e in range(cn.shape[0]):
        i3 = 3 * cn[e]
        s, u, d2 = _nearest(x, i3, cc[e], cp, co)
        a3, b3 = 3 * s, 3 * (s + 1)
        for k in range(3):
            x[i3 + k] = cp[a3 + k] + u * (cp[b3 + k] - cp[a3 + k])
        tx, ty, tz = _tangent(cp, s)
        vt = v[i3] * tx + v[i3 + 1] * ty + v[i3 + 2] * tz
        v[i3], v[i3 + 1], v[i3 + 2] = vt * tx, vt * ty, vt * tz


def nearest_ref(xi, P):
    """Return the segment, parameter and point of the polyline P nearest xi, by every segment.

    The numpy reference of the kernels' search.

    Parameters
    ----------
    xi : numpy.ndarray, shape (3,)
        The point (m).
    P : numpy.ndarray, shape (k, 3)
        The polyline's vertices (m).

    Returns
    -------
    s : int
        The nearest segment (from vertex s to s + 1).
    u : float
        The parameter of the nearest point along it, in [0, 1].
    point : numpy.ndarray, shape (3,)
        The nearest point (m).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.curves import nearest_ref
    >>> P = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0]])
    >>> s, u, q = nearest_ref(np.array([1.5, 0.25, 0.0]), P)
    >>> s, u, q.tolist()
    (1, 0.25, [1.0, 0.25, 0.0])
    """
    A, B = P[:-1], P[1:]
    d = B - A
    dd = np.einsum("ij,ij->i", d, d)
    u = np.clip(np.einsum("ij,ij->i", xi - A, d) / np.where(dd > 0, dd, 1.0), 0.0, 1.0)
    Q = A + u[:, None] * d
    s = int(np.argmin(np.linalg.norm(Q - xi, axis=1)))
    return s, float(u[s]), Q[s]


def _segment_for_ref(xi, fi, P):
    s, u, _ = nearest_ref(xi, P)
    last = len(P) - 2
    closed = bool(np.all(P[0] == P[-1]))
    tan = lambda k: (P[k + 1] - P[k]) / np.linalg.norm(P[k + 1] - P[k])  # noqa: E731
    if 0.0 < u < 1.0:
        return s, False
    a, b = (
        (s, s + 1 if s < last else (0 if closed else -1))
        if u >= 1.0
        else (s - 1 if s > 0 else (last if closed else -1), s)
    )
    if b >= 0 and fi @ tan(b) > 0:
        return b, False
    if a >= 0 and fi @ tan(a) < 0:
        return a, False
    return s, True


def curve_project_ref(X, f, nodes, curves):
    """Return f with each curve node's force reduced to its tangential part.

    The numpy reference of :func:`curve_project_forces`: along the nearest segment (at a vertex: the
    segment the force points into; none when it points out of both).

    Parameters
    ----------
    X : numpy.ndarray, shape (n, 3)
        Nodal positions (m).
    f : array_like, shape (n, 3)
        Nodal forces (N).
    nodes : sequence of int
        The curve nodes.
    curves : sequence of numpy.ndarray, shape (k, 3)
        The polyline of each node (m).

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        The projected forces (N), a new array.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.curves import curve_project_ref
    >>> P = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0]])
    >>> X = np.array([[1.0, 0.0, 0.0]])
    >>> curve_project_ref(X, [[-1.0, -1.0, 0.0]], [0], [P]).tolist()
    [[-1.0, 0.0, 0.0]]
    """
    f = np.array(f, float)
    for i, P in zip(nodes, curves):
        s, hold = _segment_for_ref(X[i], f[i], P)
        t = (P[s + 1] - P[s]) / np.linalg.norm(P[s + 1] - P[s])
        f[i] = 0.0 if hold else (f[i] @ t) * t
    return f


def curve_correct_ref(X, v, nodes, curves):
    """Return the curve nodes at their nearest points and their velocities tangential.

    The numpy reference of :func:`curve_correct`.

    Parameters
    ----------
    X : array_like, shape (n, 3)
        Nodal positions (m).
    v : array_like, shape (n, 3)
        Nodal velocities (m/s).
    nodes : sequence of int
        The curve nodes.
    curves : sequence of numpy.ndarray, shape (k, 3)
        The polyline of each node (m).

    Returns
    -------
    X : numpy.ndarray, shape (n, 3)
        The corrected positions (m), a new array.
    v : numpy.ndarray, shape (n, 3)
        The projected velocities (m/s), a new array.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.curves import curve_correct_ref
    >>> P = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0]])
    >>> X, v = curve_correct_ref([[1.5, 0.25, 0.0]], [[1.0, 1.0, 0.0]], [0], [P])
    >>> X.tolist(), v.tolist()
    ([[1.0, 0.25, 0.0]], [[0.0, 1.0, 0.0]])
    """
    X, v = np.array(X, float), np.array(v, float)
    for i, P in zip(nodes, curves):
        s, _, Q = nearest_ref(X[i], P)
        t = (P[s + 1] - P[s]) / np.linalg.norm(P[s + 1] - P[s])
        X[i] = Q
        v[i] = (v[i] @ t) * t
    return X, v


def _normals(t):
    """Return two unit normals of the unit direction t.

    Those of a straight line (:func:`~weingarten.elements._common.line_normals`).
    """
    return np.array(line_normals.py_func(*t)).reshape(2, 3)


class Curves(ReactionGroup):
    """Nodes sliding on polylines: a reaction group.

    Usually built by ``Net.slide_on_curve`` (through :meth:`add`); constructed as
    ``Curves(n_nodes, curve_nodes=..., curve_id=..., curve_points=...)``
    (:class:`~weingarten.elements.base.Group`).

    Attributes
    ----------
    curve_nodes : numpy.ndarray of int64, shape (k,)
        The nodes on curves.
    curve_id : numpy.ndarray of int64, shape (k,)
        The curve each node slides on (an index into curve_points).
    curve_points : tuple of numpy.ndarray
        One (m, 3) polyline (m) per curve, m >= 2; closed ones repeat the first vertex.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.curves import Curves
    >>> g = Curves(2).add([0, 1], [[0, 0, 0], [1, 0, 0], [1, 1, 0]])
    >>> g, g.curve_id.tolist()
    (<Curves: 2 curve constraints>, [0, 0])
    """

    NAME = "curves"
    LABEL = "curve constraint"
    INDEX = ("curve_nodes", 0)
    VALUES = {
        "curve_id": (0, 0, np.int64, "the curve each node slides on (an index into curve_points)")
    }
    PARAMS = {
        "curve_points": ()
    }  # one (k, 3) polyline (m) per curve, k >= 2; closed ones repeat the first
    FEATURES = ("curve",)
    ARGS = ("cn", "cc", "cp", "co", "cr")
    JSON_KEYS = ("curves",)

    def _params(self, params):
        if "curve_points" in params:
            self.curve_points = tuple(
                np.ascontiguousarray(np.asarray(P, float).reshape(-1, 3))
                for P in params["curve_points"]
            )

    def add(self, nodes, points, closed=False):
        """Put nodes on a new curve through the given points.

        Parameters
        ----------
        nodes : int or array_like of int
            The nodes.
        points : array_like, shape (m, 3)
            The polyline's vertices (m), m >= 2.
        closed : bool, default False
            Close the polyline (back to the first vertex).

        Returns
        -------
        Curves
            The group itself.

        Raises
        ------
        ValueError
            When the points are not (m, 3) finite numbers with m >= 2, or a segment has zero length.

        Examples
        --------
        >>> from weingarten.elements.curves import Curves
        >>> g = Curves(1).add(0, [[0, 0, 0], [1, 0, 0], [0, 1, 0]], closed=True)
        >>> len(g.curve_points[0])
        4
        >>> Curves(1).add(0, [[0, 0, 0], [0, 0, 0]])
        Traceback (most recent call last):
        ...
        ValueError: slide_on_curve: segment 0 of the curve has zero length
        """
        try:
            P = np.asarray(points, float)
        except (TypeError, ValueError):
            raise ValueError(
                f"slide_on_curve: points are (k, 3) numbers, got {points!r:.60}"
            ) from None
        if P.ndim != 2 or P.shape[1] != 3 or len(P) < 2 or not np.all(np.isfinite(P)):
            raise ValueError(
                f"slide_on_curve: points are (k, 3) finite with k >= 2, got shape {P.shape}"
            )
        if closed:
            P = np.concatenate([P, P[:1]])
        seg = np.linalg.norm(np.diff(P, axis=0), axis=1)
        if np.any(seg == 0):
            raise ValueError(
                f"slide_on_curve: segment {int(np.argmax(seg == 0))} of the curve has zero length"
            )
        idx = np.atleast_1d(np.asarray(nodes, np.int64))
        cid = len(self.curve_points)
        old = self.curve_id.copy()  # (set() re-broadcasts curve_id to the new length)
        self.curve_points = self.curve_points + (P,)
        self.set("curve_nodes", np.concatenate([self.curve_nodes, idx]))
        self.set("curve_id", np.concatenate([old, np.full(len(idx), cid)]))
        return self

    def _flat(self):
        pts = self.curve_points
        co = np.cumsum([0] + [len(P) for P in pts]).astype(np.int64)
        cp = np.ascontiguousarray(np.concatenate(pts).reshape(-1)) if pts else np.zeros(0)
        return cp, co

    def gaps(self, X):
        """Return the distance of each curve node from its curve.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        numpy.ndarray, shape (k,)
            The distances (m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.curves import Curves
        >>> g = Curves(1).add(0, [[0, 0, 0], [1, 0, 0]])
        >>> g.gaps(np.array([[0.5, 0.0, 2.0]])).tolist()
        [2.0]
        """
        return np.array(
            [
                np.linalg.norm(X[i] - nearest_ref(X[i], self.curve_points[c])[2])
                for i, c in zip(self.curve_nodes, self.curve_id)
            ]
        )

    def validate(self, net):
        """Check the curve nodes: one valid curve each, free, not sliding otherwise, on it.

        Parameters
        ----------
        net : weingarten.net.Net
            The net (its nodes, supports and slides).

        Raises
        ------
        ValueError
            For a node on two curves, a curve index out of range, a node both fixed and sliding, a
            node also sliding on a plane, line or sphere, or a node off its curve by more than 1e-9
            of the net's size.

        Examples
        --------
        >>> import weingarten as wg
        >>> net = wg.Net([[0, 0, 1], [1, 0, 0]]).slide_on_curve(0, [[0, 0, 0], [1, 0, 0]])
        >>> net.group("curves").validate(net)
        Traceback (most recent call last):
        ...
        ValueError: node 0 is 1 m off the curve it slides on (curve constraint 0); ...
        """
        if len(np.unique(self.curve_nodes)) != len(self.curve_nodes):
            u, c = np.unique(self.curve_nodes, return_counts=True)
            raise ValueError(
                f"node {int(u[np.argmax(c > 1)])} is on two curves (a node slides on one curve)"
            )
        bad = (self.curve_id < 0) | (self.curve_id >= len(self.curve_points))
        if bad.any():
            raise ValueError(
                f"curve constraint {first_bad(bad)} names curve "
                f"{int(self.curve_id[first_bad(bad)])}, but there are {len(self.curve_points)} "
                f"curves"
            )
        both = net.fixed[self.curve_nodes].any(axis=1)
        if both.any():
            raise ValueError(
                f"node {int(self.curve_nodes[first_bad(both)])} "
                f"is both fixed and sliding on a curve"
            )
        sl = net.group("slides")
        if sl is not None and len(sl):
            common = np.intersect1d(sl.slide_nodes, self.curve_nodes)
            if len(common):
                raise ValueError(
                    f"node {int(common[0])} slides on a curve "
                    f"and on a plane, line or sphere: one of them"
                )
        size = max(float(np.ptp(net.nodes, axis=0).max()), 1.0)
        gap = self.gaps(net.nodes)
        off = gap > 1e-9 * size
        if off.any():
            e = first_bad(off)
            raise ValueError(
                f"node {int(self.curve_nodes[e])} is {gap[e]:.3g} m off the curve it slides on "
                f"(curve constraint {e}); place it on the curve"
            )

    def held_directions(self, net):
        """Return the two normals of each node's nearest segment, the directions it is held in.

        Parameters
        ----------
        net : weingarten.net.Net
            The net (its nodes).

        Returns
        -------
        list of tuple of (int, numpy.ndarray)
            ``(node, normal (3,))`` pairs, two per node.

        Examples
        --------
        >>> import weingarten as wg
        >>> net = wg.Net([[0, 0, 0], [1, 0, 0]]).slide_on_curve(0, [[0, 0, -1], [0, 0, 1]])
        >>> [(i, d.tolist()) for i, d in net.group("curves").held_directions(net)]
        [(0, [0.0, 1.0, 0.0]), (0, [-1.0, 0.0, 0.0])]
        """
        out = []
        for i, c in zip(self.curve_nodes, self.curve_id):
            P = self.curve_points[c]
            s, _, _ = nearest_ref(net.nodes[i], P)
            t = (P[s + 1] - P[s]) / np.linalg.norm(P[s + 1] - P[s])
            out += [(int(i), n) for n in _normals(t)]
        return out

    def to_json(self):
        """Return the curves as the JSON key ``curves``: their points and nodes.

        Returns
        -------
        dict
            ``{"curves": [{"points": [[x, y, z], ...], "nodes": [i, ...]}, ...]}``.

        Examples
        --------
        >>> from weingarten.elements.curves import Curves
        >>> Curves(1).add(0, [[0, 0, 0], [1, 0, 0]]).to_json()
        {'curves': [{'points': [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], 'nodes': [0]}]}
        """
        return {
            "curves": [
                {"points": P.tolist(), "nodes": self.curve_nodes[self.curve_id == k].tolist()}
                for k, P in enumerate(self.curve_points)
            ]
        }

    @classmethod
    def from_json(cls, d, nodes):
        """Return the curves of a net's JSON object, or None without any.

        Parameters
        ----------
        d : dict
            The net's JSON object (``curves``: a list of ``{"points": ..., "nodes": ...}``).
        nodes : numpy.ndarray, shape (n, 3)
            The net's nodal positions (m) (their number is used).

        Returns
        -------
        Curves or None
            The group, or None when ``curves`` is absent or empty.

        Raises
        ------
        ValueError
            For an entry that is not a dict of ``points`` and ``nodes``, or whose points are not a
            polyline (:meth:`add`).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.curves import Curves
        >>> d = {"curves": [{"points": [[0, 0, 0], [1, 0, 0]], "nodes": [1]}]}
        >>> Curves.from_json(d, np.zeros((2, 3))).curve_nodes.tolist()
        [1]
        """
        items = d.get("curves", [])
        if not len(items):
            return None
        g = cls(len(nodes))
        for k, item in enumerate(items):
            if not isinstance(item, dict) or "points" not in item or "nodes" not in item:
                raise ValueError(
                    f"curves {k}: expected {{'points': [[x, y, z], ...], 'nodes': [i, ...]}}"
                )
            check_keys(item, ("points", "nodes"), f"curves {k}: ")
            g.add(item["nodes"], item["points"])
        return g

    def pack(self):
        """Return the driver's arrays: ``cn``, ``cc``, ``cp``, ``co`` and ``cr`` (zeros).

        Returns
        -------
        dict of str to numpy.ndarray
            The arrays of ``ARGS`` (the kernels' arguments, module docstring).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.curves import Curves
        >>> g = Curves(1).add(0, [[0, 0, 0], [1, 0, 0], [1, 1, 0]])
        >>> p = g.pack()
        >>> p["co"].tolist(), p["cp"].shape
        ([0, 3], (9,))
        """
        cp, co = self._flat()
        return {
            "cn": self.curve_nodes,
            "cc": self.curve_id,
            "cp": cp,
            "co": co,
            "cr": np.zeros(len(self)),
        }

    @classmethod
    def snippets(cls, features):
        """Return the driver lines: the projection of each step and the correction after it.

        Parameters
        ----------
        features : tuple of str
            The net's features (the curves have one code path).

        Returns
        -------
        weingarten.elements.base.Snippets
            Calls of :func:`curve_project_forces` and :func:`curve_correct`.

        Examples
        --------
        >>> from weingarten.elements.curves import Curves
        >>> Curves.snippets(("curve",)).correct
        ['        curve_correct(x, v, cn, cc, cp, co)']
        """
        return Snippets(
            imports=["from weingarten.elements.curves import curve_project_forces, curve_correct"],
            project=["        curve_project_forces(x, cn, cc, cp, co, cr, f)"],
            correct=["        curve_correct(x, v, cn, cc, cp, co)"],
        )

    def project_final(self, x, f, packed, im):
        """Remove the reactions from the forces at the returned state.

        The reactions are written into ``cr`` (:func:`curve_project_forces`).

        Parameters
        ----------
        x : numpy.ndarray, shape (3n,)
            Flat nodal positions (m).
        f : numpy.ndarray, shape (3n,)
            Flat total nodal forces (N), projected in place.
        packed : dict of str to numpy.ndarray
            The driver's arrays (``cr`` is written).
        im : numpy.ndarray, shape (3n,)
            Inverse masses per coordinate (not used).

        Returns
        -------
        dict
            {}.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.curves import Curves
        >>> g = Curves(1).add(0, [[0, 0, 0], [1, 0, 0], [1, 1, 0]])
        >>> p = g.pack()
        >>> f = np.array([1.0, 2.0, 3.0])
        >>> g.project_final(np.array([0.5, 0.0, 0.0]), f, p, np.ones(3)), f.tolist()
        ({}, [1.0, 0.0, 0.0])
        """
        curve_project_forces(
            x, packed["cn"], packed["cc"], packed["cp"], packed["co"], packed["cr"], f
        )
        return {}

    # -------------------------------------------------------------- Newton

    def _rows(self, X):
        vals, grads, nodes = [], [], []
        for i, c in zip(self.curve_nodes, self.curve_id):
            P = self.curve_points[c]
            s, _, _ = nearest_ref(X[i], P)
            t = (P[s + 1] - P[s]) / np.linalg.norm(P[s + 1] - P[s])
            N = _normals(t)
            vals.append(N @ (X[i] - P[s]))
            grads.append(N)
            nodes += [int(i)] * 2
        if not vals:
            return np.zeros(0), np.zeros((0, 3)), np.zeros(0, np.int64)
        return np.concatenate(vals), np.concatenate(grads), np.array(nodes, np.int64)

    def constraint_values(self, X):
        """Return the rows N (x - p_s): two per node, the normals of its nearest segment.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        numpy.ndarray, shape (2k,)
            The rows' values (m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.curves import Curves
        >>> g = Curves(1).add(0, [[0, 0, 0], [0, 0, 2]])
        >>> X = np.array([[0.5, 0.0, 1.0]])
        >>> (g.constraint_values(X) + 0.0).tolist()
        [0.0, -0.5]
        """
        return self._rows(X)[0]

    def constraint_gradient(self, X):
        """Return dc/dx of the rows: the segments' normals at their nodes.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (2k, 3n)
            Two rows per node.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.curves import Curves
        >>> g = Curves(1).add(0, [[0, 0, 0], [0, 0, 2]])
        >>> X = np.array([[0.5, 0.0, 1.0]])
        >>> g.constraint_gradient(X).toarray().tolist()
        [[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]]
        """
        _, G, nodes = self._rows(X)
        return point_rows_gradient(G, nodes, self.n_nodes)

    def constraint_hessian(self, X, mu):
        """Return zero: a polyline is straight between its vertices.

        Its rows' normals do not turn with x.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        mu : numpy.ndarray, shape (2k,)
            The multipliers (not used).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 3n)
            Zero.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.curves import Curves
        >>> g = Curves(1).add(0, [[0, 0, 0], [0, 0, 2]])
        >>> X = np.array([[0.5, 0.0, 1.0]])
        >>> g.constraint_hessian(X, np.ones(2)).nnz
        0
        """
        return sps.csr_matrix((3 * self.n_nodes, 3 * self.n_nodes))

    def constraint_error(self, X):
        """Return the largest distance of a node from its curve, relative to the net's extent.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        float
            The largest gap over the largest extent of X (dimensionless); 0.0 without curve nodes.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.curves import Curves
        >>> g = Curves(1).add(0, [[0, 0, 0], [0, 0, 2]])
        >>> X = np.array([[0.5, 0.0, 1.0]])
        >>> g = Curves(2).add(0, [[0, 0, 0], [0, 0, 2]])
        >>> round(g.constraint_error(np.array([[0.5, 0.0, 1.0], [0.0, 0.0, 2.0]])), 6)
        0.5
        """
        size = max(float(np.ptp(X, axis=0).max()), np.finfo(float).tiny)
        return float(self.gaps(X).max()) / size if len(self) else 0.0
