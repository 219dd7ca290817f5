"""Tangential regularisation of soap films: film nodes move along their normals only, and a mesh of zero-length
springs acting in the tangent plane alone keeps the triangles sound.

A pure soap film (triangles of isotropic stress T and nothing else) has no tangential stiffness: the area
gradient of a node moves it along the surface as readily as across it, so the triangles of an irregular mesh
slide, shear and collapse (the discrete area minimiser of a fixed connectivity has degenerate triangles) and
the relaxation stalls or diverges.  The continuum surface is fixed by the normal component of the force balance
alone (2TH + p = 0: the tangential balance of an isotropic stress is the stress law, T constant or T(z)), so
at a regularised node ``i`` the force is replaced by

    f_i  <-  (f_i . n_i) n_i  +  (I - n_i n_i^T) g_i,      g_i = sum_j q_t (x_j - x_i),

with n_i the unit normal of the node (the direction of its volume gradient sum_t c_t / 6 over its triangles,
the direction a pressure pushes it) and g_i the force of zero-length springs of tension coefficient q_t on the
triangle edges at i.  Equilibrium is then: the normal balance of the film (its surface) and the tangential
balance of the springs (where the nodes sit on it: a discrete harmonic map, which keeps triangles from folding
over).  The surface is the film's; the node distribution on it is the springs'.  The springs carry no force
of the structure: they appear in no reaction, member force or Result field other than ``film_tangent_nodes``.

Which nodes: ``relax(film_tangent="auto")`` (the default) regularises every interior node of a film in tension
(T > 0) touched by no other element (springs, cables, bars, elastic bars, folds), carrying no load, free in every
coordinate and not sliding on a surface (:func:`film_only_nodes`); where springs or other members meet a node its tangential position is part of the answer
and it keeps its full force balance.  ``film_tangent="off"`` regularises none; ``net.regularise_film(nodes)``
chooses them by hand.  Newton takes the same regularised nodes (``newton(film_tangent="auto")``): its residual is
the projected force (:meth:`FilmTangent.project_ref`) and its Jacobian the projected one
(:func:`tangent_project_jacobian`, exact, non-symmetric: this is not a gradient system), so both solvers reach
one equilibrium.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sps

from weingarten._numba import jit
from weingarten.elements.base import ProjectionGroup, Snippets, first_bad
from weingarten.topology import unique_edges


@jit
def tangent_project(x, f, gm, gt, ge, gq, nrm, g, n0, flag):
    """At each node i with gm[i] = 1: f_i <- (f_i . n_i) n_i + (I - n_i n_i^T) g_i (module docstring).

    gt: the triangles, flat (3t,); ge: the regularising edges, flat (2e,), q_t gq per edge; nrm, g: (3n,)
    scratch for the node normals (sum of the triangles' c = (x_j - x_i) x (x_k - x_i)) and the springs' force.
    n0 (3n,): the nodes' normals at the start; where a node's normal has turned against it (the film passing
    through itself, as at a pinching neck) flag[0] is set to that node + 1 (when n0 is empty: not checked)."""
    for a in range(nrm.shape[0]):
        nrm[a] = 0.0
        g[a] = 0.0
    for e in range(gt.shape[0] // 3):
        i3, j3, k3 = 3 * gt[3 * e], 3 * gt[3 * e + 1], 3 * gt[3 * e + 2]
        ux, uy, uz = x[j3] - x[i3], x[j3 + 1] - x[i3 + 1], x[j3 + 2] - x[i3 + 2]
        vx, vy, vz = x[k3] - x[i3], x[k3 + 1] - x[i3 + 1], x[k3 + 2] - x[i3 + 2]
        cx, cy, cz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
        for n3 in (i3, j3, k3):
            nrm[n3] += cx
            nrm[n3 + 1] += cy
            nrm[n3 + 2] += cz
    for e in range(gq.shape[0]):
        i3, j3 = 3 * ge[2 * e], 3 * ge[2 * e + 1]
        for c in range(3):
            d = gq[e] * (x[j3 + c] - x[i3 + c])
            g[i3 + c] += d
            g[j3 + c] -= d
    for i in range(gm.shape[0]):
        if gm[i] == 0:
            continue
        i3 = 3 * i
        s = np.sqrt(nrm[i3] ** 2 + nrm[i3 + 1] ** 2 + nrm[i3 + 2] ** 2)
        if not (s > 0.0):
            for c in range(3):
                f[i3 + c] = (
                    np.nan
                )  # a node whose triangles have all collapsed: no normal (seen as a failure)
            continue
        nx, ny, nz = nrm[i3] / s, nrm[i3 + 1] / s, nrm[i3 + 2] / s
        if n0.shape[0] and flag[0] == 0 and nx * n0[i3] + ny * n0[i3 + 1] + nz * n0[i3 + 2] < 0.0:
            flag[0] = i + 1
        fn = f[i3] * nx + f[i3 + 1] * ny + f[i3 + 2] * nz
        gn = g[i3] * nx + g[i3 + 1] * ny + g[i3 + 2] * nz
        f[i3] = fn * nx + g[i3] - gn * nx
        f[i3 + 1] = fn * ny + g[i3 + 1] - gn * ny
        f[i3 + 2] = fn * nz + g[i3 + 2] - gn * nz


@jit
def tangent_stiffness(gm, ge, gq, kd):
    """The regularising springs' stiffness q_t at both end nodes (as zero-length springs: half the Gershgorin
    row sum), at regularised nodes only (elsewhere they exert nothing)."""
    for e in range(gq.shape[0]):
        i, j = ge[2 * e], ge[2 * e + 1]
        if gm[i]:
            kd[i] += gq[e]
        if gm[j]:
            kd[j] += gq[e]


def tangent_project_ref(X, f, mask, triangles, edges, q):
    """numpy reference of tangent_project: (n, 3) forces for positions X (n, 3) and forces f (n, 3)."""
    X, f = np.asarray(X, float), np.array(f, float)
    t = np.asarray(triangles, np.int64).reshape(-1, 3)
    c = np.cross(X[t[:, 1]] - X[t[:, 0]], X[t[:, 2]] - X[t[:, 0]])
    nrm = np.zeros_like(X)
    for k in range(3):
        np.add.at(nrm, t[:, k], c)
    e = np.asarray(edges, np.int64).reshape(-1, 2)
    d = np.broadcast_to(np.asarray(q, float), (len(e),))[:, None] * (X[e[:, 1]] - X[e[:, 0]])
    g = np.zeros_like(X)
    np.add.at(g, e[:, 0], d)
    np.add.at(g, e[:, 1], -d)
    sel = np.flatnonzero(np.asarray(mask, bool))
    with np.errstate(invalid="ignore", divide="ignore"):
        n = nrm[sel] / np.linalg.norm(nrm[sel], axis=1)[:, None]
    fn = np.einsum("ij,ij->i", f[sel], n)
    gn = np.einsum("ij,ij->i", g[sel], n)
    f[sel] = fn[:, None] * n + g[sel] - gn[:, None] * n
    return f


def tangent_project_jacobian(X, f, J, mask, triangles, edges, q):
    """d/dx of the projected force of :func:`tangent_project_ref` (3n x 3n, sparse), given the unprojected
    forces f (n, 3) and their Jacobian J = df/dx (3n x 3n) at X.  At a regularised node i, with m_i the sum of
    the area vectors c_t of its triangles, n = m_i/|m_i|, P = I - n n^T, g_i the springs' force and h = f_i - g_i,
    the projected force g_i + n n^T h has the derivative

        dg_i + n n^T (df_i - dg_i) + [(n . h) P + n (P h)^T] dm_i / |m_i|,

    with dm_i the sum of dc = a x db - b x da over its triangles (c = a x b, a = x_j - x_i, b = x_k - x_i in
    the triangle's own order); the rows of the other nodes keep J's."""
    X, f = np.asarray(X, float), np.asarray(f, float)
    n = len(X)
    sel = np.flatnonzero(np.asarray(mask, bool))
    J = sps.csr_matrix(J)
    if not len(sel):
        return J
    t = np.asarray(triangles, np.int64).reshape(-1, 3)
    e = np.asarray(edges, np.int64).reshape(-1, 2)
    qe = np.broadcast_to(np.asarray(q, float), (len(e),))
    # the springs' force and Jacobian -(L (x) I3), L the graph Laplacian of q_t on the regularising edges
    d = qe[:, None] * (X[e[:, 1]] - X[e[:, 0]])
    g = np.zeros_like(X)
    np.add.at(g, e[:, 0], d)
    np.add.at(g, e[:, 1], -d)
    L = sps.csr_matrix(
        (
            np.concatenate([qe, qe, -qe, -qe]),
            (
                np.concatenate([e[:, 0], e[:, 1], e[:, 0], e[:, 1]]),
                np.concatenate([e[:, 1], e[:, 0], e[:, 0], e[:, 1]]),
            ),
        ),
        shape=(n, n),
    )
    G = sps.kron(L, sps.identity(3), format="csr")
    # dm/dx: d c / d x_i = [b]x - [a]x, d c / d x_j = -[b]x, d c / d x_k = [a]x, on the rows of all three nodes
    a, b = X[t[:, 1]] - X[t[:, 0]], X[t[:, 2]] - X[t[:, 0]]

    def cross_matrix(v):  # (t, 3, 3): [v]x w = v x w
        z = np.zeros(len(v))
        return np.stack(
            [
                np.stack([z, -v[:, 2], v[:, 1]], 1),
                np.stack([v[:, 2], z, -v[:, 0]], 1),
                np.stack([-v[:, 1], v[:, 0], z], 1),
            ],
            1,
        )

    Ca, Cb = cross_matrix(a), cross_matrix(b)
    r3, c3 = np.arange(3)[None, :, None], np.arange(3)[None, None, :]
    rows, cols, vals = [], [], []
    for owner in range(3):
        for col, B in ((0, Cb - Ca), (1, -Cb), (2, Ca)):
            rows.append((3 * t[:, owner, None, None] + r3 + 0 * c3).ravel())
            cols.append((3 * t[:, col, None, None] + c3 + 0 * r3).ravel())
            vals.append(B.ravel())
    M = sps.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(3 * n, 3 * n)
    )
    m = _node_normals(X, t)[sel]
    s = np.linalg.norm(m, axis=1)
    nn = m / s[:, None]
    h = f[sel] - g[sel]
    hn = np.einsum("ij,ij->i", h, nn)
    P = np.eye(3)[None] - nn[:, :, None] * nn[:, None, :]
    Bn = _block_rows(sel, nn[:, :, None] * nn[:, None, :], n)  # n n^T
    Bw = _block_rows(
        sel,
        (hn[:, None, None] * P + nn[:, :, None] * (h - hn[:, None] * nn)[:, None, :])
        / s[:, None, None],
        n,
    )
    keep = np.ones(3 * n)
    keep[(3 * sel[:, None] + np.arange(3)).ravel()] = 0.0
    S = sps.diags(1.0 - keep)
    return (sps.diags(keep) @ J + S @ G + Bn @ (J - G) + Bw @ M).tocsr()


def _node_normals(X, t):
    """Sum m_i (n, 3) of the area vectors c = (x_j - x_i) x (x_k - x_i) of each node's triangles t (m, 3)."""
    c = np.cross(X[t[:, 1]] - X[t[:, 0]], X[t[:, 2]] - X[t[:, 0]])
    m = np.zeros_like(X)
    for k in range(3):
        np.add.at(m, t[:, k], c)
    return m


def _block_rows(sel, B, n):
    """(3n x 3n) sparse: the 3 x 3 blocks B (k, 3, 3) on the diagonal at nodes sel (k,)."""
    r = 3 * sel[:, None, None] + np.arange(3)[None, :, None] + 0 * np.arange(3)[None, None, :]
    c = 3 * sel[:, None, None] + np.arange(3)[None, None, :] + 0 * np.arange(3)[None, :, None]
    return sps.csr_matrix((B.ravel(), (r.ravel(), c.ravel())), shape=(3 * n, 3 * n))


def tangent_project_columns(X, B, mask, triangles):
    """B (3n x k, sparse) with the rows of each regularised node i replaced by n n^T B_i (see
    :meth:`FilmTangent.project_columns`)."""
    X = np.asarray(X, float)
    n = len(X)
    sel = np.flatnonzero(np.asarray(mask, bool))
    m = _node_normals(X, np.asarray(triangles, np.int64).reshape(-1, 3))[sel]
    nn = m / np.linalg.norm(m, axis=1)[:, None]
    keep = np.ones(3 * n)
    keep[(3 * sel[:, None] + np.arange(3)).ravel()] = 0.0
    return (sps.diags(keep) @ B + _block_rows(sel, nn[:, :, None] * nn[:, None, :], n) @ B).tocsr()


def film_only_nodes(net, allow: tuple = ()) -> np.ndarray:
    """The nodes ``film_tangent="auto"`` regularises: interior nodes of the film (every edge at them shared by two
    triangles: a free film edge has no equilibrium of its own and keeps its full balance), on triangles in tension
    only (T > 0 at the start; under the own-weight law, T(z) at the centroids), not on weighted triangles of constant
    T, carrying no nodal load, touched by no other element, free in every coordinate (a node held in some is a
    support sliding on a plane: its in-plane balance is the film's) and not sliding."""
    n = net.n_nodes
    tri = net.triangles
    if not len(tri):
        return np.zeros(0, np.int64)
    films = net.group("films")
    on_film = np.zeros(n, bool)
    on_film[tri.ravel()] = True
    bad = net.fixed.any(axis=1) | np.any(
        net.loads != 0, axis=1
    )  # a load's tangential part is the node's own
    for g in net.groups.values():
        if g.NAME in ("films", "film_tangent", "volume", *allow) or not len(g):
            continue
        bad[np.asarray(g.index, np.int64).ravel()] = True
    if not np.any(on_film & ~bad):  # (cheap first: a film covered by springs, say)
        return np.zeros(0, np.int64)
    tension = films.stress(net.nodes) > 0  # under the own-weight law: T(z) at the centroids now
    bad[tri[~tension].ravel()] = True
    if not films.stress_law.varies:  # a weight's tangential part needs T(z) to balance it
        bad[tri[films.triangle_weight != 0].ravel()] = True
    e = np.sort(np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]]), axis=1)
    key = e[:, 0] * np.int64(n) + e[:, 1]
    u, count = np.unique(key, return_counts=True)
    edge_bad = u[count != 2]  # on a free edge (or a non-manifold one)
    bad[edge_bad // n] = True
    bad[edge_bad % n] = True
    return np.flatnonzero(on_film & ~bad)


class FilmTangent(ProjectionGroup):
    NAME = "film_tangent"
    LABEL = "regularised film node"
    INDEX = ("tangent_nodes", 0)
    PARAMS = {
        "tangent_q": 0.0
    }  # q_t (N/m) of the regularising springs; 0: the films' mean |T| (or 1 N/m)
    FEATURES = ("film-tangent",)
    ARGS = ("gm", "gt", "ge", "gq", "gnrm", "gg", "gn0", "gflag")
    LAPLACIAN = True
    STATE = ("gflag",)
    RESULT = {"film_tangent_nodes": 0}

    def finalise(self, net):
        self._tri = np.ascontiguousarray(net.triangles.reshape(-1).astype(np.int64))
        self._n = net.n_nodes
        tri = net.triangles
        e = unique_edges(tri)
        mask = np.zeros(net.n_nodes, bool)
        mask[self.tangent_nodes] = True
        e = e[mask[e].any(axis=1)] if len(e) else e
        self._edges = np.ascontiguousarray(e.reshape(-1).astype(np.int64))
        q = float(self.tangent_q)
        if not q > 0:
            T = np.abs(net.triangle_stress) if len(tri) else np.zeros(0)
            law = getattr(net.group("films"), "stress_law", None)
            q = (
                float(T.mean())
                if len(T) and T.mean() > 0
                else (abs(law.T0) if law is not None and law.varies and law.T0 else 1.0)
            )
        self._q = q
        self._mask = mask.view(np.uint8) if mask.dtype == bool else mask
        self._n0 = np.ascontiguousarray(self._normals(net.nodes).reshape(-1))

    def validate(self, net):
        if not self.tangent_q >= 0:
            raise ValueError(
                f"film tangent: q_t must be >= 0 N/m (0: the films' mean stress), got {self.tangent_q}"
            )
        on_film = np.zeros(net.n_nodes, bool)
        on_film[net.triangles.ravel()] = True
        bad = ~on_film[self.tangent_nodes]
        if bad.any():
            raise ValueError(
                f"regularised film node {int(self.tangent_nodes[first_bad(bad)])} is on no film triangle"
            )

    def edges(self):
        return np.zeros((0, 2), np.int64)

    JSON_KEYS = ("film_tangent",)

    def to_json(self):
        return {"film_tangent": {"nodes": self.tangent_nodes.tolist(), "q": float(self.tangent_q)}}

    @classmethod
    def from_json(cls, d, nodes):
        item = d.get("film_tangent")
        if item is None:
            return None
        if not isinstance(item, dict) or set(item) - {"nodes", "q"}:
            raise ValueError("film_tangent: expected {'nodes': [i, ...], 'q': q_t}")
        return cls(
            len(nodes), tangent_nodes=item.get("nodes", []), tangent_q=float(item.get("q", 0.0))
        )

    def pack(self):
        gq = np.full(len(self._edges) // 2, self._q)
        return {
            "gm": self._mask.astype(np.uint8),
            "gt": self._tri,
            "ge": self._edges,
            "gq": gq,
            "gnrm": np.zeros(3 * self._n),
            "gg": np.zeros(3 * self._n),
            "gn0": self._n0.copy(),
            "gflag": np.zeros(1, np.int64),
        }

    @classmethod
    def snippets(cls, features):
        return Snippets(
            imports=["from weingarten.elements.tangent import tangent_project, tangent_stiffness"],
            stiffness=["    tangent_stiffness(gm, ge, gq, kd)"],
            project=["        tangent_project(x, f, gm, gt, ge, gq, gnrm, gg, gn0, gflag)"],
        )

    def _normals(self, X):
        tri = self._tri.reshape(-1, 3)
        c = (
            np.cross(X[tri[:, 1]] - X[tri[:, 0]], X[tri[:, 2]] - X[tri[:, 0]])
            if len(tri)
            else np.zeros((0, 3))
        )
        n = np.zeros_like(X)
        for k in range(3):
            np.add.at(n, tri[:, k], c)
        return n

    def prepare(self, drv, x, f, packed, args):
        """The start normals of the pinch check from the positions the relaxation starts at (x0 when given)."""
        packed["gn0"][:] = self._normals(x.reshape(-1, 3)).reshape(-1)

    def project_final(self, x, f, packed, im):
        tangent_project(
            x,
            f,
            packed["gm"],
            packed["gt"],
            packed["ge"],
            packed["gq"],
            packed["gnrm"].copy(),
            packed["gg"].copy(),
            np.zeros(0),
            np.zeros(1, np.int64),
        )
        return {}

    PINCH = (
        "the film pinches: {what}; no equilibrium surface spans these supports nearby (e.g. a catenoid "
        "between rings further apart than h/R = 1.3255)"
    )

    def _areas(self, X):
        t = self._tri.reshape(-1, 3)
        return 0.5 * np.linalg.norm(
            np.cross(X[t[:, 1]] - X[t[:, 0]], X[t[:, 2]] - X[t[:, 0]]), axis=1
        )

    def watch(self, X, X_start, packed, policy, stop=None, iteration=0):
        """Two signs of a film pinching: a triangle shrunk below ``policy.film_collapse`` of its starting area, or,
        when the run is about to stop as stalled or at the cap, the film's area still falling steadily (by more
        than 0.1 % over the last stall window, every chunk lower than the one before) while the residual is not."""
        t = self._tri.reshape(-1, 3)
        if not len(t):
            return None
        a1, a0 = self._areas(X), self._areas(X_start)
        hist = self.__dict__.setdefault("_area_history", [])
        if hist and iteration <= hist[-1][0]:
            hist.clear()  # a new relaxation
        hist.append((iteration, float(a1.sum())))
        if packed["gflag"][0]:
            i = int(packed["gflag"][0]) - 1
            return self.PINCH.format(
                what=f"the normal of node {i} turned against its start (the film passed through "
                f"itself)"
            )
        bad = a1 < policy.film_collapse * a0
        if bad.any():
            e = first_bad(bad)
            return self.PINCH.format(
                what=f"triangle {e} (nodes {t[e].tolist()}) shrank to {a1[e] / a0[e]:.2g} of its "
                f"starting area ({int(bad.sum())} triangles below {policy.film_collapse:g})"
            )
        if stop in ("stalled", "cap"):
            window = policy.window(self.n_nodes)
            recent = [a for i, a in hist if i >= iteration - window]
            if (
                len(recent) >= 3
                and all(b < a for a, b in zip(recent, recent[1:]))
                and recent[-1] < (1 - 1e-3) * recent[0]
            ):
                return self.PINCH.format(
                    what=f"its area kept falling ({100 * (1 - recent[-1] / recent[0]):.2g} % over "
                    f"the last {window} iterations) while the residual did not"
                )
        return None

    def diagnose(self, X, X_start, packed):
        """After a non-finite step: a node whose triangles all collapsed, or triangles shrunk to nothing, is the
        film pinching (the normal of a regularised node is then undefined)."""
        a1, a0 = self._areas(X), self._areas(X_start)
        bad = a1 < 1e-2 * a0
        if bad.any():
            e = first_bad(bad)
            t = self._tri.reshape(-1, 3)
            return self.PINCH.format(
                what=f"triangle {e} (nodes {t[e].tolist()}) shrank to {a1[e] / a0[e]:.2g} of its "
                f"starting area"
            )
        return None

    def result_fields(self, X, packed):
        return {"film_tangent_nodes": len(self)}

    def project_ref(self, X, f):
        """The projected forces (n, 3) at X of the unprojected total f (n, 3) (Newton's residual)."""
        return tangent_project_ref(X, f, self._mask.astype(bool), self._tri, self._edges, self._q)

    def project_jacobian(self, X, f, J):
        """d/dx of :meth:`project_ref` given f and J = df/dx (:func:`tangent_project_jacobian`)."""
        return tangent_project_jacobian(
            X, f, J, self._mask.astype(bool), self._tri, self._edges, self._q
        )

    def project_columns(self, X, B):
        """Columns B (3n x k) of forces linear in some unknowns (a multiplier's (dc/dx)^T), projected: at a
        regularised node only their normal part n n^T B_i remains (the springs do not depend on them)."""
        return tangent_project_columns(X, B, self._mask.astype(bool), self._tri)
