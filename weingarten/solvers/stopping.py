"""When a relaxation stops, and what it says: the stopping policy and the monitor.

The stopping policy (:class:`StopPolicy`, named thresholds) and the monitor (:class:`Monitor`)
that reads each chunk's record and returns a stop or nothing.

The monitor sees every iteration's residual (the driver's history), so its verdicts do not depend
on the chunk size: a multiplier update of the length constraints restarts the inner relaxation,
and only the residuals measured after the update are compared with what follows (a jump caused by
the update is not a blow-up), and the best state is tracked per iteration, not per chunk.

Stops, in the order they are checked
    converged     largest residual <= tol x largest member force (and every length constraint met to
                  tol)
    diverged      a non-finite force or position; the net grown ``growth``-fold; the residual grown
                  ``blow_up``-fold over its best since the last multiplier update; or the length
                  constraints not approaching (``outer_stall`` multiplier updates without their
                  error halving)
    iteration cap ``max_iterations`` reached
    stalled /     no ``improvement`` of the best residual over ``stall_window`` iterations, *and*
    oscillating   the trend of the log-residual (least squares over the last ``trend_windows``
                  windows) does not reach tol within the iteration cap: slow but steady progress
                  is not a stall.  The trend is that of the envelope (the largest residual of each
                  block of ``block`` iterations), which decays steadily under damping whatever the
                  oscillation, and is fitted on blocks, not chunks.  It is *oscillating* only under
                  viscous damping with kinetic-energy peaks that do not decay (``ke_decay``):
                  energy is not being removed, and the advice is to damp more.  Under kinetic
                  damping a window without a single kinetic-energy peak is a slow drift along a
                  soft mode (film nodes sliding in their surface, say) and is reported as a stall
                  that says so.

Examples
--------
>>> from weingarten.solvers.stopping import StopPolicy
>>> StopPolicy().window(10_000), StopPolicy(stall_window=300).window(10_000)
(5000, 300)
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class StopPolicy:
    """The thresholds of the stopping rules (see the module docstring).

    A frozen dataclass: its fields, all with defaults, are the keyword arguments of its
    constructor, in the order listed.

    Attributes
    ----------
    improvement : float, default 0.01
        A new best residual must be this much smaller (relative) to count as progress.
    stall_window : int or None, default None
        Iterations without progress before a stall is judged; None: max(5000, 50 sqrt(n))
        (:meth:`window`).
    growth : float, default 1e4
        Diverged when the net grows this many times its starting size.
    blow_up : float, default 1e6
        Diverged when the residual grows this many times its best since a multiplier update.
    ke_decay : float, default 0.5
        Viscous damping: oscillating when the late kinetic-energy peaks are at least ``ke_decay``
        times the early ones.
    trend_windows : int, default 4
        The log-residual trend is fitted over this many stall windows.
    trend_decades : float, default 0.25
        ... and counts only when it falls at least this many decades over them.
    block : int, default 256
        Iterations per point of the trend (independent of the chunk size).
    outer_stall : int, default 8
        Multiplier updates without the constraint error halving after which the length
        constraints are judged unattainable (diverged).
    film_collapse : float, default 1e-2
        Diverged when a regularised film triangle shrinks below this fraction of its starting
        area (a film pinching at a neck; checked by the film-tangent group,
        :mod:`weingarten.elements.tangent`; :func:`weingarten.relax` restarts such a run).

    Examples
    --------
    >>> from weingarten.solvers.stopping import StopPolicy
    >>> p = StopPolicy(stall_window=2000)
    >>> p.stall_window, p.improvement, p.block
    (2000, 0.01, 256)
    """

    improvement: float = (
        0.01  # a new best must be this much smaller (relative) to count as progress
    )
    stall_window: int | None = None  # iterations; default max(5000, 50 sqrt(n))
    growth: float = 1e4  # diverged when the net grows this many times its starting size
    blow_up: float = (
        1e6  # diverged when the residual grows this many times its best since an update
    )
    ke_decay: float = 0.5  # viscous: oscillating when late KE peaks >= ke_decay x early ones
    trend_windows: int = 4  # the log-residual trend is fitted over this many stall windows
    trend_decades: float = 0.25  # ... and counts only when it falls at least this much over them
    block: int = 256  # iterations per point of the trend (independent of the chunk size)
    outer_stall: int = 8  # multiplier updates without the constraint error halving: cannot be met
    film_collapse: float = (
        1e-2  # diverged when a regularised film triangle shrinks below this fraction of
    )
    # its starting area (a film pinching at a neck, or a transient relax restarts from)

    def window(self, n_nodes: int) -> int:
        """Return the stall window: ``stall_window``, or max(5000, 50 sqrt(n)) when it is None.

        Parameters
        ----------
        n_nodes : int
            The number of nodes n of the net.

        Returns
        -------
        int
            The stall window (iterations).

        Examples
        --------
        >>> from weingarten.solvers.stopping import StopPolicy
        >>> StopPolicy().window(9), StopPolicy().window(1_000_000)
        (5000, 50000)
        """
        return int(self.stall_window or max(5000, 50 * int(np.sqrt(n_nodes))))


@dataclass
class Chunk:
    """The record of what one call of the driver did (one chunk of iterations).

    Residuals are absolute (N); ``fref`` is the reference force the chunk used.  The dataclass's
    fields are the arguments of its constructor, in the order listed.

    Attributes
    ----------
    start : int
        The iteration the chunk started at.
    done : int
        The iterations it did.
    status : int
        The driver's: 0 chunk finished, 1 converged, 2 non-finite.
    hist_res : numpy.ndarray, shape (>= done,)
        The residual (N) of the state after k steps of the chunk, for k < ``done``.
    hist_ke : numpy.ndarray, shape (>= done,)
        The kinetic energy after each step (J).
    resets : int
        Kinetic-energy peaks (velocity resets) in the chunk.
    outer : int
        Multiplier updates of the length constraints in the chunk.
    last_outer : int
        The step of the last multiplier update in the chunk, -1: none.
    fref : float
        The reference force (largest member force, N) at the start (the chunk's tolerance was
        tol x fref).
    fref_end : float
        The reference force at the end (N).
    constraint_error : float
        The largest length-constraint error at the end (relative; 0 without constraints).
    size : float
        The bounding-box size at the end (m).
    res_end : float
        The residual at the last step (absolute, N).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.solvers.stopping import Chunk
    >>> c = Chunk(256, 100, 1, np.zeros(256), np.zeros(256), 3, 0, -1, 2.0, 2.0, 0.0, 1.0, 1e-11)
    >>> c.end
    356
    """

    start: int
    done: int
    status: int  # the driver's: 0 chunk finished, 1 converged, 2 non-finite
    hist_res: np.ndarray
    hist_ke: np.ndarray
    resets: int
    outer: int
    last_outer: int  # step of the last multiplier update in the chunk, -1: none
    fref: float  # at the start (the chunk's tolerance was tol x fref)
    fref_end: float
    constraint_error: float  # at the end (length constraints; 0 without)
    size: float  # bounding-box size at the end (m)
    res_end: float  # residual at the last step (absolute)

    @property
    def end(self) -> int:
        """The iteration the chunk ended at, ``start + done``.

        Returns
        -------
        int
            The iteration count after the chunk.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.solvers.stopping import Chunk
        >>> Chunk(0, 3, 0, np.zeros(3), np.zeros(3), 0, 0, -1, 1.0, 1.0, 0.0, 1.0, 0.5).end
        3
        """
        return self.start + self.done


@dataclass
class Stop:
    """A verdict of the monitor: why a relaxation stops.

    The dataclass's fields are the arguments of its constructor, in the order listed.

    Attributes
    ----------
    kind : str
        'converged', 'diverged', 'cap', 'stalled', 'oscillating' or 'callback'.
    reason : str
        The message that says why (``Result.reason``).
    watched : bool, default False
        Whether an element group's watch (a film pinching) gave the verdict, not the monitor: a
        transient of the relaxation that :func:`weingarten.relax` tries to recover from.

    Examples
    --------
    >>> from weingarten.solvers.stopping import Stop
    >>> Stop("cap", "iteration cap 1000 reached").kind
    'cap'
    """

    kind: str  # converged, diverged, cap, stalled, oscillating, callback
    reason: str
    watched: bool = field(default=False, repr=False)


@dataclass
class Best:
    """The best state so far: chunk start, steps into the chunk, its (approximate) residual.

    The residual is the combined one, max(relative residual, constraint error).  The dataclass's
    fields are the arguments of its constructor, in the order listed.

    Attributes
    ----------
    start : int, default -1
        The iteration its chunk started at (-1: none yet).
    steps : int, default 0
        The steps into that chunk.
    value : float, default inf
        Its (approximate) combined residual: max(relative residual, constraint error).

    Examples
    --------
    >>> from weingarten.solvers.stopping import Best
    >>> Best(512, 7, 1e-9).iteration
    519
    """

    start: int = -1
    steps: int = 0
    value: float = np.inf

    @property
    def iteration(self) -> int:
        """The iteration of the best state, ``start + steps``.

        Returns
        -------
        int
            The iteration count at the best state.

        Examples
        --------
        >>> from weingarten.solvers.stopping import Best
        >>> Best(0, 2).iteration
        2
        """
        return self.start + self.steps


@dataclass
class Monitor:
    """The monitor of a relaxation: reads each chunk's record and returns a stop or nothing.

    It applies the stopping rules of the module docstring with the thresholds of ``policy``, and
    tracks the best state per iteration.  The dataclass's fields are the arguments of its
    constructor, in the order listed; only the first six are given in use, the others are its
    running state (``window`` is set from the policy after construction).

    Attributes
    ----------
    policy : StopPolicy
        The thresholds.
    n_nodes : int
        The number of nodes of the net (for the stall window).
    tol : float
        The relative tolerance.
    max_iterations : int
        The iteration cap.
    kinetic : bool
        True under kinetic damping, False under viscous.
    size0 : float
        The net's starting bounding-box size (m).
    window : int
        The stall window, ``policy.window(n_nodes)`` (iterations).
    best : Best
        The best state so far.
    progress : float
        The best relative residual since the last multiplier update.
    progress_it : int
        The iteration of the last progress.
    summaries : collections.deque
        Per block: (end, log10 max rel, min, max, ke peak, resets).
    pending : list
        The open block: count, min, max, ke, resets.
    updates : list
        (updates so far, iteration, constraint error) per chunk with some multiplier update.
    n_updates : int
        Multiplier updates so far.
    last_update : int
        The iteration of the last multiplier update.
    last_cerr : float
        The constraint error at the end of the previous chunk.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.solvers.stopping import Chunk, Monitor, StopPolicy
    >>> mon = Monitor(StopPolicy(), n_nodes=9, tol=1e-10, max_iterations=1000, kinetic=True,
    ...               size0=1.0)
    >>> mon.window
    5000
    >>> res = np.array([1.0, 0.5, 1e-11])
    >>> c = Chunk(0, 3, 1, res, np.zeros(3), 0, 0, -1, 1.0, 1.0, 0.0, 1.0, 1e-11)
    >>> stop, new_best = mon.update(c)
    >>> stop.kind, new_best, mon.best.iteration
    ('converged', True, 2)
    """

    policy: StopPolicy
    n_nodes: int
    tol: float
    max_iterations: int
    kinetic: bool
    size0: float
    window: int = 0
    best: Best = field(default_factory=Best)
    progress: float = np.inf  # best relative residual since the last multiplier update
    progress_it: int = 0
    summaries: deque = field(
        default_factory=deque
    )  # per block: (end, log10 max rel, min, max, ke peak, resets)
    pending: list = field(
        default_factory=lambda: [0, np.inf, 0.0, 0.0, 0]
    )  # the open block: count, min, max, ke, resets
    updates: list = field(
        default_factory=list
    )  # (updates so far, iteration, constraint error) per chunk with some
    n_updates: int = 0
    last_update: int = 0
    last_cerr: float = np.inf

    def __post_init__(self):
        """Set the stall window from the policy and the number of nodes."""
        self.window = self.policy.window(self.n_nodes)

    # ------------------------------------------------------------------ per chunk
    def update(self, c: Chunk) -> tuple[Stop | None, bool]:
        """Read one chunk's record: return a stop or None, and whether it holds a new best state.

        The stops are checked in the order of the module docstring: converged (the driver's status
        1 and the residual at the end within tol x ``fref_end``), a non-finite state, growth, a
        blow-up of the residual since the last multiplier update, length constraints not
        approaching, a stall or oscillation (once ``window`` iterations passed without progress),
        the iteration cap.

        Parameters
        ----------
        c : Chunk
            The chunk's record (after the previous chunks', in order).

        Returns
        -------
        stop : Stop or None
            The verdict, or None to go on.
        new_best : bool
            Whether this chunk holds a new best state (``best`` is then updated).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.solvers.stopping import Chunk, Monitor, StopPolicy
        >>> mon = Monitor(StopPolicy(), 9, 1e-10, 3, True, 1.0)
        >>> c = Chunk(0, 3, 0, np.array([1.0, 0.5, 0.25]), np.zeros(3), 0, 0, -1, 1.0, 1.0, 0.0,
        ...           1.0, 0.2)
        >>> mon.update(c)
        (Stop(kind='cap', reason='iteration cap 3 reached'), True)
        """
        p = self.policy
        rel = c.hist_res[: c.done] / c.fref
        # the constraint error of each step: the chunk's end value after its last multiplier update,
        # the previous chunk's end value before it (the lengths hardly move within an inner
        # relaxation)
        new_best = False
        cut = c.last_outer + 1 if c.outer else 0
        for lo, hi, err in ((0, cut, self.last_cerr), (cut, c.done, c.constraint_error)):
            seg_ = rel[lo:hi]
            if hi <= lo:
                continue
            k = int(np.argmin(seg_))
            if not np.isfinite(
                seg_[k]
            ):  # argmin stops at a NaN: the finite ones only (after a failure)
                fin = np.flatnonzero(np.isfinite(seg_))
                if not len(fin):
                    continue
                k = int(fin[np.argmin(seg_[fin])])
            k += lo
            value = max(float(rel[k]), err)
            if value < self.best.value:
                self.best = Best(c.start, k, value)
                new_best = True
        self.last_cerr = c.constraint_error
        if c.status == 1:
            if c.res_end <= self.tol * c.fref_end:
                return Stop("converged", "converged"), new_best
        if c.status == 2:
            return Stop(
                "diverged", f"diverged: a force or position became non-finite at iteration {c.end}"
            ), new_best
        if c.size > p.growth * self.size0:
            return Stop(
                "diverged",
                f"diverged: the net grew {c.size / self.size0:.3g}-fold (from {self.size0:.3g} m "
                f"to {c.size:.3g} m) by iteration {c.end}: no equilibrium holds it",
            ), new_best
        # progress since the last multiplier update: only residuals measured after it count
        seg = rel[c.last_outer + 1 :] if c.outer else rel
        if c.outer:
            self.progress, self.progress_it, self.last_update = (
                np.inf,
                c.start + c.last_outer + 1,
                c.start + c.last_outer + 1,
            )
            self.summaries.clear()
            self.n_updates += c.outer
            self.updates.append((self.n_updates, c.end, c.constraint_error))
        rel_end = c.res_end / c.fref_end if np.isfinite(c.res_end) else np.inf
        if len(seg) and np.isfinite(self.progress) and rel_end > p.blow_up * self.progress:
            return Stop(
                "diverged",
                f"diverged: residual {rel_end:.3e} grew a million-fold from its best "
                f"{self.progress:.3e}",
            ), new_best
        if len(seg):
            m = float(np.min(seg))
            if m < self.progress * (1 - p.improvement):
                self.progress = m
                self.progress_it = (
                    c.start + (c.last_outer + 1 if c.outer else 0) + int(np.argmin(seg))
                )
        self.fold_blocks(c, rel)
        stop = self._constraints_not_approaching()
        if stop is None and c.end - self.progress_it > self.window:
            stop = self._stall(c)
        if stop is None and c.end >= self.max_iterations:
            stop = Stop("cap", f"iteration cap {int(self.max_iterations)} reached")
        keep = self.policy.trend_windows * self.window
        while self.summaries and self.summaries[0][0] < c.end - keep:
            self.summaries.popleft()
        return stop, new_best

    def fold_blocks(self, c: Chunk, rel):
        """Fold this chunk's iterations into fixed blocks of ``policy.block`` iterations.

        The blocks (whatever the chunk size) are the points of the trend and of the oscillation
        test.  Each full block is appended to ``summaries`` as (its last iteration, log10 of its
        largest residual, its smallest, its largest, the largest kinetic energy, the resets in it);
        a part-filled block waits in ``pending``.

        Parameters
        ----------
        c : Chunk
            The chunk's record.
        rel : numpy.ndarray, shape (c.done,)
            Its relative residual per iteration.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.solvers.stopping import Chunk, Monitor, StopPolicy
        >>> mon = Monitor(StopPolicy(block=4), 1000, 1e-10, 10**6, True, 1.0)
        >>> r = 10.0 ** -np.arange(6.0)
        >>> mon.fold_blocks(Chunk(0, 6, 0, r, np.ones(6), 0, 0, -1, 1, 1, 0, 1, r[-1]), r)
        >>> [(int(e), float(lg)) for e, lg, *_ in mon.summaries], int(mon.pending[0])
        ([(4, 0.0)], 2)
        """
        b = self.policy.block
        ke = c.hist_ke[: c.done]
        pos, it = 0, c.start
        resets_left = c.resets
        while pos < c.done:
            take = min(b - self.pending[0], c.done - pos)
            r, k = rel[pos : pos + take], ke[pos : pos + take]
            fin = r[np.isfinite(r)]
            pb = self.pending
            pb[0] += take
            if len(fin):
                pb[1], pb[2] = min(pb[1], float(fin.min())), max(pb[2], float(fin.max()))
            pb[3] = max(pb[3], float(k.max()) if len(k) else 0.0)
            pos += take
            it += take
            if pb[0] == b:
                pb[4] += resets_left
                resets_left = 0
                if np.isfinite(pb[1]):
                    self.summaries.append(
                        (it, np.log10(max(pb[2], 1e-300)), pb[1], pb[2], pb[3], pb[4])
                    )
                self.pending = [0, np.inf, 0.0, 0.0, 0]
        self.pending[4] += resets_left

    # ------------------------------------------------------------------ the rules
    def _constraints_not_approaching(self) -> Stop | None:
        """Return a stop when ``outer_stall`` multiplier updates did not halve the length error.

        The updates are counted one by one, whatever the chunk; without the length error halving,
        the lengths cannot be met.
        """
        k = self.policy.outer_stall
        if not self.updates:
            return None
        n1, it1, e1 = self.updates[-1]
        before = [u for u in self.updates if u[0] <= n1 - k]
        if not before:
            return None
        n0, it0, e0 = before[-1]
        if e1 > 0.5 * e0:
            return Stop(
                "diverged",
                f"diverged: the length constraints cannot be met: after {n1 - n0} multiplier "
                f"updates (iterations {it0}-{it1}) the largest relative length error is still "
                f"{e1:.3e} (it was {e0:.3e})",
            )
        return None

    def trend(self, end: int):
        """Return the trend of the residual's envelope: slope, fitted log10 residual now, and span.

        The trend is the least-squares line of log10 of the per-block largest residual (the
        envelope) against iteration, over the blocks kept since the last multiplier update.

        Parameters
        ----------
        end : int
            The current iteration: "now", where the fitted log10 residual is evaluated.

        Returns
        -------
        tuple of float or None
            (slope in decades per iteration, the fitted log10 relative residual at ``end``, the
            span of the blocks in iterations); None when there are fewer than 4 blocks.

        Examples
        --------
        Residuals falling 0.1 decade per iteration, in blocks of 2 iterations:

        >>> import numpy as np
        >>> from weingarten.solvers.stopping import Chunk, Monitor, StopPolicy
        >>> mon = Monitor(StopPolicy(block=2), 9, 1e-10, 100, True, 1.0)
        >>> res = 10.0 ** (-0.1 * np.arange(10))
        >>> stop, _ = mon.update(Chunk(0, 10, 0, res, np.ones(10), 0, 0, -1, 1.0, 1.0, 0.0, 1.0,
        ...                            0.1))
        >>> [round(v, 6) for v in mon.trend(10)]
        [-0.1, -0.8, 8.0]
        """
        s = [r for r in self.summaries if r[0] > self.last_update]
        if len(s) < 4:
            return None
        it = np.array([r[0] for r in s], float)
        lg = np.array([r[1] for r in s])
        slope, icpt = np.polyfit(it - end, lg, 1)
        return float(slope), float(icpt), float(it[-1] - it[0])

    def _stall(self, c: Chunk) -> Stop | None:
        p = self.policy
        tr = self.trend(c.end)
        if tr is not None and tr[0] < 0 and -tr[0] * tr[2] >= p.trend_decades:
            need = (np.log10(self.tol) - tr[1]) / tr[0]
            if c.end + need <= self.max_iterations:
                self.progress_it = c.end  # still falling fast enough: look again in a window
                return None
        recent = [s for s in self.summaries if s[0] > c.end - self.window]
        if not recent:
            return None
        lo, hi = min(s[2] for s in recent), max(s[3] for s in recent)
        resets = sum(s[5] for s in recent)
        quarter = max(1, len(recent) // 4)
        ke_first = max(s[4] for s in recent[:quarter])
        ke_last = max(s[4] for s in recent[-quarter:])
        slope = (
            "no fitted trend"
            if tr is None
            else f"trend {tr[0] * 1000:+.3g} decades per 1000 iterations"
        )
        head = (
            f"in the last {self.window} iterations the residual swung between {lo:.3e} and "
            f"{hi:.3e} and its best {self.progress:.3e} did not improve by {p.improvement:.0%} "
            f"({slope}: tol is not reached within the iteration cap)"
        )
        if not self.kinetic:
            if ke_last >= p.ke_decay * ke_first > 0.0:
                return Stop(
                    "oscillating",
                    f"oscillating: {head}; the kinetic energy did not decay (peaks "
                    f"{ke_first:.3e} then {ke_last:.3e} J): add damping (a larger viscous "
                    f"coefficient, or damping='kinetic')",
                )
            return Stop("stalled", f"stalled: {head}, although the viscous damping removes energy")
        if resets == 0:
            return Stop(
                "stalled",
                f"stalled: {head}; the kinetic energy rose without a peak throughout (a slow "
                f"drift along a soft mode, such as film nodes sliding in their surface)",
            )
        return Stop(
            "stalled",
            f"stalled: best residual {self.progress:.3e} not improved by {p.improvement:.0%} in "
            f"{self.window} iterations ({slope}), although kinetic damping removed energy "
            f"({resets} resets)",
        )
