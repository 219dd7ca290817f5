"""weingarten.proofs.kkt: the proved KKT ball against 50-digit references.

Two references: the discrete catenary of a hanging chain of bars (its horizontal tension found by
mpmath at 50 digits, weingarten.scenes.equal_mesh.discrete_catenary: the chain's exact positions
and tensions), and the KKT point of Appendix D's closed film with folds at a prescribed volume,
solved at 50 digits by a chord iteration on the forces written in mpmath from textbook formulas
(tests.proofs.mp_forces).  The exact point must lie inside the proved ball, the bound within 1 % of
the true distance; a compressed arch is not proved stable; dependent constraints (the equal-mesh
net's taut straight rows) are not proved, and the reason says why.
"""

import mpmath as mp
import numpy as np
import pytest

import weingarten as wg
from tests.proofs.mp_forces import film_forces, fold_forces, volume
from weingarten import scenes
from weingarten.elements.volume import volume_hessian_ref
from weingarten.proofs import normal_reduction, prove_constrained
from weingarten.scenes.equal_mesh import discrete_catenary
from weingarten.system import jacobian

mp.mp.dps = 50

M, L0, P = 8, 0.1, 1.0
SPAN = 0.7 * M * L0


def _chain(sign=1.0):
    """The chain of M bars of length L0 between (0, 0, 0) and (SPAN, 0, 0), loads P down, started
    on the exact catenary (sign 1: hanging; -1: the inverted arch, in compression)."""
    y, z, H = discrete_catenary(M, L0, SPAN, P)
    X = np.stack([y, np.zeros(M + 1), sign * z], 1)
    net = wg.Net(X, bars=[[k, k + 1] for k in range(M)], bar_length=L0).fix([0, M])
    net.loads[1:M, 2] = -P
    return net, X, H


def _catenary_mp():
    """The exact chain at 50 digits: its nodes and tensions (mpf)."""
    with mp.workdps(50):
        Lm, Sm, Pm = mp.mpf(L0), mp.mpf(SPAN), mp.mpf(P)
        V = [Pm * (M - 1) / 2 - k * Pm for k in range(M)]
        H = mp.findroot(
            lambda h: mp.fsum(Lm * h / mp.sqrt(h * h + v * v) for v in V) - Sm,
            (mp.mpf(10) ** -30, Pm * M * M),
            solver="anderson",
        )
        y, z = [mp.mpf(0)], [mp.mpf(0)]
        for v in V:
            c = mp.sqrt(H * H + v * v)
            y.append(y[-1] + Lm * H / c)
            z.append(z[-1] - Lm * v / c)
        return y, z, [mp.sqrt(H * H + v * v) for v in V]


def test_a_hanging_chain_of_bars_is_proved_around_its_50_digit_catenary():
    """Started 2 cm off the catenary and relaxed to 1e-9: the exact chain lies inside the ball,
    the bound within 1 % of its distance; the multipliers (the bars' negated tensions) within their
    proved error of the exact tensions; stable."""
    net, X, _ = _chain()
    net.nodes[1:M, 0] += 0.02
    r = wg.relax(net, tol=1e-9)
    assert r.converged
    p = prove_constrained(net, r.nodes)
    assert p is not None and p.stable
    y, z, t = _catenary_mp()
    dist = float(
        mp.sqrt(
            mp.fsum(
                (mp.mpf(float(r.nodes[k, 0])) - y[k]) ** 2
                + mp.mpf(float(r.nodes[k, 1])) ** 2
                + (mp.mpf(float(r.nodes[k, 2])) - z[k]) ** 2
                for k in range(M + 1)
            )
        )
    )
    assert dist <= p.error_2 <= 1.01 * dist, (dist, p.error_2)
    gap = max(abs(mp.mpf(float(mu)) + tk) for mu, tk in zip(p.multipliers, t))
    assert gap <= p.multiplier_error
    assert p.multiplier_error < 1e-6 * float(max(t))


def test_a_state_moved_beyond_its_bound_is_not_certified_closer_than_it_is():
    """The relaxed chain moved by 3 times its bound: the new bound covers the new distance."""
    net, X, _ = _chain()
    r = wg.relax(net, tol=1e-7)
    p = prove_constrained(net, r.nodes)
    y, z, _ = _catenary_mp()
    exact = np.array([[float(y[k]), 0.0, float(z[k])] for k in range(M + 1)])
    v = np.random.default_rng(0).standard_normal((M + 1, 3))
    v[[0, M]] = 0.0
    Y = r.nodes + 3 * p.error_2 * v / np.linalg.norm(v)
    q = prove_constrained(net, Y)
    moved = np.linalg.norm(Y - exact)
    assert q is not None and q.error_2 >= moved * (1 - 1e-6) and moved > 2 * p.error_2


def test_an_arch_in_compression_is_proved_but_not_stable():
    """The inverted catenary under the same loads: an isolated KKT point (proved), its bars in
    compression, so K + r B^T B is not positive definite for any penalty: not proved stable, and
    the certificate says unstable."""
    net, X, _ = _chain(sign=-1.0)
    p = prove_constrained(net, X)
    assert p is not None and not p.stable
    assert (p.multipliers > 0).all()  # mu = -t: compression
    c = wg.certify(net, X, np.zeros_like(X))
    assert c.stable is False


def test_dependent_constraints_are_not_proved_and_say_why():
    """The equal-mesh net's rows along the vault are taut and straight between the fixed arches:
    their bars' gradients are dependent (a self-stress), the multipliers undetermined."""
    run = scenes.run("equal-mesh", n_x=3, m=4)
    why = []
    assert prove_constrained(run.setup.net, run.result.nodes, why=why) is None
    assert "dependent" in why[0] and "statically" in why[0]
    assert "dependent" in run.result.certificate.note


def _sphere_exact(net, X, iterations=8):
    """The KKT point of the closed film (film nodes along their normals) at 50 digits: a chord
    iteration z <- z + A^-1 F(z) on F = [T^T (f + mu grad V); V - V0], A the float KKT matrix."""
    free = ~net.fixed.reshape(-1)
    T, _ = normal_reduction(net, X, free)
    Td = T.toarray()
    g = net.group("volume")
    tris = g.volume_triangles
    V0 = mp.mpf(float(g.volume_target))
    _, grad = volume([[mp.mpf(float(v)) for v in row] for row in X], tris)
    gf = Td.T @ np.array([float(v) for row in grad for v in row])[free]
    fg, folds = net.group("films"), net.group("folds")
    S = float(folds.fold_S[0])
    Xm = [[mp.mpf(float(v)) for v in row] for row in X]
    f0 = film_forces(Xm, fg.triangles, 1.0)
    f1 = fold_forces(Xm, folds.folds, S)
    f0 = np.array([float(a + b) for u, v in zip(f0, f1) for a, b in zip(u, v)])[free]
    mu0 = -float(gf @ (Td.T @ f0)) / float(gf @ gf)
    H = jacobian(net, X) + mu0 * volume_hessian_ref(X, tris)
    K = Td.T @ (-H.toarray()[np.ix_(free, free)]) @ Td
    A = np.block([[K, -gf[:, None]], [-gf[None, :], np.zeros((1, 1))]])
    Ai = mp.matrix(np.linalg.inv(A).tolist())
    Tm = mp.matrix(Td.tolist())
    idx = np.flatnonzero(free)
    z = mp.matrix([0] * Td.shape[1] + [mu0])
    for _ in range(iterations):
        ty = Tm * mp.matrix([z[i] for i in range(Td.shape[1])])
        Xy = [[mp.mpf(float(v)) for v in row] for row in X]
        for a, i in enumerate(idx):
            Xy[i // 3][i % 3] += ty[a]
        f = film_forces(Xy, fg.triangles, 1.0)
        ff = fold_forces(Xy, folds.folds, S)
        V, grad = volume(Xy, tris)
        mu = z[Td.shape[1]]
        tot = mp.matrix(
            [f[i // 3][i % 3] + ff[i // 3][i % 3] + mu * grad[i // 3][i % 3] for i in idx]
        )
        F = Tm.T * tot
        Fz = mp.matrix(list(F) + [V - V0])
        z = z + Ai * Fz
    return Td, z, mp.norm(Fz)


@pytest.mark.parametrize("tol", [1e-6, 1e-9])
def test_a_closed_film_with_folds_at_a_prescribed_volume_is_proved_around_its_50_digit_kkt_point(
    tol,
):
    """Appendix D's sphere (icosphere of 42 nodes, T = 1 N/m, S = 0.05 N, V0 the unit sphere's):
    the 50-digit KKT point lies inside the proved ball, the bound within 1 % of the distance; its
    pressure within the proved multiplier error."""
    run = scenes.run("weingarten-sphere", subdivisions=1, relax_options={"tol": tol})
    net, X = run.setup.net, run.result.nodes
    p = prove_constrained(net, X)
    assert p is not None and p.stable
    Td, z, res = _sphere_exact(net, X)
    assert res < mp.mpf(10) ** -40
    m = Td.shape[1]
    dist = float(mp.norm(mp.matrix(Td.tolist()) * mp.matrix([z[i] for i in range(m)])))
    assert dist <= p.error_2 <= 1.01 * dist, (dist, p.error_2)
    assert abs(mp.mpf(float(p.multipliers[0])) - z[m]) <= p.multiplier_error
