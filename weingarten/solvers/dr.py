"""Dynamic relaxation: the relaxation engine behind :func:`weingarten.relax` (``method='dr'``).

Three layers (as in stumpy): :func:`dynamic_relaxation` validates the net and packs flat arrays
(the groups' ``pack``, by name); the generated ``@njit`` driver (:mod:`weingarten.solvers.driver`)
runs chunks of iterations; serial ``@njit`` kernels (the element groups, :mod:`weingarten.elements`)
compute forces.

Convergence is on the residual: the largest out-of-balance force at a node (over its free
coordinates), relative to the largest member force (spring tension, triangle nodal force, bar
tension or applied load), below ``tol``, with every length constraint met to ``tol``.  The run stops
by itself and says why (:mod:`weingarten.solvers.stopping`).  A run that stops without converging
returns the best state it reached (``Result.best_iteration``; where it stopped is
``Result.final_nodes``): each chunk starts from a snapshot, and a state inside a chunk is recovered
by replaying the deterministic driver from that snapshot -- the best state, and after a divergence
the last finite state, which the element groups then examine for what broke.

Examples
--------
>>> import weingarten as wg
>>> from weingarten.solvers.dr import dynamic_relaxation
>>> net = wg.Net([[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]],
...              q=[1.0, 1.0], loads=[[0, 0, 0], [0, 0, -1], [0, 0, 0]]).fix([0, 2])
>>> dynamic_relaxation(net).converged
True
"""

from __future__ import annotations

import sys
import time

import numpy as np

from weingarten.elements.base import ConstraintGroup, ForceGroup, Group, ReactionGroup
from weingarten.elements.tangent import film_only_nodes
from weingarten.net import Net
from weingarten.progress import ResidualBar
from weingarten.result import Result
from weingarten.solvers.direct import stiffness
from weingarten.solvers.driver import driver, pack
from weingarten.solvers.stopping import Chunk, Monitor, Stop, StopPolicy


class Work:
    """The relaxation's work arrays (flat (3n,) x, v, f; per-node masses) and driver arguments.

    Parameters
    ----------
    net : weingarten.Net
        The net to relax.
    x0 : array_like, shape (n, 3), or None
        Start positions (m) instead of ``net.nodes``; held coordinates are taken from the net.

    Attributes
    ----------
    x, v, f : numpy.ndarray, shape (3 n,)
        Positions (m), velocities and forces (N), flat; v and f start at zero.
    m : numpy.ndarray, shape (n,)
        The nodal masses (zero until the driver's ``masses`` sets them).
    im : numpy.ndarray, shape (3 n,)
        free / m per coordinate (zero at held coordinates once set).
    free : numpy.ndarray of uint8, shape (3 n,)
        1 at free coordinates, 0 at held ones.
    args : dict of str to numpy.ndarray
        The driver's arguments by name (:func:`~weingarten.solvers.driver.pack`).
    A : tuple of numpy.ndarray
        The same arguments, in order.
    state : list of str
        The names of the groups' mutable arguments (``Group.STATE``), saved by snapshots.
    ke_prev : float
        The previous step's kinetic energy.
    restart : bool
        Whether the next step restarts from rest (a half step under kinetic damping).

    Raises
    ------
    ValueError
        When ``x0`` is not of the shape of ``net.nodes`` or has a non-finite coordinate.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.solvers.dr import Work
    >>> net = wg.Net([[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]],
    ...              q=[1.0, 1.0]).fix([0, 2])
    >>> w = Work(net, [[5, 5, 5], [1, 0, 0], [5, 5, 5]])
    >>> w.x.reshape(-1, 3).tolist()
    [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]]
    >>> w.free.tolist(), list(w.args)
    ([0, 0, 0, 1, 1, 1, 0, 0, 0], ['si', 'sj', 'q', 'loads'])
    """

    def __init__(self, net: Net, x0):
        n = net.n_nodes
        x = net.nodes.reshape(-1).copy()
        if x0 is not None:
            X0 = np.asarray(x0, dtype=np.float64)
            if X0.shape != net.nodes.shape:
                raise ValueError(f"x0: expected shape {net.nodes.shape}, got {X0.shape}")
            if not np.all(np.isfinite(X0)):
                raise ValueError(
                    f"x0: node {int(np.argmax(~np.isfinite(X0).all(axis=1)))} "
                    f"has a non-finite coordinate"
                )
            x = np.where(net.fixed, net.nodes, X0).reshape(-1).copy()
        self.x, self.v, self.f = x, np.zeros_like(x), np.zeros_like(x)
        self.m, self.im = np.zeros(n), np.zeros(3 * n)
        self.free = (~net.fixed.reshape(-1)).view(np.uint8)  # 1 byte per coordinate
        self.args = pack(net)
        self.A = tuple(self.args.values())
        self.state = [a for g in net.active_groups() for a in g.STATE]
        self.ke_prev, self.restart = 0.0, True


class Snapshot:
    """A chunk's starting state: enough to replay the chunk exactly.

    It keeps x, v, the masses, the driver's scalars and the groups' mutable arguments, in buffers
    allocated once for the work arrays ``w``.

    Parameters
    ----------
    w : Work
        The work arrays whose state it will keep.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.solvers.dr import Snapshot, Work
    >>> net = wg.Net([[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]],
    ...              q=[1.0, 1.0]).fix([0, 2])
    >>> w = Work(net, None)
    >>> w.m[:] = 1.0
    >>> snap = Snapshot(w)
    >>> snap.save(w, 0, 0.0)
    >>> w.x[3] = 9.0
    >>> snap.restore(w)
    >>> float(w.x[3])
    0.3
    """

    def __init__(self, w: Work):
        self.x, self.v, self.m = np.empty_like(w.x), np.empty_like(w.v), np.empty_like(w.m)
        self.state = {a: np.empty_like(w.args[a]) for a in w.state}
        self.it, self.ke_prev, self.restart, self.tol_abs = 0, 0.0, True, 0.0

    def save(self, w: Work, it: int, tol_abs: float):
        """Save the state of ``w`` (copied into the snapshot's buffers).

        Parameters
        ----------
        w : Work
            The work arrays.
        it : int
            The iteration the chunk starts at.
        tol_abs : float
            The chunk's absolute tolerance (N), tol x the reference force.

        Examples
        --------
        >>> import weingarten as wg
        >>> from weingarten.solvers.dr import Snapshot, Work
        >>> net = wg.Net([[0, 0, 0], [1, 0, 0]], springs=[[0, 1]], q=[1.0]).fix(0)
        >>> w = Work(net, None)
        >>> snap = Snapshot(w)
        >>> snap.save(w, 256, 1e-10)
        >>> snap.it, snap.tol_abs, snap.x.tolist()
        (256, 1e-10, [0.0, 0.0, 0.0, 1.0, 0.0, 0.0])
        """
        self.x[:], self.v[:], self.m[:] = w.x, w.v, w.m
        for a, buf in self.state.items():
            buf[:] = w.args[a]
        self.it, self.ke_prev, self.restart, self.tol_abs = it, w.ke_prev, w.restart, tol_abs

    def restore(self, w: Work):
        """Restore the saved state into ``w`` (and recompute its ``im`` = free / m).

        Parameters
        ----------
        w : Work
            The work arrays.

        Examples
        --------
        >>> import weingarten as wg
        >>> from weingarten.solvers.dr import Snapshot, Work
        >>> net = wg.Net([[0, 0, 0], [1, 0, 0]], springs=[[0, 1]], q=[1.0]).fix(0)
        >>> w = Work(net, None)
        >>> w.m[:] = 2.0
        >>> snap = Snapshot(w)
        >>> snap.save(w, 0, 0.0)
        >>> w.x[:] = 7.0
        >>> snap.restore(w)
        >>> w.x.tolist(), w.im.tolist()
        ([0.0, 0.0, 0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.5, 0.5, 0.5])
        """
        w.x[:], w.v[:], w.m[:] = self.x, self.v, self.m
        for a, buf in self.state.items():
            w.args[a][:] = buf
        w.im[:] = w.free / np.repeat(self.m, 3)
        w.ke_prev, w.restart = self.ke_prev, self.restart


def _check_options(net, tol, viscous, damping, safety, max_iterations, chunk, history_every):
    if not isinstance(net, Net):
        raise TypeError(f"relax() takes a weingarten.Net, got {type(net).__name__}")
    if not (np.isfinite(tol) and tol > 0):
        raise ValueError(f"tol must be a finite number > 0, got {tol}")
    if not (np.isfinite(viscous) and 0 <= viscous < 1):
        raise ValueError(f"viscous must be in [0, 1), got {viscous}")
    if damping not in ("kinetic", "viscous"):
        raise ValueError(f"damping must be 'kinetic' or 'viscous', got {damping!r}")
    if not (safety >= 1.0):
        raise ValueError(
            f"safety must be >= 1 (the masses must satisfy the stability bound), got {safety}"
        )
    if int(max_iterations) < 1 or int(chunk) < 1 or int(history_every) < 1:
        raise ValueError("max_iterations, chunk and history_every must be positive integers")


def _check_struts(net: Net):
    """Refuse struts unless the net's stiffness is positive definite.

    Springs with q < 0 (struts, compression) are relaxed only where the net's stiffness -df/dx
    (over the free coordinates, at the start) is positive definite: elsewhere dynamic relaxation
    runs away from the equilibrium.  Its inertia is read off a sparse LU with diagonal pivots in a
    symmetric ordering (Sylvester's law of inertia: the signs of the pivots).  A ValueError names
    the first strut and the solvers that can do it.
    """
    _, q = stiffness(net)  # every group's share of the linear stiffness: struts are q < 0
    if not len(q) or not np.any(q < 0):
        return
    import scipy.sparse as sps
    from scipy.sparse.linalg import splu

    e = int(np.argmax(q < 0))
    head = f"spring {e} has tension coefficient q = {q[e]} (a strut; {int((q < 0).sum())} struts)"
    X = net.nodes
    J = None
    try:
        for g in net.groups.values():
            if not isinstance(g, ForceGroup) or not len(g):
                continue
            Jg = g.jacobian(X)
            J = Jg if J is None else J + Jg
    except NotImplementedError:
        raise ValueError(
            f"{head}: relax takes struts only where it can check that the net's stiffness is "
            f"positive definite, which needs every group's Jacobian; use weingarten.newton"
        ) from None
    free = np.flatnonzero(~net.fixed.reshape(-1))
    if J is None or not len(free):
        return
    K = -sps.csr_matrix(J)[free][:, free]
    K = (0.5 * (K + K.T)).tocsc()
    try:
        lu = splu(
            K, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0, options={"SymmetricMode": True}
        )
        piv = lu.U.diagonal()
        negative = int(np.sum(piv <= 0))
    except RuntimeError:
        negative = -1
    if negative:
        what = (
            "singular"
            if negative < 0
            else f"not positive definite ({negative} negative or zero "
            f"pivot{'s' if negative > 1 else ''})"
        )
        raise ValueError(
            f"{head}: the net's stiffness is {what}, so dynamic relaxation would run away from its "
            f"equilibrium; solve it with weingarten.solve_linear (springs, loads, planes and "
            f"lines) or weingarten.newton"
        )


def _size(x) -> float:
    return max(
        float(np.ptp(x.reshape(-1, 3), axis=0).max()) if len(x) else 0.0, np.finfo(float).tiny
    )


def dynamic_relaxation(
    net: Net,
    *,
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
) -> Result:
    """Relax ``net`` to equilibrium by dynamic relaxation with kinetic (or viscous) damping.

    The options are :func:`weingarten.relax`'s (its docstring describes each); ``relax(net,
    method='dr')`` calls this function.  Springs with q < 0 (struts) are taken only where the net's
    stiffness at the start is positive definite.

    Parameters
    ----------
    net : weingarten.Net
        The net.
    tol : float, default 1e-10
        Stop when max residual <= tol x largest member force (and every length constraint is met
        to tol).
    max_iterations : int, default 1_000_000
        The iteration cap.
    damping : {'kinetic', 'viscous'}, default 'kinetic'
        Barnes kinetic damping, or viscous damping of coefficient ``viscous``.
    viscous : float, default 0.05
        The viscous damping coefficient, in [0, 1).
    safety : float, default 1.1
        The mass factor over the stability bound (>= 1).
    chunk : int, default 256
        Iterations per call of the compiled driver.
    callback : callable, optional
        ``callback(iteration, x, residual)`` after each chunk, x of shape (n, 3) (m); True stops.
    stall_window : int, optional
        Shorthand for ``policy.stall_window`` (iterations).
    progress : bool, optional
        Show a progress bar (default: when stderr is a terminal).
    history_every : int, default 1
        Keep every k-th iteration in ``Result.history``.
    progress_after : float, default 2.0
        The seconds (s) before the progress bar is shown.
    x0 : array_like, shape (n, 3), optional
        Start positions (m) instead of ``net.nodes`` (held coordinates are taken from the net).
    policy : weingarten.solvers.stopping.StopPolicy, optional
        The stopping thresholds (default ``StopPolicy()``).
    film_tangent : {'auto', 'off'}, default 'auto'
        'auto' regularises the film nodes that nothing else touches (``Net.regularise_film`` on a
        copy of the net); 'off' adds no regularisation.

    Returns
    -------
    weingarten.result.Result
        The result of the converged state or, for a run that stopped without converging, of the
        best state it reached (``best_iteration``; where it stopped is ``final_nodes``); ``reason``
        says why it stopped, ``stats['stop']`` its kind (:class:`~weingarten.solvers.stopping.Stop`)
        and ``stats['watched']`` whether a group's watch (a film pinching) stopped it.

    Raises
    ------
    TypeError
        When ``net`` is not a :class:`weingarten.Net`.
    ValueError
        When an option is out of range (``tol`` not finite and > 0, ``viscous`` not in [0, 1),
        ``damping`` or ``film_tangent`` not one of its values, ``safety`` < 1, ``max_iterations``,
        ``chunk`` or ``history_every`` < 1); when ``net.validate()`` finds the net invalid; when
        the net has struts and its stiffness is not positive definite (or cannot be checked); or
        when ``x0`` has the wrong shape or a non-finite coordinate.

    Examples
    --------
    A load of 1 N (-z) on the middle node of a chain of two springs (q = 1 N/m) between held ends:

    >>> import weingarten as wg
    >>> from weingarten.solvers.dr import dynamic_relaxation
    >>> net = wg.Net([[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]],
    ...              q=[1.0, 1.0], loads=[[0, 0, 0], [0, 0, -1], [0, 0, 0]]).fix([0, 2])
    >>> r = dynamic_relaxation(net, tol=1e-12)
    >>> r.converged, [round(float(v), 6) for v in r.nodes[1]]
    (True, [1.0, 0.0, -0.5])
    >>> dynamic_relaxation(net, damping="viscous", viscous=0.2).converged
    True
    >>> dynamic_relaxation(net, damping="none")
    Traceback (most recent call last):
    ...
    ValueError: damping must be 'kinetic' or 'viscous', got 'none'
    """
    _check_options(net, tol, viscous, damping, safety, max_iterations, chunk, history_every)
    if film_tangent not in ("auto", "off"):
        raise ValueError(f"film_tangent must be 'auto' or 'off', got {film_tangent!r}")
    net.validate()
    _check_struts(net)
    if (
        film_tangent == "auto"
        and net.group("films") is not None
        and net.group("film_tangent") is None
    ):
        if len(film_only_nodes(net)):
            net = net.copy().regularise_film()
            net.group("film_tangent").validate(net)
    t0 = time.perf_counter()
    policy = policy or StopPolicy()
    if stall_window is not None:
        policy = StopPolicy(**{**policy.__dict__, "stall_window": int(stall_window)})
    feats = net.features
    drv = driver(feats)
    w = Work(net, x0)
    groups = net.active_groups()
    monitored = [
        g for g in groups if isinstance(g, ConstraintGroup) and not isinstance(g, ReactionGroup)
    ]
    dt = 1.0
    for g in (
        groups
    ):  # e.g. the slides' reactions enter the masses (curved constraints' geometric stiffness)
        g.prepare(drv, w.x, w.f, w.args, w.A)
    drv.masses(w.x, w.m, w.im, w.free, dt, safety, *w.A)
    chunk = int(chunk)
    max_iterations = int(max_iterations)
    kinetic = damping == "kinetic"
    hist_res, hist_ke = np.zeros(chunk), np.zeros(chunk)
    H = {"iteration": [], "residual": [], "kinetic_energy": [], "time": []}
    X_start = net.nodes.copy() if x0 is None else w.x.reshape(-1, 3).copy()
    size0 = _size(w.x)
    mon = Monitor(policy, net.n_nodes, tol, max_iterations, kinetic, size0)
    constrained = [g for g in groups if isinstance(g, ConstraintGroup)]
    watched = [g for g in groups if type(g).watch is not Group.watch]
    current, best_snap = Snapshot(w), Snapshot(w)
    have_best = False
    it, resets = 0, 0
    fref = max(drv.max_member_force(w.x, *w.A), np.finfo(float).tiny)
    bar = None
    want_bar = sys.stderr.isatty() if progress is None else bool(progress)
    stop: Stop | None = None
    cerr = max((g.monitor_error(w.x, w.args) for g in monitored), default=0.0)
    mon.last_cerr = cerr

    def replay(snap: Snapshot, steps: int):
        snap.restore(w)
        if steps:
            out = drv.run(
                w.x,
                w.v,
                w.f,
                w.m,
                w.im,
                w.free,
                dt,
                safety,
                steps,
                snap.tol_abs,
                tol,
                w.ke_prev,
                w.restart,
                kinetic,
                viscous,
                np.zeros(steps),
                np.zeros(steps),
                *w.A,
            )
            w.ke_prev, w.restart = out[4], out[5]

    while stop is None:
        n_iter = min(chunk, max_iterations - it)
        tol_abs = tol * fref
        current.save(w, it, tol_abs)
        done, status, res, worst, w.ke_prev, w.restart, rs, outer, last_outer = drv.run(
            w.x,
            w.v,
            w.f,
            w.m,
            w.im,
            w.free,
            dt,
            safety,
            n_iter,
            tol_abs,
            tol,
            w.ke_prev,
            w.restart,
            kinetic,
            viscous,
            hist_res,
            hist_ke,
            *w.A,
        )
        resets += rs
        now = time.perf_counter() - t0
        finite = status != 2
        fref_end = max(drv.max_member_force(w.x, *w.A), np.finfo(float).tiny) if finite else fref
        if finite:  # (after a non-finite step: the last finite value)
            cerr = max((g.monitor_error(w.x, w.args) for g in monitored), default=0.0)
        rec = Chunk(
            it,
            done,
            status,
            hist_res,
            hist_ke,
            rs,
            outer,
            last_outer,
            fref,
            fref_end,
            cerr,
            _size(w.x) if finite else np.inf,
            res,
        )
        keep = np.flatnonzero((np.arange(it, it + done) % history_every) == 0)
        H["iteration"].append(it + keep)
        H["residual"].append(hist_res[keep] / fref)
        H["kinetic_energy"].append(hist_ke[keep].copy())
        H["time"].append(np.full(len(keep), now))
        stop, new_best = mon.update(rec)
        if finite and (stop is None or stop.kind in ("converged", "stalled", "cap")) and watched:
            why = [
                m
                for m in (
                    g.watch(
                        w.x.reshape(-1, 3),
                        X_start,
                        w.args,
                        policy,
                        stop.kind if stop else None,
                        it + done,
                    )
                    for g in watched
                )
                if m
            ]
            if why:
                stop = Stop("diverged", "diverged: " + "; ".join(why), watched=True)
        if stop is not None and stop.kind == "converged" and constrained:
            # the driver judged the lengths at the state it then stepped back from: every constraint
            # is judged again where the residual was measured, and the relaxation goes on if one is
            # off by more than tol
            if max(g.constraint_error(w.x.reshape(-1, 3)) for g in constrained) > tol:
                stop = (
                    None
                    if it + done < max_iterations
                    else Stop("cap", f"iteration cap {max_iterations} reached")
                )
        if new_best:
            current, best_snap = best_snap, current  # keep the best chunk's start (no copy)
            have_best = True
        it += done
        fref = fref_end
        if (
            stop is None
            and callback is not None
            and callback(it, w.x.reshape(-1, 3).copy(), res / fref)
        ):
            stop = Stop("callback", "stopped by callback")
        if stop is None and want_bar and bar is None and now > progress_after:
            r0 = next((float(h[0]) for h in H["residual"] if len(h)), res / fref)
            bar = ResidualBar(r0, tol, desc="relax")
        if bar is not None:
            bar.update(it, res / fref)
        if stop is not None and stop.kind == "diverged":
            snap = best_snap if new_best else current  # the snapshot of this chunk
            if not finite:  # back to the last finite state, just before the failure
                replay(snap, done - 1)
            with np.errstate(over="ignore", invalid="ignore"):  # the state may be huge
                what = [
                    d
                    for d in (
                        g.diagnose(w.x.reshape(-1, 3), X_start, w.args) for g in net.groups.values()
                    )
                    if d
                ]
            if not what and "grew" in stop.reason:
                what = [n for n in (g.compression_note() for g in net.groups.values()) if n]
                what = [
                    f"e.g. {' or '.join(what) if what else 'a compression'} that nothing balances"
                ]
            stop.reason += ("; " + "; ".join(what) if what else "") + f" (worst node {int(worst)})"
    if bar is not None:
        bar.close()
    converged = stop.kind == "converged"
    final = None
    best_it = None
    if not converged and have_best and mon.best.iteration != it:
        last = current  # the buffer no chunk needs any more keeps the last state
        last.save(w, it, 0.0)
        last_value = _combined(net, drv, w, groups)
        replay(best_snap, mon.best.steps)
        if (
            stop.kind != "diverged"
            and np.isfinite(last_value)
            and _combined(net, drv, w, groups) > last_value
        ):
            last.restore(
                w
            )  # the best estimate was only approximate: the last state is better (never
            # after a divergence, whose last state's residual, relative to forces grown
            # with it, may look small)
        else:
            final, best_it = last.x.reshape(-1, 3).copy(), mon.best.iteration
    return _finish(net, drv, w, groups, stop, converged, it, resets, t0, H, best_it, final)


def _combined(net, drv, w, groups) -> float:
    """Return the residual of the current state in the Result's definition.

    That is max(force residual, constraint error), with the constraint reactions removed from the
    forces (on copies: the work arrays are left as they are).
    """
    x = w.x
    if not np.all(np.isfinite(x)):
        return np.inf
    f = np.zeros_like(x)
    drv.forces(x, f, *w.A)
    written = {a for g in groups for a in g.PROJECT_WRITES}
    args = {k: (v.copy() if k in written else v) for k, v in w.args.items()}
    for g in groups:
        g.project_final(x, f, args, w.im)
    f = np.where(w.free.astype(bool), f, 0.0).reshape(-1, 3)
    fref = max(drv.max_member_force(x, *w.A), np.finfo(float).tiny)
    cerr = max(
        (g.constraint_error(x.reshape(-1, 3)) for g in groups if isinstance(g, ConstraintGroup)),
        default=0.0,
    )
    res = float(np.sqrt(np.einsum("ij,ij->i", f, f)).max()) / fref
    return max(res, cerr) if np.isfinite(res) else np.inf


def _finish(net, drv, w, groups, stop, converged, it, resets, t0, H, best_it, final) -> Result:
    """Return the Result: forces at the returned state, the constraint reactions removed from them.

    In place: the result arrays are the work arrays, so relax allocates little beyond its inputs.
    """
    x, f = w.x, w.f
    drv.forces(x, f, *w.A)
    reactions = -f.reshape(-1, 3)  # at held coordinates: minus the total force
    members = {}
    projected = False
    for g in groups:
        out = g.project_final(x, f, w.args, w.im)
        if out is not None:
            members.update(out)
            projected = projected or isinstance(g, ReactionGroup)
    held = net.fixed
    residuals = f.reshape(-1, 3)
    if projected:  # free coordinates: the constraint force -(f_total - f)
        np.add(reactions, residuals, out=reactions, where=~held)
    else:
        reactions[~held] = 0.0
    residuals[held] = 0.0
    X = x.reshape(-1, 3)
    for g in net.groups.values():
        if len(g):  # a group without driver code (a film of zero stress) has no packed arrays
            members.update(g.result_fields(X, w.args if g.features() else None))
    finite = bool(np.all(np.isfinite(x)))
    np.nan_to_num(residuals, copy=False, nan=np.inf)
    np.nan_to_num(reactions, copy=False, nan=np.inf)
    rnorm = np.sqrt(np.einsum("ij,ij->i", residuals, residuals))
    res = float(rnorm.max()) if len(rnorm) else 0.0
    fref = max(drv.max_member_force(x, *w.A), np.finfo(float).tiny)
    cerr = (
        max((g.constraint_error(X) for g in groups if isinstance(g, ConstraintGroup)), default=0.0)
        if finite
        else np.inf
    )
    if not finite:
        X = net.nodes.copy()  # never hand back NaN: the input geometry, with converged=False
    force_res = res / fref if np.isfinite(res) else float("inf")
    return Result(
        nodes=X,
        residuals=residuals,
        reactions=reactions,
        converged=bool(converged and finite),
        reason=stop.reason,
        iterations=it,
        seconds=time.perf_counter() - t0,
        residual=max(force_res, cerr),
        reference_force=float(fref),
        worst_node=int(np.argmax(rnorm)) if len(rnorm) and np.isfinite(res) else 0,
        resets=int(resets),
        features=net.features,
        history={k: np.concatenate(v) if v else np.zeros(0) for k, v in H.items()},
        members=members,
        force_residual=force_res,
        constraint_error=float(cerr),
        best_iteration=best_it,
        final_nodes=final,
        net=net,
        stats={"stop": stop.kind, "watched": stop.watched},
    )
