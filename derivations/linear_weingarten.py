"""Section 'Linear Weingarten surface': (2), a_11 and a_22, (3), the product P, the
diagonal curvature and twist, the K < 0 and K > 0 cases and Mohr's circle.

Throughout, kappa_II is eliminated with (2): kappa_II = -(T kappa_I + p)/(2 S kappa_I + T).
"""

from __future__ import annotations

import sympy as sp

from derivations import generic
from derivations.claims import eq, erratum, erratum_eq, identity
from derivations.conventions import L, S, T, fun, kI, kII, p, sym_matrix, th1, th2
from derivations.registry import claim
from derivations.surface import Surface

SEC = "Linear Weingarten surface"

#: (2) solved for kappa_II
KII = -(T * kI + p) / (2 * S * kI + T)
H_of = (kI + KII) / 2
#: the product (2S kI + T)(2S kII + T) of (3), before (2) is used
P_PRODUCT = (2 * S * kI + T) * (2 * S * kII + T)
K_of = kI * KII


def on_lw(expr):
    """Substitute the linear Weingarten relation (2) for kappa_II."""
    return sp.sympify(expr).subs(kII, KII)


def a11_lw(sign=1):
    return sign * L / ((2 * S * kI + T) * (kI - kII))


def a22_lw(sign=1):
    return sign * L / ((2 * S * kII + T) * (kI - kII))


#: the constant product of (3) on the surface (corrected): exported as linear_weingarten_P
P_CONSTANT = T**2 - 2 * S * p


def diagonal_constant():
    """The constant a_11 - s1 s2 a_22 = -2 s1 S L/(T^2 - 2Sp) of (3) for s1 = +1 (corrected: factor
    2)."""
    return -2 * S * L / P_CONSTANT


def a11_stable():
    """a_11 = L/Q, Q = 2S kI^2 + 2T kI + p: the arrangement the generated code evaluates."""
    return L / (2 * S * kI**2 + 2 * T * kI + p)


def a22_stable():
    """a_22 = L (2S kI + T)^2 / ((T^2 - 2Sp) Q), using 2S kII + T = (T^2 - 2Sp)/(2S kI + T): no
    cancellation of T against 2S kII."""
    return L * (2 * S * kI + T) ** 2 / ((T**2 - 2 * S * p) * (2 * S * kI**2 + 2 * T * kI + p))


#: a witness on a linear Weingarten surface: both factors positive (P = 7 > 0)
W_SAME = {T: 3, S: 1, p: 1, kI: 1, L: 1}
#: a witness where the factors have opposite signs (P = -3 < 0)
W_OPP = {T: 1, S: 1, p: 2, kI: 1, L: 1}


@claim(
    "LW-2-principal",
    "(2), (D4)",
    SEC,
    r"2TH+2SK+p = T(\kappa_I+\kappa_{II})+2S\kappa_I\kappa_{II}+p",
    assumptions="H = (kI + kII)/2, K = kI kII",
)
def _():
    return identity(
        eq(2 * T * (kI + kII) / 2 + 2 * S * kI * kII + p, T * (kI + kII) + 2 * S * kI * kII + p)
    )


@claim(
    "LW-2-kappa-II",
    "(2)",
    SEC,
    r"\kappa_{II} = -\frac{T\kappa_I+p}{2S\kappa_I+T},\quad -\kappa_I+\kappa_{II} = "
    r"-\frac{2S\kappa_I^2+2T\kappa_I+p}{2S\kappa_I+T}",
    assumptions="2 S kI + T != 0",
)
def _():
    r1 = on_lw(T * (kI + kII) + 2 * S * kI * kII + p)
    r2 = on_lw(-kI + kII) + (2 * S * kI**2 + 2 * T * kI + p) / (2 * S * kI + T)
    return identity(r1, r2, proves={"linear_weingarten_kappa_II": [KII]})


@claim(
    "LW-log-a11",
    "(1), (2)",
    SEC,
    r"\log\sqrt{a_{11}} = -\int\frac{(2S\kappa_I+T)\,d\kappa_I}{2S\kappa_I^2+2T\kappa_I+p} = "
    r"-\tfrac12\log(2S\kappa_I^2+2T\kappa_I+p)+\text{const}",
    assumptions="the integrand of (1), 1/(-kI + kII), on a linear Weingarten surface",
)
def _():
    Q = 2 * S * kI**2 + 2 * T * kI + p
    r1 = on_lw(1 / (-kI + kII)) + (2 * S * kI + T) / Q
    r2 = sp.diff(-sp.log(Q) / 2, kI) + (2 * S * kI + T) / Q
    return identity(r1, r2)


@claim(
    "LW-a11-a22",
    "(1), (2)",
    SEC,
    r"a_{11} = \pm\frac{L}{2S\kappa_I^2+2T\kappa_I+p} = \pm"
    r"\frac{L}{(2S\kappa_I+T)(\kappa_I-\kappa_{II})},\ a_{22} = "
    r"\pm\frac{L}{(2S\kappa_{II}+T)(\kappa_I-\kappa_{II})}",
    assumptions="kappa_I(theta) arbitrary, kappa_II from "
    "(2): a_11 and a_22 satisfy Eisenhart's (45)",
)
def _():
    Q = 2 * S * kI**2 + 2 * T * kI + p
    r0 = on_lw(a11_lw() - L / Q)
    kap = fun("kappa1")
    sub = {kI: kap}
    a11 = on_lw(a11_lw()).subs(sub)
    a22 = on_lw(a22_lw()).subs(sub)
    k2 = KII.subs(sub)
    r1 = sp.diff(sp.log(a11), th2) / 2 - sp.diff(kap, th2) / (-kap + k2)
    r2 = sp.diff(sp.log(a22), th1) / 2 - sp.diff(k2, th1) / (kap - k2)
    return identity(r0, r1, r2)


@claim(
    "LW-3-denominator",
    "(3)",
    SEC,
    r"(2S\kappa_{II}+T)(2S\kappa_I+T) = 2S(2SK+2TH)+T^2 = T^2-2Sp",
    assumptions="first equality for all kappas; the second on a linear Weingarten surface (2)",
)
def _():
    P = P_PRODUCT
    H, K = (kI + kII) / 2, kI * kII
    return identity(P - (2 * S * (2 * S * K + 2 * T * H) + T**2), on_lw(P) - (T**2 - 2 * S * p))


@claim(
    "LW-3-difference",
    "(3)",
    SEC,
    r"a_{11}-a_{22} = \mp\frac{2SL}{(2S\kappa_{II}+T)(2S\kappa_I+T)} "
    r"= \mp\frac{2SL}{T^2-2Sp} = \text{constant}",
    expected="erratum",
    printed=r"a_{11}-a_{22} = \pm\frac{2SL}{(2S\kappa_{II}+T)(2S\kappa_I+T)} = "
    r"\pm\frac{SL}{2S(2SK+2TH)+T^2} = \pm <<0>>",
    corrected=r"a_{11}-a_{22} = \mp <<0>>\quad(\text{the factor 2 is lost between the first and "
    r"second lines; the conclusion 'constant' stands})",
    assumptions="(2S kI + T) and (2S kII + T) of the same sign, a_11, a_22 with the same sign "
    "choice; the printed magnitude is tested squared so that neither sign rescues it; witness "
    "T=3, S=1, p=1, kI=1, L=1",
    kind="substantive",
    slip="3-lost-factor-2",
)
def _():
    diff = on_lw(a11_lw() - a22_lw())
    as_printed, as_corrected = S * L / (T**2 - 2 * S * p), 2 * S * L / (T**2 - 2 * S * p)
    return erratum(
        diff**2 - as_printed**2,
        diff + as_corrected,
        W_SAME,
        shows={"printed": [as_printed], "corrected": [as_corrected]},
    )


@claim(
    "LW-P-expanded",
    "(3), product P",
    SEC,
    r"\mathcal{P} = (2S\kappa_I+T)(2S\kappa_{II}+T) = 4S^2K+4TSH+T^2",
    expected="erratum",
    printed=r"\mathcal{P} = (2S\kappa_I+T)(2S\kappa_{II}+T) = <<0>>",
    corrected=r"\mathcal{P} = <<0>>\quad(2ST(\kappa_I+\kappa_{II}) = 4TSH)",
    assumptions="any kappas; witness kI=1, kII=2, T=S=1",
    kind="substantive",
    slip="P-8TSH",
)
def _():
    H, K = sp.symbols("H K")
    on = lambda e: sp.sympify(e).subs({H: (kI + kII) / 2, K: kI * kII})  # noqa: E731
    return erratum_eq(
        P_PRODUCT,
        4 * S**2 * K + 8 * T * S * H + T**2,
        4 * S**2 * K + 4 * T * S * H + T**2,
        {kI: 1, kII: 2, T: 1, S: 1},
        slip=4 * T * S * H,
        on=on,
    )


@claim(
    "LW-P-constant",
    "(3), product P",
    SEC,
    r"\mathcal{P} = T^2-2Sp \text{ on a linear Weingarten surface: } "
    r"\mathcal{P} \text{ is constant}",
    expected="erratum",
    printed=r"\mathcal{P} = <<0>>",
    corrected=r"\mathcal{P} = <<0>>",
    assumptions="linear Weingarten surface (2); witness T=3, S=1, p=1, kI=1",
    kind="substantive",
    slip="P-8TSH",
)
def _():
    H = sp.Symbol("H")
    on = lambda e: on_lw(sp.sympify(e).subs(H, (kI + kII) / 2))  # noqa: E731
    return erratum_eq(
        on_lw(P_PRODUCT),
        4 * T * S * H + T**2 - 2 * S * p,
        P_CONSTANT,
        W_SAME,
        slip=4 * T * S * H,
        on=on,
        proves={"linear_weingarten_P": [P_CONSTANT]},
    )


@claim(
    "LW-P-third-form",
    "(3), product P",
    SEC,
    r"\mathcal{P} = T^2-2Sp",
    expected="erratum",
    printed=r"\mathcal{P} = <<0>>",
    corrected=r"\mathcal{P} = <<0>>\quad(\text{eliminating } H \text{ instead of } K "
    r"\text{ gives the same constant})",
    assumptions="linear Weingarten surface (2); witness T=3, S=1, p=1, kI=1",
    kind="substantive",
    slip="P-8TSH",
)
def _():
    H, K = sp.symbols("H K")
    on = lambda e: on_lw(sp.sympify(e).subs({H: (kI + kII) / 2, K: kI * kII}))  # noqa: E731
    # the same slip as the two lines above (4TSH too many), seen after eliminating H
    return erratum_eq(
        on_lw(P_PRODUCT),
        -4 * S**2 * K + T**2 - 4 * S * p,
        T**2 - 2 * S * p,
        W_SAME,
        slip=4 * T * S * H,
        on=on,
    )


@claim(
    "LW-P-sign-rule",
    "(3)",
    SEC,
    r"\mathcal{P}>0 \Rightarrow a_{11}-a_{22} = \text{const};\ \mathcal{P}<0 \Rightarrow "
    r"a_{11}+a_{22} = \text{const}\ (\text{diagonals of the principal net form a Tchebychev net})",
    assumptions="a_11 = s1 L/((2S kI+T)(kI-kII)) > 0, a_22 = s2 L/((2S kII+T)(kI-kII)) > 0 with "
    "s1, s2 the signs of the two factors, so s1 s2 = sign(P); then a_11 - s1 s2 a_22 = -2 s1 S "
    "L/(T^2 - 2Sp) for all four sign pairs",
    cases=4,
)
def _():
    res = []
    for s1 in (1, -1):
        for s2 in (1, -1):
            res.append(on_lw(a11_lw(s1) - s1 * s2 * a22_lw(s2)) - s1 * diagonal_constant())
    return identity(*res, proves={"linear_weingarten_diagonal_constant": [diagonal_constant()]})


@claim(
    "LW-3-sum",
    "(3), opposite signs",
    SEC,
    r"a_{11}+a_{22} = \pm\frac{2SL}{T^2-2Sp} = \text{constant}",
    expected="erratum",
    printed=r"a_{11}+a_{22} = \pm <<0>>",
    corrected=r"a_{11}+a_{22} = \mp <<0>>",
    assumptions="(2S kI + T) and (2S kII + T) of opposite "
    "signs; witness T=1, S=1, p=2, kI=1 (kII=-1), L=1",
    kind="substantive",
    slip="3-lost-factor-2",
)
def _():
    total = on_lw(a11_lw(1) + a22_lw(-1))
    as_printed, as_corrected = S * L / (T**2 - 2 * S * p), 2 * S * L / (T**2 - 2 * S * p)
    return erratum(
        total**2 - as_printed**2,
        total + as_corrected,
        W_OPP,
        shows={"printed": [as_printed], "corrected": [as_corrected]},
    )


@claim(
    "LW-S0-curvilinear-squares",
    "(3), S = 0",
    SEC,
    r"S=0 \Rightarrow \mathcal{P}=T^2>0,\ a_{11}=a_{22}\ (\text{constant mean curvature, "
    r"curvilinear squares})",
    assumptions="S = 0, T != 0",
)
def _():
    P = P_PRODUCT
    return identity(eq(P.subs(S, 0), T**2), eq(a11_lw().subs(S, 0), a22_lw().subs(S, 0)))


@claim(
    "LW-T0-constant-K",
    "(3), T = 0",
    SEC,
    r"T=0:\ a_{11} = \pm\frac{L}{2S\kappa_I(\kappa_I-\kappa_{II})},\ a_{22} = "
    r"\pm\frac{L}{2S\kappa_{II}(\kappa_I-\kappa_{II})},\ b_{11} = a_{11}\kappa_I = "
    r"\pm\frac{L}{2S(\kappa_I-\kappa_{II})} = \pm b_{22}",
    assumptions="T = 0 (constant Gaussian curvature K = "
    "-p/(2S)); b_ab = kappa a_ab in principal coordinates",
)
def _():
    a11, a22 = a11_lw().subs(T, 0), a22_lw().subs(T, 0)
    b11, b22 = a11 * kI, a22 * kII
    return identity(
        eq(a11, L / (2 * S * kI * (kI - kII))),
        eq(a22, L / (2 * S * kII * (kI - kII))),
        eq(b11, L / (2 * S * (kI - kII))),
        eq(b11, b22),
        eq(on_lw(kI * kII).subs(T, 0), -p / (2 * S)),
    )


def _diag_principal():
    a11, a22 = fun("a11"), fun("a22")
    b11, b22 = fun("b11"), fun("b22")
    return a11, a22, b11, b22


@claim(
    "LW-diagonal-curvature",
    "(3), diagonal curvature",
    SEC,
    r"\kappa = \frac{b_{\alpha\beta}d\theta^\alpha d\theta^\beta}{a_{\alpha\beta}d\theta^\alpha "
    r"d\theta^\beta} = \frac{b_{11}+b_{22}}{a_{11}+a_{22}}",
    assumptions="principal coordinates (a_12 = b_12 = 0), "
    "diagonal direction dtheta = (1, 1) (and (1, -1))",
    cases=2,
)
def _():
    a11, a22, b11, b22 = _diag_principal()
    res = []
    for d in ((1, 1), (1, -1)):
        num = b11 * d[0] ** 2 + b22 * d[1] ** 2
        den = a11 * d[0] ** 2 + a22 * d[1] ** 2
        res.append(eq(num / den, (b11 + b22) / (a11 + a22)))
    return identity(*res)


@claim(
    "LW-diagonal-twist",
    "(3), diagonal twist",
    SEC,
    r"\tau = \frac{b_{\alpha\lambda}a^{\lambda\mu}\epsilon_{\mu\beta}d\theta^\alpha "
    r"d\theta^\beta}{a_{\alpha\beta}d\theta^\alpha d\theta^\beta} = "
    r"\frac{(b_{11}a^{11}-b_{22}a^{22})\sqrt{a_{11}a_{22}}}{a_{11}+a_{22}} = "
    r"\frac{(\kappa_I-\kappa_{II})\sqrt{a_{11}a_{22}}}{a_{11}+a_{22}}",
    assumptions="principal coordinates, diagonal dtheta = (1, 1)",
)
def _():

    a11, a22, b11, b22 = _diag_principal()
    Sf = Surface.from_forms(sp.Matrix([[a11, 0], [0, a22]]), sp.Matrix([[b11, 0], [0, b22]]))
    M = Sf.b * Sf.a_inv * Sf.eps_lower
    d = sp.Matrix([1, 1])
    tau = (d.T * M * d)[0, 0] / (d.T * Sf.a * d)[0, 0]
    r1 = tau - (b11 / a11 - b22 / a22) * sp.sqrt(a11 * a22) / (a11 + a22)
    return identity(r1)


@claim(
    "LW-diagonal-twist-constant-K",
    "(3), diagonal twist",
    SEC,
    r"\tau = "
    r"\frac{\kappa_I-\kappa_{II}}{\sqrt{|\kappa_{II}/\kappa_I|}+\sqrt{|\kappa_I/\kappa_{II}|}}",
    assumptions="T = 0 (constant K, the paragraph it follows), where a_11/a_22 = |kII/kI|; shown "
    "for both sign cases with kI > kII.  For T != 0 the last form does not follow (a_11/a_22 = "
    "|(2S kII+T)/(2S kI+T)|)",
    cases=2,
)
def _():
    m, d, Sp, Lp = sp.symbols("m d S_p L_p", positive=True)
    res = []
    # K > 0: kII = m > 0, kI = m + d; same signs
    for k1, k2, s2 in ((m + d, m, 1), (m, -d, -1)):
        a11 = Lp / (2 * Sp * k1 * (k1 - k2))
        a22 = s2 * Lp / (2 * Sp * k2 * (k1 - k2))
        tau = (k1 - k2) * sp.sqrt(a11 * a22) / (a11 + a22)
        res.append(
            eq(
                sp.radsimp(tau),
                sp.radsimp((k1 - k2) / (sp.sqrt(sp.Abs(k2 / k1)) + sp.sqrt(sp.Abs(k1 / k2)))),
            )
        )
    return identity(*res)


@claim(
    "LW-K-negative",
    "(3), K < 0",
    SEC,
    r"K<0:\ a_{11}+a_{22} = \text{constant and } \kappa = "
    r"0\ (\text{asymptotic lines form a Tchebychev net})",
    expected="erratum",
    printed=r"\text{If } K \text{ is negative } a_{11}-a_{22} = \text{constant and } \kappa = 0",
    corrected=r"K<0 \Rightarrow \mathcal{P} = 4S^2K < 0 \Rightarrow a_{11}+a_{22} = "
    r"\text{constant},\ \kappa = 0",
    assumptions="T = 0, so P = 4 S^2 K; a_11, a_22 > 0 force opposite sign choices.  The printed "
    "'a11 - a22 constant' is refuted by its non-zero derivative along kI at the witness S=1, p=2 "
    "(K=-1), kI=2, L=1",
    kind="substantive",
    slip="3-K-cases-swapped",
)
def _():
    a11, a22 = on_lw(a11_lw(1)).subs(T, 0), on_lw(a22_lw(-1)).subs(T, 0)
    b11, b22 = a11 * kI, a22 * KII.subs(T, 0)
    printed = sp.diff(a11 - a22, kI)
    corrected = [sp.diff(a11 + a22, kI), (b11 + b22) / (a11 + a22)]
    return erratum(printed, corrected, {S: 1, p: 2, kI: 2, L: 1})


@claim(
    "LW-K-positive",
    "(3), K > 0",
    SEC,
    r"K>0:\ a_{11}-a_{22} = \text{constant},\ \kappa = \frac{2}{1/\kappa_I+1/\kappa_{II}} = "
    r"\frac{K}{H},\ \tau = \frac{\sqrt{H^2-K}\sqrt{K}}{H},\ \frac{\kappa}{\tau} = "
    r"\frac{\sqrt K}{\sqrt{H^2-K}}",
    expected="erratum",
    printed=r"\text{If } K \text{ is positive } a_{11}+a_{22} = \text{constant and } \kappa = "
    r"\frac{K}{H},\ \tau = \frac{\sqrt{H^2-K}\sqrt K}{H}",
    corrected=r"K>0 \Rightarrow \mathcal{P} = 4S^2K > 0 \Rightarrow a_{11}-a_{22} = \text{constant}"
    r"\ (\kappa,\ \tau,\ \kappa/\tau \text{ as printed})",
    assumptions="T = 0, same sign choices; kappa and tau for kI > kII > 0 (H > 0).  The printed "
    "'a11 + a22 constant' is refuted at S=1, p=-2 (K=1), kI=2, L=1",
    kind="substantive",
    slip="3-K-cases-swapped",
)
def _():
    a11, a22 = on_lw(a11_lw(1)).subs(T, 0), on_lw(a22_lw(1)).subs(T, 0)
    k2 = KII.subs(T, 0)
    b11, b22 = a11 * kI, a22 * k2
    printed = sp.diff(a11 + a22, kI)
    kap = (b11 + b22) / (a11 + a22)
    H, K = (kI + k2) / 2, kI * k2
    corrected = [sp.diff(a11 - a22, kI), kap - 2 / (1 / kI + 1 / k2), kap - K / H]
    # tau with positive curvatures: kII = m, kI = m + d
    m, d = sp.symbols("m d", positive=True)
    H2, K2 = (2 * m + d) / 2, m * (m + d)
    kap2, tau2 = K2 / H2, d / (sp.sqrt(m / (m + d)) + sp.sqrt((m + d) / m))
    corrected += [
        sp.radsimp(tau2 - sp.sqrt(H2**2 - K2) * sp.sqrt(K2) / H2),
        sp.radsimp(kap2 / tau2 - sp.sqrt(K2) / sp.sqrt(H2**2 - K2)),
    ]
    return erratum(printed, corrected, {S: 1, p: -2, kI: 2, L: 1})


@claim(
    "LW-mohr-tangency",
    "(3), Mohr's circle",
    SEC,
    r"(\kappa,\tau) = \big(\tfrac{K}{H}, \tfrac{\sqrt{H^2-K}\sqrt{K}}{H}\big) "
    r"\text{ lies on Mohr's circle } (\kappa-H)^2+\tau^2 = H^2-K\text{ and the line through the "
    r"origin is tangent there: } \kappa(\kappa-H)+\tau^2 = 0",
    assumptions="K > 0, H^2 > K",
)
def _():
    H, K = sp.symbols("H K", positive=True)
    kap = K / H
    tau = sp.sqrt(H**2 - K) * sp.sqrt(K) / H
    return identity((kap - H) ** 2 + tau**2 - (H**2 - K), kap * (kap - H) + tau**2)


@claim(
    "LW-a11-a22-stable",
    "(1), (2), (3)",
    SEC,
    r"a_{11} = \frac{L}{2S\kappa_I^2+2T\kappa_I+p},\ a_{22} = "
    r"\frac{L\,(2S\kappa_I+T)^2}{(T^2-2Sp)(2S\kappa_I^2+2T\kappa_I+p)}\quad(2S\kappa_{II}+T = "
    r"\frac{T^2-2Sp}{2S\kappa_I+T})",
    assumptions="the sign choice + of LW-a11-a22 with kII from (2). These are the arrangements the "
    "generated code evaluates: the direct form of a_22 cancels T against 2S kII (float64 relative "
    "error 1.5e-10 at inputs scaled by 1e6, 2e5 times its condition number x eps; "
    "weingarten.report.numerics)",
)
def _():
    return identity(
        on_lw(a11_lw()) - a11_stable(),
        on_lw(a22_lw()) - a22_stable(),
        on_lw(2 * S * kII + T) - (T**2 - 2 * S * p) / (2 * S * kI + T),
        proves={"linear_weingarten_a11": [a11_stable()], "linear_weingarten_a22": [a22_stable()]},
    )


# ---------------------------------------------------------------- further statements of this part
@claim(
    "LW-diagonals-tchebychev",
    "(3)",
    SEC,
    r"a_{12}=0,\ a_{11}+a_{22} = \text{const} \Rightarrow \text{in the diagonal coordinates } u = "
    r"\theta^1+\theta^2,\ v = \theta^1-\theta^2:\ \bar a_{uu} = \bar a_{vv} = "
    r"\tfrac14(a_{11}+a_{22}) = \text{const},\ \partial_v\bar a_{uu} = \partial_u\bar a_{vv} = 0 "
    r"\text{ (a Tchebychev net)}",
    assumptions="principal coordinates (a_12 = 0) with a_11(theta) generic and a_22 = c - a_11 "
    "(the case P < 0 of LW-P-sign-rule); the change theta^1 = (u + v)/2, theta^2 = (u - v)/2, "
    "a-bar = J^T a J; then the diagonal metric has a-bar_uv = (a_11 - a_22)/4, which is not "
    "constant: the diagonals are not orthogonal",
)
def _():
    u, v, c = sp.symbols("u v c", real=True)
    a11 = sp.Function("a11")(th1, th2)
    a = sp.Matrix([[a11, 0], [0, c - a11]])
    J = sp.Matrix([[sp.Rational(1, 2), sp.Rational(1, 2)], [sp.Rational(1, 2), -sp.Rational(1, 2)]])
    ab = (J.T * a * J).subs({th1: (u + v) / 2, th2: (u - v) / 2}, simultaneous=True)
    return identity(
        eq(ab[0, 0], c / 4),
        eq(ab[1, 1], c / 4),
        eq(sp.diff(ab[0, 0], v), 0),
        eq(sp.diff(ab[1, 1], u), 0),
        eq(
            ab[0, 1],
            (2 * a11 - c).subs({th1: (u + v) / 2, th2: (u - v) / 2}, simultaneous=True) / 4,
        ),
    )


def _direction_forms():
    """Generic first and second forms (a positive definite), a direction d and the paper's kappa and
    tau of it."""

    Sf = Surface(sym_matrix("a"), sym_matrix("b"))
    d = sp.Matrix(sp.symbols("d1 d2", real=True))
    add = (d.T * Sf.a * d)[0, 0]
    kap = (d.T * Sf.b * d)[0, 0] / add
    tau = (d.T * Sf.b * Sf.a_inv * Sf.eps_lower * d)[0, 0] / add
    return Sf, d, kap, tau


@claim(
    "LW-mohr-circle",
    "(3), diagonal curvature and twist",
    SEC,
    r"(\kappa-H)^2+\tau^2 = H^2-K \text{ for every direction } d\theta "
    r"\text{ (the Mohr's circle of curvature), with } \kappa = "
    r"\frac{b_{\alpha\beta}d\theta^\alpha d\theta^\beta}{a_{\alpha\beta}d\theta^\alpha "
    r"d\theta^\beta},\ \tau = "
    r"\frac{b_{\alpha\lambda}a^{\lambda\mu}\epsilon_{\mu\beta}d\theta^\alpha "
    r"d\theta^\beta}{a_{\alpha\beta}d\theta^\alpha d\theta^\beta}",
    assumptions="any a_ab (positive definite, eps_12 = sqrt a), any b_ab, any direction d != 0: in "
    "general, not only on the diagonals of a principal net",
)
def _():
    Sf, d, kap, tau = _direction_forms()
    return identity(eq((kap - Sf.H) ** 2 + tau**2, Sf.H**2 - Sf.K))


@claim(
    "LW-tau-geodesic-torsion",
    "(3), diagonal twist",
    SEC,
    r"\tau = \frac{b_{\alpha\lambda}a^{\lambda\mu}\epsilon_{\mu\beta}d\theta^\alpha "
    r"d\theta^\beta}{a_{\alpha\beta}d\theta^\alpha d\theta^\beta} = "
    r"\frac{d\mathbf{n}}{ds}\cdot(\mathbf{n}\times\mathbf{t}) "
    r"\text{ is the geodesic torsion of the direction}",
    assumptions="a generic surface r(theta) (reduced at a generic point in a normalised frame: the "
    "residual is a scalar of r's derivatives, dot and cross products), a direction d; t = a_a d^a "
    "/ |a_b d^b|, dn/ds = n_,a d^a / |a_b d^b|; the sign is the paper's orientation eps_12 = "
    "+sqrt a with n = a_1 x a_2 / |a_1 x a_2|",
)
def _():
    Sg = generic.position()
    d = sp.Matrix(sp.symbols("d1 d2", real=True))
    n = Sg.normal
    tv = Sg.base[0] * d[0] + Sg.base[1] * d[1]
    dn = sp.diff(n, th1) * d[0] + sp.diff(n, th2) * d[1]
    tg = dn.dot(n.cross(tv)) / tv.dot(tv)
    tau = (d.T * Sg.b * Sg.a_inv * Sg.eps_lower * d)[0, 0] / (d.T * Sg.a * d)[0, 0]
    return identity(eq(tau, tg), pointwise=True)


def _profile_checks(r, rp, rpp, zp, zpp, v, T_, S_, p_, var):
    """A surface of revolution given by its profile's t-derivatives (rational in var, t = log var so
    d/dt = var d/dvar): [v^2 = r'^2 + z'^2 (v the positive speed), 2TH + 2SK + p = 0, d/dt of r^2
    (2S kII + T)(kI - kII) = 0] with kI = (z' r'' - r' z'')/v^3 (meridian), kII = -z'/(r v)
    (parallel), the normal (z' cos, z' sin, -r')/v; the last is (3): a_22 = L/((2S kII + T)(kI -
    kII)) is r^2 c^2 with one constant c along the meridian."""
    kI_ = (zp * rpp - rp * zpp) / v**3
    kII_ = -zp / (r * v)
    H, K = (kI_ + kII_) / 2, kI_ * kII_
    inv = r**2 * (2 * S_ * kII_ + T_) * (kI_ - kII_)
    return [
        eq(v**2, rp**2 + zp**2),
        eq(2 * T_ * H + 2 * S_ * K + p_, 0),
        eq(var * sp.diff(inv, var), 0),
    ]


@claim(
    "LW-3-pseudosphere",
    "(3), T = 0",
    SEC,
    r"\text{pseudosphere } r = R\,\mathrm{sech}\,t,\ z = R(t-\tanh t):\ 2SK+p = 0 \text{ with } S "
    r"= 1,\ p = 2/R^2, \text{ and (3)'s } a_{22} = r^2c^2 \text{ with one } "
    r"c:\ r^2\,2S\kappa_{II}(\kappa_I-\kappa_{II}) = \text{const}",
    assumptions="t > 0 written as rho = e^t > 1 (sech t = 2 rho/(rho^2+1), tanh t = "
    "(rho^2-1)/(rho^2+1)), speed v = R tanh t > 0; T = 0",
)
def _():
    R, rho = sp.symbols("R rho", positive=True)
    D = lambda e: rho * sp.diff(e, rho)  # d/dt  # noqa: E731
    sech, tanh = 2 * rho / (rho**2 + 1), (rho**2 - 1) / (rho**2 + 1)
    r, zp = R * sech, R * tanh**2
    return identity(*_profile_checks(r, D(r), D(D(r)), zp, D(zp), R * tanh, 0, 1, 2 / R**2, rho))


@claim(
    "LW-3-spindle",
    "(3), T = 0",
    SEC,
    r"\text{a } K = 1/R^2 \text{ surface of revolution } r = C\cos(s/R),\ z' = "
    r"\sqrt{1-r'^2}:\ 2SK+p = 0 \text{ with } S = 1,\ p = -2/R^2, \text{ and } "
    r"r^2\,2S\kappa_{II}(\kappa_I-\kappa_{II}) = 2C^2/R^2-2 = \text{const}",
    assumptions="unit speed in the meridian arc length s, written with w = tan(s/(2R)) (cos(s/R) = "
    "(1-w^2)/(1+w^2)); |C| < R so that z' is real; T = 0",
)
def _():
    R, C, w = sp.symbols("R C w", positive=True)
    D = lambda e: (1 + w**2) / (2 * R) * sp.diff(e, w)  # d/ds with w = tan(s/(2R))  # noqa: E731
    r = C * (1 - w**2) / (1 + w**2)  # C cos(s/R)
    rp, rpp = D(r), D(D(r))
    zp = sp.sqrt(1 - rp**2)
    zpp = D(zp)
    kI_, kII_ = (zp * rpp - rp * zpp), -zp / r
    inv = r**2 * 2 * kII_ * (kI_ - kII_)
    return identity(eq(2 * kI_ * kII_, 2 / R**2), eq(inv, 2 * C**2 / R**2 - 2))


@claim(
    "LW-3-parallel-minimal",
    "(3), a parallel surface of a minimal surface",
    SEC,
    r"\text{the surface at distance } h \text{ from the catenoid } r = c\cosh t,\ z = ct "
    r"\text{ along its normal is linear Weingarten with } T = 1,\ S = h,\ p = 0\ (H + hK = 0), "
    r"\text{ and } r^2(2h\kappa_{II}+1)(\kappa_I-\kappa_{II}) = \text{const}",
    assumptions="0 < h < c (the parallel surface is regular, its "
    "speed v = (c - h sech^2 t) cosh t > 0); t = log rho",
)
def _():
    c, h, rho = sp.symbols("c h rho", positive=True)
    D = lambda e: rho * sp.diff(e, rho)  # d/dt  # noqa: E731
    ch, _sh = (rho + 1 / rho) / 2, (rho - 1 / rho) / 2
    r0, z0p = c * ch, c  # the catenoid: r' = c sinh t, z' = c, speed c cosh t
    nr, nz = z0p / (c * ch), -D(r0) / (c * ch)  # its unit normal (z', -r')/v
    r = r0 + h * nr
    zp = z0p + h * D(nz)
    v = (c - h / ch**2) * ch
    return identity(*_profile_checks(r, D(r), D(D(r)), zp, D(zp), v, 1, h, 0, rho))
