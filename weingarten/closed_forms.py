"""The paper's closed forms as numba-compilable functions (generated; see derivations/export.py).

Each function is ``@jit``-compiled on first call with the flags of :mod:`weingarten._numba`
and cached on disk.  The docstrings give units and the claims that check each form.
"""

from weingarten._generated.closed_forms import *  # noqa: F401,F403
from weingarten._generated.closed_forms import __all__  # noqa: F401
