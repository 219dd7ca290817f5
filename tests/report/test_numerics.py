"""The generated closed forms in float64 against mpmath at 50 digits, ordinary and near their
singular or cancelling regimes: every error is below 1e-12 relative or within 10 x (condition number
x eps), i.e. the generated arrangement adds no rounding beyond the inputs' own sensitivity."""

import numpy as np

from weingarten import closed_forms as cf
from weingarten.report.numerics import EPS, accuracy


def test_every_closed_form_is_accurate_to_its_conditioning():
    from derivations.export import closed_forms

    recs = accuracy()
    forms = {r["form"] for r in recs}
    assert forms == {f.name for f in closed_forms()}  # every generated form is measured
    for r in recs:
        if r.get("error") is None:
            assert "range" in r.get("note", ""), r  # the true value exceeds float64 (cosh of 1e6)
            continue
        assert r["error"] <= 1e-12 or r["error"] <= 10 * r["condition"] * EPS, r


def test_stable_rearrangements_fix_the_printed_forms():
    """The printed arrangements, evaluated in float64, against the generated ones at the two points
    that showed the loss: a_22 at inputs x 1e6 and r at W = -U, theta2 = 30."""
    import mpmath as mp

    kI, T, S, p, L = 1.2e6, 0.9e6, 1.7e6, 1.1e6, 1.4e6
    kII = -(T * kI + p) / (2 * S * kI + T)
    printed = L / ((2 * S * kII + T) * (kI - kII))
    with mp.workdps(50):
        K, Tm, Sm, Pm, Lm = (mp.mpf(v) for v in (kI, T, S, p, L))
        ref = (
            Lm
            * (2 * Sm * K + Tm) ** 2
            / ((Tm**2 - 2 * Sm * Pm) * (2 * Sm * K**2 + 2 * Tm * K + Pm))
        )
        e_printed = float(abs(printed - ref) / abs(ref))
        e_generated = float(abs(cf.linear_weingarten_a22(kI, T, S, p, L) - ref) / abs(ref))
    assert e_generated < 1e-14 < e_printed, (e_generated, e_printed)
    U, W, t = 1.0, -1.0, 30.0
    printed_r = U * np.cosh(t) + W * np.sinh(t)
    assert (
        abs(cf.radial_radius(t, U, W) - np.exp(-t))
        < 1e-15 * np.exp(-t)
        < abs(printed_r - np.exp(-t))
    )
