"""The equilibrium system every solver shares, knowing no solver.

For a net (:class:`~weingarten.net.Net`) and a state X (n, 3) m, this module gives what Newton's
method, the certificates, the design adjoint and Newton-Krylov all need:

- the total nodal force f(X) (N) from the element groups' numpy reference kernels
  (:func:`forces_ref`) and its sparse Jacobian df/dx (:func:`jacobian`);
- the projection groups (the regularised film nodes) applied to a residual and its Jacobian
  (:func:`project`);
- the constraint groups' rows stacked (:class:`Constraints`: c(x) = 0, dc/dx, the Hessian terms,
  scales);
- the residual's scale, the largest member force, as the relaxation measures it
  (:func:`reference_force`);
- the :class:`~weingarten.result.Result` of a state (:func:`result_of_state`, :func:`evaluate`).

Equilibrium is R = f(x) + (dc/dx)^T mu = 0 on the free coordinates, c(x) = 0.

Examples
--------
>>> import weingarten as wg
>>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
>>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
>>> net.loads[4] = [0, 0, -1.0]
>>> from weingarten.system import forces_ref
>>> forces_ref(net, net.nodes)[4].tolist()  # out of balance: the load alone, N
[0.0, 0.0, -1.0]
"""

from __future__ import annotations

import time

import numpy as np
import scipy.sparse as sps
from scipy.sparse.linalg import splu

from weingarten.elements.base import ConstraintGroup, ForceGroup, ProjectionGroup, ReactionGroup
from weingarten.net import Net
from weingarten.result import Result
from weingarten.rounding import U, edge_forces_enclosure, gamma


def unsupported(net: Net) -> list[str]:
    """Return the names of the net's groups that Newton cannot handle.

    Those of no kind the equilibrium system knows (:data:`KNOWN_KINDS`): a force, constraint or
    projection group has, by its kind, its reference forces and Jacobian, its equations, or its
    projection (:mod:`weingarten.elements.base`).

    Parameters
    ----------
    net : Net
        The net.

    Returns
    -------
    list of str
        The groups' names (empty when Newton handles every group).

    Examples
    --------
    >>> import weingarten as wg
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
    >>> net.loads[4] = [0, 0, -1.0]
    >>> from weingarten.system import unsupported
    >>> unsupported(net)
    []
    """
    return [g.NAME for g in net.groups.values() if not isinstance(g, KNOWN_KINDS)]


#: the kinds of element group the equilibrium system takes
KNOWN_KINDS = (ForceGroup, ConstraintGroup, ProjectionGroup)


def forces_ref(net: Net, X) -> np.ndarray:
    """Return the total nodal force at positions X, from the groups' numpy reference kernels.

    The loads plus every group's forces, without the constraints' multiplier forces (and without the
    projection groups, which have no forces of their own).

    Parameters
    ----------
    net : Net
        The net.
    X : array_like, shape (n, 3)
        The positions (m).

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        The force on each node (N), held coordinates included.

    Examples
    --------
    >>> import weingarten as wg
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
    >>> net.loads[4] = [0, 0, -1.0]
    >>> from weingarten.system import forces_ref
    >>> X = net.nodes.copy()
    >>> X[4, 2] = -0.25  # the equilibrium: 4 q z = -1 N
    >>> forces_ref(net, X)[4].round(6).tolist()
    [0.0, 0.0, 0.0]
    >>> forces_ref(net, X)[0].round(6).tolist()  # the pull of spring 0-4 on its support
    [0.5, 0.5, -0.25]
    """
    X = np.asarray(X, float)
    f = net.loads.copy()
    for g in net.groups.values():
        if len(g) and not isinstance(g, ProjectionGroup):
            f += g.forces_ref(X)
    return f


def jacobian(net: Net, X) -> sps.csr_matrix:
    """Return d f / d x at X, without the constraints' Hessian terms.

    Parameters
    ----------
    net : Net
        The net.
    X : array_like, shape (n, 3)
        The positions (m).

    Returns
    -------
    scipy.sparse.csr_matrix, shape (3n, 3n)
        The derivative of the flat force (:func:`forces_ref`) by the flat positions (N/m), over
        every coordinate (held ones too).

    Examples
    --------
    >>> import weingarten as wg
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
    >>> net.loads[4] = [0, 0, -1.0]
    >>> from weingarten.system import jacobian
    >>> J = jacobian(net, net.nodes)
    >>> J.shape, J[12:15, 12:15].toarray().diagonal().tolist()  # -4 q at the free node
    ((15, 15), [-4.0, -4.0, -4.0])
    """
    n3 = 3 * net.n_nodes
    J = sps.csr_matrix((n3, n3))
    for g in net.groups.values():
        if len(g) and not isinstance(g, ProjectionGroup):
            J = J + g.jacobian(np.asarray(X, float))
    return J.tocsr()


def projections(net: Net) -> list:
    """Return the groups that transform the total force (the projection groups with elements).

    film_tangent: the regularised film nodes' force balance is the film's along the normal and the
    regularising springs' in the tangent plane.  They apply to f + (dc/dx)^T mu as the relaxation
    applies them to its force.

    Parameters
    ----------
    net : Net
        The net.

    Returns
    -------
    list of Group
        The projection groups, in driver order.

    Examples
    --------
    >>> from weingarten.net import Net
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0.2]]
    >>> T = [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]]
    >>> film = Net(X, triangles=T, triangle_stress=1.0).fix([0, 1, 2, 3]).regularise_film(q=1.0)
    >>> from weingarten.system import projections
    >>> projections(film)
    [<FilmTangent: 1 regularised film node>]
    """
    return [g for g in net.groups.values() if isinstance(g, ProjectionGroup) and len(g)]


def project(net: Net, X, R, J=None, GT=None):
    """Return R projected by the net's projection groups (and J and GT with it, when given).

    Parameters
    ----------
    net : Net
        The net.
    X : array_like, shape (n, 3)
        The positions (m).
    R : numpy.ndarray, shape (3n,)
        The flat total force (N).
    J : scipy.sparse matrix, shape (3n, 3n), optional
        The derivative d R / d x (N/m), projected with R.
    GT : scipy.sparse matrix, shape (3n, k), optional
        (dc/dx)^T, the columns of the multipliers' forces, projected with R (only with J).

    Returns
    -------
    R : numpy.ndarray, shape (3n,)
        The projected force (N); alone when J is None.
    J : scipy.sparse matrix, shape (3n, 3n)
        The projected Jacobian (only when J is given).
    GT : scipy.sparse matrix or None
        The projected columns (only when J is given; None when GT was None).

    Examples
    --------
    >>> from weingarten.net import Net
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0.2]]
    >>> T = [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]]
    >>> film = Net(X, triangles=T, triangle_stress=1.0).fix([0, 1, 2, 3]).regularise_film(q=1.0)
    >>> from weingarten.system import forces_ref, project
    >>> R = forces_ref(film, film.nodes).reshape(-1)
    >>> project(film, film.nodes, R)[12:15].round(6).tolist()  # the apex: along its normal
    [0.0, 0.0, -0.742781]
    """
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
    """Return the residual's scale (N) as relax measures it: the largest nodal load or member force.

    The largest nodal load (per node) and the largest member force at X of the groups with features,
    with the multipliers' member forces (bars) where constraints C carry multipliers mu; at least
    the smallest positive normal float.

    Parameters
    ----------
    net : Net
        The net.
    X : array_like, shape (n, 3)
        The positions (m).
    C : Constraints, optional
        The net's constraints.
    mu : numpy.ndarray, shape (k,), optional
        Their multipliers (with C).
    sizes : list of int, optional
        The rows of each constraint group (:meth:`Constraints.sizes`; with C).

    Returns
    -------
    float
        The scale (N).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.net import Net
    >>> from weingarten.system import Constraints
    >>> X = [[0, 0, 0], [2, 0, 0], [1, 0, -0.5]]
    >>> net = Net(X, springs=[[0, 2], [1, 2]], q=1.0, bars=[[0, 2]], bar_length=[1.25])
    >>> net = net.fix([0, 1])
    >>> C = Constraints(net)
    >>> from weingarten.system import reference_force
    >>> round(reference_force(net, net.nodes), 6)  # the springs' q L
    1.118034
    >>> reference_force(net, net.nodes, C, np.array([3.0]), [1])  # a bar tension of 3 N
    3.0
    """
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
    """The constraint groups' rows stacked: values, gradient, Hessian, scales, multipliers by group.

    The constraint groups of the net that have features, in driver order; k rows in all.

    Parameters
    ----------
    net : Net
        The net.

    Attributes
    ----------
    groups : list of Group
        The constraint groups.
    n3 : int
        3n, the number of coordinates.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.net import Net
    >>> from weingarten.system import Constraints
    >>> X = [[0, 0, 0], [2, 0, 0], [1, 0, -0.5]]
    >>> net = Net(X, springs=[[0, 2], [1, 2]], q=1.0, bars=[[0, 2]], bar_length=[1.25])
    >>> net = net.fix([0, 1])
    >>> C = Constraints(net)
    >>> C.groups, C.n3
    ([<Bars: 1 bar>], 9)
    >>> C.values(net.nodes).round(6).tolist()  # L - L0 (m)
    [-0.131966]
    """

    def __init__(self, net: Net):
        self.groups = [
            g for g in net.groups.values() if isinstance(g, ConstraintGroup) and g.features()
        ]
        self.n3 = 3 * net.n_nodes

    def sizes(self, X):
        """Return the number of rows of each constraint group at X.

        Parameters
        ----------
        X : array_like, shape (n, 3)
            The positions (m).

        Returns
        -------
        list of int
            One count per group, in :attr:`groups` order.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.net import Net
        >>> from weingarten.system import Constraints
        >>> X = [[0, 0, 0], [2, 0, 0], [1, 0, -0.5]]
        >>> net = Net(X, springs=[[0, 2], [1, 2]], q=1.0, bars=[[0, 2]], bar_length=[1.25])
        >>> net = net.fix([0, 1])
        >>> C = Constraints(net)
        >>> C.sizes(net.nodes)
        [1]
        """
        return [len(g.constraint_values(X)) for g in self.groups]

    def values(self, X):
        """Return c(X), the constraints' values stacked: zero where they are met.

        Parameters
        ----------
        X : array_like, shape (n, 3)
            The positions (m).

        Returns
        -------
        numpy.ndarray, shape (k,)
            The values (bars: L - L0 in m); empty without constraints.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.net import Net
        >>> from weingarten.system import Constraints
        >>> X = [[0, 0, 0], [2, 0, 0], [1, 0, -0.5]]
        >>> net = Net(X, springs=[[0, 2], [1, 2]], q=1.0, bars=[[0, 2]], bar_length=[1.25])
        >>> net = net.fix([0, 1])
        >>> C = Constraints(net)
        >>> C.values(net.nodes).round(6).tolist()
        [-0.131966]
        """
        return (
            np.concatenate([g.constraint_values(X) for g in self.groups])
            if self.groups
            else np.zeros(0)
        )

    def gradient(self, X):
        """Return dc/dx, the constraints' gradients stacked.

        Parameters
        ----------
        X : array_like, shape (n, 3)
            The positions (m).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (k, 3n)
            The gradient rows (bars: the unit vector along the bar, dimensionless).

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.net import Net
        >>> from weingarten.system import Constraints
        >>> X = [[0, 0, 0], [2, 0, 0], [1, 0, -0.5]]
        >>> net = Net(X, springs=[[0, 2], [1, 2]], q=1.0, bars=[[0, 2]], bar_length=[1.25])
        >>> net = net.fix([0, 1])
        >>> C = Constraints(net)
        >>> C.gradient(net.nodes).toarray().round(4)
        array([[-0.8944,  0.    ,  0.4472,  0.    ,  0.    ,  0.    ,  0.8944,  0.    , -0.4472]])
        """
        if not self.groups:
            return sps.csr_matrix((0, self.n3))
        return sps.vstack([g.constraint_gradient(X) for g in self.groups]).tocsr()

    def split(self, mu, sizes):
        """Return mu split into one array per constraint group.

        Parameters
        ----------
        mu : numpy.ndarray, shape (k,)
            The multipliers, stacked.
        sizes : list of int
            The rows of each group (:meth:`sizes`).

        Returns
        -------
        list of numpy.ndarray
            The consecutive pieces of mu (views), one per size.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.net import Net
        >>> from weingarten.system import Constraints
        >>> X = [[0, 0, 0], [2, 0, 0], [1, 0, -0.5]]
        >>> net = Net(X, springs=[[0, 2], [1, 2]], q=1.0, bars=[[0, 2]], bar_length=[1.25])
        >>> net = net.fix([0, 1])
        >>> C = Constraints(net)
        >>> C.split(np.arange(5.0), [2, 3])
        [array([0., 1.]), array([2., 3., 4.])]
        """
        out, k = [], 0
        for s in sizes:
            out.append(mu[k : k + s])
            k += s
        return out

    def hessian(self, X, mu, sizes):
        """Return sum_k mu_k d^2 c_k / dx^2: the constraints' Hessians times their multipliers.

        Parameters
        ----------
        X : array_like, shape (n, 3)
            The positions (m).
        mu : numpy.ndarray, shape (k,)
            The multipliers, stacked.
        sizes : list of int
            The rows of each group (:meth:`sizes`).

        Returns
        -------
        scipy.sparse.csr_matrix, shape (3n, 3n)
            The sum over the groups.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.net import Net
        >>> from weingarten.system import Constraints
        >>> X = [[0, 0, 0], [2, 0, 0], [1, 0, -0.5]]
        >>> net = Net(X, springs=[[0, 2], [1, 2]], q=1.0, bars=[[0, 2]], bar_length=[1.25])
        >>> net = net.fix([0, 1])
        >>> C = Constraints(net)
        >>> H = C.hessian(net.nodes, np.array([0.5]), C.sizes(net.nodes))
        >>> H.shape, bool(abs(H - H.T).max() == 0)
        ((9, 9), True)
        """
        H = sps.csr_matrix((self.n3, self.n3))
        for g, m in zip(self.groups, self.split(mu, sizes)):
            H = H + g.constraint_hessian(X, m)
        return H

    def scale(self, X):
        """Return the scale of each constraint row (bars: L0, m), stacked.

        Parameters
        ----------
        X : array_like, shape (n, 3)
            The positions (m).

        Returns
        -------
        numpy.ndarray, shape (k,)
            The scales; empty without constraints.

        Examples
        --------
        >>> import numpy as np
        >>> from weingarten.net import Net
        >>> from weingarten.system import Constraints
        >>> X = [[0, 0, 0], [2, 0, 0], [1, 0, -0.5]]
        >>> net = Net(X, springs=[[0, 2], [1, 2]], q=1.0, bars=[[0, 2]], bar_length=[1.25])
        >>> net = net.fix([0, 1])
        >>> C = Constraints(net)
        >>> C.scale(net.nodes)
        array([1.25])
        """
        return (
            np.concatenate([g.constraint_scale(X) for g in self.groups])
            if self.groups
            else np.zeros(0)
        )


#: the roundings a non-spring group's nodal force takes, for the floor's estimate of its share
ROUNDINGS_PER_FORCE = 32


def residual_floor(net: Net, X) -> float:
    """Return the relative residual below which float64 cannot show the state X in equilibrium.

    The residual relax measures (the largest out-of-balance force over the reference force) is
    itself computed in float64: below its own rounding, a smaller value is noise, and a tolerance
    there cannot be shown to be met.  The springs' share is proved (the largest rounding radius of
    their forces at a free coordinate, :func:`weingarten.rounding.edge_forces_enclosure`); any
    other force group adds an estimate, ROUNDINGS_PER_FORCE roundings of the reference force.

    Parameters
    ----------
    net : weingarten.Net
        The net.
    X : array_like, shape (n, 3)
        The state (m).

    Returns
    -------
    float
        The floor, relative to :func:`reference_force`.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.system import residual_floor
    >>> net = wg.Net([[0, 0, 0], [1, 0, 0], [2, 0, 0]], springs=[[0, 1], [1, 2]],
    ...              q=1.0).fix([0, 2])
    >>> 1e-17 < residual_floor(net, net.nodes) < 1e-14
    True
    """
    X = np.asarray(X, float)
    fref = reference_force(net, X)
    floor = 0.0
    for g in net.active_groups():
        share = g.stiffness_weights()
        if share and g.linear():
            e, w = share
            _, rad = edge_forces_enclosure(X, np.asarray(e), np.asarray(w, float), net.loads)
            free = ~net.fixed
            floor = max(floor, float(rad[free].max()) / fref if free.any() else 0.0)
        elif isinstance(g, ForceGroup):
            floor = max(floor, ROUNDINGS_PER_FORCE * U)
    return floor


def residual_floor_ceiling(net: Net) -> float:
    """Return a cheap upper bound on :func:`residual_floor`, from the net's connectivity alone.

    A spring's term at a node, |q (x_j - x_i)_c|, is at most its member force q L, and a load's
    entry at most the load: each is at most the reference force.  So node i's terms sum to at most
    N_i of it, and the springs' share of the floor is at most gamma(3 N + 6) N, N the most terms
    at a node (its springs and its load), doubled for the underflow terms' margin; other force
    groups add their estimate, ROUNDINGS_PER_FORCE u.  A tolerance above it needs no closer look.

    Parameters
    ----------
    net : weingarten.Net
        The net.

    Returns
    -------
    float
        The bound, relative to the reference force.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.system import residual_floor, residual_floor_ceiling
    >>> net = wg.Net([[0, 0, 0], [1, 0, 0], [2, 0, 0]], springs=[[0, 1], [1, 2]],
    ...              q=1.0).fix([0, 2])
    >>> residual_floor(net, net.nodes) <= residual_floor_ceiling(net) < 1e-13
    True
    """
    ceiling = 0.0
    for g in net.active_groups():
        share = g.stiffness_weights()
        if share and g.linear():
            e = np.asarray(share[0]).reshape(-1)
            terms = int(np.bincount(e, minlength=net.n_nodes).max(initial=0)) + 1
            ceiling = max(ceiling, 2 * float(gamma(3 * terms + 6)) * terms)
        elif isinstance(g, ForceGroup):
            ceiling = max(ceiling, ROUNDINGS_PER_FORCE * U)
    return ceiling


def least_squares_multipliers(C: Constraints, X, f, free) -> np.ndarray:
    """Return the constraints' multipliers that best balance the forces f: G_F G_F^T mu = -G_F f_F.

    At an equilibrium the free forces lie in the span of the constraints' gradients, and these are
    its multipliers exactly.

    Parameters
    ----------
    C : Constraints
        The net's constraints.
    X : array_like, shape (n, 3)
        The positions (m).
    f : numpy.ndarray, shape (n, 3)
        The nodal forces at X without the constraints' (:func:`forces_ref`, N).
    free : numpy.ndarray of bool, shape (3n,)
        The free coordinates.

    Returns
    -------
    numpy.ndarray, shape (k,)
        The multipliers (N for a bar's and a slide's).

    Raises
    ------
    ValueError
        When they are not determined: a constraint acting on no free coordinate, or constraints
        whose gradients are linearly dependent.

    Examples
    --------
    A node pulled by 1 N in x and held to the plane x = 0 (a slide): the plane's reaction balances
    the pull.

    >>> import numpy as np
    >>> from weingarten.net import Net
    >>> from weingarten.system import Constraints, least_squares_multipliers
    >>> net = Net([[0.0, 0, 0]]).slide_on_plane(0, [1, 0, 0], [0, 0, 0])
    >>> C = Constraints(net)
    >>> mu = least_squares_multipliers(C, net.nodes, np.array([[1.0, 0, 0]]), np.ones(3, bool))
    >>> mu.round(12).tolist()
    [-1.0]
    """
    GF = C.gradient(X)[:, free]
    try:
        return -splu((GF @ GF.T).tocsc()).solve(np.asarray(GF @ f.reshape(-1)[free]).ravel())
    except RuntimeError as err:
        raise ValueError(
            "the constraints' multipliers are not determined (a constraint on no free "
            "coordinate, or redundant constraints)"
        ) from err


def evaluate(
    net: Net,
    X,
    tol: float,
    solver: str,
    iterations: int,
    t0: float,
    *,
    multipliers=None,
    forces=None,
) -> Result:
    """Return the Result of positions X found by another solver (a direct or multilevel solve).

    Its residuals, reactions, members and the residual measured as relax and newton measure it; it
    has converged when the residual meets tol.  A net with constraint groups (slides, bars, a
    volume) is taken with the constraints' multipliers from its solver, or as 'least-squares'
    (:func:`least_squares_multipliers`, exact at an equilibrium); nets with projections
    (regularised film nodes) are not taken.

    Parameters
    ----------
    net : Net
        The net.
    X : array_like, shape (n, 3)
        The positions (m).
    tol : float
        The tolerance on the residual (relative to the reference force).
    solver : str
        The solver's name, the Result's ``solver`` (e.g. 'direct', 'multilevel').
    iterations : int
        Its iterations.
    t0 : float
        Its start time (``time.perf_counter()``, s): the Result's seconds run from it.
    multipliers : numpy.ndarray of shape (k,), or 'least-squares', optional
        The constraints' multipliers, for a net with constraint groups.
    forces : numpy.ndarray, shape (n, 3), optional
        :func:`forces_ref` at X where the caller has it another way (N): a linear net's
        loads - L X from the Laplacian it factorised.

    Returns
    -------
    Result
        The state's result; its reason names the solver and the residual where it missed tol.

    Raises
    ------
    ValueError
        For a net with regularised film nodes (projections), or constraints without
        ``multipliers``, or multipliers 'least-squares' that are not determined
        (:func:`least_squares_multipliers`).

    Examples
    --------
    A node hung between two held ones by zero-length springs (q = 1 N/m) under a load of 1 N: the
    equilibrium sags by 0.5 m, and a state 0.1 m off it is not one:

    >>> import time
    >>> from weingarten.net import Net
    >>> from weingarten.system import evaluate
    >>> net = Net([[-1, 0, 0], [0, 0, 0], [1, 0, 0]], springs=[[0, 1], [1, 2]], q=1.0,
    ...           loads=[[0, 0, 0], [0, 0, -1.0], [0, 0, 0]]).fix([0, 2])
    >>> X = net.nodes.copy()
    >>> X[1, 2] = -0.5
    >>> r = evaluate(net, X, 1e-9, "direct", 1, time.perf_counter())
    >>> bool(r.converged), r.residual, r.reactions[0].tolist(), r.solver
    (True, 0.0, [-1.0, 0.0, 0.5], 'direct')
    >>> X[1, 2] = -0.6
    >>> bool(evaluate(net, X, 1e-9, "direct", 1, time.perf_counter()).converged)
    False
    """
    constrained = any(isinstance(g, ConstraintGroup) and g.features() for g in net.groups.values())
    if projections(net) or (constrained and multipliers is None):
        raise ValueError(
            "evaluate: a net with constraints or regularised "
            "film nodes needs its solver's multipliers"
        )
    C = Constraints(net)
    free = ~net.fixed.reshape(-1)
    X = np.asarray(X, float)
    f = forces_ref(net, X) if forces is None else np.asarray(forces, float)
    sizes = C.sizes(X)
    mu = np.zeros(int(sum(sizes)))
    if len(mu):
        if isinstance(multipliers, str) and multipliers == "least-squares":
            mu = least_squares_multipliers(C, X, f, free)
        else:
            mu = np.asarray(multipliers, float).reshape(len(mu))
    fr = reference_force(net, X, C, mu, sizes)
    R = (f.reshape(-1) + C.gradient(X).T @ mu) if len(mu) else f.reshape(-1)
    res = float(np.sqrt((np.where(free, R, 0.0).reshape(-1, 3) ** 2).sum(1)).max()) / fr
    cerr = max((g.constraint_error(X) for g in C.groups), default=0.0)
    ok = max(res, cerr) <= tol
    hist = {"iteration": [iterations], "residual": [res], "time": [time.perf_counter() - t0]}
    r = result_of_state(
        net,
        C,
        X,
        mu,
        sizes,
        free,
        ok,
        "converged"
        if ok
        else f"the {solver} solve's residual {max(res, cerr):.2e} is above tol {tol:g}",
        iterations,
        t0,
        hist,
        fr,
        forces=f,
    )
    r.solver = solver
    return r


def is_symmetric(A) -> bool:
    """Return whether A (sparse) is symmetric to rounding.

    Its forces then come from a potential (no height law of stress or pressure, no follower load),
    so CHOLMOD may take -A.

    Parameters
    ----------
    A : scipy.sparse matrix, shape (m, m)
        The matrix.

    Returns
    -------
    bool or numpy.bool_
        True when A - A^T has no stored entries or max |A - A^T| <= 1e-12 max |A| (a numpy bool
        in the second case).

    Examples
    --------
    >>> import scipy.sparse as sps
    >>> from weingarten.system import is_symmetric
    >>> is_symmetric(sps.csr_matrix([[2.0, 1.0], [1.0, 3.0]]))
    True
    >>> bool(is_symmetric(sps.csr_matrix([[2.0, 1.0], [0.0, 3.0]])))
    False
    """
    d = abs(A - A.T)
    return d.nnz == 0 or d.max() <= 1e-12 * abs(A).max()


def result_of_state(
    net, C, X, mu, sizes, free, ok, reason, it, t0, hist, fr, forces=None
) -> Result:
    """Return the Result of state X with multipliers mu of the constraints C.

    Forces, reactions (held coordinates and reaction constraints), the groups' member fields and the
    residual over the free coordinates relative to the reference force fr; the stop as the solver
    reports it.  The multipliers' forces of a reaction group (slides, a volume) count as reactions,
    the others' (bars) as members' forces; the residual is the larger of the force residual and the
    largest relative constraint error.

    Parameters
    ----------
    net : Net
        The net.
    C : Constraints
        Its constraints.
    X : array_like, shape (n, 3)
        The positions (m).
    mu : numpy.ndarray, shape (k,)
        The multipliers.
    sizes : list of int
        The rows of each constraint group (:meth:`Constraints.sizes`).
    free : numpy.ndarray of bool, shape (3n,)
        The free coordinates.
    ok : bool
        Whether the solver converged.
    reason : str
        Why it stopped.
    it : int
        Its iterations.
    t0 : float
        Its start time (``time.perf_counter()``, s).
    hist : dict
        Its history (lists by name, stored as arrays).
    fr : float
        The reference force (N).
    forces : numpy.ndarray, shape (n, 3), optional
        :func:`forces_ref` at X, where the caller has it (N).

    Returns
    -------
    Result
        The result, with ``solver`` 'newton' (a caller sets its own) and no resets.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.net import Net
    >>> from weingarten.system import Constraints
    >>> X = [[0, 0, 0], [2, 0, 0], [1, 0, -0.5]]
    >>> net = Net(X, springs=[[0, 2], [1, 2]], q=1.0, bars=[[0, 2]], bar_length=[1.25])
    >>> net = net.fix([0, 1])
    >>> C = Constraints(net)
    >>> import time
    >>> from weingarten.system import result_of_state
    >>> net.loads[2] = [0, 0, -1.0]  # the springs balance the load; the bar is 1.118 m, not 1.25 m
    >>> free = ~net.fixed.reshape(-1)
    >>> r = result_of_state(net, C, net.nodes, np.zeros(1), [1], free, False, "stopped", 0,
    ...                     time.perf_counter(), {"iteration": [0]}, 1.0)
    >>> r.force_residual, round(r.constraint_error, 6), round(r.residual, 6)
    (0.0, 0.105573, 0.105573)
    """
    f = forces_ref(net, X) if forces is None else forces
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
