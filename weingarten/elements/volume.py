"""A prescribed enclosed volume (Appendix D: "the constraint of constant volume is assured by applying a
constant pressure to the surface, the pressure is simply the Lagrange multiplier").

The triangles (vi, vj, vk), consistently oriented, enclose V = sum x_i . (x_j x x_k)/6.  Each relaxation step
removes from the force its component along g = grad V (over free coordinates); the removed amount is the
pressure p = -(f . g)/(g . g), the multiplier.  After the step one Newton step on V(x) = V0 along g restores
the volume, and the velocity component along g is removed.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sps

from weingarten._numba import jit
from weingarten.elements.base import ReactionGroup, Snippets, as_index_array, check_keys


@jit
def volume_and_gradient(x, vi, vj, vk, im, g):
    """V and g = grad V (zero at held coordinates, where im = 0)."""
    for a in range(g.shape[0]):
        g[a] = 0.0
    V = 0.0
    for e in range(vi.shape[0]):
        i3, j3, k3 = 3 * vi[e], 3 * vj[e], 3 * vk[e]
        for p3, q3, r3 in ((i3, j3, k3), (j3, k3, i3), (k3, i3, j3)):
            cx = x[q3 + 1] * x[r3 + 2] - x[q3 + 2] * x[r3 + 1]
            cy = x[q3 + 2] * x[r3] - x[q3] * x[r3 + 2]
            cz = x[q3] * x[r3 + 1] - x[q3 + 1] * x[r3]
            g[p3] += cx / 6.0
            g[p3 + 1] += cy / 6.0
            g[p3 + 2] += cz / 6.0
        V += (
            x[i3] * (x[j3 + 1] * x[k3 + 2] - x[j3 + 2] * x[k3 + 1])
            + x[i3 + 1] * (x[j3 + 2] * x[k3] - x[j3] * x[k3 + 2])
            + x[i3 + 2] * (x[j3] * x[k3 + 1] - x[j3 + 1] * x[k3])
        ) / 6.0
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
    return float(
        np.einsum("ij,ij->i", X[tris[:, 0]], np.cross(X[tris[:, 1]], X[tris[:, 2]])).sum() / 6.0
    )


def volume_gradient_ref(X, tris):
    """numpy reference: grad of V = sum x_i . (x_j x x_k)/6."""
    X = np.asarray(X, float)
    g = np.zeros_like(X)
    for a, b, c in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        np.add.at(g, tris[:, a], np.cross(X[tris[:, b]], X[tris[:, c]]) / 6)
    return g


def _skew(v):
    """[v]_x (k, 3, 3): [v]_x u = v x u."""
    z = np.zeros(len(v))
    return np.stack(
        [
            np.stack([z, -v[:, 2], v[:, 1]], 1),
            np.stack([v[:, 2], z, -v[:, 0]], 1),
            np.stack([-v[:, 1], v[:, 0], z], 1),
        ],
        1,
    )


def volume_hessian_ref(X, tris):
    """d^2 V / dx^2 (3n x 3n): d/dx_j of (x_j x x_k)/6 = -[x_k]_x / 6 for each cyclic (i, j, k)."""
    n = len(X)
    rows, cols, vals = [], [], []
    for a, b, c in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        # d g_a / d x_b = -[x_c]_x / 6 and d g_a / d x_c = [x_b]_x / 6
        for other, third, sign in ((b, c, -1.0), (c, b, 1.0)):
            B = sign * _skew(X[tris[:, third]]) / 6.0
            r = (
                3 * tris[:, a][:, None, None]
                + np.arange(3)[None, :, None]
                + 0 * np.arange(3)[None, None, :]
            )
            cc = (
                3 * tris[:, other][:, None, None]
                + np.arange(3)[None, None, :]
                + 0 * np.arange(3)[None, :, None]
            )
            rows.append(r.ravel())
            cols.append(cc.ravel())
            vals.append(B.ravel())
    return sps.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(3 * n, 3 * n)
    )


class Volume(ReactionGroup):
    NAME = "volume"
    LABEL = "volume triangle"
    INDEX = ("volume_triangles", 3)
    PARAMS = {"volume_target": None}
    FEATURES = ("volume",)
    ARGS = ("vi", "vj", "vk", "vol", "g")
    PROJECT_WRITES = ("g",)
    RESULT = {"pressure": None}

    def _params(self, params):
        if "volume_target" in params:
            v = params["volume_target"]
            self.volume_target = None if v is None else float(v)

    def features(self):
        return self.FEATURES if self.volume_target is not None else ()

    def check_range(self, n):
        vt = self.volume_triangles
        out = (vt < 0) | (vt >= n)
        if out.any():
            raise ValueError(
                f"volume triangle {int(np.argmax(out.any(axis=1)))} refers to a node out of range"
            )

    def validate(self, net):
        if self.volume_target is None:
            raise ValueError(
                "volume: triangles are given but no target volume (use Net.enclose_volume)"
            )
        if not (np.isfinite(self.volume_target) and self.volume_target != 0):
            raise ValueError(
                f"volume: the target volume must be finite and non-zero, got {self.volume_target}"
            )
        vt = self.volume_triangles
        if not len(vt):
            raise ValueError("volume: a target volume is given but no triangles enclose it")
        g = volume_gradient_ref(net.nodes, vt)
        if not np.any((g != 0) & ~net.fixed):
            raise ValueError(
                "volume: every node of the enclosing triangles is held, so nothing can change the volume "
                "(the pressure would be undetermined)"
            )

    def edges(self):
        return np.zeros((0, 2), np.int64)  # the triangles that enclose it are elements of their own

    @classmethod
    def enclose(cls, n_nodes, nodes, triangles, target=None):
        tri = as_index_array("volume triangles", triangles, 3)
        if len(tri) == 0:
            raise ValueError("enclose_volume: no triangles enclose the volume")
        V = volume_ref(nodes, tri) if target is None else float(target)
        if not np.isfinite(V) or V == 0:
            raise ValueError(
                f"enclose_volume: the target volume must be finite and non-zero, got {V}"
            )
        return cls(n_nodes, volume_triangles=tri, volume_target=V)

    JSON_KEYS = ("volume",)

    def to_json(self):
        target = None if self.volume_target is None else float(self.volume_target)
        return {"volume": {"triangles": self.volume_triangles.tolist(), "target": target}}

    @classmethod
    def from_json(cls, d, nodes):
        if "volume" not in d:
            return None
        vol = d["volume"]
        if not isinstance(vol, dict):
            raise ValueError(
                "volume: expected {'triangles': [[i, j, k], ...] or 'all', 'target': V0}"
            )
        check_keys(vol, ("triangles", "target"), "volume: ")
        tri = vol.get("triangles", "all")
        if isinstance(tri, str):
            if tri != "all":
                raise ValueError(f"volume: triangles must be a list or 'all', got {tri!r}")
            tri = d.get("triangles", [])
        return cls.enclose(len(nodes), nodes, tri, vol.get("target"))

    def pack(self):
        c = np.ascontiguousarray
        vt = self.volume_triangles
        return {
            "vi": c(vt[:, 0]),
            "vj": c(vt[:, 1]),
            "vk": c(vt[:, 2]),
            "vol": np.array([self.volume_target, 0.0]),
            "g": np.zeros(3 * self.n_nodes),
        }

    @classmethod
    def snippets(cls, features):
        return Snippets(
            imports=[
                "from weingarten.elements.volume import volume_project_forces, volume_correct"
            ],
            project=["        vol[1] = volume_project_forces(x, vi, vj, vk, im, g, f)"],
            correct=["        volume_correct(x, v, vi, vj, vk, vol[0], im, g)"],
        )

    def project_final(self, x, f, packed, im):
        return {
            "pressure": float(
                volume_project_forces(
                    x, packed["vi"], packed["vj"], packed["vk"], im, packed["g"], f
                )
            )
        }

    # -------------------------------------------------------------- Newton: c = V - V0, multiplier = pressure

    def constraint_values(self, X):
        return np.array([volume_ref(X, self.volume_triangles) - self.volume_target])

    def constraint_gradient(self, X):
        return sps.csr_matrix(volume_gradient_ref(X, self.volume_triangles).reshape(1, -1))

    def constraint_hessian(self, X, mu):
        return float(mu[0]) * volume_hessian_ref(X, self.volume_triangles)

    DERIVATIVES = {"volume_target": "m^3"}

    def constraint_derivative(self, X, name):
        """d c / d V0 = -1 (c = V - V0)."""
        if name != "volume_target":
            return super().force_derivative(X, name)
        return sps.csr_matrix(np.array([[-1.0]]))

    def force_derivative(self, X, name):
        if name != "volume_target":
            return super().force_derivative(X, name)
        return sps.csr_matrix((3 * self.n_nodes, 1))

    def field_values(self, name):
        return (
            np.array([float(self.volume_target)])
            if name == "volume_target"
            else super().field_values(name)
        )

    def set_field_values(self, name, values):
        if name == "volume_target":
            self._params({"volume_target": float(np.asarray(values).reshape(-1)[0])})
        else:
            super().set_field_values(name, values)

    def constraint_scale(self, X):
        return np.array([abs(self.volume_target)])

    def constraint_error(self, X):
        return abs(volume_ref(X, self.volume_triangles) - self.volume_target) / abs(
            self.volume_target
        )

    def multiplier_fields(self, X, mu):
        return {"pressure": float(mu[0])}
