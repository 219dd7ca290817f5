"""The checking machinery itself: it must refuse false identities and mis-stated errata."""
import sympy as sp

from derivations import prove
from derivations.claims import Claim, erratum, identity
from derivations.runner import run_claim
from derivations.conventions import th1, th2

x, y = sp.symbols("x y", real=True)


def test_is_zero_proves_and_refuses():
    assert prove.is_zero((x + y) ** 2 - x ** 2 - 2 * x * y - y ** 2)
    assert prove.is_zero(sp.sqrt(x ** 2 + 1) ** 2 / (x ** 2 + 1) - 1)
    assert not prove.is_zero((x + y) ** 2 - x ** 2 - y ** 2)
    assert not prove.is_zero(sp.sin(x) ** 2 + sp.cos(x) ** 2)  # not 0: it is 1


def test_trig_reduction():
    assert prove.is_zero_trig(sp.sin(x) ** 2 + sp.cos(x) ** 2 - 1, (x,))
    assert not prove.is_zero_trig(sp.sin(x) ** 2 - sp.cos(x) ** 2, (x,))


def test_pointwise_reduction_is_not_vacuous():
    f = sp.Function("x", real=True)(th1, th2)
    # a false 'identity' of derivatives must not vanish at a generic point
    assert not prove.is_zero_at_point([sp.diff(f, th1) - sp.diff(f, th2)], (th1, th2))
    assert prove.is_zero_at_point([sp.diff(f, th1, th2) - sp.diff(f, th2, th1)], (th1, th2))


def test_erratum_requires_printed_to_fail_and_corrected_to_hold():
    assert erratum(x + 1 - x, x - x, {x: 2}).verdict == "erratum"
    assert erratum(x - x, x - x, {x: 2}).verdict == "holds"         # printed is true: not an erratum
    assert erratum(x + 1 - x, x + 1 - x, {x: 2}).verdict == "fails"  # corrected wrong too


def test_mismatch_is_reported():
    c = Claim(id="t", paper_ref="(0)", section="test", statement="1 = 2", check=lambda: identity(sp.Integer(1)))
    r = run_claim(c)
    assert r.verdict == "unproven" and not r.ok


def test_crashing_check_is_a_defect():
    def boom():
        raise RuntimeError("no")
    r = run_claim(Claim(id="t2", paper_ref="(0)", section="test", statement="", check=boom))
    assert r.verdict == "unproven" and "RuntimeError" in r.detail
