"""Proved error bounds for linear nets: theorems checked in floating point, rounding included.

A springs-only net with held coordinates has, per group of coordinates sharing their free nodes
(:func:`~weingarten.solvers.direct.coordinate_groups`), the stiffness K = L_FF: the weighted graph
Laplacian of its springs restricted to the free nodes.  The exact equilibrium x* of the net's data
(the given float64 positions of the held nodes, tension coefficients and loads, taken as exact)
solves K x* = b; the state X has the exact residual r = b - K X, and its error e = X - x* solves
K e = -r.

Where every tension coefficient is >= 0, K is a Z-matrix (off-diagonal entries -q <= 0, read from
the data's signs exactly), and the proof rests on two classical facts:

1. A Z-matrix K with a vector v > 0 such that K v > 0 is a nonsingular M-matrix (Berman and
   Plemmons, *Nonnegative Matrices in the Mathematical Sciences*, ch. 6, condition I27): its
   inverse is entrywise >= 0, and, being symmetric, it is positive definite (the stable verdict,
   proved).
2. Collatz-Wielandt: for such K and any v > 0, lambda_min(K) >= min_i (K v)_i / v_i (the upper
   Collatz-Wielandt bound on the Perron root of the nonnegative matrix s I - K).

So with v near the lowest eigenvector (inverse iteration from the ones vector: its Perron vector),
||e||_2 <= ||r||_2 / lambda_low, lambda_low = min_i (K v)_i / v_i; and componentwise, for any y
with K y >= |r| (checked, not assumed), |e| <= K^-1 |r| <= y.  Tighter, in the manner of
verified linear solvers (Rump's verifylss): with delta a solve of K delta = f (f = -r the
out-of-balance forces) and rho = f - K delta what it leaves, e = -delta - K^-1 rho, so
|e| <= |delta| + y for K y >= |rho|: the bound is the computed correction plus a term of the order
of the solve's own rounding, and tight to a few digits whatever the residual's shape.  The vectors
v, y and delta come from a floating-point factorisation
(:func:`~weingarten.solvers.factor.factorise`); nothing about them is assumed: each inequality is
checked with the rounding of its own evaluation bounded
(:func:`weingarten.rounding.edge_forces_enclosure`), so an inexact v or y costs tightness, never
truth.  The residual r is enclosed the same way, from X itself (not from the solver's forces).

A net with a strut (q < 0) or another group (slides, films, ...) is not proved here:
:func:`prove_linear` returns None with the reason in :func:`why_not_proved`.

Examples
--------
A chain of three springs between held ends, its two free nodes at their exact equilibrium but for
1 mm: the proved bounds enclose the error.

>>> import numpy as np
>>> import weingarten as wg
>>> from weingarten.proofs import prove_linear
>>> X = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0.0]])
>>> net = wg.Net(X, springs=[[0, 1], [1, 2], [2, 3]], q=1.0).fix([0, 3])
>>> Y = X.copy()
>>> Y[1, 2] = 1e-3
>>> p = prove_linear(net, Y)
>>> bool(p.error_2 >= 1e-3), bool(p.error_max >= 1e-3), round(p.lambda_low, 6)
(True, True, 1.0)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from weingarten.elements.springs import Springs
from weingarten.net import Net
from weingarten.rounding import down, edge_forces_enclosure, norm2_up, up
from weingarten.solvers.direct import coordinate_groups, laplacian, stiffness
from weingarten.solvers.factor import factorise

#: inverse iterations for the vector v of the Collatz-Wielandt bound: each gains a factor
#: lambda_1 / lambda_2 on the bound's distance to lambda_min (2/5 on a square grid)
INVERSE_ITERATIONS = 16
#: y of the componentwise bound is the solve of K y = |r| scaled by 1 + this, plus a multiple of
#: K^-1 1 that covers what the check finds short
MARGIN = 1e-6

THEOREM = (
    "proved: K = L_FF is a Z-matrix with K v > 0 for a v > 0 (a nonsingular M-matrix, so K^-1 >= 0 "
    "and K is positive definite); lambda_min >= min (Kv)_i / v_i (Collatz-Wielandt), "
    "||e||_2 <= ||r||_2 / lambda_min, and |e| <= y for K y >= |r|; every product and residual "
    "enclosed with its rounding bounded"
)


@dataclass
class LinearProof:
    """Proved bounds on a linear net's state X against its exact equilibrium x*.

    Attributes
    ----------
    error_2 : float
        ||X - x*||_2 over the free coordinates is at most this (m): the norm of ``errors``.
    error_2_spectral : float
        The same by the spectral route, ||r||_2 / lambda_low (m): looser where the residual is
        not in the lowest mode, independent of ``errors``.
    error_max : float
        max |X - x*| over the free coordinates is at most this (m).
    errors : numpy.ndarray, shape (n, 3)
        Per coordinate, |X - x*| is at most this (m); 0 at held coordinates.
    lambda_low : float
        A proved lower bound on the smallest eigenvalue of the stiffness (N/m), over the
        coordinate groups: positive, so the stiffness is positive definite.
    residual_2 : float
        A proved upper bound on ||b - K X||_2 (N).
    theorem : str
        What was proved, and by which argument.

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.proofs import THEOREM, LinearProof
    >>> p = LinearProof(1e-3, 1e-3, 1e-3, np.zeros((2, 3)), 1.0, 1e-3, THEOREM)
    >>> p.theorem.startswith("proved")
    True
    """

    error_2: float
    error_2_spectral: float
    error_max: float
    errors: np.ndarray
    lambda_low: float
    residual_2: float
    theorem: str


def why_not_proved(net: Net) -> str | None:
    """Return why :func:`prove_linear` cannot prove the net's bounds, or None where it can.

    Parameters
    ----------
    net : weingarten.Net
        The net.

    Returns
    -------
    str or None
        The reason (another group than springs, a strut, no free coordinate), or None.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.proofs import why_not_proved
    >>> net = wg.Net([[0, 0, 0], [1, 0, 0], [2, 0, 0]], springs=[[0, 1], [1, 2]], q=[1.0, -1.0])
    >>> why_not_proved(net.fix([0, 2]))
    'spring 1 has q = -1.0 < 0 (a strut): K is no Z-matrix, the M-matrix proof does not apply'
    """
    other = [g.NAME for g in net.active_groups() if not isinstance(g, Springs)]
    if other:
        return f"the proof covers springs-only nets; this net has {', '.join(other)}"
    _, w = stiffness(net)
    if np.any(w < 0):
        e = int(np.flatnonzero(w < 0)[0])
        return (
            f"spring {e} has q = {w[e]} < 0 (a strut): K is no Z-matrix, the M-matrix proof does "
            "not apply"
        )
    if not np.isfinite(w).all():
        return "a tension coefficient is not finite"
    if not coordinate_groups(net.fixed):
        return "no free coordinate"
    return None


def _K_times(v, F, n, edges, w):
    """Return K v over the free nodes F (v given on F, 0 elsewhere) and its rounding radius."""
    V = np.zeros((n, 1))
    V[F, 0] = v
    f, rad = edge_forces_enclosure(V, edges, w, np.zeros((n, 1)))
    return -f[F, 0], rad[F, 0]  # K v = -(the forces of V)


def _K_lower(v, F, n, edges, w):
    """Return a proved lower bound on K v over the free nodes F."""
    kv, rad = _K_times(v, F, n, edges, w)
    return down(kv - rad)


def _cover(rhs_up, ones, w1, fac, F, n, edges, w):
    """Return y >= 0 with K y >= rhs_up proved, or None: a solve, then K^-1 1 for what is short."""
    y = np.maximum(fac.solve(rhs_up).reshape(-1) * (1 + MARGIN), 0.0)
    short = rhs_up - _K_lower(y, F, n, edges, w)
    if np.any(short > 0):  # K (y + t ones) >= K y + t w1
        y = up(y + up(2 * float(short.max()) / float(w1.min())) * ones)
        if np.any(rhs_up > _K_lower(y, F, n, edges, w)):
            return None
    return y


def prove_linear(net: Net, X, backend: str = "auto") -> LinearProof | None:
    """Return proved bounds on the distance of the state X from the net's exact equilibrium.

    See the module docstring for the theorem.  None where the net is outside the proof (see
    :func:`why_not_proved`) or where the checks fail (K v > 0 not verified: the net's stiffness
    is then singular or too ill-conditioned for float64 to show otherwise).

    Parameters
    ----------
    net : weingarten.Net
        A springs-only net with tension coefficients >= 0.
    X : array_like, shape (n, 3)
        The state (m); its held coordinates are the net's.
    backend : {'auto', 'cholmod', 'superlu'}, default 'auto'
        The factorisation that makes the vectors the proof checks.

    Returns
    -------
    LinearProof or None
        The proved bounds.

    Raises
    ------
    ValueError
        When X has not the net's shape, is not finite, or moves a held coordinate.

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> from weingarten.proofs import prove_linear
    >>> net = wg.Net([[0, 0, 0], [1, 0, 0], [2, 0, 0]], springs=[[0, 1], [1, 2]],
    ...              q=1.0, loads=[[0, 0, 0], [0, 0, -1.0], [0, 0, 0]]).fix([0, 2])
    >>> p = prove_linear(net, wg.solve_linear(net).nodes)
    >>> bool(p.error_max < 1e-14), bool(p.lambda_low > 1.99)  # K = [2]: lambda = 2 N/m
    (True, True)
    """
    X = np.asarray(X, float)
    if X.shape != net.nodes.shape:
        raise ValueError(f"prove_linear: X has shape {X.shape}, the net's nodes {net.nodes.shape}")
    if not np.isfinite(X).all():
        i = int(np.flatnonzero(~np.isfinite(X).all(axis=1))[0])
        raise ValueError(f"prove_linear: node {i} of X is not finite: {X[i].tolist()}")
    moved = net.fixed & (X != net.nodes)
    if moved.any():
        i, c = (int(k) for k in np.argwhere(moved)[0])
        raise ValueError(f"prove_linear: X moves node {i}'s held coordinate {'xyz'[c]}")
    if why_not_proved(net) is not None:
        return None
    n = net.n_nodes
    edges, w = stiffness(net)
    f, rad = edge_forces_enclosure(X, edges, w, net.loads)
    r_up = up(np.abs(f) + rad)  # |exact residual| <= r_up at every coordinate
    free = ~net.fixed
    L = laplacian(net).tocsc()
    errors = np.zeros((n, 3))
    lam = np.inf
    for F, cs in coordinate_groups(net.fixed):
        try:
            fac = factorise(L[F][:, F], symmetric=True, backend=backend)
            ones = fac.solve(np.ones(len(F))).reshape(-1)
        except (RuntimeError, ValueError, ArithmeticError):
            return None  # singular to the factorisation: nothing to prove with
        if not (np.isfinite(ones).all() and np.all(ones > 0)):
            return None
        w1 = _K_lower(ones, F, n, edges, w)
        if not np.all(w1 > 0):
            return None  # K v > 0 not shown: no M-matrix proof
        v, best = ones, float(np.min(down(w1 / ones)))
        for _ in range(INVERSE_ITERATIONS):
            v = fac.solve(v / np.abs(v).max()).reshape(-1)
            if not np.all(v > 0):
                break
            kv = _K_lower(v, F, n, edges, w)
            if not np.all(kv > 0):
                break
            best = max(best, float(np.min(down(kv / v))))
        lam = min(lam, best)
        for c in cs:
            # e = -K^-1 f = -delta - K^-1 rho, rho = f - K delta: delta the solve's correction,
            # rho what it leaves, enclosed; |e| <= |delta| + y with K y >= |rho|
            delta = fac.solve(f[F, c]).reshape(-1)
            kd, kd_rad = _K_times(delta, F, n, edges, w)
            rho_up = up(np.abs(f[F, c] - kd) + up(rad[F, c] + kd_rad))
            y = _cover(rho_up, ones, w1, fac, F, n, edges, w)
            if y is None:
                y = _cover(r_up[F, c], ones, w1, fac, F, n, edges, w)
                delta = np.zeros_like(delta)
                if y is None:
                    return None
            errors[F, c] = up(np.abs(delta) + y)
    r2 = norm2_up(r_up[free])
    return LinearProof(
        error_2=norm2_up(errors[free]),
        error_2_spectral=up(r2 / lam),
        error_max=float(errors.max()),
        errors=errors,
        lambda_low=lam,
        residual_2=r2,
        theorem=THEOREM,
    )
