"""Nodes sliding on surfaces and lines (Figure 16).

"If a minimal surface or soap film is bounded by a rigid surface, it slides sideways so that it is
normal to the surfaces."

Each entry holds one node on one surface of a named kind (:data:`KINDS`): a plane n.x = d, a sphere
|x - c| = rho, or a line x = p + s d.  A node may have several entries (e.g. two planes); they are
sorted by node.  Each relaxation step removes from the node's force its components along the
(orthonormalised) normals of its entries -- the reaction -- and after the step re-projects the node
onto its surfaces and removes the normal part of its velocity.  A kind is a code, its parameters
(six floats, unused ones 0) and its geometry, written once below for numba (``_normals``,
``_correct_entry``) and once for numpy (:class:`Kind`); a new kind (a curve) adds a branch to each.

The kernels take the entries as flat arrays: ``kn`` (k,) their nodes (sorted), ``kt`` (k,) their
kinds' codes, ``kp`` (6k,) their parameters, ``kr`` (k,) their reactions (N).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps

from weingarten._numba import jit
from weingarten.elements._common import line_normals
from weingarten.elements.base import (
    ReactionGroup,
    Snippets,
    as_float_array,
    check_keys,
    first_bad,
    point_rows_gradient,
)

PLANE, SPHERE, LINE = 0, 1, 2
WIDTH = 6  # parameters per entry


@jit
def _normals(x, i3, t, kp, e):
    """Return (count, n1, n2): the unit normals of entry e at its node.

    A plane and a sphere have one (n2 is then 0), a line two.
    """
    b = WIDTH * e
    if t == PLANE:
        return 1, kp[b], kp[b + 1], kp[b + 2], 0.0, 0.0, 0.0
    if t == SPHERE:
        dx, dy, dz = x[i3] - kp[b], x[i3 + 1] - kp[b + 1], x[i3 + 2] - kp[b + 2]
        r = np.sqrt(dx * dx + dy * dy + dz * dz)
        return 1, dx / r, dy / r, dz / r, 0.0, 0.0, 0.0
    n1x, n1y, n1z, n2x, n2y, n2z = line_normals(kp[b + 3], kp[b + 4], kp[b + 5])
    return 2, n1x, n1y, n1z, n2x, n2y, n2z


@jit
def _correct_entry(x, i3, t, kp, e):
    """Move the node onto the surface of entry e (closest point)."""
    b = WIDTH * e
    if t == PLANE:
        d = kp[b] * x[i3] + kp[b + 1] * x[i3 + 1] + kp[b + 2] * x[i3 + 2] - kp[b + 3]
        for c in range(3):
            x[i3 + c] -= d * kp[b + c]
    elif t == SPHERE:
        dx, dy, dz = x[i3] - kp[b], x[i3 + 1] - kp[b + 1], x[i3 + 2] - kp[b + 2]
        s = kp[b + 3] / np.sqrt(dx * dx + dy * dy + dz * dz)
        x[i3] = kp[b] + s * dx
        x[i3 + 1] = kp[b + 1] + s * dy
        x[i3 + 2] = kp[b + 2] + s * dz
    else:
        s = 0.0
        for c in range(3):
            s += (x[i3 + c] - kp[b + c]) * kp[b + 3 + c]
        for c in range(3):
            x[i3 + c] = kp[b + c] + s * kp[b + 3 + c]


@jit
def _project_vec(x, vec, kn, kt, kp, start, stop, kr):
    """Remove from vec[3i:3i+3] its components along node i's orthonormalised normals.

    The entries are start..stop-1; when kr has entries, kr[e] receives the size of vec's component
    along entry e's first normal (its reaction, before anything is removed).
    """
    i3 = 3 * kn[start]
    u = np.zeros((3, 3))
    m = 0
    for e in range(start, stop):
        cnt, ax, ay, az, bx, by, bz = _normals(x, i3, kt[e], kp, e)
        if kr.shape[0] > 0:
            kr[e] = abs(vec[i3] * ax + vec[i3 + 1] * ay + vec[i3 + 2] * az)
        for k in range(cnt):
            nx, ny, nz = (ax, ay, az) if k == 0 else (bx, by, bz)
            for a in range(m):  # Gram-Schmidt against the previous normals
                d = nx * u[a, 0] + ny * u[a, 1] + nz * u[a, 2]
                nx -= d * u[a, 0]
                ny -= d * u[a, 1]
                nz -= d * u[a, 2]
            nn = np.sqrt(nx * nx + ny * ny + nz * nz)
            if nn > 1e-12 and m < 3:
                u[m, 0], u[m, 1], u[m, 2] = nx / nn, ny / nn, nz / nn
                m += 1
    for a in range(m):
        d = vec[i3] * u[a, 0] + vec[i3 + 1] * u[a, 1] + vec[i3 + 2] * u[a, 2]
        vec[i3] -= d * u[a, 0]
        vec[i3 + 1] -= d * u[a, 1]
        vec[i3 + 2] -= d * u[a, 2]


@jit
def slide_project_forces(x, kn, kt, kp, kr, f):
    """Remove the constraint-normal force components, storing the reactions in kr.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    kn : numpy.ndarray of int64, shape (k,)
        The entries' nodes, sorted.
    kt : numpy.ndarray of int64, shape (k,)
        The entries' kind codes (PLANE, SPHERE, LINE).
    kp : numpy.ndarray, shape (6k,)
        The entries' parameters, flat (six per entry, unused ones 0).
    kr : numpy.ndarray, shape (k,)
        The reactions (N), written in place: the size of each entry's force component along its
        first normal.
    f : numpy.ndarray, shape (3n,)
        Flat nodal forces (N), projected in place.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.slides import PLANE, slide_project_forces
    >>> kn, kt = np.array([0]), np.array([PLANE])
    >>> kp = np.array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0])
    >>> f, kr = np.array([1.0, 2.0, 3.0]), np.zeros(1)
    >>> slide_project_forces(np.zeros(3), kn, kt, kp, kr, f)
    >>> f.tolist(), kr.tolist()
    ([1.0, 2.0, 0.0], [3.0])
    """
    e = 0
    k = kn.shape[0]
    while e < k:
        s = e
        while e < k and kn[e] == kn[s]:
            e += 1
        _project_vec(x, f, kn, kt, kp, s, e, kr)


@jit
def slide_stiffness(kn, kt, kp, kr, kd):
    """Add the geometric stiffness of the curved constraints into kd.

    Reaction / radius for a sphere (0 for planes and lines).

    Parameters
    ----------
    kn : numpy.ndarray of int64, shape (k,)
        The entries' nodes, sorted.
    kt : numpy.ndarray of int64, shape (k,)
        The entries' kind codes (PLANE, SPHERE, LINE).
    kp : numpy.ndarray, shape (6k,)
        The entries' parameters, flat (six per entry, unused ones 0).
    kr : numpy.ndarray, shape (k,)
        The reactions (N).
    kd : numpy.ndarray, shape (n,)
        Per-node stiffness bound (N/m), added to in place.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.slides import SPHERE, slide_stiffness
    >>> kd = np.zeros(1)
    >>> kp = np.array([0.0, 0.0, 0.0, 2.0, 0.0, 0.0])
    >>> slide_stiffness(np.array([0]), np.array([SPHERE]), kp, np.array([4.0]), kd)
    >>> kd.tolist()
    [2.0]
    """
    for e in range(kn.shape[0]):
        if kt[e] == SPHERE:
            kd[kn[e]] += kr[e] / kp[WIDTH * e + 3]


@jit
def slide_correct(x, v, kn, kt, kp):
    """Put each sliding node back on its surfaces and remove the normal part of its velocity.

    A node with several entries is corrected by alternating projections onto its surfaces (8
    sweeps).

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m), corrected in place.
    v : numpy.ndarray, shape (3n,)
        Flat nodal velocities (m/s), projected in place.
    kn : numpy.ndarray of int64, shape (k,)
        The entries' nodes, sorted.
    kt : numpy.ndarray of int64, shape (k,)
        The entries' kind codes (PLANE, SPHERE, LINE).
    kp : numpy.ndarray, shape (6k,)
        The entries' parameters, flat (six per entry, unused ones 0).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.slides import PLANE, slide_correct
    >>> x, v = np.array([1.0, 2.0, 0.5]), np.array([1.0, 1.0, 1.0])
    >>> kp = np.array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0])
    >>> slide_correct(x, v, np.array([0, 0]), np.array([PLANE, PLANE]), kp)
    >>> (np.round(x, 6) + 0.0).tolist(), (np.round(v, 6) + 0.0).tolist()
    ([1.0, 0.0, 0.0], [1.0, 0.0, 0.0])
    """
    kr_none = np.zeros(0)
    e = 0
    k = kn.shape[0]
    while e < k:
        s = e
        while e < k and kn[e] == kn[s]:
            e += 1
        i3 = 3 * kn[s]
        for _sweep in range(
            8 if e - s > 1 else 1
        ):  # alternating projections onto the node's surfaces
            for c in range(s, e):
                _correct_entry(x, i3, kt[c], kp, c)
        _project_vec(x, v, kn, kt, kp, s, e, kr_none)


# ---------------------------------------------------------------------- the kinds, for numpy
@dataclass(frozen=True)
class Kind:
    """One kind of sliding surface: its code in the kernels, the parameters it reads, its geometry.

    The fields are the constructor's arguments, in order.

    Attributes
    ----------
    name : str
        The kind's name (``"plane"``, ``"sphere"``, ``"line"``).
    code : int
        Its code in the kernels (PLANE, SPHERE, LINE).
    params : tuple of str
        The names of its parameters, in order (the rest of the 6 are 0).

    Examples
    --------
    >>> from weingarten.elements.slides import KINDS
    >>> KINDS["sphere"].code, KINDS["sphere"].params
    (1, ('cx', 'cy', 'cz', 'r'))
    """

    name: str
    code: int
    params: tuple  # names of its parameters, in order (the rest of the 6 are 0)

    def normals(self, xi, prm):
        """Return the unit normals of the surface at the point xi.

        Parameters
        ----------
        xi : numpy.ndarray, shape (3,)
            The point (m).
        prm : numpy.ndarray, shape (6,)
            The entry's parameters (normalised: unit normal, unit direction).

        Returns
        -------
        numpy.ndarray, shape (k, 3)
            One normal for a plane or a sphere, two for a line.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.slides import KINDS
        >>> prm = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 1.0])
        >>> KINDS["line"].normals(np.zeros(3), prm).tolist()
        [[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]]
        """
        if self.code == PLANE:
            return prm[None, :3]
        if self.code == SPHERE:
            d = xi - prm[:3]
            return (d / np.linalg.norm(d))[None]
        return np.array(line_normals.py_func(*prm[3:6])).reshape(2, 3)

    def gap(self, xi, prm) -> float:
        """Return the distance of the point xi from the surface.

        Signed for a plane (n.x - d) and a sphere (|x - c| - rho); the distance for a line.

        Parameters
        ----------
        xi : numpy.ndarray, shape (3,)
            The point (m).
        prm : numpy.ndarray, shape (6,)
            The entry's parameters.

        Returns
        -------
        float
            The distance (m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.slides import KINDS
        >>> prm = np.array([0.0, 0.0, 0.0, 2.0, 0.0, 0.0])
        >>> KINDS["sphere"].gap(np.array([3.0, 0.0, 0.0]), prm)
        1.0
        """
        if self.code == PLANE:
            return float(prm[:3] @ xi - prm[3])
        if self.code == SPHERE:
            return float(np.linalg.norm(xi - prm[:3]) - prm[3])
        d = xi - prm[:3]
        return float(np.linalg.norm(d - (d @ prm[3:6]) * prm[3:6]))

    def gaps(self, Xi, P):
        """Return the gap of many points at once.

        Parameters
        ----------
        Xi : numpy.ndarray, shape (k, 3)
            The points (m).
        P : numpy.ndarray, shape (k, 6)
            Their entries' parameters.

        Returns
        -------
        numpy.ndarray, shape (k,)
            The distances (m), as :meth:`gap`.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.slides import KINDS
        >>> P = np.array([[0.0, 0.0, 1.0, 1.0, 0.0, 0.0]] * 2)
        >>> KINDS["plane"].gaps(np.array([[0.0, 0.0, 3.0], [5.0, 0.0, 1.0]]), P).tolist()
        [2.0, 0.0]
        """
        if self.code == PLANE:
            return np.einsum("ij,ij->i", P[:, :3], Xi) - P[:, 3]
        if self.code == SPHERE:
            return np.linalg.norm(Xi - P[:, :3], axis=1) - P[:, 3]
        d = Xi - P[:, :3]
        return np.linalg.norm(d - np.einsum("ij,ij->i", d, P[:, 3:6])[:, None] * P[:, 3:6], axis=1)

    def constraints(self, xi, prm):
        """Return the constraint rows of the surface at the point xi.

        Parameters
        ----------
        xi : numpy.ndarray, shape (3,)
            The point (m).
        prm : numpy.ndarray, shape (6,)
            The entry's parameters.

        Returns
        -------
        values : numpy.ndarray, shape (k,)
            The rows' values (m): one for a plane or a sphere, two for a line (N (x - p)).
        gradients : numpy.ndarray, shape (k, 3)
            Their gradients.
        r : float or None
            The Hessian factor: for a sphere the distance |x - c| (m), its row's Hessian being
            (I - e e^T) / r; None for planes and lines (no Hessian).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.slides import KINDS
        >>> prm = np.array([0.0, 0.0, 0.0, 2.0, 0.0, 0.0])
        >>> c, G, r = KINDS["sphere"].constraints(np.array([0.0, 3.0, 0.0]), prm)
        >>> c.tolist(), G.tolist(), float(r)
        ([1.0], [[0.0, 1.0, 0.0]], 3.0)
        """
        if self.code == PLANE:
            return np.array([prm[:3] @ xi - prm[3]]), prm[None, :3], None
        if self.code == SPHERE:
            d = xi - prm[:3]
            r = np.linalg.norm(d)
            return np.array([r - prm[3]]), (d / r)[None], r
        N = self.normals(xi, prm)
        return N @ (xi - prm[:3]), N, None


KINDS = {
    "plane": Kind("plane", PLANE, ("nx", "ny", "nz", "d")),
    "sphere": Kind("sphere", SPHERE, ("cx", "cy", "cz", "r")),
    "line": Kind("line", LINE, ("px", "py", "pz", "dx", "dy", "dz")),
}
BY_CODE = {k.code: k for k in KINDS.values()}


def slide_project_ref(X, f, nodes, kinds, params):
    """Remove from f its components along the orthonormalised constraint normals, per node.

    The numpy reference of :func:`slide_project_forces`.

    Parameters
    ----------
    X : array_like, shape (n, 3)
        Nodal positions (m).
    f : array_like, shape (n, 3)
        Nodal forces (N).
    nodes : numpy.ndarray of int, shape (k,)
        The entries' nodes.
    kinds : numpy.ndarray of int, shape (k,)
        The entries' kind codes.
    params : numpy.ndarray, shape (k, 6)
        The entries' parameters.

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        The projected forces (N), a new array.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.slides import LINE, slide_project_ref
    >>> P = np.array([[0.0, 0.0, 0.0, 1.0, 0.0, 0.0]])
    >>> f = slide_project_ref(np.zeros((1, 3)), [[1.0, 2.0, 3.0]], np.array([0]), [LINE], P)
    >>> (np.round(f, 6) + 0.0).tolist()
    [[1.0, 0.0, 0.0]]
    """
    X, f = np.asarray(X, float), np.array(f, float)
    for i in np.unique(nodes):
        rows = np.flatnonzero(nodes == i)
        N = np.concatenate([BY_CODE[int(kinds[r])].normals(X[i], params[r]) for r in rows])
        Q, R = np.linalg.qr(N.T)
        keep = np.abs(np.diag(R)) > 1e-12
        Q = Q[:, keep]
        f[i] -= Q @ (Q.T @ f[i])
    return f


def slide_correct_ref(X, v, nodes, kinds, params):
    """Return the nodes moved onto their surfaces and their velocities' normal parts removed.

    The numpy reference of :func:`slide_correct` for nodes with one entry: each node moved to the
    closest point of its surface (plane x - gap n, sphere c + rho (x - c)/|x - c|, line
    p + ((x - p).d) d) and the normal part of its velocity removed.

    Parameters
    ----------
    X : array_like, shape (n, 3)
        Nodal positions (m).
    v : array_like, shape (n, 3)
        Nodal velocities (m/s).
    nodes : numpy.ndarray of int, shape (k,)
        The entries' nodes, each once.
    kinds : numpy.ndarray of int, shape (k,)
        The entries' kind codes.
    params : numpy.ndarray, shape (k, 6)
        The entries' parameters.

    Returns
    -------
    X : numpy.ndarray, shape (n, 3)
        The corrected positions (m), a new array.
    v : numpy.ndarray, shape (n, 3)
        The projected velocities (m/s), a new array.

    Raises
    ------
    ValueError
        When a node has several entries (those are corrected by alternation).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.slides import SPHERE, slide_correct_ref
    >>> P = np.array([[0.0, 0.0, 0.0, 2.0, 0.0, 0.0]])
    >>> X, v = slide_correct_ref([[0.0, 0.0, 3.0]], [[1.0, 0.0, 1.0]], np.array([0]), [SPHERE], P)
    >>> X.tolist(), v.tolist()
    ([[0.0, 0.0, 2.0]], [[1.0, 0.0, 0.0]])
    """
    X, v = np.array(X, float), np.array(v, float)
    if len(np.unique(nodes)) != len(nodes):
        raise ValueError(
            "slide_correct_ref takes one entry per node (several are corrected by alternation)"
        )
    for i, t, prm in zip(nodes, kinds, params):
        if t == PLANE:
            X[i] = X[i] - (prm[:3] @ X[i] - prm[3]) * prm[:3]
        elif t == SPHERE:
            d = X[i] - prm[:3]
            X[i] = prm[:3] + prm[3] * d / np.linalg.norm(d)
        else:
            X[i] = prm[:3] + ((X[i] - prm[:3]) @ prm[3:6]) * prm[3:6]
    return X, slide_project_ref(X, v, nodes, kinds, params)


class Slides(ReactionGroup):
    """Nodes sliding on planes, spheres and lines: a reaction group.

    Usually built by ``Net.slide_on_plane``, ``slide_on_sphere`` and ``slide_on_line`` (through
    :meth:`add`).  Parameter rows narrower than six (4 columns for planes and spheres) are padded
    with zeros.

    Parameters
    ----------
    n_nodes : int
        The number of nodes of the net.
    **kw
        The fields ``slide_nodes``, ``slide_kind`` and ``slide_params``
        (:class:`~weingarten.elements.base.Group`).

    Attributes
    ----------
    slide_nodes : numpy.ndarray of int64, shape (k,)
        The entries' nodes.
    slide_kind : numpy.ndarray of int64, shape (k,)
        The entries' kind codes (:data:`KINDS`).
    slide_params : numpy.ndarray, shape (k, 6)
        The kinds' parameters (m), padded with 0.

    Examples
    --------
    >>> from weingarten.elements.slides import Slides
    >>> g = Slides(2, slide_nodes=[1], slide_kind=[0], slide_params=[[0, 0, 1, 0.5]])
    >>> g, g.slide_params.tolist()
    (<Slides: 1 slide constraint>, [[0.0, 0.0, 1.0, 0.5, 0.0, 0.0]])
    """

    NAME = "slides"
    LABEL = "slide constraint"
    INDEX = ("slide_nodes", 0)
    VALUES = {
        "slide_kind": (0, 0, np.int64, "the kind's code (KINDS)"),
        "slide_params": (0.0, WIDTH, np.float64, "the kind's parameters (m), padded with 0"),
    }
    FEATURES = ("slide",)
    ARGS = ("kn", "kt", "kp", "kr")
    PROJECT_WRITES = ("kr",)

    def linear(self) -> bool:
        """Return whether the constraints are linear: planes and lines are, spheres are not.

        Returns
        -------
        bool
            True when no entry is a sphere.

        Examples
        --------
        >>> from weingarten.elements.slides import Slides
        >>> Slides(1).add(0, "plane", [0, 0, 1, 0]).linear()
        True
        """
        return not np.any(self.slide_kind == SPHERE)

    def why_nonlinear(self) -> str | None:
        """Return why the direct solve cannot take these slides: a sphere among them.

        Returns
        -------
        str or None
            The reason, or None where every slide is on a plane or a line.

        Examples
        --------
        >>> from weingarten.elements.slides import Slides
        >>> Slides(2).add(0, "sphere", [0, 0, 0, 1]).why_nonlinear()
        'sliding on a sphere is nonlinear; only plane and line slides are linear'
        """
        if self.linear():
            return None
        return "sliding on a sphere is nonlinear; only plane and line slides are linear"

    def __init__(self, n_nodes, **kw):
        if "slide_params" in kw:  # widen narrower parameter rows (4 columns for planes and spheres)
            prm = np.asarray(kw["slide_params"], float)
            if prm.ndim == 2 and prm.shape[1] < WIDTH:
                kw["slide_params"] = np.pad(prm, ((0, 0), (0, WIDTH - prm.shape[1])))
        super().__init__(n_nodes, **kw)

    def add(self, nodes, kind: str, params):
        """Hold nodes on a surface of the named kind; the entries stay sorted by node.

        The parameters are taken as given (``Net`` normalises them first, :func:`normalise`).

        Parameters
        ----------
        nodes : int or array_like of int
            The nodes.
        kind : str
            ``"plane"``, ``"sphere"`` or ``"line"``.
        params : array_like
            The parameters, in the order of ``KINDS[kind].params`` (m).

        Returns
        -------
        Slides
            The group itself.

        Examples
        --------
        >>> from weingarten.elements.slides import Slides
        >>> g = Slides(3).add([2, 0], "line", [0, 0, 0, 0, 0, 1])
        >>> g.slide_nodes.tolist(), g.kind_names()
        ([0, 2], ['line', 'line'])
        """
        k = KINDS[kind]
        idx = np.atleast_1d(np.asarray(nodes, dtype=np.int64))
        prm = np.zeros(WIDTH)
        prm[: len(k.params)] = params
        allnodes = np.concatenate([self.slide_nodes, idx])
        order = np.argsort(allnodes, kind="stable")
        self.slide_nodes = allnodes[order]
        self.slide_kind = np.concatenate([self.slide_kind, np.full(len(idx), k.code)])[order]
        self.slide_params = np.concatenate([self.slide_params, np.tile(prm, (len(idx), 1))])[order]
        return self

    def kind_names(self):
        """Return the name of each entry's kind.

        Returns
        -------
        list of str
            ``"plane"``, ``"sphere"`` or ``"line"`` per entry.

        Examples
        --------
        >>> from weingarten.elements.slides import Slides
        >>> Slides(2).add(1, "sphere", [0, 0, 0, 1]).kind_names()
        ['sphere']
        """
        return [BY_CODE[int(c)].name for c in self.slide_kind]

    def canonical(self):
        """Sort the entries by node and normalise each row (unit normals and directions).

        The kernels take a node's entries together; a plane's offset d is scaled with its normal.

        Raises
        ------
        ValueError
            Naming the entry with an unknown kind code or whose parameters are not a surface (not
            finite, a zero normal or direction, a radius <= 0).

        Examples
        --------
        >>> from weingarten.elements.slides import Slides
        >>> g = Slides(1).add(0, "plane", [0, 0, 2, 1])
        >>> g.canonical()
        >>> g.slide_params[0, :4].tolist()
        [0.0, 0.0, 1.0, 0.5]
        """
        bad = ~np.isin(self.slide_kind, list(BY_CODE))
        if bad.any():
            e = first_bad(bad)
            raise ValueError(
                f"slide constraint {e} has an unknown kind code {int(self.slide_kind[e])}"
            )
        if np.any(np.diff(self.slide_nodes) < 0):
            order = np.argsort(self.slide_nodes, kind="stable")
            self.slide_nodes, self.slide_kind, self.slide_params = (
                self.slide_nodes[order],
                self.slide_kind[order],
                self.slide_params[order],
            )
        P, kind = self.slide_params, self.slide_kind

        def fail(mask, what):
            e = first_bad(mask)
            k = BY_CODE[int(kind[e])]
            raise ValueError(
                f"slide constraint {e} (node {int(self.slide_nodes[e])}, {k.name}) {what} "
                f"{P[e, : len(k.params)].tolist()}"
            )

        if not np.all(np.isfinite(P)):
            fail(~np.isfinite(P).all(axis=1), "has non-finite parameters")
        plane, line, sphere = kind == PLANE, kind == LINE, kind == SPHERE
        nrm = np.linalg.norm(P[:, :3], axis=1)
        if np.any(plane & (nrm == 0)):
            fail(plane & (nrm == 0), "has a zero normal: the normal must be a non-zero 3-vector:")
        dn = np.linalg.norm(P[:, 3:6], axis=1)
        if np.any(line & (dn == 0)):
            fail(line & (dn == 0), "has a zero direction: need a non-zero direction:")
        if np.any(sphere & ~(P[:, 3] > 0)):
            fail(sphere & ~(P[:, 3] > 0), "needs a radius > 0:")
        P[plane, :4] /= nrm[plane, None]
        P[line, 3:6] /= dn[line, None]

    def validate(self, net):
        """Check the entries: sound surfaces, nodes not also fixed, nodes on their surfaces.

        Parameters
        ----------
        net : weingarten.net.Net
            The net (its nodes and supports).

        Raises
        ------
        ValueError
            As :meth:`canonical`, for a node both fixed and sliding, or for a node off its surface
            by more than 1e-9 of the net's size.

        Examples
        --------
        >>> import weingarten as wg
        >>> net = wg.Net([[0, 0, 1], [1, 0, 0]]).slide_on_plane(0, [0, 0, 1], [0, 0, 0])
        >>> net.group("slides").validate(net)
        Traceback (most recent call last):
        ...
        ValueError: node 0 is 1 m off the plane it slides on (slide constraint 0); ...
        """
        self.canonical()
        size = max(np.ptp(net.nodes, axis=0).max(), 1.0)
        both = net.fixed[self.slide_nodes].any(axis=1)
        if both.any():
            e = first_bad(both)
            raise ValueError(
                f"node {int(self.slide_nodes[e])} is both fixed and sliding on a "
                f"{BY_CODE[int(self.slide_kind[e])].name}"
            )
        gap = np.abs(self.gaps(net.nodes))
        off = gap > 1e-9 * size
        if off.any():
            e = first_bad(off)
            kind = BY_CODE[int(self.slide_kind[e])].name
            raise ValueError(
                f"node {int(self.slide_nodes[e])} is {gap[e]:.3g} m off the {kind} it slides on "
                f"(slide constraint {e}); place it on the {kind}"
            )

    def gaps(self, X):
        """Return the signed distance of each entry's node from its surface (lines: the distance).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        numpy.ndarray, shape (k,)
            The gaps (m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.slides import Slides
        >>> g = Slides(2).add(0, "plane", [0, 0, 1, 0]).add(1, "sphere", [0, 0, 0, 2])
        >>> X = np.array([[1.0, 0.0, 0.5], [0.0, 3.0, 0.0]])
        >>> g.gaps(X).tolist()
        [0.5, 1.0]
        """
        out = np.zeros(len(self))
        for code, kind in BY_CODE.items():
            sel = np.flatnonzero(self.slide_kind == code)
            if len(sel):
                out[sel] = kind.gaps(X[self.slide_nodes[sel]], self.slide_params[sel])
        return out

    def held_directions(self, net):
        """Return the normals the entries hold their nodes in.

        One per plane or sphere, two per line.

        Parameters
        ----------
        net : weingarten.net.Net
            The net (the sphere's normal at its node's position).

        Returns
        -------
        list of tuple of (int, numpy.ndarray)
            ``(node, normal (3,))`` pairs.

        Examples
        --------
        >>> import weingarten as wg
        >>> net = wg.Net([[0, 0, 0], [1, 0, 0]]).slide_on_plane(0, [0, 0, 2], [0, 0, 0])
        >>> [(i, d.tolist()) for i, d in net.group("slides").held_directions(net)]
        [(0, [0.0, 0.0, 1.0])]
        """
        out = []
        for code, kind in BY_CODE.items():
            sel = np.flatnonzero(self.slide_kind == code)
            if not len(sel):
                continue
            nodes, P = self.slide_nodes[sel], self.slide_params[sel]
            if code == PLANE:
                out += list(zip(nodes.tolist(), P[:, :3]))
            else:
                out += [
                    (int(i), nrm)
                    for i, prm in zip(nodes, P)
                    for nrm in kind.normals(net.nodes[i], prm)
                ]
        return out

    JSON_KEYS = ("slide",)

    def to_json(self):
        """Return the entries as the JSON key ``slide``: one object per entry.

        Returns
        -------
        dict
            ``{"slide": [{"node": i, "plane": [nx, ny, nz, d]}, ...]}`` (``"sphere"``: [cx, cy, cz,
            r], ``"line"``: [px, py, pz, dx, dy, dz]).

        Examples
        --------
        >>> from weingarten.elements.slides import Slides
        >>> Slides(2).add(1, "sphere", [0, 0, 0, 2]).to_json()
        {'slide': [{'node': 1, 'sphere': [0.0, 0.0, 0.0, 2.0]}]}
        """
        out = []
        for i, code, prm in zip(self.slide_nodes, self.slide_kind, self.slide_params):
            k = BY_CODE[int(code)]
            out.append({"node": int(i), k.name: [float(v) for v in prm[: len(k.params)]]})
        return {"slide": out}

    @classmethod
    def from_json(cls, d, nodes):
        """Return the slides of a net's JSON object, or None without any.

        Parameters
        ----------
        d : dict
            The net's JSON object (``slide``: a list of ``{"node": i, kind: [parameters]}``).
        nodes : numpy.ndarray, shape (n, 3)
            The net's nodal positions (m) (their number is used).

        Returns
        -------
        Slides or None
            The group (parameters normalised), or None when ``slide`` is absent or empty.

        Raises
        ------
        ValueError
            For an entry that is not one node and one kind, has another key, or has parameters that
            are not numbers of the kind's count or not a surface.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.slides import Slides
        >>> g = Slides.from_json({"slide": [{"node": 0, "plane": [0, 0, 2, 2]}]}, np.zeros((1, 3)))
        >>> g.slide_params[0, :4].tolist()
        [0.0, 0.0, 1.0, 1.0]
        """
        items = d.get("slide", [])
        if not len(items):
            return None
        g = cls(len(nodes))
        for k, item in enumerate(items):
            kinds = [name for name in KINDS if isinstance(item, dict) and name in item]
            if not isinstance(item, dict) or "node" not in item or len(kinds) != 1:
                raise ValueError(
                    f"slide {k}: expected {{'node': i, 'plane': [nx, ny, nz, d]}}, "
                    f"{{'node': i, 'sphere': [cx, cy, cz, r]}} or {{'node': i, 'line': [px, py, "
                    f"pz, dx, dy, dz]}}"
                )
            name = kinds[0]
            check_keys(item, ("node", name), f"slide {k}: ")
            prm = as_float_array(f"slide {k} {name}", [item[name]], (len(KINDS[name].params),))[0]
            g.add(int(item["node"]), name, normalise(name, prm))
        return g

    def pack(self):
        """Return the driver's arrays: ``kn``, ``kt``, ``kp`` (flat parameters), ``kr`` (zeros).

        The entries are made canonical first when they are not sorted by node.

        Returns
        -------
        dict of str to numpy.ndarray
            The arrays of ``ARGS``.

        Examples
        --------
        >>> from weingarten.elements.slides import Slides
        >>> p = Slides(2).add(1, "plane", [0, 0, 1, 0]).pack()
        >>> p["kn"].tolist(), p["kp"].shape, p["kr"].tolist()
        ([1], (6,), [0.0])
        """
        if np.any(np.diff(self.slide_nodes) < 0):
            self.canonical()
        return {
            "kn": self.slide_nodes,
            "kt": self.slide_kind,
            "kp": np.ascontiguousarray(self.slide_params.reshape(-1)),
            "kr": np.zeros(len(self)),
        }

    @classmethod
    def snippets(cls, features):
        """Return the driver lines: curved constraints' stiffness, projection, correction.

        Parameters
        ----------
        features : tuple of str
            The net's features (the slides have one code path).

        Returns
        -------
        weingarten.elements.base.Snippets
            Calls of :func:`slide_stiffness`, :func:`slide_project_forces` and
            :func:`slide_correct`.

        Examples
        --------
        >>> from weingarten.elements.slides import Slides
        >>> Slides.snippets(("slide",)).correct
        ['        slide_correct(x, v, kn, kt, kp)']
        """
        return Snippets(
            imports=[
                "from weingarten.elements.slides import slide_project_forces, slide_correct, "
                "slide_stiffness"
            ],
            stiffness=["    slide_stiffness(kn, kt, kp, kr, kd)"],
            project=["        slide_project_forces(x, kn, kt, kp, kr, f)"],
            correct=["        slide_correct(x, v, kn, kt, kp)"],
        )

    def prepare(self, drv, x, f, packed, args):
        """Compute the starting reactions, whose curvature (spheres) enters the masses.

        The driver's forces at x are computed into f and projected on a copy, so that ``kr`` holds
        the reactions.

        Parameters
        ----------
        drv : module
            The compiled relaxation driver (its ``forces(x, f, *args)``).
        x : numpy.ndarray, shape (3n,)
            Flat nodal positions (m).
        f : numpy.ndarray, shape (3n,)
            The flat force work array (N), overwritten with the forces at x.
        packed : dict of str to numpy.ndarray
            The driver's arrays (``kr`` is written).
        args : tuple of numpy.ndarray
            The driver's argument list after x and f.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.slides import Slides
        >>> class Driver:
        ...     @staticmethod
        ...     def forces(x, f, *args):
        ...         f[:] = [1.0, 2.0, 3.0]
        >>> g = Slides(1).add(0, "plane", [0, 0, 1, 0])
        >>> p = g.pack()
        >>> g.prepare(Driver, np.zeros(3), np.zeros(3), p, ())
        >>> p["kr"].tolist()
        [3.0]
        """
        drv.forces(x, f, *args)
        slide_project_forces(x, packed["kn"], packed["kt"], packed["kp"], packed["kr"], f.copy())

    def project_final(self, x, f, packed, im):
        """Remove the reactions from the forces at the returned state.

        The reactions are written into ``kr`` (:func:`slide_project_forces`).

        Parameters
        ----------
        x : numpy.ndarray, shape (3n,)
            Flat nodal positions (m).
        f : numpy.ndarray, shape (3n,)
            Flat total nodal forces (N), projected in place.
        packed : dict of str to numpy.ndarray
            The driver's arrays (``kr`` is written).
        im : numpy.ndarray, shape (3n,)
            Inverse masses per coordinate (not used).

        Returns
        -------
        dict
            {}.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.slides import Slides
        >>> g = Slides(1).add(0, "plane", [0, 0, 1, 0])
        >>> f = np.array([1.0, 2.0, 3.0])
        >>> g.project_final(np.zeros(3), f, g.pack(), np.ones(3)), f.tolist()
        ({}, [1.0, 2.0, 0.0])
        """
        slide_project_forces(x, packed["kn"], packed["kt"], packed["kp"], packed["kr"], f)
        return {}

    # -------------------------------------------------------------- Newton
    def _rows(self, X):
        vals, grads, nodes, curv = [], [], [], []
        for i, code, prm in zip(self.slide_nodes, self.slide_kind, self.slide_params):
            c, G, r = BY_CODE[int(code)].constraints(X[i], prm)
            vals.append(c)
            grads.append(G)
            nodes += [int(i)] * len(c)
            curv += [(r, G[0])] if r is not None else [None] * len(c)
        return np.concatenate(vals), np.concatenate(grads), np.array(nodes, np.int64), curv

    def constraint_values(self, X):
        """Return the constraint rows' values at X: one per plane or sphere, two per line.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        numpy.ndarray, shape (k,)
            The values n.x - d, |x - c| - rho or N (x - p) (m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.slides import Slides
        >>> g = Slides(2).add(0, "plane", [0, 0, 1, 0]).add(1, "sphere", [0, 0, 0, 2])
        >>> X = np.array([[1.0, 0.0, 0.5], [0.0, 3.0, 0.0]])
        >>> g.constraint_values(X).tolist()
        [0.5, 1.0]
        """
        return self._rows(X)[0]

    def constraint_gradient(self, X):
        """Return dc/dx of the rows (each on its entry's node).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (k, 3n)
            One row per constraint.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.slides import Slides
        >>> g = Slides(2).add(0, "plane", [0, 0, 1, 0]).add(1, "sphere", [0, 0, 0, 2])
        >>> X = np.array([[1.0, 0.0, 0.5], [0.0, 3.0, 0.0]])
        >>> g.constraint_gradient(X).toarray().tolist()
        [[0.0, 0.0, 1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0, 1.0, 0.0]]
        """
        _, G, nodes, _ = self._rows(X)
        return point_rows_gradient(G, nodes, self.n_nodes)

    def constraint_hessian(self, X, mu):
        """Return sum_k mu_k d^2 c_k / dx^2: mu (I - e e^T)/r for each sphere row, 0 else.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        mu : numpy.ndarray, shape (k,)
            The multipliers of the rows (N).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 3n)
            The weighted Hessian (N/m).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.slides import Slides
        >>> g = Slides(2).add(0, "plane", [0, 0, 1, 0]).add(1, "sphere", [0, 0, 0, 2])
        >>> X = np.array([[1.0, 0.0, 0.5], [0.0, 3.0, 0.0]])
        >>> H = g.constraint_hessian(X, np.array([1.0, 3.0])).toarray()
        >>> np.round(np.diag(H), 6).tolist()
        [0.0, 0.0, 0.0, 1.0, 0.0, 1.0]
        """
        _, _, nodes, curv = self._rows(X)
        rows, cols, vals = [], [], []
        for m_, i, cv in zip(mu, nodes, curv):
            if cv is None:
                continue
            r, e = cv
            B = m_ * (np.eye(3) - np.outer(e, e)) / r
            rr, cc = np.meshgrid(3 * i + np.arange(3), 3 * i + np.arange(3), indexing="ij")
            rows.append(rr.ravel())
            cols.append(cc.ravel())
            vals.append(B.ravel())
        n3 = 3 * self.n_nodes
        if not rows:
            return sps.csr_matrix((n3, n3))
        return sps.csr_matrix(
            (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n3, n3)
        )

    def constraint_error(self, X):
        """Return the largest gap relative to the net's extent.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        float
            The largest |gap| over the largest extent of X (dimensionless).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.slides import Slides
        >>> g = Slides(2).add(0, "plane", [0, 0, 1, 0]).add(1, "sphere", [0, 0, 0, 2])
        >>> X = np.array([[1.0, 0.0, 0.5], [0.0, 3.0, 0.0]])
        >>> round(g.constraint_error(X), 6)
        0.333333
        """
        size = max(float(np.ptp(X, axis=0).max()), np.finfo(float).tiny)
        return float(np.abs(self.gaps(X)).max()) / size


def normalise(kind, prm):
    """Return the parameters with a unit normal (planes) or direction (lines), checked.

    The plane's offset d is scaled with its normal; a sphere's parameters are checked only.

    Parameters
    ----------
    kind : str
        ``"plane"``, ``"sphere"`` or ``"line"``.
    prm : array_like
        The parameters, in the order of ``KINDS[kind].params``.

    Returns
    -------
    numpy.ndarray
        The normalised parameters, a copy.

    Raises
    ------
    ValueError
        For a zero or non-finite normal, a line without a finite point and a non-zero direction, or
        a sphere without a finite centre and a radius > 0.

    Examples
    --------
    >>> from weingarten.elements.slides import normalise
    >>> normalise("plane", [0, 0, 2, 4]).tolist()
    [0.0, 0.0, 1.0, 2.0]
    >>> normalise("sphere", [0, 0, 0, -1])
    Traceback (most recent call last):
    ...
    ValueError: slide on a sphere: need a finite centre and a radius > 0, got [0.0, 0.0, 0.0, -1.0]
    """
    prm = np.asarray(prm, float).copy()
    if kind == "plane":
        s = np.linalg.norm(prm[:3])
        if not (np.isfinite(s) and s > 0):
            raise ValueError(
                f"slide on a plane: the normal must be a non-zero 3-vector, got {prm[:3].tolist()}"
            )
        prm /= s
    elif kind == "line":
        s = np.linalg.norm(prm[3:6])
        if not (np.isfinite(s) and s > 0) or not np.all(np.isfinite(prm[:3])):
            raise ValueError(
                f"slide on a line: need a finite point and a non-zero direction, got {prm.tolist()}"
            )
        prm[3:6] /= s
    elif kind == "sphere":
        if not (np.all(np.isfinite(prm[:3])) and np.isfinite(prm[3]) and prm[3] > 0):
            raise ValueError(
                f"slide on a sphere: need a finite centre and a radius > 0, got {prm.tolist()}"
            )
    return prm


def plane_params(normal, point):
    """Return (nx, ny, nz, d) of the plane through point with the given normal (made unit).

    Parameters
    ----------
    normal : array_like, shape (3,)
        The plane's normal (any non-zero length).
    point : array_like, shape (3,)
        A point of the plane (m).

    Returns
    -------
    list of float
        [nx, ny, nz, d] with a unit normal and d = n . point (m).

    Raises
    ------
    ValueError
        When the normal is not a finite non-zero 3-vector.

    Examples
    --------
    >>> from weingarten.elements.slides import plane_params
    >>> [float(v) for v in plane_params([0, 0, 2], [1, 1, 3])]
    [0.0, 0.0, 1.0, 3.0]
    """
    nrm = np.asarray(normal, float)
    if nrm.shape != (3,) or not np.all(np.isfinite(nrm)) or np.linalg.norm(nrm) == 0:
        raise ValueError(f"slide_on_plane: the normal must be a non-zero 3-vector, got {normal!r}")
    nrm = nrm / np.linalg.norm(nrm)
    return [*nrm, float(nrm @ np.asarray(point, float))]
