"""Pictures of relaxed nets (matplotlib, PNG and SVG), in the manner of the paper's figures.

Each picture has an axonometric view of the surface, shaded by a light so that its relief reads,
with axes in metres; a plan with its scale in metres; where the true-to-scale relief is shallow, a
third view with the vertical scale exaggerated (the factor in its title).  The faces are coloured
by a measured field, whose colour bar names the quantity and its unit (``weingarten.fields``);
polylines (principal-stress trajectories) are drawn over the surface in two colours of different
lightness and dash, with a white edge, so that both families and their spacing read on any colour
and in greyscale.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

# (colour, dash pattern) per family of lines: dark navy solid and orange dashed differ in lightness
# too
LINE_STYLES = (("#1b1464", "-"), ("#f28e2b", (0, (5, 2.5))), ("#7f7f7f", ":"))
_BASE = np.array([0.80, 0.84, 0.90])  # faces without a field
_LIGHT = np.array([-0.45, -0.55, 0.70])  # from the upper left, as matplotlib's LightSource(315, 45)
_FLAT = 0.15  # relief / plan extent below which a vertical-exaggeration view is added


def _shade(X, tri):
    """Return the per-face brightness, 0.45..1, from the angle to the light.

    Two-sided: both faces of a film are lit.
    """
    n = np.cross(X[tri[:, 1]] - X[tri[:, 0]], X[tri[:, 2]] - X[tri[:, 0]])
    n /= np.maximum(np.linalg.norm(n, axis=1), 1e-300)[:, None]
    return 0.45 + 0.55 * np.abs(n @ (_LIGHT / np.linalg.norm(_LIGHT)))


def per_face(field, n_nodes, tri, on=None):
    """Return a per-face array from a per-face or per-node field.

    Node values are averaged over each face, NaN ignored; ``on`` ('node' or 'cell') settles a
    field whose length is both the nodes' and the faces'.

    Parameters
    ----------
    field : array_like, shape (n_nodes,) or (len(tri),), or None
        The field's values.
    n_nodes : int
        The number of nodes.
    tri : numpy.ndarray of int, shape (t, 3)
        The faces.
    on : {'node', 'cell'} or None
        Where the values sit, when their number is both the nodes' and the faces'.

    Returns
    -------
    numpy.ndarray, shape (t,), or None
        One value per face (NaN where all its nodes' values are), or None for no field.

    Raises
    ------
    ValueError
        When the field has neither a value per node nor one per face.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.io.plot import per_face
    >>> tri = np.array([[0, 1, 2], [1, 3, 2]])
    >>> per_face([0.0, 3.0, 6.0, np.nan], 4, tri).tolist()
    [3.0, 4.5]
    """
    if field is None:
        return None
    f = np.asarray(field, float)
    if len(f) == len(tri) and (on == "cell" or (on is None and len(f) != n_nodes)):
        return f
    if len(f) == n_nodes:
        v = f[tri]
        with np.errstate(invalid="ignore"):
            cnt = np.isfinite(v).sum(axis=1)
            return np.where(
                cnt > 0,
                np.nansum(np.where(np.isfinite(v), v, 0.0), axis=1) / np.maximum(cnt, 1),
                np.nan,
            )
    raise ValueError(
        f"picture: field has {len(f)} values for {n_nodes} nodes and {len(tri)} triangles"
    )


def _colours(values, cmap, norm, shade):
    rgb = (
        np.tile(_BASE, (len(shade), 1))
        if values is None
        else np.where(np.isfinite(values)[:, None], cmap(norm(np.nan_to_num(values)))[:, :3], _BASE)
    )
    return np.clip(rgb * shade[:, None], 0, 1)


def _lines(ax, lines, three_d, scale_z=1.0):
    import matplotlib.patheffects as pe

    for fam, family in enumerate(lines):
        colour, dash = LINE_STYLES[fam % len(LINE_STYLES)]
        for L in family:
            L = np.asarray(L, float)
            if len(L) < 2:
                continue
            kw = dict(
                color=colour,
                linestyle=dash,
                linewidth=1.4,
                zorder=10,
                path_effects=[pe.Stroke(linewidth=3.0, foreground="white"), pe.Normal()],
            )
            if three_d:
                ax.plot(L[:, 0], L[:, 1], L[:, 2] * scale_z, **kw)
            else:
                ax.plot(L[:, 0], L[:, 1], **kw)


def _view3d(ax, X, tri, colours, springs, lines, elev, azim, scale_z=1.0):
    """Draw the axonometric panel: shaded faces (or nodes), springs, lines on top.

    True scale unless scale_z != 1.
    """
    from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

    Y = X * np.array([1.0, 1.0, scale_z])
    ax.computed_zorder = False  # lines drawn after (over) the surface, in zorder
    if tri is not None:
        ax.add_collection3d(
            Poly3DCollection(
                Y[tri], facecolors=colours, edgecolors="none", linewidths=0.0, zorder=1
            )
        )
    elif colours is not None:
        ax.scatter(Y[:, 0], Y[:, 1], Y[:, 2], c=colours, s=4, zorder=1)
    if springs is not None and len(springs) and (tri is None or len(springs) <= 4000):
        ax.add_collection3d(
            Line3DCollection(Y[springs], linewidths=0.3, colors="k", alpha=0.3, zorder=2)
        )
    _lines(ax, lines, True, scale_z)
    lo, hi = Y.min(axis=0), Y.max(axis=0)
    span = np.maximum(hi - lo, 1e-3 * (hi - lo).max() or 1.0)
    ax.set_xlim(lo[0], lo[0] + span[0])
    ax.set_ylim(lo[1], lo[1] + span[1])
    ax.set_zlim(lo[2], lo[2] + span[2])
    ax.set_box_aspect(
        tuple(span), zoom=1.1
    )  # true to scale (of the exaggerated z where scale_z != 1)
    ax.view_init(elev=elev, azim=azim)
    from matplotlib.ticker import MaxNLocator

    for axis, _name in ((ax.xaxis, "x"), (ax.yaxis, "y"), (ax.zaxis, "z")):
        axis.set_major_locator(MaxNLocator(3))
        axis.set_tick_params(labelsize=6, pad=0)
        axis.pane.set_alpha(0.15)
    ax.set_xlabel("x (m)", fontsize=7, labelpad=-4)
    ax.set_ylabel("y (m)", fontsize=7, labelpad=-4)
    ax.set_zlabel("z (m)" if scale_z == 1.0 else f"z (m, x {scale_z:g})", fontsize=7, labelpad=-4)
    if (
        span[2] < _FLAT * span[:2].max()
    ):  # a shallow box: no room for heights (the exaggerated view has them)
        ax.set_zticks([])
        ax.set_zlabel("")
    if scale_z != 1.0:  # the ticks show true heights
        zt = ax.get_zticks()
        ax.set_zticks(zt)
        ax.set_zticklabels([f"{t / scale_z:.3g}" for t in zt])
        ax.set_zlim(lo[2], lo[2] + span[2])


def _plan(ax, X, tri, colours, springs, lines):
    """Draw the plan: faces painted from the lowest up (the top of a closed surface shows).

    The lines are drawn over them.
    """
    from matplotlib.collections import LineCollection, PolyCollection

    if tri is not None:
        order = np.argsort(X[tri, 2].mean(axis=1))
        ax.add_collection(
            PolyCollection(
                X[tri[order]][:, :, :2], facecolors=colours[order], edgecolors="none", zorder=1
            )
        )
    elif colours is not None:
        ax.scatter(X[:, 0], X[:, 1], c=colours, s=4, zorder=1)
    if springs is not None and len(springs) and (tri is None or len(springs) <= 4000):
        ax.add_collection(
            LineCollection(X[springs][:, :, :2], linewidths=0.3, colors="k", alpha=0.3, zorder=2)
        )
    _lines(ax, lines, False)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel("x (m)", fontsize=8)
    ax.set_ylabel("y (m)", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.set_title("plan (true scale)", fontsize=8)


def exaggeration(X) -> float:
    """Return the vertical scale factor of the extra, exaggerated view.

    Parameters
    ----------
    X : numpy.ndarray, shape (n, 3)
        The node positions (m).

    Returns
    -------
    float
        1 when the relief (the range of z) is at least 15 % of the plan extent (the larger range
        of x and y), or either is zero: no extra view.  Otherwise the largest round factor (1, 2
        or 5 times a power of 10) that brings the relief to at most a third of the plan extent.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.io.plot import exaggeration
    >>> exaggeration(np.array([[0, 0, 0], [10, 0, 0], [0, 10, 0.1]]))
    20.0
    >>> exaggeration(np.array([[0, 0, 0], [10, 0, 0], [0, 10, 2.0]]))
    1.0
    """
    ext = np.ptp(X[:, :2], axis=0).max()
    rel = np.ptp(X[:, 2])
    if ext <= 0 or rel <= 0 or rel >= _FLAT * ext:
        return 1.0
    want = ext / (3 * rel)
    k = 10.0 ** np.floor(np.log10(want))
    return float(max(m * k for m in (1, 2, 5, 10) if m * k <= want) if want >= 1 else 1.0)


def picture(
    path,
    nodes,
    springs=None,
    triangles=None,
    field=None,
    field_name="",
    lines=(),
    title="",
    elev=25.0,
    azim=-60.0,
    line_labels=(),
    before=None,
    field_on=None,
):
    """Draw a net and write the picture, PNG or SVG (both when the suffix is omitted).

    The panels: an axonometric view (true scale), a plan and, for a shallow net
    (:func:`exaggeration` > 1), a view with the vertical scale exaggerated; with ``before``, a
    plan of the net as built comes first (the paper's "before and after relaxation").  Faces are
    shaded by a light and coloured by ``field`` (a per-node field is averaged over each face,
    NaN ignored), with a colour bar; without triangles a field colours the nodes, drawn as dots.
    matplotlib is switched to its Agg backend.

    Parameters
    ----------
    path : str or os.PathLike
        The picture: ``.png`` or ``.svg``, or without either suffix for both (parent
        directories are made).
    nodes : array_like, shape (n, 3)
        The node positions (m).
    springs : array_like, shape (s, 2), optional
        Lines drawn between nodes (springs, cables, ...); with triangles they are drawn only
        when there are at most 4000 of them.
    triangles : array_like, shape (t, 3), optional
        The faces.
    field : array_like, shape (t,) or (n,), optional
        The colouring field, per triangle or per node.
    field_name : str, default ""
        The colour bar's label: give the unit (``weingarten.fields.label``).
    lines : sequence, default ()
        Families of polylines (each polyline an (k, 3) array, m), e.g. principal-stress
        trajectories, one style per family (:data:`LINE_STYLES`), drawn over the surface.
    title : str, default ""
        The picture's title (wrapped at 130 characters).
    elev : float, default 25.0
        The axonometric view's elevation (degrees).
    azim : float, default -60.0
        The axonometric view's azimuth (degrees).
    line_labels : sequence of str, default ()
        The legend's label of each family of ``lines``.
    before : array_like, shape (n, 3), optional
        The node positions as built (m), drawn in plan first.
    field_on : {"cell", "node"}, optional
        Whether ``field`` is per triangle or per node, where the numbers of nodes and triangles
        are equal; default per triangle then.

    Returns
    -------
    list of pathlib.Path
        The files written.

    Raises
    ------
    ValueError
        If a node has a non-finite coordinate, or, with triangles, the field's length is neither
        the number of nodes nor that of the triangles.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from weingarten.io.plot import picture
    >>> tmp = tempfile.TemporaryDirectory()
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, -0.25]]
    >>> tris = [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]]
    >>> paths = picture(Path(tmp.name) / "hung.svg", X, triangles=tris, field=[1, 2, 3, 4],
    ...                 field_name="T (N/m)", title="a hung square")
    >>> [p.name for p in paths], paths[0].stat().st_size > 0
    (['hung.svg'], True)
    >>> tmp.cleanup()
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.patheffects as pe
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    X = np.asarray(nodes, float)
    if not np.isfinite(X).all():
        bad = int(np.flatnonzero(~np.isfinite(X).all(axis=1))[0])
        raise ValueError(f"picture: node {bad} has a non-finite coordinate {X[bad].tolist()}")
    tri = np.asarray(triangles, np.int64) if triangles is not None and len(triangles) else None
    springs = np.asarray(springs, np.int64) if springs is not None and len(springs) else None
    lines = [list(f) for f in lines]
    cmap = plt.get_cmap("viridis")
    if lines and any(len(L) > 1 for f in lines for L in f):  # paler colours under the lines
        from matplotlib.colors import ListedColormap

        cmap = ListedColormap(0.72 * cmap(np.linspace(0, 1, 256))[:, :3] + 0.28)
    vals = (
        per_face(field, len(X), tri, field_on)
        if tri is not None
        else (None if field is None else np.asarray(field, float))
    )
    norm = None
    if vals is not None and np.isfinite(vals).any():
        from matplotlib.colors import Normalize

        lo, hi = np.nanmin(vals), np.nanmax(vals)
        norm = Normalize(lo, hi if hi > lo else lo + (abs(lo) or 1.0) * 1e-9)
    else:
        vals = None
    if tri is not None:
        colours = _colours(vals, cmap, norm, _shade(X, tri))
    else:
        colours = None if vals is None else cmap(norm(vals))
    k = exaggeration(X)
    first = 1 if before is not None else 0
    panels = first + (3 if k > 1 else 2)
    fig = plt.figure(figsize=(4.6 * panels + 0.8, 4.4))
    widths = [1.0] * first + [1.25] + [1.0] * (panels - first - 1) + [0.05]
    import textwrap

    title_lines = textwrap.wrap(title, 130) if title else []
    gs = fig.add_gridspec(
        1,
        panels + 1,
        width_ratios=widths,
        wspace=0.28,
        left=0.01,
        right=0.93,
        top=0.88 - 0.045 * max(len(title_lines) - 1, 0),
        bottom=0.1,
    )
    if before is not None:
        B = np.asarray(before, float)
        ax0 = fig.add_subplot(gs[0, 0])
        _plan(ax0, B, None, None, springs if springs is not None else None, [])
        ax0.set_title("plan before relaxation (true scale)", fontsize=8)
    ax1 = fig.add_subplot(gs[0, first], projection="3d")
    _view3d(ax1, X, tri, colours, springs, lines, elev, azim)
    ax1.set_title("axonometric (true scale)", fontsize=8)
    ax2 = fig.add_subplot(gs[0, first + 1])
    _plan(ax2, X, tri, colours, springs, lines)
    if before is not None:
        ax2.set_title("plan after relaxation (true scale)", fontsize=8)
    if k > 1:
        ax3 = fig.add_subplot(gs[0, first + 2], projection="3d")
        _view3d(ax3, X, tri, colours, springs, lines, 12.0, azim, scale_z=k)
        ax3.set_title(f"vertical scale exaggerated x {k:g}", fontsize=8)
    if norm is not None:
        from matplotlib.cm import ScalarMappable

        cax = fig.add_subplot(gs[0, panels])
        cb = fig.colorbar(ScalarMappable(norm=norm, cmap=cmap), cax=cax)
        cb.set_label(field_name or "field", fontsize=8)
        cb.ax.tick_params(labelsize=7)
    handles = [
        Line2D(
            [],
            [],
            color=LINE_STYLES[j % 3][0],
            linestyle=LINE_STYLES[j % 3][1],
            linewidth=1.4,
            path_effects=[pe.Stroke(linewidth=3.0, foreground="white"), pe.Normal()],
            label=lab,
        )
        for j, lab in enumerate(line_labels)
        if j < len(lines) and any(len(L) > 1 for L in lines[j])
    ]
    if handles:
        ax2.legend(
            handles=handles,
            loc="upper center",
            bbox_to_anchor=(0.5, -0.2),
            ncol=len(handles),
            fontsize=7,
            frameon=False,
        )
    if title_lines:
        fig.suptitle("\n".join(title_lines), fontsize=9.5)
    path = Path(path)
    paths = (
        [path]
        if path.suffix in (".png", ".svg")
        else [path.with_suffix(".png"), path.with_suffix(".svg")]
    )
    for p in paths:
        p.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(p, dpi=110, bbox_inches="tight", pad_inches=0.05)
    plt.close(fig)
    return paths
