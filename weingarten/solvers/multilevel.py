"""A multilevel solve of linear nets: smoothed-aggregation algebraic multigrid and CG.

Smoothed-aggregation algebraic multigrid is the preconditioner of conjugate gradients on
L_FF X = B, the coarsening built from the net's own graph (no grid hierarchy from the caller).

Two backends: 'weingarten' (the default, :mod:`weingarten.solvers.amg`: numba kernels, the three
coordinates iterated together through one hierarchy) and 'pyamg' (pyamg's
smoothed_aggregation_solver, the optional extra ``multilevel``: the comparison, each coordinate
iterated alone).  For a springs-only net (fixed loads, no slides) each group of coordinates with
the same free nodes (:func:`weingarten.solvers.direct.coordinate_groups`) shares one hierarchy;
each coordinate is iterated until its residual is at most ``tol`` times its right-hand side
(relative, 2-norm).  The iteration counts, which multigrid keeps roughly constant as a net is
refined, are returned with the positions.  Nonlinear nets take Newton's Krylov steps instead
(``newton(linear='krylov')``).

Examples
--------
>>> import weingarten as wg
>>> from weingarten.solvers.multilevel import solve_multilevel
>>> net = wg.Net([[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]],
...              q=[1.0, 1.0], loads=[[0, 0, 0], [0, 0, -1], [0, 0, 0]]).fix([0, 2])
>>> X = solve_multilevel(net).nodes
>>> X[1].round(10).tolist()
[1.0, 0.0, -0.5]
"""

from __future__ import annotations

import time

import numpy as np

from weingarten.elements.base import ConstraintGroup
from weingarten.elements.springs import spring_forces
from weingarten.net import Net
from weingarten.result import Result
from weingarten.solvers import amg
from weingarten.solvers.direct import coordinate_groups, is_linear, laplacian, stiffness
from weingarten.system import evaluate

#: solve_multilevel(residual_tol=...) tightens CG's tolerance by 100 at a time down to this
TIGHTEST = 1e-15


def _forces(net: Net, X, edges, weights) -> np.ndarray:
    """Return the loads plus the springs' forces at X (N), by the compiled springs kernel."""
    f = net.loads.astype(float).reshape(-1).copy()
    spring_forces(
        np.ascontiguousarray(X, dtype=float).reshape(-1),
        np.ascontiguousarray(edges[:, 0], dtype=np.int64),
        np.ascontiguousarray(edges[:, 1], dtype=np.int64),
        np.ascontiguousarray(weights, dtype=float),
        f,
    )
    return f.reshape(-1, 3)


def _cg(system, X, tol, max_iterations, iterations, first: bool) -> float:
    """Iterate one coordinate group's CG from X's current values, writing X; return ||r|| / ||b||.

    The first pass starts from 0; a later one solves for the correction A c = B - A x to
    ``tol`` ||B|| (its own tolerance scaled by ||B|| / ||B - A x||, the smallest over the
    coordinates), through the same hierarchy.  The iterations are added to ``iterations``.
    """
    F, cs, perm, A, B, h = system
    inv = np.argsort(perm) if perm is not None else None
    x = X[np.ix_(F, cs)]
    if perm is not None:
        x = x[perm]
    nb = np.linalg.norm(B, axis=0)
    rhs = B if first else B - A @ x
    nr = np.linalg.norm(rhs, axis=0)
    live = nr > 0
    if not first and not live.any():
        return 0.0
    scale = float(np.min(nb[live] / nr[live])) if not first else 1.0
    try:
        sol = amg.solve(
            A,
            rhs,
            tol=tol * scale,
            max_iterations=max_iterations,
            h=h,
            labels=[f"coordinate {'xyz'[c]}" for c in cs],
        )
    except RuntimeError as exc:
        raise RuntimeError(f"solve_multilevel: {exc}") from None
    xs = sol.X.reshape(len(F), -1) + (0.0 if first else x)
    rel = np.linalg.norm(B - A @ xs, axis=0) / np.where(nb > 0, nb, 1.0)
    if inv is not None:
        xs = xs[inv]
    X[np.ix_(F, cs)] = xs
    for c, its in zip(cs, sol.iterations):
        iterations[c] += its
    return float(rel.max())


def _locality_order(A):
    """Return a reverse Cuthill-McKee order of A's rows where its bandwidth exceeds 4 sqrt(n).

    Such a net is numbered at random, as a Delaunay triangulation of random points: its kernels then
    miss the cache on every neighbour; at 200,000 nodes the order made a CG iteration 2.4 x faster
    and the aggregation better, 36 iterations instead of 43.  None where the numbering is already
    local (a grid's rows).
    """
    from scipy.sparse.csgraph import reverse_cuthill_mckee

    Ac = A.tocoo()
    n = A.shape[0]
    if n < 2 or not len(Ac.row) or np.abs(Ac.row - Ac.col).max() <= 4 * np.sqrt(n):
        return None
    return reverse_cuthill_mckee(A.tocsr(), symmetric_mode=True)


def solve_multilevel(
    net: Net,
    *,
    tol: float = 1e-10,
    max_iterations: int = 500,
    backend: str = "weingarten",
    residual_tol: float | None = None,
) -> Result:
    """Return the equilibrium of a springs-only net with fixed loads by AMG-preconditioned CG.

    Smoothed-aggregation AMG preconditions conjugate gradients on L_FF X = B (module docstring),
    one hierarchy per group of coordinates with the same free nodes.

    Parameters
    ----------
    net : weingarten.Net
        A net of springs (every q > 0, N/m) and fixed loads, without slides.
    tol : float, default 1e-10
        Each coordinate is iterated to ||b - L_FF x|| <= tol ||b|| (2-norm).
    max_iterations : int, default 500
        The cap on CG iterations per coordinate (group).
    backend : {'weingarten', 'pyamg'}, default 'weingarten'
        'weingarten': :mod:`weingarten.solvers.amg`, the coordinates iterated together; 'pyamg':
        pyamg's smoothed_aggregation_solver (the optional extra ``multilevel``), each coordinate
        alone.
    residual_tol : float, optional
        Also iterate until the Result's residual (as relax measures it: the largest node residual
        over the largest member force) is at most this: CG continues from its state with ``tol``
        divided by 100 at a time, down to TIGHTEST, through the same hierarchies (the 'weingarten'
        backend only).  The Result's ``converged`` then says whether it was met.

    Returns
    -------
    Result
        The equilibrium (``solver`` 'multilevel', converged: every coordinate met ``tol``;
        :func:`weingarten.system.evaluate` measures its residuals, reactions, members and the
        residual as relax does).  ``iterations`` is the largest count of CG iterations of a
        coordinate; ``stats`` holds ``cg_iterations`` (per coordinate x, y, z; 0 for a coordinate
        every node holds), ``relative_residual`` (the largest ||b - L_FF x|| / ||b||), ``levels``
        (of the largest hierarchy), ``backend`` ('weingarten-sa-cg' or 'pyamg-sa-cg') and
        ``setup_seconds`` (the hierarchies' share of ``seconds``, s).  ``seconds`` is the solve's
        time; unpacking it as (positions, seconds) still works, with a DeprecationWarning.

    Raises
    ------
    ValueError
        When ``backend`` is not 'weingarten' or 'pyamg'; the net has features other than springs
        and loads, or slides; ``tol`` is not positive; a spring has q <= 0 (use solve_linear for
        struts); or ``net.validate()`` finds the net invalid.
    ImportError
        When ``backend='pyamg'`` and pyamg is not installed.
    RuntimeError
        Naming the coordinate and its residual, when ``max_iterations`` do not reach ``tol``.

    Examples
    --------
    A load of 1 N (-z) on the middle node of a chain of two springs (q = 1 N/m) between held ends:

    >>> import weingarten as wg
    >>> from weingarten.solvers.multilevel import solve_multilevel
    >>> net = wg.Net([[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]],
    ...              q=[1.0, 1.0], loads=[[0, 0, 0], [0, 0, -1], [0, 0, 0]]).fix([0, 2])
    >>> sol = solve_multilevel(net, tol=1e-12)
    >>> sol.nodes[1].round(10).tolist(), sol.stats["relative_residual"] <= 1e-11
    ([1.0, 0.0, -0.5], True)
    >>> sol.stats["backend"], sol.stats["levels"], sol.stats["cg_iterations"]
    ('weingarten-sa-cg', 1, [1, 0, 1])
    """
    if backend not in ("weingarten", "pyamg"):
        raise ValueError(
            f"solve_multilevel: backend must be 'weingarten' or 'pyamg', got {backend!r}"
        )
    if backend == "pyamg":
        try:
            import pyamg
        except ImportError:
            raise ImportError(
                "solve_multilevel(backend='pyamg') needs "
                "pyamg: pip install 'weingarten[multilevel]'"
            ) from None
    if not is_linear(net) or any(isinstance(g, ConstraintGroup) for g in net.active_groups()):
        raise ValueError(
            f"solve_multilevel handles springs-only nets with fixed loads (no slides yet), not "
            f"{net.features} (use solve_linear, relax or newton)"
        )
    if not tol > 0:
        raise ValueError(f"solve_multilevel: tol must be positive, got {tol}")
    net.validate()
    edges, weights = stiffness(net)
    if np.any(weights <= 0):
        e = int(np.flatnonzero(weights <= 0)[0])
        raise ValueError(
            f"solve_multilevel: edge {e} (nodes {edges[e].tolist()}) has tension "
            f"coefficient q = {weights[e]} <= 0 (N/m); conjugate gradients need a "
            "positive definite stiffness (use solve_linear for struts)"
        )
    t0 = time.perf_counter()
    Lp = laplacian(net).tocsr()
    X = net.nodes.copy()
    iterations, worst, levels, setup = [0, 0, 0], 0.0, 0, 0.0
    groups = coordinate_groups(net.fixed)
    systems = []  # (F, cs, perm, A, B, hierarchy): kept for a tightened pass
    for gi, (F, cs) in enumerate(groups):
        H = np.flatnonzero(np.isin(np.arange(net.n_nodes), F, invert=True))
        LF = Lp[F]
        if gi == len(groups) - 1:
            del Lp  # (the peak memory: L is not needed any more)
        A = LF[:, F].tocsr()
        B = net.loads[F][:, cs] - LF[:, H] @ net.nodes[H][:, cs]
        del LF
        nb = np.linalg.norm(B, axis=0)
        if backend == "weingarten":
            t1 = time.perf_counter()
            perm = _locality_order(A)
            if perm is not None:
                A, B = A[perm][:, perm].tocsr(), B[perm]
            h = amg.hierarchy(A)
            setup += time.perf_counter() - t1
            levels = max(levels, len(h.levels))
            systems.append((F, cs, perm, A, B, h))
            worst = max(worst, _cg(systems[-1], X, tol, max_iterations, iterations, first=True))
            continue
        t1 = time.perf_counter()
        ml = pyamg.smoothed_aggregation_solver(A, symmetry="symmetric", max_coarse=500)
        setup += time.perf_counter() - t1
        levels = max(levels, len(ml.levels))
        for col, c in enumerate(cs):
            b = B[:, col]
            if nb[col] == 0.0:
                X[F, c] = 0.0
                continue
            res = []
            x = ml.solve(b, tol=tol, accel="cg", maxiter=max_iterations, residuals=res)
            rel = float(np.linalg.norm(b - A @ x)) / nb[col]
            iterations[c] = len(res) - 1
            if not rel <= 10 * tol:
                raise RuntimeError(
                    f"solve_multilevel: coordinate {'xyz'[c]} stopped after {len(res) - 1} "
                    f"iterations at relative residual {rel:.2e} (tol {tol:g})"
                )
            worst = max(worst, rel)
            X[F, c] = x
    measure = residual_tol if residual_tol is not None else np.inf
    r = evaluate(
        net, X, measure, "multilevel", max(iterations), t0, forces=_forces(net, X, edges, weights)
    )
    inner = tol
    while residual_tol is not None and systems and not r.converged and inner > TIGHTEST:
        inner = max(inner * 0.01, TIGHTEST)
        try:
            worst = max([_cg(sm, X, inner, max_iterations, iterations, False) for sm in systems])
        except RuntimeError:
            break  # a tighter tolerance out of reach (rounding): the state as measured
        r = evaluate(
            net,
            X,
            measure,
            "multilevel",
            max(iterations),
            t0,
            forces=_forces(net, X, edges, weights),
        )
    seconds = time.perf_counter() - t0
    r.seconds, r._unpacks = seconds, True
    if r.converged:
        r.reason = f"converged: ||b - L_FF x|| <= {inner:g} ||b|| in every coordinate"
    r.stats.update(
        cg_iterations=iterations,
        relative_residual=worst,
        levels=levels,
        backend="weingarten-sa-cg" if backend == "weingarten" else "pyamg-sa-cg",
        setup_seconds=setup,
    )
    return r
