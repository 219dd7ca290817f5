"""The equilibrium as a function of its parameters, and its exact derivatives by the
implicit-function theorem.

Equilibrium (the Newton reference's equations, :mod:`weingarten.solvers.newton`): on the free
coordinates F,

    R_F(x, mu, theta) = f_F(x, theta) + G_F(x)^T mu = 0,      c(x, theta) = 0,

with f the nodal forces of every element group plus the loads, c the constraint groups' equations
(bars of fixed length, slides, a prescribed volume) and mu their multipliers.  Its Jacobian in z =
(x_F, mu),

    K = [[J_FF + H_FF(mu), G_F^T], [G_F, 0]],     J = d f/d x,  H = sum_k mu_k d^2 c_k/d x^2,

is factorised once at the converged state.  For a quantity h(x, mu, theta) the derivative with
respect to a field theta of the net (q of springs, T of film triangles, S of folds, p, cable
tensions, bar lengths, loads, held coordinates) is

    dh/dtheta = dh/dtheta|_direct - a^T B,    K^T a = (dh/dz)^T,    B = [d R_F/d theta; d c/d theta]

(the adjoint: one solve per row of h, any number of parameters), or dz/dtheta = -K^{-1} B (forward:
one solve per parameter).  The groups supply d f/d x (``jacobian``, exact for every group), d f/d
theta (``force_derivative``) and d c/d theta (``constraint_derivative``).  A springs-only net with
fixed loads and held coordinates is linear: K = -L_FF per coordinate (L the q-weighted graph
Laplacian), factorised once per coordinate, shared by the forward solve (the force density method)
and every derivative.

Units: x in m, f in N; a derivative has the unit of h over that of the field.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sps
from scipy.sparse.linalg import splu

from weingarten.net import Net
from weingarten.solvers.direct import coordinate_groups, is_linear, laplacian
from weingarten.solvers.factor import factorise
from weingarten.solvers.newton import newton
from weingarten.solvers.relax import relax
from weingarten.system import Constraints, forces_ref, jacobian, unsupported

#: the net's own fields besides the element groups': the nodal loads (N) and the held coordinates
#: (m), both (n, 3) flattened to 3n values
NET_FIELDS = {"loads": "N", "nodes": "m"}
#: a pivot of the factorised Jacobian smaller than this times the largest is a mechanism
PIVOT_RATIO = 1e-13


class Mechanism(ValueError):
    """The equilibrium's Jacobian is singular at the state: the state does not determine the
    parameters' effect."""


def field_owner(net: Net, name: str):
    """The group that owns field ``name`` (or None for 'loads' and 'nodes'); ValueError when no
    group of the net has a derivative with respect to it."""
    if name in NET_FIELDS:
        return None
    for g in net.groups.values():
        if name in type(g).DERIVATIVES and (len(g) or g.features()):
            return g
    known = sorted(
        set(NET_FIELDS)
        | {k for g in net.groups.values() if len(g) or g.features() for k in type(g).DERIVATIVES}
    )
    raise ValueError(
        f"design: the net has no parameter field {name!r} (its fields: {', '.join(known)})"
    )


def field_values(net: Net, name: str) -> np.ndarray:
    g = field_owner(net, name)
    if g is None:
        return (net.loads if name == "loads" else net.nodes).reshape(-1).copy()
    return g.field_values(name)


def set_field_values(net: Net, name: str, values) -> None:
    values = np.asarray(values, float)
    g = field_owner(net, name)
    if g is None:
        target = net.loads if name == "loads" else net.nodes
        target[...] = values.reshape(target.shape)
        return
    g.set_field_values(name, values)


class Equilibrium:
    """A converged state of a net with its factorised Jacobian: the derivatives of any quantity of
    it.

    ``Equilibrium(net, X, tol=1e-8)`` checks that X (n, 3) is an equilibrium (the largest
    out-of-balance force at a free coordinate below tol times the largest member force, every
    constraint met to tol), finds the multipliers (least squares: exact at an equilibrium), and
    factorises K; it raises ValueError when X is not an equilibrium (naming the node) and
    :class:`Mechanism` when K is singular."""

    def __init__(self, net: Net, X, tol: float = 1e-8, _linear_lu=None):
        self.net = net
        X = np.asarray(X, float)
        if X.shape != net.nodes.shape:
            raise ValueError(f"design: X has shape {X.shape}, the net has {net.nodes.shape}")
        if not np.isfinite(X).all():
            bad = int(np.flatnonzero(~np.isfinite(X).all(axis=1))[0])
            raise ValueError(f"design: node {bad} has a non-finite coordinate {X[bad].tolist()}")
        self.X = X
        self.n3 = 3 * net.n_nodes
        self.free = ~net.fixed.reshape(-1)
        self.F = np.flatnonzero(self.free)
        self.linear = is_linear(net) and not len(net.slide_nodes)
        bad = unsupported(net)
        if bad:
            raise ValueError(
                f"design: the element group{'s' if len(bad) > 1 else ''} "
                f"{', '.join(map(repr, bad))} supplies no reference forces or Jacobian, so it has "
                f"no derivatives"
            )
        self._C = Constraints(net)
        self._sizes = self._C.sizes(X)
        self.k = int(sum(self._sizes))
        self._J = None
        f = self.forces().reshape(-1)
        self.G = self._C.gradient(X)
        self.mu = np.zeros(self.k)
        if self.k:
            GF = self.G[:, self.F]
            try:
                self.mu = -splu((GF @ GF.T).tocsc()).solve(np.asarray(GF @ f[self.F]).ravel())
            except RuntimeError:
                empty = np.flatnonzero(np.asarray(abs(GF).sum(axis=1)).ravel() == 0)
                which = (
                    f"constraint row {int(empty[0])} acts on no free coordinate"
                    if len(empty)
                    else "the constraints are redundant (their gradients are linearly dependent)"
                )
                raise Mechanism(
                    f"design: {which}, so their multipliers are not determined"
                ) from None
        R = f + (self.G.T @ self.mu if self.k else 0.0)
        self.reference_force = self._reference_force()
        rn = np.abs(np.where(self.free, R, 0.0)).reshape(-1, 3).max(axis=1)
        self.residual = float(rn.max()) / self.reference_force if len(rn) else 0.0
        self.constraint_error = max((g.constraint_error(X) for g in self._C.groups), default=0.0)
        if self.residual > tol or self.constraint_error > tol:
            worst = int(np.argmax(rn))
            what = (
                f"residual {self.residual:.3e} of the largest member force at node {worst}"
                if self.residual > tol
                else f"constraint error {self.constraint_error:.3e}"
            )
            raise ValueError(
                f"design: the state is not an equilibrium ({what}, above {tol:g}): relax or solve "
                f"it first; a derivative there would be the derivative of nothing"
            )
        self._lu = _linear_lu if _linear_lu is not None else self._factorise()

    # ------------------------------------------------------------------ state
    def forces(self, X=None) -> np.ndarray:
        return forces_ref(self.net, self.X if X is None else X)

    def _reference_force(self) -> float:
        net, X = self.net, self.X
        out = float(np.linalg.norm(net.loads, axis=1).max()) if net.loads.size else 0.0
        for g in net.groups.values():
            if len(g) and g.features():
                out = max(out, g.max_force_ref(X))
        for g, m in zip(self._C.groups, self._C.split(self.mu, self._sizes)):
            out = max(out, g.multiplier_max_force(X, m))
        return max(out, np.finfo(float).tiny)

    @property
    def J(self) -> sps.csr_matrix:
        """d(f + G^T mu)/dx (3n x 3n) at the state: the groups' Jacobians and the constraints'
        Hessians."""
        if self._J is None:
            if self.linear:
                self._J = -sps.kron(laplacian(self.net), sps.identity(3), format="csr")
            else:
                self._J = (
                    jacobian(self.net, self.X) + self._C.hessian(self.X, self.mu, self._sizes)
                ).tocsr()
        return self._J

    # ------------------------------------------------------------------ the factorisation
    def _factorise(self):
        if self.linear:
            return linear_factors(self.net)
        F = self.F
        JFF = self.J[F][:, F].tocsc()
        K = sps.bmat([[JFF, self.G[:, F].T], [self.G[:, F], None]], format="csc") if self.k else JFF
        if K.shape[0] == 0:
            return None
        try:
            lu = splu(K)
        except RuntimeError as exc:  # SuperLU: 'Factor is exactly singular'
            raise Mechanism(
                f"design: the Jacobian of the equilibrium is singular ({exc}): a mechanism (a free "
                f"motion with no stiffness, so the equilibrium does not determine it)"
            ) from None
        d = np.abs(lu.U.diagonal())
        if d.min() <= PIVOT_RATIO * d.max():
            worst = int(
                np.flatnonzero(lu.perm_c == np.argmin(d))[0]
            )  # U's column j is K's perm_c^-1 (j)
            where = (
                f"free coordinate {'xyz'[F[worst] % 3]} of node {F[worst] // 3}"
                if worst < len(F)
                else f"constraint row {worst - len(F)}"
            )
            raise Mechanism(
                f"design: the Jacobian of the equilibrium is singular to working precision (pivot "
                f"ratio {d.min() / d.max():.1e}, near {where}): a mechanism, the state does not "
                f"determine the parameters' effect"
            )
        return lu

    def _solve(self, rhs: np.ndarray, transpose: bool = False) -> np.ndarray:
        """K^{-1} rhs (or K^{-T} rhs) for rhs of shape (|F| + k,) or (|F| + k, r)."""
        if self._lu is None:
            return np.zeros_like(rhs)
        if self.linear:  # K = -L_FF (x) I: symmetric, per coordinate
            out = np.zeros_like(rhs)
            coord = self.F % 3
            for c, (_rows, lu) in enumerate(self._lu):
                if lu is not None:
                    sel = coord == c
                    out[sel] = -lu.solve(rhs[sel])
            return out
        return self._lu.solve(rhs, trans="T" if transpose else "N")

    # ----------------------------------------------------------------- derivatives of the equations
    def B(self, name: str) -> tuple:
        """(d(f + G^T mu)/d theta (3n x m), d c/d theta (k x m)) for the field ``name`` (m values);
        computed once."""
        cache = self.__dict__.setdefault("_B", {})
        if name not in cache:
            dF, dc = self._B_of(name)
            cache[name] = (dF.tocsr(), dc.tocsr(), dF.tocsr()[self.F], dF.tocsr()[self.F].T.tocsr())
        return cache[name][:2]

    def _BF(self, name: str) -> tuple:
        """(d R_F/d theta, its transpose), cached."""
        self.B(name)
        return self._B[name][2:]

    def _B_of(self, name: str) -> tuple:
        net, X = self.net, self.X
        if name == "loads":
            return sps.identity(self.n3, format="csr"), sps.csr_matrix((self.k, self.n3))
        if (
            name == "nodes"
        ):  # the held coordinates as parameters: every position's effect on R and c
            return self.J, (self.G if self.k else sps.csr_matrix((0, self.n3)))
        g = field_owner(net, name)
        dF = g.force_derivative(X, name).tocsr()
        rows = [
            g_.constraint_derivative(X, name) if g_ is g else sps.csr_matrix((s, dF.shape[1]))
            for g_, s in zip(self._C.groups, self._sizes)
        ]
        dc = sps.vstack(rows).tocsr() if rows else sps.csr_matrix((0, dF.shape[1]))
        return dF, dc

    def adjoint(self, hx, hmu=None) -> np.ndarray:
        """a = K^{-T} (dh/dz)^T ((|F| + k) x r) for r quantities with dh/dx = hx (r x 3n, or (3n,)
        for one) and dh/dmu = hmu (r x k): r solves with the factorised Jacobian."""
        hx = _rows(hx, self.n3)
        rhs = np.zeros((len(self.F) + self.k, hx.shape[0]))
        rhs[: len(self.F)] = hx[:, self.F].T
        if hmu is not None and self.k:
            rhs[len(self.F) :] = _rows(hmu, self.k).T
        return self._solve(rhs, transpose=True)

    def chain(self, name: str, a, hx, htheta=None) -> np.ndarray:
        """dh/d theta (r x m) for the field ``name`` from the adjoint a of those r quantities
        (``adjoint``), their dh/dx (for held coordinates as parameters) and their direct derivative
        htheta (r x m)."""
        dF, dc = self.B(name)
        out = np.asarray(-(self._BF(name)[1] @ a[: len(self.F)]).T)
        if self.k:
            out = out - np.asarray((dc.T @ a[len(self.F) :]).T)
        if (
            name == "nodes"
        ):  # held coordinates move the quantity directly too (and only they are inputs)
            out = out + _rows(hx, self.n3)
            out[:, self.F] = 0.0
        if htheta is not None:
            out = out + _rows(htheta, out.shape[1])
        return out

    def gradient(self, name: str, hx, hmu=None, htheta=None) -> np.ndarray:
        """dh/d theta (r x m) of r quantities with partial derivatives hx = dh/dx (r x 3n, or (3n,)
        for one), hmu = dh/dmu (r x k), htheta = dh/dtheta|_direct (r x m), by the adjoint (r
        solves)."""
        return self.chain(name, self.adjoint(hx, hmu), hx, htheta)

    def forward(self, name: str, v) -> tuple:
        """(dx (3n,), dmu (k,)) = the change of the state for a change v (m,) of the field ``name``:
        one solve (the Jacobian-vector product of the equilibrium)."""
        dF, dc = self.B(name)
        rhs = np.zeros(len(self.F) + self.k)
        rhs[: len(self.F)] = self._BF(name)[0] @ v
        if self.k:
            rhs[len(self.F) :] = dc @ v
        z = -self._solve(rhs)
        dx = np.zeros(self.n3)
        dx[self.F] = z[: len(self.F)]
        if name == "nodes":
            dx += np.where(self.free, 0.0, v)
        return dx, z[len(self.F) :]

    def sensitivity(self, name: str, columns=None) -> tuple:
        """(dx/d theta (3n x p), dmu/d theta (k x p)) for the given columns of field ``name``
        (default: all), by forward solves (p of them): the direct derivative of the equilibrium."""
        dF, dc = self.B(name)
        if columns is not None:
            dF, dc = dF[:, columns], dc[:, columns]
        rhs = np.zeros((len(self.F) + self.k, dF.shape[1]))
        rhs[: len(self.F)] = dF[self.F].toarray()
        if self.k:
            rhs[len(self.F) :] = dc.toarray()
        z = -self._solve(rhs)
        dx = np.zeros((self.n3, dF.shape[1]))
        dx[self.F] = z[: len(self.F)]
        if name == "nodes":
            cols = np.arange(self.n3) if columns is None else np.asarray(columns)
            dx[cols, np.arange(len(cols))] += np.where(self.free[cols], 0.0, 1.0)
        return dx, z[len(self.F) :]


def _rows(a, width) -> np.ndarray:
    a = a.toarray() if sps.issparse(a) else np.asarray(a, float)
    return a.reshape(1, width) if a.ndim == 1 else a


def linear_factors(net: Net, Lp=None) -> list:
    """[(free rows, factor of L_FF)] per coordinate of a springs-only net (None where every node is
    held; the coordinates with the same free nodes share one factorisation), or :class:`Mechanism`
    naming the node a free coordinate of which nothing holds.  Lp: the net's Laplacian, when the
    caller has it.

    SuperLU, not CHOLMOD: an optimiser stopping at a flat minimum sees the objective's rounding, and
    on Liew's arch (100 vertices) CHOLMOD's (its fill-reducing ordering's) rounding moved L-BFGS-B's
    stop from 8e-12 to 1.2e-7 of the optimal q, where the solves themselves agree to 1.5e-14."""
    Lp = (laplacian(net) if Lp is None else Lp).tocsc()
    out = [(np.zeros(0, np.int64), None)] * 3
    for F, cs in coordinate_groups(net.fixed):
        axes = "".join("xyz"[c] for c in cs)
        LFF = Lp[F][:, F].tocsc()
        diag = LFF.diagonal()
        if np.any(diag == 0):
            i = int(F[np.flatnonzero(diag == 0)[0]])
            raise Mechanism(
                f"design: node {i} is free in {axes[0]} and no spring holds it: a "
                f"mechanism (the equilibrium does not determine it, so it has no derivative)"
            )
        try:
            f = factorise(LFF, backend="superlu")
        except RuntimeError as exc:
            raise Mechanism(
                f"design: the stiffness of the free {axes} coordinates is singular ({exc}): a "
                f"mechanism, some free nodes are tied to no support"
            ) from None
        ratio = f.pivot_ratio()
        if ratio <= PIVOT_RATIO:
            raise Mechanism(
                f"design: the stiffness of the free {axes} coordinates is singular to working "
                f"precision (pivot ratio {ratio:.1e}): a mechanism"
            )
        for c in cs:
            out[c] = (F, f)
    return out


def solve(net: Net, x0=None, tol: float = 1e-12) -> Equilibrium:
    """The equilibrium of ``net`` (starting from x0, default its nodes) with its factorised
    Jacobian.

    A springs-only net is solved directly (the force density method, the factorisation kept for the
    derivatives); any other by Newton (tol relative to the largest member force), after a relaxation
    when Newton from x0 fails.  ValueError when neither converges."""
    if is_linear(net) and not len(net.slide_nodes):
        net.validate()
        Lp = laplacian(net).tocsr()
        factors = linear_factors(net, Lp)
        X = net.nodes.copy()
        for c, (F, lu) in enumerate(factors):
            if lu is None:
                continue
            H = np.flatnonzero(net.fixed[:, c])
            rhs = net.loads[F, c] - Lp[F][:, H] @ net.nodes[H, c]
            X[F, c] = lu.solve(rhs)
        return Equilibrium(net, X, tol=max(1e3 * tol, 1e-9), _linear_lu=factors)
    if (
        x0 is not None
    ):  # a start from the last state keeps the net's own held coordinates (supports move)
        x0 = np.where(net.fixed, net.nodes, np.asarray(x0, float))
    r = newton(net, tol=tol, x0=x0)
    if not r.converged:
        rr = relax(net, tol=1e-8, x0=x0) if x0 is not None else relax(net, tol=1e-8)
        r = newton(net, tol=tol, x0=rr.nodes)
        if not r.converged:
            raise ValueError(
                f"design: no equilibrium found for these parameters (Newton: {r.reason}, residual "
                f"{r.residual:.2e} at node {r.worst_node})"
            )
    return Equilibrium(net, r.nodes, tol=max(1e3 * tol, 1e-9))
