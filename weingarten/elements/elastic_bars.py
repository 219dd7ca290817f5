"""Elastic bars: rest length L0 (m) and axial stiffness EA (N), tension t = EA (L - L0)/L0 (N).

The tension is positive in tension, negative in compression.  The element a user needs to analyse
a form-found structure under other loads: the form-finding elements (zero-length springs, films)
give the shape, elastic bars of the real members' EA and the form-found lengths then carry the new
load.

Stiffness of one bar (its Hessian block): k = (EA/L0) e e^T + (t/L)(I - e e^T) with e the unit
vector along it; its spectral norm is at most EA/L0 + |t|/L, the per-node bound of the driver's
masses.
"""

from __future__ import annotations

import numpy as np

from weingarten._numba import jit
from weingarten.elements._common import add_axial
from weingarten.elements.base import (
    ForceGroup,
    Snippets,
    axial_jacobian,
    element_columns,
    first_bad,
    json_rows,
)
from weingarten.elements.springs import check_pairs


@jit
def _geom(x, i3, j3):
    dx, dy, dz = x[j3] - x[i3], x[j3 + 1] - x[i3 + 1], x[j3 + 2] - x[i3 + 2]
    return dx, dy, dz, np.sqrt(dx * dx + dy * dy + dz * dz)


@jit
def elastic_bar_forces(x, ei, ej, L0, EA, f):
    """Accumulate the forces of tension EA (L - L0)/L0 along each bar into f.

    The force on node i is t (x_j - x_i)/L, the opposite on j.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    ei, ej : numpy.ndarray of int64, shape (m,)
        The bars' end nodes.
    L0 : numpy.ndarray, shape (m,)
        Rest lengths (m).
    EA : numpy.ndarray, shape (m,)
        Axial stiffnesses (N).
    f : numpy.ndarray, shape (3n,)
        Flat nodal forces (N), added to in place.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.elastic_bars import elastic_bar_forces
    >>> x = np.array([0.0, 0.0, 0.0, 2.0, 0.0, 0.0])
    >>> i, j, L0, EA = np.array([0]), np.array([1]), np.array([1.6]), np.array([100.0])
    >>> f = np.zeros(6)
    >>> elastic_bar_forces(x, i, j, L0, EA, f)
    >>> np.round(f, 6).tolist()
    [25.0, 0.0, 0.0, -25.0, 0.0, 0.0]
    """
    for e in range(ei.shape[0]):
        i3, j3 = 3 * ei[e], 3 * ej[e]
        dx, dy, dz, L = _geom(x, i3, j3)
        add_axial(f, i3, j3, EA[e] * (L - L0[e]) / (L0[e] * L), dx, dy, dz)


@jit
def elastic_bar_stiffness(x, ei, ej, L0, EA, kd):
    """Add the per-node bound EA/L0 + |t|/L of each bar's stiffness into kd.

    The bound is the spectral norm of the bar's Hessian block.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    ei, ej : numpy.ndarray of int64, shape (m,)
        The bars' end nodes.
    L0 : numpy.ndarray, shape (m,)
        Rest lengths (m).
    EA : numpy.ndarray, shape (m,)
        Axial stiffnesses (N).
    kd : numpy.ndarray, shape (n,)
        Per-node stiffness bound (N/m), added to in place.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.elastic_bars import elastic_bar_stiffness
    >>> x = np.array([0.0, 0.0, 0.0, 2.0, 0.0, 0.0])
    >>> i, j, L0, EA = np.array([0]), np.array([1]), np.array([1.6]), np.array([100.0])
    >>> kd = np.zeros(2)
    >>> elastic_bar_stiffness(x, i, j, L0, EA, kd)
    >>> np.round(kd, 6).tolist()
    [75.0, 75.0]
    """
    for e in range(ei.shape[0]):
        L = _geom(x, 3 * ei[e], 3 * ej[e])[3]
        kk = EA[e] / L0[e] + abs(EA[e] * (L - L0[e]) / L0[e]) / L
        kd[ei[e]] += kk
        kd[ej[e]] += kk


@jit
def elastic_bar_max_force(x, ei, ej, L0, EA):
    """Return the largest bar force |EA (L - L0)/L0|.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    ei, ej : numpy.ndarray of int64, shape (m,)
        The bars' end nodes.
    L0 : numpy.ndarray, shape (m,)
        Rest lengths (m).
    EA : numpy.ndarray, shape (m,)
        Axial stiffnesses (N).

    Returns
    -------
    float
        The largest force (N); 0.0 without bars.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.elastic_bars import elastic_bar_max_force
    >>> x = np.array([0.0, 0.0, 0.0, 2.0, 0.0, 0.0])
    >>> i, j = np.array([0]), np.array([1])
    >>> round(elastic_bar_max_force(x, i, j, np.array([2.5]), np.array([100.0])), 6)
    20.0
    """
    out = 0.0
    for e in range(ei.shape[0]):
        L = _geom(x, 3 * ei[e], 3 * ej[e])[3]
        v = abs(EA[e] * (L - L0[e]) / L0[e])
        if v > out:
            out = v
    return out


def elastic_bar_forces_ref(X, bars, L0, EA):
    """Return the forces of bars of tension EA (L - L0)/L0 (numpy reference).

    Parameters
    ----------
    X : array_like, shape (n, 3)
        Nodal positions (m).
    bars : numpy.ndarray of int, shape (m, 2)
        The bars' end nodes i, j.
    L0 : array_like, shape (m,)
        Rest lengths (m).
    EA : array_like, shape (m,)
        Axial stiffnesses (N).

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        The nodal forces (N).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.elastic_bars import elastic_bar_forces_ref
    >>> X = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
    >>> np.round(elastic_bar_forces_ref(X, np.array([[0, 1]]), [1.6], [100.0]), 6).tolist()
    [[25.0, 0.0, 0.0], [-25.0, 0.0, 0.0]]
    """
    X = np.asarray(X, float)
    d = X[bars[:, 1]] - X[bars[:, 0]]
    L = np.linalg.norm(d, axis=1)
    t = np.asarray(EA) * (L - np.asarray(L0)) / np.asarray(L0)
    g = (t / L)[:, None] * d
    f = np.zeros_like(X)
    np.add.at(f, bars[:, 0], g)
    np.add.at(f, bars[:, 1], -g)
    return f


class ElasticBars(ForceGroup):
    """Elastic bars of rest length L0 and axial stiffness EA: a force group.

    Constructed as ``ElasticBars(n_nodes, elastic_bars=..., elastic_length=..., elastic_EA=...)``
    (:class:`~weingarten.elements.base.Group`).

    Attributes
    ----------
    elastic_bars : numpy.ndarray of int64, shape (m, 2)
        The bars' end nodes i, j.
    elastic_length : numpy.ndarray, shape (m,)
        Rest lengths L0 (m), > 0.
    elastic_EA : numpy.ndarray, shape (m,)
        Axial stiffnesses EA (N), > 0.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.elastic_bars import ElasticBars
    >>> g = ElasticBars(2, elastic_bars=[[0, 1]], elastic_length=1.6, elastic_EA=100.0)
    >>> np.round(g.tension(np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])), 6).tolist()
    [25.0]
    """

    NAME = "elastic_bars"
    LABEL = "elastic bar"
    INDEX = ("elastic_bars", 2)
    VALUES = {
        "elastic_length": (0.0, 0, np.float64, "rest length L0 (m), > 0"),
        "elastic_EA": (0.0, 0, np.float64, "axial stiffness EA (N), > 0"),
    }
    FEATURES = ("elastic-bars",)
    ARGS = ("ei", "ej", "eL0", "eEA")
    RESULT = {"elastic_bar_forces": np.zeros(0), "elastic_bar_lengths": np.zeros(0)}

    def _lengths(self, X):
        return np.linalg.norm(X[self.elastic_bars[:, 1]] - X[self.elastic_bars[:, 0]], axis=1)

    def tension(self, X):
        """Return the tension t = EA (L - L0)/L0 of each bar at positions X.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        numpy.ndarray, shape (m,)
            The tensions (N), negative in compression.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.elastic_bars import ElasticBars
        >>> g = ElasticBars(2, elastic_bars=[[0, 1]], elastic_length=2.5, elastic_EA=100.0)
        >>> np.round(g.tension(np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])), 6).tolist()
        [-20.0]
        """
        return self.elastic_EA * (self._lengths(X) - self.elastic_length) / self.elastic_length

    def validate(self, net):
        """Check the bars: distinct end nodes, L0 and EA finite and > 0, a length > 0.

        Parameters
        ----------
        net : weingarten.net.Net
            The net (its nodes).

        Raises
        ------
        ValueError
            For a bar joining a node to itself, a rest length or axial stiffness that is not finite
            and > 0, or coincident end nodes.

        Examples
        --------
        >>> import weingarten as wg
        >>> net = wg.Net([[0, 0, 0], [1, 0, 0]], elastic_bars=[[0, 1]], elastic_length=1.0)
        >>> net.group("elastic_bars").validate(net)
        Traceback (most recent call last):
        ...
        ValueError: elastic bar 0 has axial stiffness EA = 0.0 (needs a finite value > 0 N)
        """
        b = self.elastic_bars
        check_pairs("elastic bar", b, self.n_nodes)
        for name, what in (
            ("elastic_length", "rest length L0"),
            ("elastic_EA", "axial stiffness EA"),
        ):
            v = getattr(self, name)
            bad = ~(np.isfinite(v) & (v > 0))
            if bad.any():
                e = first_bad(bad)
                unit = "m" if name == "elastic_length" else "N"
                raise ValueError(
                    f"elastic bar {e} has {what} = {v[e]} (needs a finite value > 0 {unit})"
                )
        L = self._lengths(net.nodes)
        if np.any(L == 0):
            e = int(np.argmax(L == 0))
            raise ValueError(
                f"elastic bar {e} has zero length: nodes {int(b[e, 0])} and {int(b[e, 1])} coincide"
            )

    JSON_KEYS = ("elastic_bars",)

    def to_json(self):
        """Return the bars as the JSON key ``elastic_bars``: rows [i, j, L0, EA].

        Returns
        -------
        dict
            ``{"elastic_bars": [[i, j, L0, EA], ...]}``.

        Examples
        --------
        >>> from weingarten.elements.elastic_bars import ElasticBars
        >>> ElasticBars(2, elastic_bars=[[0, 1]], elastic_length=1.5, elastic_EA=2e5).to_json()
        {'elastic_bars': [[0, 1, 1.5, 200000.0]]}
        """
        return {
            "elastic_bars": [
                [int(i), int(j), float(L), float(k)]
                for (i, j), L, k in zip(self.elastic_bars, self.elastic_length, self.elastic_EA)
            ]
        }

    @classmethod
    def from_json(cls, d, nodes):
        """Return the elastic bars of a net's JSON object, or None without any.

        Parameters
        ----------
        d : dict
            The net's JSON object (rows [i, j, L0, EA] under ``elastic_bars``).
        nodes : numpy.ndarray, shape (n, 3)
            The net's nodal positions (m) (their number is used).

        Returns
        -------
        ElasticBars or None
            The group, or None when ``elastic_bars`` is absent or empty.

        Raises
        ------
        ValueError
            When the rows are not [i, j, L0, EA].

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.elastic_bars import ElasticBars
        >>> g = ElasticBars.from_json({"elastic_bars": [[0, 1, 1.5, 10.0]]}, np.zeros((2, 3)))
        >>> g.elastic_length.tolist(), g.elastic_EA.tolist()
        ([1.5], [10.0])
        """
        a = json_rows(d, "elastic_bars", "[i, j, L0, EA]")
        if a is None:
            return None
        return cls(len(nodes), elastic_bars=a[:, :2], elastic_length=a[:, 2], elastic_EA=a[:, 3])

    def pack(self):
        """Return the driver's arrays: ``ei``, ``ej`` (end nodes), ``eL0`` (m) and ``eEA`` (N).

        Returns
        -------
        dict of str to numpy.ndarray
            The arrays of ``ARGS``.

        Examples
        --------
        >>> from weingarten.elements.elastic_bars import ElasticBars
        >>> list(ElasticBars(2, elastic_bars=[[0, 1]], elastic_length=1.0, elastic_EA=1.0).pack())
        ['ei', 'ej', 'eL0', 'eEA']
        """
        c = np.ascontiguousarray
        return {
            "ei": c(self.elastic_bars[:, 0]),
            "ej": c(self.elastic_bars[:, 1]),
            "eL0": self.elastic_length,
            "eEA": self.elastic_EA,
        }

    @classmethod
    def snippets(cls, features):
        """Return the driver lines of the elastic bars: forces, stiffness, largest force.

        Parameters
        ----------
        features : tuple of str
            The net's features (the elastic bars have one code path).

        Returns
        -------
        weingarten.elements.base.Snippets
            Calls of :func:`elastic_bar_forces`, :func:`elastic_bar_stiffness` and
            :func:`elastic_bar_max_force`.

        Examples
        --------
        >>> from weingarten.elements.elastic_bars import ElasticBars
        >>> ElasticBars.snippets(("elastic-bars",)).forces
        ['    elastic_bar_forces(x, ei, ej, eL0, eEA, f)']
        """
        return Snippets(
            imports=[
                "from weingarten.elements.elastic_bars import elastic_bar_forces, "
                "elastic_bar_stiffness, elastic_bar_max_force"
            ],
            forces=["    elastic_bar_forces(x, ei, ej, eL0, eEA, f)"],
            stiffness=["    elastic_bar_stiffness(x, ei, ej, eL0, eEA, kd)"],
            maxforce=["    mf = max(mf, elastic_bar_max_force(x, ei, ej, eL0, eEA))"],
        )

    def forces_ref(self, X):
        """Return the elastic bars' nodal forces at X (:func:`elastic_bar_forces_ref`).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        numpy.ndarray, shape (n, 3)
            The forces (N).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.elastic_bars import ElasticBars
        >>> g = ElasticBars(2, elastic_bars=[[0, 1]], elastic_length=1.0, elastic_EA=10.0)
        >>> np.round(g.forces_ref(np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 1.5]])), 6).tolist()
        [[0.0, 0.0, 5.0], [0.0, 0.0, -5.0]]
        """
        return elastic_bar_forces_ref(X, self.elastic_bars, self.elastic_length, self.elastic_EA)

    def jacobian(self, X):
        """Return d f / d x at X: the axial stiffness with dt/dL = EA/L0.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 3n)
            The Jacobian (N/m): blocks -k, k as in the module docstring.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.elastic_bars import ElasticBars
        >>> g = ElasticBars(2, elastic_bars=[[0, 1]], elastic_length=1.0, elastic_EA=10.0)
        >>> J = g.jacobian(np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])).toarray()
        >>> [round(float(J[0, 0]), 6), round(float(J[1, 1]), 6)]
        [-10.0, -5.0]
        """
        b = self.elastic_bars
        return axial_jacobian(
            self.n_nodes,
            b[:, 0],
            b[:, 1],
            np.asarray(X, float),
            self.tension(X),
            self.elastic_EA / self.elastic_length,
        )

    DERIVATIVES = {"elastic_length": "m", "elastic_EA": "N"}

    def force_derivative(self, X, name):
        """Return d f / d L0 or d f / d EA of each bar.

        d f / d L0 = -EA L/L0^2 e and d f / d EA = (L - L0)/L0 e on node i (e the unit vector to j),
        the opposite on j (t = EA (L - L0)/L0).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        name : str
            ``"elastic_length"`` or ``"elastic_EA"``.

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, m)
            One column per bar (N/m for L0, N/N for EA).

        Raises
        ------
        ValueError
            When name is neither.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.elastic_bars import ElasticBars
        >>> g = ElasticBars(2, elastic_bars=[[0, 1]], elastic_length=1.0, elastic_EA=10.0)
        >>> X = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
        >>> g.force_derivative(X, "elastic_EA").toarray().ravel().tolist()
        [1.0, 0.0, 0.0, -1.0, 0.0, 0.0]
        """
        if name not in self.DERIVATIVES:
            return super().force_derivative(X, name)
        b = self.elastic_bars
        d = X[b[:, 1]] - X[b[:, 0]]
        L = np.linalg.norm(d, axis=1)
        L0, EA = self.elastic_length, self.elastic_EA
        dt = -EA * L / L0**2 if name == "elastic_length" else (L - L0) / L0
        v = (dt / L)[:, None] * d
        return element_columns(self.n_nodes, b, np.stack([v, -v], axis=1))

    def max_force_ref(self, X):
        """Return the largest bar force |t| at X.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        float
            The largest |EA (L - L0)/L0| (N).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.elastic_bars import ElasticBars
        >>> g = ElasticBars(2, elastic_bars=[[0, 1]], elastic_length=2.5, elastic_EA=100.0)
        >>> round(g.max_force_ref(np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])), 6)
        20.0
        """
        return float(np.abs(self.tension(X)).max())

    def result_fields(self, X, packed):
        """Return the bars' tensions (N) and lengths (m) at X.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Final nodal positions (m).
        packed : dict of str to numpy.ndarray or None
            The driver's arrays, or None (not used).

        Returns
        -------
        dict
            ``elastic_bar_forces`` (m,) (N) and ``elastic_bar_lengths`` (m,) (m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.elastic_bars import ElasticBars
        >>> g = ElasticBars(2, elastic_bars=[[0, 1]], elastic_length=1.0, elastic_EA=10.0)
        >>> r = g.result_fields(np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]]), None)
        >>> r["elastic_bar_forces"].tolist(), r["elastic_bar_lengths"].tolist()
        ([10.0], [2.0])
        """
        return {"elastic_bar_forces": self.tension(X), "elastic_bar_lengths": self._lengths(X)}

    def diagnose(self, X, X_start, packed):
        """Return which bar collapsed (shorter than 1e-6 of its rest length), or None.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            The last finite nodal positions (m).
        X_start : numpy.ndarray, shape (n, 3)
            The positions the run started at (m) (not used).
        packed : dict of str to numpy.ndarray
            The driver's arrays (not used).

        Returns
        -------
        str or None
            The first collapsed bar and its length; None when none collapsed.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.elastic_bars import ElasticBars
        >>> g = ElasticBars(2, elastic_bars=[[0, 1]], elastic_length=1.0, elastic_EA=10.0)
        >>> g.diagnose(np.zeros((2, 3)), None, None)
        'elastic bar 0 (nodes [0, 1]) collapsed to 0 m'
        """
        L = self._lengths(X)
        short = L < 1e-6 * self.elastic_length
        if short.any():
            e = first_bad(short)
            return (
                f"elastic bar {e} (nodes {self.elastic_bars[e].tolist()}) collapsed to {L[e]:.3g} m"
            )
        return None

    def compression_note(self):
        """Return what the elastic bars push with: past their buckling load.

        Returns
        -------
        str
            ``"elastic bars past their buckling (snap-through) load"``.

        Examples
        --------
        >>> from weingarten.elements.elastic_bars import ElasticBars
        >>> g = ElasticBars(2, elastic_bars=[[0, 1]], elastic_length=1.0, elastic_EA=1.0)
        >>> g.compression_note()
        'elastic bars past their buckling (snap-through) load'
        """
        return "elastic bars past their buckling (snap-through) load"
