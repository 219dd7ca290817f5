"""The equilibrium system every solver shares, knowing no solver.

For a net (:class:`~weingarten.net.Net`) and a state X (n, 3) m, this module gives what Newton's method, the
certificates, the design adjoint and Newton-Krylov all need:

- the total nodal force f(X) (N) from the element groups' numpy reference kernels (:func:`forces_ref`) and its
  sparse Jacobian df/dx (:func:`jacobian`);
- the projection groups (the regularised film nodes) applied to a residual and its Jacobian (:func:`project`);
- the constraint groups' rows stacked (:class:`Constraints`: c(x) = 0, dc/dx, the Hessian terms, scales);
- the residual's scale, the largest member force, as the relaxation measures it (:func:`reference_force`);
- the :class:`~weingarten.result.Result` of a state (:func:`result_of_state`, :func:`evaluate`).

Equilibrium is R = f(x) + (dc/dx)^T mu = 0 on the free coordinates, c(x) = 0.
"""

from __future__ import annotations

import time

import numpy as np
import scipy.sparse as sps

from weingarten.elements.base import ConstraintGroup, ForceGroup, ProjectionGroup, ReactionGroup
from weingarten.net import Net
from weingarten.result import Result


def unsupported(net: Net) -> list[str]:
    """Names of the net's groups that Newton cannot handle: those of no kind the equilibrium system knows (a
    force, constraint or projection group has, by its kind, its reference forces and Jacobian, its equations, or
    its projection: :mod:`weingarten.elements.base`)."""
    return [g.NAME for g in net.groups.values() if not isinstance(g, KNOWN_KINDS)]


#: the kinds of element group the equilibrium system takes
KNOWN_KINDS = (ForceGroup, ConstraintGroup, ProjectionGroup)


def forces_ref(net: Net, X) -> np.ndarray:
    """Total nodal force (n, 3) N at positions X, from the groups' numpy reference kernels (without the
    constraints' multiplier forces)."""
    X = np.asarray(X, float)
    f = net.loads.copy()
    for g in net.groups.values():
        if len(g) and not isinstance(g, ProjectionGroup):
            f += g.forces_ref(X)
    return f


def jacobian(net: Net, X) -> sps.csr_matrix:
    """d f / d x (3n x 3n, sparse) at X, without the constraints' Hessian terms."""
    n3 = 3 * net.n_nodes
    J = sps.csr_matrix((n3, n3))
    for g in net.groups.values():
        if len(g) and not isinstance(g, ProjectionGroup):
            J = J + g.jacobian(np.asarray(X, float))
    return J.tocsr()


def projections(net: Net) -> list:
    """The groups that transform the total force (film_tangent: the regularised film nodes' force balance is
    the film's along the normal and the regularising springs' in the tangent plane), applied to
    f + (dc/dx)^T mu as the relaxation applies them to its force."""
    return [g for g in net.groups.values() if isinstance(g, ProjectionGroup) and len(g)]


def project(net: Net, X, R, J=None, GT=None):
    """R (flat 3n) projected by the net's projection groups; with J (d R/d x) and GT ((dc/dx)^T, 3n x k) also
    their projected counterparts: returns R, or (R, J, GT)."""
    X = np.asarray(X, float)
    for g in projections(net):
        Rn = R.reshape(-1, 3)
        if J is not None:
            J = g.project_jacobian(X, Rn, J)
            if GT is not None and GT.shape[1]:
                GT = g.project_columns(X, GT)
        R = g.project_ref(X, Rn).reshape(-1)
    return R if J is None else (R, J, GT)


def reference_force(net: Net, X, C=None, mu=None, sizes=None) -> float:
    """The residual's scale (N), as relax measures it: the largest nodal load or member force at X, with the
    multipliers' member forces (bars) where constraints C carry multipliers mu."""
    out = (
        float(np.linalg.norm(net.loads, axis=1).max()) if net.loads.size else 0.0
    )  # as relax: per node
    for g in net.groups.values():
        if len(g) and g.features():
            out = max(out, g.max_force_ref(X))
    if C is not None:
        for g, m in zip(C.groups, C.split(mu, sizes)):
            out = max(out, g.multiplier_max_force(X, m))
    return max(out, np.finfo(float).tiny)


class Constraints:
    """The constraint groups' rows stacked: values, gradient, Hessian, scales, multipliers by group."""

    def __init__(self, net: Net):
        self.groups = [
            g for g in net.groups.values() if isinstance(g, ConstraintGroup) and g.features()
        ]
        self.n3 = 3 * net.n_nodes

    def sizes(self, X):
        return [len(g.constraint_values(X)) for g in self.groups]

    def values(self, X):
        return (
            np.concatenate([g.constraint_values(X) for g in self.groups])
            if self.groups
            else np.zeros(0)
        )

    def gradient(self, X):
        if not self.groups:
            return sps.csr_matrix((0, self.n3))
        return sps.vstack([g.constraint_gradient(X) for g in self.groups]).tocsr()

    def split(self, mu, sizes):
        out, k = [], 0
        for s in sizes:
            out.append(mu[k : k + s])
            k += s
        return out

    def hessian(self, X, mu, sizes):
        H = sps.csr_matrix((self.n3, self.n3))
        for g, m in zip(self.groups, self.split(mu, sizes)):
            H = H + g.constraint_hessian(X, m)
        return H

    def scale(self, X):
        return (
            np.concatenate([g.constraint_scale(X) for g in self.groups])
            if self.groups
            else np.zeros(0)
        )


def evaluate(net: Net, X, tol: float, solver: str, iterations: int, t0: float) -> Result:
    """The Result of positions X found by another solver (a direct or multilevel solve): residuals, reactions,
    members and the residual measured as relax and newton measure it; converged when it meets tol.  Nets with
    constraints or projections are not taken (their multipliers come from their own solvers)."""
    if projections(net) or any(g.CONSTRAINT and g.features() for g in net.groups.values()):
        raise ValueError(
            "evaluate: a net with constraints or regularised film nodes needs its solver's multipliers"
        )
    C = Constraints(net)
    free = ~net.fixed.reshape(-1)
    X = np.asarray(X, float)
    fr = reference_force(net, X)
    R = forces_ref(net, X).reshape(-1)
    res = float(np.sqrt((np.where(free, R, 0.0).reshape(-1, 3) ** 2).sum(1)).max()) / fr
    ok = res <= tol
    hist = {"iteration": [iterations], "residual": [res], "time": [time.perf_counter() - t0]}
    r = result_of_state(
        net,
        C,
        X,
        np.zeros(0),
        [],
        free,
        ok,
        "converged" if ok else f"the {solver} solve's residual {res:.2e} is above tol {tol:g}",
        iterations,
        t0,
        hist,
        fr,
    )
    r.solver = solver
    return r


def is_symmetric(A) -> bool:
    """A (sparse) is symmetric to rounding: its forces come from a potential (no height law of stress or
    pressure, no follower load), so CHOLMOD may take -A."""
    d = abs(A - A.T)
    return d.nnz == 0 or d.max() <= 1e-12 * abs(A).max()


def result_of_state(net, C, X, mu, sizes, free, ok, reason, it, t0, hist, fr) -> Result:
    """The Result of state X with multipliers mu (split by group as ``sizes``) of the constraints C: forces,
    reactions (held coordinates and reaction constraints), the groups' member fields and the residual over the
    free coordinates ``free`` relative to the reference force fr (N); the stop (ok, reason, iterations it, the
    start time t0, the history hist) as the solver reports it."""
    f = forces_ref(net, X)
    held = net.fixed
    members = {}
    member_f = f.copy()
    reaction_f = np.zeros_like(f)
    for g, m in zip(C.groups, C.split(mu, sizes)):
        gf = (g.constraint_gradient(X).T @ m).reshape(-1, 3)
        if isinstance(g, ReactionGroup):
            reaction_f += gf
        else:
            member_f += gf
        members.update(g.multiplier_fields(X, m))
    for g in net.groups.values():
        if len(g):
            for key, val in g.result_fields(X, None).items():
                members.setdefault(key, val)
    residuals = np.where(
        held, 0.0, project(net, X, (member_f + reaction_f).reshape(-1)).reshape(-1, 3)
    )
    reactions = np.where(held, -member_f, reaction_f)
    rn = np.sqrt((residuals**2).sum(1))
    cerr = max((g.constraint_error(X) for g in C.groups), default=0.0)
    res = float(rn.max()) / fr
    return Result(
        nodes=X,
        residuals=residuals,
        reactions=reactions,
        converged=ok,
        reason=reason,
        iterations=it,
        seconds=time.perf_counter() - t0,
        residual=max(res, cerr),
        reference_force=fr,
        worst_node=int(np.argmax(rn)),
        resets=0,
        features=net.features,
        history={k_: np.asarray(v) for k_, v in hist.items()},
        members=members,
        force_residual=res,
        constraint_error=float(cerr),
        solver="newton",
        net=net,
    )
