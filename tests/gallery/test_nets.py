"""weingarten.gallery.nets: the generated nets against exact counts and exact geometry.

Each generator is held to what its mesh must be whatever the code that builds it: the Euler
characteristic of its surface (a disc 1, a tube or an annulus 0, a sphere 2), the counts of a
subdivided icosahedron, the edge lengths of an equilateral or a hexagonal lattice, the rim a
triangulation's free edges give, and the Gabriel graph by its definition (a brute-force check of
every Delaunay edge's diametral circle).
"""

import numpy as np
import pytest
from scipy.spatial import Delaunay

from weingarten.gallery import nets


def _edges_of(tri) -> set:
    return {tuple(sorted(e)) for t in tri for e in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0]))}


def _euler(m) -> int:
    return len(m.nodes) - len(_edges_of(m.triangles)) + len(m.triangles)


def _free_edge_nodes(tri) -> set:
    count = {}
    for t in tri:
        for e in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            count[tuple(sorted(e))] = count.get(tuple(sorted(e)), 0) + 1
    return {i for e, c in count.items() if c == 1 for i in e}


@pytest.mark.parametrize("n1, n2", [(2, 2), (3, 5), (7, 4)])
def test_quad_grid_counts_and_its_rim(n1, n2):
    """n1 n2 nodes, n1 (n2 - 1) + n2 (n1 - 1) edges, (n1 - 1)(n2 - 1) quads split in two; a
    disc (chi = 1) whose boundary is the rim of its triangles."""
    m = nets.quad_grid(n1, n2)
    assert m.nodes.shape == (n1 * n2, 3) and len(m.edges) == n1 * (n2 - 1) + n2 * (n1 - 1)
    assert len(m.quads) == (n1 - 1) * (n2 - 1) and len(m.triangles) == 2 * len(m.quads)
    assert _euler(m) == 1
    assert set(m.boundary.tolist()) == _free_edge_nodes(m.triangles)


@pytest.mark.parametrize("s", [0, 1, 2])
def test_icosphere_is_the_subdivided_icosahedron_on_its_sphere(s):
    """10 4^s + 2 nodes, 30 4^s edges, 20 4^s faces (chi = 2), every node at radius R."""
    m = nets.icosphere(s, R=2.5)
    assert len(m.nodes) == 10 * 4**s + 2 and len(m.triangles) == 20 * 4**s
    assert len(_edges_of(m.triangles)) == 30 * 4**s and _euler(m) == 2
    assert np.allclose(np.linalg.norm(m.nodes, axis=1), 2.5, rtol=0, atol=1e-14)


@pytest.mark.parametrize("rings", [1, 3, 6])
def test_equilateral_disk_has_edges_of_one_length_inside_its_radius(rings):
    """Every spring a/rings long, every node within the radius a, the centre a node, a disc."""
    m = nets.equilateral_disk(rings, a=2.0)
    L = np.linalg.norm(m.nodes[m.edges[:, 1]] - m.nodes[m.edges[:, 0]], axis=1)
    assert np.allclose(L, 2.0 / rings, rtol=1e-13)
    assert np.linalg.norm(m.nodes[:, :2], axis=1).max() <= 2.0 * (1 + 1e-12)
    assert np.isclose(np.linalg.norm(m.nodes[:, :2], axis=1).min(), 0.0, atol=1e-15)
    assert _euler(m) == 1


def test_hexagonal_net_has_edges_of_one_length_and_three_at_a_node():
    m = nets.hexagonal_net(5, 4, h=0.7)
    L = np.linalg.norm(m.nodes[m.edges[:, 1]] - m.nodes[m.edges[:, 0]], axis=1)
    assert np.allclose(L, 0.7, rtol=1e-13)
    degree = np.bincount(m.edges.ravel(), minlength=len(m.nodes))
    assert degree.max() == 3 and degree.min() >= 1


def test_gabriel_edges_are_the_delaunay_edges_with_an_empty_diametral_circle():
    """Brute force: a Delaunay edge (i, j) is a Gabriel edge when no other point k has
    (p_i - p_k).(p_j - p_k) < 0 (k inside the circle on ij as diameter)."""
    rng = np.random.default_rng(3)
    pts = rng.uniform(0, 1, (80, 2))
    edges, tris = nets.gabriel_edges(pts)
    delaunay = _edges_of(Delaunay(pts).simplices)
    expect = set()
    for i, j in delaunay:
        d = np.einsum("ij,ij->i", pts[i] - pts, pts[j] - pts)
        d[[i, j]] = 1.0
        if not np.any(d < 0):
            expect.add((i, j))
    assert {tuple(sorted(map(int, e))) for e in edges} == expect
    assert _edges_of(tris) == delaunay


@pytest.mark.parametrize("n_around, n_along", [(6, 1), (12, 5)])
def test_tube_is_a_cylinder_whose_two_rings_are_its_rim(n_around, n_along):
    m = nets.tube(n_around, n_along, R=1.5, h=2.0)
    assert len(m.nodes) == n_around * (n_along + 1) and _euler(m) == 0
    assert np.allclose(np.linalg.norm(m.nodes[:, :2], axis=1), 1.5, rtol=1e-14)
    assert set(m.boundary.tolist()) == _free_edge_nodes(m.triangles)
    assert np.allclose(np.sort(np.unique(np.round(m.nodes[m.boundary, 2], 12))), [-1.0, 1.0])


def test_annulus_is_a_ring_between_its_radii():
    m = nets.annulus(4, 0.5, 2.0)
    r = np.linalg.norm(m.nodes[:, :2], axis=1)
    assert _euler(m) == 0 and np.isclose(r.min(), 0.5) and np.isclose(r.max(), 2.0)
    rim = np.array(sorted(_free_edge_nodes(m.triangles)))
    assert np.allclose(np.minimum(np.abs(r[rim] - 0.5), np.abs(r[rim] - 2.0)), 0, atol=1e-12)
