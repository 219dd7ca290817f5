"""Sections 'The membrane equilibrium equations' and 'Boundary conditions at a free edge',
and Appendix B's equilibrium equations (B3), (B4)."""

from __future__ import annotations

import sympy as sp

from derivations import generic
from derivations.claims import Evidence, eq, identity
from derivations.conventions import THETA, S, T, fun, fun_matrix, p, sym_matrix, th1, th2
from derivations.registry import claim
from derivations.surface import Surface

SEC = "The membrane equilibrium equations"
R2 = range(2)


@claim(
    "B3-equilibrium-components",
    "(B2), (B3)",
    "Appendix B",
    r"\nabla\cdot\boldsymbol\sigma+\mathbf{p}=0,\ \boldsymbol\sigma = "
    r"\sigma^{\alpha\beta}\mathbf{a}_\alpha\mathbf{a}_\beta+\sigma^\alpha\mathbf{a}_\alpha"
    r"\mathbf{n}:\ \sigma^{\alpha\beta}|_\alpha-\sigma^\alpha "
    r"b^\beta_\alpha+p^\beta=0,\ \sigma^{\alpha\beta}b_{\alpha\beta}+\sigma^\alpha|_\alpha+p=0",
    assumptions="generic surface r(theta), generic (not necessarily symmetric) sigma^ab(theta) and "
    "sigma^a(theta); div Q = a^g . Q_{,g}; the tangential and normal components of div sigma are "
    "as printed",
)
def _():
    S = generic.position()
    sig = fun_matrix("s", symmetric=False)
    sv = generic.vector_field("t")
    n, up = S.normal, S.contravariant_base
    # sigma as a 3x3 dyadic: sigma^{ab} a_a (x) a_b + sigma^a a_a (x) n
    Sig = sp.zeros(3, 3)
    for al in R2:
        for be in R2:
            Sig += sig[al, be] * S.base[al] * S.base[be].T
        Sig += sv[al] * S.base[al] * n.T
    div = sum(((up[g].T * Sig.diff(THETA[g])).T for g in R2), sp.zeros(3, 1))
    D = S.cov_tensor_up(sig)
    Dv = S.cov_vector_up(sv)
    bm = S.b_mixed
    tang = [sum(D[al][be][al] for al in R2) - sum(sv[al] * bm[be, al] for al in R2) for be in R2]
    norm = sum(sig[al, be] * S.b[al, be] for al in R2 for be in R2) + sum(Dv[al][al] for al in R2)
    pred = sum((tang[be] * S.base[be] for be in R2), sp.zeros(3, 1)) + norm * n
    return identity(div - pred, pointwise=True)


@claim(
    "codazzi-is-equilibrium",
    "(4), (A12)",
    SEC,
    r"(\epsilon^{\alpha\lambda}\epsilon^{\beta\mu}b_{\lambda\mu})|_\alpha = 0 "
    r"\text{ on every surface, and }(\epsilon^{\alpha\lambda}\epsilon^{\beta\mu}b_{\lambda\mu})"
    r"|_\alpha = \epsilon^{\beta\mu}\,\epsilon^{\alpha\lambda}b_{\lambda\mu}|_\alpha = "
    r"-\epsilon^{\beta\mu}C_\mu",
    assumptions="first part on a generic surface r(theta); second part, the exact relation to the "
    "Codazzi residuals C_mu = eps^{ab} b_{a mu}|_b of (A12), for generic a_ab, b_ab (so tangential "
    "equilibrium (4) of the tensor eps eps b is the Codazzi equations, component for component)",
)
def _():
    S = generic.position()
    r1 = S.divergence_up(S.eps_eps_b())
    F = generic.forms()
    div = F.divergence_up(F.eps_eps_b())
    C = F.codazzi()
    r2 = [div[be] + sum(F.eps_upper[be, m] * C[m] for m in R2) for be in R2]

    part2 = identity(*r2)
    if part2.verdict != "holds":
        return Evidence("unproven", "symbolic", "the relation to (A12) did not reduce to 0")
    return identity(
        *r1, pointwise=True, note="relation to (A12) reduces to 0 (twin of the first part)"
    )


@claim(
    "eps-eps-b-interchanged",
    "(4)",
    SEC,
    r"\epsilon^{\alpha\lambda}\epsilon^{\beta\mu}b_{\lambda\mu} = "
    r"2Ha^{\alpha\beta}-b^{\alpha\beta}:\ \text{same principal directions as } b, "
    r"\text{ principal values } \kappa_{II}, \kappa_I \text{ interchanged}",
    assumptions="any a_ab, b_ab; the mixed tensor 2H delta - b^a_g "
    "commutes with b^a_g and has eigenvalues 2H - kappa",
)
def _():
    Sf = Surface(sym_matrix("a"), sym_matrix("b"))
    E = Sf.eps_eps_b()
    r1 = E - (2 * Sf.H * Sf.a_inv - Sf.b_upper)
    mixed = E * Sf.a  # (eps eps b)^a_g
    bm = Sf.b_mixed
    r2 = mixed * bm - bm * mixed  # commute: same eigenvectors
    k1, k2 = Sf.principal_curvatures
    r3 = [mixed.trace() - (k1 + k2), mixed.det() - Sf.K, (2 * Sf.H - k1) - k2]
    return identity(r1, r2, *r3)


@claim(
    "principal-stress-spacing",
    "(4), (1)",
    SEC,
    r"\log\sqrt{a_{11}} = \int\frac{d\sigma_{II}}{\sigma_I-\sigma_{II}},\quad \log\sqrt{a_{22}} = "
    r"\int\frac{d\sigma_I}{-\sigma_I+\sigma_{II}}\ \Leftrightarrow\ \sigma^{\alpha\beta}|_\alpha "
    r"= 0",
    assumptions="coordinates along principal stress directions: a_12 = sigma^12 = 0, sigma^11 = "
    "sigma_I/a_11, sigma^22 = sigma_II/a_22 with generic sigma_I(theta), sigma_II(theta); each "
    "equilibrium component is an explicit multiple of the corresponding differential relation",
)
def _():
    a11, a22 = fun("a11"), fun("a22")
    sI, sII = fun("sigmaI"), fun("sigmaII")
    Sf = Surface.from_forms(sp.Matrix([[a11, 0], [0, a22]]))
    sig = sp.Matrix([[sI / a11, 0], [0, sII / a22]])
    div = Sf.divergence_up(sig)
    E1 = sp.diff(sp.log(sp.sqrt(a22)), th1) - sp.diff(sI, th1) / (-sI + sII)
    E2 = sp.diff(sp.log(sp.sqrt(a11)), th2) - sp.diff(sII, th2) / (sI - sII)
    return identity(
        sp.expand_log(div[0] - (sI - sII) * E1 / a11, force=True),
        sp.expand_log(div[1] - (sII - sI) * E2 / a22, force=True),
    )


@claim(
    "principal-stress-values",
    "(4)",
    SEC,
    r"\sigma_I = \frac{\sigma^{11}}{a^{11}},\ \sigma_{II} = \frac{\sigma^{22}}{a^{22}}\ "
    r"\text{(eigenvalues of } \sigma^\alpha_{\ \beta})",
    assumptions="a_12 = sigma^12 = 0",
)
def _():
    a11, a22, s11, s22 = sp.symbols("a11 a22 s11 s22", positive=True)
    Sf = Surface(sp.Matrix([[a11, 0], [0, a22]]))
    mixed = sp.Matrix([[s11, 0], [0, s22]]) * Sf.a
    return identity(
        eq(mixed[0, 0], s11 / Sf.a_inv[0, 0]),
        eq(mixed[1, 1], s22 / Sf.a_inv[1, 1]),
        eq(mixed[0, 1], 0),
        eq(mixed[1, 0], 0),
    )


@claim(
    "free-edge-principal",
    "free edge",
    "Boundary conditions at a free edge",
    r"\text{no traction on an edge with in-plane normal } \nu:\ \sigma\cdot\nu = 0 \Rightarrow \nu "
    r"\text{ is a principal direction with principal stress } 0 "
    r"\text{ and the edge tangent is the other principal direction}",
    assumptions="a symmetric 2x2 membrane stress in an orthonormal tangent frame; the edge normal "
    "nu and tangent tau parametrised rationally, nu = ((1-t^2), 2t)/(1+t^2)",
)
def _():
    t, s11, s12, s22 = sp.symbols("t s11 s12 s22", real=True)
    nu = sp.Matrix([1 - t**2, 2 * t]) / (1 + t**2)
    tau = sp.Matrix([-2 * t, 1 - t**2]) / (1 + t**2)
    gen = sp.Matrix([[s11, s12], [s12, s22]])
    Rm = sp.Matrix.hstack(nu, tau)
    in_frame = Rm.T * gen * Rm  # components in the (nu, tau) frame
    r_frame = gen - Rm * in_frame * Rm.T  # the frame is orthonormal: sigma is recovered
    # sigma . nu = 0 means in_frame[0, 0] = in_frame[1, 0] = 0, leaving sigma = lambda tau tau^T
    lam = in_frame[1, 1]
    sig = lam * tau * tau.T
    return identity(r_frame, sig * nu, sig * tau - lam * tau)


@claim(
    "free-edge-T-S",
    "(D3), free edge",
    "Boundary conditions at a free edge",
    r"\sigma_{II} = 0 \text{ along a free edge with (D3) } "
    r"\sigma_{II} = T+S\kappa_I \Rightarrow T+S\kappa_I = 0",
    assumptions="the linear Weingarten membrane of Appendix D; "
    "the edge along the principal direction of sigma_I",
)
def _():

    Sf = Surface(sym_matrix("a"), sym_matrix("b"))
    sig_mixed = (T * Sf.a_inv + S * Sf.eps_eps_b()) * Sf.a  # (D2) as a mixed tensor
    kap = sp.Symbol("kappa")
    d = Sf.principal_direction(kap)
    # (D2) acting on the direction of a root kappa gives (T + S(2H - kappa)) d, up to a multiple of
    # det(b - kappa a), which vanishes at kappa_I and kappa_II (A9, A10); and 2H - kappa_I =
    # kappa_II
    detM = (Sf.b - kap * Sf.a).det()
    r = sig_mixed * d - (T + S * (2 * Sf.H - kap)) * d + S * Sf.a_inv * sp.Matrix([0, detM])
    k1, k2 = Sf.principal_curvatures
    return identity(r, 2 * Sf.H - k1 - k2)


# ----------------------------------------------------------- a free edge on a surface of revolution
RHO, R0 = sp.symbols("rho r0", positive=True)
#: the free-edge surface's T, S, p: the exported forms take signed T and p (real symbols); the
#: claims substitute T = -Tm, p = -pm with Tm, pm > 0 (see free_edge_sin_phi for why these signs)
TR, SP, PR = sp.Symbol("T", real=True), sp.Symbol("S", positive=True), sp.Symbol("p", real=True)
TM, PM = sp.symbols("T_m p_m", positive=True)
SIGNS = {TR: -TM, PR: -PM}


def free_edge_sin_phi():
    """sin(phi)(rho) of the axisymmetric linear Weingarten surface with a free circular edge at
    rho = r0: the root of S s^2 + T rho s + (p/2)(rho^2 - r0^2) = 0 with T + S s(r0)/r0 = 0 (phi the
    slope angle of the profile z(rho), upward normal: s > 0 where the surface rises outward).

    Signs: the edge is stable only for T < 0 (an isotropic compression, with S > 0 and p < 0 keeping
    both principal stresses tensile inside): an edge moved outward then meets a compressive
    meridional stress that pushes it back; with T > 0 the same displacement leaves a tension that
    opens the hole further, as it opens a hole in a soap film.  For T < 0 the root is (-T rho +
    sqrt(Q))/(2S)."""
    T, S, p = TR, SP, PR
    return (-T * RHO + sp.sqrt(T**2 * RHO**2 - 2 * S * p * (RHO**2 - R0**2))) / (2 * S)


def free_edge_meridional_stress():
    """sigma_merid = T + S s/rho = (T + sqrt(T^2 - 2Sp(1 - r0^2/rho^2)))/2 evaluated without the
    cancellation at the edge (T < 0): -S p (1 - r0^2/rho^2) / (sqrt(T^2 - 2Sp(1 - r0^2/rho^2)) -
    T)."""
    T, S, p = TR, SP, PR
    u = 1 - R0**2 / RHO**2
    return -S * p * u / (sp.sqrt(T**2 - 2 * S * p * u) - T)


@claim(
    "free-edge-axisymmetric-first-integral",
    "(D4), free edge",
    "Boundary conditions at a free edge",
    r"z(\rho):\ 2TH + 2SK + p = \frac{1}{\rho}\frac{d}{d\rho}\left(T\rho s + S s^2 + "
    r"\tfrac{p}{2}\rho^2\right),\ s = \sin\phi = \frac{z'}{\sqrt{1+z'^2}},\ \kappa_m = "
    r"s',\ \kappa_p = s/\rho",
    assumptions="a surface of revolution r = (rho cos, rho sin, z(rho)) with the upward normal, "
    "built by Surface from a rational parametrisation of the circle and the 2-jet z = g (rho - "
    "rho0) + g2 (rho - rho0)^2/2 at a generic point (rho0, g, g2)",
)
def _():

    t = sp.Symbol("t", real=True)
    rho0 = sp.Symbol("rho0", positive=True)
    g, g2 = sp.symbols("g g2", real=True)
    z = g * (RHO - rho0) + g2 * (RHO - rho0) ** 2 / 2
    Sf = Surface.from_position(
        sp.Matrix([RHO * (1 - t**2) / (1 + t**2), RHO * 2 * t / (1 + t**2), z]), theta=(RHO, t)
    )
    at = {RHO: rho0, t: 0}
    H, K = Sf.H.subs(at), Sf.K.subs(at)
    w = sp.sqrt(1 + g**2)
    s, ds = g / w, g2 / w**3  # sin(phi) and its rho-derivative at the point
    first = (T * (s + rho0 * ds) + 2 * S * s * ds + p * rho0) / rho0
    return identity(2 * T * H + 2 * S * K + p - first, K - ds * s / rho0, 2 * H - ds - s / rho0)


@claim(
    "free-edge-axisymmetric-profile",
    "(D3), free edge",
    "Boundary conditions at a free edge",
    r"s(\rho) = \frac{-T\rho + \sqrt{T^2\rho^2 - 2Sp(\rho^2 - r_0^2)}}{2S}:\ (D4)\ \text{holds,}\ "
    r"T + S\kappa_I = 0\ \text{at the free edge}\ \rho = r_0,\ \sigma_{merid} = "
    r"\tfrac{1}{2}\left(T + \sqrt{T^2 - 2Sp(1 - r_0^2/\rho^2)}\right) = "
    r"\frac{-Sp(1 - r_0^2/\rho^2)}{\sqrt{T^2 - 2Sp(1 - r_0^2/\rho^2)} - T} \geq 0,\ \sigma_{hoop} "
    r"= T + S s' > 0",
    assumptions="the first integral of free-edge-axisymmetric-first-integral with its constant "
    "fixed by the free edge; the edge is a parallel, a principal direction, with kappa_I = kappa_p "
    "= s/rho; (D3): sigma_merid = T + S kappa_p, sigma_hoop = T + S kappa_m; T < 0, S > 0, p < 0 "
    "(the stable edge)",
)
def _():
    T, S, p = TR, SP, PR
    s = free_edge_sin_phi()
    ode = T * (RHO * s).diff(RHO) + S * (s**2).diff(RHO) + p * RHO
    edge = (T + S * s / RHO).subs(RHO, R0)
    q = sp.sqrt(T**2 - 2 * S * p * (1 - R0**2 / RHO**2))
    merid = T + S * s / RHO - (T + q) / 2
    # the two square roots agree for rho > 0: sqrt(T^2 rho^2 - ...) = rho sqrt(T^2 - ...)
    merid = merid.subs(sp.sqrt(T**2 * RHO**2 - 2 * S * p * (RHO**2 - R0**2)), RHO * q)
    stable = free_edge_meridional_stress() - (T + q) / 2
    # sigma_hoop - (T + rho (T^2 - 2Sp) / sqrt(Q)) / 2 = 0: with T, p < 0 the second term
    # exceeds -T > 0
    Q = T**2 * RHO**2 - 2 * S * p * (RHO**2 - R0**2)
    hoop = T + S * s.diff(RHO) - (T + RHO * (T**2 - 2 * S * p) / sp.sqrt(Q)) / 2
    return identity(
        *(sp.sympify(r).subs(SIGNS) for r in (ode, edge, merid, stable, hoop)),
        proves={
            "free_edge_sin_phi": [free_edge_sin_phi()],
            "free_edge_meridional_stress": [free_edge_meridional_stress()],
        },
    )


# ---------------------------------------------------------------- the type of the equations
@claim(
    "type-equilibrium-elliptic-iff-K-positive",
    "the membrane equilibrium equations",
    SEC,
    r"\text{on a given shape, with } \sigma^{\alpha\beta} = \epsilon^{\alpha\lambda}"
    r"\epsilon^{\beta\mu}\phi|_{\lambda\mu} \text{ (a stress function), the normal equation } "
    r"\sigma^{\alpha\beta}b_{\alpha\beta}+p = 0 \text{ has the principal symbol } "
    r"M^{\lambda\mu}\xi_\lambda\xi_\mu,\ M^{\lambda\mu} = \epsilon^{\alpha\lambda}"
    r"\epsilon^{\beta\mu}b_{\alpha\beta},\ a\det M = K: \text{ elliptic iff } "
    r"K>0,\ \text{hyperbolic iff } K<0",
    assumptions="any a_ab (positive definite), b_ab; the principal part of phi|_lm is phi_,lm; a "
    "quadratic form in xi is definite (elliptic) iff its determinant is positive, indefinite "
    "(hyperbolic) iff negative, and a > 0, so the sign of det M is the sign of K",
)
def _():
    Sf = Surface(sym_matrix("a"), sym_matrix("b"))
    e = Sf.eps_upper
    M = sp.Matrix(
        2, 2, lambda l, m: sum(e[al, l] * e[be, m] * Sf.b[al, be] for al in R2 for be in R2)
    )
    return identity(eq(Sf.det_a * M.det(), Sf.K))


@claim(
    "type-formfinding-hyperbolic-iff-P-negative",
    "the membrane equilibrium equations",
    SEC,
    r"\text{form-finding (given } \sigma^{\alpha\beta}, \text{ unknown height } "
    r"z\text{): the normal equation's principal part is } \sigma^{\alpha\beta}z_{,\alpha\beta},\ "
    r"\det(\sigma^{\alpha\beta})\,a = P:\ \text{elliptic iff } P>0,\ \text{hyperbolic iff } P<0",
    assumptions="any sigma^ab (symmetric), a_ab (positive definite); P the product of principal "
    "stresses, det sigma^a_b (claim C9-product-determinant); the symbol sigma^ab xi_a xi_b is "
    "definite iff its determinant is positive",
)
def _():
    a = sym_matrix("a")
    sig = sp.Matrix(2, 2, lambda i, j: sp.Symbol(f"s{min(i, j) + 1}{max(i, j) + 1}", real=True))
    return identity(eq(sig.det() * a.det(), (sig * a).det()))
