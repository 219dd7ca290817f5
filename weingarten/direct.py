"""Direct sparse solve of a linear net (the force density method) — the reference for springs-only nets.

With zero-length springs of fixed tension coefficients q and fixed loads, equilibrium
sum_j q_ij (x_j - x_i) + f_i = 0 is linear and separates into the three coordinates: for each
coordinate c, with F the free and X the held nodes, L_FF x_F = f_F - L_FX x_X where L is the
q-weighted graph Laplacian.  Solved with scipy's sparse LU (SuperLU).
"""
from __future__ import annotations

import time

import numpy as np
import scipy.sparse as sps
from scipy.sparse.linalg import splu

from .net import Net


def laplacian(net: Net) -> sps.csr_matrix:
    n = net.n_nodes
    i, j = net.springs[:, 0], net.springs[:, 1]
    q = net.q
    rows = np.concatenate([i, j, i, j])
    cols = np.concatenate([i, j, j, i])
    vals = np.concatenate([q, q, -q, -q])
    return sps.csr_matrix((vals, (rows, cols)), shape=(n, n))


def solve_linear(net: Net):
    """Exact equilibrium of a springs-only net with fixed loads: (positions (n, 3), seconds)."""
    if set(net.features) - {"springs", "loads"}:
        raise ValueError(f"solve_linear handles springs-only nets with fixed loads, not {net.features}")
    net.validate()
    t0 = time.perf_counter()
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
