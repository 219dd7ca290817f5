"""Result: what a solver returns, with everything needed to check equilibrium (SI units).

Common to every solver: positions, residuals, reactions, the stop (converged, reason, iterations,
seconds) and the residual in the one definition used everywhere -- the largest out-of-balance force
at a node (over its free coordinates) relative to the largest member force, or the largest relative
constraint violation if that is larger.  Each element group adds its own fields (``members``), read
as attributes: ``spring_forces``, ``spring_lengths`` (springs), ``triangle_stress`` (films),
``bar_forces``, ``bar_lengths`` (bars), ``pressure`` (volume), ``elastic_bar_forces`` (elastic
bars), ...; a field of a group the net does not have reads as that group's empty value (an empty
array, or None).

Examples
--------
>>> import weingarten as wg
>>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
>>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
>>> net.loads[4] = [0, 0, -1.0]
>>> result = wg.newton(net)
>>> bool(result.converged), result.solver
(True, 'newton')
>>> result.spring_forces.round(6).tolist()  # q L (N) of the springs
[0.75, 0.75, 0.75, 0.75]
>>> result.bar_forces is None  # the net has no bars
True
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from weingarten.elements import RESULT_DEFAULTS

#: the function ``Result.certificate`` calls, ``certify(net, X, residuals)``: set by
#: :mod:`weingarten.certificate` when it is imported (the certificates sit a layer above the results
#: they certify, so this module cannot import them; ``weingarten/__init__.py`` imports both)
CERTIFY = None


def set_certifier(certify) -> None:
    """Make ``certify(net, X, residuals) -> Certificate`` what :attr:`Result.certificate` computes.

    :mod:`weingarten.certificate` calls this when it is imported (the certificates sit a layer above
    the results they certify, so this module cannot import them); the function is kept in
    :data:`CERTIFY`.

    Parameters
    ----------
    certify : callable
        ``certify(net, X, residuals)``, returning the certificate of state X (n, 3) m of ``net``
        with out-of-balance forces ``residuals`` (n, 3) N.

    Examples
    --------
    >>> from weingarten import result
    >>> old = result.CERTIFY
    >>> result.set_certifier(lambda net, X, residuals: "checked")
    >>> result.CERTIFY(None, None, None)
    'checked'
    >>> result.set_certifier(old)
    """
    global CERTIFY
    CERTIFY = certify


@dataclass
class Result:
    """What a solver returns: the state, its residuals, reactions and stop, the groups' fields.

    ``nodes`` is the returned state -- the converged one, or for a run that stopped without
    converging the best state it reached (``best_iteration``; the state where it stopped is
    ``final_nodes``). Fields of the element groups (``members``) read as attributes (see the module
    docstring).

    Attributes
    ----------
    nodes : numpy.ndarray, shape (n, 3)
        The returned positions (m).
    residuals : numpy.ndarray, shape (n, 3)
        Out-of-balance force at the free coordinates (N); zero where held.
    reactions : numpy.ndarray, shape (n, 3)
        The support forces (held coordinates) and constraint reactions (sliding nodes, a prescribed
        volume) (N).
    converged : bool
        Whether the run met its tolerance.
    reason : str
        Why the run stopped.
    iterations : int
        The iterations taken.
    seconds : float
        The run's wall time (s).
    residual : float
        max(force residual, constraint error), both relative.
    reference_force : float
        The largest member force (N): the residual's scale.
    worst_node : int
        The node of the largest out-of-balance force.
    resets : int
        Kinetic-energy resets of the relaxation (0 for other solvers).
    features : tuple of str
        The net's features (:attr:`weingarten.net.Net.features`).
    history : dict
        Per-record arrays of the run (``iteration``, ``residual``, ``time``, ...).
    members : dict
        The element groups' fields by name.
    force_residual : float
        max over nodes of the out-of-balance force / the reference force.
    constraint_error : float
        The largest relative constraint violation (bars |L - L0|/L0, ...).
    best_iteration : int or None
        The iteration of the returned best state, for a run that stopped without converging.
    final_nodes : numpy.ndarray, shape (n, 3), or None
        The state where such a run stopped (m).
    solver : str
        The solver that produced the result ('relax', 'newton', ...).
    net : Net or None
        The net solved (with any regularisation the solver added).
    linear_solver : str
        Newton's factorisations: 'cholmod', 'superlu' or both (:mod:`weingarten.solvers.factor`).
    factorisations : int
        Newton's sparse factorisations (linear='krylov': fewer than its steps).
    krylov_iterations : int
        Newton's GMRES iterations in all (linear='krylov').

    Examples
    --------
    >>> import weingarten as wg
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
    >>> net.loads[4] = [0, 0, -1.0]
    >>> result = wg.newton(net)
    >>> round(float(result.nodes[4, 2]), 6)  # the loaded node sags by load / (4 q) (m)
    -0.25
    >>> result.reactions[:4, 2].round(6).tolist()  # the supports carry the 1 N load
    [0.25, 0.25, 0.25, 0.25]
    >>> result.worst_node, result.features
    (0, ('springs', 'loads'))
    """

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
        """Return an element group's field (``members``), or its empty value where it is absent.

        Raises
        ------
        AttributeError
            For a name that is no group's field.
        """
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
        """The error bound and the stability verdict (:func:`weingarten.certify`).

        Computed on first use (one sparse factorisation and a few eigenpairs of the stiffness at the
        returned state) and kept; it may also be set.

        Returns
        -------
        Certificate or None
            The certificate; None for a Result that carries no net.

        Raises
        ------
        RuntimeError
            When no certifier is set (:mod:`weingarten.certificate` not imported).

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
        >>> net.loads[4] = [0, 0, -1.0]
        >>> result = wg.newton(net)
        >>> c = result.certificate
        >>> bool(c.stable), round(c.lambda_min, 6)  # stiffness 4 q (N/m) at the free node
        (True, 4.0)
        """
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
        """A bound on ||x - x*||_2 (m): the certificate's bound (NaN where none is available).

        Returns
        -------
        float
            ||x - x*||_2 (m) is at most this.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
        >>> net.loads[4] = [0, 0, -1.0]
        >>> result = wg.newton(net)
        >>> result.error_bound  # a linear net solved exactly
        0.0
        """
        c = self.certificate
        return float("nan") if c is None else c.bound

    @property
    def stable(self):
        """The certificate's stability verdict.

        Returns
        -------
        bool or None
            True, False (a saddle: unstable modes) or None (not known).

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
        >>> net.loads[4] = [0, 0, -1.0]
        >>> result = wg.newton(net)
        >>> result.stable
        True
        """
        c = self.certificate
        return None if c is None else c.stable

    def summary(self) -> str:
        """Return a one-line account of the run: the stop, the residual and the worst node.

        Returns
        -------
        str
            The state (converged or not), the reason, iterations, seconds, the residual relative to
            the largest member force (N), the constraint error where there is one, the best state's
            iteration where it was returned, and the worst node.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
        >>> net.loads[4] = [0, 0, -1.0]
        >>> result = wg.newton(net)
        >>> print(result.summary())
        converged (converged) after 1 iterations in ... s: residual 0.000e+00 of the largest member
        force 1 N, worst node 0
        """
        state = "converged" if self.converged else "did not converge"
        extra = f", constraint error {self.constraint_error:.3e}" if self.constraint_error else ""
        if self.best_iteration is not None:
            extra += f"; returned the best state (iteration {self.best_iteration})"
        return (
            f"{state} ({self.reason}) after {self.iterations} iterations in {self.seconds:.3f} s: "
            f"residual {self.residual:.3e} of the largest member force {self.reference_force:.4g} "
            f"N{extra}, worst node {self.worst_node}"
        )
