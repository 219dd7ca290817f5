"""Plots of sweep data (matplotlib, PNG): convergence, work-precision diagrams and cost growth.

Functions take the JSON-ready records of weingarten.report.sweeps and a path; failed runs are drawn
as marked points (a cross at the top of the axis), never dropped.  Each writes its PNG (making its
folder) and returns the path.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def log_ticks(lo: float, hi: float) -> tuple[list[float], list[str]]:
    """Return ticks and labels for a log axis from lo to hi that are distinct and few.

    The decades where the range holds two or more (at most 8: every k-th decade over a wide range),
    else 1-2-5 of each decade, else 1..9, else (a range inside one such step) three evenly spaced
    values (geometrically), each labelled with as many significant digits as it takes to tell them
    apart.

    Parameters
    ----------
    lo, hi : float
        The axis' limits, 0 < lo < hi.

    Returns
    -------
    ticks : list of float
        The ticks.
    labels : list of str
        Their labels ('2e-3', '0.5', '20'); both lists empty for limits that are not finite,
        positive and increasing.

    Examples
    --------
    >>> from weingarten.report.figures import log_ticks
    >>> log_ticks(1e-6, 1e-2)
    ([1e-06, 1e-05, 0.0001, 0.001, 0.01], ['1e-6', '1e-5', '1e-4', '1e-3', '0.01'])
    >>> log_ticks(0.15, 0.9)
    ([0.2, 0.5], ['0.2', '0.5'])
    >>> log_ticks(2.1, 2.9)[1]
    ['2.3', '2.5', '2.7']
    >>> log_ticks(-1.0, 2.0)
    ([], [])
    """
    lo, hi = float(lo), float(hi)
    if not (np.isfinite(lo) and np.isfinite(hi) and 0 < lo < hi):
        return [], []
    e0, e1 = int(np.floor(np.log10(lo))), int(np.ceil(np.log10(hi)))
    for subs in ((1.0,), (1.0, 2.0, 5.0), tuple(float(k) for k in range(1, 10))):
        t = [m * 10.0**e for e in range(e0, e1 + 1) for m in subs]
        t = [v for v in t if lo * (1 - 1e-12) <= v <= hi * (1 + 1e-12)]
        if len(t) >= 2:
            t = t[:: -(-len(t) // 8)]  # at most 8: every k-th decade over a wide range
            break
    else:
        t = list(np.geomspace(lo, hi, 5)[1:-1])
    for digits in range(1, 8):
        labels = [_sci(v, digits) for v in t]
        if len(set(labels)) == len(labels):
            return t, labels
    return t, labels


def _sci(v: float, digits: int) -> str:
    """'2e-3', '7.4e-4', '0.5', '20': compact, with ``digits`` significant digits."""
    text = f"{v:.{digits - 1}e}"
    mant, exp = text.split("e")
    mant = mant.rstrip("0").rstrip(".") if "." in mant else mant
    e = int(exp)
    if -2 <= e <= 2:
        return f"{float(f'{v:.{digits}g}'):g}"
    return f"{mant}e{e}"


def _log_ticks(axis, lo, hi):
    """Set log_ticks' ticks on a matplotlib axis, minor labels off."""
    from matplotlib.ticker import FixedFormatter, FixedLocator, NullFormatter

    t, labels = log_ticks(lo, hi)
    if not t:
        return
    axis.set_major_locator(FixedLocator(t))
    axis.set_major_formatter(FixedFormatter(labels))
    axis.set_minor_formatter(NullFormatter())


def _tidy(ax):
    """Log axes of ax with readable ticks (their data limits decide which kind)."""
    if ax.get_xscale() == "log":
        _log_ticks(ax.xaxis, *ax.get_xlim())
    if ax.get_yscale() == "log":
        _log_ticks(ax.yaxis, *ax.get_ylim())


def _finish(plt, fig, ax, path, xlabel, ylabel, title, legend_size=9) -> Path:
    """Set labels, grid, legend, tidy log ticks and title; write the PNG and close the figure.

    The PNG's folder is made.  ax may be a list of axes (the labels are then lists too).
    """
    axes = ax if isinstance(ax, (list, tuple)) else [ax]
    xl = xlabel if isinstance(xlabel, (list, tuple)) else [xlabel] * len(axes)
    yl = ylabel if isinstance(ylabel, (list, tuple)) else [ylabel] * len(axes)
    for a, x, y in zip(axes, xl, yl):
        a.set_xlabel(x)
        a.set_ylabel(y)
        a.grid(True, which="both", alpha=0.3)
        # proxy entries a plot set up itself (a legend already made), else the labelled lines
        own = a.get_legend()
        handles = list(own.legend_handles) if own is not None else a.get_legend_handles_labels()[0]
        if len(handles) > 4:  # many lines: the legend beside the axes, not over the data
            a.legend(
                handles=handles,
                fontsize=legend_size,
                loc="center left",
                bbox_to_anchor=(1.01, 0.5),
                frameon=False,
            )
        elif handles:
            a.legend(handles=handles, fontsize=legend_size)
        _tidy(a)
    fig.suptitle(title) if len(axes) > 1 else axes[0].set_title(title)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, bbox_inches="tight", pad_inches=0.05)
    plt.close(fig)
    return path


def convergence(studies: list[dict], path) -> Path:
    """Plot log error against log h for every refinement study, its fitted order in the legend.

    Only the ok points with a finite positive error are drawn (a study with fewer than two is left
    out); failed points are marked x.

    Parameters
    ----------
    studies : list of dict
        The studies: ``scene``, ``observed`` (the fitted order), ``theory`` (or None) and
        ``points``, each with ``ok``, ``h`` and ``error``.
    path : str or pathlib.Path
        The PNG to write.

    Returns
    -------
    pathlib.Path
        The PNG.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from weingarten.report.figures import convergence
    >>> pts = [{"ok": True, "h": 0.1, "error": 0.01}, {"ok": True, "h": 0.05, "error": 0.0025}]
    >>> study = {"scene": "demo", "observed": 2.0, "theory": 2.0, "points": pts}
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     png = convergence([study], Path(tmp) / "convergence.png")
    ...     png.name, png.stat().st_size > 0
    ('convergence.png', True)
    """
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 5))
    for st in studies:
        pts = [p for p in st["points"] if p["ok"] and np.isfinite(p["error"]) and p["error"] > 0]
        if len(pts) < 2:
            continue
        h = np.array([p["h"] for p in pts])
        e = np.array([p["error"] for p in pts])
        ax.loglog(
            h, e, "o-", label=f"{st['scene']} ({st['observed']:.2f}, theory {st['theory'] or '-'})"
        )
        bad = [p for p in st["points"] if not p["ok"]]
        for b in bad:
            ax.plot([b["h"]] if np.isfinite(b["h"]) else [], [e.max()], "rx")
    return _finish(
        plt,
        fig,
        ax,
        path,
        "mesh size h (each scene's: a spacing in m, or 1/rings, 2^-subdivisions)",
        "error against the closed form (the measure of section 4's table)",
        "Convergence under refinement: observed order (theory)",
    )


#: one colour per solver across the whole report (matplotlib's tab10, by name)
SOLVER_COLOURS = {
    "dr-kinetic": "tab:red",
    "dr-viscous": "tab:orange",
    "newton": "tab:blue",
    "direct": "tab:green",
    "multilevel": "tab:purple",
    "newton-krylov": "tab:cyan",
    "compas-dr": "tab:brown",
    "compas-fd": "tab:pink",
    "jax_fdm": "tab:olive",
}


def solver_colour(solver: str) -> str:
    """Return the colour of a solver in every figure of the report.

    Parameters
    ----------
    solver : str
        The solver's name (as the records name it).

    Returns
    -------
    str
        A matplotlib colour: :data:`SOLVER_COLOURS`'s, grey for a solver it does not name.

    Examples
    --------
    >>> from weingarten.report.figures import solver_colour
    >>> solver_colour("newton"), solver_colour("something else")
    ('tab:blue', 'tab:gray')
    """
    return SOLVER_COLOURS.get(solver, "tab:gray")


def work_precision(points: list[dict], scene: str, path, key: str = "iteration_error") -> Path:
    """Plot the error (key) against wall time, one line per (solver, mesh), log-log.

    A line joins its points in the order of the tolerance (each point is the minimum over the
    repeats, the horizontal bar spans the repeats' minimum to maximum: timing noise shows as a bar,
    not as a zigzag); failed runs are marked x at the top and counted in the title.  The iteration
    error is drawn in the certificate's norm (``bounded_error``, the 2-norm) where every run has it,
    and the certificate's bound beside it (open markers, dotted; its label says whether it is
    proved and its median ratio to the error); else in the max norm, without the bound.  One colour
    per solver, one marker and line style per mesh.

    Parameters
    ----------
    points : list of dict
        Records of :func:`weingarten.report.sweeps.work_precision_point`: ``scene``, ``solver``,
        ``nodes``, ``ok``, ``tol``, ``seconds``, ``repeat_seconds``, the key and ``error_bound``.
    scene : str
        The scene whose points are drawn.
    path : str or pathlib.Path
        The PNG to write.
    key : {'iteration_error', 'discretisation_error'}, default 'iteration_error'
        The error drawn.

    Returns
    -------
    pathlib.Path
        The PNG.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from weingarten.report.figures import work_precision
    >>> pts = [{"scene": "demo", "solver": "newton", "nodes": 24, "ok": True, "tol": tol,
    ...         "seconds": s, "repeat_seconds": [s, 1.2 * s], "iteration_error": e,
    ...         "error_bound": 2 * e} for tol, s, e in ((1e-4, 0.01, 1e-5), (1e-8, 0.02, 1e-9))]
    >>> pts.append({"scene": "demo", "solver": "newton", "nodes": 24, "ok": False, "tol": 1e-12,
    ...             "seconds": 0.05})
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     work_precision(pts, "demo", Path(tmp) / "wp.png").name
    'wp.png'
    """
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 5))
    pts = [p for p in points if p["scene"] == scene]
    if key == "iteration_error" and all("bounded_error" in p for p in pts if p["ok"]):
        # the error in the certificate's norm, so that error and bound compare like with like
        key = "bounded_error"
    groups = {}
    for p in pts:
        groups.setdefault((p["solver"], p.get("nodes", 0)), []).append(p)
    top = max([p.get(key, 0) or 0 for p in pts if p["ok"]] + [1e-16])
    # one colour per solver, one marker and line style per mesh, so that no two lines look alike
    solvers = sorted({k[0] for k in groups})
    meshes = sorted({k[1] for k in groups})
    colour = {sv: solver_colour(sv) for sv in solvers}
    style = {nd: (m, ls) for nd, m, ls in zip(meshes, "os^Dv", ("-", "--", ":", "-.", "-"))}
    failed = 0
    ratios, provedness = [], []
    for (solver, nodes), g in sorted(groups.items()):
        good = sorted(
            [p for p in g if p["ok"] and p.get(key) is not None],
            key=lambda p: -(p.get("tol") or 0.0),
        )
        if good:
            mk, ls = style[nodes]
            t = np.array([p["seconds"] for p in good])
            hi = np.array([max(p.get("repeat_seconds") or [p["seconds"]]) for p in good])
            ax.errorbar(
                t,
                [max(p[key], 1e-17) for p in good],
                xerr=[np.zeros_like(t), hi - t],
                marker=mk,
                linestyle=ls,
                color=colour[solver],
                markersize=4,
                capsize=2,
                elinewidth=0.8,
            )
            bounds = [
                (p["seconds"], p["error_bound"], p[key], p.get("bound_proved"))
                for p in good
                if key == "bounded_error" and np.isfinite(p.get("error_bound", np.nan))
            ]
            if bounds:  # the certificate's bound beside the error it bounds: open markers, thin
                bt, bb, be, proved = zip(*bounds)
                ratios += [b / e for b, e in zip(bb, be) if e > 0]
                provedness += list(proved)
                ax.plot(
                    bt,
                    [max(b, 1e-17) for b in bb],
                    marker=mk,
                    linestyle=":",
                    color=colour[solver],
                    markerfacecolor="none",
                    markersize=5,
                    linewidth=0.8,
                )
        for p in g:
            if not p["ok"]:
                failed += 1
                if "seconds" in p:
                    ax.plot([p["seconds"]], [top * 3], "rx")
    # two short legends' worth of entries, not one per (solver, mesh): colour = solver,
    # marker and line = mesh, open and dotted = the certificate's bound
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color=colour[sv], lw=2, label=sv) for sv in solvers]
    handles += [
        Line2D([], [], color="k", marker=style[nd][0], linestyle=style[nd][1], label=f"{nd} nodes")
        for nd in meshes
    ]
    if ratios:
        how = (
            "proved"
            if all(provedness)
            else (
                "estimated" if not any(provedness) else "proved on some runs, estimated on others"
            )
        )
        handles.append(
            Line2D(
                [],
                [],
                color="k",
                marker="o",
                markerfacecolor="none",
                linestyle=":",
                label=f"certificate's bound ({how}): median {np.median(ratios):.3g}x the error",
            )
        )
    floors = [
        p["reference_bound"] / p["size"]
        for p in pts
        if p.get("ok") and p.get("reference_bound") and p.get("size")
    ]
    if floors and key != "discretisation_error":
        # the reference is known only within its proved ball: errors below are not resolved
        ax.axhline(max(floors), color="0.45", linestyle="--", linewidth=0.9)
        handles.append(
            Line2D(
                [],
                [],
                color="0.45",
                linestyle="--",
                label="the reference's proved distance from the exact equilibrium",
            )
        )
    ax.legend(handles=handles)
    ax.set_xscale("log")
    ax.set_yscale("log")
    short, detail = {
        "discretisation_error": (
            "discretisation error",
            "max norm, against the continuum closed form",
        ),
        "iteration_error": ("iteration error", "max norm, against the exact discrete solution"),
        "bounded_error": (
            "iteration error",
            "2-norm over the free coordinates, the certificate's norm; against the exact discrete "
            "solution",
        ),
    }[key]
    refs = {p["reference"].split(",")[0] for p in pts if p.get("ok") and p.get("reference")}
    if key != "discretisation_error" and len(refs) == 1:  # the reference each scene names
        detail = detail.replace("the exact discrete solution", refs.pop())
    return _finish(
        plt,
        fig,
        ax,
        path,
        "wall time (s): minimum of the repeats, bar to their maximum",
        f"{short} / size of the net",
        f"{scene}: {short} against run time"
        + (f"; {failed} failed run{'s' if failed > 1 else ''} (x)" if failed else "")
        + f"\n({detail})",
    )


def cost_growth(rows: list[dict], path) -> tuple[Path, dict]:
    """Plot time against nodes (springs grid benchmark) and the relaxation's memory, log-log.

    The memory on a panel of its own where it was measured (two rows or more), each series with its
    fitted exponent; failed rows are left out.

    Parameters
    ----------
    rows : list of dict
        The benchmark's rows: ``nodes``, ``seconds``, ``nested_seconds``, ``direct_seconds`` (s)
        and ``relax_traced_peak_mb``.
    path : str or pathlib.Path
        The PNG to write.

    Returns
    -------
    png : pathlib.Path
        The PNG.
    fits : dict
        The fitted exponents: ``seconds``, ``nested_seconds``, ``direct_seconds``, ``memory``
        (those with two points or more).

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from weingarten.report.figures import cost_growth
    >>> rows = [{"nodes": n, "seconds": 1e-4 * n, "nested_seconds": 2e-4 * n,
    ...          "direct_seconds": 1e-6 * n**1.5, "relax_traced_peak_mb": 1e-3 * n}
    ...         for n in (100, 400, 1600)]
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     png, fits = cost_growth(rows, Path(tmp) / "cost.png")
    >>> {k: round(v, 6) for k, v in fits.items()}
    {'seconds': 1.0, 'nested_seconds': 1.0, 'direct_seconds': 1.5, 'memory': 1.0}
    """
    plt = _plt()
    rows = [r for r in rows if "failed" not in r]
    n = np.array([r["nodes"] for r in rows], float)
    mem = np.array([r.get("relax_traced_peak_mb", np.nan) or np.nan for r in rows], float)
    has_mem = np.isfinite(mem).sum() >= 2
    fits = {}
    fig, axes = plt.subplots(
        1, 2 if has_mem else 1, figsize=(12 if has_mem else 7, 5), squeeze=False
    )
    ax = axes[0, 0]
    for key, label in (
        ("seconds", "DR (kinetic)"),
        ("nested_seconds", "DR nested"),
        ("direct_seconds", "direct"),
    ):
        t = np.array([r.get(key, np.nan) for r in rows], float)
        ok = np.isfinite(t) & (t > 0)
        if ok.sum() >= 2:
            fits[key] = float(np.polyfit(np.log(n[ok]), np.log(t[ok]), 1)[0])
            ax.loglog(n[ok], t[ok], "o-", label=f"{label} (exponent {fits[key]:.2f})")
    if not has_mem:
        return _finish(
            plt, fig, ax, path, "nodes", "wall time (s)", "Cost growth, springs-only n x n grids", 8
        ), fits
    ok = np.isfinite(mem)
    fits["memory"] = float(np.polyfit(np.log(n[ok]), np.log(mem[ok]), 1)[0])
    axes[0, 1].loglog(
        n[ok],
        mem[ok],
        "s--",
        color="C3",
        label=f"relax, traced peak (exponent {fits['memory']:.2f})",
    )
    return _finish(
        plt,
        fig,
        [ax, axes[0, 1]],
        path,
        ["nodes", "nodes"],
        ["wall time (s)", "memory (MB)"],
        "Cost growth, springs-only n x n grids: time (left), memory (right)",
        8,
    ), fits


def scene_cost(studies: list[dict], path) -> tuple[Path, dict]:
    """Plot relaxation time against nodes along each refinement study, log-log, with exponents.

    The peak memory goes on its own panel where it was measured (the full report); scenes without a
    relaxation (built by quadrature) are left out, as are studies with fewer than two relaxed
    points.

    Parameters
    ----------
    studies : list of dict
        The refinement studies: ``scene`` and ``points``, each with ``ok``, ``nodes``,
        ``relax_seconds`` and ``peak_mb`` (or None).
    path : str or pathlib.Path
        The PNG to write.

    Returns
    -------
    png : pathlib.Path
        The PNG.
    fits : dict
        {scene: {"time": exponent, "memory": exponent (when measured)}}.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from weingarten.report.figures import scene_cost
    >>> pts = [{"ok": True, "nodes": n, "relax_seconds": 1e-3 * n**1.5, "peak_mb": None}
    ...        for n in (100, 400, 1600)]
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     png, fits = scene_cost([{"scene": "demo", "points": pts}], Path(tmp) / "cost.png")
    >>> round(fits["demo"]["time"], 6)
    1.5
    """
    plt = _plt()
    series = []
    for k, st in enumerate(studies):
        pts = [p for p in st["points"] if p["ok"] and p.get("relax_seconds") and p.get("nodes")]
        if len(pts) >= 2:
            series.append((k, st, pts))
    has_mem = any(all(p.get("peak_mb") for p in pts) for _, _, pts in series)
    fig, axes = plt.subplots(
        1, 2 if has_mem else 1, figsize=(13 if has_mem else 7, 5), squeeze=False
    )
    fits = {}
    for k, st, pts in series:
        n = np.array([p["nodes"] for p in pts], float)
        t = np.array([p["relax_seconds"] for p in pts], float)
        f = {"time": float(np.polyfit(np.log(n), np.log(t), 1)[0])}
        colour = plt.cm.tab10(k % 10)
        axes[0, 0].loglog(n, t, "o-", color=colour, label=f"{st['scene']} ({f['time']:.2f})")
        mem = np.array([p.get("peak_mb") or np.nan for p in pts], float)
        if has_mem and np.isfinite(mem).all():
            f["memory"] = float(np.polyfit(np.log(n), np.log(mem), 1)[0])
            axes[0, 1].loglog(
                n, mem, "s--", color=colour, label=f"{st['scene']} ({f['memory']:.2f})"
            )
        fits[st["scene"]] = f
    if not has_mem:
        return _finish(
            plt,
            fig,
            axes[0, 0],
            path,
            "nodes",
            "relax wall time (s)",
            "Cost of the scenes along their refinement studies (fitted exponent)",
            7,
        ), fits
    return _finish(
        plt,
        fig,
        [axes[0, 0], axes[0, 1]],
        path,
        ["nodes", "nodes"],
        ["relax wall time (s)", "peak memory of the relaxation (MB)"],
        "Cost of the scenes along their refinement studies: "
        "time (left), memory (right), fitted exponents",
        7,
    ), fits


def arch_convergence(rows: list[dict], path) -> tuple[Path, dict]:
    """Plot Liew's arch's errors against the number of segments N, log-log, with fitted slopes.

    The |error| of the optimum's rise and load path against the continuum closed forms
    (benchmarks/bench_design.py), per lumping of the load ('consistent' and 'jax_fdm').

    Parameters
    ----------
    rows : list of dict
        The optimisations: ``lumping``, ``nv`` (the vertices, N + 1), ``rise_error`` and
        ``load_path_error``.
    path : str or pathlib.Path
        The PNG to write.

    Returns
    -------
    png : pathlib.Path
        The PNG.
    fits : dict
        {"lumping rise" or "lumping load path": slope} of each lumping with two rows or more.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from weingarten.report.figures import arch_convergence
    >>> rows = [{"lumping": "consistent", "nv": nv, "rise_error": 1.0 / (nv - 1) ** 2,
    ...          "load_path_error": 2.0 / (nv - 1) ** 2} for nv in (5, 11, 21)]
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     png, fits = arch_convergence(rows, Path(tmp) / "arch.png")
    >>> {k: round(v, 6) for k, v in fits.items()}
    {'consistent rise': -2.0, 'consistent load path': -2.0}
    """
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 5))
    fits = {}
    for lumping, marker in (("consistent", "o"), ("jax_fdm", "s")):
        pts = [r for r in rows if r["lumping"] == lumping]
        if len(pts) < 2:
            continue
        N = np.array([r["nv"] - 1 for r in pts], float)
        for key, ls, what in (("rise_error", "-", "rise"), ("load_path_error", "--", "load path")):
            e = np.abs(np.array([r[key] for r in pts], float))
            ok = e > 0
            slope = float(np.polyfit(np.log(N[ok]), np.log(e[ok]), 1)[0])
            fits[f"{lumping} {what}"] = slope
            ax.loglog(
                N[ok],
                e[ok],
                marker + ls,
                label=f"{what}, load "
                + (
                    "rho d/(nv-1) inside"
                    if lumping == "consistent"
                    else "rho d/nv everywhere (jax_fdm)"
                )
                + f" ({slope:.2f})",
            )
    return _finish(
        plt,
        fig,
        ax,
        path,
        "segments N",
        "relative error against the continuum (sqrt(3) d/4, rho d^2/sqrt(3))",
        "Liew's arch: the optimum's error against the continuum (fitted slope)",
    ), fits


def design_history(histories: dict, path) -> Path:
    """Plot optimiser histories against the iteration, log scale.

    The objective minus its smallest value (left) and the projected gradient norm (right) of each
    history (weingarten.design DesignResult.history); zeros are not drawn.

    Parameters
    ----------
    histories : dict
        {name: {"objective": sequence, "gradient_norm": sequence}}.
    path : str or pathlib.Path
        The PNG to write.

    Returns
    -------
    pathlib.Path
        The PNG.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from weingarten.report.figures import design_history
    >>> h = {"demo": {"objective": [3.0, 2.0, 1.5, 1.0], "gradient_norm": [1.0, 0.1, 0.01, 1e-3]}}
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     design_history(h, Path(tmp) / "history.png").name
    'history.png'
    """
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    for name, h in histories.items():
        f = np.asarray(h["objective"], float)
        g = np.asarray(h["gradient_norm"], float)
        it = np.arange(len(f))
        gap = f - f.min()
        ok = gap > 0
        if ok.any():
            axes[0].semilogy(it[ok], gap[ok], "o-", ms=3, label=name)
        okg = g > 0
        if okg.any():
            axes[1].semilogy(it[okg], g[okg], "o-", ms=3, label=name)
    return _finish(
        plt,
        fig,
        list(axes),
        path,
        ["iteration", "iteration"],
        ["objective - final objective", "projected gradient norm"],
        "Inverse design: the optimisers' histories",
        7,
    )


def angle_histogram(before: dict, after: dict, path) -> Path:
    """Plot the area-weighted distribution of the angle between stress and curvature directions.

    The angle between principal stress and principal curvature directions (degrees, 0 to 45 in
    2.5-degree bins), before and after the optimisation
    (weingarten.gallery.design_cases.alignment_study); undefined (NaN) angles are left out.

    Parameters
    ----------
    before, after : dict
        ``phi`` (rad) and ``area`` (m^2) per triangle, ``mean_deg`` and ``p90_deg`` (the legend's
        area-weighted mean and 90th percentile, degrees).
    path : str or pathlib.Path
        The PNG to write.

    Returns
    -------
    pathlib.Path
        The PNG.

    Examples
    --------
    >>> import tempfile
    >>> import numpy as np
    >>> from pathlib import Path
    >>> from weingarten.report.figures import angle_histogram
    >>> b = {"phi": np.radians([10.0, 20.0, 30.0]), "area": [1.0, 1.0, 2.0], "mean_deg": 22.5,
    ...      "p90_deg": 30.0}
    >>> a = {"phi": np.radians([1.0, 2.0, 5.0]), "area": [1.0, 1.0, 2.0], "mean_deg": 3.25,
    ...      "p90_deg": 5.0}
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     angle_histogram(b, a, Path(tmp) / "angles.png").name
    'angles.png'
    """
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    bins = np.linspace(0, 45, 19)
    for d, label, style in (
        (before, "before", dict(color="C1", alpha=0.55)),
        (after, "after", dict(color="C0", alpha=0.55)),
    ):
        phi = np.degrees(np.asarray(d["phi"], float))
        ok = np.isfinite(phi)
        ax.hist(
            phi[ok],
            bins=bins,
            weights=np.asarray(d["area"])[ok] / np.sum(np.asarray(d["area"])[ok]),
            label=f"{label}: area-weighted mean {d['mean_deg']:.1f}, 90 % below {d['p90_deg']:.1f}",
            **style,
        )
    return _finish(
        plt,
        fig,
        ax,
        path,
        "angle between principal stress and curvature directions (degrees)",
        "share of the surface's area",
        "Hanging shell: stress directions against curvature directions",
    )


def lw_convergence(patch: list[dict], sphere: list[dict], path) -> tuple[Path, dict]:
    """Plot Appendix D's form-finding two ways: errors against the grid spacing h, log-log.

    From weingarten.gallery.design_cases.linear_weingarten_study and
    linear_weingarten_sphere_study, with fitted slopes: the cap's distance to its sphere
    (optimised and relaxed), the difference between the two (cap and skew patch) and the sphere's
    pressure error (optimised and relaxed).  A series with fewer than two
    positive errors is left out.

    Parameters
    ----------
    patch : list of dict
        The patches: ``boundary`` ('cap' or 'skew'), ``h``, ``lw_error``, ``relax_error`` (the
        cap's, m) and ``difference`` (m).
    sphere : list of dict
        The spheres: ``h``, ``lw_error`` and, where relaxed, ``relax_error`` (relative pressure
        errors).
    path : str or pathlib.Path
        The PNG to write.

    Returns
    -------
    png : pathlib.Path
        The PNG.
    fits : dict
        {series label: slope}.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from weingarten.report.figures import lw_convergence
    >>> patch = [{"boundary": "cap", "h": h, "lw_error": h**2, "relax_error": 2 * h**2,
    ...           "difference": h**2} for h in (0.25, 0.125)]
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     png, fits = lw_convergence(patch, [], Path(tmp) / "lw.png")
    >>> [round(v, 6) for v in fits.values()]
    [2.0, 2.0, 2.0]
    >>> list(fits)[0]
    'cap, optimised: distance to the sphere (m)'
    """
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 5))
    fits = {}

    def line(h, e, style, name):
        h, e = np.asarray(h, float), np.abs(np.asarray(e, float))
        ok = e > 0
        if ok.sum() < 2:
            return
        slope = float(np.polyfit(np.log(h[ok]), np.log(e[ok]), 1)[0])
        fits[name] = slope
        ax.loglog(h[ok], e[ok], style, label=f"{name} ({slope:.2f})")

    cap = [r for r in patch if r["boundary"] == "cap"]
    skew = [r for r in patch if r["boundary"] == "skew"]
    if cap:
        line(
            [r["h"] for r in cap],
            [r["lw_error"] for r in cap],
            "o-",
            "cap, optimised: distance to the sphere (m)",
        )
        line(
            [r["h"] for r in cap],
            [r["relax_error"] for r in cap],
            "s-",
            "cap, relaxed: distance to the sphere (m)",
        )
        line(
            [r["h"] for r in cap],
            [r["difference"] for r in cap],
            "^--",
            "cap: optimised - relaxed (m)",
        )
    if skew:
        line(
            [r["h"] for r in skew],
            [r["difference"] for r in skew],
            "v--",
            "skew patch: optimised - relaxed (m)",
        )
    if sphere:
        line(
            [r["h"] for r in sphere],
            [r["lw_error"] for r in sphere],
            "D-",
            "sphere, optimised: pressure (relative)",
        )
        rel = [r for r in sphere if "relax_error" in r]
        line(
            [r["h"] for r in rel],
            [r["relax_error"] for r in rel],
            "x-",
            "sphere, relaxed: pressure (relative)",
        )
    return _finish(
        plt,
        fig,
        ax,
        path,
        "grid spacing h (rim radius / rings; 2^-subdivisions)",
        "error",
        "2TH + 2SK + p = 0: by minimising its residual and by fold relaxation (fitted slope)",
    ), fits
