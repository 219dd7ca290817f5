"""Constraints: nodes sliding on planes or spheres (Figure 16), and a prescribed enclosed volume
(Appendix D: 'the pressure is simply the Lagrange multiplier').

Sliding: constraint e holds node kn[e] on a plane n.x = d (kt = 0, kp = (nx, ny, nz, d), |n| = 1) or a
sphere |x - c| = rho (kt = 1, kp = (cx, cy, cz, rho)); entries are sorted by node.  Each step removes
from the node's force its components along the (orthonormalised) normals of its constraints -- the
reaction -- and after the step re-projects the node onto its surfaces and removes the normal part of
its velocity.

Volume: the triangles (vi, vj, vk), consistently oriented, enclose V = sum x_i . (x_j x x_k)/6.
Each step removes from the force its component along g = grad V (over free coordinates); the
removed amount is the pressure p = -(f . g)/(g . g), the multiplier.  After the step one Newton step
on V(x) = V0 along g restores the volume, and the velocity component along g is removed.
"""
from __future__ import annotations

import numpy as np

from .._numba import jit


@jit
def _normal(x, i3, t, kp, e):
    if t == 0:
        return kp[4 * e], kp[4 * e + 1], kp[4 * e + 2]
    dx, dy, dz = x[i3] - kp[4 * e], x[i3 + 1] - kp[4 * e + 1], x[i3 + 2] - kp[4 * e + 2]
    r = np.sqrt(dx * dx + dy * dy + dz * dz)
    return dx / r, dy / r, dz / r


@jit
def _project_vec(x, vec, kn, kt, kp, start, stop, kr):
    """Remove from vec[3i:3i+3] its components along the orthonormalised normals of constraints start..stop-1;
    the removed magnitudes go to kr[start..stop-1] when kr has entries (the reactions)."""
    i3 = 3 * kn[start]
    u = np.zeros((3, 3))
    m = 0
    for e in range(start, stop):
        nx, ny, nz = _normal(x, i3, kt[e], kp, e)
        for a in range(m):           # Gram-Schmidt against the previous normals
            d = nx * u[a, 0] + ny * u[a, 1] + nz * u[a, 2]
            nx -= d * u[a, 0]
            ny -= d * u[a, 1]
            nz -= d * u[a, 2]
        nn = np.sqrt(nx * nx + ny * ny + nz * nz)
        if nn > 1e-12 and m < 3:
            u[m, 0], u[m, 1], u[m, 2] = nx / nn, ny / nn, nz / nn
            m += 1
    for a in range(m):
        d = vec[i3] * u[a, 0] + vec[i3 + 1] * u[a, 1] + vec[i3 + 2] * u[a, 2]
        vec[i3] -= d * u[a, 0]
        vec[i3 + 1] -= d * u[a, 1]
        vec[i3 + 2] -= d * u[a, 2]
        if kr.shape[0] > 0 and start + a < stop:
            kr[start + a] = abs(d)


@jit
def slide_project_forces(x, kn, kt, kp, kr, f):
    """Remove the constraint-normal force components (storing their magnitudes, the reactions, in kr)."""
    e = 0
    k = kn.shape[0]
    while e < k:
        s = e
        while e < k and kn[e] == kn[s]:
            e += 1
        _project_vec(x, f, kn, kt, kp, s, e, kr)


@jit
def slide_stiffness(kn, kt, kp, kr, kd):
    """Geometric stiffness of a curved constraint: reaction / radius for a sphere (0 for a plane)."""
    for e in range(kn.shape[0]):
        if kt[e] == 1:
            kd[kn[e]] += kr[e] / kp[4 * e + 3]


@jit
def slide_correct(x, v, kn, kt, kp):
    kr_none = np.zeros(0)
    e = 0
    k = kn.shape[0]
    while e < k:
        s = e
        while e < k and kn[e] == kn[s]:
            e += 1
        i3 = 3 * kn[s]
        for sweep in range(8):       # alternating projections onto the node's surfaces
            for c in range(s, e):
                if kt[c] == 0:
                    d = kp[4 * c] * x[i3] + kp[4 * c + 1] * x[i3 + 1] + kp[4 * c + 2] * x[i3 + 2] - kp[4 * c + 3]
                    x[i3] -= d * kp[4 * c]
                    x[i3 + 1] -= d * kp[4 * c + 1]
                    x[i3 + 2] -= d * kp[4 * c + 2]
                else:
                    dx, dy, dz = x[i3] - kp[4 * c], x[i3 + 1] - kp[4 * c + 1], x[i3 + 2] - kp[4 * c + 2]
                    r = np.sqrt(dx * dx + dy * dy + dz * dz)
                    s_ = kp[4 * c + 3] / r
                    x[i3] = kp[4 * c] + s_ * dx
                    x[i3 + 1] = kp[4 * c + 1] + s_ * dy
                    x[i3 + 2] = kp[4 * c + 2] + s_ * dz
        _project_vec(x, v, kn, kt, kp, s, e, kr_none)


@jit
def volume_and_gradient(x, vi, vj, vk, im, g):
    """V and g = grad V (zero at held coordinates, where im = 0)."""
    for a in range(g.shape[0]):
        g[a] = 0.0
    V = 0.0
    for e in range(vi.shape[0]):
        i3, j3, k3 = 3 * vi[e], 3 * vj[e], 3 * vk[e]
        for (p3, q3, r3) in ((i3, j3, k3), (j3, k3, i3), (k3, i3, j3)):
            cx = x[q3 + 1] * x[r3 + 2] - x[q3 + 2] * x[r3 + 1]
            cy = x[q3 + 2] * x[r3] - x[q3] * x[r3 + 2]
            cz = x[q3] * x[r3 + 1] - x[q3 + 1] * x[r3]
            g[p3] += cx / 6.0
            g[p3 + 1] += cy / 6.0
            g[p3 + 2] += cz / 6.0
        V += (x[i3] * (x[j3 + 1] * x[k3 + 2] - x[j3 + 2] * x[k3 + 1])
              + x[i3 + 1] * (x[j3 + 2] * x[k3] - x[j3] * x[k3 + 2])
              + x[i3 + 2] * (x[j3] * x[k3 + 1] - x[j3 + 1] * x[k3])) / 6.0
    for a in range(g.shape[0]):
        if im[a] == 0.0:
            g[a] = 0.0
    return V


@jit
def volume_project_forces(x, vi, vj, vk, im, g, f):
    """Remove from f its component along grad V; returns the multiplier p (N/m^2)."""
    volume_and_gradient(x, vi, vj, vk, im, g)
    fg = 0.0
    gg = 0.0
    for a in range(g.shape[0]):
        fg += f[a] * g[a]
        gg += g[a] * g[a]
    lam = fg / gg
    for a in range(g.shape[0]):
        f[a] -= lam * g[a]
    return -lam


@jit
def volume_correct(x, v, vi, vj, vk, V0, im, g):
    V = volume_and_gradient(x, vi, vj, vk, im, g)
    gg = 0.0
    vg = 0.0
    for a in range(g.shape[0]):
        gg += g[a] * g[a]
        vg += v[a] * g[a]
    s = (V0 - V) / gg
    for a in range(g.shape[0]):
        x[a] += s * g[a]
        v[a] -= vg / gg * g[a]


def volume_ref(X, tris):
    X = np.asarray(X, float)
    return float(np.einsum("ij,ij->i", X[tris[:, 0]], np.cross(X[tris[:, 1]], X[tris[:, 2]])).sum() / 6.0)


def slide_project_ref(X, f, nodes, kinds, params):
    """numpy reference: remove from f the components along the orthonormalised constraint normals (per node)."""
    X, f = np.asarray(X, float), np.array(f, float)
    for i in np.unique(nodes):
        rows = np.flatnonzero(nodes == i)
        N = []
        for r in rows:
            nrm = params[r, :3] if kinds[r] == 0 else (X[i] - params[r, :3]) / np.linalg.norm(X[i] - params[r, :3])
            N.append(nrm)
        Q, R = np.linalg.qr(np.array(N).T)
        keep = np.abs(np.diag(R)) > 1e-12
        Q = Q[:, keep]
        f[i] -= Q @ (Q.T @ f[i])
    return f


def volume_gradient_ref(X, tris):
    """numpy reference: grad of V = sum x_i . (x_j x x_k)/6."""
    X = np.asarray(X, float)
    g = np.zeros_like(X)
    for a, b, c in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        np.add.at(g, tris[:, a], np.cross(X[tris[:, b]], X[tris[:, c]]) / 6)
    return g
