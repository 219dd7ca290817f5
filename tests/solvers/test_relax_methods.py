"""relax(method=...): dynamic relaxation, the multilevel solve, the direct solve and Newton
reach one equilibrium (to 1e-9 of the net's size) and each reports the residual relax measures, at
or below tol; the automatic choice by size and features."""

import numpy as np
import pytest

import weingarten as wg
from tests.nets import delaunay, grid
from tests.solvers.test_newton import NETS
from weingarten import scenes
from weingarten.gallery.nets import tube
from weingarten.solvers.direct import laplacian
from weingarten.solvers.krylov import newton_krylov, preconditioner_laplacian
from weingarten.solvers.relax import CONTRAST, MULTILEVEL_FROM, choose_method
from weingarten.system import (
    evaluate,
    forces_ref,
    reference_force,
    residual_floor,
    residual_floor_ceiling,
)


def _size(net):
    return float(np.ptp(net.nodes, axis=0).max())


@pytest.mark.parametrize(
    "make",
    [lambda: grid(41)[0], lambda: delaunay(2000, q_decades=3)[0]],
    ids=["grid", "delaunay-3-decades"],
)
def test_every_method_reaches_the_direct_solve(make):
    net = make()
    exact = wg.solve_linear(net).nodes
    for method in ("dr", "multilevel", "direct", "newton"):
        r = wg.relax(
            net, tol=1e-12, method=method
        )  # (q over 3 decades: at 1e-11 DR's error was 1.7e-9)
        assert r.converged and r.residual <= 1e-12, (method, r.summary())
        assert r.solver == {"dr": "relax"}.get(method, method)
        assert np.abs(r.nodes - exact).max() < 1e-9 * _size(net), method
        f = r.spring_forces
        assert len(f) == len(net.springs) and np.all(np.isfinite(f))


def test_newton_method_on_a_film_is_the_relaxation_s_equilibrium():

    run = scenes.run("catenoid-film", n_around=24)
    r = wg.relax(run.setup.net, tol=1e-11, method="newton")
    assert r.converged and r.solver == "newton"
    assert np.abs(r.nodes - run.result.nodes).max() < 1e-9 * _size(run.setup.net)


def test_the_automatic_choice():
    """From MULTILEVEL_FROM nodes multilevel for springs-only nets of ties, the direct solve for
    struts (a linear net multigrid's CG cannot take); dynamic relaxation below that size."""
    n = int(np.ceil(np.sqrt(MULTILEVEL_FROM))) + 2
    big = grid(n)[0]
    assert choose_method(big) == "multilevel"
    assert choose_method(grid(21)[0]) == "dr"
    assert choose_method(grid(n, q=-1.0)[0]) == "direct"

    assert (
        choose_method(
            scenes.get("catenoid-film").build(scenes.get("catenoid-film").resolve({})).net
        )
        == "dr"
    )
    r = wg.relax(big, tol=1e-10)
    assert r.solver == "multilevel" and r.converged
    assert np.abs(r.nodes - wg.solve_linear(big).nodes).max() < 1e-9 * _size(big)


def test_refusals():
    with pytest.raises(ValueError, match="method must be one of"):
        wg.relax(grid(5)[0], method="cg")

    with pytest.raises(ValueError, match="constraints"):
        evaluate(NETS["bars"](), NETS["bars"]().nodes, 1e-10, "direct", 1, 0.0)
    with pytest.raises(ValueError, match="springs-only"):
        wg.relax(NETS["bars"](), method="multilevel")


def _film_with_cables(n_around=48, every=6):
    """A catenoid film between rings (h/R = 1) with zero-length springs (q = T = 1 N/m) along every
    6th meridian: a film and cable net, its cable nodes keeping their full balance."""

    nl = n_around // 6
    m = tube(n_around, nl, 1.0, 1.0)
    idx = np.arange(n_around * (nl + 1)).reshape(n_around, nl + 1)[::every]
    springs = np.stack([idx[:, :-1].ravel(), idx[:, 1:].ravel()], 1)
    return wg.Net(
        nodes=m.nodes.copy(), triangles=m.triangles, triangle_stress=1.0, springs=springs, q=1.0
    ).fix(m.boundary)


@pytest.mark.parametrize("case", ["catenoid-film", "film-with-cables", "soap-weight"])
def test_newton_krylov_reaches_the_relaxation_s_equilibrium(case):
    """Jacobian-free Newton-Krylov with the multigrid preconditioner: a pure film, a film with
    cables (nodes on the cables in full balance) and a film under its own weight (the T(z) law)
    reach dynamic relaxation's equilibrium to 1e-9 of the size, in few Newton steps (measured 6 to
    10)."""

    if case == "film-with-cables":
        net = _film_with_cables()
    else:
        net = scenes.get(case).build(scenes.get(case).resolve({})).net
    ref = wg.relax(net, tol=1e-12, method="dr")
    r = wg.relax(net, tol=1e-12, method="newton-krylov")
    assert ref.converged and r.converged and r.solver == "newton-krylov", r.summary()
    assert r.iterations <= 15 and r.stats["krylov_iterations"] > 0
    assert np.abs(r.nodes - ref.nodes).max() < 1e-9 * _size(net)


def test_newton_krylov_refusals_and_the_automatic_choice():

    with pytest.raises(ValueError, match="constraint group bars"):
        newton_krylov(NETS["bars"]())
    net = _film_with_cables()
    net.fix([4], "z")  # an interior node of the first meridian
    with pytest.raises(ValueError, match="held in some coordinates but not all"):
        newton_krylov(net)

    m = tube(200, 100, 1.0, 1.0)  # 20,200 nodes: a film from the automatic size
    big = wg.Net(nodes=m.nodes.copy(), triangles=m.triangles, triangle_stress=1.0).fix(m.boundary)
    assert big.n_nodes >= MULTILEVEL_FROM and choose_method(big) == "newton-krylov"
    assert choose_method(NETS["bars"]()) == "dr"


def test_the_preconditioner_is_the_net_s_laplacian():
    """For springs alone it is the q-weighted Laplacian solve_linear factorises (to rounding); a
    film's edges add their mean |T|; the rows sum to zero."""

    net = delaunay(500, q_decades=3)[0]
    assert (
        abs(preconditioner_laplacian(net) - laplacian(net)).max()
        < 1e-12 * abs(laplacian(net)).max()
    )
    L = preconditioner_laplacian(_film_with_cables())
    assert np.abs(np.asarray(L.sum(axis=1)).ravel()).max() < 1e-12 and (L.diagonal() > 0).all()


def test_a_tolerance_out_of_reach_is_said_not_raised():
    """relax(method='multilevel') at a tolerance below rounding returns the state it reached,
    converged False, with the residual in its reason (the multigrid's own tolerance was tightened
    until it could go no further)."""
    r = wg.relax(grid(41)[0], tol=1e-16, method="multilevel")
    assert not r.converged and "above tol 1e-16" in r.reason and r.residual < 1e-12


def test_the_automatic_choice_falls_back_and_knows_its_limits(monkeypatch):
    """(An independent review's findings.)  With the size threshold lowered so that small nets take
    the automatic paths: slides go to dynamic relaxation, and method='direct' on them gives Newton's
    multipliers at the exact state; elastic bars (outside the Krylov preconditioner) go to dynamic
    relaxation; a tolerance the multigrid cannot reach falls back to dynamic relaxation, which
    reaches it."""
    import importlib

    rx = importlib.import_module(
        "weingarten.solvers.relax"
    )  # the module (the package exports the function)
    monkeypatch.setattr(rx, "MULTILEVEL_FROM", 1)
    sl = NETS["slides-plane"]()
    assert rx.choose_method(sl) == "dr"
    rd, rn = wg.relax(sl, tol=1e-12, method="direct"), wg.newton(sl, tol=1e-12)
    assert (
        rd.converged
        and rd.solver == "direct"
        and np.abs(rd.nodes - rn.nodes).max() < 1e-9 * _size(sl)
    )
    assert rx.choose_method(NETS["elastic-bars"]()) == "dr"
    net = delaunay(3000, q_decades=3)[0]
    assert rx.choose_method(net) == "multilevel"
    r = wg.relax(net, tol=1e-13)
    assert r.converged and r.residual <= 1e-13, r.summary()


def test_auto_keeps_the_digits_of_a_net_of_great_contrast():
    """A 41^2 grid whose left half has springs and loads scaled by 1e-12: the residual relative to
    the largest member force says nothing of the weak half, where dynamic relaxation stopped
    'converged' 3.6e-4 m off. relax's automatic choice is the direct solve, which meets an
    independent per-coordinate spsolve to 1e-12 of the sag."""
    from scipy.sparse.linalg import spsolve

    net, _ = grid(41)
    mid = net.nodes[net.springs].mean(axis=1)
    net.q = np.where(mid[:, 0] < 0, 1e-12, 1.0)
    net.loads[:, 2] = np.where(net.nodes[:, 0] < 0, -1e-12, 0.0)
    assert net.q.max() / net.q.min() > CONTRAST and choose_method(net) == "direct"
    r = wg.relax(net)
    L = laplacian(net).tocsc()
    F = np.flatnonzero(~net.fixed[:, 2])
    H = np.flatnonzero(net.fixed[:, 2])
    z = spsolve(L[F][:, F].tocsc(), net.loads[F, 2] - L[F][:, H] @ net.nodes[H, 2])
    assert r.converged and np.abs(r.nodes[F, 2] - z).max() <= 1e-12 * np.abs(z).max()


@pytest.mark.parametrize("method", ["dr", "direct", "newton", "multilevel"])
def test_a_tolerance_below_the_rounding_floor_is_said_to_be_out_of_reach(method):
    """tol = 1e-18 on a springs grid: no method reports it met; each says the tolerance is below
    the floor float64 can show (stats['below_floor']), and that floor bounds the rounding of the
    computed residual, held to the exact residual in rational arithmetic."""
    from fractions import Fraction as Fr

    net, _ = grid(6)
    r = wg.relax(net, tol=1e-18, method=method)
    assert not r.converged and r.stats.get("below_floor") and "rounding floor" in r.reason
    floor = residual_floor(net, r.nodes) * reference_force(net, r.nodes)
    f = forces_ref(net, r.nodes)
    X = r.nodes
    exact = [[Fr(float(net.loads[i, c])) for c in range(3)] for i in range(net.n_nodes)]
    for (a, b), q in zip(net.springs.tolist(), net.q.tolist()):
        for c in range(3):
            t = Fr(q) * (Fr(float(X[b, c])) - Fr(float(X[a, c])))
            exact[a][c] += t
            exact[b][c] -= t
    free = ~net.fixed
    worst = max(abs(Fr(float(f[i, c])) - exact[i][c]) for i, c in zip(*np.nonzero(free)))
    assert worst <= Fr(floor)
    assert residual_floor(net, r.nodes) <= residual_floor_ceiling(net)
    assert wg.relax(net, tol=1e-6, method=method).stats.get("below_floor") is None
