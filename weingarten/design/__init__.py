"""Inverse design: the parameters of a net that make its equilibrium meet goals.

The gradients of the equilibrium are exact, by the adjoint of its equations.

- :mod:`.equilibrium`: :class:`Equilibrium` (a converged state, its factorised Jacobian, adjoint and
  forward derivatives), :func:`solve`.
- :mod:`.parameters`: what may vary (force densities, film stress, fold S, pressures, cable
  tensions, bar lengths, loads, supports), grouped and bounded.
- :mod:`.goals`: quantities of the state (positions, lengths, forces, load path, reactions,
  planarity, smoothness, distance to a point cloud) and goals over them (Target, Minimise) and
  constraints (Bound).
- :mod:`.optimise`: :func:`optimise` -> :class:`DesignResult` (scipy L-BFGS-B, SLSQP, trust-constr).
- :mod:`.alignment`: principal stress directions against principal curvature directions (the paper's
  question).
- :mod:`.linear_weingarten`: :func:`form_find_linear_weingarten`, the surface with 2TH + 2SK + p =
0 by minimising
  the residual of the relation over the shape (Appendix D).

Examples
--------
The force density of four springs that hangs their node 0.2 m below its supports under 1 N, and
the gradient of that goal at the start (q = 1 N/m):

>>> import weingarten as wg
>>> from weingarten import design
>>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
>>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
>>> q = design.parameters.force_densities(groups="shared", lower=0.1)
>>> goal = design.goals.target_heights([4], [-0.2])
>>> f, g, eq = design.gradient(net, q, goal)
>>> round(f, 12), g.round(12).tolist()  # 1/2 (z + 0.2)^2 with z = -1 / (4 q)
(0.00125, [-0.0125])
>>> round(float(design.optimise(net, q, goal).theta[0]), 9)
1.25
"""

from __future__ import annotations

from weingarten.design import goals, parameters  # noqa: F401
from weingarten.design.equilibrium import Equilibrium, Mechanism, solve  # noqa: F401
from weingarten.design.linear_weingarten import (  # noqa: F401
    LinearWeingartenResult,
    form_find_linear_weingarten,
)
from weingarten.design.optimise import (  # noqa: F401
    DesignResult,
    equilibrium_fit,
    gradient,
    optimise,
)
from weingarten.design.parameters import Parameter  # noqa: F401

__all__ = [
    "Equilibrium",
    "Mechanism",
    "solve",
    "optimise",
    "gradient",
    "equilibrium_fit",
    "DesignResult",
    "Parameter",
    "goals",
    "form_find_linear_weingarten",
    "LinearWeingartenResult",
    "parameters",
]
