"""Soap films on any mesh: the tangential regularisation of weingarten.elements.tangent
(film nodes move along their normals only; zero-length springs in the tangent planes keep the
triangles sound), held to outside results measured by mesh-independent quantities (area, the
polyhedral neck radius, the volume under a cap), since the nodes slide:

- the catenoid film between two coaxial rings (R = a cosh(h/2a), the larger root; A = pi a (h + a
  sinh(h/a)), the closed forms of claim catenoid-film-area-separation) at h/R = 0.6, 1.0, 1.2, the
  area and the neck radius at the observed order 2 (fitted on log error against log h), every run
  converged at the scene's settings; on a jittered mesh the neck radius at order 2;
- beyond h/R = 1.3255 no catenoid exists: the run reports that the film pinches, never converged;
- the pressurised cap (Laplace: radius 2T/p) on an irregular Delaunay mesh: volume and area at order
  2;
- the inflated, rough bubble that stalls unregularised converges to the sphere of its volume,
  2T/R = p."""

import numpy as np
import pytest
import scipy.sparse as sps

import weingarten as wg
from tests.nets import degenerating_bubble, irregular_disk
from weingarten import scenes
from weingarten.measure import film_area


def _order(h, err):
    return float(np.polyfit(np.log(h), np.log(err), 1)[0])


@pytest.mark.parametrize(
    "h_over_R, n_along, levels",
    [(0.6, 2, (24, 48, 96)), (1.0, 2, (12, 24, 48)), (1.2, 2, (12, 24, 48))],
)
def test_catenoid_film_area_and_neck_at_second_order(h_over_R, n_along, levels):
    area, neck, h = [], [], []
    for k, n in enumerate(levels):
        run = scenes.run("catenoid-film", n_around=n, n_along=n_along * 2**k, h_over_R=h_over_R)
        assert run.result.converged, run.result.summary()
        assert run.ok, run.table()
        c = {x.name: x.value for x in run.checks}
        area.append(c["|A - A_catenoid| / A"])
        neck.append(c["|neck - a| / a"])
        h.append(1.0 / n)
    assert 1.8 < _order(h, area) < 2.4, (area, _order(h, area))
    assert 1.8 < _order(h, neck) < 2.4, (neck, _order(h, neck))


def test_catenoid_film_on_a_jittered_mesh_neck_at_second_order():
    """Nodes moved at random by up to 0.2 of a spacing: the neck radius keeps order 2; the area
    error stays within the scene's O(h^2) bound (its sign changes with the mesh, so its fitted slope
    is not a rate)."""
    neck, h = [], []
    for k, n in enumerate((12, 24, 48, 96)):
        run = scenes.run("catenoid-film", n_around=n, n_along=2 * 2**k, h_over_R=1.2, jitter=0.4)
        assert run.result.converged and run.ok, run.table()
        neck.append({x.name: x.value for x in run.checks}["|neck - a| / a"])
        h.append(1.0 / n)
    assert 1.8 < _order(h, neck) < 2.4, neck


def test_the_fold_separation_matches_mpmath():
    """h/R = 2t/cosh t is largest where t tanh t = 1 (claim catenoid-film-area-separation): at 50
    digits 1.3254868...; catenoid_neck finds the stable root just below it and none just above."""
    import mpmath as mp

    mp.mp.dps = 50
    t = mp.findroot(lambda t: t * mp.tanh(t) - 1, 1.2)
    fold = 2 * t / mp.cosh(t)
    assert abs(fold - mp.mpf("1.3254868")) < 1e-7
    from weingarten.scenes.films import catenoid_neck

    assert catenoid_neck(1.0, float(fold) * (1 - 1e-6)) is not None
    assert catenoid_neck(1.0, float(fold) * (1 + 1e-4)) is None


@pytest.mark.parametrize(
    "h_over_R, n, n_along",
    [
        (1.4, 24, 6),
        (1.4, 48, 12),
        (1.4, 24, 4),
        (1.4, 48, 8),
        (1.4, 96, 16),
        (2.0, 24, 6),
        (2.0, 48, 8),
    ],
)
def test_beyond_the_fold_the_film_pinches(h_over_R, n, n_along):
    """Whether the neck's triangles collapse, its nodes' normals turn over (the film passing through
    itself) or a node loses its normal (a non-finite step), the run stops as diverged and says that
    the film pinches."""
    from weingarten.gallery.nets import tube

    m = tube(n, n_along, 1.0, h_over_R)
    net = wg.Net(nodes=m.nodes, triangles=m.triangles, triangle_stress=1.0).fix(m.boundary)
    r = wg.relax(net, tol=1e-10)
    assert not r.converged
    assert r.reason.startswith("diverged") and "the film pinches" in r.reason, r.reason
    assert np.all(np.isfinite(r.nodes))


def test_pressurised_cap_on_an_irregular_mesh_at_second_order():
    """A disk film (T, p) on a jittered Delaunay mesh, rim fixed at z = 0: the cap of Laplace's
    sphere R = 2T/p through the rim; volume under it pi H^2 (3R - H)/3 and area 2 pi R H (H = R -
    sqrt(R^2 - a^2))."""
    T, p, a = 1.0, 1.0, 1.0
    R = 2 * T / p
    H = R - np.sqrt(R * R - a * a)
    V0, A0 = np.pi * H * H * (3 * R - H) / 3, 2 * np.pi * R * H
    ev, ea, h = [], [], []
    for n in (4, 8, 16):
        X, F, rim = irregular_disk(n, a)
        net = wg.Net(nodes=X, triangles=F, triangle_stress=T, triangle_pressure=p).fix(rim)
        r = wg.relax(net, tol=1e-11)
        assert r.converged and r.film_tangent_nodes == len(X) - len(rim), r.summary()
        Y = r.nodes
        V = (
            np.einsum("ij,ij->i", Y[F[:, 0]], np.cross(Y[F[:, 1]], Y[F[:, 2]])).sum() / 6
        )  # the rim is in z = 0
        ev.append(abs(V / V0 - 1))
        ea.append(abs(film_area(Y, F) / A0 - 1))
        h.append(a / n)
    assert 1.8 < _order(h, ev) < 2.3, ev
    assert 1.8 < _order(h, ea) < 2.3, ea


def test_the_bubble_that_stalls_unregularised_converges_to_its_sphere():
    """degenerating_bubble (icosphere(3), inflated 20-25 % and rough, volume held at the unit
    sphere's polyhedron): with the default regularisation it converges; the nodes sit on a sphere of
    the prescribed volume and the pressure is Laplace's 2T/R to O(h^2) (as weingarten-sphere)."""
    from weingarten.elements.volume import volume_ref

    net = degenerating_bubble()
    r = wg.relax(net, tol=1e-10)
    assert r.converged, r.summary()
    X = r.nodes
    F = net.triangles
    c = X.mean(axis=0)
    rad = np.linalg.norm(X - c, axis=1)
    assert (rad.max() - rad.min()) / rad.mean() < 0.01
    V = volume_ref(X, F)
    R = (3 * V / (4 * np.pi)) ** (1 / 3)
    assert abs(r.pressure - 2.0 / R) / (2.0 / R) < 0.02, (r.pressure, 2 / R)


def test_auto_leaves_nets_with_springs_and_film_edges_alone():
    """Nodes with springs keep their full force balance (their tangential position is part of the
    answer), as do free film edges and compressed films; film_tangent='off' regularises nothing."""
    from weingarten.elements.tangent import film_only_nodes

    X, F, rim = irregular_disk(4)
    net = wg.Net(nodes=X, triangles=F, triangle_stress=1.0, triangle_pressure=0.5).fix(rim)
    assert len(film_only_nodes(net)) == len(X) - len(rim)
    e = np.unique(np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]]]), axis=1), axis=0)
    both = wg.Net(nodes=X, triangles=F, triangle_stress=1.0, springs=e, q=1.0).fix(rim)
    assert len(film_only_nodes(both)) == 0
    free_edge = wg.Net(nodes=X, triangles=F, triangle_stress=1.0).fix(rim[:3])
    assert not set(film_only_nodes(free_edge)) & set(rim.tolist())
    compressed = wg.Net(nodes=X, triangles=F, triangle_stress=-1.0).fix(rim)
    assert len(film_only_nodes(compressed)) == 0
    r = wg.relax(net, tol=1e-10, film_tangent="off", max_iterations=50)
    assert r.film_tangent_nodes == 0
    with pytest.raises(ValueError, match="film_tangent must be"):
        wg.relax(net, film_tangent="on")


def test_auto_leaves_loaded_partly_held_and_compressed_nodes_alone():
    """A node with a load keeps its full balance (the load's tangential part is its own), as does a
    node held in some coordinates (a support sliding on a plane) and a node on triangles whose
    own-weight stress T(z) is compressive where they are; a constant-T film under weight is not
    regularised either (its weight's tangential part has no T(z) to balance it)."""
    from weingarten.elements.tangent import film_only_nodes

    X, F, rim = irregular_disk(4)
    base = lambda **kw: wg.Net(nodes=X.copy(), triangles=F, **kw).fix(rim)  # noqa: E731
    all_inner = set(film_only_nodes(base(triangle_stress=1.0)).tolist())
    loaded = base(triangle_stress=1.0)
    i = sorted(all_inner)[3]
    loaded.loads[i] = [0, 0, -1.0]
    assert i not in film_only_nodes(loaded) and len(film_only_nodes(loaded)) == len(all_inner) - 1
    held = base(triangle_stress=1.0).fix(i, "z")
    assert i not in film_only_nodes(held)
    law = base(
        triangle_weight=1.0, stress_law=wg.StressLaw("own-weight", T0=0.1, w=1.0, z0=1.0)
    )  # T = -0.9 at z = 0
    assert len(film_only_nodes(law)) == 0
    assert len(film_only_nodes(base(triangle_stress=1.0, triangle_weight=0.5))) == 0


def test_pressure_orientation_is_judged_with_the_pressure_sign():
    """A triangle flipped and given the opposite pressure pushes the same way as its neighbours
    (accepted); flipped with the same pressure it is refused by name; with no pressure on it, it is
    not judged."""
    X, F, rim = irregular_disk(4)
    F2 = F.copy()
    F2[5] = F2[5][[0, 2, 1]]
    p = np.full(len(F), 0.5)
    p2 = p.copy()
    p2[5] = -0.5
    wg.Net(nodes=X, triangles=F2, triangle_stress=1.0, triangle_pressure=p2).fix(rim).validate()
    p0 = p.copy()
    p0[5] = 0.0
    wg.Net(nodes=X, triangles=F2, triangle_stress=1.0, triangle_pressure=p0).fix(rim).validate()
    with pytest.raises(ValueError, match="oriented inconsistently"):
        wg.Net(nodes=X, triangles=F2, triangle_stress=1.0, triangle_pressure=p).fix(rim).validate()


# ------------------------------------------------------------------- Newton on the regularised film
def _projected(net):
    """Newton's projected residual of a regularised net, flat (3n,), as a function of the
    positions."""
    from weingarten.system import forces_ref, project

    return lambda X: project(net, X, forces_ref(net, X).reshape(-1))


def test_projected_jacobian_against_differences_and_its_taylor_remainder():
    """tangent_project_jacobian (the derivative of the normal film force plus the tangential
    springs' force, the normals' turning included) against central differences (fd_jacobian,
    colouring by triangles: the residual at a node depends on its 1-ring only) to 1e-7, and the
    Taylor remainder of a random direction falling at order 2, on a catenoid film displaced off its
    equilibrium by 1 % of its size."""
    from weingarten.elements.base import fd_jacobian
    from weingarten.system import forces_ref, jacobian, project

    setup = scenes.get("catenoid-film").build(scenes.get("catenoid-film").resolve({"n_around": 12}))
    net = setup.net.copy().regularise_film()
    X = net.nodes + 1e-2 * np.random.default_rng(0).standard_normal(net.nodes.shape)
    phi = _projected(net)
    _, J, _ = project(net, X, forces_ref(net, X).reshape(-1), jacobian(net, X), None)
    Jfd = fd_jacobian(lambda Y: phi(Y).reshape(-1, 3), X, net.triangles)
    assert abs(J - Jfd).max() < 1e-7 * abs(J).max()
    v = np.random.default_rng(1).standard_normal(X.size)
    hs = np.array([1e-2, 1e-3, 1e-4])
    rem = [np.linalg.norm(phi(X + h * v.reshape(-1, 3)) - phi(X) - h * (J @ v)) for h in hs]
    assert 1.9 < _order(hs, rem) < 2.1, rem


def test_projected_multiplier_columns_against_differences():
    """With a prescribed volume the projected residual is that of f + (dc/dx)^T mu: its derivative
    in mu is project_columns of (dc/dx)^T (at a regularised node the normal part only), exactly (it
    is linear in mu)."""
    from weingarten.system import forces_ref, project

    net = degenerating_bubble().regularise_film()
    X = net.nodes
    vol = net.group("volume")
    GT = vol.constraint_gradient(X).T.tocsr()
    f = forces_ref(net, X).reshape(-1)
    _, _, GTp = project(net, X, f, sps.csr_matrix((X.size, X.size)), GT)
    dmu = 0.37
    diff = (project(net, X, f + GT @ np.full(1, dmu)) - project(net, X, f)) / dmu
    assert np.abs(GTp.toarray()[:, 0] - diff).max() < 1e-12 * np.abs(diff).max()


@pytest.mark.parametrize("linear", ["direct", "krylov"])
def test_newton_reaches_the_relaxation_s_film_equilibrium(linear):
    """Newton on the catenoid film (film_tangent='auto': the same regularised nodes as the
    relaxation) converges quadratically, in a handful of steps, to the relaxation's equilibrium
    (1e-9 of the size); the Krylov steps (GMRES preconditioned by an earlier factorisation) reach it
    with fewer factorisations than steps."""
    run = scenes.run("catenoid-film", n_around=24)
    r = wg.newton(run.setup.net, tol=1e-12, linear=linear)
    assert r.converged and r.iterations <= 8, r.summary()
    assert r.film_tangent_nodes == run.result.film_tangent_nodes > 0
    size = np.ptp(run.setup.net.nodes, axis=0).max()
    assert np.abs(r.nodes - run.result.nodes).max() < 1e-9 * size
    res = r.history["residual"]
    assert (
        res[-2] <= 10 * res[-3] ** 2 and res[-3] <= 10 * res[-4] ** 2
    )  # quadratic (measured: 0.9-1.9 res^2)
    if linear == "krylov":
        assert r.stats["krylov_iterations"] > 0 and r.stats["factorisations"] < r.iterations
    else:
        assert r.stats["factorisations"] == r.iterations
