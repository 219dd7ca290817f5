"""weingarten.design: the equilibrium's derivatives over every element group held to central
differences of re-solved equilibria and by their Taylor remainder (order 2); the springs-only case
to the closed-form derivative of the direct solve (weingarten.design.springs_adjoint); refusals; the
optimiser on Liew's arch against the exact discrete optimum and the continuum closed form
(derivations/design.py), with a constraint, and the recovery of known force densities and film
stresses from a shape."""

import numpy as np
import pytest

import weingarten as wg
from tests.nets import grid
from tests.solvers.test_newton import NETS, _grid
from weingarten import closed_forms as cf
from weingarten.design import Equilibrium, Mechanism, optimise, solve
from weingarten.design import goals as G
from weingarten.design import parameters as P
from weingarten.design import springs_adjoint as gradients
from weingarten.design.optimise import Objective
from weingarten.gallery import design_cases as cases
from weingarten.gallery.design_cases import arch

RNG_SEED = 11


def _fields(net):
    """Every differentiable field of the net's groups that its laws use (pressures and weights only
    where the net has them: a random pressure on a closed film flips sign between triangles)."""
    out = []
    for g in net.groups.values():
        if not (len(g) or g.features()):
            continue
        for k in type(g).DERIVATIVES:
            if k.startswith(("stress_law", "pressure_law")):
                if getattr(g, k.split(".")[0]).varies:
                    out.append(k)
                continue
            if (k == "triangle_stress" and g.stress_law.varies) or (
                k == "triangle_pressure" and g.pressure_law.varies
            ):
                continue
            if k in ("triangle_pressure", "triangle_weight") and not np.any(getattr(g, k)):
                continue
            out.append(k)
    return out


def _linear_net():
    net, _ = grid(6)
    rng = np.random.default_rng(1)
    net.q[:] = rng.uniform(0.5, 2.0, len(net.q))
    net.loads[:, 2] = -0.1
    return net


def _law_net():
    """A film under its own weight (T = T0 + w (z - z0)) and a hydrostatic fill, held by springs."""
    m, X, tri = _grid(7)
    net = wg.Net(
        nodes=X,
        springs=m.edges,
        q=1.0,
        triangles=tri,
        stress_law={"kind": "own-weight", "T0": 0.1, "w": 0.05, "z0": 0.0},
        pressure_law={"kind": "hydrostatic", "p0": 0.02, "gamma": 0.05, "z0": 0.0},
    )
    return net.fix(m.boundary)


CASES = dict(NETS, linear=_linear_net, laws=_law_net)


def _params(net, name):
    ps = [P.Parameter(f) for f in _fields(net)]
    loaded = np.flatnonzero(np.any(net.loads != 0, axis=1))
    if len(loaded):
        ps.append(P.loads(loaded[:6], "z"))
    if name in ("linear", "bars"):
        held = np.flatnonzero(net.fixed[:, 2])
        ps.append(P.supports(held[:5], "z"))
    return ps


def _goals(net, rng):
    """A mix of quantities: positions, lengths, forces and the load path, reactions (where springs
    meet a support)."""
    X = net.nodes
    out = [G.Target(G.Positions(), 1.0, "positions", X.reshape(-1) + 0.1 * rng.normal(size=X.size))]
    if len(net.springs):
        L = np.linalg.norm(X[net.springs[:, 1]] - X[net.springs[:, 0]], axis=1)
        out += [
            G.Target(G.Lengths(), 0.5, "lengths", 0.9 * L),
            G.Target(G.Forces(np.arange(5)), 0.3, "forces", 0.1),
            G.load_path(0.01),
        ]
    held = np.flatnonzero(net.fixed.all(axis=1))
    out.append(G.Target(G.Reactions(held[:3]), 0.2, "reactions", 0.05))
    return out


def _problem(name):
    net = CASES[name]()
    rng = np.random.default_rng(RNG_SEED)
    prob = Objective(net, _params(net, name), _goals(net, rng), tol=1e-13)
    theta = prob.params.values(net)
    d = rng.normal(size=len(theta)) * np.maximum(np.abs(theta), 1e-2)
    return prob, theta, d


@pytest.mark.parametrize("name", list(CASES))
def test_gradient_matches_central_differences_on_every_group(name):
    """d/d eps of the objective along a random direction of every parameter at once: adjoint against
    central differences of re-solved equilibria (Newton to 1e-13, Richardson-extrapolated from steps
    1e-4 and 5e-5: a truncation error of order h^4), 1e-6 relative."""
    prob, theta, d = _problem(name)
    f, g = prob.objective(theta)

    def central(h):
        return (prob.objective(theta + h * d)[0] - prob.objective(theta - h * d)[0]) / (2 * h)

    fd = (4 * central(5e-5) - central(1e-4)) / 3
    assert abs(g @ d - fd) <= 1e-6 * max(abs(fd), 1e-3 * abs(f)), (name, g @ d, fd)


@pytest.mark.parametrize("name", ["linear", "everything", "laws"])
def test_taylor_remainder_falls_at_order_two(name):
    """|f(theta + eps d) - f(theta) - eps grad f . d| over four decades of eps: fitted slope 2; the
    same with a gradient 1 % wrong levels off at slope 1."""
    prob, theta, d = _problem(name)
    f0, g = prob.objective(theta)
    eps = np.logspace(-2, -5, 7)
    fs = [prob.objective(theta + e * d)[0] for e in eps]
    rem = [abs(fe - f0 - e * (g @ d)) for fe, e in zip(fs, eps)]
    slope = np.polyfit(np.log(eps), np.log(rem), 1)[0]
    assert abs(slope - 2.0) < 0.15, (slope, rem)
    wrong = [abs(fe - f0 - e * (1.01 * g @ d)) for fe, e in zip(fs, eps)]
    assert np.polyfit(np.log(eps[-3:]), np.log(wrong[-3:]), 1)[0] < 1.2


def test_springs_only_gradient_is_the_derivative_of_the_direct_solve():
    """q, loads and supports of a linear net: the design gradient equals the closed-form adjoint of
    weingarten.design.springs_adjoint and the forward derivative of the direct solve (1e-10)."""
    net = _linear_net()
    rng = np.random.default_rng(2)
    T = net.nodes + rng.normal(scale=0.1, size=net.nodes.shape)
    goal = G.Target(G.Positions(), 2.0, "", T.reshape(-1))  # g = |X - T|^2: dg/dx = 2 (X - T)
    f, grad, eq = wg.design.gradient(net, [P.force_densities()], [goal])
    X = eq.X
    ref = gradients.adjoint(net, X, 2 * (X - T))
    assert np.allclose(grad, ref, rtol=1e-10, atol=1e-12 * np.abs(ref).max())
    S = gradients.sensitivities(net, X)
    dx, _ = eq.sensitivity("q")
    assert np.allclose(dx.T.reshape(S.shape), S, atol=1e-12 * np.abs(S).max())
    # a load moves the free coordinates by L_FF^-1; a support by -L_FF^-1 L_FH: both columns of the
    # direct solve
    held = np.flatnonzero(net.fixed[:, 2])[:3]
    free = np.flatnonzero(~net.fixed[:, 2])
    dxs, _ = eq.sensitivity("nodes", 3 * held + 2)
    dxl, _ = eq.sensitivity("loads", 3 * free[:3] + 2)
    from weingarten.solvers.direct import laplacian

    L = laplacian(net).toarray()
    LFF = L[np.ix_(free, free)]
    assert np.allclose(
        dxl[3 * free + 2], np.linalg.solve(LFF, np.eye(len(free))[:, :3]), atol=1e-12
    )
    assert np.allclose(dxs[3 * free + 2], -np.linalg.solve(LFF, L[np.ix_(free, held)]), atol=1e-12)
    assert np.allclose(dxs[3 * held + 2], np.eye(3))


def test_quantities_derivatives_match_differences_at_fixed_state():
    """Each quantity's dh/dx against central differences of its own values (the state moved by
    hand)."""
    net = _linear_net()
    eq = solve(net)
    quads = np.array([[7, 8, 14, 13], [14, 15, 21, 20]])
    pts = eq.X + 0.01
    qs = [
        G.Lengths(),
        G.LengthRatios([[0, 5], [7, 9]]),
        G.Forces([1, 2]),
        G.LoadPath(),
        G.Planarity(quads),
        G.Smoothness(),
        G.DistanceToPoints(pts),
        G.Positions([3, 4], "xz"),
        G.Reactions(coords="z"),
    ]
    rng = np.random.default_rng(3)
    v = rng.normal(size=eq.n3)
    for q in qs:
        ev = q.evaluate(eq)
        h = 1e-6
        vals = []
        for s in (1, -1):
            e2 = object.__new__(Equilibrium)
            e2.__dict__.update(eq.__dict__)
            e2.X = eq.X + s * h * v.reshape(-1, 3)
            vals.append(q.evaluate(e2).value)
        fd = (vals[0] - vals[1]) / (2 * h)
        assert np.allclose(ev.dx @ v, fd, rtol=1e-6, atol=1e-8), type(q).__name__


@pytest.mark.parametrize("what", ["q", "supports"])
def test_vector_jacobian_by_adjoint_and_by_forward_agree(what):
    net = _linear_net()
    held = np.flatnonzero(net.fixed.all(axis=1))
    par = (
        P.force_densities(groups=np.arange(len(net.q)) % 4)
        if what == "q"  # the forward solves take one column per group, not per spring
        else P.supports(held, "z", groups=np.arange(len(held)) % 4)
    )
    prob = Objective(net, [par], [G.load_path()])
    theta = prob.params.values(net)
    eq = prob.state(theta)
    few = [G.Lengths(np.arange(3))]  # 3 rows < 4 parameters: adjoint
    many = [G.Lengths(np.arange(30))]  # 30 rows > 4: forward
    h1, j1 = prob.jacobian(eq, few)
    h2, j2 = prob.jacobian(eq, many)
    assert np.allclose(j1, j2[:3], rtol=1e-10, atol=1e-13)


def test_refusals_name_the_reason():
    net = _linear_net()
    eq = solve(net)
    off = eq.X.copy()
    off[20, 2] += 0.05
    with pytest.raises(ValueError, match="not an equilibrium .* at node 20"):
        Equilibrium(net, off)
    bad = eq.X.copy()
    bad[3, 0] = np.nan
    with pytest.raises(ValueError, match="node 3 has a non-finite"):
        Equilibrium(net, bad)
    with pytest.raises(ValueError, match="no parameter field 'triangle_stress'"):
        Objective(net, [P.film_stress()], [G.load_path()])
    free = int(np.flatnonzero(~net.fixed[:, 2])[0])
    with pytest.raises(ValueError, match=f"node {free} is free in z; only held coordinates"):
        Objective(net, [P.supports([free], "z")], [G.load_path()])
    with pytest.raises(ValueError, match="outside its bounds"):
        optimise(net, [P.force_densities(lower=5.0)], [G.load_path()])
    with pytest.raises(ValueError, match="vary the same value"):
        Objective(net, [P.force_densities([0, 1]), P.force_densities([1, 2])], [G.load_path()])
    # a flat film: the in-plane motions of its interior nodes change no area, so nothing determines
    # them
    from tests.nets import disk_film

    nodes, tris, rim = disk_film(2)
    film = wg.Net(nodes=nodes, triangles=tris, triangle_stress=1.0).fix(rim)
    with pytest.raises(Mechanism, match="mechanism"):
        Equilibrium(film, nodes)


# ---------------------------------------------------------------------- the analytical arch
def _optimise_arch(nv, lumping="consistent", **kw):
    return cases.optimise_arch(nv, lumping, tol=1e-12, **kw)


@pytest.mark.parametrize("nv", [6, 11, 100])
def test_arch_meets_the_exact_discrete_optimum(nv):
    """The optimiser's q, load path and rise against the exact discrete optimum
    (design-arch-load-path)."""
    r, rise = _optimise_arch(nv)
    N, d = nv - 1, 10.0
    Pn = d / N
    assert r.success, r.summary()
    assert abs(-r.theta[0] / cf.arch_optimum_Q(N, Pn, d) - 1) < 1e-7
    assert abs(r.objective / cf.arch_optimum_load_path(N, Pn, d) - 1) < 1e-12
    exact_rise = cf.arch_rise_even(N, d) if N % 2 == 0 else cf.arch_rise_odd(N, d)
    assert abs(rise / exact_rise - 1) < 1e-7


def test_arch_converges_to_the_continuum_at_order_two():
    """Rise and load path errors against sqrt(3) d/4 and rho d^2/sqrt(3) (Pastrana et al. (A.2),
    (A.3)) fall as N^-2 (fitted slope over N = 10..160).  With jax_fdm's lumping (rho d/nv on every
    node, supports too, so the interior carries (nv - 2)/nv of the load) the load path is the exact
    discrete optimum for P = rho d/nv, 1.005 % below the continuum's at 100 vertices (jax_fdm's test
    allows 1.1 %; its optimiser returns 57.1547606649 on this machine), and the rise is within 0.1 %
    (it does not depend on P)."""
    ns = np.array([11, 21, 41, 81, 161])
    errs_lp, errs_rise = [], []
    for nv in ns:
        r, rise = _optimise_arch(int(nv))
        errs_lp.append(abs(r.objective / (100 / np.sqrt(3)) - 1))
        errs_rise.append(abs(rise / (np.sqrt(3) * 10 / 4) - 1))
    for errs in (errs_lp, errs_rise):
        slope = np.polyfit(np.log(ns - 1), np.log(errs), 1)[0]
        assert abs(slope + 2) < 0.05, (slope, errs)
    r, rise = _optimise_arch(100, "jax_fdm")
    assert abs(r.objective / cf.arch_optimum_load_path(99, 10.0 / 100, 10.0) - 1) < 1e-12
    assert abs(r.objective / (100 / np.sqrt(3)) - 1) < 1.1e-2
    assert abs(rise / (np.sqrt(3) * 10 / 4) - 1) < 1e-3


@pytest.mark.parametrize("method", ["SLSQP", "trust-constr"])
def test_arch_with_its_rise_bounded(method):
    """Least load path with the rise held to at most 3 m (the free optimum is 4.33 m): the bound is
    active and the load path is the closed form's at that rise, Q = P N^2/(8 rise) (N even)."""
    nv, d = 21, 10.0
    N, Pn = nv - 1, d / (nv - 1)
    net = arch(nv)
    mid = nv // 2
    r = optimise(
        net,
        [P.force_densities(groups=np.zeros(nv - 1), lower=-1000.0, upper=-1e-3)],
        [G.load_path()],
        constraints=[G.Bound(G.Positions([mid], "z"), upper=3.0)],
        method=method,
        tol=1e-10,
    )
    Q = Pn * N**2 / (8 * 3.0)
    assert abs(r.nodes[mid, 2] - 3.0) < 1e-7, r.summary()
    assert abs(r.objective / cf.arch_load_path(Q, N, Pn, d) - 1) < 1e-7
    assert r.violation < 1e-7
    assert len(r.history["objective"]) >= 2 and np.all(np.isfinite(r.history["gradient_norm"]))


# ---------------------------------------------------------------------- recovering known parameters
def test_recovers_force_densities_from_the_shape():
    """A net relaxed with random q; its shape the target; from a start 50 % off, q to 1e-8 relative
    (the springs with both ends held do not act on the shape and are left out)."""
    rng = np.random.default_rng(4)
    net, _ = grid(8)
    net.q[:] = rng.uniform(0.5, 2.0, len(net.q))
    net.loads[:, 2] = -0.2
    Xt = solve(net).X.copy()
    held = net.fixed.all(axis=1)
    act = np.flatnonzero(~(held[net.springs[:, 0]] & held[net.springs[:, 1]]))
    start = net.copy()
    start.q[act] = net.q[act] * (1 + 0.5 * rng.choice([-1, 1], len(act)))
    free = np.flatnonzero(~held)
    r = optimise(
        start, [P.force_densities(act, lower=1e-3)], [G.target_positions(free, Xt[free])], tol=1e-15
    )
    assert r.method == "least-squares"
    assert np.abs(r.theta / net.q[act] - 1).max() < 1e-8, r.summary()


def test_recovers_force_densities_and_film_stress():
    """Springs and film triangles (four stress groups) relaxed with random q and T; from a start
    50 % off, both to 1e-8 relative."""
    rng = np.random.default_rng(5)
    m, X, tri = _grid(7)
    net = wg.Net(nodes=X, springs=m.edges, q=rng.uniform(0.5, 2, len(m.edges)), triangles=tri).fix(
        m.boundary
    )
    c = X[tri].mean(axis=1)
    grp = (c[:, 0] > 0).astype(int) + 2 * (c[:, 1] > 0)
    Tt = np.array([0.05, 0.1, 0.15, 0.2])
    net.triangle_stress = Tt[grp]
    net.loads[:, 2] = -0.05
    Xt = solve(net).X.copy()
    held = net.fixed.all(axis=1)
    act = np.flatnonzero(~(held[net.springs[:, 0]] & held[net.springs[:, 1]]))
    start = net.copy()
    start.q[act] = net.q[act] * (1 + 0.5 * rng.choice([-1, 1], len(act)))
    start.triangle_stress = (Tt * (1 + 0.5 * np.array([1, -1, 1, -1])))[grp]
    free = np.flatnonzero(~held)
    r = optimise(
        start,
        [P.force_densities(act, lower=1e-3), P.film_stress(groups=grp, lower=0.0)],
        [G.target_positions(free, Xt[free])],
        tol=1e-15,
    )
    assert np.abs(r.theta[: len(act)] / net.q[act] - 1).max() < 1e-8, r.summary()
    assert np.abs(r.theta[len(act) :] / Tt - 1).max() < 1e-8, r.summary()


# ---------------------------------------------------------------------- the command line
def test_design_command_writes_the_optimised_net(tmp_path, capsys):
    """`weingarten design` on the rise-bounded arch: the net written with the closed form's q, the
    history, the relaxed .vtu; a misspelt key is an error naming the nearest one."""
    import json

    from weingarten.cli.main import main

    nv = 21
    arch(nv).to_json(tmp_path / "arch.json")
    prob = {
        "net": "arch.json",
        "parameters": [{"field": "q", "groups": "shared", "lower": -1000, "upper": -1e-3}],
        "goals": [{"kind": "load_path"}],
        "constraints": [{"kind": "positions", "nodes": [nv // 2], "coords": "z", "upper": 3.0}],
    }
    (tmp_path / "p.json").write_text(json.dumps(prob))
    rc = main(
        [
            "design",
            str(tmp_path / "p.json"),
            "--out",
            str(tmp_path / "out.vtu"),
            "--history",
            str(tmp_path / "h.json"),
            "--save-net",
            str(tmp_path / "n.json"),
        ]
    )
    assert rc == 0, capsys.readouterr()
    Q = (10.0 / (nv - 1)) * (nv - 1) ** 2 / (8 * 3.0)
    assert np.allclose(wg.load_net(tmp_path / "n.json").q, -Q, rtol=1e-7)
    hist = json.loads((tmp_path / "h.json").read_text())
    assert hist["success"] and len(hist["history"]["objective"]) >= 2
    assert (tmp_path / "out.vtu").stat().st_size > 0
    prob["goals"] = [{"kind": "load_paths"}]
    (tmp_path / "p.json").write_text(json.dumps(prob))
    assert main(["design", str(tmp_path / "p.json"), "--out", str(tmp_path / "o.vtu")]) == 1
    assert "unknown kind 'load_paths' (did you mean 'load_path'?)" in capsys.readouterr().err


def test_equilibrium_fit_is_the_exact_shape_fit():
    """The parameters that balance the net at a shape it reached with random q and film T: found by
    one sparse linear solve (force-linear fields), to 1e-10; optimise(start='equilibrium') starts
    there and stops."""
    rng = np.random.default_rng(6)
    m, X, tri = _grid(7)
    net = wg.Net(
        nodes=X,
        springs=m.edges,
        q=rng.uniform(0.5, 2, len(m.edges)),
        triangles=tri,
        triangle_stress=0.1,
    ).fix(m.boundary)
    net.loads[:, 2] = -0.05
    Xt = solve(net).X.copy()
    held = net.fixed.all(axis=1)
    act = np.flatnonzero(~(held[net.springs[:, 0]] & held[net.springs[:, 1]]))
    start = net.copy()
    start.q[act] = 1.0
    start.triangle_stress = 0.3
    params = [P.force_densities(act, lower=1e-3), P.film_stress(groups="shared")]
    theta = wg.design.equilibrium_fit(start, params, Xt)
    assert np.abs(theta[:-1] / net.q[act] - 1).max() < 1e-10
    assert abs(theta[-1] / 0.1 - 1) < 1e-10
    free = np.flatnonzero(~held)
    r = optimise(
        start, params, [G.target_positions(free, Xt[free])], method="L-BFGS-B", start="equilibrium"
    )
    assert r.iterations <= 2 and np.abs(r.nodes - Xt).max() < 1e-10
    with pytest.raises(ValueError, match="acts on no free coordinate"):
        wg.design.equilibrium_fit(start, [P.force_densities()], Xt)
    with pytest.raises(ValueError, match="not linear in bar_length"):
        wg.design.equilibrium_fit(NETS["bars"](), [P.bar_lengths()], NETS["bars"]().nodes)


def test_matrix_free_jacobian_matches_the_matrix():
    """The least-squares Jacobian as a LinearOperator (forward and adjoint solves) against the dense
    one."""
    net = _linear_net()
    goals = [G.Target(G.Positions(), 1.0, "", 0.0), G.Target(G.Forces(np.arange(6)), 2.0, "", 0.0)]
    prob = Objective(
        net, [P.force_densities(), P.loads(np.flatnonzero(~net.fixed[:, 2])[:4], "z")], goals
    )
    theta = prob.params.values(net)
    eq = prob.state(theta)
    qs = [g.quantity for g in goals]
    scale = np.concatenate(
        [np.full(len(q.evaluate(eq).value), np.sqrt(g.weight)) for q, g in zip(qs, goals)]
    )
    h, J = prob.jacobian(eq, qs)
    _, op = prob.jacobian_operator(eq, qs, scale)
    rng = np.random.default_rng(7)
    v, u = rng.normal(size=J.shape[1]), rng.normal(size=J.shape[0])
    assert np.allclose(op @ v, scale * (J @ v), rtol=1e-10, atol=1e-12)
    assert np.allclose(op.rmatvec(u), J.T @ (scale * u), rtol=1e-10, atol=1e-12)


@pytest.mark.parametrize("name", ["laws", "everything", "volume", "folds"])
def test_film_jacobian_is_exact(name):
    """films.triangle_jacobian (claim discrete-triangle-stiffness) against central differences of
    the numpy reference forces, on perturbed states of nets with stress, weight, pressure and both
    height laws (2e-8 of the largest entry: the differences' own accuracy)."""
    net = CASES[name]()
    g = net.group("films")
    X = net.nodes + 0.05 * np.random.default_rng(0).normal(size=net.nodes.shape)
    J, Jf = g.jacobian(X).toarray(), g.jacobian_fd(X).toarray()
    assert np.abs(J - Jf).max() <= 2e-8 * np.abs(J).max()


def test_design_inputs_are_refused_with_the_reason():
    """A pinned parameter, conflicting goal keys, a bound in a goal, redundant constraints: each a
    ValueError naming it; Reactions() defaults to every held node; a Net does not alias the caller's
    arrays."""
    from weingarten.io import design_problem as dp

    with pytest.raises(ValueError, match="a value held fixed is not a parameter"):
        P.force_densities(lower=1.0, upper=1.0)
    net = _linear_net()
    base = {"net": net.to_dict(), "parameters": [{"field": "q"}]}
    with pytest.raises(ValueError, match="'minimise' and 'target' together"):
        dp.build({**base, "goals": [{"kind": "lengths", "minimise": True, "target": 1.0}]})
    with pytest.raises(ValueError, match=r"goals\[0\]: unknown key 'upper'"):
        dp.build({**base, "goals": [{"kind": "lengths", "upper": 1.0}]})
    with pytest.raises(ValueError, match=r"constraints\[0\]: unknown key 'target'"):
        dp.build(
            {
                **base,
                "goals": [{"kind": "load_path"}],
                "constraints": [{"kind": "forces", "target": 1.0}],
            }
        )
    eq = solve(net)
    held = np.flatnonzero(net.fixed.all(axis=1))
    assert np.allclose(G.Reactions().evaluate(eq).value, G.Reactions(held).evaluate(eq).value)
    mask = net.fixed.copy()
    X = net.nodes.copy()
    a = wg.Net(X, fixed=mask, springs=net.springs, q=net.q)
    a.fix([int(np.flatnonzero(~mask.any(axis=1))[0])])
    X[0, 0] += 1.0
    assert np.array_equal(mask, net.fixed) and a.nodes[0, 0] == net.nodes[0, 0]
    # two bars on the same pair of nodes: their multipliers are not determined
    bars = NETS["bars"]()
    bars.update(
        bars=np.concatenate([bars.bars, bars.bars[:1]]),
        bar_length=np.concatenate([bars.bar_length, bars.bar_length[:1]]),
    )
    with pytest.raises(Mechanism, match="redundant"):
        Equilibrium(bars, wg.newton(NETS["bars"](), tol=1e-13).nodes)


@pytest.mark.parametrize("name", ["folds", "everything"])
def test_fold_jacobian_is_exact(name):
    """folds.fold_jacobian and fold_angle_gradient against central differences of the numpy
    reference (forces and angles) on perturbed states (2e-8 of the largest entry)."""
    from weingarten.elements.folds import fold_angle_gradient, fold_angle_ref

    net = CASES[name]()
    g = net.group("folds")
    X = net.nodes + 0.05 * np.random.default_rng(0).normal(size=net.nodes.shape)
    J, Jf = g.jacobian(X).toarray(), g.jacobian_fd(X).toarray()
    assert np.abs(J - Jf).max() <= 2e-8 * np.abs(J).max()
    grad = fold_angle_gradient(X, g.folds)
    h = 1e-6
    for f in (0, len(g.folds) // 2, len(g.folds) - 1):
        for a in range(4):
            for c in range(3):
                Xp, Xm = X.copy(), X.copy()
                Xp[g.folds[f, a], c] += h
                Xm[g.folds[f, a], c] -= h
                fd = (fold_angle_ref(Xp, g.folds)[f] - fold_angle_ref(Xm, g.folds)[f]) / (2 * h)
                assert abs(grad[f, a, c] - fd) <= 1e-7 * max(1.0, np.abs(grad[f]).max())


def test_fold_angle_gradient_is_the_generated_closed_form():
    """weingarten.elements.folds.fold_angle_gradient (numpy, vectorised) against the generated
    fold_angle_gradient that the claim design-fold-angle-gradient proves, on every fold of a
    perturbed net (to 1e-12 relative)."""
    from weingarten._generated.closed_forms import fold_angle_gradient as generated
    from weingarten.elements.folds import fold_angle_gradient

    net = CASES["folds"]()
    g = net.group("folds")
    X = net.nodes + 0.05 * np.random.default_rng(2).normal(size=net.nodes.shape)
    grad = fold_angle_gradient(X, g.folds)
    for f, fold in enumerate(g.folds):
        ref = np.array(generated(*X[fold].ravel())).reshape(4, 3)
        assert np.abs(grad[f] - ref).max() <= 1e-12 * np.abs(ref).max(), f


def test_elastic_bar_force_derivative_is_the_generated_closed_form():
    """elastic_bars.force_derivative (elastic_length, elastic_EA) is the generated
    elastic_bar_tension_derivatives (claim design-parameter-derivatives) times the unit vector, bar
    by bar."""
    from weingarten._generated.closed_forms import elastic_bar_tension_derivatives as generated

    net = CASES["elastic-bars"]()
    grp = net.group("elastic_bars")
    X = net.nodes + 0.02 * np.random.default_rng(5).normal(size=net.nodes.shape)
    D = {name: grp.force_derivative(X, name).toarray() for name in ("elastic_length", "elastic_EA")}
    for e, (i, j) in enumerate(grp.elastic_bars):
        d = X[j] - X[i]
        L = np.linalg.norm(d)
        dL0, dEA = generated(L, grp.elastic_length[e], grp.elastic_EA[e])
        for name, dt in (("elastic_length", dL0), ("elastic_EA", dEA)):
            np.testing.assert_allclose(
                D[name][3 * i : 3 * i + 3, e], dt * d / L, rtol=1e-12, atol=1e-15
            )
            np.testing.assert_allclose(
                D[name][3 * j : 3 * j + 3, e], -dt * d / L, rtol=1e-12, atol=1e-15
            )


def test_a_misspelt_coordinate_is_refused_where_it_is_written():
    """'coords': 'zz' in a design file was accepted and named z once: a silent no-op of the typo.
    Every place that takes coords (files, goals, parameters, Net.fix) refuses it by name."""
    from weingarten.io import design_problem as dp

    net = _linear_net()
    base = {"net": net.to_dict(), "parameters": [{"field": "q"}], "goals": [{"kind": "load_path"}]}
    bad = {"kind": "positions", "nodes": [2], "coords": "zz", "upper": 1.0}
    with pytest.raises(ValueError, match=r"constraints\[0\]: coords 'zz' names z twice"):
        dp.build({**base, "constraints": [bad]})
    with pytest.raises(ValueError, match=r"parameters\[0\]: coords 'xw' has 'w'"):
        dp.build({**base, "parameters": [{"field": "nodes", "nodes": [2], "coords": "xw"}]})
    with pytest.raises(ValueError, match="positions: coords 'zz'"):
        G.Positions([2], "zz")
    with pytest.raises(ValueError, match="reactions: coords must be letters"):
        G.Reactions([0], "")
    with pytest.raises(ValueError, match="fix: coords 'yy'"):
        net.copy().fix([2], "yy")


@pytest.mark.parametrize("method", ["L-BFGS-B", "SLSQP", "trust-constr"])
def test_a_trial_point_without_an_equilibrium_is_stepped_back(method):
    """Four springs of one shared q >= 0 hung from a square's corners, the load path 2q + 1/(4q)
    minimised: the optimiser's first step tries q = 0, where no spring holds the node. That point
    is given a value far above any seen and the optimiser steps back to the optimum 1/(2 sqrt 2)
    N/m (before, the whole run raised)."""
    X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    net = wg.Net(
        X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0, loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]
    ).fix([0, 1, 2, 3])
    res = optimise(net, P.force_densities(groups="shared", lower=0.0), G.load_path(), method=method)
    assert res.success and abs(res.theta[0] - 1 / (2 * np.sqrt(2))) < 1e-6, res.summary()
    assert abs(res.objective - np.sqrt(2)) < 1e-10  # 2q + 1/(4q) at its minimum
    if res.stats["failed_trial_points"]:
        assert "q = 0" in res.stats["first_failure"]
    assert all(np.isfinite(res.history["objective"]))


def test_refinement_recovers_the_digits_an_inexact_factorisation_loses():
    """The stiffness L_FF of a 41^2 grid whose tension coefficients span 1e-6 to 5 N/m, factorised
    in single precision: alone its solution misses by 1e-6 of the right-hand side or more;
    refined (as the design's direct solve refines every solution) it meets 1e-12, measured
    against the double-precision product A x."""
    from scipy.sparse.linalg import splu

    from weingarten.design.equilibrium import refined_solve
    from weingarten.solvers.direct import laplacian

    net = grid(41)[0]
    rng = np.random.default_rng(3)
    net.q = 10.0 ** rng.uniform(-6, np.log10(5.0), len(net.q))
    F = np.flatnonzero(~net.fixed[:, 2])
    A = laplacian(net).tocsc()[F][:, F].tocsc()
    b = rng.standard_normal(len(F))

    class Single:
        lu = splu(A.astype(np.float32))

        def solve(self, r):
            return self.lu.solve(r.astype(np.float32)).astype(float)

    scale = np.abs(b).max()
    assert np.abs(b - A @ Single().solve(b)).max() > 1e-6 * scale
    assert np.abs(b - A @ refined_solve(Single(), A, b)).max() <= 1e-12 * scale
