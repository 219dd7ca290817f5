"""The equilibrium as a function of its parameters, and its exact derivatives.

The derivatives are those of the implicit-function theorem.  Equilibrium (the Newton reference's
equations, :mod:`weingarten.solvers.newton`): on the free coordinates F,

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

Examples
--------
A node hung from four corners by springs of q = 1, 2, 3, 4 N/m under 1 N: its height is
z = -1 / sum q = -0.1 m, and dz/dq_e = 1 / (sum q)^2 = 0.01 m^2/N for every spring:

>>> import numpy as np
>>> import weingarten as wg
>>> from weingarten.design import solve
>>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
>>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
>>> eq = solve(net)
>>> round(float(eq.X[4, 2]), 12)
-0.1
>>> hx = np.zeros(15)
>>> hx[14] = 1.0  # h = z of node 4: dh/dx
>>> eq.gradient("q", hx).round(12).tolist()
[[0.01, 0.01, 0.01, 0.01]]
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
    """The error of an equilibrium whose Jacobian is singular at the state.

    The state then does not determine the parameters' effect (a mechanism: a free motion with no
    stiffness).  A subclass of ValueError.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.design import Mechanism
    >>> from weingarten.design.equilibrium import linear_factors
    >>> net = wg.Net([[0, 0, 0], [1, 0, 0], [2, 0, 0]], springs=[[0, 1]], q=[1.0]).fix([0])
    >>> try:
    ...     linear_factors(net)
    ... except Mechanism as exc:
    ...     print(exc)
    design: node 2 is free in x and no spring holds it: a mechanism (the equilibrium does not
    determine it, so it has no derivative)
    """


def field_owner(net: Net, name: str):
    """Return the element group that owns the parameter field ``name``.

    Parameters
    ----------
    net : weingarten.Net
        The net.
    name : str
        A field of an element group's ``DERIVATIVES``, or one of the net's own fields 'loads'
        and 'nodes' (``NET_FIELDS``).

    Returns
    -------
    weingarten.elements.base.Group or None
        The first group of the net (with elements or features) that has a derivative with respect
        to the field; None for 'loads' and 'nodes'.

    Raises
    ------
    ValueError
        When no group of the net has a derivative with respect to the field (naming the fields it
        has).

    Examples
    --------
    >>> import weingarten as wg
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> from weingarten.design.equilibrium import field_owner
    >>> field_owner(net, "q")
    <Springs: 4 springs>
    >>> field_owner(net, "loads") is None
    True
    """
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
    """Return the current values of the parameter field ``name`` of the net (a copy).

    Parameters
    ----------
    net : weingarten.Net
        The net.
    name : str
        The field (see :func:`field_owner`).

    Returns
    -------
    numpy.ndarray, shape (m,)
        The values, in the field's unit; for 'loads' (N) and 'nodes' (m) the (n, 3) array
        flattened (m = 3n).

    Raises
    ------
    ValueError
        When the net has no such field.

    Examples
    --------
    >>> import weingarten as wg
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> from weingarten.design.equilibrium import field_values
    >>> field_values(net, "q").tolist()
    [1.0, 2.0, 3.0, 4.0]
    >>> field_values(net, "loads")[12:].tolist()
    [0.0, 0.0, -1.0]
    """
    g = field_owner(net, name)
    if g is None:
        return (net.loads if name == "loads" else net.nodes).reshape(-1).copy()
    return g.field_values(name)


def set_field_values(net: Net, name: str, values) -> None:
    """Set the values of the parameter field ``name`` of the net, in place.

    Parameters
    ----------
    net : weingarten.Net
        The net to change.
    name : str
        The field (see :func:`field_owner`).
    values : array_like
        The new values, in the field's unit (3n of them for 'loads' and 'nodes', the (n, 3) array
        flattened).

    Raises
    ------
    ValueError
        When the net has no such field.

    Examples
    --------
    >>> import weingarten as wg
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> from weingarten.design.equilibrium import set_field_values
    >>> set_field_values(net, "q", [5.0, 5.0, 5.0, 5.0])
    >>> net.q.tolist()
    [5.0, 5.0, 5.0, 5.0]
    """
    values = np.asarray(values, float)
    g = field_owner(net, name)
    if g is None:
        target = net.loads if name == "loads" else net.nodes
        target[...] = values.reshape(target.shape)
        return
    g.set_field_values(name, values)


class Equilibrium:
    """A converged state of a net with its factorised Jacobian: any quantity's derivatives.

    ``Equilibrium(net, X, tol=1e-8)`` checks that X is an equilibrium (the largest out-of-balance
    force at a free coordinate below tol times the largest member force, every constraint met to
    tol), finds the multipliers mu (least squares: exact at an equilibrium), and factorises
    K = [[J_FF + H_FF(mu), G_F^T], [G_F, 0]] (for a linear net, L_FF per coordinate).

    Parameters
    ----------
    net : weingarten.Net
        The net (not copied).
    X : array_like, shape (n, 3)
        The equilibrium positions (m).
    tol : float, default 1e-8
        The tolerance of the check: on the residual relative to the largest member force, and on
        the constraint error.
    _linear_lu : list, optional
        Internal: the factors of :func:`linear_factors` of a linear net, when the caller
        (:func:`solve`) has them.

    Attributes
    ----------
    net : weingarten.Net
        The net.
    X : numpy.ndarray, shape (n, 3)
        The positions (m); also read as ``nodes``, as a Result's.
    n3 : int
        3n, the number of coordinates.
    free : numpy.ndarray of bool, shape (3n,)
        The free coordinates, flattened.
    F : numpy.ndarray of int, shape (|F|,)
        The indices of the free coordinates.
    linear : bool
        Whether the net is linear (springs and fixed loads only, no slides: K = -L_FF per
        coordinate).
    k : int
        The number of constraint equations (bars, slides, a volume).
    G : scipy.sparse matrix, shape (k, 3n)
        The constraints' gradient dc/dx.
    mu : numpy.ndarray, shape (k,)
        The constraints' multipliers (N for a bar's).
    reference_force : float
        The largest member force (N): the largest load, element force and multiplier force.
    residual : float
        The largest out-of-balance force at a free coordinate, relative to ``reference_force``.
    constraint_error : float
        The largest constraint error of the constraint groups.

    Raises
    ------
    ValueError
        When X is not a finite (n, 3) array, an element group supplies no reference forces or
        Jacobian, or X is not an equilibrium to ``tol`` (naming the node).
    Mechanism
        When K is singular (to working precision), or the constraints' multipliers are not
        determined (a constraint acting on no free coordinate, redundant constraints).

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.design import Equilibrium
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> X = wg.solve_linear(net).nodes
    >>> eq = Equilibrium(net, X)
    >>> eq.linear, eq.k, eq.F.tolist()
    (True, 0, [12, 13, 14])
    >>> Equilibrium(net, net.nodes)
    Traceback (most recent call last):
    ...
    ValueError: design: the state is not an equilibrium (residual 1.000e+00 of the largest member
    force at node 4, above 1e-08): relax or solve it first; a derivative there would be the
    derivative of nothing
    """

    @property
    def nodes(self) -> np.ndarray:
        """The positions X (m), named as a :class:`~weingarten.result.Result` names them.

        Returns
        -------
        numpy.ndarray, shape (n, 3)
            The equilibrium positions.

        Examples
        --------
        >>> import weingarten as wg
        >>> from weingarten.design import Equilibrium
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = Equilibrium(net, wg.solve_linear(net).nodes)
        >>> eq.nodes is eq.X, eq.nodes[4].round(6).tolist()
        (True, [0.5, 0.5, -0.25])
        """
        return self.X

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
        """Return the nodal forces f of every element group plus the loads.

        The constraints' multiplier forces G^T mu are not included.

        Parameters
        ----------
        X : array_like, shape (n, 3), optional
            The positions (m); default the state's.

        Returns
        -------
        numpy.ndarray, shape (n, 3)
            The force on each node (N), held coordinates included.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> eq.forces()[4].round(12).tolist()  # balanced at the free node
        [0.0, 0.0, 0.0]
        >>> eq.forces(net.nodes)[4].tolist()  # the flat start is not
        [0.0, 2.0, -1.0]
        """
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
        """The Jacobian d(f + G^T mu)/dx at the state, computed once.

        The groups' Jacobians and the constraints' Hessians; for a linear net -L (x) I.

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 3n)
            The Jacobian (N/m).

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> eq.J.shape
        (15, 15)
        >>> eq.J.diagonal()[12:].tolist()  # -sum q at the free node
        [-10.0, -10.0, -10.0]
        """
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
        """Return K^{-1} rhs (or K^{-T} rhs) for rhs of shape (|F| + k,) or (|F| + k, r)."""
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
        """Return the derivatives of the equations with respect to the field ``name``.

        Computed once per field (the net's own fields: d f/d loads = I, and for the held
        coordinates 'nodes' the Jacobian J and G).

        Parameters
        ----------
        name : str
            The field (see :func:`field_owner`), of m values.

        Returns
        -------
        dF : scipy.sparse.csr_matrix, shape (3n, m)
            The derivative d(f + G^T mu)/d theta (N per unit of the field).
        dc : scipy.sparse.csr_matrix, shape (k, m)
            The derivative d c/d theta.

        Raises
        ------
        ValueError
            When the net has no such field.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> dF, dc = eq.B("q")
        >>> dF.shape, dc.shape
        ((15, 4), (0, 4))
        >>> dF[14].toarray().round(12).tolist()  # d f_z / d q_e at node 4 = z_e - z_4
        [[0.1, 0.1, 0.1, 0.1]]
        """
        cache = self.__dict__.setdefault("_B", {})
        if name not in cache:
            dF, dc = self._B_of(name)
            cache[name] = (dF.tocsr(), dc.tocsr(), dF.tocsr()[self.F], dF.tocsr()[self.F].T.tocsr())
        return cache[name][:2]

    def _BF(self, name: str) -> tuple:
        """Return (d R_F/d theta, its transpose), cached."""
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
        """Return the adjoint a = K^{-T} (dh/dz)^T of r quantities h.

        r solves with the factorised Jacobian, z = (x_F, mu).

        Parameters
        ----------
        hx : array_like or scipy.sparse matrix, shape (r, 3n) or (3n,)
            The partial derivative dh/dx (unit of h per m); a vector for one quantity.
        hmu : array_like, shape (r, k), optional
            The partial derivative dh/dmu (None: zero).

        Returns
        -------
        numpy.ndarray, shape (|F| + k, r)
            The adjoint, the rows of the free coordinates first, then the constraints'.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> hx = np.zeros(15)
        >>> hx[14] = 1.0  # h = z of node 4 (m)
        >>> eq.adjoint(hx).round(12).ravel().tolist()  # -L_FF^{-1} e_z, per coordinate
        [0.0, 0.0, -0.1]
        """
        hx = _rows(hx, self.n3)
        rhs = np.zeros((len(self.F) + self.k, hx.shape[0]))
        rhs[: len(self.F)] = hx[:, self.F].T
        if hmu is not None and self.k:
            rhs[len(self.F) :] = _rows(hmu, self.k).T
        return self._solve(rhs, transpose=True)

    def chain(self, name: str, a, hx, htheta=None) -> np.ndarray:
        """Return dh/d theta for the field ``name`` from the adjoint of r quantities.

        dh/d theta = htheta - a^T B, plus hx itself on the held coordinates when the field is
        'nodes' (held coordinates move the quantity directly too; only they are inputs).

        Parameters
        ----------
        name : str
            The field (see :func:`field_owner`), of m values.
        a : numpy.ndarray, shape (|F| + k, r)
            The adjoint of the quantities (:meth:`adjoint`).
        hx : array_like or scipy.sparse matrix, shape (r, 3n) or (3n,)
            Their partial derivative dh/dx (used for 'nodes' only).
        htheta : array_like, shape (r, m), optional
            Their direct derivative dh/dtheta at fixed x and mu (None: zero).

        Returns
        -------
        numpy.ndarray, shape (r, m)
            The total derivative (unit of h per unit of the field).

        Raises
        ------
        ValueError
            When the net has no such field.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> hx = np.zeros(15)
        >>> hx[14] = 1.0  # h = z of node 4 (m)
        >>> a = eq.adjoint(hx)
        >>> eq.chain("q", a, hx).round(12).tolist()
        [[0.01, 0.01, 0.01, 0.01]]
        >>> eq.chain("loads", a, hx).round(12)[0, 12:].tolist()  # dz/df at node 4 (m/N)
        [0.0, 0.0, 0.1]
        """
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
        """Return dh/d theta of r quantities for the field ``name``, by the adjoint (r solves).

        :meth:`adjoint` followed by :meth:`chain`.

        Parameters
        ----------
        name : str
            The field (see :func:`field_owner`), of m values.
        hx : array_like or scipy.sparse matrix, shape (r, 3n) or (3n,)
            The partial derivative dh/dx (unit of h per m); a vector for one quantity.
        hmu : array_like, shape (r, k), optional
            The partial derivative dh/dmu (None: zero).
        htheta : array_like, shape (r, m), optional
            The direct derivative dh/dtheta at fixed x and mu (None: zero).

        Returns
        -------
        numpy.ndarray, shape (r, m)
            The total derivative (unit of h per unit of the field).

        Raises
        ------
        ValueError
            When the net has no such field.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> hx = np.zeros(15)
        >>> hx[14] = 1.0  # h = z of node 4 (m)
        >>> eq.gradient("q", hx).round(12).tolist()  # dz/dq_e = 1 / (sum q)^2 (m^2/N)
        [[0.01, 0.01, 0.01, 0.01]]
        >>> eq.gradient("nodes", hx).round(12)[0, [2, 5, 8, 11]].tolist()  # dz/dz_e = q_e / sum q
        [0.1, 0.2, 0.3, 0.4]
        """
        return self.chain(name, self.adjoint(hx, hmu), hx, htheta)

    def forward(self, name: str, v) -> tuple:
        """Return the change of the state for a change v of the field ``name``.

        One solve: the Jacobian-vector product of the equilibrium, dz = -K^{-1} B v.

        Parameters
        ----------
        name : str
            The field (see :func:`field_owner`), of m values.
        v : array_like, shape (m,)
            The change of the field's values (its unit).

        Returns
        -------
        dx : numpy.ndarray, shape (3n,)
            The change of the positions (m), flattened; for 'nodes' it includes v on the held
            coordinates.
        dmu : numpy.ndarray, shape (k,)
            The change of the multipliers.

        Raises
        ------
        ValueError
            When the net has no such field.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> dx, dmu = eq.forward("q", np.array([1.0, 0.0, 0.0, 0.0]))
        >>> dx[12:].round(12).tolist(), dmu.shape
        ([-0.05, -0.07, 0.01], (0,))
        """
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

    def sensitivity(self, name: str, columns=None, combine=None) -> tuple:
        """Return the sensitivities of the state to the field ``name``, by forward solves.

        One solve per column (p of them): the direct derivative of the equilibrium.

        Parameters
        ----------
        name : str
            The field (see :func:`field_owner`).
        columns : array_like of int, optional
            The field's values to differentiate with respect to (default: all).
        combine : scipy.sparse matrix or numpy.ndarray, shape (m or len(columns), p), optional
            The derivative of the field's (selected) values with respect to p parameters (e.g.
            a grouping); the solves then have p columns, not one per value.

        Returns
        -------
        dx : numpy.ndarray, shape (3n, p)
            The derivative dx/d theta (m per unit of the field); for 'nodes' the held
            coordinates' own columns have a 1.
        dmu : numpy.ndarray, shape (k, p)
            The derivative dmu/d theta.

        Raises
        ------
        ValueError
            When the net has no such field.

        Examples
        --------
        >>> import numpy as np
        >>> import weingarten as wg
        >>> from weingarten.design import solve
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> eq = solve(net)
        >>> dx, dmu = eq.sensitivity("q", [0, 3])
        >>> dx[14].round(12).tolist()  # dz_4/dq_0, dz_4/dq_3
        [0.01, 0.01]
        """
        dF, dc = self.B(name)
        if columns is not None:
            dF, dc = dF[:, columns], dc[:, columns]
        C = None if combine is None else sps.csr_matrix(combine)
        if C is not None:
            dF, dc = (dF @ C).tocsr(), (dc @ C).tocsr()
        rhs = np.zeros((len(self.F) + self.k, dF.shape[1]))
        rhs[: len(self.F)] = dF[self.F].toarray()
        if self.k:
            rhs[len(self.F) :] = dc.toarray()
        z = -self._solve(rhs)
        dx = np.zeros((self.n3, dF.shape[1]))
        dx[self.F] = z[: len(self.F)]
        if name == "nodes":
            cols = np.arange(self.n3) if columns is None else np.asarray(columns)
            held = sps.diags(np.where(self.free[cols], 0.0, 1.0))
            own = held if C is None else held @ C
            dx[cols] += own.toarray()
        return dx, z[len(self.F) :]


def _rows(a, width) -> np.ndarray:
    a = a.toarray() if sps.issparse(a) else np.asarray(a, float)
    return a.reshape(1, width) if a.ndim == 1 else a


def linear_factors(net: Net, Lp=None) -> list:
    """Return the factorisations of L_FF per coordinate of a springs-only net.

    SuperLU, not CHOLMOD: an optimiser stopping at a flat minimum sees the objective's rounding, and
    on Liew's arch (100 vertices) CHOLMOD's (its fill-reducing ordering's) rounding moved L-BFGS-B's
    stop from 8e-12 to 1.2e-7 of the optimal q, where the solves themselves agree to 1.5e-14.

    Parameters
    ----------
    net : weingarten.Net
        A springs-only net (L its q-weighted graph Laplacian).
    Lp : scipy.sparse matrix, shape (n, n), optional
        The net's Laplacian, when the caller has it.

    Returns
    -------
    list of tuple
        For x, y and z: (the free nodes F, numpy.ndarray of int; the factor of L_FF,
        :class:`weingarten.solvers.factor.Factor`), the factor None where every node is held;
        the coordinates with the same free nodes share one factorisation.

    Raises
    ------
    Mechanism
        Naming the node a free coordinate of which nothing holds, or when L_FF is singular (to
        working precision: pivot ratio at most ``PIVOT_RATIO``).

    Examples
    --------
    >>> import weingarten as wg
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> from weingarten.design.equilibrium import linear_factors
    >>> factors = linear_factors(net)
    >>> [F.tolist() for F, _ in factors]
    [[4], [4], [4]]
    >>> factors[0][1] is factors[2][1]  # one factorisation for all three
    True
    >>> float(factors[0][1].solve(np.array([1.0]))[0])  # 1 / sum q
    0.1
    """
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


#: the most steps of iterative refinement of a linear solve (:func:`refined_solve`)
REFINEMENTS = 4


def refined_solve(lu, A, b) -> np.ndarray:
    """Return the solution of A x = b by the factors ``lu``, refined while its residual falls.

    Iterative refinement: x <- x + lu.solve(b - A x), at most :data:`REFINEMENTS` times, while
    the residual's largest entry is above 1e-12 of the larger of |b| and |A x| (digits lost) and
    each step at least halves it: the digits a factorisation loses to an ill-conditioned A
    (tension coefficients spanning 1e-6 to 5 N/m) come back at the cost of a solve and a product
    each, and a solution that lost none is returned as the factors give it (an optimiser's
    objective stays the smooth function of theta it was).

    Parameters
    ----------
    lu : object
        Factors of A (or of an approximation of it) with a ``solve(b)`` method.
    A : scipy.sparse matrix, shape (m, m)
        The matrix.
    b : numpy.ndarray, shape (m,)
        The right-hand side.

    Returns
    -------
    numpy.ndarray, shape (m,)
        The solution.

    Examples
    --------
    Factors of A rounded to single precision leave a residual of about 1e-7; refinement brings it
    to double precision:

    >>> import numpy as np
    >>> import scipy.sparse as sps
    >>> from scipy.sparse.linalg import splu
    >>> from weingarten.design.equilibrium import refined_solve
    >>> A = sps.diags([-1.0, 2.1, -1.0], [-1, 0, 1], shape=(50, 50), format="csc")
    >>> b = np.ones(50)
    >>> class Single:
    ...     lu = splu(A.astype(np.float32))
    ...     def solve(self, r):
    ...         return self.lu.solve(r.astype(np.float32)).astype(float)
    >>> bool(np.abs(b - A @ Single().solve(b)).max() > 1e-8)
    True
    >>> bool(np.abs(b - A @ refined_solve(Single(), A, b)).max() < 1e-13)
    True
    """
    x = lu.solve(b)
    if not len(b):
        return x
    r = b - A @ x
    rn = float(np.abs(r).max())
    floor = 1e-12 * max(float(np.abs(b).max()), float(np.abs(A @ x).max()))
    for _ in range(REFINEMENTS):
        if rn <= floor:
            break
        x2 = x + lu.solve(r)
        r2 = b - A @ x2
        rn2 = float(np.abs(r2).max())
        if not rn2 <= 0.5 * rn:
            break
        x, r, rn = x2, r2, rn2
    return x


def solve(net: Net, x0=None, tol: float = 1e-12) -> Equilibrium:
    """Return the equilibrium of ``net`` with its factorised Jacobian.

    A springs-only net is solved directly (the force density method, the factorisation kept for the
    derivatives); any other by Newton (tol relative to the largest member force), after a relaxation
    when Newton from x0 fails.  The state is then checked as :class:`Equilibrium` does, to
    max(1000 tol, 1e-9).

    Parameters
    ----------
    net : weingarten.Net
        The net.
    x0 : array_like, shape (n, 3), optional
        The start of Newton's method (m), default the net's nodes; the net's own held coordinates
        are kept (supports move).  A linear net ignores it.
    tol : float, default 1e-12
        Newton's tolerance, relative to the largest member force.

    Returns
    -------
    Equilibrium
        The converged state.

    Raises
    ------
    ValueError
        When neither Newton nor Newton after a relaxation converges, or a linear net fails
        :meth:`weingarten.Net.validate`.
    Mechanism
        When the Jacobian is singular at the state.

    Examples
    --------
    A bar of length 0.8 m from a corner to the hung node adds a constraint and its multiplier
    (the bar's tension, N), so Newton solves it:

    >>> import weingarten as wg
    >>> from weingarten.design import solve
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0, bars=[[0, 4]],
    ...              bar_length=[0.8], loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> eq = solve(net)
    >>> eq.linear, eq.k, round(float(eq.mu[0]), 9)
    (False, 1, 0.2)
    >>> eq.X[4].round(9).tolist()
    [0.533333333, 0.533333333, -0.266666667]
    """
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
            X[F, c] = refined_solve(lu, Lp[F][:, F], rhs)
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
