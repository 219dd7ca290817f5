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


def _step(x, steps: int, towards: float):
    """Return x stepped ``steps`` floating-point numbers towards ``towards`` (x's type)."""
    out = np.asarray(x, float)
    for _ in range(steps):
        out = np.nextafter(out, towards)
    return float(out) if np.ndim(x) == 0 else out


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
    return _step(x, steps, np.inf)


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
    return _step(x, steps, -np.inf)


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


def _upper(x, roundings: int = 8):
    """Return an upper bound on a sum of nonnegative terms computed with ``roundings`` roundings."""
    return up(np.asarray(x, float) * (1.0 + 2 * roundings * U) + ETA)


class Ball:
    """Arrays of balls (midpoint, radius): each entry encloses every value an exact input gives.

    Midpoint-radius arithmetic in round-to-nearest (Rump, *Fast and parallel interval arithmetic*,
    BIT 39, 1999): the midpoint is the floating-point result, the radius bounds both the inputs'
    spread and the rounding of the midpoint's own operation (``u |mid| + eta``), and is itself
    computed with a margin and stepped up (:func:`up`).  Broadcasting as numpy's.  Used to enclose
    the forces and the Jacobian of a film over a ball of states (:mod:`weingarten.proofs`).

    Parameters
    ----------
    mid : array_like
        The midpoints.
    rad : array_like, default 0.0
        The radii (>= 0), broadcast to mid's shape.

    Examples
    --------
    >>> from fractions import Fraction as Fr
    >>> from weingarten.rounding import Ball
    >>> b = Ball(0.1) * Ball(3.0) - Ball(0.3)
    >>> abs(Fr(0.1) * 3 - Fr(0.3) - Fr(float(b.mid))) <= Fr(float(b.rad))
    True
    """

    __array_priority__ = 100

    def __init__(self, mid, rad=0.0):
        self.mid = np.asarray(mid, float)
        self.rad = np.broadcast_to(np.asarray(rad, float), self.mid.shape).copy()

    @staticmethod
    def of(x) -> Ball:
        """Return x as a Ball (a float array: radius 0).

        Parameters
        ----------
        x : Ball or array_like
            The value.

        Returns
        -------
        Ball
            The value itself, or a ball of radius 0 about it.

        Examples
        --------
        >>> from weingarten.rounding import Ball
        >>> float(Ball.of(2.0).rad)
        0.0
        """
        return x if isinstance(x, Ball) else Ball(x)

    def __getitem__(self, k) -> Ball:
        """Return the balls at index k (numpy indexing)."""
        return Ball(self.mid[k], self.rad[k])

    @property
    def shape(self) -> tuple:
        """The arrays' shape.

        Returns
        -------
        tuple
            ``mid.shape``.

        Examples
        --------
        >>> from weingarten.rounding import Ball
        >>> Ball([1.0, 2.0]).shape
        (2,)
        """
        return self.mid.shape

    def __neg__(self) -> Ball:
        """Return -self (exact)."""
        return Ball(-self.mid, self.rad)

    def __add__(self, other) -> Ball:
        """Return an enclosure of every x + y, x in self and y in other."""
        o = Ball.of(other)
        m = self.mid + o.mid
        return Ball(m, _upper(self.rad + o.rad + U * np.abs(m)))

    __radd__ = __add__

    def __sub__(self, other) -> Ball:
        """Return an enclosure of every x - y."""
        return self + (-Ball.of(other))

    def __rsub__(self, other) -> Ball:
        """Return an enclosure of every y - x."""
        return Ball.of(other) + (-self)

    def __mul__(self, other) -> Ball:
        """Return an enclosure of every x y."""
        o = Ball.of(other)
        m = self.mid * o.mid
        r = np.abs(self.mid) * o.rad + self.rad * np.abs(o.mid) + self.rad * o.rad
        return Ball(m, _upper(r + U * np.abs(m) + ETA))

    __rmul__ = __mul__

    def __truediv__(self, other) -> Ball:
        """Return an enclosure of every x / y (ZeroDivisionError where y's ball holds 0)."""
        o = Ball.of(other)
        den = down(np.abs(o.mid) - o.rad)  # the divisor's smallest magnitude
        if not np.all(np.asarray(den) > 0):
            raise ZeroDivisionError("Ball: a divisor's ball contains 0")
        m = self.mid / o.mid
        num = _upper(self.rad * np.abs(o.mid) + np.abs(self.mid) * o.rad)
        r = up(num / down(den * np.abs(o.mid)))
        return Ball(m, _upper(r + U * np.abs(m) + ETA))

    def __rtruediv__(self, other) -> Ball:
        """Return an enclosure of every y / x."""
        return Ball.of(other) / self

    def sqrt(self) -> Ball:
        """Return the balls' square roots (the radicands' balls within [0, inf)).

        Returns
        -------
        Ball
            Enclosures of sqrt(x) for every x in each ball.

        Raises
        ------
        ValueError
            Where a ball reaches below 0.

        Examples
        --------
        >>> from weingarten.rounding import Ball
        >>> r = Ball(4.0, 1e-3).sqrt()
        >>> float(r.mid), bool(2.5e-4 <= r.rad < 2.6e-4)
        (2.0, True)
        """
        low = down(self.mid - self.rad)
        if np.any(low < 0):
            raise ValueError("Ball.sqrt: a ball reaches below 0")
        m = np.sqrt(self.mid)
        # |sqrt x - sqrt m| = |x - m| / (sqrt x + sqrt m) <= rad / (sqrt(low) + sqrt(m)) on the ball
        r = up(self.rad / down(np.sqrt(low) + down(m)), 2) if np.any(self.rad) else 0 * m
        r = np.where(self.rad > 0, r, 0.0)
        return Ball(m, _upper(r + U * np.abs(m) + ETA))

    def sum(self, axis) -> Ball:
        """Return the balls summed along ``axis``, the sum's rounding included.

        Parameters
        ----------
        axis : int
            The axis.

        Returns
        -------
        Ball
            The sums.

        Examples
        --------
        >>> from weingarten.rounding import Ball
        >>> s = Ball([[1.0, 2.0], [3.0, 4.0]], 0.5).sum(axis=1)
        >>> s.mid.tolist(), bool((s.rad >= 1.0).all())
        ([3.0, 7.0], True)
        """
        m = self.mid.sum(axis=axis)
        k = self.mid.shape[axis]
        r = self.rad.sum(axis=axis) + gamma(k) * np.abs(self.mid).sum(axis=axis)
        return Ball(m, _upper(r, 2 * k + 4))


def ball_cross(a: Ball, b: Ball) -> Ball:
    """Return the cross products of the 3-vectors of two Balls (last axis 3).

    Parameters
    ----------
    a, b : Ball
        Balls of shape (..., 3).

    Returns
    -------
    Ball
        The cross products a x b, of shape (..., 3).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.rounding import Ball, ball_cross
    >>> ball_cross(Ball(np.eye(3)[0]), Ball(np.eye(3)[1])).mid.tolist()
    [0.0, 0.0, 1.0]
    """
    comps = []
    for i, j in ((1, 2), (2, 0), (0, 1)):
        comps.append(a[..., i] * b[..., j] - a[..., j] * b[..., i])
    return Ball(np.stack([c.mid for c in comps], -1), np.stack([c.rad for c in comps], -1))


def ball_dot(a: Ball, b: Ball) -> Ball:
    """Return the dot products over the last axis of two Balls.

    Parameters
    ----------
    a, b : Ball
        Balls of the same shape (..., k).

    Returns
    -------
    Ball
        Shape (...,).

    Examples
    --------
    >>> from weingarten.rounding import Ball, ball_dot
    >>> float(ball_dot(Ball([1.0, 2.0]), Ball([3.0, 4.0])).mid)
    11.0
    """
    return (a * b).sum(axis=-1)


def ball_scatter(index, values: Ball, n: int) -> Ball:
    """Return the balls of ``values`` summed into n slots by ``index``, the sums' rounding included.

    Parameters
    ----------
    index : numpy.ndarray of int, shape (k,)
        The slot of each value.
    values : Ball
        Shape (k,) or (k, d).
    n : int
        The number of slots.

    Returns
    -------
    Ball
        Shape (n,) or (n, d).

    Examples
    --------
    >>> import numpy as np
    >>> from weingarten.rounding import Ball, ball_scatter
    >>> s = ball_scatter(np.array([0, 0, 1]), Ball([1.0, 2.0, 3.0], 0.1), 2)
    >>> s.mid.tolist(), bool(s.rad[0] >= 0.2)
    ([3.0, 3.0], True)
    """
    index = np.asarray(index, np.int64)
    count = np.bincount(index, minlength=n)
    mid2 = values.mid.reshape(len(index), -1)
    rad2 = values.rad.reshape(len(index), -1)
    d = mid2.shape[1]
    mid = np.zeros((n, d))
    rad = np.zeros((n, d))
    mag = np.zeros((n, d))
    for c in range(d):
        mid[:, c] = np.bincount(index, mid2[:, c], n)
        rad[:, c] = np.bincount(index, rad2[:, c], n)
        mag[:, c] = np.bincount(index, np.abs(mid2[:, c]), n)
    g = gamma(2 * count + 4)[:, None]
    r = up(rad * up(1.0 + gamma(count + 1))[:, None] + g * mag + ETA)
    shape = (n,) + values.mid.shape[1:]
    return Ball(mid.reshape(shape), r.reshape(shape))
