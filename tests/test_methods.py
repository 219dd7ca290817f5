"""relax(method=...) (issue 16, section 2): dynamic relaxation, the multilevel solve, the direct solve and Newton
reach one equilibrium (to 1e-9 of the net's size) and each reports the residual relax measures, at or below tol;
the automatic choice by size and features."""
import numpy as np
import pytest

import weingarten as wg
from tests.nets import delaunay, grid
from weingarten.solvers.relax import MULTILEVEL_FROM, choose_method


def _size(net):
    return float(np.ptp(net.nodes, axis=0).max())


@pytest.mark.parametrize("make", [lambda: grid(41)[0], lambda: delaunay(2000, q_decades=3)[0]],
                         ids=["grid", "delaunay-3-decades"])
def test_every_method_reaches_the_direct_solve(make):
    net = make()
    exact = wg.solve_linear(net)[0]
    for method in ("dr", "multilevel", "direct", "newton"):
        r = wg.relax(net, tol=1e-12, method=method)      # (q over 3 decades: at 1e-11 DR's error was 1.7e-9)
        assert r.converged and r.residual <= 1e-12, (method, r.summary())
        assert r.solver == {"dr": "relax"}.get(method, method)
        assert np.abs(r.nodes - exact).max() < 1e-9 * _size(net), method
        f = r.spring_forces
        assert len(f) == len(net.springs) and np.all(np.isfinite(f))


def test_newton_method_on_a_film_is_the_relaxation_s_equilibrium():
    from weingarten import scenes
    run = scenes.run("catenoid-film", n_around=24)
    r = wg.relax(run.setup.net, tol=1e-11, method="newton")
    assert r.converged and r.solver == "newton"
    assert np.abs(r.nodes - run.result.nodes).max() < 1e-9 * _size(run.setup.net)


def test_the_automatic_choice():
    """Multilevel for springs-only nets from MULTILEVEL_FROM nodes, dynamic relaxation below and for anything
    with more than springs and fixed loads (struts, films)."""
    n = int(np.ceil(np.sqrt(MULTILEVEL_FROM))) + 2
    big = grid(n)[0]
    assert choose_method(big) == "multilevel"
    assert choose_method(grid(21)[0]) == "dr"
    assert choose_method(grid(n, q=-1.0)[0]) == "dr"
    from weingarten import scenes
    assert choose_method(scenes.get("catenoid-film").build(scenes.get("catenoid-film").resolve({})).net) == "dr"
    r = wg.relax(big, tol=1e-10)
    assert r.solver == "multilevel" and r.converged
    assert np.abs(r.nodes - wg.solve_linear(big)[0]).max() < 1e-9 * _size(big)


def test_refusals():
    with pytest.raises(ValueError, match="method must be one of"):
        wg.relax(grid(5)[0], method="cg")
    from tests.test_newton import NETS
    from weingarten.solvers.newton import evaluate
    with pytest.raises(ValueError, match="constraints"):
        evaluate(NETS["bars"](), NETS["bars"]().nodes, 1e-10, "direct", 1, 0.0)
    with pytest.raises(ValueError, match="springs-only"):
        wg.relax(NETS["bars"](), method="multilevel")
