"""Constant-tension cables (the edge cables of Figure 13): each segment i-j carries a tension T_c (N)
whatever its length, so nodes slide freely along the cable: force on i is T_c (x_j - x_i)/L."""

from __future__ import annotations

import numpy as np

from weingarten._numba import jit
from weingarten.elements._common import add_axial
from weingarten.elements.base import (
    ForceGroup,
    Snippets,
    axial_jacobian,
    element_columns,
    json_rows,
)
from weingarten.elements.springs import check_pairs


@jit
def cable_forces(x, ci, cj, Tc, f):
    for e in range(ci.shape[0]):
        i3, j3 = 3 * ci[e], 3 * cj[e]
        dx, dy, dz = x[j3] - x[i3], x[j3 + 1] - x[i3 + 1], x[j3 + 2] - x[i3 + 2]
        add_axial(f, i3, j3, Tc[e] / np.sqrt(dx * dx + dy * dy + dz * dz), dx, dy, dz)


@jit
def cable_stiffness(x, ci, cj, Tc, kd):
    """Geometric stiffness T/L of a constant-tension segment: row sum 2|T|/L at each end."""
    for e in range(ci.shape[0]):
        i3, j3 = 3 * ci[e], 3 * cj[e]
        L = np.sqrt(
            (x[j3] - x[i3]) ** 2 + (x[j3 + 1] - x[i3 + 1]) ** 2 + (x[j3 + 2] - x[i3 + 2]) ** 2
        )
        kk = 2.0 * abs(Tc[e]) / L
        kd[ci[e]] += kk
        kd[cj[e]] += kk


@jit
def cable_max_force(Tc):
    out = 0.0
    for e in range(Tc.shape[0]):
        if abs(Tc[e]) > out:
            out = abs(Tc[e])
    return out


def cable_forces_ref(X, cables, Tc):
    X = np.asarray(X, float)
    d = X[cables[:, 1]] - X[cables[:, 0]]
    t = (np.asarray(Tc, float) / np.linalg.norm(d, axis=1))[:, None] * d
    f = np.zeros_like(X)
    np.add.at(f, cables[:, 0], t)
    np.add.at(f, cables[:, 1], -t)
    return f


class Cables(ForceGroup):
    NAME = "cables"
    LABEL = "cable"
    INDEX = ("cables", 2)
    VALUES = {"cable_tension": (0.0, 0, np.float64, "constant tension T_c (N) of each segment")}
    FEATURES = ("cables",)
    ARGS = ("ci", "cj", "Tc")
    LAPLACIAN = True

    def validate(self, net):
        c = self.cables
        check_pairs("cable", c, self.n_nodes)
        L = np.linalg.norm(net.nodes[c[:, 1]] - net.nodes[c[:, 0]], axis=1)
        if np.any(L == 0):
            e = int(np.argmax(L == 0))
            raise ValueError(
                f"cable {e} has zero length: nodes {int(c[e, 0])} and {int(c[e, 1])} coincide"
            )
        if not np.all(np.isfinite(self.cable_tension)):
            e = int(np.argmax(~np.isfinite(self.cable_tension)))
            raise ValueError(f"cable {e} has a non-finite tension")

    JSON_KEYS = ("cables",)

    def to_json(self):
        return {
            "cables": [
                [int(i), int(j), float(t)] for (i, j), t in zip(self.cables, self.cable_tension)
            ]
        }

    @classmethod
    def from_json(cls, d, nodes):
        a = json_rows(d, "cables", "[i, j, T]")
        if a is None:
            return None
        return cls(len(nodes), cables=a[:, :2], cable_tension=a[:, 2])

    def pack(self):
        c = np.ascontiguousarray
        return {"ci": c(self.cables[:, 0]), "cj": c(self.cables[:, 1]), "Tc": self.cable_tension}

    @classmethod
    def snippets(cls, features):
        return Snippets(
            imports=[
                "from weingarten.elements.cables import cable_forces, cable_stiffness, cable_max_force"
            ],
            forces=["    cable_forces(x, ci, cj, Tc, f)"],
            stiffness=["    cable_stiffness(x, ci, cj, Tc, kd)"],
            maxforce=["    mf = max(mf, cable_max_force(Tc))"],
        )

    def forces_ref(self, X):
        return cable_forces_ref(X, self.cables, self.cable_tension)

    def jacobian(self, X):
        return axial_jacobian(
            self.n_nodes, self.cables[:, 0], self.cables[:, 1], X, self.cable_tension, 0.0
        )

    DERIVATIVES = {"cable_tension": "N"}

    def force_derivative(self, X, name):
        """d f / d T_c: the unit vector (x_j - x_i)/L on node i, its opposite on j."""
        if name != "cable_tension":
            return super().force_derivative(X, name)
        d = X[self.cables[:, 1]] - X[self.cables[:, 0]]
        e = d / np.linalg.norm(d, axis=1)[:, None]
        return element_columns(self.n_nodes, self.cables, np.stack([e, -e], axis=1))

    def max_force_ref(self, X):
        return float(np.abs(self.cable_tension).max())

    def laplacian_weights(self, X):
        """The cables with weights |T| / L (N/m) at X."""
        L = np.linalg.norm(X[self.cables[:, 1]] - X[self.cables[:, 0]], axis=1)
        return self.cables, np.abs(self.cable_tension) / np.maximum(L, 1e-300)
