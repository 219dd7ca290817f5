"""Appendix A: differential geometry and differentiation on a surface, (A1)-(A15),
and the introduction's geodesic-coordinate remark."""

from __future__ import annotations

import sympy as sp

from derivations import generic
from derivations.claims import Evidence, eq, erratum, identity
from derivations.conventions import THETA, T, fun, sym_matrix, th1, th2, vec_symbols
from derivations.prove import jet
from derivations.registry import claim
from derivations.surface import Surface

SEC = "Appendix A"
R2 = range(2)


def F(name):
    """The undefined-function class used by :func:`conventions.fun` (for witnesses)."""
    return sp.Function(name, real=True)


def lam(expr):
    return sp.Lambda((th1, th2), expr)


# ---------------------------------------------------------------- algebra of a pair of base vectors
def _vectors():
    a1, a2 = vec_symbols("a1_"), vec_symbols("a2_")
    S = Surface(sp.Matrix([[a1.dot(a1), a1.dot(a2)], [a2.dot(a1), a2.dot(a2)]]))
    N = a1.cross(a2)
    S.base = [a1, a2]
    S.N = N
    S.r = True  # base vectors are known (no position needed for algebra)
    return a1, a2, S


@claim(
    "A3-area-sqrt-a",
    "(A3)",
    SEC,
    r"\sqrt{a} = |\mathbf{a}_1\times\mathbf{a}_2| = \sqrt{a_{11}a_{22}-a_{12}^2}",
    assumptions="any two vectors a_1, a_2 in space (Lagrange's identity)",
)
def _():
    a1, a2, S = _vectors()
    return identity(S.N.dot(S.N) - S.det_a)


@claim(
    "A5-dual-basis",
    "(A5)",
    SEC,
    r"\mathbf{a}_\beta\cdot\mathbf{a}^\alpha = \delta^\alpha_\beta \text{ with } \mathbf{a}^\alpha "
    r"= a^{\alpha\beta}\mathbf{a}_\beta",
    assumptions="independent a_1, a_2",
)
def _():
    a1, a2, S = _vectors()
    up = S.contravariant_base
    return identity(*[S.base[b].dot(up[al]) - (1 if al == b else 0) for al in R2 for b in R2])


@claim(
    "A6-eps-delta",
    "(A6)",
    SEC,
    r"\epsilon_{\alpha\beta}\epsilon^{\lambda\mu} = \delta^\lambda_\alpha\delta^\mu_\beta - "
    r"\delta^\mu_\alpha\delta^\lambda_\beta",
)
def _():
    S = Surface(sym_matrix("a"))
    el, eu = S.eps_lower, S.eps_upper
    d = lambda i, j: 1 if i == j else 0  # noqa: E731
    return identity(
        *[
            eq(el[al, be] * eu[l, m], d(l, al) * d(m, be) - d(m, al) * d(l, be))
            for al in R2
            for be in R2
            for l in R2
            for m in R2
        ]
    )


@claim(
    "A6-eps-eps-metric",
    "(A6)",
    SEC,
    r"\epsilon_{\alpha\beta}\epsilon_{\lambda\mu} = a_{\alpha\lambda}a_{\beta\mu} - "
    r"a_{\alpha\mu}a_{\beta\lambda}",
    expected="erratum",
    printed=r"\epsilon_{\alpha\beta}\epsilon^{\lambda\mu} = a_{\alpha\lambda}a_{\beta\mu} - "
    r"a_{\alpha\mu}a_{\beta\lambda}",
    corrected=r"\epsilon_{\alpha\beta}\epsilon_{\lambda\mu} = a_{\alpha\lambda}a_{\beta\mu} - "
    r"a_{\alpha\mu}a_{\beta\lambda}\quad(\text{both } \epsilon \text{ covariant; with } "
    r"\epsilon^{\lambda\mu} \text{ the right side is }\delta\delta-\delta\delta)",
    assumptions="any metric a_ab",
    kind="notation",
)
def _():
    A = sym_matrix("a")
    S = Surface(A)
    el, eu = S.eps_lower, S.eps_upper
    rhs = lambda al, be, l, m: A[al, l] * A[be, m] - A[al, m] * A[be, l]  # noqa: E731
    idx = [(al, be, l, m) for al in R2 for be in R2 for l in R2 for m in R2]
    printed = [el[i[0], i[1]] * eu[i[2], i[3]] - rhs(*i) for i in idx]
    corrected = [eq(el[i[0], i[1]] * el[i[2], i[3]], rhs(*i)) for i in idx]
    a11, a12, a22 = sp.symbols("a11 a12 a22", real=True)
    return erratum(printed, corrected, {a11: 2, a12: sp.Rational(1, 2), a22: 3})


@claim(
    "A6-inverse-metric-eps",
    "(A6)",
    SEC,
    r"a^{\alpha\beta} = a^{\alpha\lambda}a_{\lambda\mu}a^{\beta\mu} = "
    r"\epsilon^{\alpha\lambda}a_{\lambda\mu}\epsilon^{\beta\mu}",
)
def _():
    A = sym_matrix("a")
    S = Surface(A)
    ai, eu = S.a_inv, S.eps_upper
    r1 = ai * A * ai.T - ai
    r2 = eu * A * eu.T - ai
    return identity(r1, r2)


@claim(
    "A6-eps-tensor",
    "(A6)",
    SEC,
    r"\boldsymbol{\epsilon} = \epsilon^{\alpha\beta}\mathbf{a}_\alpha\mathbf{a}_\beta = "
    r"\epsilon_{\alpha\beta}\mathbf{a}^\alpha\mathbf{a}^\beta,\quad \epsilon_{\alpha\beta} = "
    r"(\mathbf{a}_\alpha\times\mathbf{a}_\beta)\cdot\mathbf{n}",
    assumptions="any two independent vectors a_1, a_2; n = a_1 x a_2 / sqrt(a)",
)
def _():
    a1, a2, S = _vectors()
    up = S.contravariant_base
    base = S.base
    n = S.N / S.sqrt_a
    lhs = sum((S.eps_upper[i, j] * base[i] * base[j].T for i in R2 for j in R2), sp.zeros(3, 3))
    rhs = sum((S.eps_lower[i, j] * up[i] * up[j].T for i in R2 for j in R2), sp.zeros(3, 3))
    r2 = [base[i].cross(base[j]).dot(n) - S.eps_lower[i, j] for i in R2 for j in R2]
    return identity(lhs - rhs, *r2)


# --------------------------------------------------------------- Christoffel symbols and b (A7, A8)
@claim(
    "A7-christoffel",
    "(A7)",
    SEC,
    r"\Gamma^\eta_{\alpha\beta} = \mathbf{a}^\eta\cdot\mathbf{a}_{\alpha,\beta}"
    r" = \tfrac{1}{2}a^{\eta\nu}(a_{\nu\alpha,\beta}+a_{\beta\nu,\alpha}-a_{\alpha\beta,\nu})",
    assumptions="generic surface r(theta1, theta2)",
)
def _():
    S = generic.position()
    up = S.contravariant_base
    G = S.christoffel2
    r = S.r
    return identity(
        *[up[e].dot(r.diff(THETA[i], THETA[j])) - G[e][i][j] for e in R2 for i in R2 for j in R2],
        pointwise=True,
    )


@claim(
    "A7-gauss-formula",
    "(A7)",
    SEC,
    r"\mathbf{a}_{\alpha,\beta} = "
    r"\Gamma^\eta_{\alpha\beta}\mathbf{a}_\eta + b_{\alpha\beta}\mathbf{n}",
    assumptions="generic surface r(theta1, theta2)",
)
def _():
    S = generic.position()
    G, r, b = S.christoffel2, S.r, S.b
    n = S.normal
    res = [
        r.diff(THETA[i], THETA[j])
        - sum((G[e][i][j] * S.base[e] for e in R2), sp.zeros(3, 1))
        - b[i, j] * n
        for i in R2
        for j in R2
    ]
    return identity(*res, pointwise=True)


@claim(
    "A7-b-two-forms",
    "(A7)",
    SEC,
    r"b_{\alpha\beta} = b_{\beta\alpha} = \mathbf{n}\cdot\mathbf{a}_{\alpha,\beta} = "
    r"-\mathbf{n}_{,\beta}\cdot\mathbf{a}_\alpha",
    assumptions="generic surface r(theta1, theta2)",
)
def _():
    S = generic.position()
    n = S.normal
    res = [S.b[i, j] + n.diff(THETA[j]).dot(S.base[i]) for i in R2 for j in R2]
    res.append(S.b[0, 1] - S.b[1, 0])
    return identity(*res, pointwise=True)


@claim(
    "A8-weingarten-equations",
    "(A8)",
    SEC,
    r"\mathbf{b} = -\nabla\mathbf{n}:\quad \mathbf{n}_{,\beta} = "
    r"-b^\alpha_\beta\,\mathbf{a}_\alpha",
    assumptions="generic surface r(theta1, theta2)",
)
def _():
    S = generic.position()
    n, bm = S.normal, S.b_mixed
    return identity(
        *[
            n.diff(THETA[be]) + sum((bm[al, be] * S.base[al] for al in R2), sp.zeros(3, 1))
            for be in R2
        ],
        pointwise=True,
    )


def _christoffel_change():
    """The Christoffel symbols under a change of coordinates, at one point theta' = 0: a generic
    metric a_ab(theta) (order-1 jets: the law needs a_ab's first derivatives) and a generic change
    theta(theta') (order-2 jets: the law needs its second derivatives, theta(0) = 0).  Returns
    ([(Gamma'^z_lm, law (the tensor part), inhom (the theta_{,l'm'} part)) for the 8 components],
    the metric's jet coefficients)."""
    u, v = sp.symbols("u v", real=True)
    new = (u, v)

    th_of = [jet(f"t{al + 1}", new, 2, {(0, 0): 0}) for al in R2]
    A_old = sp.Matrix(2, 2, lambda i, j: jet(f"a{min(i, j) + 1}{max(i, j) + 1}", (th1, th2), 1))
    S_old = Surface.from_forms(A_old)
    J = sp.Matrix(2, 2, lambda al, lp: sp.diff(th_of[al], new[lp]))
    # the new metric a'_lm = J^a_l J^b_m a_ab(theta(theta'))
    S_new = Surface.from_forms(
        J.T * A_old.subs({th1: th_of[0], th2: th_of[1]}, simultaneous=True) * J, theta=new
    )
    at0_old, at0 = {th1: 0, th2: 0}, {u: 0, v: 0}
    J0 = J.subs(at0)
    Jinv0 = J0.adjugate() / J0.det()
    G = [[[S_old.christoffel2[e][i][j].subs(at0_old) for j in R2] for i in R2] for e in R2]
    out = []
    for z in R2:
        for lp in R2:
            for mp in R2:
                law = sum(
                    G[e][b][al] * Jinv0[z, e] * J0[al, lp] * J0[b, mp]
                    for e in R2
                    for al in R2
                    for b in R2
                )
                inhom = sum(
                    Jinv0[z, al] * sp.diff(th_of[al], new[lp], new[mp]).subs(at0) for al in R2
                )
                out.append((S_new.christoffel2[z][lp][mp].subs(at0), law, inhom))
    coeffs = sorted({x for x in A_old.free_symbols if x.name.startswith("a")}, key=str)
    return out, coeffs


@claim(
    "A7-christoffel-transformation",
    "(A7)",
    SEC,
    r"\Gamma^{\zeta'}_{\lambda'\mu'} = \Gamma^\eta_{\beta\alpha}\theta^{\zeta'}_{,\eta}"
    r"\theta^\alpha_{,\lambda'}\theta^\beta_{,\mu'} + \theta^{\zeta'}_{,\alpha}"
    r"\theta^\alpha_{,\lambda'\mu'}",
    assumptions="generic metric a_ab(theta) and a generic change of coordinates theta(theta'), "
    "reduced at a generic point: the jets of a_ab up to order 1 and of theta(theta') up to order "
    "2 are free symbols",
)
def _():
    comps, _ = _christoffel_change()
    return identity(*[new - (law + inhom) for new, law, inhom in comps])


@claim(
    "A7-christoffel-rate-tensor",
    "(A7), Appendix A",
    SEC,
    r"\text{if } a_{\alpha\beta} \text{ depends on time, } "
    r"\frac{\partial\Gamma^{\zeta'}_{\lambda'\mu'}}{\partial t} = "
    r"\frac{\partial\Gamma^\eta_{\beta\alpha}}{\partial t}\theta^{\zeta'}_{,\eta}"
    r"\theta^\alpha_{,\lambda'}\theta^\beta_{,\mu'}\ \text{(the components of a tensor: the "
    r"offending } \theta^\alpha_{,\lambda'\mu'} \text{ term is removed)}",
    assumptions="generic order-1 jets c of a_ab at one point moving in time (c + t c'), a generic "
    "time-independent change theta(theta') with order-2 jets; at the point d/dt is the (linear) "
    "derivative along c'. Proven as: Gamma' = law(Gamma) + inhom for every metric "
    "(A7-christoffel-transformation's statement, re-proved here) and inhom has rate 0 (it holds "
    "no metric jet), so rate(Gamma') = law(rate(Gamma))",
)
def _():
    comps, coeffs = _christoffel_change()
    t = sp.Symbol("t", real=True)
    move = {c: c + t * sp.Symbol(c.name + "_t", real=True) for c in coeffs}

    def rate(e):
        moved = sp.sympify(e).subs(move, simultaneous=True)
        return sp.diff(moved, t).subs(t, 0)

    # rate is linear, and law's coefficients (theta's jets) do not move: rate(Gamma') -
    # law(rate(Gamma)) = rate(Gamma' - law(Gamma) - inhom) + rate(inhom) = 0 + 0 by the two
    # statements per component
    res = []
    for new, law, inhom in comps:
        res += [eq(new, law + inhom), eq(rate(inhom), 0)]
    return identity(*res)


@claim(
    "A7-vector-gradient",
    "(A7)",
    SEC,
    r"\nabla\mathbf{v} = \mathbf{a}^\alpha\big((v^\beta|_\alpha - "
    r"v\,b^\beta_\alpha)\mathbf{a}_\beta + (v^\beta b_{\alpha\beta} + v|_\alpha)\mathbf{n}\big)",
    assumptions="generic surface r(theta) and a generic vector field v = v^b a_b + v n",
)
def _():
    S = generic.position()
    vt = generic.vector_field("v")
    vn = fun("vn")
    n = S.normal
    V = sum((vt[b] * S.base[b] for b in R2), sp.zeros(3, 1)) + vn * n
    Dv = S.cov_vector_up(vt)
    bm = S.b_mixed
    res = []
    for al in R2:
        pred = sum(((Dv[b][al] - vn * bm[b, al]) * S.base[b] for b in R2), sp.zeros(3, 1))
        pred += (sum(vt[b] * S.b[al, b] for b in R2) + sp.diff(vn, THETA[al])) * n
        res.append(V.diff(THETA[al]) - pred)
    return identity(*res, pointwise=True)


@claim(
    "A7-metric-compatibility",
    "(A7)",
    SEC,
    r"a_{\alpha\beta}|_\gamma = a^{\alpha\beta}|_\gamma = \epsilon_{\alpha\beta}|_\gamma = "
    r"\epsilon^{\alpha\beta}|_\gamma = 0",
    assumptions="generic metric a_ab(theta)",
    cases=32,
)
def _():
    S = generic.forms()
    res = []
    for Tm, cov in (
        (S.a, S.cov_tensor_down),
        (S.a_inv, S.cov_tensor_up),
        (S.eps_lower, S.cov_tensor_down),
        (S.eps_upper, S.cov_tensor_up),
    ):
        D = cov(Tm)
        res += [D[i][j][g] for i in R2 for j in R2 for g in R2]
    return identity(*res)


# ---------------------------------------------------------------- curvature (A9, A10)
@claim(
    "A9-A10-principal-roots",
    "(A9), (A10)",
    SEC,
    r"|b_{\alpha\beta}-\kappa a_{\alpha\beta}| = a(\kappa^2 - 2H\kappa + K):"
    r"\ \kappa_I\kappa_{II} = K,\ (\kappa_I+\kappa_{II})/2 = H",
    assumptions="any a_ab (positive definite), b_ab",
)
def _():
    kap = sp.Symbol("kappa")
    S = Surface(sym_matrix("a"), sym_matrix("b"))
    M = S.b - kap * S.a
    return identity(M.det() - S.det_a * (kap**2 - 2 * S.H * kap + S.K))


@claim(
    "A9-K-eps-form",
    "(A9)",
    SEC,
    r"K = \frac{b_{11}b_{22}-b_{12}^2}{a_{11}a_{22}-a_{12}^2} = "
    r"\tfrac12\epsilon^{\alpha\lambda}\epsilon^{\beta\mu}b_{\alpha\beta}b_{\lambda\mu}",
)
def _():
    S = Surface(sym_matrix("a"), sym_matrix("b"))
    E = S.eps_upper_pair
    return identity(
        S.K
        - sum(
            E(al, l, be, m) * S.b[al, be] * S.b[l, m]
            for al in R2
            for be in R2
            for l in R2
            for m in R2
        )
        / 2
    )


@claim(
    "A10-H-forms",
    "(A10)",
    SEC,
    r"H = \frac{a_{22}b_{11}+a_{11}b_{22}-2a_{12}b_{12}}{2(a_{11}a_{22}-a_{12}^2)} = \tfrac12 "
    r"a^{\alpha\beta}b_{\alpha\beta} = \tfrac12 b^\alpha_\alpha",
)
def _():
    S = Surface(sym_matrix("a"), sym_matrix("b"))
    t1 = sum(S.a_inv[i, j] * S.b[i, j] for i in R2 for j in R2) / 2
    return identity(S.H - t1, S.H - S.b_mixed.trace() / 2)


@claim(
    "A-principal-directions-orthogonal",
    "(A9)",
    SEC,
    r"\text{the principal directions } d\theta_I, d\theta_{II} \text{ satisfy } "
    r"a_{\alpha\beta}\,d\theta_I^\alpha d\theta_{II}^\beta = 0",
    assumptions="kappa_I != kappa_II (away from umbilics); the residual is symmetric in (kappa_I, "
    "kappa_II) and is rewritten exactly through kappa_I + kappa_II = 2H and kappa_I kappa_II = K",
)
def _():
    from sympy.polys.polyfuncs import symmetrize

    S = Surface(sym_matrix("a"), sym_matrix("b"))
    k1, k2 = sp.symbols("k1 k2")
    d1, d2 = S.principal_direction(k1), S.principal_direction(k2)
    res = sp.expand((d1.T * S.a * d2)[0, 0])
    sym, rem, defs = (
        *symmetrize(res, [k1, k2], formal=True)[:2],
        symmetrize(res, [k1, k2], formal=True)[2],
    )
    if rem != 0:
        return Evidence("unproven", "symbolic", "residual is not symmetric in the two roots")
    s1, s2 = defs[0][0], defs[1][0]
    return identity(sym.subs({s1: 2 * S.H, s2: S.K}))


@claim(
    "A-contravariant-base-derivative",
    "(A11)",
    SEC,
    r"\mathbf{a}^\beta_{,\alpha} = "
    r"-\Gamma^\beta_{\eta\alpha}\mathbf{a}^\eta + b^\beta_\alpha\mathbf{n}",
    assumptions="generic surface r(theta)",
)
def _():
    S = generic.position()
    up, G, bm, n = S.contravariant_base, S.christoffel2, S.b_mixed, S.normal
    return identity(
        *[
            up[be].diff(THETA[al])
            + sum((G[be][e][al] * up[e] for e in R2), sp.zeros(3, 1))
            - bm[be, al] * n
            for be in R2
            for al in R2
        ],
        pointwise=True,
    )


@claim(
    "A11-eps-grad-grad",
    "(A11)",
    SEC,
    r"\boldsymbol\epsilon:\nabla\nabla\mathbf{Q} = \epsilon^{\lambda\mu}(-\Gamma^\beta_{\mu\lambda}"
    r"\mathbf{Q}_{,\beta}+\mathbf{Q}_{,\lambda\mu}) = 0",
    assumptions="generic surface r(theta) and a generic "
    "scalar field Q and vector field Q (componentwise)",
)
def _():
    S = generic.position()
    Q = fun("Q")
    up = S.contravariant_base
    grad = sum((up[b] * sp.diff(Q, THETA[b]) for b in R2), sp.zeros(3, 1))
    # (a_lambda a_mu) : (a^alpha (grad Q)_{,alpha}) = a_mu . (grad Q)_{,lambda}
    val = sum(S.eps_upper[l, m] * S.base[m].dot(grad.diff(THETA[l])) for l in R2 for m in R2)
    return identity(val, pointwise=True)


@claim(
    "A12-codazzi-generic",
    "(A11), (A12)",
    SEC,
    r"0 = \epsilon^{\alpha\beta}b_{\alpha\zeta}|_\beta "
    r"\quad\text{(Peterson-Mainardi-Codazzi) on every surface}",
    assumptions="generic surface r(theta1, theta2), b_ab = n . a_{a,b}",
)
def _():
    S = generic.position()
    return identity(*S.codazzi(), pointwise=True)


@claim(
    "A12-codazzi-two-forms",
    "(A12)",
    SEC,
    r"\epsilon^{\alpha\beta}(b_{\alpha\zeta,\beta}-b_{\eta\zeta}\Gamma^\eta_{\alpha\beta}"
    r"-b_{\alpha\eta}\Gamma^\eta_{\zeta\beta})"
    r" = \epsilon^{\alpha\beta}(b_{\alpha\zeta,\beta}-b_{\alpha\eta}\Gamma^\eta_{\zeta\beta})",
    assumptions="generic a_ab, b_ab (the middle term vanishes by the symmetry of Gamma)",
)
def _():
    S = generic.forms()
    G, b, e = S.christoffel2, S.b, S.eps_upper
    res = []
    for z in R2:
        full = sum(
            e[al, be]
            * (S.d(b[al, z], be) - sum(b[h, z] * G[h][al][be] + b[al, h] * G[h][z][be] for h in R2))
            for al in R2
            for be in R2
        )
        short = sum(
            e[al, be] * (S.d(b[al, z], be) - sum(b[al, h] * G[h][z][be] for h in R2))
            for al in R2
            for be in R2
        )
        res.append(full - short)
    return identity(*res)


@claim(
    "A12-codazzi-components",
    "(A12)",
    SEC,
    r"b_{11,2}-b_{11}\Gamma^1_{12}-b_{12}\Gamma^2_{12} = b_{21,1}-b_{21}\Gamma^1_{11}-b_{22}"
    r"\Gamma^2_{11}\ \Leftrightarrow\ \epsilon^{\alpha\beta}b_{\alpha 1}|_\beta = 0",
    assumptions="generic a_ab, b_ab: the printed component "
    "equation is sqrt(a) times the zeta = 1 Codazzi residual",
)
def _():
    S = generic.forms()
    G, b = S.christoffel2, S.b
    lhs = S.d(b[0, 0], 1) - b[0, 0] * G[0][0][1] - b[0, 1] * G[1][0][1]
    rhs = S.d(b[1, 0], 0) - b[1, 0] * G[0][0][0] - b[1, 1] * G[1][0][0]
    return identity(lhs - rhs - S.sqrt_a * S.codazzi()[0])


@claim(
    "A13-orthogonal-codazzi",
    "(A13)",
    SEC,
    r"b_{11,2}-\tfrac{a_{11,2}}{2}\big(\tfrac{b_{11}}{a_{11}}+\tfrac{b_{22}}{a_{22}}\big)"
    r" = b_{12,1}-\tfrac{b_{12}}{2}\big(\tfrac{a_{11,1}}{a_{11}}-\tfrac{a_{22,1}}{a_{22}}\big)"
    r" = b_{12,1}-b_{12}\big(\log\tfrac{\sqrt{a_{11}}}{\sqrt{a_{22}}}\big)_{,1}"
    r"\ \text{and the same with 1 and 2 interchanged}",
    assumptions="orthogonal coordinates a_12 = 0; each printed "
    "difference equals +-sqrt(a) times a Codazzi residual",
    cases=6,
)
def _():
    S = generic.orthogonal()
    a, b, d = S.a, S.b, S.d
    C = S.codazzi()
    res = []
    for (i, j), c, sgn in (((0, 1), C[0], 1), ((1, 0), C[1], -1)):
        # i is the index written first in the printed equation; j the other one
        lhs = d(b[i, i], j) - d(a[i, i], j) / 2 * (b[0, 0] / a[0, 0] + b[1, 1] / a[1, 1])
        mid = d(b[0, 1], i) - b[0, 1] / 2 * (d(a[i, i], i) / a[i, i] - d(a[j, j], i) / a[j, j])
        last = d(b[0, 1], i) - b[0, 1] * d(sp.log(sp.sqrt(a[i, i]) / sp.sqrt(a[j, j])), i)
        intermediate = (
            d(b[i, i], j)
            - b[i, i] * d(a[i, i], j) / (2 * a[i, i])
            - b[0, 1] * d(a[j, j], i) / (2 * a[j, j])
            - (
                d(b[0, 1], i)
                - b[0, 1] * d(a[i, i], i) / (2 * a[i, i])
                + b[j, j] * d(a[i, i], j) / (2 * a[j, j])
            )
        )
        res += [lhs - mid - sgn * S.sqrt_a * c, mid - last, intermediate - sgn * S.sqrt_a * c]
    return identity(*res)


@claim(
    "A13-principal-codazzi",
    "(A13)",
    SEC,
    r"b_{11,2} = H a_{11,2},\quad b_{22,1} = H "
    r"a_{22,1}\quad(\text{principal-curvature coordinates})",
    assumptions="a_12 = b_12 = 0, otherwise generic: the "
    "residuals equal -+sqrt(a) times the Codazzi residuals",
)
def _():
    a11, a22, b11, b22 = fun("a11"), fun("a22"), fun("b11"), fun("b22")
    S = Surface.from_forms(sp.Matrix([[a11, 0], [0, a22]]), sp.Matrix([[b11, 0], [0, b22]]))
    C = S.codazzi()
    r1 = sp.diff(b11, th2) - S.H * sp.diff(a11, th2) - S.sqrt_a * C[0]
    r2 = sp.diff(b22, th1) - S.H * sp.diff(a22, th1) + S.sqrt_a * C[1]
    return identity(r1, r2)


# ---------------------------------------------------------------- Gauss (A14)
def _gauss_rhs(S, l, m, al, be):
    """Gamma_{m al be, l} - a^{ez} Gamma_{e l m} Gamma_{z al be} - (l <-> be)."""
    G1, ai = S.christoffel1, S.a_inv

    def part(l_, b_):
        return S.d(G1[m][al][b_], l_) - sum(
            ai[e, z] * G1[e][l_][m] * G1[z][al][b_] for e in R2 for z in R2
        )

    return part(l, be) - part(be, l)


@claim(
    "A14-gauss-general",
    "(A14)",
    SEC,
    r"b_{\lambda\mu}b_{\alpha\beta}-b_{\beta\mu}b_{\alpha\lambda} = "
    r"\Gamma_{\mu\alpha\beta,\lambda}-a^{\eta\zeta}\Gamma_{\eta\lambda\mu}"
    r"\Gamma_{\zeta\alpha\beta} - (\Gamma_{\mu\alpha\lambda,\beta}-a^{\eta\zeta}"
    r"\Gamma_{\eta\beta\mu}\Gamma_{\zeta\alpha\lambda})",
    assumptions="generic surface r(theta); all 16 index values",
)
def _():
    S = generic.position()
    b = S.b
    res = [
        b[l, m] * b[al, be] - b[be, m] * b[al, l] - _gauss_rhs(S, l, m, al, be)
        for l in R2
        for m in R2
        for al in R2
        for be in R2
    ]
    return identity(*res, pointwise=True)


@claim(
    "A14-theorema-egregium",
    "(A14)",
    SEC,
    r"b_{11}b_{22}-b_{12}^2 = \Gamma_{122,1}-a^{\eta\zeta}\Gamma_{\eta11}\Gamma_{\zeta22}-("
    r"\Gamma_{121,2}-a^{\eta\zeta}\Gamma_{\eta21}\Gamma_{\zeta21})",
    assumptions="generic surface r(theta): K = (b11 b22 - b12^2)/a depends on a_ab alone",
)
def _():
    S = generic.position()
    b = S.b
    return identity(b[0, 0] * b[1, 1] - b[0, 1] ** 2 - _gauss_rhs(S, 0, 0, 1, 1), pointwise=True)


@claim(
    "A14-derivation-step",
    "(A14)",
    SEC,
    r"\mathbf{a}_{\mu,\lambda} = \Gamma_{\eta\lambda\mu}\mathbf{a}^\eta + b_{\lambda\mu}\mathbf{n}",
    expected="erratum",
    printed=r"\mathbf{a}_{\mu,\lambda} = "
    r"\Gamma_{\eta\lambda\mu}\mathbf{a}^\eta + b_\lambda^{\ \mu}\mathbf{n}",
    corrected=r"\mathbf{a}_{\mu,\lambda} = \Gamma_{\eta\lambda\mu}\mathbf{a}^\eta + "
    r"b_{\lambda\mu}\mathbf{n}\quad(\text{covariant } b_{\lambda\mu}, "
    r"\text{ as the next line of the derivation uses})",
    assumptions="printed form refuted on r = (2t1 + t2, t2, t1^2 + "
    "t2^2) at (1/3, -1/2); corrected proven on a generic surface",
    kind="notation",
)
def _():
    S = generic.position()
    W = generic.witness_surface("skew-monge")
    _up, _n = S.contravariant_base, S.normal

    def residual(Sx, mixed):
        G1x, upx, nx = Sx.christoffel1, Sx.contravariant_base, Sx.normal
        bb = Sx.b_mixed if mixed else Sx.b
        return [
            Sx.r.diff(THETA[m], THETA[l])
            - sum((G1x[e][l][m] * upx[e] for e in R2), sp.zeros(3, 1))
            - bb[l, m] * nx
            for m in R2
            for l in R2
        ]

    printed = [x.subs(generic.THETA0) for x in residual(W, True)]
    corrected = residual(S, False)
    return erratum(printed, corrected, {}, pointwise=True)


@claim(
    "A14-orthogonal",
    "(A14)",
    SEC,
    r"b_{11}b_{22}-b_{12}^2 = -\tfrac{a_{22,11}}{2}+\tfrac{a_{11,1}a_{22,1}}{4a_{11}}+"
    r"\tfrac{a_{22,2}a_{11,2}}{4a_{22}}-\big(\tfrac{a_{11,22}}{2}-\tfrac{a_{11,2}^2}{4a_{11}}-"
    r"\tfrac{a_{22,1}^2}{4a_{22}}\big)",
    assumptions="orthogonal coordinates a_12 = 0; the right side of (A14) written out (intrinsic)",
)
def _():
    S = generic.orthogonal()
    a, d = S.a, S.d
    a11, a22 = a[0, 0], a[1, 1]
    explicit = (
        -d(d(a22, 0), 0) / 2
        + d(a11, 0) * d(a22, 0) / (4 * a11)
        + d(a22, 1) * d(a11, 1) / (4 * a22)
        - (d(d(a11, 1), 1) / 2 - d(a11, 1) ** 2 / (4 * a11) - d(a22, 0) ** 2 / (4 * a22))
    )
    return identity(eq(_gauss_rhs(S, 0, 0, 1, 1), explicit))


def _K_orthogonal_witness():
    # a_11 = (2 + t2)^2, a_22 = 1: a flat-looking family (a cone-free surface of revolution type)
    return {
        F("a11"): lam((2 + th2) ** 2 + th1**2 / 7),
        F("a22"): lam(1 + th1 * th2 / 5),
        th1: sp.Rational(1, 3),
        th2: sp.Rational(-1, 2),
    }


@claim(
    "A14-K-orthogonal-first-form",
    "(A14)",
    SEC,
    r"K = -\frac{1}{\sqrt{a_{11}a_{22}}}\Big[\frac{\partial}{\partial\theta^1}\Big("
    r"\frac{1}{\sqrt{a_{11}}}\frac{\partial\sqrt{a_{22}}}{\partial\theta^1}\Big)+"
    r"\frac{\partial}{\partial\theta^2}\Big(\frac{1}{\sqrt{a_{22}}}"
    r"\frac{\partial\sqrt{a_{11}}}{\partial\theta^2}\Big)\Big]",
    expected="erratum",
    printed=r"K = -\frac{1}{\sqrt{a_{11}a_{22}}}\frac{\partial}{\partial\theta^1}\Big("
    r"\frac{1}{\sqrt{a_{11}}}\frac{\partial\sqrt{a_{22}}}{\partial\theta^1}\Big)+"
    r"\frac{1}{\sqrt{a_{11}a_{22}}}\frac{\partial}{\partial\theta^2}\Big(\frac{1}{\sqrt{a_{22}}}"
    r"\frac{\partial\sqrt{a_{11}}}{\partial\theta^1}\Big)",
    corrected=r"\text{second term with a minus sign and } \partial\sqrt{a_{11}}/\partial\theta^2:\ "
    r"K = -\frac{1}{\sqrt{a_{11}a_{22}}}\Big[\big(\tfrac{(\sqrt{a_{22}})_{,1}}{\sqrt{a_{11}}}"
    r"\big)_{,1}+\big(\tfrac{(\sqrt{a_{11}})_{,2}}{\sqrt{a_{22}}}\big)_{,2}\Big]",
    assumptions="orthogonal coordinates; K from (A14) divided by a = a11 a22",
    kind="typesetting",
    slip="A14-K-second-term",
)
def _():
    S = generic.orthogonal()
    a11, a22 = S.a[0, 0], S.a[1, 1]
    s11, s22 = sp.sqrt(a11), sp.sqrt(a22)
    K = _gauss_rhs(S, 0, 0, 1, 1) / S.det_a
    pre = 1 / (s11 * s22)
    printed = -pre * sp.diff(sp.diff(s22, th1) / s11, th1) + pre * sp.diff(
        sp.diff(s11, th1) / s22, th2
    )
    corrected = -pre * (
        sp.diff(sp.diff(s22, th1) / s11, th1) + sp.diff(sp.diff(s11, th2) / s22, th2)
    )
    return erratum(printed - K, corrected - K, _K_orthogonal_witness())


@claim(
    "A14-K-orthogonal-second-form",
    "(A14)",
    SEC,
    r"K = -\frac{1}{\sqrt{a_{11}a_{22}}}\Big[\frac{\partial}{\partial\theta^1}\Big("
    r"\frac{a_{22,1}}{2\sqrt{a_{11}a_{22}}}\Big)+\frac{\partial}{\partial\theta^2}\Big("
    r"\frac{a_{11,2}}{2\sqrt{a_{11}a_{22}}}\Big)\Big]",
    expected="erratum",
    printed=r"K = -\frac{1}{\sqrt{a_{11}a_{22}}}\frac{\partial}{\partial\theta^1}\Big("
    r"\frac{a_{22,1}}{2\sqrt{a_{11}a_{22}}}\Big)+\frac{1}{\sqrt{a_{11}a_{22}}}"
    r"\frac{\partial}{\partial\theta^2}\Big(\frac{a_{11,2}}{2\sqrt{a_{11}a_{22}}}\Big)",
    corrected=r"\text{the second term with a minus sign}",
    assumptions="orthogonal coordinates; K from (A14) divided by a = a11 a22",
    kind="typesetting",
    slip="A14-K-second-term",
)
def _():
    S = generic.orthogonal()
    a11, a22 = S.a[0, 0], S.a[1, 1]
    g = sp.sqrt(a11 * a22)
    K = _gauss_rhs(S, 0, 0, 1, 1) / S.det_a
    t1 = sp.diff(sp.diff(a22, th1) / (2 * g), th1) / g
    t2 = sp.diff(sp.diff(a11, th2) / (2 * g), th2) / g
    return erratum(-t1 + t2 - K, -t1 - t2 - K, _K_orthogonal_witness())


# ---------------------------------------------------------------- divergence theorem (A15)
@claim(
    "A15-sqrt-a-derivative",
    "(A15)",
    SEC,
    r"(\sqrt{a})_{,\alpha} = \sqrt{a}\,\Gamma^\eta_{\eta\alpha}",
    assumptions="generic metric a_ab(theta)",
)
def _():
    S = generic.forms()
    G = S.christoffel2
    return identity(
        *[sp.diff(S.sqrt_a, THETA[al]) - S.sqrt_a * sum(G[e][e][al] for e in R2) for al in R2]
    )


@claim(
    "A15-key-step",
    "(A15)",
    SEC,
    r"(\mathbf{a}^\alpha\sqrt{a})_{,\alpha} = \Big(-\Gamma^\alpha_{\alpha\beta}\mathbf{a}^\beta + "
    r"\frac{(\sqrt a)_{,\alpha}}{\sqrt a}\mathbf{a}^\alpha\Big) "
    r"+ 2H\sqrt{a}\,\mathbf{n} = 2H\sqrt{a}\,\mathbf{n}",
    assumptions="generic surface r(theta); the bracket vanishes (so the printed omission of a "
    "factor sqrt(a) on it is harmless)",
)
def _():
    S = generic.position()
    up, G, n = S.contravariant_base, S.christoffel2, S.normal
    lhs = sum((sp.diff(up[al] * S.sqrt_a, THETA[al]) for al in R2), sp.zeros(3, 1))
    bracket = sum((-G[al][al][be] * up[be] for al in R2 for be in R2), sp.zeros(3, 1)) + sum(
        (sp.diff(S.sqrt_a, THETA[al]) / S.sqrt_a * up[al] for al in R2), sp.zeros(3, 1)
    )
    return identity(lhs - 2 * S.H * S.sqrt_a * n, bracket, pointwise=True)


@claim(
    "A15-boundary-integrand",
    "(A15)",
    SEC,
    r"\epsilon_{\alpha\beta}\mathbf{a}^\alpha\,d\theta^\beta = d\mathbf{r}\times\mathbf{n}",
    assumptions="any two independent base vectors; dr = a_b dtheta^b",
)
def _():
    a1, a2, S = _vectors()
    up = S.contravariant_base
    n = S.N / S.sqrt_a
    return identity(
        *[
            sum((S.eps_lower[al, be] * up[al] for al in R2), sp.zeros(3, 1)) - S.base[be].cross(n)
            for be in R2
        ]
    )


@claim(
    "A15-divergence-pointwise",
    "(A15)",
    SEC,
    r"\int_R\nabla\cdot\mathbf{Q}\,dR + 2\int_R H\,\mathbf{n}\cdot\mathbf{Q}\,dR = "
    r"\oint_{\partial R}(d\mathbf{r}\times\mathbf{n})\cdot\mathbf{Q}\quad\text{pointwise: } "
    r"\sqrt{a}(\nabla\cdot\mathbf{Q} + 2H\mathbf{n}\cdot\mathbf{Q}) = "
    r"(\mathbf{a}^\alpha\cdot\mathbf{Q}\sqrt{a})_{,\alpha}",
    expected="erratum",
    printed=r"\int_R\nabla\cdot\mathbf{Q}\,dR - 2\int_R H\,\mathbf{n}\cdot\mathbf{Q}\,dR = "
    r"\oint_{\partial R}(d\mathbf{r}\times\mathbf{n})\cdot\mathbf{Q}",
    corrected=r"\int_R\nabla\cdot\mathbf{Q}\,dR + 2\int_R H\,\mathbf{n}\cdot\mathbf{Q}\,dR = "
    r"\oint_{\partial R}(d\mathbf{r}\times\mathbf{n})\cdot\mathbf{Q}\ (\text{from } "
    r"(\mathbf{a}^\alpha\sqrt a)_{,\alpha} = 2H\sqrt a\,\mathbf{n}); \text{ (A15) itself, with } "
    r"\mathbf{n}\cdot\mathbf{Q}=0, \text{ is unaffected}",
    assumptions="generic surface r(theta) and a generic vector field Q(theta); the integral form "
    "follows from the pointwise form by the fundamental theorem of calculus on the coordinate "
    "region and A15-boundary-integrand.  Printed form refuted with Q = n on the witness Monge "
    "patch (on a closed sphere it would give -4HA = 0)",
    kind="typesetting",
)
def _():
    def residual(S, Q, sign):
        up, n = S.contravariant_base, S.normal
        div = sum(up[al].dot(Q.diff(THETA[al])) for al in R2)
        rhs = sum(sp.diff(up[al].dot(Q) * S.sqrt_a, THETA[al]) for al in R2)
        return S.sqrt_a * (div + sign * 2 * S.H * n.dot(Q)) - rhs

    S = generic.position()
    corrected = residual(S, sp.Matrix([fun("Qx"), fun("Qy"), fun("Qz")]), +1)
    Wt = generic.witness_surface("monge")
    printed = residual(Wt, Wt.normal, -1)
    return erratum(printed, corrected, generic.THETA0, pointwise=True)


# --------------------------------------------------------------- introduction: geodesic coordinates
@claim(
    "intro-geodesic-identity",
    "(intro, Gamma^2_11)",
    "Introduction",
    r"\mathbf{a}_{1,1}\cdot\mathbf{a}_2 = (\mathbf{a}_1\cdot\mathbf{a}_2)_{,1}-\mathbf{a}_1\cdot"
    r"\mathbf{a}_{2,1} = a_{12,1}-\tfrac{a_{11,2}}{2}",
    assumptions="generic surface r(theta)",
)
def _():
    S = generic.position()
    r = S.r
    a1, a2 = S.base
    lhs = r.diff(th1, th1).dot(a2)
    mid = sp.diff(a1.dot(a2), th1) - a1.dot(a2.diff(th1))
    rhs = sp.diff(S.a[0, 1], th1) - sp.diff(S.a[0, 0], th2) / 2
    return identity(eq(lhs, mid), eq(lhs, rhs), pointwise=True)


@claim(
    "intro-geodesic-condition",
    "(intro, Gamma^2_11)",
    "Introduction",
    r"a_{12} = 0,\ a_{11} = \text{const} \Rightarrow "
    r"\Gamma^2_{11} = 0\ (\theta^2 = \text{const are geodesics})",
    assumptions="a_11 = c constant, a_12 = 0, a_22(theta) generic.  The geodesic conclusion is "
    "proven, not assumed: the geodesic curvature of a theta^1 curve of any surface is kappa_g = "
    "a_{1,1}.(n x a_1)/|a_1|^3 = Gamma^2_11 sqrt(a)/a_11^(3/2) (generic r(theta), at a generic "
    "point), and Gamma^2_11 = 0 under the conditions",
)
def _():
    Sg = generic.position()
    a1 = Sg.base[0]
    kappa_g = a1.diff(th1).dot(Sg.normal.cross(a1)) / Sg.a[0, 0] ** sp.Rational(3, 2)
    general = kappa_g - Sg.christoffel2[1][0][0] * Sg.sqrt_a / Sg.a[0, 0] ** sp.Rational(3, 2)
    c = sp.Symbol("c", positive=True)
    S = Surface.from_forms(sp.Matrix([[c, 0], [0, fun("a22")]]))
    under_conditions = identity(S.christoffel2[1][0][0])
    if under_conditions.verdict != "holds":
        return under_conditions
    return identity(
        general,
        pointwise=True,
        note="Gamma^2_11 = 0 under a_12 = 0, a_11 = c; kappa_g of a theta^1 "
        "curve is Gamma^2_11 sqrt(a)/a_11^(3/2) on any surface",
    )


@claim(
    "intro-soap-film-normal",
    "(intro)",
    "Introduction",
    r"\sigma^{\alpha\beta} = Ta^{\alpha\beta}\Rightarrow "
    r"\sigma^{\alpha\beta}b_{\alpha\beta} = Tb^\alpha_\alpha = 2TH",
    assumptions="any a_ab, b_ab, T",
)
def _():

    S = Surface(sym_matrix("a"), sym_matrix("b"))
    sig = T * S.a_inv
    return identity(sum(sig[i, j] * S.b[i, j] for i in R2 for j in R2) - 2 * T * S.H)
