"""Goals and constraints of inverse design: small composable objects, each with its exact
derivative.

A *quantity* is a vector h (r,) of the equilibrium state: node positions, spring lengths and forces,
length ratios, the load path, support reactions, the planarity of quads, smoothness, the distance to
a target point cloud.  ``q.evaluate(eq)`` returns an :class:`Evaluation`: h, dh/dx (r x 3n), dh/dmu
(r x k, or None) and, by ``direct(eq, field)``, its direct derivative with respect to a field of the
net (the force of a spring, q L, depends on q directly as well as through x).  Quantities of a few
nodes each (ratios, planarity) are differentiated by the complex step (exact to rounding for these
analytic functions).

A *goal* turns a quantity into a term of the objective:

- :class:`Target`    w/2 sum (h - t)^2   (positions, lengths, forces, reactions: "this shape",
  "these lengths")
- :class:`Minimise`  w sum h             (the load path sum |F| L, "the least material")

and a :class:`Bound` keeps a quantity within [lower, upper] (a constraint for SLSQP or
trust-constr).  Every goal's value is in the square of its quantity's unit (Target) or its unit
(Minimise), times its weight.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps

from weingarten.elements.springs import laplacian


@dataclass
class Evaluation:
    value: np.ndarray  # h (r,)
    dx: sps.csr_matrix  # dh/dx (r x 3n)
    dmu: np.ndarray | None = None  # dh/dmu (r x k)


def _spring_geometry(eq, springs=None):
    net = eq.net
    idx = (
        np.arange(len(net.springs))
        if springs is None
        else np.atleast_1d(np.asarray(springs, np.int64))
    )
    s = net.springs[idx]
    d = eq.X[s[:, 1]] - eq.X[s[:, 0]]
    L = np.linalg.norm(d, axis=1)
    return idx, s, d, L


def _axial_rows(n3, s, vec):
    """Rows r: -vec_r on the node s[r, 0], +vec_r on s[r, 1] ((r x 3n))."""
    r = len(s)
    rows = np.repeat(np.arange(r), 6)
    cols = np.concatenate(
        [3 * s[:, [0]] + np.arange(3), 3 * s[:, [1]] + np.arange(3)], axis=1
    ).ravel()
    vals = np.concatenate([-vec, vec], axis=1).ravel()
    return sps.csr_matrix((vals, (rows, cols)), shape=(r, n3))


def _nodes_or_free(eq, nodes) -> np.ndarray:
    """The given node indices, or every node not held in all three coordinates."""
    if nodes is None:
        return np.flatnonzero(~eq.net.fixed.all(axis=1))
    return np.atleast_1d(np.asarray(nodes, np.int64))


def complex_step(fun, X, nodes, h=1e-30):
    """(values (r,), d values / d x (r x 3n)) of r functions each of the positions of k nodes,
    fun(P) with P (r, k, 3) complex -> (r,), nodes (r, k): the complex-step derivative, exact to
    rounding (no cancellation)."""
    nodes = np.asarray(nodes, np.int64)
    r, k = nodes.shape
    P = X[nodes].astype(complex)
    val = np.real(fun(P))
    vals = np.zeros((r, k, 3))
    for a in range(k):
        for c in range(3):
            Q = P.copy()
            Q[:, a, c] += 1j * h
            vals[:, a, c] = np.imag(fun(Q)) / h
    rows = np.repeat(np.arange(r), 3 * k)
    cols = (3 * nodes[:, :, None] + np.arange(3)).ravel()
    return val, sps.csr_matrix((vals.ravel(), (rows, cols)), shape=(r, 3 * len(X)))


class Quantity:
    """A vector quantity of the equilibrium state (subclasses: evaluate, and direct where it depends
    on a field)."""

    unit = ""

    def evaluate(self, eq) -> Evaluation:
        raise NotImplementedError

    def direct(self, eq, field):
        """d h / d (field) (r x m) at fixed x and mu, or None."""
        return None


@dataclass
class Positions(Quantity):
    """The coordinates ``coords`` of ``nodes`` (m), node by node."""

    nodes: object = None
    coords: str = "xyz"
    unit = "m"

    def evaluate(self, eq):
        nodes = (
            np.arange(eq.net.n_nodes)
            if self.nodes is None
            else np.atleast_1d(np.asarray(self.nodes, np.int64))
        )
        cols = (3 * nodes[:, None] + np.array(["xyz".index(c) for c in self.coords])).ravel()
        return Evaluation(
            eq.X.reshape(-1)[cols],
            sps.csr_matrix(
                (np.ones(len(cols)), (np.arange(len(cols)), cols)), shape=(len(cols), eq.n3)
            ),
        )


@dataclass
class Lengths(Quantity):
    """The lengths (m) of springs (default all)."""

    springs: object = None
    unit = "m"

    def evaluate(self, eq):
        _, s, d, L = _spring_geometry(eq, self.springs)
        return Evaluation(L, _axial_rows(eq.n3, s, d / L[:, None]))


@dataclass
class LengthRatios(Quantity):
    """L_a / L_b of pairs of springs (a, b) (dimensionless)."""

    pairs: object = None
    unit = "1"

    def evaluate(self, eq):
        pairs = np.asarray(self.pairs, np.int64).reshape(-1, 2)
        s = eq.net.springs
        nodes = np.concatenate([s[pairs[:, 0]], s[pairs[:, 1]]], axis=1)

        def ratio(P):
            da, db = P[:, 1] - P[:, 0], P[:, 3] - P[:, 2]
            return np.sqrt((da * da).sum(1)) / np.sqrt((db * db).sum(1))

        v, dx = complex_step(ratio, eq.X, nodes)
        return Evaluation(v, dx)


@dataclass
class Forces(Quantity):
    """Spring forces q L (N, tension +) of springs (default all)."""

    springs: object = None
    unit = "N"

    def evaluate(self, eq):
        idx, s, d, L = _spring_geometry(eq, self.springs)
        q = eq.net.q[idx]
        return Evaluation(q * L, _axial_rows(eq.n3, s, (q / L)[:, None] * d))

    def direct(self, eq, field):
        if field != "q":
            return None
        idx, _, _, L = _spring_geometry(eq, self.springs)
        return sps.csr_matrix(
            (L, (np.arange(len(idx)), idx)), shape=(len(idx), len(eq.net.springs))
        )


@dataclass
class LoadPath(Quantity):
    """The load path sum |F| L = sum |q| L^2 of the springs (N m): the material of a funicular
    structure."""

    unit = "N m"

    def evaluate(self, eq):
        _, s, d, L = _spring_geometry(eq)
        q = np.abs(eq.net.q)
        return Evaluation(
            np.array([float(np.sum(q * L * L))]),
            sps.csr_matrix(_axial_rows(eq.n3, s, 2 * q[:, None] * d).sum(axis=0)),
        )

    def direct(self, eq, field):
        if field != "q":
            return None
        _, _, _, L = _spring_geometry(eq)
        return sps.csr_matrix((np.sign(eq.net.q) * L * L)[None, :])


@dataclass
class Reactions(Quantity):
    """Support reactions (N) at held coordinates ``coords`` of ``nodes`` (default: every node held
    in all of them): -(f + G^T mu) there (the force the support exerts on the net)."""

    nodes: object = None
    coords: str = "xyz"
    unit = "N"

    def _rows(self, eq):
        cols = np.array(["xyz".index(c) for c in self.coords])
        if self.nodes is None:  # every node held in all of these coordinates
            nodes = np.flatnonzero(eq.net.fixed[:, cols].all(axis=1))
        else:
            nodes = np.atleast_1d(np.asarray(self.nodes, np.int64))
        rows = (3 * nodes[:, None] + cols).ravel()
        free = eq.free[rows]
        if free.any():
            i = int(rows[np.argmax(free)])
            raise ValueError(
                f"Reactions: node {i // 3} is not held in "
                f"{'xyz'[i % 3]}, so it has no reaction there"
            )
        return rows

    def evaluate(self, eq):
        rows = self._rows(eq)
        f = eq.forces().reshape(-1) + (eq.G.T @ eq.mu if eq.k else 0.0)
        dmu = -eq.G[:, rows].T.toarray() if eq.k else None
        return Evaluation(-f[rows], -eq.J[rows], dmu)

    def direct(self, eq, field):
        if field == "nodes":  # the held positions enter through dh/dx (the chain adds it)
            return None
        dF, _ = eq.B(field)
        return -dF[self._rows(eq)]


@dataclass
class Planarity(Quantity):
    """The distance (m) between the diagonals of quads (a, b, c, d): zero when the quad is
    planar."""

    quads: object = None
    unit = "m"

    def evaluate(self, eq):
        Q = np.asarray(self.quads, np.int64).reshape(-1, 4)

        def gap(P):
            u, v, w = P[:, 2] - P[:, 0], P[:, 3] - P[:, 1], P[:, 1] - P[:, 0]
            N = np.stack(
                [
                    u[:, 1] * v[:, 2] - u[:, 2] * v[:, 1],
                    u[:, 2] * v[:, 0] - u[:, 0] * v[:, 2],
                    u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0],
                ],
                axis=1,
            )
            return (N * w).sum(1) / np.sqrt((N * N).sum(1))

        v, dx = complex_step(gap, eq.X, Q)
        return Evaluation(v, dx)


@dataclass
class Smoothness(Quantity):
    """x_i minus the mean of its spring neighbours (m, per coordinate) at ``nodes`` (default the
    free nodes)."""

    nodes: object = None
    unit = "m"

    def evaluate(self, eq):
        n = eq.net.n_nodes
        A = laplacian(n, eq.net.springs, np.ones(len(eq.net.springs))).tocsr()
        deg = A.diagonal()
        nodes = _nodes_or_free(eq, self.nodes)
        if np.any(deg[nodes] == 0):
            raise ValueError(
                f"Smoothness: node {int(nodes[np.argmax(deg[nodes] == 0)])} has no spring "
                f"neighbours"
            )
        M = sps.diags(1.0 / deg[nodes]) @ A[nodes]  # (D^-1 L) rows: x_i - mean of neighbours
        K = sps.kron(M, sps.identity(3), format="csr")
        return Evaluation(K @ eq.X.reshape(-1), K)


@dataclass
class DistanceToPoints(Quantity):
    """x_i minus the nearest point of a target point cloud (m, per coordinate), for ``nodes``
    (default all free). The nearest point is held fixed in the derivative (exact away from the
    cloud's Voronoi faces)."""

    points: object = None
    nodes: object = None
    unit = "m"

    def __post_init__(self):
        from scipy.spatial import cKDTree

        self.points = np.asarray(self.points, float).reshape(-1, 3)
        if not np.isfinite(self.points).all():
            raise ValueError("DistanceToPoints: the point cloud has a non-finite point")
        self._tree = cKDTree(self.points)

    def evaluate(self, eq):
        nodes = _nodes_or_free(eq, self.nodes)
        _, near = self._tree.query(eq.X[nodes])
        r = (eq.X[nodes] - self.points[near]).reshape(-1)
        cols = (3 * nodes[:, None] + np.arange(3)).ravel()
        return Evaluation(
            r,
            sps.csr_matrix(
                (np.ones(len(cols)), (np.arange(len(cols)), cols)), shape=(len(cols), eq.n3)
            ),
        )


# ---------------------------------------------------------------------- goals
@dataclass
class Goal:
    quantity: Quantity
    weight: float = 1.0
    name: str = ""

    def __post_init__(self):
        if not np.isfinite(self.weight) or self.weight < 0:
            raise ValueError(
                f"goal {self.name or type(self.quantity).__name__}: weight must be finite and >= "
                f"0, got {self.weight}"
            )
        self.name = self.name or f"{type(self).__name__.lower()} {type(self.quantity).__name__}"

    def value_and_weights(self, h) -> tuple:
        """(goal value, d goal / d h (r,))."""
        raise NotImplementedError


@dataclass
class Target(Goal):
    """w/2 sum (h - target)^2."""

    target: object = 0.0

    def value_and_weights(self, h):
        t = np.broadcast_to(
            np.asarray(self.target, float).reshape(-1)
            if np.ndim(self.target)
            else np.asarray(self.target, float),
            h.shape,
        )
        r = h - t
        return 0.5 * self.weight * float(r @ r), self.weight * r


@dataclass
class Minimise(Goal):
    """w sum h."""

    def value_and_weights(self, h):
        return self.weight * float(h.sum()), np.full(h.shape, self.weight)


@dataclass
class Bound:
    """lower <= h <= upper, elementwise (None: that side unbounded): a constraint."""

    quantity: Quantity
    lower: object = None
    upper: object = None
    name: str = ""

    def __post_init__(self):
        if self.lower is None and self.upper is None:
            raise ValueError("Bound: give a lower or an upper bound")
        self.name = self.name or f"bound {type(self.quantity).__name__}"

    def violation(self, h) -> float:
        lo = -np.inf if self.lower is None else np.asarray(self.lower, float)
        hi = np.inf if self.upper is None else np.asarray(self.upper, float)
        return float(np.max(np.maximum(0.0, np.maximum(lo - h, h - hi)), initial=0.0))


# ---------------------------------------------------------------------- convenience constructors
def target_positions(nodes, points, coords="xyz", weight=1.0) -> Target:
    """Nodes at target points ((k, len(coords)) m)."""
    return Target(
        Positions(nodes, coords),
        weight,
        f"target positions ({coords})",
        np.asarray(points, float).reshape(-1),
    )


def target_heights(nodes, z, weight=1.0) -> Target:
    return Target(Positions(nodes, "z"), weight, "target heights", np.asarray(z, float).reshape(-1))


def target_lengths(springs, lengths, weight=1.0) -> Target:
    return Target(
        Lengths(springs), weight, "target lengths", np.asarray(lengths, float).reshape(-1)
    )


def target_forces(springs, forces, weight=1.0) -> Target:
    return Target(Forces(springs), weight, "target forces", np.asarray(forces, float).reshape(-1))


def target_shape(points, nodes=None, weight=1.0) -> Target:
    """Nodes onto a target point cloud (the distance to its nearest point)."""
    return Target(DistanceToPoints(points, nodes), weight, "target shape", 0.0)


def load_path(weight=1.0) -> Minimise:
    return Minimise(LoadPath(), weight, "load path")
