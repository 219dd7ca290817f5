"""Deciding zero: rigorous symbolic normalisation, exact witnesses, high-precision numerics.

``is_zero`` is a proof, not a sample.  Its first way computes the numerator of the
expression over one common denominator as a sparse polynomial over the rationals
(``sympy.polys.rings``: no expression trees, no gcd), a square root standing for a
generator r with r^2 replaced by its radicand; the zero polynomial proves the
identity.  Where that does not reach 0 (or the expression has a float or an
elementary function), it brings the expression over one common denominator
(``together``) and expands the numerator.  A numerator that expands to
the zero polynomial in the generators (symbols, undefined functions and their
derivatives, square roots as independent generators) proves the identity wherever
the denominator is non-zero.  When that fails the expression may still be zero
(for instance through an algebraic relation between square roots), so
``is_zero`` falls back on ``cancel`` and ``radsimp`` (still normalisations, never
``simplify``), and returns ``False`` only when none of them reaches 0.

``evaluate`` substitutes a witness (explicit functions and exact rational values) to
exhibit a counterexample, exactly when the result is rational and to 50 digits
otherwise.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

import mpmath
import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.polys.domains import QQ
from sympy.polys.rings import ring

DPS = 50
#: a numeric value below this (relative to 1) at 50 digits is treated as zero
NUMERIC_ZERO = mpmath.mpf(10) ** (-40)


def _flatten(exprs):
    if isinstance(exprs, (list, tuple)):
        for e in exprs:
            yield from _flatten(e)
    elif isinstance(exprs, sp.MatrixBase):
        yield from exprs
    else:
        yield sp.sympify(exprs)


def is_zero(expr) -> bool:
    """True when ``expr`` (or every entry of a list/matrix) is identically zero."""
    return all(_is_zero_one(e) for e in _flatten(expr))


#: while a list (see divisors()), each normalisation appends the factors of the denominator it
#: divided by
_DIVISORS: list | None = None


class divisors:
    """Context manager collecting the denominators a proof divides by (the factors of each
    residual's common denominator that are not numbers or positive by their symbols' assumptions):
    the assumptions its simplification needs (they must not vanish), named in the claim's result."""

    def __enter__(self):
        global _DIVISORS
        self._outer, _DIVISORS = _DIVISORS, []
        self.found = _DIVISORS
        return self

    def __exit__(self, *exc):
        global _DIVISORS
        _DIVISORS = self._outer
        return False

    def names(self, limit: int = 8) -> list[str]:
        out = []
        for f in self.found:
            t = sp.sstr(f)
            if t not in out:
                out.append(t)
        return sorted(out, key=len)[:limit]


def _note_divisors(den):
    if _DIVISORS is None:
        return
    for f in sp.Mul.make_args(den):
        base = f.base if isinstance(f, sp.Pow) else f
        if base.is_number or base.is_positive:
            continue
        _DIVISORS.append(base)


def _rational_polynomial(e) -> bool:
    """Whether e is a polynomial in its symbols with rational coefficients (no radicals, floats,
    constants such as pi, functions or derivatives): then sympy's expanded form is canonical."""
    if e.atoms(sp.Float, sp.NumberSymbol, sp.Function, sp.Derivative, sp.Subs):
        return False
    if e.has(sp.I, sp.zoo, sp.oo, sp.nan):
        return False
    return all(p.exp.is_Integer and p.exp > 0 and not p.base.is_number for p in e.atoms(sp.Pow))


#: the ring path gives up (to the ordinary one) where a polynomial grows beyond this many terms
RING_TERMS = 200_000


class _NotRational(Exception):
    """The expression has an atom the ring normalisation does not take (a float, an elementary
    function, an algebraic number other than a square root of a rational function)."""


def _ring_numerator(e):
    """Return (N, bases, independent): e = N / D exactly, D a product of the divisors ``bases``.

    N is a polynomial over QQ (sympy.polys.rings: sparse dictionaries, no gcd and no expression
    trees; the denominators kept as products of the bases divided by, so that a sum multiplies a
    term by the factors it lacks only) in the expression's symbols, undefined functions and
    their derivatives, and one generator r per square root sqrt(k) (k a rational function, keyed
    by its expanded form; where sympy's own sqrt of k takes a root by its symbols' positivity,
    that root is used instead), with r^2 replaced by k after the products. N the zero polynomial
    proves e = 0 wherever every base is non-zero. ``independent`` is True when no square root
    occurs: the generators are then algebraically independent, and N != 0 proves e != 0. Raises
    _NotRational for anything else.
    """
    expanded: dict = {}
    roots: dict = {}
    gens: dict = {}
    bases: list = []

    def key(b):
        k = expanded.get(b)
        if k is None:
            k = expanded[b] = sp.expand(b)
        return k

    def collect(x):
        if x.is_Rational:
            return
        if (
            x.is_Symbol
            or isinstance(x, AppliedUndef)
            or (isinstance(x, sp.Derivative) and isinstance(x.expr, AppliedUndef))
        ):
            gens.setdefault(x, None)
            return
        if x.is_Add or x.is_Mul:
            for a in x.args:
                collect(a)
            return
        if x.is_Pow:
            b, q = x.args
            if q.is_Integer:
                collect(b)
                return
            if q.is_Rational and q.q == 2 and not b.is_number:
                k = key(b)
                root = sp.sqrt(k)
                if not (root.is_Pow and root.args[0] == k):  # sympy takes the root (positivity)
                    collect(root)
                    return
                if k not in roots:
                    roots[k] = sp.Dummy("r")
                    gens.setdefault(roots[k], None)
                    collect(k)
                return
        raise _NotRational

    collect(e)
    if not gens:
        raise _NotRational  # a number: the ordinary path decides it
    order = list(gens)
    R, *G = ring(order, QQ)
    gen = dict(zip(order, G))
    one = R.one
    memo: dict = {}
    powers: dict = {}

    def power(key, p, k):
        # p^k of the denominator factor ``key``, cached
        hit = powers.get((key, k))
        if hit is None:
            hit = powers[(key, k)] = p**k
        return hit

    def check(n):
        if len(n) > RING_TERMS:
            raise _NotRational  # too large for the ring's products: the ordinary path decides
        return n

    def conv(x):
        # (numerator, {factor key: (factor, exponent)}): x = numerator / prod factor^exponent
        if x.is_Rational:
            return R(x), {}
        if x in gen:
            return gen[x], {}
        hit = memo.get(x)
        if hit is not None:
            return hit
        if x.is_Add:
            parts = [conv(a) for a in x.args]
            lcm: dict = {}
            for _, D in parts:
                for k, (p, e) in D.items():
                    if e > lcm.get(k, (p, 0))[1]:
                        lcm[k] = (p, e)
            n = R.zero
            for na, D in parts:
                for k, (p, e) in lcm.items():
                    miss = e - D.get(k, (p, 0))[1]
                    if miss:
                        na = na * power(k, p, miss)
                n = check(n + na)
            out = (n, lcm)
        elif x.is_Mul:
            n, D = one, {}
            for a in x.args:
                na, Da = conv(a)
                n = check(n * na)
                for k, (p, e) in Da.items():
                    D[k] = (p, D.get(k, (p, 0))[1] + e)
            out = (n, D)
        else:
            b, q = x.args
            if q.is_Integer and q >= 0:
                nb, Db = conv(b)
                k = int(q)
                out = (check(nb**k), {key_: (p, e * k) for key_, (p, e) in Db.items()})
            elif q.is_Integer:
                nb, Db = conv(b)
                k = -int(q)
                if nb == 0:
                    raise _NotRational  # a division by zero as written
                bases.append(b)
                n = one
                for key_, (p, e) in Db.items():
                    n = check(n * power(key_, p, e * k))
                if nb.is_ground:
                    out = (n * (1 / nb.LC) ** k, {})
                else:
                    out = (n, {b: (nb, k)})
            elif key(b) not in roots:
                out = conv(sp.sqrt(key(b)) ** int(q.p))
            else:
                r = gen[roots[key(b)]]
                p = int(q.p)
                if p >= 0:
                    out = (r**p, {})
                else:
                    bases.append(x.base)
                    out = (one, {("root", key(b)): (r, -p)})
        memo[x] = out
        return out

    n, _ = conv(e)
    for k, sym in roots.items():  # r^2 -> k = nk / dk: N dk^K with r^(2j) -> nk^j dk^(K - j)
        if n == 0:
            break
        i = order.index(sym)
        top = max(m[i] for m in n.itermonoms()) // 2
        if top == 0:
            continue
        nk, Dk = conv(k)
        dk = one
        for key_, (p, ex) in Dk.items():
            dk = dk * power(key_, p, ex)
        pn, pd = [one], [one]
        for _ in range(top):
            pn.append(pn[-1] * nk)
            pd.append(pd[-1] * dk)
        out = R.zero
        for m, c in n.iterterms():
            j = m[i] // 2
            mm = list(m)
            mm[i] = m[i] % 2
            out += R({tuple(mm): c}) * pn[j] * pd[top - j]
        n = check(out)
    return n, bases, not roots


def _is_zero_one(e) -> bool:
    if e == 0:
        return True
    e = e.doit() if e.has(sp.Derivative, sp.Subs) else e
    try:
        n, bases, independent = _ring_numerator(e)
    except _NotRational:
        pass
    else:
        if _DIVISORS is not None:
            for b in dict.fromkeys(bases):  # each in a canonical form, its numeric factor dropped
                _note_divisors(sp.factor_terms(sp.expand(b)).as_coeff_Mul()[1])
        if n == 0:
            return True
        if independent:
            return False  # a non-zero polynomial in independent generators: e is not 0
    num, _den = sp.fraction(sp.together(e))
    _note_divisors(_den)
    expanded = sp.expand(num)
    if expanded == 0:
        return True
    if _rational_polynomial(expanded):
        # an expanded polynomial with rational coefficients is in canonical form: not 0 here, it
        # is not 0 (cancel and radsimp below could not make it so); this ends a refuted twin
        return False
    if sp.cancel(num) == 0:
        return True
    if sp.expand(sp.radsimp(num)) == 0:
        return True
    return False


def substitute(expr, witness: Mapping):
    """Replace undefined functions (by sympy Lambdas) and symbols, then evaluate derivatives."""
    funcs = {
        k: v
        for k, v in witness.items()
        if isinstance(k, sp.FunctionClass) or (isinstance(k, type) and issubclass(k, sp.Function))
    }
    syms = {k: v for k, v in witness.items() if k not in funcs}
    e = sp.sympify(expr)
    if funcs:
        e = e.replace(
            lambda x: isinstance(x, sp.core.function.AppliedUndef) and type(x) in funcs,
            lambda x: funcs[type(x)](*x.args),
        )
        e = e.doit()
    if syms:
        e = e.subs(syms)
    return e.doit()


def evaluate(expr, witness: Mapping):
    """Value of ``expr`` at the witness: exact if rational, else an mpmath number at 50 digits."""
    e = substitute(expr, witness)
    if e.free_symbols:
        raise ValueError(f"witness leaves free symbols {sorted(map(str, e.free_symbols))}")
    if e.is_Rational:
        return e
    with mpmath.workdps(DPS + 10):
        return sp.N(e, DPS)


def nonzero_at(exprs, witness: Mapping):
    """(True, values) when some entry is demonstrably non-zero at the witness."""
    vals = [evaluate(e, witness) for e in _flatten(exprs)]
    found = False
    for v in vals:
        if isinstance(v, sp.Rational):
            found |= v != 0
        else:
            found |= abs(complex(v)) > float(NUMERIC_ZERO)
    return found, vals


def fmt_value(v) -> str:
    if isinstance(v, sp.Rational):
        return str(v)
    return sp.sstr(sp.N(v, 12))


def jet(name: str, args: Iterable, order: int, coeffs: Mapping | None = None):
    """A polynomial sum c_ij x^i y^j / (i! j!) up to total ``order`` (used as a witness)."""
    x, y = args
    out = 0
    for i in range(order + 1):
        for j in range(order + 1 - i):
            c = (coeffs or {}).get((i, j), sp.Symbol(f"{name}_{i}{j}"))
            out += c * x**i * y**j / (sp.factorial(i) * sp.factorial(j))
    return out


# ---------------------------------------------------------------------- pointwise reduction
def jet_symbol(f, orders) -> sp.Symbol:
    """The symbol standing for d^{i+j} f / d theta1^i d theta2^j at the point."""
    i, j = orders
    name = type(f).__name__
    pos = (name == "x" and (i, j) == (1, 0)) or (name == "y" and (i, j) == (0, 1))
    return (
        sp.Symbol(f"{name}_{i}{j}", positive=True)
        if pos
        else sp.Symbol(f"{name}_{i}{j}", real=True)
    )


def at_generic_point(expr, theta, frame_funcs=("x", "y", "z")):
    """Replace every derivative of the undefined functions by a jet symbol at one point.

    For the position functions x, y, z the frame is normalised: a_1 = (x_10, 0, 0)
    with x_10 > 0 and a_2 = (x_01, y_01, 0) with y_01 > 0.  Every rotation-covariant
    identity (a vector or scalar built from r by derivatives, dot and cross products)
    that vanishes for all jets in this frame vanishes in every frame, because any point
    of any surface can be brought to it by a proper rotation (a half-turn about the
    x-axis flips the sign of y_01).  All other functions keep fully generic jets.
    """
    return _normalise(_jets(expr, theta), frame_funcs)


class NotCovariant(ValueError):
    """A residual the pointwise reduction cannot reduce soundly: it is not rotation-covariant (it
    contains a fixed direction, such as the vertical of own weight), so its value in the normalised
    frame says nothing about other frames."""


def _rotation():
    """A proper rotation with rational entries and none of them zero (from the quaternion (1, 2, 3,
    4)/sqrt 30): generic enough that no fixed direction survives it."""
    a, b, c, d = 1, 2, 3, 4
    n = a * a + b * b + c * c + d * d
    return (
        sp.Matrix(
            [
                [a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)],
                [2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b)],
                [2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d],
            ]
        )
        / n
    )


Q_GENERIC = _rotation()


def _jets(expr, theta):
    """expr with every derivative of an undefined function replaced by its jet symbol (no frame
    normalisation)."""
    e = sp.sympify(expr)
    t1, t2 = theta

    def order_of(dv):
        c = dict(dv.variable_count)
        return c.get(t1, 0), c.get(t2, 0)

    e = e.replace(
        lambda x: (
            isinstance(x, sp.Derivative) and isinstance(x.expr, sp.core.function.AppliedUndef)
        ),
        lambda x: jet_symbol(x.expr, order_of(x)),
    )
    return e.replace(
        lambda x: isinstance(x, sp.core.function.AppliedUndef), lambda x: jet_symbol(x, (0, 0))
    )


def _normalise(e, frame_funcs):
    zero = {
        sp.Symbol("y_10", real=True): 0,
        sp.Symbol("z_10", real=True): 0,
        sp.Symbol("z_01", real=True): 0,
    }
    return e.xreplace(zero) if frame_funcs else e


def _rotate_jets(e, frame_funcs=("x", "y", "z"), Q=None):
    """The jet expression e of a surface rotated by Q: each jet triple (x_ij, y_ij, z_ij) -> Q
    (x_ij, y_ij, z_ij) (differentiation commutes with a constant rotation)."""
    Q = Q_GENERIC if Q is None else Q
    orders = set()
    for sym in e.free_symbols:
        name, _, ij = sym.name.rpartition("_")
        if name in frame_funcs and len(ij) == 2 and ij.isdigit():
            orders.add(ij)
    sub = {}
    for ij in orders:
        trip = [
            jet_symbol(sp.Function(nm)(*sp.symbols("t1 t2")), (int(ij[0]), int(ij[1])))
            for nm in frame_funcs
        ]
        rq = Q * sp.Matrix(trip)
        sub.update({trip[k]: rq[k] for k in range(3)})
    return e.xreplace(sub)


def check_covariant(item, theta, frame_funcs=("x", "y", "z")):
    """Raise NotCovariant unless item (a 3 x 1 Matrix: a spatial vector; anything else: scalars)
    transforms as it must when the surface is rotated: R(Q r) = Q R(r) for a vector, R(Q r) = R(r)
    for scalars.  Tested at the generic point (normalised frame) with one generic rational rotation
    Q: an expression with a fixed direction cannot pass, because Q moves the frame off the
    normalised slice."""
    vector = isinstance(item, sp.MatrixBase) and item.shape == (3, 1)
    entries = list(item) if isinstance(item, sp.MatrixBase) else [sp.sympify(item)]
    jets = [_jets(e, theta) for e in entries]
    rot = [_rotate_jets(j, frame_funcs) for j in jets]
    want = list(Q_GENERIC * sp.Matrix(jets)) if vector else jets
    for r_, w_ in zip(rot, want):
        if not _is_zero_one(_normalise(r_ - w_, frame_funcs)):
            raise NotCovariant(
                "the pointwise reduction refuses a residual that is not rotation-covariant (it "
                "changes otherwise than a "
                + ("vector" if vector else "scalar")
                + " when the surface is rotated: a fixed direction such as the vertical): prove it "
                "with the full is_zero instead"
            )


def is_zero_at_point(exprs, theta, frame_funcs=("x", "y", "z")) -> bool:
    """True when every residual vanishes at a generic point in the normalised frame; a residual that
    is not rotation-covariant (check_covariant) raises NotCovariant instead, since its reduction
    would prove nothing. exprs: residuals, each a scalar, a 3 x 1 Matrix (a spatial vector) or
    another Matrix (of scalars)."""
    items = list(exprs) if isinstance(exprs, (list, tuple)) else [exprs]
    for item in items:
        check_covariant(item, theta, frame_funcs)
    return all(_is_zero_one(at_generic_point(e, theta, frame_funcs)) for e in _flatten(items))


def is_zero_trig(expr, angles) -> bool:
    """Zero test for expressions rational in cos and sin of the given angles.

    cos(t), sin(t) become symbols C, S; the numerator over a common denominator is
    reduced exactly modulo S^2 + C^2 - 1 (polynomial remainder in S) for each angle.
    """
    e = sp.sympify(expr)
    gens = {}
    for t in angles:
        C, Sv = sp.Symbol(f"C_{t}", real=True), sp.Symbol(f"S_{t}", real=True)
        e = e.subs({sp.cos(t): C, sp.sin(t): Sv})
        gens[t] = (C, Sv)
    num, _ = sp.fraction(sp.together(e))
    num = sp.expand(num)
    for C, Sv in gens.values():
        num = sp.expand(sp.rem(num, Sv**2 + C**2 - 1, Sv))
    return num == 0
