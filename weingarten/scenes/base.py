"""The scene machinery: parameters, checks, setups, the registry and a scene's run.

Also a run's fields, output files and pictures: :func:`standard_fields`, :func:`write`,
:func:`trajectories` and :func:`picture`.
"""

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
    """A scene parameter: its default (which also gives its kind) and what it means.

    Attributes
    ----------
    default : float or int or str or bool
        The default value; its type is the parameter's kind (``--set name=value`` is parsed to it).
    doc : str
        What the parameter is, with its unit.

    Examples
    --------
    >>> from weingarten.scenes import Param
    >>> n = Param(31, "grid nodes across the diameter")
    >>> n.default, n.parse("41")
    (31, 41)
    """

    default: float | int | str
    doc: str

    def parse(self, text):
        """Return a value given as text, converted to the kind of the default.

        A bool default accepts 1, true, yes and 0, false, no (any case); an int, a float or a str
        default converts the text with ``int``, ``float`` or ``str``.

        Parameters
        ----------
        text : str
            The value as given (``--set name=value``).

        Returns
        -------
        bool or int or float or str
            The value, of the default's type.

        Raises
        ------
        ValueError
            When the text is not a value of that kind.

        Examples
        --------
        >>> from weingarten.scenes import Param
        >>> Param(0.3, "saddle height (m)").parse("0.5")
        0.5
        >>> Param(True, "a switch").parse("No")
        False
        >>> Param(31, "grid nodes").parse("many")
        Traceback (most recent call last):
        ...
        ValueError: invalid literal for int() with base 10: 'many'
        """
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
    """One measured check of a scene: a value held to a limit, and the oracle it is held to.

    ``ok`` is set on construction: a finite value within the limit.

    Attributes
    ----------
    name : str
        What is measured (``"|x - exact discrete| / size"``).
    value : float
        The measured value.
    limit : float or tuple of float
        The limit, or ``(lo, hi)`` for ``kind='range'``.
    oracle : str
        The closed form, claim or reference the value is held to.
    kind : {'max', 'min', 'range'}, default 'max'
        'max': value <= limit; 'min': value >= limit (a value that must be large, e.g. that a test
        is not vacuous); 'range': lo <= value <= hi.
    ok : bool
        Whether the check passes (not an argument: computed from the others).

    Examples
    --------
    >>> from weingarten.scenes import Check
    >>> Check("max |x - exact| / size", 3e-11, 1e-8, "the exact discrete solution").ok
    True
    >>> Check("sag / a", 2e-4, 1e-3, "the film does hang", kind="min").ok
    False
    >>> Check("ratio", 0.5, (0.4, 0.6), "a band", kind="range").ok
    True
    >>> Check("error", float("nan"), 1.0, "a failed measurement").ok
    False
    """

    name: str
    value: float
    limit: float
    oracle: str
    kind: str = "max"  # 'max': value <= limit; 'min': value >= limit; 'range': limit = (lo, hi)
    ok: bool = field(init=False)

    def __post_init__(self):
        """Set ``ok``: the value is finite and within the limit of its kind."""
        v = float(self.value)
        if self.kind == "max":
            self.ok = bool(np.isfinite(v) and v <= self.limit)
        elif self.kind == "min":
            self.ok = bool(np.isfinite(v) and v >= self.limit)
        else:
            lo, hi = self.limit
            self.ok = bool(np.isfinite(v) and lo <= v <= hi)

    def as_dict(self):
        """Return the check as a JSON-ready dict.

        Returns
        -------
        dict
            ``name``, ``value`` (float), ``limit`` (a list for a range), ``kind``, ``ok`` and
            ``oracle``.

        Examples
        --------
        >>> from weingarten.scenes import Check
        >>> Check("ratio", 0.5, (0.4, 0.6), "a band", kind="range").as_dict()
        {'name': 'ratio', 'value': 0.5, 'limit': [0.4, 0.6], 'kind': 'range', 'ok': True,
         'oracle': 'a band'}
        """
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
    """What a scene's build returns: the net to relax and what its oracle needs.

    Attributes
    ----------
    net : Net or None
        The net to relax; None for a scene that needs no relaxation (built from the closed forms).
    mesh : Mesh
        The generated mesh (nodes, edges, triangles, quads, boundary, parameter coordinates).
    data : dict
        What the check needs: exact solutions, parameter steps, ...; its ``relax_options`` (a dict),
        when present, are passed to the relaxation.

    Examples
    --------
    >>> from weingarten.gallery.nets import quad_grid
    >>> from weingarten.scenes import Setup
    >>> m = quad_grid(3, 3)
    >>> s = Setup(m.spring_net(1.0).fix(m.boundary), m, {"h": 1.0})
    >>> s.net.n_nodes, s.data
    (9, {'h': 1.0})
    """

    net: Net | None
    mesh: Mesh
    data: dict = field(default_factory=dict)


def _data_h(run) -> float:
    return float(run.setup.data["h"])


@dataclass(frozen=True)
class Refinement:
    """A scene's refinement study (the report's section 4).

    The parameter refined and its values (quick and full), the check whose value is the error, the
    theoretical order, the scene's other parameters at each level, and the scene's mesh-size rule
    h(run).

    Attributes
    ----------
    param : str
        The parameter refined.
    quick, full : tuple
        Its values in the quick report and in the full one.
    check : str
        The name of the :class:`Check` whose value is the error.
    theory : float or None, default 2.0
        The theoretical order of convergence (None: none is claimed).
    level : callable or None, default None
        value -> the scene's parameters at that level (a dict); None: ``{param: value}``.
    mesh_size : callable
        SceneRun -> the mesh size h; by default ``run.setup.data["h"]``.

    Examples
    --------
    >>> from weingarten import scenes
    >>> ref = scenes.get("catenoid").refinement
    >>> ref.param, ref.quick, ref.theory
    ('n_around', (24, 48), 2.0)
    """

    param: str
    quick: tuple
    full: tuple
    check: str
    theory: float | None = 2.0
    level: Callable | None = None  # value -> the scene's parameters at that level ({param: value})
    mesh_size: Callable = _data_h  # SceneRun -> h

    def params(self, value) -> dict:
        """Return the scene's parameters at one level of the study.

        Parameters
        ----------
        value : int or float
            The refined parameter's value.

        Returns
        -------
        dict
            The parameter overrides: ``level(value)``, or ``{param: value}`` without a level rule.

        Examples
        --------
        >>> from weingarten.scenes import Refinement
        >>> Refinement("rings", (4, 8), (4, 8, 16), "error").params(8)
        {'rings': 8}
        >>> grow = Refinement("n", (24,), (24,), "error", level=lambda v: {"n": v, "m": v // 3 + 1})
        >>> grow.params(24)
        {'n': 24, 'm': 9}
        """
        return self.level(value) if self.level else {self.param: value}


@dataclass
class Scene:
    """A scene: the figure (or special case) of the paper it reproduces, its build and its check.

    Attributes
    ----------
    name : str
        The registry's name (``weingarten relax NAME``).
    figure : str
        The figure or special case reproduced.
    summary : str
        One line on what is built and what it relaxes to.
    params : dict
        {name: :class:`Param`}: the parameters (``--set name=value``).
    build : callable
        params (a dict) -> :class:`Setup`.
    check : callable
        (setup, result, params) -> (checks, fields): a list of :class:`Check` and
        ``{"node": {...}, "cell": {...}}`` of per-node and per-cell arrays (named in
        weingarten.fields.FIELDS).
    relax_options : dict
        Keyword arguments of the relaxation (``tol``, ...).
    oracle : str, default ''
        The closed forms the scene is held to, in short.
    refinement : Refinement or None, default None
        Its refinement study, if any.
    view : dict
        How the picture matches the paper's figure: ``elev``, ``azim`` (degrees) of the axonometric
        view; ``before=True`` adds the net as built, in plan (Figure 12: "before and after
        relaxation").

    Examples
    --------
    >>> from weingarten import scenes
    >>> sc = scenes.get("cable-net")
    >>> sc.figure, sc.relax_options, sorted(sc.params)[:3]
    ('Figure 17', {'tol': 1e-12}, ['a', 'c', 'load'])
    """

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
        """Return the scene's parameters: the defaults, updated by the overrides.

        A text value is parsed by :meth:`Param.parse`, any other converted by the default's type.

        Parameters
        ----------
        overrides : dict or None, default None
            {name: value} of the parameters to change.

        Returns
        -------
        dict
            {name: value} of every parameter, in the order of ``params``.

        Raises
        ------
        ValueError
            For a name the scene has no parameter of (naming the closest one and all of them), or a
            value that is not of the parameter's kind.

        Examples
        --------
        >>> from weingarten import scenes
        >>> sc = scenes.get("catenoid")
        >>> p = sc.resolve({"n_around": "12", "q": 2})
        >>> p["n_around"], p["n_along"], p["q"]
        (12, 17, 2.0)
        >>> sc.resolve({"n_aroud": 12})
        Traceback (most recent call last):
        ...
        ValueError: scene 'catenoid' has no parameter 'n_aroud' (did you mean 'n_around'?); it has:
        U, V, W, theta2_max, n_around, n_along, q
        """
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
    """A scene built, relaxed and measured (what :func:`run` returns).

    Attributes
    ----------
    scene : Scene
        The scene.
    params : dict
        Its parameters, resolved.
    setup : Setup
        What its build returned.
    result : Result or None
        The relaxation's result (None for a scene without a relaxation).
    checks : list of Check
        The measured checks.
    fields : dict
        ``{"node": {name: array}, "cell": {name: array}}``: the scene's own fields.
    seconds : float
        Wall time of build, relaxation and check (s).

    Examples
    --------
    >>> from weingarten import scenes
    >>> run = scenes.run("catenoid", n_around=6, n_along=4)
    >>> run.ok, run.result.converged, len(run.checks)
    (True, True, 5)
    """

    scene: Scene
    params: dict
    setup: Setup
    result: object
    checks: list
    fields: dict
    seconds: float

    @property
    def ok(self) -> bool:
        """Whether every check passes and the relaxation (if any) converged.

        Returns
        -------
        bool
            True when all checks are ok and the result is None or converged.

        Examples
        --------
        >>> from weingarten import scenes
        >>> scenes.run("tchebychev-diagonals", n=5).ok  # no relaxation: the checks alone
        True
        """
        return all(c.ok for c in self.checks) and (self.result is None or self.result.converged)

    @property
    def nodes(self):
        """The relaxed positions, or the mesh's for a scene without a relaxation.

        Returns
        -------
        numpy.ndarray, shape (n, 3)
            The positions (m).

        Examples
        --------
        >>> from weingarten import scenes
        >>> scenes.run("catenoid", n_around=6, n_along=4).nodes.shape
        (24, 3)
        """
        return self.result.nodes if self.result is not None else self.setup.mesh.nodes

    def table(self) -> str:
        """Return the run as a text table: the scene and its parameters, the relaxation, the checks.

        Returns
        -------
        str
            One line naming the scene, its figure and parameters; the result's summary (when
            relaxed); one line per check: ok or FAIL, name, value, limit and oracle.

        Examples
        --------
        >>> from weingarten import scenes
        >>> run = scenes.run("catenoid", n_around=6, n_along=4)
        >>> lines = run.table().splitlines()
        >>> print(lines[0])
        scene catenoid (radial solution of (8), catenoid (W = 0, U = V)) U=1.0, V=1.0, W=0.0,
        theta2_max=1.0, n_around=6, n_along=4, q=1.0
        >>> len(lines), lines[2].split()[:2]
        (7, ['ok', '|x'])
        """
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
        """Return the run as a JSON-ready dict (the checks and the relaxation's summary).

        Returns
        -------
        dict
            ``scene``, ``figure``, ``params``, ``ok``, ``seconds``, ``checks`` (each
            :meth:`Check.as_dict`) and, when relaxed, ``relax``: ``converged``, ``reason``,
            ``iterations``, ``seconds``, ``residual``, ``worst_node``.

        Examples
        --------
        >>> from weingarten import scenes
        >>> d = scenes.run("catenoid", n_around=6, n_along=4).as_dict()
        >>> d["scene"], d["ok"], d["relax"]["converged"], len(d["checks"])
        ('catenoid', True, True, 5)
        """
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
    """Add a scene to the registry (each scene module registers its scenes when imported).

    Parameters
    ----------
    scene : Scene
        The scene; its name must be new.

    Returns
    -------
    Scene
        The same scene.

    Raises
    ------
    ValueError
        When a scene of that name is registered already.

    Examples
    --------
    >>> from weingarten import scenes
    >>> demo = scenes.Scene("demo", "none", "a demonstration", {}, None, None)
    >>> scenes.register(demo) is scenes.get("demo")
    True
    >>> scenes.register(demo)
    Traceback (most recent call last):
    ...
    ValueError: scene 'demo' registered twice
    >>> del scenes.REGISTRY["demo"]
    """
    if scene.name in REGISTRY:
        raise ValueError(f"scene {scene.name!r} registered twice")
    REGISTRY[scene.name] = scene
    return scene


def get(name: str) -> Scene:
    """Return a registered scene by name.

    Parameters
    ----------
    name : str
        The scene's name (:func:`names`).

    Returns
    -------
    Scene
        The scene.

    Raises
    ------
    ValueError
        For an unknown name (the message lists the scenes).

    Examples
    --------
    >>> from weingarten import scenes
    >>> scenes.get("gabriel").figure
    'Figure 12'
    >>> scenes.get("gabriels")
    Traceback (most recent call last):
    ...
    ValueError: unknown scene 'gabriels'; the scenes are: ...
    """
    if name not in REGISTRY:
        raise ValueError(f"unknown scene {name!r}; the scenes are: {', '.join(sorted(REGISTRY))}")
    return REGISTRY[name]


def names() -> list[str]:
    """Return the registered scenes' names, in the registry's order.

    Returns
    -------
    list of str
        The names.

    Examples
    --------
    >>> from weingarten import scenes
    >>> scenes.names()[:4]
    ['cable-net', 'catenoid', 'cone', 'rhombi']
    """
    return list(REGISTRY)


def run(name: str, relax_options: dict | None = None, **overrides) -> SceneRun:
    """Build, relax and measure one scene.

    The relaxation's options are the scene's ``relax_options``, updated by ``relax_options`` and
    then by the setup's own (``setup.data["relax_options"]``); a scene whose setup has no net is
    not relaxed.

    Parameters
    ----------
    name : str
        The scene's name.
    relax_options : dict or None, default None
        Keyword arguments of :func:`weingarten.solvers.relax.relax` on top of the scene's.
    **overrides
        Scene parameters (see ``get(name).params``).

    Returns
    -------
    SceneRun
        The parameters, setup, result, checks, fields and wall time.

    Raises
    ------
    ValueError
        For an unknown scene or parameter, a value of the wrong kind, or a field of the scene's
        check that weingarten.fields.FIELDS does not describe (a picture's colour bar and an output
        file need what the field is and its unit); a scene's build may raise its own.

    Examples
    --------
    >>> from weingarten import scenes
    >>> run = scenes.run("cable-net", n=5, relax_options={"tol": 1e-10})
    >>> run.ok, run.result.converged, run.nodes.shape
    (True, True, (9, 3))
    """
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
    """Return the observed order of convergence: the slope of log err against log h.

    A least-squares fit over all the points.

    Parameters
    ----------
    h : array_like, shape (k,)
        The mesh sizes (positive).
    err : array_like, shape (k,)
        The errors at them (positive).

    Returns
    -------
    float
        The slope.

    Examples
    --------
    >>> from weingarten.scenes import observed_order
    >>> round(observed_order([0.1, 0.05, 0.025], [3e-2, 7.5e-3, 1.875e-3]), 6)
    2.0
    """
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
    """Return the measured fields every scene's output files carry.

    Per node: the residual (when relaxed), H and K (quadric fit); per triangle: the principal
    stresses sigma_I >= sigma_II, M and P of the homogenised stress (springs plus film), when the
    net has springs or (relaxed) film triangles.  A net without triangles gets the residual only.

    Parameters
    ----------
    run : SceneRun
        The scene run.

    Returns
    -------
    dict
        ``{"node": {name: (n,)}, "cell": {name: (t,)}}``: residual (N), H (1/m), K (1/m^2);
        sigma_I, sigma_II, M (N/m) and P (N^2/m^2).

    Examples
    --------
    >>> from weingarten import scenes
    >>> f = scenes.standard_fields(scenes.run("catenoid", n_around=6, n_along=4))
    >>> sorted(f["node"]), sorted(f["cell"])
    (['H', 'K', 'residual'], ['M', 'P', 'sigma_I', 'sigma_II'])
    """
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
    """Write a scene run to path (.json, .obj, .vtu).

    The relaxed nodes, the elements, the standard measured fields (residual, H, K, principal
    stresses, M, P) and the scene's own fields (its cell fields only where they are per triangle);
    when relaxed, the members' forces, lengths and q on the line cells.  A .json also holds the
    result object and the run's :meth:`SceneRun.as_dict` under ``scene``.

    Parameters
    ----------
    run : SceneRun
        The scene run.
    path : str or pathlib.Path
        The file; its suffix picks the format.

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    ValueError
        For a suffix other than .json, .obj and .vtu.

    Examples
    --------
    >>> import json, tempfile
    >>> from pathlib import Path
    >>> from weingarten import scenes
    >>> run = scenes.run("catenoid", n_around=6, n_along=4)
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     out = scenes.write(run, Path(tmp) / "catenoid.json")
    ...     doc = json.loads(out.read_text())
    >>> doc["scene"]["scene"], len(doc["nodes"])
    ('catenoid', 24)
    """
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
    """Return k indices of points C (t, 3) spread over them.

    Greedy farthest-point sampling from the point nearest the centroid.
    """
    k = min(k, len(C))
    chosen = [int(np.argmin(np.linalg.norm(C - C.mean(axis=0), axis=1)))]
    d = np.linalg.norm(C - C[chosen[0]], axis=1)
    for _ in range(k - 1):
        i = int(np.argmax(d))
        chosen.append(i)
        d = np.minimum(d, np.linalg.norm(C - C[i], axis=1))
    return np.array(chosen)


def trajectories(run: SceneRun, n_seeds: int = 16, families=(0, 1)):
    """Return the principal-stress trajectories of the homogenised stress of each triangle.

    The stress is that of the springs plus the film; for each family (0 the major principal
    direction sigma_I, 1 the minor sigma_II) a list of polylines traced from n_seeds triangles
    spread evenly over the net (farthest-point sampling of the centroids).  A line stops where the
    stress is nearly isotropic (no principal directions): where (sigma_I - sigma_II) over the
    largest |principal stress| falls below trace_lines' threshold.

    Parameters
    ----------
    run : SceneRun
        The scene run.
    n_seeds : int, default 16
        The seed triangles.
    families : tuple of int, default (0, 1)
        The families traced: 0 along sigma_I, 1 along sigma_II.

    Returns
    -------
    list of list
        For each family, its polylines (each a sequence of points (m)); empty lists for a net
        without triangles.

    Examples
    --------
    >>> from weingarten import scenes
    >>> lines = scenes.trajectories(scenes.run("catenoid", n_around=6, n_along=4), n_seeds=4)
    >>> len(lines), [len(fam) for fam in lines]
    (2, [4, 4])
    """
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
    """Draw the relaxed scene and write it (PNG and SVG).

    An axonometric view, a plan and, when shallow, an exaggerated view, coloured by a measured field
    (the scene's first that lives on the nodes or the triangles drawn, unless named) with its unit,
    the principal-stress trajectories over it (those shorter than a tenth of the net's extent are
    not drawn); the view and a plan of the net as built come from the scene's ``view``.

    Parameters
    ----------
    run : SceneRun
        The scene run.
    path : str or pathlib.Path
        The file: .png or .svg, or no suffix for both.
    field : str or None, default None
        The field to colour by (one of the run's ``fields``).
    lines : bool, default True
        Whether to draw the principal-stress trajectories (nets with springs).

    Returns
    -------
    list of pathlib.Path
        The files written.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from weingarten import scenes
    >>> run = scenes.run("catenoid", n_around=6, n_along=4)
    >>> # skipped: matplotlib takes over a second to draw the three views
    >>> with tempfile.TemporaryDirectory() as tmp:  # doctest: +SKIP
    ...     [p.name for p in scenes.picture(run, Path(tmp) / "catenoid.png")]
    ['catenoid.png']
    """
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
