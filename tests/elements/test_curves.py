"""Nodes sliding on curves (compas_fd's constrained-on-curve example).  Held to
the exact answer: a node held by one zero-length spring to a fixed point settles at the curve's
point nearest that point (found here by dense sampling of every segment), and Newton's KKT solution
of a net whose rim slides on a closed curve agrees with relax."""

import numpy as np
import pytest

import weingarten as wg


def test_a_bead_on_a_bent_curve_settles_at_the_nearest_point():
    """An L-shaped polyline: the bead starts on the first leg and must pass the corner to reach the
    only point of the curve where the distance to the anchor is stationary (on the second leg)."""
    P = np.array([[0, 0, 0], [2, 0, 0], [2, 2, 0.0]])
    anchor = np.array([2.6, 0.7, 0.4])
    t = np.linspace(0, 1, 200001)[:, None]
    dense = np.concatenate([P[k] + t * (P[k + 1] - P[k]) for k in range(2)])
    exact = dense[np.argmin(np.linalg.norm(dense - anchor, axis=1))]
    net = wg.Net(nodes=[anchor, [0.5, 0, 0]], springs=[[0, 1]], q=1.0).fix(0).slide_on_curve(1, P)
    r = wg.relax(net, tol=1e-12)
    assert r.converged, r.summary()
    assert np.linalg.norm(r.nodes[1] - exact) < 2e-5  # the sampling's resolution is 1e-5 m
    assert (
        np.abs(r.nodes[1] - [2.0, 0.7, 0.0]).max() < 1e-11
    )  # the foot of the perpendicular, exactly
    # the reaction is normal to the curve and balances the spring
    assert np.abs(r.reactions[1] + (anchor - r.nodes[1])).max() < 1e-10


def test_rim_sliding_on_a_closed_curve_relax_agrees_with_newton():
    """A triangulated disk of zero-length springs with a weight load; its rim nodes slide on a
    closed polygon of the rim circle lifted on a saddle (z = 0.3 (x^2 - y^2)): relax and Newton
    reach the same equilibrium."""
    from weingarten.gallery.nets import disk_film

    m = disk_film(5, 1.0)
    net = m.spring_net(1.0)
    rim = m.boundary
    ang = np.arctan2(m.nodes[rim, 1], m.nodes[rim, 0])
    rim = rim[np.argsort(ang)]
    th = np.linspace(0, 2 * np.pi, 97)[:-1]
    curve = np.c_[np.cos(th), np.sin(th), 0.3 * (np.cos(th) ** 2 - np.sin(th) ** 2)]
    from weingarten.elements.curves import nearest_ref

    for i in rim:
        net.nodes[i] = nearest_ref(net.nodes[i], np.concatenate([curve, curve[:1]]))[2]
    net.slide_on_curve(rim[1:], curve, closed=True)
    net.fix(rim[0])  # one rim node held: the net could turn along the curve
    net.loads[:, 2] = -0.01
    r = wg.relax(net, tol=1e-12)
    n = wg.newton(net, tol=1e-12, x0=r.nodes)
    assert r.converged and n.converged, (r.summary(), n.summary())
    assert np.abs(r.nodes - n.nodes).max() < 1e-9
    g = net.groups["curves"].gaps(r.nodes)
    assert g.max() < 1e-12


def test_curve_input_is_checked():
    X = np.zeros((3, 3))
    with pytest.raises(ValueError, match="is 1 m off the curve"):
        wg.Net(nodes=[[0, 1, 0], [0, 0, 0]], springs=[[0, 1]], q=1.0).fix(1).slide_on_curve(
            0, [[0, 0, 0], [1, 0, 0]]
        ).validate()
    with pytest.raises(ValueError, match="zero length"):
        wg.Net(nodes=X).slide_on_curve(0, [[0, 0, 0], [0, 0, 0]])
    net = (
        wg.Net(nodes=[[0.5, 0, 0], [0, 1, 0]], springs=[[0, 1]], q=1.0)
        .fix(1)
        .slide_on_curve(0, [[0, 0, 0], [1, 0, 0]])
    )
    back = wg.Net.from_dict(net.to_dict())
    assert np.allclose(back.curve_points[0], net.curve_points[0]) and back.curve_nodes.tolist() == [
        0
    ]


def test_three_curves_keep_their_nodes_through_json():
    """Each curve keeps its own nodes when more are added (a second curve's nodes once slid on the
    first)."""
    X = np.array([[0.5, 0, 0], [0.2, 0, 0], [0.5, 2, 0], [0.7, 2, 0], [0.5, 4, 0], [0.1, 4, 0]])
    net = wg.Net(nodes=X)
    for k in range(3):
        net.slide_on_curve([2 * k, 2 * k + 1], [[0, 2 * k, 0], [1, 2 * k, 0]])
    assert net.curve_id.tolist() == [0, 0, 1, 1, 2, 2]
    back = wg.Net.from_dict(net.to_dict())
    assert back.curve_nodes.tolist() == net.curve_nodes.tolist() and back.curve_id.tolist() == [
        0,
        0,
        1,
        1,
        2,
        2,
    ]
    assert np.all(net.groups["curves"].gaps(X) == 0)
