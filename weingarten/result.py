"""Result: what a solver returns, with everything needed to check equilibrium (SI units).

Common to every solver: positions, residuals, reactions, the stop (converged, reason, iterations, seconds)
and the residual in the one definition used everywhere -- the largest out-of-balance force at a node (over its
free coordinates) relative to the largest member force, or the largest relative constraint violation if that
is larger.  Each element group adds its own fields (``members``), read as attributes: ``spring_forces``,
``spring_lengths`` (springs), ``triangle_stress`` (films), ``bar_forces``, ``bar_lengths`` (bars),
``pressure`` (volume), ``elastic_bar_forces`` (elastic bars), ...; a field of a group the net does not have
reads as that group's empty value (an empty array, or None).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from weingarten.elements import RESULT_DEFAULTS

#: the function ``Result.certificate`` calls, ``certify(net, X, residuals)``: set by
#: :mod:`weingarten.certificate` when it is imported (the certificates sit a layer above the results they
#: certify, so this module cannot import them; ``weingarten/__init__.py`` imports both)
CERTIFY = None


def set_certifier(certify) -> None:
    """Make ``certify(net, X, residuals) -> Certificate`` what :attr:`Result.certificate` computes."""
    global CERTIFY
    CERTIFY = certify


@dataclass
class Result:
    """nodes (n, 3) m: the returned state -- the converged one, or for a run that stopped without converging
    the best state it reached (``best_iteration``; the state where it stopped is ``final_nodes``).
    residuals (n, 3) N: out-of-balance force at free coordinates (zero where held); reactions (n, 3) N: the
    support forces (held coordinates) and constraint reactions (sliding nodes, a prescribed volume)."""

    nodes: np.ndarray
    residuals: np.ndarray
    reactions: np.ndarray
    converged: bool
    reason: str
    iterations: int
    seconds: float
    residual: float  # max(force residual, constraint error), both relative
    reference_force: float  # N: the largest member force
    worst_node: int
    resets: int
    features: tuple
    history: dict = field(default_factory=dict)
    members: dict = field(default_factory=dict)  # the element groups' fields
    force_residual: float = 0.0  # max |residual at a node| / reference force
    constraint_error: float = (
        0.0  # the largest relative constraint violation (bars |L - L0|/L0, ...)
    )
    best_iteration: int | None = None
    final_nodes: np.ndarray | None = None
    solver: str = "relax"
    net: object = field(
        default=None, repr=False
    )  # the net solved (with any regularisation the solver added)
    _certificate: object = field(default=None, repr=False)
    linear_solver: str = (
        ""  # Newton's factorisations: 'cholmod', 'superlu' or both (weingarten.solvers.factor)
    )
    factorisations: int = (
        0  # Newton's sparse factorisations (linear='krylov': fewer than its steps)
    )
    krylov_iterations: int = 0  # Newton's GMRES iterations in all (linear='krylov')

    def __getattr__(self, name):
        members = self.__dict__.get("members")
        if members is not None:
            if name in members:
                return members[name]
            if name in RESULT_DEFAULTS:
                v = RESULT_DEFAULTS[name]
                return v.copy() if isinstance(v, np.ndarray) else v
        raise AttributeError(f"'Result' object has no attribute {name!r}")

    @property
    def certificate(self):
        """The error bound and the stability verdict (:func:`weingarten.certify`), computed on first use (one
        sparse factorisation and a few eigenpairs of the stiffness at the returned state) and kept; None for a
        Result that carries no net."""
        if self._certificate is None and self.net is not None:
            if CERTIFY is None:
                raise RuntimeError("no certifier: import weingarten.certificate first")
            self._certificate = CERTIFY(self.net, self.nodes, self.residuals)
        return self._certificate

    @certificate.setter
    def certificate(self, value):
        self._certificate = value

    @property
    def error_bound(self) -> float:
        """||x - x*||_2 (m) is at most this: the certificate's bound (NaN where none is available)."""
        c = self.certificate
        return float("nan") if c is None else c.bound

    @property
    def stable(self):
        """The certificate's stability verdict: True, False (a saddle: unstable modes) or None (not known)."""
        c = self.certificate
        return None if c is None else c.stable

    def summary(self) -> str:
        state = "converged" if self.converged else "did not converge"
        extra = f", constraint error {self.constraint_error:.3e}" if self.constraint_error else ""
        if self.best_iteration is not None:
            extra += f"; returned the best state (iteration {self.best_iteration})"
        return (
            f"{state} ({self.reason}) after {self.iterations} iterations in {self.seconds:.3f} s: "
            f"residual {self.residual:.3e} of the largest member force {self.reference_force:.4g} N{extra}, "
            f"worst node {self.worst_node}"
        )
