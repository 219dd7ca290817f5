"""Assemble one relaxation driver per scene from the element groups it uses.

A scene's driver is Python source generated from the net's ``features`` (springs,
triangle-stress, own-weight-stress, weight, pressure): only the kernels for those groups are
imported and called, so a springs-only net compiles no triangle, pressure or weight code.
The source is written once to a cache directory (``$WEINGARTEN_KERNEL_DIR``, default
``~/.cache/weingarten/kernels``) under a name derived from its hash, and imported from there,
so numba's on-disk cache (``cache=True``) works across processes.

The driver (``run``) is dynamic relaxation with kinetic damping (Barnes): leapfrog steps of
dt = 1 with fictitious masses m_i = (dt^2/2) K_i / safety from a Gershgorin bound K_i of the
stiffness at node i; when the kinetic energy falls, the peak is estimated at
x* = x - dt v/2 + dt^2 f/(2m), the velocities are zeroed and the masses recomputed.  With
``kinetic = False`` it is viscous damping v <- (1 - c) v + dt f/m.
"""
from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
from pathlib import Path

FEATURES = ("springs", "triangle-stress", "own-weight-stress", "weight", "pressure")

_IMPORTS = {
    "springs": "from weingarten.kernels.springs import spring_forces, spring_stiffness, spring_max_force",
    "triangles": "from weingarten.kernels.triangles import triangle_stiffness, triangle_max_force",
    "triangle-stress": "from weingarten.kernels.triangles import triangle_stress_forces",
    "own-weight-stress": "from weingarten.kernels.triangles import triangle_stress_forces, own_weight_stress",
    "weight": "from weingarten.kernels.triangles import weight_forces",
    "pressure": "from weingarten.kernels.triangles import pressure_forces",
}

_FORCES = {
    "springs": "    spring_forces(x, si, sj, q, f)",
    "triangle-stress": "    triangle_stress_forces(x, ti, tj, tk, T, f)",
    "own-weight-stress": "    own_weight_stress(x, ti, tj, tk, law[0], law[1], law[2], T)\n"
                         "    triangle_stress_forces(x, ti, tj, tk, T, f)",
    "weight": "    weight_forces(x, ti, tj, tk, w, f)",
    "pressure": "    pressure_forces(x, ti, tj, tk, p, f)",
}

ARGS = "si, sj, q, ti, tj, tk, T, w, p, law, loads"

_TEMPLATE = '''"""Generated relaxation driver for features {features}. DO NOT EDIT (weingarten.kernels.assemble)."""
import numpy as np

from weingarten._numba import jit
{imports}

FEATURES = {features!r}


@jit
def forces(x, f, {args}):
    for a in range(f.shape[0]):
        f[a] = loads[a]
{forces}


@jit
def masses(x, m, dt, safety, {args}):
    kd = np.zeros(m.shape[0])
{stiffness}
    for i in range(m.shape[0]):
        m[i] = 0.5 * dt * dt * kd[i] * safety if kd[i] > 0.0 else 1.0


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
def residual(f, free):
    """Largest out-of-balance force (N) at a node, over its free coordinates, and that node."""
    res = 0.0
    worst = 0
    for i in range(f.shape[0] // 3):
        s = 0.0
        for c in range(3):
            if free[3 * i + c]:
                s += f[3 * i + c] * f[3 * i + c]
        if s > res:
            res = s
            worst = i
    return np.sqrt(res), worst


@jit
def run(x, v, f, m, free, dt, safety, n_iter, tol_abs, ke_prev, restart, kinetic, c_visc,
        hist_res, hist_ke, {args}):
    """Up to n_iter steps. Returns (iterations done, status, residual, worst node, ke_prev, restart, resets).

    status: 0 chunk finished, 1 converged, 2 non-finite force or position."""
    n3 = x.shape[0]
    status = 0
    res = 0.0
    worst = 0
    done = 0
    resets = 0
    for it in range(n_iter):
        forces(x, f, {args})
        res, worst = residual(f, free)
        hist_res[it] = res
        done = it + 1
        if not np.isfinite(res):
            status = 2
            break
        if res <= tol_abs:
            hist_ke[it] = ke_prev
            status = 1
            break
        ke = 0.0
        if kinetic:
            h = 0.5 if restart else 1.0
            restart = False
            for a in range(n3):
                if free[a]:
                    va = v[a] + h * dt * f[a] / m[a // 3]
                    v[a] = va
                    ke += 0.5 * m[a // 3] * va * va
            if ke < ke_prev:
                for a in range(n3):
                    if free[a]:
                        x[a] += -0.5 * dt * v[a] + 0.5 * dt * dt * f[a] / m[a // 3]
                        v[a] = 0.0
                hist_ke[it] = ke
                ke_prev = 0.0
                restart = True
                resets += 1
                masses(x, m, dt, safety, {args})
                continue
            ke_prev = ke
        else:
            for a in range(n3):
                if free[a]:
                    va = (1.0 - c_visc) * v[a] + dt * f[a] / m[a // 3]
                    v[a] = va
                    ke += 0.5 * m[a // 3] * va * va
        for a in range(n3):
            if free[a]:
                x[a] += dt * v[a]
        hist_ke[it] = ke
        if not np.isfinite(ke):
            status = 2
            break
    return done, status, res, worst, ke_prev, restart, resets
'''


def source(features) -> str:
    unknown = set(features) - set(FEATURES)
    if unknown:
        raise ValueError(f"unknown element groups {sorted(unknown)}")
    features = tuple(f for f in FEATURES if f in features)
    tri = any(f in features for f in ("triangle-stress", "own-weight-stress", "weight", "pressure"))
    imports = [_IMPORTS[f] for f in features]
    if tri:
        imports.append(_IMPORTS["triangles"])
    forces = [_FORCES[f] for f in features] or ["    pass"]
    stiff, maxf = [], []
    if "springs" in features:
        stiff.append("    spring_stiffness(si, sj, q, kd)")
        maxf.append("    mf = max(mf, spring_max_force(x, si, sj, q))")
    if tri:
        stiff.append("    triangle_stiffness(x, ti, tj, tk, T, w, p, kd)")
        maxf.append("    mf = max(mf, triangle_max_force(x, ti, tj, tk, T, w, p))")
    return _TEMPLATE.format(features=features, imports="\n".join(sorted(set(imports))), args=ARGS,
                            forces="\n".join(forces), stiffness="\n".join(stiff) or "    pass",
                            maxforce="\n".join(maxf) or "    pass")


def kernel_dir() -> Path:
    d = Path(os.environ.get("WEINGARTEN_KERNEL_DIR", Path.home() / ".cache" / "weingarten" / "kernels"))
    d.mkdir(parents=True, exist_ok=True)
    return d


_LOADED: dict[str, object] = {}


def driver(features):
    """The compiled-on-demand driver module for these features (cached in memory and on disk)."""
    src = source(features)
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
