"""Length constraints (bars): a bar i-j of prescribed length L0 carries the tension t + kb (L - L0),
where t is a Lagrange multiplier (augmented Lagrangian, Uzawa): whenever the relaxation has converged
for the current t but some length is off by more than the tolerance, t <- t + kb (L - L0) and the
relaxation continues -- 'if a cable of an equal mesh net is too long we increase the tension'.
At that (equilibrium) moment kb is also raised to 10 |t|/L0 if smaller, so that the outer iteration
contracts by about a factor 10 whatever the tension.  At convergence the lengths equal L0 (to the
tolerance) and t + kb (L - L0) is the bar force (N)."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sps

from weingarten._numba import jit
from weingarten.elements._common import add_axial
from weingarten.elements.base import ConstraintGroup, Snippets, axial_jacobian, json_rows
from weingarten.elements.springs import check_pairs


@jit
def _len(x, i3, j3):
    dx, dy, dz = x[j3] - x[i3], x[j3 + 1] - x[i3 + 1], x[j3 + 2] - x[i3 + 2]
    return dx, dy, dz, np.sqrt(dx * dx + dy * dy + dz * dz)


@jit
def bar_forces(x, bi, bj, L0, kb, tb, f):
    for e in range(bi.shape[0]):
        i3, j3 = 3 * bi[e], 3 * bj[e]
        dx, dy, dz, L = _len(x, i3, j3)
        add_axial(f, i3, j3, (tb[e] + kb[e] * (L - L0[e])) / L, dx, dy, dz)


@jit
def bar_stiffness(x, bi, bj, L0, kb, tb, kd):
    for e in range(bi.shape[0]):
        dx, dy, dz, L = _len(x, 3 * bi[e], 3 * bj[e])
        kk = 2.0 * (kb[e] + abs(tb[e] + kb[e] * (L - L0[e])) / L)
        kd[bi[e]] += kk
        kd[bj[e]] += kk


@jit
def bar_max_force(x, bi, bj, L0, kb, tb):
    out = 0.0
    for e in range(bi.shape[0]):
        L = _len(x, 3 * bi[e], 3 * bj[e])[3]
        v = abs(tb[e] + kb[e] * (L - L0[e]))
        if v > out:
            out = v
    return out


@jit
def bar_update(x, bi, bj, L0, kb, tb):
    """The multiplier step t <- t + kb (L - L0) at an equilibrium of the inner relaxation; then
    kb >= 10 |t| / L0, so that the penalty keeps pace with the bar's geometric stiffness."""
    for e in range(bi.shape[0]):
        L = _len(x, 3 * bi[e], 3 * bj[e])[3]
        tb[e] += kb[e] * (L - L0[e])
        k_min = 10.0 * abs(tb[e]) / L0[e]
        if kb[e] < k_min:
            kb[e] = k_min


@jit
def bar_error(x, bi, bj, L0):
    """max |L - L0| / L0."""
    out = 0.0
    for e in range(bi.shape[0]):
        L = _len(x, 3 * bi[e], 3 * bj[e])[3]
        v = abs(L - L0[e]) / L0[e]
        if v > out:
            out = v
    return out


def bar_forces_ref(X, bars, L0, kb, tb):
    """numpy reference: (n, 3) forces of bars with tension tb + kb (L - L0)."""
    X = np.asarray(X, float)
    d = X[bars[:, 1]] - X[bars[:, 0]]
    L = np.linalg.norm(d, axis=1)
    t = ((np.asarray(tb) + np.asarray(kb) * (L - np.asarray(L0))) / L)[:, None] * d
    f = np.zeros_like(X)
    np.add.at(f, bars[:, 0], t)
    np.add.at(f, bars[:, 1], -t)
    return f


def bars_cannot_be_met(nodes, fixed, bars, L0, max_sources=8):
    """(a, b, path length, distance) of two fully held nodes further apart than the shortest chain of bars
    joining them (the lengths cannot all be met), or None.  Checked from up to max_sources held nodes spread
    over the net (farthest-point sampling: the extremes, where a chain is pulled tightest); a violation this
    misses is found by the relaxation (the length constraints not approaching)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import dijkstra

    held = np.flatnonzero(fixed.all(axis=1))
    held = np.intersect1d(held, np.unique(bars))
    if len(held) < 2:
        return None
    sub, inv = np.unique(bars, return_inverse=True)
    inv = inv.reshape(bars.shape)
    g = coo_matrix((L0, (inv[:, 0], inv[:, 1])), shape=(len(sub), len(sub))).tocsr()
    P = nodes[held]
    pick = [int(np.argmax(np.linalg.norm(P - P.mean(axis=0), axis=1)))]
    d = np.linalg.norm(P - P[pick[0]], axis=1)
    while len(pick) < min(max_sources, len(held)):
        pick.append(int(np.argmax(d)))
        d = np.minimum(d, np.linalg.norm(P - P[pick[-1]], axis=1))
    src = held[pick]
    loc = np.searchsorted(sub, src)
    D = dijkstra(g, directed=False, indices=loc)
    tgt = np.searchsorted(sub, held)
    for r, a in enumerate(src):
        path = D[r, tgt]
        dist = np.linalg.norm(nodes[held] - nodes[a], axis=1)
        bad = np.isfinite(path) & (dist > path * (1 + 1e-9))
        if bad.any():
            k = int(np.argmax(bad))
            return int(a), int(held[k]), float(path[k]), float(dist[k])
    return None


class Bars(ConstraintGroup):
    NAME = "bars"
    LABEL = "bar"
    INDEX = ("bars", 2)
    VALUES = {
        "bar_length": (0.0, 0, np.float64, "prescribed length L0 (m), > 0"),
        "bar_stiffness": (
            np.nan,
            0,
            np.float64,
            "augmented-Lagrangian penalty kb (N/m); default 100 x max q",
        ),
    }
    FEATURES = ("bars",)
    ARGS = ("bi", "bj", "L0", "kb", "tb")
    STATE = ("kb", "tb")
    RESULT = {"bar_forces": None, "bar_lengths": None}

    def finalise(self, net):
        kb = self.bar_stiffness
        if np.any(np.isnan(kb)):
            q = net.q
            self.bar_stiffness = np.where(np.isnan(kb), 100.0 * (q.max() if len(q) else 1.0), kb)

    def validate(self, net):
        b = self.bars
        check_pairs("bar", b, self.n_nodes)
        bad = ~(np.isfinite(self.bar_length) & (self.bar_length > 0))
        if bad.any():
            e = int(np.argmax(bad))
            raise ValueError(
                f"bar {e} has length L0 = {self.bar_length[e]} (a bar needs a length > 0 m)"
            )
        bad = ~(np.isfinite(self.bar_stiffness) & (self.bar_stiffness > 0))
        if bad.any():
            e = int(np.argmax(bad))
            raise ValueError(
                f"bar {e} has penalty stiffness {self.bar_stiffness[e]} (needs > 0 N/m)"
            )
        L = np.linalg.norm(net.nodes[b[:, 1]] - net.nodes[b[:, 0]], axis=1)
        if np.any(L == 0):
            e = int(np.argmax(L == 0))
            raise ValueError(
                f"bar {e} has zero current length: nodes {int(b[e, 0])} and {int(b[e, 1])} coincide"
            )
        both = net.fixed[b[:, 0]].all(axis=1) & net.fixed[b[:, 1]].all(axis=1)
        off = both & (np.abs(L - self.bar_length) > 1e-9 * self.bar_length)
        if off.any():
            e = int(np.argmax(off))
            raise ValueError(
                f"bar {e} joins the fixed nodes {int(b[e, 0])} and {int(b[e, 1])}, {L[e]:.6g} m apart, "
                f"but must be {self.bar_length[e]:.6g} m long: the constraint cannot be met"
            )
        far = bars_cannot_be_met(net.nodes, net.fixed, b, self.bar_length)
        if far is not None:
            a, c, path, dist = far
            raise ValueError(
                f"the bars cannot all be met: the fixed nodes {a} and {c} are {dist:.6g} m apart but the "
                f"shortest chain of bars between them is {path:.6g} m long"
            )

    JSON_KEYS = ("bars", "bar_stiffness")

    def to_json(self):
        return {
            "bars": [[int(i), int(j), float(L)] for (i, j), L in zip(self.bars, self.bar_length)],
            "bar_stiffness": self.bar_stiffness.tolist(),
        }

    @classmethod
    def from_json(cls, d, nodes):
        a = json_rows(d, "bars", "[i, j, L0]")
        if a is None:
            return None
        kb = d.get("bar_stiffness")
        return cls(
            len(nodes),
            bars=a[:, :2],
            bar_length=a[:, 2],
            bar_stiffness=np.nan if kb is None else kb,
        )

    def pack(self):
        c = np.ascontiguousarray
        return {
            "bi": c(self.bars[:, 0]),
            "bj": c(self.bars[:, 1]),
            "L0": self.bar_length,
            "kb": self.bar_stiffness.copy(),
            "tb": np.zeros(len(self)),
        }

    @classmethod
    def snippets(cls, features):
        return Snippets(
            imports=[
                "from weingarten.elements.bars import bar_forces, bar_stiffness, bar_max_force, bar_update, bar_error"
            ],
            forces=["    bar_forces(x, bi, bj, L0, kb, tb, f)"],
            stiffness=["    bar_stiffness(x, bi, bj, L0, kb, tb, kd)"],
            maxforce=["    mf = max(mf, bar_max_force(x, bi, bj, L0, kb, tb))"],
            outer=[
                "            if bar_error(x, bi, bj, L0) > tol_len:",
                "                ok = False",
                "                bar_update(x, bi, bj, L0, kb, tb)",
            ],
        )

    def _geometry(self, X):
        d = X[self.bars[:, 1]] - X[self.bars[:, 0]]
        L = np.linalg.norm(d, axis=1)
        return d, L

    def constraint_values(self, X):
        return self._geometry(X)[1] - self.bar_length

    def constraint_gradient(self, X):
        d, L = self._geometry(X)
        e = d / L[:, None]
        k = len(self)
        rows = np.repeat(np.arange(k), 6)
        cols = np.concatenate(
            [3 * self.bars[:, [0]] + np.arange(3), 3 * self.bars[:, [1]] + np.arange(3)], 1
        ).ravel()
        vals = np.concatenate([-e, e], 1).ravel()
        return sps.csr_matrix((vals, (rows, cols)), shape=(k, 3 * self.n_nodes))

    def constraint_hessian(self, X, mu):
        # sum mu_b d2 L_b: blocks (I - e e^T)/L, i.e. the axial stiffness of a member of tension -mu, negated
        return -axial_jacobian(self.n_nodes, self.bars[:, 0], self.bars[:, 1], X, mu, 0.0)

    DERIVATIVES = {"bar_length": "m"}

    def constraint_derivative(self, X, name):
        """d c / d L0 = -I (the equations c = L - L0)."""
        if name != "bar_length":
            return super().force_derivative(X, name)
        return -sps.identity(len(self), format="csr")

    def force_derivative(self, X, name):
        if name != "bar_length":
            return super().force_derivative(X, name)
        return sps.csr_matrix((3 * self.n_nodes, len(self)))  # a bar's force is its multiplier's

    def constraint_scale(self, X):
        return self.bar_length

    def constraint_error(self, X):
        return float((np.abs(self._geometry(X)[1] - self.bar_length) / self.bar_length).max())

    def monitor_error(self, x, packed):
        return float(bar_error(x, packed["bi"], packed["bj"], packed["L0"]))

    def multiplier_fields(self, X, mu):
        return {"bar_forces": -np.asarray(mu, float), "bar_lengths": self._geometry(X)[1]}

    def max_force_ref(self, X):
        return 0.0

    def multiplier_max_force(self, X, mu):
        return float(np.abs(mu).max()) if len(mu) else 0.0

    def diagnose(self, X, X_start, packed):
        L = self._geometry(X)[1]
        err = np.abs(L - self.bar_length) / self.bar_length
        e = int(np.argmax(err))
        if err[e] > 1e-6:
            return (
                f"bar {e} (nodes {self.bars[e].tolist()}) is {L[e]:.6g} m long for L0 = {self.bar_length[e]:.6g} m "
                f"with tension {packed['tb'][e]:.4g} N"
            )
        return None

    def result_fields(self, X, packed):
        if packed is None:
            return {}
        L = self._geometry(X)[1]
        return {"bar_forces": packed["tb"] + packed["kb"] * (L - self.bar_length), "bar_lengths": L}
