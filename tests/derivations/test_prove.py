"""The checking machinery itself: it must refuse false identities and mis-stated errata."""

import sympy as sp

from derivations import prove
from derivations.claims import Claim, erratum, identity
from derivations.conventions import th1, th2
from derivations.runner import run_claim

x, y = sp.symbols("x y", real=True)


def test_is_zero_proves_and_refuses():
    assert prove.is_zero((x + y) ** 2 - x**2 - 2 * x * y - y**2)
    assert prove.is_zero(sp.sqrt(x**2 + 1) ** 2 / (x**2 + 1) - 1)
    assert not prove.is_zero((x + y) ** 2 - x**2 - y**2)
    assert not prove.is_zero(sp.sin(x) ** 2 + sp.cos(x) ** 2)  # not 0: it is 1


def test_the_ring_numerator_replaces_squared_roots_and_takes_roots_as_sympy_does():
    """The ring path: sqrt(k)^3 / k - sqrt(k) needs r^2 -> k; a radicand whose expanded form is a
    square of positive symbols (a (b + c) - a c)^2 = a^2 b^2 has the root sympy takes, a b; a false
    identity with roots is not proved, and a non-zero polynomial is refused at once."""
    a, b, c = sp.symbols("a b c", positive=True)
    k = x**2 + y**2
    assert prove.is_zero(sp.sqrt(k) ** 3 / k - sp.sqrt(k))
    assert prove.is_zero(a**3 * b**3 / sp.sqrt((a * (b + c) - a * c) ** 2) ** 3 - 1)
    assert not prove.is_zero(sp.sqrt(x**2 + 1) - x - 1)
    assert not prove.is_zero(sp.sqrt(k) ** 3 / k - 2 * sp.sqrt(k))


def test_trig_reduction():
    assert prove.is_zero_trig(sp.sin(x) ** 2 + sp.cos(x) ** 2 - 1, (x,))
    assert not prove.is_zero_trig(sp.sin(x) ** 2 - sp.cos(x) ** 2, (x,))


def test_pointwise_reduction_is_not_vacuous():
    # a scalar field f (a position component x would be refused as not covariant: see below)
    f = sp.Function("f", real=True)(th1, th2)
    # a false 'identity' of derivatives must not vanish at a generic point
    assert not prove.is_zero_at_point([sp.diff(f, th1) - sp.diff(f, th2)], (th1, th2))
    assert prove.is_zero_at_point([sp.diff(f, th1, th2) - sp.diff(f, th2, th1)], (th1, th2))


def test_erratum_requires_printed_to_fail_and_corrected_to_hold():
    assert erratum(x + 1 - x, x - x, {x: 2}).verdict == "erratum"
    assert erratum(x - x, x - x, {x: 2}).verdict == "holds"  # printed is true: not an erratum
    assert erratum(x + 1 - x, x + 1 - x, {x: 2}).verdict == "fails"  # corrected wrong too


def test_mismatch_is_reported():
    c = Claim(
        id="t",
        paper_ref="(0)",
        section="test",
        statement="1 = 2",
        check=lambda: identity(sp.Integer(1)),
    )
    r = run_claim(c)
    assert r.verdict == "unproven" and not r.ok


def test_crashing_check_is_a_defect():
    def boom():
        raise RuntimeError("no")

    r = run_claim(Claim(id="t2", paper_ref="(0)", section="test", statement="", check=boom))
    assert r.verdict == "unproven" and "RuntimeError" in r.detail


# -------------------------------------------------------------- the pointwise reduction's soundness
def _soap_force():
    import sympy as sp

    from derivations import generic
    from derivations.conventions import THETA, fun

    S = generic.position()
    T, w = fun("T"), fun("w")
    n, up = S.normal, S.contravariant_base
    F = (
        sum((sp.diff(T, THETA[g]) * up[g] for g in range(2)), sp.zeros(3, 1))
        + 2 * T * S.H * n
        - w * sp.Matrix([0, 0, 1])
    )
    return S, T, w, n, F


def test_pointwise_reduction_refuses_a_fixed_direction():
    """In the normalised frame n = (0, 0, 1), so n.k = 1 there: the soap film's normal balance with
    n.k replaced by 1 'reduced to 0' before.  It is not rotation-covariant (k stays put when the
    surface turns): refused."""
    import pytest

    from derivations.conventions import THETA

    S, T, w, n, F = _soap_force()
    planted = F.dot(n) - (2 * T * S.H - w * 1)
    with pytest.raises(prove.NotCovariant):
        prove.is_zero_at_point([planted], THETA)
    assert not prove.is_zero([planted])  # and the full reduction refutes it
    true = F.dot(n) - (2 * T * S.H - w * n.dot(sp.Matrix([0, 0, 1])))
    assert prove.is_zero([true])


def test_pointwise_reduction_refuses_identities_true_only_in_special_coordinates():
    """a_1 . a_2 = 0 holds only in orthogonal coordinates, z_,1 = 0 only where the tangent plane is
    horizontal: the normalised frame must prove neither (it fixes the tangent plane, not the
    coordinates)."""
    import pytest

    from derivations import generic
    from derivations.conventions import THETA

    S = generic.position()
    assert not prove.is_zero_at_point(
        [S.base[0].dot(S.base[1])], THETA
    )  # a scalar, covariant, not zero
    with pytest.raises(prove.NotCovariant):  # a component in a fixed frame
        prove.is_zero_at_point([sp.diff(S.r[2], THETA[0])], THETA)
    assert prove.is_zero_at_point(
        [S.normal.dot(S.base[0]), S.normal.cross(S.base[0]).cross(S.normal) - S.base[0]], THETA
    )  # covariant and zero: proven


def test_a_check_that_compares_an_expression_with_itself_is_vacuous():
    """Every proof has a refuted twin: a residual that is 0 as written (an expression compared with
    itself, so the check cannot fail) has none, and the claim is vacuous; written as a statement
    eq(lhs, rhs), the twin changes its right side and the same method refutes it."""
    from derivations.claims import eq

    circular = Claim(
        id="c", paper_ref="(0)", section="t", statement="", check=lambda: identity(2 * x / 2 - x)
    )
    assert run_claim(circular).verdict == "vacuous"
    stated = Claim(
        id="s", paper_ref="(0)", section="t", statement="", check=lambda: identity(eq(2 * x / 2, x))
    )
    r = run_claim(stated)
    assert r.verdict == "holds" and r.twin and not r.vacuous
    wrong = Claim(
        id="w", paper_ref="(0)", section="t", statement="", check=lambda: identity(eq(x + 1, x))
    )
    assert run_claim(wrong).verdict == "unproven"


def test_a_check_covering_fewer_cases_than_its_statement_is_unproven():
    """A claim that states four sign pairs (cases=4) and proves two does not hold: the runner counts
    the statements its evidence covered; and each statement has its own twin, so one the method
    cannot refute shows."""
    from derivations.claims import eq

    two = lambda: identity(*[eq(s * x * x, s * x**2) for s in (1, -1)])  # noqa: E731
    r = run_claim(Claim(id="c", paper_ref="(0)", section="t", statement="", check=two, cases=4))
    assert r.verdict == "unproven" and "4 cases" in r.detail
    assert (
        run_claim(
            Claim(id="c", paper_ref="(0)", section="t", statement="", check=two, cases=2)
        ).verdict
        == "holds"
    )
    # the second residual is 0 as written (nothing to perturb), the first is not: the proof is not
    # vacuous
    live = lambda: identity((x + 1) ** 2 - x**2 - 2 * x - 1, 0)  # noqa: E731
    assert (
        run_claim(Claim(id="d", paper_ref="(0)", section="t", statement="", check=live)).verdict
        == "holds"
    )


def test_recorded_forms_show_the_checked_expressions():
    """An erratum's printed and corrected text takes its formula from the expressions its residuals
    were built from (<<0>> is sympy's LaTeX of shows[...][0]): the factor 2 of (3)'s corrected form
    cannot be lost in the text alone; a placeholder with no expression behind it is unproven."""
    from derivations.claims import render

    w = {x: 1}
    good = lambda: erratum(
        (x + 1) ** 2 - x**2 - 1,
        (x + 1) ** 2 - x**2 - 2 * x - 1,
        w,  # noqa: E731
        shows={"printed": [x], "corrected": [2 * x]},
    )
    r = run_claim(
        Claim(
            id="e",
            paper_ref="(0)",
            section="t",
            statement="",
            check=good,
            expected="erratum",
            printed="y = <<0>>",
            corrected="y = <<0>>",
            kind="typesetting",
        )
    )
    assert r.verdict == "erratum" and (r.printed, r.corrected) == ("y = x", "y = 2 x")
    r = run_claim(
        Claim(
            id="e",
            paper_ref="(0)",
            section="t",
            statement="",
            check=good,
            expected="erratum",
            printed="y = <<0>>",
            corrected="y = <<1>>",
            kind="typesetting",
        )
    )
    assert r.verdict == "unproven" and "do not show" in r.detail
    assert render("a = b", None) == "a = b"


def test_an_erratum_names_its_slip_and_the_slip_is_proven():
    """erratum_eq: lhs = printed (false at the witness) against lhs = corrected (proven), and
    printed - corrected = slip proven too, so a printed form that drifts (a term dropped in the
    claim's code) is caught."""
    from derivations.claims import erratum_eq

    lhs = (x + 1) ** 2
    ok = erratum_eq(lhs, x**2 + 4 * x + 1, x**2 + 2 * x + 1, {x: 1}, slip=2 * x, show=False)
    assert ok.verdict == "erratum" and "slip" in ok.detail
    drifted = erratum_eq(lhs, x**2 + 1, x**2 + 2 * x + 1, {x: 1}, slip=2 * x, show=False)
    assert drifted.verdict == "unproven"


def test_a_proof_names_what_it_divides_by_and_an_erratum_witness_must_avoid_it():
    """The denominators a normalisation divides by are the proof's assumptions (they must not
    vanish): recorded on the result; an erratum whose witness makes one of them vanish is outside
    the corrected form's domain."""
    y0 = sp.Symbol("y0", positive=True)
    r = run_claim(
        Claim(
            id="d",
            paper_ref="(0)",
            section="t",
            statement="",
            check=lambda: identity((x**2 - 1) / (x - 1) - x - 1 + 0 * y0),
        )
    )
    assert r.verdict == "holds" and r.divides_by == ["x - 1"]
    bad = erratum(
        x - 2, (x**2 - 1) / (x - 1) - x - 1, {x: 1}
    )  # x = 1: where the identity divides by 0
    assert bad.verdict == "unproven" and "outside the domain" in bad.detail
    assert erratum(x - 2, (x**2 - 1) / (x - 1) - x - 1, {x: 3}).verdict == "erratum"
