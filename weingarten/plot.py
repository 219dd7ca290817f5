"""Pictures of relaxed nets (matplotlib, PNG and SVG): the net's springs and triangles in an
axonometric view, coloured by a measured field, with optional polylines (principal-stress
trajectories), in the manner of the paper's figures."""
from __future__ import annotations

from pathlib import Path

import numpy as np


def picture(path, nodes, springs=None, triangles=None, field=None, field_name="", lines=(), title="",
            elev=25.0, azim=-60.0):
    """Draw the net and write path (.png or .svg; both when the suffix is omitted). Returns the paths."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

    X = np.asarray(nodes, float)
    fig = plt.figure(figsize=(6.4, 5.2))
    ax = fig.add_subplot(111, projection="3d")
    if triangles is not None and len(triangles):
        tri = np.asarray(triangles)
        pc = Poly3DCollection(X[tri], linewidths=0.0, alpha=0.85)
        if field is not None and len(field) == len(tri):
            f = np.asarray(field, float)
            pc.set_array(np.where(np.isfinite(f), f, np.nanmean(f)))
            pc.set_cmap("viridis")
            fig.colorbar(pc, ax=ax, shrink=0.6, label=field_name)
        else:
            pc.set_facecolor((0.8, 0.85, 0.9))
        ax.add_collection3d(pc)
    if springs is not None and len(springs):
        s = np.asarray(springs)
        lc = Line3DCollection(X[s], linewidths=0.4, colors="k", alpha=0.6)
        ax.add_collection3d(lc)
    if field is not None and len(field) == len(X) and (triangles is None or len(field) != len(triangles)):
        f = np.asarray(field, float)
        sc = ax.scatter(X[:, 0], X[:, 1], X[:, 2], c=f, s=4, cmap="viridis")
        fig.colorbar(sc, ax=ax, shrink=0.6, label=field_name)
    for L in lines:
        L = np.asarray(L)
        if len(L) > 1:
            ax.plot(L[:, 0], L[:, 1], L[:, 2], color="crimson", linewidth=0.9)
    lo, hi = X.min(axis=0), X.max(axis=0)
    c, r = (lo + hi) / 2, (hi - lo).max() / 2 or 1.0
    ax.set_xlim(c[0] - r, c[0] + r)
    ax.set_ylim(c[1] - r, c[1] + r)
    ax.set_zlim(c[2] - r, c[2] + r)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=elev, azim=azim)
    ax.set_axis_off()
    if title:
        ax.set_title(title, fontsize=9)
    path = Path(path)
    paths = [path] if path.suffix in (".png", ".svg") else [path.with_suffix(".png"), path.with_suffix(".svg")]
    for p in paths:
        p.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(p, dpi=130, bbox_inches="tight")
    plt.close(fig)
    return paths
