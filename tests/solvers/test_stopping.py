"""A stop that always tells the truth: the outcome does not depend on the chunk size, a run
that stops short returns its best state with that state's residual (constraint error included), slow
but steady progress is not a stall, advice is given only where it is right, and a divergence says
what broke. Through the library and the CLI."""

import json
import subprocess
import sys

import numpy as np
import pytest

import weingarten as wg
from tests.nets import disk_film, grid, icosphere
from weingarten.solvers.stopping import Chunk, Monitor, StopPolicy
from weingarten.system import forces_ref


def chain(m=200, span=0.8, P=None):
    """m equal links of total length 1 m between supports at equal height, span `span` m, under
    loads P at the interior nodes (default L0 N each); and its exact discrete catenary: the
    horizontal tension H (N) and the node heights, from sum_k L0 H / sqrt(H^2 + V_k^2) = span
    (brentq at 1e-15)."""
    from scipy.optimize import brentq

    L0 = 1.0 / m
    P = L0 if P is None else P
    V = P * (m - 1) / 2 - np.arange(m) * P
    H = brentq(
        lambda H: (L0 * H / np.sqrt(H * H + V * V)).sum() - span,
        1e-12,
        1e6 * P * m,
        xtol=1e-15,
        rtol=1e-15,
    )
    z = np.concatenate([[0.0], np.cumsum(-L0 * V / np.sqrt(H * H + V * V))])
    X = np.stack([np.zeros(m + 1), np.linspace(0, span, m + 1), np.zeros(m + 1)], 1)
    loads = np.zeros((m + 1, 3))
    loads[1:-1, 2] = -P
    net = wg.Net(
        nodes=X, bars=np.stack([np.arange(m), np.arange(1, m + 1)], 1), bar_length=L0, loads=loads
    )
    return net.fix([0, m]).fix(np.arange(m + 1), "x"), H, z


def horizontal_tension(r, net):
    b = net.bars
    return np.abs(r.nodes[b[:, 1], 1] - r.nodes[b[:, 0], 1]) / net.bar_length * r.bar_forces


# --------------------------------------------------------------------------------------- chunk size
def test_chain_of_200_links_converges_at_every_chunk_size():
    """Found on an outside case: with a multiplier update on a chunk's last iteration the jump it
    causes was compared with the residual before it and called a million-fold blow-up (chunk=1 puts
    every update there)."""
    net, H, z = chain()
    runs = {c: wg.relax(net, tol=1e-11, chunk=c) for c in (1, 7, 255, 256, 1000)}
    for c, r in runs.items():
        assert r.converged, (c, r.summary())
        assert np.abs(horizontal_tension(r, net) - H).max() < 1e-8 * H, c
        assert np.abs(r.nodes[:, 2] - z).max() < 1e-9, c
        assert np.abs(r.nodes - runs[256].nodes).max() < 1e-12, c
    assert len({r.iterations for r in runs.values()}) == 1, {
        c: r.iterations for c, r in runs.items()
    }


def _cap_film():
    nodes, tri, boundary = disk_film(6)
    net = wg.Net(nodes=nodes, triangles=tri, triangle_stress=1.0, triangle_pressure=0.8).fix(
        boundary
    )
    net.nodes[:, 2] += 0.05 * (1 - np.linalg.norm(nodes[:, :2], axis=1) ** 2)
    return net


@pytest.mark.parametrize(
    "make", [lambda: grid(20)[0], _cap_film], ids=["springs", "pressurised-film"]
)
def test_other_nets_reach_the_same_equilibrium_at_every_chunk_size(make):
    net = make()
    runs = [wg.relax(net, tol=1e-11, chunk=c) for c in (1, 64, 256)]
    assert all(r.converged for r in runs), [r.summary() for r in runs]
    size = np.ptp(net.nodes, axis=0).max()
    assert max(np.abs(r.nodes - runs[-1].nodes).max() for r in runs) < 1e-9 * size


def test_cli_chain_converges_with_chunk_one(tmp_path):
    net, H, z = chain(60)
    src = net.to_json(tmp_path / "chain.json")
    out = tmp_path / "out.json"
    p = subprocess.run(
        [
            sys.executable,
            "-m",
            "weingarten.cli",
            "relax",
            "--net",
            str(src),
            "--out",
            str(out),
            "--chunk",
            "1",
            "--tol",
            "1e-11",
        ],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 0, p.stderr
    d = json.loads(out.read_text())
    assert d["converged"] and np.abs(np.array(d["nodes"])[:, 2] - z).max() < 1e-9


# ----------------------------------------------------------------------------------- the best state
def test_a_capped_run_returns_its_best_state_and_that_states_residual():
    net, _ = grid(30)
    r = wg.relax(net, tol=1e-12, max_iterations=100)
    assert not r.converged and "iteration cap 100" in r.reason
    assert r.best_iteration is not None and r.final_nodes is not None and r.best_iteration < 100
    # the residual reported is that of the returned state, recomputed independently
    f = np.where(net.fixed, 0.0, forces_ref(net, r.nodes))
    fref = (
        net.q * np.linalg.norm(r.nodes[net.springs[:, 1]] - r.nodes[net.springs[:, 0]], axis=1)
    ).max()
    assert np.isclose(r.residual, np.linalg.norm(f, axis=1).max() / fref, rtol=1e-9)
    f_last = np.where(net.fixed, 0.0, forces_ref(net, r.final_nodes))
    assert r.residual <= np.linalg.norm(f_last, axis=1).max() / fref
    assert r.best_iteration == int(np.argmin(r.history["residual"]))  # the best the history saw


def test_a_run_with_lengths_far_off_does_not_report_a_tiny_residual():
    """Stopped after the first inner relaxation (forces balanced for the first multipliers), the
    bars are still about 25 % short of the span they must hang across: the residual says so."""
    net, _, _ = chain(40)
    r = wg.relax(net, tol=1e-11, max_iterations=600)
    assert not r.converged
    assert r.constraint_error > 0.01 and r.residual >= r.constraint_error, r.summary()
    L = np.linalg.norm(r.nodes[net.bars[:, 1]] - r.nodes[net.bars[:, 0]], axis=1)
    assert np.isclose(
        r.constraint_error, (np.abs(L - net.bar_length) / net.bar_length).max(), rtol=1e-12
    )


# ------------------------------------------------------------------------------------------- stalls
def _feed(mon, residual, ke, resets_per_chunk=1, chunk=256, start=0):
    """Feed the monitor chunks whose per-iteration residuals follow residual(it) (relative, fref =
    1)."""
    it = start
    while True:
        its = np.arange(it, it + chunk)
        c = Chunk(
            it,
            chunk,
            0,
            residual(its),
            ke(its),
            resets_per_chunk,
            0,
            -1,
            1.0,
            1.0,
            0.0,
            1.0,
            float(residual(its)[-1]),
        )
        stop, _ = mon.update(c)
        it += chunk
        if stop is not None or it >= mon.max_iterations:
            return stop, it


def test_slow_steady_progress_with_long_plateaus_is_not_a_stall():
    """An envelope falling one decade per 10000 iterations in steps with plateaus of 6000 (longer
    than the 5000 window), as the film of soap-weight at 28 rings does: kept going until the cap,
    never called stalled."""
    mon = Monitor(StopPolicy(stall_window=5000), 1000, 1e-10, 200000, True, 1.0)
    env = lambda it: 10.0 ** (-np.floor((it + 4500) / 6000) * 0.6)  # noqa: E731
    stop, it = _feed(
        mon, lambda it: env(it) * (0.55 + 0.45 * np.cos(0.3 * it)), lambda it: 1e-3 * env(it) ** 2
    )
    assert stop is not None and stop.kind == "cap", stop


def test_a_flat_residual_is_a_stall_and_under_viscous_damping_an_oscillation():
    flat = lambda it: 1e-3 * (1 + 0.5 * np.sin(1.3 * it))  # noqa: E731
    ke = lambda it: np.full(len(it), 2e-4)  # noqa: E731
    mon = Monitor(StopPolicy(stall_window=5000), 1000, 1e-10, 10**6, True, 1.0)
    stop, it = _feed(mon, flat, ke)
    assert (
        stop.kind == "stalled"
        and "although kinetic damping removed energy" in stop.reason
        and it < 6000
    ), stop
    mon = Monitor(StopPolicy(stall_window=5000), 1000, 1e-10, 10**6, False, 1.0)
    stop, it = _feed(mon, flat, ke, resets_per_chunk=0)
    assert stop.kind == "oscillating" and "add damping" in stop.reason, stop
    mon = Monitor(StopPolicy(stall_window=5000), 1000, 1e-10, 10**6, True, 1.0)
    stop, it = _feed(mon, flat, ke, resets_per_chunk=0)
    assert (
        stop.kind == "stalled" and "soft mode" in stop.reason and "add damping" not in stop.reason
    ), stop


def test_soap_film_at_28_rings_converges_with_the_default_window():
    """Stopped as 'oscillating ... add damping' after 18944 iterations before (and viscous damping
    then ran into the iteration cap); the log-residual falls about a decade per 10000 iterations:
    62927 iterations."""
    from weingarten import scenes

    run = scenes.run("soap-weight", rings=28)
    assert run.result.converged and run.ok, run.table()


# --------------------------------------------------------------------------------------- what broke
def test_divergence_names_the_inverted_triangles_and_keeps_the_last_finite_state():
    """A pressure the film cannot hold: the last finite state (final_nodes) is the one just before
    the failure, far out, and the reason names the triangles that turned inside out; nodes is the
    best state."""
    X, F = icosphere(1)
    net = wg.Net(nodes=X, triangles=F, triangle_stress=1.0, triangle_pressure=4.0).fix(0)
    r = wg.relax(net, tol=1e-10)
    assert r.reason.startswith("diverged") and "turned inside out" in r.reason, r.reason
    assert np.all(np.isfinite(r.final_nodes)) and np.abs(r.final_nodes).max() > 1e6
    assert np.abs(r.nodes).max() < 10 and r.best_iteration < r.iterations


def test_a_film_pinching_at_its_neck_says_so():
    """A film between two rings too far apart for a catenoid (separation 1.6 R > 1.33 R): the neck
    closes."""
    from weingarten.gallery.nets import ring_net

    m = ring_net(24, 13, 1.0)
    t1, t2 = m.uv.T
    net = wg.Net(
        nodes=np.stack([np.cos(t1), np.sin(t1), 0.8 * t2], 1),
        triangles=m.triangles,
        triangle_stress=1.0,
    ).fix(m.boundary)
    r = wg.relax(net, tol=1e-10)
    assert not r.converged and r.reason.startswith("diverged") and "triangle" in r.reason, r.reason
    assert "inside out" in r.reason or "collapsed" in r.reason


def test_a_compression_nothing_balances_names_the_film():
    net = wg.Net(
        nodes=[[0, 0, 0], [1, 0, 0], [0, 1, 0.1]], triangles=[[0, 1, 2]], triangle_stress=-1.0
    ).fix([0, 1])
    r = wg.relax(net)
    assert "grew" in r.reason and "film triangles in compression" in r.reason, r.reason


def _far_chain():
    m, L0 = 10, 0.1
    X = np.stack([np.linspace(0, 1.5, m + 1), np.zeros(m + 1), np.zeros(m + 1)], 1)
    return wg.Net(nodes=X, bars=np.stack([np.arange(m), np.arange(1, m + 1)], 1), bar_length=L0), m


def test_bars_that_cannot_be_met_are_refused_or_stopped():
    net, m = _far_chain()
    with pytest.raises(
        ValueError,
        match="the bars cannot all be met: the fixed nodes 0 and 10 are 1.5 m apart but "
        "the shortest chain of bars between them is 1 m long",
    ):
        wg.relax(net.fix([0, m]))
    net, m = _far_chain()  # the far end slides on a plane out of reach: found while relaxing
    net.fix(0).fix(np.arange(1, m), "yz").slide_on_plane(m, [1, 0, 0], [1.5, 0, 0])
    r = wg.relax(net)
    assert r.reason.startswith("diverged: the length constraints cannot be met"), r.reason
    assert "bar" in r.reason and r.constraint_error > 0.4


@pytest.mark.parametrize(
    "make, expected",
    [
        (
            lambda: wg.Net(
                nodes=[[0, 0, 0], [1, 0, 0], [0, 1, 0.1]],
                triangles=[[0, 1, 2]],
                triangle_stress=-1.0,
            ).fix([0, 1]),
            "film triangles in compression",
        ),
        (lambda: _far_chain()[0].fix([0, 10]), "the bars cannot all be met"),
    ],
)
def test_cli_says_what_broke(tmp_path, make, expected):
    src = make().to_json(tmp_path / "in.json")
    out = tmp_path / "out.json"
    p = subprocess.run(
        [
            sys.executable,
            "-m",
            "weingarten.cli",
            "relax",
            "--net",
            str(src),
            "--out",
            str(out),
        ],
        capture_output=True,
        text=True,
    )
    err = p.stderr.strip().splitlines()
    assert (
        p.returncode == 1 and len(err) == 1 and expected in err[0] and "Traceback" not in p.stderr
    ), p.stderr
    assert not out.exists()


def test_the_returned_state_is_never_worse_than_the_last():
    """Around a multiplier update the best-state estimate is approximate (the lengths are measured
    per chunk): whichever state relax returns, its residual (force and length error together) is at
    most the last one's."""
    net, _, _ = chain(40)
    for cap in (1050, 1200, 1650):
        r = wg.relax(net, tol=1e-11, max_iterations=cap)
        last = r.final_nodes if r.final_nodes is not None else r.nodes
        L = np.linalg.norm(last[net.bars[:, 1]] - last[net.bars[:, 0]], axis=1)
        assert r.residual <= 1.000001 * max(
            (np.abs(L - net.bar_length) / net.bar_length).max(), r.force_residual
        ), cap
        L = np.linalg.norm(r.nodes[net.bars[:, 1]] - r.nodes[net.bars[:, 0]], axis=1)
        assert np.isclose(
            r.constraint_error, (np.abs(L - net.bar_length) / net.bar_length).max(), rtol=1e-12
        )


def test_blocks_summarise_fixed_blocks_whatever_the_chunk_and_the_trend_is_their_envelope_slope():
    """The monitor's blocks against numbers worked out by hand: 3 chunks of 100 iterations
    (block 128) fold into two full blocks; each holds (its last iteration, log10 of its largest
    residual, smallest, largest, the largest kinetic energy, the resets in it).  With a residual
    10^(-it/1000) the trend over >= 4 blocks (the fewest it fits, StopPolicy.trend_windows) is -1e-3
    decades per iteration."""
    mon = Monitor(StopPolicy(block=128), 1000, 1e-10, 10**6, True, 1.0)
    res = lambda it: 10.0 ** (-it / 1000.0)  # noqa: E731
    ke = lambda it: 1e-3 * (1 + (it % 7 == 3))  # noqa: E731  a peak 2e-3 now and then
    for start in (0, 100, 200):
        its = np.arange(start, start + 100)
        mon.fold_blocks(
            Chunk(
                start, 100, 0, res(its), ke(its), 1, 0, -1, 1.0, 1.0, 0.0, 1.0, float(res(its)[-1])
            ),
            res(its),
        )
    (e1, lg1, lo1, hi1, k1, n1), (e2, lg2, lo2, hi2, k2, n2) = mon.summaries
    assert (e1, e2) == (128, 256)
    assert np.isclose(hi1, 1.0) and np.isclose(lo1, res(127)) and np.isclose(lg1, 0.0)
    assert np.isclose(hi2, res(128)) and np.isclose(lo2, res(255)) and np.isclose(lg2, -0.128)
    assert k1 == k2 == 2e-3
    assert n1 + n2 + mon.pending[4] == 3  # one reset per chunk, none lost
    mon = Monitor(StopPolicy(block=100), 1000, 1e-10, 10**6, True, 1.0)
    for start in range(0, 400, 100):
        its = np.arange(start, start + 100)
        mon.fold_blocks(
            Chunk(
                start, 100, 0, res(its), ke(its), 0, 0, -1, 1.0, 1.0, 0.0, 1.0, float(res(its)[-1])
            ),
            res(its),
        )
        if start < 300:
            assert mon.trend(start + 100) is None  # fewer than 4 blocks
    slope, now, span = mon.trend(400)
    assert (
        np.isclose(slope, -1e-3) and np.isclose(now, -0.3) and span == 300
    )  # a block's max: its first iteration


def test_a_non_finite_force_is_reported_as_such():
    """A driver chunk that ends with status 2 (a force or position became NaN or inf) stops at once
    as diverged, saying so, before any other rule looks at the numbers."""
    mon = Monitor(StopPolicy(), 1000, 1e-10, 10**6, True, 1.0)
    np.arange(0, 50)
    stop, _ = mon.update(
        Chunk(0, 50, 2, np.full(50, 1e-3), np.full(50, 1e-6), 0, 0, -1, 1.0, 1.0, 0.0, 1.0, 1e-3)
    )
    assert (
        stop is not None
        and stop.kind == "diverged"
        and "became non-finite at iteration 50" in stop.reason
    )


def test_a_multiplier_update_restarts_progress_from_the_iteration_after_it():
    """After a chunk whose multiplier update came at its step 100 (chunk start 1000), progress and
    the trend count only from iteration 1101 on: the residuals before the update belong to another
    problem."""
    mon = Monitor(StopPolicy(), 1000, 1e-10, 10**6, True, 1.0)
    rel = np.full(256, 1e-3)
    mon.update(Chunk(1000, 256, 0, rel, np.full(256, 1e-6), 0, 1, 100, 1.0, 1.0, 1e-2, 1.0, 1e-3))
    assert mon.last_update == 1101 and mon.progress_it == 1101 and mon.n_updates == 1


def test_default_stall_window_grows_with_the_square_root_of_the_nodes():
    """StopPolicy.window: 5000 iterations, or 50 sqrt(n) on nets of more than 10^4 nodes; an
    explicit one wins."""
    p = StopPolicy()
    assert p.window(100) == 5000 and p.window(10**4) == 5000 and p.window(4 * 10**4) == 10000
    assert StopPolicy(stall_window=300).window(10**6) == 300
