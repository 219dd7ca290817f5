"""Answers that come with a certificate: how far a relaxed state is from the exact equilibrium.

The distance is bounded from the state's residual alone, and the certificate says whether that
equilibrium is stable.

At a state X with out-of-balance forces r (N) on the free coordinates, the stiffness K = -d f/d x
restricted to them (N/m) relates the error to the residual: K (x* - x) = r exactly for a linear net
(springs, fixed loads), to first order otherwise.  For symmetric positive definite K::

    ||x - x*||_2 = ||K^-1 r||_2
                <= sqrt(sum_{i<=k} (v_i . r)^2 / lambda_i^2
                        + (||r||^2 - sum_{i<=k} (v_i . r)^2) / lambda_{k+1}^2)
                <= ||r||_2 / lambda_min(K),

with the k = MODES lowest eigenpairs.  The eigenpairs are found by shift-invert Lanczos about 0
(scipy's eigsh, with one sparse factorisation of K), and held to a safety check: with v a unit
eigenvector and eta = ||K v - lambda v||, a symmetric K has an eigenvalue within eta of lambda (so
lambda - eta is used), and the factorisation's inertia (the signs of the pivots of a symmetric
LDL^T: SuperLU with diagonal pivoting in symmetric mode) must show no negative or zero pivot, so
that the eigenvalue nearest 0 is the smallest.  The mode split assumes that Lanczos found the
k + 1 smallest eigenvalues (the extreme ones of K^-1, which it converges to first; one it missed
between them would make the split bound, not ||r|| / lambda_min, optimistic).  Where K has
negative pivots the state is a saddle: :func:`inertia` counts its unstable modes (the stability
verdict) and the bound is infinite.

Constrained nets (bars, volumes, slides): the stability on the constraints' tangent space, from the
inertia of K + rho G^T G (the Lagrangian's Hessian with the least-squares multipliers; rho large: a
penalty turning the constrained directions positive), and the error bound of the linearised KKT
system [[K, G^T], [G, 0]] by the same mode split over its eigenvalues nearest 0 (the constraint
rows scaled to the stiffness).  Nets whose stiffness is not symmetric (height laws of stress or
pressure, pressure on an open surface) have no energy and no inertia to read a stability from
(``stable`` is None); their bound splits over the smallest singular values instead.  Film nodes
(free, touched by film triangles and folds alone) are certified along their normals only: their
tangential motion changes the mesh, not the surface, and has next to no stiffness of its own.

Examples
--------
>>> import weingarten as wg
>>> from weingarten.certificate import certify
>>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, -0.24]]  # exact: z4 = -0.25 m
>>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
>>> net.loads[4] = [0, 0, -1.0]
>>> r = [[0, 0, 0]] * 4 + [[0, 0, -0.04]]  # its out-of-balance force (N)
>>> c = certify(net, X, r)
>>> round(c.bound, 6), bool(c.stable), c.linear  # |r| / 4 q: the error itself (a linear net)
(0.01, True, True)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps
from scipy.linalg import ldl
from scipy.sparse.linalg import LinearOperator, eigsh, splu

from weingarten.proofs import (
    EquilibriumProof,
    LinearProof,
    constraint_groups,
    normal_reduction,
    prove_constrained,
    prove_equilibrium,
    prove_linear,
    why_not_proved,
    why_not_proved_equilibrium,
)
from weingarten.result import Result, set_certifier
from weingarten.solvers import amg
from weingarten.solvers.direct import is_linear
from weingarten.system import Constraints, forces_ref, jacobian, unsupported

#: the lowest modes resolved: r's components along them are divided by their own eigenvalues, the
#: rest of r by the next eigenvalue (a rigorous bound, tighter than ||r|| / lambda_min when r is not
#: along the lowest mode)
MODES = 16
#: certify(eigen='auto') takes LOBPCG instead of a factorisation from this many free coordinates
LOBPCG_FROM = 300_000
#: LOBPCG's iteration cap
LOBPCG_ITERATIONS = 200


@dataclass
class Certificate:
    """An estimate of a state's distance from the exact equilibrium, and the stiffness's inertia.

    A certificate is proved (:attr:`proved`) where :mod:`weingarten.proofs` proved its bound and
    its stability verdict (the bound then the proof's, rounding included).  Otherwise it is an
    estimate: ||r|| / lambda_min computed in floating point, its residual and eigenvalue without
    bounds on their rounding, and for a nonlinear net first order in the residual.  :attr:`kind`
    says which.

    Attributes
    ----------
    bound : float
        ||x - x*||_2 (m) is estimated to be at most this (inf: K is not positive definite; NaN:
        not available, see note).
    lambda_min : float
        The smallest eigenvalue of K found (N/m): the bound divided by lambda_min - eigen_residual.
    eigen_residual : float
        That eigenvalue's residual ||K v - lambda v|| (N/m).
    residual_norm : float
        ||r||_2 over the free coordinates (N).
    negative : int
        K's negative pivots (its inertia; 0 for a stable equilibrium; -1: not known).
    zero : int
        K's zero pivots (0 for a stable equilibrium; -1: not known).
    linear : bool
        Whether the bound is exact (a linear net) rather than first order.
    note : str
        How it was found, or why not.
    proof : weingarten.proofs.LinearProof or weingarten.proofs.EquilibriumProof or None
        The proved bounds, where :func:`weingarten.proofs.prove_linear` (springs, q >= 0),
        :func:`weingarten.proofs.prove_equilibrium` (springs, films of constant stress, folds) or
        :func:`weingarten.proofs.kkt.prove_constrained` (with bars and enclosed volumes) proved
        them: then ``bound`` is the proved ``proof.error_2`` and the stability verdict is proved
        where the proof says so.

    Examples
    --------
    >>> from weingarten.certificate import Certificate
    >>> c = Certificate(bound=0.01, lambda_min=4.0, eigen_residual=0.0, residual_norm=0.04,
    ...                 negative=0, zero=0, linear=True)
    >>> c.stable, c.note
    (True, '')
    """

    bound: float
    lambda_min: float
    eigen_residual: float
    residual_norm: float
    negative: int
    zero: int
    linear: bool
    note: str = ""
    proof: LinearProof | EquilibriumProof | None = None

    @property
    def stable(self) -> bool | None:
        """The stability verdict, from the stiffness's inertia.

        Returns
        -------
        bool or None
            True for a positive definite stiffness, False with unstable (or zero) modes, None when
            not known (``negative`` is -1).

        Examples
        --------
        >>> from weingarten.certificate import Certificate
        >>> nan, inf = float("nan"), float("inf")
        >>> Certificate(inf, nan, nan, 0.0, negative=2, zero=0, linear=False).stable  # a saddle
        False
        >>> print(Certificate(nan, nan, nan, 0.0, negative=-1, zero=-1, linear=False).stable)
        None
        """
        if self.negative < 0:
            return None
        return self.negative == 0 and self.zero == 0

    @property
    def proved(self) -> bool:
        """Whether the bound and the stability verdict are proved (:attr:`proof` is set).

        Returns
        -------
        bool
            True where a proof of :mod:`weingarten.proofs` proved them (a theorem checked with its
            rounding bounded: :attr:`proof` says which); False where the bound is an estimate
            (:attr:`kind` says which).

        Examples
        --------
        >>> from weingarten.certificate import Certificate
        >>> Certificate(0.01, 4.0, 0.0, 0.04, negative=0, zero=0, linear=True).proved
        False
        """
        return self.proof is not None

    @property
    def max_error(self) -> float:
        """The proved bound on max |x - x*| over the free coordinates (m), or NaN if not proved.

        Returns
        -------
        float
            ``proof.error_max``, or NaN.

        Examples
        --------
        >>> from weingarten.certificate import Certificate
        >>> Certificate(0.01, 4.0, 0.0, 0.04, negative=0, zero=0, linear=True).max_error
        nan
        """
        return self.proof.error_max if self.proof is not None else float("nan")

    @property
    def kind(self) -> str:
        """Whether the bound is proved, and if it is an estimate, which.

        Returns
        -------
        str
            'proved: ...' with the theorem (:data:`weingarten.proofs.THEOREM`); for a linear net
            not proved, 'estimate: exact but for rounding (||r|| / lambda_min, neither bounded)';
            otherwise 'estimate: first order in the residual (||r|| / lambda_min at the state)'.

        Examples
        --------
        >>> from weingarten.certificate import Certificate
        >>> Certificate(0.01, 4.0, 0.0, 0.04, negative=0, zero=0, linear=False).kind
        'estimate: first order in the residual (||r|| / lambda_min at the state)'
        """
        if self.proof is not None:
            return self.proof.theorem
        if self.linear:
            return "estimate: exact but for rounding (||r|| / lambda_min, neither bounded)"
        return "estimate: first order in the residual (||r|| / lambda_min at the state)"


#: inertia(): a factorisation with zero or non-finite pivots is checked by dense eigenvalues up to
#: this size
DENSE_INERTIA = 2500


def inertia(K, zero_tol: float = 1e-12):
    """Return the counts of a symmetric sparse K's negative, zero and positive eigenvalues.

    Sylvester's law of inertia, from SuperLU's LU with diagonal pivots in symmetric mode (L D L^T, D
    = U's diagonal); 'zero' counts those below zero_tol times the largest.  Returns the
    factorisation too.

    Diagonal pivoting without 2 x 2 blocks (no Bunch-Kaufman in scipy's sparse solvers) is not
    reliable once a pivot vanishes: an indefinite K with zero diagonal entries (a film's free edge
    moving in its plane: the dense eigenvalues 8 negative, 2 zero, 98 positive) read 2 negative and
    100 zero pivots. So a factorisation with a zero or non-finite pivot, or with a negative one (an
    indefinite K, whose pivots may grow), is recounted by :func:`bunch_kaufman_inertia` up to
    DENSE_INERTIA unknowns (lu is None where a pivot vanished), and refused (RuntimeError) above
    where a pivot vanished.

    Parameters
    ----------
    K : scipy.sparse matrix, shape (m, m)
        The symmetric matrix.
    zero_tol : float, default 1e-12
        Pivots (or eigenvalues) at most this times the largest in magnitude count as zero.

    Returns
    -------
    negative : int
        The number of negative eigenvalues.
    zero : int
        The number of zero eigenvalues (always 0 when read from the pivots).
    positive : int
        The number of positive eigenvalues.
    lu : scipy.sparse.linalg.SuperLU or None
        The factorisation, or None where the dense eigenvalues were counted.

    Raises
    ------
    RuntimeError
        Where SuperLU pivots off the diagonal, finds K exactly singular, or gives zero or
        non-finite pivots, for more than DENSE_INERTIA unknowns.

    Examples
    --------
    >>> import scipy.sparse as sps
    >>> from weingarten.certificate import inertia
    >>> inertia(sps.diags([2.0, -1.0, 3.0]))[:3]
    (1, 0, 2)
    >>> inertia(sps.csr_matrix([[1.0, 1.0], [1.0, 1.0 + 1e-14]]))  # a zero pivot: dense eigenvalues
    (0, 1, 1, None)
    """
    K = sps.csc_matrix(K)
    try:
        lu = splu(
            K, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0, options={"SymmetricMode": True}
        )
    except RuntimeError:  # exactly singular to SuperLU
        lu = None
    if lu is None or not np.array_equal(lu.perm_r, lu.perm_c):
        if K.shape[0] <= DENSE_INERTIA:  # a zero pivot: Bunch-Kaufman's 2 x 2 blocks take it
            return (*bunch_kaufman_inertia(K, zero_tol), None)
        raise RuntimeError(
            "inertia: SuperLU pivoted off the diagonal or found K singular; the inertia is not "
            "read from its pivots"
        )
    d = lu.U.diagonal()
    big = np.abs(d[np.isfinite(d)]).max() if np.isfinite(d).any() else 1.0
    z = np.abs(d) <= zero_tol * big
    if z.any() or not np.all(np.isfinite(d)):
        if K.shape[0] > DENSE_INERTIA:
            raise RuntimeError(
                f"inertia: {int(z.sum() + (~np.isfinite(d)).sum())} zero or non-finite pivots of "
                f"{K.shape[0]} without 2 x 2 pivoting: the inertia is not read from them"
            )
        return (*bunch_kaufman_inertia(K, zero_tol), None)
    if np.any(d < 0) and K.shape[0] <= DENSE_INERTIA:
        # indefinite: diagonal pivots without 2 x 2 blocks may grow and lose their signs; the
        # count is read from a Bunch-Kaufman factorisation (LAPACK sytrf: backward stable)
        return (*bunch_kaufman_inertia(K, zero_tol), lu)
    return int(np.sum(d < 0)), 0, int(np.sum(d > 0)), lu


def bunch_kaufman_inertia(K, zero_tol: float = 1e-12) -> tuple[int, int, int]:
    """Return the counts of a symmetric K's negative, zero and positive eigenvalues (dense).

    Sylvester's law of inertia on the block-diagonal D of K = L D L^T from the Bunch-Kaufman
    factorisation with symmetric pivoting (scipy.linalg.ldl, LAPACK sytrf): 1 x 1 blocks by their
    sign, 2 x 2 blocks by their eigenvalues; 'zero' counts those at most zero_tol times the
    largest in magnitude.

    Parameters
    ----------
    K : scipy.sparse matrix or numpy.ndarray, shape (m, m)
        The symmetric matrix.
    zero_tol : float, default 1e-12
        The relative threshold of a zero.

    Returns
    -------
    negative : int
        The number of negative eigenvalues.
    zero : int
        The number of zero eigenvalues.
    positive : int
        The number of positive eigenvalues.

    Examples
    --------
    A matrix with zeros on its diagonal (no 1 x 1 pivot without a 2 x 2 block): one negative, one
    positive eigenvalue (+-1), and a positive one.

    >>> import numpy as np
    >>> from weingarten.certificate import bunch_kaufman_inertia
    >>> bunch_kaufman_inertia(np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 2.0]]))
    (1, 0, 2)
    """
    A = K.toarray() if sps.issparse(K) else np.asarray(K, float)
    _, D, _ = ldl(A, lower=True)
    ev = []
    i, m = 0, len(D)
    while i < m:
        if i + 1 < m and D[i + 1, i] != 0.0:
            ev += list(np.linalg.eigvalsh(D[i : i + 2, i : i + 2]))
            i += 2
        else:
            ev.append(D[i, i])
            i += 1
    ev = np.asarray(ev)
    tol = zero_tol * max(np.abs(ev).max(initial=0.0), 1e-300)
    return int((ev < -tol).sum()), int((np.abs(ev) <= tol).sum()), int((ev > tol).sum())


def bounded_error(net, X, X_exact) -> float:
    """Return the error (m) that :func:`certify` bounds, against a known equilibrium X_exact.

    The 2-norm over the free coordinates of X - X_exact, where at film nodes (certified along their
    normals) only the normal component counts (their tangential place in the surface is the
    regularisation's, not the answer's).

    Parameters
    ----------
    net : Net
        The net.
    X : array_like, shape (n, 3)
        The state certified (m).
    X_exact : array_like, shape (n, 3)
        The exact equilibrium (m).

    Returns
    -------
    float
        The error (m).

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.certificate import certify
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, -0.24]]  # exact: z4 = -0.25 m
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
    >>> net.loads[4] = [0, 0, -1.0]
    >>> r = [[0, 0, 0]] * 4 + [[0, 0, -0.04]]  # its out-of-balance force (N)
    >>> from weingarten.certificate import bounded_error
    >>> exact = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, -0.25]]
    >>> round(bounded_error(net, X, exact), 6) <= round(certify(net, X, r).bound, 6)
    True
    """
    X, X_exact = np.asarray(X, float), np.asarray(X_exact, float)
    free = ~net.fixed.reshape(-1)
    T, _ = normal_reduction(net, X, free)
    return float(np.linalg.norm(T.T @ (X - X_exact).reshape(-1)[free]))


def certify(net, X, residuals=None, eigen: str = "auto") -> Certificate:
    """Return the certificate of the state X of ``net`` with out-of-balance forces ``residuals``.

    X may be a :class:`~weingarten.result.Result` (its nodes and residuals; its ``certificate`` is
    set). A net with a group Newton cannot handle gets a certificate of NaNs that says so; a
    symmetric stiffness that is not positive definite, an infinite bound; a stiffness that is not
    symmetric, a first-order bound from its singular values and no stability verdict; a constrained
    net, the stability on the constraints' tangent space and the bound of the KKT system (module
    docstring).

    Parameters
    ----------
    net : Net
        The net.
    X : array_like, shape (n, 3), or Result
        The state (m), or a solver's Result.
    residuals : array_like, shape (n, 3), optional
        The out-of-balance forces (N), zero at held coordinates; needed unless X is a Result.
    eigen : {'auto', 'shift-invert', 'lobpcg'}, default 'auto'
        How the lowest eigenpairs of a symmetric stiffness are found: 'shift-invert' (one sparse
        factorisation, whose pivots also give the inertia), 'lobpcg' (no factorisation: LOBPCG
        preconditioned by a V-cycle of our multigrid, :mod:`weingarten.solvers.amg`; stability then
        read from its smallest eigenvalue, resolved from 0 by its residual), or 'auto': 'lobpcg'
        from LOBPCG_FROM free coordinates, where a factorisation would cost more than the multigrid
        solve it certifies.

    Returns
    -------
    Certificate
        The bound, the eigenvalue it used, the inertia and a note on how it was found.

    Raises
    ------
    ValueError
        For an unknown ``eigen``, or no residuals with X not a Result.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.certificate import certify
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, -0.24]]  # exact: z4 = -0.25 m
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
    >>> net.loads[4] = [0, 0, -1.0]
    >>> r = [[0, 0, 0]] * 4 + [[0, 0, -0.04]]  # its out-of-balance force (N)
    >>> c = certify(net, X, r)
    >>> round(c.bound, 6), c.lambda_min, round(c.residual_norm, 6), c.negative, c.zero
    (0.01, 4.0, 0.04, 0, 0)
    >>> c.proved, round(c.max_error, 12)  # a springs-only net, q > 0: proved, |z4 + 0.25| <= 0.01
    (True, 0.01)
    >>> c.note.split("; ")
    ['exact (a linear net)', 'the 2 lowest eigenvalues resolved',
     'proved (M-matrix and Collatz-Wielandt, rounding enclosed)']
    >>> result = wg.newton(net)
    >>> certify(net, result) is result.certificate
    True
    """
    if eigen not in ("auto", "shift-invert", "lobpcg"):
        raise ValueError(
            f"certify: eigen must be 'auto', 'shift-invert' or 'lobpcg', got {eigen!r}"
        )
    if isinstance(X, Result):
        res = X
        res.certificate = certify(net, res.nodes, res.residuals, eigen=eigen)
        return res.certificate
    if residuals is None:
        raise ValueError("certify: give the residuals (n, 3) N, or a Result")
    X = np.asarray(X, float)
    free = ~net.fixed.reshape(-1)
    rfull = np.asarray(residuals, float).reshape(-1)
    nan = float("nan")
    bad = unsupported(net)
    if bad:
        return Certificate(
            nan,
            nan,
            nan,
            float(np.linalg.norm(rfull[free])),
            -1,
            -1,
            False,
            f"not available: no Jacobian for {', '.join(bad)}",
        )
    T, film = normal_reduction(net, X, free)
    r = T.T @ rfull[free]
    rn = float(np.linalg.norm(r))
    C = Constraints(net)
    H = jacobian(net, X)
    G = sps.csr_matrix((0, int(free.sum())))
    if C.groups:  # the multipliers that best balance the state, then the Lagrangian's Hessian
        sizes = C.sizes(X)
        GF = C.gradient(X)[:, free]
        f = forces_ref(net, X).reshape(-1)[free]
        mu = -splu((GF @ GF.T).tocsc() + 1e-14 * sps.identity(GF.shape[0], format="csc")).solve(
            GF @ f
        )
        H = H + C.hessian(X, mu, sizes)
        G = (GF @ T).tocsr()
    K = (T.T @ (-H)[free][:, free] @ T).tocsc()
    asym = abs(K - K.T)
    symmetric = not (asym.nnz and asym.max() > 1e-10 * abs(K).max())
    if symmetric:
        K = ((K + K.T) * 0.5).tocsc()
    linear = is_linear(net) and not C.groups
    where = f" ({film} film nodes along their normals only)" if film else ""
    if G.shape[0]:
        return _proved(net, X, _constrained(C, X, K, G, T, f, GF, mu, symmetric, where))
    if not symmetric:
        # no energy: no inertia to read a stability from; the error still obeys K dx = r
        bound, low, eta, k, note = mode_split_bound(K, r, False, None)
        return _proved(
            net,
            X,
            Certificate(
                bound,
                low,
                eta,
                rn,
                -1,
                -1,
                linear,
                "first order (the stiffness at the state, not symmetric: a height law of stress or "
                f"pressure, or pressure on an open surface); {note}{where}; stability not known",
            ),
        )
    if eigen == "lobpcg" or (eigen == "auto" and K.shape[0] >= LOBPCG_FROM):
        c = _lobpcg_certificate(K, r, rn, linear, where)
        if c is not None:
            return _proved(net, X, c)
    try:
        neg, zero, pos, lu = inertia(K)
    except RuntimeError as exc:
        return Certificate(
            float("inf"), nan, nan, rn, -1, -1, linear, f"stability not known, no bound ({exc})"
        )
    if neg or zero:
        return Certificate(
            float("inf"),
            nan,
            nan,
            rn,
            neg,
            zero,
            linear,
            f"the stiffness has {neg} negative and {zero} zero eigenvalues{where}: not a stable "
            "equilibrium, no bound",
        )
    bound, low, eta, k, note = mode_split_bound(K, r, True, lu)
    return _proved(
        net,
        X,
        Certificate(
            bound,
            low,
            eta,
            rn,
            neg,
            zero,
            linear,
            ("exact (a linear net)" if linear else "first order (the stiffness at the state)")
            + f"; {note}{where}",
        ),
    )


def _proved(net, X, c: Certificate) -> Certificate:
    """Return c with proved bounds where they can be proved.

    A springs net with q >= 0: :func:`weingarten.proofs.prove_linear` (per coordinate); a net of
    springs and films of constant stress found stable:
    :func:`weingarten.proofs.prove_equilibrium` (a ball holding exactly one equilibrium).  The
    estimate's figures stay (lambda_min, the note); the bound becomes the proved one, and the note
    says why a net was not proved.
    """
    why = why_not_proved(net) if c.linear else None
    if c.linear and why is None:
        p = prove_linear(net, X)
        if p is not None:
            c.bound, c.proof = p.error_2, p
            c.note += "; proved (M-matrix and Collatz-Wielandt, rounding enclosed)"
            return c
        why = "the M-matrix checks did not pass in float64 (K v > 0 not shown)"
    constrained = bool(constraint_groups(net))
    why_eq = why_not_proved_equilibrium(net, X, constraints=constrained)
    if why_eq is None and c.stable is False:
        why_eq = "the stiffness is not positive definite"
    if why_eq is None:
        reasons: list[str] = []
        q = prove_constrained(net, X, why=reasons) if constrained else prove_equilibrium(net, X)
        if q is not None:
            c.bound, c.proof = q.error_2, q
            c.note += (
                "; proved (Newton-Kantorovich on the KKT system, the Jacobian enclosed over the "
                "ball)"
                if constrained
                else "; proved (Newton-Kantorovich, the Jacobian enclosed over the ball)"
            )
            if not q.stable:
                c.note += "; its stability not proved (K + r B^T B not shown positive definite)"
            elif c.negative < 0:  # not symmetric: the symmetric part proved > 0
                c.negative, c.zero = 0, 0
                c.note += (
                    "; stable: the stiffness's symmetric part is positive definite (every "
                    "eigenvalue with a positive real part)"
                )
            return c
        why_eq = (
            reasons[0]
            if reasons
            else "the Newton-Kantorovich ball did not close (relax further: a smaller residual)"
        )
    c.note += "; not proved: " + "; ".join(w for w in (why, why_eq) if w)
    return c


def _lobpcg_certificate(K, r, rn, linear, where):
    """Return the certificate of a symmetric K from LOBPCG, or None where the caller must factorise.

    k = MODES + 1 lowest eigenpairs, preconditioned by a V-cycle of our multigrid on K, applied
    three columns at a time: positive definite when the smallest eigenvalue less its residual is
    positive (the inertia is not counted: LOBPCG is trusted to have found the smallest, which a
    factorisation would prove); None where K has a non-positive diagonal entry, or its multigrid
    hierarchy fails (then no multigrid: the caller factorises).
    """
    from scipy.sparse.linalg import lobpcg

    K = sps.csr_matrix(K)
    if not np.all(K.diagonal() > 0):
        return None
    m = K.shape[0]
    k = min(MODES + 1, m - 1)
    try:
        h = amg.hierarchy(K)
    except (
        np.linalg.LinAlgError,
        ValueError,
    ):  # K indefinite (its coarsest level not definite): factorise
        return None
    Z = np.empty((m, 3))

    def precondition(Y):
        Y = np.asarray(Y, float).reshape(m, -1)
        out = np.empty_like(Y)
        for j in range(0, Y.shape[1], 3):
            block = np.zeros((m, 3))
            w = min(3, Y.shape[1] - j)
            block[:, :w] = Y[:, j : j + w]
            amg.vcycle(h, block, Z)
            out[:, j : j + w] = Z[:, :w]
        return out

    M = LinearOperator((m, m), matvec=precondition, matmat=precondition, dtype=float)
    X0 = np.random.default_rng(0).standard_normal((m, k))
    import warnings

    with (
        warnings.catch_warnings()
    ):  # (its "not reaching the requested tolerance": eta is checked below)
        warnings.simplefilter("ignore", UserWarning)
        w, V = lobpcg(K, X0, M=M, largest=False, tol=1e-8, maxiter=LOBPCG_ITERATIONS)
    order = np.argsort(w)
    w, V = w[order], V[:, order] / np.linalg.norm(V[:, order], axis=0)
    eta = np.linalg.norm(K @ V - V * w, axis=0)
    low = w - eta
    if not np.all(low > 0):  # every lower bound the split divides by (and the stability) must hold
        return Certificate(
            float("inf"),
            float(w[0]),
            float(eta[0]),
            rn,
            -1,
            -1,
            linear,
            f"LOBPCG's smallest eigenvalue {w[0]:.3g} is not resolved from 0 (residual "
            f"{eta[0]:.2g}){where}: stability not known, no bound",
        )
    kk = k - 1
    c = V[:, :kk].T @ r
    rest = max(rn * rn - float(c @ c), 0.0)
    bound = float(np.sqrt(np.sum((c / low[:kk]) ** 2) + rest / low[kk] ** 2))
    return Certificate(
        bound,
        float(w[0]),
        float(eta[0]),
        rn,
        0,
        0,
        linear,
        ("exact (a linear net)" if linear else "first order (the stiffness at the state)")
        + f"; the {kk} lowest eigenvalues by LOBPCG with a multigrid preconditioner (positive: "
        f"stable, assuming LOBPCG found the smallest){where}",
    )


def mode_split_bound(A, b, symmetric: bool, lu):
    """Return an estimate of ||A^-1 b||_2 by the split over A's modes nearest singular.

    The split is over the k = MODES modes of A nearest singular.  Symmetric A (definite, or a KKT
    matrix): its eigenpairs nearest 0 (shift-invert Lanczos), each |lambda| lowered by its residual
    eta = ||A v - lambda v|| (Bauer-Fike); otherwise the singular triplets: the right singular
    vectors v from A^T A (shift-invert by A^-1 A^-T, one LU), u = A v / sigma, sigma^2 lowered by
    the residual of A^T A.  A^-1 b = sum v_i (u_i . b) / sigma_i; the k modes exactly, the rest of b
    over the (k+1)-th value's lower bound.  lambda_min: the smallest |lambda| or sigma found.
    It is an estimate: the eigenpairs are floating-point approximations, and the modes beyond the
    (k+1)-th are assumed no nearer singular than it (Lanczos converges to the extreme ones).

    Parameters
    ----------
    A : scipy.sparse matrix, shape (m, m)
        The matrix (a stiffness in N/m, or a KKT matrix).
    b : numpy.ndarray, shape (m,)
        The right-hand side (N).
    symmetric : bool
        Whether A is symmetric (eigenpairs) or not (singular triplets).
    lu : scipy.sparse.linalg.SuperLU or None
        A factorisation of A to reuse, or None to make one.

    Returns
    -------
    bound : float
        The estimate of ||A^-1 b||_2 (m); inf when the smallest mode is not resolved from 0.
    lambda_min : float
        The smallest |eigenvalue| or singular value found (N/m).
    eta : float
        Its residual (N/m).
    k : int
        The number of modes split off exactly.
    note : str
        What was resolved.

    Examples
    --------
    >>> import numpy as np, scipy.sparse as sps
    >>> from weingarten.certificate import mode_split_bound
    >>> A = sps.diags([1.0, 2.0, 4.0]).tocsc()
    >>> bound, lam, eta, k, note = mode_split_bound(A, np.array([1.0, 2.0, 4.0]), True, None)
    >>> round(bound, 12), lam, k  # A^-1 b = (1, 1, 1)
    (1.732050807569, 1.0, 2)
    """
    m = A.shape[0]
    k = min(MODES, m - 1)
    nb = float(np.linalg.norm(b))
    if k < 1 or m <= 3 * MODES:
        if symmetric:
            w, V = np.linalg.eigh(A.toarray())
            U = V
        else:
            Uf, w, Vt = np.linalg.svd(A.toarray())
            U, V = Uf, Vt.T
    else:
        if lu is None:
            lu = splu(
                sps.csc_matrix(A),
                permc_spec="MMD_AT_PLUS_A",
                diag_pivot_thresh=0.1,
                options={"SymmetricMode": True},
            )
        if symmetric:
            op = LinearOperator((m, m), matvec=lu.solve, dtype=float)
            w, V = eigsh(A, k=k + 1, sigma=0.0, which="LM", OPinv=op, tol=1e-10)
            V = V / np.linalg.norm(V, axis=0)
            U = V
        else:
            AtA = LinearOperator((m, m), matvec=lambda x: A.T @ (A @ x), dtype=float)
            op = LinearOperator(
                (m, m), matvec=lambda x: lu.solve(lu.solve(x, trans="T")), dtype=float
            )
            s2, V = eigsh(AtA, k=k + 1, sigma=0.0, which="LM", OPinv=op, tol=1e-10)
            V = V / np.linalg.norm(V, axis=0)
            w = np.sqrt(np.abs(s2))
            U = None
    if symmetric:
        eta = np.linalg.norm(A @ V - V * w, axis=0)
        order = np.argsort(np.abs(w))
        w, V, eta = np.abs(w[order]), V[:, order], eta[order]
        U = V
        low = w - eta
    else:
        AV = A @ V
        sig = np.linalg.norm(AV, axis=0)
        eta2 = np.linalg.norm(A.T @ AV - V * sig**2, axis=0)  # the residual of A^T A v = sigma^2 v
        order = np.argsort(sig)
        sig, V, AV, eta2 = sig[order], V[:, order], AV[:, order], eta2[order]
        U = AV / np.where(sig > 0, sig, 1.0)
        w, eta = sig, eta2 / np.maximum(2 * sig, 1e-300)  # the residual in sigma, to first order
        low = np.sqrt(np.maximum(sig**2 - eta2, 0.0))
        if np.abs(U.T @ U - np.eye(U.shape[1])).max() > 1e-6:
            k = 0  # the u's not orthonormal: no split
    k = min(k, len(w) - 1)
    if not np.all(low[: k + 1] > 0):  # every lower bound the split divides by
        return (
            float("inf"),
            float(w[0]),
            float(eta[0]),
            0,
            "the smallest mode is not resolved from 0 (lambda - eta <= 0)",
        )
    if k > 0:
        c = U[:, :k].T @ b
        rest = max(nb * nb - float(c @ c), 0.0)
        bound = float(np.sqrt(np.sum((c / low[:k]) ** 2) + rest / low[k] ** 2))
    else:
        bound = nb / float(low[0])
    kind = "eigenvalues" if symmetric else "singular values"
    return bound, float(w[0]), float(eta[0]), k, f"the {k} lowest {kind} resolved"


def _constrained(C, X, K, G, T, f, GF, mu, symmetric, where):
    """Return the certificate of a constrained net.

    The stability on the constraints' tangent space (the inertia of K + rho G^T G) and the error
    bound of the linearised KKT system::

        [[K, G^T], [G, 0]] [dx; -dmu] = [R; -c]      (R = f + G^T mu, least-squares mu;
                                                      c the constraints' values)

    whose solution bounds ||dx||_2 <= ||(dx, dmu)||_2 by the mode split
    (:func:`mode_split_bound`); G's rows scaled to the stiffness (the constraints in units of
    force, the multipliers' steps in metres), which changes dmu's units but not dx.
    """
    nan = float("nan")
    names = ", ".join(g.NAME for g in C.groups)
    R = T.T @ (f + GF.T @ mu)
    cval = C.values(X)
    kscale = max(float(np.abs(K.diagonal()).mean()), 1e-300)
    gnorm = np.sqrt(np.asarray(G.multiply(G).sum(axis=1)).ravel())
    live = gnorm > 0  # a constraint on held coordinates alone: no free motion changes it
    G, cval, gnorm = G[np.flatnonzero(live)], cval[live], gnorm[live]
    D = kscale / gnorm
    Gs = (sps.diags(D) @ G).tocsr()
    b = np.concatenate([R, -D * cval])
    rn = float(np.linalg.norm(b))
    neg = zero = -1
    verdict = "stability not known (the stiffness is not symmetric)"
    if symmetric:
        # K + rho G^T G has, for rho large, as many negative eigenvalues as K on the null space of G
        rho = 1e6 * max(abs(K.diagonal()).max(), 1e-300) / max(float((gnorm**2).max()), 1e-300)
        try:
            neg, zero, pos, _ = inertia((K + rho * (G.T @ G)).tocsc())
            verdict = (
                "stable" if not (neg or zero) else f"{neg} unstable and {zero} zero modes"
            ) + f" on the tangent space of the constraints ({names})"
        except RuntimeError as exc:
            return Certificate(
                nan, nan, nan, rn, -1, -1, False, f"the constrained stiffness is singular ({exc})"
            )
    S = sps.bmat([[K, Gs.T], [Gs, None]], format="csc")
    try:
        bound, low, eta, k, note = mode_split_bound(S, b, symmetric, None)
    except RuntimeError as exc:
        return Certificate(
            nan,
            nan,
            nan,
            rn,
            neg,
            zero,
            False,
            f"{verdict}{where}; not available: the KKT matrix is singular ({exc}; redundant "
            "constraints?)",
        )
    if neg > 0 or zero > 0:
        bound = float("inf")
    elif not np.isfinite(bound):
        # stable on the tangent space, yet the KKT matrix is singular: G is rank deficient
        # (redundant constraints, e.g. every side of a closed chain of equal bars); dx is still
        # determined, the split over (dx, dmu) is not
        return Certificate(
            nan,
            low,
            eta,
            rn,
            neg,
            zero,
            False,
            f"{verdict}{where}; not available: the KKT matrix is singular to rounding (smallest "
            f"|lambda| {low:.2g}: redundant constraints?)",
        )
    return Certificate(
        bound,
        low,
        eta,
        rn,
        neg,
        zero,
        False,
        f"{verdict}{where}; first order, the KKT system of the constraints ({note})",
    )


# Result.certificate computes this module's certificate (weingarten.result cannot import it: see
# result.CERTIFY)
set_certifier(certify)
