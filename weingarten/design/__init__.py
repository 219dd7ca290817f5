"""Inverse design: the parameters of a net that make its equilibrium meet goals, with exact
gradients of the equilibrium by the adjoint of its equations.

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
- :mod:`.linear_weingarten`: :func:`lw_form_find`, the surface with 2TH + 2SK + p = 0 by minimising
  the residual of the relation over the shape (Appendix D).
"""

from __future__ import annotations

from weingarten.design import goals, parameters  # noqa: F401
from weingarten.design.equilibrium import Equilibrium, Mechanism, solve  # noqa: F401
from weingarten.design.linear_weingarten import LWResult, lw_form_find  # noqa: F401
from weingarten.design.optimise import DesignResult, equilibrium_fit, gradient, optimise  # noqa: F401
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
    "lw_form_find",
    "LWResult",
    "parameters",
]
