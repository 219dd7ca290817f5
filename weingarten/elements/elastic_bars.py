"""Elastic bars: rest length L0 (m) and axial stiffness EA (N), tension t = EA (L - L0)/L0 (N), positive in
tension, negative in compression.  The element a user needs to analyse a form-found structure under other
loads: the form-finding elements (zero-length springs, films) give the shape, elastic bars of the real
members' EA and the form-found lengths then carry the new load.

Stiffness of one bar (its Hessian block): k = (EA/L0) e e^T + (t/L)(I - e e^T) with e the unit vector along
it; its spectral norm is at most EA/L0 + |t|/L, the per-node bound of the driver's masses.
"""

from __future__ import annotations

import numpy as np

from weingarten._numba import jit
from weingarten.elements._common import add_axial
from weingarten.elements.base import (
    ForceGroup,
    Snippets,
    axial_jacobian,
    element_columns,
    first_bad,
    json_rows,
)
from weingarten.elements.springs import check_pairs


@jit
def _geom(x, i3, j3):
    dx, dy, dz = x[j3] - x[i3], x[j3 + 1] - x[i3 + 1], x[j3 + 2] - x[i3 + 2]
    return dx, dy, dz, np.sqrt(dx * dx + dy * dy + dz * dz)


@jit
def elastic_bar_forces(x, ei, ej, L0, EA, f):
    """Tension EA (L - L0)/L0 along each bar: t (x_j - x_i)/L on node i, the opposite on j."""
    for e in range(ei.shape[0]):
        i3, j3 = 3 * ei[e], 3 * ej[e]
        dx, dy, dz, L = _geom(x, i3, j3)
        add_axial(f, i3, j3, EA[e] * (L - L0[e]) / (L0[e] * L), dx, dy, dz)


@jit
def elastic_bar_stiffness(x, ei, ej, L0, EA, kd):
    """Per-node bound EA/L0 + |t|/L of each bar's stiffness (the spectral norm of its Hessian block)."""
    for e in range(ei.shape[0]):
        L = _geom(x, 3 * ei[e], 3 * ej[e])[3]
        kk = EA[e] / L0[e] + abs(EA[e] * (L - L0[e]) / L0[e]) / L
        kd[ei[e]] += kk
        kd[ej[e]] += kk


@jit
def elastic_bar_max_force(x, ei, ej, L0, EA):
    out = 0.0
    for e in range(ei.shape[0]):
        L = _geom(x, 3 * ei[e], 3 * ej[e])[3]
        v = abs(EA[e] * (L - L0[e]) / L0[e])
        if v > out:
            out = v
    return out


def elastic_bar_forces_ref(X, bars, L0, EA):
    """numpy reference: (n, 3) forces of bars of tension EA (L - L0)/L0."""
    X = np.asarray(X, float)
    d = X[bars[:, 1]] - X[bars[:, 0]]
    L = np.linalg.norm(d, axis=1)
    t = np.asarray(EA) * (L - np.asarray(L0)) / np.asarray(L0)
    g = (t / L)[:, None] * d
    f = np.zeros_like(X)
    np.add.at(f, bars[:, 0], g)
    np.add.at(f, bars[:, 1], -g)
    return f


class ElasticBars(ForceGroup):
    NAME = "elastic_bars"
    LABEL = "elastic bar"
    INDEX = ("elastic_bars", 2)
    VALUES = {
        "elastic_length": (0.0, 0, np.float64, "rest length L0 (m), > 0"),
        "elastic_EA": (0.0, 0, np.float64, "axial stiffness EA (N), > 0"),
    }
    FEATURES = ("elastic-bars",)
    ARGS = ("ei", "ej", "eL0", "eEA")
    RESULT = {"elastic_bar_forces": np.zeros(0), "elastic_bar_lengths": np.zeros(0)}

    def _lengths(self, X):
        return np.linalg.norm(X[self.elastic_bars[:, 1]] - X[self.elastic_bars[:, 0]], axis=1)

    def tension(self, X):
        """t = EA (L - L0)/L0 (N) at positions X (n, 3)."""
        return self.elastic_EA * (self._lengths(X) - self.elastic_length) / self.elastic_length

    def validate(self, net):
        b = self.elastic_bars
        check_pairs("elastic bar", b, self.n_nodes)
        for name, what in (
            ("elastic_length", "rest length L0"),
            ("elastic_EA", "axial stiffness EA"),
        ):
            v = getattr(self, name)
            bad = ~(np.isfinite(v) & (v > 0))
            if bad.any():
                e = first_bad(bad)
                unit = "m" if name == "elastic_length" else "N"
                raise ValueError(
                    f"elastic bar {e} has {what} = {v[e]} (needs a finite value > 0 {unit})"
                )
        L = self._lengths(net.nodes)
        if np.any(L == 0):
            e = int(np.argmax(L == 0))
            raise ValueError(
                f"elastic bar {e} has zero length: nodes {int(b[e, 0])} and {int(b[e, 1])} coincide"
            )

    JSON_KEYS = ("elastic_bars",)

    def to_json(self):
        return {
            "elastic_bars": [
                [int(i), int(j), float(L), float(k)]
                for (i, j), L, k in zip(self.elastic_bars, self.elastic_length, self.elastic_EA)
            ]
        }

    @classmethod
    def from_json(cls, d, nodes):
        a = json_rows(d, "elastic_bars", "[i, j, L0, EA]")
        if a is None:
            return None
        return cls(len(nodes), elastic_bars=a[:, :2], elastic_length=a[:, 2], elastic_EA=a[:, 3])

    def pack(self):
        c = np.ascontiguousarray
        return {
            "ei": c(self.elastic_bars[:, 0]),
            "ej": c(self.elastic_bars[:, 1]),
            "eL0": self.elastic_length,
            "eEA": self.elastic_EA,
        }

    @classmethod
    def snippets(cls, features):
        return Snippets(
            imports=[
                "from weingarten.elements.elastic_bars import elastic_bar_forces, "
                "elastic_bar_stiffness, elastic_bar_max_force"
            ],
            forces=["    elastic_bar_forces(x, ei, ej, eL0, eEA, f)"],
            stiffness=["    elastic_bar_stiffness(x, ei, ej, eL0, eEA, kd)"],
            maxforce=["    mf = max(mf, elastic_bar_max_force(x, ei, ej, eL0, eEA))"],
        )

    def forces_ref(self, X):
        return elastic_bar_forces_ref(X, self.elastic_bars, self.elastic_length, self.elastic_EA)

    def jacobian(self, X):
        b = self.elastic_bars
        return axial_jacobian(
            self.n_nodes,
            b[:, 0],
            b[:, 1],
            np.asarray(X, float),
            self.tension(X),
            self.elastic_EA / self.elastic_length,
        )

    DERIVATIVES = {"elastic_length": "m", "elastic_EA": "N"}

    def force_derivative(self, X, name):
        """d f / d L0 = -EA L/L0^2 e and d f / d EA = (L - L0)/L0 e on node i (e the unit vector to j), the
        opposite on j (t = EA (L - L0)/L0)."""
        if name not in self.DERIVATIVES:
            return super().force_derivative(X, name)
        b = self.elastic_bars
        d = X[b[:, 1]] - X[b[:, 0]]
        L = np.linalg.norm(d, axis=1)
        L0, EA = self.elastic_length, self.elastic_EA
        dt = -EA * L / L0**2 if name == "elastic_length" else (L - L0) / L0
        v = (dt / L)[:, None] * d
        return element_columns(self.n_nodes, b, np.stack([v, -v], axis=1))

    def max_force_ref(self, X):
        return float(np.abs(self.tension(X)).max())

    def result_fields(self, X, packed):
        return {"elastic_bar_forces": self.tension(X), "elastic_bar_lengths": self._lengths(X)}

    def diagnose(self, X, X_start, packed):
        L = self._lengths(X)
        short = L < 1e-6 * self.elastic_length
        if short.any():
            e = first_bad(short)
            return (
                f"elastic bar {e} (nodes {self.elastic_bars[e].tolist()}) collapsed to {L[e]:.3g} m"
            )
        return None

    def compression_note(self):
        return "elastic bars past their buckling (snap-through) load"
