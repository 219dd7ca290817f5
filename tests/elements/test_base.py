"""Every element group (weingarten.elements), each on a small example net of its own:

- its Jacobian d f/d x against central finite differences, and by its Taylor remainder
  |f(x + e d) - f(x) - e J d| falling at order 2 over four decades of e;
- a constraint group's gradient dc/dx and Hessian sum mu d2c against finite differences and Taylor
  remainders;
- the generated driver's forces (numba kernels) against the group's numpy reference forces;
- JSON out and back in giving the same fields.

EXAMPLES must hold one builder per registered group: a new group fails here until it brings its
example."""

import numpy as np
import pytest

import weingarten as wg
from tests.nets import icosphere
from weingarten.elements import GROUPS, ORDERED
from weingarten.elements.base import (
    ConstraintGroup,
    ForceGroup,
    ProjectionGroup,
    ReactionGroup,
    Snippets,
)
from weingarten.elements.folds import folds_from_triangles
from weingarten.elements.springs import Springs
from weingarten.solvers.driver import driver, pack
from weingarten.system import KNOWN_KINDS

RNG = np.random.default_rng(2026)


def _springs():
    X = RNG.normal(size=(12, 3))
    s = np.array([[i, (i + k) % 12] for i in range(12) for k in (1, 3)])
    return wg.Net(nodes=X, springs=s, q=RNG.uniform(0.5, 2, len(s)))


def _films(law=False):
    X, F = icosphere(1)
    X = X * (1 + 0.1 * RNG.random((len(X), 1)))
    kw = dict(
        triangle_stress=RNG.uniform(0.5, 1.5, len(F)),
        triangle_weight=RNG.uniform(0, 1, len(F)),
        triangle_pressure=RNG.normal(size=len(F)),
    )
    if law:
        kw.update(
            stress_law=wg.StressLaw("own-weight", T0=1.0, w=0.3, z0=0.1),
            pressure_law=wg.PressureLaw("hydrostatic", p0=0.2, gamma=0.7, z0=-0.2),
        )
    return wg.Net(nodes=X, triangles=F, **kw)


def _folds():
    X, F = icosphere(1)
    X = X * (1 + 0.1 * RNG.random((len(X), 1)))
    fo = folds_from_triangles(F)
    return wg.Net(nodes=X, folds=fo, fold_S=RNG.uniform(0.5, 1.5, len(fo)))


def _cables():
    X = RNG.normal(size=(10, 3))
    c = np.array([[i, i + 1] for i in range(9)])
    return wg.Net(nodes=X, cables=c, cable_tension=RNG.uniform(0.5, 2, len(c)))


def _bars():
    X = RNG.normal(size=(10, 3))
    b = np.array([[i, (i + k) % 10] for i in range(10) for k in (1, 4)])
    L = np.linalg.norm(X[b[:, 1]] - X[b[:, 0]], axis=1)
    return wg.Net(nodes=X, bars=b, bar_length=L * RNG.uniform(0.9, 1.1, len(b)))


def _elastic_bars():
    X = RNG.normal(size=(10, 3))
    b = np.array([[i, (i + k) % 10] for i in range(10) for k in (1, 4)])
    L = np.linalg.norm(X[b[:, 1]] - X[b[:, 0]], axis=1)
    return wg.Net(
        nodes=X,
        elastic_bars=b,
        elastic_length=L * RNG.uniform(0.8, 1.2, len(b)),
        elastic_EA=RNG.uniform(10, 100, len(b)),
    )


def _slides():
    X = RNG.normal(size=(6, 3))
    net = wg.Net(nodes=X)
    net.slide_on_plane(0, [1, 2, 2], X[0])
    net.slide_on_sphere(1, X[1] + [0.3, -0.2, 0.5], np.linalg.norm([0.3, -0.2, 0.5]))
    net.slide_on_line(2, X[2], [1, -1, 0.5])
    net.slide_on_plane(3, [0, 0, 1], X[3]).slide_on_sphere(
        3, X[3] - [0, 0.4, 0.3], 0.5
    )  # two on one node
    return net


def _volume():
    X, F = icosphere(1)
    X = X * (1 + 0.1 * RNG.random((len(X), 1)))
    return wg.Net(nodes=X, triangles=F, triangle_stress=1.0).enclose_volume(target=3.0)


def _curves():
    X = RNG.normal(size=(6, 3))
    P = np.array([[0, 0, 0], [1, 0.2, 0.1], [1.5, 1.0, -0.3], [2.0, 1.2, 0.4]])
    X[1] = P[1] + 0.3 * (P[2] - P[1])
    X[4] = P[0] + 0.6 * (P[1] - P[0])
    return wg.Net(nodes=X).slide_on_curve([1, 4], P)


def _film_tangent():
    X, F = icosphere(1)
    X = X * (1 + 0.1 * RNG.random((len(X), 1)))
    return wg.Net(nodes=X, triangles=F, triangle_stress=1.0).regularise_film(q=0.7)


EXAMPLES = {
    "springs": _springs,
    "films": _films,
    "folds": _folds,
    "cables": _cables,
    "bars": _bars,
    "elastic_bars": _elastic_bars,
    "slides": _slides,
    "volume": _volume,
    "film_tangent": _film_tangent,
    "curves": _curves,
}


def test_every_group_has_an_example():
    assert set(EXAMPLES) == set(GROUPS), "a new element group needs an example net here"


def _groups(forces_only=False):
    """The examples as test parameters; forces_only: the groups with forces of their own (a
    constraint's force is its multiplier's, and its projection kernels are held to their references
    in test_elements_kernels_constraints)."""
    out = []
    for name in GROUPS:
        if issubclass(GROUPS[name], ProjectionGroup) and not forces_only == "json":
            # no forces or Jacobian of its own: test_elements_kernels_constraints holds it to its
            # reference
            continue
        if not (forces_only is True and issubclass(GROUPS[name], ConstraintGroup)):
            out.append(pytest.param(name, EXAMPLES[name], id=name))
    out.append(pytest.param("films", lambda: _films(law=True), id="films-laws"))
    return out


def _fd_jacobian(fun, X, h):
    n3 = X.size
    cols = []
    for a in range(n3):
        d = np.zeros(n3)
        d[a] = h
        cols.append(
            (fun((X.ravel() + d).reshape(-1, 3)) - fun((X.ravel() - d).reshape(-1, 3))).ravel()
            / (2 * h)
        )
    return np.array(cols).T


def _taylor_order(fun, J, X, d):
    """Slope of log |f(x + e d) - f(x) - e J d| against log e over e = 1e-2 .. 1e-5 (four
    decades)."""
    eps = 10.0 ** -np.arange(2, 6)
    f0 = fun(X).ravel()
    rem = [np.linalg.norm(fun(X + e * d).ravel() - f0 - e * (J @ d.ravel())) for e in eps]
    return np.polyfit(np.log(eps), np.log(rem), 1)[0], rem


@pytest.mark.parametrize("name, make", _groups())
def test_jacobian_against_finite_differences_and_taylor_remainder(name, make):
    net = make()
    g = net.groups[name]
    X = net.nodes
    d = RNG.normal(size=X.shape)
    if not isinstance(g, ConstraintGroup):
        J = g.jacobian(X).toarray()
        fd = _fd_jacobian(g.forces_ref, X, 1e-6)
        assert np.abs(J - fd).max() < 1e-6 * max(np.abs(fd).max(), 1.0), np.abs(J - fd).max()
        order, rem = _taylor_order(g.forces_ref, J, X, d)
        if max(rem) > 1e-12 * np.abs(fd).max():  # springs are linear: the remainder is round-off
            assert 1.9 < order < 2.1, (order, rem)
    else:
        c = g.constraint_values
        G = g.constraint_gradient(X).toarray()
        fd = _fd_jacobian(c, X, 1e-6)
        assert np.abs(G - fd).max() < 1e-7 * max(np.abs(fd).max(), 1.0), np.abs(G - fd).max()
        order, rem = _taylor_order(c, G, X, d)
        if max(rem) > 1e-12 * max(
            np.abs(fd).max(), 1.0
        ):  # planes and lines are linear: round-off only
            assert 1.9 < order < 2.1, (order, rem)
        mu = RNG.normal(size=len(c(X)))
        Hm = g.constraint_hessian(X, mu).toarray()
        gmu = lambda Y: g.constraint_gradient(Y).T @ mu  # noqa: E731
        fd2 = _fd_jacobian(gmu, X, 1e-6)
        assert np.abs(Hm - fd2).max() < 1e-6 * max(np.abs(fd2).max(), 1.0), np.abs(Hm - fd2).max()


@pytest.mark.parametrize("name, make", _groups(forces_only=True))
def test_driver_forces_match_numpy_reference(name, make):
    net = make()
    g = net.groups[name]
    drv = driver(net.features)
    x = net.nodes.reshape(-1).copy()
    f = np.zeros_like(x)
    drv.forces(x, f, *pack(net).values())
    ref = g.forces_ref(net.nodes)
    assert np.abs(f.reshape(-1, 3) - ref).max() < 1e-12 * max(np.abs(ref).max(), 1.0)


@pytest.mark.parametrize("name, make", _groups(forces_only="json"))
def test_json_round_trip_keeps_every_field(name, make):
    net = make()
    back = wg.Net.from_dict(net.to_dict())
    g, h = net.groups[name], back.groups[name]
    for field in type(g).fields():
        a, b = getattr(g, field), getattr(h, field)
        if isinstance(a, np.ndarray):
            assert a.shape == b.shape and np.allclose(a, b, rtol=1e-15, atol=0), field
        elif isinstance(a, tuple) and a and isinstance(a[0], np.ndarray):  # the curves' polylines
            assert len(a) == len(b) and all(np.array_equal(u, w) for u, w in zip(a, b)), field
        else:
            assert a == b, field
    assert back.features == net.features


def _stiffness_ratio(net, name, X=None):
    """Largest |eigenvalue| of D^-1/2 J D^-1/2, J = df/dx of group `name` (exact), D = the driver's
    stiffness bound kd per node (masses m = (dt^2/2) kd safety at dt = 1, safety = 1).  Leapfrog
    with these masses is stable while dt^2 lambda_max(M^-1 K) < 4, i.e. while this ratio stays
    below 2."""
    X = net.nodes if X is None else X
    drv = driver(net.features)
    n = len(X)
    m, im, free = np.zeros(n), np.zeros(3 * n), np.ones(3 * n)
    drv.masses(X.ravel().copy(), m, im, free, 1.0, 1.0, *pack(net).values())
    d = 1.0 / np.sqrt(np.repeat(2.0 * m, 3))
    J = net.groups[name].jacobian(X).toarray()
    return np.abs(np.linalg.eigvals(d[:, None] * J * d[None, :])).max()


@pytest.mark.parametrize("name, make", _groups(forces_only=True))
def test_masses_satisfy_the_leapfrog_stability_condition(name, make):
    """The exact Jacobian against the stiffness bound the masses are built from: ratio <= 2 (the
    leapfrog limit). Zero-length springs sit at the limit (lambda_max of q [[I, -I], [-I, I]] is 2q,
    the bound q per node: the relaxation's safety 1.1 is the margin), so a spring bound any lower
    fails here."""
    net = make()
    assert _stiffness_ratio(net, name) <= 2.0 * (1 + 1e-9)


@pytest.mark.parametrize(
    "kw",
    [
        dict(triangle_stress=1.0),
        dict(triangle_stress=-1.0, triangle_pressure=3.0),
        dict(triangle_stress=0.5, triangle_weight=2.0),
    ],
    ids=["T", "T-p", "T-w"],
)
def test_film_stiffness_bound_covers_its_triangle_with_a_margin_of_two(kw):
    """One triangle at a time, ordinary, needle-like and nearly collapsed: lambda_max of the
    triangle's exact Jacobian is at most its bound |T| (l0^2 + l1^2 + l2^2)/(4A) + |p| (l0 + l1 +
    l2)/3 + |w| lmax/2 per node (measured sup 1.001 of it, on needles), half the leapfrog limit: a
    film bound halved fails here."""
    rng = np.random.default_rng(7)
    worst = 0.0
    for k in range(300):
        X = rng.normal(size=(3, 3))
        if k % 3 == 1:  # a needle: the third node close to the first side
            X[2] = X[0] + (X[1] - X[0]) * rng.random() + 1e-3 * rng.normal(size=3)
        elif k % 3 == 2:  # a short side
            X[1] = X[0] + 1e-3 * rng.normal(size=3)
        net = wg.Net(nodes=X, triangles=[[0, 1, 2]], **kw)
        worst = max(worst, _stiffness_ratio(net, "films"))
    assert 0.9 < worst <= 1.01, worst


@pytest.mark.parametrize("name, make", _groups(forces_only=True))
def test_driver_largest_member_force_matches_numpy_reference(name, make):
    """The residual's scale: the driver's max_member_force (numba) against the group's max_force_ref
    (numpy)."""
    net = make()
    drv = driver(net.features)
    got = drv.max_member_force(net.nodes.reshape(-1).copy(), *pack(net).values())
    ref = max(
        net.groups[name].max_force_ref(net.nodes), float(np.linalg.norm(net.loads, axis=1).max())
    )
    assert ref > 0 and abs(got - ref) <= 1e-12 * ref, (got, ref)


#: the leapfrog ratio measured on each example
#: (test_masses_satisfy_the_leapfrog_stability_condition): a bound made twice as conservative halves
#: it, and DR needs sqrt(2) times the iterations
MEASURED_RATIO = {
    "springs": 2.0,
    "films": 0.365,
    "folds": 0.264,
    "cables": 0.988,
    "elastic_bars": 1.384,
}


@pytest.mark.parametrize("name, make", _groups(forces_only=True))
def test_masses_are_not_needlessly_heavy(name, make):
    """The stiffness bound is not wasteful either: the ratio stays within 25 % of the value measured
    when the bounds were last reviewed (a bound doubled, or a term counted twice, drops it by
    half)."""
    net = make()
    assert _stiffness_ratio(net, name) >= 0.75 * MEASURED_RATIO[name]


def test_a_group_lacking_what_its_kind_requires_fails_when_defined():
    """The kinds are base classes with the methods they need: a force group without its Jacobian, a
    constraint group without its gradient, a group with driver code but no snippets are refused when
    the class is defined, naming what is missing."""

    with pytest.raises(
        TypeError, match=r"'no_jacobian' \(NoJacobian, a ForceGroup\) does not implement jacobian"
    ):

        class NoJacobian(ForceGroup):
            NAME = "no_jacobian"

            def forces_ref(self, X):
                return np.zeros((self.n_nodes, 3))

            def max_force_ref(self, X):
                return 0.0

    with pytest.raises(
        TypeError, match="does not implement constraint_gradient, constraint_hessian"
    ):

        class NoGradient(ReactionGroup):
            NAME = "no_gradient"

            def constraint_values(self, X):
                return np.zeros(0)

            def constraint_error(self, X):
                return 0.0

    with pytest.raises(TypeError, match="does not implement pack, snippets"):

        class NoDriver(ForceGroup):
            NAME = "no_driver"
            FEATURES = ("no-driver",)
            forces_ref = jacobian = max_force_ref = lambda self, X: None


def test_every_group_is_of_a_kind_the_solvers_take():

    assert [c.NAME for c in ORDERED] == list(GROUPS)
    assert all(issubclass(c, KNOWN_KINDS) for c in ORDERED)
    assert {c.NAME: c.kind() for c in ORDERED}["volume"] == "ReactionGroup"


def test_a_group_whose_driver_snippets_miss_their_holes_fails_when_defined():
    """The driver's holes keep their contract: a forces line at the wrong indentation is refused
    when the group class is defined, not when a scene's driver is generated."""

    with pytest.raises(
        TypeError, match="'bad_indent': its forces snippet starts at column 8, not 4"
    ):

        class BadIndent(ForceGroup):
            NAME = "bad_indent"
            FEATURES = ("bad-indent",)
            forces_ref = jacobian = max_force_ref = lambda self, X: None

            def pack(self):
                return {}

            @classmethod
            def snippets(cls, features):
                return Snippets(forces=["        spring_forces(x, si, sj, q, f)"])


def test_a_derivative_a_group_has_not_is_refused_by_name():
    """force_derivative with respect to a field the group has no derivative for names the group
    and the field (springs: only q)."""

    g = Springs(2, springs=[[0, 1]], q=1.0)
    with pytest.raises(ValueError, match="'springs' has no derivative with respect to 'bogus'"):
        g.force_derivative(np.eye(2, 3), "bogus")
