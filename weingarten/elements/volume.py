"""A prescribed enclosed volume (Appendix D), its pressure the Lagrange multiplier.

"The constraint of constant volume is assured by applying a constant pressure to the surface, the
pressure is simply the Lagrange multiplier."

The triangles (vi, vj, vk), consistently oriented, enclose V = sum x_i . (x_j x x_k)/6.  Each
relaxation step removes from the force its component along g = grad V (over free coordinates); the
removed amount is the pressure p = -(f . g)/(g . g), the multiplier.  After the step one Newton
step on V(x) = V0 along g restores the volume, and the velocity component along g is removed.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sps

from weingarten._numba import jit
from weingarten.elements.base import ReactionGroup, Snippets, as_index_array, check_keys


@jit
def volume_and_gradient(x, vi, vj, vk, im, g):
    """Return the enclosed volume V and write g = grad V, zero at held coordinates.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    vi, vj, vk : numpy.ndarray of int64, shape (t,)
        The enclosing triangles' nodes, consistently oriented.
    im : numpy.ndarray, shape (3n,)
        Inverse masses per coordinate: 0 where held (g is zeroed there).
    g : numpy.ndarray, shape (3n,)
        The gradient (m^2), written in place.

    Returns
    -------
    float
        V (m^3), positive when the triangles' normals point outwards.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.array([0.0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1])
    >>> vi, vj, vk = np.array([0, 0, 0, 1]), np.array([2, 1, 3, 2]), np.array([1, 3, 2, 3])
    >>> from weingarten.elements.volume import volume_and_gradient
    >>> g = np.zeros(12)
    >>> round(volume_and_gradient(x, vi, vj, vk, np.ones(12), g), 6), np.round(g[3:6], 6).tolist()
    (0.166667, [0.166667, 0.0, 0.0])
    """
    for a in range(g.shape[0]):
        g[a] = 0.0
    V = 0.0
    for e in range(vi.shape[0]):
        i3, j3, k3 = 3 * vi[e], 3 * vj[e], 3 * vk[e]
        for p3, q3, r3 in ((i3, j3, k3), (j3, k3, i3), (k3, i3, j3)):
            cx = x[q3 + 1] * x[r3 + 2] - x[q3 + 2] * x[r3 + 1]
            cy = x[q3 + 2] * x[r3] - x[q3] * x[r3 + 2]
            cz = x[q3] * x[r3 + 1] - x[q3 + 1] * x[r3]
            g[p3] += cx / 6.0
            g[p3 + 1] += cy / 6.0
            g[p3 + 2] += cz / 6.0
        V += (
            x[i3] * (x[j3 + 1] * x[k3 + 2] - x[j3 + 2] * x[k3 + 1])
            + x[i3 + 1] * (x[j3 + 2] * x[k3] - x[j3] * x[k3 + 2])
            + x[i3 + 2] * (x[j3] * x[k3 + 1] - x[j3 + 1] * x[k3])
        ) / 6.0
    for a in range(g.shape[0]):
        if im[a] == 0.0:
            g[a] = 0.0
    return V


@jit
def volume_project_forces(x, vi, vj, vk, im, g, f):
    """Remove from f its component along grad V and return the multiplier p.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    vi, vj, vk : numpy.ndarray of int64, shape (t,)
        The enclosing triangles' nodes, consistently oriented.
    im : numpy.ndarray, shape (3n,)
        Inverse masses per coordinate, 0 where held.
    g : numpy.ndarray, shape (3n,)
        Scratch for grad V.
    f : numpy.ndarray, shape (3n,)
        Flat nodal forces (N), projected in place.

    Returns
    -------
    float
        The pressure p = -(f . g)/(g . g) (N/m^2).

    Examples
    --------
    >>> import numpy as np
    >>> x = np.array([0.0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1])
    >>> vi, vj, vk = np.array([0, 0, 0, 1]), np.array([2, 1, 3, 2]), np.array([1, 3, 2, 3])
    >>> from weingarten.elements.volume import volume_project_forces
    >>> f = np.zeros(12)
    >>> f[3] = 1.0
    >>> p = volume_project_forces(x, vi, vj, vk, np.ones(12), np.zeros(12), f)
    >>> round(p, 6), round(float(f[3]), 6)
    (-1.0, 0.833333)
    """
    volume_and_gradient(x, vi, vj, vk, im, g)
    fg = 0.0
    gg = 0.0
    for a in range(g.shape[0]):
        fg += f[a] * g[a]
        gg += g[a] * g[a]
    lam = fg / gg
    for a in range(g.shape[0]):
        f[a] -= lam * g[a]
    return -lam


@jit
def volume_correct(x, v, vi, vj, vk, V0, im, g):
    """Take one Newton step on V(x) = V0 along g and remove the velocity's component along g.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m), corrected in place.
    v : numpy.ndarray, shape (3n,)
        Flat nodal velocities (m/s), projected in place.
    vi, vj, vk : numpy.ndarray of int64, shape (t,)
        The enclosing triangles' nodes, consistently oriented.
    V0 : float
        The target volume (m^3).
    im : numpy.ndarray, shape (3n,)
        Inverse masses per coordinate, 0 where held.
    g : numpy.ndarray, shape (3n,)
        Scratch for grad V.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.array([0.0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1])
    >>> vi, vj, vk = np.array([0, 0, 0, 1]), np.array([2, 1, 3, 2]), np.array([1, 3, 2, 3])
    >>> from weingarten.elements.volume import volume_and_gradient, volume_correct
    >>> v, g = np.zeros(12), np.zeros(12)
    >>> volume_correct(x, v, vi, vj, vk, 0.17, np.ones(12), g)
    >>> round(volume_and_gradient(x, vi, vj, vk, np.ones(12), g), 5)
    0.17
    """
    V = volume_and_gradient(x, vi, vj, vk, im, g)
    gg = 0.0
    vg = 0.0
    for a in range(g.shape[0]):
        gg += g[a] * g[a]
        vg += v[a] * g[a]
    s = (V0 - V) / gg
    for a in range(g.shape[0]):
        x[a] += s * g[a]
        v[a] -= vg / gg * g[a]


def volume_ref(X, tris):
    """Return the volume V = sum x_i . (x_j x x_k)/6 enclosed by the triangles (numpy reference).

    Parameters
    ----------
    X : array_like, shape (n, 3)
        Nodal positions (m).
    tris : numpy.ndarray of int, shape (t, 3)
        The enclosing triangles, consistently oriented.

    Returns
    -------
    float
        V (m^3).

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]])
    >>> tris = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> from weingarten.elements.volume import volume_ref
    >>> round(volume_ref(X, tris), 6)
    0.166667
    """
    X = np.asarray(X, float)
    return float(
        np.einsum("ij,ij->i", X[tris[:, 0]], np.cross(X[tris[:, 1]], X[tris[:, 2]])).sum() / 6.0
    )


def volume_gradient_ref(X, tris):
    """Return grad V of V = sum x_i . (x_j x x_k)/6 (numpy reference).

    Parameters
    ----------
    X : array_like, shape (n, 3)
        Nodal positions (m).
    tris : numpy.ndarray of int, shape (t, 3)
        The enclosing triangles.

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        The gradient (m^2).

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]])
    >>> tris = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> from weingarten.elements.volume import volume_gradient_ref
    >>> (np.round(volume_gradient_ref(X, tris)[:2], 6) + 0.0).tolist()
    [[-0.166667, -0.166667, -0.166667], [0.166667, 0.0, 0.0]]
    """
    X = np.asarray(X, float)
    g = np.zeros_like(X)
    for a, b, c in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        np.add.at(g, tris[:, a], np.cross(X[tris[:, b]], X[tris[:, c]]) / 6)
    return g


def _skew(v):
    """Return [v]_x (k, 3, 3): [v]_x u = v x u."""
    z = np.zeros(len(v))
    return np.stack(
        [
            np.stack([z, -v[:, 2], v[:, 1]], 1),
            np.stack([v[:, 2], z, -v[:, 0]], 1),
            np.stack([-v[:, 1], v[:, 0], z], 1),
        ],
        1,
    )


def volume_hessian_ref(X, tris):
    """Return d^2 V / dx^2: d/dx_j of (x_j x x_k)/6 = -[x_k]_x / 6 for each cyclic (i, j, k).

    Parameters
    ----------
    X : array_like, shape (n, 3)
        Nodal positions (m).
    tris : numpy.ndarray of int, shape (t, 3)
        The enclosing triangles.

    Returns
    -------
    scipy.sparse.csr_matrix, shape (3n, 3n)
        The Hessian (m).

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]])
    >>> tris = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> from weingarten.elements.volume import volume_hessian_ref
    >>> H = volume_hessian_ref(X, tris)
    >>> bool(abs(H - H.T).max() < 1e-12), H.shape
    (True, (12, 12))
    """
    n = len(X)
    rows, cols, vals = [], [], []
    for a, b, c in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        # d g_a / d x_b = -[x_c]_x / 6 and d g_a / d x_c = [x_b]_x / 6
        for other, third, sign in ((b, c, -1.0), (c, b, 1.0)):
            B = sign * _skew(X[tris[:, third]]) / 6.0
            r = (
                3 * tris[:, a][:, None, None]
                + np.arange(3)[None, :, None]
                + 0 * np.arange(3)[None, None, :]
            )
            cc = (
                3 * tris[:, other][:, None, None]
                + np.arange(3)[None, None, :]
                + 0 * np.arange(3)[None, :, None]
            )
            rows.append(r.ravel())
            cols.append(cc.ravel())
            vals.append(B.ravel())
    return sps.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(3 * n, 3 * n)
    )


class Volume(ReactionGroup):
    """A prescribed volume enclosed by triangles, its multiplier the pressure: a reaction group.

    Usually built by ``Net.enclose_volume(triangles, target)`` (:meth:`enclose`); constructed as
    ``Volume(n_nodes, volume_triangles=..., volume_target=...)``
    (:class:`~weingarten.elements.base.Group`).  The triangles that enclose it are elements of their
    own: the volume adds no edges.

    Attributes
    ----------
    volume_triangles : numpy.ndarray of int64, shape (t, 3)
        The enclosing triangles, consistently oriented.
    volume_target : float or None
        The prescribed volume V0 (m^3); None: no constraint.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.volume import Volume
    >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]])
    >>> g = Volume.enclose(4, X, [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]], target=0.2)
    >>> round(float(g.constraint_values(X)[0]), 6)
    -0.033333
    """

    NAME = "volume"
    LABEL = "volume triangle"
    INDEX = ("volume_triangles", 3)
    PARAMS = {"volume_target": None}
    FEATURES = ("volume",)
    ARGS = ("vi", "vj", "vk", "vol", "g")
    PROJECT_WRITES = ("g",)
    RESULT = {"pressure": None}

    def _params(self, params):
        if "volume_target" in params:
            v = params["volume_target"]
            self.volume_target = None if v is None else float(v)

    def features(self):
        """Return the volume's feature when a target is set, else ().

        Returns
        -------
        tuple of str
            ``("volume",)`` or ().

        Examples
        --------
        >>> from weingarten.elements.volume import Volume
        >>> Volume(4, volume_triangles=[[1, 2, 3]]).features()
        ()
        """
        return self.FEATURES if self.volume_target is not None else ()

    def check_range(self, n):
        """Check that every node index of the triangles lies in 0..n-1.

        Parameters
        ----------
        n : int
            The number of nodes of the net.

        Raises
        ------
        ValueError
            Naming the first triangle that refers to a node out of range.

        Examples
        --------
        >>> from weingarten.elements.volume import Volume
        >>> Volume(4, volume_triangles=[[1, 2, 7]], volume_target=1.0).check_range(4)
        Traceback (most recent call last):
        ...
        ValueError: volume triangle 0 refers to a node out of range
        """
        vt = self.volume_triangles
        out = (vt < 0) | (vt >= n)
        if out.any():
            raise ValueError(
                f"volume triangle {int(np.argmax(out.any(axis=1)))} refers to a node out of range"
            )

    def validate(self, net):
        """Check the target and that something can change the volume.

        Parameters
        ----------
        net : weingarten.net.Net
            The net (its nodes and supports).

        Raises
        ------
        ValueError
            When triangles are given but no target, the target is not finite and non-zero, a target
            is given but no triangles, or every node of the triangles is held (the pressure would be
            undetermined).

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]
        >>> T = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
        >>> net = wg.Net(X, triangles=T).enclose_volume().fix([0, 1, 2, 3])
        >>> net.group("volume").validate(net)
        Traceback (most recent call last):
        ...
        ValueError: volume: every node of the enclosing triangles is held, so nothing can change ...
        """
        if self.volume_target is None:
            raise ValueError(
                "volume: triangles are given but no target volume (use Net.enclose_volume)"
            )
        if not (np.isfinite(self.volume_target) and self.volume_target != 0):
            raise ValueError(
                f"volume: the target volume must be finite and non-zero, got {self.volume_target}"
            )
        vt = self.volume_triangles
        if not len(vt):
            raise ValueError("volume: a target volume is given but no triangles enclose it")
        g = volume_gradient_ref(net.nodes, vt)
        if not np.any((g != 0) & ~net.fixed):
            raise ValueError(
                "volume: every node of the enclosing triangles is held, so nothing can change the "
                "volume (the pressure would be undetermined)"
            )

    def edges(self):
        """Return no node pairs: the triangles that enclose the volume are elements of their own.

        Returns
        -------
        numpy.ndarray of int64, shape (0, 2)
            Empty.

        Examples
        --------
        >>> from weingarten.elements.volume import Volume
        >>> Volume(4, volume_triangles=[[1, 2, 3]], volume_target=1.0).edges().shape
        (0, 2)
        """
        return np.zeros((0, 2), np.int64)  # the triangles that enclose it are elements of their own

    @classmethod
    def enclose(cls, n_nodes, nodes, triangles, target=None):
        """Return the group prescribing the volume enclosed by the triangles.

        Parameters
        ----------
        n_nodes : int
            The number of nodes of the net.
        nodes : numpy.ndarray, shape (n, 3)
            Nodal positions (m) (the default target is their current volume).
        triangles : array_like of int, shape (t, 3)
            The enclosing triangles, consistently oriented.
        target : float, optional
            The volume V0 (m^3); default the current one.

        Returns
        -------
        Volume
            The group.

        Raises
        ------
        ValueError
            Without triangles, or when the target is not finite and non-zero.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.volume import Volume
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]])
        >>> g = Volume.enclose(4, X, [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
        >>> round(g.volume_target, 6)
        0.166667
        """
        tri = as_index_array("volume triangles", triangles, 3)
        if len(tri) == 0:
            raise ValueError("enclose_volume: no triangles enclose the volume")
        V = volume_ref(nodes, tri) if target is None else float(target)
        if not np.isfinite(V) or V == 0:
            raise ValueError(
                f"enclose_volume: the target volume must be finite and non-zero, got {V}"
            )
        return cls(n_nodes, volume_triangles=tri, volume_target=V)

    JSON_KEYS = ("volume",)

    def to_json(self):
        """Return the JSON key ``volume``: the triangles and the target.

        Returns
        -------
        dict
            ``{"volume": {"triangles": [[i, j, k], ...], "target": V0}}``.

        Examples
        --------
        >>> from weingarten.elements.volume import Volume
        >>> Volume(4, volume_triangles=[[1, 2, 3]], volume_target=1.0).to_json()
        {'volume': {'triangles': [[1, 2, 3]], 'target': 1.0}}
        """
        target = None if self.volume_target is None else float(self.volume_target)
        return {"volume": {"triangles": self.volume_triangles.tolist(), "target": target}}

    @classmethod
    def from_json(cls, d, nodes):
        """Return the volume of a net's JSON object, or None without the key ``volume``.

        Parameters
        ----------
        d : dict
            The net's JSON object: ``volume`` is ``{"triangles": [[i, j, k], ...] or "all",
            "target": V0}`` ("all", the default: the net's ``triangles``; no target: the current
            volume).
        nodes : numpy.ndarray, shape (n, 3)
            The net's nodal positions (m).

        Returns
        -------
        Volume or None
            The group, or None.

        Raises
        ------
        ValueError
            When ``volume`` is not such a dict (an unknown key, triangles neither a list nor "all"),
            or as :meth:`enclose`.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.volume import Volume
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]])
        >>> T = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
        >>> round(Volume.from_json({"triangles": T, "volume": {}}, X).volume_target, 6)
        0.166667
        """
        if "volume" not in d:
            return None
        vol = d["volume"]
        if not isinstance(vol, dict):
            raise ValueError(
                "volume: expected {'triangles': [[i, j, k], ...] or 'all', 'target': V0}"
            )
        check_keys(vol, ("triangles", "target"), "volume: ")
        tri = vol.get("triangles", "all")
        if isinstance(tri, str):
            if tri != "all":
                raise ValueError(f"volume: triangles must be a list or 'all', got {tri!r}")
            tri = d.get("triangles", [])
        return cls.enclose(len(nodes), nodes, tri, vol.get("target"))

    def pack(self):
        """Return the driver's arrays: the triangles, ``vol`` = [V0, pressure], ``g`` (scratch).

        Returns
        -------
        dict of str to numpy.ndarray
            ``vi``, ``vj``, ``vk``, ``vol`` (2,) (m^3, N/m^2: the driver writes the pressure) and
            ``g`` (3n,).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.volume import Volume
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]])
        >>> tris = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
        >>> g = Volume.enclose(4, X, tris, target=0.2)
        >>> p = g.pack()
        >>> list(p), p["vol"].tolist()
        (['vi', 'vj', 'vk', 'vol', 'g'], [0.2, 0.0])
        """
        c = np.ascontiguousarray
        vt = self.volume_triangles
        return {
            "vi": c(vt[:, 0]),
            "vj": c(vt[:, 1]),
            "vk": c(vt[:, 2]),
            "vol": np.array([self.volume_target, 0.0]),
            "g": np.zeros(3 * self.n_nodes),
        }

    @classmethod
    def snippets(cls, features):
        """Return the driver lines: the projection (writing the pressure) and the correction.

        Parameters
        ----------
        features : tuple of str
            The net's features (the volume has one code path).

        Returns
        -------
        weingarten.elements.base.Snippets
            Calls of :func:`volume_project_forces` and :func:`volume_correct`.

        Examples
        --------
        >>> from weingarten.elements.volume import Volume
        >>> Volume.snippets(("volume",)).project
        ['        vol[1] = volume_project_forces(x, vi, vj, vk, im, g, f)']
        """
        return Snippets(
            imports=[
                "from weingarten.elements.volume import volume_project_forces, volume_correct"
            ],
            project=["        vol[1] = volume_project_forces(x, vi, vj, vk, im, g, f)"],
            correct=["        volume_correct(x, v, vi, vj, vk, vol[0], im, g)"],
        )

    def project_final(self, x, f, packed, im):
        """Remove the pressure's force from f at the returned state; return the pressure.

        Parameters
        ----------
        x : numpy.ndarray, shape (3n,)
            Flat nodal positions (m).
        f : numpy.ndarray, shape (3n,)
            Flat total nodal forces (N), projected in place.
        packed : dict of str to numpy.ndarray
            The driver's arrays (``g`` is written).
        im : numpy.ndarray, shape (3n,)
            Inverse masses per coordinate, 0 where held.

        Returns
        -------
        dict
            ``pressure`` (N/m^2), the multiplier (:func:`volume_project_forces`).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.volume import Volume
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]])
        >>> tris = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
        >>> g = Volume.enclose(4, X, tris, target=0.2)
        >>> f = np.zeros(12)
        >>> f[3] = 1.0
        >>> g.project_final(X.ravel(), f, g.pack(), np.ones(12))
        {'pressure': -1.0}
        """
        return {
            "pressure": float(
                volume_project_forces(
                    x, packed["vi"], packed["vj"], packed["vk"], im, packed["g"], f
                )
            )
        }

    # ---------------------------------------------------- Newton: c = V - V0, multiplier = pressure

    def constraint_values(self, X):
        """Return c = V - V0 (m^3).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        numpy.ndarray, shape (1,)
            The volume error (m^3).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.volume import Volume
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]])
        >>> tris = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
        >>> g = Volume.enclose(4, X, tris, target=0.2)
        >>> np.round(g.constraint_values(X), 6).tolist()
        [-0.033333]
        """
        return np.array([volume_ref(X, self.volume_triangles) - self.volume_target])

    def constraint_gradient(self, X):
        """Return dc/dx = grad V as one row.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (1, 3n)
            The gradient (m^2).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.volume import Volume
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]])
        >>> tris = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
        >>> g = Volume.enclose(4, X, tris, target=0.2)
        >>> np.round(g.constraint_gradient(X).toarray()[0, 3:6], 6).tolist()
        [0.166667, 0.0, 0.0]
        """
        return sps.csr_matrix(volume_gradient_ref(X, self.volume_triangles).reshape(1, -1))

    def constraint_hessian(self, X, mu):
        """Return mu d^2 V / dx^2 (:func:`volume_hessian_ref`).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        mu : numpy.ndarray, shape (1,)
            The multiplier (the pressure, N/m^2).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 3n)
            The weighted Hessian (N/m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.volume import Volume
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]])
        >>> tris = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
        >>> g = Volume.enclose(4, X, tris, target=0.2)
        >>> g.constraint_hessian(X, np.array([2.0])).shape
        (12, 12)
        """
        return float(mu[0]) * volume_hessian_ref(X, self.volume_triangles)

    DERIVATIVES = {"volume_target": "m^3"}

    def constraint_derivative(self, X, name):
        """Return d c / d V0 = -1 (c = V - V0).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m) (not used).
        name : str
            ``"volume_target"``.

        Returns
        -------
        scipy.sparse.csr_matrix, shape (1, 1)
            [[-1]].

        Raises
        ------
        ValueError
            When name is not ``"volume_target"``.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.volume import Volume
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]])
        >>> tris = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
        >>> g = Volume.enclose(4, X, tris, target=0.2)
        >>> g.constraint_derivative(X, "volume_target").toarray().tolist()
        [[-1.0]]
        """
        if name != "volume_target":
            return super().force_derivative(X, name)
        return sps.csr_matrix(np.array([[-1.0]]))

    def force_derivative(self, X, name):
        """Return d f / d V0: zero, the volume's force is its multiplier's.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m) (not used).
        name : str
            ``"volume_target"``.

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 1)
            Zero.

        Raises
        ------
        ValueError
            When name is not ``"volume_target"``.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.volume import Volume
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]])
        >>> tris = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
        >>> g = Volume.enclose(4, X, tris, target=0.2)
        >>> g.force_derivative(X, "volume_target").shape
        (12, 1)
        """
        if name != "volume_target":
            return super().force_derivative(X, name)
        return sps.csr_matrix((3 * self.n_nodes, 1))

    def field_values(self, name):
        """Return the field's values; the target as [V0] (m^3).

        Parameters
        ----------
        name : str
            ``"volume_target"`` (another name: as the base class).

        Returns
        -------
        numpy.ndarray, shape (1,)
            The values.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.volume import Volume
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]])
        >>> tris = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
        >>> g = Volume.enclose(4, X, tris, target=0.2)
        >>> g.field_values("volume_target").tolist()
        [0.2]
        """
        return (
            np.array([float(self.volume_target)])
            if name == "volume_target"
            else super().field_values(name)
        )

    def set_field_values(self, name, values):
        """Set a field; the target from the first value.

        Parameters
        ----------
        name : str
            ``"volume_target"`` (another name: as the base class).
        values : array_like
            The new values (m^3).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.volume import Volume
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]])
        >>> tris = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
        >>> g = Volume.enclose(4, X, tris, target=0.2)
        >>> g.set_field_values("volume_target", [0.3])
        >>> g.volume_target
        0.3
        """
        if name == "volume_target":
            self._params({"volume_target": float(np.asarray(values).reshape(-1)[0])})
        else:
            super().set_field_values(name, values)

    def constraint_scale(self, X):
        """Return the size of the row: |V0| (m^3).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m) (not used).

        Returns
        -------
        numpy.ndarray, shape (1,)
            [|V0|].

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.volume import Volume
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]])
        >>> tris = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
        >>> g = Volume.enclose(4, X, tris, target=0.2)
        >>> g.constraint_scale(X).tolist()
        [0.2]
        """
        return np.array([abs(self.volume_target)])

    def constraint_error(self, X):
        """Return the relative volume error |V - V0| / |V0|.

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
        >>> from weingarten.elements.volume import Volume
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]])
        >>> tris = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
        >>> g = Volume.enclose(4, X, tris, target=0.2)
        >>> round(g.constraint_error(X), 6)
        0.166667
        """
        return abs(volume_ref(X, self.volume_triangles) - self.volume_target) / abs(
            self.volume_target
        )

    def multiplier_fields(self, X, mu):
        """Return the pressure: Newton's multiplier of the volume row (N/m^2).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m) (not used).
        mu : numpy.ndarray, shape (1,)
            The multiplier.

        Returns
        -------
        dict
            ``pressure`` (float, N/m^2).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.volume import Volume
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]])
        >>> tris = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
        >>> g = Volume.enclose(4, X, tris, target=0.2)
        >>> g.multiplier_fields(X, np.array([1.5]))
        {'pressure': 1.5}
        """
        return {"pressure": float(mu[0])}
