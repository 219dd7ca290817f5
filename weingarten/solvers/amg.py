"""Smoothed-aggregation algebraic multigrid of our own, coarsened on the matrix's own graph.

No grid from the caller: the coarsening is built from the matrix's own graph, for symmetric
positive definite M-matrices such as a springs-only net's L_FF (q > 0), with every coordinate (or
any k right-hand sides) iterated together.

Three layers, as elsewhere: :func:`hierarchy` and :func:`solve` validate and drive; the serial
``@njit`` kernels (:func:`aggregate`, :func:`gauss_seidel`, :func:`spmm`, :func:`residual`) do the
work on flat CSR arrays (int32 indices where they fit, float64 values) and (n, 3) blocks of
vectors (the three coordinates); each kernel has a numpy reference (``*_ref``) that the tests
compare it with.

The method (Vanek, Mandel and Brezina's smoothed aggregation, as pyamg builds it):

- strength: j is a strong neighbour of i when |a_ij| >= theta sqrt(a_ii a_jj) (theta = THETA);
- aggregation (:func:`aggregate`, pyamg's "standard" three passes): a node none of whose strong
  neighbours is aggregated yet starts an aggregate of itself and them; the rest join the aggregate
  of a strong neighbour; what is left (isolated) forms aggregates of its own;
- the tentative prolongator T: one column per aggregate, 1 on its nodes (the constant vector: a
  Laplacian's near null space; no normalisation needed for the product below);
- the smoothed prolongator P = (I - omega D^-1 A) T, omega = (4/3) / rho,
  rho <= max_i sum_j |a_ij| / a_ii (the Gershgorin bound of D^-1 A: 2 for a Laplacian);
- the coarse matrix A_c = P^T A P (scipy's sparse products), down to at most MAX_COARSE unknowns,
  solved there by a dense Cholesky factorisation;
- the cycle: a V-cycle with a forward Gauss-Seidel sweep before the coarse correction and a
  backward one after, a symmetric positive definite preconditioner, accelerating conjugate
  gradients run on up to 3 columns at once (each with its own step lengths).

Examples
--------
>>> import numpy as np
>>> import scipy.sparse as sps
>>> from weingarten.solvers import amg
>>> A = sps.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(50, 50), format="csr")
>>> sol = amg.solve(A, np.ones(50), h=amg.hierarchy(A, max_coarse=5))
>>> sol.levels, bool(sol.relative_residual <= 1e-9)
(4, True)
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sps

from weingarten._numba import jit

#: strength of connection threshold (pyamg's default for symmetric problems: 0)
THETA = 0.0
#: the coarsest level is solved directly at or below this many unknowns
MAX_COARSE = 500
#: Lanczos steps estimating rho(D^-1 A) for the prolongator smoothing
LANCZOS_STEPS = 15
#: symmetric Gauss-Seidel sweeps improving the candidate vector before the tentative prolongator
#: (pyamg: 4)
CANDIDATE_SWEEPS = 4
#: a level whose coarsening keeps more than this fraction of the unknowns stops the hierarchy
MIN_RATIO = 0.8


# ---------------------------------------------------------------------- kernels (serial, flat CSR)
@jit
def aggregate(indptr, indices, data, diag, theta, agg):
    """Aggregate the nodes of a CSR matrix (standard aggregation): agg[i] <- node i's aggregate.

    Strong neighbours j of i: j != i and |a_ij| >= theta sqrt(a_ii a_jj).  The three passes of the
    module docstring: seeds whose strong neighbours are all unaggregated, then the rest joining a
    strong neighbour's aggregate, then what is left seeding aggregates of its own.

    Parameters
    ----------
    indptr, indices, data : numpy.ndarray
        The CSR arrays of the n x n matrix A.
    diag : numpy.ndarray, shape (n,)
        A's diagonal.
    theta : float
        The strength threshold.
    agg : numpy.ndarray of int64, shape (n,)
        Output: the aggregate of each node, 0..m-1 (overwritten).

    Returns
    -------
    int
        The number of aggregates, m.

    Examples
    --------
    >>> import numpy as np
    >>> import scipy.sparse as sps
    >>> from weingarten.solvers import amg
    >>> A = sps.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(4, 4), format="csr")
    >>> agg = np.empty(4, np.int64)
    >>> amg.aggregate(A.indptr, A.indices, A.data, A.diagonal(), 0.0, agg), agg.tolist()
    (2, [0, 0, 1, 1])
    """
    n = indptr.shape[0] - 1
    for i in range(n):
        agg[i] = -1
    m = 0
    # pass 1: a node whose strong neighbours are all unaggregated seeds an aggregate of itself and
    # them
    for i in range(n):
        if agg[i] >= 0:
            continue
        free = True
        has = False
        for p in range(indptr[i], indptr[i + 1]):
            j = indices[p]
            if j == i or abs(data[p]) < theta * np.sqrt(diag[i] * diag[j]):
                continue
            has = True
            if agg[j] >= 0:
                free = False
                break
        if not (free and has):
            continue
        agg[i] = m
        for p in range(indptr[i], indptr[i + 1]):
            j = indices[p]
            if j != i and abs(data[p]) >= theta * np.sqrt(diag[i] * diag[j]):
                agg[j] = m
        m += 1
    # pass 2: the rest join a strong neighbour's aggregate (one made in pass 1: marked by agg >= 0
    # now)
    joined = np.full(n, -1, np.int64)
    for i in range(n):
        if agg[i] >= 0:
            continue
        for p in range(indptr[i], indptr[i + 1]):
            j = indices[p]
            if j != i and agg[j] >= 0 and abs(data[p]) >= theta * np.sqrt(diag[i] * diag[j]):
                joined[i] = agg[j]
                break
    for i in range(n):
        if agg[i] < 0 and joined[i] >= 0:
            agg[i] = joined[i]
    # pass 3: what is left seeds aggregates of itself and its unaggregated strong neighbours
    for i in range(n):
        if agg[i] >= 0:
            continue
        agg[i] = m
        for p in range(indptr[i], indptr[i + 1]):
            j = indices[p]
            if j != i and agg[j] < 0 and abs(data[p]) >= theta * np.sqrt(diag[i] * diag[j]):
                agg[j] = m
        m += 1
    return m


@jit
def spmm(indptr, indices, data, X, Y):
    """Multiply: Y <- A X for CSR A (rows x cols), X (cols, 3), Y (rows, 3).

    Parameters
    ----------
    indptr, indices, data : numpy.ndarray
        The CSR arrays of A.
    X : numpy.ndarray, shape (cols, 3)
        The block of vectors.
    Y : numpy.ndarray, shape (rows, 3)
        Output: A X (overwritten).

    Examples
    --------
    >>> import numpy as np
    >>> import scipy.sparse as sps
    >>> from weingarten.solvers import amg
    >>> A = sps.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(4, 4), format="csr")
    >>> X = np.arange(12.0).reshape(4, 3)
    >>> Y = np.empty((4, 3))
    >>> amg.spmm(A.indptr, A.indices, A.data, X, Y)
    >>> bool(np.array_equal(Y, A @ X))
    True
    """
    for i in range(indptr.shape[0] - 1):
        s0 = 0.0
        s1 = 0.0
        s2 = 0.0
        for p in range(indptr[i], indptr[i + 1]):
            a = data[p]
            j = indices[p]
            s0 += a * X[j, 0]
            s1 += a * X[j, 1]
            s2 += a * X[j, 2]
        Y[i, 0] = s0
        Y[i, 1] = s1
        Y[i, 2] = s2


@jit
def spmm_add(indptr, indices, data, X, Y):
    """Multiply and add: Y <- Y + A X (the prolongation of a coarse correction).

    Parameters
    ----------
    indptr, indices, data : numpy.ndarray
        The CSR arrays of A (rows x cols).
    X : numpy.ndarray, shape (cols, 3)
        The block of vectors.
    Y : numpy.ndarray, shape (rows, 3)
        Input and output: A X is added to it.

    Examples
    --------
    >>> import numpy as np
    >>> import scipy.sparse as sps
    >>> from weingarten.solvers import amg
    >>> A = sps.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(4, 4), format="csr")
    >>> X = np.arange(12.0).reshape(4, 3)
    >>> Y = np.ones((4, 3))
    >>> amg.spmm_add(A.indptr, A.indices, A.data, X, Y)
    >>> bool(np.array_equal(Y, 1.0 + A @ X))
    True
    """
    for i in range(indptr.shape[0] - 1):
        s0 = Y[i, 0]
        s1 = Y[i, 1]
        s2 = Y[i, 2]
        for p in range(indptr[i], indptr[i + 1]):
            a = data[p]
            j = indices[p]
            s0 += a * X[j, 0]
            s1 += a * X[j, 1]
            s2 += a * X[j, 2]
        Y[i, 0] = s0
        Y[i, 1] = s1
        Y[i, 2] = s2


@jit
def residual(indptr, indices, data, X, B, R):
    """Compute the residual: R <- B - A X.

    Parameters
    ----------
    indptr, indices, data : numpy.ndarray
        The CSR arrays of A (n x n).
    X : numpy.ndarray, shape (n, 3)
        The approximate solutions.
    B : numpy.ndarray, shape (n, 3)
        The right-hand sides.
    R : numpy.ndarray, shape (n, 3)
        Output: B - A X (overwritten).

    Examples
    --------
    >>> import numpy as np
    >>> import scipy.sparse as sps
    >>> from weingarten.solvers import amg
    >>> A = sps.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(4, 4), format="csr")
    >>> X = np.arange(12.0).reshape(4, 3)
    >>> R = np.empty((4, 3))
    >>> amg.residual(A.indptr, A.indices, A.data, X, np.ones((4, 3)), R)
    >>> R[0].tolist(), R[3].tolist()
    ([4.0, 3.0, 2.0], [-11.0, -12.0, -13.0])
    """
    for i in range(indptr.shape[0] - 1):
        s0 = B[i, 0]
        s1 = B[i, 1]
        s2 = B[i, 2]
        for p in range(indptr[i], indptr[i + 1]):
            a = data[p]
            j = indices[p]
            s0 -= a * X[j, 0]
            s1 -= a * X[j, 1]
            s2 -= a * X[j, 2]
        R[i, 0] = s0
        R[i, 1] = s1
        R[i, 2] = s2


@jit
def gauss_seidel(indptr, indices, data, diag, X, B, forward):
    """Sweep once by Gauss-Seidel on A X = B, in place, rows forward or backward.

    Parameters
    ----------
    indptr, indices, data : numpy.ndarray
        The CSR arrays of A (n x n).
    diag : numpy.ndarray, shape (n,)
        A's diagonal (nonzero).
    X : numpy.ndarray, shape (n, 3)
        Input and output: the approximate solutions, updated row by row.
    B : numpy.ndarray, shape (n, 3)
        The right-hand sides.
    forward : bool
        True: rows in increasing order; False: decreasing.

    Examples
    --------
    >>> import numpy as np
    >>> import scipy.sparse as sps
    >>> from weingarten.solvers import amg
    >>> A = sps.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(4, 4), format="csr")
    >>> X = np.zeros((4, 3))
    >>> amg.gauss_seidel(A.indptr, A.indices, A.data, A.diagonal(), X, np.ones((4, 3)), True)
    >>> X[:, 0].tolist()
    [0.5, 0.75, 0.875, 0.9375]
    """
    n = indptr.shape[0] - 1
    for t in range(n):
        i = t if forward else n - 1 - t
        s0 = B[i, 0]
        s1 = B[i, 1]
        s2 = B[i, 2]
        for p in range(indptr[i], indptr[i + 1]):
            j = indices[p]
            if j != i:
                a = data[p]
                s0 -= a * X[j, 0]
                s1 -= a * X[j, 1]
                s2 -= a * X[j, 2]
        d = diag[i]
        X[i, 0] = s0 / d
        X[i, 1] = s1 / d
        X[i, 2] = s2 / d


@jit
def gauss_seidel_homogeneous(indptr, indices, data, diag, x, forward):
    """Sweep once by Gauss-Seidel on A x = 0, in place, for a single vector x.

    The sweep improves the candidate vector of the tentative prolongator (:func:`hierarchy`).

    Parameters
    ----------
    indptr, indices, data : numpy.ndarray
        The CSR arrays of A (n x n).
    diag : numpy.ndarray, shape (n,)
        A's diagonal (nonzero).
    x : numpy.ndarray, shape (n,)
        Input and output: the vector, updated row by row.
    forward : bool
        True: rows in increasing order; False: decreasing.

    Examples
    --------
    >>> import numpy as np
    >>> import scipy.sparse as sps
    >>> from weingarten.solvers import amg
    >>> A = sps.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(4, 4), format="csr")
    >>> x = np.ones(4)
    >>> amg.gauss_seidel_homogeneous(A.indptr, A.indices, A.data, A.diagonal(), x, True)
    >>> x.tolist()
    [0.5, 0.75, 0.875, 0.4375]
    """
    n = indptr.shape[0] - 1
    for t in range(n):
        i = t if forward else n - 1 - t
        s = 0.0
        for p in range(indptr[i], indptr[i + 1]):
            j = indices[p]
            if j != i:
                s -= data[p] * x[j]
        x[i] = s / diag[i]


@jit
def cg_update(X, R, P, Q, alpha, rn2):
    """Update a CG iterate: X += P alpha, R -= Q alpha (per column), rn2 <- the columns' ||R||^2.

    Parameters
    ----------
    X : numpy.ndarray, shape (n, 3)
        Input and output: the iterates.
    R : numpy.ndarray, shape (n, 3)
        Input and output: the residuals.
    P : numpy.ndarray, shape (n, 3)
        The search directions.
    Q : numpy.ndarray, shape (n, 3)
        A P.
    alpha : numpy.ndarray, shape (3,)
        The step length of each column.
    rn2 : numpy.ndarray, shape (3,)
        Output: the squared 2-norm of each column of the new R.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.solvers import amg
    >>> X, R, rn2 = np.zeros((2, 3)), np.ones((2, 3)), np.empty(3)
    >>> amg.cg_update(X, R, np.ones((2, 3)), np.full((2, 3), 2.0), np.array([0.5, 0.25, 0.0]), rn2)
    >>> X[0].tolist(), R[0].tolist(), rn2.tolist()
    ([0.5, 0.25, 0.0], [0.0, 0.5, 1.0], [0.0, 0.5, 2.0])
    """
    for c in range(3):
        rn2[c] = 0.0
    for i in range(X.shape[0]):
        for c in range(3):
            X[i, c] += alpha[c] * P[i, c]
            r = R[i, c] - alpha[c] * Q[i, c]
            R[i, c] = r
            rn2[c] += r * r


@jit
def cg_direction(P, Z, beta):
    """Update the CG search directions: P <- Z + P beta (per column).

    Parameters
    ----------
    P : numpy.ndarray, shape (n, 3)
        Input and output: the search directions.
    Z : numpy.ndarray, shape (n, 3)
        The preconditioned residuals.
    beta : numpy.ndarray, shape (3,)
        The factor of each column.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.solvers import amg
    >>> P = np.ones((2, 3))
    >>> amg.cg_direction(P, np.zeros((2, 3)), np.array([2.0, 0.0, 1.0]))
    >>> P[0].tolist()
    [2.0, 0.0, 1.0]
    """
    for i in range(P.shape[0]):
        for c in range(3):
            P[i, c] = Z[i, c] + beta[c] * P[i, c]


@jit
def column_dots(X, Y, out):
    """Compute the dot products of the columns: out[c] <- X[:, c] . Y[:, c].

    Parameters
    ----------
    X, Y : numpy.ndarray, shape (n, 3)
        The blocks of vectors.
    out : numpy.ndarray, shape (3,)
        Output: the dot products (overwritten).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.solvers import amg
    >>> out = np.empty(3)
    >>> amg.column_dots(np.ones((2, 3)), np.arange(6.0).reshape(2, 3), out)
    >>> out.tolist()
    [3.0, 5.0, 7.0]
    """
    for c in range(3):
        out[c] = 0.0
    for i in range(X.shape[0]):
        for c in range(3):
            out[c] += X[i, c] * Y[i, c]


# ---------------------------------------------------------------------- numpy references
def aggregate_ref(A, theta):
    """Aggregate as :func:`aggregate` does, in numpy and Python: its reference.

    The same three passes, written plainly.

    Parameters
    ----------
    A : scipy.sparse matrix or array_like, shape (n, n)
        The matrix.
    theta : float
        The strength threshold.

    Returns
    -------
    agg : numpy.ndarray of int64, shape (n,)
        The aggregate of each node, 0..m-1.
    m : int
        The number of aggregates.

    Examples
    --------
    >>> import scipy.sparse as sps
    >>> from weingarten.solvers.amg import aggregate_ref
    >>> agg, m = aggregate_ref(sps.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(4, 4)), 0.0)
    >>> agg.tolist(), m
    ([0, 0, 1, 1], 2)
    """
    A = sps.csr_matrix(A)
    d = A.diagonal()
    n = A.shape[0]
    strong = []
    for i in range(n):
        row = A.indices[A.indptr[i] : A.indptr[i + 1]]
        val = A.data[A.indptr[i] : A.indptr[i + 1]]
        strong.append(
            [int(j) for j, a in zip(row, val) if j != i and abs(a) >= theta * np.sqrt(d[i] * d[j])]
        )
    agg = -np.ones(n, np.int64)
    m = 0
    for i in range(n):
        if agg[i] < 0 and strong[i] and all(agg[j] < 0 for j in strong[i]):
            agg[[i] + strong[i]] = m
            m += 1
    after1 = agg.copy()
    for i in range(n):
        if after1[i] < 0:
            for j in strong[i]:
                if after1[j] >= 0:
                    agg[i] = after1[j]
                    break
    for i in range(n):
        if agg[i] < 0:
            agg[i] = m
            for j in strong[i]:
                if agg[j] < 0:
                    agg[j] = m
            m += 1
    return agg, m


def gauss_seidel_ref(A, X, B, forward=True):
    """Sweep as :func:`gauss_seidel` does, by a triangular solve: (D + L) X_new = B - U X (forward).

    Backward, the upper triangle is solved: (D + U) X_new = B - L X.

    Parameters
    ----------
    A : scipy.sparse matrix or array_like, shape (n, n)
        The matrix.
    X : numpy.ndarray, shape (n, 3)
        The approximate solutions (not modified).
    B : numpy.ndarray, shape (n, 3)
        The right-hand sides.
    forward : bool, default True
        The sweep's direction.

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        X after the sweep.

    Examples
    --------
    >>> import numpy as np
    >>> import scipy.sparse as sps
    >>> from weingarten.solvers.amg import gauss_seidel_ref
    >>> A = sps.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(4, 4), format="csr")
    >>> gauss_seidel_ref(A, np.zeros((4, 3)), np.ones((4, 3)))[:, 0].tolist()
    [0.5, 0.75, 0.875, 0.9375]
    """
    A = sps.csr_matrix(A)
    if forward:
        M, N = sps.tril(A, 0).tocsr(), sps.triu(A, 1)
    else:
        M, N = sps.triu(A, 0).tocsr(), sps.tril(A, -1)
    from scipy.sparse.linalg import spsolve_triangular

    return spsolve_triangular(M, B - N @ X, lower=forward)


# ---------------------------------------------------------------------- the hierarchy
@dataclass
class Level:
    """One level of a hierarchy: A, its diagonal, and the prolongator from the next coarser level.

    The dataclass's fields are the arguments of its constructor, in the order listed.

    Attributes
    ----------
    A : scipy.sparse.csr_matrix, shape (n, n)
        The level's matrix (CSR; the kernels take its arrays).
    diag : numpy.ndarray, shape (n,)
        A's diagonal.
    P : scipy.sparse.csr_matrix, shape (n, m), optional
        The prolongator to this level from the next coarser one (None on the coarsest).
    R : scipy.sparse.csr_matrix, shape (m, n), optional
        Its transpose, the restriction R = P^T (None on the coarsest).
    work : dict
        The level's (n, 3) work blocks, made on first use by the V-cycle.

    Examples
    --------
    >>> import scipy.sparse as sps
    >>> from weingarten.solvers import amg
    >>> A = sps.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(50, 50), format="csr")
    >>> h = amg.hierarchy(A, max_coarse=5)
    >>> h.levels[0].P.shape, h.levels[-1].P is None
    ((50, 17), True)
    """

    A: sps.csr_matrix
    diag: np.ndarray
    P: sps.csr_matrix | None = None
    R: sps.csr_matrix | None = None
    work: dict = field(default_factory=dict)


@dataclass
class Hierarchy:
    """A smoothed-aggregation hierarchy: its levels, finest first, and the coarsest's factorisation.

    Made by :func:`hierarchy`; the dataclass's fields are the arguments of its constructor, in the
    order listed.

    Attributes
    ----------
    levels : list of Level
        The levels, finest first.
    coarse_factor : object
        The coarsest A's factorisation: cho_factor's tuple (dense) or a SuperLU.
    seconds : float
        The setup time (s).

    Examples
    --------
    >>> import scipy.sparse as sps
    >>> from weingarten.solvers import amg
    >>> A = sps.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(50, 50), format="csr")
    >>> amg.hierarchy(A, max_coarse=5).sizes
    [50, 17, 6, 2]
    """

    levels: list
    coarse_factor: object  # the coarsest A's factorisation: cho_factor's tuple (dense) or a SuperLU
    seconds: float

    @property
    def operator_complexity(self) -> float:
        """The operator complexity: the sum of the levels' nonzeros over the finest's.

        Returns
        -------
        float
            The ratio sum_levels nnz(A) / nnz(A_finest), at least 1.

        Examples
        --------
        >>> import scipy.sparse as sps
        >>> from weingarten.solvers import amg
        >>> A = sps.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(50, 50), format="csr")
        >>> round(amg.hierarchy(A, max_coarse=5).operator_complexity, 6)
        1.466216
        """
        return sum(lv.A.nnz for lv in self.levels) / self.levels[0].A.nnz

    @property
    def sizes(self) -> list:
        """The number of unknowns of each level, finest first.

        Returns
        -------
        list of int
            The levels' sizes.

        Examples
        --------
        >>> import scipy.sparse as sps
        >>> from weingarten.solvers import amg
        >>> A = sps.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(4, 4), format="csr")
        >>> amg.hierarchy(A).sizes
        [4]
        """
        return [lv.A.shape[0] for lv in self.levels]


def as_csr(A):
    """Return A as CSR with sorted, contiguous arrays: float64 values, int32 indices where they fit.

    The indices are int32 where nnz < 2^31 (else int64): the arrays the kernels take.

    Parameters
    ----------
    A : scipy.sparse matrix or numpy.ndarray, shape (n, m)
        The matrix.

    Returns
    -------
    scipy.sparse.csr_matrix
        A with its arrays shared when they already are so, else copied.

    Examples
    --------
    >>> import numpy as np, scipy.sparse as sps
    >>> from weingarten.solvers.amg import as_csr
    >>> A = as_csr(sps.coo_matrix(np.array([[2.0, -1.0], [-1.0, 2.0]])))
    >>> B = as_csr(A)
    >>> A.indices.dtype, A.data.dtype, np.shares_memory(B.data, A.data)  # already so
    (dtype('int32'), dtype('float64'), True)
    """
    A = sps.csr_matrix(A)
    A.sort_indices()
    it = np.int32 if A.nnz < 2**31 - 1 and A.shape[1] < 2**31 - 1 else np.int64
    if (
        A.data.dtype == np.float64
        and A.indices.dtype == it
        and A.indptr.dtype == it
        and A.data.flags.c_contiguous
        and A.indices.flags.c_contiguous
    ):
        return A  # already so: no copy
    out = sps.csr_matrix(A.shape)
    out.data = np.ascontiguousarray(A.data, np.float64)
    out.indices = np.ascontiguousarray(A.indices, it)
    out.indptr = np.ascontiguousarray(A.indptr, it)
    return out


def _spectral_radius(A, d, steps: int = LANCZOS_STEPS) -> float:
    """Return rho(D^-1 A), the prolongator smoothing's scale, estimated by Lanczos steps.

    It is the largest Ritz value of the symmetric D^-1/2 A D^-1/2 after ``steps`` Lanczos steps from
    a fixed random start (as pyamg's approximate_spectral_radius; an estimate from below, the
    measured best: the Gershgorin bound, 2 for a Laplacian against 1.996 estimated at 299^2, took 16
    CG iterations instead of 11 at 999^2), capped by the Gershgorin bound
    max_i sum_j |a_ij| / a_ii.
    """
    gersh = float(np.max(abs(A).sum(axis=1).A.ravel() / d))
    n = A.shape[0]
    if n < 3:
        return gersh
    s = 1.0 / np.sqrt(d)
    v = np.random.default_rng(0).standard_normal(n)
    v /= np.linalg.norm(v)
    alpha, beta = [], []
    v_old, b = np.zeros(n), 0.0
    for _ in range(min(steps, n)):
        w = s * (A @ (s * v)) - b * v_old  # (D^-1/2 A D^-1/2) v without forming it
        a = float(v @ w)
        w -= a * v
        alpha.append(a)
        b = float(np.linalg.norm(w))
        if b <= 1e-12 * abs(a):
            break
        beta.append(b)
        v_old, v = v, w / b
    k = len(alpha)
    Tk = np.diag(alpha) + np.diag(beta[: k - 1], 1) + np.diag(beta[: k - 1], -1)
    return min(float(np.linalg.eigvalsh(Tk)[-1]), gersh)


def hierarchy(A, theta: float = THETA, max_coarse: int = MAX_COARSE) -> Hierarchy:
    """Return the smoothed-aggregation hierarchy of a symmetric positive definite sparse A.

    The levels are built as the module docstring says until a level has at most ``max_coarse``
    unknowns, or its aggregation keeps more than :data:`MIN_RATIO` of them; the coarsest level is
    factorised densely (Cholesky) up to 4 ``max_coarse`` unknowns, by SuperLU beyond.

    Parameters
    ----------
    A : scipy.sparse matrix or array_like, shape (n, n)
        The matrix (symmetric positive definite, e.g. a springs-only net's L_FF, N/m).
    theta : float, default THETA
        The strength-of-connection threshold (:data:`THETA`, 0).
    max_coarse : int, default MAX_COARSE
        The coarsest level has at most this many unknowns (:data:`MAX_COARSE`, 500), unless the
        coarsening stalls first.

    Returns
    -------
    Hierarchy
        The levels, finest first, and the coarsest one's factorisation.

    Raises
    ------
    ValueError
        For a non-square A, or a non-positive diagonal entry on any level (naming the row).

    Examples
    --------
    >>> import scipy.sparse as sps
    >>> from weingarten.solvers import amg
    >>> A = sps.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(50, 50), format="csr")
    >>> amg.hierarchy(A, max_coarse=5).sizes
    [50, 17, 6, 2]
    >>> amg.hierarchy(sps.diags([1.0, 0.0]))
    Traceback (most recent call last):
    ...
    ValueError: amg.hierarchy: row 1 has diagonal 0.0 <= 0 (not positive definite)
    """
    t0 = time.perf_counter()
    A = as_csr(A)
    if A.shape[0] != A.shape[1]:
        raise ValueError(f"amg.hierarchy: A must be square, got {A.shape}")
    levels = []
    cand = np.ones(A.shape[0])
    while True:
        d = A.diagonal()
        if not np.all(d > 0):
            i = int(np.flatnonzero(~(d > 0))[0])
            raise ValueError(
                f"amg.hierarchy: row {i} has diagonal {d[i]} <= 0 (not positive definite)"
            )
        lv = Level(A, np.ascontiguousarray(d))
        levels.append(lv)
        n = A.shape[0]
        if n <= max_coarse:
            break
        agg = np.empty(n, np.int64)
        m = aggregate(A.indptr, A.indices, A.data, lv.diag, float(theta), agg)
        if m >= MIN_RATIO * n or m < 1:
            break
        # the candidate (the constant vector) improved by a few Gauss-Seidel sweeps on A b = 0: near
        # held nodes the smooth error falls to zero, and the prolongator should too
        # (on the coarser levels the candidate is its restriction: the norms over the aggregates)
        b = cand.copy()
        for _ in range(CANDIDATE_SWEEPS):
            gauss_seidel_homogeneous(A.indptr, A.indices, A.data, lv.diag, b, True)
            gauss_seidel_homogeneous(A.indptr, A.indices, A.data, lv.diag, b, False)
        norm = np.sqrt(np.bincount(agg, weights=b * b, minlength=m))
        T = sps.csr_matrix(
            (b / np.where(norm[agg] > 0, norm[agg], 1.0), (np.arange(n), agg)), shape=(n, m)
        )
        cand = norm
        rho = _spectral_radius(A, d)
        AT = (A @ T).tocsr()
        AT.data *= np.repeat((4.0 / 3.0 / rho) / d, np.diff(AT.indptr))  # omega D^-1 A T, by rows
        P = as_csr(T - AT)
        del T, AT  # (the setup's peak memory)
        lv.P, lv.R = P, as_csr(P.T)
        A = as_csr(lv.R @ (A @ P))
    last = levels[-1].A
    if last.shape[0] <= 4 * max_coarse:
        factor = sla.cho_factor(last.toarray())
    else:  # coarsening stalled on a large level (e.g. rows coupled to held nodes only): stay sparse
        from scipy.sparse.linalg import splu

        factor = splu(last.tocsc())
    return Hierarchy(levels, factor, time.perf_counter() - t0)


def _work(lv):
    """Return the level's (n, 3) work blocks, made on first use."""
    if not lv.work:
        n = lv.A.shape[0]
        lv.work.update(x=np.zeros((n, 3)), b=np.zeros((n, 3)), r=np.zeros((n, 3)))
    return lv.work


def vcycle(h: Hierarchy, B: np.ndarray, out: np.ndarray) -> np.ndarray:
    """Apply one V-cycle: out <- its approximation of A^-1 B, from a zero start.

    A forward Gauss-Seidel sweep before the coarse correction and a backward one after (its
    adjoint), so that the cycle is a symmetric positive definite preconditioner.  (A symmetric
    sweep on each side took 11 iterations instead of 15 at 999^2, each 2x as dear: 1.47x slower in
    all.)

    Parameters
    ----------
    h : Hierarchy
        The hierarchy of A.
    B : numpy.ndarray, shape (n, 3)
        The right-hand sides (float64, C-contiguous; not modified).
    out : numpy.ndarray, shape (n, 3)
        Output: the approximation (overwritten; float64, C-contiguous).

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        ``out``.

    Examples
    --------
    On a single level the cycle is the coarse solve itself:

    >>> import numpy as np
    >>> import scipy.sparse as sps
    >>> from weingarten.solvers import amg
    >>> A = sps.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(4, 4), format="csr")
    >>> Z = amg.vcycle(amg.hierarchy(A), np.ones((4, 3)), np.empty((4, 3)))
    >>> Z[:, 0].round(12).tolist()
    [2.0, 3.0, 3.0, 2.0]
    """
    L = h.levels
    xs = [out] + [_work(lv)["x"] for lv in L[1:]]  # the finest level works in B and out themselves
    bs = [B] + [_work(lv)["b"] for lv in L[1:]]
    for i, lv in enumerate(L[:-1]):
        A = lv.A
        xs[i][:] = 0.0
        gauss_seidel(A.indptr, A.indices, A.data, lv.diag, xs[i], bs[i], True)
        r = _work(lv)["r"]
        residual(A.indptr, A.indices, A.data, xs[i], bs[i], r)
        R = lv.R
        spmm(R.indptr, R.indices, R.data, r, bs[i + 1])
    cf = h.coarse_factor
    xs[-1][:] = sla.cho_solve(cf, bs[-1]) if isinstance(cf, tuple) else cf.solve(bs[-1])
    for i in range(len(L) - 2, -1, -1):
        lv = L[i]
        P = lv.P
        spmm_add(P.indptr, P.indices, P.data, xs[i + 1], xs[i])
        A = lv.A
        gauss_seidel(A.indptr, A.indices, A.data, lv.diag, xs[i], bs[i], False)
    return out


@dataclass
class Solution:
    """The solution of :func:`solve`: X, iterations, residual, the hierarchy's figures and times.

    This is a matrix's solution, not a net's: :func:`solve` is linear algebra (A x = b, as
    pyamg's and scipy's Krylov methods are) below the solvers of nets, which all return
    :class:`weingarten.Result` (:func:`weingarten.solve_multilevel` wraps this one).

    The dataclass's fields are the arguments of its constructor, in the order listed.

    Attributes
    ----------
    X : numpy.ndarray, shape (n,) or (n, k)
        The solution, of the right-hand side's shape.
    iterations : list of int
        The CG iterations per column.
    relative_residual : float
        The largest ||b - A x|| / ||b|| over the columns.
    levels : int
        The number of levels of the hierarchy.
    operator_complexity : float
        Its operator complexity.
    setup_seconds : float
        The hierarchy's setup time (s).
    solve_seconds : float
        The time of the solve (s).

    Examples
    --------
    >>> import numpy as np
    >>> import scipy.sparse as sps
    >>> from weingarten.solvers import amg
    >>> A = sps.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(4, 4), format="csr")
    >>> sol = amg.solve(A, np.ones((4, 2)))
    >>> sol.X.shape, sol.iterations, sol.levels
    ((4, 2), [1, 1], 1)
    """

    X: np.ndarray
    iterations: list
    relative_residual: float
    levels: int
    operator_complexity: float
    setup_seconds: float
    solve_seconds: float


def solve(
    A, B, tol: float = 1e-10, max_iterations: int = 500, h: Hierarchy | None = None, labels=None
) -> Solution:
    """Solve A X = B by conjugate gradients preconditioned by the V-cycle, the columns together.

    Each column is iterated from X = 0 until its (recurred) residual is at most tol ||b||; the
    true residual ||b - A x|| / ||b|| at the end must then be at most 10 tol.

    Parameters
    ----------
    A : scipy.sparse matrix, shape (n, n)
        The symmetric positive definite matrix (unused where ``h`` is given: its finest level's is
        taken).
    B : array_like, shape (n,) or (n, k)
        The right-hand sides, k <= 3 columns.
    tol : float, default 1e-10
        The relative tolerance of each column.
    max_iterations : int, default 500
        The cap on CG iterations.
    h : Hierarchy, optional
        A's hierarchy (default: made by :func:`hierarchy`).
    labels : list of str, optional
        The columns' names in the error message (default 'column c').

    Returns
    -------
    Solution
        X, of B's shape, with the iterations per column, the largest relative residual, the
        hierarchy's levels and operator complexity, and the setup and solve times.

    Raises
    ------
    ValueError
        When B has more than 3 columns.
    RuntimeError
        Naming the column (``labels[c]``, default 'column c') and its residual, when
        ``max_iterations`` do not bring its true relative residual to at most 10 ``tol``.

    Examples
    --------
    >>> import numpy as np
    >>> import scipy.sparse as sps
    >>> from weingarten.solvers import amg
    >>> A = sps.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(50, 50), format="csr")
    >>> h = amg.hierarchy(A, max_coarse=5)
    >>> sol = amg.solve(A, np.ones(50), h=h)
    >>> bool(np.allclose(A @ sol.X, 1.0)), sol.levels
    (True, 4)
    >>> amg.solve(A, np.ones(50), max_iterations=1, h=h, labels=["coordinate x"])
    Traceback (most recent call last):
    ...
    RuntimeError: coordinate x stopped after 1 iterations at relative residual ...
    """
    B = np.asarray(B, float)
    one = B.ndim == 1
    B = B.reshape(len(B), -1)
    k = B.shape[1]
    if k > 3:
        raise ValueError(f"amg.solve: at most 3 right-hand sides at once, got {k}")
    h = h or hierarchy(A)
    t0 = time.perf_counter()
    A0 = h.levels[0].A
    n = B.shape[0]
    R = np.zeros((n, 3))  # the residual, from X = 0: B padded to 3 columns
    R[:, :k] = B
    X = np.zeros((n, 3))
    nb = np.linalg.norm(R, axis=0)
    target = tol * nb
    Z = np.empty((n, 3))
    vcycle(h, R, Z)
    Pd = Z.copy()
    rz = np.zeros(3)
    column_dots(R, Z, rz)
    Q = np.empty((n, 3))
    pq, rz_new, rn2 = np.zeros(3), np.zeros(3), np.zeros(3)
    its = np.zeros(3, np.int64)
    active = nb > 0
    rn = nb.copy()
    for it in range(1, max_iterations + 1):
        active &= rn > target
        if not active.any():
            break
        spmm(A0.indptr, A0.indices, A0.data, Pd, Q)
        column_dots(Pd, Q, pq)
        alpha = np.where(active, rz / np.where(pq != 0, pq, 1.0), 0.0)
        cg_update(X, R, Pd, Q, alpha, rn2)
        rn = np.sqrt(rn2)
        its[active] = it
        vcycle(h, R, Z)
        column_dots(R, Z, rz_new)
        beta = np.where(active, rz_new / np.where(rz != 0, rz, 1.0), 0.0)
        cg_direction(Pd, Z, beta)
        rz[:] = rz_new
    Z[:] = 0.0  # the true residual at the end (Z and Q are free now)
    Z[:, :k] = B
    residual(A0.indptr, A0.indices, A0.data, X, Z, Q)
    rel = (np.linalg.norm(Q, axis=0) / np.where(nb > 0, nb, 1.0))[:k]
    worst = int(np.argmax(rel))
    if not rel[worst] <= 10 * tol:
        name = labels[worst] if labels is not None else f"column {worst}"
        raise RuntimeError(
            f"{name} stopped after {int(its[worst])} iterations at relative residual "
            f"{rel[worst]:.2e} (tol {tol:g})"
        )
    return Solution(
        X[:, 0].copy() if one else X[:, :k].copy(),
        its[:k].tolist(),
        float(rel.max()),
        len(h.levels),
        h.operator_complexity,
        h.seconds,
        time.perf_counter() - t0,
    )
