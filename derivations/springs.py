"""Sections 'Zero-length spring surfaces' ((5), (6), P = k^2), 'Properties of an unloaded
homogeneous zero-length spring surface' ((7)-(11)) and 'Zero-length springs plus a
variable isotropic membrane stress' ((12))."""

from __future__ import annotations

import sympy as sp

from derivations import conventions as cv
from derivations import generic
from derivations.claims import Evidence, eq, erratum, identity
from derivations.conventions import LEVI, THETA, U, V, W, fun, fun_matrix, sym_matrix, th1, th2
from derivations.linear_weingarten import a11_lw, a22_lw, on_lw
from derivations.prove import is_zero_trig
from derivations.registry import claim
from derivations.strain import (
    A4,
    A11,
    A12,
    A22,
    W_METRIC,
    Am,
    O,
    a_inv,
    cA,
    cB,
    det_A,
    det_a,
    product_P,
    sym,
)
from derivations.surface import Surface

SEC = "Zero-length spring surfaces"
SEC_U = "Properties of an unloaded homogeneous zero-length spring surface"
SEC_12 = "Zero-length springs plus a variable isotropic membrane stress"
R2 = range(2)
T, k = sp.symbols("T k", real=True)
XA, XB = sp.symbols("X_A X_B", positive=True)  # stand-ins for cal_A, cal_B when differentiating phi


def zero_length_spring_phi(XA, XB):
    return T + k * XB / XA


def c8_stress(phi_fn):
    """(C8) for a given phi(cal_A, cal_B)."""
    ph = phi_fn(XA, XB)
    dAphi = sp.diff(XA * ph, XA)
    dphiB = sp.diff(ph, XB)
    sub = {XA: sym(cA), XB: sym(cB)}
    return sp.Matrix(
        2, 2, lambda al, be: (dAphi * sym(a_inv[al, be]) + dphiB * sym(O[al, be])).subs(sub)
    )


def zero_length_spring_stress_form():
    """(sigma^11, sigma^12, sigma^22) of (C8) for phi = T + k cal_B/cal_A (zero-length springs plus
    T): exported as zero_length_spring_stress."""
    sig = c8_stress(zero_length_spring_phi)
    return [sig[0, 0], sig[0, 1], sig[1, 1]]


#: M_springs, the mean principal stress of the springs alone (N/m)
M_S = sp.Symbol("M_s", real=True)


def zero_length_spring_product_form():
    """P = k^2 + 2 M_springs T + T^2 of springs (P_springs = k^2) plus an isotropic T ((12)):
    exported as zero_length_spring_product."""
    return [k**2 + 2 * M_S * T + T**2]


def stress_6():
    """(6): sigma^ab = k cal_A eps^al eps^bm A_lm (a_21 = a_12 set)."""
    return sp.Matrix(
        2,
        2,
        lambda al, be: sym(
            k * cA * sum(LEVI[al, l] * LEVI[be, m] / det_a * Am[l, m] for l in R2 for m in R2)
        ),
    )


def mean_M(sig):
    return sum(sig[i, j] * sym(A4[i, j]) for i in R2 for j in R2) / 2


@claim(
    "zls-stress",
    "(C8), zero-length springs",
    SEC,
    r"\phi = T+k\frac{\mathcal{B}}{\mathcal{A}} \Rightarrow \sigma^{\alpha\beta} = "
    r"Ta^{\alpha\beta}+\frac{k}{\mathcal{A}}\mathcal{O}^{\alpha\beta}",
    assumptions="T, k independent of time (T may vary with position)",
)
def _():
    sig = c8_stress(zero_length_spring_phi)
    return identity(
        eq(sig, sp.Matrix(2, 2, lambda al, be: sym(T * a_inv[al, be] + k / cA * O[al, be]))),
        proves={"zero_length_spring_stress": zero_length_spring_stress_form()},
    )


@claim(
    "zls-M-P",
    "(C9), (C10), zero-length springs",
    SEC,
    r"M = T+k\frac{\mathcal{B}}{\mathcal{A}},\ P = \Big(T+k\frac{\mathcal{B}}{\mathcal{A}}\Big)^2-"
    r"\frac{k^2}{\mathcal{A}^2}(\mathcal{B}^2-\mathcal{A}^2) = "
    r"T^2+2Tk\frac{\mathcal{B}}{\mathcal{A}}+k^2",
    assumptions="P computed directly as (1/2) eps_ab eps_lm "
    "sigma^al sigma^bm of the stress zls-stress",
)
def _():
    sig = c8_stress(zero_length_spring_phi)
    M, P = mean_M(sig), product_P(sig, sym(A4))
    BA = sym(cB) / sym(cA)
    return identity(
        M - (T + k * BA),
        P - ((T + k * BA) ** 2 - k**2 / sym(cA) ** 2 * (sym(cB) ** 2 - sym(cA) ** 2)),
        P - (T**2 + 2 * T * k * BA + k**2),
    )


@claim(
    "zls-2TM-P",
    "zero-length springs",
    SEC,
    r"2TM-P = T^2-k^2",
    assumptions="the linear relation between mean and product "
    "of principal stresses (cf. (2) with K for P, H for M)",
)
def _():
    sig = c8_stress(zero_length_spring_phi)
    return identity(2 * T * mean_M(sig) - product_P(sig, sym(A4)) - (T**2 - k**2))


@claim(
    "zls-5-energy",
    "(5)",
    SEC,
    r"T=0:\ \phi = k\frac{\mathcal{B}}{\mathcal{A}} = \frac{k}{2\mathcal{A}}a_{\alpha\beta}"
    r"\mathcal{O}^{\alpha\beta} = \frac "
    r"k2\sqrt{\frac{A}{a}}\,a_{\alpha\beta}\mathcal{O}^{\alpha\beta}",
    expected="erratum",
    printed=r"\phi = \frac{k}{2\mathcal{A}}a_{\alpha\beta}\mathcal{O}^{\alpha\beta} = \frac "
    r"k2\sqrt{\frac{\mathcal{A}}{a}}\,a_{\alpha\beta}\mathcal{O}^{\alpha\beta}",
    corrected=r"\phi = \frac k2\sqrt{\frac{A}{a}}\,a_{\alpha\beta}\mathcal{O}^{\alpha\beta}\quad(1/"
    r"\mathcal{A} = \sqrt{A/a}: \text{the reference determinant } A, \text{ not the invariant } "
    r"\mathcal{A}; \text{ possibly a typesetting slip})",
    assumptions="witness a = [[2,1/2],[1/2,3]], A = I",
    kind="typesetting",
    slip="5-calA-for-A",
)
def _():
    aO = sum(sym(A4[i, j] * O[i, j]) for i in R2 for j in R2)
    ph = k * sym(cB) / sym(cA)
    printed = [ph - k / (2 * sym(cA)) * aO, ph - k / 2 * sp.sqrt(sym(cA) / sym(det_a)) * aO]
    corrected = [
        ph - k / (2 * sym(cA)) * aO,
        ph - k / 2 * sp.sqrt(det_A) / sp.sqrt(sym(det_a)) * aO,
    ]
    return erratum(printed, corrected, {**W_METRIC, k: 1})


@claim(
    "zls-det-O",
    "(5)",
    SEC,
    r"\mathcal{O}^{11}\mathcal{O}^{22}-(\mathcal{O}^{12})^2 = \frac1A\ \text{ so } \phi "
    r"\text{ depends only on the ratios of the } \mathcal{O}^{\alpha\beta}",
    expected="erratum",
    printed=r"\mathcal{O}^{11}\mathcal{O}^{22}-\mathcal{O}^{12\,2} = \frac{1}{\mathcal{A}}",
    corrected=r"\mathcal{O}^{11}\mathcal{O}^{22}-(\mathcal{O}^{12})^2 = \frac{1}{A}\ (A = \det "
    r"A_{\alpha\beta}); \phi = "
    r"\frac{k\,a_{\alpha\beta}\mathcal{O}^{\alpha\beta}}{2\sqrt{a\det\mathcal{O}}} "
    r"\text{ is homogeneous of degree 0 in } \mathcal{O}",
    assumptions="witness a = [[2,1/2],[1/2,3]], A = I; the ratio "
    "statement: phi(lambda O) = phi(O) for lambda > 0",
    kind="typesetting",
    slip="5-calA-for-A",
)
def _():
    lam = sp.Symbol("lambda", positive=True)
    o11, o12, o22 = sp.symbols("o11 o12 o22", positive=True)
    Om = sp.Matrix([[o11, o12], [o12, o22]])
    a_s = sym(A4)
    phi_O = lambda M: (
        k
        * sum(a_s[i, j] * M[i, j] for i in R2 for j in R2)
        / (2 * sp.sqrt(a_s.det()) * sp.sqrt(sp.factor(M.det())))
    )  # noqa: E731
    printed = O.det() - 1 / sym(cA)
    corrected = [O.det() - 1 / det_A, phi_O(lam * Om) - phi_O(Om)]
    return erratum(sym(printed), corrected, W_METRIC)


@claim(
    "zls-6-stress",
    "(6)",
    SEC,
    r"T=0:\ \sigma^{\alpha\beta} = "
    r"k\mathcal{A}\epsilon^{\alpha\lambda}\epsilon^{\beta\mu}A_{\lambda\mu}",
)
def _():
    sig = c8_stress(lambda X, Y: k * Y / X)
    return identity(eq(sig, stress_6()))


@claim(
    "zls-P-equals-k2",
    "(6), P = k^2",
    SEC,
    r"T=0:\ P = k^2 \text{ however the membrane is deformed}",
    assumptions="any current metric a_ab and reference metric "
    "A_ab (positive definite); P of the stress (6)",
)
def _():
    sig = stress_6()
    return identity(product_P(sig, sym(A4)) - k**2)


@claim(
    "zls-product-isotropic",
    "(6), (12)",
    SEC_12,
    r"\sigma^{\alpha\beta} = \sigma^{\alpha\beta}_{springs} "
    r"+ Ta^{\alpha\beta}:\ P = k^2 + 2M_{springs}T + T^2",
    assumptions="the stress (6) of zero-length springs (P_springs = k^2) plus an isotropic T; any "
    "current and reference metrics; M_springs = sigma_springs^ab a_ab / 2",
)
def _():
    sig_s = stress_6()
    sig = sig_s + T * sym(a_inv)
    form = zero_length_spring_product_form()[0]
    return identity(
        product_P(sig, sym(A4)) - form.subs(M_S, mean_M(sig_s)),
        proves={"zero_length_spring_product": [form]},
    )


@claim(
    "zls-reference-isotropic",
    "(6)",
    SEC_U,
    r"A_{\alpha\beta} = a_{\alpha\beta} \Rightarrow \mathcal{A} = 1,\ \sigma^{\alpha\beta} = "
    r"k\epsilon^{\alpha\lambda}\epsilon^{\beta\mu}A_{\lambda\mu} = ka^{\alpha\beta}",
    assumptions="in the reference configuration",
)
def _():
    sub = {A11: A4[0, 0], A12: A4[0, 1], A22: A4[1, 1]}
    sig = stress_6()
    return identity(eq(sym(sig.subs(sub)), k * sym(a_inv)), eq(sym(cA.subs(sub)), 1))


@claim(
    "zls-curvilinear-squares",
    "(6)",
    SEC_U,
    r"A_{11}=A_{22},\ A_{12}=0:\ \sigma^{11} = k\sqrt{\tfrac aA}\tfrac{A_{22}}{a} = "
    r"\frac{kA_{22}}{\sqrt{aA_{11}A_{22}}} = \frac{k}{\sqrt a} = \sigma^{22},\ \sigma^{12}=0",
    assumptions="reference curvilinear squares, A_11 = A_22 = A_0 > 0",
)
def _():
    A0 = sp.Symbol("A_0", positive=True)
    sub = {A11: A0, A22: A0, A12: 0}
    sig = stress_6().subs(sub)
    sa = sp.sqrt(sym(det_a))
    return identity(
        eq(sig[0, 0], k / sa),
        eq(sig[1, 1], k / sa),
        eq(sig[0, 1], 0),
        eq(sig[0, 0], k * A0 / (sa * sp.sqrt(A0 * A0))),
    )


@claim(
    "zls-projection",
    "zero-length springs",
    SEC,
    r"\text{a constant-tension-coefficient member projected onto a plane has the same tension "
    r"coefficient}",
    assumptions="any linear projection Pr: the projected force Pr(q d) = q Pr(d)",
)
def _():
    q = sp.Symbol("q")
    d = sp.Matrix(sp.symbols("d1:4"))
    Pr = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"P{i}{j}"))
    return identity(Pr * (q * d) - q * (Pr * d))


@claim(
    "zls-energy-grid",
    "(5), spring energy",
    SEC,
    r"\phi\sqrt a\,\delta\theta^1\delta\theta^2 = \frac k2\sqrt "
    r"A\,a_{\alpha\beta}\mathcal{O}^{\alpha\beta}\delta\theta^1\delta\theta^2 = "
    r"\sum_{\text{springs}}\tfrac12 k_{spring}(a_{\alpha\beta}d\theta^\alpha d\theta^\beta) "
    r"\text{ for a square grid with } k = q",
    assumptions="the printed symbol C^ab is read as O^ab; square grid of spacing h along theta^1, "
    "theta^2 with reference A_ab = delta_ab, one spring of each family per cell of area h^2, "
    "tension coefficient q",
)
def _():
    h, q = sp.symbols("h q", positive=True)
    ph = k * sym(cB) / sym(cA)
    aO = sum(sym(A4[i, j] * O[i, j]) for i in R2 for j in R2)
    r1 = ph * sp.sqrt(sym(det_a)) - k / 2 * sp.sqrt(det_A) * aO
    grid = {A11: 1, A12: 0, A22: 1}
    springs = q / 2 * (sym(A4[0, 0]) * h**2 + sym(A4[1, 1]) * h**2)
    cell = (ph * sp.sqrt(sym(det_a))).subs(grid).subs(k, q) * h**2
    return identity(r1, springs - cell)


@claim(
    "zls-any-lattice",
    "P = k^2, Figure 12",
    SEC,
    r"\text{any periodic spring lattice (square, triangular, hexagonal, random): the homogenised "
    r"product of principal stresses is unchanged by an affine deformation}",
    assumptions="a periodic cell of reference area A0 holding three spring families of tension "
    "coefficients q_s and reference vectors d_s (any lattice: generic), deformed by an affine F "
    "with det F > 0.  The homogenised stress is derived from the spring forces, not assumed: each "
    "spring's force q_s F d_s acts along its current vector F d_s, and the cell's stress is their "
    "virial over the current cell area, sigma = sum_s (q_s F d_s)(F d_s)^T / (A0 det F); it equals "
    "F M F^T / det F with the reference M = sum_s q_s d_s d_s^T / A0, and P = det(sigma) = det(M) "
    "whatever F",
)
def _():
    F = sp.Matrix(2, 2, sp.symbols("F11 F12 F21 F22", real=True))
    A0 = sp.Symbol("A0", positive=True)
    springs_ = [
        (sp.Symbol(f"q{s}", positive=True), sp.Matrix(sp.symbols(f"d{s}x d{s}y", real=True)))
        for s in range(3)
    ]
    sig = sum(((q * F * d) * (F * d).T for q, d in springs_), sp.zeros(2, 2)) / (A0 * F.det())
    M = sum((q * d * d.T for q, d in springs_), sp.zeros(2, 2)) / A0
    return identity(eq(sig, F * M * F.T / F.det()), eq(sig.det(), M.det()))


# ---------------------------------------------------------------- unloaded homogeneous surface
@claim(
    "unloaded-equilibrium-form",
    "(B2), (7)",
    SEC_U,
    r"\nabla\cdot\boldsymbol\sigma+\mathbf{p} = 0 \Leftrightarrow (\sigma^{\alpha\beta}\sqrt "
    r"a\,\mathbf{a}_\beta)_{,\alpha}+\sqrt a\,\mathbf{p} = 0",
    assumptions="generic surface r(theta) and generic symmetric membrane stress sigma^ab(theta): "
    "sqrt(a) div sigma = (sigma^ab sqrt(a) a_b)_{,a}",
)
def _():
    S = generic.position()
    sig = generic.tensor_field("s")
    up = S.contravariant_base
    Sig = sum((sig[al, be] * S.base[al] * S.base[be].T for al in R2 for be in R2), sp.zeros(3, 3))
    div = sum(((up[g].T * Sig.diff(THETA[g])).T for g in R2), sp.zeros(3, 1))
    rhs = sum(
        ((sig[al, be] * S.sqrt_a * S.base[be]).diff(THETA[al]) for al in R2 for be in R2),
        sp.zeros(3, 1),
    )
    return identity(S.sqrt_a * div - rhs, pointwise=True)


@claim(
    "unloaded-7-laplace",
    "(7), (8)",
    SEC_U,
    r"\sqrt a\sigma^{11} = \sqrt a\sigma^{22} = k,\ \sigma^{12}=0,\ \mathbf{p}=0 \Rightarrow "
    r"\mathbf{a}_{1,1}+\mathbf{a}_{2,2} = 0,\ x_{,11}+x_{,22} = y_{,11}+y_{,22} = z_{,11}+z_{,22} "
    r"= 0",
    assumptions="generic r(theta): (sigma^ab sqrt(a) a_b)_{,a} = k (r_{,11} + r_{,22}) exactly",
)
def _():
    S = generic.position()
    sig = sp.Matrix([[k / S.sqrt_a, 0], [0, k / S.sqrt_a]])
    lhs = sum(
        ((sig[al, be] * S.sqrt_a * S.base[be]).diff(THETA[al]) for al in R2 for be in R2),
        sp.zeros(3, 1),
    )
    return identity(lhs - k * (S.r.diff(th1, 2) + S.r.diff(th2, 2)))


def radial(Uv=U, Vv=V, Wv=W):
    rr = Uv * sp.cosh(th2) + Wv * sp.sinh(th2)
    return sp.Matrix([rr * sp.cos(th1), rr * sp.sin(th1), Vv * th2])


@claim(
    "unloaded-radial-solution",
    "(8)",
    SEC_U,
    r"r = U\cosh\theta^2+W\sinh\theta^2,\ x = r\cos\theta^1,\ y "
    r"= r\sin\theta^1,\ z = V\theta^2 \text{ satisfy (8)}",
    assumptions="any constants U, V, W",
)
def _():
    R = radial()
    return identity(eq(R.diff(th1, 2) + R.diff(th2, 2), sp.zeros(3, 1)))


def radial_radius_stable(Uv=U, Wv=W):
    """r(theta2) of the radial solution in the form the solver evaluates: no cancellation when
    W ~ -U."""
    return ((Uv + Wv) * sp.exp(th2) + (Uv - Wv) * sp.exp(-th2)) / 2


def radial_position_form():
    """(x, y, z) of the radial solution of (8) with the stable r: exported as radial_position."""
    rs = radial_radius_stable()
    return [rs * sp.cos(th1), rs * sp.sin(th1), V * th2]


def radial_D_form():
    """D = (a_11 - a_22)/2 = (U^2 - V^2 - W^2)/2 of the radial solution (9): exported as
    radial_D."""
    return (U**2 - V**2 - W**2) / 2


#: the arguments of rhombus_shear: tension coefficient k (N/m), D of (9)/(10) (m^2), spring length
#: l (m)
SHEAR_ARGS = (k, sp.Symbol("D", positive=True), sp.Symbol("l", positive=True))


def rhombus_shear_form(kk, D, l):
    """The shear force f cos(lambda) = k D/(2 l) of (11): exported as rhombus_shear."""
    return kk * D / (2 * l)


@claim(
    "unloaded-radial-stable-form",
    "(8)",
    SEC_U,
    r"U\cosh\theta^2+W\sinh\theta^2 = \tfrac12\big((U+W)e^{\theta^2}+(U-W)e^{-\theta^2}\big)",
    assumptions="cosh and sinh by their exponential definitions. The right side is the arrangement "
    "the generated code evaluates: at W = -U, theta2 = 30 the left side loses every digit in "
    "float64 (relative error 1 against mpmath at 50 digits), the right side none "
    "(weingarten.report.numerics)",
)
def _():
    return identity(
        (U * sp.cosh(th2) + W * sp.sinh(th2) - radial_radius_stable()).rewrite(sp.exp),
        *(radial() - sp.Matrix(radial_position_form())).applyfunc(lambda e: e.rewrite(sp.exp)),
        proves={
            "radial_radius": [radial_radius_stable()],
            "radial_position": radial_position_form(),
        },
    )


@claim(
    "unloaded-radial-D",
    "(8), (9)",
    SEC_U,
    r"\text{the radial solution has } a_{12} = 0 \text{ and } \frac{a_{11}-a_{22}}{2} = D = "
    r"\frac{U^2-V^2-W^2}{2} \text{ (constant, as (9) requires); } D = 0 \text{ for the catenoid}",
    assumptions="a_11 = |r_{,1}|^2, a_22 = |r_{,2}|^2 with cos^2 + sin^2 = 1 and cosh^2 - sinh^2 = "
    "1 applied by exact polynomial reduction",
)
def _():

    R = radial()
    Sf = Surface.from_forms(Surface.from_position(R).a)
    E, c, s = sp.symbols("E c s", positive=True)

    def red(e):
        e = sp.sympify(e).rewrite(sp.exp).subs(sp.exp(th2), E).subs(sp.exp(-th2), 1 / E)
        return e

    r1 = red(Sf.a[0, 1])
    r2 = red((Sf.a[0, 0] - Sf.a[1, 1]) / 2 - radial_D_form())
    ok = is_zero_trig(r1, (th1,)) and is_zero_trig(r2, (th1,))
    twin = not is_zero_trig(
        red((Sf.a[0, 0] - Sf.a[1, 1]) / 2 - 2 * radial_D_form()), (th1,)
    )  # D doubled
    return Evidence(
        "holds" if ok else "unproven",
        "symbolic",
        "reduces to 0" if ok else "did not reduce",
        {"radial_D": [radial_D_form()]} if ok else {},
        ("D doubled", twin),
    )


@claim(
    "unloaded-catenoid",
    "(8), catenoid",
    SEC_U,
    r"W=0,\ U=V:\ \text{the catenoid, a minimal surface } (H=0) "
    r"\text{ in curvilinear squares } a_{11}=a_{22},\ a_{12}=0",
    assumptions="written with exponentials (cosh = (e^t + e^-t)/2) so that the identity is "
    "rational in e^theta2, cos theta1, sin theta1 with cos^2 + sin^2 = 1 substituted",
)
def _():
    Uv = sp.Symbol("U", positive=True)
    c, s, E = sp.symbols("c s E", positive=True)  # cos th1, sin th1, exp(th2)
    R = radial(Uv, Uv, 0)
    S = Surface.from_position(R)

    def rat(e):
        e = sp.sympify(e).rewrite(sp.exp).subs(sp.exp(th2), E).subs(sp.exp(-th2), 1 / E)
        e = e.subs({sp.cos(th1): c, sp.sin(th1): s})
        num = sp.fraction(sp.together(e))[0]
        return sp.expand(num).subs(s**2, 1 - c**2)

    # a_ab and b_ab reduced; H's numerator is what must vanish
    a = S.a.applyfunc(rat)
    Hn = rat(S.a[1, 1] * S.b[0, 0] + S.a[0, 0] * S.b[1, 1] - 2 * S.a[0, 1] * S.b[0, 1])
    return identity(
        eq(sp.expand(a[0, 1]), 0), eq(rat(S.a[0, 0]), rat(S.a[1, 1])), eq(sp.expand(Hn), 0)
    )


@claim(
    "unloaded-cone-peak",
    "(8), U = 0",
    SEC_U,
    r"U = 0:\ r = W\sinh\theta^2,\ z = V\theta^2 \text{ has a cone-like peak: } r\to 0 "
    r"\text{ with } dr/dz \to W/V \ne 0 \text{ at } \theta^2\to 0",
)
def _():
    rr = W * sp.sinh(th2)
    return identity(eq(sp.limit(sp.diff(rr, th2) / V, th2, 0), W / V), eq(rr.subs(th2, 0), 0))


@claim(
    "unloaded-7-components",
    "(7)",
    SEC_U,
    r"\mathbf{a}_1\cdot(\mathbf{a}_{1,1}+\mathbf{a}_{2,2}) = \tfrac{a_{11,1}}{2}+a_{12,2}-"
    r"\tfrac{a_{22,1}}{2},\ \mathbf{a}_2\cdot(\mathbf{a}_{1,1}+\mathbf{a}_{2,2}) = "
    r"a_{12,1}-\tfrac{a_{11,2}}{2}+\tfrac{a_{22,2}}{2}",
    assumptions="generic r(theta)",
)
def _():
    S = generic.position()
    lap = S.r.diff(th1, 2) + S.r.diff(th2, 2)
    a, d = S.a, S.d
    return identity(
        S.base[0].dot(lap) - (d(a[0, 0], 0) / 2 + d(a[0, 1], 1) - d(a[1, 1], 0) / 2),
        S.base[1].dot(lap) - (d(a[0, 1], 0) - d(a[0, 0], 1) / 2 + d(a[1, 1], 1) / 2),
        pointwise=True,
    )


@claim(
    "unloaded-harmonic",
    "(7), (9)",
    SEC_U,
    r"a_{12,2}+\tfrac12(a_{11}-a_{22})_{,1} = 0,\ a_{12,1}-\tfrac12(a_{11}-a_{22})_{,2}=0 "
    r"\Rightarrow (a_{11}-a_{22})_{,11}+(a_{11}-a_{22})_{,22} = 0,\ a_{12,11}+a_{12,22}=0",
    assumptions="generic a_ab(theta): with E1, E2 the two left sides, Laplace(a11 - a22) = "
    "2(E1_{,1} - E2_{,2}) and Laplace(a12) = E1_{,2} + E2_{,1} identically; also checked on r = "
    "Re of random holomorphic polynomials",
)
def _():
    a11, a12, a22 = fun("a11"), fun("a12"), fun("a22")
    f = a11 - a22
    E1 = sp.diff(a12, th2) + sp.diff(f, th1) / 2
    E2 = sp.diff(a12, th1) - sp.diff(f, th2) / 2
    lap = lambda g: sp.diff(g, th1, 2) + sp.diff(g, th2, 2)  # noqa: E731
    r1 = lap(f) - 2 * (sp.diff(E1, th1) - sp.diff(E2, th2))
    r2 = lap(a12) - (sp.diff(E1, th2) + sp.diff(E2, th1))
    zc = th1 + sp.I * th2
    R = sp.Matrix(
        [
            sp.re(sp.expand(3 * zc**3 - zc**2 + 2 * zc)),
            sp.re(sp.expand(sp.I * zc**3 + 5 * zc**2 - zc)),
            sp.re(sp.expand(-2 * zc**3 + sp.I * 7 * zc**2)),
        ]
    )
    Sc = Surface.from_forms(Surface.from_position(R).a)
    return identity(r1, r2, lap(Sc.a[0, 0] - Sc.a[1, 1]), lap(Sc.a[0, 1]))


@claim(
    "unloaded-9",
    "(9)",
    SEC_U,
    r"a_{12} = 0 \Rightarrow \frac{a_{11}-a_{22}}{2} = D = \text{constant}",
    assumptions="E_b = a_b . (r_,11 + r_,22), the two tangential components of (7), computed from "
    "a generic r(theta) (not typed in): D_,1 = E_1 - a_12,2 and D_,2 = -E_2 + a_12,1 with D = "
    "(a_11 - a_22)/2 hold on every surface (at a generic point), so where (7) holds (E = 0) and "
    "a_12 = 0 identically, D is constant",
)
def _():
    Sg = generic.position()
    lap = Sg.r.diff(th1, 2) + Sg.r.diff(th2, 2)
    E1, E2 = Sg.base[0].dot(lap), Sg.base[1].dot(lap)
    a, d = Sg.a, Sg.d
    D = (a[0, 0] - a[1, 1]) / 2
    return identity(d(D, 0) - (E1 - d(a[0, 1], 1)), d(D, 1) - (-E2 + d(a[0, 1], 0)), pointwise=True)


@claim(
    "unloaded-10",
    "(10)",
    SEC_U,
    r"a_{11}=a_{22}=l^2,\ a_{12} = l^2\cos\lambda = l^2\big(\cos^2\tfrac\lambda2-\sin^2\tfrac"
    r"\lambda2\big) = \tfrac D2,\text{ with } D \text{ of (9) in the diagonal coordinates}",
    assumptions="springs of length l at angle lambda; diagonal coordinates phi with theta'1 = phi1 "
    "+ phi2, theta'2 = phi1 - phi2 have a_12 = 0 and (a_11 - a_22)/2 = D = 2 l^2 cos(lambda)",
)
def _():
    l, mu = sp.symbols("l mu", positive=True)  # mu = lambda / 2
    lam = 2 * mu
    a = sp.Matrix([[l**2, l**2 * sp.cos(lam)], [l**2 * sp.cos(lam), l**2]])
    J = sp.Matrix([[1, 1], [1, -1]])  # d theta' / d phi
    ad = J.T * a * J
    Dv = (ad[0, 0] - ad[1, 1]) / 2
    half = sp.expand(sp.expand_trig(a[0, 1] - l**2 * (sp.cos(mu) ** 2 - sp.sin(mu) ** 2)))
    return identity(half.subs(sp.sin(mu) ** 2, 1 - sp.cos(mu) ** 2), ad[0, 1], a[0, 1] - Dv / 2)


@claim(
    "unloaded-10-diagonals",
    "(10)",
    SEC_U,
    r"D = \tfrac12(d_1^2-d_2^2) \text{ for the diagonals } d_1, d_2 \text{ of a spring rhombus}",
    expected="erratum",
    printed=r"D \text{ is the difference between the squares of the diagonals of a rhombus formed "
    r"by the springs}",
    corrected=r"D = \tfrac12(d_1^2-d_2^2) = 2l^2\cos\lambda\ \ (d_1^2-d_2^2 = 4l^2\cos\lambda = "
    r"2D, \text{ given } a_{12} = l^2\cos\lambda = D/2)",
    assumptions="rhombus of side l and angle lambda: d1 = |a_1 + "
    "a_2|, d2 = |a_1 - a_2|; witness l = 1, cos(lambda) = 1/3",
    kind="substantive",
)
def _():
    l, cl = sp.symbols("l c_lambda", positive=True)
    a12 = l**2 * cl
    d1sq, d2sq = 2 * l**2 + 2 * a12, 2 * l**2 - 2 * a12
    Dv = 2 * a12
    return erratum(Dv - (d1sq - d2sq), eq(Dv, (d1sq - d2sq) / 2), {l: 1, cl: sp.Rational(1, 3)})


@claim(
    "unloaded-11-shear",
    "(11)",
    SEC_U,
    r"f = kl,\ \text{shear force on a node of an edge parallel to the rhombi: } f\cos\lambda = "
    r"kl\cos\lambda = \frac{kD}{2l}",
    assumptions="a_12 = l^2 cos(lambda) = D/2 (10); the "
    "interior spring's force component along the edge",
)
def _():
    l, lam, kk = sp.symbols("l lambda k", positive=True)
    Dv = 2 * l**2 * sp.cos(lam)
    e1 = sp.Matrix([1, 0])
    e2 = sp.Matrix([sp.cos(lam), sp.sin(lam)])
    force = kk * l * e2  # spring along a_2 of length l, tension k l
    return identity(
        eq(kk * l * sp.cos(lam), rhombus_shear_form(kk, Dv, l)),
        eq(force.dot(e1), kk * l * sp.cos(lam)),
        proves={"rhombus_shear": [rhombus_shear_form(*SHEAR_ARGS)]},
    )


CAT_A, CAT_H = sp.symbols("a h", positive=True)


def catenoid_ring_radius_form(a=CAT_A, h=CAT_H):
    """R = a cosh(h/(2a)): the ring radius of the catenoid r = a cosh(z/a) cut at z = +-h/2
    (exported)."""
    return a * sp.cosh(h / (2 * a))


def catenoid_area_form(a=CAT_A, h=CAT_H):
    """The area pi a (h + a sinh(h/a)) of that catenoid between its rings (exported)."""
    return sp.pi * a * (h + a * sp.sinh(h / a))


@claim(
    "catenoid-film-area-separation",
    "(8), catenoid; soap film between two rings",
    SEC_U,
    r"r = a\cosh(z/a),\ |z| \le h/2:\ R = a\cosh\tfrac{h}{2a},\ A = \pi a\,(h + "
    r"a\sinh\tfrac{h}{a}),\ \tfrac{d}{dt}\tfrac{h}{R} = \tfrac{2(1 - t\tanh t)}{\cosh t}\ (t = "
    r"\tfrac{h}{2a})",
    assumptions="the area integral of 2 pi r sqrt(1 + r'^2) dz evaluated by sympy and reduced with "
    "cosh, sinh, tanh written as exponentials; h/R = 2t/cosh t is largest where t tanh t = 1 (t = "
    "1.19967864...), h/R = 1.32548683...: rings further apart hold no catenoid (the film pinches)",
)
def _():
    a, h, z, t = CAT_A, CAT_H, sp.Symbol("z", real=True), sp.Symbol("t", positive=True)
    r = a * sp.cosh(z / a)
    area = sp.integrate(
        (2 * sp.pi * r * sp.sqrt(1 + sp.diff(r, z) ** 2)).subs(
            sp.sqrt(1 + sp.sinh(z / a) ** 2), sp.cosh(z / a)
        ),
        (z, -h / 2, h / 2),
    )
    ratio = 2 * t / sp.cosh(t)
    e = lambda x: sp.expand(sp.sympify(x).rewrite(sp.exp))  # noqa: E731
    return identity(
        eq(e(r.subs(z, h / 2)), e(catenoid_ring_radius_form())),
        eq(e(area), e(catenoid_area_form())),
        eq(
            sp.together(e(sp.diff(ratio, t))), sp.together(e(2 * (1 - t * sp.tanh(t)) / sp.cosh(t)))
        ),
        proves={
            "catenoid_ring_radius": [catenoid_ring_radius_form()],
            "catenoid_area": [catenoid_area_form()],
        },
    )


@claim(
    "unloaded-D0-minimal",
    "(9), (10)",
    SEC_U,
    r"D=0 \text{ (curvilinear squares } a_{11}=a_{22},\ a_{12}=0) \text{ and (7) } \Rightarrow H = "
    r"0:\ \mathbf{r}_{,11}+\mathbf{r}_{,22} = 2a_{11}H\mathbf{n}",
    assumptions="a_11 = a_22 = lambda(theta), a_12 = 0, generic b_ab: the tangential parts "
    "Gamma^e_11 + Gamma^e_22 vanish and b_11 + b_22 = 2 lambda H, so by (A7) r_11 + r_22 = 2 "
    "lambda H n",
)
def _():
    lam = fun("lambda")

    Sf = Surface.from_forms(sp.Matrix([[lam, 0], [0, lam]]), fun_matrix("b"))
    G = Sf.christoffel2
    return identity(
        *[G[e][0][0] + G[e][1][1] for e in R2], Sf.b[0, 0] + Sf.b[1, 1] - 2 * lam * Sf.H
    )


@claim(
    "fig15-rotated-principal",
    "Figure 15",
    SEC_U,
    r"\text{asymptotic curvilinear squares } (b_{11}=b_{22}=0,\ a_{11}=a_{22},\ a_{12}=0)\text{: "
    r"the } 45^\circ \text{ directions are principal}",
    assumptions="the spring grid of Figure 13 rotated by 45 degrees",
    cases=2,
)
def _():
    lam, b12 = sp.symbols("lambda b12", positive=True)
    a = sp.Matrix([[lam, 0], [0, lam]])
    b = sp.Matrix([[0, b12], [b12, 0]])
    res = []
    for d, kap in ((sp.Matrix([1, 1]), b12 / lam), (sp.Matrix([1, -1]), -b12 / lam)):
        res.append(eq(b * d, kap * a * d))
    return identity(*res)


@claim(
    "fig13-edge-cable-asymptotic",
    "Figure 13",
    SEC_U,
    r"\mathbf{n}\cdot\mathbf{r}'' = b_{\alpha\beta}\theta'^\alpha\theta'^\beta "
    r"\text{ along a curve on the surface: a cable of constant tension balanced by tangential "
    r"spring forces has } b_{\alpha\beta}\theta'^\alpha\theta'^\beta = 0 "
    r"\text{ (an asymptotic line)}",
    assumptions="generic surface r(theta) and a generic curve theta(s) on it; the cable's normal "
    "force is tension times n . r''(s), the springs meeting it contribute nothing normal",
)
def _():
    s = sp.Symbol("s")
    S = generic.position()
    c1, c2 = sp.Function("c1")(s), sp.Function("c2")(s)
    sub = {th1: c1, th2: c2}
    curve = S.r.subs(sub)
    n = S.normal.subs(sub)
    b = S.b.subs(sub)
    tp = sp.Matrix([c1.diff(s), c2.diff(s)])
    return identity(n.dot(curve.diff(s, 2)) - (tp.T * b * tp)[0, 0])


# ---------------------------------------------------------------- (12)
@claim(
    "12-mean",
    "(12)",
    SEC_12,
    r"M = \tfrac12a_{\alpha\beta}(\sigma^{\alpha\beta}_{springs}+T_{iso}a^{\alpha\beta}) = "
    r"M_{springs}+T_{iso}",
)
def _():
    Sf = Surface(sym_matrix("a"))
    ss = sym_matrix("s")
    Ti = sp.Symbol("T_iso")
    Mf = lambda sg: sum(Sf.a[i, j] * sg[i, j] for i in R2 for j in R2) / 2  # noqa: E731
    return identity(Mf(ss + Ti * Sf.a_inv) - (Mf(ss) + Ti))


@claim(
    "12-product",
    "(12)",
    SEC_12,
    r"P = \tfrac12\epsilon_{\alpha\lambda}\epsilon_{\beta\mu}(\sigma_s^{\alpha\beta}+T "
    r"a^{\alpha\beta})(\sigma_s^{\lambda\mu}+Ta^{\lambda\mu}) = "
    r"P_{springs}+2M_{springs}T_{iso}+T_{iso}^2",
)
def _():
    A = sym_matrix("a")
    ss = sym_matrix("s")
    Ti = sp.Symbol("T_iso")
    ai = A.adjugate() / A.det()
    el = LEVI * sp.sqrt(A.det())
    Pf = lambda sg: (
        sum(
            el[al, l] * el[be, m] * sg[al, be] * sg[l, m]
            for al in R2
            for l in R2
            for be in R2
            for m in R2
        )
        / 2
    )  # noqa: E731
    Mf = lambda sg: sum(A[i, j] * sg[i, j] for i in R2 for j in R2) / 2  # noqa: E731
    return identity(Pf(ss + Ti * ai) - (Pf(ss) + 2 * Mf(ss) * Ti + Ti**2))


@claim(
    "12-directions",
    "(12)",
    SEC_12,
    r"T_{iso}a^{\alpha\beta} \text{ does not change the principal stress directions}",
    assumptions="the mixed tensors sigma_s^a_g and sigma_s^a_g "
    "+ T delta^a_g commute (share eigenvectors)",
)
def _():
    A = sym_matrix("a")
    ss = sym_matrix("s")
    Ti = sp.Symbol("T_iso")
    m1 = ss * A
    m2 = (ss + Ti * A.adjugate() / A.det()) * A
    return identity(m1 * m2 - m2 * m1)


@claim(
    "12-tangential-load",
    "(12)",
    SEC_12,
    r"\sigma^{\alpha\beta}_{springs}|_\alpha = 0,\ T_{iso}|_\alpha a^{\alpha\beta}+p^\beta = 0 "
    r"\Rightarrow \sigma^{\alpha\beta}|_\alpha+p^\beta = 0",
    assumptions="generic metric and T(theta): (T a^ab)|_a = T_{,a} a^ab by metric compatibility",
)
def _():
    Sf = generic.forms()
    Tf = fun("T")
    div = Sf.divergence_up(Tf * Sf.a_inv)
    return identity(
        *[div[be] - sum(sp.diff(Tf, THETA[al]) * Sf.a_inv[al, be] for al in R2) for be in R2]
    )


@claim(
    "9-10-same-stress",
    "(9), (10)",
    SEC_U,
    r"\text{springs along the diagonals } \mathbf{r}_u = (\mathbf{r}_1+\mathbf{r}_2)/2,\ "
    r"\mathbf{r}_v = (\mathbf{r}_1-\mathbf{r}_2)/2 \text{ of a net carry the same homogenised "
    r"stress } q"
    r"\frac{\mathbf{r}_u\mathbf{r}_u+\mathbf{r}_v\mathbf{r}_v}{|\mathbf{r}_u\times\mathbf{r}_v|} "
    r"= q\frac{\mathbf{r}_1\mathbf{r}_1+\mathbf{r}_2\mathbf{r}_2}{|\mathbf{r}_1\times\mathbf{r}_2|}"
    r"\ \text{((9) and (10) are the same state of stress)}",
    assumptions="r_1, r_2 any independent 3-vectors (the coordinate steps of the (9) net; the (10) "
    "net's springs are its cell diagonals, u = theta^1 + theta^2, v = theta^1 - theta^2); "
    "zero-length springs of the same q in both nets, one spring of each family per cell; the "
    "areas compared squared (both positive)",
)
def _():
    r1, r2 = sp.Matrix(sp.symbols("x1:4", real=True)), sp.Matrix(sp.symbols("y1:4", real=True))
    ru, rv = (r1 + r2) / 2, (r1 - r2) / 2
    c12, cuv = r1.cross(r2), ru.cross(rv)
    # |r_u x r_v| = |r_1 x r_2| / 2 (r_u x r_v = -r_1 x r_2 / 2), so the stresses agree when the
    # numerators do up to 1/2
    return identity(eq(cuv, -c12 / 2), eq(ru * ru.T + rv * rv.T, (r1 * r1.T + r2 * r2.T) / 2))


@claim(
    "fig16-joachimsthal",
    "Figure 16",
    SEC_U,
    r"\text{(Joachimsthal) two surfaces meeting along a curve at a constant angle } \theta \neq 0, "
    r"\pi: \text{ if the curve is a line of curvature of one } (\mathbf{n}_1' = "
    r"-\kappa_1\mathbf{t}), \text{ then } \mathbf{n}_2' \parallel \mathbf{t}: "
    r"\text{ it is one of the other; a film meeting a sliding plane or sphere (every curve a line "
    r"of curvature) at a right angle has its boundary along a principal direction}",
    assumptions="a frame along the curve: t = e1, n1 = e3, n2 = cos(theta) e3 + sin(theta) e2 "
    "(both normals orthogonal to t); n2' = (u, v, w) unknown, constrained by |n2| = 1 (n2 . n2' = "
    "0) and the constant angle (n1 . n2)' = n1' . n2 + n1 . n2' = 0 with n1' = -kappa1 t; "
    "sin(theta) != 0; the solution is unique",
)
def _():
    th, k1 = sp.symbols("theta kappa_1", real=True)
    u, v, w = sp.symbols("u v w", real=True)
    t, n1 = sp.Matrix([1, 0, 0]), sp.Matrix([0, 0, 1])
    n2 = sp.Matrix([0, sp.sin(th), sp.cos(th)])
    dn1, dn2 = -k1 * t, sp.Matrix([u, v, w])
    # the two conditions are linear in (v, w) (u, along t, is free): A (v, w) = b
    A, b = sp.linear_eq_to_matrix([n2.dot(dn2), dn1.dot(n2) + n1.dot(dn2)], [v, w])
    # with sin(theta) != 0, A is invertible (det A = sin theta) and b = 0: the only solution is v =
    # w = 0
    return identity(
        eq(A.det(), sp.sin(th)), eq(b, sp.zeros(2, 1)), eq(A.adjugate() * b, sp.zeros(2, 1))
    )


@claim(
    "9-is-3",
    "(9), (3)",
    SEC_U,
    r"\text{(9) } a_{12}=0,\ \tfrac12(a_{11}-a_{22}) = D \text{ is exactly (3): on the principal "
    r"net of a linear Weingarten surface } a_{12}=0 \text{ and } a_{11}-a_{22} "
    r"\text{ does not vary } (\partial/\partial\kappa_I = 0), \text{ so } D = "
    r"\mp\frac{SL}{T^2-2Sp}",
    assumptions="the (9) side is unloaded-9 (a12 = 0 makes grad(a11 - a22) = 0 by the springs' "
    "equilibrium); the (3) side: a11, a22 of (3) depend on the surface only through kappa_I "
    "(kappa_II = kappa_II(kappa_I) by (2)); (2S kI + T), (2S kII + T) of the same sign (P > 0); "
    "kI != kII",
)
def _():
    L, S, T, kI, p = cv.L, cv.S, cv.T, cv.kI, cv.p  # the conventions' symbols, not this module's T

    diff = on_lw(a11_lw() - a22_lw())
    return identity(eq(sp.diff(diff, kI), 0), eq(diff / 2, -S * L / (T**2 - 2 * S * p)))
