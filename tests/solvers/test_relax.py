"""relax() against independent references: the direct sparse solve, exact discrete solutions,
the closed-form P = q^2, and Laplace's law for a pressurised soap film."""

import json
import subprocess
import sys

import numpy as np
import pytest

import weingarten as wg
from tests.nets import delaunay, disk_film, grid, ring
from weingarten.measure import quad_cell_stress
from weingarten.solvers.driver import source


def size(net):
    return np.ptp(net.nodes, axis=0).max()


@pytest.mark.parametrize("n", [5, 20, 40])
def test_grid_matches_direct_solve(n):
    net, _ = grid(n)
    r = wg.relax(net, tol=1e-12)
    X = wg.solve_linear(net).nodes
    assert r.converged, r.summary()
    assert np.abs(r.nodes - X).max() < 1e-9 * size(net)


@pytest.mark.parametrize("seed", [0, 1])
def test_random_delaunay_six_decades_of_q_matches_direct_solve(seed):
    net, _ = delaunay(150, seed=seed, q_decades=6)
    assert net.q.max() / net.q.min() > 1e5
    r = wg.relax(net, tol=1e-13)
    X = wg.solve_linear(net).nodes
    assert r.converged, r.summary()
    assert np.abs(r.nodes - X).max() < 1e-9 * size(net)


def test_viscous_damping_reaches_the_same_equilibrium():
    net, _ = grid(12)
    r = wg.relax(net, tol=1e-11, damping="viscous", viscous=0.1)
    X = wg.solve_linear(net).nodes
    assert r.converged and np.abs(r.nodes - X).max() < 1e-9 * size(net)


@pytest.mark.parametrize("q1, q2", [(1.0, 1.0), (3.0, 0.5)])
def test_ring_net_matches_exact_discrete_solution(q1, q2):
    net, exact = ring(24, 10, q1, q2)
    r = wg.relax(net, tol=1e-13)
    assert r.converged, r.summary()
    assert np.abs(r.nodes - exact).max() < 1e-10 * size(net)


def test_cell_stress_product_is_q_squared_before_and_after_relaxation():
    q = 2.5
    net, quads = grid(15, q=q)
    _, P0 = quad_cell_stress(net.nodes, quads, q)
    r = wg.relax(net, tol=1e-12)
    _, P1 = quad_cell_stress(r.nodes, quads, q)
    rng = np.random.default_rng(0)
    _, P2 = quad_cell_stress(
        r.nodes + 0.3 * rng.normal(size=r.nodes.shape), quads, q
    )  # any deformation
    for P in (P0, P1, P2):
        assert np.abs(P - q * q).max() < 1e-12 * q * q


def test_result_is_in_equilibrium_globally():
    net, _ = grid(10)
    net.loads[55] = [0.0, 0.0, -0.3]
    r = wg.relax(net, tol=1e-12)
    total = r.reactions.sum(axis=0) + net.loads.sum(axis=0) + r.residuals.sum(axis=0)
    assert np.abs(total).max() < 1e-12 * r.reference_force * net.n_nodes
    assert np.allclose(r.spring_forces, net.q * r.spring_lengths)
    assert len(r.history["residual"]) == r.iterations and r.history["residual"][-1] <= 1e-12


def test_iteration_cap_stops_with_a_reason():
    net, _ = grid(30)
    r = wg.relax(net, tol=1e-12, max_iterations=20)
    assert not r.converged and "iteration cap 20" in r.reason and r.iterations == 20
    assert np.all(np.isfinite(r.nodes)) and 0 <= r.worst_node < net.n_nodes


def test_callback_can_stop_the_run():
    net, _ = grid(20)
    seen = []
    r = wg.relax(net, chunk=1, callback=lambda it, x, res: seen.append(it) or it >= 5)
    assert r.reason == "stopped by callback" and seen[:5] == [1, 2, 3, 4, 5]


def test_pressurised_soap_film_follows_laplace_law():
    """A flat disk film of stress T under pressure p becomes a spherical cap of radius R = 2T/p;
    the error in the cap height falls under refinement (second order expected)."""
    T, p, a = 1.0, 0.8, 1.0
    R = 2 * T / p
    h_exact = R - np.sqrt(R * R - a * a)
    errs = []
    for rings in (4, 8):
        nodes, tri, boundary = disk_film(rings, a)
        net = wg.Net(nodes=nodes, triangles=tri, triangle_stress=T, triangle_pressure=p).fix(
            boundary
        )
        net.nodes[:, 2] += 0.05 * (
            1 - np.linalg.norm(nodes[:, :2], axis=1) ** 2
        )  # start off the plane
        r = wg.relax(net, tol=1e-11)
        assert r.converged, r.summary()
        errs.append(abs(r.nodes[0, 2] - h_exact))
    assert errs[1] < errs[0] / 2.5, errs


def test_springs_only_scene_compiles_no_triangle_code(tmp_path):
    src = source(("springs",))
    assert "triangle" not in src and "pressure" not in src and "weight" not in src
    code = (
        "import sys, numpy as np, weingarten as wg\n"
        "sys.path.insert(0, {!r})\n"
        "from nets import grid\n"
        "net, _ = grid(8)\n"
        "r = wg.relax(net)\n"
        "assert r.converged\n"
        "from weingarten.elements import films\n"
        "assert not any(k.signatures for k in (films.triangle_stress_forces, "
        "films.triangle_stiffness,\n                                      "
        "films.triangle_max_force)), 'triangle kernels were compiled'\nfrom weingarten import "
        "closed_forms as cf\nassert cf.triangle_area_gradient.signatures == [], 'triangle gradient "
        "was compiled'\nprint('ok', "
        "r.features)\n".format(str(__import__("pathlib").Path(__file__).parents[1]))
    )
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert p.returncode == 0 and "ok ('springs',)" in p.stdout, p.stdout + p.stderr


def test_cli_relax_round_trip_and_bad_input(tmp_path):
    net, _ = grid(6)
    inp = net.to_json(tmp_path / "in.json")
    out = tmp_path / "out.json"
    run = lambda *a: subprocess.run(
        [sys.executable, "-m", "weingarten.cli", "relax", *a],  # noqa: E731
        capture_output=True,
        text=True,
    )
    p = run("--net", str(inp), "--out", str(out), "--tol", "1e-12")
    assert p.returncode == 0, p.stderr
    d = json.loads(out.read_text())
    X = wg.solve_linear(net).nodes
    assert d["converged"] and np.abs(np.array(d["nodes"]) - X).max() < 1e-9
    bad = tmp_path / "bad.json"
    bad.write_text('{"nodes": [[0, 0, 0], [1, 0, 0]], "springs": [[0, 1, -1]], "fixed": [0]}')
    out2 = tmp_path / "out2.json"
    p = run("--net", str(bad), "--out", str(out2))
    assert p.returncode == 1 and "spring 0 has tension coefficient q = -1" in p.stderr
    assert "Traceback" not in p.stderr and not out2.exists()
    p = run("--net", str(inp), "--out", str(out2), "--max-iterations", "3")
    assert p.returncode == 1 and "did not converge" in p.stderr and not out2.exists()


def _spring_triangle_net(n=9, **kw):
    net0, quads = grid(n, saddle=False)
    tri = np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
    return wg.Net(
        nodes=net0.nodes, springs=net0.springs, q=net0.q, triangles=tri, fixed=net0.fixed, **kw
    )


@pytest.mark.parametrize(
    "kw",
    [
        dict(triangle_stress=-0.2, triangle_weight=0.05),  # hanging, compression
        dict(
            triangle_weight=0.05, stress_law=wg.StressLaw("own-weight", T0=-0.2, w=0.05)
        ),  # T(z) law
        dict(triangle_stress=0.3, triangle_pressure=0.05),  # pressurised cushion
    ],
    ids=["hanging-compression", "own-weight-law", "pressure"],
)
def test_nonlinear_nets_match_newton(kw):
    from weingarten.solvers.newton import newton

    net = _spring_triangle_net(**kw)
    r = wg.relax(net, tol=1e-13)
    rn = newton(net, tol=1e-13)
    assert r.converged and rn.converged, (r.summary(), rn.summary())
    assert np.abs(r.nodes - rn.nodes).max() < 1e-9 * size(net)
    assert np.abs(r.nodes[:, 2]).max() > 1e-3  # the load really moved the net


def test_divergence_stops_with_the_last_finite_state():
    """A closed film under a pressure larger than its tension can hold (p = 4 > 2T/R = 2) inflates
    without bound."""
    from tests.nets import icosphere

    X, F = icosphere(1)
    net = wg.Net(nodes=X, triangles=F, triangle_stress=1.0, triangle_pressure=4.0).fix(0)
    r = wg.relax(net, tol=1e-10, max_iterations=200000)
    assert not r.converged and r.reason.startswith("diverged"), r.reason
    assert np.all(np.isfinite(r.nodes)) and np.isfinite(r.residual) and r.reference_force > 1e-3
    assert 0 <= r.worst_node < net.n_nodes


def test_stall_stops_with_a_reason():
    """An inflated pure soap-film bubble at prescribed volume whose mesh degenerates (see
    test_elements_constraints) when every node keeps its full force balance (film_tangent='off': the
    regularised film converges, tests/elements/test_tangent.py)."""
    from tests.nets import degenerating_bubble

    net = degenerating_bubble()
    r = wg.relax(net, tol=1e-10, stall_window=3000, film_tangent="off")
    assert not r.converged and r.reason.startswith("stalled"), r.reason
    assert np.all(np.isfinite(r.nodes)) and 0 <= r.worst_node < net.n_nodes


def test_progress_bar_on_request_and_silent_otherwise(capsys):
    net, _ = grid(40)
    wg.relax(net, tol=1e-12, chunk=16, progress=True, progress_after=0.0)
    assert "relax" in capsys.readouterr().err
    wg.relax(net, tol=1e-12, chunk=16, progress=False)
    assert capsys.readouterr().err == ""


def test_start_positions_reach_the_same_equilibrium_faster():
    net, _ = grid(30)
    X = wg.solve_linear(net).nodes
    cold = wg.relax(net, tol=1e-12)
    rng = np.random.default_rng(4)
    warm = wg.relax(net, tol=1e-12, x0=X + 1e-6 * rng.normal(size=X.shape))
    assert warm.converged and np.abs(warm.nodes - X).max() < 1e-9 * size(net)
    assert warm.iterations < cold.iterations
    with pytest.raises(ValueError, match="x0: expected shape"):
        wg.relax(net, x0=X[:-1])
    bad = X.copy()
    bad[7, 1] = np.nan
    with pytest.raises(ValueError, match="x0: node 7 has a non-finite"):
        wg.relax(net, x0=bad)


def test_nested_relaxation_reaches_the_direct_solution_with_fewer_fine_iterations():
    from weingarten.solvers.nested import prolong_grid, relax_nested

    sizes = [21, 41, 81]
    nets = [grid(s)[0] for s in sizes]
    r = relax_nested(nets, lambda k, X: prolong_grid(X, sizes[k - 1]), tol=1e-12)
    X = wg.solve_linear(nets[-1]).nodes
    cold = wg.relax(nets[-1], tol=1e-12)
    assert r.converged and np.abs(r.nodes - X).max() < 1e-9 * size(nets[-1])
    # measured: 259 fine iterations against 475 from a cold start (0.55); 0.33 at 301^2 with tol
    # 1e-10
    assert r.history["levels"][-1][1] < 0.7 * cold.iterations


@pytest.mark.parametrize("stretch", [10.0, 100.0])
def test_a_start_far_from_equilibrium_converges_to_the_tolerance_it_was_given(stretch):
    """Free nodes started 10x and 100x out (the member forces at the start are 10-100x those at
    equilibrium): the reported residual and one recomputed here with numpy (largest free-node force
    over the largest spring force, both at the returned positions) are at most tol, and the
    positions are the direct solve's."""
    net, _ = grid(20)
    X = wg.solve_linear(net).nodes
    free = ~net.fixed.any(axis=1)
    x0 = X.copy()
    x0[free] *= stretch
    tol = 1e-10
    r = wg.relax(net, tol=tol, x0=x0)
    assert r.converged, r.summary()
    assert r.residual <= tol
    g = net.groups["springs"]
    f = g.forces_ref(r.nodes) + net.loads
    s = net.springs
    fmax = (net.q * np.linalg.norm(r.nodes[s[:, 1]] - r.nodes[s[:, 0]], axis=1)).max()
    assert np.linalg.norm(f[free], axis=1).max() <= tol * fmax
    assert np.abs(r.nodes - X).max() < 1e-8 * size(net)


def test_result_spring_lengths_and_forces_are_those_of_the_returned_positions():
    """r.spring_lengths (the numba kernel, from the driver's arrays) against numpy lengths of
    r.nodes, and r.spring_forces = q L (zero-length springs), on a net of varied q."""
    net, _ = delaunay(60, seed=3, q_decades=2)
    r = wg.relax(net, tol=1e-12)
    s = net.springs
    L = np.linalg.norm(r.nodes[s[:, 1]] - r.nodes[s[:, 0]], axis=1)
    assert r.converged and np.allclose(r.spring_lengths, L, rtol=1e-14, atol=0)
    assert np.allclose(r.spring_forces, net.q * L, rtol=1e-14, atol=0)
