"""weingarten: a symbolic-plus-numeric verification toolkit for the membrane theory of
shells, vaults and tension structures (Adiels & Williams, 'Weingarten surfaces, the
Codazzi equations and the membrane theory for the formfinding of tension structures,
shells and vaults').

The closed forms of the paper, derived and checked in ``derivations/``, are exported as
numba-compilable functions in :mod:`weingarten.closed_forms`.  ``weingarten verify``
runs every claim of the paper.
"""
from __future__ import annotations

__version__ = "0.1.0"

from . import closed_forms  # noqa: F401,E402

__all__ = ["closed_forms", "__version__"]
