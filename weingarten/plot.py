"""Pictures of relaxed nets (matplotlib, PNG and SVG): the net's springs and triangles in an
axonometric view and in plan, coloured by a measured field, with polylines (principal-stress
trajectories, one colour per family), in the manner of the paper's figures."""
from __future__ import annotations

from pathlib import Path

import numpy as np


COLOURS = ("crimson", "royalblue", "darkorange")


def _draw(ax, X, springs, triangles, field, lines):
    """One panel: triangles (coloured by a per-triangle field), springs, node field, trajectory families."""
    from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection
    mappable = None
    if triangles is not None and len(triangles):
        tri = np.asarray(triangles)
        pc = Poly3DCollection(X[tri], linewidths=0.0, alpha=0.85)
        if field is not None and len(field) == len(tri):
            f = np.asarray(field, float)
            pc.set_array(np.where(np.isfinite(f), f, np.nanmean(f)))
            pc.set_cmap("viridis")
            mappable = pc
        else:
            pc.set_facecolor((0.85, 0.88, 0.92))
        ax.add_collection3d(pc)
    if springs is not None and len(springs):
        s = np.asarray(springs)
        ax.add_collection3d(Line3DCollection(X[s], linewidths=0.3, colors="k", alpha=0.35))
    if field is not None and len(field) == len(X) and (triangles is None or len(field) != len(triangles)):
        f = np.asarray(field, float)
        mappable = ax.scatter(X[:, 0], X[:, 1], X[:, 2], c=f, s=3, cmap="viridis")
    for fam, family in enumerate(lines):
        for L in family:
            L = np.asarray(L)
            if len(L) > 1:
                ax.plot(L[:, 0], L[:, 1], L[:, 2], color=COLOURS[fam % len(COLOURS)], linewidth=1.0)
    lo, hi = X.min(axis=0), X.max(axis=0)
    c, r = (lo + hi) / 2, (hi - lo).max() / 2 or 1.0
    ax.set_xlim(c[0] - r, c[0] + r)
    ax.set_ylim(c[1] - r, c[1] + r)
    ax.set_zlim(c[2] - r, c[2] + r)
    ax.set_box_aspect((1, 1, 1))
    ax.set_axis_off()
    return mappable


def picture(path, nodes, springs=None, triangles=None, field=None, field_name="", lines=(), title="",
            elev=25.0, azim=-60.0, line_labels=()):
    """Draw the net in an axonometric view and in plan and write path (.png or .svg; both when the suffix is
    omitted). ``lines``: families of polylines (one colour each, labelled by ``line_labels``).  Returns the
    paths."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    X = np.asarray(nodes, float)
    lines = list(lines)
    fig = plt.figure(figsize=(10.5, 5.0))
    ax1 = fig.add_subplot(121, projection="3d")
    m = _draw(ax1, X, springs, triangles, field, lines)
    ax1.view_init(elev=elev, azim=azim)
    ax2 = fig.add_subplot(122, projection="3d")
    _draw(ax2, X, springs, triangles, field, lines)
    ax2.view_init(elev=90.0, azim=-90.0)
    ax2.set_title("plan", fontsize=8)
    if m is not None:
        fig.colorbar(m, ax=[ax1, ax2], shrink=0.6, label=field_name)
    handles = [Line2D([], [], color=COLOURS[k % len(COLOURS)], label=lab) for k, lab in enumerate(line_labels)
               if k < len(lines) and any(len(L) > 1 for L in lines[k])]
    if handles:
        ax1.legend(handles=handles, loc="lower left", fontsize=7, frameon=False)
    if title:
        fig.suptitle(title, fontsize=10)
    path = Path(path)
    paths = [path] if path.suffix in (".png", ".svg") else [path.with_suffix(".png"), path.with_suffix(".svg")]
    for p in paths:
        p.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(p, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return paths
