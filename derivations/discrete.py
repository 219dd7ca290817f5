"""Beyond the paper: the discrete forms the solver uses (section 'Numerical strategy' and
Appendix D's fold forces), each checked as a claim of its own.

(a) triangle force from an isotropic stress T = minus the gradient of T x area;
(b) Schlafli's formula sum l_e d(theta_e) = 0 for a closed polyhedron, so that the gradient of
    S sum l_e theta_e is a tension S theta_e along each edge;
(c) a quadrilateral cell of zero-length springs has principal-stress product exactly q^2.
"""

from __future__ import annotations

import random

import mpmath
import sympy as sp

from derivations.claims import Evidence, eq, identity, numeric
from derivations.conventions import vec_symbols as vec
from derivations.prove import is_zero_trig
from derivations.registry import claim

SEC = "Numerical strategy (discrete forms)"
R2 = range(2)


#: the arguments of triangle_area_gradient: the three vertices' coordinates (m)
AREA_ARGS = sp.symbols("xi yi zi xj yj zj xk yk zk", real=True)


def triangle_area_gradient(xi, xj, xk):
    """grad_{x_i} of the triangle's area: c x (x_k - x_j) / (2 |c|), c = (x_j - x_i) x (x_k -
    x_i)."""
    c = (xj - xi).cross(xk - xi)
    return c.cross(xk - xj) / (2 * sp.sqrt(c.dot(c)))


@claim(
    "discrete-spring-force",
    "Numerical strategy",
    SEC,
    r"f_x = \frac{T}{L}\delta x,\ \dots:\ \text{the force } q(\mathbf{x}_j-\mathbf{x}_i) "
    r"\text{ on node } i \text{ is } -\nabla_i\tfrac12 q|\mathbf{x}_j-\mathbf{x}_i|^2",
    assumptions="a zero-length spring of constant tension coefficient q = T/L",
)
def _():
    xi, xj = vec("i"), vec("j")
    q = sp.Symbol("q")
    E = q * (xj - xi).dot(xj - xi) / 2
    grad = sp.Matrix([sp.diff(E, c) for c in xi])
    return identity(-grad - q * (xj - xi))


@claim(
    "discrete-triangle-force",
    "Numerical strategy, (a)",
    SEC,
    r"\mathbf{f}_i = -T\nabla_i(\text{area}) = -\tfrac T2\,\mathbf{n}\times(\mathbf{x}_k-"
    r"\mathbf{x}_j):\ \text{magnitude } \tfrac T2|\mathbf{x}_k-\mathbf{x}_j|, "
    r"\text{ perpendicular to the opposite side, in the triangle's plane}",
    assumptions="a flat triangle (x_i, x_j, x_k) with c = (x_j - x_i) x (x_k - x_i) != 0; the "
    "gradient of |c|^2 is checked as a polynomial identity; the forces sum to zero and have zero "
    "moment",
)
def _():
    xi, xj, xk = vec("i"), vec("j"), vec("k")
    c = (xj - xi).cross(xk - xi)
    cc = c.dot(c)
    g_cc = sp.Matrix([sp.diff(cc, s) for s in xi])
    e = xk - xj
    ne = c.cross(e)  # |c| (n x e)
    r = [
        g_cc - 2 * ne,  # grad |c|^2 = 2 c x e  =>  grad area = n x e / 2
        sp.Matrix([ne.dot(e)]),
        sp.Matrix([ne.dot(c)]),
        sp.Matrix([ne.dot(ne) - cc * e.dot(e)]),
    ]
    # c is the same for the three cyclic orders, so the three gradients share 1/(2|c|):
    r.append((xk - xj).cross(xi - xj) - c)
    g = [c.cross(xk - xj), c.cross(xi - xk), c.cross(xj - xi)]  # 2|c| grad_i, grad_j, grad_k
    r.append(g[0] + g[1] + g[2])  # no net force
    r.append(xi.cross(g[0]) + xj.cross(g[1]) + xk.cross(g[2]))  # no net moment
    # the exported gradient: grad area = grad |c| / 2 = grad |c|^2 / (4 |c|)
    Xi, Xj, Xk = (sp.Matrix(AREA_ARGS[3 * m : 3 * m + 3]) for m in range(3))
    form = triangle_area_gradient(Xi, Xj, Xk)
    cA_ = (Xj - Xi).cross(Xk - Xi)
    r.append(
        form - sp.Matrix([sp.diff(cA_.dot(cA_), s_) for s_ in Xi]) / (4 * sp.sqrt(cA_.dot(cA_)))
    )
    return identity(*r, proves={"triangle_area_gradient": list(form)})


def skew(v):
    """[v]x: the matrix of u -> v x u."""
    return sp.Matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


R3 = range(3)


@claim(
    "discrete-triangle-stiffness",
    "Numerical strategy, (a); inverse design (derivatives)",
    SEC,
    r"\frac{\partial \mathbf{g}_a}{\partial \mathbf{x}_b} = "
    r"\frac{-[\mathbf{e}_a]_\times[\mathbf{e}_b]_\times + \delta_{ab}[\mathbf{c}]_\times - "
    r"2\mathbf{g}_a\,\mathbf{c}^T[\mathbf{e}_b]_\times/|\mathbf{c}|}{2|\mathbf{c}|},\ "
    r"\frac{\partial\mathbf{c}}{\partial\mathbf{x}_b} = [\mathbf{e}_b]_\times:\ \text{the exact "
    r"stiffness of a film triangle}",
    assumptions="g_a = grad_a(area) = N_a/(2|c|), N_a = c x e_a, c = (x_j - x_i) x (x_k - x_i) != "
    "0, e_a the side opposite a in cyclic order. Proved: the polynomial identities d c/d x_b = "
    "[e_b]x, d N_a/d x_b = -[e_a]x [e_b]x + delta_ab [c]x and d|c|^2/d x_b = 2 c^T [e_b]x; the "
    "block is then the quotient rule d(N_a/(2|c|)) = dN_a/(2|c|) - N_a d|c|^2/(4|c|^3) (the "
    "expansion with the radical left in, 81 entries, exceeds sympy's normalisation in reasonable "
    "time). The stiffness of the stress -T g_a, of the weight -w (area/3) e_z and of the pressure "
    "p c/6 follows: the Jacobian of the Newton reference and inverse design "
    "(weingarten.elements.films.triangle_jacobian, held to central differences in the tests)",
)
def _():
    xs = [vec("i"), vec("j"), vec("k")]
    c = (xs[1] - xs[0]).cross(xs[2] - xs[0])
    e = [xs[(a + 2) % 3] - xs[(a + 1) % 3] for a in range(3)]
    r = []
    for b in R3:
        r.append(c.jacobian(xs[b]) - skew(e[b]))
        r.append(sp.Matrix([c.dot(c)]).jacobian(xs[b]) - 2 * c.T * skew(e[b]))
        for a in R3:
            de = 1 if b == (a + 2) % 3 else (-1 if b == (a + 1) % 3 else 0)
            r.append(c.cross(e[a]).jacobian(xs[b]) - (-skew(e[a]) * skew(e[b]) + de * skew(c)))
    return identity(*r)


@claim(
    "discrete-pressure-lumping",
    "Numerical strategy, Appendix D",
    SEC,
    r"\nabla_i V = \sum_{t\ni i}\tfrac16\mathbf{x}_j\times\mathbf{x}_k = \sum_{t\ni i}\tfrac13 "
    r"A_t\mathbf{n}_t\ \text{on a closed surface:}\ \text{a pressure lumped as } "
    r"pA_t\mathbf{n}_t/3 \text{ per node is exactly } p\nabla V",
    assumptions="V = sum_t x_i . (x_j x x_k)/6 over consistently oriented triangles; per triangle "
    "x_j x x_k = c_t + x_i x (x_k - x_j), and the second terms telescope around a closed fan "
    "(shown for a fan of five triangles with generic vertices)",
)
def _():
    xi, xj, xk = vec("i"), vec("j"), vec("k")
    Vt = xi.dot(xj.cross(xk)) / 6
    grad = sp.Matrix([sp.diff(Vt, s) for s in xi])
    c = (xj - xi).cross(xk - xi)
    r1 = grad - xj.cross(xk) / 6
    r2 = xj.cross(xk) - (c + xi.cross(xk - xj))
    ring = [vec(f"m{t}") for t in range(5)]
    fan = sum(
        (
            (ring[t].cross(ring[(t + 1) % 5]) - (ring[t] - xi).cross(ring[(t + 1) % 5] - xi))
            for t in range(5)
        ),
        sp.zeros(3, 1),
    )
    return identity(r1, r2, fan)


def _edges(faces):
    """Each undirected edge once: (i, j) as oriented in its first face, and its two faces."""
    found = {}
    for fi, f in enumerate(faces):
        for m in range(3):
            i, j = f[m], f[(m + 1) % 3]
            key = tuple(sorted((i, j)))
            if key in found:
                found[key] = (found[key][0], found[key][1], found[key][2], fi)
            else:
                found[key] = (i, j, fi, None)
    return list(found.values())


def _edge_data(X, faces, edges):
    """(i, j, phi, l, e) per edge: signed fold angle between outward normals, e = x_j - x_i."""

    def normal(f):
        a, b, c = (X[3 * i : 3 * i + 3] for i in f)
        u = [b[m] - a[m] for m in range(3)]
        v = [c[m] - a[m] for m in range(3)]
        return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]

    out = []
    for i, j, f1, f2 in edges:
        n1, n2 = normal(faces[f1]), normal(faces[f2])
        e = [X[3 * j + m] - X[3 * i + m] for m in range(3)]
        le = mpmath.sqrt(sum(x * x for x in e))
        cr = [
            n1[1] * n2[2] - n1[2] * n2[1],
            n1[2] * n2[0] - n1[0] * n2[2],
            n1[0] * n2[1] - n1[1] * n2[0],
        ]
        phi = mpmath.atan2(
            sum(cr[m] * e[m] for m in range(3)) / le, sum(n1[m] * n2[m] for m in range(3))
        )
        out.append((i, j, phi, le, e))
    return out


def _polyhedra():
    rnd = random.Random(20261214)
    jitter = lambda: mpmath.mpf(rnd.randint(-200, 200)) / 1000  # noqa: E731
    tet = (
        [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]],
        [(0, 1, 2), (0, 3, 1), (0, 2, 3), (1, 3, 2)],
    )
    octa = (
        [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]],
        [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)],
    )
    out = []
    for verts, faces in (tet, octa):
        X = [mpmath.mpf(c) + jitter() for v in verts for c in v]
        out.append((X, faces))
    # a non-convex octahedron: one apex pushed inside the equator (still embedded)
    X = [mpmath.mpf(c) + jitter() for v in octa[0] for c in v]
    X[14] = mpmath.mpf("0.35")
    out.append((X, octa[1]))
    return out


@claim(
    "discrete-schlafli",
    "Appendix D (fold forces), (b)",
    SEC,
    r"\sum_e l_e\,d\theta_e = 0 \text{ for a closed polyhedron (Schl\"afli), so } "
    r"\nabla\big(S\sum_e l_e\theta_e\big) = S\sum_e\theta_e\nabla l_e:\ \text{a tension } "
    r"S\theta_e \text{ along each edge}",
    method="numeric",
    why_method="the fold angles are arctangents of the vertex coordinates; a symbolic proof for a "
    "general closed polyhedron needs the vertex-cone argument, so the gradient identity is checked "
    "with mpmath at 50 digits (numerical differentiation at raised precision) on a perturbed "
    "tetrahedron, a perturbed octahedron and a non-convex octahedron with random rational vertices",
    assumptions="theta_e the signed fold angle between outward normals of the faces at edge e",
)
def _():
    residuals = []
    for X, faces in _polyhedra():
        edges = _edges(faces)
        data = _edge_data(X, faces, edges)
        for coord in range(len(X)):

            def f(t, coord=coord):
                Y = list(X)
                Y[coord] = t
                return sum(le * phi for _, _, phi, le, _ in _edge_data(Y, faces, edges))

            d_num = mpmath.diff(f, X[coord])
            node, m = divmod(coord, 3)
            d_len = mpmath.mpf(0)  # sum_e theta_e d l_e / d x_{node, m}
            for i, j, phi, le, e in data:
                if node == j:
                    d_len += phi * e[m] / le
                elif node == i:
                    d_len -= phi * e[m] / le
            residuals.append(d_num - d_len)
    return numeric(
        residuals, tol_digits=35, note=f"{len(residuals)} partial derivatives on 3 polyhedra"
    )


@claim(
    "discrete-fold-prism",
    "Appendix D (fold forces)",
    SEC,
    r"\tfrac12\sum_e l_e\theta_e = \int H\,dA "
    r"\text{ exactly for a prism inscribed in a cylinder (any number of sides)}",
    assumptions="a regular n-gon prism of length l inscribed in a cylinder of radius R (n >= 3): "
    "the fold angle at an axial edge is computed from the geometry -- the outward normals of the "
    "two faces that meet there have cos = cos(2 pi/n) and |cross| = sin(2 pi/n), so the angle is 2 "
    "pi/n -- the n axial edges have length l and the end edges none (open prism); the cylinder "
    "has |H| = 1/(2R) and area 2 pi R l",
)
def _():

    n, l, R = sp.symbols("n l R", positive=True)
    t = sp.Symbol("t", positive=True)  # t = pi/n: vertices at angles 2 k t, faces between them
    vert = lambda k, z: sp.Matrix([R * sp.cos(2 * k * t), R * sp.sin(2 * k * t), z])  # noqa: E731

    def normal(k):  # face k: vertices k, k+1 at z = 0, l
        c = (vert(k + 1, 0) - vert(k, 0)).cross(vert(k, l) - vert(k, 0))
        return c

    n1, n2 = normal(0), normal(1)
    nn = n1.dot(n1)  # |n1|^2 = |n2|^2 (checked): |n1||n2| = nn, no square root
    ez = sp.Matrix([0, 0, 1])  # the shared edge's direction
    checks = [
        sp.expand_trig(n2.dot(n2) - nn),
        sp.expand_trig(n1.dot(n2) - nn * sp.cos(2 * t)),  # cos(theta) = cos(2t) ...
        sp.expand_trig(n1.cross(n2).dot(ez) - nn * sp.sin(2 * t)),
    ]  # ... and sin(theta) = sin(2t), signed
    if not all(is_zero_trig(c, (t,)) for c in checks):
        return Evidence(
            "unproven", "symbolic", "the fold angle from the face normals did not reduce to 2 pi/n"
        )
    theta = 2 * sp.pi / n
    return identity(
        eq(sp.Rational(1, 2) * n * l * theta, (1 / (2 * R)) * 2 * sp.pi * R * l),
        note="fold angle 2 pi/n from the face normals (cos and sin of the angle by exact "
        "trigonometric reduction in t = pi/n)",
    )


@claim(
    "discrete-zls-cell-product",
    "P = k^2, (c)",
    SEC,
    r"\text{a quadrilateral cell of zero-length springs of tension coefficient } q\text{: } \sigma "
    r"= "
    r"\frac{q(\bar{\mathbf{a}}_1\bar{\mathbf{a}}_1+\bar{\mathbf{a}}_2\bar{\mathbf{a}}_2)}"
    r"{|\bar{\mathbf{a}}_1\times\bar{\mathbf{a}}_2|} "
    r"\text{ has } P = \sigma_I\sigma_{II} = q^2 \text{ exactly, whatever the deformation}",
    assumptions="four arbitrary vertices in space (the cell may be skew); a1, a2 the mid-line "
    "vectors, generic; P is the product of the two non-zero eigenvalues, (tr^2 sigma - tr "
    "sigma^2)/2; the traction across each mid-line equals the mean force of the springs it cuts",
)
def _():
    # the identities involve the vertices only through the mid-line vectors, and every pair of
    # vectors is the mid-line pair of some quadrilateral (take p0 = 0, p1 = a1, p3 = a2, p2 = a1 +
    # a2 + d, any d)
    a1, a2 = vec("u"), vec("v")
    c = a1.cross(a2)
    cc = c.dot(c)
    Mm = a1 * a1.T + a2 * a2.T  # sigma = q M / |c|
    # P = q^2 (tr^2 M - tr M^2) / (2 |c|^2): the bracket is 2 |a1 x a2|^2 (Lagrange)
    r1 = (Mm.trace() ** 2 - (Mm * Mm).trace()) - 2 * cc
    # traction across the theta2 mid-line: sigma (a2 x n) = q M (a2 x c)/|c|^2 = q a1
    r2 = Mm * a2.cross(c) - a1 * cc
    r3 = Mm * c.cross(a1) - a2 * cc
    return identity(r1, r2, r3, Mm * c)


# -------------------------------------------------------- the exact discrete radial solution of (8)
def ring_radius_two_point(s, J, r0, rJ, mu):
    """r_s = (r0 sinh(mu (J - s)) + rJ sinh(mu s)) / sinh(mu J): the solution of r_{s+1} + r_{s-1} =
    2 cosh(mu) r_s through r_0 = r0 and r_J = rJ (the exact radii of the rings of a discretised
    radial solution of (8))."""
    return (r0 * sp.sinh(mu * (J - s)) + rJ * sp.sinh(mu * s)) / sp.sinh(mu * J)


def ring_mu(rho, h):
    """mu with cosh(mu) = 1 + rho (1 - cos h) for rings of N = 2 pi/h nodes, rho = q1/q2 (around /
    along), in the form 2 asinh(sqrt(rho) sin(h/2)) that loses nothing to 1 - cos h or acosh(1 +
    small)."""
    return 2 * sp.asinh(sp.sqrt(rho) * sp.sin(h / 2))


def rhombi_mu(h):
    """mu with cosh(mu) = sec h: the diagonal (rhombi) net of rings, where r_{j+1} + r_{j-1} = 2 r_j
    / cos h."""
    return sp.asinh(sp.tan(h))


def _rational_trig(h):
    """cos h, sin h by t = tan(h/2): every trigonometric identity becomes a rational one."""
    t = sp.Symbol("t", positive=True)
    return (1 - t**2) / (1 + t**2), 2 * t / (1 + t**2), t


@claim(
    "discrete-ring-recurrence",
    "(8), radial symmetry (discrete)",
    SEC,
    r"x_{ij} = r_j(\cos i h, \sin i h),\ z_j = V j:\ \text{the spring forces vanish iff } "
    r"r_{j+1}+r_{j-1} = 2 c\,r_j,\ c = 1 + \tfrac{q_1}{q_2}(1-\cos h)\ \text{(rings);}\ c = \sec "
    r"h\ \text{(rhombi)}",
    assumptions="N-fold rings, h = 2 pi/N; ring net: springs q1 around each ring and q2 along "
    "theta2; rhombi net: springs q from (i, j) to (i +- 1, j + 1), the diagonals of the ring net "
    "(Figure 14); the force at a node is exactly [radial term] (cos ih, sin ih, 0) + [axial term] "
    "e_z",
)
def _():
    th, h = sp.symbols("theta h", real=True)
    q1, q2, q, V = sp.symbols("q1 q2 q V", positive=True)
    rm, r, rp, j = sp.symbols("r_m r r_p j", real=True)
    e = lambda a: sp.Matrix([sp.cos(a), sp.sin(a), 0])  # noqa: E731
    z = lambda jj: V * jj  # noqa: E731
    x = lambda rr, a, jj: rr * e(a) + sp.Matrix([0, 0, z(jj)])  # noqa: E731
    here = x(r, th, j)
    ring = q1 * (x(r, th + h, j) - here + x(r, th - h, j) - here) + q2 * (
        x(rp, th, j + 1) - here + x(rm, th, j - 1) - here
    )
    c_ring = 1 + (q1 / q2) * (1 - sp.cos(h))
    r1 = sp.expand_trig(ring - q2 * (rp + rm - 2 * c_ring * r) * e(th))
    rhombi = q * sum(
        (x(rr, th + s * h, jj) - here for rr, jj in ((rp, j + 1), (rm, j - 1)) for s in (1, -1)),
        sp.zeros(3, 1),
    )
    r2 = sp.expand_trig(rhombi - 2 * q * sp.cos(h) * (rp + rm - 2 * r / sp.cos(h)) * e(th))
    return identity(r1, r2)


@claim(
    "discrete-ring-solution",
    "(8), radial symmetry (discrete)",
    SEC,
    r"r_s = \frac{r_0\sinh\mu(J-s) + r_J\sinh\mu s}{\sinh\mu J} \text{ solves } "
    r"r_{s+1}+r_{s-1}=2\cosh\mu\, r_s\text{ through } r_0, r_J;\ \cosh\big(2\,\mathrm{asinh}("
    r"\sqrt{q_1/q_2}\sin\tfrac h2)\big) = 1+\tfrac{q_1}{q_2}(1-\cos h),\ \cosh\mathrm{asinh}(\tan "
    r"h) = \sec h",
    assumptions="mu > 0, J > 0; 0 < h < pi/2 for the rhombi form; the hyperbolic functions as "
    "exponentials a = e^mu, b = e^(mu s), A = e^(mu J) (independent positive generators) and the "
    "trigonometric ones rationally in t = tan(h/2)",
)
def _():
    s, J, mu, r0, rJ, rho = sp.symbols("s J mu r0 rJ rho", positive=True)
    a, b, A = sp.symbols("a b A", positive=True)
    sh = lambda E: (E - 1 / E) / 2  # noqa: E731

    def f(bb):  # the two-point form in exponentials
        return (r0 * sh(A / bb) + rJ * sh(bb)) / sh(A)

    r1 = f(b * a) + f(b / a) - 2 * (a + 1 / a) / 2 * f(b)
    r2, r3 = f(sp.Integer(1)) - r0, f(A) - rJ
    # the exponential form is the closed form: sinh(mu (J - s)) = sh(A/b) etc.
    r4 = ring_radius_two_point(s, J, r0, rJ, mu).rewrite(sp.exp) - f(sp.exp(mu * s)).subs(
        A, sp.exp(mu * J)
    )
    c, sn, t = _rational_trig(sp.Symbol("h"))
    half_sin = t / sp.sqrt(1 + t**2)  # sin(h/2) for 0 < h < pi
    u = sp.sqrt(rho) * half_sin
    r5 = (2 * u**2 + 1) - (1 + rho * (1 - c))  # cosh(2 asinh u) = 1 + 2 u^2
    tan = sn / c
    r6 = (1 + tan**2) * c**2 - 1  # cosh(asinh(tan h))^2 = sec^2 h
    r7 = sp.expand_trig(sp.cosh(2 * sp.asinh(sp.Symbol("u", positive=True)))) - (
        1 + 2 * sp.Symbol("u", positive=True) ** 2
    )
    # the exported mu forms themselves: cosh(ring_mu) = 1 + rho (1 - cos h) with h = 2g,
    # cosh^2(rhombi_mu) = sec^2 h

    g = sp.Symbol("g", positive=True)
    h = sp.Symbol("h", positive=True)
    c_ring = sp.expand_trig(sp.cosh(ring_mu(rho, 2 * g))) - (
        1 + rho * (1 - sp.expand_trig(sp.cos(2 * g)))
    )
    c_rhombi = sp.expand_trig(sp.cosh(rhombi_mu(2 * g)) ** 2 * sp.cos(2 * g) ** 2) - 1
    if not (
        is_zero_trig(c_ring, (g,)) and is_zero_trig(sp.expand_trig(c_rhombi.rewrite(sp.cos)), (g,))
    ):
        return Evidence("unproven", "symbolic", "cosh of the exported mu forms did not reduce")
    return identity(
        r1,
        r2,
        r3,
        sp.expand(sp.powsimp(sp.expand(r4))),
        r5,
        r6,
        r7,
        proves={
            "ring_radius": [ring_radius_two_point(s, J, r0, rJ, mu)],
            "ring_mu": [ring_mu(rho, h)],
            "rhombi_mu": [rhombi_mu(h)],
        },
    )
