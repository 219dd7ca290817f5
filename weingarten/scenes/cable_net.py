"""``cable-net`` (Figure 17): a prestressed cable net of constant tension coefficients.

A square grid of cables (q1 along x, q2 along y) inside a circle of radius a, its rim nodes fixed on
the saddle ring z = c (x^2 - y^2) / a and, optionally, a point load at the centre.

Constant tension coefficients make the net linear (the force density method) and separate it by
coordinate, so: the relaxed positions equal a direct sparse solve (weingarten.direct.solve_linear);
the plan (x, y) equals the relaxed plan of the same net with the ring projected onto z = 0 (claim
zls-projection: a constant-tension-coefficient member projected onto a plane keeps its q); and every
quadrilateral cell has the principal-stress product P = q1 q2 (the discrete P = k^2, claim
discrete-zls-cell-product with unequal families).
"""

from __future__ import annotations

import numpy as np

from weingarten.gallery.nets import quad_grid
from weingarten.measure import invariants
from weingarten.scenes.base import Check, Param, Scene, Setup, register
from weingarten.solvers.direct import solve_linear
from weingarten.solvers.relax import relax

PARAMS = {
    "n": Param(31, "grid nodes across the diameter"),
    "a": Param(1.0, "ring radius (m)"),
    "c": Param(0.3, "saddle ring z = c (x^2 - y^2) / a (m)"),
    "q1": Param(1.0, "tension coefficient of the x cables (N/m)"),
    "q2": Param(2.5, "tension coefficient of the y cables (N/m)"),
    "load": Param(0.0, "downward point load at the node nearest the centre (N)"),
}


def _net(p, plan=False):
    a = p["a"]
    m = quad_grid(
        p["n"],
        p["n"],
        extent=((-a, a), (-a, a)),
        holes=[lambda x, y: x * x + y * y > a * a * (1 + 1e-12)],
    )
    q = np.where(m.family == 0, p["q1"], p["q2"])
    net = m.spring_net(q)
    rim = m.boundary
    if not plan:
        net.nodes[rim, 2] = p["c"] * (net.nodes[rim, 0] ** 2 - net.nodes[rim, 1] ** 2) / a
    inner = np.ones(m.n_nodes, bool)
    inner[rim] = False
    net.nodes[inner, :2] *= 0.8  # a wrong start inside the ring
    net.fix(rim)
    centre = int(np.argmin(np.linalg.norm(m.nodes[:, :2], axis=1)))
    if p["load"] and not plan:
        net.loads[centre, 2] = -p["load"]
    return m, net


def build(p):
    """Build the cable net in its saddle ring, and its direct sparse solve.

    The grid's nodes inside the circle of radius a, the x cables of q1 and the y cables of q2; the
    rim nodes fixed on z = c (x^2 - y^2) / a, the inner nodes started at 0.8 of their plan position
    in the plane z = 0, the optional load downwards at the node nearest the centre.

    Parameters
    ----------
    p : dict
        The scene's parameters (``PARAMS``, resolved by ``Scene.resolve``): n, a (m), c (m),
        q1, q2 (N/m), load (N).

    Returns
    -------
    Setup
        The net, its mesh and ``data``: ``direct``, the equilibrium (n, 3) by
        :func:`weingarten.solvers.direct.solve_linear` (m), and ``direct_seconds``, its time (s).

    Examples
    --------
    >>> from weingarten import scenes
    >>> from weingarten.scenes import cable_net
    >>> setup = cable_net.build(scenes.get("cable-net").resolve({"n": 5}))
    >>> setup.net.n_nodes, len(setup.net.springs), sorted(setup.data)
    (9, 12, ['direct', 'direct_seconds'])
    """
    m, net = _net(p)
    direct = solve_linear(net)
    X_direct, t_direct = direct.nodes, direct.seconds
    return Setup(net, m, {"direct": X_direct, "direct_seconds": t_direct})


def check(setup, result, p):
    """Hold the relaxed cable net to the direct solve, its relaxed plan net and P = q1 q2.

    The plan net (the same net with the ring projected onto z = 0) is relaxed here to 1e-12 (claim
    zls-projection); each cell's stress is (q1 a1 a1 + q2 a2 a2) / |a1 x a2| from its mid-line
    vectors (claim discrete-zls-cell-product); a last check asks that the net be curved.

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
        ``{"node": {"z": (n,)}, "cell": {}}``: the relaxed heights (m).

    Examples
    --------
    >>> from weingarten import scenes
    >>> from weingarten.scenes import cable_net
    >>> run = scenes.run("cable-net", n=5)
    >>> checks, fields = cable_net.check(run.setup, run.result, run.params)
    >>> [c.ok for c in checks], fields["node"]["z"].shape
    ([True, True, True, True], (9,))
    """
    m, d = setup.mesh, setup.data
    X = result.nodes
    size = float(np.abs(d["direct"]).max())
    _, plan = _net(p, plan=True)
    rp = relax(plan, tol=1e-12)
    p0, p1, p2, p3 = (X[m.quads[:, k]] for k in range(4))
    a1 = 0.5 * ((p1 - p0) + (p2 - p3))
    a2 = 0.5 * ((p3 - p0) + (p2 - p1))
    cn = np.linalg.norm(np.cross(a1, a2), axis=1)
    sig = (
        p["q1"] * a1[:, :, None] * a1[:, None, :] + p["q2"] * a2[:, :, None] * a2[:, None, :]
    ) / cn[:, None, None]
    M, P = invariants(sig)
    checks = [
        Check(
            "max |x - direct sparse solve| / size",
            float(np.abs(X - d["direct"]).max()) / size,
            1e-9,
            "force density method: the linear equilibrium by scipy's sparse LU",
        ),
        Check(
            "max |plan - relaxed plan net| / size",
            float(np.abs(X[:, :2] - rp.nodes[:, :2]).max()) / size,
            1e-9,
            "zls-projection: the plan projection is the equilibrium of the projected net",
        ),
        Check(
            "max |P - q1 q2| / (q1 q2)",
            float(np.abs(P - p["q1"] * p["q2"]).max()) / (p["q1"] * p["q2"]),
            1e-12,
            "discrete-zls-cell-product: P = q1 q2 in every cell",
        ),
        Check(
            "max |z|",
            float(np.abs(X[:, 2]).max()),
            1e-3,
            "the net is curved (the test is not vacuous)",
            kind="min",
        ),
    ]
    return checks, {"node": {"z": X[:, 2]}, "cell": {}}


register(
    Scene(
        "cable-net",
        "Figure 17",
        "a prestressed cable net of constant tension coefficients in a saddle ring",
        PARAMS,
        build,
        check,
        {"tol": 1e-12},
        oracle="direct solve; zls-projection; P = q1 q2",
    )
)
