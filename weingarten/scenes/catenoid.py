"""``catenoid``, ``cone`` and ``rhombi``: nets of zero-length springs on the radial solution of (8).

``catenoid`` and ``cone``: rings of zero-length springs between two fixed rings, the radial
solution of (8): r = U cosh theta2 + W sinh theta2, z = V theta2 (catenoid for W = 0, U = V; a
cone-like peak for U = 0).  ``rhombi`` (Figure 14): springs along the diagonals of the same net, a
rhombus net of (10).

Tension coefficients: q2 = q along the theta2 lines and q1 = q (h2/h1)^2 around, so that the
discrete equations q1 (x_{i+1} - 2 x_i + x_{i-1}) + q2 (x_{j+1} - 2 x_j + x_{j-1}) = 0 are h2^2 q
times a consistent (second-order) approximation of x_,11 + x_,22 = 0 whatever the two spacings.

Exact discrete solution (the oracle to solver tolerance): x = r_j cos theta1_i, y = r_j sin
theta1_i, z_j = V theta2_j, with r_{j+1} + r_{j-1} = 2 c r_j, c = 1 + (h2/h1)^2 (1 - cos h1), so
r_j = (r_0 sinh(mu (J - 1 - j)) + r_{J-1} sinh(mu j))/sinh(mu (J - 1)), cosh mu = c, through the two
end rings (placed on the continuum solution): the closed form ring_radius (claims
discrete-ring-recurrence and discrete-ring-solution).
"""

from __future__ import annotations

import numpy as np

from weingarten._generated.closed_forms import (
    radial_D,
    radial_position,
    radial_radius,
    rhombi_mu,
    rhombus_shear,
    ring_mu,
    ring_radius,
)
from weingarten.gallery.nets import Mesh, ring_net
from weingarten.measure import curvature, grid_forms, quad_metric
from weingarten.scenes.base import Check, Param, Refinement, Scene, Setup, register

PARAMS = {
    "U": Param(1.0, "r = U cosh theta2 + W sinh theta2 (m)"),
    "V": Param(1.0, "z = V theta2 (m)"),
    "W": Param(0.0, "r = U cosh theta2 + W sinh theta2 (m)"),
    "theta2_max": Param(1.0, "theta2 runs from -theta2_max to theta2_max"),
    "n_around": Param(48, "nodes around each ring"),
    "n_along": Param(17, "rings, the two end rings fixed"),
    "q": Param(
        1.0, "tension coefficient q2 of the springs along theta2 (N/m); q1 = q (h2/h1)^2 around"
    ),
}


def ring_radii(J, r_first, r_last, mu):
    """Return the radii of the J rings of the exact discrete radial solution of (8).

    The solution through the end rings: r_j = (r_0 sinh(mu (J - 1 - j)) + r_{J-1} sinh(mu j)) /
    sinh(mu (J - 1)) (closed form ring_radius, claim discrete-ring-solution).

    Parameters
    ----------
    J : int
        The number of rings.
    r_first, r_last : float
        The radii of the end rings (m).
    mu : float
        The recurrence's exponent: cosh mu = c of r_{j+1} + r_{j-1} = 2 c r_j.

    Returns
    -------
    numpy.ndarray, shape (J,)
        The radii (m).

    Examples
    --------
    >>> from weingarten.scenes.catenoid import ring_radii
    >>> ring_radii(3, 1.0, 1.0, 0.5).round(6)  # the middle ring: 1 / cosh(mu)
    array([1.      , 0.886819, 1.      ])
    """
    return np.array([ring_radius(float(j), float(J - 1), r_first, r_last, mu) for j in range(J)])


def continuum_8(t1, t2, p):
    """Return the positions of the radial solution of (8) at coordinates (t1, t2).

    x = r cos theta1, y = r sin theta1, z = V theta2 with r = U cosh theta2 + W sinh theta2: the
    closed form radial_position.

    Parameters
    ----------
    t1, t2 : array_like, shape (n,)
        The coordinates theta1 (rad, around) and theta2 (along).
    p : dict
        ``U``, ``V``, ``W`` (m).

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        The positions (m).

    Examples
    --------
    >>> from weingarten.scenes.catenoid import continuum_8
    >>> continuum_8([0.0, 0.0], [0.0, 1.0], {"U": 1.0, "V": 1.0, "W": 0.0}).round(6)
    array([[1.      , 0.      , 0.      ],
           [1.543081, 0.      , 1.      ]])
    """
    return np.array([radial_position(a, b, p["U"], p["V"], p["W"]) for a, b in zip(t1, t2)])


def discrete_exact(p):
    """Return the ring radii of the exact discrete solution, and the two parameter steps.

    h1 = 2 pi / n_around around, h2 = 2 theta2_max / (n_along - 1) along; with q1/q2 = (h2/h1)^2,
    cosh mu = 1 + (h2/h1)^2 (1 - cos h1) (closed form ring_mu); the end rings are the continuum's
    at theta2 = -+theta2_max.

    Parameters
    ----------
    p : dict
        The scene's parameters: U, W (m), theta2_max, n_around, n_along.

    Returns
    -------
    radii : numpy.ndarray, shape (n_along,)
        The rings' radii (m), by :func:`ring_radii`.
    h1 : float
        The step of theta1 (rad).
    h2 : float
        The step of theta2.

    Examples
    --------
    >>> from weingarten import scenes
    >>> from weingarten.scenes.catenoid import discrete_exact
    >>> r, h1, h2 = discrete_exact(scenes.get("catenoid").resolve({"n_around": 6, "n_along": 4}))
    >>> r.round(6), round(h1, 6), round(h2, 6)
    (array([1.543081, 1.098056, 1.098056, 1.543081]), 1.047198, 0.666667)
    """
    N, J = p["n_around"], p["n_along"]
    h1 = 2 * np.pi / N
    h2 = 2 * p["theta2_max"] / (J - 1)
    mu = ring_mu((h2 / h1) ** 2, h1)  # q1/q2 = (h2/h1)^2: cosh mu = 1 + (h2/h1)^2 (1 - cos h1)
    r0 = radial_radius(-p["theta2_max"], p["U"], p["W"])
    r1 = radial_radius(p["theta2_max"], p["U"], p["W"])
    return ring_radii(J, r0, r1, mu), h1, h2


def build(p):
    """Build the rings of zero-length springs between the two fixed end rings.

    q2 = q along theta2, q1 = q (h2/h1)^2 around; the end rings are fixed on the continuum
    solution, the others start on a cylinder of the end rings' mean radius plus 0.2 max(|U|, |W|),
    their heights at 0.7 of the continuum's.

    Parameters
    ----------
    p : dict
        The scene's parameters (``PARAMS``, resolved by ``Scene.resolve``).

    Returns
    -------
    Setup
        The net, its mesh (``ring_net``) and ``data``: ``exact`` (n, 3) and ``continuum`` (n, 3),
        the exact discrete and the continuum positions (m); ``h1``, ``h2``, the steps; ``ring``
        (n,), each node's ring.

    Raises
    ------
    ValueError
        When n_around < 6 or n_along < 4.

    Examples
    --------
    >>> from weingarten import scenes
    >>> from weingarten.scenes import catenoid
    >>> setup = catenoid.build(scenes.get("catenoid").resolve({"n_around": 6, "n_along": 4}))
    >>> setup.net.n_nodes, sorted(setup.data)
    (24, ['continuum', 'exact', 'h1', 'h2', 'ring'])
    >>> catenoid.build(scenes.get("catenoid").resolve({"n_around": 4}))
    Traceback (most recent call last):
    ...
    ValueError: catenoid: n_around >= 6 and n_along >= 4 are needed
    """
    if p["n_around"] < 6 or p["n_along"] < 4:
        raise ValueError("catenoid: n_around >= 6 and n_along >= 4 are needed")
    mesh = ring_net(p["n_around"], p["n_along"], p["theta2_max"])
    t1, t2 = mesh.uv.T
    r_exact, h1, h2 = discrete_exact(p)
    ring = np.arange(mesh.n_nodes) // p["n_around"]
    R = r_exact[ring]
    exact = np.stack([R * np.cos(t1), R * np.sin(t1), p["V"] * t2], 1)
    continuum = continuum_8(t1, t2, p)
    rc = np.hypot(continuum[:, 0], continuum[:, 1])
    start = continuum.copy()
    scale = max(abs(p["U"]), abs(p["W"]), 1e-3)
    start[:, :2] = np.stack([np.cos(t1), np.sin(t1)], 1) * (
        0.5 * (abs(rc[0]) + abs(rc[-1])) + 0.2 * scale
    )
    start[:, 2] *= 0.7
    start[mesh.boundary] = continuum[mesh.boundary]
    q = np.where(mesh.family == 0, p["q"] * (h2 / h1) ** 2, p["q"])
    net = mesh.spring_net(q)
    net.nodes[:] = start
    net.fix(mesh.boundary)
    return Setup(
        net, mesh, {"exact": exact, "continuum": continuum, "h1": h1, "h2": h2, "ring": ring}
    )


def check(setup, result, p):
    """Hold the relaxed rings to the exact discrete solution, to (8) and to (9).

    The positions against the exact discrete solution (to solver tolerance) and the continuum (8)
    (O(h^2)); a_12 = 0 and D = (a_11 - a_22)/2 = (U^2 - V^2 - W^2)/2 of (9) (radial_D) from the
    cells' metric; for the catenoid (W = 0, U = V) also H = 0 at the interior rings, from the net's
    own forms (grid_forms; O(h1^2 + h2^2)).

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
        Four checks, five for the catenoid.
    fields : dict
        ``node``: ``error``, the distance to the continuum (m) (and ``H`` (1/m), quadric fit, for
        the catenoid); ``cell``: ``a12`` and ``D`` (m^2).

    Examples
    --------
    >>> from weingarten import scenes
    >>> from weingarten.scenes import catenoid
    >>> run = scenes.run("cone", n_around=6, n_along=4)
    >>> checks, fields = catenoid.check(run.setup, run.result, run.params)
    >>> [c.ok for c in checks], sorted(fields["node"]), sorted(fields["cell"])
    ([True, True, True, True], ['error'], ['D', 'a12'])
    """
    d = setup.data
    X = result.nodes
    size = float(np.abs(d["continuum"]).max())
    e_discrete = float(np.abs(X - d["exact"]).max()) / size
    e_cont = float(np.abs(X - d["continuum"]).max()) / size
    J = p["n_along"]
    (d["ring"] >= 2) & (d["ring"] <= J - 3)
    mesh = setup.mesh
    met = quad_metric(X, mesh.quads, d["h1"], d["h2"])
    a12 = float(np.abs(met["a12"]).max()) / size**2
    D = 0.5 * (met["a11"] - met["a22"])
    Dc = radial_D(p["U"], p["V"], p["W"])
    checks = [
        Check(
            "|x - exact discrete| / size",
            e_discrete,
            1e-8,
            "exact solution of the discrete equations (closed "
            "form ring_radius, claim discrete-ring-solution)",
        ),
        Check(
            "|x - continuum (8)| / size",
            e_cont,
            0.1 * max(d["h1"], d["h2"]) ** 2,
            "radial solution of (8): r = U cosh t2 + W sinh "
            "t2, z = V t2 (O(h^2), see the refinement test)",
        ),
        Check("max |a12| / size^2", a12, 1e-8, "(9): a12 = 0 (rings and meridians orthogonal)"),
        Check(
            "max |D - D(8)| / size^2",
            float(np.abs(D - Dc).max()) / size**2,
            0.5 * max(d["h1"], d["h2"]) ** 2,
            "(9): (a11 - a22)/2 = D = (U^2 - V^2 - W^2)/2, constant (radial_D)",
        ),
    ]
    fields = {
        "node": {"error": np.linalg.norm(X - d["continuum"], axis=1)},
        "cell": {"a12": met["a12"], "D": D},
    }
    if p["W"] == 0.0 and p["U"] == p["V"]:
        # H of the coordinate net itself (grid_forms: central differences along each family, a12 = 0
        # here so H = (k1 + k2)/2), second order in both spacings: max |H| U <= 0.15 (h1^2 + h2^2)
        # measured over aspect ratios 1/8 to 8 (n_around 16..512, n_along 9..65); the quadric fit's
        # error grows with the aspect ratio (0.03 at 256 x 17 against 0.0017 at 64 x 17) and is kept
        # as an output field only
        J, N = p["n_along"], p["n_around"]
        idx = np.arange(J * N).reshape(J, N)
        g = grid_forms(X, np.c_[idx, idx[:, :1]])
        Hg = 0.5 * (g["k1"] + g["k2"])[1:-1]
        checks.append(
            Check(
                "max |H| U (interior)",
                float(np.abs(Hg).max()) * abs(p["U"]),
                0.3 * (d["h1"] ** 2 + d["h2"] ** 2),
                "catenoid: minimal surface, H = 0 (the net's "
                "own forms, grid_forms; O(h1^2 + h2^2))",
            )
        )
        fields["node"]["H"] = curvature(X, mesh.triangles)["H"]
    return checks, fields


OPTS = {"tol": 1e-12}
register(
    Scene(
        "catenoid",
        "radial solution of (8), catenoid (W = 0, U = V)",
        "rings of zero-length springs between two fixed rings relax to the catenoid",
        PARAMS,
        build,
        check,
        OPTS,
        oracle="(8), (9), H = 0",
        refinement=Refinement(
            "n_around",
            (24, 48),
            (24, 48, 96),
            "|x - continuum (8)| / size",
            level=lambda v: {"n_around": v, "n_along": v // 3 + 1},
            mesh_size=lambda run: max(run.setup.data["h1"], run.setup.data["h2"]),
        ),
    )
)
register(
    Scene(
        "cone",
        "radial solution of (8), cone-like peak (U = 0)",
        "the same rings with U = 0: r = W sinh theta2, the rings shrink to a peak at theta2 = 0",
        {
            **PARAMS,
            "U": Param(0.0, PARAMS["U"].doc),
            "W": Param(1.0, PARAMS["W"].doc),
            "n_along": Param(16, "rings (even: no ring at the peak theta2 = 0)"),
        },
        build,
        check,
        OPTS,
        oracle="(8), (9)",
    )
)


# --- rhombi (Figure 14) ---------------------------------------------------------------------------


def _build_rhombi(p):
    """Build springs along the diagonals theta1 +- theta2 of the radial solution of (8).

    Equal spacings h, equal q: a rhombus net of (10).  Nodes (k, j) with k + j even, theta1 = k h,
    theta2 = (j - (J - 1)/2) h.
    """
    N, J = p["n_around"], p["n_along"]
    if N % 2 or N < 8 or J < 4:
        raise ValueError("rhombi: n_around must be even and >= 8, n_along >= 4")
    h = 2 * np.pi / N
    K, Jj = np.meshgrid(np.arange(N), np.arange(J), indexing="ij")
    on = (K + Jj) % 2 == 0
    idx = -np.ones((N, J), np.int64)
    idx[on] = np.arange(int(on.sum()))
    k, j = K[on], Jj[on]
    t1, t2 = k * h, (j - (J - 1) / 2) * h
    e = []
    for dk, fam in ((1, 0), (-1, 1)):
        a = idx[K[on], Jj[on]]
        kk, jj = (K[on] + dk) % N, Jj[on] + 1
        ok = jj < J
        e.append((np.stack([a[ok], idx[kk[ok], jj[ok]]], 1), np.full(int(ok.sum()), fam)))
    edges = np.concatenate([x for x, _ in e])
    family = np.concatenate([f for _, f in e])
    # exact discrete solution: r_{j+1} + r_{j-1} = 2 r_j / cos h (claim discrete-ring-recurrence)
    tm = (J - 1) / 2 * h
    R = ring_radii(
        J, radial_radius(-tm, p["U"], p["W"]), radial_radius(tm, p["U"], p["W"]), rhombi_mu(h)
    )
    exact = np.stack([R[j] * np.cos(t1), R[j] * np.sin(t1), p["V"] * t2], 1)
    continuum = continuum_8(t1, t2, p)
    # cells: (k, j), (k+1, j+1), (k, j+2), (k-1, j+1)
    quads = []
    for kk, jj in zip(k, j):
        if jj + 2 < J:
            quads.append(
                [idx[kk, jj], idx[(kk + 1) % N, jj + 1], idx[kk, jj + 2], idx[(kk - 1) % N, jj + 1]]
            )
    quads = np.array(quads, np.int64)
    boundary = np.flatnonzero((j == 0) | (j == J - 1))
    mesh = Mesh(
        nodes=continuum,
        edges=edges,
        quads=quads,
        triangles=np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]]),
        boundary=boundary,
        uv=np.stack([t1, t2], 1),
        family=family,
    )
    net = mesh.spring_net(p["q"])
    start = continuum.copy()
    inner = np.ones(len(start), bool)
    inner[boundary] = False
    start[inner, :2] *= 1.2
    net.nodes[:] = start
    net.fix(boundary)
    return Setup(net, mesh, {"exact": exact, "continuum": continuum, "h": h, "j": j})


def _check_rhombi(setup, result, p):
    d, m = setup.data, setup.mesh
    X = result.nodes
    size = float(np.abs(d["continuum"]).max())
    met = quad_metric(X, m.quads, 1.0, 1.0)  # per lattice step: a11 = l^2 of the cell's rhombus
    Drh = 0.5 * (
        met["d02"] ** 2 - met["d13"] ** 2
    )  # half the difference of the squared diagonals (10)
    h = d["h"]
    # continuum: the steps h (r_1 + r_2) and h (r_2 - r_1) of the radial net give a12 = h^2 (a22 -
    # a11) = -2 h^2 radial_D
    a12c = -2 * h * h * radial_D(p["U"], p["V"], p["W"])
    L = result.spring_lengths
    cosl = met["a12"] / np.sqrt(met["a11"] * met["a22"])
    l = np.sqrt(met["a11"])
    shear_measured = p["q"] * l * cosl
    shear_11 = rhombus_shear(p["q"], Drh, l)
    checks = [
        Check(
            "|x - exact discrete| / size",
            float(np.abs(X - d["exact"]).max()) / size,
            1e-8,
            "exact solution of the discrete equations (r_{j+1} + r_{j-1} = 2 r_j / cos h)",
        ),
        Check(
            "|x - continuum (8)| / size",
            float(np.abs(X - d["continuum"]).max()) / size,
            0.2 * h * h,
            "radial solution of (8) (O(h^2))",
        ),
        Check(
            "max |a11 - a22| / a11",
            float(np.abs(met["a11"] - met["a22"]).max() / met["a11"].mean()),
            0.5 * h * h,
            "(10): a11 = a22 = l^2 (rhombi)",
        ),
        Check(
            "max |a12 - D/2| / |D/2|, D from the diagonals",
            float(np.abs(met["a12"] - Drh / 2).max() / abs(Drh).mean() * 2),
            1e-9,
            "(10) corrected: a12 = D/2 with D half the difference of the squared diagonals",
        ),
        Check(
            "spread of a12 / |a12|",
            float(np.ptp(met["a12"]) / abs(met["a12"]).mean()),
            5.0 * h * h,
            "(10): a12 = D/2 constant over the net",
        ),
        Check(
            "max |a12 + 2 h^2 D(8)| / |a12|",
            float(np.abs(met["a12"] - a12c).max() / abs(a12c)),
            10.0 * h * h,
            "(10) from (9) by the diagonals: a12 = h^2 (a22 "
            "- a11) of the radial net = -2 h^2 radial_D",
        ),
        Check(
            "max |q l cos(lambda) - kD/(2l)| / (q l)",
            float(np.abs(shear_measured - shear_11).max() / (p["q"] * l).mean()),
            0.5 * h * h,
            "(11): the shear force on a boundary parallel to the rhombi, f cos(lambda) = kD/(2l) "
            "(rhombus_shear), with D of (10) from the diagonals",
        ),
        Check(
            "max |spring length - l| / l",
            float(abs(np.ptp(L)) / L.mean()),
            1e-3,
            "the spring lengths do vary over the net (a11 = a22 = l^2 is not constant)",
            kind="min",
        ),
    ]
    return checks, {"node": {"error": np.linalg.norm(X - d["continuum"], axis=1)}, "cell": {}}


register(
    Scene(
        "rhombi",
        "Figure 14",
        "springs along the diagonals of the radial net of (8): rhombi with a11 = a22 "
        "and a12 = D/2 constant",
        {
            "U": Param(1.0, PARAMS["U"].doc),
            "V": Param(0.8, PARAMS["V"].doc),
            "W": Param(0.0, PARAMS["W"].doc),
            "n_around": Param(
                48, "lattice columns around (even; nodes on every other lattice point)"
            ),
            "n_along": Param(
                17, "lattice rows along; theta2 spacing = the angular spacing 2 pi / n_around"
            ),
            "q": Param(1.0, "tension coefficient of both spring families (N/m)"),
        },
        _build_rhombi,
        _check_rhombi,
        OPTS,
        oracle="(10), (11)",
        refinement=Refinement(
            "n_around",
            (48, 96),
            (48, 96, 192),
            "|x - continuum (8)| / size",
            level=lambda v: {"n_around": v, "n_along": v // 3 + 1},
        ),
    )
)
