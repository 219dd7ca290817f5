"""Beyond the paper: inverse design.  The closed forms the optimiser is held to.

The analytical arch (Liew, Structures 28 (2020); Pastrana et al., CMAME 458 (2026), Appendix A.1): a
planar arch of zero-length springs with one shared force density q = -Q (compression, Q > 0 in N/m),
span d (m) in N equal segments (the horizontal spacing is d/N whatever Q: the horizontal equilibrium
is Q times a second difference), a load P (N) downwards on each of the N - 1 interior nodes.  Its
equilibrium, its load path sum |q| L^2 as a function of Q, the Q that minimises it, and their limits
as N grows (the continuous arch of a uniform load rho = P N/d per unit span: rise sqrt(3) d/4, load
path rho d^2/sqrt(3)) are proved here and exported for the tests and the benchmark.
"""

from __future__ import annotations

import sympy as sp

from derivations.claims import eq, identity
from derivations.conventions import vec_symbols as vec
from derivations.registry import claim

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
    return q * d**2 / n + p**2 * n * (n**2 - 1) / (12 * q)


def arch_optimum_Q(n=N, p=PL, d=D):
    """The Q that minimises the load path: P N sqrt(N^2 - 1)/(2 sqrt(3) d) (N/m)."""
    return p * n * sp.sqrt(n**2 - 1) / (2 * sp.sqrt(3) * d)


def arch_optimum_load_path(n=N, p=PL, d=D):
    """The least load path: P d sqrt(N^2 - 1)/sqrt(3) (N m)."""
    return p * d * sp.sqrt(n**2 - 1) / sp.sqrt(3)


def arch_rise_even(n=N, d=D):
    """The rise z_{N/2} at the optimum for even N: (sqrt(3) d/4) N/sqrt(N^2 - 1) (m)."""
    return sp.sqrt(3) * d / 4 * n / sp.sqrt(n**2 - 1)


def arch_rise_odd(n=N, d=D):
    """The rise z_{(N-1)/2} = z_{(N+1)/2} at the optimum for odd N: (sqrt(3) d/4) sqrt(N^2 - 1)/N
    (m)."""
    return sp.sqrt(3) * d / 4 * sp.sqrt(n**2 - 1) / n


@claim(
    "design-arch-equilibrium",
    "Inverse design: Liew's arch",
    SEC,
    r"-Q(z_{i-1}-2z_i+z_{i+1}) - P = 0,\ z_0 = z_N = 0 \Leftarrow z_i = \frac{P\,i(N-i)}{2Q}",
    assumptions="zero-length springs of force density q = -Q < 0 between consecutive nodes, a load "
    "P downwards on each interior node; the vertical equilibrium of node i (the horizontal one "
    "holds for equal spacing d/N)",
)
def _():
    z = lambda i: arch_heights(i)  # noqa: E731
    force = (
        -Q * (z(I - 1) - 2 * z(I) + z(I + 1)) - PL
    )  # on node i: q (z_{i-1} - z_i) + q (z_{i+1} - z_i) - P
    return identity(force, z(0), z(N))


@claim(
    "design-arch-load-path",
    "Inverse design: Liew's arch",
    SEC,
    r"\sum|q|L^2 = \frac{Qd^2}{N} + \frac{P^2N(N^2-1)}{12Q},\ \text{least at } Q^* = "
    r"\frac{PN\sqrt{N^2-1}}{2\sqrt3\,d}:\ \Omega^* = \frac{Pd\sqrt{N^2-1}}{\sqrt3},\ \text{rise } "
    r"\frac{\sqrt3 d}{4}\frac{N}{\sqrt{N^2-1}}\ (N \text{ even}),\ \frac{\sqrt3 "
    r"d}{4}\frac{\sqrt{N^2-1}}{N}\ (N \text{ odd})",
    assumptions="the arch of design-arch-equilibrium; the sum of the squared height steps is done "
    "by sympy's summation over k = 1..N; the optimum is where the derivative in Q vanishes (the "
    "second derivative P^2 N (N^2 - 1)/(6 Q^3) is positive)",
)
def _():
    z = lambda i: arch_heights(i)  # noqa: E731
    steps = sp.summation(sp.expand((z(K) - z(K - 1)) ** 2), (K, 1, N))
    lp = Q * (N * (D / N) ** 2 + steps)
    Qs = arch_optimum_Q()
    r = [
        lp - arch_load_path(),
        sp.diff(arch_load_path(), Q).subs(Q, Qs),
        arch_load_path().subs(Q, Qs) - arch_optimum_load_path(),
        sp.diff(arch_load_path(), Q, 2) - PL**2 * N * (N**2 - 1) / (6 * Q**3),
        z(N / 2).subs(Q, Qs) - arch_rise_even(),
        z((N - 1) / 2).subs(Q, Qs) - arch_rise_odd(),
        z((N + 1) / 2).subs(Q, Qs) - arch_rise_odd(),
    ]
    return identity(
        *r,
        proves={
            "arch_optimum_Q": [Qs],
            "arch_optimum_load_path": [arch_optimum_load_path()],
            "arch_load_path": [arch_load_path()],
            "arch_rise_even": [arch_rise_even()],
            "arch_rise_odd": [arch_rise_odd()],
        },
    )


@claim(
    "design-arch-continuum",
    "Inverse design: Liew's arch; Pastrana et al. (A.2), (A.3)",
    SEC,
    r"\Omega(h) = \frac{\rho d^3}{8h} + \frac{2\rho d h}{3}\ \text{least at } h^* = "
    r"\frac{\sqrt3 d}{4},\ \Omega^* = \frac{\rho d^2}{\sqrt3};\ \text{the discrete optimum tends "
    r"to it: } \Omega^*_N = \frac{\rho d^2}{\sqrt3}\sqrt{1-N^{-2}}",
    assumptions="the continuous arch of a uniform load rho per unit span: the parabola z = 4h x(d "
    "- x)/d^2 with horizontal thrust rho d^2/(8h); its load path is the integral of the thrust "
    "times (1 + z'^2); the discrete arch with P = rho d/N",
)
def _():
    z = 4 * H * X * (D - X) / D**2
    thrust = RHO * D**2 / (8 * H)
    omega = sp.integrate(thrust * (1 + sp.diff(z, X) ** 2), (X, 0, D))
    form = RHO * D**3 / (8 * H) + 2 * RHO * D * H / 3
    hs = sp.sqrt(3) * D / 4
    discrete = arch_optimum_load_path(p=RHO * D / N)
    return identity(
        omega - form,
        sp.diff(form, H).subs(H, hs),
        form.subs(H, hs) - RHO * D**2 / sp.sqrt(3),
        discrete**2 - (RHO * D**2) ** 2 / 3 * (1 - 1 / N**2),
        sp.limit(arch_rise_even(), N, sp.oo) - hs,
        sp.limit(arch_rise_odd(), N, sp.oo) - hs,
    )


# ------------------------------------------------------------------ the element groups' derivatives
#: the arguments of the exported fold_angle_gradient: the fold's four nodes i, j (its edge), k,
#: l (m)
FOLD_ARGS = sp.symbols("xi yi zi xj yj zj xk yk zk xl yl zl", real=True)
#: an elastic bar's length L, rest length L0 (m) and axial stiffness EA (N)
EB_L, EB_L0, EB_EA = sp.symbols("L L0 EA", positive=True)


def elastic_bar_tension(L=EB_L, L0=EB_L0, EA=EB_EA):
    """t = EA (L - L0)/L0 (N): an elastic bar's tension."""
    return EA * (L - L0) / L0


def elastic_bar_tension_derivatives(L=EB_L, L0=EB_L0, EA=EB_EA):
    """(d t/d L0, d t/d EA) = (-EA L/L0^2, (L - L0)/L0): what
    weingarten.elements.elastic_bars.force_derivative multiplies the unit vector by."""
    return [-EA * L / L0**2, (L - L0) / L0]


def fold_angle_gradient(xi, xj, xk, xl):
    """d theta/d x at i, j, k, l of the fold [i, j, k, l]
    (weingarten.elements.folds.fold_angle_gradient): with e = x_j - x_i, n1 = e x (x_k - x_i), n2 =
    (-e) x (x_l - x_j): g_k = |e| n1/|n1|^2, g_l = |e| n2/|n2|^2, g_i = e x r/|e|^2 with r = -(x_k -
    x_j) x g_k - (x_l - x_j) x g_l, g_j = -(g_i + g_k + g_l)."""
    e = xj - xi
    le = sp.sqrt(e.dot(e))
    n1 = e.cross(xk - xi)
    n2 = (-e).cross(xl - xj)
    gk = le * n1 / n1.dot(n1)
    gl = le * n2 / n2.dot(n2)
    r = -(xk - xj).cross(gk) - (xl - xj).cross(gl)
    gi = e.cross(r) / e.dot(e)
    return [gi, -(gi + gk + gl), gk, gl]


@claim(
    "design-parameter-derivatives",
    "Inverse design (beyond the paper): d f/d theta of every element group",
    SEC,
    r"\frac{\partial\mathbf f}{\partial\theta}:\ q \to \mathbf x_j-\mathbf x_i;\ T_c \to \mathbf "
    r"e/L;\ L_0 \to -\tfrac{EA\,L}{L_0^2}\mathbf e/L,\ EA \to \tfrac{L-L_0}{L_0}\mathbf e/L;\ T "
    r"\to -\nabla A;\ w \to -\tfrac A3\mathbf e_z;\ p \to \tfrac{\mathbf "
    r"c}6;\ T_0,\ w_T,\ p_0,\ \gamma \to \text{the same times } 1 \text{ or } (z_c - z_0);\ S \to "
    r"\theta\,\mathbf e/l;\ \partial c/\partial L_0 = \partial c/\partial V_0 = -1",
    assumptions="the force on node i of each group, as its module states it: a spring q (x_j - "
    "x_i); a cable of tension T_c: T_c e/L, e = x_j - x_i; an elastic bar t e/L with t = EA (L - "
    "L0)/L0; a film triangle's vertex a: -T(z_c) g_a - w A/3 e_z + p(z_c) c/6 (g_a the area "
    "gradient, c the doubled area vector, T(z) = T0 + w_T (z_c - z0), p(z) = p0 + gamma (z_c - "
    "z0)); a fold S theta e/l; the constraints c = L - L0 of a bar and c = V - V0 of an enclosed "
    "volume. Most are linear in their parameter and sympy's differentiation completes them "
    "(counted as 0 as built); the elastic bar's is a quotient; the force derivatives of "
    "weingarten.elements.* are held to these and to central differences in "
    "tests/design/test_design.py",
)
def _():
    xi, xj = vec("i"), vec("j")
    e = xj - xi
    L = sp.sqrt(e.dot(e))
    q, Tc, S, th = sp.symbols("q T_c S theta", real=True)
    T, w, p, T0, wT, p0, gam, zc, z0, A = sp.symbols("T w p T0 w_T p0 gamma z_c z0 A", real=True)
    g, c = vec("g"), vec("c")
    ez = sp.Matrix([0, 0, 1])
    t = elastic_bar_tension()
    dL0, dEA = elastic_bar_tension_derivatives()
    film = lambda T_, p_: -T_ * g - w * A / 3 * ez + p_ * c / 6  # noqa: E731
    Tz, pz = T0 + wT * (zc - z0), p0 + gam * (zc - z0)
    V, V0, Lb, L0b = sp.symbols("V V0 L_b L0_b", positive=True)
    r = [
        eq(sp.diff(q * e, q), e),
        eq(sp.diff(Tc * e / L, Tc), e / L),
        eq(sp.diff(t, EB_L0), dL0),
        eq(sp.diff(t, EB_EA), dEA),
        eq(sp.diff(film(T, p), T), -g),
        eq(sp.diff(film(T, p), w), -A / 3 * ez),
        eq(sp.diff(film(T, p), p), c / 6),
        eq(sp.diff(film(Tz, pz), T0), -g),
        eq(sp.diff(film(Tz, pz), wT), -(zc - z0) * g),
        eq(sp.diff(film(Tz, pz), p0), c / 6),
        eq(sp.diff(film(Tz, pz), gam), (zc - z0) * c / 6),
        eq(sp.diff(S * th * e / L, S), th * e / L),
        eq(sp.diff(Lb - L0b, L0b), -1),
        eq(sp.diff(V - V0, V0), -1),
    ]
    return identity(*r, proves={"elastic_bar_tension_derivatives": [dL0, dEA]})


@claim(
    "design-fold-angle-gradient",
    "Inverse design (beyond the paper); Appendix D's folds",
    SEC,
    r"\nabla_k\theta = \frac{|\mathbf e|\,\mathbf n_1}{|\mathbf n_1|^2},\ \nabla_l\theta = "
    r"\frac{|\mathbf e|\,\mathbf n_2}{|\mathbf n_2|^2},\ \nabla_i\theta = "
    r"\frac{\mathbf e\times\mathbf r}{|\mathbf e|^2},\ \nabla_j\theta = "
    r"-(\nabla_i+\nabla_k+\nabla_l)\theta;\ \frac{\partial(\mathbf e/l)}{\partial\mathbf x_j} = "
    r"\frac{I-\mathbf u\mathbf u^T}{l}",
    assumptions="the fold [i, j, k, l] of weingarten.elements.folds: e = x_j - x_i, a = x_k - x_i, "
    "b = x_l - x_j, n1 = e x a, n2 = (-e) x b, theta = atan2(sign((x_l - x_i).n1) |n1 x n2|, "
    "n1.n2) (the factor 1/(|n1||n2|) > 0 dropped). Proved: n1 x n2 = -det(e, a, b) e and (x_l - "
    "x_i).n1 = det(e, a, b) (polynomial identities), so the signed sine is det(e, a, b)|e| and "
    "theta = atan2(det(e, a, b)|e|, n1.n2) on the whole non-degenerate range; its derivative, by "
    "the quotient rule of atan2, equals the stated gradient at x_i = 0, x_j = (L, 0, 0), L > 0, "
    "with x_k, x_l generic: both sides are invariant under translations and covariant under "
    "rotations, so this frame is general. The Jacobian of the unit vector e/l is checked in "
    "general position. Exported as fold_angle_gradient; "
    "weingarten.elements.folds.fold_angle_gradient and fold_jacobian are held to it and to "
    "central differences in the tests",
)
def _():
    X = [sp.Matrix(FOLD_ARGS[3 * m : 3 * m + 3]) for m in range(4)]
    xi, xj, xk, xl = X
    e, a, b = xj - xi, xk - xi, xl - xj
    n1, n2 = e.cross(a), (-e).cross(b)
    det = sp.Matrix.hstack(e, a, b).det()
    r = [n1.cross(n2) + det * e, sp.Matrix([(xl - xi).dot(n1) - det])]
    theta = sp.atan2(det * sp.sqrt(e.dot(e)), n1.dot(n2))
    Ls = sp.Symbol("L", positive=True)
    frame = dict(zip(FOLD_ARGS[:6], (0, 0, 0, Ls, 0, 0)))
    form = fold_angle_gradient(*X)
    for m in range(4):
        grad = sp.Matrix([sp.diff(theta, s) for s in X[m]])
        r.append(eq(grad.subs(frame), form[m].subs(frame)))
    u = e / sp.sqrt(e.dot(e))
    r.append(eq(u.jacobian(xj), (sp.eye(3) - u * u.T) / sp.sqrt(e.dot(e))))
    return identity(*r, proves={"fold_angle_gradient": [c_ for g_ in form for c_ in g_]})
