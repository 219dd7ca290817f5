"""The finite-strain algebra of Appendix C, shared by its claims and by the zero-length-spring
sections: the current metric with four independent components (the paper's convention before (B7):
derivatives with respect to a_ab are taken with a_11, a_12, a_21, a_22 independent, then a_21 = a_12
is set), the reference metric, O^ab of (C2), the invariants cal_A, cal_B of (C5), (C6) and X, Y of
(C3), (C4), the stress (C7)/(C8) of a strain energy phi(cal_A, cal_B) and the product P of principal
stresses.  Importing it registers no claims.
"""

from __future__ import annotations

import sympy as sp

from derivations.conventions import LEVI

R2 = range(2)

a11, a12, a21, a22 = sp.symbols("a11 a12 a21 a22", real=True)
A11, A12, A22 = sp.symbols("A11 A12 A22", real=True)
A4 = sp.Matrix([[a11, a12], [a21, a22]])  # current metric, four independent components
Am = sp.Matrix([[A11, A12], [A12, A22]])  # reference metric
SYM = {a21: a12}
det_a = a11 * a22 - a12 * a21
det_A = Am.det()
a_inv = A4.adjugate() / det_a
eps_up_pair = lambda al, l, be, m: LEVI[al, l] * LEVI[be, m] / det_a  # noqa: E731
#: (C2) O^ab = (a/A) eps^al eps^bm A_lm  -- the inverse of A_ab
O = sp.Matrix(
    2,
    2,
    lambda al, be: (
        det_a / det_A * sum(eps_up_pair(al, l, be, m) * Am[l, m] for l in R2 for m in R2)
    ),
)
#: (C5), (C6)
cA = sp.sqrt(det_a) / sp.sqrt(det_A)
cB = sum(det_a / det_A * a_inv[i, j] * Am[i, j] for i in R2 for j in R2) / 2
gam = (A4 - Am) / 2
#: invariants of the mixed strain tensor gamma^a_b = a^ag gamma_gb
gmix = a_inv * gam
cX = gmix.trace() / 2
cY = gmix.det()
#: plain symbols for phi and its partial derivatives at (cal_A, cal_B)
phi, phiA, phiB = sp.symbols("phi phi_A phi_B", real=True)
#: a witness metric pair with a != A
W_METRIC = {a11: 2, a12: sp.Rational(1, 2), a21: sp.Rational(1, 2), a22: 3, A11: 1, A12: 0, A22: 1}


def sym(e):
    return sp.sympify(e).subs(SYM)


def d4(expr, al, be):
    """d expr / d a_{al be} with the four components independent, then symmetrised."""
    return sym(sp.diff(expr, A4[al, be]))


def stress_C8():
    """(C7) with the chain rule: 2 phi_A dA/da + 2 phi_B dB/da + phi a^ab, and (C8)."""
    c7 = sp.Matrix(
        2,
        2,
        lambda al, be: (
            2 * phiA * d4(cA, al, be) + 2 * phiB * d4(cB, al, be) + phi * sym(a_inv[al, be])
        ),
    )
    c8 = sp.Matrix(2, 2, lambda al, be: sym((phi + cA * phiA) * a_inv[al, be] + phiB * O[al, be]))
    return c7, c8


def product_P(sig, a_cov):
    """P = (1/2) eps_ab eps_lm sigma^al sigma^bm = det(sigma^ab) det(a_ab)."""
    el = LEVI * sp.sqrt(a_cov.det())
    return (
        sum(
            el[al, be] * el[l, m] * sig[al, l] * sig[be, m]
            for al in R2
            for be in R2
            for l in R2
            for m in R2
        )
        / 2
    )
