"""weingarten.proofs.equilibrium: the proved ball against 50-digit mpmath equilibria.

The reference is the equilibrium of the reduced problem the proof is about (film nodes along their
normals at the state, weingarten.proofs.normal_reduction), solved at 50 digits by mpmath: a chord
iteration y <- y + A G(y) with A the float inverse of the reduced stiffness and G the film's
forces written here from the textbook area gradient (grad_i area = n x (x_k - x_j) / 2), in
mpmath.  The proved equilibrium must lie inside the proved ball, the bound within 1 % of the true
distance; a state moved beyond its bound is not certified as closer than it is; a film in
compression (unstable) is not proved.
"""

import mpmath as mp
import numpy as np
import pytest

import weingarten as wg
from tests.nets import grid
from tests.proofs.mp_forces import film_forces, fold_forces
from weingarten import scenes
from weingarten.gallery.nets import quad_grid
from weingarten.proofs import normal_reduction, prove_equilibrium, why_not_proved_equilibrium
from weingarten.solvers.direct import laplacian
from weingarten.system import jacobian

mp.mp.dps = 50


def _saddle(n, T=1.0, rise=0.3):
    m = quad_grid(n, n)
    X = m.nodes.copy()
    X[m.boundary, 2] = rise * (X[m.boundary, 0] ** 2 - X[m.boundary, 1] ** 2)
    return wg.Net(X, triangles=m.triangles, triangle_stress=T).fix(m.boundary)


def _exact(net, X, iterations=12, w=0.0, p=0.0, T_film=1.0):
    """The reduced problem's equilibrium at 50 digits: (T, y*) with x* = X + T y*."""
    free = ~net.fixed.reshape(-1)
    T, _ = normal_reduction(net, X, free)
    Td = T.toarray()
    K = Td.T @ (-jacobian(net, X).toarray()[np.ix_(free, free)]) @ Td
    A = mp.matrix(np.linalg.inv(K).tolist())
    Tm = mp.matrix(Td.tolist())
    Xf = [mp.mpf(float(v)) for v in X.reshape(-1)]
    idx = np.flatnonzero(free)
    y = mp.matrix([0] * Td.shape[1])
    for _ in range(iterations):
        ty = Tm * y
        Xy = list(Xf)
        for k, i in enumerate(idx):
            Xy[i] = Xf[i] + ty[k]
        Xy3 = [Xy[3 * i : 3 * i + 3] for i in range(net.n_nodes)]
        f = film_forces(Xy3, net.triangles, T_film, net.springs.tolist(), net.q.tolist(), w, p)
        if "folds" in net.groups:
            g = net.group("folds")
            ff = fold_forces(Xy3, g.folds, float(g.fold_S[0]))
            f = [[a + b for a, b in zip(u, v)] for u, v in zip(f, ff)]
        ff = mp.matrix([f[i // 3][i % 3] for i in idx])
        G = Tm.T * ff
        y = y + A * G
    return Td, y, mp.norm(G)


@pytest.mark.parametrize("n", [5, 7])
@pytest.mark.parametrize("tol", [1e-4, 1e-7])
def test_the_50_digit_equilibrium_is_inside_the_proved_ball_and_the_bound_is_tight(n, tol):
    net = _saddle(n)
    X = wg.relax(net, tol=tol).nodes
    p = prove_equilibrium(net, X)
    assert p is not None and p.stable and p.kappa < 1
    Td, y, res = _exact(net, X)
    assert res < mp.mpf(10) ** -40  # the reference converged
    dist = float(mp.norm(mp.matrix(Td.tolist()) * y))
    assert dist <= p.error_2 <= 1.01 * dist, (dist, p.error_2)
    assert p.unique_within >= p.radius


@pytest.mark.parametrize("w, p", [(0.3, 0.0), (0.0, 0.4), (0.3, 0.4)])
def test_a_film_with_weight_and_pressure_is_proved_around_its_50_digit_equilibrium(w, p):
    """Weight and pressure make the stiffness non-symmetric (no potential): the proof then
    inverts K itself (sigma_min from K^T K); the 50-digit equilibrium lies inside the ball, the
    bound within 1 % of the distance.  A weighted film gets no tangential regularisation, so
    springs on its edges (q = 0.2 N/m) hold its nodes in the surface."""
    m = quad_grid(5, 5)
    net = wg.Net(
        _saddle(5).nodes,
        triangles=m.triangles,
        triangle_stress=1.0,
        triangle_weight=w,
        triangle_pressure=p,
        springs=m.edges,
        q=0.2,
    ).fix(m.boundary)
    X = wg.relax(net, tol=1e-6).nodes
    q = prove_equilibrium(net, X)
    assert q is not None and q.stable
    Td, y, res = _exact(net, X, w=w, p=p)
    assert res < mp.mpf(10) ** -40
    dist = float(mp.norm(mp.matrix(Td.tolist()) * y))
    assert dist <= q.error_2 <= 1.01 * dist, (dist, q.error_2)


def test_a_film_with_folds_and_pressure_is_proved_around_its_50_digit_equilibrium():
    """Appendix D's open patch (triangles T = 1 N/m, folds S = 0.1 N, pressure 0.8 N/m^2): the
    folds' stiffness is not symmetric, and their angle is enclosed by mpmath's interval atan2; the
    50-digit equilibrium (the folds' forces written here from the angle between unit normals) lies
    inside the ball, the bound within 1 % of the distance."""
    run = scenes.run("weingarten-patch", rings=3, relax_options={"tol": 1e-7})
    net, X = run.setup.net, run.result.nodes
    assert set(net.groups) == {"films", "folds"}
    q = prove_equilibrium(net, X)
    assert q is not None and q.stable
    Td, y, res = _exact(net, X, p=0.8)
    assert res < mp.mpf(10) ** -40
    dist = float(mp.norm(mp.matrix(Td.tolist()) * y))
    assert dist <= q.error_2 <= 1.01 * dist, (dist, q.error_2)


def test_a_state_moved_beyond_its_bound_is_not_certified_closer_than_it_is():
    """X moved by 3 times its proved bound in a random direction: the new proof's bound is at
    least the new state's true distance from the 50-digit equilibrium (it does not certify the
    moved state inside the old bound).  The film carries springs on every edge (q = 0.05 N/m), so
    no node is reduced to its normal and both states share one exact equilibrium."""
    net = _saddle(5)
    m = quad_grid(5, 5)
    net = wg.Net(net.nodes, triangles=m.triangles, triangle_stress=1.0, springs=m.edges, q=0.05)
    net = net.fix(m.boundary)
    X = wg.relax(net, tol=1e-6).nodes
    p = prove_equilibrium(net, X)
    Td, y, _ = _exact(net, X)
    rng = np.random.default_rng(0)
    v = Td @ rng.standard_normal(Td.shape[1])
    free = ~net.fixed.reshape(-1)
    Y = X.reshape(-1).copy()
    Y[free] += 3 * p.error_2 * v / np.linalg.norm(v)
    Y = Y.reshape(-1, 3)
    q = prove_equilibrium(net, Y)
    ystar = np.array([float(t) for t in (mp.matrix(Td.tolist()) * y)])
    moved = np.linalg.norm(X.reshape(-1)[free] + ystar - Y.reshape(-1)[free])
    assert q is not None and q.error_2 >= moved * (1 - 1e-6) and moved > 2 * p.error_2


def test_a_film_in_compression_is_not_proved_stable():
    """T = -1 N/m on the saddle: the reduced stiffness is negative definite, so no ball closes
    and the certificate says unstable."""
    net = _saddle(5, T=-1.0)
    X = wg.relax(_saddle(5), tol=1e-8).nodes
    assert prove_equilibrium(net, X) is None
    assert wg.certify(net, X, np.zeros_like(X)).stable is False


def test_nets_outside_the_proof_say_why():
    X = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    net = wg.Net(X, triangles=[[0, 1, 2]], triangle_stress=1.0, bars=[[0, 1]], bar_length=1.0)
    assert "bars" in why_not_proved_equilibrium(net)
    net = wg.Net(X, springs=[[0, 1]], q=1.0).slide_on_sphere(2, [0, 0, 0], 1.0)
    assert "sphere slides" in why_not_proved_equilibrium(net)


def test_certificates_of_film_scenes_are_proved():
    """A relaxed saddle film's Result: proved, stable, its bound the proof's."""
    r = wg.relax(_saddle(9), tol=1e-8)
    c = r.certificate
    assert c.proved and c.stable and "Newton-Kantorovich" in c.kind
    assert c.bound == c.proof.error_2 and r.verdict.endswith("stable (proved)")


@pytest.mark.parametrize("tol, least", [(1e-2, 1e-6), (1e-6, 1e-10)])
def test_kappa_bounds_the_stiffness_change_from_the_state_to_the_ball_s_centre(tol, least):
    """A state off its equilibrium, so that the Newton step delta is not 0: the stiffness at the
    ball's centre X + T delta, computed here in float64, differs from the one at X by at most
    kappa lambda_low, as the proof's enclosure says (the enclosure holds the Jacobian over the
    whole ball, the centre included).  Relaxed to 1e-2 the ball's own radius dominates the change;
    relaxed to 1e-6 the radius is about delta^2 and the change from X to the centre (about delta)
    dominates: the enclosure must add it, not cancel it."""
    net = _saddle(7)
    X = wg.relax(net, tol=tol).nodes
    p = prove_equilibrium(net, X)
    assert p is not None
    free = ~net.fixed.reshape(-1)
    T, _ = normal_reduction(net, X, free)
    K0 = (T.T @ (-jacobian(net, X)[free][:, free]) @ T).toarray()
    K1 = (T.T @ (-jacobian(net, p.center)[free][:, free]) @ T).toarray()
    change = np.linalg.norm(K1 - 0.5 * (K0 + K0.T), 2)
    assert change > least * np.linalg.norm(K0, 2)  # the centre is not the state
    assert change <= p.kappa * p.lambda_low * (1 + 1e-9)


def _kkt_exact(net):
    """The exact equilibrium of a springs net with plane slides at 50 digits: the linear KKT system
    [[-K, G^T], [G, 0]] [x; mu] = [-b; d] over the free coordinates, in mpmath."""

    n = net.n_nodes
    L = laplacian(net).toarray()
    free = np.flatnonzero(~net.fixed.reshape(-1))
    g = net.group("slides")
    m, k = len(free), len(g.slide_nodes)
    A = mp.zeros(m + k, m + k)
    rhs = mp.zeros(m + k, 1)
    pos = {int(v): a for a, v in enumerate(free)}
    X = net.nodes
    for a, v in enumerate(free):
        i, c = divmod(int(v), 3)
        rhs[a] = -mp.mpf(float(net.loads[i, c]))
        for j in range(n):
            if L[i, j] == 0:
                continue
            w = 3 * j + c
            if w in pos:
                A[a, pos[w]] += mp.mpf(float(L[i, j]))
            else:
                rhs[a] -= mp.mpf(float(L[i, j])) * mp.mpf(float(X[j, c]))
    for r, (i, prm) in enumerate(zip(g.slide_nodes.tolist(), g.slide_params)):
        for c in range(3):
            A[pos[3 * i + c], m + r] = -mp.mpf(float(prm[c]))
            A[m + r, pos[3 * i + c]] = mp.mpf(float(prm[c]))
        rhs[m + r] = mp.mpf(float(prm[3]))
    sol = mp.lu_solve(A, rhs)
    out = [[mp.mpf(float(v)) for v in row] for row in X]
    for a, v in enumerate(free):
        out[int(v) // 3][int(v) % 3] = sol[a]
    return out


def test_nodes_sliding_on_planes_are_proved_around_the_50_digit_kkt_solution():
    """A 6 x 6 springs grid on a saddle, one side's inner nodes sliding on the inclined plane
    0.6 y + 0.8 z = d through their start instead of held: the proof moves them in the plane
    (two exact in-plane directions, the start shifted onto the plane in ball arithmetic); the
    50-digit solution of the KKT system lies inside the bound, within 1 % of it."""
    net, _ = grid(6)
    side = [i for i in range(net.n_nodes) if np.isclose(net.nodes[i, 0], 1.0)]
    inner = [i for i in side if abs(net.nodes[i, 1]) < 0.99]
    net.fixed[inner] = False
    n = np.array([0.0, 0.6, 0.8])
    for i in inner:
        net.slide_on_plane(i, n, net.nodes[i])
    X = wg.relax(net, tol=1e-6).nodes
    p = prove_equilibrium(net, X)
    assert p is not None and p.stable
    exact = _kkt_exact(net)
    dist = float(
        mp.sqrt(
            mp.fsum(
                (mp.mpf(float(X[i, c])) - exact[i][c]) ** 2
                for i in range(net.n_nodes)
                for c in range(3)
            )
        )
    )
    assert dist <= p.error_2 <= 1.01 * dist, (dist, p.error_2)
