"""The design problems the tests, the benchmark and the report share.

- :func:`arch`: Liew's arch (Structures 28 (2020); Pastrana et al., CMAME 458 (2026), Appendix A.1,
  jax_fdm's test_arch_benchmark): span d (m), a uniform load rho (N/m) lumped on the nodes, one
  shared force density.
- :func:`fit_problem`: a springs-only grid relaxed with random q, whose shape is the target of a
  shape fit.
- :func:`arch_study`: the arch's optimum for several numbers of vertices against the closed forms.
"""

from __future__ import annotations

import time

import numpy as np

from weingarten import closed_forms as cf
from weingarten import scenes
from weingarten._generated.closed_forms import sphere_pressure
from weingarten.design import goals as G
from weingarten.design import parameters as P
from weingarten.design.alignment import Alignment, angles
from weingarten.design.equilibrium import solve
from weingarten.design.linear_weingarten import form_find_linear_weingarten
from weingarten.design.optimise import optimise
from weingarten.elements.folds import folds_from_triangles
from weingarten.gallery.nets import disk_film, equilateral_disk, icosphere, quad_grid
from weingarten.io.meshes import boundary, unique_edges
from weingarten.measure import curvature, invariants, triangle_stress
from weingarten.net import Net
from weingarten.scenes.films import cap_radius
from weingarten.solvers.relax import relax

SPAN, RHO = 10.0, 1.0


def arch(
    nv: int, lumping: str = "consistent", q0: float = -10.0, d: float = SPAN, rho: float = RHO
) -> Net:
    """Return Liew's arch: nv nodes over a span in the plane y = 0, the ends held.

    The nodes start evenly on the line z = 0, every node is held in y, and the springs join
    neighbours with one force density q0 to start.

    Parameters
    ----------
    nv : int
        The number of nodes.
    lumping : {"consistent", "jax_fdm"}, default "consistent"
        How the uniform load rho is lumped: ``"consistent"``, rho d/(nv - 1) (N, downwards) on
        each interior node (the uniform load's share); ``"jax_fdm"``, rho d/nv on every node (as
        jax_fdm's test: the supports' share goes to the reactions, the interior carries
        (nv - 2)/nv).
    q0 : float, default -10.0
        The force density of every spring to start (N/m; negative: compression).
    d : float, default SPAN (10 m)
        The span (m).
    rho : float, default RHO (1 N/m)
        The load per unit span (N/m).

    Returns
    -------
    weingarten.net.Net
        The arch.

    Raises
    ------
    ValueError
        If ``lumping`` is neither ``"consistent"`` nor ``"jax_fdm"``.

    Examples
    --------
    >>> from weingarten.gallery.design_cases import arch
    >>> net = arch(5)
    >>> net.nodes[:, 0].tolist(), net.loads[:, 2].tolist(), net.q.tolist()
    ([-5.0, -2.5, 0.0, 2.5, 5.0], [0.0, -2.5, -2.5, -2.5, 0.0], [-10.0, -10.0, -10.0, -10.0])
    >>> arch(5, "jax_fdm").loads[:, 2].tolist()
    [-2.0, -2.0, -2.0, -2.0, -2.0]
    """
    if lumping not in ("consistent", "jax_fdm"):
        raise ValueError(f"arch: lumping is 'consistent' or 'jax_fdm', not {lumping!r}")
    x = np.linspace(-d / 2, d / 2, nv)
    loads = np.zeros((nv, 3))
    loads[1:-1, 2] = -rho * d / (nv - 1)
    if lumping == "jax_fdm":
        loads[:, 2] = -rho * d / nv
    fixed = np.zeros((nv, 3), bool)
    fixed[[0, -1]] = True
    fixed[:, 1] = True
    return Net(
        np.stack([x, 0 * x, 0 * x], 1),
        fixed=fixed,
        loads=loads,
        springs=np.stack([np.arange(nv - 1), np.arange(1, nv)], 1),
        q=q0,
    )


def optimise_arch(nv: int, lumping: str = "consistent", **kw):
    """Optimise the arch's load path over one shared force density q in [-1000, -1e-3] N/m.

    Parameters
    ----------
    nv : int
        The arch's number of nodes (:func:`arch`).
    lumping : {"consistent", "jax_fdm"}, default "consistent"
        The load's lumping (:func:`arch`).
    **kw
        Options of :func:`~weingarten.design.optimise.optimise` (``method``, ``tol``,
        ``max_iterations``, ...).

    Returns
    -------
    result : weingarten.design.optimise.DesignResult
        The optimiser's result (the least load path, q, the optimised net and nodes).
    rise : float
        The optimised arch's rise, the largest |z| of its nodes (m).

    Examples
    --------
    >>> from weingarten.gallery.design_cases import optimise_arch
    >>> result, rise = optimise_arch(5)
    >>> bool(result.success), round(float(result.theta[0]), 6), round(rise, 6)
    (True, -1.118034, 4.472136)
    """
    r = optimise(
        arch(nv, lumping),
        [P.force_densities(groups="shared", lower=-1000.0, upper=-1e-3)],
        [G.load_path()],
        **kw,
    )
    return r, float(np.abs(r.nodes[:, 2]).max())


def arch_study(nvs=(5, 11, 21, 41, 81, 161), lumpings=("consistent", "jax_fdm")) -> list[dict]:
    """Optimise the arch for several numbers of nodes and compare with the closed forms.

    Each arch is optimised by :func:`optimise_arch` (``tol=1e-12``); the continuum optimum has
    the rise sqrt(3) d/4 and the load path rho d^2/sqrt(3); the exact discrete optimum is that
    of ``derivations/design.py`` (:mod:`weingarten.closed_forms`).

    Parameters
    ----------
    nvs : sequence of int, default (5, 11, 21, 41, 81, 161)
        The numbers of nodes.
    lumpings : sequence of str, default ("consistent", "jax_fdm")
        The load's lumpings (:func:`arch`).

    Returns
    -------
    list of dict
        One record per (nv, lumping): ``nv``, ``lumping``, ``rise`` (m), ``load_path`` (N m),
        their relative errors against the continuum (``rise_error``, ``load_path_error``) and
        against the exact discrete optimum (``rise_vs_discrete``, ``load_path_vs_discrete``),
        ``q`` (N/m) and ``q_vs_discrete``, ``iterations``, ``solves``, ``seconds`` (s),
        ``success`` and the optimiser's ``history``.

    Examples
    --------
    >>> from weingarten.gallery.design_cases import arch_study
    >>> row = arch_study(nvs=(5,), lumpings=("consistent",))[0]
    >>> row["nv"], round(row["rise"], 6), round(float(row["rise_error"]), 6)
    (5, 4.472136, 0.032796)
    >>> abs(row["rise_vs_discrete"]) < 1e-9, abs(row["load_path_vs_discrete"]) < 1e-9
    (True, True)
    """
    rows = []
    for nv in nvs:
        for lumping in lumpings:
            t = time.perf_counter()
            r, rise = optimise_arch(int(nv), lumping, tol=1e-12)
            sec = time.perf_counter() - t
            N = nv - 1
            Pn = RHO * SPAN / (N if lumping == "consistent" else nv)
            exact_rise = cf.arch_rise_even(N, SPAN) if N % 2 == 0 else cf.arch_rise_odd(N, SPAN)
            rows.append(
                {
                    "nv": int(nv),
                    "lumping": lumping,
                    "rise": rise,
                    "load_path": r.objective,
                    "rise_error": rise / (np.sqrt(3) * SPAN / 4) - 1,
                    "load_path_error": r.objective / (RHO * SPAN**2 / np.sqrt(3)) - 1,
                    "rise_vs_discrete": rise / exact_rise - 1,
                    "load_path_vs_discrete": r.objective / cf.arch_optimum_load_path(N, Pn, SPAN)
                    - 1,
                    "q": float(r.theta[0]),
                    "q_vs_discrete": -r.theta[0] / cf.arch_optimum_Q(N, Pn, SPAN) - 1,
                    "iterations": r.iterations,
                    "solves": r.solves,
                    "seconds": sec,
                    "success": r.success,
                    "history": {k: np.asarray(v).tolist() for k, v in r.history.items()},
                }
            )
    return rows


def fit_problem(n: int, seed: int = 4):
    """Return a shape fit's problem: a springs-only grid relaxed with random q, and its shape.

    The n x n grid on [-1, 1]^2 (m) has its rim held on z = x^2 - y^2 and a load of -0.2 N (z) on
    each node (the held nodes' go to the reactions); it is solved with q drawn uniformly in
    [0.5, 2] N/m, and that shape is the target.

    Parameters
    ----------
    n : int
        The nodes per side.
    seed : int, default 4
        The seed of :func:`numpy.random.default_rng` for q.

    Returns
    -------
    net : weingarten.net.Net
        The net to fit: q = 1 N/m on the springs that act on a free node, the true q on the others.
    target : numpy.ndarray, shape (n^2, 3)
        The target shape (m).
    q_true : numpy.ndarray, shape (s,)
        The true force densities (N/m).
    active : numpy.ndarray, shape (k,)
        The indices of the springs that act on a free node.

    Examples
    --------
    >>> from weingarten.gallery.design_cases import fit_problem
    >>> net, target, q_true, active = fit_problem(4)
    >>> target.shape, q_true.shape, active.shape, bool((net.q[active] == 1).all())
    ((16, 3), (24,), (12,), True)
    """
    rng = np.random.default_rng(seed)
    m = quad_grid(n, n)
    X = m.nodes.copy()
    X[m.boundary, 2] = X[m.boundary, 0] ** 2 - X[m.boundary, 1] ** 2
    net = Net(X, springs=m.edges, q=rng.uniform(0.5, 2.0, len(m.edges))).fix(m.boundary)
    net.loads[:, 2] = -0.2
    Xt = solve(net).X.copy()
    held = net.fixed.all(axis=1)
    act = np.flatnonzero(~(held[net.springs[:, 0]] & held[net.springs[:, 1]]))
    qt = net.q.copy()
    net.q[act] = 1.0
    return net, Xt, qt, act


def saddle_net(n: int = 13, c: float = 0.3, T: float = 0.5, q: float = 1.0) -> Net:
    """Return a doubly-curved (anticlastic) spring-and-film net on a hyperbolic paraboloid.

    The n x n grid on the square [-1, 1]^2 (m), each quad split along one diagonal, a spring on
    every triangle edge and film triangles; every node starts on z = c (x^2 - y^2) and the rim
    is held there.  The diagonal springs all run one way, so the springs' stress directions start
    off the curvature directions (which run along x and y at the centre).

    Parameters
    ----------
    n : int, default 13
        The nodes per side.
    c : float, default 0.3
        The paraboloid's coefficient (1/m).
    T : float, default 0.5
        The film triangles' isotropic stress (N/m).
    q : float, default 1.0
        The springs' force density (N/m).

    Returns
    -------
    weingarten.net.Net
        The net, its rim held.

    Examples
    --------
    >>> from weingarten.gallery.design_cases import saddle_net
    >>> net = saddle_net(3)
    >>> net.n_nodes, len(net.springs), len(net.triangles), int(net.fixed.all(axis=1).sum())
    (9, 16, 8, 8)
    >>> net.nodes[:, 2].round(6).tolist()
    [0.0, 0.3, 0.0, -0.3, 0.0, -0.3, 0.0, 0.3, 0.0]
    """
    g = quad_grid(n, n)
    X = g.nodes.copy()
    X[:, 2] = c * (X[:, 0] ** 2 - X[:, 1] ** 2)
    e = unique_edges([list(t) for t in g.triangles])
    net = Net(nodes=X, springs=e, q=q, triangles=g.triangles, triangle_stress=T)
    net.fix(g.boundary)
    return net


ALIGNMENT_CASES = {
    "hanging-shell": "the paper's hanging shell (Figures 1-5): springs and film triangles of T(z)",
    "saddle": "a doubly-curved anticlastic spring-and-film "
    "net (saddle_net): springs and triangles of T",
}


def alignment_study(
    n: int = 13,
    openings: int = 2,
    iterations: int = 150,
    bounds=(0.5, 2.0),
    case: str = "hanging-shell",
) -> dict:
    """Align the springs' stress directions with the curvature directions.

    The paper's closing question: the springs' q (each spring its own, within ``bounds`` times
    q0) are adjusted (L-BFGS-B) so that the principal stress directions of the springs (the
    total stress's: T is isotropic) follow the principal curvature directions, on ``case``.

    Parameters
    ----------
    n : int, default 13
        The grid's nodes per side.
    openings : int, default 2
        The hanging-shell scene's circular openings with free rims, 0, 2 or 4 (0 for the
        saddle).
    iterations : int, default 150
        The optimiser's largest number of iterations.
    bounds : tuple of float, default (0.5, 2.0)
        The bounds of each q, as multiples of the starting q0.
    case : str, default "hanging-shell"
        One of :data:`ALIGNMENT_CASES`: the hanging-shell scene with ``openings``, or
        :func:`saddle_net` (``"saddle"``).

    Returns
    -------
    dict
        The run (``case``, ``n``, ``openings``, ``nodes``, ``springs``, ``triangles``,
        ``seconds``, ``iterations``, ``message``, ``history``, ``bounds``), the shapes
        (``X_before``, ``X_after``, m) and their change (``sag``, ``height_change``,
        ``plan_change``, m), q (``q_before``, ``q_after``, N/m), ``tris`` and ``springs_index``;
        ``"before"`` and ``"after"``: per triangle the angle ``phi`` (rad; NaN where a direction
        is undefined), ``area``, ``triangles``, the count ``undefined``, the area-weighted mean,
        90th percentile and largest angle (``mean_deg``, ``p90_deg``, ``max_deg``, degrees), the
        ranges of the mean ``M`` and product ``P`` of the total principal stresses ((12)) and the
        springs' ``anisotropy``; ``"worst"``: where the largest 5 % of the angles stay (the
        shares within 1.5 spacings of a held node, of a free rim, of either, their median
        anisotropy; for the saddle the share on its straight line x + y = 0).

    Raises
    ------
    ValueError
        If ``case`` is not one of :data:`ALIGNMENT_CASES`.

    Examples
    --------
    >>> from weingarten.gallery.design_cases import alignment_study
    >>> out = alignment_study(n=5, iterations=1, case="saddle")
    >>> out["nodes"], out["iterations"], out["after"]["mean_deg"] < out["before"]["mean_deg"]
    (25, 1, True)
    """
    if case == "hanging-shell":
        sc = scenes.get("hanging-shell")
        p = {k: v.default for k, v in sc.params.items()}
        p.update(n=n, openings=openings)
        net = sc.build(p).net
        q0 = float(p["q"])
    elif case == "saddle":
        net = saddle_net(n)
        openings = 0
        q0 = float(net.q[0])
    else:
        raise ValueError(
            f"alignment_study: case is one of {', '.join(ALIGNMENT_CASES)}, not {case!r}"
        )
    eq0 = solve(net)
    t = time.perf_counter()
    r = optimise(
        net,
        [P.force_densities(lower=bounds[0] * q0, upper=bounds[1] * q0)],
        [G.Target(Alignment(), 1.0, "alignment", 0.0)],
        method="L-BFGS-B",
        max_iterations=iterations,
    )
    sec = time.perf_counter() - t
    out = {
        "case": case,
        "n": n,
        "openings": openings,
        "nodes": net.n_nodes,
        "springs": len(net.springs),
        "triangles": len(net.triangles),
        "seconds": sec,
        "iterations": r.iterations,
        "message": r.message,
        "history": {k: np.asarray(v).tolist() for k, v in r.history.items()},
        "bounds": list(bounds),
        "X_before": eq0.X,
        "X_after": r.nodes,
        "q_before": net.q.copy(),
        "q_after": r.net.q.copy(),
        "tris": net.triangles,
        "springs_index": net.springs,
        "sag": float(np.ptp(eq0.X[:, 2])),
        "height_change": float(np.abs(r.nodes[:, 2] - eq0.X[:, 2]).max()),
        "plan_change": float(np.linalg.norm(r.nodes[:, :2] - eq0.X[:, :2], axis=1).max()),
    }
    # where the largest angles stay: the share of the worst 5 % (by angle) within 1.5 spacings of a
    # held node, and of a free rim (an opening's edge: boundary nodes that are not held)
    h = 2.0 / (n - 1)
    held = np.flatnonzero(net.fixed.all(axis=1))
    rim = np.setdiff1d(boundary(net.triangles), held)
    for key, X, q, e in (("before", eq0.X, net.q, eq0), ("after", r.nodes, r.net.q, r.equilibrium)):
        a = angles(X, net.triangles, net.springs, q)
        T = e.net.group("films").stress(X)
        M, Pp = invariants(triangle_stress(X, net.triangles, net.springs, q, T=T))
        Ms, Ps = invariants(triangle_stress(X, net.triangles, net.springs, q))
        aniso = np.sqrt(np.maximum(Ms * Ms - Ps, 0.0)) / np.abs(
            Ms
        )  # (s1 - s2)/(s1 + s2) of the springs'
        ok = ~np.isnan(a["phi"])
        out[key] = {
            "phi": a["phi"],
            "area": a["area"],
            "triangles": a["triangles"],
            "undefined": int(a["undefined"].sum()),
            "mean_deg": float(
                np.degrees(np.sum(a["phi"][ok] * a["area"][ok]) / a["area"][ok].sum())
            ),
            "p90_deg": float(np.degrees(np.nanpercentile(a["phi"], 90))),
            "max_deg": float(np.degrees(np.nanmax(a["phi"]))),
            "M": (float(M.min()), float(M.max())),
            "P": (float(Pp.min()), float(Pp.max())),
            "anisotropy": aniso[a["triangles"]],
        }
    a = out["after"]
    phi = np.nan_to_num(a["phi"], nan=-1.0)
    worst = a["triangles"][phi >= np.quantile(phi[phi >= 0], 0.95)]
    cen = r.nodes[net.triangles[worst]].mean(axis=1)[:, :2]

    def near(nodes):
        if not len(nodes):
            return np.zeros(len(cen), bool)
        d = np.linalg.norm(cen[:, None, :] - r.nodes[nodes][None, :, :2], axis=2).min(axis=1)
        return d <= 1.5 * h

    sel = phi >= np.quantile(phi[phi >= 0], 0.95)
    out["worst"] = {
        "count": int(len(worst)),
        "near_held": float(near(held).mean()),
        "near_rim": float(near(rim).mean()),
        "near_either": float((near(held) | near(rim)).mean()),
        "anisotropy": float(np.median(a["anisotropy"][sel])),
        "anisotropy_all": float(np.median(a["anisotropy"])),
    }
    if (
        case == "saddle"
    ):  # the share of the worst on the hyperbolic paraboloid's straight line x + y = 0
        out["worst"]["on_ruling"] = float((np.abs(cen[:, 0] + cen[:, 1]) <= 0.5 * h).mean())
    return out


def skew_map(P):
    """Map the plan of the patch without symmetry: (x, y) -> (x + 0.2 y^2, y + 0.15 x^2 + 0.1 x y).

    On the unit disk its Jacobian determinant stays above 0.7, so the mesh stays valid and smooth.

    Parameters
    ----------
    P : numpy.ndarray, shape (n, 2) or (n, 3)
        The points (m); only x and y are read.

    Returns
    -------
    numpy.ndarray, shape (n, 2)
        The mapped plan positions (m).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.gallery.design_cases import skew_map
    >>> skew_map(np.array([[0, 0], [1, 0], [0, 1.0]])).tolist()
    [[0.0, 0.0], [1.0, 0.15], [0.2, 1.0]]
    """
    x, y = P[:, 0], P[:, 1]
    return np.stack([x + 0.2 * y * y, y + 0.15 * x * x + 0.1 * x * y], 1)


def skew_rim_height(P):
    """Return the held rim's heights of the patch without symmetry: a tilted, twisted curve.

    z = 0.1 x - 0.15 y^2 + 0.1 x y.

    Parameters
    ----------
    P : numpy.ndarray, shape (n, 2) or (n, 3)
        The points (m); only x and y are read.

    Returns
    -------
    numpy.ndarray, shape (n,)
        The heights (m).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.gallery.design_cases import skew_rim_height
    >>> skew_rim_height(np.array([[0, 0], [1, 0], [0, 1.0]])).tolist()
    [0.0, 0.1, -0.15]
    """
    x, y = P[:, 0], P[:, 1]
    return 0.1 * x - 0.15 * y * y + 0.1 * x * y


LINEAR_WEINGARTEN_T, LINEAR_WEINGARTEN_S, LINEAR_WEINGARTEN_P = (
    1.0,
    0.1,
    0.8,
)  # the weingarten-patch scene's defaults (N/m, N, N/m^2)


def linear_weingarten_patch(
    rings: int,
    boundary: str = "cap",
    T=LINEAR_WEINGARTEN_T,
    S=LINEAR_WEINGARTEN_S,
    p=LINEAR_WEINGARTEN_P,
):
    """Return the linear Weingarten patch (Appendix D): a disk of triangles, folds and pressure.

    A disk of radius 1 m (before any mapping) with triangles of stress T and pressure p, folds of
    tension S on its interior edges and its rim held.  ``"cap"``: the equilateral disk
    (:func:`~weingarten.gallery.nets.equilateral_disk`), the rim held on the spherical cap of
    2TH + 2SK + p = 0 (the weingarten-patch scene's mesh and start: the free nodes half way up).
    ``"skew"``: the concentric-ring disk (:func:`~weingarten.gallery.nets.disk_film`, a round
    rim: a jagged one would put corner singularities into a rim that is not on a solution)
    mapped by :func:`skew_map`, the rim held at :func:`skew_rim_height` and the free nodes
    starting on that function (no symmetry, no closed form).

    Parameters
    ----------
    rings : int
        The disk's rings (:func:`~weingarten.gallery.nets.equilateral_disk`,
        :func:`~weingarten.gallery.nets.disk_film`).
    boundary : {"cap", "skew"}, default "cap"
        The rim and start.
    T : float, default LINEAR_WEINGARTEN_T (1 N/m)
        The triangles' isotropic stress (N/m).
    S : float, default LINEAR_WEINGARTEN_S (0.1 N)
        The folds' tension (N).
    p : float, default LINEAR_WEINGARTEN_P (0.8 N/m^2)
        The pressure (N/m^2).

    Returns
    -------
    net : weingarten.net.Net
        The patch, its rim held.
    mesh : weingarten.gallery.nets.Mesh
        The disk's mesh.
    exact : numpy.ndarray, shape (n,) or None
        For ``"cap"``, the cap's height at each node (m); None for ``"skew"``.

    Raises
    ------
    ValueError
        If ``boundary`` is neither ``"cap"`` nor ``"skew"``.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.gallery.design_cases import linear_weingarten_patch
    >>> net, mesh, exact = linear_weingarten_patch(2)
    >>> net.n_nodes, len(net.folds), float(net.fold_S[0])
    (19, 30, 0.1)
    >>> free = mesh.interior()
    >>> bool(np.allclose(net.nodes[free, 2], exact[free] / 2))
    True
    >>> linear_weingarten_patch(2, "skew")[2] is None
    True
    """
    if boundary not in ("cap", "skew"):
        raise ValueError(f"linear_weingarten_patch: boundary is 'cap' or 'skew', not {boundary!r}")
    exact = None
    if boundary == "cap":
        m = equilateral_disk(rings, 1.0)
        X = m.nodes.copy()
        R = cap_radius(T, S, p)
        r2 = X[:, 0] ** 2 + X[:, 1] ** 2
        exact = np.sqrt(R * R - r2) - np.sqrt(R * R - 1.0)
        X[:, 2] = 0.5 * exact
        X[m.boundary, 2] = exact[m.boundary]
    else:
        m = disk_film(rings, 1.0)
        X = m.nodes.copy()
        X[:, :2] = skew_map(X)
        X[:, 2] = skew_rim_height(X)
    net = Net(nodes=X, triangles=m.triangles, triangle_stress=T, triangle_pressure=p)
    f = folds_from_triangles(m.triangles)
    net.folds, net.fold_S = f, np.full(len(f), S)
    net.fix(m.boundary)
    return net, m, exact


def linear_weingarten_study(
    rings=(4, 8, 16),
    boundaries=("cap", "skew"),
    T=LINEAR_WEINGARTEN_T,
    S=LINEAR_WEINGARTEN_S,
    p=LINEAR_WEINGARTEN_P,
    tol=1e-11,
) -> list[dict]:
    """Compare the two ways of Appendix D's form-finding on each patch and grid.

    The two: the fold-element relaxation (triangles T, folds S, pressure p) and
    :func:`~weingarten.design.linear_weingarten.form_find_linear_weingarten` (the residual of
    2TH + 2SK + p minimised over the heights), both from :func:`linear_weingarten_patch`'s start.
    The relaxed nodes slide along the surface, so the optimised surface is interpolated
    (Clough-Tocher) at their plan positions for the height difference; both shapes' interior
    residual is measured the same independent way (2-ring quadric fits,
    :func:`weingarten.measure.curvature`, the scene's check) away from the nodes within 2 edges
    of the rim.

    Where the relaxation with the nodes' full force balance does not converge (on the skew patch it
    stalls: off a symmetric layout the nodes drift along the surface, whose triangles of isotropic
    stress and folds give their tangential motion next to no stiffness), the free nodes are
    regularised (:meth:`~weingarten.net.Net.regularise_film`: they move along their normals, the
    surface is unchanged) and the row says so, with the stalled run's reason.

    Parameters
    ----------
    rings : sequence of int, default (4, 8, 16)
        The disks' rings (:func:`linear_weingarten_patch`); enough for nodes more than 2 edges
        from the rim, where the residuals are measured (3 or more).
    boundaries : sequence of str, default ("cap", "skew")
        The patches (:func:`linear_weingarten_patch`).
    T : float, default LINEAR_WEINGARTEN_T (1 N/m)
        The triangles' isotropic stress (N/m).
    S : float, default LINEAR_WEINGARTEN_S (0.1 N)
        The folds' tension (N).
    p : float, default LINEAR_WEINGARTEN_P (0.8 N/m^2)
        The pressure (N/m^2).
    tol : float, default 1e-11
        The relaxation's tolerance.

    Returns
    -------
    list of dict
        One row per (boundary, rings): ``boundary``, ``rings``, ``h`` (m), ``nodes``; the
        largest height difference between the two (``difference``, m); the relaxation's
        ``relax_seconds``, ``relax_iterations``, ``relax_regularised``, the full balance's
        stop reason ``relax_full_balance`` and ``relax_residual``; the form-finding's
        ``lw_seconds``, ``lw_iterations``, ``lw_own_residual``; for each (``relax_``, ``lw_``)
        the largest and median interior residual of (D4) relative to p (``*_residual_D4``,
        ``*_residual_D4_median``) and, for the cap, ``*_error``, the largest distance to the
        cap's sphere (m).

    Raises
    ------
    RuntimeError
        If the relaxation does not converge even with the free nodes regularised.

    Examples
    --------
    >>> from weingarten.gallery.design_cases import linear_weingarten_study
    >>> row = linear_weingarten_study(rings=(3,), boundaries=("cap",), tol=1e-8)[0]
    >>> row["nodes"], row["relax_regularised"], row["difference"] < 1e-3
    (37, False, True)
    >>> row["relax_error"] < 1e-3, row["lw_error"] < 1e-3
    (True, True)
    """
    from scipy.interpolate import CloughTocher2DInterpolator

    rows = []
    for b in boundaries:
        for r in rings:
            net, m, exact = linear_weingarten_patch(r, b, T, S, p)
            start = net.nodes.copy()
            t0 = time.perf_counter()
            rel = relax(net, tol=tol)
            t_relax = time.perf_counter() - t0
            full = rel
            if (
                not rel.converged
            ):  # the full tangential balance of triangles and folds: see the note above
                net.regularise_film(np.setdiff1d(np.arange(net.n_nodes), m.boundary))
                t0 = time.perf_counter()
                rel = relax(net, tol=tol)
                t_relax = time.perf_counter() - t0
                if not rel.converged:
                    raise RuntimeError(
                        f"linear_weingarten_study: the fold relaxation of the {b} patch at {r} "
                        f"rings: {rel.reason}"
                    )
            opt = form_find_linear_weingarten(start, m.triangles, m.boundary, T, S, p)
            Xr, Xo = rel.nodes, opt.nodes
            zi = CloughTocher2DInterpolator(Xo[:, :2], Xo[:, 2])(Xr[:, :2])
            inner = ~m.near_boundary(2)
            row = {
                "boundary": b,
                "rings": r,
                "h": 1.0 / r,
                "nodes": len(Xr),
                "difference": float(np.nanmax(np.abs(Xr[:, 2] - zi))),
                "relax_seconds": t_relax,
                "relax_iterations": int(rel.iterations),
                "relax_regularised": full is not rel,
                "relax_full_balance": full.reason,
                "relax_residual": float(rel.residual),
                "lw_seconds": opt.seconds,
                "lw_iterations": opt.iterations,
                "lw_own_residual": opt.max_residual,
            }
            for name, X in (("relax", Xr), ("lw", Xo)):
                c = curvature(X, m.triangles)
                res = 2 * T * c["H"] + 2 * S * c["K"] + p
                row[f"{name}_residual_D4"] = float(np.nanmax(np.abs(res[inner]))) / p
                row[f"{name}_residual_D4_median"] = float(np.nanmedian(np.abs(res[inner]))) / p
                if exact is not None:
                    R = cap_radius(T, S, p)
                    centre = np.array([0.0, 0.0, -np.sqrt(R * R - 1.0)])
                    row[f"{name}_error"] = float(
                        np.abs(np.linalg.norm(X - centre, axis=1) - R).max()
                    )
            rows.append(row)
    return rows


def linear_weingarten_sphere_study(
    subdivisions=(1, 2, 3, 4),
    relax_up_to: int = 2,
    T: float = 1.0,
    S: float = 0.05,
    R0: float = 1.0,
) -> list[dict]:
    """Compare the pressure of Appendix D's closed surface at a prescribed volume with (D4).

    The surface is the weingarten-sphere scene's, of volume 4/3 pi R0^3.  The pressure p found by
    :func:`~weingarten.design.linear_weingarten.form_find_linear_weingarten` (the nodes moving
    along their radii
    from a smooth start r = R0 (1 + 0.05 (x y + z^2)/R0^2): a random start of a fixed amplitude
    is rough on a fine mesh, and from it Newton finds buckled roots) is compared with (D4)'s
    2T/R - 2S/R^2 at the mean radius R, and, up to ``relax_up_to`` subdivisions (from 3 the
    relaxation's pure film mesh degenerates), so is the scene's fold relaxation.

    Parameters
    ----------
    subdivisions : sequence of int, default (1, 2, 3, 4)
        The icospheres' subdivisions (:func:`~weingarten.gallery.nets.icosphere`).
    relax_up_to : int, default 2
        The finest subdivision at which the scene's relaxation also runs.
    T : float, default 1.0
        The triangles' isotropic stress (N/m).
    S : float, default 0.05
        The folds' tension (N).
    R0 : float, default 1.0
        The radius of the prescribed volume (m).

    Returns
    -------
    list of dict
        One row per subdivision: ``subdivisions``, ``nodes``, ``h``; the form-finding's
        ``lw_pressure`` (N/m^2), its relative error against (D4) ``lw_error``, ``lw_roundness``
        (the radii's range over their mean), ``lw_iterations``, ``lw_seconds`` and
        ``lw_own_residual``; up to ``relax_up_to``, also the relaxation's ``relax_pressure``,
        ``relax_error``, ``relax_seconds``, ``relax_iterations`` and ``difference`` (the relative
        difference of the two pressures).

    Examples
    --------
    >>> from weingarten.gallery.design_cases import linear_weingarten_sphere_study
    >>> row = linear_weingarten_sphere_study(subdivisions=(1,), relax_up_to=0)[0]
    >>> row["nodes"], round(row["lw_pressure"], 3), round(row["lw_error"], 3)
    (42, 1.982, 0.089)
    """
    V0 = 4.0 / 3.0 * np.pi * R0**3
    rows = []
    for sub in subdivisions:
        m = icosphere(sub, R0)
        u = m.nodes / np.linalg.norm(m.nodes, axis=1)[:, None]
        X = m.nodes * (1 + 0.05 * (u[:, 0] * u[:, 1] + u[:, 2] ** 2))[:, None]
        o = form_find_linear_weingarten(
            X, m.triangles, np.zeros(len(X), bool), T, S, 1.0, directions=u, volume=V0
        )
        rad = np.linalg.norm(o.nodes, axis=1)
        R = float(rad.mean())
        row = {
            "subdivisions": sub,
            "nodes": len(X),
            "h": 2.0**-sub,
            "lw_pressure": o.pressure,
            "lw_error": abs(o.pressure - sphere_pressure(R, T, S)) / sphere_pressure(R, T, S),
            "lw_roundness": float(np.ptp(rad)) / R,
            "lw_iterations": o.iterations,
            "lw_seconds": o.seconds,
            "lw_own_residual": o.max_residual,
        }
        if sub <= relax_up_to:
            run = scenes.run("weingarten-sphere", subdivisions=sub, T=T, S=S, R0=R0)
            Xr = run.result.nodes
            rr = np.linalg.norm(Xr - Xr.mean(axis=0), axis=1)
            pr = float(run.result.pressure)
            row.update(
                relax_pressure=pr,
                relax_error=abs(pr - sphere_pressure(rr.mean(), T, S))
                / sphere_pressure(rr.mean(), T, S),
                relax_seconds=run.seconds,
                relax_iterations=int(run.result.iterations),
                difference=abs(pr - o.pressure) / abs(pr),
            )
        rows.append(row)
    return rows
