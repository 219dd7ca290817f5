"""Direct sparse solve of a linear net (force density method), the reference for springs-only nets.

With zero-length springs of fixed tension coefficients q and fixed loads, equilibrium
sum_j q_ij (x_j - x_i) + f_i = 0 is linear and separates into the three coordinates: for each
coordinate c, with F the free and X the held nodes, L_FF x_F = f_F - L_FX x_X where L is the
q-weighted graph Laplacian.  Solved once per distinct set of free nodes
(:func:`coordinate_groups`), by CHOLMOD where it is installed and the matrix definite, by scipy's
SuperLU otherwise (:mod:`weingarten.solvers.factor`).

Nodes sliding on planes or lines (``Net.slide_on_plane``, ``slide_on_line``; Figure 16) keep the
problem linear but couple the coordinates: such a node is x = x_0 + s e_1 + t e_2 with e_1, e_2 an
orthonormal basis of its plane (two planes, or a line: x = x_0 + s e along it), and the total
potential 1/2 x^T (L (x) I_3) x - f.x is minimised over the reduced coordinates, x = T y + x_0:
T^T K T y = T^T (f - K x_0), K = L (x) I_3.

Examples
--------
A load of 1 N (-z) on the middle node of a chain of two springs (q = 1 N/m) between held ends:

>>> import weingarten as wg
>>> net = wg.Net([[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]],
...              q=[1.0, 1.0], loads=[[0, 0, 0], [0, 0, -1], [0, 0, 0]]).fix([0, 2])
>>> X = wg.solve_linear(net).nodes
>>> X[1].round(12).tolist()
[1.0, 0.0, -0.5]
"""

from __future__ import annotations

import time

import numpy as np
import scipy.sparse as sps

from weingarten.elements.base import ConstraintGroup
from weingarten.elements.springs import laplacian as _laplacian
from weingarten.net import Net
from weingarten.result import Result
from weingarten.solvers.factor import factorise
from weingarten.system import evaluate


def stiffness(net: Net) -> tuple:
    """Return the net's linear stiffness as one weighted graph: every group's share.

    Each element group supplies its share
    (:meth:`~weingarten.elements.base.Group.stiffness_weights`: the springs, by their tension
    coefficients); the solvers know no group.

    Parameters
    ----------
    net : weingarten.Net
        The net.

    Returns
    -------
    edges : numpy.ndarray of int, shape (e, 2)
        The edges.
    weights : numpy.ndarray, shape (e,)
        Their weights (N/m), signed.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.solvers.direct import stiffness
    >>> net = wg.Net([[0, 0, 0], [1, 0, 0], [2, 0, 0]], springs=[[0, 1], [1, 2]], q=[1.0, -2.0])
    >>> e, w = stiffness(net)
    >>> e.tolist(), w.tolist()
    ([[0, 1], [1, 2]], [1.0, -2.0])
    """
    shares = [s for s in (g.stiffness_weights() for g in net.groups.values() if len(g)) if s]
    if not shares:
        return np.zeros((0, 2), np.int64), np.zeros(0)
    return (
        np.concatenate([np.asarray(e).reshape(-1, 2) for e, _ in shares]),
        np.concatenate([np.asarray(w, float).reshape(-1) for _, w in shares]),
    )


def laplacian(net: Net) -> sps.csr_matrix:
    """Return the weighted graph Laplacian of the net's linear stiffness (:func:`stiffness`).

    Parameters
    ----------
    net : weingarten.Net
        The net (for springs: their tension coefficients ``q``, N/m).

    Returns
    -------
    scipy.sparse.csr_matrix, shape (n, n)
        L with L_ij = -q_ij for each spring i-j and L_ii = sum_j q_ij (N/m); n = ``net.n_nodes``.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.solvers.direct import laplacian
    >>> net = wg.Net([[0, 0, 0], [1, 0, 0], [2, 0, 0]], springs=[[0, 1], [1, 2]], q=[1.0, 2.0])
    >>> laplacian(net).toarray().tolist()
    [[1.0, -1.0, 0.0], [-1.0, 3.0, -2.0], [0.0, -2.0, 2.0]]
    """
    return _laplacian(net.n_nodes, *stiffness(net))


def is_linear(net: Net) -> bool:
    """Return whether :func:`solve_linear` can take the net.

    It can when every group in it is linear (springs, and slides on planes and lines;
    :meth:`~weingarten.elements.base.Group.linear`), with fixed loads.

    Parameters
    ----------
    net : weingarten.Net
        The net.

    Returns
    -------
    bool
        True when every active element group of the net is linear.

    Examples
    --------
    >>> import weingarten as wg
    >>> springs = wg.Net([[0, 0, 0], [1, 0, 0]], springs=[[0, 1]], q=[1.0])
    >>> wg.solvers.is_linear(springs)
    True
    >>> film = wg.Net([[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles=[[0, 1, 2]], triangle_stress=1.0)
    >>> wg.solvers.is_linear(film)
    False
    """
    return all(g.linear() for g in net.active_groups())


def coordinate_groups(fixed) -> list:
    """Return the coordinates (0, 1, 2) grouped by their set of free nodes.

    One factorisation of L_FF serves each group.  The coordinates that every node holds are left
    out.

    Parameters
    ----------
    fixed : numpy.ndarray of bool, shape (n, 3)
        The held coordinates (``Net.fixed``).

    Returns
    -------
    list of tuple
        [(free node indices, [coordinates])]: per group, the indices of its free nodes (an int
        array) and the coordinates (0, 1, 2) that share them, in order of first appearance.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.solvers.direct import coordinate_groups
    >>> fixed = np.zeros((3, 3), bool)
    >>> fixed[0] = True
    >>> fixed[2, 2] = True
    >>> [(F.tolist(), cs) for F, cs in coordinate_groups(fixed)]
    [([1, 2], [0, 1]), ([1], [2])]
    """
    groups = []
    for c in range(3):
        free = ~fixed[:, c]
        if not free.any():
            continue
        for g in groups:
            if np.array_equal(g[0], free):
                g[1].append(c)
                break
        else:
            groups.append((free, [c]))
    return [(np.flatnonzero(free), cs) for free, cs in groups]


def solve_linear(net: Net, *, backend: str = "auto", tol: float = 1e-10) -> Result:
    """Return the exact equilibrium of a springs-only net with fixed loads and plane or line slides.

    L_FF is factorised once per distinct set of free coordinates (once where every node is held in
    all three or none) and the coordinates sharing it are solved together.  A net with sliding nodes
    is solved in its reduced coordinates (module docstring) by one factorisation.

    Parameters
    ----------
    net : weingarten.Net
        A net whose features are springs, loads and plane or line slides only.
    backend : {'auto', 'cholmod', 'superlu'}, default 'auto'
        The factorisation: 'auto': CHOLMOD when scikit-sparse is installed and L_FF is definite,
        SuperLU otherwise (:func:`~weingarten.solvers.factor.factorise`).
    tol : float, default 1e-10
        The Result has converged when its residual (relative to the largest member force, as
        relax measures it) meets tol: the solve is exact but for rounding.

    Returns
    -------
    Result
        The equilibrium (``solver`` 'linear'; :func:`weingarten.system.evaluate` measures its
        residuals, reactions and members); ``stats`` holds the factorisation used (``backend``:
        'cholmod' or 'superlu', joined by '+' where the groups of coordinates used both, 'none'
        where no coordinate was free) and the number of factorisations (``factorisations``: one
        per distinct set of free coordinates).  ``seconds`` is the solve's time; unpacking it as
        (positions, seconds) still works, with a DeprecationWarning.

    Raises
    ------
    ValueError
        When the net has features other than springs, loads and slides, or a node sliding on a
        sphere (nonlinear: use relax or newton); when ``net.validate()`` finds the net invalid; or
        from :func:`~weingarten.solvers.factor.factorise` (an unknown ``backend``, or 'cholmod'
        that cannot be used).
    RuntimeError
        SuperLU's, when L_FF is exactly singular.

    Examples
    --------
    A load of 1 N (-z) on the middle node of a chain of two springs (q = 1 N/m) between held ends,
    then the same node sliding on the plane z = 0.5 m:

    >>> import weingarten as wg
    >>> net = wg.Net([[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]],
    ...              q=[1.0, 1.0], loads=[[0, 0, 0], [0, 0, -1], [0, 0, 0]]).fix([0, 2])
    >>> sol = wg.solve_linear(net)
    >>> sol.nodes[1].round(12).tolist(), sol.stats["factorisations"], bool(sol.converged)
    ([1.0, 0.0, -0.5], 1, True)
    >>> sol.reactions[0].round(12).tolist()  # the support's share of the load
    [-1.0, -0.0, 0.5]
    >>> sliding = net.copy().slide_on_plane(1, [0, 0, 1], [0, 0, 0.5])
    >>> wg.solve_linear(sliding).nodes[1].round(12).tolist()
    [1.0, 0.0, 0.5]
    """
    bad = [g for g in net.active_groups() if not g.linear()]
    why = [w for w in (g.why_nonlinear() for g in bad) if w]
    if len(why) < len(bad):
        raise ValueError(
            f"solve_linear handles springs-only nets with fixed loads and plane or line slides, "
            f"not {net.features} (use relax or newton)"
        )
    if why:
        raise ValueError(f"solve_linear: {'; '.join(why)} (use relax or newton)")
    net.validate()
    t0 = time.perf_counter()
    planes = _node_planes(net)
    if planes:
        X, used = _solve_sliding(net, planes, backend)
        return _result(net, X, tol, t0, used, 1)
    Lp = laplacian(net).tocsc()
    X = net.nodes.copy()
    used = []
    for F, cs in coordinate_groups(net.fixed):
        H = np.flatnonzero(np.isin(np.arange(net.n_nodes), F, invert=True))
        LF = Lp[F]
        rhs = net.loads[F][:, cs] - LF[:, H] @ net.nodes[H][:, cs]
        f = factorise(LF[:, F], symmetric=True, backend=backend)
        X[np.ix_(F, cs)] = f.solve(rhs).reshape(len(F), len(cs))
        used.append(f.backend)
    # the out-of-balance forces from the Laplacian just factorised: one sparse product
    f = net.loads - Lp @ X
    return _result(net, X, tol, t0, "+".join(sorted(set(used))) or "none", len(used), f)


def _result(
    net: Net, X, tol: float, t0: float, backend: str, factorisations: int, forces=None
) -> Result:
    """Return the Result of the direct solve's positions X: seconds the solve's, stats its own."""
    seconds = time.perf_counter() - t0
    r = evaluate(
        net, X, tol, "linear", factorisations, t0, multipliers="least-squares", forces=forces
    )
    r.seconds, r._unpacks = seconds, True
    r.stats.update(backend=backend, factorisations=factorisations)
    return r


def _plane_basis(normals, point_offsets, x_start):
    """Return the point of the planes n_k . x = d_k nearest x_start and a basis of free directions.

    The point is on the intersection of the planes; the basis is orthonormal, of the directions
    left free (3 - rank of the normals).
    """
    N = np.asarray(normals, float)
    x0 = x_start + np.linalg.lstsq(N, point_offsets - N @ x_start, rcond=None)[0]
    _, sv, vt = np.linalg.svd(N)
    rank = int(np.sum(sv > 1e-12 * sv.max()))
    return x0, vt[rank:]


def _node_planes(net: Net) -> dict:
    """Return the planes the net's linear constraint rows hold its nodes on, by node.

    Each row of a constraint group (linear here: a plane or a line slide) acts on one node i:
    g . x_i = g . x_i(start) - c(start), stored as (gx, gy, gz, d).  A ValueError names a row
    that couples nodes (the direct solve's reduction is node by node).
    """
    planes = {}
    for g in net.active_groups():
        if not isinstance(g, ConstraintGroup):
            continue
        c = g.constraint_values(net.nodes)
        C = sps.csr_matrix(g.constraint_gradient(net.nodes))
        for k in range(C.shape[0]):
            cols = C.indices[C.indptr[k] : C.indptr[k + 1]]
            nodes = np.unique(cols // 3)
            if len(nodes) != 1:
                raise ValueError(
                    f"solve_linear: row {k} of the {g.NAME} constraints couples nodes "
                    f"{nodes.tolist()}; the direct solve holds each node on its own planes"
                )
            i = int(nodes[0])
            row = np.zeros(3)
            row[cols % 3] = C.data[C.indptr[k] : C.indptr[k + 1]]
            planes.setdefault(i, []).append(np.array([*row, row @ net.nodes[i] - c[k]]))
    return planes


def _solve_sliding(net: Net, planes: dict, backend: str = "auto"):
    n = net.n_nodes
    x0 = net.nodes.copy()
    # unconstrained nodes keep their three coordinates; only held or sliding nodes need a basis of
    # their own
    constrained = net.fixed.any(axis=1)
    constrained[list(planes)] = True
    bases = {}
    for i in np.flatnonzero(constrained):
        normals = [np.eye(3)[c] for c in range(3) if net.fixed[i, c]] + [
            prm[:3] for prm in planes.get(int(i), ())
        ]
        offsets = [net.nodes[i, c] for c in range(3) if net.fixed[i, c]] + [
            prm[3] for prm in planes.get(int(i), ())
        ]
        x0[i], bases[int(i)] = _plane_basis(normals, np.array(offsets), net.nodes[i])
    k = np.full(n, 3)  # reduced coordinates per node
    k[list(bases)] = [len(b) for b in bases.values()]
    start = np.concatenate([[0], np.cumsum(k)])
    D = np.zeros((int(start[-1]), 3))  # the direction of each reduced coordinate in space
    node = np.repeat(np.arange(n), k)
    free = ~constrained
    D[start[:-1][free][:, None] + np.arange(3)] = np.eye(3)
    for i, b in bases.items():
        D[start[i] : start[i + 1]] = b
    rows = (3 * node[:, None] + np.arange(3)).ravel()
    T = sps.csr_matrix((D.ravel(), (rows, np.repeat(np.arange(len(D)), 3))), shape=(3 * n, len(D)))
    K = sps.kron(laplacian(net), sps.identity(3), format="csr")
    A = (T.T @ K @ T).tocsc()
    rhs = T.T @ (net.loads.reshape(-1) - K @ x0.reshape(-1))
    f = factorise(A, symmetric=True, backend=backend)
    y = f.solve(rhs)
    return (T @ y + x0.reshape(-1)).reshape(n, 3), f.backend
