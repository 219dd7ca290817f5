"""Zero-length springs: a constant tension coefficient q (N/m), so the tension is q L and the force on node i
of spring i-j is q (x_j - x_i) ("Numerical strategy": f = (T/L) dx with T/L constant).  The product of the
principal stresses of a fine net of them is q^2 whatever the deformation (P = k^2, the claims of
``derivations/springs.py``)."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sps

from weingarten._numba import jit
from weingarten.elements.base import ForceGroup, Snippets, element_columns, json_rows


@jit
def _length(x, i3, j3):
    s = 0.0
    for c in range(3):
        d = x[j3 + c] - x[i3 + c]
        s += d * d
    return np.sqrt(s)


@jit
def spring_forces(x, si, sj, q, f):
    """Accumulate the spring forces into f (all (3n,) flat)."""
    for e in range(si.shape[0]):
        i3 = 3 * si[e]
        j3 = 3 * sj[e]
        qe = q[e]
        dx = qe * (x[j3] - x[i3])  # unrolled: 14 % faster than a loop over c on the 300^2 grid
        dy = qe * (x[j3 + 1] - x[i3 + 1])
        dz = qe * (x[j3 + 2] - x[i3 + 2])
        f[i3] += dx
        f[i3 + 1] += dy
        f[i3 + 2] += dz
        f[j3] -= dx
        f[j3 + 1] -= dy
        f[j3 + 2] -= dz


@jit
def spring_stiffness(si, sj, q, kd):
    """Stiffness q of each spring at both its end nodes (the driver's masses m = (dt^2/2) sum q x safety).

    Leapfrog is stable when dt^2 lambda_max(M^-1 K) <= 4; the spring Hessian q [[I, -I], [-I, I]] has
    Gershgorin row sum 2 sum q at a node, so m_i >= (dt^2/4) 2 sum q = (dt^2/2) sum q suffices."""
    for e in range(si.shape[0]):
        kq = abs(q[e])  # a strut (q < 0) is as stiff as a tie: the bound takes |q|
        kd[si[e]] += kq
        kd[sj[e]] += kq


@jit
def spring_max_force(x, si, sj, q):
    """Largest spring force |q| L (N) (tension or, for a strut, compression)."""
    out = 0.0
    for e in range(si.shape[0]):
        t = abs(q[e]) * _length(x, 3 * si[e], 3 * sj[e])
        if t > out:
            out = t
    return out


@jit
def spring_lengths(x, si, sj, out):
    """Current length (m) of every spring into out (no per-spring temporaries)."""
    for e in range(si.shape[0]):
        out[e] = _length(x, 3 * si[e], 3 * sj[e])


def spring_forces_ref(x, springs, q):
    """numpy reference: (n, 3) forces for x of shape (n, 3)."""
    x = np.asarray(x, float).reshape(-1, 3)
    d = (x[springs[:, 1]] - x[springs[:, 0]]) * np.asarray(q)[:, None]
    f = np.zeros_like(x)
    np.add.at(f, springs[:, 0], d)
    np.add.at(f, springs[:, 1], -d)
    return f


def laplacian(n, springs, q) -> sps.csr_matrix:
    """The q-weighted graph Laplacian (n x n): the stiffness of the springs in each coordinate."""
    i, j = springs[:, 0], springs[:, 1]
    return sps.csr_matrix(
        (
            np.concatenate([q, q, -q, -q]),
            (np.concatenate([i, j, i, j]), np.concatenate([i, j, j, i])),
        ),
        shape=(n, n),
    )


def check_pairs(label, el, n):
    """No element joins a node to itself (el: (m, 2) node pairs)."""
    self_loop = el[:, 0] == el[:, 1]
    if self_loop.any():
        e = int(np.argmax(self_loop))
        raise ValueError(f"{label} {e} joins node {int(el[e, 0])} to itself")


class Springs(ForceGroup):
    NAME = "springs"
    LABEL = "spring"
    INDEX = ("springs", 2)
    VALUES = {
        "q": (0.0, 0, np.float64, "tension coefficient (N/m): > 0 a tie, < 0 a strut (compression)")
    }
    FEATURES = ("springs",)
    ARGS = ("si", "sj", "q")
    LAPLACIAN = True
    RESULT = {"spring_forces": np.zeros(0), "spring_lengths": np.zeros(0)}

    def validate(self, net):
        s, q, n = self.springs, self.q, self.n_nodes
        check_pairs("spring", s, n)
        lo, hi = np.minimum(s[:, 0], s[:, 1]), np.maximum(s[:, 0], s[:, 1])
        key = lo * np.int64(n) + hi  # one int64 per node pair (n^2 < 2^63 for n < 3e9)
        order = np.argsort(key, kind="stable")
        ks = key[order]
        dup = ks[1:] == ks[:-1]
        if dup.any():
            a, b = int(order[np.argmax(dup)]), int(order[np.argmax(dup) + 1])
            raise ValueError(
                f"springs {min(a, b)} and {max(a, b)} both join nodes {(int(lo[a]), int(hi[a]))}"
            )
        if not np.all(np.isfinite(q)):
            e = int(np.argmax(~np.isfinite(q)))
            raise ValueError(f"spring {e} has a non-finite tension coefficient q = {q[e]}")
        if np.any(q == 0):
            e = int(np.argmax(q == 0))
            raise ValueError(
                f"spring {e} has tension coefficient q = 0 (a spring of no force: leave it out; q > 0 "
                f"N/m for a tie, q < 0 for a strut)"
            )
        d = net.nodes[s[:, 1]] - net.nodes[s[:, 0]]
        L2 = np.einsum("ij,ij->i", d, d)
        if np.any(L2 == 0):
            e = int(np.argmax(L2 == 0))
            raise ValueError(
                f"spring {e} has zero length: nodes {int(s[e, 0])} and {int(s[e, 1])} coincide"
            )

    JSON_KEYS = ("springs",)

    def to_json(self):
        return {
            "springs": [[int(i), int(j), float(qq)] for (i, j), qq in zip(self.springs, self.q)]
        }

    @classmethod
    def from_json(cls, d, nodes):
        a = json_rows(d, "springs", "[i, j, q]")
        if a is None:
            return None
        return cls(len(nodes), springs=a[:, :2], q=a[:, 2])

    def pack(self):
        return {
            "si": np.ascontiguousarray(self.springs[:, 0]),
            "sj": np.ascontiguousarray(self.springs[:, 1]),
            "q": self.q,
        }

    @classmethod
    def snippets(cls, features):
        return Snippets(
            imports=[
                "from weingarten.elements.springs import spring_forces, spring_stiffness, spring_max_force"
            ],
            forces=["    spring_forces(x, si, sj, q, f)"],
            stiffness=["    spring_stiffness(si, sj, q, kd)"],
            maxforce=["    mf = max(mf, spring_max_force(x, si, sj, q))"],
        )

    def forces_ref(self, X):
        return spring_forces_ref(X, self.springs, self.q)

    def jacobian(self, X):
        return -sps.kron(
            laplacian(self.n_nodes, self.springs, self.q), sps.identity(3), format="csr"
        )

    DERIVATIVES = {"q": "N/m"}

    def force_derivative(self, X, name):
        """d f / d q_e: x_j - x_i on node i, its opposite on j (the force q (x_j - x_i) is linear in q)."""
        if name != "q":
            return super().force_derivative(X, name)
        d = X[self.springs[:, 1]] - X[self.springs[:, 0]]
        return element_columns(self.n_nodes, self.springs, np.stack([d, -d], axis=1))

    def max_force_ref(self, X):
        return float(
            (
                np.abs(self.q)
                * np.linalg.norm(X[self.springs[:, 1]] - X[self.springs[:, 0]], axis=1)
            ).max()
        )

    def laplacian_weights(self, X):
        """The springs with weights |q| (N/m; struts count by their size)."""
        return self.springs, np.abs(self.q)

    def linear(self) -> bool:
        return True

    def result_fields(self, X, packed):
        if packed is None:
            L = np.linalg.norm(X[self.springs[:, 1]] - X[self.springs[:, 0]], axis=1)
        else:
            L = np.zeros(len(self))
            spring_lengths(X.reshape(-1), packed["si"], packed["sj"], L)
        return {"spring_forces": self.q * L, "spring_lengths": L}

    def diagnose(self, X, X_start, packed):
        L = np.linalg.norm(X[self.springs[:, 1]] - X[self.springs[:, 0]], axis=1)
        L0 = np.linalg.norm(X_start[self.springs[:, 1]] - X_start[self.springs[:, 0]], axis=1)
        shrunk = L < 1e-9 * L0
        if shrunk.any():
            e = int(np.argmax(shrunk))
            return (
                f"spring {e} (nodes {self.springs[e].tolist()}) collapsed to {L[e]:.3g} m from {L0[e]:.3g} m "
                f"({int(shrunk.sum())} springs collapsed)"
            )
        return None
