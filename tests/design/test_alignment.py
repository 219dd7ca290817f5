"""weingarten.design.alignment: the per-triangle second fundamental form against quadrics
(exact Hessians) and spheres (-I/R), the misalignment's closed form (s1 - s2)(k1 - k2) sin(2 phi)/2
on tensors of known directions, its derivative against central differences, and the optimisation of
a hanging shell's q towards stress directions along curvature directions (the paper's closing
question)."""

import numpy as np
import pytest

from weingarten import scenes
from weingarten.design import goals as G
from weingarten.design import optimise, solve
from weingarten.design import parameters as P
from weingarten.design.alignment import Alignment, angles, misalignment, stencils, tensors
from weingarten.gallery.nets import icosphere, quad_grid


@pytest.mark.parametrize("n", [11, 21])
def test_second_fundamental_form_is_the_quadric_hessian(n):
    """z = a x^2/2 + b x y + c y^2/2 on a quad grid: at the centre the fit tends to the Hessian at
    second order (the error falls by 3.5 or more when h halves; 0.039 at 11 x 11, 0.0097 at 21 x
    21)."""
    H = np.array([[0.6, 0.2], [0.2, -1.2]])
    errs = []
    for m_ in (n, 2 * n - 1):
        g = quad_grid(m_, m_)
        X = g.nodes.copy()
        X[:, 2] = 0.5 * (
            H[0, 0] * X[:, 0] ** 2 + 2 * H[0, 1] * X[:, 0] * X[:, 1] + H[1, 1] * X[:, 1] ** 2
        )
        st, w, _, _ = stencils(g.triangles, g.edges, len(X))
        _, b, nrm, _ = tensors(X[st], w, np.zeros((len(st), 3)))
        c = X[g.triangles].mean(axis=1)
        t = int(np.argmin(np.linalg.norm(c[:, :2], axis=1)))
        errs.append(np.abs(b[t][:2, :2] - H).max())
    assert errs[1] < errs[0] / 3.5 and errs[1] < 0.04 * (11 / n) ** 2, errs


def test_second_fundamental_form_of_a_sphere():
    """Outward normals: b = -I/R on every triangle of an icosphere, to 2 % at 1280 triangles (the
    folds' sign)."""
    m = icosphere(3, 2.0)
    st, w, _, _ = stencils(m.triangles, np.zeros((0, 2), int), len(m.nodes))
    _, b, n, _ = tensors(m.nodes[st], w, np.zeros((len(st), 3)))
    ev = np.linalg.eigvalsh(b)[:, [0, 1]]  # the two tangent eigenvalues (the normal's is 0)
    assert np.abs(ev + 0.5).max() < 0.02 * 0.5, (ev.min(), ev.max())


def test_misalignment_is_its_closed_form():
    """c = n . axial(sigma b - b sigma) = (s1 - s2)(k1 - k2) sin(2 phi)/2 for tangent tensors, phi
    from the first curvature direction d to the first stress direction t1 about n (here d is t1
    turned by psi: phi = -psi)."""
    rng = np.random.default_rng(0)
    k = 50
    n = rng.normal(size=(k, 3))
    n /= np.linalg.norm(n, axis=1)[:, None]
    t1 = np.cross(n, rng.normal(size=(k, 3)))
    t1 /= np.linalg.norm(t1, axis=1)[:, None]
    t2 = np.cross(n, t1)
    phi = rng.uniform(-np.pi, np.pi, k)
    s1, s2, k1, k2 = (rng.normal(size=k) for _ in range(4))
    d = np.cos(phi)[:, None] * t1 + np.sin(phi)[:, None] * t2
    dp = np.cross(n, d)
    sig = (
        s1[:, None, None] * t1[:, :, None] * t1[:, None, :]
        + s2[:, None, None] * t2[:, :, None] * t2[:, None, :]
    )
    b = (
        k1[:, None, None] * d[:, :, None] * d[:, None, :]
        + k2[:, None, None] * dp[:, :, None] * dp[:, None, :]
    )
    c = misalignment(sig, b, n)
    assert np.allclose(c, (s1 - s2) * (k1 - k2) * np.sin(-2 * phi) / 2, atol=1e-12)


def _shell(n=9):
    sc = scenes.get("hanging-shell")
    p = {k: v.default for k, v in sc.params.items()}
    p.update(n=n, openings=0)
    return sc.build(p).net


def test_alignment_derivative_matches_central_differences():
    """The complex-step dh/dx and the direct dh/dq of the alignment against central differences."""
    net = _shell()
    eq = solve(net)
    al = Alignment()
    ev = al.evaluate(eq)
    rng = np.random.default_rng(1)
    v = rng.normal(size=eq.n3)
    h = 1e-6
    vals = []
    for s in (1, -1):
        e2 = type(eq).__new__(type(eq))
        e2.__dict__.update(eq.__dict__)
        e2.X = eq.X + s * h * v.reshape(-1, 3)
        vals.append(al.evaluate(e2).value)
    assert np.allclose(ev.dx @ v, (vals[0] - vals[1]) / (2 * h), rtol=1e-6, atol=1e-9)
    dq = rng.normal(size=len(net.q))
    D = al.direct(eq, "q")
    q0 = net.q.copy()
    out = []
    for s in (1, -1):
        net.q = q0 + s * h * dq
        out.append(al.evaluate(eq).value)
    net.q = q0
    assert np.allclose(D @ dq, (out[0] - out[1]) / (2 * h), rtol=1e-6, atol=1e-9)


def test_hanging_shell_stress_turns_towards_curvature():
    """Figures 1-5's shell (9 x 9, no openings): adjusting q (bounds 0.5..2 q0) lowers the
    area-weighted mean angle between the springs' principal stress and the principal curvature
    directions at least threefold in 40 iterations (measured 17.4 to 4.8 degrees; the shape moves by
    18 % of its sag: the report shows both), at an equilibrium, the springs still in tension."""
    net = _shell()
    eq = solve(net)
    a0 = angles(eq.X, net.triangles, net.springs, net.q)
    r = optimise(
        net,
        [P.force_densities(lower=0.5, upper=2.0)],
        [G.Target(Alignment(), 1.0, "alignment", 0.0)],
        method="L-BFGS-B",
        max_iterations=40,
    )
    a1 = angles(r.nodes, net.triangles, net.springs, r.net.q)

    def mean(a):
        ok = ~np.isnan(a["phi"])
        return np.sum(a["phi"][ok] * a["area"][ok]) / a["area"][ok].sum()

    assert mean(a1) < mean(a0) / 3, (np.degrees(mean(a0)), np.degrees(mean(a1)))
    assert r.equilibrium.residual < 1e-9
    assert np.all(r.net.q > 0)


def test_saddle_spring_and_film_net_turns_towards_curvature():
    """The doubly-curved (anticlastic) spring-and-film net (cases.saddle_net, 9 x 9): its one-way
    diagonals put the springs' stress directions near 45 degrees off the curvature directions; q
    within 0.1..10 q0 turns them (the mean angle falls at least fivefold in 40 iterations; measured
    41 to 6 degrees at 13 x 13), P and M of
    (12) stay positive, and the triangles left with the largest angles have springs' stress more
         nearly isotropic
    than the net's median (the measure's way out)."""
    from weingarten.gallery.design_cases import alignment_study

    a = alignment_study(9, iterations=40, bounds=(0.1, 10.0), case="saddle")
    assert a["before"]["mean_deg"] > 35, a["before"]["mean_deg"]
    assert a["after"]["mean_deg"] < a["before"]["mean_deg"] / 5, (
        a["before"]["mean_deg"],
        a["after"]["mean_deg"],
    )
    assert min(a["after"]["M"][0], a["after"]["P"][0]) > 0
    assert a["worst"]["anisotropy"] < a["worst"]["anisotropy_all"], a["worst"]
