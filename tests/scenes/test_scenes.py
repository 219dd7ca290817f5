"""The paper's scenes, each held to its oracle (weingarten.scenes), plus refinement studies that fit
the observed order of convergence (log error against log h) and assert it against theory."""

import json

import numpy as np
import pytest

from weingarten import measure, scenes
from weingarten.cli.main import main
from weingarten.gallery import nets


@pytest.mark.parametrize("name", sorted(scenes.names()))
def test_scene_meets_its_oracle(name):
    run = scenes.run(name)
    assert run.result is None or run.result.converged, run.result.summary()
    assert run.ok, run.table()


def test_gabriel_affine_motion_keeps_P_exactly():
    """Zero-length springs are linear: an affine boundary motion moves every node affinely, so every
    patch's P is unchanged to solver tolerance (not merely to the patch scatter)."""
    run = scenes.run("gabriel", n_points=800, saddle=0.0)
    assert run.ok, run.table()
    assert run.checks[0].value < 1e-9


def _order(name, param, values, err_of, h_of):
    errs, hs = [], []
    for v in values:
        run = scenes.run(name, **{param: v})
        assert run.result.converged, run.result.summary()
        errs.append(err_of(run))
        hs.append(h_of(run))
    return scenes.observed_order(hs, errs), errs


def test_catenoid_continuum_error_is_second_order():
    """(8) discretised with q1/q2 = (h2/h1)^2: the discrete solution is a second-order
    approximation."""

    def err(run):
        return float(np.abs(run.result.nodes - run.setup.data["continuum"]).max())

    def h(run):
        return max(run.setup.data["h1"], run.setup.data["h2"])

    errs, hs = [], []
    for n_around, n_along in ((24, 9), (48, 17), (96, 33)):
        run = scenes.run("catenoid", n_around=n_around, n_along=n_along)
        errs.append(err(run))
        hs.append(h(run))
    order = scenes.observed_order(hs, errs)
    assert 1.8 < order < 2.3, (order, errs)


def test_soap_weight_sag_is_second_order():
    order, errs = _order(
        "soap-weight",
        "rings",
        (4, 8, 16),
        lambda r: abs(r.result.nodes[0, 2] - _sag(r)),
        lambda r: 1.0 / r.params["rings"],
    )
    assert 1.7 < order < 2.6, (order, errs)


def _sag(run):
    from weingarten.scenes.films import soap_weight_sag

    p = run.params
    return soap_weight_sag(p["a"], p["T0"], p["w"])


def test_soap_weight_sag_oracle_matches_a_shallow_film_limit():
    """The shooting oracle against an independent limit: for a light film (w a / T0 -> 0), 2T0 H = w
    gives the shallow membrane T0 lap z = w, z = w (r^2 - a^2)/(4 T0), so z_c -> -w a^2 / (4 T0)."""
    from weingarten.scenes.films import soap_weight_sag

    w = 1e-4
    assert soap_weight_sag(1.0, 1.0, w) == pytest.approx(-w / 4, rel=1e-3)


def test_weingarten_sphere_pressure_error_falls_at_second_order():
    errs = []
    for sub in (1, 2):
        run = scenes.run("weingarten-sphere", subdivisions=sub)
        errs.append(run.checks[1].value)
    assert errs[1] < errs[0] / 3, errs  # a factor 4 per halving of h expected


def test_curvature_estimator_is_second_order_on_a_sphere_and_a_catenoid():
    hs, eh = [], []
    for s in (2, 3, 4):
        m = nets.icosphere(s, 2.0)
        c = measure.curvature(m.nodes, m.triangles)
        eh.append(np.nanmax(np.abs(c["H"] + 0.5)))
        hs.append(2.0**-s)
        assert np.allclose(c["K"], 0.25, atol=0.05)
    assert 1.8 < scenes.observed_order(hs, eh) < 2.3
    errs = []
    for n in (40, 80, 160):
        r = nets.ring_net(n, n // 2 + 1, 1.0)
        u, v = r.uv.T
        X = np.stack([np.cosh(v) * np.cos(u), np.cosh(v) * np.sin(u), v], 1)
        c = measure.curvature(X, r.triangles)
        rows = np.arange(len(X)) // n
        i = (rows >= 2) & (rows <= n // 2 - 2)
        errs.append(np.nanmax(np.abs(c["K"][i] + 1 / np.cosh(v[i]) ** 4)))
        # principal directions: along the parallels and meridians
        par = np.stack([-np.sin(u[i]), np.cos(u[i]), 0 * u[i]], 1)
        ang = measure.direction_angle(c["d1"][i], par)
        assert np.max(np.minimum(ang, np.pi / 2 - ang)) < 0.05
    assert 1.8 < scenes.observed_order([1 / 40, 1 / 80, 1 / 160], errs) < 2.3


def test_quad_metric_of_an_exact_grid():
    m = nets.quad_grid(5, 4, extent=((0, 4), (0, 6)))
    met = measure.quad_metric(m.nodes, m.quads)
    assert (
        np.allclose(met["a11"], 1.0)
        and np.allclose(met["a22"], 4.0)
        and np.allclose(met["a12"], 0.0)
    )
    assert np.allclose(met["d02"], np.sqrt(5)) and np.allclose(met["d13"], np.sqrt(5))


def test_triangle_stress_of_a_film_and_of_springs():
    m = nets.triangular_net(6, 6, 1.0)
    sig = measure.triangle_stress(m.nodes, m.triangles, T=2.0)
    assert np.allclose(sig[:, :2, :2], 2.0 * np.eye(2)) and np.allclose(sig[:, 2], 0.0)
    # an equilateral spring lattice: sum over a cell q l l / A = isotropic with M = sqrt(3) q
    # (interior)
    sig = measure.triangle_stress(m.nodes, m.triangles, m.edges, 1.0)
    interior = np.all(np.isin(m.triangles, m.interior()), axis=1)
    Mv, P = measure.invariants(sig[interior])
    assert np.allclose(Mv, np.sqrt(3)) and np.allclose(P, 3.0)


def test_nets_generators_topology():
    m = nets.quad_grid(9, 9, holes=[lambda x, y: x**2 + y**2 < 0.2])
    assert len(m.nodes) == 72 and m.quads.shape == (48, 4)
    r = nets.quad_grid(9, 9, rotate45=True)
    d = r.nodes[r.edges[:, 1]] - r.nodes[r.edges[:, 0]]
    assert np.allclose(np.abs(d[:, 0]), np.abs(d[:, 1]))  # every spring at 45 degrees
    h = nets.hexagonal_net(6, 5)
    assert np.bincount(h.edges.ravel()).max() == 3
    g = nets.gabriel_net(300, seed=2)
    e, _ = nets.gabriel_edges(g.nodes[:, :2])
    P = g.nodes[:, :2]
    for i, j in e[:200]:  # no point strictly inside the diametral circle
        c, r2 = (P[i] + P[j]) / 2, np.sum((P[i] - P[j]) ** 2) / 4
        d2 = np.sum((P - c) ** 2, axis=1)
        d2[[i, j]] = np.inf
        assert d2.min() >= r2 * (1 - 1e-12)


def test_trace_lines_follow_a_uniform_field():
    m = nets.quad_grid(11, 11)
    field = np.tile([1.0, 0.0, 0.0], (len(m.triangles), 1))
    L = measure.trace_lines(m.nodes, m.triangles, field, [len(m.triangles) // 2])[0]
    assert (
        np.allclose(L[:, 1], L[0, 1])
        and L[:, 0].min() == pytest.approx(-1)
        and L[:, 0].max() == pytest.approx(1)
    )


def test_cli_scenes_and_outputs(tmp_path, capsys):
    assert main(["scenes"]) == 0
    assert "Figure 12" in capsys.readouterr().out
    out = tmp_path / "cat.json"
    assert (
        main(
            [
                "relax",
                "catenoid",
                "--set",
                "n_around=24",
                "--set",
                "n_along=9",
                "--out",
                str(out),
                "--picture",
                str(tmp_path / "cat"),
            ]
        )
        == 0
    )
    d = json.loads(out.read_text())
    assert (
        d["scene"]["ok"] and d["converged"] and len(d["fields"]["node"]["error"]) == len(d["nodes"])
    )
    assert (tmp_path / "cat.png").stat().st_size > 1000 and (tmp_path / "cat.svg").exists()
    obj = tmp_path / "cat.obj"
    assert (
        main(["relax", "catenoid", "--set", "n_around=24", "--set", "n_along=9", "--out", str(obj)])
        == 0
    )
    lines = obj.read_text().splitlines()
    assert sum(l.startswith("v ") for l in lines) == 24 * 9 and any(
        l.startswith("l ") for l in lines
    )
    vtu = tmp_path / "cat.vtu"
    assert (
        main(["relax", "catenoid", "--set", "n_around=24", "--set", "n_along=9", "--out", str(vtu)])
        == 0
    )
    import meshio

    mesh = meshio.read(vtu)
    assert len(mesh.points) == 24 * 9 and "error" in mesh.point_data
    capsys.readouterr()
    assert main(["relax", "catenoid", "--set", "bogus=1", "--out", str(tmp_path / "x.json")]) == 1
    assert "no parameter 'bogus'" in capsys.readouterr().err
    assert main(["relax", "nope", "--out", str(tmp_path / "x.json")]) == 1
    assert main(["relax", "catenoid", "--out", str(tmp_path / "x.stl")]) == 1
    assert not (tmp_path / "x.json").exists() and not (tmp_path / "x.stl").exists()


def test_pure_own_weight_film_masses_use_the_current_stress():
    """Regression: the masses of a film whose stress follows T(z) were computed with T = 0 (the law
    is evaluated in the force pass) and the run diverged at iteration 9."""
    run = scenes.run("soap-weight", rings=4)
    assert run.result.converged and run.result.iterations < 5000, run.result.summary()


@pytest.mark.parametrize("name", ["asymptotic-minimal", "principal-minimal"])
def test_minimal_scenes_on_enneper_are_exact_and_second_order(name):
    """Enneper's surface in curvature-line coordinates is a harmonic cubic: the spring grid relaxes
    onto it exactly; the measured H (estimator error only) then falls at second order."""
    hs, eh = [], []
    for n in (21, 41, 81):
        run = scenes.run(name, n=n, frame="enneper")
        assert run.ok, run.table()
        hs.append(run.setup.data["h"])
        eh.append(run.checks[3].value)
    assert 1.7 < scenes.observed_order(hs, eh) < 2.3, eh


@pytest.mark.parametrize("name", ["asymptotic-minimal", "principal-minimal"])
def test_minimal_scenes_with_cables_converge_under_refinement(name):
    """The cable frames of Figures 13 and 15: a12, a11 - a22 and H in the central region fall under
    refinement; the observed orders (0.4-0.9) are below the 2 of a smooth problem (the fixed
    corners)."""
    hs, errs = [], []
    for n in (21, 41, 81):
        run = scenes.run(name, n=n)
        assert run.ok, run.table()
        hs.append(run.setup.data["h"])
        errs.append([c.value for c in run.checks[:3]])
    errs = np.array(errs)
    for k in range(3):
        assert np.all(np.diff(errs[:, k]) < 0), errs
        assert scenes.observed_order(hs, errs[:, k]) > 0.3, errs


def test_tchebychev_diagonals_errors_fall_at_second_order():
    a = scenes.run("tchebychev-diagonals", n=21)
    b = scenes.run("tchebychev-diagonals", n=41)
    for ca, cb in zip(a.checks, b.checks):
        if "closed form" in ca.name or "kappa_diag" in ca.name:
            assert ca.value / cb.value > 3.0, (ca.name, ca.value, cb.value)  # h halves: a factor ~4


@pytest.mark.parametrize("openings,beta", [(0, 0.0), (4, 0.0), (4, 1.0)])
def test_hanging_shell_variants(openings, beta):
    """Two and four openings (the default has two), constant and position-dependent tension
    coefficients."""
    run = scenes.run("hanging-shell", openings=openings, beta=beta)
    assert run.ok, run.table()


def test_cable_net_with_a_point_load_matches_the_direct_solve():
    run = scenes.run("cable-net", load=0.5)
    assert run.ok, run.table()


def test_hydrostatic_pressure_law_matches_newton_and_is_re_evaluated():
    """The pressure law p(z) = p0 + gamma (z - z0) (kernel hydrostatic_pressure) against the numpy
    reference forces of the Newton solve, and round-tripped through JSON."""
    import weingarten as wg

    run = scenes.run("hanging-bridge", n_span=11, n_width=5)
    assert run.ok, run.table()
    net2 = wg.Net.from_dict(json.loads(json.dumps(run.setup.net.to_dict())))
    assert (
        net2.pressure_law == run.setup.net.pressure_law and "hydrostatic-pressure" in net2.features
    )
    from weingarten.solvers.driver import driver, pack
    from weingarten.system import forces_ref

    drv = driver(net2.features)
    args = tuple(pack(net2).values())
    x = run.result.nodes.reshape(-1).copy() * 1.1
    f = np.zeros_like(x)
    drv.forces(x, f, *args)
    assert np.allclose(f.reshape(-1, 3), forces_ref(net2, x.reshape(-1, 3)), rtol=0, atol=1e-13)


def test_hanging_bridge_beyond_the_compression_limit_stops_with_a_reason():
    """w = 1.5 N/m^2: the film's compression exceeds the springs' tension (net principal stress <
    0): no stable equilibrium, and the relaxation stops by itself saying so."""
    run = scenes.run("hanging-bridge", w=1.5, gamma=0.0)
    assert not run.result.converged and "diverged" in run.result.reason
    assert np.all(np.isfinite(run.result.nodes))


def test_weingarten_patch_residual_and_shape_fall_at_second_order():
    """On an equilateral mesh the quadric-fit residual of 2TH + 2SK + p and the distance to the
    exact cap's sphere both fall at the second order (measured 1.9-2.0)."""
    hs, e_shape, e_res = [], [], []
    for rings in (4, 8, 16):
        run = scenes.run("weingarten-patch", rings=rings)
        assert run.ok, run.table()
        hs.append(run.setup.data["h"])
        e_shape.append(run.checks[0].value)
        e_res.append(run.checks[1].value)
    assert 1.7 < scenes.observed_order(hs, e_shape) < 2.4, e_shape
    assert 1.7 < scenes.observed_order(hs, e_res) < 2.4, e_res


def test_sliding_vault_meets_the_walls_at_90_degrees_along_lines_of_curvature_at_first_order():
    """Joachimsthal on the walls of sliding-vault: the angle between the spring leaving a sliding
    node and the wall normal, and the geodesic torsion of the boundary, both fall at first order
    (the discrete sliding condition is first-order accurate: the springs along the wall add the
    boundary's curvature); the positions equal the direct solve at every size."""
    hs, errs = [], []
    for nu, nv in ((13, 9), (25, 17), (49, 33)):
        run = scenes.run("sliding-vault", n_along=nu, n_across=nv)
        assert run.checks[0].ok and run.checks[3].ok, run.table()
        hs.append(run.setup.data["h"])
        errs.append([run.checks[1].value, run.checks[2].value])
    errs = np.array(errs)
    for k in range(2):
        order = scenes.observed_order(hs, errs[:, k])
        assert 0.8 < order < 1.6, (order, errs)


def test_direct_solve_with_plane_slides_matches_relaxation_and_rejects_spheres():
    """solve_linear's reduced coordinates (x = x0 + s e1 + t e2 on a plane; a line where two planes
    meet) against dynamic relaxation on a grid whose edges slide on two planes meeting at the
    corner."""
    import weingarten as wg

    m = nets.quad_grid(9, 9)
    net = m.spring_net(1.0)
    net.nodes[:, 2] = 0.3 * net.nodes[:, 0] * net.nodes[:, 1]
    idx = np.arange(m.n_nodes).reshape(9, 9)
    net.fix(np.concatenate([idx[-1], idx[:, -1]]))
    net.nodes[idx[0], 2] = net.nodes[idx[:, 0], 2] = 0.0  # the sliding edges start on their planes
    net.slide_on_plane(idx[0, :-1], [1.0, 0.0, 0.2], [-1.0, 0.0, 0.0])
    net.slide_on_plane(idx[:-1, 0], [0.0, 1.0, -0.3], [0.0, -1.0, 0.0])  # node idx[0, 0] is on both
    X = wg.solve_linear(net).nodes
    r = wg.relax(net, tol=1e-13)
    assert r.converged and np.abs(r.nodes - X).max() < 1e-10
    n1 = np.array([1.0, 0.0, 0.2]) / np.linalg.norm([1.0, 0.0, 0.2])
    assert abs(X[idx[0, 0]] @ n1 - n1 @ [-1.0, 0.0, 0.0]) < 1e-12  # on its first plane
    net.slide_on_sphere(idx[4, 4], [0.0, 0.0, 0.0], 1.0)
    with pytest.raises(ValueError, match="sphere is nonlinear"):
        wg.solve_linear(net)


def _free_edge_net(n_rings, T, S, p, r0, a, S_sign=1.0):
    """The annulus r0 <= rho <= a placed on the closed-form free-edge surface (free_edge_sin_phi,
    z(a) = 0, the profile integrated by mpmath at 30 digits), with film triangles T, folds S and
    pressure p."""
    import mpmath

    import weingarten as wg
    from weingarten._generated.closed_forms import free_edge_sin_phi
    from weingarten.elements.folds import folds_from_triangles

    m = nets.annulus(n_rings, r0, a)
    ring = m.uv[:, 1].astype(int)
    rho = np.linalg.norm(m.nodes[:, :2], axis=1)

    def slope(u):
        s = (-T * u + mpmath.sqrt(T * T * u * u - 2 * S * p * (u * u - r0 * r0))) / (2 * S)
        return s / mpmath.sqrt(1 - s * s)

    radii = r0 + (a - r0) * np.arange(n_rings + 1) / n_rings  # one height per ring
    with mpmath.workdps(30):
        z = np.array([float(mpmath.quad(slope, [a, r])) for r in radii])[ring]
    # the exported float64 closed form against the mpmath one at the nodes
    s64 = np.array([free_edge_sin_phi(r, r0, T, S, p) for r in rho])
    with mpmath.workdps(30):
        s_mp = np.array(
            [
                float(
                    (-T * r + mpmath.sqrt(T * T * r * r - 2 * S * p * (r * r - r0 * r0))) / (2 * S)
                )
                for r in rho
            ]
        )
    assert np.abs(s64 - s_mp).max() < 1e-14
    X = m.nodes.copy()
    X[:, 2] = z
    f = folds_from_triangles(m.triangles)
    net = wg.Net(
        nodes=X,
        triangles=m.triangles,
        triangle_stress=T,
        triangle_pressure=p,
        folds=f,
        fold_S=np.full(len(f), S_sign * S),
    )
    return net, ring, (a - r0) / n_rings


def test_free_edge_T_plus_S_kappa_I_zero_is_a_discrete_equilibrium_at_first_order():
    """The free edge of Appendix D (T + S kappa_I = 0) in the solver's own element forces: on the
    exact axisymmetric free-edge surface (claims free-edge-axisymmetric-*), the net force of
    triangles (T), folds (S) and pressure (p) is O(h^2) at interior nodes and O(h) at the
    unsupported edge nodes: the free edge is in equilibrium to the discretisation's order, with
    nothing applied to it.  Control: with S of the wrong sign the same geometry is out of balance at
    O(1) T h.

    Not relaxed: with T > 0 an edge moved outward feels a tension that opens the hole (as in a soap
    film), with T < 0 the compressed film has in-plane mesh modes; dynamic relaxation diverges and
    Newton stalls from the closed form itself even with both rims fixed (measured at 8 rings).  The
    paper: 'For stability sigma_I and sigma_II have to be positive', and at a free edge
    sigma_II = 0."""
    from weingarten.system import forces_ref

    T, S, p = -1.0, 1.5, -0.1  # the stable-edge signs of free_edge_sin_phi
    hs, edge_f, inner_f = [], [], []
    for n in (4, 8, 16):
        net, ring, h = _free_edge_net(n, T, S, p, 0.4, 0.8)
        F = np.linalg.norm(forces_ref(net, net.nodes).reshape(-1, 3), axis=1)
        hs.append(h)
        edge_f.append(F[ring == 0].max() / (abs(T) * h))
        inner_f.append(F[(ring >= 2) & (ring <= n - 2)].max() / (abs(T) * h * h))
    edge_order = scenes.observed_order(hs, edge_f)
    assert 0.8 < edge_order < 1.3, edge_f  # force per node / (T h) falls like h
    assert max(inner_f) < 0.1 and np.ptp(inner_f) < 0.5 * max(inner_f), (
        inner_f
    )  # O(h^2) with a steady constant
    bad, ring, h = _free_edge_net(8, T, S, p, 0.4, 0.8, S_sign=-1.0)
    Fb = np.linalg.norm(forces_ref(bad, bad.nodes).reshape(-1, 3), axis=1)
    assert Fb[ring == 0].max() / (abs(T) * h) > 0.5


def test_free_edge_meridional_stress_read_across_ring_cuts_converges_at_second_order():
    """The meridional stress resultant T + S kappa_p of the free-edge surface
    (free_edge_meridional_stress, zero at the free edge) against the force that the net's triangles
    (T, pressure left out: it acts on the nodes, not across the cut) and folds (S) transmit across
    each ring cut: F_z / (2 pi rho sin(phi)) at the cut's mid-radius. The worst error over the cuts
    falls at order 2 (measured 1.1e-3, 2.9e-4, 7.4e-5 at 4, 8, 16 rings)."""
    from weingarten._generated.closed_forms import free_edge_meridional_stress, free_edge_sin_phi
    from weingarten.measure import cut_force

    T, S, p, r0, a = -1.0, 1.5, -0.1, 0.4, 0.8
    hs, errs = [], []
    for n in (4, 8, 16):
        net, ring, h = _free_edge_net(n, T, S, p, r0, a)
        net.groups["films"].triangle_pressure[:] = 0.0
        worst = 0.0
        for j in range(n):
            rc = r0 + (a - r0) * (j + 0.5) / n
            Fz = cut_force(net, net.nodes, ring <= j)[2]
            sig = Fz / (2 * np.pi * rc * free_edge_sin_phi(rc, r0, T, S, p))
            worst = max(worst, abs(sig - free_edge_meridional_stress(rc, r0, T, S, p)))
        hs.append(h)
        errs.append(worst)
    assert 1.8 < scenes.observed_order(hs, errs) < 2.2, errs
    assert errs[-1] < 2e-3 * abs(free_edge_meridional_stress(a, r0, T, S, p)), errs
