"""Export the closed forms the solver and the tests use as generated Python source.

``python -m derivations.export`` (or ``weingarten verify --export``) writes
``weingarten/_generated/closed_forms.py``: plain ``math`` arithmetic, one ``@jit``
function per closed form (numba ``cache=True``, compiled lazily on first call), a
header naming the derivation modules it came from and the SHA-256 of the exported
expressions.  Every expression's free symbols must be among the declared arguments.

The expressions are built by the derivation modules' own functions, the same ones the claims' checks
use and hand over (``Evidence.proved``); ``traced()`` holds every exported expression to one a cited
claim proved, so a claim and the generated code share one source (tests/test_closed_forms.py).
"""

from __future__ import annotations

import hashlib
import textwrap
from dataclasses import dataclass, field
from pathlib import Path

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from derivations import appendix_bdef as bd
from derivations import appendix_c as ac
from derivations import design as dg
from derivations import discrete as dc
from derivations import linear_weingarten as lw
from derivations import membrane as mb
from derivations import springs, strain
from derivations.conventions import L, S, T, U, V, W, kI, kII, p, th1, th2
from derivations.runner import load_all, run_claim

OUT = Path(__file__).resolve().parent.parent / "weingarten" / "_generated" / "closed_forms.py"


@dataclass
class ClosedForm:
    name: str
    args: list  # sympy Symbols, in call order
    exprs: list  # one or more expressions (a tuple is returned when several)
    doc: str
    claims: list = field(default_factory=list)  # claim ids that check it
    arg_names: list | None = None

    def __post_init__(self):
        declared = set(self.args)
        for e in self.exprs:
            extra = sp.sympify(e).free_symbols - declared
            if extra:
                raise ValueError(
                    f"closed form {self.name}: undeclared free symbols {sorted(map(str, extra))}"
                )
        if self.arg_names is None:
            self.arg_names = [str(a) for a in self.args]


class _Printer(PythonCodePrinter):
    """math-module printer; integers as floats so numba sees float64 arithmetic."""

    def _print_Integer(self, expr):
        return f"{int(expr)}.0" if abs(int(expr)) < 2**53 else super()._print_Integer(expr)

    def _print_Rational(self, expr):
        return f"({int(expr.p)}.0/{int(expr.q)}.0)"

    def _print_Pow(self, expr, rational=False):
        b, e = expr.as_base_exp()
        if e.is_Integer and e > 0:
            from sympy.printing.precedence import PRECEDENCE

            return f"{self.parenthesize(b, PRECEDENCE['Pow'])}**{int(e)}"
        if e.is_Integer and e < 0:
            from sympy.printing.precedence import PRECEDENCE

            return f"1.0/{self.parenthesize(b, PRECEDENCE['Pow'])}**{int(-e)}"
        return super()._print_Pow(expr, rational=rational)


def closed_forms() -> list[ClosedForm]:
    """The registry of exported closed forms.  Every expression is the one a claim proved: built by
    the same function of a derivation module that the claim's check uses and hands over
    (``Evidence.proved``), never typed in here; tests/test_closed_forms.py holds each generated
    function to it."""

    k = springs.k
    forms = []

    # ---- zero-length springs (6) + isotropic stress (12): sigma^ab = T a^ab + k cal_A eps eps A
    forms.append(
        ClosedForm(
            "zero_length_spring_stress",
            [strain.a11, strain.a12, strain.a22, strain.A11, strain.A12, strain.A22, k, T],
            springs.zero_length_spring_stress_form(),
            "Contravariant membrane stress (sigma^11, sigma^12, sigma^22) in N/m of a "
            "zero-length-spring membrane with an added isotropic stress T: sigma^ab = T a^ab + "
            "(k/cal_A) O^ab (zls-stress, (6), (12)). a_ab current metric, A_ab reference metric "
            "(dimensionless when theta is in metres), k in N/m.",
            ["zls-stress", "zls-6-stress", "12-mean"],
        )
    )
    forms.append(
        ClosedForm(
            "stress_mean_product",
            list(ac.MP_ARGS),
            ac.mean_product_form(*ac.MP_ARGS),
            "Mean M = sigma^ab a_ab / 2 and product P = det(sigma^ab) det(a_ab) of the principal "
            "membrane stresses (C9, C10), in N/m and N^2/m^2.",
            ["C9-product-determinant", "C9-mean-stress", "C9-product-stress"],
        )
    )
    forms.append(
        ClosedForm(
            "zero_length_spring_product",
            [k, T, springs.M_S],
            springs.zero_length_spring_product_form(),
            "Product of principal stresses of zero-length springs (P_springs = k^2) plus an "
            "isotropic stress T: P = k^2 + 2 M_springs T + T^2 ((12)); for T = 0 this is P = k^2.",
            ["zls-product-isotropic", "12-product", "zls-P-equals-k2"],
        )
    )

    # ---- linear Weingarten surface (2), (3)
    forms.append(
        ClosedForm(
            "linear_weingarten_kappa_II",
            [kI, T, S, p],
            [lw.KII],
            "kappa_II on the linear Weingarten surface 2TH + 2SK + p = 0 given kappa_I (2).",
            ["LW-2-kappa-II"],
        )
    )
    forms.append(
        ClosedForm(
            "linear_weingarten_a11",
            [kI, T, S, p, L],
            [lw.a11_stable()],
            "a_11 = L/((2S kI + T)(kI - kII)) = L/(2S kI^2 + 2T kI + p) of principal-curvature "
            "coordinates on a linear Weingarten surface (sign choice +); take the absolute value "
            "for the metric.",
            ["LW-a11-a22-stable", "LW-a11-a22"],
        )
    )
    forms.append(
        ClosedForm(
            "linear_weingarten_a22",
            [kI, T, S, p, L],
            [lw.a22_stable()],
            "a_22 = L/((2S kII + T)(kI - kII)) (sign choice +), evaluated as L (2S kI + T)^2/((T^2 "
            "- 2Sp) (2S kI^2 + 2T kI + p)) (no cancellation of T against 2S kII).",
            ["LW-a11-a22-stable", "LW-a11-a22"],
        )
    )
    forms.append(
        ClosedForm(
            "free_edge_sin_phi",
            [mb.RHO, mb.R0, mb.TR, mb.SP, mb.PR],
            [mb.free_edge_sin_phi()],
            "sin(phi) of the profile z(rho) of the axisymmetric linear Weingarten surface with a "
            "free circular edge at rho = r0 (m), where T + S kappa_I = 0 (upward normal; dz/drho = "
            "s / sqrt(1 - s^2)); the stable edge: T < 0 (N/m), S > 0 (N), p < 0 (N/m^2).",
            ["free-edge-axisymmetric-profile"],
        )
    )
    forms.append(
        ClosedForm(
            "free_edge_meridional_stress",
            [mb.RHO, mb.R0, mb.TR, mb.SP, mb.PR],
            [mb.free_edge_meridional_stress()],
            "Meridional membrane stress T + S kappa_p (N/m) of that surface, zero at the free "
            "edge, as -S p (1 - r0^2/rho^2)/(sqrt(T^2 - 2Sp(1 - r0^2/rho^2)) - T) (no "
            "cancellation near the edge).",
            ["free-edge-axisymmetric-profile"],
        )
    )
    forms.append(
        ClosedForm(
            "linear_weingarten_P",
            [T, S, p],
            [lw.P_CONSTANT],
            "P = (2S kI + T)(2S kII + T) = T^2 - 2Sp, constant on the surface (corrected (3)).",
            ["LW-P-constant", "LW-3-denominator"],
        )
    )
    forms.append(
        ClosedForm(
            "linear_weingarten_diagonal_constant",
            [T, S, p, L],
            [lw.diagonal_constant()],
            "The constant a_11 - s1 s2 a_22 = -2 s1 S L/(T^2 - 2Sp) of (3) (corrected: factor 2), "
            "for s1 = +1: a_11 - a_22 when P > 0, a_11 + a_22 when P < 0.",
            ["LW-P-sign-rule", "LW-3-difference"],
        )
    )

    # ---- radial solution of (8)
    forms.append(
        ClosedForm(
            "radial_position",
            [th1, th2, U, V, W],
            springs.radial_position_form(),
            "Position (x, y, z) in m of the unloaded zero-length-spring surface of revolution: "
            "r = U cosh t2 + W sinh t2, z = V t2 ((8)); U, V, W in m; r evaluated as ((U + W) e^t2 "
            "+ (U - W) e^-t2)/2.",
            ["unloaded-radial-stable-form", "unloaded-radial-solution"],
        )
    )
    forms.append(
        ClosedForm(
            "radial_radius",
            [th2, U, W],
            [springs.radial_radius_stable()],
            "Radius r(theta2) = U cosh theta2 + W sinh theta2 of the radial solution of (8), m, "
            "evaluated as ((U + W) e^t2 + (U - W) e^-t2)/2 (no cancellation when W ~ -U).",
            ["unloaded-radial-stable-form", "unloaded-radial-solution"],
        )
    )
    forms.append(
        ClosedForm(
            "radial_D",
            [U, V, W],
            [springs.radial_D_form()],
            "The constant D = (a_11 - a_22)/2 of (9) for the radial solution of (8) (a_12 = 0 "
            "there), m^2; D = 0 for the catenoid U = V, W = 0.",
            ["unloaded-radial-D", "unloaded-9"],
        )
    )

    forms.append(
        ClosedForm(
            "catenoid_ring_radius",
            [springs.CAT_A, springs.CAT_H],
            [springs.catenoid_ring_radius_form()],
            "Ring radius R = a cosh(h/(2a)) (m) of the catenoid r = a cosh(z/a) (neck radius a, m) "
            "cut by the planes z = +-h/2 (separation h, m).",
            ["catenoid-film-area-separation"],
        )
    )
    forms.append(
        ClosedForm(
            "catenoid_area",
            [springs.CAT_A, springs.CAT_H],
            [springs.catenoid_area_form()],
            "Area pi a (h + a sinh(h/a)) (m^2) of that catenoid between its rings: the soap film "
            "between two coaxial rings.",
            ["catenoid-film-area-separation"],
        )
    )
    # ---- rhombus shear (11), soap film T(z), Appendix D
    forms.append(
        ClosedForm(
            "rhombus_shear",
            list(springs.SHEAR_ARGS),
            [springs.rhombus_shear_form(*springs.SHEAR_ARGS)],
            "Shear force f cos(lambda) = k D/(2 l) (N) on a node of a boundary parallel to the "
            "rhombi (11); k tension coefficient N/m, D = 2 l^2 cos(lambda) m^2, l spring length m.",
            ["unloaded-11-shear"],
        )
    )
    forms.append(
        ClosedForm(
            "soap_T",
            list(ac.SOAP_ARGS),
            [ac.soap_T_form(*ac.SOAP_ARGS)],
            "Isotropic stress T(z) = T0 + w (z - z0) of a soap film of uniform weight w (N/m^2) "
            "per unit area, T in N/m, z in m (T(z) = T0 + integral of w dz).",
            ["soap-T-of-z"],
        )
    )
    forms.append(
        ClosedForm(
            "appD_principal_stresses",
            [kI, kII, T, S],
            bd.principal_stresses_form(kI, kII),
            "Principal stresses (sigma_I, sigma_II) = (T + S kII, T + S kI) of the Appendix D "
            "membrane (D3), N/m; S in N.",
            ["D3-principal-stresses"],
        )
    )
    H, K = bd.D_ARGS["H"], bd.D_ARGS["K"]
    forms.append(
        ClosedForm(
            "linear_weingarten_residual",
            [H, K, T, S, p],
            [bd.linear_weingarten_residual_form(H, K)],
            "Residual 2TH + 2SK + p of the linear Weingarten equation (2), (D4), N/m^2.",
            ["D4-normal-equilibrium"],
        )
    )
    Rs = bd.D_ARGS["R"]
    forms.append(
        ClosedForm(
            "sphere_pressure",
            [Rs, T, S],
            [bd.sphere_pressure_form(Rs)],
            "Pressure p (N/m^2) that holds a sphere of radius R (m) in equilibrium under (D4), "
            "with the outward normal (H = -1/R, K = 1/R^2): p = 2T/R - 2S/R^2.",
            ["D4-normal-equilibrium"],
        )
    )

    # ---- discrete: triangle area gradient (claim (a)) and the exact ring solution of (8)
    xs = dc.AREA_ARGS
    g = dc.triangle_area_gradient(*(sp.Matrix(xs[3 * m : 3 * m + 3]) for m in range(3)))
    forms.append(
        ClosedForm(
            "triangle_area_gradient",
            list(xs),
            list(g),
            "Gradient (m) of a triangle's area with respect to its first vertex x_i: "
            "c x (x_k - x_j)/(2|c|), c = (x_j - x_i) x (x_k - x_i). The isotropic-stress force on "
            "node i is -T times this (discrete-triangle-force).",
            ["discrete-triangle-force"],
        )
    )
    sj, Jj, r0, rJ, mu, rho, hh = sp.symbols("s J r0 rJ mu rho h", positive=True)
    forms.append(
        ClosedForm(
            "ring_radius",
            [sj, Jj, r0, rJ, mu],
            [dc.ring_radius_two_point(sj, Jj, r0, rJ, mu)],
            "Radius (m) of ring s = 0..J of the exact discrete radial solution of (8): "
            "(r0 sinh(mu (J - s)) + rJ sinh(mu s))/sinh(mu J), the solution of r_{s+1} + r_{s-1} = "
            "2 cosh(mu) r_s through the end rings r0, rJ (m).",
            ["discrete-ring-solution"],
        )
    )
    forms.append(
        ClosedForm(
            "ring_mu",
            [rho, hh],
            [dc.ring_mu(rho, hh)],
            "mu of ring_radius for rings of N = 2 pi/h nodes with springs q1 around and q2 along, "
            "rho = q1/q2: cosh mu = 1 + rho (1 - cos h), as 2 asinh(sqrt(rho) sin(h/2)).",
            ["discrete-ring-solution", "discrete-ring-recurrence"],
        )
    )
    forms.append(
        ClosedForm(
            "rhombi_mu",
            [hh],
            [dc.rhombi_mu(hh)],
            "mu of ring_radius for the rhombi (diagonal) net of rings, h = 2 pi/N: cosh mu = sec "
            "h, as asinh(tan h).",
            ["discrete-ring-solution", "discrete-ring-recurrence"],
        )
    )

    # ---- inverse design: Liew's arch (design-arch-*)

    NA, DA, PA, QA = dg.N, dg.D, dg.PL, dg.Q
    forms.append(
        ClosedForm(
            "arch_load_path",
            [QA, NA, PA, DA],
            [dg.arch_load_path()],
            "Load path sum |q| L^2 (N m) of the planar arch of N equal segments over span d (m), "
            "one force density q = -Q (N/m), a load P (N) on each interior node: Q d^2/N + P^2 N "
            "(N^2 - 1)/(12 Q).",
            ["design-arch-load-path"],
        )
    )
    forms.append(
        ClosedForm(
            "arch_optimum_Q",
            [NA, PA, DA],
            [dg.arch_optimum_Q()],
            "The force density Q = -q (N/m) of least load path of that arch: P N sqrt(N^2 - 1)/(2 "
            "sqrt(3) d).",
            ["design-arch-load-path"],
        )
    )
    forms.append(
        ClosedForm(
            "arch_optimum_load_path",
            [NA, PA, DA],
            [dg.arch_optimum_load_path()],
            "The least load path (N m) of that arch: P d sqrt(N^2 - 1)/sqrt(3) (rho d^2/sqrt(3) "
            "sqrt(1 - 1/N^2) for P = rho d/N).",
            ["design-arch-load-path"],
        )
    )
    forms.append(
        ClosedForm(
            "arch_rise_even",
            [NA, DA],
            [dg.arch_rise_even()],
            "The rise (m) of the arch of least load path, N even: (sqrt(3) d/4) N/sqrt(N^2 - 1).",
            ["design-arch-load-path"],
        )
    )
    forms.append(
        ClosedForm(
            "arch_rise_odd",
            [NA, DA],
            [dg.arch_rise_odd()],
            "The rise (m) of the arch of least load path, N odd: (sqrt(3) d/4) sqrt(N^2 - 1)/N.",
            ["design-arch-load-path"],
        )
    )
    forms.append(
        ClosedForm(
            "elastic_bar_tension_derivatives",
            [dg.EB_L, dg.EB_L0, dg.EB_EA],
            dg.elastic_bar_tension_derivatives(),
            "(d t/d L0 (N/m), d t/d EA (1)) of an elastic bar's tension t = EA (L - L0)/L0: "
            "(-EA L/L0^2, (L - L0)/L0); its force derivatives are these times the unit vector.",
            ["design-parameter-derivatives"],
        )
    )
    fx = [sp.Matrix(dg.FOLD_ARGS[3 * m : 3 * m + 3]) for m in range(4)]
    forms.append(
        ClosedForm(
            "fold_angle_gradient",
            list(dg.FOLD_ARGS),
            [c for g in dg.fold_angle_gradient(*fx) for c in g],
            "d theta/d x (1/m) of the fold [i, j, k, l]'s angle at x_i, x_j, x_k, x_l (12 "
            "components, node by node): g_k = |e| n1/|n1|^2, g_l = |e| n2/|n2|^2, g_i = e x "
            "r/|e|^2, g_j = -(g_i + g_k + g_l).",
            ["design-fold-angle-gradient"],
        )
    )
    return forms


def traced(forms=None, results=None) -> dict:
    """For every closed form: the id of a cited claim that reached its expected verdict and proved
    exactly these expressions (structurally: sympy's srepr), or None.  results: {claim id:
    ClaimResult} (run here if absent)."""

    forms = forms if forms is not None else closed_forms()
    claims = load_all()
    results = {} if results is None else results
    out = {}
    for cf in forms:
        out[cf.name] = None
        for cid in cf.claims:
            if cid not in results:
                results[cid] = run_claim(claims[cid])
            r = results[cid]
            got = r.proved.get(cf.name)
            if (
                r.ok
                and got is not None
                and len(got) == len(cf.exprs)
                and all(
                    sp.srepr(sp.sympify(a)) == sp.srepr(sp.sympify(b))
                    for a, b in zip(got, cf.exprs)
                )
            ):
                out[cf.name] = cid
                break
    return out


def _function_source(cf: ClosedForm) -> str:
    printer = _Printer({"fully_qualified_modules": True, "standard": "python3"})
    subs, reduced = sp.cse(
        [sp.sympify(e) for e in cf.exprs], symbols=sp.numbered_symbols("x"), optimizations="basic"
    )
    lines = ["@jit", f"def {cf.name}({', '.join(cf.arg_names)}):"]
    doc = textwrap.fill(cf.doc, width=96, initial_indent="    ", subsequent_indent="    ")
    lines.append('    """' + doc.strip())
    lines.append("")
    lines.append(f"    Checked by: {', '.join(cf.claims)}.")
    lines.append('    """')
    for sym, val in subs:
        lines.append(f"    {sym} = {printer.doprint(val)}")
    outs = [printer.doprint(e) for e in reduced]
    ret = f"    return {outs[0]}" if len(outs) == 1 else f"    return ({', '.join(outs)})"
    if len(ret) > 100 and len(outs) > 1:  # a long tuple: each component named
        names = [f"out{k}" for k in range(len(outs))]
        lines += [f"    {n} = {o}" for n, o in zip(names, outs)]
        ret = f"    return ({', '.join(names)})"
    lines.append(ret)
    return "\n".join(lines)


def expressions_hash(forms) -> str:
    h = hashlib.sha256()
    for cf in forms:
        h.update(cf.name.encode())
        h.update(repr([str(a) for a in cf.args]).encode())
        for e in cf.exprs:
            h.update(sp.srepr(sp.sympify(e)).encode())
    return h.hexdigest()


def render(forms=None) -> str:
    forms = forms if forms is not None else closed_forms()
    modules = (
        "derivations.strain, derivations.springs, derivations.linear_weingarten, "
        "derivations.membrane, derivations.discrete, derivations.design"
    )
    head = [
        '"""Closed forms of the paper, generated from the sympy derivations. DO NOT EDIT.',
        "",
        textwrap.fill(f"Generated by derivations/export.py from {modules}.", width=100),
        f"Expressions SHA-256: {expressions_hash(forms)}",
        "Regenerate with: python -m derivations.export",
        '"""',
        "import math  # noqa: F401",
        "",
        "from weingarten._numba import jit",
        "",
        "__all__ = [\n" + "".join(f"    {cf.name!r},\n" for cf in forms) + "]",
        "",
    ]
    body = [_function_source(cf) for cf in forms]
    return "\n".join(head) + "\n\n" + "\n\n\n".join(body) + "\n"


def write(path: Path = OUT) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(render())
    return path


if __name__ == "__main__":
    print(f"wrote {write()}")
