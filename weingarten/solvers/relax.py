"""The front door :func:`relax`: one entry to every solver of a net's equilibrium, by ``method``.

Each solver in :data:`SOLVERS` takes the net and keyword options ``tol``, ``max_iterations``,
``x0`` and ``film_tangent`` (dynamic relaxation takes more:
:func:`~weingarten.solvers.dr.dynamic_relaxation`) and returns a
:class:`~weingarten.result.Result` whose residual is measured as dynamic relaxation measures it.
``method='auto'`` picks one by :func:`choose_method`, falling back to dynamic relaxation from the
state reached should the chosen solver fail or not converge.

Examples
--------
>>> from weingarten.solvers.relax import METHODS, SOLVERS
>>> [m for m in METHODS if m not in SOLVERS]
['auto']
"""

from __future__ import annotations

import time

import numpy as np

from weingarten.elements.base import ConstraintGroup
from weingarten.net import Net
from weingarten.result import Result
from weingarten.solvers.direct import is_linear, solve_linear, stiffness
from weingarten.solvers.dr import dynamic_relaxation
from weingarten.solvers.krylov import newton_krylov
from weingarten.solvers.multilevel import solve_multilevel
from weingarten.solvers.newton import newton
from weingarten.solvers.stopping import StopPolicy
from weingarten.system import evaluate, residual_floor, residual_floor_ceiling, unsupported

#: how many times relax restarts a relaxation a film's watch stopped (:func:`recover`)
RESTARTS = 2
#: relax's methods ('auto': choose_method)
METHODS = ("auto", "dr", "multilevel", "direct", "newton", "newton-krylov")
#: method='auto' takes the multilevel solver for springs-only nets from this many nodes (below it
#: dynamic relaxation is as fast: 0.07 s at 101^2, where a hierarchy's setup alone is comparable)
MULTILEVEL_FROM = 20_000
#: method='auto' takes the direct solve for a linear net whose tension coefficients span more than
#: this (max |q| / min |q|): on a 41^2 grid with half its springs and its loads scaled by 1/contrast
#: (a sag of 45 m), dynamic relaxation reported convergence 7.9e-8 m from the direct solve at a
#: contrast of 1e6, 1.7e-6 m at 1e9 and 3.6e-4 m at 1e12
CONTRAST = 1e6


def choose_method(net: Net) -> str:
    """Return relax's automatic method for the net (``method='auto'``).

    From :data:`MULTILEVEL_FROM` nodes: 'multilevel' for a springs-only net (fixed loads, no slides,
    every q > 0); 'newton-krylov' for other nets without constraints whose nodes are held in all
    coordinates or none and whose groups the preconditioner knows (springs, cables, films; the
    catenoid film of 16,640 nodes in 0.75 s against dynamic relaxation's 2.9 s, of 250,000 nodes in
    10.9 s; relax falls back to dynamic relaxation from its state should it not converge); 'direct'
    for the other linear nets without slides (struts); 'dr' otherwise (elastic bars, constraints)
    and below that size.  At any size, 'direct' for a linear net whose tension coefficients span
    more than :data:`CONTRAST` (the largest |q| over the smallest): its residual relative to the
    largest member force says nothing of the weak springs' nodes, which an iterative method leaves
    far from their place while it reports convergence; the factorisation keeps their digits.
    Should the chosen solver fail or not converge, relax goes on by dynamic relaxation.

    Parameters
    ----------
    net : weingarten.Net
        The net.

    Returns
    -------
    str
        One of 'dr', 'multilevel', 'direct' and 'newton-krylov'.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.solvers.relax import choose_method
    >>> net = wg.Net([[0, 0, 0], [1, 0, 0], [2, 0, 0]], springs=[[0, 1], [1, 2]], q=[1.0, 1.0])
    >>> choose_method(net)
    'dr'
    """
    linear = is_linear(net)
    constrained = any(isinstance(g, ConstraintGroup) and g.features() for g in net.groups.values())
    w = stiffness(net)[1] if linear else np.zeros(0)
    if linear and len(w) and _contrast(w) > CONTRAST:
        return "direct"
    if net.n_nodes < MULTILEVEL_FROM:
        return "dr"
    if linear and not constrained and len(w) and np.all(w > 0):
        return "multilevel"
    if linear and not constrained:
        return "direct"  # struts: one factorisation, exact
    partly = np.any(net.fixed.any(axis=1) & ~net.fixed.all(axis=1))
    # the preconditioner knows springs, cables and films (folds ride on the films); elastic bars and
    # the rest: DR
    known = all(g.LAPLACIAN for g in net.active_groups())
    return "dr" if constrained or partly or not known else "newton-krylov"


def _contrast(q) -> float:
    """Return the largest |q| over the smallest (inf where a q is 0)."""
    a = np.abs(np.asarray(q, float))
    lo = float(a.min())
    return float(a.max()) / lo if lo > 0 else float("inf")


def _checked_tol(tol: float) -> float:
    if not tol > 0:
        raise ValueError(f"tol must be > 0, got {tol}")
    return tol


def _newton(
    net: Net, *, tol: float, max_iterations: int, x0=None, film_tangent: str = "auto"
) -> Result:
    """Solve by Newton's method (:func:`~weingarten.solvers.newton.newton`), at most 60 steps."""
    return newton(
        net,
        tol=_checked_tol(tol),
        max_iterations=min(int(max_iterations), 60),
        x0=x0,
        film_tangent=film_tangent,
    )


def _newton_krylov(
    net: Net, *, tol: float, max_iterations: int, x0=None, film_tangent: str = "auto"
) -> Result:
    """Solve by Jacobian-free Newton-Krylov, at most 40 steps.

    The solver is :func:`~weingarten.solvers.krylov.newton_krylov`.
    """
    return newton_krylov(
        net,
        tol=_checked_tol(tol),
        max_iterations=min(int(max_iterations), 40),
        x0=x0,
        film_tangent=film_tangent,
    )


def _direct(
    net: Net, *, tol: float, max_iterations: int, x0=None, film_tangent: str = "auto"
) -> Result:
    """Solve a linear net by one sparse factorisation, then return the Result at its positions.

    The factorisation is :func:`~weingarten.solvers.direct.solve_linear`'s; the Result is
    :func:`weingarten.system.evaluate`'s (the residual as relax measures it).
    """
    t0 = time.perf_counter()
    sol = solve_linear(net, tol=_checked_tol(tol))
    if any(isinstance(g, ConstraintGroup) and g.features() for g in net.groups.values()):
        # slides: their reactions (multipliers) from Newton at the exact state (0 or 1 steps)
        r = newton(net, tol=tol, x0=sol.nodes, film_tangent=film_tangent)
        r.solver = "direct"
        return r
    return evaluate(net, sol.nodes, tol, "direct", 1, t0)


def _multilevel(
    net: Net, *, tol: float, max_iterations: int, x0=None, film_tangent: str = "auto"
) -> Result:
    """Solve a springs-only net by multigrid and CG, then return the Result at its positions.

    Smoothed-aggregation multigrid and conjugate gradients:
    :func:`~weingarten.solvers.multilevel.solve_multilevel`.
    """
    _checked_tol(tol)
    # the multilevel tolerance is on ||b - A x|| / ||b||; relax's on the largest node residual over
    # the largest member force: CG continues, its tolerance tightened, until the second is met
    # (||b|| grows like the square root of the held nodes), through the same hierarchies
    return solve_multilevel(
        net,
        tol=max(tol * 0.01, 1e-15),
        max_iterations=max(int(min(max_iterations, 10_000)), 1),
        residual_tol=tol,
    )


#: relax's solvers other than 'auto', by method name; each takes (net, *, tol, max_iterations, x0,
#: film_tangent) and returns a Result measured as dynamic relaxation measures it
SOLVERS = {
    "dr": dynamic_relaxation,
    "multilevel": _multilevel,
    "direct": _direct,
    "newton": _newton,
    "newton-krylov": _newton_krylov,
}


def relax(
    net: Net,
    tol: float = 1e-10,
    max_iterations: int = 1_000_000,
    damping: str = "kinetic",
    viscous: float = 0.05,
    safety: float = 1.1,
    chunk: int = 256,
    callback=None,
    stall_window: int | None = None,
    progress: bool | None = None,
    history_every: int = 1,
    progress_after: float = 2.0,
    x0=None,
    policy: StopPolicy | None = None,
    film_tangent: str = "auto",
    method: str = "auto",
) -> Result:
    """Relax ``net`` to equilibrium by dynamic relaxation, or by the solver ``method`` names.

    Every method reaches the same equilibrium, to the same residual: the largest out-of-balance
    force at a node over the largest member force.  With ``method='auto'``, should the chosen
    solver fail (RuntimeError or ValueError) or not converge, dynamic relaxation goes on from the
    state it reached (where finite).  A relaxation that a film's watch stops (the film folding
    over for a moment, as it may from a flat start) is restarted, and with ``method='auto'``
    Newton is tried after the restarts (:func:`recover`).

    Parameters
    ----------
    net : weingarten.Net
        The net.
    tol : float, default 1e-10
        Stop when max residual <= tol x largest member force (1e-13 reachable).
    max_iterations : int, default 1_000_000
        The iteration cap (stops with converged=False, reason 'iteration cap ... reached').
    damping : {'kinetic', 'viscous'}, default 'kinetic'
        'kinetic': Barnes kinetic damping; 'viscous': viscous damping of coefficient ``viscous``.
    viscous : float, default 0.05
        The viscous damping coefficient c in [0, 1): v <- (1 - c) v + dt f/m.
    safety : float, default 1.1
        The mass factor over the Gershgorin bound m = (dt^2/2) K (>= 1).
    chunk : int, default 256
        Iterations per call of the compiled driver (callbacks and progress run between chunks;
        the outcome does not depend on it).
    callback : callable, optional
        ``callback(iteration, x, residual)``, x of shape (n, 3) (m), residual relative; return
        True to stop.  Called after each chunk (chunk=1 for every iteration).
    stall_window : int, optional
        Iterations without a 1 % improvement of the best residual before a stall is judged
        (default max(5000, 50 sqrt(n))); shorthand for ``policy.stall_window``.
    progress : bool, optional
        A bar of the residual on a log scale from its start to tol (:mod:`weingarten.progress`),
        with the rate over a window.  Default: on when stderr is a terminal (shown once the run
        passes ``progress_after`` seconds); silent otherwise.
    history_every : int, default 1
        Keep every k-th iteration in ``Result.history`` (residual, kinetic energy, time).
    progress_after : float, default 2.0
        The seconds (s) a run takes before its progress bar is shown.
    x0 : array_like, shape (n, 3), optional
        Start positions (m) instead of ``net.nodes`` (held coordinates are taken from the net);
        e.g. a solution interpolated from a coarser net, or a previous load step.
    policy : weingarten.solvers.stopping.StopPolicy, optional
        The stopping thresholds (:class:`~weingarten.solvers.stopping.StopPolicy`; default
        ``StopPolicy()``).
    film_tangent : {'auto', 'off'}, default 'auto'
        'auto': the interior nodes of a film in tension that nothing else touches or loads and that
        are free move along their normals only, kept apart by zero-length springs in their tangent
        planes (the film's surface is unchanged; :mod:`weingarten.elements.tangent`,
        ``film_only_nodes``), reported as ``Result.film_tangent_nodes``; 'off': no regularisation
        is added (nodes a net regularises itself, ``Net.regularise_film``, stay regularised).
    method : {'auto', 'dr', 'multilevel', 'direct', 'newton', 'newton-krylov'}, default 'auto'
        'dr': dynamic relaxation (everything above); 'multilevel': springs-only nets with fixed
        loads and q > 0, smoothed-aggregation multigrid and conjugate gradients
        (:func:`~weingarten.solvers.multilevel.solve_multilevel`); 'direct': linear nets, one
        sparse factorisation (:func:`~weingarten.solvers.direct.solve_linear`); 'newton': any net
        Newton takes (:func:`~weingarten.solvers.newton.newton`, its Krylov steps on large ones);
        'newton-krylov': nets without constraints, Jacobian-free Newton-Krylov preconditioned by
        multigrid (:func:`~weingarten.solvers.krylov.newton_krylov`); 'auto':
        :func:`choose_method`.  The options of dynamic relaxation (damping, chunk, callback, ...)
        apply to 'dr' only.

    Returns
    -------
    weingarten.result.Result
        The result, whose residual is measured as dynamic relaxation measures it and meets ``tol``
        when ``converged``; ``Result.solver`` names the method.  A dynamic relaxation that stops
        without converging returns the best state it reached.

    Raises
    ------
    ValueError
        When ``method`` is not one of :data:`METHODS`; for an invalid option or net (as
        :func:`~weingarten.solvers.dr.dynamic_relaxation` raises); and, for a method other than
        'auto' and 'dr', as that solver raises.
    TypeError
        When ``net`` is not a :class:`weingarten.Net` (dynamic relaxation).
    RuntimeError
        As the chosen solver raises, for a method other than 'auto' and 'dr' (e.g.
        'multilevel' not reaching its tolerance).

    Examples
    --------
    A load of 1 N (-z) on the middle node of a chain of two springs (q = 1 N/m) between held ends:

    >>> import weingarten as wg
    >>> net = wg.Net([[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]],
    ...              q=[1.0, 1.0], loads=[[0, 0, 0], [0, 0, -1], [0, 0, 0]]).fix([0, 2])
    >>> r = wg.relax(net, tol=1e-12)
    >>> r.converged, r.reason, [round(float(v), 6) for v in r.nodes[1]]
    (True, 'converged', [1.0, 0.0, -0.5])
    >>> r = wg.relax(net, method="newton")
    >>> r.solver, r.converged
    ('newton', True)
    >>> r = wg.relax(net, chunk=10, callback=lambda it, x, res: True)
    >>> r.converged, r.reason, r.iterations
    (False, 'stopped by callback', 10)
    """
    if method not in METHODS:
        raise ValueError(
            f"relax: method must be one of {', '.join(repr(m) for m in METHODS)}, got {method!r}"
        )
    auto = method == "auto"
    if auto:
        method = choose_method(net)
    if method != "dr":
        try:
            r = SOLVERS[method](
                net, tol=tol, max_iterations=max_iterations, x0=x0, film_tangent=film_tangent
            )
        except (RuntimeError, ValueError):
            if not auto:
                raise
            r = None  # the automatic choice falls back to dynamic relaxation
        if r is not None and (r.converged or not auto):
            return _say_floor(net, r, tol)
        if r is not None and np.all(np.isfinite(r.nodes)):
            x0 = r.nodes  # ... from the state it reached
    options = dict(
        tol=tol,
        damping=damping,
        viscous=viscous,
        safety=safety,
        chunk=chunk,
        callback=callback,
        stall_window=stall_window,
        progress=progress,
        history_every=history_every,
        progress_after=progress_after,
        policy=policy,
        film_tangent=film_tangent,
    )
    r = dynamic_relaxation(net, max_iterations=max_iterations, x0=x0, **options)
    return _say_floor(
        net, recover(net, r, max_iterations=max_iterations, newton_step=auto, **options), tol
    )


def _say_floor(net: Net, r: Result, tol: float) -> Result:
    """Return r, its reason saying so where tol is below the residual's rounding floor.

    A tolerance below :func:`~weingarten.system.residual_floor` cannot be shown to be met in
    float64: a run that stopped short of it was not at fault, and one whose computed residual
    met it met it by the luck of its rounding (``stats['below_floor']`` is then True).
    """
    if tol >= residual_floor_ceiling(net) or not np.all(np.isfinite(r.nodes)):
        return r  # the usual case, from the connectivity alone: no forces evaluated
    floor = residual_floor(net, r.nodes)
    if tol < floor:
        r.stats["below_floor"] = True
        r.reason += (
            f"; tol {tol:.1e} is below the rounding floor of this net's residual in float64 "
            f"({floor:.1e} of the reference force): no state can be shown to meet it"
        )
    return r


def recover(
    net: Net, r: Result, *, max_iterations: int, newton_step: bool = True, **options
) -> Result:
    """Go on from a relaxation that a film's watch stopped (the film pinching): a transient.

    A film started far from its shape (flat, on a saddle frame) may fold over for a moment, and the
    watch (:meth:`weingarten.elements.tangent.FilmTangent.watch`) stops the run.  That is a
    property of the run, not of the problem: the relaxation is restarted from the state it returned
    (velocities zero, the start reference the new state) up to :data:`RESTARTS` times, and then,
    with ``newton_step``, Newton is tried from it; Newton's equilibrium is taken only where its
    certificate finds it stable (the relaxation's own kind of equilibrium).  A run that still
    fails says what was tried and does not say that no equilibrium exists: the relaxation shows no
    such thing (the catenoid-film scene says where none does, h/R > 1.3255, by its closed form).

    Parameters
    ----------
    net : weingarten.Net
        The net.
    r : weingarten.Result
        The relaxation's result; returned as it is unless a watch stopped it.
    max_iterations : int
        The iteration cap of each restart.
    newton_step : bool, default True
        Whether to try Newton once the restarts fail.
    **options
        The other options of :func:`~weingarten.solvers.dr.dynamic_relaxation` (tol, ...).

    Returns
    -------
    weingarten.Result
        The first converged result (``stats['recovered']`` lists what it took); or the last
        relaxation's, its reason saying what was tried.

    Examples
    --------
    A relaxation that converged is returned as it is:

    >>> import weingarten as wg
    >>> net = wg.Net([[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]],
    ...              q=[1.0, 1.0], loads=[[0, 0, 0], [0, 0, -1], [0, 0, 0]]).fix([0, 2])
    >>> r = wg.relax(net, method="dr")
    >>> recover(net, r, max_iterations=1000) is r
    True
    """
    if r.converged or not r.stats.get("watched"):
        return r
    tried, first = [], r.reason
    iterations, seconds = r.iterations, r.seconds
    for _ in range(RESTARTS):
        if not np.all(np.isfinite(r.nodes)):
            break
        tried.append(f"restarted from the state at iteration {iterations}")
        r = dynamic_relaxation(net, max_iterations=max_iterations, x0=r.nodes, **options)
        iterations, seconds = iterations + r.iterations, seconds + r.seconds
        if r.converged:
            break
        if not r.stats.get("watched"):  # a different stop: no longer a film's transient
            break
    if not r.converged and newton_step and not unsupported(net) and np.all(np.isfinite(r.nodes)):
        try:
            rn = newton(net, tol=options["tol"], x0=r.nodes, film_tangent=options["film_tangent"])
        except (RuntimeError, ValueError) as exc:
            tried.append(f"Newton from its state failed ({exc})")
        else:
            if rn.converged and rn.stable:
                tried.append(f"Newton from the state at iteration {iterations}")
                rn.stats["recovered"] = [first, *tried]
                rn.seconds += seconds
                return rn
            tried.append(
                f"Newton from its state: {rn.reason}"
                if not rn.converged
                else "Newton from its state reached an equilibrium not found stable"
            )
    r.iterations, r.seconds = iterations, seconds
    r.stats["recovered"] = [first, *tried]
    if not r.converged:
        r.reason = f"{r.reason}; {'; '.join(tried)}: no equilibrium found from this start"
    return r
