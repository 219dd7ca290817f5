"""Surface tensor calculus in the paper's notation (Appendix A).

A :class:`Surface` is built either from a position vector r(theta1, theta2)
(:meth:`Surface.from_position`) or from the two fundamental forms alone
(:meth:`Surface.from_forms`), in which case the base vectors are unknown and only
intrinsic quantities and those built from b_ab are available.

Nothing here calls ``simplify``: the quantities are assembled as they are written
in Appendix A and the claims decide zero-equivalence by rational normalisation
(see :mod:`derivations.prove`).  Index conventions: :mod:`derivations.conventions`.
"""

from __future__ import annotations

from functools import cached_property

import sympy as sp

from derivations.conventions import LEVI, THETA

R2 = range(2)


class Surface:
    """A surface patch in the coordinates ``theta`` (a pair of sympy symbols)."""

    def __init__(
        self,
        a: sp.Matrix,
        b: sp.Matrix | None = None,
        theta=THETA,
        r: sp.Matrix | None = None,
        sqrt_a=None,
    ):
        self.theta = tuple(theta)
        self.a = sp.Matrix(a)
        self.b = None if b is None else sp.Matrix(b)
        self.r = r
        self._sqrt_a = sqrt_a

    # ------------------------------------------------------------------ builders
    @classmethod
    def from_position(cls, r, theta=THETA) -> Surface:
        """Surface from r(theta): a_ab = a_a . a_b, b_ab = n . a_{a,b} (A2, A3, A7)."""
        r = sp.Matrix(r)
        base = [r.diff(t) for t in theta]
        a = sp.Matrix(2, 2, lambda i, j: base[i].dot(base[j]))
        N = base[0].cross(base[1])
        NN = N.dot(N)
        if not NN.atoms(sp.core.function.AppliedUndef):
            NN = sp.factor(NN)  # concrete surfaces: expose perfect squares under the root
        sqrt_a = sp.sqrt(NN)
        b = sp.Matrix(2, 2, lambda i, j: N.dot(r.diff(theta[i], theta[j])) / sqrt_a)
        s = cls(a, b, theta, r=r, sqrt_a=sqrt_a)
        s.base = base
        s.N = N
        return s

    @classmethod
    def from_forms(cls, a, b=None, theta=THETA) -> Surface:
        """Surface known only through a_ab (and b_ab) as functions of theta."""
        return cls(a, b, theta)

    # ------------------------------------------------------------------ metric
    @cached_property
    def det_a(self):
        """a = a_11 a_22 - a_12^2 (A3)."""
        return self.a[0, 0] * self.a[1, 1] - self.a[0, 1] * self.a[1, 0]

    @cached_property
    def sqrt_a(self):
        return self._sqrt_a if self._sqrt_a is not None else sp.sqrt(self.det_a)

    @cached_property
    def a_inv(self) -> sp.Matrix:
        """Contravariant metric a^ab (inverse of a_ab)."""
        return self.a.adjugate() / self.det_a

    @cached_property
    def eps_lower(self) -> sp.Matrix:
        """eps_ab: eps_12 = -eps_21 = sqrt(a)."""
        return self.sqrt_a * LEVI

    @cached_property
    def eps_upper(self) -> sp.Matrix:
        """eps^ab: eps^12 = -eps^21 = 1/sqrt(a)."""
        return LEVI / self.sqrt_a

    @cached_property
    def eps_upper_pair(self):
        """The product eps^{al} eps^{bm} as (1/a) e^{al} e^{bm}: free of square roots."""
        e = LEVI
        return lambda al, l, be, m: e[al, l] * e[be, m] / self.det_a

    # ------------------------------------------------------------------ base vectors
    @cached_property
    def normal(self) -> sp.Matrix:
        """n = a_1 x a_2 / sqrt(a)."""
        self._need_r()
        return self.N / self.sqrt_a

    @cached_property
    def contravariant_base(self):
        """a^alpha = a^{alpha beta} a_beta (A5)."""
        self._need_r()
        return [sum((self.a_inv[al, be] * self.base[be] for be in R2), sp.zeros(3, 1)) for al in R2]

    def _need_r(self):
        if self.r is None:
            raise ValueError("this quantity needs the position vector r(theta)")

    # ------------------------------------------------------------------ Christoffel symbols
    def d(self, expr, alpha):
        """Partial derivative with respect to theta^alpha (the comma)."""
        return sp.diff(expr, self.theta[alpha])

    @cached_property
    def christoffel1(self):
        """Gamma_{m a b} = a_m . a_{a,b} = (a_{ma,b} + a_{bm,a} - a_{ab,m})/2."""
        a, d = self.a, self.d
        return [
            [[(d(a[m, i], j) + d(a[j, m], i) - d(a[i, j], m)) / 2 for j in R2] for i in R2]
            for m in R2
        ]

    @cached_property
    def christoffel2(self):
        """Gamma^e_{ab} = a^{e n} Gamma_{n a b} (A7)."""
        G1 = self.christoffel1
        return [
            [[sum(self.a_inv[e, m] * G1[m][i][j] for m in R2) for j in R2] for i in R2] for e in R2
        ]

    # ------------------------------------------------------------------ curvature
    def _need_b(self):
        if self.b is None:
            raise ValueError("this quantity needs the second fundamental form b_ab")

    @cached_property
    def b_mixed(self) -> sp.Matrix:
        """b^a_b = a^{ag} b_{gb}."""
        self._need_b()
        return self.a_inv * self.b

    @cached_property
    def b_upper(self) -> sp.Matrix:
        """b^{ab} = a^{ag} b_{gd} a^{db}."""
        self._need_b()
        return self.a_inv * self.b * self.a_inv

    @cached_property
    def H(self):
        """Mean curvature (A10): (a_22 b_11 + a_11 b_22 - 2 a_12 b_12) / (2 a)."""
        self._need_b()
        a, b = self.a, self.b
        return (a[1, 1] * b[0, 0] + a[0, 0] * b[1, 1] - 2 * a[0, 1] * b[0, 1]) / (2 * self.det_a)

    @cached_property
    def K(self):
        """Gaussian curvature (A9): (b_11 b_22 - b_12^2) / (a_11 a_22 - a_12^2)."""
        self._need_b()
        b = self.b
        return (b[0, 0] * b[1, 1] - b[0, 1] * b[1, 0]) / self.det_a

    @cached_property
    def principal_curvatures(self):
        """(kappa_I, kappa_II) = H +- sqrt(H^2 - K), roots of |b_ab - kappa a_ab| = 0."""
        disc = sp.sqrt(self.H**2 - self.K)
        return self.H + disc, self.H - disc

    def principal_direction(self, kappa) -> sp.Matrix:
        """A vector d theta with (b_ab - kappa a_ab) d theta^b = 0 (not normalised).

        Uses the first row of the singular matrix; at an umbilic every direction
        is principal and this returns the zero vector.
        """
        M = self.b - kappa * self.a
        return sp.Matrix([-M[0, 1], M[0, 0]])

    # ------------------------------------------------------------------ covariant derivatives
    def cov_vector_up(self, v):
        """v^b|_a = v^b_{,a} + v^e Gamma^b_{e a}; returned as D[b][a]."""
        G = self.christoffel2
        return [
            [self.d(v[be], al) + sum(v[e] * G[be][e][al] for e in R2) for al in R2] for be in R2
        ]

    def cov_vector_down(self, v):
        """v_b|_a = v_{b,a} - v_e Gamma^e_{b a}; returned as D[b][a]."""
        G = self.christoffel2
        return [
            [self.d(v[be], al) - sum(v[e] * G[e][be][al] for e in R2) for al in R2] for be in R2
        ]

    def cov_tensor_up(self, Tm):
        """T^{ab}|_g = T^{ab}_{,g} + Gamma^a_{e g} T^{eb} + Gamma^b_{e g} T^{ae}; D[a][b][g]."""
        G = self.christoffel2
        return [
            [
                [
                    self.d(Tm[al, be], g)
                    + sum(G[al][e][g] * Tm[e, be] + G[be][e][g] * Tm[al, e] for e in R2)
                    for g in R2
                ]
                for be in R2
            ]
            for al in R2
        ]

    def cov_tensor_down(self, Tm):
        """T_{ab}|_g = T_{ab,g} - Gamma^e_{a g} T_{eb} - Gamma^e_{b g} T_{ae}; D[a][b][g]."""
        G = self.christoffel2
        return [
            [
                [
                    self.d(Tm[al, be], g)
                    - sum(G[e][al][g] * Tm[e, be] + G[e][be][g] * Tm[al, e] for e in R2)
                    for g in R2
                ]
                for be in R2
            ]
            for al in R2
        ]

    def cov_tensor_mixed(self, Tm):
        """T^a_b|_g = T^a_{b,g} + Gamma^a_{e g} T^e_b - Gamma^e_{b g} T^a_e; D[a][b][g]."""
        G = self.christoffel2
        return [
            [
                [
                    self.d(Tm[al, be], g)
                    + sum(G[al][e][g] * Tm[e, be] - G[e][be][g] * Tm[al, e] for e in R2)
                    for g in R2
                ]
                for be in R2
            ]
            for al in R2
        ]

    def divergence_up(self, Tm):
        """sigma^{ab}|_a, the tangential divergence of a contravariant tensor: list over b."""
        D = self.cov_tensor_up(Tm)
        return [sum(D[al][be][al] for al in R2) for be in R2]

    def divergence_vector(self, v):
        """v^a|_a."""
        D = self.cov_vector_up(v)
        return sum(D[al][al] for al in R2)

    def laplacian(self, f):
        """a^{ab} f|_{ab}, the Laplace-Beltrami operator of a scalar."""
        grad = [self.d(f, al) for al in R2]
        D = self.cov_vector_down(grad)
        return sum(self.a_inv[al, be] * D[al][be] for al in R2 for be in R2)

    def codazzi(self):
        """The two Codazzi residuals C_z = eps^{ab} b_{az}|_b of (A12); zero on any surface."""
        self._need_b()
        Db = self.cov_tensor_down(self.b)
        e = self.eps_upper
        return [sum(e[al, be] * Db[al][z][be] for al in R2 for be in R2) for z in R2]

    def eps_eps_b(self) -> sp.Matrix:
        """The tensor eps^{al} eps^{bm} b_{lm} of the section 'The membrane equilibrium
        equations'."""
        self._need_b()
        E = self.eps_upper_pair
        return sp.Matrix(
            2, 2, lambda al, be: sum(E(al, l, be, m) * self.b[l, m] for l in R2 for m in R2)
        )

    # ------------------------------------------------------------------ vectors in space
    def tensor_in_space(self, Tm) -> sp.Matrix:
        """T^{ab} a_a (x) a_b as a 3x3 matrix (needs r)."""
        self._need_r()
        out = sp.zeros(3, 3)
        for al in R2:
            for be in R2:
                out += Tm[al, be] * self.base[al] * self.base[be].T
        return out
