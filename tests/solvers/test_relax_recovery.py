"""relax recovers from a film's transient: flat-started minimal surfaces converge by default.

A soap film started flat inside a curved frame folds over for a moment near the frame, and the
film's watch used to stop the run with a verdict that no equilibrium spans the frame. The
closed-form minimal surfaces below (Scherk's, z = ln(cos y / cos x), and the helicoid,
z = c atan2(y, x)) do span their frames; relax must reach them from the flat start, at the
discretisation's second order.
"""

import numpy as np
import pytest

import weingarten as wg
from weingarten.io import meshes
from weingarten.solvers.relax import RESTARTS


def _flat_start(n, box, surface):
    """A grid of n x n quads over box = (x0, x1, y0, y1), flat (z = 0) inside, the frame on the
    surface; a pure soap film (T = 1 N/m, no springs) held on the frame."""
    x0, x1, y0, y1 = box
    gx, gy = np.linspace(x0, x1, n + 1), np.linspace(y0, y1, n + 1)
    V = np.array([[x, y, 0.0] for x in gx for y in gy])
    k = n + 1
    F = np.array(
        [
            [i * k + j, (i + 1) * k + j, (i + 1) * k + j + 1, i * k + j + 1]
            for i in range(n)
            for j in range(n)
        ]
    )
    b = meshes.boundary(F)
    V[b, 2] = surface(V[b, 0], V[b, 1])
    return wg.Net.from_mesh(V, F, springs="none", film=1.0).fix(b)


MINIMAL = {
    "scherk": (lambda x, y: np.log(np.cos(y) / np.cos(x)), (-1.2, 1.2, -1.2, 1.2)),
    "helicoid": (lambda x, y: 0.3 * np.arctan2(y, x), (0.5, 1.5, 0.2, 1.2)),
}


@pytest.mark.parametrize("name", sorted(MINIMAL))
def test_flat_started_minimal_surfaces_converge_at_second_order(name):
    """n = 16, 32, 64 from a flat start: converged by default, and the largest height error against
    the closed form falls at the observed order 2 (measured 1.83e-3, 4.71e-4, 1.21e-4 on Scherk's;
    1.10e-4, 2.82e-5, 7.52e-6 on the helicoid). The finer two needed a restart."""
    surface, box = MINIMAL[name]
    errors, restarted = [], []
    for n in (16, 32, 64):
        r = wg.relax(_flat_start(n, box, surface))
        assert r.converged, r.reason
        X = r.nodes
        errors.append(float(np.abs(X[:, 2] - surface(X[:, 0], X[:, 1])).max()))
        restarted.append(len(r.stats.get("recovered", [])) > 1)
    order = -np.polyfit(np.log([16, 32, 64]), np.log(errors), 1)[0]
    assert 1.8 < order < 2.2, (order, errors)
    assert any(restarted), "the flat starts no longer exercise the recovery: choose harder frames"


def test_the_flat_saddle_film_converges_to_a_stable_equilibrium_newton_agrees_with():
    """The case of the report: a film on the saddle frame z = (x^2 - y^2)/2, started flat, n = 64.
    It stopped 'diverged: the film pinches ... no equilibrium surface spans these supports'; relax
    now restarts from the state reached and converges, and Newton from that state stays there and
    finds it stable (its certificate: the inertia of its stiffness)."""
    net = _flat_start(64, (-1, 1, -1, 1), lambda x, y: 0.5 * (x**2 - y**2))
    r = wg.relax(net)
    assert r.converged and r.stats["recovered"][0].startswith("diverged: the film pinches")
    rn = wg.newton(net, x0=r.nodes)
    assert rn.converged and rn.iterations <= 3 and rn.stable
    assert np.abs(rn.nodes[:, 2] - r.nodes[:, 2]).max() < 1e-6


def test_a_film_that_cannot_recover_says_what_was_tried_and_claims_no_nonexistence():
    """Beyond h/R = 1.3255 no catenoid spans the rings (the scene says so from its closed form);
    the relaxation itself only reports that the film pinches, what it tried, and that it found no
    equilibrium from this start -- never that none exists."""
    from weingarten.gallery.nets import tube

    m = tube(24, 6, 1.0, 1.4)
    net = wg.Net(nodes=m.nodes, triangles=m.triangles, triangle_stress=1.0).fix(m.boundary)
    r = wg.relax(net)
    assert not r.converged and "the film pinches" in r.reason
    assert "no equilibrium found from this start" in r.reason
    assert "exist" not in r.reason and "spans" not in r.reason
    assert r.reason.count("restarted from the state") <= RESTARTS
    assert "Newton" in r.reason  # method='auto' tries Newton after the restarts
    rd = wg.relax(net, method="dr")
    assert not rd.converged and "Newton" not in rd.reason  # 'dr' asked for relaxation only
