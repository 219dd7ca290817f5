"""``tchebychev-diagonals``: principal-curvature nets with the closed-form spacing of (3).

The spacing is that of the section 'Linear Weingarten surface', on three explicit linear Weingarten
surfaces of revolution::

    cmc           a Delaunay unduloid, H constant (S = 0, T = 1, p = -2TH): a_11 = a_22, curvilinear
                  squares
    pseudosphere  the tractrix surface, K = -1/R^2 (T = 0, p = 2S/R^2): P = 4 S^2 K < 0
    positive-K    a barrel of K = 1/R^2, r = C cos(s/R) (T = 0, p = -2S/R^2): P > 0

The net has theta1 along the meridians (kappa_I the meridian curvature) and theta2 around: the
closed forms (linear_weingarten_a11, linear_weingarten_a22; claim LW-a11-a22) give a_11(s) =
|L/((2S kI + T)(kI - kII))| and
a_22(s); the meridian coordinate is u = integral ds / sqrt(a_11) (scipy DOP853 at rtol 1e-13) and
the angle is theta = c theta2 with c = sqrt(a_22)/r, which must be constant along the meridian for
the closed forms to describe a principal net at all (checked).  Nodes sit at theta1 = i h, theta2 =
j h.

Checks on the discrete net (quad_metric, second order in h): the combination the derivations prove
constant (a_11 - a_22 when P = T^2 - 2Sp > 0, a_11 + a_22 when P < 0;
linear_weingarten_diagonal_constant) is
constant and equals the closed form; the combination the paper prints for the case (its 'K < 0:
a_11 - a_22 constant', 'K > 0: a_11 + a_22 constant', errata LW-K-negative and LW-K-positive) is
not; on the pseudosphere every diagonal segment has the same length (a Tchebychev net; the two
diagonals of one cell are equal on any surface of revolution by symmetry, so that is not checked);
the diagonals' normal curvature kappa = (b11 + b22)/(a11 + a22) (0 on the pseudosphere: asymptotic
lines; K/H on the barrel) and geodesic twist |tau| = |kI - kII| sqrt(a11 a22)/(a11 + a22) (claims
LW-diagonal-curvature, LW-diagonal-twist), measured by finite differences along the diagonal node
rows.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from weingarten._generated.closed_forms import (
    linear_weingarten_a11,
    linear_weingarten_a22,
    linear_weingarten_diagonal_constant,
    linear_weingarten_kappa_II,
    linear_weingarten_P,
)
from weingarten.gallery.nets import Mesh
from weingarten.measure import quad_metric
from weingarten.scenes.base import Check, Param, Refinement, Scene, Setup, register

SURFACES = ("cmc", "pseudosphere", "positive-K")


def _profile_state(kind, R, C):
    """Return the profile of one surface as an ODE in a parameter t: (geo, deriv, y0, {T, S, p}).

    geo gives (r, z, dr, dz, kappa_m, kappa_p, speed) from the state, deriv the state's derivative
    (None for the pseudosphere, whose state is t itself), y0 the start (None for the pseudosphere);
    normal n = (z' cos, z' sin, -r')/|v|.
    """
    if kind == "cmc":
        H = -1.0 / (2 * R)  # the unduloid between the cylinder of radius R and its neck C

        def geo(t, y):
            r, z, phi = y
            km, kp = 2 * H + np.sin(phi) / r, -np.sin(phi) / r
            return r, z, np.cos(phi), np.sin(phi), km, kp, 1.0

        def deriv(t, y):
            r, z, phi = y
            return np.array([np.cos(phi), np.sin(phi), -2 * H - np.sin(phi) / r])

        return geo, deriv, np.array([C, 0.0, np.pi / 2]), {"T": 1.0, "S": 0.0, "p": -2.0 * H}
    if kind == "pseudosphere":

        def geo(t, y):
            t = y[0]
            sh, th = 1 / np.cosh(t), np.tanh(t)
            r, z = R * sh, R * (t - th)
            dr, dz = -R * sh * th, R * th * th
            ddr, ddz = R * sh * (th * th - sh * sh), 2 * R * th * sh * sh
            v = np.hypot(dr, dz)
            return r, z, dr, dz, (dz * ddr - dr * ddz) / v**3, -dz / (r * v), v

        return geo, None, None, {"T": 0.0, "S": 1.0, "p": 2.0 / R**2}

    def geo(t, y):  # positive-K barrel, unit speed in s = t
        s, z = y[0], y[1]
        r, dr = C * np.cos(s / R), -(C / R) * np.sin(s / R)
        dz = np.sqrt(1 - dr * dr)
        ddr = -(C / R**2) * np.cos(s / R)
        ddz = -dr * ddr / dz
        return r, z, dr, dz, dz * ddr - dr * ddz, -dz / r, 1.0

    def deriv(t, y):
        s = y[0]
        dr = -(C / R) * np.sin(s / R)
        return np.array([1.0, np.sqrt(1 - dr * dr)])

    return geo, deriv, np.array([0.0, 0.0]), {"T": 0.0, "S": 1.0, "p": -2.0 / R**2}


def build_surface(kind, n, span, R=1.0, C=None, L=1.0):
    """Build the principal net of n x n nodes on one surface, with the closed-form spacing.

    The meridian coordinate u = integral ds / sqrt(a_11) is integrated (scipy DOP853 at rtol
    1e-13) until the meridian's chord from its start reaches span; the n nodes along it are evenly
    spaced in u (step h), the n around at theta = c h (j - (n - 1)/2) with c the mean of
    sqrt(a_22)/r (whose spread is returned: the closed forms give a principal net only if it is
    constant).

    Parameters
    ----------
    kind : {'cmc', 'pseudosphere', 'positive-K'}
        The surface.
    n : int
        Nodes per side.
    span : float
        The meridian chord covered (m).
    R : float, default 1.0
        The surface's radius (m): the cylinder of the unduloid, the tractrix's, K = 1/R^2 of the
        barrel.
    C : float or None, default None
        The unduloid's neck, the barrel's equator radius (m); None: 0.5 R, R and 0.8 R.
    L : float, default 1.0
        The constant of the closed forms linear_weingarten_a11, linear_weingarten_a22.

    Returns
    -------
    mesh : Mesh
        The net: nodes (n^2, 3) (m), edges, quads, triangles, uv, boundary.
    data : dict
        ``h``; ``c_spread``; ``normals`` (n^2, 3); per meridian node (n,): ``kI``, ``kII`` (1/m),
        ``a11``, ``a22``; the surface's ``T``, ``S``, ``p`` and ``L``; ``n``; ``idx`` (n, n), the
        nodes' grid.

    Examples
    --------
    >>> from weingarten.scenes.tchebychev import build_surface
    >>> mesh, d = build_surface("pseudosphere", 5, 1.2)
    >>> mesh.nodes.shape, round(float(d["h"]), 6), (d["T"], d["S"], d["p"]), d["c_spread"] < 1e-9
    ((25, 3), 0.520916, (0.0, 1.0, 2.0), True)
    """
    C = {"cmc": 0.5 * R, "pseudosphere": R, "positive-K": 0.8 * R}[kind] if C is None else C
    geo, deriv, y0, TSp = _profile_state(kind, R, C)
    T, S, p = TSp["T"], TSp["S"], TSp["p"]

    def metric(t, y):
        r, z, dr, dz, km, kp, v = geo(t, y)
        a11 = abs(linear_weingarten_a11(km, T, S, p, L))
        a22 = abs(linear_weingarten_a22(km, T, S, p, L))
        return a11, a22, r, v

    # the state as a function of u: d(state)/du = sqrt(a11)/|v| d(state)/dt
    if kind == "pseudosphere":

        def rhs(u, y):
            a11, a22, r, v = metric(0.0, y)
            return [np.sqrt(a11) / v]

        y_start = np.array([0.6])  # t0 on the tractrix (t > 0)
    else:

        def rhs(u, y):
            a11, a22, r, v = metric(0.0, y)
            return np.sqrt(a11) / v * deriv(0.0, y)

        y_start = y0
        if kind == "positive-K":
            y_start = np.array([-0.5 * span, 0.0])
    # integrate far enough to cover the meridian span, then pick n nodes evenly in u
    probe = solve_ivp(
        rhs,
        [0, 50.0],
        y_start,
        rtol=1e-13,
        atol=1e-14,
        dense_output=True,
        method="DOP853",
        events=_span_event(geo, metric, y_start, span, kind),
    )
    u_end = probe.t_events[0][0] if len(probe.t_events[0]) else probe.t[-1]
    h = u_end / (n - 1)
    U = h * np.arange(n)
    Y = probe.sol(U)
    a11 = np.empty(n)
    a22 = np.empty(n)
    r = np.empty(n)
    z = np.empty(n)
    nr = np.empty(n)
    nz = np.empty(n)
    km_ = np.empty(n)
    kp_ = np.empty(n)
    for i in range(n):
        ri, zi, dr, dz, km, kp, v = geo(U[i], Y[:, i])
        a11[i], a22[i] = (
            abs(linear_weingarten_a11(km, T, S, p, L)),
            abs(linear_weingarten_a22(km, T, S, p, L)),
        )
        r[i], z[i], nr[i], nz[i], km_[i], kp_[i] = ri, zi, dz / v, -dr / v, km, kp
    c = np.sqrt(a22) / r
    theta = c.mean() * h * (np.arange(n) - (n - 1) / 2)
    I, J = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    X = np.stack([r[I] * np.cos(theta[J]), r[I] * np.sin(theta[J]), z[I]], -1).reshape(-1, 3)
    N = np.stack([nr[I] * np.cos(theta[J]), nr[I] * np.sin(theta[J]), nz[I]], -1).reshape(-1, 3)
    idx = np.arange(n * n).reshape(n, n)
    quads = np.stack(
        [idx[:-1, :-1].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:].ravel(), idx[:-1, 1:].ravel()], 1
    )
    edges = np.concatenate(
        [
            np.stack([idx[:-1, :].ravel(), idx[1:, :].ravel()], 1),
            np.stack([idx[:, :-1].ravel(), idx[:, 1:].ravel()], 1),
        ]
    )
    mesh = Mesh(
        nodes=X,
        edges=edges,
        quads=quads,
        triangles=np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]]),
        uv=np.stack([U[I].ravel(), (h * (J - (n - 1) / 2)).ravel()], 1),
        boundary=np.unique(np.concatenate([idx[0], idx[-1], idx[:, 0], idx[:, -1]])),
    )
    return mesh, {
        "h": h,
        "c_spread": float(np.ptp(c) / c.mean()),
        "normals": N,
        "kI": km_,
        "kII": kp_,
        "a11": a11,
        "a22": a22,
        "T": T,
        "S": S,
        "p": p,
        "L": L,
        "n": n,
        "idx": idx,
    }


def _span_event(geo, metric, y0, span, kind):
    """Stop when the meridian arc length covered reaches span (tracked through r, z)."""
    r0, z0 = geo(0.0, y0)[:2]

    def ev(u, y):
        r, z = geo(u, y)[:2]
        return np.hypot(r - r0, z - z0) - span

    ev.terminal = True
    return ev


def diagonal_measures(X, N, idx):
    """Return the normal curvature and |geodesic twist| of both diagonals at the interior nodes.

    By central differences along the node rows (i-1, j-1), (i, j), (i+1, j+1) and (i-1, j+1), (i,
    j), (i+1, j-1): the curvature of the circle through the three points projected on the normal,
    and the change of the normal across them.

    Parameters
    ----------
    X : numpy.ndarray, shape (n^2, 3)
        The positions (m).
    N : numpy.ndarray, shape (n^2, 3)
        The unit normals.
    idx : numpy.ndarray of int, shape (n, n)
        The nodes' grid.

    Returns
    -------
    list of tuple
        For each diagonal, (kappa, |tau|): numpy.ndarray, shape ((n - 2)^2,) each (1/m), the
        interior nodes row by row.

    Examples
    --------
    >>> from weingarten.scenes.tchebychev import build_surface, diagonal_measures
    >>> mesh, d = build_surface("pseudosphere", 5, 1.2)
    >>> (k1, t1), (k2, t2) = diagonal_measures(mesh.nodes, d["normals"], d["idx"])
    >>> k1.shape, bool(abs(k1).max() < 0.05)  # the asymptotic lines: kappa = 0 to O(h^2)
    ((9,), True)
    """
    out = []
    n = idx.shape[0]
    for dj in (1, -1):
        kap, tau = [], []
        for i in range(1, n - 1):
            for j in range(1, n - 1):
                a, b, c = idx[i - 1, j - dj], idx[i, j], idx[i + 1, j + dj]
                # curvature of the circle through the three points, projected on the normal
                t = (X[c] - X[a]) / np.linalg.norm(X[c] - X[a])
                l1, l2 = np.linalg.norm(X[b] - X[a]), np.linalg.norm(X[c] - X[b])
                second = 2 * ((X[c] - X[b]) / l2 - (X[b] - X[a]) / l1) / (l1 + l2)
                kap.append(float(np.dot(N[b], second)))
                dn = (N[c] - N[a]) / (l1 + l2)
                tau.append(abs(float(np.dot(np.cross(N[b], t), dn))))
        out.append((np.array(kap), np.array(tau)))
    return out


def build(p):
    """Build the principal nets of the surfaces asked for (no net to relax).

    Parameters
    ----------
    p : dict
        The scene's parameters: ``surface`` (cmc, pseudosphere, positive-K or all), ``n``,
        ``span`` (m).

    Returns
    -------
    Setup
        No net (``None``); the first surface's mesh; ``data["built"]``: {surface: (mesh, data)} of
        :func:`build_surface`.

    Raises
    ------
    ValueError
        For an unknown surface.

    Examples
    --------
    >>> from weingarten import scenes
    >>> from weingarten.scenes import tchebychev
    >>> sc = scenes.get("tchebychev-diagonals")
    >>> setup = tchebychev.build(sc.resolve({"n": 5, "surface": "pseudosphere"}))
    >>> setup.net is None, list(setup.data["built"])
    (True, ['pseudosphere'])
    """
    surfaces = SURFACES if p["surface"] == "all" else (p["surface"],)
    for s in surfaces:
        if s not in SURFACES:
            raise ValueError(
                f"tchebychev-diagonals: surface must be one "
                f"of {', '.join(SURFACES)} or all, got {s!r}"
            )
    built = {s: build_surface(s, p["n"], p["span"]) for s in surfaces}
    first = built[surfaces[0]][0]
    return Setup(None, first, {"built": built})


def check(setup, result, p):
    """Hold each principal net to the closed forms: its constant combination and its diagonals.

    Per surface: the profile's parallel curvature against linear_weingarten_kappa_II of its
    meridian curvature;
    the spread of sqrt(a_22)/r; the combination the derivations prove constant (a_11 - a_22, or
    a_11 + a_22 when P < 0) against linear_weingarten_diagonal_constant (O(h^2)); the combination
    the paper prints
    for the case, which must not be constant (errata LW-K-negative, LW-K-positive); on the
    pseudosphere equal diagonal segments; the diagonals' normal curvature and geodesic twist
    (:func:`diagonal_measures`) against the closed forms.

    Parameters
    ----------
    setup : Setup
        What :func:`build` returned.
    result : None
        No relaxation (ignored).
    p : dict
        The scene's parameters.

    Returns
    -------
    checks : list of Check
        Five to seven checks per surface.
    fields : dict
        ``{"cell": {"a11_minus_a22": (c,)}}``: the metric's a_11 - a_22 at each cell of the first
        surface.

    Examples
    --------
    >>> from weingarten import scenes
    >>> from weingarten.scenes import tchebychev
    >>> sc = scenes.get("tchebychev-diagonals")
    >>> p = sc.resolve({"n": 5, "surface": "pseudosphere"})
    >>> checks, fields = tchebychev.check(tchebychev.build(p), None, p)
    >>> len(checks), all(c.ok for c in checks)
    (7, True)
    """
    checks = []
    fields = {}
    for s, (mesh, d) in setup.data["built"].items():
        h = d["h"]
        met = quad_metric(mesh.nodes, mesh.quads, h, h)
        P = linear_weingarten_P(d["T"], d["S"], d["p"])
        const = linear_weingarten_diagonal_constant(
            d["T"], d["S"], d["p"], d["L"]
        )  # a11 - s1 s2 a22, s1 = +1
        if s == "cmc":
            proven, printed = met["a11"] - met["a22"], None
            target, pname = 0.0, "a11 - a22"
            scale = float(np.mean(met["a11"]))
        elif P < 0:
            proven, printed, pname = met["a11"] + met["a22"], met["a11"] - met["a22"], "a11 + a22"
            target = abs(const)
            scale = target
        else:
            proven, printed, pname = met["a11"] - met["a22"], met["a11"] + met["a22"], "a11 - a22"
            target = -const if np.mean(proven) * const < 0 else const
            scale = abs(target)
        hh = h * h
        kII_lw = np.array([linear_weingarten_kappa_II(k, d["T"], d["S"], d["p"]) for k in d["kI"]])
        checks.append(
            Check(
                f"{s}: max |kII - kII(kI) of (2)| / |k|",
                float(np.abs(d["kII"] - kII_lw).max() / np.abs(d["kI"]).max()),
                1e-9,
                "the profile (integrated on its own ODE) is the linear Weingarten surface 2TH + "
                "2SK + p = 0: its parallel curvature is linear_weingarten_kappa_II of its meridian "
                "curvature "
                "(LW-2-kappa-II)",
            )
        )
        checks.append(
            Check(
                f"{s}: spread of sqrt(a22)/r along the meridian",
                d["c_spread"],
                1e-9,
                "linear_weingarten_a22 is the metric of the parallels r^2 "
                "c^2 (the closed forms give a principal net)",
            )
        )
        checks.append(
            Check(
                f"{s}: max |{pname} - closed form| / scale",
                float(np.abs(proven - target).max()) / scale,
                2.0 * hh,
                "LW-3-difference / LW-3-sum / LW-S0-curvilinear-squares "
                "(linear_weingarten_diagonal_constant); "
                "O(h^2) of the cell-centre metric",
            )
        )
        if printed is not None:
            case = "K < 0" if P < 0 else "K > 0"
            checks.append(
                Check(
                    f"{s}: spread of the printed "
                    f"{'a11 - a22' if P < 0 else 'a11 + a22'} ({case}) / scale",
                    float(np.ptp(printed)) / scale,
                    0.05,
                    f"the paper's printed {case} case is refuted (erratum "
                    f"LW-K-{'negative' if P < 0 else 'positive'})",
                    kind="min",
                )
            )
        if P < 0 and s != "cmc":
            dl = np.concatenate([met["d02"], met["d13"]])
            checks.append(
                Check(
                    f"{s}: spread of the diagonal lengths / mean",
                    float(np.ptp(dl) / dl.mean()),
                    2.0 * hh,
                    "a11 + a22 constant: the diagonals (asymptotic lines) form a Tchebychev net of "
                    "equal segments (LW-K-negative)",
                )
            )
        (k1, t1), (k2, t2) = diagonal_measures(mesh.nodes, d["normals"], d["idx"])
        n = d["n"]
        ii = np.repeat(np.arange(1, n - 1), n - 2)
        kI, kII, a11, a22 = d["kI"][ii], d["kII"][ii], d["a11"][ii], d["a22"][ii]
        kap = (kI * a11 + kII * a22) / (a11 + a22)
        tau = np.abs(kI - kII) * np.sqrt(a11 * a22) / (a11 + a22)
        ks = float(np.max(np.abs(d["kI"]) + np.abs(d["kII"])))
        checks.append(
            Check(
                f"{s}: max |kappa_diag - (b11+b22)/(a11+a22)| / |k|",
                float(max(np.abs(k1 - kap).max(), np.abs(k2 - kap).max())) / ks,
                5.0 * hh,
                "LW-diagonal-curvature"
                + (
                    " (0: asymptotic lines)"
                    if P < 0 and s != "cmc"
                    else " (K/H, LW-K-positive)"
                    if s == "positive-K"
                    else " (H)"
                ),
            )
        )
        checks.append(
            Check(
                f"{s}: max ||tau_diag| - |kI-kII| sqrt(a11 a22)/(a11+a22)| / |k|",
                float(max(np.abs(t1 - tau).max(), np.abs(t2 - tau).max())) / ks,
                5.0 * hh,
                "LW-diagonal-twist",
            )
        )
        fields[s] = {"a11": met["a11"], "a22": met["a22"]}
    first = next(iter(fields))
    return checks, {"cell": {"a11_minus_a22": fields[first]["a11"] - fields[first]["a22"]}}


register(
    Scene(
        "tchebychev-diagonals",
        "section 'Linear Weingarten surface': (3), the K < 0 and K > 0 cases",
        "principal-curvature nets with the closed-form spacing "
        "on CMC, K < 0 and K > 0 surfaces of revolution",
        {
            "surface": Param("all", "cmc, pseudosphere, positive-K or all"),
            "n": Param(21, "nodes per side of each net"),
            "span": Param(1.2, "meridian chord covered (m), radius R = 1"),
        },
        build,
        check,
        {},
        oracle="a11 -+ a22 constant (corrected (3)); equal diagonals; kappa, tau",
        refinement=Refinement(
            "n",
            (21, 41),
            (21, 41, 81),
            "pseudosphere: max |a11 + a22 - closed form| / scale",
            mesh_size=lambda run: float(next(iter(run.setup.data["built"].values()))[1]["h"]),
        ),
    )
)
