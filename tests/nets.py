"""Small net builders shared by the solver tests."""
import numpy as np
from scipy.spatial import Delaunay

from weingarten import Net


def grid(n, saddle=True, q=1.0):
    """An n x n square grid of zero-length springs on [-1, 1]^2, boundary fixed on z = x^2 - y^2."""
    g = np.linspace(-1, 1, n)
    X, Y = np.meshgrid(g, g, indexing="ij")
    nodes = np.stack([X.ravel(), Y.ravel(), np.zeros(n * n)], 1)
    idx = np.arange(n * n).reshape(n, n)
    springs = np.concatenate([np.stack([idx[:-1, :].ravel(), idx[1:, :].ravel()], 1),
                              np.stack([idx[:, :-1].ravel(), idx[:, 1:].ravel()], 1)])
    b = np.zeros((n, n), bool)
    b[0, :] = b[-1, :] = b[:, 0] = b[:, -1] = True
    bi = idx[b]
    if saddle:
        nodes[bi, 2] = nodes[bi, 0] ** 2 - nodes[bi, 1] ** 2
    net = Net(nodes=nodes, springs=springs, q=np.broadcast_to(q, len(springs)).copy())
    net.fix(bi)
    quads = np.stack([idx[:-1, :-1].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:].ravel(), idx[:-1, 1:].ravel()], 1)
    return net, quads


def delaunay(n_points, seed=0, q_decades=6):
    """Random points in the unit square joined by their Delaunay triangulation; hull fixed on a saddle."""
    rng = np.random.default_rng(seed)
    pts = np.concatenate([rng.random((n_points, 2)), [[0, 0], [1, 0], [1, 1], [0, 1]]])
    tri = Delaunay(pts)
    e = np.concatenate([tri.simplices[:, [0, 1]], tri.simplices[:, [1, 2]], tri.simplices[:, [2, 0]]])
    e = np.unique(np.sort(e, axis=1), axis=0)
    q = 10.0 ** rng.uniform(0, q_decades, len(e))
    nodes = np.concatenate([pts, np.zeros((len(pts), 1))], 1)
    hull = np.unique(tri.convex_hull)
    nodes[hull, 2] = (nodes[hull, 0] - 0.5) * (nodes[hull, 1] - 0.5) * 2
    net = Net(nodes=nodes, springs=e, q=q)
    net.fix(hull)
    return net, tri.simplices


def ring(n_around, n_along, q1, q2, U=1.0, W=0.3, V=0.4):
    """Rings of zero-length springs between two fixed rings (the radial solution of (8), discretised).

    Returns (net, exact) where exact is the exact solution of the discrete equations:
    R_j = U cosh(mu j') + W sinh(mu j'), z_j = V j', j' = j - n_along/2, cosh(mu) = 1 + (q1/q2)(1 - cos(2 pi/N))."""
    N, J = n_around, n_along
    phi = 2 * np.pi * np.arange(N) / N
    mu = np.arccosh(1 + q1 / q2 * (1 - np.cos(2 * np.pi / N)))
    jj = np.arange(J + 1) - J / 2
    R = U * np.cosh(mu * jj) + W * np.sinh(mu * jj)
    exact = np.stack([(R[:, None] * np.cos(phi)[None]).ravel(), (R[:, None] * np.sin(phi)[None]).ravel(),
                      np.repeat(V * jj, N)], 1)
    idx = np.arange((J + 1) * N).reshape(J + 1, N)
    around = np.stack([idx.ravel(), np.roll(idx, -1, axis=1).ravel()], 1)
    along = np.stack([idx[:-1].ravel(), idx[1:].ravel()], 1)
    springs = np.concatenate([around, along])
    q = np.concatenate([np.full(len(around), q1), np.full(len(along), q2)])
    start = exact.copy()
    start[N:-N, :2] *= 1.3        # a wrong start inside the two fixed rings
    start[N:-N, 2] *= 0.5
    net = Net(nodes=start, springs=springs, q=q)
    net.fix(np.concatenate([idx[0], idx[-1]]))
    return net, exact


def disk_film(n_rings, a=1.0):
    """A triangulated disk of radius a (concentric rings, 6 k nodes on ring k), boundary fixed."""
    pts = [[0.0, 0.0]]
    for k in range(1, n_rings + 1):
        m = 6 * k
        t = 2 * np.pi * np.arange(m) / m
        pts += list(zip(a * k / n_rings * np.cos(t), a * k / n_rings * np.sin(t)))
    pts = np.array(pts)
    tri = Delaunay(pts).simplices
    # orient all triangles counter-clockwise (normal +z)
    p = pts[tri]
    cr = (p[:, 1, 0] - p[:, 0, 0]) * (p[:, 2, 1] - p[:, 0, 1]) - (p[:, 1, 1] - p[:, 0, 1]) * (p[:, 2, 0] - p[:, 0, 0])
    tri[cr < 0] = tri[cr < 0][:, [0, 2, 1]]
    nodes = np.concatenate([pts, np.zeros((len(pts), 1))], 1)
    boundary = np.flatnonzero(np.isclose(np.linalg.norm(pts, axis=1), a))
    return nodes, tri, boundary


def icosphere(subdivisions=1, R=1.0):
    """A geodesic sphere: outward-oriented triangles (normals (x_j - x_i) x (x_k - x_i) point outward)."""
    t = (1 + 5 ** 0.5) / 2
    V = [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t],
         [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]]
    F = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6],
         [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10],
         [8, 6, 7], [9, 8, 1]]
    V = [list(np.array(v) / np.linalg.norm(v)) for v in V]
    for _ in range(subdivisions):
        mid = {}

        def m(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                p = np.array(V[a]) + np.array(V[b])
                V.append(list(p / np.linalg.norm(p)))
                mid[key] = len(V) - 1
            return mid[key]
        F = [f for a, b, c in F for f in ([a, m(a, b), m(c, a)], [b, m(b, c), m(a, b)], [c, m(c, a), m(b, c)],
                                          [m(a, b), m(b, c), m(c, a)])]
    X = R * np.array(V)
    F = np.array(F)
    c = np.cross(X[F[:, 1]] - X[F[:, 0]], X[F[:, 2]] - X[F[:, 0]])
    flip = np.einsum("ij,ij->i", c, X[F].mean(axis=1)) < 0
    F[flip] = F[flip][:, [0, 2, 1]]
    return X, F
