"""Direct sparse solve of a linear net (the force density method) — the reference for springs-only nets.

With zero-length springs of fixed tension coefficients q and fixed loads, equilibrium
sum_j q_ij (x_j - x_i) + f_i = 0 is linear and separates into the three coordinates: for each
coordinate c, with F the free and X the held nodes, L_FF x_F = f_F - L_FX x_X where L is the
q-weighted graph Laplacian.  Solved with scipy's sparse LU (SuperLU).

Nodes sliding on planes or lines (``Net.slide_on_plane``, ``slide_on_line``; Figure 16) keep the problem linear
but couple the coordinates: such a node is x = x_0 + s e_1 + t e_2 with e_1, e_2 an orthonormal basis of its
plane (two planes, or a line: x = x_0 + s e along it), and the total potential 1/2 x^T (L (x) I_3) x - f.x is
minimised over the reduced coordinates, x = T y + x_0:  T^T K T y = T^T (f - K x_0), K = L (x) I_3.
"""
from __future__ import annotations

import time

import numpy as np
import scipy.sparse as sps
from scipy.sparse.linalg import splu

from ..elements.slides import BY_CODE, SPHERE
from ..elements.springs import laplacian as _laplacian
from ..net import Net

LINEAR = {"springs", "loads", "slide"}


def laplacian(net: Net) -> sps.csr_matrix:
    """The q-weighted graph Laplacian of the net's springs (n x n)."""
    return _laplacian(net.n_nodes, net.springs, net.q)


def is_linear(net: Net) -> bool:
    """True when solve_linear can take the net: springs, fixed loads, and slides on planes and lines."""
    return set(net.features) <= LINEAR and not np.any(net.slide_kind == SPHERE)


def solve_linear(net: Net):
    """Exact equilibrium of a springs-only net with fixed loads, and nodes sliding on planes or lines:
    (positions (n, 3), seconds)."""
    if set(net.features) - LINEAR:
        raise ValueError(f"solve_linear handles springs-only nets with fixed loads and plane or line slides, not "
                         f"{net.features} (use relax or newton)")
    if np.any(net.slide_kind == SPHERE):
        raise ValueError("solve_linear: sliding on a sphere is nonlinear; only plane and line slides are linear "
                         "(use relax or newton)")
    net.validate()
    t0 = time.perf_counter()
    if len(net.slide_nodes):
        return _solve_sliding(net), time.perf_counter() - t0
    Lp = laplacian(net).tocsc()
    X = net.nodes.copy()
    for c in range(3):
        free = ~net.fixed[:, c]
        if not free.any():
            continue
        F = np.flatnonzero(free)
        H = np.flatnonzero(~free)
        LFF = Lp[F][:, F].tocsc()
        rhs = net.loads[F, c] - Lp[F][:, H] @ net.nodes[H, c]
        X[F, c] = splu(LFF).solve(rhs)
    return X, time.perf_counter() - t0


def _plane_basis(normals, point_offsets, x_start):
    """A point on the intersection of the planes n_k . x = d_k nearest x_start, and an orthonormal basis of
    the directions left free (3 - rank of the normals)."""
    N = np.asarray(normals, float)
    x0 = x_start + np.linalg.lstsq(N, point_offsets - N @ x_start, rcond=None)[0]
    _, sv, vt = np.linalg.svd(N)
    rank = int(np.sum(sv > 1e-12 * sv.max()))
    return x0, vt[rank:]


def _solve_sliding(net: Net) -> np.ndarray:
    n = net.n_nodes
    planes = {}
    for i, code, prm in zip(net.slide_nodes, net.slide_kind, net.slide_params):
        c, N, _ = BY_CODE[int(code)].constraints(net.nodes[i], prm)     # linear rows N x = N x_i - c
        for row, cv in zip(N, c):
            planes.setdefault(int(i), []).append(np.array([*row, row @ net.nodes[i] - cv]))
    x0 = net.nodes.copy()
    # unconstrained nodes keep their three coordinates; only held or sliding nodes need a basis of their own
    constrained = net.fixed.any(axis=1)
    constrained[list(planes)] = True
    bases = {}
    for i in np.flatnonzero(constrained):
        normals = [np.eye(3)[c] for c in range(3) if net.fixed[i, c]] + [prm[:3] for prm in planes.get(int(i), ())]
        offsets = [net.nodes[i, c] for c in range(3) if net.fixed[i, c]] + [prm[3] for prm in planes.get(int(i), ())]
        x0[i], bases[int(i)] = _plane_basis(normals, np.array(offsets), net.nodes[i])
    k = np.full(n, 3)                        # reduced coordinates per node
    k[list(bases)] = [len(b) for b in bases.values()]
    start = np.concatenate([[0], np.cumsum(k)])
    D = np.zeros((int(start[-1]), 3))        # the direction of each reduced coordinate in space
    node = np.repeat(np.arange(n), k)
    free = ~constrained
    D[start[:-1][free][:, None] + np.arange(3)] = np.eye(3)
    for i, b in bases.items():
        D[start[i]:start[i + 1]] = b
    rows = (3 * node[:, None] + np.arange(3)).ravel()
    T = sps.csr_matrix((D.ravel(), (rows, np.repeat(np.arange(len(D)), 3))), shape=(3 * n, len(D)))
    K = sps.kron(laplacian(net), sps.identity(3), format="csr")
    A = (T.T @ K @ T).tocsc()
    rhs = T.T @ (net.loads.reshape(-1) - K @ x0.reshape(-1))
    y = splu(A).solve(rhs)
    return (T @ y + x0.reshape(-1)).reshape(n, 3)
