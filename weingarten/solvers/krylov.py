"""Newton-Krylov with a multigrid preconditioner for large nonlinear nets.

Films (with the relaxation's regularised film nodes), folds, pressure, own weight and springs
together, at sizes where a sparse factorisation of the Jacobian is too dear.

The residual is the relaxation's own: the generated numba driver's forces
(:mod:`weingarten.solvers.driver`), projected at the regularised film nodes
(:mod:`weingarten.elements.tangent`), zero at held coordinates.  Each Newton step solves J d = -r
inexactly by GMRES, right-preconditioned (so that GMRES minimises the true residual), with

- J v by a forward difference of the residual, (r(x + eps v) - r(x)) / eps,
  eps = sqrt(machine epsilon) (1 + |x|) / |v| (Jacobian-free: no assembly, one residual per GMRES
  iteration);
- the preconditioner -(L (x) I3)^-1 applied by one V-cycle of our smoothed-aggregation multigrid
  (:mod:`weingarten.solvers.amg`) to the three coordinates at once, L the graph Laplacian of the
  net's own edges weighted by the springs' q and, on film triangles' edges, the films' mean |T| (a
  film's area Hessian is T times a surface Laplacian to leading order, its tangential part there
  the regularising springs');
- the forcing term min(0.1, sqrt(|r| / |r_0|)) and a backtracking line search on |r|.

Refused (ValueError, naming it): constraints (bars, slides, a prescribed volume: use newton or
relax), and nodes held in some coordinates but not all (the preconditioner is one scalar Laplacian
for the three coordinates).

Examples
--------
>>> import weingarten as wg
>>> from weingarten.solvers.krylov import newton_krylov
>>> net = wg.Net([[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]],
...              q=[1.0, 1.0], loads=[[0, 0, 0], [0, 0, -1], [0, 0, 0]]).fix([0, 2])
>>> newton_krylov(net).converged
True
"""

from __future__ import annotations

import time

import numpy as np
import scipy.sparse as sps

from weingarten.elements.base import ConstraintGroup, ProjectionGroup
from weingarten.elements.springs import laplacian
from weingarten.elements.tangent import film_only_nodes
from weingarten.net import Net
from weingarten.result import Result
from weingarten.solvers import amg
from weingarten.solvers.dr import Work
from weingarten.solvers.driver import driver
from weingarten.system import Constraints, result_of_state


def preconditioner_laplacian(net: Net) -> sps.csr_matrix:
    """Return the preconditioner's L (n x n): the groups' shares as one weighted graph Laplacian.

    The shares are :meth:`~weingarten.elements.base.Group.laplacian_weights`: springs by |q|, film
    triangles' edges by the films' mean |T|, cables by |T|/L.

    Parameters
    ----------
    net : weingarten.Net
        The net.

    Returns
    -------
    scipy.sparse.csr_matrix, shape (n, n)
        The Laplacian (N/m).

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.solvers.krylov import preconditioner_laplacian
    >>> net = wg.Net([[0, 0, 0], [1, 0, 0], [2, 0, 0]], springs=[[0, 1], [1, 2]], q=[1.0, -2.0])
    >>> preconditioner_laplacian(net).toarray().tolist()
    [[1.0, -1.0, 0.0], [-1.0, 3.0, -2.0], [0.0, -2.0, 2.0]]
    """
    parts = [
        w
        for w in (g.laplacian_weights(net.nodes) for g in net.groups.values() if len(g))
        if w is not None
    ]
    edges = np.concatenate([e for e, _ in parts])
    weights = np.concatenate([w for _, w in parts])
    return laplacian(net.n_nodes, edges, weights).tocsr()


def newton_krylov(
    net: Net,
    tol: float = 1e-10,
    max_iterations: int = 40,
    x0=None,
    film_tangent: str = "auto",
    gmres_iterations: int = 80,
) -> Result:
    """Solve for the equilibrium of ``net`` by Jacobian-free Newton-Krylov with a multigrid cycle.

    The multigrid V-cycle is the preconditioner (module docstring); the residual is the one relax
    measures, to ``tol``.
    RuntimeError-free: a run that does not converge returns its best state with converged False
    and the reason (iteration cap, or a line search that found no decrease).

    Parameters
    ----------
    net : weingarten.Net
        A net without constraints whose nodes are held in all coordinates or none, every free node
        on a spring, cable or film triangle.
    tol : float, default 1e-10
        The relative tolerance: max residual <= tol x largest member force.
    max_iterations : int, default 40
        The cap on Newton steps.
    x0 : array_like, shape (n, 3), optional
        Start positions (m) instead of ``net.nodes`` (held coordinates are taken from the net).
    film_tangent : {'auto', 'off'}, default 'auto'
        As in :func:`~weingarten.solvers.relax.relax`: 'auto' regularises the film nodes that
        nothing else touches; 'off' does not.
    gmres_iterations : int, default 80
        The most GMRES iterations per Newton step (one cycle, no restart).

    Returns
    -------
    weingarten.result.Result
        The result (``solver`` 'newton-krylov'); ``stats['krylov_iterations']`` counts the GMRES
        iterations and ``stats['linear_solver']`` is 'gmres + multigrid (k levels)'.

    Raises
    ------
    ValueError
        When ``tol`` is not positive; the net has constraint groups (they need multipliers: use
        newton or relax) or a node held in some coordinates but not all; ``film_tangent`` is not
        'auto' or 'off'; a free node is on no spring, cable or film triangle; ``x0`` has the wrong
        shape or a non-finite coordinate; or ``net.validate()`` finds the net invalid.

    Examples
    --------
    A load of 1 N (-z) on the middle node of a chain of two springs (q = 1 N/m) between held ends:

    >>> import weingarten as wg
    >>> from weingarten.solvers.krylov import newton_krylov
    >>> net = wg.Net([[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]],
    ...              q=[1.0, 1.0], loads=[[0, 0, 0], [0, 0, -1], [0, 0, 0]]).fix([0, 2])
    >>> r = newton_krylov(net)
    >>> r.solver, r.converged, [round(float(v), 6) for v in r.nodes[1]]
    ('newton-krylov', True, [1.0, 0.0, -0.5])
    >>> newton_krylov(net.copy().fix(1, "z"))
    Traceback (most recent call last):
    ...
    ValueError: newton_krylov: node 1 is held in some coordinates but not all (use newton or relax)
    """
    if not tol > 0:
        raise ValueError(f"newton_krylov: tol must be > 0, got {tol}")
    net.validate()
    bad = [g.NAME for g in net.groups.values() if isinstance(g, ConstraintGroup) and g.features()]
    if bad:
        raise ValueError(
            f"newton_krylov: the constraint group{'s' if len(bad) > 1 else ''} {', '.join(bad)} "
            f"need multipliers (use newton or relax)"
        )
    part = net.fixed.any(axis=1) & ~net.fixed.all(axis=1)
    if part.any():
        raise ValueError(
            f"newton_krylov: node {int(np.flatnonzero(part)[0])} is held in some coordinates but "
            "not all (use newton or relax)"
        )
    if film_tangent not in ("auto", "off"):
        raise ValueError(f"film_tangent must be 'auto' or 'off', got {film_tangent!r}")
    if (
        film_tangent == "auto"
        and net.group("films") is not None
        and net.group("film_tangent") is None
        and len(film_only_nodes(net))
    ):
        net = net.copy().regularise_film()
    t0 = time.perf_counter()
    drv = driver(net.features)
    w = Work(net, x0)
    groups = net.active_groups()
    for g in groups:
        g.prepare(drv, w.x, w.f, w.args, w.A)
    projecting = [g for g in groups if isinstance(g, ProjectionGroup)]
    free_nodes = np.flatnonzero(~net.fixed[:, 0])
    free = ~net.fixed.reshape(-1)
    held = ~free

    def residual(x):
        f = np.zeros_like(x)
        drv.forces(x, f, *w.A)
        for g in projecting:
            g.project_final(x, f, w.args, w.im)
        f[held] = 0.0
        return f

    L = preconditioner_laplacian(net)
    A = L[free_nodes][:, free_nodes].tocsr()
    if np.any(A.diagonal() <= 0):
        i = int(free_nodes[np.flatnonzero(A.diagonal() <= 0)[0]])
        raise ValueError(f"newton_krylov: free node {i} is on no spring, cable or film triangle")
    h = amg.hierarchy(A)
    nf = len(free_nodes)
    Z = np.empty((nf, 3))

    def precondition(v):  # -(L (x) I3)^-1 v, v flat over the free coordinates
        amg.vcycle(h, np.ascontiguousarray(v.reshape(nf, 3)), Z)
        return -Z.reshape(-1)

    x = w.x.copy()
    r = residual(x)
    fr = max(float(drv.max_member_force(x, *w.A)), np.finfo(float).tiny)
    r0 = float(np.linalg.norm(r[free]))
    hist = {"iteration": [], "residual": [], "time": []}
    it, ok, reason, n_gmres = 0, False, "iteration cap", 0
    from scipy.sparse.linalg import LinearOperator, gmres

    eps0 = np.sqrt(np.finfo(float).eps)
    for it in range(max_iterations + 1):
        node_res = float(np.sqrt((r.reshape(-1, 3) ** 2).sum(1)).max()) / fr
        hist["iteration"].append(it)
        hist["residual"].append(node_res)
        hist["time"].append(time.perf_counter() - t0)
        if node_res <= tol:
            ok, reason = True, "converged"
            break
        if it == max_iterations:
            break
        rf = r[free]
        rn = float(np.linalg.norm(rf))
        eta = min(0.1, np.sqrt(rn / max(r0, 1e-300)))
        xs = float(np.linalg.norm(x[free]))

        def jv(v, x=x, rf=rf):
            nv = float(np.linalg.norm(v))
            if nv == 0.0:
                return np.zeros_like(v)
            e = eps0 * (1.0 + xs) / nv
            xe = x.copy()
            xe[free] += e * v
            return (residual(xe)[free] - rf) / e

        JM = LinearOperator((len(rf), len(rf)), matvec=lambda y: jv(precondition(y)), dtype=float)
        count = [0]

        def cb(_):
            count[0] += 1

        y, _ = gmres(
            JM,
            -rf,
            rtol=eta,
            atol=0.0,
            restart=gmres_iterations,
            maxiter=1,
            callback=cb,
            callback_type="pr_norm",
        )
        n_gmres += count[0]
        d = precondition(y)
        step, moved = 1.0, False
        for _ in range(20):
            xt = x.copy()
            xt[free] += step * d
            rt = residual(xt)
            if np.all(np.isfinite(rt)) and np.linalg.norm(rt[free]) < rn:
                x, r, moved = xt, rt, True
                break
            step *= 0.5
        if not moved:
            reason = (
                f"line search failed at step {it + 1}: no step "
                f"along the Krylov direction reduces the residual"
            )
            break
        fr = max(float(drv.max_member_force(x, *w.A)), np.finfo(float).tiny)
    X = x.reshape(-1, 3)
    res = result_of_state(
        net,
        Constraints(net),
        X,
        np.zeros(0),
        [],
        free,
        ok,
        reason,
        it,
        t0,
        hist,
        max(float(drv.max_member_force(x, *w.A)), np.finfo(float).tiny),
    )
    res.solver = "newton-krylov"
    res.stats.update(
        krylov_iterations=n_gmres,
        linear_solver=f"gmres + multigrid ({len(h.levels)} levels)",
        factorisations=0,
    )
    return res
