"""Length constraints (bars): a bar i-j of prescribed length L0 carries the tension t + kb (L - L0).

Here t is a Lagrange multiplier (augmented Lagrangian, Uzawa): whenever the relaxation has converged
for the current t but some length is off by more than the tolerance, t <- t + kb (L - L0) and the
relaxation continues -- 'if a cable of an equal mesh net is too long we increase the tension'.
At that (equilibrium) moment kb is also raised to 10 |t|/L0 if smaller, so that the outer iteration
contracts by about a factor 10 whatever the tension.  At convergence the lengths equal L0 (to the
tolerance) and t + kb (L - L0) is the bar force (N).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sps

from weingarten._numba import jit
from weingarten.elements._common import add_axial
from weingarten.elements.base import ConstraintGroup, Snippets, axial_jacobian, json_rows
from weingarten.elements.springs import check_pairs


@jit
def _len(x, i3, j3):
    dx, dy, dz = x[j3] - x[i3], x[j3 + 1] - x[i3 + 1], x[j3 + 2] - x[i3 + 2]
    return dx, dy, dz, np.sqrt(dx * dx + dy * dy + dz * dz)


@jit
def bar_forces(x, bi, bj, L0, kb, tb, f):
    """Accumulate the bar forces of tension t + kb (L - L0) into f.

    The force on node i is (t + kb (L - L0)) (x_j - x_i)/L, the opposite on j.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    bi, bj : numpy.ndarray of int64, shape (m,)
        The bars' end nodes.
    L0 : numpy.ndarray, shape (m,)
        Prescribed lengths (m).
    kb : numpy.ndarray, shape (m,)
        Penalty stiffnesses (N/m).
    tb : numpy.ndarray, shape (m,)
        Multipliers t (N).
    f : numpy.ndarray, shape (3n,)
        Flat nodal forces (N), added to in place.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.bars import bar_forces
    >>> x = np.array([0.0, 0.0, 0.0, 2.0, 0.0, 0.0])
    >>> i, j = np.array([0]), np.array([1])
    >>> f = np.zeros(6)
    >>> bar_forces(x, i, j, np.array([1.5]), np.array([10.0]), np.array([1.0]), f)
    >>> f.tolist()
    [6.0, 0.0, 0.0, -6.0, 0.0, 0.0]
    """
    for e in range(bi.shape[0]):
        i3, j3 = 3 * bi[e], 3 * bj[e]
        dx, dy, dz, L = _len(x, i3, j3)
        add_axial(f, i3, j3, (tb[e] + kb[e] * (L - L0[e])) / L, dx, dy, dz)


@jit
def bar_stiffness(x, bi, bj, L0, kb, tb, kd):
    """Add the stiffness bound 2 (kb + |t + kb (L - L0)|/L) of each bar at its ends into kd.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    bi, bj : numpy.ndarray of int64, shape (m,)
        The bars' end nodes.
    L0 : numpy.ndarray, shape (m,)
        Prescribed lengths (m).
    kb : numpy.ndarray, shape (m,)
        Penalty stiffnesses (N/m).
    tb : numpy.ndarray, shape (m,)
        Multipliers t (N).
    kd : numpy.ndarray, shape (n,)
        Per-node stiffness bound (N/m), added to in place.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.bars import bar_stiffness
    >>> x = np.array([0.0, 0.0, 0.0, 2.0, 0.0, 0.0])
    >>> i, j = np.array([0]), np.array([1])
    >>> kd = np.zeros(2)
    >>> bar_stiffness(x, i, j, np.array([1.5]), np.array([10.0]), np.array([1.0]), kd)
    >>> kd.tolist()
    [26.0, 26.0]
    """
    for e in range(bi.shape[0]):
        dx, dy, dz, L = _len(x, 3 * bi[e], 3 * bj[e])
        kk = 2.0 * (kb[e] + abs(tb[e] + kb[e] * (L - L0[e])) / L)
        kd[bi[e]] += kk
        kd[bj[e]] += kk


@jit
def bar_max_force(x, bi, bj, L0, kb, tb):
    """Return the largest bar force |t + kb (L - L0)|.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    bi, bj : numpy.ndarray of int64, shape (m,)
        The bars' end nodes.
    L0 : numpy.ndarray, shape (m,)
        Prescribed lengths (m).
    kb : numpy.ndarray, shape (m,)
        Penalty stiffnesses (N/m).
    tb : numpy.ndarray, shape (m,)
        Multipliers t (N).

    Returns
    -------
    float
        The largest force (N); 0.0 without bars.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.bars import bar_max_force
    >>> x = np.array([0.0, 0.0, 0.0, 2.0, 0.0, 0.0])
    >>> i, j = np.array([0]), np.array([1])
    >>> bar_max_force(x, i, j, np.array([1.5]), np.array([10.0]), np.array([1.0]))
    6.0
    """
    out = 0.0
    for e in range(bi.shape[0]):
        L = _len(x, 3 * bi[e], 3 * bj[e])[3]
        v = abs(tb[e] + kb[e] * (L - L0[e]))
        if v > out:
            out = v
    return out


@jit
def bar_update(x, bi, bj, L0, kb, tb):
    """Take the multiplier step t <- t + kb (L - L0) at an equilibrium of the inner relaxation.

    Then kb >= 10 |t| / L0, so that the penalty keeps pace with the bar's geometric stiffness.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    bi, bj : numpy.ndarray of int64, shape (m,)
        The bars' end nodes.
    L0 : numpy.ndarray, shape (m,)
        Prescribed lengths (m).
    kb : numpy.ndarray, shape (m,)
        Penalty stiffnesses (N/m).
    tb : numpy.ndarray, shape (m,)
        Multipliers t (N).
        Both kb and tb are updated in place.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.bars import bar_update
    >>> x = np.array([0.0, 0.0, 0.0, 2.0, 0.0, 0.0])
    >>> kb, tb = np.array([10.0]), np.array([1.0])
    >>> bar_update(x, np.array([0]), np.array([1]), np.array([1.5]), kb, tb)
    >>> tb.tolist(), kb.tolist()
    ([6.0], [40.0])
    """
    for e in range(bi.shape[0]):
        L = _len(x, 3 * bi[e], 3 * bj[e])[3]
        tb[e] += kb[e] * (L - L0[e])
        k_min = 10.0 * abs(tb[e]) / L0[e]
        if kb[e] < k_min:
            kb[e] = k_min


@jit
def bar_error(x, bi, bj, L0):
    """Return the largest relative length error max |L - L0| / L0.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    bi, bj : numpy.ndarray of int64, shape (m,)
        The bars' end nodes.
    L0 : numpy.ndarray, shape (m,)
        Prescribed lengths (m).

    Returns
    -------
    float
        The error (dimensionless); 0.0 without bars.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.bars import bar_error
    >>> x = np.array([0.0, 0.0, 0.0, 2.0, 0.0, 0.0])
    >>> round(bar_error(x, np.array([0]), np.array([1]), np.array([1.6])), 6)
    0.25
    """
    out = 0.0
    for e in range(bi.shape[0]):
        L = _len(x, 3 * bi[e], 3 * bj[e])[3]
        v = abs(L - L0[e]) / L0[e]
        if v > out:
            out = v
    return out


def bar_forces_ref(X, bars, L0, kb, tb):
    """Return the forces of bars of tension tb + kb (L - L0) (numpy reference).

    Parameters
    ----------
    X : array_like, shape (n, 3)
        Nodal positions (m).
    bars : numpy.ndarray of int, shape (m, 2)
        The bars' end nodes i, j.
    L0 : array_like, shape (m,)
        Prescribed lengths (m).
    kb : array_like, shape (m,)
        Penalty stiffnesses (N/m).
    tb : array_like, shape (m,)
        Multipliers (N).

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        The nodal forces (N).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.bars import bar_forces_ref
    >>> X = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
    >>> bar_forces_ref(X, np.array([[0, 1]]), [1.5], [10.0], [1.0]).tolist()
    [[6.0, 0.0, 0.0], [-6.0, 0.0, 0.0]]
    """
    X = np.asarray(X, float)
    d = X[bars[:, 1]] - X[bars[:, 0]]
    L = np.linalg.norm(d, axis=1)
    t = ((np.asarray(tb) + np.asarray(kb) * (L - np.asarray(L0))) / L)[:, None] * d
    f = np.zeros_like(X)
    np.add.at(f, bars[:, 0], t)
    np.add.at(f, bars[:, 1], -t)
    return f


def bars_cannot_be_met(nodes, fixed, bars, L0, max_sources=8):
    """Find two fully held nodes further apart than the shortest chain of bars joining them.

    The lengths of such bars cannot all be met.  Checked from up to ``max_sources`` held nodes
    spread over the net (farthest-point sampling: the extremes, where a chain is pulled tightest); a
    violation this misses is found by the relaxation (the length constraints not approaching).

    Parameters
    ----------
    nodes : numpy.ndarray, shape (n, 3)
        Nodal positions (m).
    fixed : numpy.ndarray of bool, shape (n, 3)
        The held coordinates (a node counts when all three are held).
    bars : numpy.ndarray of int, shape (m, 2)
        The bars' end nodes.
    L0 : numpy.ndarray, shape (m,)
        Prescribed lengths (m).
    max_sources : int, default 8
        The number of held nodes the shortest chains are searched from.

    Returns
    -------
    tuple of (int, int, float, float) or None
        ``(a, b, path length (m), distance (m))`` of the first such pair found, or None.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.bars import bars_cannot_be_met
    >>> nodes = np.array([[0.0, 0.0, 0.0], [1.0, 0.5, 0.0], [3.0, 0.0, 0.0]])
    >>> fixed = np.array([[True] * 3, [False] * 3, [True] * 3])
    >>> bars_cannot_be_met(nodes, fixed, np.array([[0, 1], [1, 2]]), np.array([1.0, 1.0]))
    (0, 2, 2.0, 3.0)
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import dijkstra

    held = np.flatnonzero(fixed.all(axis=1))
    held = np.intersect1d(held, np.unique(bars))
    if len(held) < 2:
        return None
    sub, inv = np.unique(bars, return_inverse=True)
    inv = inv.reshape(bars.shape)
    g = coo_matrix((L0, (inv[:, 0], inv[:, 1])), shape=(len(sub), len(sub))).tocsr()
    P = nodes[held]
    pick = [int(np.argmax(np.linalg.norm(P - P.mean(axis=0), axis=1)))]
    d = np.linalg.norm(P - P[pick[0]], axis=1)
    while len(pick) < min(max_sources, len(held)):
        pick.append(int(np.argmax(d)))
        d = np.minimum(d, np.linalg.norm(P - P[pick[-1]], axis=1))
    src = held[pick]
    loc = np.searchsorted(sub, src)
    D = dijkstra(g, directed=False, indices=loc)
    tgt = np.searchsorted(sub, held)
    for r, a in enumerate(src):
        path = D[r, tgt]
        dist = np.linalg.norm(nodes[held] - nodes[a], axis=1)
        bad = np.isfinite(path) & (dist > path * (1 + 1e-9))
        if bad.any():
            k = int(np.argmax(bad))
            return int(a), int(held[k]), float(path[k]), float(dist[k])
    return None


class Bars(ConstraintGroup):
    """Length constraints held by augmented-Lagrangian multipliers: a constraint group.

    Constructed as ``Bars(n_nodes, bars=..., bar_length=..., bar_stiffness=...)``
    (:class:`~weingarten.elements.base.Group`).  The driver keeps the multipliers ``tb`` and
    penalties ``kb`` as state (``STATE``); Newton takes the equations c = L - L0 with multipliers mu
    = -t.

    Attributes
    ----------
    bars : numpy.ndarray of int64, shape (m, 2)
        The bars' end nodes i, j.
    bar_length : numpy.ndarray, shape (m,)
        Prescribed lengths L0 (m), > 0.
    bar_stiffness : numpy.ndarray, shape (m,)
        Augmented-Lagrangian penalties kb (N/m); NaN (the default) becomes 100 x the largest q at
        :meth:`finalise`.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.bars import Bars
    >>> g = Bars(2, bars=[[0, 1]], bar_length=1.5)
    >>> g.constraint_values(np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])).tolist()
    [0.5]
    """

    NAME = "bars"
    LABEL = "bar"
    INDEX = ("bars", 2)
    VALUES = {
        "bar_length": (0.0, 0, np.float64, "prescribed length L0 (m), > 0"),
        "bar_stiffness": (
            np.nan,
            0,
            np.float64,
            "augmented-Lagrangian penalty kb (N/m); default 100 x max q",
        ),
    }
    FEATURES = ("bars",)
    ARGS = ("bi", "bj", "L0", "kb", "tb")
    STATE = ("kb", "tb")
    RESULT = {"bar_forces": None, "bar_lengths": None}

    def finalise(self, net):
        """Set the default penalty: kb = 100 x the largest q of the net's springs.

        Only the bars whose kb is NaN are given it; without springs it is 100 N/m (100 x 1).

        Parameters
        ----------
        net : weingarten.net.Net
            The net (its springs' q).

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> kb = [np.nan, 7.0]
        >>> net = wg.Net(np.eye(3), bars=[[0, 1], [1, 2]], bar_length=1.5, bar_stiffness=kb)
        >>> net.group("bars").bar_stiffness.tolist()
        [100.0, 7.0]
        """
        kb = self.bar_stiffness
        if np.any(np.isnan(kb)):
            q = net.q
            self.bar_stiffness = np.where(np.isnan(kb), 100.0 * (q.max() if len(q) else 1.0), kb)

    def validate(self, net):
        """Check the bars and that their lengths can be met.

        Parameters
        ----------
        net : weingarten.net.Net
            The net (its nodes and supports).

        Raises
        ------
        ValueError
            For a bar joining a node to itself, a length L0 or penalty kb that is not finite and >
            0, a bar of zero current length, a bar between fully fixed nodes whose distance is not
            L0, or fixed nodes further apart than the shortest chain of bars between them
            (:func:`bars_cannot_be_met`).

        Examples
        --------
        >>> import weingarten as wg
        >>> net = wg.Net([[0, 0, 0], [2, 0, 0]], bars=[[0, 1]], bar_length=1.0).fix([0, 1])
        >>> net.group("bars").validate(net)
        Traceback (most recent call last):
        ...
        ValueError: bar 0 joins the fixed nodes 0 and 1, 2 m apart, but must be 1 m long: ...
        """
        b = self.bars
        check_pairs("bar", b, self.n_nodes)
        bad = ~(np.isfinite(self.bar_length) & (self.bar_length > 0))
        if bad.any():
            e = int(np.argmax(bad))
            raise ValueError(
                f"bar {e} has length L0 = {self.bar_length[e]} (a bar needs a length > 0 m)"
            )
        bad = ~(np.isfinite(self.bar_stiffness) & (self.bar_stiffness > 0))
        if bad.any():
            e = int(np.argmax(bad))
            raise ValueError(
                f"bar {e} has penalty stiffness {self.bar_stiffness[e]} (needs > 0 N/m)"
            )
        L = np.linalg.norm(net.nodes[b[:, 1]] - net.nodes[b[:, 0]], axis=1)
        if np.any(L == 0):
            e = int(np.argmax(L == 0))
            raise ValueError(
                f"bar {e} has zero current length: nodes {int(b[e, 0])} and {int(b[e, 1])} coincide"
            )
        both = net.fixed[b[:, 0]].all(axis=1) & net.fixed[b[:, 1]].all(axis=1)
        off = both & (np.abs(L - self.bar_length) > 1e-9 * self.bar_length)
        if off.any():
            e = int(np.argmax(off))
            raise ValueError(
                f"bar {e} joins the fixed nodes {int(b[e, 0])} and {int(b[e, 1])}, {L[e]:.6g} m "
                f"apart, but must be {self.bar_length[e]:.6g} m long: the constraint cannot be met"
            )
        far = bars_cannot_be_met(net.nodes, net.fixed, b, self.bar_length)
        if far is not None:
            a, c, path, dist = far
            raise ValueError(
                f"the bars cannot all be met: the fixed nodes {a} and {c} are {dist:.6g} m apart "
                f"but the shortest chain of bars between them is {path:.6g} m long"
            )

    JSON_KEYS = ("bars", "bar_stiffness")

    def to_json(self):
        """Return the bars as the JSON keys ``bars`` (rows [i, j, L0]) and ``bar_stiffness``.

        Returns
        -------
        dict
            ``{"bars": [[i, j, L0], ...], "bar_stiffness": [kb, ...]}``.

        Examples
        --------
        >>> from weingarten.elements.bars import Bars
        >>> Bars(2, bars=[[0, 1]], bar_length=1.5, bar_stiffness=10.0).to_json()
        {'bars': [[0, 1, 1.5]], 'bar_stiffness': [10.0]}
        """
        return {
            "bars": [[int(i), int(j), float(L)] for (i, j), L in zip(self.bars, self.bar_length)],
            "bar_stiffness": self.bar_stiffness.tolist(),
        }

    @classmethod
    def from_json(cls, d, nodes):
        """Return the bars of a net's JSON object (rows [i, j, L0]), or None without any.

        An absent ``bar_stiffness`` leaves kb to its default (NaN, set at :meth:`finalise`).

        Parameters
        ----------
        d : dict
            The net's JSON object.
        nodes : numpy.ndarray, shape (n, 3)
            The net's nodal positions (m) (their number is used).

        Returns
        -------
        Bars or None
            The group, or None when ``bars`` is absent or empty.

        Raises
        ------
        ValueError
            When the rows are not [i, j, L0].

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> g = Bars.from_json({"bars": [[0, 1, 1.5]]}, np.zeros((2, 3)))
        >>> g.bar_length.tolist(), g.bar_stiffness.tolist()
        ([1.5], [nan])
        """
        a = json_rows(d, "bars", "[i, j, L0]")
        if a is None:
            return None
        kb = d.get("bar_stiffness")
        return cls(
            len(nodes),
            bars=a[:, :2],
            bar_length=a[:, 2],
            bar_stiffness=np.nan if kb is None else kb,
        )

    def pack(self):
        """Return the driver's arrays: end nodes, ``L0``, ``kb`` (a copy) and ``tb`` (zeros).

        Returns
        -------
        dict of str to numpy.ndarray
            ``bi``, ``bj``, ``L0`` (m), ``kb`` (N/m) and ``tb`` (N), the last two mutated by the
            driver.

        Examples
        --------
        >>> from weingarten.elements.bars import Bars
        >>> p = Bars(2, bars=[[0, 1]], bar_length=1.5, bar_stiffness=10.0).pack()
        >>> list(p), p["tb"].tolist()
        (['bi', 'bj', 'L0', 'kb', 'tb'], [0.0])
        """
        c = np.ascontiguousarray
        return {
            "bi": c(self.bars[:, 0]),
            "bj": c(self.bars[:, 1]),
            "L0": self.bar_length,
            "kb": self.bar_stiffness.copy(),
            "tb": np.zeros(len(self)),
        }

    @classmethod
    def snippets(cls, features):
        """Return the driver lines of the bars, with the multiplier update at equilibrium.

        Parameters
        ----------
        features : tuple of str
            The net's features (the bars have one code path).

        Returns
        -------
        weingarten.elements.base.Snippets
            Their forces, stiffness and largest force, and in ``outer`` the check of
            :func:`bar_error` against ``tol_len`` that refuses convergence (``ok = False``) and
            calls :func:`bar_update`.

        Examples
        --------
        >>> from weingarten.elements.bars import Bars
        >>> Bars.snippets(("bars",)).outer[1].strip()
        'ok = False'
        """
        return Snippets(
            imports=[
                "from weingarten.elements.bars import bar_forces, "
                "bar_stiffness, bar_max_force, bar_update, bar_error"
            ],
            forces=["    bar_forces(x, bi, bj, L0, kb, tb, f)"],
            stiffness=["    bar_stiffness(x, bi, bj, L0, kb, tb, kd)"],
            maxforce=["    mf = max(mf, bar_max_force(x, bi, bj, L0, kb, tb))"],
            outer=[
                "            if bar_error(x, bi, bj, L0) > tol_len:",
                "                ok = False",
                "                bar_update(x, bi, bj, L0, kb, tb)",
            ],
        )

    def _geometry(self, X):
        d = X[self.bars[:, 1]] - X[self.bars[:, 0]]
        L = np.linalg.norm(d, axis=1)
        return d, L

    def constraint_values(self, X):
        """Return c = L - L0 (m) of each bar at X.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        numpy.ndarray, shape (m,)
            The length errors (m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> X = np.array([[0.0, 0.0, 0.0], [0.0, 2.0, 0.0]])
        >>> Bars(2, bars=[[0, 1]], bar_length=2.5).constraint_values(X).tolist()
        [-0.5]
        """
        return self._geometry(X)[1] - self.bar_length

    def constraint_gradient(self, X):
        """Return dc/dx: -e at node i and e at node j, e the unit vector from i to j.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (m, 3n)
            One row per bar.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> X = np.array([[0.0, 0.0, 0.0], [0.0, 2.0, 0.0]])
        >>> Bars(2, bars=[[0, 1]], bar_length=2.0).constraint_gradient(X).toarray().tolist()
        [[0.0, -1.0, 0.0, 0.0, 1.0, 0.0]]
        """
        d, L = self._geometry(X)
        e = d / L[:, None]
        k = len(self)
        rows = np.repeat(np.arange(k), 6)
        cols = np.concatenate(
            [3 * self.bars[:, [0]] + np.arange(3), 3 * self.bars[:, [1]] + np.arange(3)], 1
        ).ravel()
        vals = np.concatenate([-e, e], 1).ravel()
        return sps.csr_matrix((vals, (rows, cols)), shape=(k, 3 * self.n_nodes))

    def constraint_hessian(self, X, mu):
        """Return sum_b mu_b d^2 L_b / dx^2.

        Its blocks are mu (I - e e^T)/L: the axial stiffness of a member of tension -mu, negated.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        mu : numpy.ndarray, shape (m,)
            The multipliers (N).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 3n)
            The weighted Hessian (N/m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> X = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
        >>> H = Bars(2, bars=[[0, 1]], bar_length=2.0).constraint_hessian(X, np.array([4.0]))
        >>> H.toarray()[2].tolist()
        [0.0, 0.0, 2.0, 0.0, 0.0, -2.0]
        """
        # sum mu_b d2 L_b: blocks (I - e e^T)/L, i.e. the axial stiffness of a member of
        # tension -mu, negated
        return -axial_jacobian(self.n_nodes, self.bars[:, 0], self.bars[:, 1], X, mu, 0.0)

    DERIVATIVES = {"bar_length": "m"}

    def constraint_derivative(self, X, name):
        """Return d c / d L0 = -I (the equations c = L - L0).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m) (not used).
        name : str
            ``"bar_length"``.

        Returns
        -------
        scipy.sparse.csr_matrix, shape (m, m)
            Minus the identity.

        Raises
        ------
        ValueError
            When name is not ``"bar_length"``.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> g = Bars(3, bars=[[0, 1], [1, 2]], bar_length=1.0)
        >>> g.constraint_derivative(np.eye(3), "bar_length").toarray().tolist()
        [[-1.0, 0.0], [0.0, -1.0]]
        """
        if name != "bar_length":
            return super().force_derivative(X, name)
        return -sps.identity(len(self), format="csr")

    def force_derivative(self, X, name):
        """Return d f / d L0: zero, a bar's force is its multiplier's.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m) (not used).
        name : str
            ``"bar_length"``.

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, m)
            Zero.

        Raises
        ------
        ValueError
            When name is not ``"bar_length"``.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> D = Bars(2, bars=[[0, 1]], bar_length=1.0).force_derivative(np.eye(2, 3), "bar_length")
        >>> D.shape, D.nnz
        ((6, 1), 0)
        """
        if name != "bar_length":
            return super().force_derivative(X, name)
        return sps.csr_matrix((3 * self.n_nodes, len(self)))  # a bar's force is its multiplier's

    def constraint_scale(self, X):
        """Return the size of each bar's row: its length L0 (m).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m) (not used).

        Returns
        -------
        numpy.ndarray, shape (m,)
            The prescribed lengths (m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> Bars(2, bars=[[0, 1]], bar_length=1.5).constraint_scale(np.eye(2, 3)).tolist()
        [1.5]
        """
        return self.bar_length

    def constraint_error(self, X):
        """Return the largest relative length error max |L - L0|/L0 at X.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        float
            The error (dimensionless).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> X = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
        >>> round(Bars(2, bars=[[0, 1]], bar_length=1.6).constraint_error(X), 6)
        0.25
        """
        return float((np.abs(self._geometry(X)[1] - self.bar_length) / self.bar_length).max())

    def monitor_error(self, x, packed):
        """Return the largest relative length error during a relaxation (:func:`bar_error`).

        Parameters
        ----------
        x : numpy.ndarray, shape (3n,)
            Flat nodal positions (m).
        packed : dict of str to numpy.ndarray
            The driver's arrays (``bi``, ``bj``, ``L0``).

        Returns
        -------
        float
            The error (dimensionless).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> g = Bars(2, bars=[[0, 1]], bar_length=1.6, bar_stiffness=1.0)
        >>> round(g.monitor_error(np.array([0.0, 0.0, 0.0, 2.0, 0.0, 0.0]), g.pack()), 6)
        0.25
        """
        return float(bar_error(x, packed["bi"], packed["bj"], packed["L0"]))

    def multiplier_fields(self, X, mu):
        """Return the bars' forces -mu (N) and lengths (m) of Newton's multipliers.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        mu : numpy.ndarray, shape (m,)
            The multipliers of the rows c = L - L0.

        Returns
        -------
        dict
            ``bar_forces`` (m,) (N, tension +) and ``bar_lengths`` (m,) (m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> X = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
        >>> r = Bars(2, bars=[[0, 1]], bar_length=2.0).multiplier_fields(X, [-3.0])
        >>> r["bar_forces"].tolist(), r["bar_lengths"].tolist()
        ([3.0], [2.0])
        """
        return {"bar_forces": -np.asarray(mu, float), "bar_lengths": self._geometry(X)[1]}

    def max_force_ref(self, X):
        """Return 0.0: the bars' forces are their multipliers' (:meth:`multiplier_max_force`).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m) (not used).

        Returns
        -------
        float
            0.0.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> Bars(2, bars=[[0, 1]], bar_length=1.0).max_force_ref(np.eye(2, 3))
        0.0
        """
        return 0.0

    def multiplier_max_force(self, X, mu):
        """Return the largest bar force |mu| (N) the multipliers carry.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m) (not used).
        mu : numpy.ndarray, shape (m,)
            The multipliers (N).

        Returns
        -------
        float
            The largest |mu| (N); 0.0 without multipliers.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> g = Bars(3, bars=[[0, 1], [1, 2]], bar_length=1.0)
        >>> g.multiplier_max_force(np.eye(3), np.array([2.0, -5.0]))
        5.0
        """
        return float(np.abs(mu).max()) if len(mu) else 0.0

    def diagnose(self, X, X_start, packed):
        """Return the bar furthest from its length (when off by more than 1e-6), or None.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            The last finite nodal positions (m).
        X_start : numpy.ndarray, shape (n, 3)
            The positions the run started at (m) (not used).
        packed : dict of str to numpy.ndarray
            The driver's arrays (the multipliers ``tb``).

        Returns
        -------
        str or None
            The bar, its length, L0 and its multiplier (N); None when every length is met.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> g = Bars(2, bars=[[0, 1]], bar_length=1.0, bar_stiffness=1.0)
        >>> X = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
        >>> g.diagnose(X, X, g.pack())
        'bar 0 (nodes [0, 1]) is 2 m long for L0 = 1 m with tension 0 N'
        """
        L = self._geometry(X)[1]
        err = np.abs(L - self.bar_length) / self.bar_length
        e = int(np.argmax(err))
        if err[e] > 1e-6:
            return (
                f"bar {e} (nodes {self.bars[e].tolist()}) is {L[e]:.6g} m long for L0 = "
                f"{self.bar_length[e]:.6g} m with tension {packed['tb'][e]:.4g} N"
            )
        return None

    def result_fields(self, X, packed):
        """Return the bars' forces t + kb (L - L0) (N) and lengths (m) after a relaxation.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Final nodal positions (m).
        packed : dict of str to numpy.ndarray or None
            The driver's arrays (``tb``, ``kb``), or None: then {} (Newton's bar forces are its
            multipliers', :meth:`multiplier_fields`).

        Returns
        -------
        dict
            ``bar_forces`` (m,) (N) and ``bar_lengths`` (m,) (m), or {}.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.bars import Bars
        >>> g = Bars(2, bars=[[0, 1]], bar_length=1.5, bar_stiffness=10.0)
        >>> X = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
        >>> g.result_fields(X, g.pack())["bar_forces"].tolist(), g.result_fields(X, None)
        ([5.0], {})
        """
        if packed is None:
            return {}
        L = self._geometry(X)[1]
        return {"bar_forces": packed["tb"] + packed["kb"] * (L - self.bar_length), "bar_lengths": L}
