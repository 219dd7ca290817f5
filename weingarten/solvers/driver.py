"""One relaxation driver per scene, generated from the element groups it uses.

A scene's driver is Python source generated from the net's ``features``: each element group
present (:mod:`weingarten.elements`) contributes its driver snippets (force, stiffness,
largest-force, projection, correction and multiplier-update lines) and its arguments
(``Group.ARGS``), so a springs-only net compiles no triangle, pressure or weight code.  The argument
list is derived from the groups, never written twice: ``pack(net)`` returns the arrays in the order
of ``arg_names(features)``.  The source is written once to a cache directory
(``$WEINGARTEN_KERNEL_DIR``, default ``~/.cache/weingarten/kernels``) under a name derived from its
hash, and imported from there, so numba's on-disk cache (``cache=True``) works across processes.

The driver (``run``) is dynamic relaxation with kinetic damping (Barnes): leapfrog steps of
dt = 1 with fictitious masses m_i = (dt^2/2) K_i safety from a bound K_i of the stiffness at node i
(the elements' sum: half a spring's Gershgorin row sum, a triangle's eigenvalue bound), so that
dt^2 lambda_max(M^-1 K) <= 4 / safety (held against the exact Jacobians in
tests/elements/test_base.py); when the kinetic energy falls, the peak is estimated at
x* = x - 1.5 dt v + dt^2 f/(2m) (Barnes), the velocities are zeroed and the masses recomputed.
With ``kinetic = False`` it is viscous damping v <- (1 - c) v + dt f/m.

Examples
--------
>>> from weingarten.solvers.driver import arg_names
>>> arg_names(("springs", "loads"))
('si', 'sj', 'q', 'loads')
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
from pathlib import Path

from weingarten.elements import FEATURE_OWNER, FEATURES, GROUPS
from weingarten.elements.base import Snippets

_TEMPLATE = '''"""Generated relaxation driver for features {features}.

DO NOT EDIT: written by weingarten.solvers.driver from the element groups' snippets.
"""
import numpy as np

from weingarten._numba import jit
{imports}

FEATURES = {features!r}


@jit
def forces(x, f, {args}):
{init}
{forces}


@jit{masses_inline}
def masses(x, m, im, free, dt, safety, {args}):
    """Nodal masses m_i = (dt^2/2) K_i safety from the stiffness bound K_i; im = free / m per
    coordinate."""
    kd = np.zeros(m.shape[0])
{stiffness}
    for i in range(m.shape[0]):
        m[i] = 0.5 * dt * dt * kd[i] * safety if kd[i] > 0.0 else 1.0
        for c in range(3):
            im[3 * i + c] = free[3 * i + c] / m[i]


@jit
def max_member_force(x, {args}):
    mf = 0.0
{maxforce}
    for i in range(loads.shape[0] // 3):
        s = np.sqrt(loads[3 * i] ** 2 + loads[3 * i + 1] ** 2 + loads[3 * i + 2] ** 2)
        if s > mf:
            mf = s
    return mf


@jit
def run(x, v, f, m, im, free, dt, safety, n_iter, tol_abs, tol_len, ke_prev, restart, kinetic,
        c_visc, hist_res, hist_ke, {args}):
    """Up to n_iter steps. Returns (iterations done, status, residual, worst node, ke_prev, restart,
    resets, outer multiplier updates, the step of the last one or -1).  hist_res[k] is the residual
    of the state after k steps of this call (measured before step k + 1 moves it).

    One pass over the nodes per step computes the residual (largest |f| over free coordinates at a
    node), the new velocities, the kinetic energy and the new positions; on convergence that step is
    undone, on a kinetic-energy peak Barnes' correction x* = x - 1.5 dt v + dt^2 f/(2m) is applied.
    status: 0 chunk finished, 1 converged, 2 non-finite force or position."""
    n = m.shape[0]
    status = 0
    res = 0.0
    worst = 0
    done = 0
    resets = 0
    damp = 1.0 if kinetic else 1.0 - c_visc
    outer = 0
    last_outer = -1
    for it in range(n_iter):
        forces(x, f, {args})
{project}
        h = 0.5 if (restart and kinetic) else 1.0
        restart = False
        res2 = 0.0
        worst = 0
        ke = 0.0
        for i in range(n):
            s = 0.0
            kv = 0.0
            for c in range(3):
                a = 3 * i + c
                ia = im[a]                  # free[a] / m_i: zero at held coordinates
                fa = f[a] if ia > 0.0 else 0.0
                s += fa * fa
                va = damp * v[a] + h * dt * fa * ia
                v[a] = va
                kv += va * va
                x[a] += dt * va
            ke += 0.5 * m[i] * kv
            if not (s <= res2):            # also takes a NaN, so that a non-finite force is seen
                res2 = s
                worst = i
        res = np.sqrt(res2)
        hist_res[it] = res
        hist_ke[it] = ke
        done = it + 1
        if not (np.isfinite(res) and np.isfinite(ke)):
            status = 2
            break
        if res <= tol_abs:
            ok = True
{check}
            if ok:
                for a in range(x.shape[0]):
                    x[a] -= dt * v[a]      # undo the step: x is where the residual was measured
                status = 1
                break
        if kinetic and ke < ke_prev:
            for a in range(x.shape[0]):
                x[a] += -1.5 * dt * v[a] + 0.5 * dt * dt * f[a] * im[a]
                v[a] = 0.0
            ke_prev = 0.0
            restart = True
            resets += 1
            masses(x, m, im, free, dt, safety, {args})
        else:
            ke_prev = ke
{correct}
    return done, status, res, worst, ke_prev, restart, resets, outer, last_outer
'''


def groups_of(features) -> list:
    """Return the group classes that contribute code for these features, in driver order.

    Parameters
    ----------
    features : iterable of str
        Feature names (``Net.features``; any order).

    Returns
    -------
    list of type
        The element group classes owning the features, in the order of
        :data:`weingarten.elements.GROUPS` (the driver order).

    Raises
    ------
    ValueError
        When a feature is not one of :data:`weingarten.elements.FEATURES`.

    Examples
    --------
    >>> from weingarten.solvers.driver import groups_of
    >>> [cls.NAME for cls in groups_of(("loads", "springs"))]
    ['springs']
    >>> groups_of(("spring",))
    Traceback (most recent call last):
    ...
    ValueError: unknown element groups ['spring']
    """
    unknown = set(features) - set(FEATURES)
    if unknown:
        raise ValueError(f"unknown element groups {sorted(unknown)}")
    names = {FEATURE_OWNER[f] for f in features if f in FEATURE_OWNER}
    return [cls for name, cls in GROUPS.items() if name in names]


def arg_names(features) -> tuple:
    """Return the driver's element arguments: each group's ARGS in driver order, then the loads.

    Parameters
    ----------
    features : iterable of str
        Feature names (``Net.features``).

    Returns
    -------
    tuple of str
        The argument names: the ``ARGS`` of each contributing group (:func:`groups_of`), then
        'loads'.

    Raises
    ------
    ValueError
        When two element groups use the same argument name, or a feature is unknown.

    Examples
    --------
    >>> from weingarten.solvers.driver import arg_names
    >>> arg_names(("loads", "springs"))
    ('si', 'sj', 'q', 'loads')
    """
    names = tuple(a for cls in groups_of(features) for a in cls.ARGS) + ("loads",)
    if len(set(names)) != len(names):
        raise ValueError(f"two element groups use the same driver argument name: {names}")
    return names


def pack(net, features=None) -> dict:
    """Return the driver's arguments of ``net`` by name, in the order of ``arg_names``.

    Each contributing group's ``pack()`` supplies its arrays; the loads are flattened to (3n,).
    Dicts keep their order, so ``tuple(pack(net).values())`` is the driver's argument tuple.

    Parameters
    ----------
    net : weingarten.Net
        The net.
    features : iterable of str, optional
        The features to pack for (default ``net.features``).

    Returns
    -------
    dict of str to numpy.ndarray
        The arrays by argument name, in the order of :func:`arg_names`.

    Raises
    ------
    ValueError
        When a group's ``pack()`` returns other names than its ``ARGS``, or a feature is unknown.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.solvers.driver import pack
    >>> net = wg.Net([[0, 0, 0], [1, 0, 0], [2, 0, 0]], springs=[[0, 1], [1, 2]], q=[1.0, 2.0])
    >>> {name: a.tolist() for name, a in pack(net).items() if name != "loads"}
    {'si': [0, 1], 'sj': [1, 2], 'q': [1.0, 2.0]}
    """
    features = net.features if features is None else features
    out = {}
    for cls in groups_of(features):
        packed = net.groups[cls.NAME].pack()
        if set(packed) != set(cls.ARGS):
            raise ValueError(
                f"group {cls.NAME}: pack() returned "
                f"{sorted(packed)}, its ARGS are {sorted(cls.ARGS)}"
            )
        out.update((a, packed[a]) for a in cls.ARGS)
    out["loads"] = net.loads.reshape(-1)
    return out


def source(features) -> str:
    """Return the Python source of the relaxation driver for these features.

    The module template is filled with the contributing groups' snippets (:func:`groups_of`) and the
    argument list (:func:`arg_names`); the features are taken in the order of
    :data:`weingarten.elements.FEATURES`.  The module defines ``forces``, ``masses``,
    ``max_member_force`` and ``run`` (module docstring).

    Parameters
    ----------
    features : iterable of str
        Feature names (``Net.features``; any order).

    Returns
    -------
    str
        The source of the driver module.

    Raises
    ------
    ValueError
        As :func:`groups_of` and :func:`arg_names` raise.

    Examples
    --------
    >>> from weingarten.solvers.driver import source
    >>> src = source(("loads", "springs"))
    >>> "FEATURES = ('springs', 'loads')" in src, "def run(" in src
    (True, True)
    """
    features = tuple(f for f in FEATURES if f in features)
    classes = groups_of(features)
    sn = Snippets()
    for cls in classes:
        part = cls.snippets(features)
        for slot in vars(sn):
            getattr(sn, slot).extend(getattr(part, slot))
    args = ", ".join(arg_names(features))
    init = (
        "    for a in range(f.shape[0]):\n        f[a] = loads[a]"
        if "loads" in features
        else "    f[:] = 0.0"
    )
    if sn.outer:
        check = "\n".join(sn.outer) + (
            "\n            if not ok:\n                outer += 1\n                last_outer = "
            "it\n"
            f"                masses(x, m, im, free, dt, safety, {args})"
        )
    else:
        check = "            pass"
    # masses is called inside run's loop (at each kinetic-energy peak).  LLVM inlines it when it
    # takes many arguments (its cost model credits each) and leaves a call when it takes few --
    # which made a springs-only net's loop about 5 % slower (benchmarks/bench_revisions.py); so it
    # is inlined at numba's level instead, which numba 0.68 can do up to 30 arguments (beyond, its
    # inliner fails and LLVM inlines it anyway)
    n_masses_args = 6 + len(arg_names(features))
    masses_inline = '(inline="always")' if n_masses_args <= 30 else ""
    return _TEMPLATE.format(
        features=features,
        imports="\n".join(sorted(set(sn.imports))),
        args=args,
        init=init,
        masses_inline=masses_inline,
        project="\n".join(sn.project) or "        pass",
        correct="\n".join(sn.correct) or "        pass",
        check=check,
        forces="\n".join(sn.forces) or "    pass",
        stiffness="\n".join(sn.stiffness) or "    pass",
        maxforce="\n".join(sn.maxforce) or "    pass",
    )


def kernel_dir() -> Path:
    """Return the directory of the generated drivers' source, creating it where it is missing.

    Returns
    -------
    pathlib.Path
        ``$WEINGARTEN_KERNEL_DIR`` when set, else ``~/.cache/weingarten/kernels``.

    Examples
    --------
    >>> from weingarten.solvers.driver import kernel_dir
    >>> kernel_dir().is_dir()
    True
    """
    d = Path(
        os.environ.get("WEINGARTEN_KERNEL_DIR", Path.home() / ".cache" / "weingarten" / "kernels")
    )
    d.mkdir(parents=True, exist_ok=True)
    return d


_LOADED: dict[str, object] = {}


_BY_FEATURES: dict[tuple, object] = {}


def driver(features):
    """Return the compiled-on-demand driver module for these features.

    The module is cached in memory (by the features as given) and on disk: its source
    (:func:`source`) is written to :func:`kernel_dir` under a name derived from its hash and
    imported from there; numba compiles its functions on their first call (cached on disk too).

    Parameters
    ----------
    features : iterable of str
        Feature names (``Net.features``).

    Returns
    -------
    module
        The driver module: ``FEATURES``, and the numba functions ``forces(x, f, *args)``,
        ``masses(x, m, im, free, dt, safety, *args)``, ``max_member_force(x, *args)`` and ``run``
        (the relaxation's chunk of iterations), ``args`` those of :func:`pack`.

    Raises
    ------
    ValueError
        As :func:`source` raises.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.solvers.driver import driver, pack
    >>> net = wg.Net([[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]],
    ...              q=[1.0, 1.0], loads=[[0, 0, 0], [0, 0, -1], [0, 0, 0]]).fix([0, 2])
    >>> drv = driver(net.features)
    >>> drv.FEATURES
    ('springs', 'loads')
    >>> round(drv.max_member_force(net.nodes.reshape(-1), *pack(net).values()), 6)
    1.783255
    """
    key = tuple(features)
    if key in _BY_FEATURES:
        return _BY_FEATURES[key]
    _BY_FEATURES[key] = mod = _driver(source(features))
    return mod


def _driver(src):
    h = hashlib.sha256(src.encode()).hexdigest()[:16]
    if h in _LOADED:
        return _LOADED[h]
    name = f"weingarten_driver_{h}"
    path = kernel_dir() / f"{name}.py"
    if not path.exists() or path.read_text() != src:
        tmp = path.with_suffix(f".tmp{os.getpid()}")
        tmp.write_text(src)
        tmp.replace(path)
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    _LOADED[h] = mod
    return mod
