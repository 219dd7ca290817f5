"""The paper's closed forms as numba-compilable functions (generated; see derivations/export.py).

Each function is ``@jit``-compiled on first call with the flags of :mod:`weingarten._numba`
and cached on disk.  The docstrings give units and the claims that check each form.

Examples
--------
>>> from weingarten import closed_forms
>>> "sphere_pressure" in closed_forms.__all__
True
>>> round(float(closed_forms.soap_T(2.0, 1.0, 0.5, 0.0)), 6)  # T(z) = T0 + w (z - z0), N/m
2.0
"""

from weingarten._generated.closed_forms import *  # noqa: F401,F403
from weingarten._generated.closed_forms import __all__  # noqa: F401
