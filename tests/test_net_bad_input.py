"""The bad-input corpus: every broken net gets a ValueError naming the element and what is wrong,
before any kernel runs; the CLI prints one line, exits non-zero, never a traceback, and writes
nothing."""

import subprocess
import sys

import numpy as np
import pytest

import weingarten as wg

N2 = [[0, 0, 0], [1, 0, 0]]
CASES = {
    "nan coordinate": (
        lambda: (
            wg.Net(nodes=[[0, 0, np.nan], [1, 0, 0]], springs=[[0, 1]], q=[1.0]).fix(1).validate()
        ),
        r"node 0 has a non-finite coordinate",
    ),
    "infinite coordinate": (
        lambda: (
            wg.Net(nodes=[[0, 0, np.inf], [1, 0, 0]], springs=[[0, 1]], q=[1.0]).fix(1).validate()
        ),
        r"node 0 has a non-finite coordinate",
    ),
    "index out of range": (
        lambda: wg.Net(nodes=N2, springs=[[0, 5]], q=[1.0]).fix(0).validate(),
        r"spring 0 refers to node 5 but the net has 2 nodes",
    ),
    "negative index": (
        lambda: wg.Net(nodes=N2, springs=[[0, -1]], q=[1.0]).fix(0).validate(),
        r"spring 0 refers to node -1",
    ),
    "spring to itself": (
        lambda: wg.Net(nodes=N2, springs=[[1, 1]], q=[1.0]).fix(0).validate(),
        r"spring 0 joins node 1 to itself",
    ),
    "repeated spring": (
        lambda: wg.Net(nodes=N2, springs=[[0, 1], [1, 0]], q=[1.0, 1.0]).fix(0).validate(),
        r"springs 0 and 1 both join nodes",
    ),
    "negative q": (
        lambda: wg.relax(wg.Net(nodes=N2, springs=[[0, 1]], q=[-1.0]).fix(0)),  # a strut alone
        r"spring 0 has tension coefficient q = -1.0 \(a strut.*not positive definite.*solve_linear",
    ),
    "zero q": (
        lambda: wg.Net(nodes=N2, springs=[[0, 1]], q=[0.0]).fix(0).validate(),
        r"spring 0 has tension coefficient q = 0",
    ),
    "zero-area triangle": (
        lambda: (
            wg.Net(
                nodes=[[0, 0, 0], [1, 0, 0], [2, 0, 0]], triangles=[[0, 1, 2]], triangle_stress=1.0
            )
            .fix([0, 1])
            .validate()
        ),
        r"triangle 0 .* is degenerate",
    ),
    "needle triangle": (
        lambda: (
            wg.Net(
                nodes=[[0, 0, 0], [1, 0, 0], [0.5, 1e-13, 0]],
                triangles=[[0, 1, 2]],
                triangle_stress=1.0,
            )
            .fix([0, 1])
            .validate()
        ),
        r"triangle 0 .* is degenerate",
    ),
    "repeated nodes in a triangle": (
        lambda: (
            wg.Net(
                nodes=[[0, 0, 0], [0, 0, 0], [0, 1, 0]], triangles=[[0, 1, 2]], triangle_stress=1.0
            )
            .fix(0)
            .validate()
        ),
        r"triangle 0 .* is degenerate",
    ),
    "repeated index in a triangle": (
        lambda: (
            wg.Net(
                nodes=[[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles=[[0, 1, 1]], triangle_stress=1.0
            )
            .fix(0)
            .validate()
        ),
        r"triangle 0 repeats a node",
    ),
    "no supports": (
        lambda: wg.Net(nodes=N2, springs=[[0, 1]], q=[1.0]).validate(),
        r"nodes \[0, 1\] .* mechanism",
    ),
    "unsupported part": (
        lambda: (
            wg.Net(
                nodes=[[0, 0, 0], [1, 0, 0], [5, 0, 0], [6, 0, 0]],
                springs=[[0, 1], [2, 3]],
                q=[1.0, 1.0],
            )
            .fix([0, 1])
            .validate()
        ),
        r"nodes \[2, 3\] .* mechanism",
    ),
    "size 0": (lambda: wg.Net(nodes=np.zeros((0, 3))).validate(), r"the net has no nodes"),
    "size 1, free": (lambda: wg.relax(wg.Net(nodes=[[0, 0, 0]])), r"nodes \[0\] .* mechanism"),
    "nodes of the wrong shape": (
        lambda: wg.Net(nodes=[[0, 0], [1, 0]]),
        r"nodes: expected shape \(n, 3\)",
    ),
    "q of the wrong length": (
        lambda: wg.Net(nodes=N2, springs=[[0, 1]], q=[1.0, 2.0]),
        r"q: expected one value or 1 values",
    ),
    "JSON missing key": (
        lambda: wg.Net.from_dict({"format": "weingarten-net", "version": 1}),
        r"missing key 'nodes'",
    ),
    "JSON wrong format": (
        lambda: wg.Net.from_dict({"format": "x", "version": 1, "nodes": [[0, 0, 0]]}),
        r"format: expected 'weingarten-net'",
    ),
    "JSON wrong type": (
        lambda: wg.Net.from_dict({"format": "weingarten-net", "version": 1, "nodes": "abc"}),
        r"nodes: expected numbers",
    ),
    "JSON bad springs": (
        lambda: wg.Net.from_dict(
            {"format": "weingarten-net", "version": 1, "nodes": N2, "springs": [[0, "a", 1]]}
        ),
        r"springs: expected \[\[i, j, q\]",
    ),
    "JSON not an object": (
        lambda: wg.Net.from_dict([1, 2, 3]),
        r"a net is a JSON object, got list",
    ),
    "unknown stress law": (lambda: wg.StressLaw("plastic"), r"stress_law: unknown kind 'plastic'"),
    "non-finite pressure law": (
        lambda: wg.PressureLaw("hydrostatic", gamma=np.nan),
        r"pressure_law: gamma is not finite",
    ),
}


@pytest.mark.parametrize("name", list(CASES))
def test_bad_input_raises_a_value_error_naming_it(name):
    f, pattern = CASES[name]
    with pytest.raises(ValueError, match=pattern):
        f()


def test_a_compression_nothing_balances_stops_as_diverged_not_converged():
    """A compressed triangle pushes its free node away for ever; the residual relative to the
    growing member force once looked converged (node at 1e10 m). The run now stops when the net has
    grown 1e4-fold."""
    net = wg.Net(
        nodes=[[0, 0, 0], [1, 0, 0], [0, 1, 0.1]], triangles=[[0, 1, 2]], triangle_stress=-1.0
    ).fix([0, 1])
    r = wg.relax(net)
    assert not r.converged and "grew" in r.reason and r.worst_node == 2
    assert np.all(np.isfinite(r.nodes))


@pytest.mark.parametrize(
    "content,message",
    [
        ("not json at all", "weingarten relax:"),
        ('{"format": "weingarten-net", "version": 1}', "missing key 'nodes'"),
        (
            '{"format": "weingarten-net", "version": 1, "nodes": [[0, 0, 0], [1, 0, 0]], '
            '"springs": [[0, 1, -1]], "fixed": [0]}',
            "spring 0 has tension coefficient",
        ),
    ],
)
def test_cli_bad_input_is_one_line_without_traceback_and_writes_nothing(tmp_path, content, message):
    src = tmp_path / "in.json"
    src.write_text(content)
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
    assert p.returncode != 0
    err = p.stderr.strip().splitlines()
    assert len(err) == 1 and message in err[0] and "Traceback" not in p.stderr, p.stderr
    assert not out.exists()


def test_volume_triangle_with_a_node_one_past_the_end_is_refused():
    """Off by one: a volume triangle naming node n of an n-node net (the first index out of
    range)."""
    from .nets import icosphere

    X, F = icosphere(1)
    bad = F.copy()
    bad[3, 1] = len(X)
    net = wg.Net(nodes=X, triangles=F, triangle_stress=1.0).fix(0)
    with pytest.raises(ValueError, match="volume triangle 3 refers to a node out of range"):
        net.enclose_volume(target=3.0, triangles=bad)
        net.validate()
