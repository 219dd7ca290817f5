"""The solvers: dynamic relaxation (:func:`relax`, the subject of the toolkit), and the references it is held
to -- the direct sparse solve of linear nets (:func:`solve_linear`), Newton's method over every element group
(:func:`newton`) -- plus nested relaxation (:func:`relax_nested`) and the COMPAS peers (``peers``)."""
from .direct import is_linear, solve_linear
from .nested import prolong_grid, relax_nested
from .newton import newton
from .relax import relax
from .stopping import StopPolicy

__all__ = ["relax", "solve_linear", "is_linear", "newton", "relax_nested", "prolong_grid", "StopPolicy"]
