"""Sections 'The membrane equilibrium equations' and 'Boundary conditions at a free edge',
and Appendix B's equilibrium equations (B3), (B4)."""
from __future__ import annotations

import sympy as sp

from . import generic
from .claims import claim, identity
from .conventions import THETA, fun, fun_matrix, sym_matrix, th1, th2
from .surface import Surface

SEC = "The membrane equilibrium equations"
R2 = range(2)


@claim("B3-equilibrium-components", "(B2), (B3)", "Appendix B",
       r"\nabla\cdot\boldsymbol\sigma+\mathbf{p}=0,\ \boldsymbol\sigma = \sigma^{\alpha\beta}\mathbf{a}_\alpha\mathbf{a}_\beta+\sigma^\alpha\mathbf{a}_\alpha\mathbf{n}:"
       r"\ \sigma^{\alpha\beta}|_\alpha-\sigma^\alpha b^\beta_\alpha+p^\beta=0,\ \sigma^{\alpha\beta}b_{\alpha\beta}+\sigma^\alpha|_\alpha+p=0",
       assumptions="generic surface r(theta), generic (not necessarily symmetric) sigma^ab(theta) and sigma^a(theta); "
                   "div Q = a^g . Q_{,g}; the tangential and normal components of div sigma are as printed")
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


@claim("codazzi-is-equilibrium", "(4), (A12)", SEC,
       r"(\epsilon^{\alpha\lambda}\epsilon^{\beta\mu}b_{\lambda\mu})|_\alpha = 0 \text{ on every surface, and }"
       r"(\epsilon^{\alpha\lambda}\epsilon^{\beta\mu}b_{\lambda\mu})|_\alpha = \epsilon^{\beta\mu}\,\epsilon^{\alpha\lambda}b_{\lambda\mu}|_\alpha"
       r" = -\epsilon^{\beta\mu}C_\mu",
       assumptions="first part on a generic surface r(theta); second part, the exact relation to the Codazzi residuals "
                   "C_mu = eps^{ab} b_{a mu}|_b of (A12), for generic a_ab, b_ab (so tangential equilibrium (4) of the "
                   "tensor eps eps b is the Codazzi equations, component for component)")
def _():
    S = generic.position()
    r1 = S.divergence_up(S.eps_eps_b())
    F = generic.forms()
    div = F.divergence_up(F.eps_eps_b())
    C = F.codazzi()
    r2 = [div[be] + sum(F.eps_upper[be, m] * C[m] for m in R2) for be in R2]
    from .prove import is_zero
    from .claims import Evidence
    ev = identity(*r1, pointwise=True)
    if ev.verdict != "holds" or not is_zero(r2):
        return Evidence("unproven", "symbolic", "one of the two parts did not reduce to 0")
    return Evidence("holds", "symbolic", "divergence vanishes at a generic point; relation to (A12) reduces to 0")


@claim("eps-eps-b-interchanged", "(4)", SEC,
       r"\epsilon^{\alpha\lambda}\epsilon^{\beta\mu}b_{\lambda\mu} = 2Ha^{\alpha\beta}-b^{\alpha\beta}:\ "
       r"\text{same principal directions as } b, \text{ principal values } \kappa_{II}, \kappa_I \text{ interchanged}",
       assumptions="any a_ab, b_ab; the mixed tensor 2H delta - b^a_g commutes with b^a_g and has eigenvalues 2H - kappa")
def _():
    Sf = Surface(sym_matrix("a"), sym_matrix("b"))
    E = Sf.eps_eps_b()
    r1 = E - (2 * Sf.H * Sf.a_inv - Sf.b_upper)
    mixed = E * Sf.a               # (eps eps b)^a_g
    bm = Sf.b_mixed
    r2 = mixed * bm - bm * mixed   # commute: same eigenvectors
    k1, k2 = Sf.principal_curvatures
    r3 = [mixed.trace() - (k1 + k2), mixed.det() - Sf.K, (2 * Sf.H - k1) - k2]
    return identity(r1, r2, *r3)


@claim("principal-stress-spacing", "(4), (1)", SEC,
       r"\log\sqrt{a_{11}} = \int\frac{d\sigma_{II}}{\sigma_I-\sigma_{II}},\quad \log\sqrt{a_{22}} = \int\frac{d\sigma_I}{-\sigma_I+\sigma_{II}}"
       r"\ \Leftrightarrow\ \sigma^{\alpha\beta}|_\alpha = 0",
       assumptions="coordinates along principal stress directions: a_12 = sigma^12 = 0, sigma^11 = sigma_I/a_11, "
                   "sigma^22 = sigma_II/a_22 with generic sigma_I(theta), sigma_II(theta); each equilibrium component "
                   "is an explicit multiple of the corresponding differential relation")
def _():
    a11, a22 = fun("a11"), fun("a22")
    sI, sII = fun("sigmaI"), fun("sigmaII")
    Sf = Surface.from_forms(sp.Matrix([[a11, 0], [0, a22]]))
    sig = sp.Matrix([[sI / a11, 0], [0, sII / a22]])
    div = Sf.divergence_up(sig)
    E1 = sp.diff(sp.log(sp.sqrt(a22)), th1) - sp.diff(sI, th1) / (-sI + sII)
    E2 = sp.diff(sp.log(sp.sqrt(a11)), th2) - sp.diff(sII, th2) / (sI - sII)
    return identity(sp.expand_log(div[0] - (sI - sII) * E1 / a11, force=True),
                    sp.expand_log(div[1] - (sII - sI) * E2 / a22, force=True))


@claim("principal-stress-values", "(4)", SEC,
       r"\sigma_I = \frac{\sigma^{11}}{a^{11}},\ \sigma_{II} = \frac{\sigma^{22}}{a^{22}}\ \text{(eigenvalues of } \sigma^\alpha_{\ \beta})",
       assumptions="a_12 = sigma^12 = 0")
def _():
    a11, a22, s11, s22 = sp.symbols("a11 a22 s11 s22", positive=True)
    Sf = Surface(sp.Matrix([[a11, 0], [0, a22]]))
    mixed = sp.Matrix([[s11, 0], [0, s22]]) * Sf.a
    return identity(mixed[0, 0] - s11 / Sf.a_inv[0, 0], mixed[1, 1] - s22 / Sf.a_inv[1, 1], mixed[0, 1], mixed[1, 0])


@claim("free-edge-principal", "free edge", "Boundary conditions at a free edge",
       r"\text{no traction on an edge with in-plane normal } \nu:\ \sigma\cdot\nu = 0 \Rightarrow \nu \text{ is a principal direction with principal stress } 0"
       r" \text{ and the edge tangent is the other principal direction}",
       assumptions="a symmetric 2x2 membrane stress in an orthonormal tangent frame; the edge normal nu and tangent "
                   "tau parametrised rationally, nu = ((1-t^2), 2t)/(1+t^2)")
def _():
    t, s11, s12, s22 = sp.symbols("t s11 s12 s22", real=True)
    nu = sp.Matrix([1 - t ** 2, 2 * t]) / (1 + t ** 2)
    tau = sp.Matrix([-2 * t, 1 - t ** 2]) / (1 + t ** 2)
    gen = sp.Matrix([[s11, s12], [s12, s22]])
    Rm = sp.Matrix.hstack(nu, tau)
    in_frame = Rm.T * gen * Rm          # components in the (nu, tau) frame
    r_frame = gen - Rm * in_frame * Rm.T  # the frame is orthonormal: sigma is recovered
    # sigma . nu = 0 means in_frame[0, 0] = in_frame[1, 0] = 0, leaving sigma = lambda tau tau^T
    lam = in_frame[1, 1]
    sig = lam * tau * tau.T
    return identity(r_frame, sig * nu, sig * tau - lam * tau)


@claim("free-edge-T-S", "(D3), free edge", "Boundary conditions at a free edge",
       r"\sigma_{II} = 0 \text{ along a free edge with (D3) } \sigma_{II} = T+S\kappa_I \Rightarrow T+S\kappa_I = 0",
       assumptions="the linear Weingarten membrane of Appendix D; the edge along the principal direction of sigma_I")
def _():
    from .conventions import S, T, kI
    Sf = Surface(sym_matrix("a"), sym_matrix("b"))
    sig_mixed = (T * Sf.a_inv + S * Sf.eps_eps_b()) * Sf.a   # (D2) as a mixed tensor
    kap = sp.Symbol("kappa")
    d = Sf.principal_direction(kap)
    # (D2) acting on the direction of a root kappa gives (T + S(2H - kappa)) d, up to a multiple of
    # det(b - kappa a), which vanishes at kappa_I and kappa_II (A9, A10); and 2H - kappa_I = kappa_II
    detM = (Sf.b - kap * Sf.a).det()
    r = sig_mixed * d - (T + S * (2 * Sf.H - kap)) * d + S * Sf.a_inv * sp.Matrix([0, detM])
    k1, k2 = Sf.principal_curvatures
    return identity(r, 2 * Sf.H - k1 - k2)
