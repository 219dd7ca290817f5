"""``sliding-vault`` (the principle of Figure 16): a vault of springs sliding on two leaning walls.

A vault of zero-length springs whose two long sides slide on inclined planes (walls leaning out by
``lean`` from the vertical) between two end arches fixed in the vertical planes x = -+L.

The paper: "If a minimal surface or soap film is bounded by a rigid surface, it slides sideways so
that it is normal to the surfaces. If the bounding surface is a sphere or plane, then all directions
are principal curvature directions with no twist. It follows from the Joachimsthal theorem that the
boundary curve ... must be a principal curvature direction" (used for Figure 16).  A sliding node
carries no force in its plane, so the spring leaving it into the net is normal to the plane (to
O(h): the springs along the boundary add the boundary curve's curvature); the net meets the wall at
90 degrees, a constant angle, so by Joachimsthal the boundary is a line of curvature: its geodesic
torsion tau_g = b_12 / sqrt(a_11 a_22) vanishes.  Neither needs the surface to be minimal.

Oracles: the exact discrete equilibrium by a direct sparse solve with the plane constraints (linear:
``weingarten.direct.solve_linear``), the 90-degree meeting angle and tau_g -> 0 on the walls (both
first order under refinement, tests/scenes/test_scenes.py), and, as a control, tau_g clearly
non-zero a quarter of the way across (the coordinate lines are not principal everywhere, so the
small value on the walls is the theorem's and not the net's).

Why not Figure 16 itself: the paper gives no geometry, and a net of zero-length springs held only by
sliding planes has a convex quadratic energy on an affine set whose minimiser is flat or collapsed
(the cross-section shrinks to the walls' common line, or to a straight segment between parallel
walls); the figure's bridge must be held by something the text does not describe.  Here the end
arches are fixed.
"""

from __future__ import annotations

import numpy as np

from weingarten.gallery.nets import quad_grid
from weingarten.measure import grid_forms
from weingarten.scenes.base import Check, Param, Scene, Setup, register
from weingarten.solvers.direct import solve_linear

PARAMS = {
    "n_along": Param(25, "nodes along the vault (x), the two end arches included"),
    "n_across": Param(17, "nodes across the vault (from wall to wall)"),
    "L": Param(1.5, "half length: the end arches stand in the planes x = -+L (m)"),
    "w": Param(1.0, "half span between the walls at the springing line z = 0 (m)"),
    "H": Param(1.0, "rise of the elliptical end arches (m)"),
    "lean": Param(15.0, "lean of the two walls from the vertical, outward at the top (degrees)"),
    "q": Param(1.0, "tension coefficient of every spring (N/m)"),
}


def walls(p):
    """Return the (normal, point) of the two walls y = +w and y = -w (at z = 0), leaning out.

    The walls lean out by p['lean'] degrees from the vertical; their unit normals point into the
    vault and up.

    Parameters
    ----------
    p : dict
        ``lean`` (degrees) and ``w``, the half span at z = 0 (m).

    Returns
    -------
    tuple of tuple
        ((normal, point) of the wall at y = +w, (normal, point) of the wall at y = -w), each a
        numpy.ndarray, shape (3,) (the points in m).

    Examples
    --------
    >>> from weingarten.scenes.sliding import walls
    >>> (nA, pA), (nB, pB) = walls({"lean": 0.0, "w": 1.0})  # vertical walls
    >>> nA.tolist(), pA.tolist(), nB.tolist(), pB.tolist()
    ([0.0, -1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0], [0.0, -1.0, 0.0])
    """
    g = np.radians(p["lean"])
    return (
        (np.array([0.0, -np.cos(g), np.sin(g)]), np.array([0.0, p["w"], 0.0])),
        (np.array([0.0, np.cos(g), np.sin(g)]), np.array([0.0, -p["w"], 0.0])),
    )


def build(p):
    """Build the vault: springs between the fixed end arches, its long sides sliding on the walls.

    The n_along x n_across grid of springs of q over (x, phi) in [-L, L] x [0, pi], started on the
    cylinder (x, w cos phi, H sin phi) (the end arches elliptical); the end arches fixed, the other
    nodes of the two long sides sliding on the walls (:func:`walls`); and the direct sparse solve
    with the plane constraints.

    Parameters
    ----------
    p : dict
        The scene's parameters (``PARAMS``, resolved by ``Scene.resolve``).

    Returns
    -------
    Setup
        The net, its mesh and ``data``: ``idx`` (n_along, n_across), the nodes' grid; ``direct``
        (n, 3), the equilibrium by :func:`weingarten.solvers.direct.solve_linear` (m);
        ``direct_seconds``, its time (s); ``h``, the step of phi, pi / (n_across - 1) (rad).

    Raises
    ------
    ValueError
        When n_along < 7 or n_across < 5, or unless 0 <= lean < 80 degrees and L, w, H, q > 0.

    Examples
    --------
    >>> from weingarten import scenes
    >>> from weingarten.scenes import sliding
    >>> setup = sliding.build(scenes.get("sliding-vault").resolve({"n_along": 7, "n_across": 5}))
    >>> setup.net.n_nodes, setup.data["idx"].shape, round(setup.data["h"], 6)
    (35, (7, 5), 0.785398)
    """
    nu, nv = p["n_along"], p["n_across"]
    if nu < 7 or nv < 5:
        raise ValueError(
            f"sliding-vault: n_along >= 7 and n_across >= 5 are needed, got {nu}, {nv}"
        )
    if not (0.0 <= p["lean"] < 80.0) or min(p["L"], p["w"], p["H"], p["q"]) <= 0:
        raise ValueError("sliding-vault: need 0 <= lean < 80 degrees and L, w, H, q > 0")
    m = quad_grid(nu, nv, extent=((-p["L"], p["L"]), (0.0, np.pi)))
    u, phi = m.uv.T
    net = m.spring_net(p["q"])
    net.nodes[:] = np.stack(
        [u, p["w"] * np.cos(phi), p["H"] * np.sin(phi)], 1
    )  # a cylindrical start
    idx = np.arange(m.n_nodes).reshape(nu, nv)
    net.fix(np.concatenate([idx[0], idx[-1]]))
    (nA, pA), (nB, pB) = walls(p)
    net.slide_on_plane(idx[1:-1, 0], nA, pA).slide_on_plane(idx[1:-1, -1], nB, pB)
    direct = solve_linear(net)
    X_direct, t_direct = direct.nodes, direct.seconds
    return Setup(
        net, m, {"idx": idx, "direct": X_direct, "direct_seconds": t_direct, "h": np.pi / (nv - 1)}
    )


def check(setup, result, p):
    """Hold the relaxed vault to the direct solve, the 90-degree meeting angle and Joachimsthal.

    In the middle half of the vault (away from the fixed arches' corners): the angle between the
    spring leaving each wall node and the wall's normal (O(h)); the geodesic torsion tau_g on the
    walls, extrapolated from the first two cell rows, relative to the largest principal curvature
    there (Joachimsthal: tau_g = 0; O(h)); and, as a control, tau_g a quarter of the way across,
    which must not be small.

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
        The four checks.
    fields : dict
        ``node``: ``z`` (m); ``cell``: ``tau_g`` (1/m), grid_forms' cell (i, j) being quad_grid's
        quad i (n_across - 1) + j.

    Examples
    --------
    >>> from weingarten import scenes
    >>> from weingarten.scenes import sliding
    >>> run = scenes.run("sliding-vault", n_along=9, n_across=7)
    >>> checks, fields = sliding.check(run.setup, run.result, run.params)
    >>> [c.ok for c in checks], fields["cell"]["tau_g"].shape
    ([True, True, True, True], (48,))
    """
    d = setup.data
    X, idx, h = result.nodes, d["idx"], d["h"]
    nu, nv = idx.shape
    size = float(np.abs(d["direct"]).max())
    mid = slice(nu // 4, nu - 1 - nu // 4)  # the middle half, away from the fixed arches' corners
    (nA, _), (nB, _) = walls(p)
    angles = []
    for wall, inner, nrm in ((idx[mid, 0], idx[mid, 1], nA), (idx[mid, -1], idx[mid, -2], nB)):
        s = X[inner] - X[wall]
        angles.append(np.arctan2(np.linalg.norm(np.cross(s, nrm), axis=1), np.abs(s @ nrm)))
    angle = float(np.max(np.concatenate(angles)))
    g = grid_forms(X, idx)
    tau, k1, k2 = g["tau"], g["k1"], g["k2"]
    kscale = float(max(np.abs(k1[mid][:, [0, -1]]).max(), np.abs(k2[mid][:, [0, -1]]).max()))
    # tau_g on the walls, extrapolated from the first two cell rows (distances h/2, 3h/2) to the
    # wall
    tw = np.concatenate(
        [1.5 * tau[mid, 0] - 0.5 * tau[mid, 1], 1.5 * tau[mid, -1] - 0.5 * tau[mid, -2]]
    )
    t_wall = float(np.abs(tw).max()) / kscale
    t_quarter = float(np.abs(tau[mid, (nv - 1) // 4]).max()) / kscale
    checks = [
        Check(
            "max |x - direct sparse solve| / size",
            float(np.abs(X - d["direct"]).max()) / size,
            1e-8,
            "the linear equilibrium with the plane "
            "constraints, by a sparse LU in reduced coordinates",
        ),
        Check(
            "max angle(spring off the wall, wall normal)",
            angle,
            0.3 * h,
            "the film meets a rigid plane at 90 degrees (no "
            "force in the plane at a sliding node); O(h)",
        ),
        Check(
            "max |tau_g| / |kappa| on the walls",
            t_wall,
            3.0 * h,
            "Joachimsthal: a curve meeting a plane at a constant "
            "angle is a line of curvature, tau_g = 0; O(h)",
        ),
        Check(
            "max |tau_g| / |kappa| a quarter across",
            t_quarter,
            0.3,
            "control: the coordinate lines are not principal "
            "everywhere (tau_g is not small inside)",
            kind="min",
        ),
    ]
    # grid_forms' cell (i, j) is quad_grid's quad i (n_across - 1) + j
    return checks, {"node": {"z": X[:, 2]}, "cell": {"tau_g": tau.ravel()}}


register(
    Scene(
        "sliding-vault",
        "Figure 16 (its principle: Joachimsthal)",
        "zero-length springs between fixed end arches, their long sides sliding on leaning walls: "
        "the walls are met at 90 degrees and the boundaries are lines of curvature",
        PARAMS,
        build,
        check,
        {"tol": 1e-12},
        oracle="direct solve with plane constraints; Joachimsthal tau_g = 0",
    )
)
