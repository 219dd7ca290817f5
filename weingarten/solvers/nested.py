"""Nested relaxation: solve on coarser nets first and start each finer net from the coarser solution.

Kinetic damping needs about 4 n iterations on an n x n net from a poor start, because the smooth
error decays slowest.  A start interpolated from the solution of the net with half the spacing leaves
only an O(h^2) smooth error, and the fine net then converges in about a third of the iterations.  The
coarse nets are solved the same way, recursively, and to a looser tolerance, since their solutions
only provide a start.  Every level converges to its own equilibrium, and the finest to the same
equilibrium as a plain ``relax`` (the start does not change the solution).
"""

from __future__ import annotations

import time

import numpy as np

from weingarten.net import Net
from weingarten.result import Result
from weingarten.solvers.relax import relax


def prolong_grid(Xc: np.ndarray, nc: int) -> np.ndarray:
    """Bilinear interpolation of an nc x nc grid of nodes (row-major) to the (2 nc - 1)^2 grid."""
    n = 2 * nc - 1
    C = np.asarray(Xc, float).reshape(nc, nc, 3)
    F = np.zeros((n, n, 3))
    F[::2, ::2] = C
    F[1::2, ::2] = 0.5 * (C[:-1] + C[1:])
    F[::2, 1::2] = 0.5 * (C[:, :-1] + C[:, 1:])
    F[1::2, 1::2] = 0.25 * (C[:-1, :-1] + C[1:, :-1] + C[:-1, 1:] + C[1:, 1:])
    return F.reshape(-1, 3)


def relax_nested(
    nets: list[Net], prolong, tol: float = 1e-10, coarse_tol: float = 1e-7, **options
) -> Result:
    """Relax ``nets`` (coarsest first): net k starts from ``prolong(k, X_{k-1})``; the finest to ``tol``.

    Returns the finest net's :class:`Result`; ``result.history['levels']`` lists (nodes, iterations,
    seconds, converged) per level, and ``result.seconds`` is the total time."""
    if not nets:
        raise ValueError("relax_nested: no nets given")
    t0 = time.perf_counter()
    levels = []
    X = None
    r = None
    for k, net in enumerate(nets):
        x0 = None if X is None else prolong(k, X)
        r = relax(net, tol=tol if k == len(nets) - 1 else coarse_tol, x0=x0, method="dr", **options)
        levels.append((net.n_nodes, r.iterations, r.seconds, r.converged))
        if not r.converged:
            r.reason = f"level {k} ({net.n_nodes} nodes): {r.reason}"
            break
        X = r.nodes
    r.history["levels"] = levels
    r.seconds = time.perf_counter() - t0
    return r
