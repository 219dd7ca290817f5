"""Fold elements (Appendix D): a tension S theta_e along each interior edge.

A fold is [i, j, k, l]: the edge i-j shared by the triangles (i, j, k) and (j, i, l), both oriented
so that their normals n1 = (x_j - x_i) x (x_k - x_i), n2 = (x_i - x_j) x (x_l - x_j) agree with the
surface's normal.  theta_e is the signed fold angle between n1 and n2, positive where the surface
bends towards its normal (the sign of b_ab, so that (1/2) sum l_e theta_e approximates the integral
of H dA with the paper's H).  The force on node i is S theta_e (x_j - x_i)/l_e, the opposite on j:
on a closed polyhedron this is exactly -grad(S sum_e l_e theta_e), by Schlafli's formula (claim
discrete-schlafli), so folds with S, triangles with T and a pressure p relax towards the linear
Weingarten surface 2TH + 2SK + p = 0.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sps

from weingarten._numba import jit
from weingarten.elements._common import add_axial
from weingarten.elements.base import (
    ForceGroup,
    Snippets,
    degenerate_triangles,
    element_columns,
    fd_jacobian,
)


@jit
def _fold_geometry(x, i3, j3, k3, l3):
    ex, ey, ez = x[j3] - x[i3], x[j3 + 1] - x[i3 + 1], x[j3 + 2] - x[i3 + 2]
    ax, ay, az = x[k3] - x[i3], x[k3 + 1] - x[i3 + 1], x[k3 + 2] - x[i3 + 2]
    bx, by, bz = x[l3] - x[j3], x[l3 + 1] - x[j3 + 1], x[l3 + 2] - x[j3 + 2]
    # n1 = e x a ; n2 = (-e) x b
    n1x, n1y, n1z = ey * az - ez * ay, ez * ax - ex * az, ex * ay - ey * ax
    n2x, n2y, n2z = -(ey * bz - ez * by), -(ez * bx - ex * bz), -(ex * by - ey * bx)
    n1 = np.sqrt(n1x * n1x + n1y * n1y + n1z * n1z)
    n2 = np.sqrt(n2x * n2x + n2y * n2y + n2z * n2z)
    le = np.sqrt(ex * ex + ey * ey + ez * ez)
    c = (n1x * n2x + n1y * n2y + n1z * n2z) / (n1 * n2)
    cx, cy, cz = n1y * n2z - n1z * n2y, n1z * n2x - n1x * n2z, n1x * n2y - n1y * n2x
    s = np.sqrt(cx * cx + cy * cy + cz * cz) / (n1 * n2)
    # towards the normal: the far vertex l lies on the n1 side of triangle (i, j, k)
    lx, ly, lz = x[l3] - x[i3], x[l3 + 1] - x[i3 + 1], x[l3 + 2] - x[i3 + 2]
    if lx * n1x + ly * n1y + lz * n1z < 0.0:
        s = -s
    theta = np.arctan2(s, c)
    return theta, le, ex, ey, ez, n1 / le, n2 / le  # heights of k and l over the edge


@jit
def fold_forces(x, fi, fj, fk, fl, S, f):
    """Accumulate the fold forces S theta (x_j - x_i)/l on node i, the opposite on j, into f.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    fi, fj, fk, fl : numpy.ndarray of int64, shape (m,)
        The folds' nodes: the edge i-j, the far vertices k and l.
    S : numpy.ndarray, shape (m,)
        Fold coefficients (N).
    f : numpy.ndarray, shape (3n,)
        Flat nodal forces (N), added to in place.

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.5, 1, 0], [0.5, -1, 1]])
    >>> x = X.ravel()
    >>> fi, fj, fk, fl = np.array([0]), np.array([1]), np.array([2]), np.array([3])
    >>> from weingarten.elements.folds import fold_forces
    >>> f = np.zeros(12)
    >>> fold_forces(x, fi, fj, fk, fl, np.array([2.0]), f)
    >>> np.round(f[[0, 3]], 6).tolist()
    [1.570796, -1.570796]
    """
    for e in range(fi.shape[0]):
        i3, j3 = 3 * fi[e], 3 * fj[e]
        theta, le, ex, ey, ez, hk, hl = _fold_geometry(x, i3, j3, 3 * fk[e], 3 * fl[e])
        add_axial(f, i3, j3, S[e] * theta / le, ex, ey, ez)


@jit
def fold_angles(x, fi, fj, fk, fl, out):
    """Write the signed fold angle theta of every fold into out.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    fi, fj, fk, fl : numpy.ndarray of int64, shape (m,)
        The folds' nodes: the edge i-j, the far vertices k and l.
    out : numpy.ndarray, shape (m,)
        The angles (rad), written in place.

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.5, 1, 0], [0.5, -1, 1]])
    >>> x = X.ravel()
    >>> fi, fj, fk, fl = np.array([0]), np.array([1]), np.array([2]), np.array([3])
    >>> from weingarten.elements.folds import fold_angles
    >>> out = np.zeros(1)
    >>> fold_angles(x, fi, fj, fk, fl, out)
    >>> np.round(out, 6).tolist()
    [0.785398]
    """
    for e in range(fi.shape[0]):
        out[e] = _fold_geometry(x, 3 * fi[e], 3 * fj[e], 3 * fk[e], 3 * fl[e])[0]


@jit
def fold_stiffness(x, fi, fj, fk, fl, S, kd):
    """Add the per-node stiffness bound of each fold into kd.

    At i and j: 2|S theta|/l (the edge tension) + |S| (1/h_k + 1/h_l) (the fold angle's gradient,
    h_k and h_l the heights of k and l over the edge); at k: |S|/h_k, at l: |S|/h_l.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    fi, fj, fk, fl : numpy.ndarray of int64, shape (m,)
        The folds' nodes: the edge i-j, the far vertices k and l.
    S : numpy.ndarray, shape (m,)
        Fold coefficients (N).
    kd : numpy.ndarray, shape (n,)
        Per-node stiffness bound (N/m), added to in place.

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.5, 1, 0], [0.5, -1, 1]])
    >>> x = X.ravel()
    >>> fi, fj, fk, fl = np.array([0]), np.array([1]), np.array([2]), np.array([3])
    >>> from weingarten.elements.folds import fold_stiffness
    >>> kd = np.zeros(4)
    >>> fold_stiffness(x, fi, fj, fk, fl, np.array([2.0]), kd)
    >>> np.round(kd, 6).tolist()
    [6.555806, 6.555806, 2.0, 1.414214]
    """
    for e in range(fi.shape[0]):
        theta, le, ex, ey, ez, hk, hl = _fold_geometry(
            x, 3 * fi[e], 3 * fj[e], 3 * fk[e], 3 * fl[e]
        )
        a = abs(S[e])
        kk = 2.0 * abs(S[e] * theta) / le + a * (1.0 / hk + 1.0 / hl)
        kd[fi[e]] += kk
        kd[fj[e]] += kk
        kd[fk[e]] += a / hk
        kd[fl[e]] += a / hl


@jit
def fold_max_force(x, fi, fj, fk, fl, S):
    """Return the largest fold force |S theta|.

    Parameters
    ----------
    x : numpy.ndarray, shape (3n,)
        Flat nodal positions (m).
    fi, fj, fk, fl : numpy.ndarray of int64, shape (m,)
        The folds' nodes: the edge i-j, the far vertices k and l.
    S : numpy.ndarray, shape (m,)
        Fold coefficients (N).

    Returns
    -------
    float
        The largest |S theta| (N); 0.0 without folds.

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.5, 1, 0], [0.5, -1, 1]])
    >>> x = X.ravel()
    >>> fi, fj, fk, fl = np.array([0]), np.array([1]), np.array([2]), np.array([3])
    >>> from weingarten.elements.folds import fold_max_force
    >>> round(fold_max_force(x, fi, fj, fk, fl, np.array([2.0])), 6)
    1.570796
    """
    out = 0.0
    for e in range(fi.shape[0]):
        theta = _fold_geometry(x, 3 * fi[e], 3 * fj[e], 3 * fk[e], 3 * fl[e])[0]
        v = abs(S[e] * theta)
        if v > out:
            out = v
    return out


# ---------------------------------------------------------------------- reference and helpers
def fold_angle_ref(X, folds):
    """Return the signed fold angle of each fold (numpy reference of :func:`fold_angles`).

    Parameters
    ----------
    X : array_like, shape (n, 3)
        Nodal positions (m).
    folds : numpy.ndarray of int, shape (m, 4)
        The folds [i, j, k, l].

    Returns
    -------
    numpy.ndarray, shape (m,)
        The angles theta (rad) between n1 and n2, positive where the surface bends towards its
        normal.

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.5, 1, 0], [0.5, -1, 1]])
    >>> folds = np.array([[0, 1, 2, 3]])
    >>> from weingarten.elements.folds import fold_angle_ref
    >>> np.round(fold_angle_ref(X, folds), 6).tolist()
    [0.785398]
    """
    X = np.asarray(X, float)
    i, j, k, l = (folds[:, c] for c in range(4))
    e = X[j] - X[i]
    n1 = np.cross(e, X[k] - X[i])
    n2 = np.cross(-e, X[l] - X[j])
    n1u = n1 / np.linalg.norm(n1, axis=1)[:, None]
    n2u = n2 / np.linalg.norm(n2, axis=1)[:, None]
    s = np.linalg.norm(np.cross(n1u, n2u), axis=1) * np.sign(
        np.einsum("ij,ij->i", X[l] - X[i], n1) + 0.0
    )
    s = np.where(s == 0, 0.0, s)
    return np.arctan2(s, np.einsum("ij,ij->i", n1u, n2u))


def fold_angle_gradient(X, folds):
    """Return d theta / d x of each fold's angle at its four nodes i, j, k, l.

    With e = x_j - x_i, n1 = e x (x_k - x_i) and n2 = (-e) x (x_l - x_j) (the normals of the
    triangles (i, j, k) and (j, i, l)): grad_k = |e| n1/|n1|^2 and grad_l = |e| n2/|n2|^2 (a far
    vertex moves the angle at the rate 1/height of its triangle, along the normal; a far vertex
    lifted along its normal bends the surface towards it, the folds' positive sense); moving i or j
    along the edge changes no plane, so their gradients are perpendicular to e, and the angle's
    invariance under translations and rotations gives them: grad_i = (e x r)/|e|^2, r = -(x_k - x_j)
    x grad_k - (x_l - x_j) x grad_l, grad_j = -(grad_i + grad_k + grad_l).  Held to central
    differences of fold_angle_ref in tests/design/test_design.py.

    Parameters
    ----------
    X : array_like, shape (n, 3)
        Nodal positions (m).
    folds : numpy.ndarray of int, shape (m, 4)
        The folds [i, j, k, l].

    Returns
    -------
    numpy.ndarray, shape (m, 4, 3)
        The gradients at i, j, k, l (rad/m).

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.5, 1, 0], [0.5, -1, 1]])
    >>> folds = np.array([[0, 1, 2, 3]])
    >>> from weingarten.elements.folds import fold_angle_gradient
    >>> g = fold_angle_gradient(X, folds)
    >>> (np.round(g[0, 2:], 6) + 0.0).tolist()
    [[0.0, 0.0, 1.0], [0.0, 0.5, 0.5]]
    """
    X = np.asarray(X, float)
    i, j, k, l = (folds[:, c] for c in range(4))
    e = X[j] - X[i]
    le = np.linalg.norm(e, axis=1)
    n1 = np.cross(e, X[k] - X[i])
    n2 = np.cross(-e, X[l] - X[j])
    gk = (le / np.einsum("ij,ij->i", n1, n1))[:, None] * n1
    gl = (le / np.einsum("ij,ij->i", n2, n2))[:, None] * n2
    r = -np.cross(X[k] - X[j], gk) - np.cross(X[l] - X[j], gl)
    gi = np.cross(e, r) / (le * le)[:, None]
    gj = -(gi + gk + gl)
    return np.stack([gi, gj, gk, gl], axis=1)


def fold_jacobian(X, folds, S):
    """Return d f / d x of the folds' forces, exact.

    The force on i is S theta (x_j - x_i)/l (the opposite on j), and
    d/dx [S theta e/l] = S (e/l) grad(theta)^T + S theta d(e/l)/dx, with
    d(e/l)/d x_j = (I - e e^T/l^2)/l = -d/d x_i.

    Parameters
    ----------
    X : array_like, shape (n, 3)
        Nodal positions (m).
    folds : numpy.ndarray of int, shape (m, 4)
        The folds [i, j, k, l].
    S : float or array_like, shape (m,)
        Fold coefficients (N).

    Returns
    -------
    scipy.sparse.csr_matrix, shape (3n, 3n)
        The Jacobian (N/m).

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.5, 1, 0], [0.5, -1, 1]])
    >>> folds = np.array([[0, 1, 2, 3]])
    >>> from weingarten.elements.base import fd_jacobian
    >>> from weingarten.elements.folds import fold_forces_ref, fold_jacobian
    >>> J = fold_jacobian(X, folds, 2.0)
    >>> Jfd = fd_jacobian(lambda Y: fold_forces_ref(Y, folds, 2.0), X, folds)
    >>> bool(abs(J - Jfd).max() < 1e-6)
    True
    """
    X = np.asarray(X, float)
    n = len(X)
    S = np.broadcast_to(np.asarray(S, float), (len(folds),))
    th = fold_angle_ref(X, folds)
    g = fold_angle_gradient(X, folds)
    i, j = folds[:, 0], folds[:, 1]
    e = X[j] - X[i]
    le = np.linalg.norm(e, axis=1)
    u = e / le[:, None]
    P = (np.eye(3)[None] - u[:, :, None] * u[:, None, :]) / le[:, None, None]
    rows, cols, vals = [], [], []
    for a, node in enumerate(folds.T):
        blk = S[:, None, None] * u[:, :, None] * g[:, a][:, None, :]  # d(force on i)/d x_node
        if a == 0:
            blk = blk - (S * th)[:, None, None] * P
        elif a == 1:
            blk = blk + (S * th)[:, None, None] * P
        for target, sign in ((i, 1.0), (j, -1.0)):
            r = 3 * target[:, None, None] + np.arange(3)[None, :, None]
            c = 3 * node[:, None, None] + np.arange(3)[None, None, :]
            rows.append(np.broadcast_to(r, blk.shape).ravel())
            cols.append(np.broadcast_to(c, blk.shape).ravel())
            vals.append((sign * blk).ravel())
    return sps.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(3 * n, 3 * n)
    )


def fold_forces_ref(X, folds, S):
    """Return the fold forces S theta (x_j - x_i)/l on i, the opposite on j (numpy reference).

    Parameters
    ----------
    X : array_like, shape (n, 3)
        Nodal positions (m).
    folds : numpy.ndarray of int, shape (m, 4)
        The folds [i, j, k, l].
    S : float or array_like, shape (m,)
        Fold coefficients (N).

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        The nodal forces (N).

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.5, 1, 0], [0.5, -1, 1]])
    >>> folds = np.array([[0, 1, 2, 3]])
    >>> from weingarten.elements.folds import fold_forces_ref
    >>> (np.round(fold_forces_ref(X, folds, 2.0)[:2], 6) + 0.0).tolist()
    [[1.570796, 0.0, 0.0], [-1.570796, 0.0, 0.0]]
    """
    X = np.asarray(X, float)
    th = fold_angle_ref(X, folds)
    i, j = folds[:, 0], folds[:, 1]
    e = X[j] - X[i]
    t = (np.asarray(S, float) * th / np.linalg.norm(e, axis=1))[:, None] * e
    f = np.zeros_like(X)
    np.add.at(f, i, t)
    np.add.at(f, j, -t)
    return f


def folds_from_triangles(triangles) -> np.ndarray:
    """Return every interior edge of a consistently oriented triangulation as a fold [i, j, k, l].

    Parameters
    ----------
    triangles : array_like of int, shape (t, 3)
        The triangles, consistently oriented.

    Returns
    -------
    numpy.ndarray of int64, shape (m, 4)
        One fold per edge shared by two triangles, i < j.

    Raises
    ------
    ValueError
        Naming the edge, when two triangles traverse an edge in the same direction (inconsistent
        orientation) or when more than two triangles share it.

    Examples
    --------
    >>> from weingarten.elements.folds import folds_from_triangles
    >>> folds_from_triangles([[0, 1, 2], [1, 0, 3]]).tolist()
    [[0, 1, 2, 3]]
    >>> folds_from_triangles([[0, 1, 2], [0, 1, 3]])
    Traceback (most recent call last):
    ...
    ValueError: triangles 0 and 1 both run along edge 0-1 in the same direction: ...
    """
    tri = np.asarray(triangles, dtype=np.int64)
    half = {}
    for e, t in enumerate(tri):
        for m in range(3):
            a, b, c = int(t[m]), int(t[(m + 1) % 3]), int(t[(m + 2) % 3])
            if (a, b) in half:
                raise ValueError(
                    f"triangles {half[(a, b)][1]} and {e} both run along edge {a}-{b} in the same "
                    f"direction: the triangles are not consistently oriented (or the edge is "
                    f"non-manifold)"
                )
            half[(a, b)] = (c, e)
    out = [
        (a, b, c, half[(b, a)][0]) for (a, b), (c, _) in half.items() if a < b and (b, a) in half
    ]
    return np.array(out, dtype=np.int64).reshape(-1, 4)


class Folds(ForceGroup):
    """Fold elements carrying a tension S theta along interior edges: a force group.

    Constructed as ``Folds(n_nodes, folds=..., fold_S=...)``
    (:class:`~weingarten.elements.base.Group`); :func:`folds_from_triangles` gives the folds of a
    triangulation.  They ride on the films' triangles in the preconditioner (``LAPLACIAN``).

    Attributes
    ----------
    folds : numpy.ndarray of int64, shape (m, 4)
        The folds [i, j, k, l].
    fold_S : numpy.ndarray, shape (m,)
        Fold coefficients S (N): a tension S theta along the fold.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.elements.folds import Folds
    >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.5, 1, 0], [0.5, -1, 1]])
    >>> g = Folds(4, folds=[[0, 1, 2, 3]], fold_S=2.0)
    >>> np.round(g.result_fields(X, None)["fold_angles"], 6).tolist()
    [0.785398]
    """

    NAME = "folds"
    LABEL = "fold"
    INDEX = ("folds", 4)
    VALUES = {
        "fold_S": (0.0, 0, np.float64, "fold coefficient S (N): a tension S theta along the fold")
    }
    FEATURES = ("folds",)
    ARGS = ("fi", "fj", "fk", "fl", "S")
    LAPLACIAN = True  # (folds ride on the films' triangles)
    RESULT = {"fold_angles": np.zeros(0)}

    def features(self):
        """Return the folds' feature when some S is not zero, else ().

        Returns
        -------
        tuple of str
            ``("folds",)`` or ().

        Examples
        --------
        >>> from weingarten.elements.folds import Folds
        >>> Folds(4, folds=[[0, 1, 2, 3]], fold_S=0.0).features()
        ()
        """
        return self.FEATURES if len(self) and np.any(self.fold_S != 0) else ()

    def validate(self, net):
        """Check the folds: four distinct nodes, a finite S, two sound triangles.

        Parameters
        ----------
        net : weingarten.net.Net
            The net (its nodes).

        Raises
        ------
        ValueError
            For a fold repeating a node, a non-finite S, or a degenerate triangle on the side of k
            or l.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [0.5, 1, 0], [2, 0, 0]]
        >>> net = wg.Net(X, folds=[[0, 1, 2, 3]], fold_S=1.0)
        >>> net.group("folds").validate(net)
        Traceback (most recent call last):
        ...
        ValueError: fold 0 (nodes [0, 1, 2, 3]): the triangle on the side of l is degenerate
        """
        fo = self.folds
        rep = np.array([len(set(r.tolist())) < 4 for r in fo])
        if rep.any():
            e = int(np.argmax(rep))
            raise ValueError(
                f"fold {e} repeats a node {fo[e].tolist()} (a "
                f"fold is [i, j, k, l], four distinct nodes)"
            )
        if not np.all(np.isfinite(self.fold_S)):
            e = int(np.argmax(~np.isfinite(self.fold_S)))
            raise ValueError(f"fold {e} has a non-finite S ({self.fold_S[e]})")
        x = net.nodes
        for tri_cols, which in (((0, 1, 2), "k"), ((1, 0, 3), "l")):
            bad = degenerate_triangles(*(x[fo[:, m]] for m in tri_cols))[0]
            if bad.any():
                e = int(np.argmax(bad))
                raise ValueError(
                    f"fold {e} (nodes {fo[e].tolist()}): the "
                    f"triangle on the side of {which} is degenerate"
                )

    def edges(self):
        """Return the node pairs i-j, i-k and i-l of each fold (the support graph).

        Returns
        -------
        numpy.ndarray of int64, shape (3m, 2)
            The node pairs.

        Examples
        --------
        >>> from weingarten.elements.folds import Folds
        >>> Folds(4, folds=[[0, 1, 2, 3]]).edges().tolist()
        [[0, 1], [0, 2], [0, 3]]
        """
        fo = self.folds
        return np.concatenate([fo[:, [0, 1]], fo[:, [0, 2]], fo[:, [0, 3]]])

    JSON_KEYS = ("folds", "fold_S")

    def to_json(self):
        """Return the folds as the JSON keys ``folds`` and ``fold_S`` (one number when uniform).

        Returns
        -------
        dict
            ``{"folds": [[i, j, k, l], ...], "fold_S": S or [S, ...]}``.

        Examples
        --------
        >>> from weingarten.elements.folds import Folds
        >>> Folds(4, folds=[[0, 1, 2, 3]], fold_S=2.0).to_json()
        {'folds': [[0, 1, 2, 3]], 'fold_S': 2.0}
        """
        S = self.fold_S
        return {
            "folds": self.folds.tolist(),
            "fold_S": float(S[0]) if np.all(S == S[0]) else S.tolist(),
        }

    @classmethod
    def from_json(cls, d, nodes):
        """Return the folds of a net's JSON object (``fold_S`` default 0), or None without any.

        Parameters
        ----------
        d : dict
            The net's JSON object.
        nodes : numpy.ndarray, shape (n, 3)
            The net's nodal positions (m) (their number is used).

        Returns
        -------
        Folds or None
            The group, or None when ``folds`` is absent or empty.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.folds import Folds
        >>> d = {"folds": [[0, 1, 2, 3]], "fold_S": 1.5}
        >>> Folds.from_json(d, np.zeros((4, 3))).fold_S.tolist()
        [1.5]
        """
        if not len(d.get("folds", [])):
            return None
        return cls(len(nodes), folds=d["folds"], fold_S=d.get("fold_S", 0.0))

    def pack(self):
        """Return the driver's arrays: ``fi``, ``fj``, ``fk``, ``fl`` (nodes) and ``S`` (N).

        Returns
        -------
        dict of str to numpy.ndarray
            The arrays of ``ARGS``.

        Examples
        --------
        >>> from weingarten.elements.folds import Folds
        >>> list(Folds(4, folds=[[0, 1, 2, 3]], fold_S=1.0).pack())
        ['fi', 'fj', 'fk', 'fl', 'S']
        """
        c = np.ascontiguousarray
        return {
            **{k: c(self.folds[:, m]) for m, k in enumerate(("fi", "fj", "fk", "fl"))},
            "S": self.fold_S,
        }

    @classmethod
    def snippets(cls, features):
        """Return the driver lines of the folds: their forces, stiffness and largest force.

        Parameters
        ----------
        features : tuple of str
            The net's features (the folds have one code path).

        Returns
        -------
        weingarten.elements.base.Snippets
            Calls of :func:`fold_forces`, :func:`fold_stiffness` and :func:`fold_max_force`.

        Examples
        --------
        >>> from weingarten.elements.folds import Folds
        >>> Folds.snippets(("folds",)).forces
        ['    fold_forces(x, fi, fj, fk, fl, S, f)']
        """
        return Snippets(
            imports=[
                "from weingarten.elements.folds import fold_forces, fold_stiffness, fold_max_force"
            ],
            forces=["    fold_forces(x, fi, fj, fk, fl, S, f)"],
            stiffness=["    fold_stiffness(x, fi, fj, fk, fl, S, kd)"],
            maxforce=["    mf = max(mf, fold_max_force(x, fi, fj, fk, fl, S))"],
        )

    def forces_ref(self, X):
        """Return the folds' nodal forces at X (:func:`fold_forces_ref`).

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
        >>> from weingarten.elements.folds import Folds
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.5, 1, 0], [0.5, -1, 1]])
        >>> g = Folds(4, folds=[[0, 1, 2, 3]], fold_S=2.0)
        >>> np.round(g.forces_ref(X)[0], 6).tolist()
        [1.570796, 0.0, 0.0]
        """
        return fold_forces_ref(X, self.folds, self.fold_S)

    def jacobian(self, X):
        """Return d f / d x at X, exact (:func:`fold_jacobian`).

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
        >>> from weingarten.elements.folds import Folds
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.5, 1, 0], [0.5, -1, 1]])
        >>> g = Folds(4, folds=[[0, 1, 2, 3]], fold_S=2.0)
        >>> g.jacobian(X).shape
        (12, 12)
        """
        return fold_jacobian(np.asarray(X, float), self.folds, self.fold_S)

    def jacobian_fd(self, X):
        """Return d f / d x by central differences (the reference tests hold fold_jacobian to).

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 3n)
            The Jacobian (N/m) (:func:`~weingarten.elements.base.fd_jacobian`).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.folds import Folds
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.5, 1, 0], [0.5, -1, 1]])
        >>> g = Folds(4, folds=[[0, 1, 2, 3]], fold_S=2.0)
        >>> bool(abs(g.jacobian(X) - g.jacobian_fd(X)).max() < 1e-6)
        True
        """
        return fd_jacobian(self.forces_ref, np.asarray(X, float), self.folds)

    DERIVATIVES = {"fold_S": "N"}

    def force_derivative(self, X, name):
        """Return d f / d S_e: theta_e (x_j - x_i)/l_e on node i, its opposite on j.

        The force is linear in S.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Nodal positions (m).
        name : str
            ``"fold_S"`` (any other name: the base class's ValueError).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, m)
            One column per fold (N per N).

        Raises
        ------
        ValueError
            When name is not ``"fold_S"``.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.folds import Folds
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.5, 1, 0], [0.5, -1, 1]])
        >>> g = Folds(4, folds=[[0, 1, 2, 3]], fold_S=2.0)
        >>> np.round(g.force_derivative(X, "fold_S").toarray()[:6, 0], 6).tolist()
        [0.785398, 0.0, 0.0, -0.785398, 0.0, 0.0]
        """
        if name != "fold_S":
            return super().force_derivative(X, name)
        i, j = self.folds[:, 0], self.folds[:, 1]
        d = X[j] - X[i]
        t = (fold_angle_ref(X, self.folds) / np.linalg.norm(d, axis=1))[:, None] * d
        return element_columns(self.n_nodes, self.folds[:, :2], np.stack([t, -t], axis=1))

    def max_force_ref(self, X):
        """Return the largest fold force |S theta| at X.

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
        >>> from weingarten.elements.folds import Folds
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.5, 1, 0], [0.5, -1, 1]])
        >>> g = Folds(4, folds=[[0, 1, 2, 3]], fold_S=2.0)
        >>> round(g.max_force_ref(X), 6)
        1.570796
        """
        return float(np.abs(self.fold_S * fold_angle_ref(X, self.folds)).max())

    def result_fields(self, X, packed):
        """Return the folds' angles theta (rad) at X.

        Parameters
        ----------
        X : numpy.ndarray, shape (n, 3)
            Final nodal positions (m).
        packed : dict of str to numpy.ndarray or None
            The driver's arrays, or None (not used).

        Returns
        -------
        dict
            ``fold_angles`` (m,) (rad).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.elements.folds import Folds
        >>> X = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.5, 1, 0], [0.5, -1, 1]])
        >>> g = Folds(4, folds=[[0, 1, 2, 3]], fold_S=2.0)
        >>> np.round(g.result_fields(X, None)["fold_angles"], 6).tolist()
        [0.785398]
        """
        return {"fold_angles": fold_angle_ref(X, self.folds)}
