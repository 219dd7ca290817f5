"""The paper's scenes: each builds a net, relaxes it and holds the result to a closed form.

A :class:`Scene` names the figure (or special case) it reproduces, declares its parameters
(``--set name=value`` on the command line), builds a :class:`Setup` (the Net to relax plus what the
oracle needs: the generated mesh, exact solutions, parameter steps) and measures the relaxed result
against its oracle, returning :class:`Check` rows (measured value, limit, pass/fail, the oracle it
is held to) and per-node / per-cell fields for output files and pictures.

Scenes that need no relaxation (``tchebychev-diagonals``: nets built by integrating the closed
forms) return ``result = None``.

Examples
--------
>>> from weingarten import scenes
>>> run = scenes.run("catenoid", n_around=48)
>>> run.ok, len(run.checks)
(True, 5)
>>> print(run.table())
scene catenoid (radial solution of (8), catenoid (W = 0, U = V)) U=1.0, V=1.0, W=0.0,
theta2_max=1.0, n_around=48, n_along=17, q=1.0
  converged (converged) after ...
  ok   |x - exact discrete| / size ...
"""

from __future__ import annotations

# the scenes, in the registry's order (each module registers its scenes when imported)
from weingarten.scenes import (
    cable_net,
    catenoid,
    equal_mesh,
    films,
    gabriel,
    hanging,
    minimal,
    sliding,
    tchebychev,
)  # noqa: F401
from weingarten.scenes.base import (
    REGISTRY,
    Check,
    Param,
    Refinement,
    Scene,
    SceneRun,
    Setup,
    get,
    names,
    observed_order,
    picture,
    register,
    run,
    standard_fields,
    trajectories,
    write,
)

__all__ = [
    "REGISTRY",
    "Check",
    "Param",
    "Refinement",
    "Scene",
    "SceneRun",
    "Setup",
    "get",
    "names",
    "observed_order",
    "picture",
    "register",
    "run",
    "standard_fields",
    "trajectories",
    "write",
]
