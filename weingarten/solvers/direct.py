"""Direct sparse solve of a linear net (the force density method) — the reference for springs-only nets.

With zero-length springs of fixed tension coefficients q and fixed loads, equilibrium
sum_j q_ij (x_j - x_i) + f_i = 0 is linear and separates into the three coordinates: for each
coordinate c, with F the free and X the held nodes, L_FF x_F = f_F - L_FX x_X where L is the
q-weighted graph Laplacian.  Solved once per distinct set of free nodes
(:func:`coordinate_groups`), by CHOLMOD where it is installed and the matrix definite, by scipy's SuperLU otherwise
(:mod:`weingarten.solvers.factor`).

Nodes sliding on planes or lines (``Net.slide_on_plane``, ``slide_on_line``; Figure 16) keep the problem linear
but couple the coordinates: such a node is x = x_0 + s e_1 + t e_2 with e_1, e_2 an orthonormal basis of its
plane (two planes, or a line: x = x_0 + s e along it), and the total potential 1/2 x^T (L (x) I_3) x - f.x is
minimised over the reduced coordinates, x = T y + x_0:  T^T K T y = T^T (f - K x_0), K = L (x) I_3.
"""

from __future__ import annotations

import time

import numpy as np
import scipy.sparse as sps

from weingarten.elements.slides import BY_CODE, SPHERE
from weingarten.elements.springs import laplacian as _laplacian
from weingarten.net import Net
from weingarten.solvers.factor import factorise

LINEAR = {"springs", "loads", "slide"}


def laplacian(net: Net) -> sps.csr_matrix:
    """The q-weighted graph Laplacian of the net's springs (n x n)."""
    return _laplacian(net.n_nodes, net.springs, net.q)


def is_linear(net: Net) -> bool:
    """True when solve_linear can take the net: every group in it linear (springs, and slides on planes and
    lines; :meth:`~weingarten.elements.base.Group.linear`), with fixed loads."""
    return all(g.linear() for g in net.active_groups())


class LinearSolution(tuple):
    """What :func:`solve_linear` returns: it unpacks as (positions (n, 3) m, seconds), and carries ``backend``
    ('cholmod' or 'superlu': the factorisation used, :mod:`weingarten.solvers.factor`) and ``factorisations``
    (how many: one per distinct set of free coordinates)."""

    def __new__(cls, X, seconds, backend, factorisations):
        self = super().__new__(cls, (X, seconds))
        self.nodes, self.seconds, self.backend, self.factorisations = (
            X,
            seconds,
            backend,
            factorisations,
        )
        return self

    def __getnewargs__(self):  # pickle and copy (a process pool's result, a cache)
        return self.nodes, self.seconds, self.backend, self.factorisations


def coordinate_groups(fixed) -> list:
    """The coordinates (0, 1, 2) grouped by their set of free nodes: [(free node indices, [coordinates])], the
    coordinates that every node holds left out.  One factorisation of L_FF serves each group."""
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


def solve_linear(net: Net, backend: str = "auto") -> LinearSolution:
    """Exact equilibrium of a springs-only net with fixed loads, and nodes sliding on planes or lines:
    (positions (n, 3), seconds), with the factorisation used (``backend``: 'auto': CHOLMOD when scikit-sparse is
    installed and L_FF is definite, SuperLU otherwise; 'cholmod'; 'superlu') and the number of factorisations:
    L_FF is factorised once per distinct set of free coordinates (once where every node is held in all three or
    none) and the coordinates sharing it are solved together."""
    if set(net.features) - LINEAR:
        raise ValueError(
            f"solve_linear handles springs-only nets with fixed loads and plane or line slides, not "
            f"{net.features} (use relax or newton)"
        )
    if np.any(net.slide_kind == SPHERE):
        raise ValueError(
            "solve_linear: sliding on a sphere is nonlinear; only plane and line slides are linear "
            "(use relax or newton)"
        )
    net.validate()
    t0 = time.perf_counter()
    if len(net.slide_nodes):
        X, used = _solve_sliding(net, backend)
        return LinearSolution(X, time.perf_counter() - t0, used, 1)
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
    return LinearSolution(
        X, time.perf_counter() - t0, "+".join(sorted(set(used))) or "none", len(used)
    )


def _plane_basis(normals, point_offsets, x_start):
    """A point on the intersection of the planes n_k . x = d_k nearest x_start, and an orthonormal basis of
    the directions left free (3 - rank of the normals)."""
    N = np.asarray(normals, float)
    x0 = x_start + np.linalg.lstsq(N, point_offsets - N @ x_start, rcond=None)[0]
    _, sv, vt = np.linalg.svd(N)
    rank = int(np.sum(sv > 1e-12 * sv.max()))
    return x0, vt[rank:]


def _solve_sliding(net: Net, backend: str = "auto"):
    n = net.n_nodes
    planes = {}
    for i, code, prm in zip(net.slide_nodes, net.slide_kind, net.slide_params):
        c, N, _ = BY_CODE[int(code)].constraints(net.nodes[i], prm)  # linear rows N x = N x_i - c
        for row, cv in zip(N, c):
            planes.setdefault(int(i), []).append(np.array([*row, row @ net.nodes[i] - cv]))
    x0 = net.nodes.copy()
    # unconstrained nodes keep their three coordinates; only held or sliding nodes need a basis of their own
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
