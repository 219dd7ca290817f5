"""Progress of an iteration in the quantity that decides its end: the residual.

The bar runs on a log scale from the residual where the run started to the tolerance
("residual 3.0e-07 -> 1e-10"), not to the iteration cap.  The rate (iterations per second) and the
time left are measured over a window of the last updates, so the first reading is not a
compile-time artefact and a run that slows down says so::

    bar = ResidualBar(r0, tol, desc="relax")
    bar.update(iteration, residual)        # after each chunk
    bar.close()

Examples
--------
>>> import io
>>> from weingarten.progress import ResidualBar
>>> bar = ResidualBar(1e-2, 1e-6, file=io.StringIO())
>>> bar.update(100, 1e-4)
>>> bar.bar.n  # permille filled: two of the four decades
500
>>> bar.close()
"""

from __future__ import annotations

import math
import time
from collections import deque


class ResidualBar:
    """A tqdm bar whose fill is log10(r0 / r) over log10(r0 / tol) (clipped to [0, 1]).

    The bar counts 1000 steps; its postfix is :meth:`text`.  A start residual that is not finite (a
    run that starts broken) is replaced by ten times the tolerance, and one at or below the
    tolerance by just above it, so the scale always spans a positive number of decades.

    Parameters
    ----------
    r0 : float
        The residual at the start of the run (the bar's empty end).
    tol : float
        The tolerance the run stops at (the bar's full end).
    desc : str, default "relax"
        The bar's label.
    window : int, default 8
        How many of the last updates the rate and the time left are measured over.
    file : file-like, optional
        Where tqdm writes the bar (default: its own, stderr).

    Attributes
    ----------
    r0, tol : float
        The scale's ends, as adjusted above.
    decades : float
        log10(r0 / tol) (at least 1e-9).
    window : collections.deque
        The last updates as (time in s, iteration, fraction).
    bar : tqdm.tqdm
        The bar itself.

    Examples
    --------
    >>> import io
    >>> from weingarten.progress import ResidualBar
    >>> bar = ResidualBar(1e-2, 1e-6, desc="newton", file=io.StringIO())
    >>> bar.decades
    4.0
    >>> bar.fraction(1e-3)
    0.25
    >>> bar.close()
    """

    def __init__(self, r0: float, tol: float, desc: str = "relax", window: int = 8, file=None):
        from tqdm import tqdm

        r0 = (
            float(r0) if math.isfinite(float(r0)) else float(tol) * 10.0
        )  # a run that starts broken: any scale
        self.r0 = max(r0, float(tol) * (1 + 1e-12), 1e-300)
        self.tol = float(tol)
        self.decades = max(math.log10(self.r0 / self.tol), 1e-9)
        self.window: deque = deque(maxlen=window)
        self.bar = tqdm(
            total=1000,
            desc=desc,
            leave=False,
            file=file,
            bar_format="{desc}: {percentage:3.0f}%|{bar}| {postfix}",
        )

    def fraction(self, r: float) -> float:
        """Return how far residual r is along the log scale from r0 to tol.

        Parameters
        ----------
        r : float
            A residual.

        Returns
        -------
        float
            0 at the start residual (or above it, or not finite: a diverging run; or negative), 1 at
            tol (or below it, or exactly 0), log10(r0 / r) / log10(r0 / tol) between.

        Examples
        --------
        >>> import io
        >>> from weingarten.progress import ResidualBar
        >>> bar = ResidualBar(1e-2, 1e-6, file=io.StringIO())
        >>> bar.fraction(1e-4), bar.fraction(1.0), bar.fraction(1e-9), bar.fraction(float("nan"))
        (0.5, 0.0, 1.0, 0.0)
        >>> bar.close()
        """
        if not math.isfinite(r):
            return 0.0
        if not r > 0:
            return 1.0 if r == 0 else 0.0
        return min(max(math.log10(self.r0 / r) / self.decades, 0.0), 1.0)

    def text(self, iteration: int, r: float) -> str:
        """Return the bar's postfix: residual, tolerance, iteration, rate and time left.

        For example ``'residual 3.0e-07 -> 1e-10, iteration 4,000, 12,000 it/s, about 4 s left'``;
        the rate and the time left are measured over the window of the last updates, and are left
        out until it holds two updates (the time left also where the fill does not grow, or is
        full).

        Parameters
        ----------
        iteration : int
            The iteration reached.
        r : float
            Its residual.

        Returns
        -------
        str
            The postfix text.

        Examples
        --------
        >>> import io
        >>> from weingarten.progress import ResidualBar
        >>> bar = ResidualBar(1e-2, 1e-6, file=io.StringIO())
        >>> bar.text(1200, 3e-4)
        'residual 3.0e-04 -> 1e-06, iteration 1,200'
        >>> bar.close()
        """
        s = f"residual {r:.1e} -> {self.tol:.0e}, iteration {iteration:,}"
        if len(self.window) >= 2:
            (t0, i0, f0), (t1, i1, f1) = self.window[0], self.window[-1]
            if t1 > t0:
                s += f", {(i1 - i0) / (t1 - t0):,.0f} it/s"
                speed = (f1 - f0) / (t1 - t0)
                if speed > 0 and f1 < 1:
                    s += f", about {(1 - f1) / speed:.0f} s left"
        return s

    def update(self, iteration: int, r: float):
        """Show the residual r reached at an iteration (the fill and the text).

        Parameters
        ----------
        iteration : int
            The iteration reached.
        r : float
            Its residual.

        Examples
        --------
        >>> import io
        >>> from weingarten.progress import ResidualBar
        >>> bar = ResidualBar(1e-2, 1e-6, file=io.StringIO())
        >>> bar.update(10, 1e-3)
        >>> bar.bar.n, len(bar.window)
        (250, 1)
        >>> bar.close()
        """
        f = self.fraction(r)
        self.window.append((time.perf_counter(), int(iteration), f))
        self.bar.n = int(round(1000 * f))
        self.bar.set_postfix_str(self.text(iteration, r), refresh=False)
        self.bar.refresh()

    def close(self):
        """Close the bar (tqdm's ``close``: the bar is not left on the terminal).

        Examples
        --------
        >>> import io
        >>> from weingarten.progress import ResidualBar
        >>> bar = ResidualBar(1.0, 1e-3, file=io.StringIO())
        >>> bar.close()
        """
        self.bar.close()


class Phases:
    """One line on stderr per phase of a long job ('report: figures (41 s)'), when ``on``.

    For the steps that have no count to show: post-processing and the report's own stages.  Calling
    the object with what is being done prints the prefix, that and the seconds since the object was
    made.

    Parameters
    ----------
    prefix : str
        The job's name, at the start of each line.
    on : bool, optional
        Whether to print; default: when stderr is a terminal.

    Examples
    --------
    >>> from weingarten.progress import Phases
    >>> phases = Phases("report", on=False)
    >>> phases("figures")  # prints nothing: off
    >>> phases.on
    False
    """

    def __init__(self, prefix: str, on: bool | None = None):
        import sys

        self.prefix, self.t0 = prefix, time.perf_counter()
        self.on = sys.stderr.isatty() if on is None else bool(on)

    def __call__(self, what: str):
        """Print ``'<prefix>: <what> (<seconds> s)'`` on stderr, when on.

        Parameters
        ----------
        what : str
            The phase.
        """
        if self.on:
            import sys

            print(
                f"{self.prefix}: {what} ({time.perf_counter() - self.t0:.0f} s)",
                file=sys.stderr,
                flush=True,
            )
