"""Net: nodes, elements, supports and loads; validation; JSON in and out.

Units: positions in m, tension coefficients q in N/m, isotropic stress T in N/m, weight w
and pressure p in N/m^2, nodal loads in N.

JSON format (``"format": "weingarten-net"``, ``"version": 1``)::

    {
      "format": "weingarten-net", "version": 1,
      "nodes": [[x, y, z], ...],
      "springs": [[i, j, q], ...],                 zero-length springs, q > 0
      "triangles": [[i, j, k], ...],               soap-film triangles
      "triangle_stress": T or [T, ...],            isotropic stress per triangle (tension +)
      "triangle_weight": w or [w, ...],            own weight per unit area (downwards, -z)
      "triangle_pressure": p or [p, ...],          pressure along the triangle normal (x_j-x_i) x (x_k-x_i)
      "stress_law": {"kind": "constant"}           or {"kind": "own-weight", "T0": .., "w": .., "z0": ..}:
                                                   T(z) = T0 + w (z - z0) at the triangle's centroid
      "pressure_law": {"kind": "constant"}         or {"kind": "hydrostatic", "p0": .., "gamma": .., "z0": ..}:
                                                   p(z) = p0 + gamma (z - z0) at the centroid (a fill, Figures 9-10)
      "fixed": [i, ...] or [[i, "xz"], ...],       fully fixed nodes, or fixed in some coordinates
      "loads": [[i, fx, fy, fz], ...],             prescribed nodal forces
      "folds": [[i, j, k, l], ...],                Appendix D folds: edge i-j between triangles (i,j,k), (j,i,l)
      "fold_S": S or [S, ...],                     tension S theta along each fold (N)
      "cables": [[i, j, T], ...],                  constant-tension cable segments (N), nodes slide along them
      "slide": [{"node": i, "plane": [nx, ny, nz, d]}, {"node": i, "sphere": [cx, cy, cz, r]}, ...],
      "volume": {"triangles": [[i, j, k], ...] or "all", "target": V0},
      "bars": [[i, j, L0], ...],                   length constraints (m), tension a multiplier
      "bar_stiffness": kb or [kb, ...]             augmented-Lagrangian penalty (N/m), default 100 x max q;
                                                   raised to 10 |t|/L0 as the multiplier t grows
                                                   prescribed enclosed volume (m^3); the pressure is its multiplier
    }
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field, fields
from typing import ClassVar
from pathlib import Path

import numpy as np

FORMAT = "weingarten-net"
VERSION = 1

# shape aliases (documentation): Nodes (n, 3) float64; Springs (m, 2) int64; Triangles (t, 3) int64


def _as_float_array(name, a, shape_tail):
    try:
        arr = np.asarray(a, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name}: expected numbers, got {a!r:.80}") from exc
    if arr.size == 0:
        arr = arr.reshape((0,) + shape_tail)
    if arr.ndim != 1 + len(shape_tail) or arr.shape[1:] != shape_tail:
        raise ValueError(f"{name}: expected shape (n, {', '.join(map(str, shape_tail))}), got {arr.shape}")
    return np.ascontiguousarray(arr)


def _as_index_array(name, a, width):
    arr = np.asarray(a)
    if arr.size == 0:
        return np.zeros((0, width), dtype=np.int64)
    if arr.ndim != 2 or arr.shape[1] != width:
        raise ValueError(f"{name}: expected shape (n, {width}), got {arr.shape}")
    if not np.issubdtype(arr.dtype, np.integer):
        if not np.all(np.isfinite(arr.astype(float))) or np.any(arr != np.round(arr)):
            bad = int(np.argmax(~np.isfinite(arr.astype(float)) | (arr != np.round(arr))))
            raise ValueError(f"{name}: element {bad // width} has a non-integer node index")
    return np.ascontiguousarray(arr.astype(np.int64))


def _per_element(name, value, count):
    arr = np.asarray(value, dtype=np.float64)
    if arr.ndim == 0:
        return np.full(count, float(arr))
    if arr.shape != (count,):
        raise ValueError(f"{name}: expected one value or {count} values, got shape {arr.shape}")
    return np.ascontiguousarray(arr)


class _Law:
    """A linear law of the centroid height: its kind is checked against KINDS and its parameters made finite floats."""
    NAME: ClassVar[str] = ""
    KINDS: ClassVar[tuple] = ()

    def __post_init__(self):
        if self.kind not in self.KINDS:
            raise ValueError(f"{self.NAME}: unknown kind {self.kind!r} ({' or '.join(self.KINDS)})")
        for f in fields(self):
            if f.name == "kind":
                continue
            v = float(getattr(self, f.name))
            if not np.isfinite(v):
                raise ValueError(f"{self.NAME}: {f.name} is not finite ({v})")
            setattr(self, f.name, v)


@dataclass
class StressLaw(_Law):
    """How a triangle's isotropic stress is set: constant, or T(z) = T0 + w (z - z0) (soap film under own weight)."""
    NAME: ClassVar[str] = "stress_law"
    KINDS: ClassVar[tuple] = ("constant", "own-weight")
    kind: str = "constant"
    T0: float = 0.0
    w: float = 0.0
    z0: float = 0.0


@dataclass
class PressureLaw(_Law):
    """How a triangle's pressure is set: constant (triangle_pressure), or hydrostatic p(z) = p0 + gamma (z - z0)
    at its centroid (N/m^2, along the triangle normal; gamma in N/m^3), re-evaluated as the nodes move."""
    NAME: ClassVar[str] = "pressure_law"
    KINDS: ClassVar[tuple] = ("constant", "hydrostatic")
    kind: str = "constant"
    p0: float = 0.0
    gamma: float = 0.0
    z0: float = 0.0


@dataclass
class Net:
    """A form-finding model: nodes joined by zero-length springs and soap-film triangles."""
    nodes: np.ndarray
    springs: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), np.int64))
    q: np.ndarray = field(default_factory=lambda: np.zeros(0))
    triangles: np.ndarray = field(default_factory=lambda: np.zeros((0, 3), np.int64))
    triangle_stress: np.ndarray | float = 0.0
    triangle_weight: np.ndarray | float = 0.0
    triangle_pressure: np.ndarray | float = 0.0
    stress_law: StressLaw = field(default_factory=StressLaw)
    pressure_law: PressureLaw = field(default_factory=PressureLaw)
    fixed: np.ndarray | None = None     # (n, 3) bool: True where the coordinate is held
    loads: np.ndarray | None = None     # (n, 3) N
    folds: np.ndarray = field(default_factory=lambda: np.zeros((0, 4), np.int64))
    fold_S: np.ndarray | float = 0.0
    cables: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), np.int64))
    cable_tension: np.ndarray | float = 0.0
    slide_nodes: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    slide_kind: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))     # 0 plane, 1 sphere
    slide_params: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))
    volume_triangles: np.ndarray = field(default_factory=lambda: np.zeros((0, 3), np.int64))
    volume_target: float | None = None
    bars: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), np.int64))
    bar_length: np.ndarray | float = 0.0
    bar_stiffness: np.ndarray | float | None = None

    def __post_init__(self):
        self.nodes = _as_float_array("nodes", self.nodes, (3,))
        n = len(self.nodes)
        self.springs = _as_index_array("springs", self.springs, 2)
        self.q = _per_element("q", self.q if np.size(self.q) else np.zeros(len(self.springs)), len(self.springs))
        self.triangles = _as_index_array("triangles", self.triangles, 3)
        t = len(self.triangles)
        self.triangle_stress = _per_element("triangle_stress", self.triangle_stress, t)
        self.triangle_weight = _per_element("triangle_weight", self.triangle_weight, t)
        self.triangle_pressure = _per_element("triangle_pressure", self.triangle_pressure, t)
        if isinstance(self.stress_law, dict):
            self.stress_law = StressLaw(**self.stress_law)
        if isinstance(self.pressure_law, dict):
            self.pressure_law = PressureLaw(**self.pressure_law)
        fx = np.zeros((n, 3), bool) if self.fixed is None else np.asarray(self.fixed, dtype=bool)
        if fx.shape != (n, 3):
            raise ValueError(f"fixed: expected a (n, 3) mask for {n} nodes, got shape {fx.shape}")
        self.fixed = np.ascontiguousarray(fx)
        ld = np.zeros((n, 3)) if self.loads is None else _as_float_array("loads", self.loads, (3,))
        if ld.shape != (n, 3):
            raise ValueError(f"loads: expected shape ({n}, 3), got {ld.shape}")
        self.loads = ld
        self.folds = _as_index_array("folds", self.folds, 4)
        self.fold_S = _per_element("fold_S", self.fold_S, len(self.folds))
        self.cables = _as_index_array("cables", self.cables, 2)
        self.cable_tension = _per_element("cable_tension", self.cable_tension, len(self.cables))
        self.slide_nodes = np.asarray(self.slide_nodes, dtype=np.int64).reshape(-1)
        self.slide_kind = np.asarray(self.slide_kind, dtype=np.int64).reshape(-1)
        self.slide_params = _as_float_array("slide_params", self.slide_params, (4,))
        self.volume_triangles = _as_index_array("volume_triangles", self.volume_triangles, 3)
        self.bars = _as_index_array("bars", self.bars, 2)
        self.bar_length = _per_element("bar_length", self.bar_length, len(self.bars))
        if self.bar_stiffness is None:
            kb = 100.0 * (self.q.max() if len(self.q) else 1.0)
            self.bar_stiffness = np.full(len(self.bars), kb)
        self.bar_stiffness = _per_element("bar_stiffness", self.bar_stiffness, len(self.bars))

    # ------------------------------------------------------------------ construction helpers
    @property
    def n_nodes(self) -> int:
        return len(self.nodes)

    def fix(self, nodes, coords: str = "xyz") -> "Net":
        """Hold the given nodes in the given coordinates ('xyz', 'z', 'xy', ...)."""
        cols = ["xyz".index(c) for c in coords]
        idx = np.atleast_1d(np.asarray(nodes, dtype=np.int64))
        self._check_nodes("fixed", idx)
        for c in cols:
            self.fixed[idx, c] = True
        return self

    def slide_on_plane(self, nodes, normal, point) -> "Net":
        """Let the nodes slide on the plane through ``point`` with normal ``normal`` (Figure 16)."""
        nrm = np.asarray(normal, float)
        if nrm.shape != (3,) or not np.all(np.isfinite(nrm)) or np.linalg.norm(nrm) == 0:
            raise ValueError(f"slide_on_plane: the normal must be a non-zero 3-vector, got {normal!r}")
        nrm = nrm / np.linalg.norm(nrm)
        d = float(nrm @ np.asarray(point, float))
        return self._add_slide(nodes, 0, [*nrm, d])

    def slide_on_sphere(self, nodes, centre, radius) -> "Net":
        """Let the nodes slide on the sphere |x - centre| = radius."""
        c = np.asarray(centre, float)
        if c.shape != (3,) or not np.all(np.isfinite(c)) or not (np.isfinite(radius) and radius > 0):
            raise ValueError(f"slide_on_sphere: need a finite centre and a radius > 0, got {centre!r}, {radius!r}")
        return self._add_slide(nodes, 1, [*c, float(radius)])

    def _add_slide(self, nodes, kind, params):
        idx = np.atleast_1d(np.asarray(nodes, dtype=np.int64))
        self._check_nodes("slide", idx)
        self.slide_nodes = np.concatenate([self.slide_nodes, idx])
        self.slide_kind = np.concatenate([self.slide_kind, np.full(len(idx), kind)])
        self.slide_params = np.concatenate([self.slide_params, np.tile(params, (len(idx), 1))])
        order = np.argsort(self.slide_nodes, kind="stable")
        self.slide_nodes, self.slide_kind, self.slide_params = (self.slide_nodes[order], self.slide_kind[order],
                                                                self.slide_params[order])
        return self

    def enclose_volume(self, triangles=None, target=None) -> "Net":
        """Prescribe the volume enclosed by ``triangles`` (default: all, consistently oriented); the
        pressure becomes its Lagrange multiplier. ``target`` defaults to the current volume (m^3)."""
        tri = self.triangles if triangles is None else _as_index_array("volume triangles", triangles, 3)
        if len(tri) == 0:
            raise ValueError("enclose_volume: no triangles enclose the volume")
        self.volume_triangles = tri
        from .kernels.constraints import volume_ref
        V = volume_ref(self.nodes, tri) if target is None else float(target)
        if not np.isfinite(V) or V == 0:
            raise ValueError(f"enclose_volume: the target volume must be finite and non-zero, got {V}")
        self.volume_target = V
        return self

    def _check_nodes(self, what, idx):
        bad = (idx < 0) | (idx >= self.n_nodes)
        if np.any(bad):
            raise ValueError(f"{what}: node {int(idx[np.argmax(bad)])} is out of range (the net has {self.n_nodes} nodes)")

    @property
    def features(self) -> tuple[str, ...]:
        """The element groups and loads present: the solver compiles code for these only."""
        f = []
        if len(self.springs):
            f.append("springs")
        if len(self.triangles):
            if np.any(self.triangle_stress != 0) or self.stress_law.kind == "own-weight":
                f.append("own-weight-stress" if self.stress_law.kind == "own-weight" else "triangle-stress")
            if np.any(self.triangle_weight != 0):
                f.append("weight")
            if self.pressure_law.kind == "hydrostatic":
                f.append("hydrostatic-pressure")
            elif np.any(self.triangle_pressure != 0):
                f.append("pressure")
        if len(self.folds) and np.any(self.fold_S != 0):
            f.append("folds")
        if len(self.cables):
            f.append("cables")
        if len(self.slide_nodes):
            f.append("slide")
        if self.volume_target is not None:
            f.append("volume")
        if len(self.bars):
            f.append("bars")
        if np.any(self.loads != 0):
            f.append("loads")
        return tuple(f)

    # ------------------------------------------------------------------ validation
    def validate(self) -> "Net":
        """Raise ValueError naming the element and what is wrong; return self when the net is sound."""
        n = self.n_nodes
        if n == 0:
            raise ValueError("the net has no nodes")
        bad = ~np.isfinite(self.nodes)
        if bad.any():
            i = int(np.argmax(bad.any(axis=1)))
            raise ValueError(f"node {i} has a non-finite coordinate {self.nodes[i].tolist()}")
        for name, el in (("spring", self.springs), ("triangle", self.triangles), ("fold", self.folds),
                         ("cable", self.cables), ("bar", self.bars)):
            if len(el):
                out = (el < 0) | (el >= n)
                if out.any():
                    e = int(np.argmax(out.any(axis=1)))
                    raise ValueError(f"{name} {e} refers to node {int(el[e][out[e]][0])} but the net has {n} nodes "
                                     f"(0..{n - 1})")
        for name, el in (("spring", self.springs), ("cable", self.cables), ("bar", self.bars)):
            self_loop = el[:, 0] == el[:, 1]
            if self_loop.any():
                e = int(np.argmax(self_loop))
                raise ValueError(f"{name} {e} joins node {int(el[e, 0])} to itself")
        if len(self.springs):
            s = self.springs
            lo, hi = np.minimum(s[:, 0], s[:, 1]), np.maximum(s[:, 0], s[:, 1])
            key = lo * np.int64(n) + hi                  # one int64 per node pair (n^2 < 2^63 for n < 3e9)
            order = np.argsort(key, kind="stable")
            ks = key[order]
            dup = ks[1:] == ks[:-1]
            if dup.any():
                a, b = int(order[np.argmax(dup)]), int(order[np.argmax(dup) + 1])
                raise ValueError(f"springs {min(a, b)} and {max(a, b)} both join nodes {(int(lo[a]), int(hi[a]))}")
            if not np.all(np.isfinite(self.q)):
                e = int(np.argmax(~np.isfinite(self.q)))
                raise ValueError(f"spring {e} has a non-finite tension coefficient q = {self.q[e]}")
            if np.any(self.q <= 0):
                e = int(np.argmax(self.q <= 0))
                raise ValueError(f"spring {e} has tension coefficient q = {self.q[e]} (zero-length springs need q > 0 N/m)")
            d = self.nodes[s[:, 1]] - self.nodes[s[:, 0]]
            L2 = np.einsum("ij,ij->i", d, d)
            if np.any(L2 == 0):
                e = int(np.argmax(L2 == 0))
                raise ValueError(f"spring {e} has zero length: nodes {int(s[e, 0])} and {int(s[e, 1])} coincide")
        if len(self.triangles):
            tr = self.triangles
            rep = (tr[:, 0] == tr[:, 1]) | (tr[:, 1] == tr[:, 2]) | (tr[:, 0] == tr[:, 2])
            if rep.any():
                e = int(np.argmax(rep))
                raise ValueError(f"triangle {e} repeats a node {tr[e].tolist()}")
            for name in ("triangle_stress", "triangle_weight", "triangle_pressure"):
                v = getattr(self, name)
                if not np.all(np.isfinite(v)):
                    e = int(np.argmax(~np.isfinite(v)))
                    raise ValueError(f"triangle {e} has a non-finite {name.split('_')[1]} ({v[e]})")
            x = self.nodes
            c = np.cross(x[tr[:, 1]] - x[tr[:, 0]], x[tr[:, 2]] - x[tr[:, 0]])
            area = 0.5 * np.linalg.norm(c, axis=1)
            edges = np.stack([np.linalg.norm(x[tr[:, (m + 1) % 3]] - x[tr[:, m]], axis=1) for m in range(3)], axis=1)
            lmax = edges.max(axis=1)
            degenerate = area <= 1e-12 * np.maximum(lmax, np.finfo(float).tiny) ** 2
            if degenerate.any():
                e = int(np.argmax(degenerate))
                raise ValueError(f"triangle {e} (nodes {tr[e].tolist()}) is degenerate: area {area[e]:.3g} m^2 for a "
                                 f"longest side of {lmax[e]:.3g} m")
        if len(self.folds):
            fo = self.folds
            rep = np.array([len(set(r.tolist())) < 4 for r in fo])
            if rep.any():
                e = int(np.argmax(rep))
                raise ValueError(f"fold {e} repeats a node {fo[e].tolist()} (a fold is [i, j, k, l], four distinct nodes)")
            if not np.all(np.isfinite(self.fold_S)):
                e = int(np.argmax(~np.isfinite(self.fold_S)))
                raise ValueError(f"fold {e} has a non-finite S ({self.fold_S[e]})")
            x = self.nodes
            for tri_cols, which in (((0, 1, 2), "k"), ((1, 0, 3), "l")):
                a, b, c = (x[fo[:, m]] for m in tri_cols)
                area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
                lmax = np.maximum.reduce([np.linalg.norm(b - a, axis=1), np.linalg.norm(c - b, axis=1),
                                          np.linalg.norm(a - c, axis=1)])
                bad = area <= 1e-12 * np.maximum(lmax, np.finfo(float).tiny) ** 2
                if bad.any():
                    e = int(np.argmax(bad))
                    raise ValueError(f"fold {e} (nodes {fo[e].tolist()}): the triangle on the side of {which} is degenerate")
        if len(self.cables):
            c = self.cables
            L = np.linalg.norm(self.nodes[c[:, 1]] - self.nodes[c[:, 0]], axis=1)
            if np.any(L == 0):
                e = int(np.argmax(L == 0))
                raise ValueError(f"cable {e} has zero length: nodes {int(c[e, 0])} and {int(c[e, 1])} coincide")
            if not np.all(np.isfinite(self.cable_tension)):
                e = int(np.argmax(~np.isfinite(self.cable_tension)))
                raise ValueError(f"cable {e} has a non-finite tension")
        if len(self.bars):
            b = self.bars
            bad = ~(np.isfinite(self.bar_length) & (self.bar_length > 0))
            if bad.any():
                e = int(np.argmax(bad))
                raise ValueError(f"bar {e} has length L0 = {self.bar_length[e]} (a bar needs a length > 0 m)")
            bad = ~(np.isfinite(self.bar_stiffness) & (self.bar_stiffness > 0))
            if bad.any():
                e = int(np.argmax(bad))
                raise ValueError(f"bar {e} has penalty stiffness {self.bar_stiffness[e]} (needs > 0 N/m)")
            L = np.linalg.norm(self.nodes[b[:, 1]] - self.nodes[b[:, 0]], axis=1)
            if np.any(L == 0):
                e = int(np.argmax(L == 0))
                raise ValueError(f"bar {e} has zero current length: nodes {int(b[e, 0])} and {int(b[e, 1])} coincide")
            both = self.fixed[b[:, 0]].all(axis=1) & self.fixed[b[:, 1]].all(axis=1)
            off = both & (np.abs(L - self.bar_length) > 1e-9 * self.bar_length)
            if off.any():
                e = int(np.argmax(off))
                raise ValueError(f"bar {e} joins the fixed nodes {int(b[e, 0])} and {int(b[e, 1])}, {L[e]:.6g} m apart, "
                                 f"but must be {self.bar_length[e]:.6g} m long: the constraint cannot be met")
        if len(self.slide_nodes):
            size = max(np.ptp(self.nodes, axis=0).max(), 1.0)
            for e, (i, kind, prm) in enumerate(zip(self.slide_nodes, self.slide_kind, self.slide_params)):
                if self.fixed[i].any():
                    raise ValueError(f"node {int(i)} is both fixed and sliding on a {'plane' if kind == 0 else 'sphere'}")
                x = self.nodes[i]
                gap = (prm[:3] @ x - prm[3]) if kind == 0 else (np.linalg.norm(x - prm[:3]) - prm[3])
                if abs(gap) > 1e-9 * size:
                    raise ValueError(f"node {int(i)} is {abs(gap):.3g} m off the {'plane' if kind == 0 else 'sphere'} "
                                     f"it slides on (slide constraint {e}); place it on the surface")
        if self.volume_target is not None:
            vt = self.volume_triangles
            out = (vt < 0) | (vt >= n)
            if out.any():
                raise ValueError(f"volume triangle {int(np.argmax(out.any(axis=1)))} refers to a node out of range")
        if not np.all(np.isfinite(self.loads)):
            i = int(np.argmax(~np.isfinite(self.loads).all(axis=1)))
            raise ValueError(f"node {i} has a non-finite load {self.loads[i].tolist()}")
        self._check_support()
        return self

    def _check_support(self):
        """Every connected part must have a support, in each free direction it moves in."""
        from scipy.sparse import coo_matrix
        from scipy.sparse.csgraph import connected_components
        n = self.n_nodes
        edges = [self.springs] if len(self.springs) else []
        if len(self.triangles):
            t = self.triangles
            edges += [t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]]
        if len(self.folds):
            fo = self.folds
            edges += [fo[:, [0, 1]], fo[:, [0, 2]], fo[:, [0, 3]]]
        if len(self.cables):
            edges.append(self.cables)
        if len(self.bars):
            edges.append(self.bars)
        if edges:
            e = np.concatenate(edges)
            g = coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(n, n))
            ncomp, label = connected_components(g, directed=False)
        else:
            ncomp, label = n, np.arange(n)
        # A part is held in every direction when its fixed coordinates cover x, y and z (vectorised:
        # a per-part count of fixed coordinates); only the others need the directions of their slides.
        held = np.stack([np.bincount(label, weights=self.fixed[:, c], minlength=ncomp) > 0 for c in range(3)], axis=1)
        todo = np.flatnonzero(~held.all(axis=1))
        if not len(todo):
            return
        slide_dirs = {}
        for i, kind, prm in zip(self.slide_nodes, self.slide_kind, self.slide_params):
            d = prm[:3] if kind == 0 else (self.nodes[i] - prm[:3])
            slide_dirs.setdefault(int(label[i]), []).append(d / max(np.linalg.norm(d), np.finfo(float).tiny))
        eye = np.eye(3)
        for comp in todo:
            dirs = [eye[c] for c in range(3) if held[comp, c]] + slide_dirs.get(int(comp), [])
            members = np.flatnonzero(label == comp)
            head = members[:5].tolist()
            more = "" if len(members) <= 5 else f" and {len(members) - 5} more"
            if not dirs:
                raise ValueError(f"nodes {head}{more} form a part of the net that nothing holds it (a mechanism): "
                                 f"fix at least one of its nodes")
            M = np.einsum("ki,kj->ij", np.array(dirs), np.array(dirs))
            w_, vec = np.linalg.eigh(M)
            if w_[0] <= 1e-12 * w_[-1]:
                e = vec[:, 0]
                where = "xyz"[int(np.argmax(np.abs(e)))] if np.abs(e).max() > 0.999 else f"direction {np.round(e, 3).tolist()}"
                raise ValueError(f"nodes {head}{more} form a part of the net that nothing holds it in {where} (a mechanism): "
                                 f"fix at least one of its nodes in {where}")

    # ------------------------------------------------------------------ JSON
    def to_dict(self) -> dict:
        d = {"format": FORMAT, "version": VERSION, "nodes": self.nodes.tolist()}
        if len(self.springs):
            d["springs"] = [[int(i), int(j), float(qq)] for (i, j), qq in zip(self.springs, self.q)]
        if len(self.triangles):
            d["triangles"] = self.triangles.tolist()
            for name in ("triangle_stress", "triangle_weight", "triangle_pressure"):
                v = getattr(self, name)
                d[name] = float(v[0]) if len(v) and np.all(v == v[0]) else v.tolist()
            if self.stress_law.kind != "constant":
                d["stress_law"] = dict(kind=self.stress_law.kind, T0=self.stress_law.T0, w=self.stress_law.w,
                                       z0=self.stress_law.z0)
            if self.pressure_law.kind != "constant":
                d["pressure_law"] = dict(kind=self.pressure_law.kind, p0=self.pressure_law.p0,
                                         gamma=self.pressure_law.gamma, z0=self.pressure_law.z0)
        fixed = []
        for i in np.flatnonzero(self.fixed.any(axis=1)):
            cols = "".join(c for c, f in zip("xyz", self.fixed[i]) if f)
            fixed.append(int(i) if cols == "xyz" else [int(i), cols])
        d["fixed"] = fixed
        if len(self.folds):
            d["folds"] = self.folds.tolist()
            d["fold_S"] = float(self.fold_S[0]) if np.all(self.fold_S == self.fold_S[0]) else self.fold_S.tolist()
        if len(self.cables):
            d["cables"] = [[int(i), int(j), float(t)] for (i, j), t in zip(self.cables, self.cable_tension)]
        if len(self.slide_nodes):
            d["slide"] = [{"node": int(i), ("plane" if k == 0 else "sphere"): [float(v) for v in prm]}
                          for i, k, prm in zip(self.slide_nodes, self.slide_kind, self.slide_params)]
        if self.volume_target is not None:
            d["volume"] = {"triangles": self.volume_triangles.tolist(), "target": float(self.volume_target)}
        if len(self.bars):
            d["bars"] = [[int(i), int(j), float(L)] for (i, j), L in zip(self.bars, self.bar_length)]
            d["bar_stiffness"] = self.bar_stiffness.tolist()
        nz = np.flatnonzero(np.any(self.loads != 0, axis=1))
        if len(nz):
            d["loads"] = [[int(i), *map(float, self.loads[i])] for i in nz]
        return d

    def to_json(self, path) -> Path:
        path = Path(path)
        path.write_text(json.dumps(self.to_dict()))
        return path

    @classmethod
    def from_dict(cls, d: dict) -> "Net":
        if not isinstance(d, dict):
            raise ValueError(f"a net is a JSON object, got {type(d).__name__}")
        if d.get("format", FORMAT) != FORMAT:
            raise ValueError(f"format: expected {FORMAT!r}, got {d.get('format')!r}")
        if int(d.get("version", VERSION)) > VERSION:
            raise ValueError(f"version {d.get('version')} is newer than this library reads ({VERSION})")
        if "nodes" not in d:
            raise ValueError("missing key 'nodes'")
        nodes = d["nodes"]
        sp = d.get("springs", [])
        try:
            sp_arr = np.asarray(sp, dtype=float).reshape(-1, 3) if len(sp) else np.zeros((0, 3))
        except (TypeError, ValueError) as exc:
            raise ValueError("springs: expected [[i, j, q], ...]") from exc
        net = cls(nodes=nodes, springs=sp_arr[:, :2], q=sp_arr[:, 2],
                  triangles=d.get("triangles", np.zeros((0, 3))),
                  triangle_stress=d.get("triangle_stress", 0.0), triangle_weight=d.get("triangle_weight", 0.0),
                  triangle_pressure=d.get("triangle_pressure", 0.0),
                  stress_law=StressLaw(**d["stress_law"]) if "stress_law" in d else StressLaw(),
                  pressure_law=PressureLaw(**d["pressure_law"]) if "pressure_law" in d else PressureLaw(),
                  folds=d.get("folds", np.zeros((0, 4))), fold_S=d.get("fold_S", 0.0))
        for item in d.get("fixed", []):
            if isinstance(item, (list, tuple)):
                if len(item) != 2 or not isinstance(item[1], str) or set(item[1]) - set("xyz"):
                    raise ValueError(f"fixed: expected i or [i, 'xyz'], got {item!r}")
                net.fix(int(item[0]), item[1])
            else:
                net.fix(int(item))
        cab = d.get("cables", [])
        if len(cab):
            try:
                ca = np.asarray(cab, dtype=float).reshape(-1, 3)
            except (TypeError, ValueError) as exc:
                raise ValueError("cables: expected [[i, j, T], ...]") from exc
            net.cables = _as_index_array("cables", ca[:, :2], 2)
            net.cable_tension = ca[:, 2].copy()
        for k, item in enumerate(d.get("slide", [])):
            if not isinstance(item, dict) or "node" not in item or not ({"plane", "sphere"} & set(item)):
                raise ValueError(f"slide {k}: expected {{'node': i, 'plane': [nx, ny, nz, d]}} or {{'node': i, 'sphere': [cx, cy, cz, r]}}")
            if "plane" in item:
                nx, ny, nz_, dd = (float(v) for v in item["plane"])
                nrm = np.array([nx, ny, nz_])
                net.slide_on_plane(int(item["node"]), nrm, nrm * dd / max(nrm @ nrm, np.finfo(float).tiny))
            else:
                cx, cy, cz, r = (float(v) for v in item["sphere"])
                net.slide_on_sphere(int(item["node"]), [cx, cy, cz], r)
        bars = d.get("bars", [])
        if len(bars):
            try:
                ba = np.asarray(bars, dtype=float).reshape(-1, 3)
            except (TypeError, ValueError) as exc:
                raise ValueError("bars: expected [[i, j, L0], ...]") from exc
            net.bars = _as_index_array("bars", ba[:, :2], 2)
            net.bar_length = ba[:, 2].copy()
            kb = d.get("bar_stiffness")
            net.bar_stiffness = _per_element("bar_stiffness", kb if kb is not None else
                                             100.0 * (net.q.max() if len(net.q) else 1.0), len(net.bars))
        if "volume" in d:
            vol = d["volume"]
            if not isinstance(vol, dict):
                raise ValueError("volume: expected {'triangles': [[i, j, k], ...] or 'all', 'target': V0}")
            tri = vol.get("triangles", "all")
            net.enclose_volume(None if tri == "all" else tri, vol.get("target"))
        for item in d.get("loads", []):
            if not isinstance(item, (list, tuple)) or len(item) != 4:
                raise ValueError(f"loads: expected [i, fx, fy, fz], got {item!r}")
            i = int(item[0])
            net._check_nodes("loads", np.array([i]))
            net.loads[i] += np.asarray(item[1:], dtype=float)
        return net


def load_net(path) -> Net:
    """Read a net from a JSON file (ValueError with the reason when it is not a valid net)."""
    try:
        d = json.loads(Path(path).read_text())
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path} is not JSON: {exc.msg} at line {exc.lineno}") from exc
    return Net.from_dict(d)
