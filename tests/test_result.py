"""weingarten.result: one Result for every solver, its member fields, stats and deprecation path.

Each solver's Result is checked against something independent of the Result code: the residuals of
the direct solve against the out-of-balance forces of a Laplacian assembled here from the springs,
the reactions against the same forces at the supports.
"""

import inspect
import warnings

import numpy as np
import pytest
import scipy.sparse as sps

import weingarten as wg
from tests.nets import grid
from weingarten.design import form_find_linear_weingarten, goals, optimise, parameters
from weingarten.elements import RESULT_DEFAULTS
from weingarten.gallery.nets import quad_grid
from weingarten.result import MEMBER_FIELDS, Result
from weingarten.solvers.multilevel import solve_multilevel


def _hung():
    """Four springs (q = 1 N/m) from the corners of the unit square to a centre loaded by 1 N."""
    X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0).fix([0, 1, 2, 3])
    net.loads[4] = [0, 0, -1.0]
    return net


def test_every_group_field_is_a_documented_property():
    """An editor and the API site see each element group's field: no __getattr__ forwarding."""
    assert set(MEMBER_FIELDS) == set(RESULT_DEFAULTS)
    assert "__getattr__" not in vars(Result)
    for name in RESULT_DEFAULTS:
        prop = inspect.getattr_static(Result, name)
        assert isinstance(prop, property) and prop.__doc__, name


def test_absent_groups_read_as_their_empty_values():
    r = wg.newton(_hung())
    assert r.spring_forces.round(12).tolist() == [0.75] * 4
    assert r.fold_angles.shape == (0,) and r.bar_forces is None and r.pressure is None
    with pytest.raises(KeyError, match="no element group's Result field"):
        r.member("spring_colour")
    with pytest.raises(AttributeError):
        r.spring_colour  # noqa: B018


@pytest.mark.parametrize("solver", ["linear", "multilevel", "relax", "newton", "newton-krylov"])
def test_every_solver_returns_a_result_with_the_same_residuals(solver):
    """On a 21^2 grid of springs under a load: every solver's Result, its residuals and reactions
    against the out-of-balance force loads - L X of a Laplacian assembled here."""
    net, _ = grid(21)
    run = {
        "linear": lambda: wg.solve_linear(net),
        "multilevel": lambda: solve_multilevel(net, tol=1e-13),
        "relax": lambda: wg.relax(net, method="dr"),
        "newton": lambda: wg.newton(net),
        "newton-krylov": lambda: wg.relax(net, method="newton-krylov"),
    }[solver]
    r = run()
    assert isinstance(r, Result) and r.converged and r.net is not None
    s = net.springs
    n = net.n_nodes
    W = sps.coo_matrix((net.q, (s[:, 0], s[:, 1])), shape=(n, n))
    W = (W + W.T).tocsr()
    L = sps.diags(np.asarray(W.sum(axis=1)).ravel()) - W
    f = net.loads - L @ r.nodes
    held = net.fixed
    assert np.abs(np.where(held, 0.0, f) - r.residuals).max() <= 1e-12 * r.reference_force
    assert np.abs(np.where(held, -f, 0.0) - r.reactions).max() <= 1e-12 * r.reference_force
    worst = np.linalg.norm(np.where(held, 0.0, f), axis=1).max()
    assert abs(r.force_residual - worst / r.reference_force) <= 1e-13
    assert r.spring_lengths.shape == (len(s),)


def test_solver_specific_figures_are_in_stats():
    net, _ = grid(11)
    assert wg.solve_linear(net).stats["factorisations"] == 1
    ml = solve_multilevel(net).stats
    assert ml["levels"] >= 1 and len(ml["cg_iterations"]) == 3 and ml["setup_seconds"] >= 0
    assert set(wg.newton(net).stats) == {"linear_solver", "factorisations", "krylov_iterations"}


def test_direct_solves_still_unpack_with_a_deprecation_warning():
    """solve_linear(net)[0] and X, seconds = solve_multilevel(net) keep working for one release."""
    net, _ = grid(11)
    r = wg.solve_linear(net)
    with pytest.warns(DeprecationWarning, match="no longer a"):
        X, seconds = r
    assert X is r.nodes and seconds == r.seconds
    with pytest.warns(DeprecationWarning):
        assert solve_multilevel(net)[0].shape == (net.n_nodes, 3)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(TypeError, match="is not a tuple"):
            _, _ = wg.newton(net)


def test_slide_reactions_of_the_direct_solve_balance_the_springs():
    """A node sliding on the plane z = 0.5: the direct solve's Result carries the plane's reaction,
    its least-squares multiplier, which balances the spring forces; Newton's agrees."""
    net = wg.Net(
        [[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]],
        springs=[[0, 1], [1, 2]],
        q=[1.0, 1.0],
        loads=[[0, 0, 0], [0, 0, -1], [0, 0, 0]],
    ).fix([0, 2])
    net.slide_on_plane(1, [0, 0, 1], [0, 0, 0.5])
    r = wg.solve_linear(net)
    assert r.converged and r.residual <= 1e-12
    # springs pull node 1 at (1, 0, 0.5) by (0, 0, -0.5) + (0, 0, -0.5), the load by -1: the plane
    # pushes back by +2 N in z
    assert np.abs(r.reactions[1] - [0, 0, 2.0]).max() <= 1e-12
    assert np.abs(wg.newton(net, x0=r.nodes).reactions[1] - r.reactions[1]).max() <= 1e-9


def test_design_and_linear_weingarten_results_extend_result():
    net = _hung()
    net.loads[:4] = 0.0
    res = optimise(
        net,
        parameters.force_densities(groups="shared", lower=0.1),
        goals.target_heights([4], [-0.2]),
    )
    assert isinstance(res, Result) and res.solver == "design" and res.success == res.converged
    assert res.residual <= 1e-9 and abs(res.nodes[4, 2] + 0.2) <= 1e-9
    # the supports carry the 1 N load
    assert abs(res.reactions[:4, 2].sum() - 1.0) <= 1e-9
    m = quad_grid(5, 5)
    lw = form_find_linear_weingarten(m.nodes, m.triangles, m.boundary, T=1.0, S=0.0, p=1.0)
    assert isinstance(lw, Result) and lw.converged and lw.reactions is None
    free = np.ones(len(m.nodes), bool)
    free[m.boundary] = False
    assert np.allclose(
        np.linalg.norm(lw.residuals[free], axis=1),
        np.abs(lw.curvature_residual[free]),
        rtol=0,
        atol=1e-15,
    )
    assert lw.residual == lw.max_residual / lw.reference_force and lw.pressure == 1.0


@pytest.mark.parametrize("method", ["direct", "newton", "dr"])
def test_spring_lengths_and_forces_are_the_springs_of_the_returned_state(method):
    """Every solver's spring_lengths are |x_j - x_i| of its returned nodes and its spring_forces
    q times them (computed here from the nodes)."""
    net, _ = grid(7)
    net.q[:] = np.linspace(0.5, 2.0, len(net.q))
    r = wg.relax(net, method=method, tol=1e-10)
    s = net.springs
    L = np.linalg.norm(r.nodes[s[:, 1]] - r.nodes[s[:, 0]], axis=1)
    assert np.allclose(r.spring_lengths, L, rtol=1e-12, atol=0)
    assert np.allclose(r.spring_forces, net.q * L, rtol=1e-12, atol=0)
