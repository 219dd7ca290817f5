"""A multilevel solve of linear nets (issue 16, section 2, a first step): smoothed-aggregation algebraic multigrid
(pyamg, the optional extra ``multilevel``) as the preconditioner of conjugate gradients on L_FF x = b, the
coarsening built from the net's own graph (no grid hierarchy from the caller).

For a springs-only net (fixed loads, no slides) each group of coordinates with the same free nodes
(:func:`weingarten.solvers.direct.coordinate_groups`) shares one hierarchy; each coordinate is iterated until its
residual is at most ``tol`` times its right-hand side (relative, 2-norm).  The iteration counts, which multigrid
keeps roughly constant as a net is refined, are returned with the positions.  Not yet: nonlinear nets (the
Newton-Krylov and FAS parts of section 2) and a ``relax(method=...)`` choice.
"""
from __future__ import annotations

import time

import numpy as np

from ..net import Net
from .direct import LINEAR, coordinate_groups, laplacian


class MultilevelSolution(tuple):
    """(positions (n, 3) m, seconds), with ``iterations`` (per coordinate), ``relative_residual`` (the largest
    ||b - L_FF x|| / ||b||), ``levels`` and ``backend`` ('pyamg-sa-cg')."""

    def __new__(cls, X, seconds, iterations, relative_residual, levels):
        self = super().__new__(cls, (X, seconds))
        self.nodes, self.seconds, self.iterations = X, seconds, iterations
        self.relative_residual, self.levels, self.backend = relative_residual, levels, "pyamg-sa-cg"
        return self

    def __getnewargs__(self):
        return self.nodes, self.seconds, self.iterations, self.relative_residual, self.levels


def solve_multilevel(net: Net, tol: float = 1e-10, max_iterations: int = 500) -> MultilevelSolution:
    """The equilibrium of a springs-only net with fixed loads by smoothed-aggregation AMG-preconditioned CG.
    RuntimeError, naming the coordinate and its residual, when ``max_iterations`` do not reach ``tol``."""
    try:
        import pyamg
    except ImportError:
        raise ImportError("solve_multilevel needs pyamg: pip install 'weingarten[multilevel]'") from None
    if set(net.features) - LINEAR or len(net.slide_nodes):
        raise ValueError(f"solve_multilevel handles springs-only nets with fixed loads (no slides yet), not "
                         f"{net.features} (use solve_linear, relax or newton)")
    if not tol > 0:
        raise ValueError(f"solve_multilevel: tol must be positive, got {tol}")
    net.validate()
    if np.any(net.q <= 0):
        e = int(np.flatnonzero(net.q <= 0)[0])
        raise ValueError(f"solve_multilevel: spring {e} has q = {net.q[e]} <= 0; conjugate gradients need a positive "
                         "definite stiffness (use solve_linear for struts)")
    t0 = time.perf_counter()
    Lp = laplacian(net).tocsr()
    X = net.nodes.copy()
    iterations, worst, levels = [0, 0, 0], 0.0, 0
    for F, cs in coordinate_groups(net.fixed):
        H = np.flatnonzero(np.isin(np.arange(net.n_nodes), F, invert=True))
        LF = Lp[F]
        A = LF[:, F].tocsr()
        ml = pyamg.smoothed_aggregation_solver(A, symmetry="symmetric", max_coarse=500)
        levels = max(levels, len(ml.levels))
        for c in cs:
            b = net.loads[F, c] - LF[:, H] @ net.nodes[H, c]
            nb = float(np.linalg.norm(b))
            if nb == 0.0:
                X[F, c] = 0.0
                continue
            res = []
            x = ml.solve(b, tol=tol, accel="cg", maxiter=max_iterations, residuals=res)
            rel = float(np.linalg.norm(b - A @ x)) / nb
            iterations[c] = len(res) - 1
            if not rel <= 10 * tol:
                raise RuntimeError(f"solve_multilevel: coordinate {'xyz'[c]} stopped after {len(res) - 1} iterations "
                                   f"at relative residual {rel:.2e} (tol {tol:g})")
            worst = max(worst, rel)
            X[F, c] = x
    return MultilevelSolution(X, time.perf_counter() - t0, iterations, worst, levels)
