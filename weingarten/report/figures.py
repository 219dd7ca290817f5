"""Plots of sweep data (matplotlib, PNG): convergence under refinement, work-precision diagrams and
cost growth.  Functions take the JSON-ready records of weingarten.report.sweeps and a path; failed
runs are drawn as marked points (a cross at the top of the axis), never dropped."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def log_ticks(lo: float, hi: float) -> tuple[list[float], list[str]]:
    """Ticks and labels for a log axis from lo to hi that are distinct and few: the decades where
    the range holds two or more, else 1-2-5 of each decade, else 1..9, else (a range inside one such
    step) three evenly spaced values, each labelled with as many significant digits as it takes to
    tell them apart."""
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


def _finish(plt, fig, ax, path, xlabel, ylabel, title, legend_size=7) -> Path:
    """Labels, grid, legend, tidy log ticks and title; write the PNG (making its folder) and close
    the figure. ax may be a list of axes (the labels are then lists too)."""
    axes = ax if isinstance(ax, (list, tuple)) else [ax]
    xl = xlabel if isinstance(xlabel, (list, tuple)) else [xlabel] * len(axes)
    yl = ylabel if isinstance(ylabel, (list, tuple)) else [ylabel] * len(axes)
    for a, x, y in zip(axes, xl, yl):
        a.set_xlabel(x)
        a.set_ylabel(y)
        a.grid(True, which="both", alpha=0.3)
        handles = a.get_legend_handles_labels()[0]
        if len(handles) > 6:  # many lines: the legend beside the axes, not over the data
            a.legend(
                fontsize=legend_size, loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False
            )
        elif handles:
            a.legend(fontsize=legend_size)
        _tidy(a)
    fig.suptitle(title) if len(axes) > 1 else axes[0].set_title(title)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, bbox_inches="tight", pad_inches=0.05)
    plt.close(fig)
    return path


def convergence(studies: list[dict], path) -> Path:
    """Log error against log h for every refinement study, with its fitted order in the legend."""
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


def work_precision(points: list[dict], scene: str, path, key: str = "iteration_error") -> Path:
    """Error (key) against wall time, one line per (solver, mesh), log-log.  A line joins its points
    in the order of the tolerance (each point is the minimum over the repeats, the horizontal bar
    spans the repeats' minimum to maximum: timing noise shows as a bar, not as a zigzag); failed
    runs are marked x at the top and counted in the title."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 5))
    pts = [p for p in points if p["scene"] == scene]
    groups = {}
    for p in pts:
        groups.setdefault((p["solver"], p.get("nodes", 0)), []).append(p)
    top = max([p.get(key, 0) or 0 for p in pts if p["ok"]] + [1e-16])
    # one colour per solver, one marker and line style per mesh, so that no two lines look alike
    solvers = sorted({k[0] for k in groups})
    meshes = sorted({k[1] for k in groups})
    colour = {sv: plt.cm.tab10(i % 10) for i, sv in enumerate(solvers)}
    style = {nd: (m, ls) for nd, m, ls in zip(meshes, "os^Dv", ("-", "--", ":", "-.", "-"))}
    failed = 0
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
                label=f"{solver}, {nodes} nodes",
            )
            bounds = [
                (p["seconds"], p["error_bound"])
                for p in good
                if key == "iteration_error" and np.isfinite(p.get("error_bound", np.nan))
            ]
            if bounds:  # the certificate's bound beside the error it bounds: open markers, thin
                bt, bb = zip(*bounds)
                ax.plot(
                    bt,
                    [max(b, 1e-17) for b in bb],
                    marker=mk,
                    linestyle=":",
                    color=colour[solver],
                    markerfacecolor="none",
                    markersize=5,
                    linewidth=0.8,
                    label=f"{solver}, {nodes} nodes: error bound",
                )
        for p in g:
            if not p["ok"]:
                failed += 1
                if "seconds" in p:
                    ax.plot([p["seconds"]], [top * 3], "rx")
    ax.set_xscale("log")
    ax.set_yscale("log")
    what = (
        "discretisation error (against the continuum closed form)"
        if key == "discretisation_error"
        else "iteration error (against the exact discrete solution)"
    )
    return _finish(
        plt,
        fig,
        ax,
        path,
        "wall time (s): minimum of the repeats, bar to their maximum",
        what.split(" (")[0] + " / size of the net",
        f"{scene}: {what} against run time"
        + (f"; {failed} failed run{'s' if failed > 1 else ''} (x)" if failed else ""),
    )


def cost_growth(rows: list[dict], path) -> tuple[Path, dict]:
    """Time against nodes (springs grid benchmark) and, on a panel of its own, the relaxation's
    memory where it was measured, with fitted exponents."""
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
    """Relaxation time (and, on its own panel, peak memory where it was measured: the full report)
    against nodes along each refinement study, log-log, with the fitted exponents; scenes without a
    relaxation (built by quadrature) are left out."""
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
    """Liew's arch (benchmarks/bench_design.py): |error| of the optimum's rise and load path against
    the continuum closed forms, against the number of segments N, log-log, per lumping of the load,
    with fitted slopes."""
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
    """Optimiser histories (weingarten.design DesignResult.history): objective minus its final
    value (left) and the projected gradient norm (right) against the iteration, log scale."""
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
    """Area-weighted distribution of the angle between principal stress and principal curvature
    directions (degrees), before and after the optimisation
    (weingarten.gallery.design_cases.alignment_study)."""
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
    """Appendix D's form-finding two ways (weingarten.gallery.design_cases.lw_study,
    lw_sphere_study): errors against the grid spacing h, log-log, with fitted slopes: the cap's
    distance to its sphere (optimised and relaxed), the difference between the two (cap and skew
    patch) and the sphere's pressure error."""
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
