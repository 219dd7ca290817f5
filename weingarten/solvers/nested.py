"""Nested relaxation: solve coarser nets first and start each finer net from the coarser solution.

Kinetic damping needs about 4 n iterations on an n x n net from a poor start, because the smooth
error decays slowest.  A start interpolated from the solution of the net with half the spacing
leaves only an O(h^2) smooth error, and the fine net then converges in about a third of the
iterations.  The coarse nets are solved the same way, recursively, and to a looser tolerance, since
their solutions only provide a start.  Every level converges to its own equilibrium, and the finest
to the same equilibrium as a plain ``relax`` (the start does not change the solution).

Examples
--------
>>> from weingarten.solvers.nested import prolong_grid
>>> prolong_grid([[0, 0, 0], [0, 1, 0], [1, 0, 0], [1, 1, 1]], 2).shape
(9, 3)
"""

from __future__ import annotations

import time

import numpy as np

from weingarten.net import Net
from weingarten.result import Result
from weingarten.solvers.relax import relax


def prolong_grid(Xc: np.ndarray, nc: int) -> np.ndarray:
    """Interpolate an nc x nc grid of nodes (row-major) bilinearly to the (2 nc - 1)^2 grid.

    The coarse nodes keep their positions at the even rows and columns of the fine grid; the new
    nodes are the means of their two (edge midpoints) or four (cell centres) coarse neighbours.

    Parameters
    ----------
    Xc : array_like, shape (nc * nc, 3)
        The coarse grid's positions (m), row-major: node i nc + j is at row i, column j.
    nc : int
        The number of nodes along each side of the coarse grid.

    Returns
    -------
    numpy.ndarray, shape ((2 nc - 1)^2, 3)
        The fine grid's positions (m), row-major.

    Examples
    --------
    >>> from weingarten.solvers.nested import prolong_grid
    >>> X = prolong_grid([[0, 0, 0], [0, 1, 0], [1, 0, 0], [1, 1, 1]], 2)
    >>> X[4].tolist(), X[5].tolist()
    ([0.5, 0.5, 0.25], [0.5, 1.0, 0.5])
    """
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
    """Relax ``nets`` (coarsest first), each from the prolonged solution of the one before.

    Net k starts from ``prolong(k, X_{k-1})`` (net 0 from its own positions); every net is relaxed
    by dynamic relaxation (``relax(..., method='dr')``), the coarser ones to ``coarse_tol`` and the
    finest to ``tol``.  Should a level not converge, the nets after it are not relaxed.

    Parameters
    ----------
    nets : list of weingarten.Net
        The nets, coarsest first.
    prolong : callable
        ``prolong(k, X)`` returns the start positions, shape (n_k, 3) (m), of net k from the
        solution X, shape (n_{k-1}, 3), of net k - 1 (e.g. with :func:`prolong_grid`).
    tol : float, default 1e-10
        The finest net's tolerance (relative residual, as in :func:`weingarten.relax`).
    coarse_tol : float, default 1e-7
        The coarser nets' tolerance: their solutions only provide a start.
    **options
        Further keyword options of :func:`weingarten.relax` (not ``tol``, ``x0`` or ``method``).

    Returns
    -------
    weingarten.result.Result
        The finest net's result or, where a level did not converge, that level's result with the
        reason prefixed by ``"level k (n nodes): "``.  ``result.history['levels']`` lists (nodes,
        iterations, seconds, converged) per level relaxed, and ``result.seconds`` is the total time
        (s).

    Raises
    ------
    ValueError
        When ``nets`` is empty (and as :func:`weingarten.relax` raises).

    Examples
    --------
    A 3 x 3 and a 5 x 5 grid of springs (q = 1 N/m), boundary held, under loads of 0.1 N (-z):

    >>> from weingarten.gallery.nets import quad_grid
    >>> from weingarten.solvers.nested import prolong_grid, relax_nested
    >>> def grid(n):
    ...     m = quad_grid(n, n)
    ...     net = m.spring_net(1.0).fix(m.boundary)
    ...     net.loads[:, 2] = -0.1
    ...     return net
    >>> r = relax_nested([grid(3), grid(5)], lambda k, X: prolong_grid(X, 3))
    >>> r.converged, r.nodes.shape
    (True, (25, 3))
    >>> [(nodes, converged) for nodes, _, _, converged in r.history["levels"]]
    [(9, True), (25, True)]
    """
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
