"""Appendix C (finite strain, isotropic membranes, (C1)-(C10)), the section 'Isotropic
hyperelastic membrane', and the section 'A soap film subject to its own weight'.

Derivatives with respect to a_ab are taken with the four components a_11, a_12, a_21,
a_22 independent (the paper's convention before (B7)), then a_21 = a_12 is set.
"""

from __future__ import annotations

import sympy as sp

from derivations import generic
from derivations.claims import Evidence, eq, erratum, erratum_eq, identity
from derivations.conventions import THETA, fun, th1, th2
from derivations.registry import claim
from derivations.strain import (
    A4,
    A11,
    A12,
    A22,
    W_METRIC,
    Am,
    O,
    a11,
    a12,
    a21,
    a22,
    a_inv,
    cA,
    cB,
    cX,
    cY,
    d4,
    det_A,
    det_a,
    eps_up_pair,
    gam,
    phi,
    phiA,
    phiB,
    product_P,
    stress_C8,
    sym,
)

SEC = "Appendix C"
R2 = range(2)


#: the arguments of stress_mean_product: sigma^11, sigma^12, sigma^22 (N/m) and a_11, a_12, a_22
MP_ARGS = sp.symbols("s11 s12 s22 a11 a12 a22", real=True)


def mean_product_form(s11, s12, s22, a11_, a12_, a22_):
    """M = sigma^ab a_ab / 2 and P = det(sigma^ab) det(a_ab): exported as stress_mean_product."""
    am = sp.Matrix([[a11_, a12_], [a12_, a22_]])
    sm = sp.Matrix([[s11, s12], [s12, s22]])
    return [sum(am[i, j] * sm[i, j] for i in R2 for j in R2) / 2, sm.det() * am.det()]


@claim(
    "C9-product-determinant",
    "(C9), (A6)",
    SEC,
    r"P = \tfrac12\epsilon_{\alpha\beta}\epsilon_{\lambda\mu}\sigma^{\alpha\lambda}"
    r"\sigma^{\beta\mu} = \det(\sigma^{\alpha\beta})\det(a_{\alpha\beta}) = "
    r"\det\sigma^\alpha_{\ \beta} = \sigma_I\sigma_{II},\ M = "
    r"\tfrac12\sigma^{\alpha\beta}a_{\alpha\beta} = \tfrac12\sigma^\alpha_{\ \alpha} = "
    r"\tfrac{\sigma_I+\sigma_{II}}{2}",
    assumptions="a symmetric sigma^ab and a positive-definite a_ab (sqrt a taken positive); the "
    "principal stresses are the eigenvalues of the mixed tensor sigma^a_b = sigma^ag a_gb, so "
    "their product is its determinant and their mean half its trace (the characteristic "
    "polynomial)",
)
def _():
    s11, s12, s22, a11_, a12_, a22_ = MP_ARGS
    sm = sp.Matrix([[s11, s12], [s12, s22]])
    am = sp.Matrix([[a11_, a12_], [a12_, a22_]])
    M, P = mean_product_form(*MP_ARGS)
    mixed = sm * am
    lam = sp.Symbol("lambda")
    charpoly = (mixed - lam * sp.eye(2)).det() - (
        lam**2 - 2 * M * lam + P
    )  # eigenvalues: mean M, product P
    return identity(
        product_P(sm, am) - P,
        mixed.det() - P,
        mixed.trace() / 2 - M,
        charpoly,
        proves={"stress_mean_product": [M, P]},
    )


@claim(
    "C1-strain",
    "(C1)",
    SEC,
    r"\gamma_{\alpha\beta} = \tfrac12(a_{\alpha\beta}-A_{\alpha\beta}):\ \frac{ds^2-dS^2}{2\,dS^2} "
    r"= \frac{\gamma_{\alpha\beta}d\theta^\alpha d\theta^\beta}{A_{\lambda\mu}d\theta^\lambda "
    r"d\theta^\mu}",
)
def _():
    d1, d2 = sp.symbols("d1 d2", real=True)
    dt = sp.Matrix([d1, d2])
    ds2 = sym((dt.T * A4 * dt)[0, 0])
    dS2 = (dt.T * Am * dt)[0, 0]
    return identity((ds2 - dS2) / (2 * dS2) - sym((dt.T * gam * dt)[0, 0]) / dS2)


@claim(
    "C1-small-shear",
    "(C1)",
    SEC,
    r"A_{\alpha\beta} = \delta_{\alpha\beta}:\ \gamma_{12} = \tfrac12\sqrt{a_{11}a_{22}}\cos(\tfrac"
    r"\pi2-\gamma_{xy}) = \tfrac{\gamma_{xy}}{2}+O(\gamma_{xy}^3)\ (\text{mathematical shear "
    r"strain is half the engineering shear strain})",
    assumptions="unit stretches a_11 = a_22 = 1 (small strain), series in gamma_xy",
)
def _():
    g = sp.Symbol("gamma_xy")
    g12 = sp.cos(sp.pi / 2 - g) / 2
    return identity(eq(sp.series(g12, g, 0, 3).removeO(), g / 2))


@claim(
    "C2-O-is-inverse",
    "(C2)",
    SEC,
    r"\mathcal{O}^{\alpha\beta} = \frac{a}{A}\epsilon^{\alpha\lambda}\epsilon^{\beta\mu}"
    r"A_{\lambda\mu} \text{ is the inverse of } A_{\alpha\beta} "
    r"\text{ (independent of the current metric)}",
)
def _():
    return identity(O * Am - sp.eye(2), *[sp.diff(O, x) for x in (a11, a12, a21, a22)])


@claim(
    "C2-O-not-raised-A",
    "(C2)",
    SEC,
    r"\mathcal{O}^{\alpha\beta} \ne a^{\alpha\lambda}a^{\beta\mu}A_{\lambda\mu}",
    method="exact-sample",
    why_method="an inequality between tensors is shown by one exact counterexample",
    assumptions="witness a = [[2, 1/2], [1/2, 3]], A = identity",
)
def _():
    diff = sym(O - a_inv * Am * a_inv.T).subs(W_METRIC)
    if diff != sp.zeros(2, 2):
        # the twin: the equality it refutes does hold for the raised metric itself (a a a = a^-1),
        # which the same exact evaluation must see as equal
        same = sym(a_inv - a_inv * A4 * a_inv.T).subs(W_METRIC)
        return Evidence(
            "holds",
            "exact-sample",
            f"O - a a A = {diff.tolist()} at the witness",
            twin=(
                "with A replaced by a (where raising is right): found equal at the witness",
                same == sp.zeros(2, 2),
            ),
        )
    return Evidence("fails", "exact-sample", "equal at the witness")


@claim(
    "C3-Y",
    "(C3)",
    SEC,
    r"\mathcal{Y} = \gamma_I\gamma_{II} = \frac{\gamma_{11}\gamma_{22}-\gamma_{12}^2}{a} = "
    r"\frac{a+A-A_{11}a_{22}-a_{11}A_{22}+2a_{12}A_{12}}{4a} = "
    r"\tfrac14\big(1+\tfrac{A}{a}-a^{\alpha\beta}A_{\alpha\beta}\big)",
    expected="erratum",
    printed=r"\mathcal{Y} = \frac{(a+A-A_{11}a_{22}-a_{11}A_{22})+2a_{12}A_{12}}{a} = "
    r"\frac{a+A}{a}-(A_{11}a^{11}+a^{22}A_{22}-2a^{12}A_{12}) = "
    r"1+\frac{A}{a}-a^{\alpha\beta}A_{\alpha\beta}",
    corrected=r"\mathcal{Y} = \frac{a+A-A_{11}a_{22}-a_{11}A_{22}+2a_{12}A_{12}}{4a} = "
    r"\tfrac14\big(1+\tfrac{A}{a}-a^{\alpha\beta}A_{\alpha\beta}\big)\ (\text{a factor } \tfrac14 "
    r"\text{ from } \gamma = (a-A)/2 \text{ is missing, and the middle form needs } "
    r"+2a^{12}A_{12})",
    assumptions="gamma_I, gamma_II eigenvalues of gamma^a_b = "
    "a^ag gamma_gb; witness a = [[2,1/2],[1/2,3]], A = I",
    kind="substantive",
)
def _():
    aA = sum(a_inv[i, j] * Am[i, j] for i in R2 for j in R2)
    first = det_a + det_A - A11 * a22 - a11 * A22 + 2 * a12 * A12
    printed = [
        cY - first / det_a,
        cY - (1 + det_A / det_a - aA),
        cY
        - (
            (det_a + det_A) / det_a
            - (A11 * a_inv[0, 0] + a_inv[1, 1] * A22 - 2 * a_inv[0, 1] * A12)
        ),
    ]
    corrected = [
        cY - first / (4 * det_a),
        cY - (1 + det_A / det_a - aA) / 4,
        cY
        - (
            (
                (det_a + det_A) / det_a
                - (A11 * a_inv[0, 0] + a_inv[1, 1] * A22 + 2 * a_inv[0, 1] * A12)
            )
            / 4
        ),
        cY - sym(gam.det()) / det_a,
    ]
    return erratum([sym(x) for x in printed], [sym(x) for x in corrected], W_METRIC)


@claim(
    "C4-X",
    "(C4)",
    SEC,
    r"\mathcal{X} = \frac{\gamma_I+\gamma_{II}}{2} = \frac{a^{\alpha\beta}\gamma_{\alpha\beta}}{2} "
    r"= \frac{a^{\alpha\beta}}{4}(a_{\alpha\beta}-A_{\alpha\beta}) = "
    r"\tfrac14(2-a^{\alpha\beta}A_{\alpha\beta})",
)
def _():
    aA = sum(a_inv[i, j] * Am[i, j] for i in R2 for j in R2)
    ag = sum(a_inv[i, j] * gam[i, j] for i in R2 for j in R2)
    return identity(sym(cX - ag / 2), sym(cX - (2 - aA) / 4))


@claim(
    "C5-area-ratio",
    "(C5)",
    SEC,
    r"\mathcal{A} = \sqrt{a/A} = \Big(\tfrac12\epsilon^{\alpha\lambda}"
    r"\epsilon^{\beta\mu}(a_{\alpha\beta}-2\gamma_{\alpha\beta})(a_{\lambda\mu}-2"
    r"\gamma_{\lambda\mu})\Big)^{-1/2} = (1-2a^{\alpha\beta}\gamma_{\alpha\beta}+2"
    r"\epsilon^{\alpha\lambda}\epsilon^{\beta\mu}\gamma_{\alpha\beta}\gamma_{\lambda\mu})^{-1/2} = "
    r"(1-4\mathcal{X}+4\mathcal{Y})^{-1/2}",
    assumptions="compared through 1/cal_A^2 = A/a (all forms positive)",
)
def _():
    m = A4 - 2 * gam
    e1 = (
        sum(
            eps_up_pair(al, l, be, mu) * m[al, be] * m[l, mu]
            for al in R2
            for l in R2
            for be in R2
            for mu in R2
        )
        / 2
    )
    ag = sum(a_inv[i, j] * gam[i, j] for i in R2 for j in R2)
    gg = sum(
        eps_up_pair(al, l, be, mu) * gam[al, be] * gam[l, mu]
        for al in R2
        for l in R2
        for be in R2
        for mu in R2
    )
    inv2 = det_A / det_a
    return identity(
        *[sym(x) for x in (e1 - inv2, 1 - 2 * ag + 2 * gg - inv2, 1 - 4 * cX + 4 * cY - inv2)]
    )


@claim(
    "C6-B",
    "(C6)",
    SEC,
    r"\mathcal{B} = \tfrac12\tfrac{a}{A}a^{\alpha\beta}A_{\alpha\beta} = \tfrac12\tfrac aA "
    r"a_{\alpha\beta}\epsilon^{\alpha\lambda}\epsilon^{\beta\mu}A_{\lambda\mu} = \tfrac12 "
    r"a_{\alpha\beta}\mathcal{O}^{\alpha\beta} = \tfrac12"
    r"\mathcal{A}^2a^{\alpha\beta}(a_{\alpha\beta}-2\gamma_{\alpha\beta}) = "
    r"\mathcal{A}^2(1-2\mathcal{X})",
)
def _():
    f2 = (
        sum(
            det_a / det_A * A4[al, be] * eps_up_pair(al, l, be, m) * Am[l, m]
            for al in R2
            for be in R2
            for l in R2
            for m in R2
        )
        / 2
    )
    f3 = sum(A4[al, be] * O[al, be] for al in R2 for be in R2) / 2
    f4 = cA**2 * sum(a_inv[i, j] * (A4[i, j] - 2 * gam[i, j]) for i in R2 for j in R2) / 2
    f5 = cA**2 * (1 - 2 * cX)
    return identity(*[sym(cB - f) for f in (f2, f3, f4, f5)])


@claim(
    "C7-derivatives",
    "(C7), (B7)",
    SEC,
    r"\frac{\partial\mathcal{A}}{\partial a_{\alpha\beta}} = \frac{1}{2\sqrt{aA}}\frac{\partial "
    r"a}{\partial a_{\alpha\beta}} = \tfrac12\mathcal{A}a^{\alpha\beta},\quad"
    r"\frac{\partial\mathcal{B}}{\partial a_{\alpha\beta}} = \frac{\mathcal{O}^{\alpha\beta}}{2}",
    assumptions="four independent components, then a_21 = a_12",
)
def _():
    res = []
    for al in R2:
        for be in R2:
            res.append(eq(d4(cA, al, be), sym(cA * a_inv[al, be] / 2)))
            res.append(
                eq(
                    d4(cA, al, be),
                    sym(sp.diff(det_a, A4[al, be]) / (2 * sp.sqrt(det_a) * sp.sqrt(det_A))),
                )
            )  # a, A > 0
            res.append(eq(d4(cB, al, be), sym(O[al, be] / 2)))
    return identity(*res)


@claim(
    "C8-isotropic-stress",
    "(C7), (C8)",
    SEC,
    r"\sigma^{\alpha\beta} = 2\frac{\partial\phi}{\partial a_{\alpha\beta}}+\phi a^{\alpha\beta} = "
    r"\frac{2}{\sqrt a}\frac{\partial(\sqrt a\phi)}{\partial a_{\alpha\beta}} = "
    r"\frac{\partial(\mathcal{A}\phi)}{\partial\mathcal{A}}a^{\alpha\beta}+"
    r"\frac{\partial\phi}{\partial\mathcal{B}}\mathcal{O}^{\alpha\beta}",
    assumptions="phi(cal_A, cal_B) any strain energy per unit area; phi, phi_A, phi_B its value "
    "and partials at the current invariants (chain rule); d(sqrt a)/d a_ab = sqrt(a) a^ab / 2 "
    "from (B7)",
)
def _():
    c7, c8 = stress_C8()
    sqa = sp.sqrt(det_a)
    # (2/sqrt a) d(sqrt(a) phi)/d a_ab = 2 dphi/da + phi * (2/sqrt a) d sqrt(a)/da
    c7b = sp.Matrix(
        2,
        2,
        lambda al, be: (
            2 * phiA * d4(cA, al, be)
            + 2 * phiB * d4(cB, al, be)
            + phi * 2 / sym(sqa) * d4(sqa, al, be)
        ),
    )
    return identity(c7 - c8, c7b - c8)


@claim(
    "C9-mean-stress",
    "(C9)",
    SEC,
    r"M = \tfrac12\sigma^{\alpha\beta}a_{\alpha\beta} = "
    r"\frac{\partial(\mathcal{A}\phi)}{\partial\mathcal{A}}+\mathcal{B}"
    r"\frac{\partial\phi}{\partial\mathcal{B}}",
)
def _():
    _, c8 = stress_C8()
    M = sum(c8[i, j] * sym(A4[i, j]) for i in R2 for j in R2) / 2
    return identity(M - (phi + sym(cA) * phiA + sym(cB) * phiB))


@claim(
    "C9-product-stress",
    "(C9), (C10)",
    SEC,
    r"P = \tfrac12\epsilon_{\alpha\beta}\epsilon_{\lambda\mu}\sigma^{\alpha\lambda}"
    r"\sigma^{\beta\mu} = \Big(\frac{\partial(\mathcal{A}\phi)}{\partial\mathcal{A}}\Big)^2+2"
    r"\mathcal{B}\frac{\partial(\mathcal{A}\phi)}{\partial\mathcal{A}}"
    r"\frac{\partial\phi}{\partial\mathcal{B}}+\Big(\frac{\partial\phi}{\partial\mathcal{B}}\Big)^2"
    r"\mathcal{A}^2,\ \tfrac12\epsilon_{\alpha\beta}\epsilon_{\lambda\mu}"
    r"\mathcal{O}^{\alpha\lambda}\mathcal{O}^{\beta\mu} = \tfrac aA",
)
def _():
    _, c8 = stress_C8()
    a_s = sym(A4)
    P = product_P(c8, a_s)
    dA = phi + sym(cA) * phiA
    r1 = P - (dA**2 + 2 * sym(cB) * dA * phiB + phiB**2 * sym(cA) ** 2)
    r2 = product_P(sym(O), a_s) - sym(det_a / det_A)
    return identity(r1, r2)


@claim(
    "C10-M2-P",
    "(C10)",
    SEC,
    r"M^2-P = \Big(\frac{\partial\phi}{\partial\mathcal{B}}\Big)^2(\mathcal{B}^2-\mathcal{A}^2)",
)
def _():
    _, c8 = stress_C8()
    a_s = sym(A4)
    M = sum(c8[i, j] * a_s[i, j] for i in R2 for j in R2) / 2
    return identity(M**2 - product_P(c8, a_s) - phiB**2 * (sym(cB) ** 2 - sym(cA) ** 2))


@claim(
    "C10-B2-A2",
    "(C10)",
    SEC,
    r"\mathcal{B}^2-\mathcal{A}^2 = \mathcal{A}^4(1-2\mathcal{X})^2-\mathcal{A}^4(1-4\mathcal{X}+4"
    r"\mathcal{Y}) = 4\mathcal{A}^4(\mathcal{X}^2-\mathcal{Y}) = "
    r"\mathcal{A}^4(\gamma_I-\gamma_{II})^2",
    assumptions="gamma_I, gamma_II the eigenvalues of "
    "gamma^a_b (so (gamma_I - gamma_II)^2 = (2X)^2 - 4Y)",
)
def _():
    A2 = sym(cA) ** 2
    X, Y = sym(cX), sym(cY)
    lhs = sym(cB) ** 2 - A2
    gdiff2 = (2 * X) ** 2 - 4 * Y
    return identity(
        lhs - (A2**2 * (1 - 2 * X) ** 2 - A2**2 * (1 - 4 * X + 4 * Y)),
        lhs - 4 * A2**2 * (X**2 - Y),
        lhs - A2**2 * gdiff2,
    )


@claim(
    "C10-mohr-ratio",
    "(C10)",
    SEC,
    r"\frac{(\text{radius of Mohr's circle of stress})^2}{(\text{radius of Mohr's circle of "
    r"strain})^2} = 4\mathcal{A}^4\Big(\frac{\partial\phi}{\partial\mathcal{B}}\Big)^2",
    assumptions="stress radius^2 = M^2 - P; strain radius = (gamma_I - gamma_II)/2",
)
def _():
    _, c8 = stress_C8()
    a_s = sym(A4)
    M = sum(c8[i, j] * a_s[i, j] for i in R2 for j in R2) / 2
    X, Y = sym(cX), sym(cY)
    strain_r2 = ((2 * X) ** 2 - 4 * Y) / 4
    return identity((M**2 - product_P(c8, a_s)) - 4 * sym(cA) ** 4 * phiB**2 * strain_r2)


# ---------------------------------------------------------------- soap film under its own weight
SEC_SOAP = "A soap film subject to its own weight"


@claim(
    "soap-isotropic-stress",
    "(C8), soap film",
    SEC_SOAP,
    r"\frac{\partial\phi}{\partial\mathcal{B}} = 0 \Rightarrow \sigma^{\alpha\beta} = "
    r"Ta^{\alpha\beta},\ T = \phi+\mathcal{A}\frac{\partial\phi}{\partial\mathcal{A}},\ "
    r"\boldsymbol\sigma = T(\mathbf{I}-\mathbf{nn})",
    assumptions="the dyadic identity a^ab a_a a_b = I - nn for any two independent base vectors",
)
def _():
    _, c8 = stress_C8()
    r1 = (c8 - (phi + sym(cA) * phiA) * sym(a_inv)).subs(phiB, 0)
    a1, a2 = sp.Matrix(sp.symbols("u1:4", real=True)), sp.Matrix(sp.symbols("v1:4", real=True))
    am = sp.Matrix([[a1.dot(a1), a1.dot(a2)], [a2.dot(a1), a2.dot(a2)]])
    ai = am.adjugate() / am.det()
    N = a1.cross(a2)
    base = [a1, a2]
    dy = sum((ai[i, j] * base[i] * base[j].T for i in R2 for j in R2), sp.zeros(3, 3))
    return identity(r1, dy - (sp.eye(3) - N * N.T / N.dot(N)))


@claim(
    "soap-divergence",
    "soap film",
    SEC_SOAP,
    r"\nabla\cdot(T(\mathbf{I}-\mathbf{nn})) = T_{,\alpha}\mathbf{a}^\alpha - "
    r"T\mathbf{a}^\alpha\cdot\mathbf{n}_{,\alpha}\mathbf{n} = "
    r"T_{,\alpha}\mathbf{a}^\alpha+2TH\mathbf{n}",
    assumptions="generic surface r(theta), generic T(theta); div Q = a^a . Q_{,a}",
)
def _():
    S = generic.position()
    Tf = fun("T")
    n, up = S.normal, S.contravariant_base
    Q = Tf * (sp.eye(3) - n * n.T)
    div = sum(((up[g].T * Q.diff(THETA[g])).T for g in R2), sp.zeros(3, 1))
    grad = sum((sp.diff(Tf, THETA[g]) * up[g] for g in R2), sp.zeros(3, 1))
    mid = grad - Tf * sum((up[g].dot(n.diff(THETA[g])) for g in R2), 0) * n
    return identity(div - mid, div - (grad + 2 * Tf * S.H * n), pointwise=True)


@claim(
    "soap-own-weight-equilibrium",
    "soap film",
    SEC_SOAP,
    r"0 = T_{,\alpha}\mathbf{a}^\alpha+2TH\mathbf{n}-w\mathbf{k}:\ 2TH = "
    r"w\,\mathbf{n}\cdot\mathbf{k},\ T_{,\beta} = w\,z_{,\beta}",
    assumptions="generic surface r = (x, y, z)(theta), generic T(theta), w(theta); k the vertical "
    "unit vector: the normal and a_beta components of the load balance are the two printed "
    "equations",
)
def _():
    S = generic.position()
    Tf, wf = fun("T"), fun("w")
    n, up = S.normal, S.contravariant_base
    kz = sp.Matrix([0, 0, 1])
    F = (
        sum((sp.diff(Tf, THETA[g]) * up[g] for g in R2), sp.zeros(3, 1))
        + 2 * Tf * S.H * n
        - wf * kz
    )
    r = [F.dot(n) - (2 * Tf * S.H - wf * n.dot(kz))]
    r += [
        F.dot(S.base[be]) - (sp.diff(Tf, THETA[be]) - wf * sp.diff(S.r[2], THETA[be])) for be in R2
    ]
    # the full reduction: k is a fixed direction, so the pointwise one (which puts n along k) would
    # prove nothing -- and refuses (prove.NotCovariant) a residual that depends on k otherwise than
    # covariantly
    return identity(*r)


#: the arguments of soap_T: height z, T0, weight w (N/m^2), datum z0
SOAP_ARGS = sp.symbols("z T0 w z0", real=True)


def soap_T_form(z, T0, w, z0):
    """T(z) = T0 + w (z - z0) of a film of uniform weight w: exported as soap_T."""
    return T0 + w * (z - z0)


@claim(
    "soap-T-of-z",
    "soap film",
    SEC_SOAP,
    r"T(z) = T_0+\int_{z_0}^{z}w(z)\,dz \ \Rightarrow\ T_{,\beta} = w\,z_{,\beta}",
    assumptions="w a function of height alone, z(theta) generic",
)
def _():
    zeta, T0, z0 = sp.symbols("zeta T0 z0", real=True)
    wz = sp.Function("w")
    zf = fun("z")
    Tz = T0 + sp.Integral(wz(zeta), (zeta, z0, zf))
    # and for uniform w the integral is the exported law T0 + w (z - z0)
    wc = sp.Symbol("w", real=True)
    uniform = T0 + sp.integrate(wc, (zeta, z0, zf)) - soap_T_form(zf, T0, wc, z0)
    return identity(
        *[sp.diff(Tz, THETA[be]).doit() - wz(zf) * sp.diff(zf, THETA[be]) for be in R2],
        uniform,
        proves={"soap_T": [soap_T_form(*SOAP_ARGS)]},
    )


# ---------------------------------------------------------------- further statements of this part
@claim(
    "C5-with-printed-Y",
    "(C5), (C3)",
    SEC,
    r"\mathcal{A} = (1-4\mathcal{X}+4\mathcal{Y})^{-1/2} \text{ holds with } \mathcal{Y} = "
    r"\gamma_I\gamma_{II} = \tfrac14(1+\tfrac Aa-a^{\alpha\beta}A_{\alpha\beta}) "
    r"\text{ and fails with the printed } 1+\tfrac Aa-a^{\alpha\beta}A_{\alpha\beta}",
    expected="erratum",
    printed=r"\mathcal{A}^{-2} = 1-4\mathcal{X}+4\mathcal{Y},\ \mathcal{Y} = 1+\tfrac "
    r"Aa-a^{\alpha\beta}A_{\alpha\beta}",
    corrected=r"\mathcal{A}^{-2} = 1-4\mathcal{X}+4\mathcal{Y},\ \mathcal{Y} = "
    r"\tfrac14\big(1+\tfrac Aa-a^{\alpha\beta}A_{\alpha\beta}\big)\ (\text{the } \tfrac14 "
    r"\text{ of (C3)})",
    assumptions="(C5)'s last form with X of (C4); the printed Y of (C3) (its last form) and the "
    "corrected one; witness a = [[2,1/2],[1/2,3]], A = I; a > 0, A > 0 (cal_A^-2 = A/a needs no "
    "root)",
    kind="substantive",
    slip="C3-Y",
)
def _():
    aA = sum(a_inv[i, j] * Am[i, j] for i in R2 for j in R2)
    y_printed = 1 + det_A / det_a - aA
    inv2 = det_A / det_a  # cal_A^-2
    # the slip: 4 (Y_printed - Y) = 3 Y_printed, the missing 1/4 of (C3)
    return erratum_eq(
        sym(inv2),
        sym(1 - 4 * cX + 4 * y_printed),
        sym(1 - 4 * cX + y_printed),
        W_METRIC,
        slip=sym(3 * y_printed),
        show=False,
    )


@claim(
    "C2-rate-symbol",
    "after (C2)",
    SEC,
    r"\Upsilon_{\alpha\beta} = \frac{\partial\gamma_{\alpha\beta}}{\partial t} = "
    r"\tfrac12\frac{\partial a_{\alpha\beta}}{\partial t}\ (A_{\alpha\beta} "
    r"\text{ independent of time})",
    expected="erratum",
    printed=r"\gamma_{\alpha\beta} = \frac{\partial\gamma_{\alpha\beta}}{\partial t}",
    corrected=r"\Upsilon_{\alpha\beta} = \frac{\partial\gamma_{\alpha\beta}}{\partial "
    r"t}\ (\Upsilon \text{ of (B1), the rate of membrane strain; the strain itself is not its "
    r"rate})",
    assumptions="a_ab(t) generic functions of time, A_ab constant; Upsilon_ab = a_a . v_,b "
    "symmetrised = (1/2) d a_ab/dt (claim B-strain-rate); witness a_11 = e^(2t), t = 0, A_11 = 1/2",
    kind="notation",
)
def _():
    t = sp.Symbol("t", real=True)
    a_t = sp.Matrix(2, 2, lambda i, j: sp.Function(f"a{min(i, j) + 1}{max(i, j) + 1}")(t))
    g = (a_t - Am) / 2
    ups = sp.diff(a_t, t) / 2
    f11 = sp.Function("a11")
    witness = {
        f11: sp.Lambda(t, sp.exp(2 * t)),
        sp.Function("a12"): sp.Lambda(t, 0),
        sp.Function("a22"): sp.Lambda(t, 1),
        A11: sp.Rational(1, 2),
        A12: 0,
        A22: 1,
        t: 0,
    }
    return erratum((g - sp.diff(g, t))[0, 0], eq(sp.diff(g, t), ups), witness)


@claim(
    "C5-C6-invariants",
    "(C5), (C6)",
    SEC,
    r"\mathcal{A} = \sqrt{a/A} \text{ and } \mathcal{B} = \tfrac12\tfrac aA "
    r"a^{\alpha\beta}A_{\alpha\beta} \text{ are invariants: unchanged by a change of coordinates } "
    r"a' = J^TaJ,\ A' = J^TAJ \text{ (\"} \sqrt{a/A} \text{ is a scalar, even though neither } a "
    r"\text{ nor } A \text{ is\")}",
    assumptions="any invertible Jacobian J = d theta / d theta' (2 x 2 symbols); a, A positive "
    "definite; cal_A is compared squared (a/A), whose square root is positive on both sides",
)
def _():
    J = sp.Matrix(2, 2, sp.symbols("J11 J12 J21 J22", real=True))
    a = A4.subs(a21, a12)
    a2, A2 = J.T * a * J, J.T * Am * J

    def inv_B(am, Amat):
        return am.det() / Amat.det() * (am.inv() * Amat).trace() / 2

    return identity(
        eq(sp.cancel(a2.det() / A2.det()), a.det() / Am.det()), eq(inv_B(a2, A2), inv_B(a, Am))
    )


@claim(
    "soap-T-w-functions-of-z-necessary",
    "soap film",
    SEC_SOAP,
    r"T_{,\beta} = w\,z_{,\beta}\ (\beta = 1, 2) \Rightarrow \nabla T\times\nabla z = 0 "
    r"\text{ and } \nabla w\times\nabla z = 0:\ T \text{ and } w \text{ must be functions of } z "
    r"\text{ (the necessary direction)}",
    assumptions="T, w, z generic functions of theta; the tangential equations are written as "
    "residuals E_b = T_,b - w z_,b; the cross products are the theta^1 theta^2 Jacobians, which "
    "are combinations of E_b and of the integrability condition E_1,2 - E_2,1; where grad z != 0 a "
    "vanishing Jacobian with z makes T and w functions of z locally",
)
def _():
    Tf, wf, zf = fun("T"), fun("w"), fun("z")
    d = sp.diff
    E = [d(Tf, th) - wf * d(zf, th) for th in THETA]
    jac = lambda f: d(f, th1) * d(zf, th2) - d(f, th2) * d(zf, th1)  # noqa: E731
    integrability = d(E[0], th2) - d(E[1], th1)
    return identity(eq(jac(Tf), E[0] * d(zf, th2) - E[1] * d(zf, th1)), eq(jac(wf), integrability))
