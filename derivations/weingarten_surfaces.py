"""Section 'Weingarten surfaces': Eisenhart's relations, (1), and minimal surfaces."""

from __future__ import annotations

import sympy as sp

from derivations import generic
from derivations.claims import eq, identity
from derivations.conventions import fun, th1, th2
from derivations.registry import claim
from derivations.surface import Surface

SEC = "Weingarten surfaces"


def _principal():
    S = generic.principal()
    return S, S.a[0, 0], S.a[1, 1], fun("kappa1"), fun("kappa2")


@claim(
    "eisenhart-principal-codazzi",
    "(A13), Eisenhart art. 123",
    SEC,
    r"b_{11,2}-\tfrac{a_{11,2}}{2}\big(\tfrac{b_{11}}{a_{11}}+\tfrac{b_{22}}{a_{22}}\big)=0,\ "
    r"\big(\tfrac{b_{11}}{a_{11}}\big)_{,2}"
    r"-\tfrac{a_{11,2}}{2a_{11}}\big(-\tfrac{b_{11}}{a_{11}}+\tfrac{b_{22}}{a_{22}}\big)=0"
    r"\ \text{(and 1<->2)}",
    assumptions="principal-curvature coordinates a_12 = b_12 = 0; each residual is an explicit "
    "multiple of a Codazzi residual (A12), which vanishes on every surface",
)
def _():
    S, a11, a22, k1, k2 = _principal()
    b11, b22 = S.b[0, 0], S.b[1, 1]
    C = S.codazzi()
    f1 = sp.diff(b11, th2) - sp.diff(a11, th2) / 2 * (b11 / a11 + b22 / a22)
    f2 = sp.diff(b22, th1) - sp.diff(a22, th1) / 2 * (b11 / a11 + b22 / a22)
    g1 = sp.diff(b11 / a11, th2) - sp.diff(a11, th2) / (2 * a11) * (-b11 / a11 + b22 / a22)
    g2 = sp.diff(b22 / a22, th1) - sp.diff(a22, th1) / (2 * a22) * (b11 / a11 - b22 / a22)
    return identity(f1 - S.sqrt_a * C[0], f2 + S.sqrt_a * C[1], g1 - f1 / a11, g2 - f2 / a22)


@claim(
    "eisenhart-45",
    "Eisenhart (45)",
    SEC,
    r"(\log\sqrt{a_{11}})_{,2} = \frac{\kappa_{I,2}}{-\kappa_I+\kappa_{II}},\quad "
    r"(\log\sqrt{a_{22}})_{,1} = \frac{\kappa_{II,1}}{\kappa_I-\kappa_{II}}",
    assumptions="principal-curvature coordinates, kappa_I != "
    "kappa_II; residual = multiple of the Codazzi residuals",
)
def _():
    S, a11, a22, k1, k2 = _principal()
    C = S.codazzi()
    r1 = sp.diff(sp.log(sp.sqrt(a11)), th2) - sp.diff(k1, th2) / (-k1 + k2)
    r2 = sp.diff(sp.log(sp.sqrt(a22)), th1) - sp.diff(k2, th1) / (k1 - k2)
    # g1 = (k1)_{,2} - a11_{,2}/(2 a11) (k2 - k1) = sqrt(a) C_1 / a11
    return identity(
        r1 - S.sqrt_a * C[0] / (a11 * (k1 - k2)), r2 - S.sqrt_a * C[1] / (a22 * (k1 - k2))
    )


@claim(
    "eisenhart-1",
    "(1)",
    SEC,
    r"\sqrt{a_{11}} = U(\theta^1)\exp\Big(\int\frac{d\kappa_I}{-\kappa_I+\kappa_{II}}\Big),\quad"
    r"\sqrt{a_{22}} = V(\theta^2)\exp\Big(\int\frac{d\kappa_{II}}{\kappa_I-\kappa_{II}}\Big)",
    assumptions="a Weingarten relation kappa_II = f(kappa_I) (and kappa_I = g(kappa_II)); the "
    "integrals are antiderivatives; the forms satisfy Eisenhart's (45) for arbitrary U(theta1), "
    "V(theta2)",
)
def _():
    s = sp.Symbol("s", real=True)
    f, g = sp.Function("f"), sp.Function("g")
    k1, k2 = fun("kappa1"), fun("kappa2")
    Uf, Vf = sp.Function("U")(th1), sp.Function("V")(th2)
    sq11 = Uf * sp.exp(sp.Integral(1 / (f(s) - s), (s, 0, k1)))
    sq22 = Vf * sp.exp(sp.Integral(1 / (g(s) - s), (s, 0, k2)))
    lhs1 = sp.expand_log(sp.diff(sp.log(sq11), th2).doit(), force=True)
    lhs2 = sp.expand_log(sp.diff(sp.log(sq22), th1).doit(), force=True)
    return identity(
        eq(lhs1, sp.diff(k1, th2) / (-k1 + f(k1))), eq(lhs2, sp.diff(k2, th1) / (g(k2) - k2))
    )


@claim(
    "minimal-a11-a22",
    "(1), Eisenhart art. 109",
    SEC,
    r"\kappa_{II}=-\kappa_I:\ \sqrt{a_{11}} = U\exp(-\tfrac12\log|\kappa_I|) = "
    r"\frac{U}{\sqrt{|\kappa_I|}},\ a_{11}=a_{22}=U^2\rho",
    assumptions="minimal surface, kappa_I = 1/rho > 0; U = V constant; a_11 = a_22 = U^2/kappa_I "
    "satisfies (45) with kappa_II = -kappa_I",
)
def _():
    kap = fun("kappa1")
    U = sp.Symbol("U", positive=True)
    integrand = 1 / (-kap - kap)
    anti = -sp.log(kap) / 2
    a11 = U**2 / kap
    lg = lambda e: sp.expand_log(e, force=True)  # noqa: E731
    return identity(
        eq(lg(sp.diff(anti, th2)), lg(integrand * sp.diff(kap, th2))),
        eq(lg(sp.diff(sp.log(sp.sqrt(a11)), th2)), lg(sp.diff(kap, th2) / (-kap + (-kap)))),
        eq(lg(sp.diff(sp.log(sp.sqrt(a11)), th1)), lg(sp.diff(-kap, th1) / (kap - (-kap)))),
        eq(sp.powsimp(U * sp.exp(anti), force=True), U / sp.sqrt(kap)),
    )


@claim(
    "minimal-enneper-example",
    "(1), a11 = a22 = U^2 rho",
    SEC,
    r"\text{Enneper's surface } (u-\tfrac{u^3}{3}+uv^2,\ v-\tfrac{v^3}{3}+vu^2,\ u^2-v^2)\text{: } "
    r"a_{12}=b_{12}=0,\ a_{11}=a_{22}=(1+u^2+v^2)^2 = U^2\rho \text{ with } U^2 = 2,\ H = 0",
    assumptions="a concrete minimal surface in principal-curvature "
    "coordinates (checked as an identity in u, v)",
)
def _():
    r = sp.Matrix(
        [th1 - th1**3 / 3 + th1 * th2**2, th2 - th2**3 / 3 + th2 * th1**2, th1**2 - th2**2]
    )
    S = Surface.from_position(r)
    lam = (1 + th1**2 + th2**2) ** 2
    rho = 1 / (S.b[0, 0] / S.a[0, 0])  # principal radius along theta1 (b12 = 0)
    return identity(
        S.a[0, 1], S.b[0, 1], S.a[0, 0] - lam, S.a[1, 1] - lam, S.H, S.a[0, 0] - 2 * rho
    )
