"""Minimal surfaces of zero-length springs bounded by constant-tension edge cables.

``asymptotic-minimal`` (Figure 13): a square grid of zero-length springs (q) between four edge
cables of constant tension T_c strung between the fixed corners of a skew quadrilateral (corner
heights +-c). The springs end on the cable nodes, which slide along the cables, so the springs meet
the cables at 90 degrees: a_12 = 0 on the boundary, hence everywhere (a_12 satisfies Laplace's
equation), and D = 0 by the frame's symmetry; so (9) with D = 0: curvilinear squares with an
isotropic stress, a minimal surface (H -> 0 under refinement), the springs along the asymptotic
directions (45 degrees from the principal curvature directions) and the cables asymptotic lines.

``principal-minimal`` (Figure 15): the same frame with the spring grid rotated by 45 degrees: each
cable node holds two springs at +-45 degrees, whose tangential components cancel only when they are
equally long, so a_11 = a_22 on the boundary, hence everywhere, and a_12 = D/2 is constant, zero by
symmetry; the springs then follow the principal curvature directions.

Measured, in the central region |x|, |y| < 1/2 of the reference square: a_12 and a_11 - a_22
(quad_metric, relative to a_11), H (quadric fit, relative to the largest |kappa| there) and the
angle between each spring and the nearest principal curvature direction (0 for principal, 45
degrees for asymptotic springs).  ``frame='enneper'`` instead fixes the boundary on Enneper's
surface, an exact discrete solution (:func:`enneper`).
"""

from __future__ import annotations

import numpy as np

from weingarten.gallery.nets import quad_grid
from weingarten.measure import curvature, direction_angle, quad_metric
from weingarten.net import Net
from weingarten.scenes.base import Check, Param, Refinement, Scene, Setup, register

PARAMS = {
    "n": Param(21, "grid nodes per side (odd)"),
    "c": Param(0.5, "corner heights +-c of the skew quadrilateral frame on [-1, 1]^2 (m)"),
    "q": Param(1.0, "tension coefficient of the springs (N/m)"),
    "cable_tension": Param(
        3.0, "constant tension of the edge cables (N), in units of q x half width"
    ),
    "frame": Param(
        "cables",
        "cables: the sliding edge cables of the figure; enneper: the boundary fixed on "
        "Enneper's surface (an exact discrete solution)",
    ),
    "boundary_springs": Param(
        1.0, "springs along the cables at this fraction of q/2 (the half strip); 0: none"
    ),
}


def enneper(u, v):
    """Return the points of Enneper's minimal surface at isothermal curvature-line coordinates.

    x = u - u^3/3 + u v^2, y = -v + v^3/3 - u^2 v, z = u^2 - v^2: harmonic cubic polynomials, so the
    5-point discrete Laplacian is exact and a zero-length spring grid along u, v (or along u +- v,
    the asymptotic lines) with its boundary fixed on the surface relaxes onto it exactly.

    Parameters
    ----------
    u, v : numpy.ndarray, shape (n,)
        The coordinates.

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        The points (m).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.scenes.minimal import enneper
    >>> enneper(np.array([0.0, 1.0]), np.array([0.0, 0.0])).round(6)
    array([[0.      , 0.      , 0.      ],
           [0.666667, 0.      , 1.      ]])
    """
    return np.stack([u - u**3 / 3 + u * v**2, -v + v**3 / 3 - u * u * v, u * u - v * v], -1)


def _side_chains(X, nodes, tol=1e-9):
    """Return the boundary nodes on each side of [-1, 1]^2, sorted along the side."""
    chains = []
    for ax, val in ((1, -1.0), (0, 1.0), (1, 1.0), (0, -1.0)):
        on = nodes[np.abs(X[nodes, ax] - val) < tol]
        other = 1 - ax
        chains.append(on[np.argsort(X[on, other])])
    return chains


def build(p, rotate):
    """Build the spring grid in its frame: sliding edge cables, or fixed on Enneper's surface.

    The n x n grid on [-1, 1]^2, rotated by 45 degrees for the principal net.  Frame 'cables': the
    springs along a side at ``boundary_springs`` q/2 (the half strip; 0 drops them), four edge
    cables of tension ``cable_tension`` q along the sides, the corners fixed at heights +c, -c, +c,
    -c (from (-1, -1) counter-clockwise), the start the hyperbolic paraboloid z = c x y.  Frame
    'enneper': springs of q on every edge, the boundary fixed on Enneper's surface at (u, v) = a (x,
    y) rotated, a = c + 1/2, the interior started at 0.7 of it.

    Parameters
    ----------
    p : dict
        The scene's parameters (``PARAMS``, resolved by ``Scene.resolve``).
    rotate : bool
        True for ``principal-minimal`` (the grid rotated by 45 degrees), False for
        ``asymptotic-minimal``.

    Returns
    -------
    Setup
        The net, its mesh (for the cables, its edges those kept) and ``data``: ``h``, the grid's
        spacing (m); ``rotate``; and, for Enneper's frame, ``exact`` (n, 3), the surface (m).

    Raises
    ------
    ValueError
        When n is even or below 5, or the frame is neither 'cables' nor 'enneper'.

    Examples
    --------
    >>> from weingarten import scenes
    >>> from weingarten.scenes import minimal
    >>> setup = minimal.build(scenes.get("asymptotic-minimal").resolve({"n": 5}), False)
    >>> setup.net.n_nodes, len(setup.net.cables), sorted(setup.data)
    (25, 16, ['h', 'rotate'])
    >>> minimal.build(scenes.get("asymptotic-minimal").resolve({"n": 6}), False)
    Traceback (most recent call last):
    ...
    ValueError: asymptotic-minimal: n must be odd and >= 5, got 6
    """
    n = p["n"]
    if n < 5 or n % 2 == 0:
        raise ValueError(
            f"{'principal' if rotate else 'asymptotic'}-minimal: n must be odd and >= 5, got {n}"
        )
    m = quad_grid(n, n, rotate45=rotate)
    X = m.nodes
    chains = _side_chains(X, m.boundary)
    on_side = np.zeros((4, len(X)), bool)
    for k, ch in enumerate(chains):
        on_side[k, ch] = True
    # springs lying along a side represent half a strip of membrane: half their tension coefficient
    # (p["boundary_springs"] = 0 drops them, leaving the cable alone)
    along = np.any(on_side[:, m.edges[:, 0]] & on_side[:, m.edges[:, 1]], axis=0)
    keep = ~along | (p["boundary_springs"] > 0)
    edges, fam = m.edges[keep], m.family[keep]
    qe = np.where(along[keep], 0.5 * p["boundary_springs"], 1.0) * p["q"]
    corners = [
        int(np.argmin(np.hypot(X[:, 0] - sx, X[:, 1] - sy)))
        for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1, 1))
    ]
    if p["frame"] == "enneper":
        # grid (x, y) in [-1, 1]^2 scaled to (u, v) = a (x, y) [principal] or a ((x + y), (y - x))/2
        # [asymptotic]: springs along the curvature lines (rotate) or the asymptotic lines (aligned)
        a = p["c"] + 0.5
        if rotate:
            u, v = a * (X[:, 0] + X[:, 1]) / 2, a * (X[:, 1] - X[:, 0]) / 2
        else:
            u, v = a * (X[:, 0] - X[:, 1]) / 2, a * (X[:, 0] + X[:, 1]) / 2
        exact = enneper(u, v)
        start = exact.copy()
        inner = np.ones(len(X), bool)
        inner[m.boundary] = False
        start[inner] = exact[inner] * 0.7
        net = Net(nodes=start, springs=m.edges, q=np.full(len(m.edges), p["q"]))
        net.fix(m.boundary)
        h = 2.0 / (n - 1) * (np.sqrt(2) if rotate else 1.0)
        return Setup(net, m, {"h": h, "rotate": rotate, "exact": exact})
    if p["frame"] != "cables":
        raise ValueError(f"frame must be 'cables' or 'enneper', got {p['frame']!r}")
    zc = {corners[0]: p["c"], corners[1]: -p["c"], corners[2]: p["c"], corners[3]: -p["c"]}
    start = X.copy()
    # straight edges between the corners, bilinear interior (the hyperbolic paraboloid through the
    # frame)
    start[:, 2] = p["c"] * X[:, 0] * X[:, 1]
    cables = np.concatenate([np.stack([ch[:-1], ch[1:]], 1) for ch in chains])
    net = Net(
        nodes=start,
        springs=edges,
        q=qe,
        cables=cables,
        cable_tension=np.full(len(cables), p["cable_tension"] * p["q"]),
    )
    for i, z in zc.items():
        net.nodes[i, 2] = z
    net.fix(corners)
    h = 2.0 / (n - 1) * (np.sqrt(2) if rotate else 1.0)
    mesh = m
    mesh.edges, mesh.family = edges, fam
    return Setup(net, mesh, {"h": h, "rotate": rotate})


def check(setup, result, p):
    """Hold the relaxed net to (9) or (10) with D = 0, H = 0 and its springs' directions.

    Measured in the central region |x|, |y| < 1/2 of the reference square (away from the cables'
    one-sided quadric fits and the fixed corners): a_12 and a_11 - a_22 relative to a_11, H relative
    to the largest |kappa|, and the angle of each spring from the nearest principal curvature
    direction (0 or 45 degrees); the surface must be curved.  Limits: second order (k h^2) for
    Enneper's frame, which is also held to the exact surface (1e-9 of its size); fixed ones (5 %,
    10 %, 3 degrees) for the cable frame, whose errors fall slowly.

    Parameters
    ----------
    setup : Setup
        What :func:`build` returned.
    result : Result
        The relaxation's result.
    p : dict
        The scene's parameters.

    Returns
    -------
    checks : list of Check
        Five checks, six for Enneper's frame.
    fields : dict
        ``{"node": {"H": (n,)}, "cell": {}}``: the quadric-fit mean curvature (1/m).

    Examples
    --------
    >>> from weingarten import scenes
    >>> from weingarten.scenes import minimal
    >>> run = scenes.run("principal-minimal", n=7, frame="enneper")
    >>> checks, fields = minimal.check(run.setup, run.result, run.params)
    >>> [c.ok for c in checks]
    [True, True, True, True, True, True]
    """
    m, d = setup.mesh, setup.data
    X = result.nodes
    h, principal = d["h"], d["rotate"]
    met = quad_metric(X, m.quads, h, h)
    c = curvature(X, m.triangles)
    # the central region |x|, |y| < 1/2 of the reference square: away from the cables' one-sided
    # quadric fits and from the fixed corners, whose singularities limit the order of convergence
    # elsewhere
    cn = np.max(np.abs(m.nodes[:, :2]), axis=1) < 0.5
    cc = np.max(np.abs(m.nodes[m.quads].mean(axis=1)[:, :2]), axis=1) < 0.5
    a = float(np.mean(met["a11"][cc]))
    e = m.edges[cn[m.edges[:, 0]] & cn[m.edges[:, 1]]]
    dirs = X[e[:, 1]] - X[e[:, 0]]

    def mid(
        dd,
    ):  # the principal direction at the spring's midpoint: sign-aligned mean of its two ends
        a0, a1 = dd[e[:, 0]], dd[e[:, 1]]
        return a0 + np.sign(np.einsum("ij,ij->i", a0, a1))[:, None] * a1

    ang = np.minimum(direction_angle(dirs, mid(c["d1"])), direction_angle(dirs, mid(c["d2"])))
    kscale = float(np.nanmax(np.abs(c["k1"][cn])))
    exact = "exact" in d
    # limits: second order for the exact Enneper frame (the estimators' own error); for the cable
    # frame a fixed 5 % / 10 % / 3 degrees at any n: there the errors fall slowly (observed orders
    # 0.4-0.9 from n = 21 to 81, see tests/scenes/test_scenes.py), presumably polluted by the fixed
    # corners' singularities
    lim = (lambda k: k * h * h) if exact else (lambda k: {0.3: 0.05, 2.0: 0.1, 60.0: 3.0}[k])
    checks = []
    if exact:
        size = float(np.abs(d["exact"]).max())
        checks.append(
            Check(
                "max |x - Enneper| / size",
                float(np.abs(X - d["exact"]).max()) / size,
                1e-9,
                "Enneper's surface: harmonic cubic coordinates, exact for the discrete Laplacian",
            )
        )
    checks += [
        Check(
            "max |a12| / a11 (central region)",
            float(np.abs(met["a12"][cc]).max()) / a,
            lim(0.3),
            "(9): springs meet the sliding cable nodes at 90 degrees, a12 = 0"
            if not principal
            else "(10): a12 = D/2 constant, D = 0 by symmetry",
        ),
        Check(
            "max |a11 - a22| / a11 (central region)",
            float(np.abs(met["a11"][cc] - met["a22"][cc]).max()) / a,
            lim(0.3),
            "(9): D = (a11 - a22)/2 = 0 by symmetry"
            if not principal
            else "(10): a11 = a22 (the two springs at a cable node are equally long)",
        ),
        Check(
            "max |H| / max |kappa| (central region)",
            float(np.nanmax(np.abs(c["H"][cn]))) / kscale,
            lim(2.0),
            "isotropic stress, no load: a minimal surface, H = 0",
        ),
        Check(
            "max |angle(spring, principal) - " + ("0" if principal else "45 deg") + "| (deg)",
            float(np.degrees(np.abs(ang - (0.0 if principal else np.pi / 4)).max())),
            lim(60.0),
            "springs along the principal curvature directions (Figure 15)"
            if principal
            else "springs along the asymptotic directions, 45 "
            "degrees from the principal ones (Figure 13)",
        ),
        Check(
            "max |kappa| x half width",
            kscale,
            0.05,
            "the surface is curved (the test is not vacuous)",
            kind="min",
        ),
    ]
    return checks, {"node": {"H": c["H"]}, "cell": {}}


register(
    Scene(
        "asymptotic-minimal",
        "Figure 13",
        "springs between sliding edge cables: a minimal surface in asymptotic coordinates",
        PARAMS,
        lambda p: build(p, False),
        check,
        {"tol": 1e-11},
        oracle="(9) with D = 0, H = 0",
        # no theoretical order: the cable frame's fixed corners limit it (0.4-0.9 measured)
        refinement=Refinement(
            "n", (21, 41), (21, 41, 81), "max |a12| / a11 (central region)", theory=None
        ),
    )
)
register(
    Scene(
        "principal-minimal",
        "Figure 15",
        "the spring grid rotated by 45 degrees: springs along the principal curvature directions",
        PARAMS,
        lambda p: build(p, True),
        check,
        {"tol": 1e-11},
        oracle="(10) with D = 0, H = 0",
    )
)
