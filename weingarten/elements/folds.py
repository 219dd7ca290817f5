"""Fold elements (Appendix D): a tension S theta_e along each interior edge.

A fold is [i, j, k, l]: the edge i-j shared by the triangles (i, j, k) and (j, i, l), both oriented
so that their normals n1 = (x_j - x_i) x (x_k - x_i), n2 = (x_i - x_j) x (x_l - x_j) agree with the
surface's normal.  theta_e is the signed fold angle between n1 and n2, positive where the surface
bends towards its normal (the sign of b_ab, so that (1/2) sum l_e theta_e approximates the integral
of H dA with the paper's H).  The force on node i is S theta_e (x_j - x_i)/l_e, the opposite on j:
on a closed polyhedron this is exactly -grad(S sum_e l_e theta_e), by Schlafli's formula (claim
discrete-schlafli), so folds with S, triangles with T and a pressure p relax towards the linear
Weingarten surface 2TH + 2SK + p = 0.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sps

from weingarten._numba import jit
from weingarten.elements._common import add_axial
from weingarten.elements.base import (
    ForceGroup,
    Snippets,
    degenerate_triangles,
    element_columns,
    fd_jacobian,
)


@jit
def _fold_geometry(x, i3, j3, k3, l3):
    ex, ey, ez = x[j3] - x[i3], x[j3 + 1] - x[i3 + 1], x[j3 + 2] - x[i3 + 2]
    ax, ay, az = x[k3] - x[i3], x[k3 + 1] - x[i3 + 1], x[k3 + 2] - x[i3 + 2]
    bx, by, bz = x[l3] - x[j3], x[l3 + 1] - x[j3 + 1], x[l3 + 2] - x[j3 + 2]
    # n1 = e x a ; n2 = (-e) x b
    n1x, n1y, n1z = ey * az - ez * ay, ez * ax - ex * az, ex * ay - ey * ax
    n2x, n2y, n2z = -(ey * bz - ez * by), -(ez * bx - ex * bz), -(ex * by - ey * bx)
    n1 = np.sqrt(n1x * n1x + n1y * n1y + n1z * n1z)
    n2 = np.sqrt(n2x * n2x + n2y * n2y + n2z * n2z)
    le = np.sqrt(ex * ex + ey * ey + ez * ez)
    c = (n1x * n2x + n1y * n2y + n1z * n2z) / (n1 * n2)
    cx, cy, cz = n1y * n2z - n1z * n2y, n1z * n2x - n1x * n2z, n1x * n2y - n1y * n2x
    s = np.sqrt(cx * cx + cy * cy + cz * cz) / (n1 * n2)
    # towards the normal: the far vertex l lies on the n1 side of triangle (i, j, k)
    lx, ly, lz = x[l3] - x[i3], x[l3 + 1] - x[i3 + 1], x[l3 + 2] - x[i3 + 2]
    if lx * n1x + ly * n1y + lz * n1z < 0.0:
        s = -s
    theta = np.arctan2(s, c)
    return theta, le, ex, ey, ez, n1 / le, n2 / le  # heights of k and l over the edge


@jit
def fold_forces(x, fi, fj, fk, fl, S, f):
    for e in range(fi.shape[0]):
        i3, j3 = 3 * fi[e], 3 * fj[e]
        theta, le, ex, ey, ez, hk, hl = _fold_geometry(x, i3, j3, 3 * fk[e], 3 * fl[e])
        add_axial(f, i3, j3, S[e] * theta / le, ex, ey, ez)


@jit
def fold_angles(x, fi, fj, fk, fl, out):
    for e in range(fi.shape[0]):
        out[e] = _fold_geometry(x, 3 * fi[e], 3 * fj[e], 3 * fk[e], 3 * fl[e])[0]


@jit
def fold_stiffness(x, fi, fj, fk, fl, S, kd):
    """Per-node bound: 2|S theta|/l (the edge tension) + |S| (1/h_k + 1/h_l) (the fold angle's gradient)."""
    for e in range(fi.shape[0]):
        theta, le, ex, ey, ez, hk, hl = _fold_geometry(
            x, 3 * fi[e], 3 * fj[e], 3 * fk[e], 3 * fl[e]
        )
        a = abs(S[e])
        kk = 2.0 * abs(S[e] * theta) / le + a * (1.0 / hk + 1.0 / hl)
        kd[fi[e]] += kk
        kd[fj[e]] += kk
        kd[fk[e]] += a / hk
        kd[fl[e]] += a / hl


@jit
def fold_max_force(x, fi, fj, fk, fl, S):
    out = 0.0
    for e in range(fi.shape[0]):
        theta = _fold_geometry(x, 3 * fi[e], 3 * fj[e], 3 * fk[e], 3 * fl[e])[0]
        v = abs(S[e] * theta)
        if v > out:
            out = v
    return out


# ---------------------------------------------------------------------- reference and helpers
def fold_angle_ref(X, folds):
    X = np.asarray(X, float)
    i, j, k, l = (folds[:, c] for c in range(4))
    e = X[j] - X[i]
    n1 = np.cross(e, X[k] - X[i])
    n2 = np.cross(-e, X[l] - X[j])
    n1u = n1 / np.linalg.norm(n1, axis=1)[:, None]
    n2u = n2 / np.linalg.norm(n2, axis=1)[:, None]
    s = np.linalg.norm(np.cross(n1u, n2u), axis=1) * np.sign(
        np.einsum("ij,ij->i", X[l] - X[i], n1) + 0.0
    )
    s = np.where(s == 0, 0.0, s)
    return np.arctan2(s, np.einsum("ij,ij->i", n1u, n2u))


def fold_angle_gradient(X, folds):
    """d theta / d x of each fold's angle at its four nodes i, j, k, l: (f, 4, 3) (1/m).

    With e = x_j - x_i, n1 = e x (x_k - x_i) and n2 = (-e) x (x_l - x_j) (the normals of the triangles (i, j, k)
    and (j, i, l)): grad_k = |e| n1/|n1|^2 and grad_l = |e| n2/|n2|^2 (a far vertex moves the angle at the rate
    1/height of its triangle, along the normal; a far vertex lifted along its normal bends the surface towards it,
    the folds' positive sense); moving i or j along the edge changes no plane, so their
    gradients are perpendicular to e, and the angle's invariance under translations and rotations gives them:
    grad_i = (e x r)/|e|^2, r = -(x_k - x_j) x grad_k - (x_l - x_j) x grad_l, grad_j = -(grad_i + grad_k + grad_l).
    Held to central differences of fold_angle_ref in tests/test_design.py."""
    X = np.asarray(X, float)
    i, j, k, l = (folds[:, c] for c in range(4))
    e = X[j] - X[i]
    le = np.linalg.norm(e, axis=1)
    n1 = np.cross(e, X[k] - X[i])
    n2 = np.cross(-e, X[l] - X[j])
    gk = (le / np.einsum("ij,ij->i", n1, n1))[:, None] * n1
    gl = (le / np.einsum("ij,ij->i", n2, n2))[:, None] * n2
    r = -np.cross(X[k] - X[j], gk) - np.cross(X[l] - X[j], gl)
    gi = np.cross(e, r) / (le * le)[:, None]
    gj = -(gi + gk + gl)
    return np.stack([gi, gj, gk, gl], axis=1)


def fold_jacobian(X, folds, S):
    """d f / d x (3n x 3n) of the folds' forces S theta (x_j - x_i)/l on i (the opposite on j), exact:
    d/dx [S theta e/l] = S (e/l) grad(theta)^T + S theta d(e/l)/dx, d(e/l)/d x_j = (I - e e^T/l^2)/l = -d/d x_i."""
    X = np.asarray(X, float)
    n = len(X)
    S = np.broadcast_to(np.asarray(S, float), (len(folds),))
    th = fold_angle_ref(X, folds)
    g = fold_angle_gradient(X, folds)
    i, j = folds[:, 0], folds[:, 1]
    e = X[j] - X[i]
    le = np.linalg.norm(e, axis=1)
    u = e / le[:, None]
    P = (np.eye(3)[None] - u[:, :, None] * u[:, None, :]) / le[:, None, None]
    rows, cols, vals = [], [], []
    for a, node in enumerate(folds.T):
        blk = S[:, None, None] * u[:, :, None] * g[:, a][:, None, :]  # d(force on i)/d x_node
        if a == 0:
            blk = blk - (S * th)[:, None, None] * P
        elif a == 1:
            blk = blk + (S * th)[:, None, None] * P
        for target, sign in ((i, 1.0), (j, -1.0)):
            r = 3 * target[:, None, None] + np.arange(3)[None, :, None]
            c = 3 * node[:, None, None] + np.arange(3)[None, None, :]
            rows.append(np.broadcast_to(r, blk.shape).ravel())
            cols.append(np.broadcast_to(c, blk.shape).ravel())
            vals.append((sign * blk).ravel())
    return sps.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(3 * n, 3 * n)
    )


def fold_forces_ref(X, folds, S):
    """numpy reference: (n, 3) forces S theta (x_j - x_i)/l on i, the opposite on j."""
    X = np.asarray(X, float)
    th = fold_angle_ref(X, folds)
    i, j = folds[:, 0], folds[:, 1]
    e = X[j] - X[i]
    t = (np.asarray(S, float) * th / np.linalg.norm(e, axis=1))[:, None] * e
    f = np.zeros_like(X)
    np.add.at(f, i, t)
    np.add.at(f, j, -t)
    return f


def folds_from_triangles(triangles) -> np.ndarray:
    """Every interior edge of a consistently oriented triangulation as a fold [i, j, k, l].

    Raises ValueError naming the edge when two triangles traverse an edge in the same direction
    (inconsistent orientation) or when more than two triangles share it."""
    tri = np.asarray(triangles, dtype=np.int64)
    half = {}
    for e, t in enumerate(tri):
        for m in range(3):
            a, b, c = int(t[m]), int(t[(m + 1) % 3]), int(t[(m + 2) % 3])
            if (a, b) in half:
                raise ValueError(
                    f"triangles {half[(a, b)][1]} and {e} both run along edge {a}-{b} in the same "
                    f"direction: the triangles are not consistently oriented (or the edge is non-manifold)"
                )
            half[(a, b)] = (c, e)
    out = [
        (a, b, c, half[(b, a)][0]) for (a, b), (c, _) in half.items() if a < b and (b, a) in half
    ]
    return np.array(out, dtype=np.int64).reshape(-1, 4)


class Folds(ForceGroup):
    NAME = "folds"
    LABEL = "fold"
    INDEX = ("folds", 4)
    VALUES = {
        "fold_S": (0.0, 0, np.float64, "fold coefficient S (N): a tension S theta along the fold")
    }
    FEATURES = ("folds",)
    ARGS = ("fi", "fj", "fk", "fl", "S")
    LAPLACIAN = True  # (folds ride on the films' triangles)
    RESULT = {"fold_angles": np.zeros(0)}

    def features(self):
        return self.FEATURES if len(self) and np.any(self.fold_S != 0) else ()

    def validate(self, net):
        fo = self.folds
        rep = np.array([len(set(r.tolist())) < 4 for r in fo])
        if rep.any():
            e = int(np.argmax(rep))
            raise ValueError(
                f"fold {e} repeats a node {fo[e].tolist()} (a fold is [i, j, k, l], four distinct nodes)"
            )
        if not np.all(np.isfinite(self.fold_S)):
            e = int(np.argmax(~np.isfinite(self.fold_S)))
            raise ValueError(f"fold {e} has a non-finite S ({self.fold_S[e]})")
        x = net.nodes
        for tri_cols, which in (((0, 1, 2), "k"), ((1, 0, 3), "l")):
            bad = degenerate_triangles(*(x[fo[:, m]] for m in tri_cols))[0]
            if bad.any():
                e = int(np.argmax(bad))
                raise ValueError(
                    f"fold {e} (nodes {fo[e].tolist()}): the triangle on the side of {which} is degenerate"
                )

    def edges(self):
        fo = self.folds
        return np.concatenate([fo[:, [0, 1]], fo[:, [0, 2]], fo[:, [0, 3]]])

    JSON_KEYS = ("folds", "fold_S")

    def to_json(self):
        S = self.fold_S
        return {
            "folds": self.folds.tolist(),
            "fold_S": float(S[0]) if np.all(S == S[0]) else S.tolist(),
        }

    @classmethod
    def from_json(cls, d, nodes):
        if not len(d.get("folds", [])):
            return None
        return cls(len(nodes), folds=d["folds"], fold_S=d.get("fold_S", 0.0))

    def pack(self):
        c = np.ascontiguousarray
        return {
            **{k: c(self.folds[:, m]) for m, k in enumerate(("fi", "fj", "fk", "fl"))},
            "S": self.fold_S,
        }

    @classmethod
    def snippets(cls, features):
        return Snippets(
            imports=[
                "from weingarten.elements.folds import fold_forces, fold_stiffness, fold_max_force"
            ],
            forces=["    fold_forces(x, fi, fj, fk, fl, S, f)"],
            stiffness=["    fold_stiffness(x, fi, fj, fk, fl, S, kd)"],
            maxforce=["    mf = max(mf, fold_max_force(x, fi, fj, fk, fl, S))"],
        )

    def forces_ref(self, X):
        return fold_forces_ref(X, self.folds, self.fold_S)

    def jacobian(self, X):
        """d f / d x, exact (fold_jacobian)."""
        return fold_jacobian(np.asarray(X, float), self.folds, self.fold_S)

    def jacobian_fd(self, X):
        """The same by central differences (the reference the tests hold fold_jacobian to)."""
        return fd_jacobian(self.forces_ref, np.asarray(X, float), self.folds)

    DERIVATIVES = {"fold_S": "N"}

    def force_derivative(self, X, name):
        """d f / d S_e: theta_e (x_j - x_i)/l_e on node i, its opposite on j (the force is linear in S)."""
        if name != "fold_S":
            return super().force_derivative(X, name)
        i, j = self.folds[:, 0], self.folds[:, 1]
        d = X[j] - X[i]
        t = (fold_angle_ref(X, self.folds) / np.linalg.norm(d, axis=1))[:, None] * d
        return element_columns(self.n_nodes, self.folds[:, :2], np.stack([t, -t], axis=1))

    def max_force_ref(self, X):
        return float(np.abs(self.fold_S * fold_angle_ref(X, self.folds)).max())

    def result_fields(self, X, packed):
        return {"fold_angles": fold_angle_ref(X, self.folds)}
