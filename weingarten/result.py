"""Result: what a solver returns, with everything needed to check equilibrium (SI units).

Common to every solver: positions, residuals, reactions, the stop (converged, reason, iterations,
seconds) and the residual in the one definition used everywhere -- the largest out-of-balance force
at a node (over its free coordinates) relative to the largest member force, or the largest relative
constraint violation if that is larger.  What only one solver knows is in its ``stats`` mapping.
Each element group adds its own fields (``members``), read as properties: ``spring_forces``,
``spring_lengths`` (springs), ``triangle_stress`` (films), ``bar_forces``, ``bar_lengths`` (bars),
``pressure`` (volume), ``elastic_bar_forces`` (elastic bars), ...; a field of a group the net does
not have reads as that group's empty value (an empty array, or None).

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

import warnings
from dataclasses import dataclass, field

import numpy as np

from weingarten.elements import RESULT_DEFAULTS

#: the element groups' Result fields (``weingarten.elements.RESULT_DEFAULTS``), each a property of
#: :class:`Result` (a test checks that the two agree)
MEMBER_FIELDS = tuple(RESULT_DEFAULTS)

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
    ``final_nodes``). Fields of the element groups (``members``) read as properties (see the module
    docstring); what only one solver knows is in ``stats``.  The element groups' fields are the
    properties ``spring_forces`` ... ``pressure`` (:data:`MEMBER_FIELDS`), each the empty value of
    its group (an empty array, None or 0) where the net does not have the group.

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
    stats : dict
        What only one solver knows, by name: Newton's ``linear_solver`` (its factorisations,
        'cholmod', 'superlu' or both, :mod:`weingarten.solvers.factor`, '+gmres' where it used
        GMRES), ``factorisations`` (its sparse factorisations) and ``krylov_iterations`` (its GMRES
        iterations in all); the direct solve's ``backend`` and ``factorisations``; the multilevel
        solve's ``cg_iterations`` (per coordinate), ``relative_residual``, ``levels``, ``backend``
        and ``setup_seconds`` (s).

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
    stats: dict = field(default_factory=dict)
    # solve_linear and solve_multilevel returned (positions, seconds) tuples before they returned a
    # Result: such a Result still unpacks, with a DeprecationWarning (CHANGELOG)
    _unpacks: bool = field(default=False, repr=False)

    def member(self, name: str):
        """Return the element groups' field ``name``, or its group's empty value where it is absent.

        The fields are also the properties of the same names (:data:`MEMBER_FIELDS`).

        Parameters
        ----------
        name : str
            The field (a key of ``weingarten.elements.RESULT_DEFAULTS``).

        Returns
        -------
        object
            The field: an array, a float, an int or None.

        Raises
        ------
        KeyError
            For a name that is no group's field.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
        >>> net.loads[4] = [0, 0, -1.0]
        >>> result = wg.newton(net)
        >>> result.member("spring_lengths").round(6).tolist()
        [0.75, 0.75, 0.75, 0.75]
        >>> result.member("fold_angles").shape  # no folds
        (0,)
        """
        if name in self.members:
            return self.members[name]
        if name not in RESULT_DEFAULTS:
            known = ", ".join(sorted(RESULT_DEFAULTS))
            raise KeyError(f"{name!r} is no element group's Result field ({known})")
        v = RESULT_DEFAULTS[name]
        return v.copy() if isinstance(v, np.ndarray) else v

    @property
    def spring_forces(self):
        """The springs' forces q L (N); empty without springs.

        Returns
        -------
        numpy.ndarray, shape (m,)
            :meth:`member` ``('spring_forces')``.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
        >>> net.loads[4] = [0, 0, -1.0]
        >>> result = wg.newton(net)
        >>> result.spring_forces.round(6).tolist()
        [0.75, 0.75, 0.75, 0.75]
        """
        return self.member("spring_forces")

    @property
    def spring_lengths(self):
        """The springs' lengths L (m); empty without springs.

        Returns
        -------
        numpy.ndarray, shape (m,)
            :meth:`member` ``('spring_lengths')``.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
        >>> net.loads[4] = [0, 0, -1.0]
        >>> result = wg.newton(net)
        >>> result.spring_lengths.round(6).tolist()
        [0.75, 0.75, 0.75, 0.75]
        """
        return self.member("spring_lengths")

    @property
    def triangle_stress(self):
        """The films' surface stress per triangle (N/m); empty without films.

        Returns
        -------
        numpy.ndarray, shape (t,)
            :meth:`member` ``('triangle_stress')``.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
        >>> net.loads[4] = [0, 0, -1.0]
        >>> result = wg.newton(net)
        >>> result.triangle_stress.shape  # no films
        (0,)
        """
        return self.member("triangle_stress")

    @property
    def fold_angles(self):
        """The folds' dihedral angles (rad); empty without folds.

        Returns
        -------
        numpy.ndarray, shape (f,)
            :meth:`member` ``('fold_angles')``.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
        >>> net.loads[4] = [0, 0, -1.0]
        >>> result = wg.newton(net)
        >>> result.fold_angles.shape  # no folds
        (0,)
        """
        return self.member("fold_angles")

    @property
    def bar_forces(self):
        """The bars' axial forces, the multipliers of their lengths (N); None without bars.

        Returns
        -------
        numpy.ndarray, shape (b,), or None
            :meth:`member` ``('bar_forces')``.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
        >>> net.loads[4] = [0, 0, -1.0]
        >>> result = wg.newton(net)
        >>> result.bar_forces is None  # no bars
        True
        """
        return self.member("bar_forces")

    @property
    def bar_lengths(self):
        """The bars' lengths (m); None without bars.

        Returns
        -------
        numpy.ndarray, shape (b,), or None
            :meth:`member` ``('bar_lengths')``.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
        >>> net.loads[4] = [0, 0, -1.0]
        >>> result = wg.newton(net)
        >>> result.bar_lengths is None  # no bars
        True
        """
        return self.member("bar_lengths")

    @property
    def elastic_bar_forces(self):
        """The elastic bars' axial forces (N); empty without elastic bars.

        Returns
        -------
        numpy.ndarray, shape (e,)
            :meth:`member` ``('elastic_bar_forces')``.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
        >>> net.loads[4] = [0, 0, -1.0]
        >>> result = wg.newton(net)
        >>> result.elastic_bar_forces.shape  # no elastic bars
        (0,)
        """
        return self.member("elastic_bar_forces")

    @property
    def elastic_bar_lengths(self):
        """The elastic bars' lengths (m); empty without elastic bars.

        Returns
        -------
        numpy.ndarray, shape (e,)
            :meth:`member` ``('elastic_bar_lengths')``.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
        >>> net.loads[4] = [0, 0, -1.0]
        >>> result = wg.newton(net)
        >>> result.elastic_bar_lengths.shape  # no elastic bars
        (0,)
        """
        return self.member("elastic_bar_lengths")

    @property
    def film_tangent_nodes(self):
        """The film nodes held to their normal lines (the film-tangent regularisation); 0 without.

        Returns
        -------
        int
            :meth:`member` ``('film_tangent_nodes')``.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
        >>> net.loads[4] = [0, 0, -1.0]
        >>> result = wg.newton(net)
        >>> result.film_tangent_nodes  # no films
        0
        """
        return self.member("film_tangent_nodes")

    @property
    def pressure(self):
        """The pressure that holds a prescribed volume, its multiplier (N/m^2); None without one.

        Returns
        -------
        float or None
            :meth:`member` ``('pressure')``.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
        >>> net.loads[4] = [0, 0, -1.0]
        >>> result = wg.newton(net)
        >>> result.pressure is None  # no prescribed volume
        True
        """
        return self.member("pressure")

    def __iter__(self):
        """Unpack a direct or multilevel solve's Result as (positions, seconds), deprecated.

        Returns
        -------
        iterator
            ``nodes`` (n, 3) m, then ``seconds`` (s).

        Raises
        ------
        TypeError
            For a Result of any other solver (it never unpacked).

        Examples
        --------
        >>> import warnings
        >>> import weingarten as wg
        >>> net = wg.Net([[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]],
        ...              q=[1.0, 1.0], loads=[[0, 0, 0], [0, 0, -1], [0, 0, 0]]).fix([0, 2])
        >>> with warnings.catch_warnings(record=True) as w:
        ...     warnings.simplefilter("always")
        ...     X, seconds = wg.solve_linear(net)
        >>> w[0].category.__name__, X[1].round(12).tolist()
        ('DeprecationWarning', [1.0, 0.0, -0.5])
        """
        return iter((self[0], self[1]))

    def __getitem__(self, i):
        """Return ``nodes`` (i = 0) or ``seconds`` (i = 1) of a direct solve (deprecated).

        Parameters
        ----------
        i : int
            0 or 1.

        Returns
        -------
        numpy.ndarray or float
            The positions (n, 3) m, or the seconds (s).

        Raises
        ------
        TypeError
            For a Result of any other solver.
        IndexError
            For i other than 0, 1 (and -2, -1).

        Examples
        --------
        >>> import warnings
        >>> import weingarten as wg
        >>> net = wg.Net([[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]],
        ...              q=[1.0, 1.0], loads=[[0, 0, 0], [0, 0, -1], [0, 0, 0]]).fix([0, 2])
        >>> with warnings.catch_warnings():
        ...     warnings.simplefilter("ignore")
        ...     X = wg.solve_linear(net)[0]  # now: wg.solve_linear(net).nodes
        >>> X[1].round(12).tolist()
        [1.0, 0.0, -0.5]
        """
        if not self._unpacks:
            raise TypeError(f"a Result of {self.solver!r} is not a tuple: read .nodes, .seconds")
        warnings.warn(
            f"{self.solver}: the Result is no longer a (positions, seconds) tuple; read .nodes "
            f"and .seconds (unpacking goes in the next release)",
            DeprecationWarning,
            stacklevel=2,
        )
        return (self.nodes, self.seconds)[i]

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
        """The bound on ||x - x*||_2 (m): the certificate's (NaN where none is available).

        Proved where ``certificate.proved`` (a springs net: :mod:`weingarten.proofs`), an estimate
        elsewhere (``certificate.kind`` says which).

        Returns
        -------
        float
            ||x - x*||_2 (m) is estimated to be at most this.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
        >>> net.loads[4] = [0, 0, -1.0]
        >>> result = wg.newton(net)
        >>> result.error_bound < 1e-14  # a linear net solved exactly: its rounding, proved
        True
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

    @property
    def verdict(self) -> str:
        """The run's verdict with its certified error and stability, each proved or estimated.

        Computes the certificate where it is not yet (:attr:`certificate`).

        Returns
        -------
        str
            'converged' (or 'not converged' and the reason); the bound on ||x - x*||_2 and
            whether it is proved or estimated; the stability verdict, likewise.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
        >>> net.loads[4] = [0, 0, -1.0]
        >>> print(wg.relax(net, tol=1e-3).verdict)
        converged; ||x - x*|| <= ... m (proved); stable (proved)
        """
        c = self.certificate
        state = "converged" if self.converged else f"not converged ({self.reason})"
        if c is None:
            return f"{state}; no certificate (the Result carries no net)"
        how = "proved" if c.proved else "estimated"
        if np.isfinite(c.bound):
            err = f"||x - x*|| <= {c.bound:.2e} m ({how})"
        else:
            err = f"no error bound ({c.note})"
        stab = {True: "stable", False: "unstable", None: "stability not known"}[c.stable]
        stab_how = "proved" if c.proved and getattr(c.proof, "stable", True) else "estimated"
        return f"{state}; {err}; {stab}" + (f" ({stab_how})" if c.stable is not None else "")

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
