"""weingarten.certify: the bound on a state's distance from the exact equilibrium from its
residual, held to the true error (the direct solve for a linear net, Newton at 1e-13 for a nonlinear
one), its smallest eigenvalue to the closed form of the grid Laplacian, and the stability verdict
(the stiffness's inertia) to dense eigenvalues."""

import numpy as np
import pytest
import scipy.sparse as sps

import weingarten as wg
from tests.nets import grid
from tests.solvers.test_newton import NETS
from weingarten import scenes
from weingarten._generated.closed_forms import catenoid_ring_radius
from weingarten.certificate import (
    bunch_kaufman_inertia,
    inertia,
    mode_split_bound,
    normal_reduction,
)
from weingarten.gallery.nets import icosphere, quad_grid, tube
from weingarten.system import forces_ref, jacobian


@pytest.mark.parametrize("n,q", [(21, 1.0), (51, 2.5)])
def test_lambda_min_is_the_grid_laplacian_closed_form(n, q):
    """A grid of n x n zero-length springs held on its edge: K = q L (x) I_3 on the free nodes,
    whose smallest eigenvalue is 8 q sin^2(pi / (2 (n - 1))) (the discrete Dirichlet Laplacian's
    first mode).  The bound is the proved one (weingarten.proofs), which takes the residual from X
    itself, not from the zeros given: the direct solve's rounding (max below 1e-13 m); the proof's
    lower bound on lambda_min is below the closed form and within 1e-3 of it."""
    net = grid(n, q=q)[0]
    X = wg.solve_linear(net).nodes
    c = wg.certify(net, X, np.zeros_like(X))
    exact = 8 * q * np.sin(np.pi / (2 * (n - 1))) ** 2
    assert abs(c.lambda_min / exact - 1) < 1e-10
    assert c.proved and 0.0 < c.bound < 1e-10 and c.max_error < 1e-13 and c.stable and c.linear
    assert exact * (1 - 1e-3) <= c.proof.lambda_low <= exact * (1 + 1e-12)


@pytest.mark.parametrize("n", [21, 51])
@pytest.mark.parametrize("tol", [1e-6, 1e-9])
def test_bound_holds_and_is_within_ten_of_the_error_on_a_linear_net(n, tol):
    """Relaxed to tol, the distance from the direct solve is at most the bound, and the bound at
    most 10 times it (measured 1.5 to 6.6 times at 21^2 to 101^2 from 1e-6 to 1e-8)."""
    net = grid(n)[0]
    exact = wg.solve_linear(net).nodes
    r = wg.relax(net, tol=tol)
    c = wg.certify(net, r)
    err = np.linalg.norm((r.nodes - exact).ravel())
    assert r.certificate is c
    assert err <= c.bound <= 10 * err, (err, c.bound)


def test_bound_holds_to_first_order_on_a_cable_net():
    """Springs with a constant-tension cable (nonlinear): the bound from the stiffness at the
    relaxed state holds against Newton's equilibrium at 1e-13 and is within 10 of the error."""
    net = NETS["cables"]()
    ref = wg.newton(net, tol=1e-13)
    r = wg.relax(net, tol=1e-7)
    c = wg.certify(net, r)
    err = np.linalg.norm((r.nodes - ref.nodes).ravel())
    assert not c.linear and c.stable
    assert err <= c.bound <= 10 * err, (err, c.bound)


def test_inertia_counts_the_negative_eigenvalues():
    """The pivot signs of the symmetric factorisation against dense eigenvalues of a random sparse
    symmetric matrix with known negative eigenvalues (a shifted Laplacian)."""
    n = 12
    L = sps.diags([-np.ones(n - 1), 2 * np.ones(n), -np.ones(n - 1)], [-1, 0, 1])
    A = (sps.kron(sps.identity(n), L) + sps.kron(L, sps.identity(n))).tocsc()
    for shift in (0.0, 0.5, 1.3):
        M = (A - shift * sps.identity(n * n)).tocsc()
        ev = np.linalg.eigvalsh(M.toarray())
        neg, zero, pos, _ = inertia(M)
        assert (neg, zero, pos) == (int((ev < 0).sum()), 0, int((ev > 0).sum())), shift


def test_unstable_is_said_and_has_no_bound():
    """A grid of struts (q < 0: the stiffness negative definite) is no stable equilibrium and gets
    no bound; a constrained net (bars) is judged on the tangent space of its constraints."""
    net = grid(11, q=-1.0)[0]
    X = wg.solve_linear(net).nodes
    c = wg.certify(net, X, np.zeros_like(X))
    assert c.stable is False and c.bound == np.inf and c.negative == 3 * 81
    b = NETS["bars"]()
    rb = wg.newton(b, tol=1e-12)
    c = wg.certify(b, rb)
    assert c.stable and np.isfinite(c.bound) and "tangent space of the constraints (bars)" in c.note
    with pytest.raises(ValueError, match="give the residuals"):
        wg.certify(net, X)


@pytest.mark.parametrize(
    "name", ["bars", "slides-plane", "slides-line", "slides-sphere", "volume", "everything"]
)
@pytest.mark.parametrize("tol", [1e-4, 1e-6])
def test_bound_holds_on_constrained_and_non_symmetric_nets(name, tol):
    """Constrained nets (the KKT system's mode split) and a net whose stiffness is not symmetric
    ('everything': a height law; the split over singular values, stability not known): relaxed to
    tol, the distance from Newton's equilibrium at 1e-13 is at most the bound and the bound at most
    10 times it (measured 1.00 to 1.47)."""
    net = NETS[name]()
    ref = wg.newton(net, tol=1e-13)
    r = wg.relax(net, tol=tol)
    c = r.certificate
    err = np.linalg.norm((r.nodes - ref.nodes)[~net.fixed])
    assert err <= c.bound <= 10 * err, (err, c.bound, c.note)
    assert (c.stable is None) == (name == "everything"), c.note


def _split_cases():
    rng = np.random.default_rng(3)
    n = 12
    L = sps.diags([-np.ones(n - 1), 2 * np.ones(n), -np.ones(n - 1)], [-1, 0, 1])
    A = (sps.kron(sps.identity(n), L) + sps.kron(L, sps.identity(n))).tocsc()  # 144 unknowns
    N = sps.random(144, 144, density=0.02, random_state=4)
    return [
        ("definite", A, True),
        ("indefinite", (A - 1.3 * sps.identity(144)).tocsc(), True),
        ("non-symmetric", (A + 0.5 * N).tocsc(), False),
        ("small", A[:40, :40].tocsc(), True),
    ], rng


@pytest.mark.parametrize("case", range(4))
def test_mode_split_bounds_the_solve(case):
    """mode_split_bound against the dense solve ||A^-1 b||: at least it, and within 10 of it, for
    definite, indefinite (the KKT case: |lambda| nearest 0) and non-symmetric matrices (singular
    values) of 144 unknowns (shift-invert Lanczos) and a small one (dense), b random."""

    cases, rng = _split_cases()
    name, A, sym = cases[case]
    for _ in range(3):
        b = rng.standard_normal(A.shape[0])
        exact = np.linalg.norm(np.linalg.solve(A.toarray(), b))
        bound = mode_split_bound(A, b, sym, None)[0]
        assert exact * (1 - 1e-9) <= bound <= 10 * exact, (name, exact, bound)


def _normal_newton(net, X0, iterations=8):
    """The equilibrium reached from X0 with film nodes moving along their normals at X0 only
    (certify's reduction): Newton on T^T f(X0 + T y) = 0, a dense-free sparse solve per step;
    (X, ||T y||)."""
    from scipy.sparse.linalg import spsolve

    free = ~net.fixed.reshape(-1)
    T, _ = normal_reduction(net, X0, free)
    y = np.zeros(T.shape[1])
    for _ in range(iterations):
        X = X0.reshape(-1).copy()
        X[free] += T @ y
        X = X.reshape(-1, 3)
        r = T.T @ forces_ref(net, X).reshape(-1)[free]
        y -= spsolve((T.T @ jacobian(net, X)[free][:, free] @ T).tocsc(), r)
    return X, float(np.linalg.norm(T @ y))


@pytest.mark.parametrize(
    "name",
    [
        "catenoid",
        "gabriel",
        "hanging-shell",
        "hanging-bridge",
        "sliding-vault",
        "cable-net",
        "catenoid-film",
        "weingarten-patch",
        "soap-weight",
    ],
)
def test_every_result_has_a_bound_within_ten_of_the_error_on_the_scenes(name):
    """The scenes relaxed to 1e-5 (not their tolerance: an error well above rounding):
    Result.certificate (made on first use) bounds the distance from Newton's equilibrium reached
    from the relaxed state at 1e-13, within a factor 10 (measured 1.0 to 1.9).  For film scenes the
    distance is along the normals from the equilibrium reached with the film nodes moving along them
    (the certified error: the tangential place of a film node is the regularisation's; measured 1.0
    to 1.8).  weingarten-sphere is left out here (a volume: the normal-only reference would need its
    KKT system); its stability is tested above."""

    run = scenes.run(name, relax_options={"tol": 1e-5})
    r = run.result
    net = r.net

    if normal_reduction(net, r.nodes, ~net.fixed.reshape(-1))[
        1
    ]:  # film nodes, certified along their normals
        err = _normal_newton(net, r.nodes)[1]
    else:
        ref = wg.newton(net, tol=1e-13, x0=r.nodes)
        assert ref.converged, ref.summary()
        err = np.linalg.norm((r.nodes - ref.nodes)[~net.fixed])
    c = r.certificate
    assert r.error_bound == c.bound and r.stable == c.stable
    assert err <= c.bound <= 10 * err, (err, c.bound, c.note)
    assert (c.stable is None) == (name == "hanging-bridge"), c.note


def _film_sphere(volume: bool):
    """Film triangles (T = 1 N/m) on an icosphere of radius 1 m, node 0 held: at the pressure 2T/R
    (given), or at the sphere's volume (the pressure its multiplier)."""

    m = icosphere(2, 1.0)
    net = wg.Net(
        nodes=m.nodes.copy(),
        triangles=m.triangles,
        triangle_stress=1.0,
        triangle_pressure=0.0 if volume else 2.0,
    )
    net.fix(0)
    if volume:
        net.enclose_volume(target=4.0 / 3.0 * np.pi)
    return net


def test_sphere_unstable_at_a_prescribed_pressure_stable_at_a_prescribed_volume():
    """Appendix D's sphere: T area - p V has, at p = 2T/R, a negative second variation along the
    inflation (d^2/dR^2 (4 pi T R^2 - 4/3 pi p R^3) = -8 pi T), so the film sphere at a given
    pressure is a saddle; at a given volume the inflation is constrained away and it is stable. Both
    from Newton's equilibrium."""
    for volume in (False, True):
        net = _film_sphere(volume)
        r = wg.newton(net, tol=1e-11)
        assert r.converged, r.summary()
        c = wg.certify(net, r)
        if volume:
            assert c.stable and c.negative == 0, c.note
        else:
            assert c.stable is False and c.negative >= 1, c.note


@pytest.mark.parametrize(
    "name",
    [
        "catenoid",
        "gabriel",
        "hanging-shell",
        "catenoid-film",
        "weingarten-patch",
        "equal-mesh",
        "sliding-vault",
    ],
)
def test_scenes_are_stable_and_their_bounds_cover_the_tolerance(name):
    """Every scene named here relaxes to a stable equilibrium; where a bound exists it is small (the
    relaxation met its tolerance; 1e-8 m covers every one measured, the largest 3.9e-11 m at these
    defaults)."""

    run = scenes.run(name)
    c = wg.certify(run.setup.net, run.result)
    assert c.stable, c.note
    assert np.isnan(c.bound) or c.bound < 1e-8, (c.bound, c.note)


def _catenoid_start(n_around, a, R=1.0, h=1.0):
    """A soap film on a tube between rings of radius R at separation h, its nodes placed on the
    catenoid r = a cosh(z/a) of neck a."""

    m = tube(n_around, n_around // 4, R, h)
    X = m.nodes.copy()
    X[:, :2] *= (a * np.cosh(X[:, 2] / a) / np.hypot(X[:, 0], X[:, 1]))[:, None]
    return wg.Net(nodes=X, triangles=m.triangles, triangle_stress=1.0).fix(m.boundary), m


@pytest.mark.parametrize("n_around", [24, 48])
def test_catenoid_branches_stable_and_unstable(n_around):
    """Between rings of radius 1 at separation 1 two catenoids R = a cosh(h/2a) exist (claim
    catenoid-film-area-separation): the larger neck (a = 0.848) stable, the smaller (a = 0.235) a
    saddle of index 1 (its axisymmetric mode).  Newton started on each converges to it (the
    regularised film), and the certificate tells them apart: no negative pivot on the stable one,
    exactly one on the other; the discrete necks approach the two roots."""
    from scipy.optimize import brentq, minimize_scalar

    f = lambda a: catenoid_ring_radius(a, 1.0) - 1.0  # noqa: E731
    fold = minimize_scalar(f, bounds=(1e-3, 1.0), method="bounded", options={"xatol": 1e-14}).x
    roots = {"stable": brentq(f, fold, 1.0), "unstable": brentq(f, 1e-3, fold)}
    for branch, a in roots.items():
        net, m = _catenoid_start(n_around, a)
        r = wg.newton(net, tol=1e-12)
        assert r.converged, (branch, r.summary())
        c = r.certificate
        neck = np.hypot(r.nodes[:, 0], r.nodes[:, 1])[np.abs(r.nodes[:, 2]) < 1e-9].mean()
        assert abs(neck - a) < 0.15 * a, (branch, neck, a)
        if branch == "stable":
            assert c.stable and c.negative == 0 and np.isfinite(c.bound), c.note
        else:
            assert c.stable is False and c.negative == 1 and c.zero == 0, c.note


def test_flat_membrane_spectrum_is_the_laplacian_s_at_second_order():
    """A flat square soap film (T = 2 N/m on [-1, 1]^2, edges held), certified along its normals:
    its stiffness is T times the cotangent Laplacian, on this right-triangle mesh the 5-point one,
    so lambda_min is exactly 8 T sin^2(pi / (2 (n - 1))) (to 1e-10); divided by the area per node
    h^2 it tends to the continuum's first Dirichlet mode T (pi^2/4 + pi^2/4) = T pi^2 / 2, at the
    observed order 2 (fitted, log error against log h).  The flat state is an exact equilibrium
    (every normal force exactly 0): its proved bound is the proof's underflow margin, a few
    subnormals (weingarten.rounding.ETA)."""

    T, hs, errs = 2.0, [], []
    for n in (11, 21, 41, 81):
        m = quad_grid(n, n)
        tri = np.concatenate([m.quads[:, [0, 1, 2]], m.quads[:, [0, 2, 3]]])
        net = wg.Net(nodes=m.nodes.copy(), triangles=tri, triangle_stress=T).fix(m.boundary)
        c = wg.certify(net, net.nodes, np.zeros_like(net.nodes))
        assert c.stable and (c.bound == 0.0 or (c.proved and c.bound < 1e-300))
        h = 2.0 / (n - 1)
        assert abs(c.lambda_min / (8 * T * np.sin(np.pi / (2 * (n - 1))) ** 2) - 1) < 1e-10
        hs.append(h)
        errs.append(abs(c.lambda_min / h**2 - T * np.pi**2 / 2) / (T * np.pi**2 / 2))
    order = float(np.polyfit(np.log(hs), np.log(errs), 1)[0])
    assert 1.9 < order < 2.1, (order, errs)


@pytest.mark.parametrize("n", [31, 51])
def test_lobpcg_path_matches_the_closed_form_and_bounds_the_error(n):
    """certify(eigen='lobpcg'), the path taken from LOBPCG_FROM free coordinates (no factorisation:
    LOBPCG with our multigrid's V-cycle as preconditioner): lambda_min of the springs grid is 8 q
    sin^2(pi / (2 (n - 1))) to 1e-8, and the bound holds against the direct solve within a factor
    10, as the factorised path's."""
    net = grid(n)[0]
    exact = wg.solve_linear(net).nodes
    r = wg.relax(net, tol=1e-6, method="dr")
    c = wg.certify(net, r.nodes, r.residuals, eigen="lobpcg")
    assert "LOBPCG" in c.note and c.stable
    assert abs(c.lambda_min / (8 * np.sin(np.pi / (2 * (n - 1))) ** 2) - 1) < 1e-8
    err = np.linalg.norm((r.nodes - exact).ravel())
    assert err <= c.bound <= 10 * err, (err, c.bound)
    with pytest.raises(ValueError, match="eigen must be"):
        wg.certify(net, r.nodes, r.residuals, eigen="arpack")


def test_a_straight_free_film_edge_is_not_stable():
    """A flat square film (T = 1 N/m) held on three edges, its fourth a free edge balanced by the
    in-plane loads T h at its nodes (an equilibrium to 3e-17), the edge nodes held in x: moving an
    edge node in the film's plane changes the area linearly, so those motions have no stiffness at
    all, one per edge node (the free-edge note of the scenes issue: a free edge with T > 0 is no
    stable equilibrium).  The certificate says so (9 zero pivots, no bound), as the dense
    eigenvalues of the same stiffness do (9 zeros, no negative)."""

    n = 11
    m = quad_grid(n, n, extent=((0, 1), (0, 1)))
    tri = np.concatenate([m.quads[:, [0, 1, 2]], m.quads[:, [0, 2, 3]]])
    X = m.nodes.copy()
    top = np.flatnonzero(np.isclose(X[:, 1], 1.0) & (X[:, 0] > 1e-9) & (X[:, 0] < 1 - 1e-9))
    net = wg.Net(nodes=X, triangles=tri, triangle_stress=1.0).fix(np.setdiff1d(m.boundary, top))
    net.loads[top, 1] = 1.0 / (n - 1)
    net.fix(top, "x")
    f = np.where(net.fixed, 0.0, forces_ref(net, net.nodes))
    assert np.abs(f).max() < 1e-15
    c = wg.certify(net, net.nodes, f)
    assert (
        c.stable is False and c.zero == len(top) == 9 and c.negative == 0 and c.bound == np.inf
    ), c.note
    free = ~net.fixed.reshape(-1)
    T, _ = normal_reduction(net, net.nodes, free)
    K = -(T.T @ jacobian(net, net.nodes)[free][:, free] @ T).toarray()
    ev = np.linalg.eigvalsh(0.5 * (K + K.T))
    assert (
        int((np.abs(ev) < 1e-10 * np.abs(ev).max()).sum()) == 9
        and ev.min() > -1e-10 * np.abs(ev).max()
    )
    # free in x too (still an equilibrium): the in-plane motions couple and the edge is a saddle;
    # the pivots of a diagonal-pivoting factorisation read 2 negative and 100 zero there, so
    # inertia() takes the dense eigenvalues
    net.fixed[top, 0] = False
    f = np.where(net.fixed, 0.0, forces_ref(net, net.nodes))
    c = wg.certify(net, net.nodes, f)
    assert np.abs(f).max() < 1e-15 and c.stable is False and (c.negative, c.zero) == (8, 2), c.note


def test_lobpcg_path_on_an_unstable_state_falls_back_to_the_inertia():
    """(An independent review's finding.)  On the unstable catenoid (a = 0.235) the multigrid of an
    indefinite stiffness cannot be built; certify(eigen='lobpcg') then factorises, and says: 1
    unstable mode."""
    from scipy.optimize import brentq, minimize_scalar

    f = lambda a: catenoid_ring_radius(a, 1.0) - 1.0  # noqa: E731
    fold = minimize_scalar(f, bounds=(1e-3, 1.0), method="bounded", options={"xatol": 1e-14}).x
    net, _ = _catenoid_start(24, brentq(f, 1e-3, fold))
    r = wg.newton(net, tol=1e-12)
    c = wg.certify(r.net, r.nodes, r.residuals, eigen="lobpcg")
    assert c.stable is False and c.negative == 1, c.note


def test_every_certificate_says_proved_or_estimated_and_which():
    """A springs net's certificate is proved by the M-matrix route and says so; a stable net with a
    strut by Newton-Kantorovich (weingarten.proofs.equilibrium), and so is a net with a plane slide;
    a net with a sphere slide (a constraint, certified through its KKT system) says 'first order'
    and why it is not proved; a net of films and folds is proved by Newton-Kantorovich (the folds'
    enclosure; until the folds were covered it said 'first order')."""
    lin = wg.relax(grid(11)[0])
    assert lin.certificate.proved and lin.certificate.kind.startswith("proved")
    assert "M-matrix" in lin.certificate.note
    net = grid(11)[0]
    net.q[0] = -0.05
    strut = wg.solve_linear(net)
    assert strut.certificate.proved and "Newton-Kantorovich" in strut.certificate.kind
    net = grid(11)[0]
    free = int(np.flatnonzero(~net.fixed[:, 0])[0])
    plane = net.copy().slide_on_plane(free, [0, 0, 1], net.nodes[free])
    assert wg.solve_linear(plane).certificate.proved
    net.slide_on_sphere(free, [0, 0, -3.0], float(np.linalg.norm(net.nodes[free] - [0, 0, -3.0])))
    slide = wg.relax(net, method="newton")
    assert not slide.certificate.proved and "first order" in slide.certificate.kind
    assert "not proved: the proof covers nodes sliding on planes" in slide.certificate.note
    film = wg.newton(NETS["folds"]())
    assert film.certificate.proved and "Newton-Kantorovich" in film.certificate.kind


@pytest.mark.parametrize("seed", range(5))
def test_bunch_kaufman_inertia_matches_the_eigenvalue_counts(seed):
    """Random symmetric matrices Q diag(lambda) Q^T with k negative eigenvalues (|lambda| in
    [1e-3, 1e3]), some with zero diagonal entries (no 1 x 1 pivot there): the Bunch-Kaufman count
    equals the count of the dense eigenvalues, and so does inertia()'s on the sparse matrix."""

    rng = np.random.default_rng(seed)
    m = 40
    k = int(rng.integers(1, m - 1))
    lam = 10.0 ** rng.uniform(-3, 3, m) * np.where(np.arange(m) < k, -1.0, 1.0)
    Q, _ = np.linalg.qr(rng.standard_normal((m, m)))
    A = (Q * lam) @ Q.T
    A = 0.5 * (A + A.T)
    if seed % 2:  # a saddle block with zero diagonal entries
        A[:2, :] = 0.0
        A[:, :2] = 0.0
        A[0, 1] = A[1, 0] = 1.0
    ev = np.linalg.eigvalsh(A)
    expect = (int((ev < 0).sum()), 0, int((ev > 0).sum()))
    assert bunch_kaufman_inertia(A) == expect
    assert inertia(sps.csc_matrix(A))[:3] == expect


def test_a_non_symmetric_stiffness_proved_stable_by_its_symmetric_part():
    """A saddle film under its own weight (w = 0.3 N/m^2, no potential: the stiffness is not
    symmetric, so the estimate knows no stability): the proof shows the symmetric part positive
    definite on the ball, and the certificate then says stable (every eigenvalue with a positive
    real part), proved."""
    m = quad_grid(5, 5)
    X = m.nodes.copy()
    X[m.boundary, 2] = 0.3 * (X[m.boundary, 0] ** 2 - X[m.boundary, 1] ** 2)
    net = wg.Net(
        X, triangles=m.triangles, triangle_stress=1.0, triangle_weight=0.3, springs=m.edges, q=0.2
    ).fix(m.boundary)
    c = wg.relax(net, tol=1e-8).certificate
    assert c.proved and c.stable is True and "symmetric part is positive definite" in c.note
