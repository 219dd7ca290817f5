"""``catenoid`` and ``cone``: rings of zero-length springs between two fixed rings, the radial solution
of (8): r = U cosh theta2 + W sinh theta2, z = V theta2 (catenoid for W = 0, U = V; a cone-like peak for
U = 0).

Tension coefficients: q2 = q along the theta2 lines and q1 = q (h2/h1)^2 around, so that the discrete
equations q1 (x_{i+1} - 2 x_i + x_{i-1}) + q2 (x_{j+1} - 2 x_j + x_{j-1}) = 0 are h2^2 q times a
consistent (second-order) approximation of x_,11 + x_,22 = 0 whatever the two spacings.

Exact discrete solution (the oracle to solver tolerance): x = r_j cos theta1_i, y = r_j sin theta1_i,
z_j = V theta2_j, with r_{j+1} + r_{j-1} = 2 c r_j, c = 1 + (h2/h1)^2 (1 - cos h1), so
r_j = alpha cosh(mu s_j) + beta sinh(mu s_j), cosh mu = c, s_j the ring index from the middle, alpha and
beta fixed by the two end rings (placed on the continuum solution)."""
from __future__ import annotations

import numpy as np

from .._generated.closed_forms import radial_D, radial_radius
from ..measure import curvature, quad_metric
from ..nets import ring_net
from . import Check, Param, Scene, Setup, register

PARAMS = {
    "U": Param(1.0, "r = U cosh theta2 + W sinh theta2 (m)"),
    "V": Param(1.0, "z = V theta2 (m)"),
    "W": Param(0.0, "r = U cosh theta2 + W sinh theta2 (m)"),
    "theta2_max": Param(1.0, "theta2 runs from -theta2_max to theta2_max"),
    "n_around": Param(48, "nodes around each ring"),
    "n_along": Param(17, "rings, the two end rings fixed"),
    "q": Param(1.0, "tension coefficient q2 of the springs along theta2 (N/m); q1 = q (h2/h1)^2 around"),
}


def discrete_exact(p):
    N, J = p["n_around"], p["n_along"]
    h1 = 2 * np.pi / N
    h2 = 2 * p["theta2_max"] / (J - 1)
    c = 1 + (h2 / h1) ** 2 * (1 - np.cos(h1))
    mu = np.arccosh(c)
    s = np.arange(J) - (J - 1) / 2
    r0 = radial_radius(-p["theta2_max"], p["U"], p["W"])
    r1 = radial_radius(p["theta2_max"], p["U"], p["W"])
    M = np.array([[np.cosh(mu * s[0]), np.sinh(mu * s[0])], [np.cosh(mu * s[-1]), np.sinh(mu * s[-1])]])
    al, be = np.linalg.solve(M, [r0, r1])
    return al * np.cosh(mu * s) + be * np.sinh(mu * s), h1, h2


def build(p):
    if p["n_around"] < 6 or p["n_along"] < 4:
        raise ValueError("catenoid: n_around >= 6 and n_along >= 4 are needed")
    mesh = ring_net(p["n_around"], p["n_along"], p["theta2_max"])
    t1, t2 = mesh.uv.T
    r_exact, h1, h2 = discrete_exact(p)
    ring = np.arange(mesh.n_nodes) // p["n_around"]
    R = r_exact[ring]
    exact = np.stack([R * np.cos(t1), R * np.sin(t1), p["V"] * t2], 1)
    rc = np.array([radial_radius(t, p["U"], p["W"]) for t in t2])
    continuum = np.stack([rc * np.cos(t1), rc * np.sin(t1), p["V"] * t2], 1)
    start = continuum.copy()
    scale = max(abs(p["U"]), abs(p["W"]), 1e-3)
    start[:, :2] = np.stack([np.cos(t1), np.sin(t1)], 1) * (0.5 * (abs(rc[0]) + abs(rc[-1])) + 0.2 * scale)
    start[:, 2] *= 0.7
    start[mesh.boundary] = continuum[mesh.boundary]
    q = np.where(mesh.family == 0, p["q"] * (h2 / h1) ** 2, p["q"])
    net = mesh.spring_net(q)
    net.nodes[:] = start
    net.fix(mesh.boundary)
    return Setup(net, mesh, {"exact": exact, "continuum": continuum, "h1": h1, "h2": h2, "ring": ring})


def check(setup, result, p):
    d = setup.data
    X = result.nodes
    size = float(np.abs(d["continuum"]).max())
    e_discrete = float(np.abs(X - d["exact"]).max()) / size
    e_cont = float(np.abs(X - d["continuum"]).max()) / size
    J = p["n_along"]
    inner = (d["ring"] >= 2) & (d["ring"] <= J - 3)
    mesh = setup.mesh
    met = quad_metric(X, mesh.quads, d["h1"], d["h2"])
    a12 = float(np.abs(met["a12"]).max()) / size ** 2
    D = 0.5 * (met["a11"] - met["a22"])
    Dc = radial_D(p["U"], p["V"], p["W"])
    checks = [
        Check("|x - exact discrete| / size", e_discrete, 1e-8,
              "exact solution of the discrete equations (r_j = alpha cosh mu s_j + beta sinh mu s_j)"),
        Check("|x - continuum (8)| / size", e_cont, 0.1 * max(d["h1"], d["h2"]) ** 2,
              "radial solution of (8): r = U cosh t2 + W sinh t2, z = V t2 (O(h^2), see the refinement test)"),
        Check("max |a12| / size^2", a12, 1e-8, "(9): a12 = 0 (rings and meridians orthogonal)"),
        Check("max |D - D(8)| / size^2", float(np.abs(D - Dc).max()) / size ** 2, 0.5 * max(d["h1"], d["h2"]) ** 2,
              "(9): (a11 - a22)/2 = D = (U^2 - V^2 - W^2)/2, constant (radial_D)"),
    ]
    fields = {"node": {"error": np.linalg.norm(X - d["continuum"], axis=1)},
              "cell": {"a12": met["a12"], "D": D}}
    if p["W"] == 0.0 and p["U"] == p["V"]:
        c = curvature(X, mesh.triangles)
        H = np.where(inner, c["H"], np.nan)
        checks.append(Check("max |H| U (interior)", float(np.nanmax(np.abs(H))) * abs(p["U"]), 1.0 * max(d["h1"], d["h2"]) ** 2,
                            "catenoid: minimal surface, H = 0 (O(h^2) in the quadric-fit estimate)"))
        fields["node"]["H"] = c["H"]
    return checks, fields


OPTS = {"tol": 1e-12}
register(Scene("catenoid", "radial solution of (8), catenoid (W = 0, U = V)",
               "rings of zero-length springs between two fixed rings relax to the catenoid", PARAMS, build, check,
               OPTS, oracle="(8), (9), H = 0"))
register(Scene("cone", "radial solution of (8), cone-like peak (U = 0)",
               "the same rings with U = 0: r = W sinh theta2, the rings shrink to a peak at theta2 = 0",
               {**PARAMS, "U": Param(0.0, PARAMS["U"].doc), "W": Param(1.0, PARAMS["W"].doc),
                "n_along": Param(16, "rings (even: no ring at the peak theta2 = 0)")},
               build, check, OPTS, oracle="(8), (9)"))
