"""Inverse design by optimisation: scipy.optimize over the parameters.

Each objective evaluation is an equilibrium solve and its gradient one adjoint solve with the same
factorisation.  ``optimise(net, parameters, goals, constraints=(), method=None, ...) ->
DesignResult``.  The method defaults to least squares (every goal a Target, no constraints, up to
200 parameters solved exactly), L-BFGS-B (bounds only) or SLSQP (with constraints); 'trust-constr'
is accepted too.  Every objective evaluation and every iteration is recorded (objective, gradient
norm, constraint violation, time; for 'least-squares' one row per evaluation of the residuals), so
the history can be plotted like the work-precision data.

Examples
--------
The one force density of four springs that hangs their node 0.2 m below its supports under 1 N
(z = -1 / (4 q), so q = 1.25 N/m):

>>> import weingarten as wg
>>> from weingarten.design import goals, optimise, parameters
>>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
>>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
>>> res = optimise(net, parameters.force_densities(groups="shared", lower=0.1),
...                goals.target_heights([4], [-0.2]))
>>> res.method, res.success, round(float(res.theta[0]), 9)
('least-squares', True, 1.25)
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, fields

import numpy as np
import scipy.optimize as so
import scipy.sparse as sps

from weingarten.design.equilibrium import Equilibrium, field_owner, solve
from weingarten.design.goals import Bound, Goal, Positions, Target
from weingarten.design.parameters import Parameter, Parameters
from weingarten.elements.base import ConstraintGroup
from weingarten.net import Net
from weingarten.result import Result
from weingarten.system import evaluate, forces_ref

#: above this many entries (residuals x parameters) the least-squares Jacobian is a LinearOperator
#: (forward and adjoint solves with the equilibrium's factorisation; scipy's trust-region reflective
#: method with LSMR)
MATRIX_FREE = 4_000_000
#: up to this many parameters the trust-region subproblem is solved exactly (an SVD of the Jacobian:
#: 4.7 s for 2523 x 1624, the 30 x 30 grid's shape fit); above, by LSMR
EXACT_TR = 200


class Objective:
    """The objective (sum of goals) and constraints as functions of theta, with exact gradients.

    The last equilibrium is kept (with what was computed of it) and reused as the next solve's
    start.

    Parameters
    ----------
    net : weingarten.Net
        The net (validated); its values are theta's start.
    parameters : Parameter or list of Parameter or Parameters
        What varies (:mod:`weingarten.design.parameters`).
    goals : Goal or list of Goal
        The objective's terms (:mod:`weingarten.design.goals`).
    constraints : Bound or list of Bound, default ()
        The constraints.
    tol : float, default 1e-12
        Each equilibrium's residual relative to its largest member force (:func:`solve`).

    Attributes
    ----------
    net : weingarten.Net
        The net.
    params : Parameters
        The parameters.
    goals : list of Goal
        The goals.
    constraints : list of Bound
        The constraints.
    tol : float
        The equilibrium solves' tolerance.
    solves : int
        The number of equilibrium solves so far.
    evaluations : list of dict
        One row per objective evaluation: objective, gradient_norm, time (s since the problem was
        made), solves.
    t0 : float
        The time the problem was made (``time.perf_counter``, s).
    trial_failures : list of dict or None
        None (the default): a theta without an equilibrium raises.  A list (``optimise`` sets
        one): such a theta is recorded in it (``theta``, ``error``) and its objective is
        :meth:`failed_value`, far above any seen, with a zero gradient, its residuals as large, its
        constraints those of the last theta solved: the optimiser's line search or trust region
        steps back from it.

    Raises
    ------
    ValueError
        When there are no goals, a goal is not a :class:`~weingarten.design.goals.Goal`, a
        constraint is not a :class:`~weingarten.design.goals.Bound`, the net is invalid, or the
        parameters do not fit it.

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> from weingarten.design import goals, parameters
    >>> from weingarten.design.optimise import Objective
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> prob = Objective(net, parameters.force_densities(groups="shared"),
    ...                goals.target_heights([4], [-0.2]),
    ...                goals.Bound(goals.Positions([4], "z"), upper=-0.3))
    >>> prob.params.size, [g.name for g in prob.goals], prob.solves
    (1, ['target heights'], 0)
    """

    def __init__(self, net: Net, parameters, goals, constraints=(), tol: float = 1e-12):
        net.validate()
        self.net = net
        self.params = (
            parameters if isinstance(parameters, Parameters) else Parameters(parameters, net)
        )
        self.goals = [goals] if isinstance(goals, Goal) else list(goals)
        self.constraints = [constraints] if isinstance(constraints, Bound) else list(constraints)
        if not self.goals:
            raise ValueError("design: no goals")
        for g in self.goals:
            if not isinstance(g, Goal):
                raise ValueError(f"design: {g!r} is not a goal (Target, Minimise, ...)")
        for c in self.constraints:
            if not isinstance(c, Bound):
                raise ValueError(f"design: {c!r} is not a constraint (Bound)")
        self.tol = tol
        self._cache: dict = {}
        self._x0 = None
        self._theta0 = self.params.values(net)  # the start (optimise may set another)
        self.solves = 0
        self.evaluations: list = []
        self.t0 = time.perf_counter()
        self.trial_failures = None
        self._failed: set = set()
        self._last_good = None

    # ------------------------------------------------------------------ the state at theta
    def state(self, theta) -> Equilibrium:
        """Return the equilibrium at theta, solved once (from the last state).

        Parameters
        ----------
        theta : array_like, shape (p,)
            The parameters' values.

        Returns
        -------
        weingarten.design.Equilibrium
            The equilibrium of the net with theta applied (a copy of the net).

        Raises
        ------
        ValueError
            When no equilibrium is found for theta.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, parameters
        >>> from weingarten.design.optimise import Objective
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> prob = Objective(net, parameters.force_densities(groups="shared"),
        ...                goals.target_heights([4], [-0.2]),
        ...                goals.Bound(goals.Positions([4], "z"), upper=-0.3))
        >>> theta = np.array([1.0])  # the shared q (N/m): z = -1 / (4 q) = -0.25 m
        >>> eq = prob.state(theta)
        >>> eq.X[4].round(12).tolist(), prob.solves
        ([0.5, 0.5, -0.25], 1)
        >>> prob.state(theta) is eq  # the same theta: no new solve
        True
        """
        key = np.asarray(theta, float).tobytes()
        if key not in self._cache:
            net = self.params.apply(self.net, np.asarray(theta, float))
            eq = solve(net, x0=self._x0, tol=self.tol)
            self.solves += 1
            self._x0 = eq.X
            self._cache = {key: {"eq": eq}}
        return self._cache[key]["eq"]

    def _entry(self, theta):
        self.state(theta)
        return self._cache[np.asarray(theta, float).tobytes()]

    def _trial(self, theta):
        """Return the entry of theta, or None where its solve failed and failures are recorded."""
        key = np.asarray(theta, float).tobytes()
        try:
            e = self._entry(theta)
        except ValueError as exc:
            if self.trial_failures is None or self._last_good is None:
                raise
            if key not in self._failed:
                self._failed.add(key)
                self.trial_failures.append({"theta": np.array(theta, float), "error": str(exc)})
            return None
        self._last_good = np.array(theta, float)
        return e

    def failed(self, theta) -> bool:
        """Return whether theta is a recorded trial point without an equilibrium.

        Parameters
        ----------
        theta : array_like, shape (p,)
            The parameters' values.

        Returns
        -------
        bool
            True for a theta in :attr:`trial_failures`.

        Examples
        --------
        >>> import weingarten as wg
        >>> from weingarten.design import goals, parameters
        >>> from weingarten.design.optimise import Objective
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> prob = Objective(net, parameters.force_densities(groups="shared"), goals.load_path())
        >>> prob.trial_failures = []
        >>> prob.objective([1.0])[0]  # 4 q L^2 with L^2 = 0.5 + 1 / 16 (m^2)
        2.25
        >>> value, grad = prob.objective([0.0])  # q = 0: no spring holds the node
        >>> prob.failed([0.0]), value == prob.failed_value(), grad.tolist()
        (True, True, [0.0])
        >>> prob.trial_failures[0]["error"][:32]
        'spring 0 has tension coefficient'
        """
        return np.asarray(theta, float).tobytes() in self._failed

    def failed_value(self) -> float:
        """Return the objective given to a trial point without an equilibrium.

        Returns
        -------
        float
            1e6 (1 + the largest |objective| evaluated so far): above any value the optimiser has
            seen, so that its line search or trust region steps back.

        Examples
        --------
        >>> import weingarten as wg
        >>> from weingarten.design import goals, parameters
        >>> from weingarten.design.optimise import Objective
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> prob = Objective(net, parameters.force_densities(groups="shared"), goals.load_path())
        >>> _ = prob.objective([1.0])
        >>> prob.failed_value()  # 1e6 (1 + 2.25)
        3250000.0
        """
        seen = max((abs(r["objective"]) for r in self.evaluations), default=0.0)
        return 1e6 * (1.0 + seen)

    def objective(self, theta) -> tuple:
        """Return the objective (the sum of the goals) and its gradient at theta.

        The gradient by one adjoint solve; each new evaluation adds a row to ``evaluations``.

        Parameters
        ----------
        theta : array_like, shape (p,)
            The parameters' values.

        Returns
        -------
        value : float
            The objective.
        gradient : numpy.ndarray, shape (p,)
            Its gradient with respect to theta.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, parameters
        >>> from weingarten.design.optimise import Objective
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> prob = Objective(net, parameters.force_densities(groups="shared"),
        ...                goals.target_heights([4], [-0.2]),
        ...                goals.Bound(goals.Positions([4], "z"), upper=-0.3))
        >>> theta = np.array([1.0])  # the shared q (N/m): z = -1 / (4 q) = -0.25 m
        >>> value, grad = prob.objective(theta)  # 1/2 (z + 0.2)^2, dz/dq = 1 / (4 q^2)
        >>> round(value, 12), grad.round(12).tolist()
        (0.00125, [-0.0125])
        """
        e = self._trial(theta)
        if e is None:
            return self.failed_value(), np.zeros(self.params.size)
        if "objective" not in e:
            eq = e["eq"]
            total, gx = 0.0, np.zeros(eq.n3)
            gmu = np.zeros(eq.k)
            direct = {name: np.zeros((1, m)) for name, m in self.params.field_sizes.items()}
            values = {}
            for g in self.goals:
                ev = self.evaluate(eq, g.quantity)
                v, w = g.value_and_weights(ev.value)
                values[g.name] = values.get(g.name, 0.0) + v
                total += v
                gx += ev.dx.T @ w
                if ev.dmu is not None:
                    gmu += ev.dmu.T @ w
                for name in direct:
                    d = self.direct(eq, g.quantity, name)
                    if d is not None:
                        direct[name] += (d.T @ w).reshape(1, -1)
            a = eq.adjoint(gx, gmu)
            by_field = {name: eq.chain(name, a, gx, direct[name]) for name in self.params.fields}
            grad = self.params.gather(by_field).ravel()
            e["objective"] = (total, grad)
            e["goal_values"] = values
            self.evaluations.append(
                {
                    "objective": total,
                    "gradient_norm": float(np.linalg.norm(grad)),
                    "time": time.perf_counter() - self.t0,
                    "solves": self.solves,
                }
            )
        return e["objective"]

    @staticmethod
    def evaluate(eq, q):
        """Return ``q.evaluate(eq)``, evaluated once per state.

        The objective, the residuals, the constraints and their sizes all ask.

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.
        q : weingarten.design.goals.Quantity
            The quantity.

        Returns
        -------
        weingarten.design.goals.Evaluation
            The quantity's values and partial derivatives at the state.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, parameters
        >>> from weingarten.design.optimise import Objective
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> prob = Objective(net, parameters.force_densities(groups="shared"),
        ...                goals.target_heights([4], [-0.2]),
        ...                goals.Bound(goals.Positions([4], "z"), upper=-0.3))
        >>> eq = prob.state(np.array([1.0]))
        >>> quantity = prob.goals[0].quantity
        >>> Objective.evaluate(eq, quantity).value.round(12).tolist()
        [-0.25]
        >>> Objective.evaluate(eq, quantity) is Objective.evaluate(eq, quantity)
        True
        """
        memo = eq.__dict__.setdefault("_evaluations", {})
        if id(q) not in memo:
            memo[id(q)] = (q, q.evaluate(eq))  # q kept: its id stays its own while the state lives
        return memo[id(q)][1]

    @staticmethod
    def direct(eq, q, name):
        """Return ``q.direct(eq, name)``, evaluated once per state.

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.
        q : weingarten.design.goals.Quantity
            The quantity.
        name : str
            The field.

        Returns
        -------
        scipy.sparse matrix or None
            The quantity's direct derivative with respect to the field (r x m), or None.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, parameters
        >>> from weingarten.design.optimise import Objective
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> prob = Objective(net, parameters.force_densities(groups="shared"),
        ...                goals.target_heights([4], [-0.2]),
        ...                goals.Bound(goals.Positions([4], "z"), upper=-0.3))
        >>> eq = prob.state(np.array([1.0]))
        >>> Objective.direct(eq, goals.Forces([0]), "q").toarray().round(12).tolist()  # L (m)
        [[0.75, 0.0, 0.0, 0.0]]
        """
        memo = eq.__dict__.setdefault("_directs", {})
        if (id(q), name) not in memo:
            memo[id(q), name] = (q, q.direct(eq, name))
        return memo[id(q), name][1]

    def _partials(self, eq, quantities) -> tuple:
        """Return the quantities' values and partial derivatives, concatenated.

        (h (r,), dh/dx (r x 3n), dh/dmu (r x k) or None, {field: direct dh/dfield (r x m)}).
        """
        evs = [self.evaluate(eq, q) for q in quantities]
        h = np.concatenate([ev.value for ev in evs])
        hx = sps.vstack([ev.dx for ev in evs]).tocsr()
        hmu = (
            np.vstack(
                [ev.dmu if ev.dmu is not None else np.zeros((len(ev.value), eq.k)) for ev in evs]
            )
            if eq.k
            else None
        )
        direct = {}
        for name, m in self.params.field_sizes.items():
            blocks = []
            for q, ev in zip(quantities, evs):
                d = self.direct(eq, q, name)
                blocks.append(
                    sps.csr_matrix((len(ev.value), m)) if d is None else sps.csr_matrix(d)
                )
            direct[name] = sps.vstack(blocks).tocsr()
        return h, hx, hmu, direct

    def jacobian(self, eq, quantities) -> tuple:
        """Return the quantities' values and their Jacobian with respect to theta.

        By the adjoint when they have no more rows than there are parameters (r solves), else by
        forward sensitivities (one solve per parameter).

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.
        quantities : list of weingarten.design.goals.Quantity
            The quantities.

        Returns
        -------
        h : numpy.ndarray, shape (r,)
            Their values, concatenated.
        jacobian : numpy.ndarray, shape (r, p)
            The derivative dh/d theta.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, parameters
        >>> from weingarten.design.optimise import Objective
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> prob = Objective(net, parameters.force_densities(groups="shared"),
        ...                goals.target_heights([4], [-0.2]),
        ...                goals.Bound(goals.Positions([4], "z"), upper=-0.3))
        >>> eq = prob.state(np.array([1.0]))
        >>> h, jac = prob.jacobian(eq, [goals.Positions([4])])
        >>> h.round(12).tolist(), jac.round(12).tolist()  # dz/dq = 1 / (4 q^2)
        ([0.5, 0.5, -0.25], [[0.0], [0.0], [0.25]])
        """
        h, hx, hmu, direct = self._partials(eq, quantities)
        if len(h) <= self.params.size:
            a = eq.adjoint(hx, hmu)
            by_field = {
                name: eq.chain(name, a, hx, direct[name].toarray()) for name in self.params.fields
            }
            return h, self.params.gather(by_field)
        jac = np.zeros((len(h), self.params.size))
        for p, P, a, b in zip(
            self.params.items,
            self.params.matrices,
            self.params.offsets[:-1],
            self.params.offsets[1:],
        ):
            cols = np.flatnonzero(np.asarray(abs(P).sum(axis=1)).ravel())
            Pc = P[cols]
            dx, dmu = eq.sensitivity(p.field, cols, combine=Pc)  # b - a solves, one per parameter
            jac[:, a:b] = (
                hx @ dx
                + (hmu @ dmu if hmu is not None else 0.0)
                + np.asarray((direct[p.field][:, cols] @ Pc).todense())
            )
        return h, jac

    def jacobian_operator(self, eq, quantities, scale=None) -> tuple:
        """Return the quantities' values and their Jacobian as a scipy LinearOperator.

        J v by one forward solve per :class:`Parameter`, J^T u by one adjoint solve, never the
        r x p matrix (for large nets with a parameter per element).

        Parameters
        ----------
        eq : weingarten.design.Equilibrium
            The state.
        quantities : list of weingarten.design.goals.Quantity
            The quantities.
        scale : array_like, shape (r,), optional
            A factor for each row of the Jacobian (default 1).

        Returns
        -------
        h : numpy.ndarray, shape (r,)
            Their values, concatenated (not scaled).
        operator : scipy.sparse.linalg.LinearOperator, shape (r, p)
            The Jacobian diag(scale) dh/d theta.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, parameters
        >>> from weingarten.design.optimise import Objective
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> prob = Objective(net, parameters.force_densities(groups="shared"),
        ...                goals.target_heights([4], [-0.2]),
        ...                goals.Bound(goals.Positions([4], "z"), upper=-0.3))
        >>> eq = prob.state(np.array([1.0]))
        >>> h, op = prob.jacobian_operator(eq, [goals.Positions([4])])
        >>> (op @ np.array([1.0])).round(12).tolist()  # J v
        [0.0, 0.0, 0.25]
        >>> (op.T @ np.array([0.0, 0.0, 1.0])).round(12).tolist()  # J^T u
        [0.25]
        """
        from scipy.sparse.linalg import LinearOperator

        h, hx, hmu, direct = self._partials(eq, quantities)
        s = np.ones(len(h)) if scale is None else np.asarray(scale, float)

        def matvec(v):
            v = np.asarray(v, float).ravel()
            out = np.zeros(len(h))
            for p, P, a, b in zip(
                self.params.items,
                self.params.matrices,
                self.params.offsets[:-1],
                self.params.offsets[1:],
            ):
                dv = P @ v[a:b]
                dx, dmu = eq.forward(p.field, dv)
                out += hx @ dx + (hmu @ dmu if hmu is not None else 0.0) + direct[p.field] @ dv
            return s * out

        def rmatvec(u):
            u = s * np.asarray(u, float).ravel()
            gx = hx.T @ u
            gmu = hmu.T @ u if hmu is not None else None
            a = eq.adjoint(gx, gmu)
            by_field = {
                name: eq.chain(name, a, gx, (direct[name].T @ u)[None, :])
                for name in self.params.fields
            }
            return self.params.gather(by_field).ravel()

        op = LinearOperator((len(h), self.params.size), matvec=matvec, rmatvec=rmatvec, dtype=float)
        return h, op

    def constraint_values(self, theta) -> tuple:
        """Return the constraints' quantities at theta and their Jacobian, computed once.

        Parameters
        ----------
        theta : array_like, shape (p,)
            The parameters' values.

        Returns
        -------
        h : numpy.ndarray, shape (r,)
            The values of every constraint's quantity, concatenated.
        jacobian : numpy.ndarray, shape (r, p)
            The derivative dh/d theta.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, parameters
        >>> from weingarten.design.optimise import Objective
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> prob = Objective(net, parameters.force_densities(groups="shared"),
        ...                goals.target_heights([4], [-0.2]),
        ...                goals.Bound(goals.Positions([4], "z"), upper=-0.3))
        >>> theta = np.array([1.0])  # the shared q (N/m): z = -1 / (4 q) = -0.25 m
        >>> h, jac = prob.constraint_values(theta)
        >>> h.round(12).tolist(), jac.round(12).tolist()
        ([-0.25], [[0.25]])
        """
        e = self._trial(theta)
        if e is None:  # a failed trial point: the constraints of the last theta solved
            e = self._entry(self._last_good)
        if "constraints" not in e:
            e["constraints"] = self.jacobian(e["eq"], [c.quantity for c in self.constraints])
        return e["constraints"]

    def residuals(self, theta) -> tuple:
        """Return the residuals sqrt(w) (h - t) of every Target goal and their Jacobian.

        The least-squares form of the objective (its value is half the sum of squares); the
        Jacobian is a LinearOperator (:meth:`jacobian_operator`) above ``MATRIX_FREE`` entries.
        Computed once per theta.

        Parameters
        ----------
        theta : array_like, shape (p,)
            The parameters' values.

        Returns
        -------
        residuals : numpy.ndarray, shape (r,)
            The residuals, concatenated over the goals.
        jacobian : numpy.ndarray or scipy.sparse.linalg.LinearOperator, shape (r, p)
            Their derivative with respect to theta.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, parameters
        >>> from weingarten.design.optimise import Objective
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> prob = Objective(net, parameters.force_densities(groups="shared"),
        ...                goals.target_heights([4], [-0.2]),
        ...                goals.Bound(goals.Positions([4], "z"), upper=-0.3))
        >>> theta = np.array([1.0])  # the shared q (N/m): z = -1 / (4 q) = -0.25 m
        >>> r, jac = prob.residuals(theta)
        >>> r.round(12).tolist(), jac.round(12).tolist()
        ([-0.05], [[0.25]])
        """
        e = self._trial(theta)
        if e is None:  # a failed trial point: residuals as large as its objective
            r, jac = self.residuals(self._last_good)
            return np.full(len(r), np.sqrt(2.0 * self.failed_value() / max(len(r), 1))), jac
        if "residuals" not in e:
            eq = e["eq"]
            quantities = [g.quantity for g in self.goals]
            sizes = [len(self.evaluate(eq, q).value) for q in quantities]
            scale = np.concatenate(
                [np.full(m, np.sqrt(g.weight)) for g, m in zip(self.goals, sizes)]
            )
            if len(scale) * self.params.size > MATRIX_FREE:
                h, jac = self.jacobian_operator(eq, quantities, scale)
            else:
                h, jac = self.jacobian(eq, quantities)
                jac = scale[:, None] * jac
            t = np.concatenate(
                [
                    np.broadcast_to(
                        np.asarray(g.target, float).reshape(-1)
                        if np.ndim(g.target)
                        else np.asarray(g.target, float),
                        (m,),
                    )
                    for g, m in zip(self.goals, sizes)
                ]
            )
            e["residuals"] = (scale * (h - t), jac)
        return e["residuals"]

    def violation(self, theta) -> float:
        """Return the largest violation of a constraint at theta.

        Parameters
        ----------
        theta : array_like, shape (p,)
            The parameters' values.

        Returns
        -------
        float
            The largest :meth:`~weingarten.design.goals.Bound.violation` over the constraints (0
            without constraints).

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, parameters
        >>> from weingarten.design.optimise import Objective
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> prob = Objective(net, parameters.force_densities(groups="shared"),
        ...                goals.target_heights([4], [-0.2]),
        ...                goals.Bound(goals.Positions([4], "z"), upper=-0.3))
        >>> theta = np.array([1.0])  # the shared q (N/m): z = -1 / (4 q) = -0.25 m
        >>> round(prob.violation(theta), 12)  # z = -0.25 m, above its bound -0.3 m
        0.05
        """
        if not self.constraints:
            return 0.0
        h = self.constraint_values(theta)[0]
        out, k = 0.0, 0
        for c in self.constraints:
            r = len(self.evaluate(self.state(theta), c.quantity).value)
            out = max(out, c.violation(h[k : k + r]))
            k += r
        return out

    def scipy_constraints(self, method):
        """Return the constraints in the form scipy.optimize.minimize takes for ``method``.

        Each Bound's lower and upper are broadcast to its quantity's size at the start theta.

        Parameters
        ----------
        method : str
            'trust-constr', or another (SLSQP's form).

        Returns
        -------
        list or tuple
            For 'trust-constr' one NonlinearConstraint (lower <= h <= upper, with its Jacobian);
            otherwise one 'ineq' dict for the finite lower bounds (h - lower >= 0) and one for the
            finite upper bounds (upper - h >= 0); () without constraints.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import goals, parameters
        >>> from weingarten.design.optimise import Objective
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> prob = Objective(net, parameters.force_densities(groups="shared"),
        ...                goals.target_heights([4], [-0.2]),
        ...                goals.Bound(goals.Positions([4], "z"), upper=-0.3))
        >>> (upper,) = prob.scipy_constraints("SLSQP")
        >>> upper["type"], upper["fun"](np.array([1.0])).round(12).tolist()  # -0.3 - z
        ('ineq', [-0.05])
        >>> type(prob.scipy_constraints("trust-constr")[0]).__name__
        'NonlinearConstraint'
        """
        if not self.constraints:
            return ()
        lo = np.concatenate([self._side(c, "lower") for c in self.constraints])
        hi = np.concatenate([self._side(c, "upper") for c in self.constraints])
        if method == "trust-constr":
            return [
                so.NonlinearConstraint(
                    lambda t: self.constraint_values(t)[0],
                    lo,
                    hi,
                    jac=lambda t: self.constraint_values(t)[1],
                )
            ]
        out = []
        has_lo, has_hi = np.isfinite(lo), np.isfinite(hi)
        if has_lo.any():
            out.append(
                {
                    "type": "ineq",
                    "fun": lambda t: (self.constraint_values(t)[0] - lo)[has_lo],
                    "jac": lambda t: self.constraint_values(t)[1][has_lo],
                }
            )
        if has_hi.any():
            out.append(
                {
                    "type": "ineq",
                    "fun": lambda t: (hi - self.constraint_values(t)[0])[has_hi],
                    "jac": lambda t: -self.constraint_values(t)[1][has_hi],
                }
            )
        return out

    def _side(self, c, side):
        r = len(self.evaluate(self.state(self._theta0), c.quantity).value)
        v = getattr(c, side)
        fill = -np.inf if side == "lower" else np.inf
        return np.full(r, fill) if v is None else np.broadcast_to(np.asarray(v, float), (r,)).copy()


@dataclass(kw_only=True)
class DesignResult(Result):
    """What ``optimise`` returns: a :class:`~weingarten.result.Result` of the net found, with theta.

    The Result's fields describe the equilibrium at theta (its residuals, reactions and members, as
    :func:`weingarten.system.evaluate` measures them, with the multipliers of the design's
    equilibrium); ``converged`` and ``reason`` are scipy's verdict and message (also read as
    ``success`` and ``message``), ``iterations`` the optimiser's, ``seconds`` the whole run's, and
    ``history`` one row per iteration.  The attributes below are the design's own.

    Attributes
    ----------
    net : weingarten.Net
        The net with the parameters found and its nodes at their equilibrium.
    nodes : numpy.ndarray, shape (n, 3)
        The same positions (m).
    theta : numpy.ndarray, shape (p,)
        The parameters found.
    theta_names : list of str
        Their names (:meth:`Parameters.labels`).
    objective : float
        The objective at theta.
    goal_values : dict
        Each goal's final value, by name.
    gradient_norm : float
        The norm of the objective's gradient, less its components pushing against an active bound
        (the KKT measure for bounds).
    violation : float
        The largest constraint violation.
    iterations : int
        The optimiser's iterations (for 'least-squares' its evaluations of the residuals).
    solves : int
        The equilibrium solves.
    seconds : float
        The wall-clock time (s).
    method : str
        The method used.
    history : dict
        One row per iteration (for 'least-squares' per evaluation of the residuals): iteration,
        objective, gradient_norm (projected on the bounds), violation, seconds, solves, each a
        numpy array.
    evaluations : list of dict
        One row per objective evaluation (:attr:`Objective.evaluations`).
    equilibrium : weingarten.design.Equilibrium or None
        The equilibrium at theta.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.design import goals, optimise, parameters
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> res = optimise(net, parameters.force_densities(groups="shared", lower=0.1),
    ...                goals.target_heights([4], [-0.2]))
    >>> res.theta_names, res.nodes[4].round(9).tolist()
    (['q[0]'], [0.5, 0.5, -0.2])
    >>> sorted(res.history)
    ['gradient_norm', 'iteration', 'objective', 'seconds', 'solves', 'violation']
    """

    theta: np.ndarray
    theta_names: list
    objective: float
    goal_values: dict
    gradient_norm: float
    violation: float
    solves: int
    method: str
    evaluations: list = field(default_factory=list)
    equilibrium: Equilibrium | None = None
    solver: str = "design"

    @property
    def success(self) -> bool:
        """The optimiser's verdict (scipy's ``success``): ``converged``.

        Returns
        -------
        bool
            Whether the optimiser converged.

        Examples
        --------
        >>> import weingarten as wg
        >>> from weingarten.design import goals, optimise, parameters
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> res = optimise(net, parameters.force_densities(groups="shared", lower=0.1),
        ...                goals.target_heights([4], [-0.2]))
        >>> res.success == res.converged
        True
        """
        return self.converged

    @property
    def message(self) -> str:
        """The optimiser's message (scipy's): ``reason``.

        Returns
        -------
        str
            Why the optimiser stopped.

        Examples
        --------
        >>> import weingarten as wg
        >>> from weingarten.design import goals, optimise, parameters
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> res = optimise(net, parameters.force_densities(groups="shared", lower=0.1),
        ...                goals.target_heights([4], [-0.2]))
        >>> res.message == res.reason
        True
        """
        return self.reason

    def summary(self) -> str:
        """Return a one-line account of the run.

        Returns
        -------
        str
            Converged or stopped (method: message) after the iterations, the solves and the
            seconds, with the objective, gradient norm and constraint violation.

        Examples
        --------
        >>> import weingarten as wg
        >>> from weingarten.design import goals, optimise, parameters
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> res = optimise(net, parameters.force_densities(groups="shared", lower=0.1),
        ...                goals.target_heights([4], [-0.2]))
        >>> res.summary()
        'converged (least-squares: ...) after ... iterations, ... equilibrium solves, ... s: ...'
        """
        state = "converged" if self.success else "stopped"
        return (
            f"{state} ({self.method}: {self.message}) after {self.iterations} iterations, "
            f"{self.solves} equilibrium solves, {self.seconds:.3f} s: objective "
            f"{self.objective:.10g}, gradient norm {self.gradient_norm:.3e}, constraint violation "
            f"{self.violation:.3e}"
        )


#: a state counts as feasible for the best-so-far record when its largest constraint violation is at
#: most this (in the constraints' own units)
FEASIBLE = 1e-8

#: the optimisers' tolerance by default: SLSQP's line search fails below about 1e-10 ("positive
#: directional derivative") on the rise-bounded arch
DEFAULT_TOL = {"least-squares": 1e-12, "L-BFGS-B": 1e-12, "SLSQP": 1e-10, "trust-constr": 1e-10}


def optimise(
    net: Net,
    parameters,
    goals,
    constraints=(),
    method: str | None = None,
    tol: float | None = None,
    max_iterations: int = 1000,
    options: dict | None = None,
    solve_tol: float = 1e-12,
    callback=None,
    start=None,
) -> DesignResult:
    """Find the parameters that minimise the sum of ``goals`` at equilibrium.

    Subject to ``constraints`` (Bound) and the parameters' bounds.  Each objective evaluation is an
    equilibrium solve (from the last state) and its gradient one adjoint solve.

    Parameters
    ----------
    net : weingarten.Net
        The net as it is (its values are the start; not changed).
    parameters : Parameter or list of Parameter
        What varies (:mod:`weingarten.design.parameters`).
    goals : Goal or list of Goal
        The objective's terms (:mod:`weingarten.design.goals`).
    constraints : Bound or list of Bound, default ()
        The constraints.
    method : str, optional
        'least-squares' (scipy's trust-region reflective Gauss-Newton, the default when every goal
        is a Target and there are no constraints: a shape fit converges quadratically), 'L-BFGS-B'
        (the default otherwise), 'SLSQP' (the default with constraints), 'trust-constr'.
    tol : float, optional
        The optimiser's tolerance (default ``DEFAULT_TOL`` of the method; L-BFGS-B: ftol and gtol;
        SLSQP: ftol; trust-constr: gtol and xtol, and its barrier_tol too; least-squares: xtol, ftol
        and gtol).
    max_iterations : int, default 1000
        The most iterations (scipy.optimize.minimize's maxiter); for 'least-squares' the most
        evaluations (max_nfev).
    options : dict, optional
        Further options of scipy.optimize.minimize (they take precedence over those set from
        ``tol`` and ``max_iterations``; 'least-squares' does not use them).
    solve_tol : float, default 1e-12
        Each equilibrium's residual relative to its largest member force.
    callback : callable, optional
        Called as callback(theta, objective) at every recorded iteration.
    start : None or array_like or str, optional
        None (the net's values), theta itself (shape (p,)), or 'equilibrium': the parameters that
        best balance the net at the shape its position goals ask for (``equilibrium_fit``; the
        exact answer of a shape fit whose target is an equilibrium, found by one sparse linear
        solve).

    Returns
    -------
    DesignResult
        The net found at its equilibrium, theta, the goals' values, the history and scipy's
        verdict.

    Raises
    ------
    ValueError
        When the goals, constraints or parameters are not valid (:class:`Objective`), ``start`` is a
        string other than 'equilibrium' or has the wrong size, the start is outside the bounds,
        the method is unknown, 'least-squares' is asked for with a goal that is not a Target or
        with constraints, or an equilibrium is not found.

    Examples
    --------
    The least material (load path 0.5 S + 1/S, S the sum of q) with the hung node no lower than
    0.5 m below its supports (z = -1/S >= -0.5): S = 2, q = 0.5 N/m each, by SLSQP:

    >>> import numpy as np
    >>> import weingarten as wg
    >>> from weingarten.design import goals, parameters
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> from weingarten.design import optimise
    >>> res = optimise(net, parameters.force_densities(lower=0.1), goals.load_path(),
    ...                constraints=goals.Bound(goals.Positions([4], "z"), lower=-0.5))
    >>> res.method, res.success, res.theta.round(6).tolist()
    ('SLSQP', True, [0.5, 0.5, 0.5, 0.5])
    >>> round(res.objective, 6), round(float(res.nodes[4, 2]), 6)
    (1.5, -0.5)
    """
    t0 = time.perf_counter()
    prob = Objective(net, parameters, goals, constraints, tol=solve_tol)
    theta0 = prob.params.values(net)
    if isinstance(start, str):
        if start != "equilibrium":
            raise ValueError(f"design: start is None, theta or 'equilibrium', not {start!r}")
        theta0 = equilibrium_fit(
            net, prob.params, _target_shape(net, prob.goals), tol=min(tol or 1e-12, 1e-12)
        )
    elif start is not None:
        theta0 = np.asarray(start, float).reshape(-1)
        if theta0.shape != (prob.params.size,):
            raise ValueError(
                f"design: start has {theta0.size} values for {prob.params.size} parameters"
            )
    prob._theta0 = theta0
    bounds = prob.params.bounds(net)
    for (lo, hi), v, name in zip(bounds, theta0, prob.params.labels()):
        if (lo is not None and v < lo) or (hi is not None and v > hi):
            raise ValueError(
                f"design: the start of {name} ({v:g}) is outside its bounds [{lo}, {hi}]"
            )
    if method is None:
        method = (
            "SLSQP"
            if prob.constraints
            else "least-squares"
            if all(isinstance(g, Target) for g in prob.goals)
            else "L-BFGS-B"
        )
    if method not in DEFAULT_TOL:
        raise ValueError(f"design: method {method!r} is not one of {', '.join(DEFAULT_TOL)}")
    tol = DEFAULT_TOL[method] if tol is None else float(tol)
    opts = dict(options or {})
    opts.setdefault("maxiter", max_iterations)
    if method == "L-BFGS-B":
        opts.setdefault("ftol", tol)
        opts.setdefault("gtol", tol)
    elif method == "SLSQP":
        opts.setdefault("ftol", tol)
    elif method == "trust-constr":
        opts.setdefault("gtol", tol)
        opts.setdefault("xtol", tol)
        opts.setdefault("barrier_tol", tol)
        # scipy's interior point stops when the barrier subproblem meets gtol, the barrier still at
        # its start (0.1 by default): started there the rise-bounded arch stopped 2.2e-5 m short of
        # its bound, from 1e-6 2.2e-10 m
        opts.setdefault("initial_barrier_parameter", 1e-6)
    elif method == "least-squares":
        bad = [g.name for g in prob.goals if not isinstance(g, Target)]
        if bad or prob.constraints:
            raise ValueError(
                f"design: method 'least-squares' takes Target goals and bounds only, not "
                f"{', '.join(bad) or 'constraints'}"
            )
    else:
        raise ValueError(
            f"design: method {method!r} is not one of L-BFGS-B, SLSQP, trust-constr, least-squares"
        )
    hist = {
        "iteration": [],
        "objective": [],
        "gradient_norm": [],
        "violation": [],
        "seconds": [],
        "solves": [],
    }

    best = {}  # the best feasible state recorded: returned should a trial point's solve fail

    def record(theta):
        if prob.failed(theta):  # a trial point without an equilibrium: not a state of the run
            return
        f, g = prob.objective(theta)
        v = prob.violation(theta)
        rank = (v > FEASIBLE, f)
        if not best or rank < best["rank"]:
            best.update(rank=rank, theta=np.array(theta, float), iteration=len(hist["iteration"]))
        hist["iteration"].append(len(hist["iteration"]))
        hist["objective"].append(f)
        hist["gradient_norm"].append(float(np.linalg.norm(_projected(g, theta, bounds))))
        hist["violation"].append(v)
        hist["seconds"].append(time.perf_counter() - t0)
        hist["solves"].append(prob.solves)
        if callback is not None:
            callback(theta, f)

    record(theta0)
    prob.trial_failures = []  # from here on a trial point without an equilibrium is stepped back

    def cb(xk, *args):
        record(np.asarray(xk if not hasattr(xk, "x") else xk.x, float))

    has_bounds = any(lo is not None or hi is not None for lo, hi in bounds)
    if (
        method == "least-squares"
    ):  # trust-region reflective Gauss-Newton on the residuals (zero-residual
        lo = [-np.inf if b[0] is None else b[0] for b in bounds]  # fits converge quadratically)
        hi = [np.inf if b[1] is None else b[1] for b in bounds]

        def fun(t):
            r = prob.residuals(t)[0]
            record(np.asarray(t, float))
            return r

        big = (
            prob.params.size > EXACT_TR
            or len(prob.residuals(theta0)[0]) * prob.params.size > MATRIX_FREE
        )
        res = so.least_squares(
            fun,
            theta0,
            jac=lambda t: prob.residuals(t)[1],
            bounds=(lo, hi),
            method="trf",
            xtol=tol,
            ftol=tol,
            gtol=tol,
            max_nfev=max_iterations,
            x_scale=1.0 if big else "jac",
            tr_solver="lsmr" if big else "exact",
        )
        res.nit = int(res.nfev)
    else:
        res = so.minimize(
            prob.objective,
            theta0,
            jac=True,
            method=method,
            bounds=bounds if has_bounds or method == "L-BFGS-B" else None,
            constraints=prob.scipy_constraints(method),
            options=opts,
            callback=cb,
        )
    theta = np.asarray(res.x, float)
    if prob.failed(theta):  # the optimiser stopped on a point without an equilibrium
        theta = best["theta"]
        res.success = False
        res.message = (
            f"{res.message}; it stopped at a trial point without an equilibrium: returned the "
            f"best state so far (iteration {best['iteration']})"
        )
    f, g = prob.objective(theta)
    eq = prob.state(theta)
    if hist["objective"][-1] != f:
        record(theta)
    found = eq.net.copy()
    found.nodes[...] = eq.X
    state = evaluate(found, eq.X.copy(), np.inf, "design", 0, t0, multipliers=eq.mu)
    kept = {f.name: getattr(state, f.name) for f in fields(Result) if f.init and f.name != "solver"}
    kept.update(
        converged=bool(res.success),
        reason=str(res.message),
        iterations=int(getattr(res, "nit", len(hist["iteration"]) - 1)),
        seconds=time.perf_counter() - t0,
        history={k: np.asarray(v) for k, v in hist.items()},
        stats={
            "failed_trial_points": len(prob.trial_failures),
            "first_failure": prob.trial_failures[0]["error"] if prob.trial_failures else "",
        },
    )
    return DesignResult(
        **kept,
        theta=theta,
        theta_names=prob.params.labels(),
        objective=f,
        goal_values=dict(prob._entry(theta)["goal_values"]),
        gradient_norm=float(np.linalg.norm(_projected(g, theta, bounds))),
        violation=prob.violation(theta),
        solves=prob.solves,
        method=method,
        evaluations=prob.evaluations,
        equilibrium=eq,
    )


#: fields the nodal forces are linear in (at fixed positions): the equilibrium residual at a target
#: shape is then linear in them, the basis of ``equilibrium_fit``
FORCE_LINEAR = {
    "q",
    "triangle_stress",
    "triangle_weight",
    "triangle_pressure",
    "fold_S",
    "cable_tension",
    "elastic_EA",
    "stress_law.T0",
    "stress_law.w",
    "pressure_law.p0",
    "pressure_law.gamma",
    "loads",
}


def equilibrium_fit(net: Net, parameters, target, tol: float = 1e-12) -> np.ndarray:
    """Return the theta that best balances the net at the shape ``target``.

    The least-squares solution of R_F(target, theta) = 0 within the parameters' bounds (the normal
    equations by sparse LU, then scipy lsq_linear on the sparse d R_F/d theta where a bound is
    violated).  The nodal forces are linear in force densities, film stresses, fold S, pressures,
    cable tensions, EA and loads, so this is a linear problem, solved directly; when the target is
    an equilibrium of some theta it is that theta (a shape fit's exact answer), otherwise the start
    of a fit by ``optimise``.  Nets with constraints (bars, slides, volume) and other parameters are
    refused.

    Parameters
    ----------
    net : weingarten.Net
        The net (its held coordinates are kept).
    parameters : Parameter or list of Parameter or Parameters
        What varies: fields the forces are linear in (``FORCE_LINEAR``).
    target : array_like, shape (n, 3)
        The shape (m).
    tol : float, default 1e-12
        The tolerances of lsq_linear, where it is needed.

    Returns
    -------
    numpy.ndarray, shape (p,)
        The parameters' values.

    Raises
    ------
    ValueError
        When a parameter's field is not one the forces are linear in, the net has constraints, the
        target is not a finite (n, 3) array, or the shape does not determine the parameters (one
        acts on no free coordinate there, or SuperLU finds the normal equations exactly
        singular; a rank deficiency it does not detect gives one of the balancing theta).

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> from weingarten.design import goals, parameters
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> from weingarten.design import equilibrium_fit
    >>> target = net.nodes.copy()
    >>> target[4, 2] = -0.2
    >>> theta = equilibrium_fit(net, parameters.force_densities(groups="shared"), target)
    >>> theta.round(9).tolist()  # z = -1 / (4 q)
    [1.25]
    """
    prm = parameters if isinstance(parameters, Parameters) else Parameters(parameters, net)
    bad = [p.field for p in prm.items if p.field not in FORCE_LINEAR]
    if bad:
        raise ValueError(f"equilibrium_fit: the forces are not linear in {', '.join(bad)}")
    if any(isinstance(g, ConstraintGroup) and g.features() for g in net.groups.values()):
        raise ValueError(
            "equilibrium_fit: nets with constraints (bars, slides, a volume) are not handled"
        )
    X = np.where(net.fixed, net.nodes, np.asarray(target, float))
    if X.shape != net.nodes.shape or not np.isfinite(X).all():
        raise ValueError(
            f"equilibrium_fit: the target must be a finite array of shape {net.nodes.shape}"
        )
    F = np.flatnonzero(~net.fixed.reshape(-1))
    R = forces_ref(net, X).reshape(-1)[F]
    cols = []
    for p, P in zip(prm.items, prm.matrices):
        if p.field == "loads":
            dF = sps.identity(3 * net.n_nodes, format="csr")
        else:
            dF = field_owner(net, p.field).force_derivative(X, p.field).tocsr()
        cols.append(dF[F] @ P)
    A = sps.hstack(cols).tocsr()
    theta0 = prm.values(net)
    lo = np.array([-np.inf if b[0] is None else b[0] for b in prm.bounds(net)])
    hi = np.array([np.inf if b[1] is None else b[1] for b in prm.bounds(net)])
    # R(theta) = R(theta0) + A (theta - theta0) = 0: the normal equations, factorised (sparse LU; A
    # has a few nonzeros per column), then lsq_linear from there only when a bound is violated
    b = A @ theta0 - R
    from scipy.sparse.linalg import splu

    AtA = (A.T @ A).tocsc()
    zero = np.flatnonzero(AtA.diagonal() == 0)
    if len(zero):
        raise ValueError(
            f"equilibrium_fit: {prm.labels()[int(zero[0])]} acts on no free coordinate at this "
            f"shape (its elements join held nodes only, or their force vanishes there: a flat "
            f"fold, a bar at its rest length): nothing determines it"
        )
    try:
        theta = splu(AtA).solve(A.T @ b)
    except RuntimeError as exc:
        raise ValueError(
            f"equilibrium_fit: the parameters are not determined by the shape ({exc})"
        ) from None
    if np.any(theta < lo) or np.any(theta > hi):
        theta = so.lsq_linear(A, b, bounds=(lo, hi), lsmr_tol=tol, tol=tol, max_iter=10000).x
    return theta


def _target_shape(net, goals) -> np.ndarray:
    """Return the positions the goals' Target(Positions) ask for, the net's nodes elsewhere."""
    X = net.nodes.copy().reshape(-1)
    found = False
    for g in goals:
        if isinstance(g, Target) and isinstance(g.quantity, Positions):
            q = g.quantity
            nodes = (
                np.arange(net.n_nodes)
                if q.nodes is None
                else np.atleast_1d(np.asarray(q.nodes, np.int64))
            )
            cols = (3 * nodes[:, None] + np.array(["xyz".index(c) for c in q.coords])).ravel()
            X[cols] = (
                np.broadcast_to(np.asarray(g.target, float), cols.shape)
                if np.ndim(g.target) == 0
                else np.asarray(g.target, float).reshape(-1)
            )
            found = True
    if not found:
        raise ValueError(
            "design: start='equilibrium' needs a Target of positions (the shape to balance)"
        )
    return X.reshape(-1, 3)


def _projected(g, theta, bounds):
    """Return the gradient less its components pushing against an active bound.

    The KKT measure for bounds.
    """
    g = np.asarray(g, float).copy()
    for k, (lo, hi) in enumerate(bounds):
        if lo is not None and theta[k] <= lo and g[k] > 0:
            g[k] = 0.0
        if hi is not None and theta[k] >= hi and g[k] < 0:
            g[k] = 0.0
    return g


def gradient(net: Net, parameters, goals, tol: float = 1e-12) -> tuple:
    """Return the objective of ``goals`` at the net's current parameters, its gradient, the state.

    Parameters
    ----------
    net : weingarten.Net
        The net (its values are theta).
    parameters : Parameter or list of Parameter or Parameters
        What varies.
    goals : Goal or list of Goal
        The objective's terms.
    tol : float, default 1e-12
        The equilibrium's residual relative to its largest member force.

    Returns
    -------
    objective : float
        The sum of the goals.
    gradient : numpy.ndarray, shape (p,)
        The derivative d objective / d theta, by the adjoint.
    equilibrium : weingarten.design.Equilibrium
        The state.

    Raises
    ------
    ValueError
        When the goals or parameters are not valid (:class:`Objective`) or no equilibrium is found.

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> from weingarten.design import goals, parameters
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> from weingarten.design import gradient
    >>> f, g, eq = gradient(net, parameters.force_densities(groups="shared"),
    ...                     goals.target_heights([4], [-0.2]))
    >>> round(f, 12), g.round(12).tolist(), eq.X[4].round(12).tolist()
    (0.00125, [-0.0125], [0.5, 0.5, -0.25])
    """
    prob = Objective(net, parameters, goals, tol=tol)
    theta = prob.params.values(net)
    f, g = prob.objective(theta)
    return f, g, prob.state(theta)


__all__ = ["optimise", "gradient", "equilibrium_fit", "DesignResult", "Objective", "Parameter"]
