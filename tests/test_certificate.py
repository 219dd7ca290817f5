"""weingarten.certify (issue 16, section 3): the bound on a state's distance from the exact equilibrium from its
residual, held to the true error (the direct solve for a linear net, Newton at 1e-13 for a nonlinear one), its
smallest eigenvalue to the closed form of the grid Laplacian, and the stability verdict (the stiffness's inertia)
to dense eigenvalues."""
import numpy as np
import pytest
import scipy.sparse as sps

import weingarten as wg
from tests.nets import grid
from tests.test_newton import NETS
from weingarten.certificate import inertia


@pytest.mark.parametrize("n,q", [(21, 1.0), (51, 2.5)])
def test_lambda_min_is_the_grid_laplacian_closed_form(n, q):
    """A grid of n x n zero-length springs held on its edge: K = q L (x) I_3 on the free nodes, whose smallest
    eigenvalue is 8 q sin^2(pi / (2 (n - 1))) (the discrete Dirichlet Laplacian's first mode)."""
    net = grid(n, q=q)[0]
    X = wg.solve_linear(net)[0]
    c = wg.certify(net, X, np.zeros_like(X))
    assert abs(c.lambda_min / (8 * q * np.sin(np.pi / (2 * (n - 1))) ** 2) - 1) < 1e-10
    assert c.bound == 0.0 and c.stable and c.linear


@pytest.mark.parametrize("n", [21, 51])
@pytest.mark.parametrize("tol", [1e-6, 1e-9])
def test_bound_holds_and_is_within_ten_of_the_error_on_a_linear_net(n, tol):
    """Relaxed to tol, the distance from the direct solve is at most the bound, and the bound at most 10 times it
    (measured 1.5 to 6.6 times at 21^2 to 101^2 from 1e-6 to 1e-8)."""
    net = grid(n)[0]
    exact = wg.solve_linear(net)[0]
    r = wg.relax(net, tol=tol)
    c = wg.certify(net, r)
    err = np.linalg.norm((r.nodes - exact).ravel())
    assert r.certificate is c
    assert err <= c.bound <= 10 * err, (err, c.bound)


def test_bound_holds_to_first_order_on_a_cable_net():
    """Springs with a constant-tension cable (nonlinear): the bound from the stiffness at the relaxed state holds
    against Newton's equilibrium at 1e-13 and is within 10 of the error."""
    net = NETS["cables"]()
    ref = wg.newton(net, tol=1e-13)
    r = wg.relax(net, tol=1e-7)
    c = wg.certify(net, r)
    err = np.linalg.norm((r.nodes - ref.nodes).ravel())
    assert not c.linear and c.stable
    assert err <= c.bound <= 10 * err, (err, c.bound)


def test_inertia_counts_the_negative_eigenvalues():
    """The pivot signs of the symmetric factorisation against dense eigenvalues of a random sparse symmetric
    matrix with known negative eigenvalues (a shifted Laplacian)."""
    n = 12
    L = sps.diags([-np.ones(n - 1), 2 * np.ones(n), -np.ones(n - 1)], [-1, 0, 1])
    A = (sps.kron(sps.identity(n), L) + sps.kron(L, sps.identity(n))).tocsc()
    for shift in (0.0, 0.5, 1.3):
        M = (A - shift * sps.identity(n * n)).tocsc()
        ev = np.linalg.eigvalsh(M.toarray())
        neg, zero, pos, _ = inertia(M)
        assert (neg, zero, pos) == (int((ev < 0).sum()), 0, int((ev > 0).sum())), shift


def test_unstable_and_unavailable_are_said():
    """A grid of struts (q < 0: the stiffness negative definite) is no stable equilibrium and gets no bound; a
    constrained net (bars) gets no bound yet, and says why."""
    net = grid(11, q=-1.0)[0]
    X = wg.solve_linear(net)[0]
    c = wg.certify(net, X, np.zeros_like(X))
    assert c.stable is False and c.bound == np.inf and c.negative == 3 * 81
    b = NETS["bars"]()
    rb = wg.newton(b, tol=1e-12)
    c = wg.certify(b, rb)
    assert c.stable and np.isnan(c.bound) and "tangent space of the constraints (bars)" in c.note
    with pytest.raises(ValueError, match="give the residuals"):
        wg.certify(net, X)


def _film_sphere(volume: bool):
    """Film triangles (T = 1 N/m) on an icosphere of radius 1 m, node 0 held: at the pressure 2T/R (given), or at
    the sphere's volume (the pressure its multiplier)."""
    from weingarten.nets import icosphere
    m = icosphere(2, 1.0)
    net = wg.Net(nodes=m.nodes.copy(), triangles=m.triangles, triangle_stress=1.0,
                 triangle_pressure=0.0 if volume else 2.0)
    net.fix(0)
    if volume:
        net.enclose_volume(target=4.0 / 3.0 * np.pi)
    return net


def test_sphere_unstable_at_a_prescribed_pressure_stable_at_a_prescribed_volume():
    """Appendix D's sphere (issue 16): T area - p V has, at p = 2T/R, a negative second variation along the
    inflation (d^2/dR^2 (4 pi T R^2 - 4/3 pi p R^3) = -8 pi T), so the film sphere at a given pressure is a
    saddle; at a given volume the inflation is constrained away and it is stable. Both from Newton's equilibrium."""
    for volume in (False, True):
        net = _film_sphere(volume)
        r = wg.newton(net, tol=1e-11)
        assert r.converged, r.summary()
        c = wg.certify(net, r)
        if volume:
            assert c.stable and c.negative == 0, c.note
        else:
            assert c.stable is False and c.negative >= 1, c.note


@pytest.mark.parametrize("name", ["catenoid", "gabriel", "hanging-shell", "catenoid-film", "weingarten-patch",
                                  "equal-mesh", "sliding-vault"])
def test_scenes_are_stable_and_their_bounds_cover_the_tolerance(name):
    """Every scene named here relaxes to a stable equilibrium; where a bound exists it is small (the relaxation
    met its tolerance; 1e-8 m covers every one measured, the largest 3.9e-11 m at these defaults)."""
    from weingarten import scenes
    run = scenes.run(name)
    c = wg.certify(run.setup.net, run.result)
    assert c.stable, c.note
    assert np.isnan(c.bound) or c.bound < 1e-8, (c.bound, c.note)
