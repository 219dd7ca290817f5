"""Appendix B (strain energy including bending, (B5)-(B11)), Appendix D (linear Weingarten
surface by minimisation, (D1)-(D4)), Appendix E (Willmore) and Appendix F (integral of K).

Derivatives with respect to a_ab and b_ab treat the four components as independent and
then set a_21 = a_12, b_21 = b_12 (the paper's convention before (B7)).
"""

from __future__ import annotations

import sympy as sp

from derivations import generic
from derivations.claims import Evidence, eq, erratum, identity
from derivations.conventions import LEVI, THETA, fun, p, sym_matrix, th1, th2
from derivations.prove import at_generic_point, is_zero_trig
from derivations.registry import claim
from derivations.surface import Surface

R2 = range(2)
SB, SD, SE, SF = "Appendix B", "Appendix D", "Appendix E", "Appendix F"

a11, a12, a21, a22 = sp.symbols("a11 a12 a21 a22", real=True)
b11, b12, b21, b22 = sp.symbols("b11 b12 b21 b22", real=True)
A4 = sp.Matrix([[a11, a12], [a21, a22]])
B4 = sp.Matrix([[b11, b12], [b21, b22]])
SYM = {a21: a12, b21: b12}
det4 = a11 * a22 - a12 * a21
ainv4 = A4.adjugate() / det4
T, S = sp.symbols("T S", real=True)


def sym(e):
    return e.subs(SYM) if hasattr(e, "subs") else e


def da(expr):
    """Matrix of d expr / d a_ab (four components independent), symmetrised afterwards."""
    return sp.Matrix(2, 2, lambda i, j: sym(sp.diff(expr, A4[i, j])))


def db(expr):
    return sp.Matrix(2, 2, lambda i, j: sym(sp.diff(expr, B4[i, j])))


def forms_sym():
    A = sym(A4)
    Bm = sym(B4)
    return Surface(A, Bm)


# ---------------------------------------------------------------- Appendix B
def _frame_and_gradient():
    """A normalised frame a_1 = (p1, 0, 0), a_2 = (q1, q2, 0) (rotation-covariant identities lose
    nothing), generic velocity derivatives v_,1, v_,2 (3-vectors), grad v = a^g (x) v_,g as a 3 x 3
    matrix, J = I - nn, the surface permutation tensor E = eps_ab a^a (x) a^b (3 x 3) and the
    normal n."""
    p1, q2 = sp.symbols("p1 q2", positive=True)
    q1 = sp.Symbol("q1", real=True)
    a1, a2 = sp.Matrix([p1, 0, 0]), sp.Matrix([q1, q2, 0])
    v1, v2 = sp.Matrix(sp.symbols("u1:4", real=True)), sp.Matrix(sp.symbols("w1:4", real=True))
    base, dv = [a1, a2], [v1, v2]
    am = sp.Matrix(2, 2, lambda i, j: base[i].dot(base[j]))
    ai = am.adjugate() / am.det()
    up = [ai[i, 0] * a1 + ai[i, 1] * a2 for i in R2]
    n = sp.Matrix([0, 0, 1])
    J = sp.eye(3) - n * n.T
    gv = sum((up[g] * dv[g].T for g in R2), sp.zeros(3, 3))
    sq = sp.sqrt(am.det())
    E = sum((LEVI[i, j] * sq * up[i] * up[j].T for i in R2 for j in R2), sp.zeros(3, 3))
    return base, up, dv, gv, J, E, n


@claim(
    "B-strain-rate",
    "Appendix B",
    SB,
    r"\Upsilon_{\alpha\beta} = \mathbf{a}_\alpha\cdot\Upsilon\cdot\mathbf{a}_\beta = "
    r"\tfrac12\frac{\partial a_{\alpha\beta}}{\partial t},\ \Upsilon = "
    r"\tfrac12(\nabla\mathbf{v}\cdot\mathbf{J}+(\nabla\mathbf{v}\cdot\mathbf{J})^T),\ \mathbf{J} = "
    r"\mathbf{I}-\mathbf{nn}",
    assumptions="any base vectors a_1, a_2 (rotated, without loss of generality, to a_1 = (p1, 0, "
    "0), a_2 = (q1, q2, 0)) and any velocity gradients v_{,1}, v_{,2} (da_a/dt = v_{,a}); grad v "
    "= a^g (x) v_{,g}",
)
def _():
    base, up, dv, gv, J, E, n = _frame_and_gradient()
    Ups = (gv * J + (gv * J).T) / 2
    t = sp.Symbol("t")
    res = [
        (base[i].T * Ups * base[j])[0, 0]
        - sp.diff((base[i] + t * dv[i]).dot(base[j] + t * dv[j]), t).subs(t, 0) / 2
        for i in R2
        for j in R2
    ]
    return identity(*res)


@claim(
    "B-velocity-gradient-decomposition",
    "Appendix B, before (B1)",
    SB,
    r"\nabla\mathbf{v} = \nabla\mathbf{v}\cdot\mathbf{J}+\nabla\mathbf{v}\cdot\mathbf{nn} = "
    r"\Upsilon+\Omega\boldsymbol\epsilon+\mathbf{Nn}:\ \text{the antisymmetric part of } "
    r"\nabla\mathbf{v}\cdot\mathbf{J} \text{ is a multiple } \Omega \text{ of } "
    r"\boldsymbol\epsilon,\ \Omega = \tfrac12\boldsymbol\epsilon:\nabla\mathbf{v},\ \mathbf{N} = "
    r"\nabla\mathbf{v}\cdot\mathbf{n}",
    assumptions="any base vectors (normalised frame) and any velocity derivatives v_,a; eps = "
    "eps_ab a^a a^b with eps_12 = sqrt(a); Upsilon the symmetric part of grad v . J (claim "
    "B-strain-rate)",
)
def _():
    base, up, dv, gv, J, E, n = _frame_and_gradient()
    W = gv * J
    Ups = (W + W.T) / 2
    Omega = sum(E[i, j] * gv[i, j] for i in range(3) for j in range(3)) / 2
    Nv = gv * n
    return identity(
        eq((W - W.T) / 2, Omega * E),
        eq(Ups + Omega * E + Nv * n.T, gv),
        eq(sum(E[i, j] * E[i, j] for i in range(3) for j in range(3)), 2),
    )


@claim(
    "B-moment-interchange",
    "Appendix B, (B1)-(B5)",
    SB,
    r"\mathbf{m}:(\mathbf{b}\cdot\mathbf{X}) = (\mathbf{b}\cdot\mathbf{m}):\mathbf{X} "
    r"\text{ for a symmetric } \mathbf{b} \text{ and any } \mathbf{m},\ \mathbf{X}\ (\mathbf{X} = "
    r"\boldsymbol\epsilon,\ \Upsilon):\ m^{\alpha\beta}b_\alpha^{\ \lambda}X_{\lambda\beta} = "
    r"b^\lambda_{\ \eta}m^{\eta\beta}X_{\lambda\beta}",
    assumptions="any metric a_ab (positive definite), b_ab symmetric, m^ab and X_ab any "
    "components; b_a^l = b_ag a^gl, b^l_h = a^lg b_gh",
)
def _():
    Sf = Surface(sym_matrix("a"), sym_matrix("b"))
    m = sp.Matrix(2, 2, sp.symbols("m11 m12 m21 m22"))
    X = sp.Matrix(2, 2, sp.symbols("x11 x12 x21 x22"))
    ddot = lambda A, B: sum(A[i, j] * B[i, j] for i in R2 for j in R2)  # noqa: E731
    low_up, up_low = Sf.b * Sf.a_inv, Sf.a_inv * Sf.b  # b_a^l, b^l_h
    general = eq(ddot(m, low_up * X), ddot(up_low * m, X))
    with_eps = eq(ddot(m, low_up * Sf.eps_lower), ddot(up_low * m, Sf.eps_lower))
    return identity(general, with_eps)


@claim(
    "B1-regrouping",
    "(B1), (B5)",
    SB,
    r"\boldsymbol\sigma:(\Upsilon+\Omega\boldsymbol\epsilon)"
    r"+\mathbf{m}:(\boldsymbol\beta-\mathbf{b}\cdot\Upsilon"
    r"+\Omega\,\mathbf{b}\cdot\boldsymbol\epsilon)"
    r" = (\boldsymbol\sigma-\mathbf{b}\cdot\mathbf{m}):\Upsilon+\Omega(\boldsymbol\sigma+"
    r"\mathbf{b}\cdot\mathbf{m}):\boldsymbol\epsilon+\mathbf{m}:\boldsymbol\beta",
    assumptions="the tangential parts of sigma : grad v + m : grad N with grad v . J = Upsilon + "
    "Omega eps and grad N = beta - b . (Upsilon - Omega eps) (the form of beta before (B1)); "
    "components in any metric, sigma and m not necessarily symmetric; the product rule P = (div "
    "sigma + p).v + sigma : grad v + (div m + C).N + m : grad N is the divergence of (B1)'s "
    "integrand",
)
def _():
    Sf = Surface(sym_matrix("a"), sym_matrix("b"))
    sig = sp.Matrix(2, 2, sp.symbols("s11 s12 s21 s22"))
    m = sp.Matrix(2, 2, sp.symbols("m11 m12 m21 m22"))
    Ups, beta = sym_matrix("u"), sp.Matrix(2, 2, sp.symbols("c11 c12 c21 c22"))
    Om = sp.Symbol("Omega")
    ddot = lambda A, B: sum(A[i, j] * B[i, j] for i in R2 for j in R2)  # noqa: E731
    eps = Sf.eps_lower
    low_up, up_low = Sf.b * Sf.a_inv, Sf.a_inv * Sf.b
    bX = lambda X: low_up * X  # (b . X)_ab = b_a^l X_lb  # noqa: E731
    lhs = ddot(sig, Ups + Om * eps) + ddot(m, beta - bX(Ups) + Om * bX(eps))
    rhs = ddot(sig - up_low * m, Ups) + Om * ddot(sig + up_low * m, eps) + ddot(m, beta)
    return identity(eq(lhs, rhs))


@claim(
    "B-normal-rate",
    "Appendix B",
    SB,
    r"\mathbf{N} = -\frac{\partial\mathbf{n}}{\partial t} = \nabla\mathbf{v}\cdot\mathbf{n} = "
    r"\mathbf{b}\cdot\mathbf{v}+\nabla v,\ \mathbf{N}\cdot\mathbf{n}=0",
    assumptions="generic surface r(theta) moving with a generic velocity field v = v^b a_b + v n "
    "(the surface at time t is r + t v); at t = 0",
)
def _():
    Sg = generic.position()
    vt = generic.vector_field("v")
    vn = fun("vn")
    n = Sg.normal
    V = sum((vt[b] * Sg.base[b] for b in R2), sp.zeros(3, 1)) + vn * n
    t = sp.Symbol("t")
    moved = [Sg.base[al] + t * V.diff(THETA[al]) for al in R2]
    Nt = moved[0].cross(moved[1])
    nt = Nt / sp.sqrt(Nt.dot(Nt))
    dndt = nt.diff(t).subs(t, 0)
    up = Sg.contravariant_base
    gradv_n = sum((up[al] * V.diff(THETA[al]).dot(n) for al in R2), sp.zeros(3, 1))
    bv_grad = sum(
        (up[al] * (sum(Sg.b[al, be] * vt[be] for be in R2) + sp.diff(vn, THETA[al])) for al in R2),
        sp.zeros(3, 1),
    )
    return identity(-dndt - gradv_n, gradv_n - bv_grad, gradv_n.dot(n), pointwise=True)


@claim(
    "B5-power",
    "(B5)",
    SB,
    r"P = \boldsymbol\sigma:\Upsilon+\mathbf{m}:(\boldsymbol\beta-\mathbf{b}\cdot\Upsilon) = "
    r"(\boldsymbol\sigma-\mathbf{b}\cdot\mathbf{m}):\Upsilon+\mathbf{m}:\boldsymbol\beta = "
    r"\tfrac12\frac{\partial a_{\alpha\beta}}{\partial t}(\sigma^{\alpha\beta}-b^\alpha_\eta "
    r"m^{\eta\beta})+m^{\alpha\beta}\frac{\partial b_{\alpha\beta}}{\partial t}",
    assumptions="components in any metric; sigma and m not necessarily symmetric; Upsilon_ab = "
    "da_ab/dt / 2, beta_ab = db_ab/dt",
)
def _():
    Sf = Surface(sym_matrix("a"), sym_matrix("b"))
    sig = sp.Matrix(2, 2, sp.symbols("s11 s12 s21 s22"))
    m = sp.Matrix(2, 2, sp.symbols("m11 m12 m21 m22"))
    adot, bdot = sym_matrix("ad"), sym_matrix("bd")
    Ups, beta = adot / 2, bdot
    bm = Sf.b_mixed  # b^a_h
    b_low_up = Sf.b * Sf.a_inv  # b_a^h
    ddot = lambda X, Y: sum(X[i, j] * Y[i, j] for i in R2 for j in R2)  # noqa: E731
    bUps = b_low_up * Ups  # (b . Upsilon)_ab = b_a^h Upsilon_hb
    bm_m = bm * m  # (b . m)^ab = b^a_h m^hb
    lhs = ddot(sig, Ups) + ddot(m, beta - bUps)
    mid = ddot(sig - bm_m, Ups) + ddot(m, beta)
    return identity(lhs - mid)


@claim(
    "B6-symmetric-derivative",
    "(B6)",
    SB,
    r"\phi \text{ written symmetric in } a_{12}=a_{21}: \frac{1}{\sqrt a}\frac{\partial(\phi\sqrt "
    r"a)}{\partial a_{\alpha\beta}}+\frac{1}{\sqrt a}\frac{\partial(\phi\sqrt a)}{\partial "
    r"a_{\beta\alpha}} = \frac{2}{\sqrt a}\frac{\partial(\phi\sqrt a)}{\partial a_{\alpha\beta}}",
    assumptions="phi any function of a_11, a_22 and the "
    "symmetric combinations a_12 + a_21, a_12 a_21",
)
def _():
    g = sp.Function("g")
    ph = g(a11, a12 + a21, a12 * a21, a22)
    e = ph * sp.sqrt(det4)
    return identity(eq(sym(sp.diff(e, a12)), sym(sp.diff(e, a21))))


@claim(
    "B7-det-derivative",
    "(B7)",
    SB,
    r"\frac{\partial a}{\partial a_{\alpha\beta}} = "
    r"a\,a^{\alpha\beta},\ a = a_{11}a_{22}-a_{12}a_{21}",
    assumptions="four independent components; compared "
    "once a_21 = a_12 (the paper's a^12 = -a_21/a)",
)
def _():
    return identity(
        *[eq(sym(sp.diff(det4, A4[i, j])), sym(det4 * ainv4[i, j])) for i in R2 for j in R2]
    )


@claim(
    "B8-inverse-derivative",
    "(B8)",
    SB,
    r"\frac{\partial a^{\lambda\mu}}{\partial a_{\alpha\beta}} = "
    r"-a^{\alpha\beta}\epsilon^{\lambda\xi}\epsilon^{\mu\zeta}a_{\xi\zeta}+"
    r"\epsilon^{\lambda\alpha}\epsilon^{\mu\beta} = -a^{\mu\alpha}a^{\beta\lambda}",
    assumptions="a^lm = eps^lx eps^mz a_xz with eps^12 = 1/sqrt(a); four independent components",
)
def _():
    inv = sp.Matrix(
        2, 2, lambda l, m: sum(LEVI[l, x] * LEVI[m, z] * A4[x, z] for x in R2 for z in R2) / det4
    )
    res = []
    for l in R2:
        for m in R2:
            for al in R2:
                for be in R2:
                    d = sp.diff(inv[l, m], A4[al, be])
                    mid = -ainv4[al, be] * inv[l, m] + LEVI[l, al] * LEVI[m, be] / det4
                    res += [sym(d - mid), sym(d + ainv4[m, al] * ainv4[be, l])]
    return identity(*res)


@claim(
    "B10-stress-from-energy",
    "(B4), (B6), (B10)",
    SB,
    r"(\sigma^{\alpha\beta}+b^\alpha_\eta m^{\eta\beta})\epsilon_{\alpha\beta} = 0 "
    r"\text{ and (B6) } \Rightarrow \sigma^{\alpha\beta}-b^\beta_\eta m^{\eta\alpha} = "
    r"2\frac{\partial\phi}{\partial a_{\alpha\beta}}+\phi a^{\alpha\beta}",
    assumptions="any (non-symmetric) sigma, m and b^a_h m^hb = X^ab, R = 2 dphi/da + phi a^ab "
    "symmetric: sigma is unknown, the symmetric-part relation (B6) and the antisymmetric-part "
    "relation (B4) are solved for it (four linear equations), and the one solution is sigma^ab = "
    "R^ab + X^ba, i.e. (B10)",
)
def _():

    X = sp.Matrix(2, 2, sp.symbols("x11 x12 x21 x22"))
    Rm = sym_matrix("r")
    s = sp.symbols("s11 s12 s21 s22")
    sig = sp.Matrix(2, 2, s)
    b6 = (sig - X + (sig - X).T) / 2 - Rm  # (B6): (sigma - X)_sym = R
    b4 = (sig + X) - (sig + X).T  # (B4): (sigma + X) symmetric
    sol = sp.solve([b6[0, 0], b6[0, 1], b6[1, 1], b4[0, 1]], s, dict=True)
    if len(sol) != 1:
        return Evidence(
            "unproven", "symbolic", f"(B6) and (B4) have {len(sol)} solutions for sigma"
        )
    sym_part = eq(sig.subs(sol[0]), Rm + X.T)  # the only solution is (B10)
    # and R = 2 dphi/da + phi a^ab equals (2/sqrt a) d(phi sqrt a)/d a for a generic phi
    g = sp.Function("phi")
    ph = g(a11, a12 + a21, a12 * a21, a22)
    r2 = [
        sym(
            2 / sp.sqrt(det4) * sp.diff(ph * sp.sqrt(det4), A4[i, j])
            - (2 * sp.diff(ph, A4[i, j]) + ph * ainv4[i, j])
        )
        for i in R2
        for j in R2
    ]
    return identity(sym_part, *r2)


@claim(
    "B11-shear-force",
    "(B4), (B11)",
    SB,
    r"\mathbf{C} = 0:\ m^{\alpha\beta}|_\alpha+\sigma^\beta+C^\beta "
    r"= 0 \Rightarrow \sigma^\beta = -m^{\alpha\beta}|_\alpha",
    assumptions="generic metric, generic m^ab(theta), sigma^b unknown: the first equation of (B4) "
    "with C = 0 is solved for sigma^b (not written down as the answer), and the solution compared "
    "with (B11)",
)
def _():
    Sf = generic.forms()
    m = sp.Matrix(2, 2, lambda i, j: fun(f"m{i + 1}{j + 1}"))
    div = Sf.divergence_up(m)
    sig_b = sp.symbols("sigma1 sigma2")
    C = [0, 0]
    b4 = [div[be] + sig_b[be] + C[be] for be in R2]  # (B4), first equation
    sol = sp.solve(b4, sig_b, dict=True)
    if len(sol) != 1:
        return Evidence(
            "unproven", "symbolic", f"(B4) with C = 0 has {len(sol)} solutions for sigma^b"
        )
    return identity(*[eq(sol[0][sig_b[be]], -div[be]) for be in R2])


# ---------------------------------------------------------------- Appendix D
def phi_D():
    return T + S * sum(ainv4[i, j] * B4[i, j] for i in R2 for j in R2)


@claim(
    "D-moment",
    "(B9), (D1)",
    SD,
    r"\phi = T+2SH = T+Sa^{\lambda\mu}b_{\lambda\mu}:\ m^{\alpha\beta} = "
    r"\frac{\partial\phi}{\partial b_{\alpha\beta}} = Sa^{\alpha\beta},\ \sigma^\beta = "
    r"-m^{\alpha\beta}|_\alpha = 0",
    assumptions="T, S constants; second part on a generic metric",
)
def _():
    r1 = db(phi_D()) - S * sym(ainv4)
    Sf = generic.forms()
    return identity(r1, *Sf.divergence_up(S * Sf.a_inv))


@claim(
    "D-energy-metric-derivative",
    "(B8), (D2)",
    SD,
    r"\frac{\partial\phi}{\partial a_{\alpha\beta}} = S\frac{\partial a^{\lambda\mu}}{\partial "
    r"a_{\alpha\beta}}b_{\lambda\mu} = "
    r"-Sa^{\mu\alpha}a^{\beta\lambda}b_{\lambda\mu} = -Sb^{\alpha\beta}",
)
def _():
    Sf = forms_sym()
    return identity(da(phi_D()) + S * Sf.b_upper)


@claim(
    "D2-stress",
    "(D2)",
    SD,
    r"\sigma^{\alpha\beta} = 2\frac{\partial\phi}{\partial a_{\alpha\beta}}+\phi "
    r"a^{\alpha\beta}+b^\beta_\eta m^{\eta\alpha} = (T+2SH)a^{\alpha\beta}-Sb^{\alpha\beta} = "
    r"Ta^{\alpha\beta}+S\epsilon^{\alpha\lambda}\epsilon^{\beta\mu}b_{\lambda\mu}",
    assumptions="(B10) with m^ab = S a^ab",
)
def _():
    Sf = forms_sym()
    m = S * Sf.a_inv
    sig = 2 * da(phi_D()) + sym(phi_D()) * Sf.a_inv + (Sf.b_mixed * m).T
    return identity(
        sig - ((T + 2 * S * Sf.H) * Sf.a_inv - S * Sf.b_upper),
        sig - (T * Sf.a_inv + S * Sf.eps_eps_b()),
    )


#: the arguments of the Appendix D forms
D_ARGS = {
    "kI": sp.Symbol("kappa_I", real=True),
    "kII": sp.Symbol("kappa_II", real=True),  # = conventions' kI, kII
    "H": sp.Symbol("H", real=True),
    "K": sp.Symbol("K", real=True),
    "R": sp.Symbol("R", positive=True),
}


def principal_stresses_form(kI, kII):
    """(sigma_I, sigma_II) = (T + S kappa_II, T + S kappa_I) of (D3): exported as
    appD_principal_stresses."""
    return [T + S * kII, T + S * kI]


def linear_weingarten_residual_form(H, K):
    """2TH + 2SK + p of (2), (D4): exported as linear_weingarten_residual."""
    return 2 * T * H + 2 * S * K + p


def sphere_pressure_form(R):
    """The pressure holding a sphere of radius R under (D4), outward normal (H = -1/R, K = 1/R^2):
    2T/R - 2S/R^2, as 2 (R T - S)/R^2 (one subtraction)."""
    return 2 * (R * T - S) / R**2


@claim(
    "D3-principal-stresses",
    "(D3)",
    SD,
    r"\sigma_I = T+S\kappa_{II},\ \sigma_{II} = "
    r"T+S\kappa_I,\ \text{in the principal curvature directions}",
    assumptions="the mixed tensor of (D2) acting on the direction of a root kappa of |b - kappa a| "
    "= 0 returns (T + S(2H - kappa)) times it, up to a multiple of det(b - kappa a)",
)
def _():
    Sf = Surface(sym_matrix("a"), sym_matrix("b"))
    mixed = (T * Sf.a_inv + S * Sf.eps_eps_b()) * Sf.a
    kap = sp.Symbol("kappa")
    d = Sf.principal_direction(kap)
    detM = (Sf.b - kap * Sf.a).det()
    # with kap = kappa_I the other root is 2H - kappa_I = kappa_II: T + S(2H - kap) is sigma_I of
    # the form
    kI_, kII_ = D_ARGS["kI"], D_ARGS["kII"]
    form = principal_stresses_form(kI_, kII_)
    sig_I = (T + S * (2 * Sf.H - kap)).subs(kap, kI_) - form[0].subs(kII_, 2 * Sf.H - kI_)
    sig_II = (T + S * (2 * Sf.H - kap)).subs(kap, kII_) - form[1].subs(kI_, 2 * Sf.H - kII_)
    return identity(
        mixed * d - (T + S * (2 * Sf.H - kap)) * d + S * Sf.a_inv * sp.Matrix([0, detM]),
        sig_I,
        sig_II,
        proves={"appD_principal_stresses": form},
    )


@claim(
    "D-mean-product",
    "(D3)",
    SD,
    r"M = T+SH,\ P = \sigma_I\sigma_{II} = "
    r"T^2+TS(\kappa_I+\kappa_{II})+S^2\kappa_I\kappa_{II} = T^2+2TSH+S^2K",
    assumptions="M and P computed directly from the stress (D2)",
)
def _():
    Sf = Surface(sym_matrix("a"), sym_matrix("b"))
    sig = T * Sf.a_inv + S * Sf.eps_eps_b()
    mixed = sig * Sf.a
    return identity(
        mixed.trace() / 2 - (T + S * Sf.H), mixed.det() - (T**2 + 2 * T * S * Sf.H + S**2 * Sf.K)
    )


@claim(
    "D-tangential-equilibrium",
    "(D2), (A12)",
    SD,
    r"\sigma^{\alpha\beta}|_\alpha = 0 \text{ for (D2) with constant } T, S",
    assumptions="generic surface r(theta): the divergence of "
    "T a^ab vanishes and that of eps eps b is Codazzi",
)
def _():
    Sg = generic.position()
    return identity(*Sg.divergence_up(T * Sg.a_inv + S * Sg.eps_eps_b()), pointwise=True)


@claim("D4-normal-equilibrium", "(D4)", SD, r"-p = \sigma^{\alpha\beta}b_{\alpha\beta} = 2TH+2SK")
def _():
    Sf = Surface(sym_matrix("a"), sym_matrix("b"))
    sig = T * Sf.a_inv + S * Sf.eps_eps_b()
    H_, K_, R_ = D_ARGS["H"], D_ARGS["K"], D_ARGS["R"]
    normal = (
        sum(sig[i, j] * Sf.b[i, j] for i in R2 for j in R2)
        + p
        - linear_weingarten_residual_form(Sf.H, Sf.K)
    )
    # a sphere of radius R with its outward normal: H = -1/R, K = 1/R^2 (conventions) is in
    # equilibrium at
    sphere = linear_weingarten_residual_form(-1 / R_, 1 / R_**2).subs(p, sphere_pressure_form(R_))
    return identity(
        normal,
        sphere,
        proves={
            "linear_weingarten_residual": [linear_weingarten_residual_form(H_, K_)],
            "sphere_pressure": [sphere_pressure_form(R_)],
        },
    )


# ---------------------------------------------------------------- Appendix E
def willmore_fields(Sf):
    """sigma^ab = H^2 a^ab - H b^ab, sigma^b = -H_{,a} a^ab for phi = H^2."""
    H = Sf.H
    sig = H**2 * Sf.a_inv - H * Sf.b_upper
    sv = [-sum(sp.diff(H, THETA[al]) * Sf.a_inv[al, be] for al in R2) for be in R2]
    return sig, sv


@claim(
    "E-willmore-stress",
    "Appendix E, (B8)-(B10)",
    SE,
    r"\phi = H^2:\ m^{\alpha\beta} = Ha^{\alpha\beta},\ \frac{\partial\phi}{\partial "
    r"a_{\alpha\beta}} = -Hb^{\alpha\beta},\ \sigma^{\alpha\beta} = "
    r"-2Hb^{\alpha\beta}+H^2a^{\alpha\beta}+b^\beta_\eta Ha^{\eta\alpha} = "
    r"H^2a^{\alpha\beta}-Hb^{\alpha\beta}",
    assumptions="the printed reference '(D8)' is read as (B8); four independent components",
)
def _():
    H = sum(ainv4[i, j] * B4[i, j] for i in R2 for j in R2) / 2
    ph = H**2
    Sf = forms_sym()
    m = db(ph)
    sig = 2 * da(ph) + sym(ph) * Sf.a_inv + (Sf.b_mixed * m).T
    return identity(
        m - Sf.H * Sf.a_inv,
        da(ph) + Sf.H * Sf.b_upper,
        sig - (Sf.H**2 * Sf.a_inv - Sf.H * Sf.b_upper),
    )


@claim(
    "E-willmore-tangential",
    "Appendix E",
    SE,
    r"\sigma^{\alpha\beta}|_\alpha-\sigma^\alpha b^\beta_\alpha = 0 "
    r"\text{ for the Willmore stresses}",
    assumptions="generic a_ab, b_ab: the residual equals -H times the Codazzi combination "
    "b^ab|_a - 2 a^ab H_{,a} = eps^bm C_m, which vanishes on every surface (A12)",
)
def _():
    Sf = generic.forms()
    sig, sv = willmore_fields(Sf)
    div = Sf.divergence_up(sig)
    bm = Sf.b_mixed
    tang = [div[be] - sum(sv[al] * bm[be, al] for al in R2) for be in R2]
    C = Sf.codazzi()
    codazzi_comb = [sum(Sf.eps_upper[be, m] * C[m] for m in R2) for be in R2]
    return identity(*[tang[be] + Sf.H * codazzi_comb[be] for be in R2])


def clifford_torus():
    """The Clifford torus, tube radius rho = 1 and R = sqrt(2), from its fundamental forms.

    Returns (surface, residuals) where the residuals check the forms against the position
    r = ((R + cos v) cos u, (R + cos v) sin u, sin v): N.N = a, N . r_ij = sqrt(a) b_ij.
    """
    R = sp.sqrt(2)
    u, v = th1, th2
    r = sp.Matrix([(R + sp.cos(v)) * sp.cos(u), (R + sp.cos(v)) * sp.sin(u), sp.sin(v)])
    sqrt_a = R + sp.cos(v)
    a = sp.Matrix([[(R + sp.cos(v)) ** 2, 0], [0, 1]])
    b = sp.Matrix([[-(R + sp.cos(v)) * sp.cos(v), 0], [0, -1]])
    N = r.diff(u).cross(r.diff(v))
    checks = [
        N.dot(N) - sqrt_a**2,
        *[N.dot(r.diff(THETA[i], THETA[j])) - sqrt_a * b[i, j] for i in R2 for j in R2],
        *[r.diff(THETA[i]).dot(r.diff(THETA[j])) - a[i, j] for i in R2 for j in R2],
    ]
    return Surface(a, b, sqrt_a=sqrt_a), checks


@claim(
    "E-willmore-equation",
    "Appendix E",
    SE,
    r"\sigma^{\alpha\beta}b_{\alpha\beta}+\sigma^\alpha|_\alpha = "
    r"-(\nabla^2H+2H(H^2-K)):\ \text{Willmore surface } \nabla^2H+2H(H^2-K) = 0",
    expected="erratum",
    printed=r"\sigma^{\alpha\beta}b_{\alpha\beta}+\sigma^\alpha|_\alpha = "
    r"2H^3+2HK-4H^3-a^{\alpha\beta}H|_{\alpha\beta} = -(a^{\alpha\beta}H|_{\alpha\beta}-2H(H^2-K))"
    r",\ \nabla^2H-2H(H^2-K) = 0",
    corrected=r"2H^3+2HK-4H^3-\nabla^2H = -(\nabla^2H+2H(H^2-K)),\ \text{so the Willmore equation "
    r"is } \nabla^2H+2H(H^2-K) = 0\ (\text{the sign is independent of the orientation of } "
    r"\mathbf{n}, \text{ both terms being odd in } H)",
    assumptions="generic a_ab, b_ab for the identity; the printed equation is refuted on the "
    "Clifford torus (R = sqrt(2) rho, a Willmore surface), where the corrected one holds "
    "identically",
    kind="substantive",
)
def _():
    Sf = generic.forms()
    sig, sv = willmore_fields(Sf)
    H, K = Sf.H, Sf.K
    normal = sum(sig[i, j] * Sf.b[i, j] for i in R2 for j in R2) + Sf.divergence_vector(
        sp.Matrix(sv)
    )
    lapH = Sf.laplacian(H)
    mid = 2 * H**3 + 2 * H * K - 4 * H**3 - lapH
    tor, tor_checks = clifford_torus()
    wt_printed = tor.laplacian(tor.H) - 2 * tor.H * (tor.H**2 - tor.K)
    wt_corrected = tor.laplacian(tor.H) + 2 * tor.H * (tor.H**2 - tor.K)

    if not is_zero_trig([*tor_checks, wt_corrected][0], (th1, th2)) or not all(
        is_zero_trig(x, (th1, th2)) for x in [*tor_checks, wt_corrected]
    ):
        return Evidence(
            "unproven",
            "symbolic",
            "the corrected Willmore equation did not reduce to 0 on the Clifford torus",
        )
    printed = [sp.sympify(normal + (lapH - 2 * H * (H**2 - K))), wt_printed]
    corrected = [normal - mid, normal + (lapH + 2 * H * (H**2 - K))]
    wit = {
        sp.Function(n, real=True): sp.Lambda((th1, th2), e)
        for n, e in (
            ("a11", 2 + th1**2),
            ("a12", th1 * th2 / 3),
            ("a22", 1 + th2**2 / 2),
            ("b11", th2 + 1),
            ("b12", th1 / 2),
            ("b22", 3 - th1 * th2),
        )
    }
    wit.update({th1: sp.Rational(1, 3), th2: sp.Rational(1, 2)})
    return erratum(
        printed,
        corrected,
        wit,
        note="The corrected equation reduces to 0 on the Clifford torus "
        "(sin^2 = 1 - cos^2 by exact polynomial remainder); the printed one does not.",
    )


# ---------------------------------------------------------------- Appendix F
@claim(
    "F-gauss-curvature-energy",
    "Appendix F",
    SF,
    r"\phi = K:\ m^{\alpha\beta} = \epsilon^{\alpha\lambda}\epsilon^{\beta\mu}b_{\lambda\mu},\ "
    r"\frac{\partial\phi}{\partial a_{\alpha\beta}} = aK\frac{\partial(1/a)}{\partial "
    r"a_{\alpha\beta}} = -Ka^{\alpha\beta},\ \sigma^{\alpha\beta} = "
    r"-Ka^{\alpha\beta}+b^\beta_\eta\epsilon^{\eta\lambda}\epsilon^{\alpha\mu}b_{\lambda\mu} = 0",
    assumptions="four independent components; K = det(b)/a "
    "written as (b11 b22 - b12 b21)/(a11 a22 - a12 a21)",
)
def _():
    K = (b11 * b22 - b12 * b21) / det4
    Sf = forms_sym()
    m = db(K)
    sig = 2 * da(K) + sym(K) * Sf.a_inv + (Sf.b_mixed * m).T
    return identity(m - Sf.eps_eps_b(), da(K) + Sf.K * Sf.a_inv, sig)


@claim(
    "F-shear-force",
    "Appendix F, (A12)",
    SF,
    r"\sigma^\beta = -(\epsilon^{\alpha\lambda}\epsilon^{\beta\mu}b_{\lambda\mu})|_\alpha = 0 "
    r"\text{ (Codazzi): minimising } \int K\,dR \text{ gives a shell in equilibrium with no load}",
    assumptions="generic surface r(theta)",
)
def _():
    Sg = generic.position()
    return identity(*Sg.divergence_up(Sg.eps_eps_b()), pointwise=True)


# -------------------------------------------------- Euler-Lagrange equations, derived independently
def _graph():
    """A graph surface (x, y, h(x, y)) with the upward normal: W = sqrt(1 + h_x^2 + h_y^2), H, K,
    the inverse metric and the Laplace-Beltrami operator, for sympy's euler_equations (independent
    of the tensor machinery above)."""
    x, y = sp.symbols("x y", real=True)
    h = sp.Function("h")(x, y)
    hx, hy = h.diff(x), h.diff(y)
    W = sp.sqrt(1 + hx**2 + hy**2)
    E, F, G = 1 + hx**2, hx * hy, 1 + hy**2
    L, M, N = h.diff(x, 2) / W, h.diff(x, y) / W, h.diff(y, 2) / W
    det = E * G - F**2
    H = (E * N - 2 * F * M + G * L) / (2 * det)
    K = (L * N - M**2) / det
    gi = sp.Matrix([[G, -F], [-F, E]]) / det

    def lap(f):
        grad = [f.diff(v) for v in (x, y)]
        return (
            sum(sp.diff(W * sum(gi[i, j] * grad[j] for j in R2), v) for i, v in enumerate((x, y)))
            / W
        )

    return (x, y), h, W, H, K, lap


def _euler_lagrange(density):
    from sympy.calculus.euler import euler_equations

    X, h, *_ = _graph()
    return euler_equations(density, h, list(X))[0].lhs


def _at_point(e):
    """The residual at one point with every derivative of h a free symbol (a generic jet: no frame
    is normalised, the graph coordinates are not covariant), so that normalisation to 0 proves it
    for every h."""

    X, *_ = _graph()
    return at_generic_point(e, X, frame_funcs=())


@claim(
    "D-euler-lagrange",
    "Appendix D, (D4)",
    SD,
    r"\text{minimising } \int_R(T+2SH)\,dR \text{ at fixed volume (the pressure } p "
    r"\text{ the multiplier): the Euler-Lagrange equation is } 2TH+2SK+p = 0",
    assumptions="a graph h(x, y) with the upward normal (H = div(grad h / W)/2); the functional "
    "int (T + 2SH) W dx dy - p int h dx dy; sympy's euler_equations on that density (fourth "
    "derivatives of h cancel); its Euler-Lagrange expression is -(2TH + 2SK + p) per unit plan "
    "area",
)
def _():
    _, h, W, H, K, _ = _graph()
    el = _euler_lagrange((T + 2 * S * H) * W - p * h)
    return identity(eq(_at_point(el), _at_point(-(2 * T * H + 2 * S * K + p))))


@claim(
    "E-euler-lagrange",
    "Appendix E",
    SE,
    r"\text{minimising } \int_R H^2\,dR:\ \text{the Euler-Lagrange equation is } "
    r"\nabla^2H+2H(H^2-K) = 0 \text{ (the corrected sign of E-willmore-equation)}",
    assumptions="a graph h(x, y) with the upward normal; the density H^2 W; nabla^2 the "
    "Laplace-Beltrami operator of the graph's metric; euler_equations' expression equals nabla^2 "
    "H + 2H(H^2 - K) exactly",
)
def _():
    _, h, W, H, K, lap = _graph()
    el = _euler_lagrange(H**2 * W)
    return identity(eq(_at_point(el), _at_point(lap(H) + 2 * H * (H**2 - K))))


@claim(
    "F-null-lagrangian",
    "Appendix F",
    SF,
    r"\int_R K\,dR \text{ has an identically vanishing Euler-Lagrange expression (Gauss-Bonnet): "
    r"every surface is 'automatically in equilibrium'}",
    assumptions="a graph h(x, y); the density K W",
)
def _():
    _, h, W, H, K, _ = _graph()
    el = _euler_lagrange(K * W)
    return identity(eq(_at_point(el), 0))
