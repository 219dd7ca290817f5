"""Nodes sliding on curves: polylines (m) given by their vertices, open or closed; a node on a curve moves along it
freely (a frictionless bead), its reaction normal to the curve.

At every step the node's force is reduced to its component along the tangent t of the curve's segment nearest to
the node (the reaction is the rest), and after the position update the node is put back on the curve at its
nearest point (every segment of its curve searched: the bead passes polyline vertices).  For Newton the constraint
rows are the two normals of that segment, N (x - p) = 0 (a polyline is piecewise straight: no Hessian).
``Net.slide_on_curve(nodes, points, closed=False)`` adds them; a node may be on one curve only, and not also on a
plane, line or sphere (:mod:`weingarten.elements.slides`).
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
    """(segment start index s, parameter u in [0, 1], squared distance) of the point of curve c nearest x_i."""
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
    """(segment, hold) the bead at x_i moves along under the force f: its nearest segment, except at a vertex of the
    polyline, where it is the segment the force points into (hold = True when it points out of both: the bead
    rests at the corner, the whole force a reaction)."""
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
    """Keep the tangential part (f . t) t of each curve node's force (t: the direction of the segment it moves
    along, _segment_for); cr[e] receives the size of the removed (normal) part, the reaction."""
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
    """Move each curve node to its nearest point on the curve and keep only the tangential part of its velocity."""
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
    """numpy reference: (segment s, parameter u, point) of the polyline P ((k, 3)) nearest xi, by every segment."""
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
    """numpy reference of curve_project_forces: f with each curve node's force reduced to its tangential part along
    its nearest segment (at a vertex: the segment the force points into; none when it points out of both)."""
    f = np.array(f, float)
    for i, P in zip(nodes, curves):
        s, hold = _segment_for_ref(X[i], f[i], P)
        t = (P[s + 1] - P[s]) / np.linalg.norm(P[s + 1] - P[s])
        f[i] = 0.0 if hold else (f[i] @ t) * t
    return f


def curve_correct_ref(X, v, nodes, curves):
    """numpy reference of curve_correct: (X, v) with each curve node at its nearest point, its velocity tangential."""
    X, v = np.array(X, float), np.array(v, float)
    for i, P in zip(nodes, curves):
        s, _, Q = nearest_ref(X[i], P)
        t = (P[s + 1] - P[s]) / np.linalg.norm(P[s + 1] - P[s])
        X[i] = Q
        v[i] = (v[i] @ t) * t
    return X, v


def _normals(t):
    """Two unit normals of the unit direction t: those of a straight line (:func:`~weingarten.elements._common.line_normals`)."""
    return np.array(line_normals.py_func(*t)).reshape(2, 3)


class Curves(ReactionGroup):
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
        return np.array(
            [
                np.linalg.norm(X[i] - nearest_ref(X[i], self.curve_points[c])[2])
                for i, c in zip(self.curve_nodes, self.curve_id)
            ]
        )

    def validate(self, net):
        if len(np.unique(self.curve_nodes)) != len(self.curve_nodes):
            u, c = np.unique(self.curve_nodes, return_counts=True)
            raise ValueError(
                f"node {int(u[np.argmax(c > 1)])} is on two curves (a node slides on one curve)"
            )
        bad = (self.curve_id < 0) | (self.curve_id >= len(self.curve_points))
        if bad.any():
            raise ValueError(
                f"curve constraint {first_bad(bad)} names curve {int(self.curve_id[first_bad(bad)])}, but "
                f"there are {len(self.curve_points)} curves"
            )
        both = net.fixed[self.curve_nodes].any(axis=1)
        if both.any():
            raise ValueError(
                f"node {int(self.curve_nodes[first_bad(both)])} is both fixed and sliding on a curve"
            )
        sl = net.group("slides")
        if sl is not None and len(sl):
            common = np.intersect1d(sl.slide_nodes, self.curve_nodes)
            if len(common):
                raise ValueError(
                    f"node {int(common[0])} slides on a curve and on a plane, line or sphere: one of them"
                )
        size = max(float(np.ptp(net.nodes, axis=0).max()), 1.0)
        gap = self.gaps(net.nodes)
        off = gap > 1e-9 * size
        if off.any():
            e = first_bad(off)
            raise ValueError(
                f"node {int(self.curve_nodes[e])} is {gap[e]:.3g} m off the curve it slides on (curve "
                f"constraint {e}); place it on the curve"
            )

    def held_directions(self, net):
        out = []
        for i, c in zip(self.curve_nodes, self.curve_id):
            P = self.curve_points[c]
            s, _, _ = nearest_ref(net.nodes[i], P)
            t = (P[s + 1] - P[s]) / np.linalg.norm(P[s + 1] - P[s])
            out += [(int(i), n) for n in _normals(t)]
        return out

    def to_json(self):
        return {
            "curves": [
                {"points": P.tolist(), "nodes": self.curve_nodes[self.curve_id == k].tolist()}
                for k, P in enumerate(self.curve_points)
            ]
        }

    @classmethod
    def from_json(cls, d, nodes):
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
        return Snippets(
            imports=["from weingarten.elements.curves import curve_project_forces, curve_correct"],
            project=["        curve_project_forces(x, cn, cc, cp, co, cr, f)"],
            correct=["        curve_correct(x, v, cn, cc, cp, co)"],
        )

    def project_final(self, x, f, packed, im):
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
        return self._rows(X)[0]

    def constraint_gradient(self, X):
        _, G, nodes = self._rows(X)
        return point_rows_gradient(G, nodes, self.n_nodes)

    def constraint_hessian(self, X, mu):
        """Zero: a polyline is straight between its vertices (its rows' normals do not turn with x)."""
        return sps.csr_matrix((3 * self.n_nodes, 3 * self.n_nodes))

    def constraint_error(self, X):
        size = max(float(np.ptp(X, axis=0).max()), np.finfo(float).tiny)
        return float(self.gaps(X).max()) / size if len(self) else 0.0
