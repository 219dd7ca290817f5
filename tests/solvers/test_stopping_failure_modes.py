"""Solver failure modes: nets built to diverge, stall, oscillate or hit the iteration cap each
stop by themselves with converged = False, a reason naming the mode, finite positions and the worst
node; through the CLI each exits 1 with one line on stderr, no traceback, and nothing written
to --out."""

import subprocess
import sys

import numpy as np
import pytest

import weingarten as wg
from tests.nets import degenerating_bubble, grid


def line_net():
    """One free node between two zero-length springs, started off its equilibrium (the midpoint)."""
    return wg.Net(nodes=[[0, 0, 0], [1, 0, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]], q=1.0).fix(
        [0, 2]
    )


def compression_net():
    """A compressed film triangle with one free node: it is pushed away for ever (nothing balances
    it)."""
    return wg.Net(
        nodes=[[0, 0, 0], [1, 0, 0], [0, 1, 0.1]], triangles=[[0, 1, 2]], triangle_stress=-1.0
    ).fix([0, 1])


def test_undamped_relaxation_stops_as_oscillating():
    """With viscous damping c = 0 the leapfrog conserves energy: the free node swings about the
    midpoint."""
    r = wg.relax(line_net(), damping="viscous", viscous=0.0, stall_window=2000)
    assert not r.converged and r.reason.startswith("oscillating"), r.reason
    assert r.worst_node == 1 and np.all(np.isfinite(r.nodes))
    assert (
        2000 < r.iterations < 2000 + 3 * 256 + 2000
    )  # stopped within a window of the last improvement


@pytest.mark.parametrize("c", [0.0, 1e-5])
def test_nearly_undamped_grid_oscillates(c):
    net, _ = grid(10)
    r = wg.relax(net, damping="viscous", viscous=c, stall_window=1000)
    assert not r.converged and r.reason.startswith("oscillating"), r.reason


def test_a_stall_under_kinetic_damping_is_not_called_an_oscillation():
    """Kinetic damping removes energy at every peak, so a run that does not improve is a stall (the
    bubble's film unregularised, film_tangent='off': regularised, it converges,
    tests/elements/test_tangent.py)."""
    r = wg.relax(degenerating_bubble(), tol=1e-10, stall_window=3000, film_tangent="off")
    assert not r.converged and r.reason.startswith("stalled") and r.resets > 0, r.reason


def test_the_same_nets_converge_with_damping():
    """The failures are the damping's and the tolerance's, not the nets': with damping they
    converge."""
    for net in (line_net(), grid(10)[0]):
        r = wg.relax(net, tol=1e-12)
        assert r.converged, r.summary()
    X = wg.relax(line_net(), tol=1e-12).nodes
    assert np.abs(X[1] - [1, 0, 0]).max() < 1e-11  # the midpoint, the exact equilibrium


FAILURES = {
    "diverged": (compression_net, [], "diverged"),
    "iteration cap": (lambda: grid(30)[0], ["--max-iterations", "5"], "iteration cap 5 reached"),
    "oscillating": (
        line_net,
        ["--damping", "viscous", "--viscous", "0", "--stall-window", "2000"],
        "oscillating",
    ),
    "stalled": (
        degenerating_bubble,
        ["--stall-window", "3000", "--film-tangent", "off"],
        "stalled",
    ),
}


@pytest.mark.parametrize("mode", list(FAILURES))
def test_cli_exits_non_zero_for_each_failure_mode_and_writes_nothing(tmp_path, mode):
    make, extra, expected = FAILURES[mode]
    src = tmp_path / "in.json"
    make().to_json(src)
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
            *extra,
        ],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 1, (p.returncode, p.stdout, p.stderr)
    err = p.stderr.strip().splitlines()
    assert len(err) == 1 and "Traceback" not in p.stderr, p.stderr
    assert err[0].startswith("weingarten relax: did not converge: " + expected), err[0]
    assert "worst node" in err[0] and "nothing written" in err[0]
    assert not out.exists()
    assert "did not converge" in p.stdout  # the summary line on stdout


def test_cli_bad_option_values_are_one_line_errors(tmp_path):
    src = tmp_path / "in.json"
    line_net().to_json(src)
    for extra, message in (
        (["--viscous", "1.5", "--damping", "viscous"], "viscous must be in [0, 1)"),
        (["--tol", "-1"], "tol must be a finite number > 0"),
    ):
        p = subprocess.run(
            [
                sys.executable,
                "-m",
                "weingarten.cli",
                "relax",
                "--net",
                str(src),
                "--out",
                str(tmp_path / "o.json"),
                *extra,
            ],
            capture_output=True,
            text=True,
        )
        err = p.stderr.strip().splitlines()
        assert (
            p.returncode != 0
            and len(err) == 1
            and message in err[0]
            and "Traceback" not in p.stderr
        ), p.stderr


def test_springs_diagnose_names_a_collapsed_spring():
    """The springs group's failure note: a spring whose length fell below 1e-9 of its start is named
    with its nodes and both lengths (the message a diverged relaxation appends)."""
    import weingarten as wg

    X0 = np.array([[0.0, 0, 0], [1.0, 0, 0], [2.0, 0, 0], [3.0, 1, 0]])
    net = wg.Net(nodes=X0, springs=[[0, 1], [1, 2], [2, 3]], q=1.0)
    X = X0.copy()
    X[2] = X[1] + 1e-12  # spring 1 collapses, the others keep their length
    note = net.groups["springs"].diagnose(X, X0, None)
    assert note.startswith(
        "spring 1 (nodes [1, 2]) collapsed to 1.73e-12 m from 1 m (1 springs collapsed)"
    ), note
    assert (
        net.groups["springs"].diagnose(X0 + 5.0, X0, None) is None
    )  # a rigid motion collapses nothing
