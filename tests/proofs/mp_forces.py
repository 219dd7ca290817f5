"""Forces written in mpmath from textbook formulas: the 50-digit references of the proofs' tests.

Independent of the package's kernels: the film's area gradient n x (x_k - x_j) / 2, its weight and
pressure; springs; folds' S theta e / l with theta the angle between unit normals; an enclosed
volume sum x_a . (x_b x x_c) / 6 and its gradient.
"""

import mpmath as mp


def film_forces(X, tri, T, springs=(), q=(), w=0.0, p=0.0):
    """The film's forces at X (lists of mpf): -T grad(area), the weight -w area / 3 e_z and the
    pressure p c / 6 at each vertex of each triangle (c the doubled area vector); the springs'."""
    f = [[mp.mpf(0)] * 3 for _ in range(len(X))]
    for (a, b), qq in zip(springs, q):
        for k in range(3):
            t = mp.mpf(qq) * (X[b][k] - X[a][k])
            f[a][k] += t
            f[b][k] -= t
    for a, b, c in tri.tolist():
        xa, xb, xc = (mp.matrix(X[i]) for i in (a, b, c))
        u, v = xb - xa, xc - xa
        cr = mp.matrix(
            [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        )
        nrm = mp.sqrt(sum(cr[k] ** 2 for k in range(3)))
        nn = cr / nrm
        for i in (a, b, c):
            f[i][2] -= mp.mpf(w) * nrm / 6
            for q3 in range(3):
                f[i][q3] += mp.mpf(p) * cr[q3] / 6
        for i, (j, k) in ((a, (b, c)), (b, (c, a)), (c, (a, b))):
            e = mp.matrix(X[k]) - mp.matrix(X[j])
            g = (
                mp.matrix(
                    [
                        nn[1] * e[2] - nn[2] * e[1],
                        nn[2] * e[0] - nn[0] * e[2],
                        nn[0] * e[1] - nn[1] * e[0],
                    ]
                )
                / 2
            )
            for q in range(3):
                f[i][q] -= mp.mpf(T) * g[q]
    return f


def fold_forces(X, folds, S):
    """The folds' forces at X (lists of mpf): S theta (x_j - x_i) / l on i, the opposite on j, with
    theta the angle between the two triangles' unit normals, signed by the side of n1 the far
    vertex l lies on."""
    f = [[mp.mpf(0)] * 3 for _ in range(len(X))]

    def cross(a, b):
        return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]

    def dot(a, b):
        return mp.fsum(a[k] * b[k] for k in range(3))

    for i, j, k, m in folds.tolist():
        e = [X[j][c] - X[i][c] for c in range(3)]
        n1 = cross(e, [X[k][c] - X[i][c] for c in range(3)])
        n2 = cross([-v for v in e], [X[m][c] - X[j][c] for c in range(3)])
        r = mp.sqrt(dot(n1, n1)) * mp.sqrt(dot(n2, n2))
        c12 = cross(n1, n2)
        sin = mp.sqrt(dot(c12, c12)) / r
        if dot([X[m][c] - X[i][c] for c in range(3)], n1) < 0:
            sin = -sin
        t = mp.mpf(S) * mp.atan2(sin, dot(n1, n2) / r) / mp.sqrt(dot(e, e))
        for c in range(3):
            f[i][c] += t * e[c]
            f[j][c] -= t * e[c]
    return f


def volume(X, tris):
    """The enclosed volume and its gradient (lists of mpf) at X."""
    V = mp.mpf(0)
    g = [[mp.mpf(0)] * 3 for _ in range(len(X))]
    for a, b, c in tris.tolist():
        xa, xb, xc = X[a], X[b], X[c]
        for i, (p, q) in ((a, (xb, xc)), (b, (xc, xa)), (c, (xa, xb))):
            cr = [p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]]
            for k in range(3):
                g[i][k] += cr[k] / 6
        cr = [
            xb[1] * xc[2] - xb[2] * xc[1],
            xb[2] * xc[0] - xb[0] * xc[2],
            xb[0] * xc[1] - xb[1] * xc[0],
        ]
        V += mp.fsum(xa[k] * cr[k] for k in range(3)) / 6
    return V, g
