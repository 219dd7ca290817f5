"""Nodes sliding on surfaces and lines (Figure 16: "if a minimal surface or soap film is bounded by a rigid
surface, it slides sideways so that it is normal to the surfaces").

Each entry holds one node on one surface of a named kind (:data:`KINDS`): a plane n.x = d, a sphere
|x - c| = rho, or a line x = p + s d.  A node may have several entries (e.g. two planes); they are sorted by
node.  Each relaxation step removes from the node's force its components along the (orthonormalised)
normals of its entries -- the reaction -- and after the step re-projects the node onto its surfaces and
removes the normal part of its velocity.  A kind is a code, its parameters (six floats, unused ones 0) and
its geometry, written once below for numba (``_normals``, ``_correct_entry``) and once for numpy
(:class:`Kind`); a new kind (a curve) adds a branch to each.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps

from weingarten._numba import jit
from weingarten.elements._common import line_normals
from weingarten.elements.base import (
    ReactionGroup,
    Snippets,
    as_float_array,
    check_keys,
    first_bad,
    point_rows_gradient,
)

PLANE, SPHERE, LINE = 0, 1, 2
WIDTH = 6  # parameters per entry


@jit
def _normals(x, i3, t, kp, e):
    """(count, n1, n2): the unit normals of entry e at its node (plane, sphere: one; line: two)."""
    b = WIDTH * e
    if t == PLANE:
        return 1, kp[b], kp[b + 1], kp[b + 2], 0.0, 0.0, 0.0
    if t == SPHERE:
        dx, dy, dz = x[i3] - kp[b], x[i3 + 1] - kp[b + 1], x[i3 + 2] - kp[b + 2]
        r = np.sqrt(dx * dx + dy * dy + dz * dz)
        return 1, dx / r, dy / r, dz / r, 0.0, 0.0, 0.0
    n1x, n1y, n1z, n2x, n2y, n2z = line_normals(kp[b + 3], kp[b + 4], kp[b + 5])
    return 2, n1x, n1y, n1z, n2x, n2y, n2z


@jit
def _correct_entry(x, i3, t, kp, e):
    """Move the node onto the surface of entry e (closest point)."""
    b = WIDTH * e
    if t == PLANE:
        d = kp[b] * x[i3] + kp[b + 1] * x[i3 + 1] + kp[b + 2] * x[i3 + 2] - kp[b + 3]
        for c in range(3):
            x[i3 + c] -= d * kp[b + c]
    elif t == SPHERE:
        dx, dy, dz = x[i3] - kp[b], x[i3 + 1] - kp[b + 1], x[i3 + 2] - kp[b + 2]
        s = kp[b + 3] / np.sqrt(dx * dx + dy * dy + dz * dz)
        x[i3] = kp[b] + s * dx
        x[i3 + 1] = kp[b + 1] + s * dy
        x[i3 + 2] = kp[b + 2] + s * dz
    else:
        s = 0.0
        for c in range(3):
            s += (x[i3 + c] - kp[b + c]) * kp[b + 3 + c]
        for c in range(3):
            x[i3 + c] = kp[b + c] + s * kp[b + 3 + c]


@jit
def _project_vec(x, vec, kn, kt, kp, start, stop, kr):
    """Remove from vec[3i:3i+3] its components along the orthonormalised normals of entries start..stop-1 of
    node i; when kr has entries, kr[e] receives the size of vec's component along entry e's first normal
    (its reaction, before anything is removed)."""
    i3 = 3 * kn[start]
    u = np.zeros((3, 3))
    m = 0
    for e in range(start, stop):
        cnt, ax, ay, az, bx, by, bz = _normals(x, i3, kt[e], kp, e)
        if kr.shape[0] > 0:
            kr[e] = abs(vec[i3] * ax + vec[i3 + 1] * ay + vec[i3 + 2] * az)
        for k in range(cnt):
            nx, ny, nz = (ax, ay, az) if k == 0 else (bx, by, bz)
            for a in range(m):  # Gram-Schmidt against the previous normals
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


@jit
def slide_project_forces(x, kn, kt, kp, kr, f):
    """Remove the constraint-normal force components (storing the reactions in kr)."""
    e = 0
    k = kn.shape[0]
    while e < k:
        s = e
        while e < k and kn[e] == kn[s]:
            e += 1
        _project_vec(x, f, kn, kt, kp, s, e, kr)


@jit
def slide_stiffness(kn, kt, kp, kr, kd):
    """Geometric stiffness of a curved constraint: reaction / radius for a sphere (0 for planes and lines)."""
    for e in range(kn.shape[0]):
        if kt[e] == SPHERE:
            kd[kn[e]] += kr[e] / kp[WIDTH * e + 3]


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
        for _sweep in range(
            8 if e - s > 1 else 1
        ):  # alternating projections onto the node's surfaces
            for c in range(s, e):
                _correct_entry(x, i3, kt[c], kp, c)
        _project_vec(x, v, kn, kt, kp, s, e, kr_none)


# ---------------------------------------------------------------------- the kinds, for numpy
@dataclass(frozen=True)
class Kind:
    """One kind of sliding surface: its code in the kernels, the parameters it reads and its geometry."""

    name: str
    code: int
    params: tuple  # names of its parameters, in order (the rest of the 6 are 0)

    def normals(self, xi, prm):
        """(k, 3) unit normals at the point xi."""
        if self.code == PLANE:
            return prm[None, :3]
        if self.code == SPHERE:
            d = xi - prm[:3]
            return (d / np.linalg.norm(d))[None]
        return np.array(line_normals.py_func(*prm[3:6])).reshape(2, 3)

    def gap(self, xi, prm) -> float:
        """Distance (m) of the point xi from the surface."""
        if self.code == PLANE:
            return float(prm[:3] @ xi - prm[3])
        if self.code == SPHERE:
            return float(np.linalg.norm(xi - prm[:3]) - prm[3])
        d = xi - prm[:3]
        return float(np.linalg.norm(d - (d @ prm[3:6]) * prm[3:6]))

    def gaps(self, Xi, P):
        """gap for many points Xi (k, 3) with parameters P (k, 6) at once."""
        if self.code == PLANE:
            return np.einsum("ij,ij->i", P[:, :3], Xi) - P[:, 3]
        if self.code == SPHERE:
            return np.linalg.norm(Xi - P[:, :3], axis=1) - P[:, 3]
        d = Xi - P[:, :3]
        return np.linalg.norm(d - np.einsum("ij,ij->i", d, P[:, 3:6])[:, None] * P[:, 3:6], axis=1)

    def constraints(self, xi, prm):
        """(values (k,), gradients (k, 3), Hessian factor: d2c_k = h_k (I - e e^T) / r or None)."""
        if self.code == PLANE:
            return np.array([prm[:3] @ xi - prm[3]]), prm[None, :3], None
        if self.code == SPHERE:
            d = xi - prm[:3]
            r = np.linalg.norm(d)
            return np.array([r - prm[3]]), (d / r)[None], r
        N = self.normals(xi, prm)
        return N @ (xi - prm[:3]), N, None


KINDS = {
    "plane": Kind("plane", PLANE, ("nx", "ny", "nz", "d")),
    "sphere": Kind("sphere", SPHERE, ("cx", "cy", "cz", "r")),
    "line": Kind("line", LINE, ("px", "py", "pz", "dx", "dy", "dz")),
}
BY_CODE = {k.code: k for k in KINDS.values()}


def slide_project_ref(X, f, nodes, kinds, params):
    """numpy reference: remove from f the components along the orthonormalised constraint normals (per node)."""
    X, f = np.asarray(X, float), np.array(f, float)
    for i in np.unique(nodes):
        rows = np.flatnonzero(nodes == i)
        N = np.concatenate([BY_CODE[int(kinds[r])].normals(X[i], params[r]) for r in rows])
        Q, R = np.linalg.qr(N.T)
        keep = np.abs(np.diag(R)) > 1e-12
        Q = Q[:, keep]
        f[i] -= Q @ (Q.T @ f[i])
    return f


def slide_correct_ref(X, v, nodes, kinds, params):
    """numpy reference of slide_correct for nodes with one entry: each node moved to the closest point of its
    surface (plane x - gap n, sphere c + rho (x - c)/|x - c|, line p + ((x - p).d) d) and the normal part of its
    velocity removed.  (X, v) new arrays (n, 3)."""
    X, v = np.array(X, float), np.array(v, float)
    if len(np.unique(nodes)) != len(nodes):
        raise ValueError(
            "slide_correct_ref takes one entry per node (several are corrected by alternation)"
        )
    for i, t, prm in zip(nodes, kinds, params):
        if t == PLANE:
            X[i] = X[i] - (prm[:3] @ X[i] - prm[3]) * prm[:3]
        elif t == SPHERE:
            d = X[i] - prm[:3]
            X[i] = prm[:3] + prm[3] * d / np.linalg.norm(d)
        else:
            X[i] = prm[:3] + ((X[i] - prm[:3]) @ prm[3:6]) * prm[3:6]
    return X, slide_project_ref(X, v, nodes, kinds, params)


class Slides(ReactionGroup):
    NAME = "slides"
    LABEL = "slide constraint"
    INDEX = ("slide_nodes", 0)
    VALUES = {
        "slide_kind": (0, 0, np.int64, "the kind's code (KINDS)"),
        "slide_params": (0.0, WIDTH, np.float64, "the kind's parameters (m), padded with 0"),
    }
    FEATURES = ("slide",)
    ARGS = ("kn", "kt", "kp", "kr")
    PROJECT_WRITES = ("kr",)

    def linear(self) -> bool:
        """Planes and lines are linear constraints; spheres are not."""
        return not np.any(self.slide_kind == SPHERE)

    def __init__(self, n_nodes, **kw):
        if "slide_params" in kw:  # widen narrower parameter rows (4 columns for planes and spheres)
            prm = np.asarray(kw["slide_params"], float)
            if prm.ndim == 2 and prm.shape[1] < WIDTH:
                kw["slide_params"] = np.pad(prm, ((0, 0), (0, WIDTH - prm.shape[1])))
        super().__init__(n_nodes, **kw)

    def add(self, nodes, kind: str, params):
        """Hold nodes on a surface of the named kind (parameters in the order of KINDS[kind].params)."""
        k = KINDS[kind]
        idx = np.atleast_1d(np.asarray(nodes, dtype=np.int64))
        prm = np.zeros(WIDTH)
        prm[: len(k.params)] = params
        allnodes = np.concatenate([self.slide_nodes, idx])
        order = np.argsort(allnodes, kind="stable")
        self.slide_nodes = allnodes[order]
        self.slide_kind = np.concatenate([self.slide_kind, np.full(len(idx), k.code)])[order]
        self.slide_params = np.concatenate([self.slide_params, np.tile(prm, (len(idx), 1))])[order]
        return self

    def kind_names(self):
        return [BY_CODE[int(c)].name for c in self.slide_kind]

    def canonical(self):
        """Entries sorted by node (the kernels take a node's entries together) and each row normalised (unit
        normals and directions); a ValueError naming the entry whose parameters are not a surface."""
        bad = ~np.isin(self.slide_kind, list(BY_CODE))
        if bad.any():
            e = first_bad(bad)
            raise ValueError(
                f"slide constraint {e} has an unknown kind code {int(self.slide_kind[e])}"
            )
        if np.any(np.diff(self.slide_nodes) < 0):
            order = np.argsort(self.slide_nodes, kind="stable")
            self.slide_nodes, self.slide_kind, self.slide_params = (
                self.slide_nodes[order],
                self.slide_kind[order],
                self.slide_params[order],
            )
        P, kind = self.slide_params, self.slide_kind

        def fail(mask, what):
            e = first_bad(mask)
            k = BY_CODE[int(kind[e])]
            raise ValueError(
                f"slide constraint {e} (node {int(self.slide_nodes[e])}, {k.name}) {what} "
                f"{P[e, : len(k.params)].tolist()}"
            )

        if not np.all(np.isfinite(P)):
            fail(~np.isfinite(P).all(axis=1), "has non-finite parameters")
        plane, line, sphere = kind == PLANE, kind == LINE, kind == SPHERE
        nrm = np.linalg.norm(P[:, :3], axis=1)
        if np.any(plane & (nrm == 0)):
            fail(plane & (nrm == 0), "has a zero normal: the normal must be a non-zero 3-vector:")
        dn = np.linalg.norm(P[:, 3:6], axis=1)
        if np.any(line & (dn == 0)):
            fail(line & (dn == 0), "has a zero direction: need a non-zero direction:")
        if np.any(sphere & ~(P[:, 3] > 0)):
            fail(sphere & ~(P[:, 3] > 0), "needs a radius > 0:")
        P[plane, :4] /= nrm[plane, None]
        P[line, 3:6] /= dn[line, None]

    def validate(self, net):
        self.canonical()
        size = max(np.ptp(net.nodes, axis=0).max(), 1.0)
        both = net.fixed[self.slide_nodes].any(axis=1)
        if both.any():
            e = first_bad(both)
            raise ValueError(
                f"node {int(self.slide_nodes[e])} is both fixed and sliding on a "
                f"{BY_CODE[int(self.slide_kind[e])].name}"
            )
        gap = np.abs(self.gaps(net.nodes))
        off = gap > 1e-9 * size
        if off.any():
            e = first_bad(off)
            kind = BY_CODE[int(self.slide_kind[e])].name
            raise ValueError(
                f"node {int(self.slide_nodes[e])} is {gap[e]:.3g} m off the {kind} it slides on (slide "
                f"constraint {e}); place it on the {kind}"
            )

    def gaps(self, X):
        """Signed distance (m) of each entry's node from its surface (lines: the distance)."""
        out = np.zeros(len(self))
        for code, kind in BY_CODE.items():
            sel = np.flatnonzero(self.slide_kind == code)
            if len(sel):
                out[sel] = kind.gaps(X[self.slide_nodes[sel]], self.slide_params[sel])
        return out

    def held_directions(self, net):
        out = []
        for code, kind in BY_CODE.items():
            sel = np.flatnonzero(self.slide_kind == code)
            if not len(sel):
                continue
            nodes, P = self.slide_nodes[sel], self.slide_params[sel]
            if code == PLANE:
                out += list(zip(nodes.tolist(), P[:, :3]))
            else:
                out += [
                    (int(i), nrm)
                    for i, prm in zip(nodes, P)
                    for nrm in kind.normals(net.nodes[i], prm)
                ]
        return out

    JSON_KEYS = ("slide",)

    def to_json(self):
        out = []
        for i, code, prm in zip(self.slide_nodes, self.slide_kind, self.slide_params):
            k = BY_CODE[int(code)]
            out.append({"node": int(i), k.name: [float(v) for v in prm[: len(k.params)]]})
        return {"slide": out}

    @classmethod
    def from_json(cls, d, nodes):
        items = d.get("slide", [])
        if not len(items):
            return None
        g = cls(len(nodes))
        for k, item in enumerate(items):
            kinds = [name for name in KINDS if isinstance(item, dict) and name in item]
            if not isinstance(item, dict) or "node" not in item or len(kinds) != 1:
                raise ValueError(
                    f"slide {k}: expected {{'node': i, 'plane': [nx, ny, nz, d]}}, "
                    f"{{'node': i, 'sphere': [cx, cy, cz, r]}} or {{'node': i, 'line': [px, py, pz, dx, dy, dz]}}"
                )
            name = kinds[0]
            check_keys(item, ("node", name), f"slide {k}: ")
            prm = as_float_array(f"slide {k} {name}", [item[name]], (len(KINDS[name].params),))[0]
            g.add(int(item["node"]), name, normalise(name, prm))
        return g

    def pack(self):
        if np.any(np.diff(self.slide_nodes) < 0):
            self.canonical()
        return {
            "kn": self.slide_nodes,
            "kt": self.slide_kind,
            "kp": np.ascontiguousarray(self.slide_params.reshape(-1)),
            "kr": np.zeros(len(self)),
        }

    @classmethod
    def snippets(cls, features):
        return Snippets(
            imports=[
                "from weingarten.elements.slides import slide_project_forces, slide_correct, "
                "slide_stiffness"
            ],
            stiffness=["    slide_stiffness(kn, kt, kp, kr, kd)"],
            project=["        slide_project_forces(x, kn, kt, kp, kr, f)"],
            correct=["        slide_correct(x, v, kn, kt, kp)"],
        )

    def prepare(self, drv, x, f, packed, args):
        drv.forces(x, f, *args)
        slide_project_forces(x, packed["kn"], packed["kt"], packed["kp"], packed["kr"], f.copy())

    def project_final(self, x, f, packed, im):
        slide_project_forces(x, packed["kn"], packed["kt"], packed["kp"], packed["kr"], f)
        return {}

    # -------------------------------------------------------------- Newton
    def _rows(self, X):
        vals, grads, nodes, curv = [], [], [], []
        for i, code, prm in zip(self.slide_nodes, self.slide_kind, self.slide_params):
            c, G, r = BY_CODE[int(code)].constraints(X[i], prm)
            vals.append(c)
            grads.append(G)
            nodes += [int(i)] * len(c)
            curv += [(r, G[0])] if r is not None else [None] * len(c)
        return np.concatenate(vals), np.concatenate(grads), np.array(nodes, np.int64), curv

    def constraint_values(self, X):
        return self._rows(X)[0]

    def constraint_gradient(self, X):
        _, G, nodes, _ = self._rows(X)
        return point_rows_gradient(G, nodes, self.n_nodes)

    def constraint_hessian(self, X, mu):
        _, _, nodes, curv = self._rows(X)
        rows, cols, vals = [], [], []
        for m_, i, cv in zip(mu, nodes, curv):
            if cv is None:
                continue
            r, e = cv
            B = m_ * (np.eye(3) - np.outer(e, e)) / r
            rr, cc = np.meshgrid(3 * i + np.arange(3), 3 * i + np.arange(3), indexing="ij")
            rows.append(rr.ravel())
            cols.append(cc.ravel())
            vals.append(B.ravel())
        n3 = 3 * self.n_nodes
        if not rows:
            return sps.csr_matrix((n3, n3))
        return sps.csr_matrix(
            (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n3, n3)
        )

    def constraint_error(self, X):
        size = max(float(np.ptp(X, axis=0).max()), np.finfo(float).tiny)
        return float(np.abs(self.gaps(X)).max()) / size


def normalise(kind, prm):
    """Unit normal and direction for planes and lines (the plane's offset d scaled with its normal)."""
    prm = np.asarray(prm, float).copy()
    if kind == "plane":
        s = np.linalg.norm(prm[:3])
        if not (np.isfinite(s) and s > 0):
            raise ValueError(
                f"slide on a plane: the normal must be a non-zero 3-vector, got {prm[:3].tolist()}"
            )
        prm /= s
    elif kind == "line":
        s = np.linalg.norm(prm[3:6])
        if not (np.isfinite(s) and s > 0) or not np.all(np.isfinite(prm[:3])):
            raise ValueError(
                f"slide on a line: need a finite point and a non-zero direction, got {prm.tolist()}"
            )
        prm[3:6] /= s
    elif kind == "sphere":
        if not (np.all(np.isfinite(prm[:3])) and np.isfinite(prm[3]) and prm[3] > 0):
            raise ValueError(
                f"slide on a sphere: need a finite centre and a radius > 0, got {prm.tolist()}"
            )
    return prm


def plane_params(normal, point):
    """(nx, ny, nz, d) of the plane through point with the given normal (unit normal)."""
    nrm = np.asarray(normal, float)
    if nrm.shape != (3,) or not np.all(np.isfinite(nrm)) or np.linalg.norm(nrm) == 0:
        raise ValueError(f"slide_on_plane: the normal must be a non-zero 3-vector, got {normal!r}")
    nrm = nrm / np.linalg.norm(nrm)
    return [*nrm, float(nrm @ np.asarray(point, float))]
