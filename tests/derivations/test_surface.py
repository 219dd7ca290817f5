"""Surface tensor calculus on surfaces whose curvatures are known in closed form."""

import sympy as sp

from derivations.conventions import th1, th2
from derivations.prove import is_zero
from derivations.surface import Surface

R = sp.Symbol("R", positive=True)


def sphere():
    """Stereographic (rational) parametrisation of the sphere of radius R."""
    d = 1 + th1**2 + th2**2
    return Surface.from_position(R * sp.Matrix([2 * th1, 2 * th2, 1 - th1**2 - th2**2]) / d)


def test_sphere_sign_convention():
    """H = -1/R where the normal points outward (n . r = +R), K = 1/R^2: H (n . r) = -1 either
    way."""
    S = sphere()
    assert is_zero(S.normal.dot(S.normal) - 1)
    assert is_zero(S.H * S.normal.dot(S.r) + 1)
    assert is_zero(S.K - 1 / R**2)
    k1, k2 = S.principal_curvatures
    assert is_zero((k1 - k2) ** 2)  # umbilic everywhere


def test_cylinder_curvatures():
    d = 1 + th1**2
    S = Surface.from_position(sp.Matrix([R * (1 - th1**2) / d, R * 2 * th1 / d, th2]))
    rho = sp.Matrix([S.r[0], S.r[1], 0])
    assert is_zero(S.K)
    assert is_zero(
        S.H * S.normal.dot(rho) + sp.Rational(1, 2)
    )  # |H| = 1/(2R), sign as for the sphere


def test_polar_christoffels():
    sp.Symbol("r", positive=True)
    S = Surface.from_forms(sp.Matrix([[1, 0], [0, th1**2]]))  # polar coordinates (r = theta1)
    G = S.christoffel2
    assert is_zero(G[0][1][1] + th1) and is_zero(G[1][0][1] - 1 / th1) and is_zero(G[0][0][0])


def test_laplacian_of_radius_squared_in_polar_coordinates():
    S = Surface.from_forms(sp.Matrix([[1, 0], [0, th1**2]]))
    assert is_zero(S.laplacian(th1**2) - 4)


def test_hyperbolic_paraboloid_monge():
    S = Surface.from_position(sp.Matrix([th1, th2, th1 * th2]))
    # K = -1/(1 + x^2 + y^2)^2, H = -xy/(1 + x^2 + y^2)^(3/2)
    assert is_zero(S.K + 1 / (1 + th1**2 + th2**2) ** 2)
    assert is_zero(S.H**2 - th1**2 * th2**2 / (1 + th1**2 + th2**2) ** 3)
