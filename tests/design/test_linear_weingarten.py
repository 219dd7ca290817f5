"""weingarten.design.linear_weingarten (Appendix D): the surface with 2TH + 2SK + p = 0 found
by minimising the relation's residual over the shape, held to the cap of (D4) (cap_radius), to the
sphere's pressure 2T/R - 2S/R^2 (sphere_pressure), to the fold-element relaxation of the
weingarten-patch and weingarten-sphere scenes, and, on a patch without symmetry, to itself refined
(observed order 2) and to the relaxation; its Jacobian against central differences and by its Taylor
remainder; its refusals."""

import numpy as np
import pytest
from scipy.interpolate import CloughTocher2DInterpolator

from weingarten import scenes
from weingarten._generated.closed_forms import linear_weingarten_residual, sphere_pressure
from weingarten.design.linear_weingarten import (
    LinearWeingartenSystem,
    form_find_linear_weingarten,
    linear_weingarten_residuals,
    linear_weingarten_stencils,
)
from weingarten.gallery.design_cases import (
    LINEAR_WEINGARTEN_P,
    LINEAR_WEINGARTEN_S,
    LINEAR_WEINGARTEN_T,
    linear_weingarten_patch,
    linear_weingarten_sphere_study,
    linear_weingarten_study,
)
from weingarten.gallery.nets import equilateral_disk, icosphere
from weingarten.measure import curvature


def _solve(rings, boundary):
    net, m, exact = linear_weingarten_patch(rings, boundary)
    return (
        form_find_linear_weingarten(
            net.nodes,
            m.triangles,
            m.boundary,
            LINEAR_WEINGARTEN_T,
            LINEAR_WEINGARTEN_S,
            LINEAR_WEINGARTEN_P,
        ),
        m,
        exact,
    )


def test_cap_converges_at_second_order():
    """The rim held on the cap of p R^2 - 2TR + 2S = 0: the heights tend to the cap's at order 2
    (measured 5.0e-4, 1.4e-4, 3.7e-5 m at 4, 8, 16 rings), in at most 6 Newton steps, to a residual
    of rounding."""
    hs, errs = [], []
    for r in (4, 8, 16):
        out, m, exact = _solve(r, "cap")
        assert out.iterations <= 6 and out.max_residual < 1e-10 * LINEAR_WEINGARTEN_P
        hs.append(1 / r)
        errs.append(np.abs(out.nodes[:, 2] - exact).max())
    assert 1.8 < scenes.observed_order(hs, errs) < 2.3, errs


def test_residual_is_the_generated_closed_form():
    """linear_weingarten_residuals is (D4)'s linear_weingarten_residual of the fitted H and K, and
    the fit is measure.curvature's (the same quadric, the same 1-ring, the normal given as the
    direction of motion): two
    implementations agree."""
    m = equilateral_disk(6, 1.0)
    X = m.nodes.copy()
    X[:, 2] = 0.3 * X[:, 0] ** 2 - 0.2 * X[:, 0] * X[:, 1] + 0.1 * X[:, 1] ** 3
    free = np.ones(len(X), bool)
    free[m.boundary] = False
    st, w = linear_weingarten_stencils(m.triangles, len(X), free)
    one_ring = w.sum(axis=1) == np.array(
        [len(np.unique(m.triangles[(m.triangles == i).any(axis=1)])) for i in np.flatnonzero(free)]
    )
    r = linear_weingarten_residuals(
        X, m.triangles, free, np.tile([0.0, 0, 1], (len(X), 1)), 1.3, 0.2, 0.7
    )
    c = curvature(X, m.triangles, rings=1, normals=np.tile([0.0, 0, 1], (len(X), 1)))
    ref = np.array(
        [linear_weingarten_residual(H, K, 1.3, 0.2, 0.7) for H, K in zip(c["H"], c["K"])]
    )[free]
    both = one_ring & np.isfinite(ref)
    assert both.sum() > 0.8 * len(both)
    np.testing.assert_allclose(r[both], ref[both], rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("boundary,closed", [("skew", False), ("sphere", True)])
def test_jacobian_against_central_differences_and_taylor(boundary, closed):
    """The complex-step Jacobian against Richardson-extrapolated central differences (to 1e-7
    relative), and the Taylor remainder |r(z + e v) - r(z) - e J v| falling at order 2 over three
    decades of e."""
    if closed:
        m = icosphere(2, 1.0)
        u = m.nodes / np.linalg.norm(m.nodes, axis=1)[:, None]
        X = m.nodes * (1 + 0.05 * (u[:, 0] * u[:, 1] + u[:, 2] ** 2))[:, None]
        s = LinearWeingartenSystem(
            X, m.triangles, np.zeros(len(X), bool), 1.0, 0.05, 1.5, directions=u, volume=4.0
        )
    else:
        net, m, _ = linear_weingarten_patch(6, "skew")
        s = LinearWeingartenSystem(
            net.nodes,
            m.triangles,
            m.boundary,
            LINEAR_WEINGARTEN_T,
            LINEAR_WEINGARTEN_S,
            LINEAR_WEINGARTEN_P,
        )
    rng = np.random.default_rng(3)
    z = s.z0 + 0.02 * rng.standard_normal(len(s.z0))
    J = s.jacobian(z).toarray()
    cols = rng.choice(len(z), 6, replace=False)
    for j in cols:

        def cd(h):
            e = np.zeros(len(z))
            e[j] = h
            return (s.residual(z + e) - s.residual(z - e)) / (2 * h)

        fd = (4 * cd(1e-4) - cd(2e-4)) / 3
        assert np.abs(J[:, j] - fd).max() <= 1e-7 * max(np.abs(fd).max(), 1.0), j
    v = rng.standard_normal(len(z))
    eps = np.logspace(-2, -5, 4)
    rem = [np.abs(s.residual(z + e * v) - s.residual(z) - e * (J @ v)).max() for e in eps]
    slopes = np.diff(np.log(rem)) / np.diff(np.log(eps))
    assert np.all((slopes > 1.8) & (slopes < 2.2)), (rem, slopes)


def test_agrees_with_the_fold_relaxation_on_the_patch_scene():
    """On the weingarten-patch scene (4 and 8 rings) the optimised and the relaxed surfaces differ
    by O(h^2) (measured 3.3e-4 and 8.9e-5 m), both within O(h^2) of the cap, and the residual
    measured the scene's way (2-ring fits) falls at order 2 for both."""
    rows = linear_weingarten_study((4, 8), ("cap",))
    d = [r["difference"] for r in rows]
    assert d[1] < d[0] / 3.3 and d[1] < 0.01 * (1 / 8) ** 2, d
    for name in ("relax", "lw"):
        e = [r[f"{name}_error"] for r in rows]
        res = [r[f"{name}_residual_D4"] for r in rows]
        assert e[1] < e[0] / 3.3 and res[1] < res[0] / 3.3, (name, e, res)
    assert not any(r["relax_regularised"] for r in rows)


def test_skew_patch_converges_at_second_order_and_meets_the_relaxation():
    """Without symmetry (a skewed round plan, a twisted rim): no closed form, so the surface is held
    to itself on a finer net (32 rings) at its nodes, where it converges at order 2 (measured
    7.6e-4, 1.6e-4, 3.7e-5 m), and to the fold relaxation (its nodes regularised along the normals:
    with the full tangential balance it stalls there), whose difference falls at order 2 between 8
    and 16 rings."""
    fine, _, _ = _solve(32, "skew")
    ref = CloughTocher2DInterpolator(fine.nodes[:, :2], fine.nodes[:, 2])
    hs, errs = [], []
    for r in (4, 8, 16):
        out, _, _ = _solve(r, "skew")
        hs.append(1 / r)
        errs.append(float(np.nanmax(np.abs(out.nodes[:, 2] - ref(out.nodes[:, :2])))))
    assert 1.8 < scenes.observed_order(hs, errs) < 2.4, errs
    rows = linear_weingarten_study((8, 16), ("skew",))
    d = [r["difference"] for r in rows]
    assert 1.7 < np.log2(d[0] / d[1]) < 2.3, d
    assert all(
        r["relax_regularised"] and r["relax_full_balance"].startswith("stalled") for r in rows
    )


def test_sphere_pressure_at_second_order_and_the_relaxation():
    """At a prescribed volume the pressure tends to 2T/R - 2S/R^2 at order 2 (measured 8.9e-2,
    2.2e-2, 5.5e-3, 1.4e-3 for 1..4 subdivisions); with one and two subdivisions it meets the
    scene's fold relaxation's pressure (difference 2.7e-2, 7.1e-3: order 2)."""
    rows = linear_weingarten_sphere_study((1, 2, 3, 4), relax_up_to=2)
    e = [r["lw_error"] for r in rows]
    assert 1.9 < scenes.observed_order([r["h"] for r in rows], e) < 2.1, e
    d = [r["difference"] for r in rows[:2]]
    assert d[1] < d[0] / 3.3, d
    R = np.linalg.norm(icosphere(4).nodes, axis=1).mean()
    assert (
        abs(rows[-1]["lw_pressure"] - sphere_pressure(R, 1.0, 0.05))
        < 0.002 * rows[-1]["lw_pressure"]
    )


def test_refusals():
    m = equilateral_disk(4, 1.0)
    X = m.nodes.copy()
    with pytest.raises(ValueError, match="every node is held"):
        form_find_linear_weingarten(X, m.triangles, np.ones(len(X), bool), 1, 0, 1)
    with pytest.raises(ValueError, match="needs a prescribed volume"):
        form_find_linear_weingarten(X, m.triangles, np.zeros(len(X), bool), 1, 0, 1)
    Y = X.copy()
    Y[5, 1] = np.nan
    with pytest.raises(ValueError, match="node 5 has a non-finite"):
        form_find_linear_weingarten(Y, m.triangles, m.boundary, 1, 0, 1)
    d = np.tile([0.0, 0, 1], (len(X), 1))
    free = np.setdiff1d(np.arange(len(X)), m.boundary)
    d[free[0]] = 0
    with pytest.raises(ValueError, match=f"free node {free[0]} has a zero"):
        form_find_linear_weingarten(X, m.triangles, m.boundary, 1, 0, 1, directions=d)
    with pytest.raises(ValueError, match="S = nan"):
        form_find_linear_weingarten(X, m.triangles, m.boundary, 1, np.nan, 1)
    with pytest.raises(ValueError, match="nothing determines the surface"):
        form_find_linear_weingarten(X, m.triangles, m.boundary, 0, 0, 0)
    with pytest.raises(ValueError, match=r"quadric fit at free node \d+ is singular"):
        form_find_linear_weingarten(
            X, m.triangles, m.boundary, 1, 0, 1, directions=np.tile([1.0, 0, 0], (len(X), 1))
        )
    net, mc, _ = linear_weingarten_patch(4, "cap")
    with pytest.raises(
        RuntimeError, match=r"not converged after 1 Newton iterations: .* at node \d+"
    ):
        form_find_linear_weingarten(
            net.nodes,
            mc.triangles,
            mc.boundary,
            LINEAR_WEINGARTEN_T,
            LINEAR_WEINGARTEN_S,
            LINEAR_WEINGARTEN_P,
            max_iterations=1,
        )
    steps = form_find_linear_weingarten(
        net.nodes,
        mc.triangles,
        mc.boundary,
        LINEAR_WEINGARTEN_T,
        LINEAR_WEINGARTEN_S,
        LINEAR_WEINGARTEN_P,
    ).iterations
    last = form_find_linear_weingarten(
        net.nodes,
        mc.triangles,
        mc.boundary,
        LINEAR_WEINGARTEN_T,
        LINEAR_WEINGARTEN_S,
        LINEAR_WEINGARTEN_P,
        max_iterations=steps,
    )
    assert last.message == "converged"  # converging on the last step allowed is converging
