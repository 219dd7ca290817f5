"""Plots of sweep data (matplotlib, PNG): convergence under refinement, work-precision diagrams and cost
growth.  Functions take the JSON-ready records of weingarten.sweeps and a path; failed runs are drawn as
marked points (a cross at the top of the axis), never dropped."""
from __future__ import annotations

from pathlib import Path

import numpy as np


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _finish(plt, fig, ax, path, xlabel, ylabel, title, legend_size=7) -> Path:
    """Labels, grid, legend and title; write the PNG (making its folder) and close the figure."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=legend_size)
    ax.set_title(title)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, bbox_inches="tight")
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
        ax.loglog(h, e, "o-", label=f"{st['scene']} ({st['observed']:.2f}, theory {st['theory'] or '-'})")
        bad = [p for p in st["points"] if not p["ok"]]
        for b in bad:
            ax.plot([b["h"]] if np.isfinite(b["h"]) else [], [e.max()], "rx")
    return _finish(plt, fig, ax, path, "mesh size h (scene units)", "error against the closed form",
                   "Convergence under refinement: observed order (theory)")


def work_precision(points: list[dict], scene: str, path, key: str = "iteration_error") -> Path:
    """Error (key) against wall time, one line per (solver, mesh), log-log; failed runs marked x."""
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
    for (solver, nodes), g in sorted(groups.items()):
        good = sorted([p for p in g if p["ok"] and p.get(key) is not None], key=lambda p: p["seconds"])
        if good:
            mk, ls = style[nodes]
            ax.loglog([p["seconds"] for p in good], [max(p[key], 1e-17) for p in good], marker=mk, linestyle=ls,
                      color=colour[solver], markersize=4, label=f"{solver}, {nodes} nodes")
        for p in g:
            if not p["ok"] and "seconds" in p:
                ax.plot([p["seconds"]], [top * 3], "rx")
    return _finish(plt, fig, ax, path, "wall time (s, min of repeats after a warm-up)",
                   key.replace("_", " ") + " (relative to the size)",
                   f"{scene}: {key.replace('_', ' ')} against run time (x: failed)")


def cost_growth(rows: list[dict], path) -> tuple[Path, dict]:
    """Time and memory against nodes (springs grid benchmark), with fitted exponents."""
    plt = _plt()
    rows = [r for r in rows if "failed" not in r]
    n = np.array([r["nodes"] for r in rows], float)
    fits = {}
    fig, ax = plt.subplots(figsize=(7, 5))
    for key, label in (("seconds", "DR (kinetic)"), ("nested_seconds", "DR nested"), ("direct_seconds", "direct")):
        t = np.array([r.get(key, np.nan) for r in rows], float)
        ok = np.isfinite(t) & (t > 0)
        if ok.sum() >= 2:
            fits[key] = float(np.polyfit(np.log(n[ok]), np.log(t[ok]), 1)[0])
            ax.loglog(n[ok], t[ok], "o-", label=f"{label} (exponent {fits[key]:.2f})")
    mem = np.array([r.get("relax_traced_peak_mb", np.nan) for r in rows], float)
    if np.isfinite(mem).sum() >= 2:
        fits["memory"] = float(np.polyfit(np.log(n), np.log(mem), 1)[0])
        ax.loglog(n, mem / 1e3, "s--", label=f"relax memory / 1000 MB (exponent {fits['memory']:.2f})")
    return _finish(plt, fig, ax, path, "nodes", "seconds", "Cost growth, springs-only n x n grids", 8), fits


def scene_cost(studies: list[dict], path) -> tuple[Path, dict]:
    """Relaxation time (and peak memory, when measured) against nodes along each refinement study, log-log,
    with the fitted exponents; scenes without a relaxation (built by quadrature) are left out."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 5))
    fits = {}
    for k, st in enumerate(studies):
        pts = [p for p in st["points"] if p["ok"] and p.get("relax_seconds") and p.get("nodes")]
        if len(pts) < 2:
            continue
        n = np.array([p["nodes"] for p in pts], float)
        t = np.array([p["relax_seconds"] for p in pts], float)
        f = {"time": float(np.polyfit(np.log(n), np.log(t), 1)[0])}
        colour = plt.cm.tab10(k % 10)
        ax.loglog(n, t, "o-", color=colour, label=f"{st['scene']} time (exponent {f['time']:.2f})")
        mem = np.array([p.get("peak_mb") or np.nan for p in pts], float)
        if np.isfinite(mem).all():
            f["memory"] = float(np.polyfit(np.log(n), np.log(mem), 1)[0])
            ax.loglog(n, mem / 1e3, "s--", color=colour, label=f"{st['scene']} memory / 1000 MB ({f['memory']:.2f})")
        fits[st["scene"]] = f
    return _finish(plt, fig, ax, path, "nodes", "seconds (memory / 1000 in MB)",
                   "Cost growth of the scenes along their refinement studies", 7), fits
