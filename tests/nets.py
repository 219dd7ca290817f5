"""Small net builders shared by the solver tests."""

import numpy as np
from scipy.spatial import Delaunay

from weingarten import Net
from weingarten.gallery import nets as _nets


def grid(n, saddle=True, q=1.0):
    """An n x n square grid of zero-length springs on [-1, 1]^2 (weingarten.gallery.nets.quad_grid),
    boundary fixed on z = x^2 - y^2: (net, quads)."""
    m = _nets.quad_grid(n, n)
    net = m.spring_net(q)
    if saddle:
        b = m.boundary
        net.nodes[b, 2] = net.nodes[b, 0] ** 2 - net.nodes[b, 1] ** 2
    net.fix(m.boundary)
    return net, m.quads


def delaunay(n_points, seed=0, q_decades=6):
    """Random points in the unit square joined by their Delaunay triangulation; hull fixed on a
    saddle."""
    rng = np.random.default_rng(seed)
    pts = np.concatenate([rng.random((n_points, 2)), [[0, 0], [1, 0], [1, 1], [0, 1]]])
    tri = Delaunay(pts)
    e = np.concatenate(
        [tri.simplices[:, [0, 1]], tri.simplices[:, [1, 2]], tri.simplices[:, [2, 0]]]
    )
    e = np.unique(np.sort(e, axis=1), axis=0)
    q = 10.0 ** rng.uniform(0, q_decades, len(e))
    nodes = np.concatenate([pts, np.zeros((len(pts), 1))], 1)
    hull = np.unique(tri.convex_hull)
    nodes[hull, 2] = (nodes[hull, 0] - 0.5) * (nodes[hull, 1] - 0.5) * 2
    net = Net(nodes=nodes, springs=e, q=q)
    net.fix(hull)
    return net, tri.simplices


def ring(n_around, n_along, q1, q2, U=1.0, W=0.3, V=0.4):
    """Rings of zero-length springs between two fixed rings (the radial solution of (8),
    discretised).

    Returns (net, exact) where exact is the exact solution of the discrete equations:
    R_j = U cosh(mu j') + W sinh(mu j'), z_j = V j', j' = j - n_along/2, cosh(mu) = 1 + (q1/q2)(1 -
    cos(2 pi/N)) (the closed forms ring_mu and ring_radius through the two end rings)."""
    from weingarten.closed_forms import ring_mu
    from weingarten.scenes.catenoid import ring_radii

    N, J = n_around, n_along
    phi = 2 * np.pi * np.arange(N) / N
    mu = ring_mu(q1 / q2, 2 * np.pi / N)
    jj = np.arange(J + 1) - J / 2
    end = U * np.cosh(mu * jj[[0, -1]]) + W * np.sinh(mu * jj[[0, -1]])  # the two fixed rings
    R = ring_radii(J + 1, end[0], end[1], mu)
    exact = np.stack(
        [
            (R[:, None] * np.cos(phi)[None]).ravel(),
            (R[:, None] * np.sin(phi)[None]).ravel(),
            np.repeat(V * jj, N),
        ],
        1,
    )
    idx = np.arange((J + 1) * N).reshape(J + 1, N)
    around = np.stack([idx.ravel(), np.roll(idx, -1, axis=1).ravel()], 1)
    along = np.stack([idx[:-1].ravel(), idx[1:].ravel()], 1)
    springs = np.concatenate([around, along])
    q = np.concatenate([np.full(len(around), q1), np.full(len(along), q2)])
    start = exact.copy()
    start[N:-N, :2] *= 1.3  # a wrong start inside the two fixed rings
    start[N:-N, 2] *= 0.5
    net = Net(nodes=start, springs=springs, q=q)
    net.fix(np.concatenate([idx[0], idx[-1]]))
    return net, exact


def disk_film(n_rings, a=1.0):
    """A triangulated disk of radius a, boundary fixed: (nodes, triangles, boundary) of
    weingarten.gallery.nets.disk_film."""
    m = _nets.disk_film(n_rings, a)
    return m.nodes, m.triangles, m.boundary


def icosphere(subdivisions=1, R=1.0):
    """(X, F) of weingarten.gallery.nets.icosphere: outward-oriented triangles."""
    m = _nets.icosphere(subdivisions, R)
    return m.nodes, m.triangles


def degenerating_bubble():
    """A pure film bubble at prescribed volume started inflated and rough: the mesh degenerates and
    the residual stops falling although kinetic damping keeps removing energy (a stall; see
    test_elements_constraints)."""
    from weingarten.elements.volume import volume_ref

    X, F = icosphere(3)
    rng = np.random.default_rng(3)
    net = Net(
        nodes=X * (1.2 + 0.05 * rng.random((len(X), 1))), triangles=F, triangle_stress=1.0
    ).fix(0)
    return net.enclose_volume(target=volume_ref(X, F))


def irregular_disk(n_rings: int, a: float = 1.0, jitter: float = 0.4, seed: int = 0):
    """A disk of radius a (m) meshed irregularly: the equilateral lattice of spacing a/n_rings, each
    interior node moved at random by up to jitter/2 of a spacing, 6 n_rings nodes evenly on the rim,
    Delaunay-triangulated counter-clockwise (normals +z).  (nodes (n, 3), triangles (t, 3), rim node
    indices)."""
    from scipy.spatial import Delaunay

    rng = np.random.default_rng(seed)
    h = a / n_rings
    k = 2 * n_rings + 3
    i, j = np.meshgrid(np.arange(-k, k + 1), np.arange(-k, k + 1), indexing="ij")
    P = np.stack([h * (i + 0.5 * j).ravel(), h * (np.sqrt(3) / 2 * j).ravel()], 1)
    P = P + jitter * h * (rng.random(P.shape) - 0.5)
    P = P[np.linalg.norm(P, axis=1) < a - 0.5 * h]
    m = 6 * n_rings
    t = 2 * np.pi * np.arange(m) / m
    rim = np.stack([a * np.cos(t), a * np.sin(t)], 1)
    pts = np.concatenate([rim, P])
    tri = Delaunay(pts).simplices
    c = np.cross(
        np.c_[pts[tri[:, 1]] - pts[tri[:, 0]], np.zeros(len(tri))],
        np.c_[pts[tri[:, 2]] - pts[tri[:, 0]], np.zeros(len(tri))],
    )[:, 2]
    tri[c < 0] = tri[c < 0][:, [0, 2, 1]]
    return np.c_[pts, np.zeros(len(pts))], tri.astype(np.int64), np.arange(m)
