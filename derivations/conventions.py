"""Symbols, index and sign conventions of the paper, stated once.

Adiels & Williams, "Weingarten surfaces, the Codazzi equations and the membrane
theory for the formfinding of tension structures, shells and vaults", Appendix A.

Indices
    Greek surface indices alpha, beta, ... take the values 1 and 2 in the paper.
    In code they are the Python indices 0 and 1: ``a[0, 1]`` is a_12.
    Repeated upper/lower indices are summed (Einstein convention).

Geometry (all SI: positions in metres, so a_ab is dimensionless when the
coordinates theta are dimensionless lengths ratios, b_ab has units of m, H and K
of 1/m and 1/m^2 when theta are dimensionless and r is in metres)
    r(theta1, theta2)      position vector
    a_alpha = r_{,alpha}   covariant base vectors (A2)
    a_ab = a_a . a_b       metric, first fundamental form; a = det(a_ab) (A3)
    n = a_1 x a_2 / sqrt(a) unit normal
    eps_ab                 eps_12 = -eps_21 = +sqrt(a), eps_11 = eps_22 = 0
    eps^ab                 eps^12 = -eps^21 = +1/sqrt(a)
    Gamma^e_ab             a^e . a_{a,b}  (second kind, (A7))
    Gamma_mab              a_m . a_{a,b}  (first kind)
    b_ab = n . a_{a,b} = -n_{,b} . a_a   second fundamental form (A7), b = -grad n (A8)
    H = a^ab b_ab / 2      mean curvature (A10); with this sign a sphere whose normal
                           points outward has H = -1/R, K = +1/R^2
    K = det(b)/det(a)      Gaussian curvature (A9)
    kappa_I >= kappa_II    principal curvatures, kappa_I = H + sqrt(H^2 - K)

Structure
    sigma^ab               membrane stress, force per unit length (N/m), tension positive
    T                      isotropic membrane stress (N/m), sigma^ab = T a^ab
    q                      tension coefficient = tension / current length (N/m)
    k                      zero-length-spring stress constant: P = k^2 (N/m)
    p                      normal pressure (N/m^2); equilibrium sigma^ab b_ab + p = 0
    w                      weight per unit area (N/m^2)
    A_ab, A                reference metric and its determinant (Appendix C)
    O^ab                   inverse of A_ab, the paper's calligraphic O (C2)
    cal_A = sqrt(a/A)      area ratio invariant (C5); cal_B = (1/2) a_ab O^ab (C6)
"""

from __future__ import annotations

import sympy as sp

#: surface coordinates theta^1, theta^2
th1, th2 = sp.symbols("theta1 theta2", real=True)
THETA = (th1, th2)

#: constants of the structural theory
T, S, p, k, q, w, L, D = sp.symbols("T S p k q w L D", real=True)
U, V, W = sp.symbols("U V W", real=True)
#: principal curvatures as plain symbols (kappa_I, kappa_II)
kI, kII = sp.symbols("kappa_I kappa_II", real=True)
H_s, K_s = sp.symbols("H K", real=True)

#: the 2x2 permutation symbol e^{12} = 1 (not the tensor)
LEVI = sp.Matrix([[0, 1], [-1, 0]])


def sym_matrix(name: str, symmetric: bool = True) -> sp.Matrix:
    """A generic 2x2 matrix of plain symbols name11, name12, name22 (symmetric)."""
    if symmetric:
        m11, m12, m22 = sp.symbols(f"{name}11 {name}12 {name}22", real=True)
        return sp.Matrix([[m11, m12], [m12, m22]])
    m = sp.symbols(f"{name}11 {name}12 {name}21 {name}22", real=True)
    return sp.Matrix([[m[0], m[1]], [m[2], m[3]]])


def fun_matrix(name: str, args=THETA, symmetric: bool = True) -> sp.Matrix:
    """A generic 2x2 matrix of undefined functions of theta (symmetric)."""
    f = lambda s: sp.Function(f"{name}{s}", real=True)(*args)  # noqa: E731
    if symmetric:
        m11, m12, m22 = f("11"), f("12"), f("22")
        return sp.Matrix([[m11, m12], [m12, m22]])
    return sp.Matrix([[f("11"), f("12")], [f("21"), f("22")]])


def fun(name: str, args=THETA):
    """A generic scalar function of theta."""
    return sp.Function(name, real=True)(*args)


def vec_symbols(name: str) -> sp.Matrix:
    """A generic 3-vector of plain symbols."""
    return sp.Matrix(sp.symbols(f"{name}x {name}y {name}z", real=True))
