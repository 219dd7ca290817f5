"""``hanging-shell`` and ``hanging-bridge``: inverted hanging models of a shell and a bridge vault.

``hanging-shell`` (Figures 1-5): the inverted hanging model of a shell with openings: zero-length
springs (q, tension) plus soap-film triangles whose isotropic stress T(z) = T0 + w (z - z0)
(compression below the supports, increasing downwards) carries the tangential part of the own weight
w, (12).

A square plan [-1, 1]^2 of springs, its outer edge fixed at z = 0, with 0, 2 or 4 circular openings
whose rims are free (the rim springs act as edge cables); q constant or growing towards the edges,
q = q0 (1 + beta (x^2 + y^2)).  Each triangle of the split quadrilaterals carries T(z) and the
weight w.

Oracles: the Newton reference (a sparse-Jacobian Newton solve from the numpy reference kernels) to
1e-9 of the size; with T_isotropic|_a a^ab + p^b = 0 the springs must carry no tangential load of
their own (sigma_springs^ab|_a = 0, (12)): the tangential part of the springs' resultant at interior
nodes is a small fraction of the nodal weight; the total stress sigma_springs + T a^ab has the
principal directions of the springs' stress alone (T is isotropic), so the springs set the
principal-stress trajectories; and the net principal stresses stay tensile (the limit on the
isotropic compression).

``hanging-bridge`` (Figures 9-10): the inverted hanging model of a bridge vault: a strip of span L
held at its two ends (the abutments, z = 0), free along its long sides (the rim springs act as edge
cables), under its own weight (carried tangentially by T(z) as above) plus a hydrostatic pressure
for the fill, p(z) = gamma (z - z0) along the upward normal (a fill of unit weight gamma over the
datum z0 = 0 pushes the hanging model down the deeper it hangs).  The same oracles: the Newton
reference, (12) and tensile net principal stresses.  A pressure is normal to the surface, so the
tangential balance of (12) is unchanged.
"""

from __future__ import annotations

import numpy as np

from weingarten.elements.springs import spring_forces_ref
from weingarten.gallery.nets import quad_grid
from weingarten.measure import direction_angle, principal, triangle_stress, vertex_normals
from weingarten.net import Net, PressureLaw, StressLaw
from weingarten.scenes.base import Check, Param, Scene, Setup, register
from weingarten.solvers.newton import newton

OPENINGS = {
    0: [],
    2: [(-0.45, 0.0, 0.22), (0.45, 0.0, 0.22)],
    4: [(-0.45, -0.45, 0.2), (0.45, -0.45, 0.2), (-0.45, 0.45, 0.2), (0.45, 0.45, 0.2)],
}

PARAMS = {
    "n": Param(25, "grid nodes per side of the plan [-1, 1]^2"),
    "openings": Param(2, "0, 2 or 4 circular openings with free rims"),
    "q": Param(1.0, "tension coefficient q0 (N/m)"),
    "beta": Param(0.0, "q = q0 (1 + beta (x^2 + y^2)): 0 for constant tension coefficients"),
    "w": Param(0.4, "own weight per unit area (N/m^2)"),
    "T0": Param(0.0, "film stress at the support level z0 = 0 (N/m)"),
}


def build(p):
    """Build the hanging shell: springs and own-weight film triangles on the square plan.

    The quad grid on [-1, 1]^2 without the openings' nodes, springs on its edges (q at each
    spring's midpoint), the triangles of T(z) = T0 + w z carrying the weight w; the outer edge
    fixed at z = 0, the rest started on z = -0.1 (1 - x^2)(1 - y^2).

    Parameters
    ----------
    p : dict
        The scene's parameters (``PARAMS``, resolved by ``Scene.resolve``): n, openings, q (N/m),
        beta, w (N/m^2), T0 (N/m).

    Returns
    -------
    Setup
        The net, its mesh and ``data``: ``outer``, the fixed nodes; ``h``, the grid spacing 2 / (n
        - 1) (m); ``q_edges``, each spring's q (N/m).

    Raises
    ------
    ValueError
        When openings is not 0, 2 or 4.

    Examples
    --------
    >>> from weingarten import scenes
    >>> from weingarten.scenes import hanging
    >>> setup = hanging.build(scenes.get("hanging-shell").resolve({"n": 5, "openings": 0}))
    >>> setup.net.n_nodes, len(setup.data["outer"]), setup.data["h"]
    (25, 16, 0.5)
    """
    if p["openings"] not in OPENINGS:
        raise ValueError(f"hanging-shell: openings must be 0, 2 or 4, got {p['openings']}")
    holes = [
        lambda x, y, c=c: (x - c[0]) ** 2 + (y - c[1]) ** 2 < c[2] ** 2
        for c in OPENINGS[p["openings"]]
    ]
    m = quad_grid(p["n"], p["n"], holes=holes)
    X = m.nodes
    outer = np.flatnonzero(np.max(np.abs(X[:, :2]), axis=1) > 1 - 1e-9)
    mid = 0.5 * (X[m.edges[:, 0]] + X[m.edges[:, 1]])
    q = p["q"] * (1 + p["beta"] * (mid[:, 0] ** 2 + mid[:, 1] ** 2))
    start = X.copy()
    start[:, 2] = -0.1 * (1 - X[:, 0] ** 2) * (1 - X[:, 1] ** 2)
    net = Net(
        nodes=start,
        springs=m.edges,
        q=q,
        triangles=m.triangles,
        triangle_weight=p["w"],
        stress_law=StressLaw("own-weight", T0=p["T0"], w=p["w"], z0=0.0),
    )
    net.fix(outer)
    return Setup(net, m, {"outer": outer, "h": 2.0 / (p["n"] - 1), "q_edges": q})


def check(setup, result, p):
    """Hold the relaxed hanging model to the Newton reference and to (12).

    The positions against Newton (to 1e-13); the springs' tangential resultant at interior nodes
    (two rings in from any boundary) against the nodal weight w h^2 ((12): sigma_springs|_a = 0);
    the principal directions of the total stress against those of the springs alone (T is
    isotropic); tensile net principal stresses; and a compressive film.

    Parameters
    ----------
    setup : Setup
        What :func:`build` (or :func:`build_bridge`) returned.
    result : Result
        The relaxation's result.
    p : dict
        The scene's parameters.

    Returns
    -------
    checks : list of Check
        The five checks.
    fields : dict
        ``cell``: ``sigma_II``, the minor net principal stress, and ``T``, the film stress (N/m);
        ``node``: ``z`` (m).

    Examples
    --------
    >>> from weingarten import scenes
    >>> from weingarten.scenes import hanging
    >>> run = scenes.run("hanging-shell", n=5, openings=0)
    >>> checks, fields = hanging.check(run.setup, run.result, run.params)
    >>> [c.ok for c in checks], sorted(fields["cell"])
    ([True, True, True, True, True], ['T', 'sigma_II'])
    """
    m, d = setup.mesh, setup.data
    X = result.nodes
    rn = newton(setup.net, tol=1e-13)
    size = float(np.ptp(X, axis=0).max())
    sig_s = triangle_stress(X, m.triangles, m.edges, d["q_edges"])
    sig = triangle_stress(X, m.triangles, m.edges, d["q_edges"], T=result.triangle_stress)
    nrm = np.cross(
        X[m.triangles[:, 1]] - X[m.triangles[:, 0]], X[m.triangles[:, 2]] - X[m.triangles[:, 0]]
    )
    nrm /= np.linalg.norm(nrm, axis=1)[:, None]
    vs, ds = principal(sig_s, nrm)
    vt, dt = principal(sig, nrm)
    distinct = (
        np.abs(vs[:, 0] - vs[:, 1]) > 1e-3 * np.abs(vs).max()
    )  # eigenvectors well conditioned
    ang = direction_angle(ds[:, 0], dt[:, 0])
    # tangential resultant of the springs alone at interior nodes (two rings in from any boundary)
    fs = spring_forces_ref(X, m.edges, d["q_edges"])
    N = vertex_normals(X, m.triangles)
    ft = fs - np.einsum("ij,ij->i", fs, N)[:, None] * N
    nb = m.near_boundary(2)
    float(np.mean(d["q_edges"])) * d["h"]
    wA = p["w"] * d["h"] ** 2
    checks = [
        Check(
            "max |x - Newton| / size",
            float(np.abs(X - rn.nodes).max()) / size if rn.converged else np.inf,
            1e-9,
            "the Newton reference (sparse Jacobian, numpy reference kernels)",
        ),
        Check(
            "max tangential spring resultant / (w h^2) (interior)",
            float(np.linalg.norm(ft[~nb], axis=1).max()) / wA if (~nb).any() else 0.0,
            1e-3,
            "(12): sigma_springs|_a = 0, the isotropic stress T(z) carries the tangential weight "
            "(measured 1e-5 to 1.3e-4 of the nodal weight w h^2 for n = 13-49; not falling with h)",
        ),
        Check(
            "max angle(principal dirs total, springs only) (rad)",
            float(ang[distinct].max()) if distinct.any() else 0.0,
            1e-10,
            "T is isotropic: the springs alone set the principal-stress trajectories",
        ),
        Check(
            "min net principal stress / q",
            float(vt[:, 1].min()) / p["q"],
            0.0,
            "the net principal stresses stay tensile (the limit on the isotropic compression)",
            kind="min",
        ),
        Check(
            "min T (N/m), negative: compression",
            float(-result.triangle_stress.min()),
            1e-3,
            "the film is in compression, increasing downwards: T(z) = T0 + w z",
            kind="min",
        ),
    ]
    return checks, {
        "cell": {"sigma_II": vt[:, 1], "T": result.triangle_stress},
        "node": {"z": X[:, 2]},
    }


register(
    Scene(
        "hanging-shell",
        "Figures 1-5",
        "an inverted hanging shell with openings: springs in tension, "
        "film triangles in compression T(z)",
        PARAMS,
        build,
        check,
        {"tol": 1e-12},
        oracle="Newton; (12); tensile net principal stresses",
        view={"elev": 20.0, "azim": -50.0},
    )
)


def build_bridge(p):
    """Build the hanging bridge: a strip of springs and film between its two abutments.

    The quad grid on [-L/2, L/2] x [-W/2, W/2] with springs of q on its edges, triangles of T(z) =
    T0 + w z carrying the weight w and the fill's pressure p(z) = gamma z; the two ends fixed at z
    = 0, the rest started on z = -0.05 L (1 - (2x/L)^2).

    Parameters
    ----------
    p : dict
        The scene's parameters: span, width (m), n_span, n_width, q (N/m), w (N/m^2), gamma
        (N/m^3), T0 (N/m).

    Returns
    -------
    Setup
        The net, its mesh and ``data``: ``outer``, the fixed nodes; ``h``, the larger grid spacing
        (m); ``q_edges``, each spring's q (N/m).

    Examples
    --------
    >>> from weingarten import scenes
    >>> from weingarten.scenes import hanging
    >>> p = scenes.get("hanging-bridge").resolve({"n_span": 5, "n_width": 3})
    >>> setup = hanging.build_bridge(p)
    >>> setup.net.n_nodes, len(setup.data["outer"]), setup.data["h"]
    (15, 6, 0.75)
    """
    L, W, n1, n2 = p["span"], p["width"], p["n_span"], p["n_width"]
    m = quad_grid(n1, n2, extent=((-L / 2, L / 2), (-W / 2, W / 2)))
    X = m.nodes
    ends = np.flatnonzero(np.abs(np.abs(X[:, 0]) - L / 2) < 1e-9 * L)
    start = X.copy()
    start[:, 2] = -0.05 * L * (1 - (2 * X[:, 0] / L) ** 2)
    net = Net(
        nodes=start,
        springs=m.edges,
        q=np.full(len(m.edges), p["q"]),
        triangles=m.triangles,
        triangle_weight=p["w"],
        stress_law=StressLaw("own-weight", T0=p["T0"], w=p["w"], z0=0.0),
        pressure_law=PressureLaw("hydrostatic", p0=0.0, gamma=p["gamma"], z0=0.0),
    )
    net.fix(ends)
    return Setup(net, m, {"outer": ends, "h": max(L / (n1 - 1), W / (n2 - 1)), "q_edges": net.q})


def check_bridge(setup, result, p):
    """Hold the relaxed bridge to the checks of :func:`check`, and its fill pressure to p(z).

    One check more: the fill pressure at the crown (the films' pressure law, as the kernels
    evaluate it) is at least 0.9 gamma times the sag.

    Parameters
    ----------
    setup : Setup
        What :func:`build_bridge` returned.
    result : Result
        The relaxation's result.
    p : dict
        The scene's parameters.

    Returns
    -------
    checks : list of Check
        The six checks.
    fields : dict
        Those of :func:`check` and ``cell`` ``p``, the pressure (N/m^2).

    Examples
    --------
    >>> from weingarten import scenes
    >>> from weingarten.scenes import hanging
    >>> run = scenes.run("hanging-bridge", n_span=7, n_width=3)
    >>> checks, fields = hanging.check_bridge(run.setup, run.result, run.params)
    >>> all(c.ok for c in checks), round(checks[-1].value, 2), sorted(fields["cell"])
    (True, 0.94, ['T', 'p', 'sigma_II'])
    """
    checks, fields = check(setup, result, p)
    pt = setup.net.group("films").pressure(result.nodes)  # the law p(z), as the kernels evaluate it
    sag = float(-result.nodes[:, 2].min())
    checks.append(
        Check(
            "fill pressure at the crown / (gamma sag)",
            float(-pt.min()) / (p["gamma"] * sag) if p["gamma"] and sag > 0 else 1.0,
            0.9,
            "p(z) = gamma (z - z0): the fill pushes hardest where the model hangs deepest",
            kind="min",
        )
    )
    fields["cell"]["p"] = pt
    return checks, fields


register(
    Scene(
        "hanging-bridge",
        "Figures 9-10",
        "the inverted hanging bridge: own weight plus a hydrostatic fill pressure",
        {
            "span": Param(3.0, "distance between the abutments (m)"),
            "width": Param(1.0, "width of the vault (m)"),
            "n_span": Param(31, "nodes along the span"),
            "n_width": Param(11, "nodes across"),
            "q": Param(1.0, "tension coefficient (N/m)"),
            "w": Param(
                0.6,
                "own weight per unit area (N/m^2); from about 1 N/m^2 the net principal "
                "stresses turn compressive and the relaxation diverges (no stable equilibrium)",
            ),
            "gamma": Param(1.5, "unit weight of the fill (N/m^3)"),
            "T0": Param(0.0, "film stress at the abutments (N/m)"),
        },
        build_bridge,
        check_bridge,
        {"tol": 1e-12},
        oracle="Newton; (12); tensile net principal stresses",
    )
)
