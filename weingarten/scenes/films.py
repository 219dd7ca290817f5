"""Soap-film scenes.

``soap-weight``: a soap film of weight w (N/m^2, downwards) hanging from a horizontal ring of radius
a; its isotropic stress follows T(z) = T0 + integral of w dz = T0 + w (z - z0) (tangential
equilibrium, closed form soap_T) and its normal equilibrium is 2TH = w n.k (H from derivations'
convention, n the upward film normal), measured at interior nodes with the quadric-fit curvature.

``weingarten-sphere`` (Appendix D): a closed film of triangles (stress T) and folds (tension S
theta) enclosing a prescribed volume V0 = 4/3 pi R0^3; the pressure is the volume's Lagrange
multiplier.  The relaxed surface is a sphere whose radius and pressure satisfy 2TH + 2SK + p = 0,
i.e. p = 2T/R - 2S/R^2 (closed form sphere_pressure, outward normal: H = -1/R, K = 1/R^2).

``weingarten-patch`` (Appendix D on an open patch): triangles (T), folds (S) and a pressure p on a
disk whose rim is held on the spherical cap of :func:`cap_radius` relax to that cap.

``catenoid-film``: a pure soap film (triangles, T) between two coaxial rings of radius R at
separation h relaxes to the catenoid R = a cosh(h/2a) (:func:`catenoid_neck`); beyond h/R = 1.3255
it pinches.
"""

from __future__ import annotations

import numpy as np

from weingarten._generated.closed_forms import (
    appD_principal_stresses,
    catenoid_area,
    catenoid_ring_radius,
    linear_weingarten_residual,
    soap_T,
    sphere_pressure,
)
from weingarten.elements.folds import folds_from_triangles
from weingarten.elements.volume import volume_ref
from weingarten.gallery.nets import disk_film, equilateral_disk, icosphere, tube
from weingarten.measure import curvature, cut_force, film_area, section_radius, vertex_normals
from weingarten.net import Net, StressLaw
from weingarten.scenes.base import Check, Param, Refinement, Scene, Setup, register


def soap_weight_sag(a, T0, w, rtol=1e-13):
    """Return the height z_c of the lowest point of a soap film of weight w hanging from a ring.

    The axisymmetric film hangs from a ring of radius a at z = 0; this is the independent oracle of
    ``soap-weight``: the meridian (r(s), z(s), psi(s)) by arc length from the centre solves r' =
    cos psi, z' = sin psi, T (psi' + sin psi / r) = w cos psi (2TH = w n.k for a surface of
    revolution) with T = T0 + w z, psi'(0) = w/(2 T(z_c)); z_c is shot for (scipy DOP853 at rtol
    1e-13, brentq) so that z = 0 where r = a.

    Parameters
    ----------
    a : float
        The ring radius (m).
    T0 : float
        The film stress at the ring's height z = 0 (N/m).
    w : float
        The film's weight per unit area (N/m^2).
    rtol : float, default 1e-13
        The ODE solver's relative tolerance.

    Returns
    -------
    float
        The height z_c (m), negative: below the ring.

    Examples
    --------
    >>> from weingarten.scenes.films import soap_weight_sag
    >>> round(soap_weight_sag(1.0, 1.0, 0.5), 6)
    -0.132683
    """
    from scipy.integrate import solve_ivp
    from scipy.optimize import brentq

    def rhs(s, y):
        r, z, psi = y
        return [
            np.cos(psi),
            np.sin(psi),
            w * np.cos(psi) / soap_T.py_func(z, T0, w, 0.0) - np.sin(psi) / r,
        ]

    def shoot(zc):
        k0, s0 = w / (2 * soap_T.py_func(zc, T0, w, 0.0)), 1e-7 * a
        hit = lambda s, y: y[0] - a  # noqa: E731
        hit.terminal = True
        sol = solve_ivp(
            rhs,
            [s0, 10 * a],
            [s0, zc + 0.5 * k0 * s0**2, k0 * s0],
            rtol=rtol,
            atol=1e-15 * a,
            events=hit,
            method="DOP853",
        )
        return sol.y_events[0][0][1]

    lo = -0.999 * T0 / w if w > 0 else -a
    return brentq(shoot, max(lo, -a), 0.0, xtol=1e-15 * a)


def _build_soap(p):
    m = disk_film(p["rings"], p["a"])
    net = Net(
        nodes=m.nodes.copy(),
        triangles=m.triangles,
        triangle_weight=p["w"],
        stress_law=StressLaw("own-weight", T0=p["T0"], w=p["w"], z0=0.0),
    )
    r = np.linalg.norm(m.nodes[:, :2], axis=1)
    net.nodes[:, 2] = -0.05 * p["a"] * (1 - (r / p["a"]) ** 2)  # start off the plane
    net.fix(m.boundary)
    return Setup(net, m, {})


def _check_soap(setup, result, p):
    m = setup.mesh
    X = result.nodes
    c = curvature(X, m.triangles)
    n = vertex_normals(X, m.triangles)  # counter-clockwise triangles: upward normal
    T = soap_T(X[:, 2], p["T0"], p["w"], 0.0)
    r = np.linalg.norm(m.nodes[:, :2], axis=1)
    inner = r < p["a"] * (
        1 - 2.5 / p["rings"]
    )  # the quadric fit is one-sided within two rings of the edge
    res = 2 * T * c["H"] - p["w"] * n[:, 2]
    Tc = soap_T(X[m.triangles][:, :, 2].mean(axis=1), p["T0"], p["w"], 0.0)
    zc = soap_weight_sag(p["a"], p["T0"], p["w"])
    checks = [
        Check(
            "|z_centre - z_c(ODE)| / a",
            abs(X[0, 2] - zc) / p["a"],
            1e-3 / p["rings"] ** 2,
            "axisymmetric 2TH = w n.k, T = T0 + w z, shot to 1e-13 (soap_weight_sag); O(h^2)",
        ),
        Check(
            "max |T_t - T(z_t)| / T0",
            float(np.abs(result.triangle_stress - Tc).max()) / p["T0"],
            1e-12,
            "T(z) = T0 + w (z - z0) at the centroid (soap_T), re-evaluated as the nodes move",
        ),
        Check(
            "max |2TH - w n.k| / w (interior)",
            float(np.nanmax(np.abs(res[inner]))) / p["w"],
            0.1,
            "normal equilibrium 2TH = w n.k at the nodes (quadric-fit H)",
        ),
        Check(
            "sag / a",
            float(-X[:, 2].min()) / p["a"],
            1e-3,
            "the film does hang (the test is not vacuous)",
            kind="min",
        ),
    ]
    return checks, {"node": {"H": c["H"], "residual_2TH_wnk": np.where(inner, res, np.nan), "T": T}}


register(
    Scene(
        "soap-weight",
        "soap film under its own weight (T(z) = T0 + integral w dz)",
        "a soap film hanging from a ring under its own weight",
        {
            "rings": Param(8, "rings of the triangulated disk (6 k nodes on ring k)"),
            "a": Param(1.0, "ring radius (m)"),
            "T0": Param(1.0, "stress at the ring height z0 = 0 (N/m)"),
            "w": Param(0.5, "weight per unit area (N/m^2)"),
        },
        _build_soap,
        _check_soap,
        {"tol": 1e-11},
        oracle="T = T0 + w z; 2TH = w n.k",
        refinement=Refinement(
            "rings",
            (4, 8),
            (4, 8, 16),
            "|z_centre - z_c(ODE)| / a",
            mesh_size=lambda run: 1.0 / run.params["rings"],
        ),
    )
)


def _build_sphere(p):
    m = icosphere(p["subdivisions"], p["R0"])
    V0 = 4.0 / 3.0 * np.pi * p["R0"] ** 3
    rng = np.random.default_rng(p["seed"])
    start = m.nodes * (
        1.0 + 0.05 * rng.random((len(m.nodes), 1))
    )  # up to 5 % off the sphere, inflated
    net = Net(nodes=start, triangles=m.triangles, triangle_stress=p["T"])
    if p["S"]:
        f = folds_from_triangles(m.triangles)
        net.folds, net.fold_S = f, np.full(len(f), p["S"])
    net.fix(0)
    net.enclose_volume(target=V0)
    return Setup(net, m, {"V0": V0, "relax_options": {"stall_window": 20000}})


def _check_sphere(setup, result, p):
    X = result.nodes
    c = X.mean(axis=0)
    rad = np.linalg.norm(X - c, axis=1)
    R = rad.mean()
    pt = sphere_pressure(R, p["T"], p["S"])
    V = volume_ref(X, setup.mesh.triangles)
    checks = [
        Check(
            "|V - V0| / V0",
            abs(V - setup.data["V0"]) / setup.data["V0"],
            1e-10,
            "the prescribed volume (constraint)",
        ),
        Check(
            "|p - (2T/R - 2S/R^2)| / p",
            abs(result.pressure - pt) / abs(pt),
            0.1 / 4 ** (p["subdivisions"] - 1),
            "2TH + 2SK + p = 0 on a sphere (D4, sphere_pressure); O(h^2)",
        ),
        Check("(max - min radius) / R", float(rad.max() - rad.min()) / R, 0.05, "a sphere"),
    ]
    # the stress resultant across the equator, from the member forces there, against (D3)'s
    # principal stresses sigma_I = T + S kII = sigma_II (kappa = -1/R with the outward normal):
    # F_z = -2 pi R sigma
    Fz = cut_force(setup.net, X, X[:, 2] > c[2])[2]
    sig_D3 = appD_principal_stresses(-1.0 / R, -1.0 / R, p["T"], p["S"])[0]
    checks.append(
        Check(
            "|sigma(equator cut) - (T + S kII)| / sigma",
            abs(-Fz / (2 * np.pi * R) / sig_D3 - 1),
            0.15 / 4 ** (p["subdivisions"] - 1),
            "(D3): the membrane force per length transmitted across the equator by the triangles "
            "and folds is sigma_I = T + S kII (appD_principal_stresses); O(h^2) (a zig-zag cut)",
        )
    )
    return checks, {"node": {"radius_error": rad - R}}


register(
    Scene(
        "weingarten-sphere",
        "Appendix D: 2TH + 2SK + p = 0, closed surface at prescribed volume",
        "triangles (T) and folds (S) enclosing a prescribed volume relax to a sphere",
        {
            "subdivisions": Param(
                2, "icosphere subdivisions (1, 2; from 3 the pure film mesh degenerates)"
            ),
            "R0": Param(1.0, "radius of the sphere of the prescribed volume (m)"),
            "T": Param(1.0, "isotropic stress (N/m)"),
            "S": Param(0.05, "fold tension coefficient (N)"),
            "seed": Param(1, "random start"),
        },
        _build_sphere,
        _check_sphere,
        {"tol": 1e-10},
        oracle="2TH + 2SK + p = 0",
        refinement=Refinement(
            "subdivisions",
            (1, 2),
            (1, 2),
            "|p - (2T/R - 2S/R^2)| / p",
            mesh_size=lambda run: 2.0 ** -run.params["subdivisions"],
        ),
    )
)


def cap_radius(T, S, p):
    """Return the radius of the spherical cap solving 2TH + 2SK + p = 0.

    With H = -1/R, K = 1/R^2 (upward normal, the cap bulging up): p R^2 - 2 T R + 2 S = 0, the root
    R = (T + sqrt(T^2 - 2Sp))/p that tends to Laplace's 2T/p as S -> 0 (needs T^2 - 2Sp > 0: the
    denominator of (3)).

    Parameters
    ----------
    T : float
        The isotropic film stress (N/m).
    S : float
        The fold tension coefficient (N).
    p : float
        The pressure (N/m^2).

    Returns
    -------
    float
        The radius R (m).

    Raises
    ------
    ValueError
        When T^2 - 2Sp <= 0 or p = 0 (no such cap).

    Examples
    --------
    >>> from weingarten.scenes.films import cap_radius
    >>> float(cap_radius(1.0, 0.0, 0.5))  # Laplace: 2T/p
    4.0
    >>> round(float(cap_radius(1.0, 0.1, 0.8)), 6)
    2.395644
    >>> cap_radius(1.0, 1.0, 0.8)
    Traceback (most recent call last):
    ...
    ValueError: weingarten-patch: no spherical cap for T^2 - 2Sp = -0.6 (needs > 0) and p = 0.8
    """
    disc = T * T - 2 * S * p
    if disc <= 0 or p == 0:
        raise ValueError(
            f"weingarten-patch: no spherical cap for T^2 - 2Sp = {disc:.3g} (needs > 0) and p = {p}"
        )
    return (T + np.sqrt(disc)) / p


def _build_patch(p):
    """Build the equilateral lattice clipped to the disk r <= a, its rim nodes fixed on the cap."""
    a = p["a"]
    h = a / p["rings"]
    m = equilateral_disk(p["rings"], a)
    R = cap_radius(p["T"], p["S"], p["p"])
    if R < a:
        raise ValueError(
            f"weingarten-patch: the cap radius {R:.3g} m is smaller than the ring radius {a} m"
        )
    r2 = m.nodes[:, 0] ** 2 + m.nodes[:, 1] ** 2
    cap = np.sqrt(R * R - r2) - np.sqrt(R * R - a * a)
    net = Net(
        nodes=m.nodes.copy(),
        triangles=m.triangles,
        triangle_stress=p["T"],
        triangle_pressure=p["p"],
    )
    if p["S"]:
        f = folds_from_triangles(m.triangles)
        net.folds, net.fold_S = f, np.full(len(f), p["S"])
    net.nodes[:, 2] = 0.5 * cap
    net.nodes[m.boundary, 2] = cap[m.boundary]
    net.fix(m.boundary)
    centre = int(np.argmin(r2))
    return Setup(
        net,
        m,
        {
            "R": R,
            "cap": cap,
            "centre": centre,
            "h": h,
            "centre_xyz": np.array([0.0, 0.0, -np.sqrt(R * R - a * a)]),
        },
    )


def _check_patch(setup, result, p):
    m, d = setup.mesh, setup.data
    X = result.nodes
    c = curvature(X, m.triangles)
    inner = ~m.near_boundary(2)
    res = np.array(
        [linear_weingarten_residual(H, K, p["T"], p["S"], p["p"]) for H, K in zip(c["H"], c["K"])]
    )
    h = d["h"]
    checks = [
        Check(
            "max | |x - c| - R | / a",
            float(np.abs(np.linalg.norm(X - d["centre_xyz"], axis=1) - d["R"]).max()) / p["a"],
            0.01 * h * h,
            "the sphere of the cap with p R^2 - 2TR + 2S = 0 (cap_radius), its rim held on it; "
            "O(h^2) (the film's nodes also slide along the surface: distances to the sphere, not "
            "heights, are compared)",
        ),
        Check(
            "max |2TH + 2SK + p| / p (interior)",
            float(np.nanmax(np.abs(res[inner]))) / p["p"],
            0.3 * h * h,
            "(D4): 2TH + 2SK + p = 0 at every interior node "
            "(linear_weingarten_residual of the quadric-fit H, K); O(h^2)",
        ),
    ]
    return checks, {"node": {"residual_D4": np.where(inner, res, np.nan), "H": c["H"]}}


register(
    Scene(
        "weingarten-patch",
        "Appendix D: 2TH + 2SK + p = 0 on an open patch",
        "triangles (T), folds (S) and pressure (p) on a "
        "disk held on the cap at its rim relax to the cap",
        {
            "rings": Param(8, "grid spacing a / rings"),
            "a": Param(1.0, "rim radius (m)"),
            "T": Param(1.0, "isotropic stress (N/m)"),
            "S": Param(0.1, "fold tension coefficient (N)"),
            "p": Param(0.8, "pressure (N/m^2)"),
        },
        _build_patch,
        _check_patch,
        {"tol": 1e-11},
        oracle="2TH + 2SK + p = 0",
        refinement=Refinement("rings", (4, 8), (4, 8, 16), "max | |x - c| - R | / a"),
    )
)


def catenoid_neck(R, h):
    """Return the neck radius a of the stable catenoid R = a cosh(h/(2a)) between two rings.

    The rings have radius R and separation h; a is the larger root (brentq to 1e-15 between the fold
    a* and R); beyond the fold, h/R > 1.3255, there is no catenoid.

    Parameters
    ----------
    R : float
        The rings' radius (m).
    h : float
        Their separation (m).

    Returns
    -------
    float or None
        The neck radius a (m), or None when no catenoid spans the rings.

    Examples
    --------
    >>> from weingarten.scenes.films import catenoid_neck
    >>> round(catenoid_neck(1.0, 1.0), 6)
    0.848338
    >>> print(catenoid_neck(1.0, 1.4))
    None
    """
    from scipy.optimize import brentq, minimize_scalar

    f = lambda a: catenoid_ring_radius(a, h) - R  # noqa: E731
    fold = minimize_scalar(f, bounds=(1e-3 * h, R), method="bounded", options={"xatol": 1e-14}).x
    if f(fold) > 0:
        return None
    return brentq(f, fold, R, xtol=1e-15 * R)


def _build_catenoid_film(p):
    R, h = p["R"], p["h_over_R"] * p["R"]
    n_along = p["n_along"] or max(1, int(round(p["n_around"] * h / (2 * np.pi * R) * p["aspect"])))
    m = tube(p["n_around"], n_along, R, h, p["jitter"], p["seed"])
    net = Net(nodes=m.nodes.copy(), triangles=m.triangles, triangle_stress=p["T"]).fix(m.boundary)
    return Setup(net, m, {"a": catenoid_neck(R, h), "h": 2 * np.pi * R / p["n_around"], "sep": h})


def _check_catenoid_film(setup, result, p):
    m, d = setup.mesh, setup.data
    X = result.nodes
    if d["a"] is None:
        raise ValueError(
            f"catenoid-film: no catenoid spans rings at h/R = {p['h_over_R']} (> 1.3255); the film "
            f"pinches (relax reports it)"
        )
    A, A0 = film_area(X, m.triangles), catenoid_area(d["a"], d["sep"])
    neck = section_radius(X, m.triangles, 0.0)
    h = d["h"] / p["R"]
    checks = [
        Check(
            "|A - A_catenoid| / A",
            abs(A - A0) / A0,
            0.05 * h * h,
            "area pi a (h + a sinh(h/a)) of the catenoid R = "
            "a cosh(h/2a), larger root (catenoid_area); O(h^2)",
        ),
        Check(
            "|neck - a| / a",
            abs(neck - d["a"]) / d["a"],
            0.3 * h * h,
            "neck radius a of that catenoid: the polyhedral "
            "surface cut by z = 0 (equal-area radius); O(h^2)",
        ),
        Check(
            "regularised film nodes",
            float(result.film_tangent_nodes),
            float(len(m.interior())),
            kind="min",
            oracle="every interior node moves along its normal only (film_tangent='auto')",
        ),
    ]
    rad = np.linalg.norm(X[:, :2], axis=1)
    return checks, {"node": {"radius": rad}}


register(
    Scene(
        "catenoid-film",
        "the catenoid of (8) as a soap film between two rings (T constant, 2TH = 0)",
        "a pure soap film (triangles, T) between two coaxial rings relaxes to the catenoid; beyond "
        "h/R = 1.3255 it pinches",
        {
            "n_around": Param(24, "nodes around each ring"),
            "h_over_R": Param(1.0, "ring separation / ring radius"),
            "R": Param(1.0, "ring radius (m)"),
            "T": Param(1.0, "isotropic stress (N/m)"),
            "aspect": Param(1.0, "spacing around / spacing along (when n_along = 0)"),
            "n_along": Param(0, "segments along the axis (0: from aspect)"),
            "jitter": Param(0.0, "random node offsets, fraction of a spacing (an irregular mesh)"),
            "seed": Param(0, "seed of the jitter"),
        },
        _build_catenoid_film,
        _check_catenoid_film,
        {"tol": 1e-11},
        oracle="R = a cosh(h/2a), A = pi a (h + a sinh(h/a))",
        refinement=Refinement(
            "n_around",
            (12, 24, 48),
            (12, 24, 48, 96),
            "|A - A_catenoid| / A",
            level=lambda n: {"n_around": n, "n_along": n // 6},
        ),
    )
)
