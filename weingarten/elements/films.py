"""Soap-film triangles ("Numerical strategy"): constant-strain triangles with an isotropic stress T (N/m,
tension +), constant or following the own-weight law T(z); own weight w and pressure p (N/m^2), constant or
following the hydrostatic law p(z) (:mod:`weingarten.elements.laws`).

The force on node i from the isotropic stress is -T grad_i(area) = -T c x (x_k - x_j)/(2|c|), the generated
closed form ``triangle_area_gradient`` (claim discrete-triangle-force): T times half the opposite side,
perpendicular to it in the triangle's plane.  Weight w A/3 acts on each node in -z; a pressure p along
c = (x_j - x_i) x (x_k - x_i) gives p c/6 per node, the exact gradient of p times the enclosed volume on a
closed surface (claim discrete-pressure-lumping).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sps

from weingarten._generated.closed_forms import soap_T, triangle_area_gradient
from weingarten._numba import jit
from weingarten.elements._common import edge_lengths
from weingarten.elements.base import (
    ForceGroup,
    Snippets,
    degenerate_triangles,
    element_columns,
    fd_jacobian,
    first_bad,
)
from weingarten.elements.laws import PressureLaw, StressLaw, hydrostatic_p
from weingarten.topology import inconsistent_pair, unique_edges


@jit
def _tri(x, ti, tj, tk, e):
    i3, j3, k3 = 3 * ti[e], 3 * tj[e], 3 * tk[e]
    return (x[i3], x[i3 + 1], x[i3 + 2], x[j3], x[j3 + 1], x[j3 + 2], x[k3], x[k3 + 1], x[k3 + 2])


@jit
def _centroid_z(x, ti, tj, tk, e):
    return (x[3 * ti[e] + 2] + x[3 * tj[e] + 2] + x[3 * tk[e] + 2]) / 3.0


@jit
def own_weight_stress(x, ti, tj, tk, T0, w, z0, T):
    """T(z) = T0 + w (z - z0) at each triangle's centroid (soap film under own weight; closed form soap_T)."""
    for e in range(ti.shape[0]):
        T[e] = soap_T(_centroid_z(x, ti, tj, tk, e), T0, w, z0)


@jit
def hydrostatic_pressure(x, ti, tj, tk, p0, gamma, z0, p):
    """p(z) = p0 + gamma (z - z0) at each triangle's centroid (a fill of unit weight gamma, N/m^3)."""
    for e in range(ti.shape[0]):
        p[e] = hydrostatic_p(_centroid_z(x, ti, tj, tk, e), p0, gamma, z0)


@jit
def _cross_area(x, ti, tj, tk, e):
    i3, j3, k3 = 3 * ti[e], 3 * tj[e], 3 * tk[e]
    ux, uy, uz = x[j3] - x[i3], x[j3 + 1] - x[i3 + 1], x[j3 + 2] - x[i3 + 2]
    vx, vy, vz = x[k3] - x[i3], x[k3 + 1] - x[i3 + 1], x[k3 + 2] - x[i3 + 2]
    cx, cy, cz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
    return cx, cy, cz, 0.5 * np.sqrt(cx * cx + cy * cy + cz * cz)


@jit
def hydrostatic_stiffness(x, ti, tj, tk, gamma, kd):
    """Stiffness of the law's dependence on height: d(p c/6)/dz_j = gamma c/18 for the three nodes j,
    a row sum |gamma| A/3 at each node."""
    for e in range(ti.shape[0]):
        A = _cross_area(x, ti, tj, tk, e)[3]
        kk = abs(gamma) * A / 3.0
        kd[ti[e]] += kk
        kd[tj[e]] += kk
        kd[tk[e]] += kk


@jit
def triangle_stress_forces(x, ti, tj, tk, T, f):
    """Accumulate -T grad(area) on the three nodes of every triangle."""
    for e in range(ti.shape[0]):
        xi, yi, zi, xj, yj, zj, xk, yk, zk = _tri(x, ti, tj, tk, e)
        Te = T[e]
        gi = triangle_area_gradient(xi, yi, zi, xj, yj, zj, xk, yk, zk)
        gj = triangle_area_gradient(xj, yj, zj, xk, yk, zk, xi, yi, zi)
        gk = triangle_area_gradient(xk, yk, zk, xi, yi, zi, xj, yj, zj)
        i3, j3, k3 = 3 * ti[e], 3 * tj[e], 3 * tk[e]
        for c in range(3):
            f[i3 + c] -= Te * gi[c]
            f[j3 + c] -= Te * gj[c]
            f[k3 + c] -= Te * gk[c]


@jit
def weight_forces(x, ti, tj, tk, w, f):
    """Own weight w (N/m^2) lumped as w A/3 downwards (-z) on each node."""
    for e in range(ti.shape[0]):
        cx, cy, cz, A = _cross_area(x, ti, tj, tk, e)
        fz = w[e] * A / 3.0
        f[3 * ti[e] + 2] -= fz
        f[3 * tj[e] + 2] -= fz
        f[3 * tk[e] + 2] -= fz


@jit
def pressure_forces(x, ti, tj, tk, p, f):
    """Pressure p (N/m^2) along c = (x_j - x_i) x (x_k - x_i): p c/6 = p A n/3 on each node."""
    for e in range(ti.shape[0]):
        cx, cy, cz, A = _cross_area(x, ti, tj, tk, e)
        s = p[e] / 6.0
        for n3 in (3 * ti[e], 3 * tj[e], 3 * tk[e]):
            f[n3] += s * cx
            f[n3 + 1] += s * cy
            f[n3 + 2] += s * cz


@jit
def triangle_stiffness(x, ti, tj, tk, T, w, p, kd):
    """Per-node stiffness bound: |T| (l0^2 + l1^2 + l2^2)/(4A) + |p| (l0 + l1 + l2)/3 + |w| lmax/2.

    The first term is the geometric stiffness of the isotropic stress (sqrt(3)|T| on an equilateral
    triangle, growing as the triangle flattens), the second that of a follower pressure, the third that
    of the own-weight stress law dT/dz = w.  It bounds the largest eigenvalue of the triangle's exact Jacobian
    (measured sup 1.001 of it, on needles: tests/test_elements.py), half the leapfrog limit of 2; it is not a
    Gershgorin row sum, which it exceeds 1.5 times on an equilateral triangle."""
    for e in range(ti.shape[0]):
        cx, cy, cz, A = _cross_area(x, ti, tj, tk, e)
        l2, ls, lmax = edge_lengths(x, 3 * ti[e], 3 * tj[e], 3 * tk[e])
        kk = abs(T[e]) * l2 / (4.0 * A) + abs(p[e]) * ls / 3.0 + abs(w[e]) * lmax / 2.0
        kd[ti[e]] += kk
        kd[tj[e]] += kk
        kd[tk[e]] += kk


@jit
def triangle_max_force(x, ti, tj, tk, T, w, p):
    """Largest nodal force of any triangle: |T| lmax/2, w A/3 or |p| A/3 (N)."""
    out = 0.0
    for e in range(ti.shape[0]):
        cx, cy, cz, A = _cross_area(x, ti, tj, tk, e)
        lmax = edge_lengths(x, 3 * ti[e], 3 * tj[e], 3 * tk[e])[2]
        v = max(abs(T[e]) * lmax / 2.0, abs(w[e]) * A / 3.0, abs(p[e]) * A / 3.0)
        if v > out:
            out = v
    return out


# ---------------------------------------------------------------------- numpy references
def triangle_forces_ref(x, tri, T=0.0, w=0.0, p=0.0):
    """numpy reference of stress, weight and pressure forces: (n, 3) for x of shape (n, 3)."""
    x = np.asarray(x, float).reshape(-1, 3)
    t = len(tri)
    T, w, p = (np.broadcast_to(np.asarray(v, float), (t,)) for v in (T, w, p))
    f = np.zeros_like(x)
    xi, xj, xk = x[tri[:, 0]], x[tri[:, 1]], x[tri[:, 2]]
    c = np.cross(xj - xi, xk - xi)
    cn = np.linalg.norm(c, axis=1)
    for node, (a, b) in zip(range(3), ((xj, xk), (xk, xi), (xi, xj))):
        grad = np.cross(c, b - a) / (2 * cn[:, None])  # grad of area wrt this vertex
        np.add.at(f, tri[:, node], -T[:, None] * grad)
        np.add.at(f, tri[:, node], np.stack([0 * w, 0 * w, -w * cn / 6], axis=1))
        np.add.at(f, tri[:, node], p[:, None] * c / 6)
    return f


def _skew(v):
    """[v]x (k, 3, 3): [v]x u = v x u."""
    z = np.zeros(len(v))
    return np.stack(
        [
            np.stack([z, -v[:, 2], v[:, 1]], 1),
            np.stack([v[:, 2], z, -v[:, 0]], 1),
            np.stack([-v[:, 1], v[:, 0], z], 1),
        ],
        1,
    )


def triangle_jacobian(X, tri, T, w, p, law_w=0.0, law_gamma=0.0):
    """d f / d x (3n x 3n, sparse) of film triangles, exact (claim discrete-triangle-stiffness).

    With c = (x_j - x_i) x (x_k - x_i), e_a the side opposite vertex a in cyclic order (e_i = x_k - x_j) and
    g_a = c x e_a / (2|c|) = grad_a(area):  d c/d x_b = [e_b]x, d e_a/d x_b = +I (b after a's successor), -I (b a's
    successor), and

      stress    -T d g_a/d x_b = -T ( -[e_a]x [e_b]x + [c]x d e_a/d x_b - 2 g_a (c^T [e_b]x)/|c| ) / (2|c|)
      weight    -(w/3) e_z g_b^T
      pressure  (p/6) [e_b]x
      laws      -g_a (law_w/3) e_z^T (T = T0 + w (z_c - z0)) and (c/6)(gamma/3) e_z^T (p = p0 + gamma (z_c - z0)),

    each a 3 x 3 block from vertex b to vertex a.  T, w, p: per triangle (N/m, N/m^2); law_w (N/m^2) and
    law_gamma (N/m^3) the laws' slopes (0: constant)."""
    X = np.asarray(X, float)
    tri = np.asarray(tri, np.int64)
    t = len(tri)
    T, w, p = (np.broadcast_to(np.asarray(v, float), (t,)) for v in (T, w, p))
    x = [X[tri[:, a]] for a in range(3)]
    c = np.cross(x[1] - x[0], x[2] - x[0])
    cn = np.linalg.norm(c, axis=1)
    e = [x[(a + 2) % 3] - x[(a + 1) % 3] for a in range(3)]
    g = [np.cross(c, e[a]) / (2 * cn[:, None]) for a in range(3)]
    Se = [_skew(v) for v in e]
    Sc = _skew(c)
    ez = np.array([0.0, 0.0, 1.0])
    rows, cols, vals = [], [], []
    for a in range(3):
        for b in range(3):
            de = 1.0 if b == (a + 2) % 3 else (-1.0 if b == (a + 1) % 3 else 0.0)
            cb = np.einsum("ti,tij->tj", c, Se[b])  # c^T [e_b]x
            dg = (
                -Se[a] @ Se[b] + de * Sc - 2 * g[a][:, :, None] * cb[:, None, :] / cn[:, None, None]
            ) / (2 * cn[:, None, None])
            blk = -T[:, None, None] * dg
            blk = blk - (w / 3)[:, None, None] * ez[None, :, None] * g[b][:, None, :]
            blk = blk + (p / 6)[:, None, None] * Se[b]
            if law_w:
                blk = blk - (law_w / 3) * g[a][:, :, None] * ez[None, None, :]
            if law_gamma:
                blk = blk + (law_gamma / 18) * c[:, :, None] * ez[None, None, :]
            r = 3 * tri[:, a][:, None, None] + np.arange(3)[None, :, None]
            cc = 3 * tri[:, b][:, None, None] + np.arange(3)[None, None, :]
            rows.append(np.broadcast_to(r, blk.shape).ravel())
            cols.append(np.broadcast_to(cc, blk.shape).ravel())
            vals.append(blk.ravel())
    n3 = 3 * len(X)
    return sps.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n3, n3)
    )


class Films(ForceGroup):
    NAME = "films"
    LABEL = "triangle"
    INDEX = ("triangles", 3)
    VALUES = {
        "triangle_stress": (0.0, 0, np.float64, "isotropic stress T (N/m), tension +"),
        "triangle_weight": (0.0, 0, np.float64, "own weight w per unit area (N/m^2), downwards"),
        "triangle_pressure": (
            0.0,
            0,
            np.float64,
            "pressure p (N/m^2) along (x_j - x_i) x (x_k - x_i)",
        ),
    }
    PARAMS = {"stress_law": StressLaw(), "pressure_law": PressureLaw()}
    FEATURES = (
        "triangle-stress",
        "own-weight-stress",
        "weight",
        "pressure",
        "hydrostatic-pressure",
    )
    ARGS = ("ti", "tj", "tk", "T", "w", "p", "law", "plaw")
    #: a film's area Hessian is T times a surface Laplacian to leading order
    LAPLACIAN = True
    RESULT = {"triangle_stress": np.zeros(0)}

    def _params(self, params):
        if "stress_law" in params:
            self.stress_law = StressLaw.of(params["stress_law"])
        if "pressure_law" in params:
            self.pressure_law = PressureLaw.of(params["pressure_law"])

    def features(self):
        if not len(self):
            return ()
        f = set()
        if self.stress_law.kind == "own-weight":
            f.add("own-weight-stress")
        elif np.any(self.triangle_stress != 0):
            f.add("triangle-stress")
        if np.any(self.triangle_weight != 0):
            f.add("weight")
        if self.pressure_law.kind == "hydrostatic":
            f.add("hydrostatic-pressure")
        elif np.any(self.triangle_pressure != 0):
            f.add("pressure")
        return tuple(x for x in self.FEATURES if x in f)

    # -------------------------------------------------------------- laws, once
    def stress(self, X):
        """T (N/m) per triangle at positions X (n, 3): the stress law or the constant values."""
        return self.stress_law.at(X[self.triangles, 2].mean(axis=1), self.triangle_stress)

    def pressure(self, X):
        """p (N/m^2) per triangle at positions X (n, 3): the pressure law or the constant values."""
        return self.pressure_law.at(X[self.triangles, 2].mean(axis=1), self.triangle_pressure)

    # -------------------------------------------------------------- validation
    def validate(self, net):
        tr = self.triangles
        rep = (tr[:, 0] == tr[:, 1]) | (tr[:, 1] == tr[:, 2]) | (tr[:, 0] == tr[:, 2])
        if rep.any():
            e = int(np.argmax(rep))
            raise ValueError(f"triangle {e} repeats a node {tr[e].tolist()}")
        for name in self.VALUES:
            v = getattr(self, name)
            if not np.all(np.isfinite(v)):
                e = int(np.argmax(~np.isfinite(v)))
                raise ValueError(f"triangle {e} has a non-finite {name.split('_')[1]} ({v[e]})")
        if "pressure" in self.features() or "hydrostatic-pressure" in self.features():
            pair = inconsistent_pair(tr, self.pressure(net.nodes))
            if pair is not None:
                a, b = pair
                raise ValueError(
                    f"triangles {a} (nodes {tr[a].tolist()}) and {b} (nodes {tr[b].tolist()}) are oriented "
                    f"inconsistently: a pressure pushes along (x_j - x_i) x (x_k - x_i), so they push to "
                    f"opposite sides (for pressures of the same sign); reorder them (weingarten.io.meshes.orient, or "
                    f"Net.from_mesh(orient=True)), or give the one a pressure of the other sign"
                )
        x = net.nodes
        bad, area, lmax = degenerate_triangles(x[tr[:, 0]], x[tr[:, 1]], x[tr[:, 2]])
        if bad.any():
            e = int(np.argmax(bad))
            raise ValueError(
                f"triangle {e} (nodes {tr[e].tolist()}) is degenerate: area {area[e]:.3g} m^2 for a "
                f"longest side of {lmax[e]:.3g} m"
            )

    def edges(self):
        t = self.triangles
        return np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])

    # -------------------------------------------------------------- JSON
    JSON_KEYS = (
        "triangles",
        "triangle_stress",
        "triangle_weight",
        "triangle_pressure",
        "stress_law",
        "pressure_law",
    )

    def to_json(self):
        d = {"triangles": self.triangles.tolist()}
        for name in self.VALUES:
            v = getattr(self, name)
            d[name] = float(v[0]) if len(v) and np.all(v == v[0]) else v.tolist()
        for law in ("stress_law", "pressure_law"):
            if getattr(self, law).varies:
                d[law] = getattr(self, law).as_dict()
        return d

    @classmethod
    def from_json(cls, d, nodes):
        if not len(d.get("triangles", [])):
            return None
        kw = {
            k: d[k]
            for k in (
                "triangle_stress",
                "triangle_weight",
                "triangle_pressure",
                "stress_law",
                "pressure_law",
            )
            if k in d
        }
        return cls(len(nodes), triangles=d["triangles"], **kw)

    # -------------------------------------------------------------- the driver
    def pack(self):
        t = self.triangles
        c = np.ascontiguousarray
        sl, pl = self.stress_law, self.pressure_law
        return {
            "ti": c(t[:, 0]),
            "tj": c(t[:, 1]),
            "tk": c(t[:, 2]),
            "T": self.triangle_stress.copy(),
            "w": self.triangle_weight,
            "p": self.triangle_pressure.copy(),
            "law": np.array([sl.T0, sl.w, sl.z0]),
            "plaw": np.array([pl.p0, pl.gamma, pl.z0]),
        }

    @classmethod
    def snippets(cls, features):
        names = ["triangle_stiffness", "triangle_max_force"]
        forces, stiff, laws = [], [], []
        if "triangle-stress" in features:
            names.append("triangle_stress_forces")
            forces.append("    triangle_stress_forces(x, ti, tj, tk, T, f)")
        if "own-weight-stress" in features:  # the masses need the stress of the current positions
            names += ["triangle_stress_forces", "own_weight_stress"]
            law = "    own_weight_stress(x, ti, tj, tk, law[0], law[1], law[2], T)"
            forces += [law, "    triangle_stress_forces(x, ti, tj, tk, T, f)"]
            stiff.append(law)
            laws.append(law)
        if "weight" in features:
            names.append("weight_forces")
            forces.append("    weight_forces(x, ti, tj, tk, w, f)")
        if "pressure" in features:
            names.append("pressure_forces")
            forces.append("    pressure_forces(x, ti, tj, tk, p, f)")
        if "hydrostatic-pressure" in features:  # ... and the pressure
            names += ["pressure_forces", "hydrostatic_pressure", "hydrostatic_stiffness"]
            law = "    hydrostatic_pressure(x, ti, tj, tk, plaw[0], plaw[1], plaw[2], p)"
            forces += [law, "    pressure_forces(x, ti, tj, tk, p, f)"]
            stiff += [law, "    hydrostatic_stiffness(x, ti, tj, tk, plaw[1], kd)"]
            laws.append(law)
        stiff.append("    triangle_stiffness(x, ti, tj, tk, T, w, p, kd)")
        return Snippets(
            imports=[f"from weingarten.elements.films import {', '.join(sorted(set(names)))}"],
            forces=forces,
            stiffness=stiff,
            # the laws at the current positions first: the largest force is that of the stress and
            # pressure there, whatever the last force evaluation left in T and p
            maxforce=laws + ["    mf = max(mf, triangle_max_force(x, ti, tj, tk, T, w, p))"],
        )

    # -------------------------------------------------------------- references, Newton
    def forces_ref(self, X):
        return triangle_forces_ref(
            X, self.triangles, self.stress(X), self.triangle_weight, self.pressure(X)
        )

    def jacobian(self, X):
        """d f / d x (3n x 3n), exact: :func:`triangle_jacobian` (claim discrete-triangle-stiffness)."""
        X = np.asarray(X, float)
        return triangle_jacobian(
            X,
            self.triangles,
            self.stress(X),
            self.triangle_weight,
            self.pressure(X),
            self.stress_law.w if self.stress_law.varies else 0.0,
            self.pressure_law.gamma if self.pressure_law.varies else 0.0,
        )

    def jacobian_fd(self, X):
        """The same by central differences (the reference the tests hold triangle_jacobian to)."""
        return fd_jacobian(self.forces_ref, np.asarray(X, float), self.triangles)

    DERIVATIVES = {
        "triangle_stress": "N/m",
        "triangle_weight": "N/m^2",
        "triangle_pressure": "N/m^2",
        "stress_law.T0": "N/m",
        "stress_law.w": "N/m^2",
        "pressure_law.p0": "N/m^2",
        "pressure_law.gamma": "N/m^3",
    }

    def _unit_forces(self, X):
        """Per triangle and vertex (t, 3, 3): the force of a unit T (-grad A), of a unit w (-A/3 e_z) and of a
        unit p (c/6); and the centroid heights (t,)."""
        X = np.asarray(X, float)
        t = self.triangles
        xi, xj, xk = X[t[:, 0]], X[t[:, 1]], X[t[:, 2]]
        c = np.cross(xj - xi, xk - xi)
        cn = np.linalg.norm(c, axis=1)
        gT = np.stack(
            [-np.cross(c, b - a) / (2 * cn[:, None]) for a, b in ((xj, xk), (xk, xi), (xi, xj))],
            axis=1,
        )
        gw = np.zeros_like(gT)
        gw[:, :, 2] = -(cn / 6)[:, None]
        gp = np.repeat((c / 6)[:, None, :], 3, axis=1)
        return gT, gw, gp, X[t, 2].mean(axis=1)

    def force_derivative(self, X, name):
        """d f / d (T, w or p of each triangle), or of a law's parameter (one column): the film's forces are
        linear in each (-T grad A, -w A/3 e_z, p c/6 per vertex; T = T0 + w (z_c - z0), p = p0 + gamma (z_c - z0))."""
        if name not in self.DERIVATIVES:
            return super().force_derivative(X, name)
        sl, pl = self.stress_law, self.pressure_law
        if (name == "triangle_stress" and sl.varies) or (name == "triangle_pressure" and pl.varies):
            law = "stress_law" if name == "triangle_stress" else "pressure_law"
            raise ValueError(
                f"films: {name} is not used under the {getattr(self, law).kind} {law} (vary the "
                f"law's parameters instead)"
            )
        if (
            name.startswith("stress_law")
            and not sl.varies
            or name.startswith("pressure_law")
            and not pl.varies
        ):
            raise ValueError(
                f"films: {name} is a parameter of a law the films do not follow (kind constant)"
            )
        gT, gw, gp, zc = self._unit_forces(X)
        g = {"triangle_stress": gT, "triangle_weight": gw, "triangle_pressure": gp}.get(name)
        if g is not None:
            return element_columns(self.n_nodes, self.triangles, g)
        g, z0 = (gT, sl.z0) if name.startswith("stress_law") else (gp, pl.z0)
        scale = np.ones(len(self)) if name.endswith((".T0", ".p0")) else zc - z0
        col = element_columns(self.n_nodes, self.triangles, g * scale[:, None, None])
        return sps.csr_matrix(col.sum(axis=1))

    def laplacian_weights(self, X):
        """The triangles' edges, each once, weighted by the films' mean |T| (N/m; 1 N/m where there is none)."""
        e = unique_edges(self.triangles)
        T = np.abs(self.triangle_stress)
        t = float(T.mean()) if len(T) and T.mean() > 0 else 1.0
        return e, np.full(len(e), t)

    def max_force_ref(self, X):
        t = self.triangles
        L = np.stack(
            [np.linalg.norm(X[t[:, (m + 1) % 3]] - X[t[:, m]], axis=1) for m in range(3)], 1
        ).max(1)
        A = 0.5 * np.linalg.norm(np.cross(X[t[:, 1]] - X[t[:, 0]], X[t[:, 2]] - X[t[:, 0]]), axis=1)
        return float(
            max(
                (np.abs(self.stress(X)) * L / 2).max(),
                (np.abs(self.triangle_weight) * A / 3).max(),
                (np.abs(self.pressure(X)) * A / 3).max(),
            )
        )

    def result_fields(self, X, packed):
        return {
            "triangle_stress": np.asarray(self.stress(X), float).copy()
            if packed is None
            else packed["T"].copy()
        }

    # -------------------------------------------------------------- failures
    def diagnose(self, X, X_start, packed):
        t = self.triangles
        c1 = np.cross(X[t[:, 1]] - X[t[:, 0]], X[t[:, 2]] - X[t[:, 0]])
        c0 = np.cross(X_start[t[:, 1]] - X_start[t[:, 0]], X_start[t[:, 2]] - X_start[t[:, 0]])
        a1, a0 = np.linalg.norm(c1, axis=1), np.linalg.norm(c0, axis=1)
        flipped = np.einsum("ij,ij->i", c1, c0) < 0
        collapsed = a1 <= 1e-6 * a0
        if flipped.any():
            e = first_bad(flipped)
            return (
                f"triangle {e} (nodes {t[e].tolist()}) turned inside out ({int(flipped.sum())} triangles "
                f"inverted)"
            )
        if collapsed.any():
            e = first_bad(collapsed)
            return (
                f"triangle {e} (nodes {t[e].tolist()}) collapsed: area {0.5 * a1[e]:.3g} m^2 from "
                f"{0.5 * a0[e]:.3g} m^2 ({int(collapsed.sum())} triangles; a film pinching to a neck)"
            )
        return None

    def compression_note(self):
        if np.any(self.triangle_stress < 0) or (
            self.stress_law.varies and (self.stress_law.T0 < 0 or self.stress_law.w)
        ):
            return "film triangles in compression (T < 0)"
        if np.any(self.triangle_pressure != 0) or self.pressure_law.varies:
            return "a pressure larger than the film can hold"
        return None
