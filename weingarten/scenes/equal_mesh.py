"""``equal-mesh``: a hanging equal-mesh (Tchebychev) net held by length constraints.

Bars of length L0 whose tensions are Lagrange multipliers: 'if a cable is too long we increase the
tension'.

The net of (n_x + 1) x (m + 1) nodes hangs under nodal loads P = w L0^2 between two horizontal
support lines a span S apart (y = 0 and y = S, z = 0), its two end arches fixed on the exact
solution: a cylindrical vault whose every cross-section is the discrete catenary of m equal links of
length L0 under equal loads P.  That chain has a constant horizontal tension H and link k carries
the vertical force V_k = V_0 - k P, V_0 = (m - 1) P / 2, so its link directions are
(H, -V_k)/sqrt(H^2 + V_k^2); H solves sum_k L0 H / sqrt(H^2 + V_k^2) = S (mpmath, 50 digits): the
independent oracle.  The theta1 links (along x) are horizontal and straight; between the fixed
arches each row can only carry a constant self-stress; the net's cells are
squares of side L0 (a Tchebychev net, sqrt(a11) = sqrt(a22) = L0) and each family carries force only
along itself (sigma^12 = 0 in the net's coordinates).
"""

from __future__ import annotations

import mpmath as mp
import numpy as np

from weingarten.gallery.nets import quad_grid
from weingarten.measure import quad_metric
from weingarten.net import Net
from weingarten.scenes.base import Check, Param, Scene, Setup, register


def discrete_catenary(m, L0, S, P, dps=50):
    """Return the discrete catenary of m equal links under equal loads, and its horizontal tension.

    The chain of m links of length L0 between (0, 0) and (S, 0) under loads P at its m - 1 interior
    nodes: link k carries the vertical force V_k = (m - 1) P / 2 - k P and the constant horizontal
    tension H, which solves sum_k L0 H / sqrt(H^2 + V_k^2) = S (mpmath's findroot at dps digits).

    Parameters
    ----------
    m : int
        The links.
    L0 : float
        The link length (m).
    S : float
        The span (m), 0 < S < m L0.
    P : float
        The load at each interior node (N).
    dps : int, default 50
        The working digits of mpmath.

    Returns
    -------
    y : numpy.ndarray, shape (m + 1,)
        The nodes' horizontal positions (m).
    z : numpy.ndarray, shape (m + 1,)
        Their heights (m), downwards negative.
    H : float
        The horizontal tension (N).

    Raises
    ------
    ValueError
        When the span is not between 0 and the chain's length m L0.

    Examples
    --------
    >>> from weingarten.scenes.equal_mesh import discrete_catenary
    >>> y, z, H = discrete_catenary(2, 1.0, 1.6, 1.0)  # one load: a 3-4-5 triangle
    >>> y.round(6), z.round(6), round(H, 6)
    (array([0. , 0.8, 1.6]), array([ 0. , -0.6,  0. ]), 0.666667)
    """
    if not 0 < S < m * L0:
        raise ValueError(
            f"equal-mesh: the span S = {S} m must be shorter than the chain m L0 = {m * L0} m"
        )
    with mp.workdps(dps):
        L0m, Sm, Pm = mp.mpf(L0), mp.mpf(S), mp.mpf(P)
        V = [Pm * (m - 1) / 2 - k * Pm for k in range(m)]

        def span(H):
            return mp.fsum(L0m * H / mp.sqrt(H * H + v * v) for v in V) - Sm

        lo, hi = mp.mpf(10) ** -30 * Pm, Pm * m * m
        H = mp.findroot(span, (lo, hi), solver="anderson")
        y, z = [mp.mpf(0)], [mp.mpf(0)]
        for v in V:
            c = mp.sqrt(H * H + v * v)
            y.append(y[-1] + L0m * H / c)
            z.append(z[-1] - L0m * v / c)
        return np.array([float(t) for t in y]), np.array([float(t) for t in z]), float(H)


PARAMS = {
    "n_x": Param(10, "links along the vault (x)"),
    "m": Param(16, "links across the span (y)"),
    "L0": Param(0.1, "link length (m)"),
    "span_ratio": Param(0.7, "span S / (m L0)"),
    "w": Param(10.0, "weight per unit area (N/m^2): nodal load P = w L0^2"),
}


def build(p):
    """Build the hanging equal-mesh net of bars of length L0 between its fixed arches.

    The (n_x + 1) x (m + 1) grid of bars (length L0, stiffness 100 P / L0) under nodal loads P = w
    L0^2; the two end arches and the two support lines fixed on the exact solution (every
    cross-section the discrete catenary of span S = span_ratio m L0), the other nodes started flat
    (z = 0, spread evenly over the span).

    Parameters
    ----------
    p : dict
        The scene's parameters (``PARAMS``, resolved by ``Scene.resolve``): n_x, m, L0 (m),
        span_ratio, w (N/m^2).

    Returns
    -------
    Setup
        The net, its mesh and ``data``: ``exact`` (n, 3), the exact positions (m); ``H``, the
        chain's horizontal tension (N); ``S``, the span (m); ``P``, the nodal load (N); ``fam``,
        each bar's family (0 along x, 1 across).

    Raises
    ------
    ValueError
        When span_ratio is not between 0 and 1 (the span not shorter than the chain).

    Examples
    --------
    >>> from weingarten import scenes
    >>> from weingarten.scenes import equal_mesh
    >>> setup = equal_mesh.build(scenes.get("equal-mesh").resolve({"n_x": 2, "m": 4}))
    >>> setup.net.n_nodes, len(setup.net.bars), round(setup.data["P"], 6)
    (15, 22, 0.1)
    """
    nx, m, L0 = p["n_x"], p["m"], p["L0"]
    S = p["span_ratio"] * m * L0
    P = p["w"] * L0 * L0
    y, z, H = discrete_catenary(m, L0, S, P)
    mesh = quad_grid(nx + 1, m + 1, extent=((0.0, nx * L0), (0.0, m * L0)))
    I = np.rint(mesh.nodes[:, 0] / L0).astype(int)
    J = np.rint(mesh.nodes[:, 1] / L0).astype(int)
    exact = np.stack([I * L0, y[J], z[J]], 1)
    start = np.stack([I * L0, J * S / m, np.zeros(len(I))], 1)
    ends = (I == 0) | (I == nx) | (J == 0) | (J == m)
    start[ends] = exact[ends]
    loads = np.zeros((len(I), 3))
    loads[:, 2] = -P
    net = Net(
        nodes=start, bars=mesh.edges, bar_length=L0, loads=loads, bar_stiffness=100.0 * P / L0
    )
    net.fix(np.flatnonzero(ends))
    return Setup(net, mesh, {"exact": exact, "H": H, "S": S, "P": P, "fam": mesh.family})


def check(setup, result, p):
    """Hold the relaxed net to the discrete catenary, its length constraints and sigma^12 = 0.

    The positions against the exact solution; every bar of length L0; square cells (a_12 = 0); the
    horizontal component of the y links' tensions equal to the chain's H; one force per row of x
    links (a self-stress, no share of the load); and the net in tension.  Only bars with a free end
    are measured (fixed-fixed bars keep t = 0).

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
        The six checks.
    fields : dict
        ``{"node": {"error": (n,)}, "cell": {}}``: the distance to the exact solution (m).

    Examples
    --------
    >>> from weingarten import scenes
    >>> from weingarten.scenes import equal_mesh
    >>> run = scenes.run("equal-mesh", n_x=2, m=4)
    >>> checks, fields = equal_mesh.check(run.setup, run.result, run.params)
    >>> [c.ok for c in checks]
    [True, True, True, True, True, True]
    """
    d, m = setup.data, setup.mesh
    X = result.nodes
    L0 = p["L0"]
    met = quad_metric(X, m.quads)
    t = result.bar_forces
    fam = d["fam"]
    free = ~setup.net.fixed.all(axis=1)
    act = free[m.edges].any(axis=1)  # bars with a free end (fixed-fixed bars keep t = 0)
    ys = act & (fam == 1)
    Hmeas = np.abs(X[m.edges[ys, 1], 1] - X[m.edges[ys, 0], 1]) / L0 * t[ys]
    xs = act & (fam == 0)
    row = np.rint(m.nodes[m.edges[xs, 0], 1] / L0).astype(int)
    tx = t[xs]
    row_spread = max(float(np.ptp(tx[row == r])) for r in np.unique(row))
    span = np.ptp(m.nodes[:, 1])
    checks = [
        Check(
            "max |x - discrete catenary| / span",
            float(np.abs(X - d["exact"]).max()) / span,
            1e-8,
            "the exact discrete catenary of equal links under equal loads (mpmath, 50 digits)",
        ),
        Check(
            "max |L - L0| / L0",
            float(np.abs(result.bar_lengths - L0).max()) / L0,
            1e-8,
            "the length constraints: sqrt(a11) = sqrt(a22) = L0 (a Tchebychev net)",
        ),
        Check(
            "max |a12| / L0^2 (x links square to the y links)",
            float(np.abs(met["a12"]).max()) / L0**2,
            1e-7,
            "the cells are squares of side L0",
        ),
        Check(
            "max |H_link - H| / H",
            float(np.abs(Hmeas - d["H"]).max()) / d["H"],
            1e-7,
            "the chain's constant horizontal tension H (the multipliers of the y links)",
        ),
        Check(
            "max spread of t_x along a row / H",
            row_spread / d["H"],
            1e-7,
            "the x links (straight, horizontal) carry one force per row: a self-stress between the "
            "fixed arches, no share of the load (sigma^12 = 0: each family carries force only "
            "along itself)",
        ),
        Check(
            "min t_y / H",
            float(t[ys].min()) / d["H"],
            0.99,
            "the hanging net is in tension",
            kind="min",
        ),
    ]
    return checks, {"node": {"error": np.linalg.norm(X - d["exact"], axis=1)}, "cell": {}}


register(
    Scene(
        "equal-mesh",
        "equal mesh (Tchebychev) net by length constraints",
        "a hanging equal-mesh net held "
        "by length constraints whose tensions are Lagrange multipliers",
        PARAMS,
        build,
        check,
        {"tol": 1e-11},
        oracle="sqrt(a11) = sqrt(a22) = L0, sigma^12 = 0, discrete catenary",
    )
)
