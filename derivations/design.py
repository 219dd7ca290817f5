"""Beyond the paper: inverse design (issue 15).  The closed forms the optimiser is held to.

The analytical arch (Liew, Structures 28 (2020); Pastrana et al., CMAME 458 (2026), Appendix A.1): a planar
arch of zero-length springs with one shared force density q = -Q (compression, Q > 0 in N/m), span d (m) in
N equal segments (the horizontal spacing is d/N whatever Q: the horizontal equilibrium is Q times a second
difference), a load P (N) downwards on each of the N - 1 interior nodes.  Its equilibrium, its load path
sum |q| L^2 as a function of Q, the Q that minimises it, and their limits as N grows (the continuous arch of a
uniform load rho = P N/d per unit span: rise sqrt(3) d/4, load path rho d^2/sqrt(3)) are proved here and
exported for the tests and the benchmark.
"""
from __future__ import annotations

import sympy as sp

from .claims import identity
from .registry import claim

SEC = "Inverse design (beyond the paper)"

#: N segments, span d (m), load P (N) per interior node, Q = -q (N/m), rho (N/m) load per unit span
N, D, PL, Q, RHO = sp.symbols("N d P Q rho", positive=True)
I = sp.Symbol("i", integer=True)
K = sp.Symbol("k", integer=True, positive=True)
H = sp.Symbol("h", positive=True)
X = sp.Symbol("x", real=True)


def arch_heights(i, n=N, p=PL, q=Q):
    """z_i = P i (N - i)/(2 Q) (m): the arch's nodes, supports z_0 = z_N = 0."""
    return p * i * (n - i) / (2 * q)


def arch_load_path(q=Q, n=N, p=PL, d=D):
    """sum |q| L^2 = Q (N (d/N)^2 + sum dz^2) = Q d^2/N + P^2 N (N^2 - 1)/(12 Q) (N m)."""
    return q * d ** 2 / n + p ** 2 * n * (n ** 2 - 1) / (12 * q)


def arch_optimum_Q(n=N, p=PL, d=D):
    """The Q that minimises the load path: P N sqrt(N^2 - 1)/(2 sqrt(3) d) (N/m)."""
    return p * n * sp.sqrt(n ** 2 - 1) / (2 * sp.sqrt(3) * d)


def arch_optimum_load_path(n=N, p=PL, d=D):
    """The least load path: P d sqrt(N^2 - 1)/sqrt(3) (N m)."""
    return p * d * sp.sqrt(n ** 2 - 1) / sp.sqrt(3)


def arch_rise_even(n=N, d=D):
    """The rise z_{N/2} at the optimum for even N: (sqrt(3) d/4) N/sqrt(N^2 - 1) (m)."""
    return sp.sqrt(3) * d / 4 * n / sp.sqrt(n ** 2 - 1)


def arch_rise_odd(n=N, d=D):
    """The rise z_{(N-1)/2} = z_{(N+1)/2} at the optimum for odd N: (sqrt(3) d/4) sqrt(N^2 - 1)/N (m)."""
    return sp.sqrt(3) * d / 4 * sp.sqrt(n ** 2 - 1) / n


@claim("design-arch-equilibrium", "Inverse design: Liew's arch", SEC,
       r"-Q(z_{i-1}-2z_i+z_{i+1}) - P = 0,\ z_0 = z_N = 0 \Leftarrow z_i = \frac{P\,i(N-i)}{2Q}",
       assumptions="zero-length springs of force density q = -Q < 0 between consecutive nodes, a load P downwards "
                   "on each interior node; the vertical equilibrium of node i (the horizontal one holds for equal "
                   "spacing d/N)")
def _():
    z = lambda i: arch_heights(i)                      # noqa: E731
    force = -Q * (z(I - 1) - 2 * z(I) + z(I + 1)) - PL   # on node i: q (z_{i-1} - z_i) + q (z_{i+1} - z_i) - P
    return identity(force, z(0), z(N))


@claim("design-arch-load-path", "Inverse design: Liew's arch", SEC,
       r"\sum|q|L^2 = \frac{Qd^2}{N} + \frac{P^2N(N^2-1)}{12Q},\ \text{least at } Q^* = \frac{PN\sqrt{N^2-1}}{2\sqrt3\,d}"
       r":\ \Omega^* = \frac{Pd\sqrt{N^2-1}}{\sqrt3},\ \text{rise } \frac{\sqrt3 d}{4}\frac{N}{\sqrt{N^2-1}}\ (N \text{ even}),"
       r"\ \frac{\sqrt3 d}{4}\frac{\sqrt{N^2-1}}{N}\ (N \text{ odd})",
       assumptions="the arch of design-arch-equilibrium; the sum of the squared height steps is done by sympy's "
                   "summation over k = 1..N; the optimum is where the derivative in Q vanishes (the second "
                   "derivative P^2 N (N^2 - 1)/(6 Q^3) is positive)")
def _():
    z = lambda i: arch_heights(i)                      # noqa: E731
    steps = sp.summation(sp.expand((z(K) - z(K - 1)) ** 2), (K, 1, N))
    lp = Q * (N * (D / N) ** 2 + steps)
    Qs = arch_optimum_Q()
    r = [lp - arch_load_path(),
         sp.diff(arch_load_path(), Q).subs(Q, Qs),
         arch_load_path().subs(Q, Qs) - arch_optimum_load_path(),
         sp.diff(arch_load_path(), Q, 2) - PL ** 2 * N * (N ** 2 - 1) / (6 * Q ** 3),
         z(N / 2).subs(Q, Qs) - arch_rise_even(),
         z((N - 1) / 2).subs(Q, Qs) - arch_rise_odd(),
         z((N + 1) / 2).subs(Q, Qs) - arch_rise_odd()]
    return identity(*r, proves={"arch_optimum_Q": [Qs], "arch_optimum_load_path": [arch_optimum_load_path()],
                                "arch_load_path": [arch_load_path()], "arch_rise_even": [arch_rise_even()],
                                "arch_rise_odd": [arch_rise_odd()]})


@claim("design-arch-continuum", "Inverse design: Liew's arch; Pastrana et al. (A.2), (A.3)", SEC,
       r"\Omega(h) = \frac{\rho d^3}{8h} + \frac{2\rho d h}{3}\ \text{least at } h^* = \frac{\sqrt3 d}{4},\ "
       r"\Omega^* = \frac{\rho d^2}{\sqrt3};\ \text{the discrete optimum tends to it: } \Omega^*_N = \frac{\rho d^2}{\sqrt3}"
       r"\sqrt{1-N^{-2}}",
       assumptions="the continuous arch of a uniform load rho per unit span: the parabola z = 4h x(d - x)/d^2 with "
                   "horizontal thrust rho d^2/(8h); its load path is the integral of the thrust times (1 + z'^2); the "
                   "discrete arch with P = rho d/N")
def _():
    z = 4 * H * X * (D - X) / D ** 2
    thrust = RHO * D ** 2 / (8 * H)
    omega = sp.integrate(thrust * (1 + sp.diff(z, X) ** 2), (X, 0, D))
    form = RHO * D ** 3 / (8 * H) + 2 * RHO * D * H / 3
    hs = sp.sqrt(3) * D / 4
    discrete = arch_optimum_load_path(p=RHO * D / N)
    return identity(omega - form, sp.diff(form, H).subs(H, hs), form.subs(H, hs) - RHO * D ** 2 / sp.sqrt(3),
                    discrete ** 2 - (RHO * D ** 2) ** 2 / 3 * (1 - 1 / N ** 2),
                    sp.limit(arch_rise_even(), N, sp.oo) - hs, sp.limit(arch_rise_odd(), N, sp.oo) - hs)
