"""Rigorous bounds on floating-point rounding: the a priori error analysis the proofs rest on.

IEEE 754 double precision rounds every operation to nearest: the computed ``fl(a op b)`` is
``(a op b)(1 + delta)`` with ``|delta| <= u = 2^-53`` (the unit roundoff), plus an absolute error of
at most ``eta / 2`` (``eta = 2^-1074``, the smallest subnormal) where a product or quotient
underflows; sums and differences never lose digits to underflow.  From this (Higham, *Accuracy and
Stability of Numerical Algorithms*, 2nd ed., chapter 3): a sum of ``N`` terms computed in any order
is within ``gamma(N - 1) * sum |terms|`` of the exact sum, with ``gamma(n) = n u / (1 - n u)``, and
``(1 + gamma(a)) (1 + gamma(b)) <= 1 + gamma(a + b)``.

The functions here compute upper bounds in floating point and then step them up past their own
rounding (:func:`up`), so each returned bound is at least the exact quantity it bounds: Rump's way
of verified computing in ordinary floating point, without switching the rounding mode (numpy does
not expose it).

Examples
--------
>>> from weingarten.rounding import U, gamma, up
>>> U == 2.0**-53, gamma(1) > U, up(1.0) > 1.0
(True, True, True)
"""

from __future__ import annotations

import numpy as np

#: the unit roundoff of IEEE 754 double precision (round to nearest)
U = 2.0**-53
#: the smallest positive subnormal double: the absolute error unit of an underflowing product
ETA = 2.0**-1074


def up(x, steps: int = 2):
    """Return x stepped ``steps`` floating-point numbers towards +inf.

    One step covers the rounding of the last operation that produced x (to nearest: at most half a
    step); the default two leave a margin.

    Parameters
    ----------
    x : float or numpy.ndarray
        The computed value(s).
    steps : int, default 2
        How many representable numbers to step.

    Returns
    -------
    float or numpy.ndarray
        The stepped value(s), of x's type.

    Examples
    --------
    >>> from weingarten.rounding import up
    >>> up(1.0) == 1.0 + 2 * 2.0**-52
    True
    """
    out = np.asarray(x, float)
    for _ in range(steps):
        out = np.nextafter(out, np.inf)
    return float(out) if np.ndim(x) == 0 else out


def down(x, steps: int = 2):
    """Return x stepped ``steps`` floating-point numbers towards -inf (the twin of :func:`up`).

    Parameters
    ----------
    x : float or numpy.ndarray
        The computed value(s).
    steps : int, default 2
        How many representable numbers to step.

    Returns
    -------
    float or numpy.ndarray
        The stepped value(s), of x's type.

    Examples
    --------
    >>> from weingarten.rounding import down
    >>> down(1.0) == 1.0 - 2 * 2.0**-53
    True
    """
    out = np.asarray(x, float)
    for _ in range(steps):
        out = np.nextafter(out, -np.inf)
    return float(out) if np.ndim(x) == 0 else out


def gamma(n):
    """Return an upper bound on gamma(n) = n u / (1 - n u), for n u < 1/2.

    Parameters
    ----------
    n : int or numpy.ndarray of int
        The number of rounded operations in a chain.

    Returns
    -------
    float or numpy.ndarray
        At least n u / (1 - n u) (computed, then stepped up past its rounding).

    Raises
    ------
    ValueError
        Where n u >= 1/2 (no useful bound).

    Examples
    --------
    >>> from fractions import Fraction
    >>> from weingarten.rounding import U, gamma
    >>> g = gamma(10)
    >>> Fraction(g) >= Fraction(10) * Fraction(U) / (1 - Fraction(10) * Fraction(U))
    True
    """
    n = np.asarray(n, float)
    if np.any(n * U >= 0.5) or np.any(n < 0):
        raise ValueError(f"gamma: n must be in [0, 2^52), got {n.max()}")
    return up(n * U / down(1.0 - n * U))  # n u exact (a power of 2 times an integer)


def norm2_up(v) -> float:
    """Return an upper bound on the Euclidean norm of v, rounding included.

    The entries are scaled by a power of 2 (exact) so that the largest is in [1/2, 1): no square
    overflows, and only the negligible ones underflow.  The sum of m squares is computed with
    relative error at most gamma(m) (each square one more rounding), the square root with one more;
    each underflow adds at most eta / 2.

    Parameters
    ----------
    v : array_like
        The vector (any shape: flattened).

    Returns
    -------
    float
        At least ||v||_2 in exact arithmetic.

    Examples
    --------
    >>> from weingarten.rounding import norm2_up
    >>> 5.0 < norm2_up([3.0, 4.0]) < 5.0 + 1e-14
    True
    """
    a = np.abs(np.asarray(v, float).ravel())
    m = a.size
    if m == 0 or not a.max() > 0:
        return 0.0 if m == 0 or a.max() == 0 else float("inf")
    if not np.isfinite(a.max()):
        return float("inf")
    e = int(np.frexp(a.max())[1])
    b = np.ldexp(a, -e)  # exact but where an entry underflows: then off by at most eta / 2
    s = float(np.sum(b * b))
    # the sum: relative gamma(m + 1) (the squares and the additions), plus the underflows of the
    # squares and of the scaled entries (each at most eta / 2, squared or doubled: <= 2 eta)
    s = up(up(s * up(1.0 + gamma(m + 1))) + 2 * m * ETA)
    return float(np.ldexp(up(np.sqrt(s)), e))  # times 2^e exactly (inf on overflow: a bound)


def edge_forces_enclosure(X, edges, weights, loads):
    """Return the forces of weighted edges at X, and a bound on their rounding error.

    The exact forces (loads plus, at node a of edge (a, b), ``w (x_b - x_a)``, and its opposite at
    b) are within ``radius`` of the computed ones, entry by entry, for the given floating-point
    data (X, weights and loads taken as exact).  Each edge's term has two roundings (the difference
    and the product); node i's sum has ``N_i`` terms (its edges and its load), summed in any order:
    ``|f - fl(f)| <= gamma(3 N_i + 6) * fl(sum |computed terms|) + N_i eta``: the terms' own
    rounding and the sum's give at most ``gamma(N_i + 2)`` of the exact sum of their magnitudes,
    which the computed sum underestimates by at most a factor ``1 + gamma(2 N_i)``, and
    ``(1 + gamma(a)) (1 + gamma(b)) <= 1 + gamma(a + b)``; the rest is margin.

    Parameters
    ----------
    X : numpy.ndarray, shape (n, k)
        Positions (m), one column per coordinate.
    edges : numpy.ndarray of int, shape (e, 2)
        The edges (a, b).
    weights : numpy.ndarray, shape (e,)
        Their force densities (N/m).
    loads : numpy.ndarray, shape (n, k)
        The loads (N).

    Returns
    -------
    forces : numpy.ndarray, shape (n, k)
        The computed forces (N).
    radius : numpy.ndarray, shape (n, k)
        Bounds on |exact - computed| (N).

    Examples
    --------
    Two springs of q = 1/3 N/m pulling node 1 (at x = 0.1 m) towards 0 and 1 m: the exact force
    is 1/3 (0 - 0.1) + 1/3 (1 - 0.1) = 0.8/3 N, inside the enclosure.

    >>> import numpy as np
    >>> from fractions import Fraction as Fr
    >>> from weingarten.rounding import edge_forces_enclosure
    >>> X = np.array([[0.0], [0.1], [1.0]])
    >>> f, rad = edge_forces_enclosure(X, np.array([[1, 0], [1, 2]]), np.full(2, 1 / 3),
    ...                                np.zeros((3, 1)))
    >>> q, x = Fr(1 / 3), Fr(0.1)
    >>> exact = q * (0 - x) + q * (1 - x)
    >>> abs(exact - Fr(f[1, 0])) <= Fr(rad[1, 0]), bool(rad[1, 0] < 1e-15)
    (True, True)
    """
    X = np.asarray(X, float)
    loads = np.asarray(loads, float)
    a, b = np.asarray(edges, np.int64).T
    n, k = X.shape
    t = np.asarray(weights, float)[:, None] * (X[b] - X[a])
    f = loads.copy()
    mag = np.abs(loads).copy()
    for c in range(k):
        f[:, c] += np.bincount(a, t[:, c], n) - np.bincount(b, t[:, c], n)
        mag[:, c] += np.bincount(a, np.abs(t[:, c]), n) + np.bincount(b, np.abs(t[:, c]), n)
    terms = np.bincount(a, minlength=n) + np.bincount(b, minlength=n) + 1
    g = gamma(3 * terms + 6)[:, None]
    return f, up(g * mag + (terms * ETA)[:, None])
