"""Zero-length springs: a constant tension coefficient q (N/m), so the tension is q L.

The force on node i of spring i-j is q (x_j - x_i) ("Numerical strategy": f = (T/L) dx with T/L
constant).  The product of the principal stresses of a fine net of them is q^2 whatever the
deformation (P = k^2, the claims of ``derivations/springs.py``).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sps

from weingarten._numba import jit
from weingarten.elements.base import ForceGroup, Snippets, element_columns, json_rows


@jit
def _length(x, i3, j3):
    s = 0.0
    for c in range(3):
        d = x[j3 + c] - x[i3 + c]
        s += d * d
    return np.sqrt(s)


@jit
def spring_forces(x, si, sj, q, f):
    """Accumulate the spring forces q (x_j - x_i) on node i, the opposite on j, into f.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    si, sj : numpy.ndarray of int64, shape (m,)
        The springs' end nodes.
    q : numpy.ndarray, shape (m,)
        Tension coefficients (N/m).
    f : numpy.ndarray, shape (3n,)
        Flat nodal forces (N), added to in place.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.springs import spring_forces
    >>> x = np.array([0.0, 0.0, 0.0, 2.0, 0.0, 0.0])
    >>> f = np.zeros(6)
    >>> spring_forces(x, np.array([0]), np.array([1]), np.array([1.5]), f)
    >>> f.tolist()
    [3.0, 0.0, 0.0, -3.0, 0.0, 0.0]
    """
    for e in range(si.shape[0]):
        i3 = 3 * si[e]
        j3 = 3 * sj[e]
        qe = q[e]
        dx = qe * (x[j3] - x[i3])  # unrolled: 14 % faster than a loop over c on the 300^2 grid
        dy = qe * (x[j3 + 1] - x[i3 + 1])
        dz = qe * (x[j3 + 2] - x[i3 + 2])
        f[i3] += dx
        f[i3 + 1] += dy
        f[i3 + 2] += dz
        f[j3] -= dx
        f[j3 + 1] -= dy
        f[j3 + 2] -= dz


@jit
def spring_stiffness(si, sj, q, kd):
    """Add the stiffness |q| of each spring at both its end nodes into kd.

    The driver's masses are m = (dt^2/2) sum q x safety: leapfrog is stable when
    dt^2 lambda_max(M^-1 K) <= 4, and the spring Hessian q [[I, -I], [-I, I]] has Gershgorin row sum
    2 sum q at a node, so m_i >= (dt^2/4) 2 sum q = (dt^2/2) sum q suffices.  A strut (q < 0) is as
    stiff as a tie: the bound takes |q|.

    Parameters
    ----------
    si, sj : numpy.ndarray of int64, shape (m,)
        The springs' end nodes.
    q : numpy.ndarray, shape (m,)
        Tension coefficients (N/m).
    kd : numpy.ndarray, shape (n,)
        Per-node stiffness bound (N/m), added to in place.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.springs import spring_stiffness
    >>> kd = np.zeros(3)
    >>> spring_stiffness(np.array([0, 1]), np.array([1, 2]), np.array([2.0, -3.0]), kd)
    >>> kd.tolist()
    [2.0, 5.0, 3.0]
    """
    for e in range(si.shape[0]):
        kq = abs(q[e])  # a strut (q < 0) is as stiff as a tie: the bound takes |q|
        kd[si[e]] += kq
        kd[sj[e]] += kq


@jit
def spring_max_force(x, si, sj, q):
    """Return the largest spring force |q| L (tension or, for a strut, compression).

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    si, sj : numpy.ndarray of int64, shape (m,)
        The springs' end nodes.
    q : numpy.ndarray, shape (m,)
        Tension coefficients (N/m).

    Returns
    -------
    float
        The largest force (N); 0.0 without springs.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.springs import spring_max_force
    >>> x = np.array([0.0, 0.0, 0.0, 3.0, 4.0, 0.0])
    >>> spring_max_force(x, np.array([0]), np.array([1]), np.array([-2.0]))
    10.0
    """
    out = 0.0
    for e in range(si.shape[0]):
        t = abs(q[e]) * _length(x, 3 * si[e], 3 * sj[e])
        if t > out:
            out = t
    return out


@jit
def spring_lengths(x, si, sj, out):
    """Write the current length of every spring into out (no per-spring temporaries).

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    si, sj : numpy.ndarray of int64, shape (m,)
        The springs' end nodes.
    out : numpy.ndarray, shape (m,)
        The lengths (m), written in place.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.springs import spring_lengths
    >>> x = np.array([0.0, 0.0, 0.0, 3.0, 4.0, 0.0])
    >>> out = np.zeros(1)
    >>> spring_lengths(x, np.array([0]), np.array([1]), out)
    >>> out.tolist()
    [5.0]
    """
    for e in range(si.shape[0]):
        out[e] = _length(x, 3 * si[e], 3 * sj[e])


def spring_forces_ref(x, springs, q):
    """Return the spring forces (numpy reference of :func:`spring_forces`).

    Parameters
    ----------
    x : array_like, shape (n, 3) or (3n,)
        Nodal positions (m).
    springs : numpy.ndarray of int, shape (m, 2)
        The springs' end nodes i, j.
    q : array_like, shape (m,)
        Tension coefficients (N/m).

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        The nodal forces (N): q (x_j - x_i) on i, the opposite on j.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.springs import spring_forces_ref
    >>> x = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
    >>> spring_forces_ref(x, np.array([[0, 1]]), [1.5]).tolist()
    [[3.0, 0.0, 0.0], [-3.0, 0.0, 0.0]]
    """
    x = np.asarray(x, float).reshape(-1, 3)
    d = (x[springs[:, 1]] - x[springs[:, 0]]) * np.asarray(q)[:, None]
    n = len(x)
    f = np.empty_like(x)
    for c in range(3):  # bincount sums in element order, as np.add.at does, several times faster
        f[:, c] = np.bincount(springs[:, 0], d[:, c], minlength=n) - np.bincount(
            springs[:, 1], d[:, c], minlength=n
        )
    return f


def laplacian(n, springs, q) -> sps.csr_matrix:
    """Return the q-weighted graph Laplacian: the stiffness of the springs in each coordinate.

    Parameters
    ----------
    n : int
        The number of nodes.
    springs : numpy.ndarray of int, shape (m, 2)
        The springs' end nodes.
    q : numpy.ndarray, shape (m,)
        Tension coefficients (N/m).

    Returns
    -------
    scipy.sparse.csr_matrix, shape (n, n)
        The Laplacian (N/m): sum of q on the diagonal, -q between the ends of each spring.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.springs import laplacian
    >>> laplacian(3, np.array([[0, 1], [1, 2]]), np.array([2.0, 1.0])).toarray().tolist()
    [[2.0, -2.0, 0.0], [-2.0, 3.0, -1.0], [0.0, -1.0, 1.0]]
    """
    i, j = springs[:, 0], springs[:, 1]
    return sps.csr_matrix(
        (
            np.concatenate([q, q, -q, -q]),
            (np.concatenate([i, j, i, j]), np.concatenate([i, j, j, i])),
        ),
        shape=(n, n),
    )


def check_pairs(label, el, n):
    """Check that no element joins a node to itself.

    Parameters
    ----------
    label : str
        The word for one element in the message (``"spring"``).
    el : numpy.ndarray of int, shape (m, 2)
        The elements' node pairs.
    n : int
        The number of nodes (not used).

    Raises
    ------
    ValueError
        Naming the first element whose two nodes are the same.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.springs import check_pairs
    >>> check_pairs("cable", np.array([[0, 1], [2, 2]]), 3)
    Traceback (most recent call last):
    ...
    ValueError: cable 1 joins node 2 to itself
    """
    self_loop = el[:, 0] == el[:, 1]
    if self_loop.any():
        e = int(np.argmax(self_loop))
        raise ValueError(f"{label} {e} joins node {int(el[e, 0])} to itself")


class Springs(ForceGroup):
    """Zero-length springs of tension coefficient q: a force group.

    Constructed as ``Springs(n_nodes, springs=..., q=...)``
    (:class:`~weingarten.elements.base.Group`); the net's keyword arguments ``springs`` and ``q``
    make one.  Their forces are linear in the positions, with the constant stiffness of the
    q-weighted graph Laplacian.

    Attributes
    ----------
    springs : numpy.ndarray of int64, shape (m, 2)
        The springs' end nodes i, j.
    q : numpy.ndarray, shape (m,)
        Tension coefficients (N/m): > 0 a tie, < 0 a strut (compression).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.springs import Springs
    >>> g = Springs(3, springs=[[0, 1], [1, 2]], q=2.0)
    >>> X = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 2.0, 0.0]])
    >>> g.forces_ref(X).tolist()
    [[2.0, 0.0, 0.0], [-2.0, 4.0, 0.0], [0.0, -4.0, 0.0]]
    """

    NAME = "springs"
    LABEL = "spring"
    INDEX = ("springs", 2)
    VALUES = {
        "q": (0.0, 0, np.float64, "tension coefficient (N/m): > 0 a tie, < 0 a strut (compression)")
    }
    FEATURES = ("springs",)
    ARGS = ("si", "sj", "q")
    LAPLACIAN = True
    RESULT = {"spring_forces": np.zeros(0), "spring_lengths": np.zeros(0)}

    def validate(self, net):
        """Check the springs: distinct end nodes, no two on one pair, q finite and non-zero.

        Parameters
        ----------
        net : weingarten.net.Net
            The net (its nodes: no spring may have zero length).

        Raises
        ------
        ValueError
            For a spring joining a node to itself, two springs joining the same nodes, a non-finite
            or zero q, or coincident end nodes.

        Examples
        --------
        >>> import weingarten as wg
        >>> net = wg.Net([[0, 0, 0], [1, 0, 0]], springs=[[0, 1], [1, 0]], q=1.0)
        >>> net.group("springs").validate(net)
        Traceback (most recent call last):
        ...
        ValueError: springs 0 and 1 both join nodes (0, 1)
        """
        s, q, n = self.springs, self.q, self.n_nodes
        check_pairs("spring", s, n)
        lo, hi = np.minimum(s[:, 0], s[:, 1]), np.maximum(s[:, 0], s[:, 1])
        key = lo * np.int64(n) + hi  # one int64 per node pair (n^2 < 2^63 for n < 3e9)
        order = np.argsort(key, kind="stable")
        ks = key[order]
        dup = ks[1:] == ks[:-1]
        if dup.any():
            a, b = int(order[np.argmax(dup)]), int(order[np.argmax(dup) + 1])
            raise ValueError(
                f"springs {min(a, b)} and {max(a, b)} both join nodes {(int(lo[a]), int(hi[a]))}"
            )
        if not np.all(np.isfinite(q)):
            e = int(np.argmax(~np.isfinite(q)))
            raise ValueError(f"spring {e} has a non-finite tension coefficient q = {q[e]}")
        if np.any(q == 0):
            e = int(np.argmax(q == 0))
            raise ValueError(
                f"spring {e} has tension coefficient q = 0 (a spring of no force: leave it out; q "
                f"> 0 N/m for a tie, q < 0 for a strut)"
            )
        d = net.nodes[s[:, 1]] - net.nodes[s[:, 0]]
        L2 = np.einsum("ij,ij->i", d, d)
        if np.any(L2 == 0):
            e = int(np.argmax(L2 == 0))
            raise ValueError(
                f"spring {e} has zero length: nodes {int(s[e, 0])} and {int(s[e, 1])} coincide"
            )

    JSON_KEYS = ("springs",)

    def to_json(self):
        """Return the springs as the JSON key ``springs``: rows [i, j, q].

        Returns
        -------
        dict
            ``{"springs": [[i, j, q], ...]}``.

        Examples
        --------
        >>> from weingarten.elements.springs import Springs
        >>> Springs(3, springs=[[0, 1], [1, 2]], q=[2.0, 0.5]).to_json()
        {'springs': [[0, 1, 2.0], [1, 2, 0.5]]}
        """
        return {
            "springs": [[int(i), int(j), float(qq)] for (i, j), qq in zip(self.springs, self.q)]
        }

    @classmethod
    def from_json(cls, d, nodes):
        """Return the springs of a net's JSON object (rows [i, j, q]), or None without any.

        Parameters
        ----------
        d : dict
            The net's JSON object.
        nodes : numpy.ndarray, shape (n, 3)
            The net's nodal positions (m) (their number is used).

        Returns
        -------
        Springs or None
            The group, or None when ``springs`` is absent or empty.

        Raises
        ------
        ValueError
            When the rows are not [i, j, q].

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.springs import Springs
        >>> Springs.from_json({"springs": [[0, 1, 2.0]]}, np.zeros((2, 3))).q.tolist()
        [2.0]
        """
        a = json_rows(d, "springs", "[i, j, q]")
        if a is None:
            return None
        return cls(len(nodes), springs=a[:, :2], q=a[:, 2])

    def pack(self):
        """Return the driver's arrays: ``si``, ``sj`` (end nodes) and ``q`` (N/m).

        Returns
        -------
        dict of str to numpy.ndarray
            The arrays of ``ARGS``.

        Examples
        --------
        >>> from weingarten.elements.springs import Springs
        >>> p = Springs(3, springs=[[0, 1], [1, 2]], q=2.0).pack()
        >>> p["si"].tolist(), p["sj"].tolist(), p["q"].tolist()
        ([0, 1], [1, 2], [2.0, 2.0])
        """
        return {
            "si": np.ascontiguousarray(self.springs[:, 0]),
            "sj": np.ascontiguousarray(self.springs[:, 1]),
            "q": self.q,
        }

    @classmethod
    def snippets(cls, features):
        """Return the driver lines of the springs: their forces, stiffness and largest force.

        Parameters
        ----------
        features : tuple of str
            The net's features (the springs have one code path).

        Returns
        -------
        weingarten.elements.base.Snippets
            Calls of :func:`spring_forces`, :func:`spring_stiffness` and :func:`spring_max_force`.

        Examples
        --------
        >>> from weingarten.elements.springs import Springs
        >>> Springs.snippets(("springs",)).stiffness
        ['    spring_stiffness(si, sj, q, kd)']
        """
        return Snippets(
            imports=[
                "from weingarten.elements.springs import "
                "spring_forces, spring_stiffness, spring_max_force"
            ],
            forces=["    spring_forces(x, si, sj, q, f)"],
            stiffness=["    spring_stiffness(si, sj, q, kd)"],
            maxforce=["    mf = max(mf, spring_max_force(x, si, sj, q))"],
        )

    def forces_ref(self, X):
        """Return the springs' nodal forces at X (:func:`spring_forces_ref`).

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
        >>> from weingarten.elements.springs import Springs
        >>> X = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
        >>> Springs(2, springs=[[0, 1]], q=3.0).forces_ref(X).tolist()
        [[0.0, 0.0, 3.0], [0.0, 0.0, -3.0]]
        """
        return spring_forces_ref(X, self.springs, self.q)

    def jacobian(self, X):
        """Return d f / d x = -(L kron I3), L the q-weighted graph Laplacian (:func:`laplacian`).

        The springs' stiffness does not depend on X.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m) (not used).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 3n)
            The Jacobian (N/m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.springs import Springs
        >>> J = Springs(2, springs=[[0, 1]], q=2.0).jacobian(np.zeros((2, 3)))
        >>> J.toarray()[2].tolist()
        [0.0, 0.0, -2.0, 0.0, 0.0, 2.0]
        """
        return -sps.kron(
            laplacian(self.n_nodes, self.springs, self.q), sps.identity(3), format="csr"
        )

    DERIVATIVES = {"q": "N/m"}

    def force_derivative(self, X, name):
        """Return d f / d q_e: x_j - x_i on node i, its opposite on j.

        The force q (x_j - x_i) is linear in q.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        name : str
            ``"q"`` (any other name: the base class's ValueError).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, m)
            One column per spring (N per N/m, i.e. m).

        Raises
        ------
        ValueError
            When name is not ``"q"``.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.springs import Springs
        >>> X = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
        >>> D = Springs(2, springs=[[0, 1]], q=1.0).force_derivative(X, "q")
        >>> D.toarray().ravel().tolist()
        [2.0, 0.0, 0.0, -2.0, 0.0, 0.0]
        """
        if name != "q":
            return super().force_derivative(X, name)
        d = X[self.springs[:, 1]] - X[self.springs[:, 0]]
        return element_columns(self.n_nodes, self.springs, np.stack([d, -d], axis=1))

    def max_force_ref(self, X):
        """Return the largest spring force |q| L at X.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        float
            The largest force (N).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.springs import Springs
        >>> X = np.array([[0.0, 0.0, 0.0], [3.0, 4.0, 0.0]])
        >>> Springs(2, springs=[[0, 1]], q=2.0).max_force_ref(X)
        10.0
        """
        return float(
            (
                np.abs(self.q)
                * np.linalg.norm(X[self.springs[:, 1]] - X[self.springs[:, 0]], axis=1)
            ).max()
        )

    def laplacian_weights(self, X):
        """Return the springs with weights |q| (N/m; struts count by their size).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m) (not used).

        Returns
        -------
        edges : numpy.ndarray of int64, shape (m, 2)
            The springs.
        weights : numpy.ndarray, shape (m,)
            Their |q| (N/m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.springs import Springs
        >>> e, w = Springs(2, springs=[[0, 1]], q=-2.0).laplacian_weights(np.zeros((2, 3)))
        >>> e.tolist(), w.tolist()
        ([[0, 1]], [2.0])
        """
        return self.springs, np.abs(self.q)

    def linear(self) -> bool:
        """Return True: the springs' forces are linear in the positions, of constant stiffness.

        Returns
        -------
        bool
            True.

        Examples
        --------
        >>> from weingarten.elements.springs import Springs
        >>> Springs(2, springs=[[0, 1]], q=1.0).linear()
        True
        """
        return True

    def stiffness_weights(self):
        """Return the springs and their tension coefficients: forces -L X for their Laplacian.

        Returns
        -------
        tuple of numpy.ndarray
            ``(springs (m, 2), q (m,))``, q in N/m (negative for a strut).

        Examples
        --------
        >>> from weingarten.elements.springs import Springs
        >>> e, w = Springs(2, springs=[[0, 1]], q=-2.0).stiffness_weights()
        >>> e.tolist(), w.tolist()
        ([[0, 1]], [-2.0])
        """
        return self.springs, self.q

    def result_fields(self, X, packed):
        """Return the springs' forces q L (N) and lengths L (m) at X.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Final nodal positions (m).
        packed : dict of str to numpy.ndarray or None
            The driver's arrays (the lengths are then computed by :func:`spring_lengths`), or None.

        Returns
        -------
        dict
            ``spring_forces`` (m,) (N) and ``spring_lengths`` (m,) (m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.springs import Springs
        >>> X = np.array([[0.0, 0.0, 0.0], [3.0, 4.0, 0.0]])
        >>> r = Springs(2, springs=[[0, 1]], q=2.0).result_fields(X, None)
        >>> r["spring_forces"].tolist(), r["spring_lengths"].tolist()
        ([10.0], [5.0])
        """
        if packed is None:
            L = np.linalg.norm(X[self.springs[:, 1]] - X[self.springs[:, 0]], axis=1)
        else:
            L = np.zeros(len(self))
            spring_lengths(X.reshape(-1), packed["si"], packed["sj"], L)
        return {"spring_forces": self.q * L, "spring_lengths": L}

    def diagnose(self, X, X_start, packed):
        """Return which spring collapsed (shorter than 1e-9 of its starting length), or None.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            The last finite nodal positions (m).
        X_start : numpy.ndarray, shape (n, 3)
            The positions the run started at (m).
        packed : dict of str to numpy.ndarray
            The driver's arrays (not used).

        Returns
        -------
        str or None
            The first collapsed spring, its lengths and how many collapsed; None when none did.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.springs import Springs
        >>> g = Springs(2, springs=[[0, 1]], q=1.0)
        >>> X0 = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
        >>> g.diagnose(np.zeros((2, 3)), X0, None)
        'spring 0 (nodes [0, 1]) collapsed to 0 m from 1 m (1 springs collapsed)'
        """
        L = np.linalg.norm(X[self.springs[:, 1]] - X[self.springs[:, 0]], axis=1)
        L0 = np.linalg.norm(X_start[self.springs[:, 1]] - X_start[self.springs[:, 0]], axis=1)
        shrunk = L < 1e-9 * L0
        if shrunk.any():
            e = int(np.argmax(shrunk))
            return (
                f"spring {e} (nodes {self.springs[e].tolist()}) collapsed to {L[e]:.3g} m from "
                f"{L0[e]:.3g} m ({int(shrunk.sum())} springs collapsed)"
            )
        return None
