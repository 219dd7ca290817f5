"""Proofs: error bounds and stability verdicts that are theorems, checked in floating point.

- :mod:`weingarten.proofs.linear`: springs nets (q >= 0): the stiffness an M-matrix, lambda_min by
  Collatz-Wielandt, the error per coordinate by a verified solve.
- :mod:`weingarten.proofs.equilibrium`: springs, cables, films and folds: a ball about the
  state holding exactly one equilibrium, stable, by Newton-Kantorovich with the Jacobian enclosed
  over the ball in ball arithmetic.
- :mod:`weingarten.proofs.kkt`: the same with bars and enclosed volumes, held by multipliers: a
  ball holding exactly one KKT point, its stability by the second-order sufficient condition.
- :mod:`weingarten.proofs.cholesky`: a proved lower bound on a symmetric matrix's smallest
  eigenvalue (Rump's floating-point Cholesky test).

Every rounding is bounded (:mod:`weingarten.rounding`); nothing computed by a floating-point
factorisation is trusted, only checked.

Examples
--------
>>> from weingarten.proofs import prove_equilibrium, prove_linear
>>> callable(prove_linear) and callable(prove_equilibrium)
True
"""

from weingarten.proofs.cholesky import lambda_min_lower
from weingarten.proofs.equilibrium import EquilibriumProof, normal_reduction, prove_equilibrium
from weingarten.proofs.equilibrium import why_not_proved as why_not_proved_equilibrium
from weingarten.proofs.kkt import constraint_groups, prove_constrained
from weingarten.proofs.linear import THEOREM, LinearProof, prove_linear, why_not_proved

__all__ = [
    "THEOREM",
    "EquilibriumProof",
    "constraint_groups",
    "prove_constrained",
    "LinearProof",
    "lambda_min_lower",
    "normal_reduction",
    "prove_equilibrium",
    "prove_linear",
    "why_not_proved",
    "why_not_proved_equilibrium",
]
