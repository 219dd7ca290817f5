"""relax(): one front door to every solver of a net's equilibrium, chosen by ``method``.

Each solver in :data:`SOLVERS` takes the net and keyword options ``tol``, ``max_iterations``, ``x0`` and
``film_tangent`` (dynamic relaxation takes more: :func:`~weingarten.solvers.dr.dynamic_relaxation`) and returns a
:class:`~weingarten.result.Result` whose residual is measured as dynamic relaxation measures it.
``method='auto'`` picks one by :func:`choose_method`, falling back to dynamic relaxation from the state reached
should the chosen solver fail or not converge.
"""

from __future__ import annotations

import time

import numpy as np

from weingarten.elements.base import ConstraintGroup
from weingarten.net import Net
from weingarten.result import Result
from weingarten.solvers.direct import LINEAR, is_linear, solve_linear
from weingarten.solvers.dr import dynamic_relaxation
from weingarten.solvers.krylov import newton_krylov
from weingarten.solvers.multilevel import solve_multilevel
from weingarten.solvers.newton import newton
from weingarten.solvers.stopping import StopPolicy
from weingarten.system import evaluate

#: relax's methods ('auto': choose_method)
METHODS = ("auto", "dr", "multilevel", "direct", "newton", "newton-krylov")
#: method='auto' takes the multilevel solver for springs-only nets from this many nodes (below it dynamic
#: relaxation is as fast: 0.07 s at 101^2, where a hierarchy's setup alone is comparable)
MULTILEVEL_FROM = 20_000


def choose_method(net: Net) -> str:
    """relax's automatic method, from MULTILEVEL_FROM nodes: 'multilevel' for a springs-only net (fixed loads, no
    slides, every q > 0); 'newton-krylov' for other nets without constraints whose nodes are held in all
    coordinates or none (the catenoid film of 16,640 nodes in 0.75 s against dynamic relaxation's 2.9 s, of
    250,000 nodes in 10.9 s; relax falls back to dynamic relaxation from its state should it not converge);
    'direct' for the other linear nets without slides (struts); 'dr' otherwise (elastic bars, constraints) and
    below that size.  Should the chosen solver fail or not converge, relax goes on by dynamic relaxation."""
    if net.n_nodes < MULTILEVEL_FROM:
        return "dr"
    if (
        set(net.features) <= LINEAR - {"slide"}
        and not len(net.slide_nodes)
        and len(net.q)
        and np.all(net.q > 0)
    ):
        return "multilevel"
    if is_linear(net) and not len(net.slide_nodes):
        return "direct"  # struts: one factorisation, exact
    constrained = any(isinstance(g, ConstraintGroup) and g.features() for g in net.groups.values())
    partly = np.any(net.fixed.any(axis=1) & ~net.fixed.all(axis=1))
    # the preconditioner knows springs, cables and films (folds ride on the films); elastic bars and the rest: DR
    known = all(g.LAPLACIAN for g in net.active_groups())
    return "dr" if constrained or partly or not known else "newton-krylov"


def _checked_tol(tol: float) -> float:
    if not tol > 0:
        raise ValueError(f"tol must be > 0, got {tol}")
    return tol


def _newton(
    net: Net, *, tol: float, max_iterations: int, x0=None, film_tangent: str = "auto"
) -> Result:
    """Newton's method (:func:`~weingarten.solvers.newton.newton`), at most 60 steps."""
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
    """Jacobian-free Newton-Krylov (:func:`~weingarten.solvers.krylov.newton_krylov`), at most 40 steps."""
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
    """One sparse factorisation of a linear net (:func:`~weingarten.solvers.direct.solve_linear`), then the
    Result at its positions (:func:`weingarten.system.evaluate`: the residual as relax measures it)."""
    _checked_tol(tol)
    t0 = time.perf_counter()
    sol = solve_linear(net)
    if any(isinstance(g, ConstraintGroup) and g.features() for g in net.groups.values()):
        # slides: their reactions (multipliers) from Newton at the exact state (0 or 1 steps)
        r = newton(net, tol=tol, x0=sol[0], film_tangent=film_tangent)
        r.solver = "direct"
        return r
    return evaluate(net, sol[0], tol, "direct", 1, t0)


def _multilevel(
    net: Net, *, tol: float, max_iterations: int, x0=None, film_tangent: str = "auto"
) -> Result:
    """Smoothed-aggregation multigrid and conjugate gradients on a springs-only net
    (:func:`~weingarten.solvers.multilevel.solve_multilevel`), then the Result at its positions."""
    _checked_tol(tol)
    t0 = time.perf_counter()
    # the multilevel tolerance is on ||b - A x|| / ||b||; relax's on the largest node residual over the largest
    # member force: tightened until the second is met (||b|| grows like the square root of the held nodes)
    inner, r = tol, None
    for _ in range(4):
        inner *= 0.01
        try:
            sol = solve_multilevel(
                net, tol=max(inner, 1e-15), max_iterations=max(int(min(max_iterations, 10_000)), 1)
            )
        except RuntimeError:
            if r is None:  # not even the first tolerance: say so, as relax says a stop
                raise
            return r  # a tighter one out of reach (rounding): the last state, as measured
        r = evaluate(net, sol[0], tol, "multilevel", max(sol.iterations), t0)
        if r.converged or inner <= 1e-15:
            return r
    return r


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
    """Relax ``net`` to equilibrium by dynamic relaxation (or, by ``method``, another solver to the same
    equilibrium and the same residual).

    tol            stop when max residual <= tol x largest member force (1e-10 default; 1e-13 reachable)
    max_iterations iteration cap (stops with converged=False, reason 'iteration cap')
    damping        'kinetic' (Barnes kinetic damping, default) or 'viscous' (coefficient ``viscous``)
    safety         mass factor over the Gershgorin bound m = (dt^2/2) K (>= 1)
    chunk          iterations per call of the compiled driver (callbacks and progress run between chunks;
                   the outcome does not depend on it)
    callback       callback(iteration, x (n, 3), residual) -> True to stop; called after each chunk
                   (chunk=1 for every iteration)
    stall_window   iterations without a 1 % improvement of the best residual before a stall is judged
                   (default max(5000, 50 sqrt(n))); shorthand for ``policy.stall_window``
    progress       a bar of the residual on a log scale from its start to tol (weingarten.progress), with
                   the rate over a window; default: on when stderr is a terminal (shown once the run passes
                   ``progress_after`` seconds, 2 s by default); silent otherwise
    history_every  keep every k-th iteration in ``history`` (residual, kinetic energy, time)
    x0             start positions (n, 3) m instead of ``net.nodes`` (held coordinates are taken from the
                   net); e.g. a solution interpolated from a coarser net, or a previous load step
    policy         the stopping thresholds (:class:`~weingarten.solvers.stopping.StopPolicy`)
    film_tangent   'auto' (default): the interior nodes of a film in tension that nothing else touches or loads
                   and that are free move along their normals only, kept apart by zero-length springs in their
                   tangent planes (the film's surface is unchanged; :mod:`weingarten.elements.tangent`,
                   ``film_only_nodes``), reported as ``Result.film_tangent_nodes``; 'off': no regularisation is
                   added (nodes a net regularises itself, ``Net.regularise_film``, stay regularised)
    method         'dr' (dynamic relaxation: everything above); 'multilevel' (springs-only nets with fixed loads
                   and q > 0: smoothed-aggregation multigrid and conjugate gradients,
                   :func:`~weingarten.solvers.multilevel.solve_multilevel`); 'direct' (linear nets: one sparse
                   factorisation, :func:`~weingarten.solvers.direct.solve_linear`); 'newton' (any net Newton
                   takes: :func:`~weingarten.solvers.newton.newton`, its Krylov steps on large ones);
                   'newton-krylov' (nets without constraints: Jacobian-free Newton-Krylov preconditioned by
                   multigrid, :func:`~weingarten.solvers.krylov.newton_krylov`); 'auto' (default):
                   :func:`choose_method`.  Each returns a Result whose residual is measured as here and
                   meets ``tol`` (``Result.solver`` names the method); the options of dynamic relaxation
                   (damping, chunk, callback, ...) apply to 'dr' only.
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
            return r
        if r is not None and np.all(np.isfinite(r.nodes)):
            x0 = r.nodes  # ... from the state it reached
    return dynamic_relaxation(
        net,
        tol=tol,
        max_iterations=max_iterations,
        damping=damping,
        viscous=viscous,
        safety=safety,
        chunk=chunk,
        callback=callback,
        stall_window=stall_window,
        progress=progress,
        history_every=history_every,
        progress_after=progress_after,
        x0=x0,
        policy=policy,
        film_tangent=film_tangent,
    )
