"""Generic surfaces and fields shared by the claims (built once, cached).

A statement proven on these objects holds for every smooth surface patch in every
coordinate system: the components are undefined functions of (theta1, theta2).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from derivations.conventions import fun, fun_matrix, th1, th2
from derivations.surface import Surface


@cache
def position() -> Surface:
    """r = (x, y, z)(theta1, theta2): a fully generic parametrised surface."""
    r = sp.Matrix([fun("x"), fun("y"), fun("z")])
    return Surface.from_position(r)


@cache
def forms() -> Surface:
    """a_ab and b_ab as six generic functions (no base vectors)."""
    return Surface.from_forms(fun_matrix("a"), fun_matrix("b"))


@cache
def orthogonal() -> Surface:
    """a_12 = 0, everything else generic (orthogonal coordinates)."""
    a = sp.Matrix([[fun("a11"), 0], [0, fun("a22")]])
    b = fun_matrix("b")
    return Surface.from_forms(a, b)


@cache
def principal() -> Surface:
    """Principal-curvature coordinates: a_12 = b_12 = 0, b_11 = kappa1 a_11, b_22 = kappa2 a_22."""
    a11, a22 = fun("a11"), fun("a22")
    k1, k2 = fun("kappa1"), fun("kappa2")
    return Surface.from_forms(
        sp.Matrix([[a11, 0], [0, a22]]), sp.Matrix([[k1 * a11, 0], [0, k2 * a22]])
    )


def tensor_field(name: str) -> sp.Matrix:
    """A generic symmetric contravariant tensor field sigma^ab(theta)."""
    return fun_matrix(name)


def vector_field(name: str, n: int = 2) -> sp.Matrix:
    return sp.Matrix([fun(f"{name}{i + 1}") for i in range(n)])


def witness_surface(name: str) -> Surface:
    """Small explicit surfaces used as witnesses and examples."""
    if name == "monge":
        # a generic-looking polynomial Monge patch with rational coefficients
        return Surface.from_position(
            sp.Matrix([th1, th2, th1**2 / 3 + th1 * th2**2 / 2 - th2**3 / 5 + 2 * th1 * th2])
        )
    if name == "skew-monge":
        # non-orthogonal, non-unit coordinates: r = (2 t1 + t2, t2, t1^2 + t2^2)
        return Surface.from_position(sp.Matrix([2 * th1 + th2, th2, th1**2 + th2**2]))
    raise KeyError(name)


THETA0 = {th1: sp.Rational(1, 3), th2: sp.Rational(-1, 2)}
"""A witness point in the coordinates."""
