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
x* = x - 1.5 dt v + dt^2 f/(2m) (Barnes), the velocities are zeroed and the masses recomputed.  With
``kinetic = False`` it is viscous damping v <- (1 - c) v + dt f/m.
"""
from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
from pathlib import Path

FEATURES = ("springs", "triangle-stress", "own-weight-stress", "weight", "pressure", "hydrostatic-pressure", "folds",
            "cables", "bars",
            "loads", "slide", "volume")

_IMPORTS = {
    "springs": "from weingarten.kernels.springs import spring_forces, spring_stiffness, spring_max_force",
    "triangles": "from weingarten.kernels.triangles import triangle_stiffness, triangle_max_force",
    "triangle-stress": "from weingarten.kernels.triangles import triangle_stress_forces",
    "own-weight-stress": "from weingarten.kernels.triangles import triangle_stress_forces, own_weight_stress",
    "weight": "from weingarten.kernels.triangles import weight_forces",
    "pressure": "from weingarten.kernels.triangles import pressure_forces",
    "hydrostatic-pressure": "from weingarten.kernels.triangles import pressure_forces, hydrostatic_pressure, "
                            "hydrostatic_stiffness",
    "folds": "from weingarten.kernels.folds import fold_forces, fold_stiffness, fold_max_force",
    "cables": "from weingarten.kernels.cables import cable_forces, cable_stiffness, cable_max_force",
    "bars": "from weingarten.kernels.bars import bar_forces, bar_stiffness, bar_max_force, bar_update, bar_error",
    "slide": "from weingarten.kernels.constraints import slide_project_forces, slide_correct, slide_stiffness",
    "volume": "from weingarten.kernels.constraints import volume_project_forces, volume_correct",
}

_FORCES = {
    "springs": "    spring_forces(x, si, sj, q, f)",
    "triangle-stress": "    triangle_stress_forces(x, ti, tj, tk, T, f)",
    "own-weight-stress": "    own_weight_stress(x, ti, tj, tk, law[0], law[1], law[2], T)\n"
                         "    triangle_stress_forces(x, ti, tj, tk, T, f)",
    "weight": "    weight_forces(x, ti, tj, tk, w, f)",
    "pressure": "    pressure_forces(x, ti, tj, tk, p, f)",
    "hydrostatic-pressure": "    hydrostatic_pressure(x, ti, tj, tk, plaw[0], plaw[1], plaw[2], p)\n"
                            "    pressure_forces(x, ti, tj, tk, p, f)",
    "folds": "    fold_forces(x, fi, fj, fk, fl, S, f)",
    "cables": "    cable_forces(x, ci, cj, Tc, f)",
    "bars": "    bar_forces(x, bi, bj, L0, kb, tb, f)",
}
_PROJECT = {
    "slide": "        slide_project_forces(x, kn, kt, kp, kr, f)",
    "volume": "        vol[1] = volume_project_forces(x, vi, vj, vk, im, g, f)",
}
_CORRECT = {
    "slide": "        slide_correct(x, v, kn, kt, kp)",
    "volume": "        volume_correct(x, v, vi, vj, vk, vol[0], im, g)",
}

ARGS = ("si, sj, q, ti, tj, tk, T, w, p, law, plaw, fi, fj, fk, fl, S, ci, cj, Tc, kn, kt, kp, kr, vi, vj, vk, vol, g, "
        "bi, bj, L0, kb, tb, loads")

_TEMPLATE = '''"""Generated relaxation driver for features {features}. DO NOT EDIT (weingarten.kernels.assemble)."""
import numpy as np

from weingarten._numba import jit
{imports}

FEATURES = {features!r}


@jit
def forces(x, f, {args}):
{init}
{forces}


@jit
def masses(x, m, im, free, dt, safety, {args}):
    """Nodal masses m_i = (dt^2/2) K_i safety from the Gershgorin bound K_i; im = free / m per coordinate."""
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
def run(x, v, f, m, im, free, dt, safety, n_iter, tol_abs, tol_len, ke_prev, restart, kinetic, c_visc,
        hist_res, hist_ke, {args}):
    """Up to n_iter steps. Returns (iterations done, status, residual, worst node, ke_prev, restart, resets,
    outer multiplier updates).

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
            if s > res2:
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
{on_reset}
            masses(x, m, im, free, dt, safety, {args})
        else:
            ke_prev = ke
{correct}
    return done, status, res, worst, ke_prev, restart, resets, outer
'''


def source(features) -> str:
    unknown = set(features) - set(FEATURES)
    if unknown:
        raise ValueError(f"unknown element groups {sorted(unknown)}")
    features = tuple(f for f in FEATURES if f in features)
    tri = any(f in features for f in ("triangle-stress", "own-weight-stress", "weight", "pressure", "hydrostatic-pressure"))
    imports = [_IMPORTS[f] for f in features if f in _IMPORTS]
    if tri:
        imports.append(_IMPORTS["triangles"])
    forces = [_FORCES[f] for f in features if f in _FORCES] or ["    pass"]
    init = ("    for a in range(f.shape[0]):\n        f[a] = loads[a]" if "loads" in features
            else "    f[:] = 0.0")
    stiff, maxf = [], []
    if "springs" in features:
        stiff.append("    spring_stiffness(si, sj, q, kd)")
        maxf.append("    mf = max(mf, spring_max_force(x, si, sj, q))")
    if "own-weight-stress" in features:   # the masses need the stress of the current positions
        stiff.append("    own_weight_stress(x, ti, tj, tk, law[0], law[1], law[2], T)")
    if "hydrostatic-pressure" in features:   # ... and the pressure
        stiff.append("    hydrostatic_pressure(x, ti, tj, tk, plaw[0], plaw[1], plaw[2], p)")
        stiff.append("    hydrostatic_stiffness(x, ti, tj, tk, plaw[1], kd)")
    if tri:
        stiff.append("    triangle_stiffness(x, ti, tj, tk, T, w, p, kd)")
        maxf.append("    mf = max(mf, triangle_max_force(x, ti, tj, tk, T, w, p))")
    if "folds" in features:
        stiff.append("    fold_stiffness(x, fi, fj, fk, fl, S, kd)")
        maxf.append("    mf = max(mf, fold_max_force(x, fi, fj, fk, fl, S))")
    if "cables" in features:
        stiff.append("    cable_stiffness(x, ci, cj, Tc, kd)")
        maxf.append("    mf = max(mf, cable_max_force(Tc))")
    if "slide" in features:
        stiff.append("    slide_stiffness(kn, kt, kp, kr, kd)")
    if "bars" in features:
        stiff.append("    bar_stiffness(x, bi, bj, L0, kb, tb, kd)")
        maxf.append("    mf = max(mf, bar_max_force(x, bi, bj, L0, kb, tb))")
    check = ("            if bar_error(x, bi, bj, L0) > tol_len:\n                ok = False\n"
             "                bar_update(x, bi, bj, L0, kb, tb)\n                outer += 1\n"
             f"                masses(x, m, im, free, dt, safety, {ARGS})" if "bars" in features else "            pass")
    on_reset = "            pass"
    project = "\n".join(_PROJECT[f] for f in features if f in _PROJECT) or "        pass"
    correct = "\n".join(_CORRECT[f] for f in features if f in _CORRECT) or "        pass"
    return _TEMPLATE.format(features=features, imports="\n".join(sorted(set(imports))), args=ARGS, init=init,
                            project=project, correct=correct, check=check, on_reset=on_reset,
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
