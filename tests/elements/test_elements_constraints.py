"""Cables, sliding on planes and spheres, and the volume constraint, against exact references."""

import numpy as np
import pytest

import weingarten as wg
from tests.nets import grid, icosphere
from weingarten.elements.folds import folds_from_triangles
from weingarten.elements.slides import BY_CODE
from weingarten.elements.volume import volume_ref


def test_constant_tension_cable_under_a_point_load():
    a, T, P = 1.0, 2.0, 1.5
    net = wg.Net(
        nodes=[[-a, 0, 0], [0.1, 0, 0.05], [a, 0, 0]], cables=[[0, 1], [1, 2]], cable_tension=T
    )
    net.fix([0, 2])
    net.loads[1] = [0, 0, -P]
    r = wg.relax(net, tol=1e-13)
    theta = np.arcsin(P / (2 * T))
    assert r.converged, r.summary()
    assert np.allclose(r.nodes[1], [0, 0, -a * np.tan(theta)], atol=1e-12)


def _plane_sliding_net(R=np.eye(3)):  # noqa: B008  (a rotation read, never changed)
    """Saddle grid: rows y = +-1 fixed, the other boundary nodes slide on the planes x = +-1."""
    net, _ = grid(12)
    X = net.nodes
    edge_x = np.flatnonzero(np.isclose(np.abs(X[:, 0]), 1) & ~np.isclose(np.abs(X[:, 1]), 1))
    fixed_rows = np.flatnonzero(np.isclose(np.abs(X[:, 1]), 1))
    ref = wg.Net(nodes=X, springs=net.springs, q=net.q).fix(fixed_rows).fix(edge_x, "x")
    slid = wg.Net(nodes=X @ R.T, springs=net.springs, q=net.q).fix(fixed_rows)
    for sgn in (1, -1):
        nodes = edge_x[np.isclose(X[edge_x, 0], sgn)]
        slid.slide_on_plane(nodes, R @ [sgn, 0, 0], R @ [sgn, 0, 0])
    return ref, slid


@pytest.mark.parametrize("rotated", [False, True])
def test_sliding_on_planes_equals_fixing_the_normal_coordinate(rotated):
    th = 0.6
    R = (
        np.array([[np.cos(th), 0, np.sin(th)], [0, 1, 0], [-np.sin(th), 0, np.cos(th)]])
        @ np.array([[1, 0, 0], [0, np.cos(0.3), -np.sin(0.3)], [0, np.sin(0.3), np.cos(0.3)]])
        if rotated
        else np.eye(3)
    )
    ref, slid = _plane_sliding_net(R)
    X = wg.solve_linear(ref).nodes
    r = wg.relax(slid, tol=1e-13)
    assert r.converged, r.summary()
    assert np.abs(r.nodes - X @ R.T).max() < 1e-9
    # the sliding nodes' reactions are along the plane normals
    k = slid.slide_nodes
    normals = slid.slide_params[:, :3]
    tang = r.reactions[k] - np.einsum("ij,ij->i", r.reactions[k], normals)[:, None] * normals
    assert np.abs(tang).max() < 1e-9 * r.reference_force


def test_node_sliding_on_a_sphere_goes_to_the_closest_point():
    c, rho, a = np.array([0.2, -0.1, 0.3]), 1.5, np.array([3.0, 2.0, -1.0])
    start = c + rho * np.array([0.0, 0.0, 1.0])
    net = wg.Net(nodes=[a, start], springs=[[0, 1]], q=[2.0]).fix(0).slide_on_sphere(1, c, rho)
    r = wg.relax(net, tol=1e-13)
    assert r.converged, r.summary()
    assert np.allclose(r.nodes[1], c + rho * (a - c) / np.linalg.norm(a - c), atol=1e-10)


@pytest.mark.parametrize("S", [0.0, 0.05])
def test_bubble_at_prescribed_volume_satisfies_2TH_2SK_p(S):
    """Triangles (T) and folds (S) enclosing a prescribed volume: a sphere whose radius and pressure
    (the multiplier) satisfy 2TH + 2SK + p = 0 with H = -1/R, K = 1/R^2 (outward normal), i.e.
    p = 2T/R - 2S/R^2; the error falls under refinement.

    Refinement stops at two levels: from three subdivisions on, the pure isotropic-stress mesh
    degenerates (zero in-plane stiffness lets triangles collapse; minimum area 7e-8 after 40000
    iterations), a known open problem of the solver (see the CHANGELOG)."""
    T, R0 = 1.0, 1.0
    errs = []
    for sub in (1, 2):
        X, F = icosphere(sub, R0)
        V0 = volume_ref(X, F)
        rng = np.random.default_rng(sub)
        start = X * (
            1.0 + 0.05 * rng.random((len(X), 1))
        )  # 5 % off the sphere (inflated starts: see above)
        net = wg.Net(nodes=start, triangles=F, triangle_stress=T)
        if S:
            net.folds, net.fold_S = (
                folds_from_triangles(F),
                np.full(len(folds_from_triangles(F)), S),
            )
        net.fix(0)
        net.enclose_volume(target=V0)
        r = wg.relax(net, tol=1e-10, stall_window=20000)
        assert r.converged, r.summary()
        assert abs(volume_ref(r.nodes, F) - V0) < 1e-12 * V0
        c = r.nodes.mean(axis=0)
        R = np.linalg.norm(r.nodes - c, axis=1).mean()
        p_theory = wg.closed_forms.sphere_pressure(R, T, S)
        errs.append(abs(r.pressure - p_theory) / p_theory)
    print(errs)
    assert errs[1] < errs[0] / 3, errs  # second order expected: a factor 4 per halving of h


def test_slide_validation_messages():
    net = wg.Net(nodes=[[0, 0, 0], [1, 0, 0.5]], springs=[[0, 1]], q=[1.0]).fix(0)
    with pytest.raises(ValueError, match=r"node 1 is 0.5 m off the plane"):
        net.slide_on_plane(1, [0, 0, 1], [0, 0, 0]).validate()
    net2 = wg.Net(nodes=[[0, 0, 0], [1, 0, 0]], springs=[[0, 1]], q=[1.0]).fix([0, 1])
    with pytest.raises(ValueError, match=r"node 1 is both fixed and sliding"):
        net2.slide_on_plane(1, [0, 0, 1], [0, 0, 0]).validate()
    with pytest.raises(ValueError, match=r"normal must be a non-zero"):
        net2.slide_on_plane(1, [0, 0, 0], [0, 0, 0])


def test_constraints_round_trip_json(tmp_path):
    X, F = icosphere(1)
    net = wg.Net(nodes=X, triangles=F, triangle_stress=1.0, cables=[[0, 1]], cable_tension=0.5).fix(
        0
    )
    net.enclose_volume(target=3.0)
    net.slide_on_sphere(5, [0, 0, 0], 1.0)
    back = wg.load_net(net.to_json(tmp_path / "c.json"))
    assert back.volume_target == 3.0 and np.array_equal(back.volume_triangles, F)
    assert np.array_equal(back.slide_nodes, [5]) and np.allclose(
        back.slide_params, [[0, 0, 0, 1.0, 0, 0]]
    )
    assert np.array_equal(back.cables, [[0, 1]]) and back.cable_tension.tolist() == [0.5]


def _square():
    return np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0.3]], float)


def test_slides_given_by_keyword_are_sorted_normalised_and_checked():
    X = _square()
    # node 3 on two planes, the entries out of node order and the normals not of unit length
    # (node 3 on the planes z = 0.3 and x = 1, node 1 on z = 0): y3 = (y0 + y1 + y2)/3 and node 1
    # under node 3
    X[3, 2] = 0.3
    net = wg.Net(
        nodes=X,
        springs=[[0, 3], [1, 3], [2, 3]],
        q=1.0,
        slide_nodes=[3, 1, 3],
        slide_kind=[0, 0, 0],
        slide_params=[[0, 0, 2, 0.6], [0, 0, 1, 0.0], [2, 0, 0, 2.0]],
    ).fix([0, 2])
    r = wg.relax(net, tol=1e-12)
    assert r.converged, r.summary()
    assert np.allclose(r.nodes[3], [1.0, 0.5, 0.3], atol=1e-10) and np.allclose(
        r.nodes[1], [1.0, 0.5, 0.0], atol=1e-10
    )
    for prm, message in (
        ([np.nan, 0, 1, 0], "non-finite parameters"),
        ([0, 0, 0, 0], "normal must be a non-zero"),
        ([1, 1, 0, 0], "radius > 0"),
    ):
        kind = 1 if message == "radius > 0" else 0
        bad = wg.Net(
            nodes=X, springs=[[0, 3]], q=1.0, slide_nodes=[3], slide_kind=[kind], slide_params=[prm]
        ).fix(0)
        with pytest.raises(ValueError, match=f"slide constraint 0 .*{message}"):
            bad.validate()


def test_bars_set_after_construction_get_the_default_penalty():
    net = wg.Net(nodes=_square(), springs=[[0, 3], [1, 3], [2, 3]], q=2.0).fix([0, 1, 2])
    net.bars = [[0, 3]]
    net.bar_length = 1.2
    net.validate()
    assert np.allclose(net.bar_stiffness, 200.0)
    r = wg.relax(net, tol=1e-12)
    assert r.converged and abs(np.linalg.norm(r.nodes[3] - r.nodes[0]) - 1.2) < 1e-11


def test_volume_fields_given_by_keyword_are_checked():
    X, F = icosphere(1)
    for kw, message in (
        (dict(volume_target=1.0), "no triangles enclose it"),
        (dict(volume_triangles=F), "no target volume"),
    ):
        net = wg.Net(nodes=X, triangles=F, triangle_stress=1.0, **kw).fix(0)
        with pytest.raises(ValueError, match=message):
            net.validate()
        assert "volume" in net.to_dict()  # written even so (and refused again when read)
    held = wg.Net(nodes=X, triangles=F, triangle_stress=1.0).enclose_volume().fix(np.arange(len(X)))
    with pytest.raises(ValueError, match="every node of the enclosing triangles is held"):
        held.validate()


def test_a_film_of_zero_stress_beside_springs_and_a_volume_relaxes():
    """Triangles that carry no stress compile no film code, but still enclose the volume: a spring
    balloon."""
    X, F = icosphere(1)
    e = np.unique(
        np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1), axis=0
    )
    net = wg.Net(nodes=X, springs=e, q=1.0, triangles=F).enclose_volume(target=5.0).fix([0, 3, 7])
    r = wg.relax(net, tol=1e-11)
    assert r.converged and "triangle-stress" not in r.features and r.pressure > 0, r.summary()
    assert np.allclose(r.triangle_stress, 0.0) and abs(volume_ref(r.nodes, F) - 5.0) < 1e-9


def test_direct_solve_with_sliding_nodes_matches_relaxation():
    """solve_linear's sliding branch (planes of general normal and lines) against dynamic relaxation
    with the same constraints projected step by step, under nodal loads and springs of varied q
    (each node starts on its surface: validate() requires it)."""
    net, _ = grid(10)
    X = net.nodes
    rng = np.random.default_rng(5)
    edge = np.flatnonzero(np.isclose(np.abs(X[:, 0]), 1) & ~np.isclose(np.abs(X[:, 1]), 1))
    keep = np.flatnonzero(np.isclose(np.abs(X[:, 1]), 1))
    s = wg.Net(
        nodes=X,
        springs=net.springs,
        q=rng.uniform(0.5, 2, len(net.springs)),
        loads=rng.normal(size=X.shape) * 0.05,
    )
    s.fix(keep)
    for k, i in enumerate(edge):
        nrm = np.array([np.sign(X[i, 0]), 0.3 * rng.normal(), 0.3 * rng.normal()])
        if k % 3 == 2:
            s.slide_on_line(i, X[i], [0.2, 1.0, 0.5 * rng.normal()])
        else:
            s.slide_on_plane(i, nrm, X[i])
    from weingarten.solvers.direct import is_linear

    assert is_linear(s) and set(s.features) == {
        "springs",
        "loads",
        "slide",
    }  # every linear feature at once
    Xd = wg.solve_linear(s).nodes
    r = wg.relax(s, tol=1e-13)
    assert r.converged, r.summary()
    assert np.abs(Xd - r.nodes).max() < 1e-9
    assert np.abs(Xd[edge] - X[edge]).max() > 1e-2  # the sliding nodes did move
    for i, code, prm in zip(
        s.slide_nodes, s.slide_kind, s.slide_params
    ):  # and lie on their surfaces
        assert abs(BY_CODE[int(code)].gap(Xd[i], prm)) < 1e-12
