"""``gabriel`` (Figure 12): random points joined by a Gabriel graph of zero-length springs; the
homogenised product of principal stresses over patches is unchanged by the deformation (P = k^2,
claims zls-P-equals-k2 and zls-any-lattice).

The reference is the net relaxed flat inside its fixed square boundary (zero-length springs in
equilibrium: the discrete harmonic map of the boundary); the scene moves the boundary (a stretch by
``stretch`` in x and a saddle of height ``saddle``) and relaxes again.  Patches are the triangles of
the Delaunay triangulation whose reference centroids lie within ``patch`` of a grid of centres; each
patch's stress is sum(q l l)/area (measure.triangle_stress).  Because the equilibrium of
zero-length springs is linear in the boundary positions, an affine boundary motion (saddle = 0) moves
every node affinely and P is unchanged exactly; the saddle makes the deformation non-affine on the
patch scale, so P_after/P_before - 1 scatters by the patch's strain variation."""
from __future__ import annotations

import numpy as np

from ..measure import invariants, triangle_stress
from ..nets import gabriel_net
from . import Check, Param, Scene, Setup, register

PARAMS = {
    "n_points": Param(3000, "random interior points (plus sqrt(n) per side on the boundary)"),
    "seed": Param(1, "random seed"),
    "q": Param(1.0, "tension coefficient of every spring (N/m)"),
    "stretch": Param(1.3, "boundary stretch factor in x"),
    "saddle": Param(1.0, "saddle height z = 2 saddle (x - 1/2)(y - 1/2) of the boundary (m); 0: affine motion"),
    "patch": Param(45, "triangles per patch (the nearest to each of 25 centres; rho = the patch radius)"),
}


def build(p):
    from ..solvers.relax import relax
    m = gabriel_net(p["n_points"], seed=p["seed"])
    ref = m.spring_net(p["q"])
    ref.fix(m.boundary)
    r0 = relax(ref, tol=1e-12)
    if not r0.converged:
        raise RuntimeError(f"gabriel: the flat reference did not relax: {r0.summary()}")
    X0 = r0.nodes
    net = m.spring_net(p["q"])
    net.nodes[:] = X0
    b = m.boundary
    net.nodes[b, 0] = 0.5 + (X0[b, 0] - 0.5) * p["stretch"]
    net.nodes[b, 2] = 2 * p["saddle"] * (X0[b, 0] - 0.5) * (X0[b, 1] - 0.5)
    net.fix(b)
    C = X0[m.triangles].mean(axis=1)
    centres = [(x, y) for x in np.arange(0.25, 0.76, 0.125) for y in np.arange(0.25, 0.76, 0.125)]
    k = int(p["patch"])
    if not 3 <= k <= len(C) // 4:
        raise ValueError(f"gabriel: patch must hold between 3 and {len(C) // 4} triangles, got {k}")
    groups, radii = [], []
    for x, y in centres:
        dist = np.hypot(C[:, 0] - x, C[:, 1] - y)
        g = np.argsort(dist)[:k]
        groups.append(g)
        radii.append(dist[g].max())
    rho = float(np.mean(radii))
    return Setup(net, m, {"reference": X0, "groups": groups, "rho": rho, "reference_seconds": r0.seconds})


def check(setup, result, p):
    m, d = setup.mesh, setup.data
    s0 = triangle_stress(d["reference"], m.triangles, m.edges, p["q"], groups=d["groups"])
    s1 = triangle_stress(result.nodes, m.triangles, m.edges, p["q"], groups=d["groups"])
    M0, P0 = invariants(s0)
    M1, P1 = invariants(s1)
    dP = np.abs(P1 / P0 - 1)
    dM = np.abs(M1 / M0 - 1)
    affine = p["saddle"] == 0.0
    checks = [
        Check("max |P_after/P_before - 1| (patches)", float(dP.max()), 1e-8 if affine else 0.8 * d["rho"],
              "P = k^2 (zls-P-equals-k2): exact for an affine motion; "
              "otherwise a scatter first order in the patch radius rho (the strain varies across a patch; "
              "bounds 0.8 rho max, 0.3 rho mean, from the measured 0.4 rho and 0.15-0.19 rho at rho = 0.05-0.16)"),
        Check("mean |P_after/P_before - 1|", float(dP.mean()), 1e-8 if affine else 0.3 * d["rho"],
              "P = k^2 (zls-P-equals-k2, zls-any-lattice)"),
        Check("mean |M_after/M_before - 1|", float(dM.mean()), 0.02, "the mean stress does change (the test is not vacuous)",
              kind="min"),
    ]
    C = np.zeros(len(m.triangles))
    for g, v in zip(d["groups"], dP):
        C[g] = v
    return checks, {"cell": {"patch_dP": C}}


register(Scene("gabriel", "Figure 12", "a random Gabriel-graph spring net keeps its principal-stress product",
               PARAMS, build, check, {"tol": 1e-12}, oracle="P = k^2"))
