"""Newton's method (weingarten.solvers.newton) over every element group, against dynamic relaxation:
each net holds one group (with springs to hold it where needed) and one holds all of them; both
solvers go to 1e-12 and must agree to 1e-9 of the net's size.  Newton refuses a group it cannot
handle, naming it."""

import numpy as np
import pytest

import weingarten as wg
from tests.nets import icosphere
from weingarten.elements.base import Group
from weingarten.elements.folds import folds_from_triangles
from weingarten.gallery.nets import quad_grid


def size(net):
    return np.ptp(net.nodes, axis=0).max()


def _grid(n=9, saddle=True):
    m = quad_grid(n, n)
    X = m.nodes.copy()
    if saddle:
        X[m.boundary, 2] = 0.3 * (X[m.boundary, 0] ** 2 - X[m.boundary, 1] ** 2)
    tri = np.concatenate([m.quads[:, [0, 1, 2]], m.quads[:, [0, 2, 3]]])
    return m, X, tri


def cables_net():
    """Springs with a constant-tension cable along one edge, the other edges fixed."""
    m, X, _ = _grid()
    top = np.flatnonzero(np.isclose(X[:, 1], 1.0))
    top = top[np.argsort(X[top, 0])]
    cab = np.stack([top[:-1], top[1:]], 1)
    net = wg.Net(nodes=X, springs=m.edges, q=1.0, cables=cab, cable_tension=0.8)
    edge = np.setdiff1d(m.boundary, top[1:-1])
    return net.fix(edge).fix(top[1:-1], "z")


def bars_net():
    """A hanging chain of bars of fixed length between two supports (x held: the plane of the
    chain)."""
    m = 24
    L0 = 1.0 / m
    y = np.linspace(0, 0.8, m + 1)
    X = np.stack(
        [np.zeros(m + 1), y, -0.5 * y * (0.8 - y)], 1
    )  # started sagging: Newton's linearised
    # constraints of a straight chain shorter than its links have no solution (a singular KKT
    # matrix)
    loads = np.zeros((m + 1, 3))
    loads[1:-1, 2] = -L0
    net = wg.Net(
        nodes=X, bars=np.stack([np.arange(m), np.arange(1, m + 1)], 1), bar_length=L0, loads=loads
    )
    return net.fix([0, m]).fix(np.arange(m + 1), "x")


def elastic_net():
    """A pin-jointed two-layer space truss of elastic bars under vertical loads, its top rim
    held."""
    return space_truss(4, EA=50.0, P=0.5)


def space_truss(n, EA, P):
    top = quad_grid(n, n)
    g = np.linspace(-1, 1, n)
    c = 0.5 * (g[:-1] + g[1:])
    BX, BY = np.meshgrid(c, c, indexing="ij")
    bottom = np.stack([BX.ravel(), BY.ravel(), np.full(BX.size, -0.5)], 1)
    X = np.concatenate([top.nodes, bottom])
    nt = len(top.nodes)
    tid = np.arange(nt).reshape(n, n)
    bid = nt + np.arange((n - 1) ** 2).reshape(n - 1, n - 1)
    bars = [top.edges]
    bars.append(
        np.concatenate(
            [
                np.stack([bid[:-1].ravel(), bid[1:].ravel()], 1),
                np.stack([bid[:, :-1].ravel(), bid[:, 1:].ravel()], 1),
            ]
        )
    )
    for di in (0, 1):
        for dj in (0, 1):
            bars.append(np.stack([bid.ravel(), tid[di : n - 1 + di, dj : n - 1 + dj].ravel()], 1))
    bars = np.concatenate(bars)
    L0 = np.linalg.norm(X[bars[:, 1]] - X[bars[:, 0]], axis=1)
    loads = np.zeros_like(X)
    inner = np.setdiff1d(np.arange(nt), top.boundary)
    loads[inner, 2] = -P
    net = wg.Net(nodes=X, elastic_bars=bars, elastic_length=L0, elastic_EA=EA, loads=loads)
    return net.fix(top.boundary)


def plane_slides_net():
    """Springs whose right edge slides on an inclined plane (Figure 16's principle)."""
    m, X, _ = _grid()
    right = np.flatnonzero(np.isclose(X[:, 0], 1.0) & (np.abs(X[:, 1]) < 1.0 - 1e-9))
    X[right, 2] = 0.0
    net = wg.Net(nodes=X, springs=m.edges, q=1.0)
    net.fix(np.setdiff1d(m.boundary, right))
    return net.slide_on_plane(right, [1.0, 0.0, 0.4], [1.0, 0.0, 0.0])


def line_slides_net():
    """Springs whose right edge slides along a straight line."""
    m, X, _ = _grid()
    right = np.flatnonzero(np.isclose(X[:, 0], 1.0) & (np.abs(X[:, 1]) < 1.0 - 1e-9))
    X[right, 2] = 0.2 * X[right, 1]
    net = wg.Net(nodes=X, springs=m.edges, q=1.0)
    net.fix(np.setdiff1d(m.boundary, right))
    return net.slide_on_line(right, [1.0, 0.0, 0.0], [0.0, 1.0, 0.2])


def sphere_slides_net():
    """A spring net whose rim slides on a sphere, four rim nodes held."""
    m, X, _ = _grid(saddle=False)
    R = 2.0
    X[:, 2] = np.sqrt(R * R - X[:, 0] ** 2 - X[:, 1] ** 2) - R  # on the sphere about (0, 0, -R)
    X[:, 2] += 0.1 * (1 - X[:, 0] ** 2) * (1 - X[:, 1] ** 2)  # interior lifted off it
    corners = np.flatnonzero((np.abs(X[:, 0]) > 0.999) & (np.abs(X[:, 1]) > 0.999))
    rim = np.setdiff1d(m.boundary, corners)
    net = wg.Net(nodes=X, springs=m.edges, q=1.0).fix(corners)
    net.fix(np.flatnonzero((np.abs(X[:, 0]) < 1e-9) & (np.abs(X[:, 1]) < 1e-9)), "xy")
    return net.slide_on_sphere(rim, [0.0, 0.0, -R], R)


def volume_net():
    """A closed net of springs and a film enclosing a prescribed volume: the pressure is the
    multiplier."""
    X, F = icosphere(2)
    e = np.unique(
        np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1), axis=0
    )
    net = wg.Net(
        nodes=X * (1 + 0.05 * np.sin(3 * X[:, [0]])),
        springs=e,
        q=1.0,
        triangles=F,
        triangle_stress=0.02,
    )
    net.enclose_volume(target=3.5)
    held = [int(np.argmax(X[:, 2])), int(np.argmin(X[:, 2])), int(np.argmax(X[:, 0]))]
    return net.fix(held)


def folds_net():
    """Springs with folds S theta over a triangulated saddle, and a pressure."""
    m, X, tri = _grid()
    fo = folds_from_triangles(tri)
    net = wg.Net(
        nodes=X,
        springs=m.edges,
        q=1.0,
        triangles=tri,
        triangle_pressure=0.05,
        folds=fo,
        fold_S=0.02,
    )
    return net.fix(m.boundary)


def everything_net():
    """Springs, films under own weight and pressure, folds, a cable edge, bars, elastic bars, plane
    and line slides and nodal loads on one net."""
    m, X, tri = _grid(11)
    top = np.flatnonzero(np.isclose(X[:, 1], 1.0))
    top = top[np.argsort(X[top, 0])]
    right = np.flatnonzero(np.isclose(X[:, 0], 1.0) & (np.abs(X[:, 1]) < 1.0 - 1e-9))
    left = np.flatnonzero(np.isclose(X[:, 0], -1.0) & (np.abs(X[:, 1]) < 1.0 - 1e-9))
    X[right, 2] = 0.0
    X[left, 2] = 0.2 * X[left, 1]
    inner = np.flatnonzero(np.all(np.abs(X[:, :2]) < 0.75, axis=1))
    pairs = np.array([[inner[0], inner[-1]], [inner[3], inner[-4]]])
    Lb = 0.98 * np.linalg.norm(X[pairs[:, 1]] - X[pairs[:, 0]], axis=1)
    diag = m.quads[::7][:, [0, 2]]
    Le = np.linalg.norm(X[diag[:, 1]] - X[diag[:, 0]], axis=1)
    loads = np.zeros_like(X)
    loads[inner[::5], 2] = -0.02
    net = wg.Net(
        nodes=X,
        springs=m.edges,
        q=1.0,
        triangles=tri,
        triangle_stress=0.05,
        triangle_weight=0.03,
        triangle_pressure=0.02,
        folds=folds_from_triangles(tri),
        fold_S=0.01,
        cables=np.stack([top[:-1], top[1:]], 1),
        cable_tension=0.4,
        bars=pairs,
        bar_length=Lb,
        elastic_bars=diag,
        elastic_length=Le,
        elastic_EA=5.0,
        loads=loads,
    )
    bottom = np.flatnonzero(np.isclose(X[:, 1], -1.0))
    net.fix(bottom).fix(top[[0, -1]]).fix(top[1:-1], "z")
    net.slide_on_plane(right, [1.0, 0.0, 0.3], [1.0, 0.0, 0.0])
    return net.slide_on_line(left, [-1.0, 0.0, 0.0], [0.0, 1.0, 0.2])


NETS = {
    "cables": cables_net,
    "bars": bars_net,
    "elastic-bars": elastic_net,
    "slides-plane": plane_slides_net,
    "slides-line": line_slides_net,
    "slides-sphere": sphere_slides_net,
    "volume": volume_net,
    "folds": folds_net,
    "everything": everything_net,
}


@pytest.mark.parametrize("name", list(NETS))
def test_newton_matches_relax_on_every_group(name):
    net = NETS[name]()
    r = wg.relax(net, tol=1e-12)
    rn = wg.newton(net, tol=1e-12)
    assert r.converged and rn.converged, (r.summary(), rn.summary())
    assert np.abs(r.nodes - rn.nodes).max() < 1e-9 * size(net), np.abs(r.nodes - rn.nodes).max()
    assert np.abs(r.nodes - net.nodes).max() > 1e-3 * size(net)  # the net really moved
    for key in ("bar_forces", "pressure", "elastic_bar_forces", "spring_forces"):
        a, b = getattr(r, key), getattr(rn, key)
        if a is not None and np.size(a):
            assert np.allclose(a, b, rtol=1e-7, atol=1e-9 * r.reference_force), key
    if name == "everything":
        assert set(net.features) >= {
            "springs",
            "triangle-stress",
            "weight",
            "pressure",
            "folds",
            "cables",
            "bars",
            "elastic-bars",
            "slide",
            "loads",
        }


def test_newton_reactions_balance_the_loads():
    net = everything_net()
    rn = wg.newton(net, tol=1e-12)
    # every external force: loads, weight, pressure -- all in the members' total; supports and
    # slides balance it
    total = rn.reactions.sum(axis=0) + rn.residuals.sum(axis=0)
    f_ext = net.loads.sum(axis=0)
    films = net.group("films")
    X = rn.nodes
    from weingarten.elements.films import triangle_forces_ref

    ext = triangle_forces_ref(
        X, films.triangles, 0.0, films.triangle_weight, films.pressure(X)
    ).sum(axis=0)
    assert np.abs(total + f_ext + ext).max() < 1e-9 * rn.reference_force * net.n_nodes


class _Opaque(Group):
    """A group that brings driver code but no reference forces or Jacobian."""

    NAME = "opaque"
    LABEL = "opaque element"
    INDEX = ("opaque", 2)
    FEATURES = ()


def test_newton_refuses_a_group_it_cannot_handle():
    net = cables_net()
    net.groups["opaque"] = _Opaque(net.n_nodes, opaque=[[0, 1]])
    with pytest.raises(
        ValueError, match="newton: the element group 'opaque' supplies no reference forces"
    ):
        wg.newton(net)


def test_newton_and_relax_share_one_residual_scale_with_oblique_loads():
    """The largest member force counts a nodal load by its length (per node), in both solvers."""
    net = cables_net()
    net.loads[40] = [0.3, -0.4, 0.5]
    r, rn = wg.relax(net, tol=1e-12), wg.newton(net, tol=1e-12)
    assert r.converged and rn.converged
    assert np.isclose(r.reference_force, rn.reference_force, rtol=1e-9)


@pytest.mark.parametrize("name", ["cables", "volume", "everything"])
def test_newton_stops_on_the_residual_it_reports(name):
    """The stopping test and the result measure one residual: the history's last value is the
    returned residual (recomputed in _result from the group references), at most tol, and equal to
    the per-node maximum computed here."""

    net = NETS[name]()
    rn = wg.newton(net, tol=1e-11)
    assert rn.converged, rn.summary()
    assert (
        np.isclose(rn.history["residual"][-1], rn.residual, rtol=1e-6, atol=1e-15)
        and rn.residual <= 1e-11
    )
    node = np.linalg.norm(rn.residuals, axis=1).max() / rn.reference_force
    assert np.isclose(node, rn.force_residual, rtol=1e-12)


def test_newton_load_steps_solve_each_fraction_of_the_load():
    """load_steps = 4 ramps the load through 1/4, 1/2, 3/4 (each solved) to the full load; the
    answer is the same as in one step."""
    net = NETS["everything"]()
    r1 = wg.newton(net, tol=1e-11)
    r4 = wg.newton(net, tol=1e-11, load_steps=4)
    assert r1.converged and r4.converged
    assert np.allclose(r4.history["load_fractions"], [0.25, 0.5, 0.75, 1.0])
    assert np.abs(r1.nodes - r4.nodes).max() < 1e-9 * size(net)


def test_newton_iteration_cap_is_exact():
    """max_iterations = k takes exactly k Newton steps and then stops, saying so (a run that needs
    more)."""
    net = NETS["everything"]()
    full = wg.newton(net, tol=1e-12)
    assert full.converged and full.iterations > 2
    r = wg.newton(net, tol=1e-12, max_iterations=2)
    assert not r.converged and r.iterations == 2 and r.reason == "iteration cap", (
        r.iterations,
        r.reason,
    )


def test_newton_line_search_tries_every_halving_before_it_gives_up():
    """At round-off (tol = 0, started on the solution) no step reduces the merit any more: Newton
    stops saying the line search failed after trying the step at 1, 1/2, ..., 2^-19 under each of
    the 7 regularisations."""
    from weingarten.solvers.newton import HALVINGS, REGULARISATIONS

    net = NETS["cables"]()
    r = wg.newton(net, tol=1e-12)
    stuck = wg.newton(net, tol=0.0, x0=r.nodes, max_iterations=200)
    assert (HALVINGS, len(REGULARISATIONS)) == (20, 7)
    assert not stuck.converged and stuck.reason.startswith("line search failed"), stuck.reason
    assert "(140 trial steps: 7 regularisations x 20 halvings)" in stuck.reason
    assert np.abs(stuck.nodes - r.nodes).max() < 1e-9 * size(net)  # and it kept the solution


def test_newton_start_multipliers_are_the_same_least_squares_either_way(monkeypatch):
    """The multipliers that best balance the start, min ||f_F + G_F^T mu||, come from the normal
    equations (splu) or, where those cannot be factored, from lsqr: forced down the second path
    here, the first residual is the same."""
    import importlib

    nw = importlib.import_module(
        "weingarten.solvers.newton"
    )  # the module (the package exports the function)
    net = NETS["volume"]()
    r1 = wg.newton(net, tol=1e-11)
    real, calls = nw.splu, []

    def failing_once(A):
        calls.append(A.shape)
        if len(calls) == 1:
            raise RuntimeError("Factor is exactly singular")
        return real(A)

    monkeypatch.setattr(nw, "splu", failing_once)
    r2 = wg.newton(net, tol=1e-11)
    assert len(calls) > 1 and r1.converged and r2.converged
    assert np.isclose(r2.history["residual"][0], r1.history["residual"][0], rtol=1e-6)
    assert np.abs(r1.nodes - r2.nodes).max() < 1e-9 * size(net)
