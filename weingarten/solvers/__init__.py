"""The solvers: dynamic relaxation (:func:`relax`, the subject of the toolkit), and the references it is held
to -- the direct sparse solve of linear nets (:func:`solve_linear`), Newton's method over every element group
(:func:`newton`) -- plus nested relaxation (:func:`relax_nested`) and the COMPAS peers (``peers``)."""

from weingarten.solvers.direct import is_linear, solve_linear
from weingarten.solvers.nested import prolong_grid, relax_nested
from weingarten.solvers.newton import newton
from weingarten.solvers.relax import relax
from weingarten.solvers.stopping import StopPolicy

__all__ = [
    "relax",
    "solve_linear",
    "is_linear",
    "newton",
    "relax_nested",
    "prolong_grid",
    "StopPolicy",
]
