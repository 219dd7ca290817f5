"""The peer solvers (weingarten.solvers.peers) against the direct sparse solve, when the bench extra
installs them."""

import numpy as np
import pytest

import weingarten as wg
from tests.nets import grid
from weingarten.solvers import peers


def test_available_lists_only_installed_peers():
    assert set(peers.available()) <= set(peers.PEERS)


def test_peers_refuse_nets_they_cannot_model():
    net = wg.Net(
        nodes=[[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles=[[0, 1, 2]], triangle_stress=1.0
    ).fix([0, 1])
    with pytest.raises(ValueError, match="springs-only"):
        peers.compas_fd_solve(net)
    net, _ = grid(5)
    net.fixed[:] = False
    net.fixed[0, 2] = True
    with pytest.raises(ValueError, match="whole nodes only"):
        peers.compas_dr_solve(net, 1e-6)


def test_residual_of_the_direct_solution_is_round_off():
    net, _ = grid(15)
    X = wg.solve_linear(net).nodes
    assert peers.residual_of(net, X) < 1e-13
    assert peers.residual_of(net, net.nodes) > 1e-3


def test_compas_fd_equals_the_direct_solve():
    pytest.importorskip(
        "compas_fd", reason="compas_fd is not installed (pip install -e '.[bench]')"
    )
    net, _ = grid(21)
    net.loads[220] = [0.0, 0.0, -0.5]
    X = wg.solve_linear(net).nodes
    assert np.abs(peers.compas_fd_solve(net) - X).max() < 1e-12


def test_compas_dr_reaches_the_residual_asked_for():
    pytest.importorskip(
        "compas_dr", reason="compas_dr is not installed (pip install -e '.[bench]')"
    )
    net, _ = grid(21)
    X = wg.solve_linear(net).nodes
    Xc, its, capped = peers.compas_dr_solve(net, 1e-8)
    assert not capped and its > 10
    assert peers.residual_of(net, Xc) < 1e-7 and np.abs(Xc - X).max() < 1e-6


def test_dual_area_load_is_compas_fds_selfweight():
    """meshes.area_load(lumping='dual') against compas_fd's SelfweightCalculator (tributary areas)
    on a curved, irregular quad mesh: the same nodal weights to 1e-12; the 'equal' lumping has the
    same total."""
    pytest.importorskip(
        "compas_fd",
        reason="compas_fd is a peer, installed only with the "
        "bench extra: the reference this test compares with",
    )
    from compas.datastructures import Mesh
    from compas_fd.loads import SelfweightCalculator

    from weingarten.io import meshes

    rng = np.random.default_rng(5)
    n = 7
    g = np.linspace(-1, 1, n)
    X, Y = np.meshgrid(g, g, indexing="ij")
    V = np.c_[
        X.ravel() + 0.05 * rng.normal(size=n * n),
        Y.ravel() + 0.05 * rng.normal(size=n * n),
        0.3 * (X.ravel() ** 2 - Y.ravel() ** 2),
    ]
    idx = np.arange(n * n).reshape(n, n)
    F = [
        [int(idx[i, j]), int(idx[i + 1, j]), int(idx[i + 1, j + 1]), int(idx[i, j + 1])]
        for i in range(n - 1)
        for j in range(n - 1)
    ]
    mesh = Mesh.from_vertices_and_faces(V.tolist(), F)
    mesh.update_default_vertex_attributes(t=1.0)
    ref = np.asarray(SelfweightCalculator(mesh, density=2.5)(V)).ravel()
    ours = -meshes.area_load(V, F, 2.5, lumping="dual")[:, 2]
    assert np.abs(ours - ref).max() < 1e-12 * ref.max()
    assert abs(meshes.area_load(V, F, 2.5)[:, 2].sum() - ours.sum() * -1) < 1e-12 * ref.sum()
