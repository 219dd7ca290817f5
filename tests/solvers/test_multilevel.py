"""weingarten.solvers.multilevel: smoothed-aggregation AMG-preconditioned CG
on springs-only nets, held to the direct solve, with iteration counts that stay roughly constant
under refinement (multigrid's h-independence) and refusals."""

import numpy as np
import pytest

import weingarten as wg
from tests.nets import delaunay, grid
from weingarten.solvers.multilevel import solve_multilevel


def _size(net):
    return float(np.ptp(net.nodes, axis=0).max())


@pytest.mark.parametrize(
    "make",
    [lambda: grid(81)[0], lambda: delaunay(3000, q_decades=3)[0]],
    ids=["grid", "delaunay-3-decades"],
)
def test_multilevel_meets_the_direct_solve(make):
    """To tol 1e-12 the positions agree with solve_linear to 1e-9 of the net's size."""
    net = make()
    r = solve_multilevel(net, tol=1e-12)
    X = r.nodes
    assert np.abs(X - wg.solve_linear(net).nodes).max() < 1e-9 * _size(net)
    assert r.stats["relative_residual"] <= 1e-11 and r.stats["levels"] >= 2


@pytest.mark.parametrize("n", [41, 121])
def test_a_residual_tolerance_continues_cg_from_its_state_to_the_direct_solve(n):
    """residual_tol: CG started loose (1e-3 relative) continues from its state, its tolerance
    tightened through the same hierarchy, until relax's measure of the residual (largest node
    residual over the largest member force) is below 1e-12; the positions then agree with
    solve_linear to 1e-10 of the size, and the CG iterations add up over the passes (more than
    one loose pass alone).  Without it the loose pass stops where it is."""
    net = grid(n)[0]
    loose = solve_multilevel(net, tol=1e-3)
    r = solve_multilevel(net, tol=1e-3, residual_tol=1e-12)
    assert r.converged and r.residual <= 1e-12 < loose.residual
    assert max(r.stats["cg_iterations"]) > max(loose.stats["cg_iterations"])
    assert np.abs(r.nodes - wg.solve_linear(net).nodes).max() < 1e-10 * _size(net)
    assert not solve_multilevel(net, tol=1e-3, residual_tol=1e-300).converged


def test_iterations_stay_roughly_constant_under_refinement():
    """Grids 41^2 to 321^2 (64x the nodes): the CG iterations to 1e-10 grow by at most 2x (measured
    11, 11, 12, 12 with our multigrid, 7, 8, 8, 10 with pyamg's; a one-level method's grow like the
    diameter, 8x here)."""
    its = [
        max(solve_multilevel(grid(n)[0], tol=1e-10).stats["cg_iterations"])
        for n in (41, 81, 161, 321)
    ]
    assert max(its) <= 2 * min(its), its


def test_refusals():
    with pytest.raises(ValueError, match="q = -1.0 <= 0"):
        solve_multilevel(grid(11, q=-1.0)[0])
    with pytest.raises(ValueError, match="tol must be positive"):
        solve_multilevel(grid(11)[0], tol=0)
    with pytest.raises(RuntimeError, match=r"coordinate [xyz] stopped after 1 iterations"):
        solve_multilevel(grid(81)[0], tol=1e-14, max_iterations=1)


def test_pyamg_backend_meets_the_same_direct_solve():
    """backend='pyamg' (the comparison): the same positions as solve_linear to 1e-9 of the size."""
    pytest.importorskip(
        "pyamg",
        reason="pyamg is optional (the 'multilevel' and 'test' extras; CI installs it): "
        "only this comparison needs it, our own multigrid is tested above without it",
    )
    net = grid(81)[0]
    r = solve_multilevel(net, tol=1e-12, backend="pyamg")
    assert r.stats["backend"] == "pyamg-sa-cg" and np.abs(
        r.nodes - wg.solve_linear(net).nodes
    ).max() < 1e-9 * _size(net)
