"""weingarten: a symbolic-plus-numeric verification toolkit for the membrane theory of
shells, vaults and tension structures (Adiels & Williams, 'Weingarten surfaces, the
Codazzi equations and the membrane theory for the formfinding of tension structures,
shells and vaults').

- :class:`Net`, :func:`load_net`: nodes, supports, loads and element groups (:mod:`weingarten.elements`).
- :func:`relax`: dynamic relaxation (kinetic damping) with a driver generated per scene.
- :func:`solve_linear`: the direct sparse solve of a springs-only net (force density method).
- :func:`newton`: Newton's method over every element group (the reference for nonlinear nets).
- :func:`certify`: a bound on a state's distance from the exact equilibrium, from its residual, and its stability
  (the stiffness's inertia).
- :mod:`weingarten.closed_forms`: the paper's closed forms, generated from ``derivations/``.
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
