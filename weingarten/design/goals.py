"""Goals and constraints of inverse design, each with its exact derivative.

Goals and constraints are small composable objects.  A *quantity* is a vector h (r,) of the
equilibrium state: node positions, spring lengths and forces, length ratios, the load path, support
reactions, the planarity of quads, smoothness, the distance to a target point cloud.
``q.evaluate(eq)`` returns an :class:`Evaluation`: h, dh/dx (r x 3n), dh/dmu (r x k, or None) and,
by ``direct(eq, field)``, its direct derivative with respect to a field of the net (the force of a
spring, q L, depends on q directly as well as through x).  Quantities of a few nodes each (ratios,
planarity) are differentiated by the complex step (exact to rounding for these analytic functions).

A *goal* turns a quantity into a term of the objective:

- :class:`Target`    w/2 sum (h - t)^2   (positions, lengths, forces, reactions: "this shape",
  "these lengths")
- :class:`Minimise`  w sum h             (the load path sum |F| L, "the least material")

and a :class:`Bound` keeps a quantity within [lower, upper] (a constraint for SLSQP or
trust-constr).  Every goal's value is in the square of its quantity's unit (Target) or its unit
(Minimise), times its weight.

Examples
--------
The height of a node hung from four springs, and a goal of 0.2 m below its supports:

>>> import numpy as np
>>> import weingarten as wg
>>> from weingarten.design import goals, solve
>>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
>>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
>>> eq = solve(net)
>>> goal = goals.target_heights([4], [-0.2])
>>> h = goal.quantity.evaluate(eq).value
>>> h.round(12).tolist()
[-0.1]
>>> value, weights = goal.value_and_weights(h)
>>> round(value, 12), weights.round(12).tolist()  # 1/2 (h - t)^2 (m^2) and h - t (m)
(0.005, [0.1])
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps

from weingarten.elements.springs import laplacian
from weingarten.net import coordinate_indices


@dataclass
class Evaluation:
    """A quantity's values at a state with their partial derivatives.

    Attributes
    ----------
    value : numpy.ndarray, shape (r,)
        The values h, in the quantity's unit.
    dx : scipy.sparse.csr_matrix, shape (r, 3n)
        The partial derivative dh/dx (unit of h per m), at fixed mu.
    dmu : numpy.ndarray, shape (r, k), or None
        The partial derivative dh/dmu (None: zero).

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> from weingarten.design import goals, solve
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> eq = solve(net)
    >>> ev = goals.Lengths([0]).evaluate(eq)
    >>> ev.value.round(9).tolist(), ev.dx.shape, ev.dmu is None
    ([0.866025404], (1, 15), True)
    """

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
    """Return rows r: -vec_r on the node s[r, 0], +vec_r on s[r, 1] ((r x 3n))."""
    r = len(s)
    rows = np.repeat(np.arange(r), 6)
    cols = np.concatenate(
        [3 * s[:, [0]] + np.arange(3), 3 * s[:, [1]] + np.arange(3)], axis=1
    ).ravel()
    vals = np.concatenate([-vec, vec], axis=1).ravel()
    return sps.csr_matrix((vals, (rows, cols)), shape=(r, n3))


def _nodes_or_free(eq, nodes) -> np.ndarray:
    """Return the given node indices, or every node not held in all three coordinates."""
    if nodes is None:
        return np.flatnonzero(~eq.net.fixed.all(axis=1))
    return np.atleast_1d(np.asarray(nodes, np.int64))


def complex_step(fun, X, nodes, h=1e-30):
    """Return r functions of k nodes' positions each, and their complex-step derivative.

    The complex step f'(x) = Im f(x + i h) / h is exact to rounding (no cancellation) for functions
    analytic in the positions (written without abs or conjugation); 3k evaluations of ``fun``.

    Parameters
    ----------
    fun : callable
        The functions: fun(P) with P of shape (r, k, 3) (complex, m) returns the r values,
        shape (r,).
    X : numpy.ndarray, shape (n, 3)
        The positions (m).
    nodes : array_like of int, shape (r, k)
        The nodes each function reads, in the order of P's second axis.
    h : float, default 1e-30
        The step (m).

    Returns
    -------
    values : numpy.ndarray, shape (r,)
        The functions' values.
    dx : scipy.sparse.csr_matrix, shape (r, 3n)
        Their derivatives d values / d x.

    Examples
    --------
    The squared x-extent of two nodes, (x_1 - x_0)^2:

    >>> import numpy as np
    >>> from weingarten.design.goals import complex_step
    >>> X = np.array([[0.0, 0.0, 0.0], [0.5, 0.0, 0.0]])
    >>> v, dx = complex_step(lambda P: (P[:, 1, 0] - P[:, 0, 0]) ** 2, X, [[0, 1]])
    >>> v.tolist(), dx.toarray().tolist()
    ([0.25], [[-1.0, 0.0, 0.0, 1.0, 0.0, 0.0]])
    """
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
    """A vector quantity h (r,) of the equilibrium state.

    Subclasses define :meth:`evaluate`, and :meth:`direct` where the quantity depends on a field of
    the net directly (not only through the positions and multipliers).

    Attributes
    ----------
    unit : str
        The quantity's unit ('m', 'N', 'N m', '1', ...).

    Examples
    --------
    >>> from weingarten.design.goals import Forces, Quantity
    >>> issubclass(Forces, Quantity), Forces.unit
    (True, 'N')
    """

    unit = ""

    def evaluate(self, eq) -> Evaluation:
        """Return the quantity's values and partial derivatives at a state.

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.

        Returns
        -------
        Evaluation
            The values h (r,), dh/dx (r x 3n) and dh/dmu (r x k, or None).

        Raises
        ------
        NotImplementedError
            In the base class.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> goals.Positions([4], "z").evaluate(eq).value.round(12).tolist()
        [-0.1]
        """
        raise NotImplementedError

    def direct(self, eq, field):
        """Return the direct derivative d h / d (field) at fixed x and mu.

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.
        field : str
            The field's name (:func:`weingarten.design.equilibrium.field_owner`).

        Returns
        -------
        scipy.sparse matrix, shape (r, m), or None
            The derivative (unit of h per unit of the field); None where h does not depend on
            the field directly (the base class: always).

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> goals.Positions([4], "z").direct(eq, "q") is None
        True
        """
        return None


@dataclass
class Positions(Quantity):
    """The coordinates ``coords`` of ``nodes`` (m), node by node.

    Attributes
    ----------
    nodes : array_like of int or None, default None
        The nodes (None: all).
    coords : str, default 'xyz'
        The coordinates of each node, in order.
    unit : str
        'm'.

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> from weingarten.design import goals, solve
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> eq = solve(net)
    >>> goals.Positions([4]).evaluate(eq).value.round(12).tolist()
    [0.5, 0.7, -0.1]
    """

    nodes: object = None
    coords: str = "xyz"
    unit = "m"

    def __post_init__(self):
        """Check ``coords``: letters of 'xyz', each at most once."""
        coordinate_indices(self.coords, "positions")

    def evaluate(self, eq):
        """Return the coordinates and their derivative (one 1 per row).

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.

        Returns
        -------
        Evaluation
            The coordinates (m), shape (len(nodes) len(coords),); dmu None.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> ev = goals.Positions([4], "z").evaluate(eq)
        >>> ev.value.round(12).tolist(), ev.dx.toarray()[0, 14].item()
        ([-0.1], 1.0)
        """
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
    """The lengths (m) of springs (default all).

    Attributes
    ----------
    springs : array_like of int or None, default None
        The springs (None: all).
    unit : str
        'm'.

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> from weingarten.design import goals, solve
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> eq = solve(net)
    >>> goals.Lengths([0, 2]).evaluate(eq).value.round(9).tolist()
    [0.866025404, 0.591607978]
    """

    springs: object = None
    unit = "m"

    def evaluate(self, eq):
        """Return the springs' lengths L and dL/dx (the unit vector along each spring).

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.

        Returns
        -------
        Evaluation
            The lengths (m), shape (len(springs),); dmu None.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> ev = goals.Lengths([0]).evaluate(eq)
        >>> ev.dx.toarray()[0, 12:].round(9).tolist()  # d L / d x_4: the spring's direction
        [0.577350269, 0.808290377, -0.115470054]
        """
        _, s, d, L = _spring_geometry(eq, self.springs)
        return Evaluation(L, _axial_rows(eq.n3, s, d / L[:, None]))


@dataclass
class LengthRatios(Quantity):
    """L_a / L_b of pairs of springs (a, b) (dimensionless).

    Attributes
    ----------
    pairs : array_like of int, shape (r, 2)
        The pairs of springs (a, b).
    unit : str
        '1'.

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> from weingarten.design import goals, solve
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> eq = solve(net)
    >>> goals.LengthRatios([[0, 2]]).evaluate(eq).value.round(9).tolist()
    [1.463850109]
    """

    pairs: object = None
    unit = "1"

    def evaluate(self, eq):
        """Return the length ratios, differentiated by the complex step over the pairs' four nodes.

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.

        Returns
        -------
        Evaluation
            The ratios (dimensionless), shape (r,); dmu None.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> ev = goals.LengthRatios([[0, 1]]).evaluate(eq)
        >>> ev.value.round(12).tolist(), ev.dx.shape
        ([1.0], (1, 15))
        """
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
    """Spring forces q L (N, tension +) of springs (default all).

    Attributes
    ----------
    springs : array_like of int or None, default None
        The springs (None: all).
    unit : str
        'N'.

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> from weingarten.design import goals, solve
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> eq = solve(net)
    >>> goals.Forces().evaluate(eq).value.round(9).tolist()
    [0.866025404, 1.732050808, 1.774823935, 2.366431913]
    """

    springs: object = None
    unit = "N"

    def evaluate(self, eq):
        """Return the forces q L and their derivative q d/L (d the spring's vector) at fixed q.

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.

        Returns
        -------
        Evaluation
            The forces (N), shape (len(springs),); dmu None.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> ev = goals.Forces([1]).evaluate(eq)
        >>> ev.value.round(9).tolist()
        [1.732050808]
        """
        idx, s, d, L = _spring_geometry(eq, self.springs)
        q = eq.net.q[idx]
        return Evaluation(q * L, _axial_rows(eq.n3, s, (q / L)[:, None] * d))

    def direct(self, eq, field):
        """Return d(q L)/dq = L at fixed x: the force depends on q directly.

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.
        field : str
            The field's name (:func:`weingarten.design.equilibrium.field_owner`).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (len(springs), m), or None
            The length L (m) in each spring's own column; None for any field but 'q'.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> goals.Forces([0]).direct(eq, "q").toarray().round(9).tolist()
        [[0.866025404, 0.0, 0.0, 0.0]]
        >>> goals.Forces([0]).direct(eq, "loads") is None
        True
        """
        if field != "q":
            return None
        idx, _, _, L = _spring_geometry(eq, self.springs)
        return sps.csr_matrix(
            (L, (np.arange(len(idx)), idx)), shape=(len(idx), len(eq.net.springs))
        )


@dataclass
class LoadPath(Quantity):
    """The load path sum |F| L = sum |q| L^2 of the springs (N m).

    The material of a funicular structure; one value, over every spring.

    Attributes
    ----------
    unit : str
        'N m'.

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> from weingarten.design import goals, solve
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> eq = solve(net)
    >>> goals.LoadPath().evaluate(eq).value.round(12).tolist()
    [4.7]
    """

    unit = "N m"

    def evaluate(self, eq):
        """Return the load path and its derivative 2 |q| d (d each spring's vector) at fixed q.

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.

        Returns
        -------
        Evaluation
            The load path (N m), shape (1,); dmu None.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> ev = goals.LoadPath().evaluate(eq)
        >>> ev.dx.toarray()[0, 12:].round(12).tolist()  # d/dx_4
        [0.0, 0.0, -2.0]
        """
        _, s, d, L = _spring_geometry(eq)
        q = np.abs(eq.net.q)
        return Evaluation(
            np.array([float(np.sum(q * L * L))]),
            sps.csr_matrix(_axial_rows(eq.n3, s, 2 * q[:, None] * d).sum(axis=0)),
        )

    def direct(self, eq, field):
        """Return d(sum |q| L^2)/dq = sign(q) L^2 at fixed x.

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.
        field : str
            The field's name (:func:`weingarten.design.equilibrium.field_owner`).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (1, m), or None
            The derivative sign(q) L^2 (m^2) per spring; None for any field but 'q'.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> goals.LoadPath().direct(eq, "q").toarray().round(12).tolist()
        [[0.75, 0.75, 0.35, 0.35]]
        """
        if field != "q":
            return None
        _, _, _, L = _spring_geometry(eq)
        return sps.csr_matrix((np.sign(eq.net.q) * L * L)[None, :])


@dataclass
class Reactions(Quantity):
    """Support reactions (N) at held coordinates ``coords`` of ``nodes``.

    The reaction is -(f + G^T mu) there (the force the support exerts on the net), node by node.

    Attributes
    ----------
    nodes : array_like of int or None, default None
        The nodes (None: every node held in all of ``coords``).
    coords : str, default 'xyz'
        The coordinates of each node, in order.
    unit : str
        'N'.

    Raises
    ------
    ValueError
        On evaluation, when a given node is not held in one of ``coords``.

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> from weingarten.design import goals, solve
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> eq = solve(net)
    >>> r = goals.Reactions(coords="z").evaluate(eq).value
    >>> r.round(12).tolist(), round(float(r.sum()), 12)  # they carry the 1 N load
    ([0.1, 0.2, 0.3, 0.4], 1.0)
    """

    nodes: object = None
    coords: str = "xyz"
    unit = "N"

    def __post_init__(self):
        """Check ``coords``: letters of 'xyz', each at most once."""
        coordinate_indices(self.coords, "reactions")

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
        """Return the reactions -(f + G^T mu), with dh/dx = -J and dh/dmu = -G^T on those rows.

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.

        Returns
        -------
        Evaluation
            The reactions (N), shape (len(nodes) len(coords),); dmu None when the net has no
            constraints.

        Raises
        ------
        ValueError
            When a given node is not held in one of ``coords``.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> goals.Reactions([0]).evaluate(eq).value.round(12).tolist()
        [-0.5, -0.7, 0.1]
        """
        rows = self._rows(eq)
        f = eq.forces().reshape(-1) + (eq.G.T @ eq.mu if eq.k else 0.0)
        dmu = -eq.G[:, rows].T.toarray() if eq.k else None
        return Evaluation(-f[rows], -eq.J[rows], dmu)

    def direct(self, eq, field):
        """Return -d(f + G^T mu)/d(field) on the reactions' rows (the equations' B).

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.
        field : str
            The field's name (:func:`weingarten.design.equilibrium.field_owner`).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (r, m), or None
            The derivative (N per unit of the field); None for 'nodes' (the held positions enter
            through dh/dx, which the chain adds).

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> goals.Reactions([0], "z").direct(eq, "q").toarray().round(12).tolist()
        [[0.1, 0.0, 0.0, 0.0]]
        """
        if field == "nodes":  # the held positions enter through dh/dx (the chain adds it)
            return None
        dF, _ = eq.B(field)
        return -dF[self._rows(eq)]


@dataclass
class Planarity(Quantity):
    """The distance (m) between the diagonals of quads (a, b, c, d): zero when the quad is planar.

    Signed: (u x v) . (x_b - x_a) / |u x v| with the diagonals u = x_c - x_a and v = x_d - x_b.

    Attributes
    ----------
    quads : array_like of int, shape (r, 4)
        The quads' nodes (a, b, c, d), in order around each.
    unit : str
        'm'.

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> from weingarten.design import goals, solve
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> eq = solve(net)
    >>> goals.Planarity([[0, 1, 2, 3], [0, 1, 2, 4]]).evaluate(eq).value.round(9).tolist()
    [0.0, -0.082760589]
    """

    quads: object = None
    unit = "m"

    def evaluate(self, eq):
        """Return the quads' diagonal gaps, by the complex step over their four nodes.

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.

        Returns
        -------
        Evaluation
            The gaps (m), shape (r,); dmu None.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> ev = goals.Planarity([[0, 1, 2, 4]]).evaluate(eq)
        >>> ev.dx.shape, ev.dx.nnz  # nonzero on the four nodes (the supports included)
        ((1, 15), 12)
        """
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
    """Each node's offset from the mean of its spring neighbours (m, per coordinate).

    x_i minus the mean of the nodes it shares a spring with (a spring counted as often as it
    appears), at ``nodes``: three values per node, x, y, z.

    Attributes
    ----------
    nodes : array_like of int or None, default None
        The nodes (None: every node not held in all three coordinates).
    unit : str
        'm'.

    Raises
    ------
    ValueError
        On evaluation, when a node has no spring neighbours.

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> from weingarten.design import goals, solve
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> eq = solve(net)
    >>> goals.Smoothness().evaluate(eq).value.round(12).tolist()  # node 4 less (0.5, 0.5, 0)
    [0.0, 0.2, -0.1]
    """

    nodes: object = None
    unit = "m"

    def evaluate(self, eq):
        """Return the offsets (D^-1 L x on the nodes' rows, L the unweighted graph Laplacian).

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.

        Returns
        -------
        Evaluation
            The offsets (m), shape (3 len(nodes),); dmu None.

        Raises
        ------
        ValueError
            When a node has no spring neighbours.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> goals.Smoothness([4]).evaluate(eq).dx.toarray()[2, [2, 14]].tolist()  # dz_4
        [-0.25, 1.0]
        """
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
    """Each node's offset from the nearest point of a target point cloud (m, per coordinate).

    x_i minus the nearest point, three values per node.  The nearest point is held fixed in the
    derivative (exact away from the cloud's Voronoi faces).

    Attributes
    ----------
    points : array_like, shape (P, 3)
        The point cloud (m); stored as a float array of shape (P, 3).
    nodes : array_like of int or None, default None
        The nodes (None: every node not held in all three coordinates).
    unit : str
        'm'.

    Raises
    ------
    ValueError
        When the point cloud has a non-finite point.

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> from weingarten.design import goals, solve
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> eq = solve(net)
    >>> cloud = [[0.5, 0.5, 0.0], [2.0, 2.0, 2.0]]
    >>> goals.DistanceToPoints(cloud).evaluate(eq).value.round(12).tolist()
    [0.0, 0.2, -0.1]
    """

    points: object = None
    nodes: object = None
    unit = "m"

    def __post_init__(self):
        """Check the point cloud and build its k-d tree."""
        from scipy.spatial import cKDTree

        self.points = np.asarray(self.points, float).reshape(-1, 3)
        if not np.isfinite(self.points).all():
            raise ValueError("DistanceToPoints: the point cloud has a non-finite point")
        self._tree = cKDTree(self.points)

    def evaluate(self, eq):
        """Return the offsets from the nearest points (dh/dx: one 1 per row).

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.

        Returns
        -------
        Evaluation
            The offsets (m), shape (3 len(nodes),); dmu None.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> ev = goals.DistanceToPoints([[0.0, 0.0, 0.0]], nodes=[4]).evaluate(eq)
        >>> ev.value.round(12).tolist(), ev.dx.nnz
        ([0.5, 0.7, -0.1], 3)
        """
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
    """A term of the objective over a quantity (the base of :class:`Target` and :class:`Minimise`).

    Attributes
    ----------
    quantity : Quantity
        The quantity h.
    weight : float, default 1.0
        The weight w (finite, >= 0).
    name : str, default ''
        The goal's name in results (empty: the goal's kind and the quantity's class, e.g.
        'target Positions').

    Raises
    ------
    ValueError
        When the weight is negative or not finite.

    Examples
    --------
    >>> from weingarten.design import goals
    >>> goals.Minimise(goals.LoadPath()).name
    'minimise LoadPath'
    >>> goals.Minimise(goals.LoadPath(), weight=-1.0)
    Traceback (most recent call last):
    ...
    ValueError: goal LoadPath: weight must be finite and >= 0, got -1.0
    """

    quantity: Quantity
    weight: float = 1.0
    name: str = ""

    def __post_init__(self):
        """Check the weight and name the goal by default."""
        if not np.isfinite(self.weight) or self.weight < 0:
            raise ValueError(
                f"goal {self.name or type(self.quantity).__name__}: weight must be finite and >= "
                f"0, got {self.weight}"
            )
        self.name = self.name or f"{type(self).__name__.lower()} {type(self.quantity).__name__}"

    def value_and_weights(self, h) -> tuple:
        """Return the goal's value and its derivative with respect to h.

        Parameters
        ----------
        h : numpy.ndarray, shape (r,)
            The quantity's values.

        Returns
        -------
        value : float
            The goal's value (the square of h's unit for a Target, its unit for a Minimise, times
            the weight).
        weights : numpy.ndarray, shape (r,)
            The derivative d goal / d h.

        Raises
        ------
        NotImplementedError
            In the base class.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.design import goals
        >>> g = goals.Target(goals.Lengths(), weight=2.0, target=1.0)
        >>> value, weights = g.value_and_weights(np.array([1.5, 0.5]))
        >>> value, weights.tolist()
        (0.5, [1.0, -1.0])
        """
        raise NotImplementedError


@dataclass
class Target(Goal):
    """The goal w/2 sum (h - target)^2: the quantity at its target.

    Attributes
    ----------
    quantity : Quantity
        The quantity h.
    weight : float, default 1.0
        The weight w (finite, >= 0).
    name : str, default ''
        The goal's name (empty: 'target' and the quantity's class).
    target : float or array_like, default 0.0
        The target t (h's unit): a scalar, or r values (flattened), broadcast to h.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.design import goals
    >>> g = goals.Target(goals.Positions([4], "z"), weight=2.0, target=-0.2)
    >>> g.name
    'target Positions'
    >>> value, weights = g.value_and_weights(np.array([-0.1]))
    >>> round(value, 12), weights.round(12).tolist()
    (0.01, [0.2])
    """

    target: object = 0.0

    def value_and_weights(self, h):
        """Return w/2 sum (h - t)^2 and its derivative w (h - t).

        Parameters
        ----------
        h : numpy.ndarray, shape (r,)
            The quantity's values.

        Returns
        -------
        value : float
            The goal's value (the square of h's unit times w).
        weights : numpy.ndarray, shape (r,)
            The derivative w (h - t).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.design import goals
        >>> g = goals.Target(goals.Lengths([0, 1]), target=[1.0, 2.0])
        >>> value, weights = g.value_and_weights(np.array([2.0, 2.0]))
        >>> value, weights.tolist()
        (0.5, [1.0, 0.0])
        """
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
    """The goal w sum h: the quantity as small as it can be (the load path, "the least material").

    Attributes
    ----------
    quantity : Quantity
        The quantity h.
    weight : float, default 1.0
        The weight w (finite, >= 0).
    name : str, default ''
        The goal's name (empty: 'minimise' and the quantity's class).

    Examples
    --------
    >>> from weingarten.design import goals
    >>> goals.Minimise(goals.LoadPath(), 2.0)
    Minimise(quantity=LoadPath(), weight=2.0, name='minimise LoadPath')
    """

    def value_and_weights(self, h):
        """Return w sum h and its derivative (w for every value).

        Parameters
        ----------
        h : numpy.ndarray, shape (r,)
            The quantity's values.

        Returns
        -------
        value : float
            The goal's value (h's unit times w).
        weights : numpy.ndarray, shape (r,)
            The derivative, w everywhere.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.design import goals
        >>> goal = goals.Minimise(goals.LoadPath(), 2.0)
        >>> value, weights = goal.value_and_weights(np.array([3.0]))
        >>> value, weights.tolist()
        (6.0, [2.0])
        """
        return self.weight * float(h.sum()), np.full(h.shape, self.weight)


@dataclass
class Bound:
    """The constraint lower <= h <= upper, elementwise (None: that side unbounded).

    Attributes
    ----------
    quantity : Quantity
        The quantity h.
    lower : float or array_like or None, default None
        The lower bound (h's unit), a scalar or one per value.
    upper : float or array_like or None, default None
        The upper bound (h's unit), a scalar or one per value.
    name : str, default ''
        The constraint's name (empty: 'bound' and the quantity's class).

    Raises
    ------
    ValueError
        When neither bound is given.

    Examples
    --------
    >>> from weingarten.design import goals
    >>> goals.Bound(goals.Positions([4], "z"), lower=-0.05).name
    'bound Positions'
    >>> goals.Bound(goals.Positions([4], "z"))
    Traceback (most recent call last):
    ...
    ValueError: Bound: give a lower or an upper bound
    """

    quantity: Quantity
    lower: object = None
    upper: object = None
    name: str = ""

    def __post_init__(self):
        """Check that a bound is given and name the constraint by default."""
        if self.lower is None and self.upper is None:
            raise ValueError("Bound: give a lower or an upper bound")
        self.name = self.name or f"bound {type(self.quantity).__name__}"

    def violation(self, h) -> float:
        """Return the largest amount by which h leaves its bounds.

        Parameters
        ----------
        h : numpy.ndarray, shape (r,)
            The quantity's values.

        Returns
        -------
        float
            The largest of 0, lower - h and h - upper over the values (h's unit): 0 when h is
            within its bounds.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.design import goals
        >>> b = goals.Bound(goals.Positions([4], "z"), lower=-0.05, upper=0.0)
        >>> b.violation(np.array([-0.1])), b.violation(np.array([-0.01]))
        (0.05, 0.0)
        """
        lo = -np.inf if self.lower is None else np.asarray(self.lower, float)
        hi = np.inf if self.upper is None else np.asarray(self.upper, float)
        return float(np.max(np.maximum(0.0, np.maximum(lo - h, h - hi)), initial=0.0))


# ---------------------------------------------------------------------- convenience constructors
def target_positions(nodes, points, coords="xyz", weight=1.0) -> Target:
    """Return the goal of nodes at target points.

    Parameters
    ----------
    nodes : array_like of int, shape (k,)
        The nodes.
    points : array_like, shape (k, len(coords))
        Their target coordinates (m).
    coords : str, default 'xyz'
        The coordinates targeted.
    weight : float, default 1.0
        The goal's weight (1/m^2 makes the goal dimensionless).

    Returns
    -------
    Target
        A Target of :class:`Positions` named 'target positions (coords)'.

    Examples
    --------
    >>> from weingarten.design import goals
    >>> g = goals.target_positions([4], [[0.5, 0.5, -0.2]])
    >>> g.name, g.target.tolist()
    ('target positions (xyz)', [0.5, 0.5, -0.2])
    """
    return Target(
        Positions(nodes, coords),
        weight,
        f"target positions ({coords})",
        np.asarray(points, float).reshape(-1),
    )


def target_heights(nodes, z, weight=1.0) -> Target:
    """Return the goal of nodes at target heights z.

    Parameters
    ----------
    nodes : array_like of int, shape (k,)
        The nodes.
    z : array_like, shape (k,)
        Their target heights (m).
    weight : float, default 1.0
        The goal's weight.

    Returns
    -------
    Target
        A Target of the nodes' z :class:`Positions` named 'target heights'.

    Examples
    --------
    >>> from weingarten.design import goals
    >>> goals.target_heights([4], [-0.2])
    Target(quantity=Positions(nodes=[4], coords='z'), weight=1.0, name='target heights',
           target=array([-0.2]))
    """
    return Target(Positions(nodes, "z"), weight, "target heights", np.asarray(z, float).reshape(-1))


def target_lengths(springs, lengths, weight=1.0) -> Target:
    """Return the goal of springs of target lengths.

    Parameters
    ----------
    springs : array_like of int, shape (k,)
        The springs.
    lengths : array_like, shape (k,)
        Their target lengths (m).
    weight : float, default 1.0
        The goal's weight.

    Returns
    -------
    Target
        A Target of :class:`Lengths` named 'target lengths'.

    Examples
    --------
    >>> from weingarten.design import goals
    >>> g = goals.target_lengths([0, 1], [0.8, 0.8])
    >>> g.name, g.target.tolist()
    ('target lengths', [0.8, 0.8])
    """
    return Target(
        Lengths(springs), weight, "target lengths", np.asarray(lengths, float).reshape(-1)
    )


def target_forces(springs, forces, weight=1.0) -> Target:
    """Return the goal of springs of target forces.

    Parameters
    ----------
    springs : array_like of int, shape (k,)
        The springs.
    forces : array_like, shape (k,)
        Their target forces q L (N, tension +).
    weight : float, default 1.0
        The goal's weight.

    Returns
    -------
    Target
        A Target of :class:`Forces` named 'target forces'.

    Examples
    --------
    >>> from weingarten.design import goals
    >>> g = goals.target_forces([0], [1.0])
    >>> g.name, g.target.tolist()
    ('target forces', [1.0])
    """
    return Target(Forces(springs), weight, "target forces", np.asarray(forces, float).reshape(-1))


def target_shape(points, nodes=None, weight=1.0) -> Target:
    """Return the goal of nodes onto a target point cloud (the distance to its nearest point).

    Parameters
    ----------
    points : array_like, shape (P, 3)
        The point cloud (m).
    nodes : array_like of int or None, default None
        The nodes (None: every node not held in all three coordinates).
    weight : float, default 1.0
        The goal's weight.

    Returns
    -------
    Target
        A Target of 0 for :class:`DistanceToPoints`, named 'target shape'.

    Raises
    ------
    ValueError
        When the point cloud has a non-finite point.

    Examples
    --------
    >>> from weingarten.design import goals
    >>> g = goals.target_shape([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    >>> g.name, g.target, g.quantity.points.shape
    ('target shape', 0.0, (2, 3))
    """
    return Target(DistanceToPoints(points, nodes), weight, "target shape", 0.0)


def load_path(weight=1.0) -> Minimise:
    """Return the goal of the least load path sum |q| L^2 (N m): the least material.

    Parameters
    ----------
    weight : float, default 1.0
        The goal's weight.

    Returns
    -------
    Minimise
        A Minimise of :class:`LoadPath`, named 'load path'.

    Examples
    --------
    >>> from weingarten.design import goals
    >>> goals.load_path(2.0)
    Minimise(quantity=LoadPath(), weight=2.0, name='load path')
    """
    return Minimise(LoadPath(), weight, "load path")
