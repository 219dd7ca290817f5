"""Constant-tension cables (the edge cables of Figure 13).

Each segment i-j carries a tension T_c (N) whatever its length, so nodes slide freely along the
cable: the force on i is T_c (x_j - x_i)/L.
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
    json_rows,
)
from weingarten.elements.springs import check_pairs


@jit
def cable_forces(x, ci, cj, Tc, f):
    """Accumulate the cable forces T_c (x_j - x_i)/L on node i, the opposite on j, into f.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    ci, cj : numpy.ndarray of int64, shape (m,)
        The segments' end nodes.
    Tc : numpy.ndarray, shape (m,)
        The segments' tensions (N).
    f : numpy.ndarray, shape (3n,)
        Flat nodal forces (N), added to in place.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.cables import cable_forces
    >>> x = np.array([0.0, 0.0, 0.0, 3.0, 4.0, 0.0])
    >>> f = np.zeros(6)
    >>> cable_forces(x, np.array([0]), np.array([1]), np.array([10.0]), f)
    >>> np.round(f, 6).tolist()
    [6.0, 8.0, 0.0, -6.0, -8.0, 0.0]
    """
    for e in range(ci.shape[0]):
        i3, j3 = 3 * ci[e], 3 * cj[e]
        dx, dy, dz = x[j3] - x[i3], x[j3 + 1] - x[i3 + 1], x[j3 + 2] - x[i3 + 2]
        add_axial(f, i3, j3, Tc[e] / np.sqrt(dx * dx + dy * dy + dz * dz), dx, dy, dz)


@jit
def cable_stiffness(x, ci, cj, Tc, kd):
    """Add the geometric stiffness of each constant-tension segment at its ends into kd.

    The stiffness T/L of a segment has the row sum 2|T|/L at each end.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    ci, cj : numpy.ndarray of int64, shape (m,)
        The segments' end nodes.
    Tc : numpy.ndarray, shape (m,)
        The segments' tensions (N).
    kd : numpy.ndarray, shape (n,)
        Per-node stiffness bound (N/m), added to in place.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.cables import cable_stiffness
    >>> x = np.array([0.0, 0.0, 0.0, 2.0, 0.0, 0.0])
    >>> kd = np.zeros(2)
    >>> cable_stiffness(x, np.array([0]), np.array([1]), np.array([-3.0]), kd)
    >>> kd.tolist()
    [3.0, 3.0]
    """
    for e in range(ci.shape[0]):
        i3, j3 = 3 * ci[e], 3 * cj[e]
        L = np.sqrt(
            (x[j3] - x[i3]) ** 2 + (x[j3 + 1] - x[i3 + 1]) ** 2 + (x[j3 + 2] - x[i3 + 2]) ** 2
        )
        kk = 2.0 * abs(Tc[e]) / L
        kd[ci[e]] += kk
        kd[cj[e]] += kk


@jit
def cable_max_force(Tc):
    """Return the largest cable tension |T_c|.

    Parameters
    ----------
    Tc : numpy.ndarray, shape (m,)
        The segments' tensions (N).

    Returns
    -------
    float
        The largest |T_c| (N); 0.0 without segments.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.cables import cable_max_force
    >>> cable_max_force(np.array([2.0, -5.0]))
    5.0
    """
    out = 0.0
    for e in range(Tc.shape[0]):
        if abs(Tc[e]) > out:
            out = abs(Tc[e])
    return out


def cable_forces_ref(X, cables, Tc):
    """Return the cable forces (numpy reference of :func:`cable_forces`).

    Parameters
    ----------
    X : array_like, shape (n, 3)
        Nodal positions (m).
    cables : numpy.ndarray of int, shape (m, 2)
        The segments' end nodes i, j.
    Tc : array_like, shape (m,)
        The segments' tensions (N).

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        The nodal forces (N): T_c (x_j - x_i)/L on i, the opposite on j.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.cables import cable_forces_ref
    >>> X = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 4.0]])
    >>> cable_forces_ref(X, np.array([[0, 1]]), [2.0]).tolist()
    [[0.0, 0.0, 2.0], [0.0, 0.0, -2.0]]
    """
    X = np.asarray(X, float)
    d = X[cables[:, 1]] - X[cables[:, 0]]
    t = (np.asarray(Tc, float) / np.linalg.norm(d, axis=1))[:, None] * d
    f = np.zeros_like(X)
    np.add.at(f, cables[:, 0], t)
    np.add.at(f, cables[:, 1], -t)
    return f


class Cables(ForceGroup):
    """Constant-tension cable segments: a force group.

    Constructed as ``Cables(n_nodes, cables=..., cable_tension=...)``
    (:class:`~weingarten.elements.base.Group`).

    Attributes
    ----------
    cables : numpy.ndarray of int64, shape (m, 2)
        The segments' end nodes i, j.
    cable_tension : numpy.ndarray, shape (m,)
        The constant tension T_c (N) of each segment.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.cables import Cables
    >>> g = Cables(2, cables=[[0, 1]], cable_tension=2.0)
    >>> g.forces_ref(np.array([[0.0, 0.0, 0.0], [5.0, 0.0, 0.0]])).tolist()
    [[2.0, 0.0, 0.0], [-2.0, 0.0, 0.0]]
    """

    NAME = "cables"
    LABEL = "cable"
    INDEX = ("cables", 2)
    VALUES = {"cable_tension": (0.0, 0, np.float64, "constant tension T_c (N) of each segment")}
    FEATURES = ("cables",)
    ARGS = ("ci", "cj", "Tc")
    LAPLACIAN = True

    def validate(self, net):
        """Check the segments: distinct end nodes, a length > 0, a finite tension.

        Parameters
        ----------
        net : weingarten.net.Net
            The net (its nodes).

        Raises
        ------
        ValueError
            For a segment joining a node to itself, of zero length, or of a non-finite tension.

        Examples
        --------
        >>> import weingarten as wg
        >>> net = wg.Net([[0, 0, 0], [0, 0, 0]], cables=[[0, 1]], cable_tension=1.0)
        >>> net.group("cables").validate(net)
        Traceback (most recent call last):
        ...
        ValueError: cable 0 has zero length: nodes 0 and 1 coincide
        """
        c = self.cables
        check_pairs("cable", c, self.n_nodes)
        L = np.linalg.norm(net.nodes[c[:, 1]] - net.nodes[c[:, 0]], axis=1)
        if np.any(L == 0):
            e = int(np.argmax(L == 0))
            raise ValueError(
                f"cable {e} has zero length: nodes {int(c[e, 0])} and {int(c[e, 1])} coincide"
            )
        if not np.all(np.isfinite(self.cable_tension)):
            e = int(np.argmax(~np.isfinite(self.cable_tension)))
            raise ValueError(f"cable {e} has a non-finite tension")

    JSON_KEYS = ("cables",)

    def to_json(self):
        """Return the segments as the JSON key ``cables``: rows [i, j, T].

        Returns
        -------
        dict
            ``{"cables": [[i, j, T], ...]}``.

        Examples
        --------
        >>> from weingarten.elements.cables import Cables
        >>> Cables(2, cables=[[0, 1]], cable_tension=2.0).to_json()
        {'cables': [[0, 1, 2.0]]}
        """
        return {
            "cables": [
                [int(i), int(j), float(t)] for (i, j), t in zip(self.cables, self.cable_tension)
            ]
        }

    @classmethod
    def from_json(cls, d, nodes):
        """Return the cables of a net's JSON object (rows [i, j, T]), or None without any.

        Parameters
        ----------
        d : dict
            The net's JSON object.
        nodes : numpy.ndarray, shape (n, 3)
            The net's nodal positions (m) (their number is used).

        Returns
        -------
        Cables or None
            The group, or None when ``cables`` is absent or empty.

        Raises
        ------
        ValueError
            When the rows are not [i, j, T].

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.cables import Cables
        >>> Cables.from_json({"cables": [[0, 1, 2.0]]}, np.zeros((2, 3))).cable_tension.tolist()
        [2.0]
        """
        a = json_rows(d, "cables", "[i, j, T]")
        if a is None:
            return None
        return cls(len(nodes), cables=a[:, :2], cable_tension=a[:, 2])

    def pack(self):
        """Return the driver's arrays: ``ci``, ``cj`` (end nodes) and ``Tc`` (N).

        Returns
        -------
        dict of str to numpy.ndarray
            The arrays of ``ARGS``.

        Examples
        --------
        >>> from weingarten.elements.cables import Cables
        >>> sorted(Cables(2, cables=[[0, 1]], cable_tension=2.0).pack())
        ['Tc', 'ci', 'cj']
        """
        c = np.ascontiguousarray
        return {"ci": c(self.cables[:, 0]), "cj": c(self.cables[:, 1]), "Tc": self.cable_tension}

    @classmethod
    def snippets(cls, features):
        """Return the driver lines of the cables: their forces, stiffness and largest force.

        Parameters
        ----------
        features : tuple of str
            The net's features (the cables have one code path).

        Returns
        -------
        weingarten.elements.base.Snippets
            Calls of :func:`cable_forces`, :func:`cable_stiffness` and :func:`cable_max_force`.

        Examples
        --------
        >>> from weingarten.elements.cables import Cables
        >>> Cables.snippets(("cables",)).maxforce
        ['    mf = max(mf, cable_max_force(Tc))']
        """
        return Snippets(
            imports=[
                "from weingarten.elements.cables import "
                "cable_forces, cable_stiffness, cable_max_force"
            ],
            forces=["    cable_forces(x, ci, cj, Tc, f)"],
            stiffness=["    cable_stiffness(x, ci, cj, Tc, kd)"],
            maxforce=["    mf = max(mf, cable_max_force(Tc))"],
        )

    def forces_ref(self, X):
        """Return the cables' nodal forces at X (:func:`cable_forces_ref`).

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
        >>> from weingarten.elements.cables import Cables
        >>> X = np.array([[0.0, 0.0, 0.0], [0.0, 3.0, 0.0]])
        >>> Cables(2, cables=[[0, 1]], cable_tension=1.5).forces_ref(X).tolist()
        [[0.0, 1.5, 0.0], [0.0, -1.5, 0.0]]
        """
        return cable_forces_ref(X, self.cables, self.cable_tension)

    def jacobian(self, X):
        """Return d f / d x at X: the axial stiffness of members of constant tension.

        :func:`~weingarten.elements.base.axial_jacobian` with dt/dL = 0: (T/L)(I - e e^T) per
        segment.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 3n)
            The Jacobian (N/m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.cables import Cables
        >>> X = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
        >>> J = Cables(2, cables=[[0, 1]], cable_tension=4.0).jacobian(X).toarray()
        >>> [float(J[0, 0]), float(J[1, 1]), float(J[1, 4])]
        [0.0, -2.0, 2.0]
        """
        return axial_jacobian(
            self.n_nodes, self.cables[:, 0], self.cables[:, 1], X, self.cable_tension, 0.0
        )

    DERIVATIVES = {"cable_tension": "N"}

    def force_derivative(self, X, name):
        """Return d f / d T_c: the unit vector (x_j - x_i)/L on node i, its opposite on j.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        name : str
            ``"cable_tension"`` (any other name: the base class's ValueError).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, m)
            One column per segment (N per N).

        Raises
        ------
        ValueError
            When name is not ``"cable_tension"``.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.cables import Cables
        >>> X = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 2.0]])
        >>> g = Cables(2, cables=[[0, 1]], cable_tension=1.0)
        >>> g.force_derivative(X, "cable_tension").toarray().ravel().tolist()
        [0.0, 0.0, 1.0, 0.0, 0.0, -1.0]
        """
        if name != "cable_tension":
            return super().force_derivative(X, name)
        d = X[self.cables[:, 1]] - X[self.cables[:, 0]]
        e = d / np.linalg.norm(d, axis=1)[:, None]
        return element_columns(self.n_nodes, self.cables, np.stack([e, -e], axis=1))

    def max_force_ref(self, X):
        """Return the largest cable tension |T_c| (independent of X).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m) (not used).

        Returns
        -------
        float
            The largest tension (N).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.cables import Cables
        >>> Cables(3, cables=[[0, 1], [1, 2]], cable_tension=[1.0, -4.0]).max_force_ref(np.eye(3))
        4.0
        """
        return float(np.abs(self.cable_tension).max())

    def laplacian_weights(self, X):
        """Return the cables with weights |T| / L (N/m) at X.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        edges : numpy.ndarray of int64, shape (m, 2)
            The segments.
        weights : numpy.ndarray, shape (m,)
            Their |T| / L (N/m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.cables import Cables
        >>> X = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
        >>> e, w = Cables(2, cables=[[0, 1]], cable_tension=3.0).laplacian_weights(X)
        >>> e.tolist(), w.tolist()
        ([[0, 1]], [1.5])
        """
        L = np.linalg.norm(X[self.cables[:, 1]] - X[self.cables[:, 0]], axis=1)
        return self.cables, np.abs(self.cable_tension) / np.maximum(L, 1e-300)
