"""Progress of an iteration in the quantity that decides its end: the residual, on a log scale from where it
started to the tolerance ("residual 3.0e-07 -> 1e-10"), not the iteration cap.  The rate (iterations per second)
and the time left are measured over a window of the last updates, so the first reading is not a compile-time
artefact and a run that slows down says so.

    bar = ResidualBar(r0, tol, desc="relax")
    bar.update(iteration, residual)        # after each chunk
    bar.close()
"""

from __future__ import annotations

import math
import time
from collections import deque


class ResidualBar:
    """A tqdm bar whose fill is log10(r0 / r) over log10(r0 / tol) (clipped to [0, 1])."""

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
        """0 at the start residual (or above it, or not finite: a diverging run), 1 at tol (or below, or 0)."""
        if not math.isfinite(r):
            return 0.0
        if not r > 0:
            return 1.0 if r == 0 else 0.0
        return min(max(math.log10(self.r0 / r) / self.decades, 0.0), 1.0)

    def text(self, iteration: int, r: float) -> str:
        """'residual 3.0e-07 -> 1e-10, 12,000 it/s, about 4 s left' (rate and time left over the window)."""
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
        f = self.fraction(r)
        self.window.append((time.perf_counter(), int(iteration), f))
        self.bar.n = int(round(1000 * f))
        self.bar.set_postfix_str(self.text(iteration, r), refresh=False)
        self.bar.refresh()

    def close(self):
        self.bar.close()


class Phases:
    """One line on stderr per phase of a long job ('report: figures (41 s)'), when ``on`` (default: stderr is a
    terminal): for the steps that have no count to show, post-processing and the report's own stages."""

    def __init__(self, prefix: str, on: bool | None = None):
        import sys

        self.prefix, self.t0 = prefix, time.perf_counter()
        self.on = sys.stderr.isatty() if on is None else bool(on)

    def __call__(self, what: str):
        if self.on:
            import sys

            print(
                f"{self.prefix}: {what} ({time.perf_counter() - self.t0:.0f} s)",
                file=sys.stderr,
                flush=True,
            )
