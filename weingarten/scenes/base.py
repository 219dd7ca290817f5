"""The scene machinery: parameters, checks, setups, the registry and a scene's run, fields and
pictures."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from weingarten.fields import FIELDS, label
from weingarten.gallery.nets import Mesh
from weingarten.io import output
from weingarten.io.plot import picture as _pic
from weingarten.measure import curvature, invariants, principal, trace_lines, triangle_stress
from weingarten.net import Net
from weingarten.solvers.relax import relax

#: a parameter's kind in words (for messages)
KIND_WORDS = {"int": "integer", "float": "number", "bool": "true/false", "str": "text"}


@dataclass(frozen=True)
class Param:
    default: float | int | str
    doc: str

    def parse(self, text):
        if isinstance(self.default, bool):
            t = str(text).lower()
            if t not in ("1", "true", "yes", "0", "false", "no"):
                raise ValueError(text)
            return t in ("1", "true", "yes")
        if isinstance(self.default, int):
            return int(text)
        if isinstance(self.default, float):
            return float(text)
        return str(text)


@dataclass
class Check:
    name: str
    value: float
    limit: float
    oracle: str
    kind: str = "max"  # 'max': value <= limit; 'min': value >= limit; 'range': limit = (lo, hi)
    ok: bool = field(init=False)

    def __post_init__(self):
        v = float(self.value)
        if self.kind == "max":
            self.ok = bool(np.isfinite(v) and v <= self.limit)
        elif self.kind == "min":
            self.ok = bool(np.isfinite(v) and v >= self.limit)
        else:
            lo, hi = self.limit
            self.ok = bool(np.isfinite(v) and lo <= v <= hi)

    def as_dict(self):
        lim = list(self.limit) if isinstance(self.limit, tuple) else self.limit
        return {
            "name": self.name,
            "value": float(self.value),
            "limit": lim,
            "kind": self.kind,
            "ok": self.ok,
            "oracle": self.oracle,
        }


@dataclass
class Setup:
    net: Net | None
    mesh: Mesh
    data: dict = field(default_factory=dict)


def _data_h(run) -> float:
    return float(run.setup.data["h"])


@dataclass(frozen=True)
class Refinement:
    """A scene's refinement study (the report's section 4): the parameter refined and its values
    (quick and full), the check whose value is the error, the theoretical order, the scene's other
    parameters at each level, and the scene's mesh-size rule h(run)."""

    param: str
    quick: tuple
    full: tuple
    check: str
    theory: float | None = 2.0
    level: Callable | None = None  # value -> the scene's parameters at that level ({param: value})
    mesh_size: Callable = _data_h  # SceneRun -> h

    def params(self, value) -> dict:
        return self.level(value) if self.level else {self.param: value}


@dataclass
class Scene:
    name: str
    figure: str
    summary: str
    params: dict
    build: Callable
    check: Callable
    relax_options: dict = field(default_factory=dict)
    oracle: str = ""
    refinement: Refinement | None = None
    #: how the picture matches the paper's figure: elev, azim (degrees) of the axonometric view;
    #: before=True adds the net as built, in plan (Figure 12: "before and after relaxation")
    view: dict = field(default_factory=dict)

    def resolve(self, overrides=None) -> dict:
        p = {k: v.default for k, v in self.params.items()}
        for k, v in (overrides or {}).items():
            if k not in self.params:
                import difflib

                near = difflib.get_close_matches(k, list(self.params), n=1)
                raise ValueError(
                    f"scene {self.name!r} has no parameter {k!r}"
                    + (f" (did you mean {near[0]!r}?)" if near else "")
                    + f"; it has: {', '.join(self.params)}"
                )
            prm = self.params[k]
            kind = type(prm.default).__name__
            try:
                p[k] = prm.parse(v) if isinstance(v, str) else type(prm.default)(v)
            except (TypeError, ValueError):
                raise ValueError(
                    f"scene {self.name!r}: parameter {k} = {v!r} is not "
                    f"{'an' if kind == 'int' else 'a'} "
                    f"{KIND_WORDS[kind]} ({prm.doc})"
                ) from None
        return p


@dataclass
class SceneRun:
    scene: Scene
    params: dict
    setup: Setup
    result: object
    checks: list
    fields: dict
    seconds: float

    @property
    def ok(self) -> bool:
        return all(c.ok for c in self.checks) and (self.result is None or self.result.converged)

    @property
    def nodes(self):
        return self.result.nodes if self.result is not None else self.setup.mesh.nodes

    def table(self) -> str:
        rows = [
            f"scene {self.scene.name} ({self.scene.figure}) "
            + ", ".join(f"{k}={v}" for k, v in self.params.items())
        ]
        if self.result is not None:
            rows.append("  " + self.result.summary())
        for c in self.checks:
            lim = (
                f"[{c.limit[0]:.3g}, {c.limit[1]:.3g}]"
                if c.kind == "range"
                else f"{'<=' if c.kind == 'max' else '>='} {c.limit:.3g}"
            )
            rows.append(
                f"  {'ok  ' if c.ok else 'FAIL'} {c.name:38s} {c.value:11.4g} {lim:18s} {c.oracle}"
            )
        return "\n".join(rows)

    def as_dict(self) -> dict:
        d = {
            "scene": self.scene.name,
            "figure": self.scene.figure,
            "params": self.params,
            "ok": self.ok,
            "seconds": self.seconds,
            "checks": [c.as_dict() for c in self.checks],
        }
        if self.result is not None:
            r = self.result
            d["relax"] = {
                "converged": r.converged,
                "reason": r.reason,
                "iterations": r.iterations,
                "seconds": r.seconds,
                "residual": r.residual,
                "worst_node": r.worst_node,
            }
        return d


REGISTRY: dict[str, Scene] = {}


def register(scene: Scene) -> Scene:
    if scene.name in REGISTRY:
        raise ValueError(f"scene {scene.name!r} registered twice")
    REGISTRY[scene.name] = scene
    return scene


def get(name: str) -> Scene:
    if name not in REGISTRY:
        raise ValueError(f"unknown scene {name!r}; the scenes are: {', '.join(sorted(REGISTRY))}")
    return REGISTRY[name]


def names() -> list[str]:
    return list(REGISTRY)


def run(name: str, relax_options: dict | None = None, **overrides) -> SceneRun:
    """Build, relax and measure one scene; overrides are scene parameters (see
    ``get(name).params``)."""
    sc = get(name)
    p = sc.resolve(overrides)
    t0 = time.perf_counter()
    setup = sc.build(p)
    result = None
    if setup.net is not None:
        opts = dict(sc.relax_options)
        opts.update(relax_options or {})
        opts.update(setup.data.get("relax_options", {}))
        result = relax(setup.net, **opts)
    checks, fields = sc.check(setup, result, p)
    unknown = sorted(k for where in fields.values() for k in where if k not in FIELDS)
    if unknown:  # a picture's colour bar and an output file need what the field is and its unit
        raise ValueError(
            f"scene {name}: field(s) {', '.join(unknown)} not described in weingarten.fields.FIELDS"
        )
    return SceneRun(sc, p, setup, result, checks, fields, time.perf_counter() - t0)


def observed_order(h, err) -> float:
    """Slope of log err against log h (least squares): the observed order of convergence."""
    h, err = np.log(np.asarray(h, float)), np.log(np.asarray(err, float))
    return float(np.polyfit(h, err, 1)[0])


def _net_elements(run: SceneRun):
    net = run.setup.net
    springs = (
        np.concatenate([net.springs, net.cables, net.bars])
        if net is not None
        else run.setup.mesh.edges
    )
    tris = net.triangles if net is not None and len(net.triangles) else run.setup.mesh.triangles
    return springs, tris


def standard_fields(run: SceneRun) -> dict:
    """Per-node residual, H, K and per-triangle principal stresses sigma_I >= sigma_II, M and P of
    the homogenised stress (springs plus film), for output files."""
    springs, tris = _net_elements(run)
    node, cell = {}, {}
    X = run.nodes
    if run.result is not None:
        node["residual"] = np.linalg.norm(run.result.residuals, axis=1)
    if len(tris):
        c = curvature(X, tris)
        node["H"], node["K"] = c["H"], c["K"]
        net = run.setup.net
        use_s = net is not None and len(net.springs) > 0
        use_t = (
            net is not None
            and len(net.triangles) == len(tris)
            and len(net.triangles) > 0
            and run.result is not None
        )
        if use_s or use_t:
            sig = triangle_stress(
                X,
                tris,
                net.springs if use_s else None,
                net.q if use_s else None,
                T=run.result.triangle_stress if use_t else None,
            )
            nrm = np.cross(X[tris[:, 1]] - X[tris[:, 0]], X[tris[:, 2]] - X[tris[:, 0]])
            nrm /= np.linalg.norm(nrm, axis=1)[:, None]
            vals, _ = principal(sig, nrm)
            cell["sigma_I"], cell["sigma_II"] = vals[:, 0], vals[:, 1]
            cell["M"], cell["P"] = invariants(sig)
    return {"node": node, "cell": cell}


def write(run: SceneRun, path):
    """Write a scene run to path (.json, .obj, .vtu): the relaxed nodes, the elements, the standard
    measured fields (residual, H, K, principal stresses, M, P) and the scene's own fields."""
    springs, tris = _net_elements(run)
    std = standard_fields(run)
    node = {**std["node"], **run.fields.get("node", {})}
    cell = {
        **std["cell"],
        **{k: v for k, v in run.fields.get("cell", {}).items() if len(v) == len(tris)},
    }
    doc = None
    if Path(path).suffix.lower() == ".json":  # the result object goes into .json only
        if run.result is not None:
            doc = output.result_dict(run.result, run.setup.net)
        else:
            doc = {"format": "weingarten-result", "version": 1}
        doc["scene"] = run.as_dict()
    line = {}
    if run.result is not None and len(
        springs
    ):  # the members' forces, lengths and q on the line cells
        blocks, _, _, ldata, _ = output.net_fields(run.setup.net, run.result)
        if blocks and sum(len(b) for b in blocks) == len(springs):
            line = {k: np.concatenate(v) for k, v in ldata.items()}
    return output.write(path, run.nodes, springs, tris, node, cell, doc, line_data=line)


def _spread_seeds(C, k):
    """k indices of points C (t, 3) spread over them: greedy farthest-point sampling from the
    first."""
    k = min(k, len(C))
    chosen = [int(np.argmin(np.linalg.norm(C - C.mean(axis=0), axis=1)))]
    d = np.linalg.norm(C - C[chosen[0]], axis=1)
    for _ in range(k - 1):
        i = int(np.argmax(d))
        chosen.append(i)
        d = np.minimum(d, np.linalg.norm(C - C[i], axis=1))
    return np.array(chosen)


def trajectories(run: SceneRun, n_seeds: int = 16, families=(0, 1)):
    """Principal-stress trajectories of the homogenised stress (springs plus film) of each triangle:
    for each family (0 the major principal direction sigma_I, 1 the minor sigma_II) a list of
    polylines traced from n_seeds triangles spread evenly over the net (farthest-point sampling of
    the centroids)."""
    springs, tris = _net_elements(run)
    if not len(tris):
        return [[] for _ in families]
    net = run.setup.net
    X = run.nodes
    q = net.q if net is not None and len(net.springs) else None
    sig = triangle_stress(
        X,
        tris,
        net.springs if q is not None else None,
        q,
        T=run.result.triangle_stress
        if run.result is not None and len(net.triangles) == len(tris) and len(net.triangles)
        else None,
    )
    vals, vecs = principal(sig)
    seeds = _spread_seeds(X[tris].mean(axis=1), n_seeds)
    steps = 4 * int(np.sqrt(len(tris))) + 50
    scale = np.nanmax(np.abs(vals)) or 1.0
    strength = (
        vals[:, 0] - vals[:, 1]
    ) / scale  # no principal directions where the stress is isotropic
    return [
        trace_lines(X, tris, vecs[:, k], seeds, max_steps=steps, strength=strength)
        for k in families
    ]


def picture(run: SceneRun, path, field: str | None = None, lines: bool = True):
    """A picture of the relaxed scene (PNG and SVG): axonometric view, plan and, when shallow, an
    exaggerated view, coloured by a measured field (the scene's first unless named) with its unit,
    the principal-stress trajectories over it."""
    springs, tris = _net_elements(run)
    fields = {**run.fields.get("cell", {}), **run.fields.get("node", {})}
    if (
        field is None
    ):  # the first field that lives on the nodes or the triangles drawn (not on grid cells)
        field = next((k for k, v in fields.items() if len(v) in (len(run.nodes), len(tris))), None)
    f = fields.get(field) if field else None
    tl = trajectories(run) if lines and len(springs) else []
    # stubs (a line whose extent is under a tenth of the net's, however long its zig-zag) are where
    # the stress is isotropic to within trace_lines' threshold but for noise: not drawn
    ext = float(np.ptp(run.nodes, axis=0).max()) or 1.0
    tl = [
        [L for L in fam if len(L) > 2 and np.linalg.norm(np.ptp(np.asarray(L), axis=0)) > 0.1 * ext]
        for fam in tl
    ]
    drawn = [k for k, fam in enumerate(tl) if fam]
    title = f"{run.scene.name} ({run.scene.figure})"
    if field:
        title += f": colour = {FIELDS[field][0]}"
    if drawn:
        title += "; lines = principal-stress trajectories"
    elif tl:
        title += (
            "; no principal-stress trajectory longer than a tenth of the net: the directions are "
            "undefined (isotropic stress) or change from triangle to triangle"
        )
    view = run.scene.view
    before = run.setup.net.nodes if view.get("before") and run.setup.net is not None else None
    return _pic(
        path,
        run.nodes,
        springs if len(springs) < 20000 else None,
        tris,
        f,
        label(field) if field else "",
        tl,
        title=title,
        line_labels=("$\\sigma_I$ trajectories", "$\\sigma_{II}$ trajectories"),
        elev=view.get("elev", 25.0),
        azim=view.get("azim", -60.0),
        before=before,
        field_on="node" if field in run.fields.get("node", {}) else "cell",
    )
