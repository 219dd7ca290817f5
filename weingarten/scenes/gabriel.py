"""``gabriel`` (Figure 12): random points joined by a Gabriel graph of zero-length springs.

The homogenised product of principal stresses over patches is unchanged by the deformation (P = k^2,
claims zls-P-equals-k2 and zls-any-lattice).

The reference is the net relaxed flat inside its fixed square boundary (zero-length springs in
equilibrium: the discrete harmonic map of the boundary); the scene moves the boundary (a stretch by
``stretch`` in x and a saddle of height ``saddle``) and relaxes again.  Patches are the triangles of
the Delaunay triangulation whose reference centroids lie within ``patch`` of a grid of centres; each
patch's stress is sum(q l l)/area (measure.triangle_stress).  Because the equilibrium of
zero-length springs is linear in the boundary positions, an affine boundary motion (saddle = 0)
moves every node affinely and P is unchanged exactly; the saddle makes the deformation non-affine on
the patch scale, so P_after/P_before - 1 scatters by the patch's strain variation.
"""

from __future__ import annotations

import numpy as np

from weingarten._generated.closed_forms import (
    stress_mean_product,
    zero_length_spring_product,
    zero_length_spring_stress,
)
from weingarten.gallery.nets import gabriel_net
from weingarten.measure import invariants, triangle_stress
from weingarten.scenes.base import Check, Param, Scene, Setup, register
from weingarten.solvers.relax import relax

PARAMS = {
    "n_points": Param(3000, "random interior points (plus sqrt(n) per side on the boundary)"),
    "seed": Param(1, "random seed"),
    "q": Param(1.0, "tension coefficient of every spring (N/m)"),
    "stretch": Param(1.3, "boundary stretch factor in x"),
    "saddle": Param(
        1.0, "saddle height z = 2 saddle (x - 1/2)(y - 1/2) of the boundary (m); 0: affine motion"
    ),
    "patch": Param(
        45, "triangles per patch (the nearest to each of 25 centres; rho = the patch radius)"
    ),
}


def build(p):
    """Build the Gabriel net, its flat reference and the patches.

    The reference is relaxed here (to 1e-12) inside the fixed unit square; the net to relax starts
    from it with its boundary moved: x stretched by ``stretch`` about x = 1/2 and z = 2 saddle (x -
    1/2)(y - 1/2).  Each of the 25 patches is the ``patch`` triangles whose reference centroids are
    nearest a centre of the grid 0.25, 0.375, ..., 0.75 in x and y.

    Parameters
    ----------
    p : dict
        The scene's parameters (``PARAMS``, resolved by ``Scene.resolve``).

    Returns
    -------
    Setup
        The net, its mesh and ``data``: ``reference`` (n, 3), the flat equilibrium (m);
        ``groups``, the patches' triangles; ``rho``, the mean patch radius (m);
        ``reference_seconds``, the reference's relaxation time (s).

    Raises
    ------
    RuntimeError
        When the flat reference does not relax.
    ValueError
        When ``patch`` is not between 3 and a quarter of the triangles.

    Examples
    --------
    >>> from weingarten import scenes
    >>> from weingarten.scenes import gabriel
    >>> setup = gabriel.build(scenes.get("gabriel").resolve({"n_points": 30, "patch": 3}))
    >>> setup.net.n_nodes, len(setup.data["groups"]), round(setup.data["rho"], 6)
    (50, 25, 0.127111)
    """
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
    return Setup(
        net, m, {"reference": X0, "groups": groups, "rho": rho, "reference_seconds": r0.seconds}
    )


def closed_form_stress(X0, X1, nodes, M0):
    """Return the stress (6) of a patch from its affine fit.

    The affine fit x1 = c + F (x0 - x0_mean) over the patch's nodes (F 3 x 2, least squares) gives
    the current metric a = F^T F in the reference coordinates theta = (x0, y0); the reference metric
    A = k M0^-1 with k = sqrt(det M0) is the one for which (6) returns the patch's reference stress
    M0 (so a lattice with any reference stress is covered, claim zls-any-lattice).  Through the
    generated zero_length_spring_stress and stress_mean_product.

    Parameters
    ----------
    X0 : numpy.ndarray, shape (n, 3)
        The reference (flat) positions (m).
    X1 : numpy.ndarray, shape (n, 3)
        The current positions (m).
    nodes : numpy.ndarray of int, shape (k,)
        The patch's nodes.
    M0 : numpy.ndarray, shape (2, 2)
        The patch's reference stress in the plane (N/m).

    Returns
    -------
    sigma : numpy.ndarray, shape (3, 3)
        The spatial stress F sigma^ab F^T (N/m).
    MP : tuple of float
        The invariants (M, P) of (C9, C10) from sigma^ab and a_ab (N/m, N^2/m^2).
    k : float
        The stress scale k = sqrt(det M0) (N/m).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.scenes.gabriel import closed_form_stress
    >>> X0 = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], float)
    >>> X1 = X0 * [2.0, 1.0, 0.0]  # stretched twice in x
    >>> sigma, (M, P), k = closed_form_stress(X0, X1, np.arange(4), np.eye(2))
    >>> np.diag(sigma).round(6), round(float(M), 6), round(float(P), 6), k  # P = k^2
    (array([2. , 0.5, 0. ]), 1.25, 1.0, 1.0)
    """
    Y0 = X0[nodes, :2] - X0[nodes, :2].mean(axis=0)
    coef = np.linalg.lstsq(np.c_[np.ones(len(nodes)), Y0], X1[nodes], rcond=None)[0]
    F = coef[1:].T
    a = F.T @ F
    k = float(np.sqrt(np.linalg.det(M0)))
    A = k * np.linalg.inv(M0)
    s11, s12, s22 = zero_length_spring_stress(
        a[0, 0], a[0, 1], a[1, 1], A[0, 0], A[0, 1], A[1, 1], k, 0.0
    )
    sig = np.array([[s11, s12], [s12, s22]])
    return F @ sig @ F.T, stress_mean_product(s11, s12, s22, a[0, 0], a[0, 1], a[1, 1]), k


def check(setup, result, p):
    """Hold the patches' stresses before and after the deformation to P = k^2 and to (6).

    Each patch's homogenised stress (measure.triangle_stress) on the reference and on the relaxed
    net: P_after against zero_length_spring_product(k, 0, M) = k^2 (zls-P-equals-k2), the stress
    against (6) at
    the patch's affine fit (:func:`closed_form_stress`) and M against (C9).  The limits are 1e-8
    for an affine motion (saddle = 0), otherwise multiples of the patch radius rho; the mean stress
    must change (the test is not vacuous).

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
        ``{"cell": {"patch_dP": (t,)}}``: |P_after/P_before - 1| on each patch's triangles (0
        elsewhere).

    Examples
    --------
    >>> from weingarten import scenes
    >>> from weingarten.scenes import gabriel
    >>> run = scenes.run("gabriel", n_points=60, patch=3, saddle=0.0)  # an affine motion
    >>> checks, fields = gabriel.check(run.setup, run.result, run.params)
    >>> [c.ok for c in checks]
    [True, True, True, True, True, True]
    >>> bool(checks[0].value < 1e-8)  # P unchanged
    True
    """
    m, d = setup.mesh, setup.data
    s0 = triangle_stress(d["reference"], m.triangles, m.edges, p["q"], groups=d["groups"])
    s1 = triangle_stress(result.nodes, m.triangles, m.edges, p["q"], groups=d["groups"])
    M0, P0 = invariants(s0)
    M1, P1 = invariants(s1)
    e_sig, e_M, Pk = [], [], []
    for gi, g in enumerate(d["groups"]):
        sig, (Mc, _), k = closed_form_stress(
            d["reference"], result.nodes, np.unique(m.triangles[g]), s0[gi][:2, :2]
        )
        e_sig.append(np.abs(s1[gi] - sig).max() / np.abs(s1[gi]).max())
        e_M.append(abs(M1[gi] / Mc - 1))
        Pk.append(zero_length_spring_product(k, 0.0, Mc))  # (12) with T = 0: P = k^2, whatever M
    dP = np.abs(P1 / np.array(Pk) - 1)
    dM = np.abs(M1 / M0 - 1)
    affine = p["saddle"] == 0.0
    rho = d["rho"]
    checks = [
        Check(
            "max |P_after/P_before - 1| (patches)",
            float(dP.max()),
            1e-8 if affine else 0.8 * d["rho"],
            "P = k^2 (zls-P-equals-k2, zero_length_spring_product): exact for an affine motion; "
            "otherwise a scatter first order in the patch radius rho (the strain varies across a "
            "patch; bounds 0.8 rho max, 0.3 rho mean, from the measured 0.4 rho and 0.15-0.19 rho "
            "at rho = 0.05-0.16)",
        ),
        Check(
            "mean |P_after/P_before - 1|",
            float(dP.mean()),
            1e-8 if affine else 0.3 * d["rho"],
            "P = k^2 (zls-P-equals-k2, zls-any-lattice)",
        ),
        Check(
            "mean |M_after/M_before - 1|",
            float(dM.mean()),
            0.02,
            "the mean stress does change (the test is not vacuous)",
            kind="min",
        ),
        Check(
            "max |sigma - sigma(6)| / |sigma| (patches)",
            float(max(e_sig)),
            1e-8 if affine else 1.0 * rho,
            "(6) (zero_length_spring_stress) at the patch's fitted affine map, the reference "
            "metric read from its "
            "reference stress: exact for an affine motion, otherwise first order in rho (measured "
            "0.51 rho max at rho = 0.05)",
        ),
        Check(
            "mean |sigma - sigma(6)| / |sigma|",
            float(np.mean(e_sig)),
            1e-8 if affine else 0.5 * rho,
            "(6) (zero_length_spring_stress); measured 0.23 rho",
        ),
        Check(
            "max |M - M(C9)| / M (patches)",
            float(max(e_M)),
            1e-8 if affine else 0.5 * rho,
            "the mean stress of (6) by stress_mean_product (C9); measured 0.25 rho",
        ),
    ]
    C = np.zeros(len(m.triangles))
    for g, v in zip(d["groups"], dP):
        C[g] = v
    return checks, {"cell": {"patch_dP": C}}


register(
    Scene(
        "gabriel",
        "Figure 12",
        "a random Gabriel-graph spring net keeps its principal-stress product",
        PARAMS,
        build,
        check,
        {"tol": 1e-12},
        oracle="P = k^2",
        view={"before": True},
    )
)
