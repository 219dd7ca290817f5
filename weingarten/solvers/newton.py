"""The Newton reference: equilibrium by Newton's method with a sparse Jacobian, over every group.

Independent of the numba solver: each element group supplies its numpy reference forces and its
Jacobian d f/d x (exact for every group: springs, cables, bars, elastic bars, film triangles (claim
discrete-triangle-stiffness) and folds (the fold angle's gradient); ``elements.base.fd_jacobian``,
central differences grouped by a distance-2 colouring of the element stencils, is the reference
the tests hold the films' and folds' to), and each constraint group (bars of fixed length, slides,
a prescribed volume) its equations c(x) = 0, their gradient and Hessian.  The unknowns are the free
coordinates and the multipliers mu; equilibrium is

::

    R = f(x) + (dc/dx)^T mu = 0,   c(x) = 0,

solved by Newton steps on the KKT system [[J + sum mu d2c - lam I, G^T], [G, 0]] (sparse LU) with
a backtracking line search on ||R/f_ref||^2 + ||c/scale||^2; lam = 0 unless that step fails (then
lam grows from 1e-10 of the largest diagonal entry), which regularises the zero-stiffness in-plane
mechanisms of soap films.  A group that supplies no reference forces or Jacobian makes ``newton``
refuse the net, naming the group.

Examples
--------
>>> from weingarten.solvers.newton import HALVINGS, REGULARISATIONS
>>> HALVINGS, REGULARISATIONS[0]
(20, 0.0)
"""

from __future__ import annotations

import copy
import time

import numpy as np
import scipy.sparse as sps
from scipy.sparse.linalg import splu

from weingarten.elements.tangent import film_only_nodes
from weingarten.net import Net
from weingarten.result import Result
from weingarten.solvers.factor import factorise
from weingarten.system import (
    Constraints,
    forces_ref,
    is_symmetric,
    jacobian,
    project,
    projections,
    reference_force,
    result_of_state,
    unsupported,
)

#: the backtracking line search: each Newton step is tried at 1, 1/2, ... (HALVINGS steps) with the
#: Jacobian regularised by each of REGULARISATIONS (times its largest diagonal entry) in turn
HALVINGS = 20
REGULARISATIONS = (0.0, 1e-10, 1e-8, 1e-6, 1e-4, 1e-2, 1.0)


#: linear='auto' takes Krylov steps from this many unknowns (free coordinates and multipliers) on
KRYLOV_FROM = 20_000
#: the GMRES iterations a Krylov step may take before the Jacobian is factorised afresh (each costs
#: one solve with the old factors: a failed attempt should cost less than a factorisation)
GMRES_ITERATIONS = 12


def newton(
    net: Net,
    tol: float = 1e-12,
    max_iterations: int = 60,
    x0=None,
    load_steps: int = 1,
    film_tangent: str = "auto",
    linear: str = "auto",
) -> Result:
    """Solve for equilibrium by Newton's method, to max residual <= tol x largest member force.

    Every constraint is met to ``tol`` too.  The start multipliers are those that best balance the
    start (least squares).  Each step is tried at full length and halved up to :data:`HALVINGS`
    times, with the Jacobian regularised by each of :data:`REGULARISATIONS` in turn (module
    docstring).

    Parameters
    ----------
    net : weingarten.Net
        The net; every element group in it must supply reference forces and a Jacobian.
    tol : float, default 1e-12
        The relative tolerance on the residual (and the constraint error).
    max_iterations : int, default 60
        The cap on Newton steps.
    x0 : array_like, shape (n, 3), optional
        Start positions (m) instead of ``net.nodes``.
    load_steps : int, default 1
        More than 1 ramps pressure, weight and nodal loads up in equal increments (each increment
        solved by Newton from the previous one, the intermediate ones to max(tol, 1e-8)): a
        continuation for starts far from equilibrium.
    film_tangent : {'auto', 'off'}, default 'auto'
        As in :func:`~weingarten.solvers.relax.relax`: 'auto' regularises the film nodes that
        nothing else touches (their tangential balance is that of zero-length springs in their
        tangent planes, :mod:`weingarten.elements.tangent`; the residual and its exact Jacobian are
        the projected ones, :func:`~weingarten.elements.tangent.tangent_project_jacobian`), so that
        Newton and the relaxation reach the same equilibrium; 'off' keeps every node's full
        balance (a pure film's tangential stiffness is then nearly zero, and Newton may not
        converge).
    linear : {'auto', 'direct', 'krylov'}, default 'auto'
        'direct': every step a sparse factorisation of the Jacobian (CHOLMOD where symmetric and
        installed, SuperLU otherwise); 'krylov': an inexact Newton-Krylov step, GMRES on the
        current Jacobian preconditioned by the factorisation of an earlier one (refactorised only
        when GMRES does not reach the forcing term min(0.1, |R|/f_ref) in
        :data:`GMRES_ITERATIONS`), so that one factorisation serves several steps; 'auto':
        'krylov' from :data:`KRYLOV_FROM` unknowns (free coordinates and multipliers).

    Returns
    -------
    weingarten.result.Result
        The result (``solver`` 'newton'); ``stats['factorisations']`` counts the factorisations,
        ``krylov_iterations`` the GMRES iterations and ``linear_solver`` names the linear solvers
        used.  ``reason`` is 'converged', 'iteration cap' or the line search's failure.  With
        ``load_steps`` > 1, ``history['load_fractions']`` lists the load fractions solved; should an
        intermediate increment not converge, its result is returned.

    Raises
    ------
    ValueError
        When ``linear`` or ``film_tangent`` is not one of its values, when an element group of the
        net supplies no reference forces or Jacobian (naming it), or when ``net.validate()`` finds
        the net invalid.

    Examples
    --------
    A load of 1 N (-z) on the middle node of a chain of two springs (q = 1 N/m) between held ends:
    the net is linear, and one Newton step solves it.

    >>> import weingarten as wg
    >>> net = wg.Net([[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]],
    ...              q=[1.0, 1.0], loads=[[0, 0, 0], [0, 0, -1], [0, 0, 0]]).fix([0, 2])
    >>> r = wg.newton(net)
    >>> r.converged, r.iterations, [round(float(v), 6) for v in r.nodes[1]]
    (True, 1, [1.0, 0.0, -0.5])
    >>> wg.newton(net, load_steps=2).history["load_fractions"].tolist()
    [0.5, 1.0]
    """
    if linear not in ("auto", "direct", "krylov"):
        raise ValueError(f"linear must be 'auto', 'direct' or 'krylov', got {linear!r}")
    if film_tangent not in ("auto", "off"):
        raise ValueError(f"film_tangent must be 'auto' or 'off', got {film_tangent!r}")
    if (
        film_tangent == "auto"
        and net.group("films") is not None
        and net.group("film_tangent") is None
    ):
        if len(film_only_nodes(net)):
            net = net.copy().regularise_film()
    bad = unsupported(net)
    if bad:
        raise ValueError(
            f"newton: the element group{'s' if len(bad) > 1 else ''} "
            f"{', '.join(repr(b) for b in bad)} supplies no reference forces or Jacobian; use relax"
        )
    if load_steps > 1:
        X = None if x0 is None else np.asarray(x0, float)
        solved = []
        for k in range(1, load_steps):
            part = copy.deepcopy(net)
            s = k / load_steps
            if part.group("films") is not None:
                part.update(
                    triangle_pressure=net.triangle_pressure * s,
                    triangle_weight=net.triangle_weight * s,
                )
            part.loads = net.loads * s
            r = newton(
                part,
                tol=max(tol, 1e-8),
                max_iterations=max_iterations,
                x0=X,
                film_tangent=film_tangent,
                linear=linear,
            )
            if not r.converged:
                return r
            X = r.nodes
            solved.append(s)
        r = newton(
            net,
            tol=tol,
            max_iterations=max_iterations,
            x0=X,
            film_tangent=film_tangent,
            linear=linear,
        )
        r.history["load_fractions"] = np.array(
            solved + [1.0]
        )  # the continuation path, each step solved
        return r
    net.validate()
    t0 = time.perf_counter()
    X = (net.nodes if x0 is None else np.asarray(x0, float)).copy()
    free = ~net.fixed.reshape(-1)
    F = np.flatnonzero(free)
    C = Constraints(net)
    proj = bool(projections(net))
    sizes = C.sizes(X)
    k = int(sum(sizes))

    def fref_of(X, mu):
        return reference_force(net, X, C, mu, sizes)

    def state(X, mu):
        f = forces_ref(net, X).reshape(-1)
        G = C.gradient(X)
        R = f + (G.T @ mu if k else 0.0)
        return (project(net, X, R) if proj else R), G, C.values(X)

    def merit(R, c, fr, sc):
        return float(np.sum((R[F] / fr) ** 2) + np.sum((c / sc) ** 2))

    # the multipliers that best balance the start: min ||f_F + G_F^T mu||
    mu = np.zeros(k)
    if k:
        f0 = forces_ref(net, X).reshape(-1)
        GF = C.gradient(X)[:, F]
        try:
            mu = -splu((GF @ GF.T).tocsc() + 1e-14 * sps.identity(k, format="csc")).solve(
                GF @ f0[F]
            )
        except RuntimeError:
            from scipy.sparse.linalg import lsqr

            mu = -lsqr(GF.T, f0[F])[0]
    R, G, c = state(X, mu)
    it, reason, ok = 0, "iteration cap", False
    hist = {"iteration": [], "residual": [], "time": []}
    backends = set()
    krylov = linear == "krylov" or (linear == "auto" and len(F) + k >= KRYLOV_FROM)
    pre, n_factor, n_krylov = None, 0, 0  # the factorisation Krylov steps are preconditioned by
    for it in range(1, max_iterations + 1):
        fr = fref_of(X, mu)
        node_res = np.sqrt((np.where(free, R, 0.0).reshape(-1, 3) ** 2).sum(1)).max() / fr
        cerr = max((g.constraint_error(X) for g in C.groups), default=0.0)
        hist["iteration"].append(it - 1)
        hist["residual"].append(max(node_res, cerr))
        hist["time"].append(time.perf_counter() - t0)
        if node_res <= tol and cerr <= tol:
            ok, reason = True, "converged"
            it -= 1
            break
        J = jacobian(net, X) + C.hessian(X, mu, sizes)
        GT = G.T.tocsr()
        if proj:  # the projected residual's Jacobian (non-symmetric)
            R0 = forces_ref(net, X).reshape(-1) + (GT @ mu if k else 0.0)
            _, J, GT = project(net, X, R0, J, GT)
        J = J[F][:, F].tocsc()
        GF = G[:, F].tocsc()
        GTF = GT[F].tocsc()
        sc = C.scale(X)
        m0 = merit(R, c, fr, sc)
        # the regularisation's scale: the stiffness, or where there is none yet (a straight chain of
        # bars with no tension) a member force over the net's size
        diag = max(
            np.abs(J.diagonal()).max() if J.nnz else 0.0,
            fr / max(float(np.ptp(X, axis=0).max()), 1e-300),
        )
        best, trials, second, fk = None, 0, False, None
        sym = not k and not proj and is_symmetric(J)  # (the regularisation below keeps it so)
        for lam in REGULARISATIONS:
            A = J - lam * diag * sps.identity(len(F), format="csc")
            K = sps.bmat([[A, GTF], [GF, None]], format="csc") if k else A
            rhs = -np.concatenate([R[F], c])
            step_all = None
            if krylov and lam == 0.0 and pre is not None:
                step_all, its = _gmres(K, rhs, pre, min(0.1, np.sqrt(m0)))
                n_krylov += its
            try:
                if step_all is None and sym:  # CHOLMOD where installed and -A definite
                    fk = factorise(K, symmetric=True)
                    step_all = fk.solve(rhs)
                    backends.add(fk.backend)
                    n_factor += 1
                elif step_all is None:  # a KKT matrix (indefinite) or a non-potential Jacobian
                    fk = _splu_structural(K) if krylov else splu(K)
                    step_all = fk.solve(rhs)
                    backends.add("superlu")
                    n_factor += 1
                if krylov and lam == 0.0 and step_all is not None and fk is not None:
                    pre, fk = fk, None
            except RuntimeError:  # exactly singular
                continue
            if not np.all(np.isfinite(step_all)):
                continue
            dx, dmu = step_all[: len(F)], step_all[len(F) :]
            step = 1.0
            for _ in range(1 if second else HALVINGS):
                trials += 1
                Xt = X.copy().reshape(-1)
                Xt[F] += step * dx
                Xt = Xt.reshape(-1, 3)
                mut = mu + step * dmu
                Rt, Gt, ct = state(Xt, mut)
                mt = (
                    merit(Rt, ct, fr, sc)
                    if np.all(np.isfinite(Rt)) and np.all(np.isfinite(ct))
                    else np.inf
                )
                if mt < (m0 if best is None else best[0]):
                    best = (mt, step, (Xt, mut, Rt, Gt, ct))
                    break
                step *= 0.5
            # a halved step may be a nearly singular Jacobian's (rigid rotations of a film held at
            # one node: the null direction's step is rounding over a tiny pivot); the next
            # regularisation's full step is tried too and the better kept
            if best is not None and (best[1] == 1.0 or second):
                break
            second = best is not None
        if best is not None:
            best = best[2]
        if best is None:
            reason = (
                f"line search failed: no step reduces the residual ({trials} trial steps: "
                f"{len(REGULARISATIONS)} regularisations x {HALVINGS} halvings)"
            )
            break
        X, mu, R, G, c = best
    r = result_of_state(net, C, X, mu, sizes, free, ok, reason, it, t0, hist, fref_of(X, mu))
    r.stats.update(
        linear_solver="+".join(sorted(backends)) + ("+gmres" if n_krylov else ""),
        factorisations=n_factor,
        krylov_iterations=n_krylov,
    )
    return r


def _splu_structural(K):
    """Factorise K by SuperLU: the minimum-degree ordering of K + K^T, diagonal pivots preferred.

    The diagonal pivot threshold is 0.1.  For the structurally symmetric Jacobians of nets this
    takes two thirds of COLAMD's fill and time (48,000 unknowns of the catenoid film: 9.7 M against
    15.1 M factor entries, 1.0 s against 1.5 s).
    """
    from scipy.sparse.linalg import splu as superlu

    return superlu(
        K, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.1, options={"SymmetricMode": True}
    )


def _gmres(K, rhs, pre, eta):
    """Solve K d = rhs by GMRES right-preconditioned by the factorisation ``pre``, to residual eta.

    ``pre.solve`` is the preconditioner (right: GMRES then minimises the true residual), eta the
    relative residual.  Returns (d, iterations), or (None, iterations) when GMRES_ITERATIONS do not
    reach it (then a new factorisation).
    """
    from scipy.sparse.linalg import LinearOperator, gmres

    n = K.shape[0]
    KM = LinearOperator((n, n), matvec=lambda y: K @ pre.solve(y), dtype=float)
    count = [0]

    def cb(_):
        count[0] += 1

    y, info = gmres(
        KM,
        rhs,
        rtol=eta,
        atol=0.0,
        restart=GMRES_ITERATIONS,
        maxiter=1,
        callback=cb,
        callback_type="pr_norm",
    )
    d = pre.solve(y)
    if (
        info != 0
        or not np.all(np.isfinite(d))
        or np.linalg.norm(K @ d - rhs) > eta * np.linalg.norm(rhs)
    ):
        return None, count[0]
    return d, count[0]
