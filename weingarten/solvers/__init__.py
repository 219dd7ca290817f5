"""The solvers: dynamic relaxation, and the references it is held to.

Dynamic relaxation (:func:`relax`, the subject of the toolkit), and the references it is held to
-- the direct sparse solve of linear nets (:func:`solve_linear`), Newton's method over every
element group (:func:`newton`) -- plus nested relaxation (:func:`relax_nested`) and the COMPAS
peers (``peers``).

Examples
--------
A load of 1 N (-z) on the middle node of a chain of two springs (q = 1 N/m) between held ends;
dynamic relaxation and Newton's method reach the exact solution of the direct solve:

>>> import weingarten as wg
>>> net = wg.Net([[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]],
...              q=[1.0, 1.0], loads=[[0, 0, 0], [0, 0, -1], [0, 0, 0]]).fix([0, 2])
>>> X = wg.solvers.solve_linear(net).nodes
>>> X[1].round(12).tolist()
[1.0, 0.0, -0.5]
>>> r = wg.solvers.relax(net, tol=1e-12)
>>> r.converged, bool(abs(r.nodes - X).max() < 1e-10)
(True, True)
>>> bool(abs(wg.solvers.newton(net).nodes - X).max() < 1e-10)
True
"""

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
