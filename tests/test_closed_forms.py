"""The generated closed forms: current with the derivations, equal to the sympy expressions,
compiled by numba with the project's flags."""

import random

import mpmath
import pytest
import sympy as sp

from derivations import export
from weingarten import closed_forms as gen
from weingarten._numba import JIT_OPTIONS

FORMS = export.closed_forms()


def test_committed_file_is_current():
    assert export.OUT.read_text() == export.render(FORMS), (
        "generated file is stale: run `weingarten export`"
    )


def test_header_names_derivation_and_hash():
    head = export.OUT.read_text().splitlines()[:6]
    assert any("derivations/export.py" in h for h in head)
    assert any(export.expressions_hash(FORMS) in h for h in head)


def test_undeclared_symbols_are_rejected():
    a, b = sp.symbols("a b")
    with pytest.raises(ValueError, match="undeclared"):
        export.ClosedForm("bad", [a], [a + b], "doc")


def _sample(cf, rnd):
    """Arguments in the regime where the form is defined (metrics positive definite etc.)."""
    vals = {}
    for s in cf.args:
        vals[s] = sp.Rational(rnd.randint(1, 400), 97) * (1 if rnd.random() < 0.8 else -1)
    names = [str(s) for s in cf.args]
    if "a11" in names:  # positive definite current and reference metrics
        for pre in ("a", "A"):
            if f"{pre}11" in names:
                s11, s12, s22 = (
                    next(x for x in cf.args if str(x) == f"{pre}{ij}") for ij in ("11", "12", "22")
                )
                vals[s11], vals[s22] = (
                    sp.Rational(rnd.randint(50, 300), 97),
                    sp.Rational(rnd.randint(50, 300), 97),
                )
                vals[s12] = sp.Rational(rnd.randint(-40, 40), 97)
    for s in cf.args:
        if str(s) in ("R", "l", "D", "rho", "mu", "J"):
            vals[s] = abs(vals[s])
    v = {str(a): a for a in cf.args}
    if "h" in v:  # an angle 2 pi/N of the ring forms: 0 < h < pi/2
        vals[v["h"]] = sp.Rational(rnd.randint(1, 150), 100)
    if cf.name == "ring_radius":  # ring s of J
        vals[v["s"]] = vals[v["J"]] * sp.Rational(rnd.randint(0, 100), 100)
    if cf.name.startswith("arch_"):  # N segments (2 or more), positive span, load and force density
        vals = {s: abs(v) for s, v in vals.items()}
        vals[v["N"]] = sp.Integer(rnd.randint(2, 200))
    if cf.name.startswith("free_edge"):  # the stable free edge: T < 0, S > 0, p < 0, rho >= r0 > 0
        v = {str(a): a for a in cf.args}
        vals[v["T"]], vals[v["S"]], vals[v["p"]] = (
            -abs(vals[v["T"]]),
            abs(vals[v["S"]]),
            -abs(vals[v["p"]]),
        )
        vals[v["r0"]] = abs(vals[v["r0"]])
        vals[v["rho"]] = vals[v["r0"]] + abs(vals[v["rho"]])
    return vals


@pytest.mark.parametrize("name", [cf.name for cf in FORMS])
def test_generated_matches_sympy_at_random_points(name):
    cf = next(f for f in FORMS if f.name == name)
    fn = getattr(gen, name)
    rnd = random.Random(hash(name) % 1000)
    for _ in range(20):
        vals = _sample(cf, rnd)
        got = fn(*[float(vals[s]) for s in cf.args])
        got = got if isinstance(got, tuple) else (got,)
        with mpmath.workdps(50):
            want = [sp.N(sp.sympify(e).subs(vals), 50) for e in cf.exprs]
        for g, w in zip(got, want):
            w = complex(w)
            assert w.imag == 0
            assert abs(g - w.real) <= 1e-12 * max(1.0, abs(w.real)), (name, vals, g, w)


def test_generated_functions_are_numba_with_project_flags():
    assert JIT_OPTIONS["cache"] is True and JIT_OPTIONS["fastmath"] is False
    for cf in FORMS:
        fn = getattr(gen, cf.name)
        assert hasattr(fn, "py_func"), f"{cf.name} is not a numba dispatcher"
        assert fn.targetoptions.get("fastmath", False) is False


def test_zero_length_spring_product_is_k_squared_in_float64():
    # the generated stress of (6) has P = k^2 for a strongly sheared, stretched metric
    for a in [(2.0, 0.5, 3.0), (10.0, -9.0, 8.5), (1e-3, 0.0, 1e3)]:
        s = gen.zero_length_spring_stress(*a, 1.0, 0.0, 1.0, 2.5, 0.0)
        M, P = gen.stress_mean_product(*s, *a)
        assert abs(P - 6.25) < 1e-12 * 6.25


def test_every_generated_function_is_an_expression_a_claim_proved():
    """One source for every closed form: each exported expression is structurally identical (sympy
    srepr) to the one a cited claim proved and handed over (Evidence.proved), not typed in again in
    export.py."""
    traced = export.traced(FORMS)
    assert all(traced.values()), [name for name, cid in traced.items() if cid is None]


def test_a_fault_planted_in_an_exported_form_is_caught():
    """The paper's lost factor 2 planted back into linear_weingarten_diagonal_constant: the export
    no longer matches the claim (it did before: only two scene tests noticed); planted at its
    source instead,
    the claim itself fails."""
    import dataclasses

    from derivations import linear_weingarten as lw
    from derivations.conventions import L, S, T, p
    from derivations.runner import load_all, run_claim

    printed = -S * L / (T**2 - 2 * S * p)
    planted = [
        dataclasses.replace(cf, exprs=[printed])
        if cf.name == "linear_weingarten_diagonal_constant"
        else cf
        for cf in FORMS
    ]
    assert export.traced(planted)["linear_weingarten_diagonal_constant"] is None
    claim = load_all()["LW-P-sign-rule"]
    original = lw.diagonal_constant
    try:
        lw.diagonal_constant = lambda: printed
        assert not run_claim(claim).ok
    finally:
        lw.diagonal_constant = original
    assert run_claim(claim).ok


def _callers():
    """{generated function: [files of weingarten/ and tests/ that reference it]}, by the names their
    ASTs use; the generator's own checks (this file, report/test_numerics.py,
    weingarten/report/numerics.py, the re-export weingarten/closed_forms.py and the generated file
    itself) do not count as users."""
    import ast
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    skip = {
        "tests/test_closed_forms.py",
        "tests/report/test_numerics.py",
        "weingarten/report/numerics.py",
        "weingarten/closed_forms.py",
        "weingarten/_generated/closed_forms.py",
    }
    names = {cf.name for cf in export.closed_forms()}
    out = {n: [] for n in names}
    for path in sorted([*root.glob("weingarten/**/*.py"), *root.glob("tests/**/*.py")]):
        rel = path.relative_to(root).as_posix()
        if rel in skip:
            continue
        used = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Name):
                used.add(node.id)
            elif isinstance(node, ast.Attribute):
                used.add(node.attr)
            elif isinstance(node, ast.alias):
                used.add(node.name)
        for n in names & used:
            out[n].append(rel)
    return out


def test_every_generated_function_is_used_by_a_scene_check_or_a_test():
    """Each closed form exported from a proof is held against the solver somewhere: a scene check or
    a test calls the generated function (not a retyped formula).  The table of users is the
    assertion's message."""
    users = _callers()
    table = "\n".join(f"{n}: {', '.join(f) or 'NOBODY'}" for n, f in sorted(users.items()))
    assert all(users.values()), table
    assert len(users) >= 20, table
