"""Verification toolkit for the membrane theory of shells, vaults and tension structures.

weingarten is symbolic plus numeric, after Adiels & Williams, 'Weingarten surfaces, the Codazzi
equations and the membrane theory for the formfinding of tension structures, shells and vaults'.

- :class:`Net`, :func:`load_net`: nodes, supports, loads and element groups
  (:mod:`weingarten.elements`).
- :func:`relax`: dynamic relaxation (kinetic damping) with a driver generated per scene.
- :func:`solve_linear`: the direct sparse solve of a springs-only net (force density method).
- :func:`newton`: Newton's method over every element group (the reference for nonlinear nets).
- :func:`certify`: a bound on a state's distance from the exact equilibrium, from its residual,
  and its stability (the stiffness's inertia).
- :mod:`weingarten.closed_forms`: the paper's closed forms, generated from ``derivations/``.

Examples
--------
A node hung from four corners by zero-length springs (q = 1 N/m) under a load of 1 N:

>>> import weingarten as wg
>>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
>>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
>>> net.loads[4] = [0, 0, -1.0]
>>> result = wg.newton(net)
>>> bool(result.converged), result.nodes[4].round(6).tolist()
(True, [0.5, 0.5, -0.25])
>>> bool(result.certificate.stable)
True
"""

from __future__ import annotations

__version__ = "0.1.0"

from weingarten import closed_forms  # noqa: E402
from weingarten.certificate import Certificate, certify  # noqa: E402
from weingarten.net import Net, PressureLaw, StressLaw, load_net  # noqa: E402
from weingarten.result import Result  # noqa: E402
from weingarten.solvers import StopPolicy, newton, relax, solve_linear  # noqa: E402

__all__ = [
    "Net",
    "StressLaw",
    "PressureLaw",
    "load_net",
    "relax",
    "newton",
    "Result",
    "StopPolicy",
    "solve_linear",
    "certify",
    "Certificate",
    "closed_forms",
    "__version__",
]
