"""Net validation: every bad input gets a ValueError naming the element and what is wrong."""

import json

import numpy as np
import pytest

from weingarten import Net, load_net

from .nets import grid


def tri_net(nodes, tris, fix=(0, 1, 2)):
    n = Net(nodes=nodes, triangles=tris, triangle_stress=1.0)
    return n.fix(list(fix))


SQ = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]


@pytest.mark.parametrize(
    "make, message",
    [
        (
            lambda: Net(nodes=[[0, 0, np.nan], [1, 0, 0]], springs=[[0, 1]], q=[1.0]).fix(0),
            r"node 0 has a non-finite",
        ),
        (
            lambda: Net(nodes=[[0, 0, 0], [1, 0, np.inf]], springs=[[0, 1]], q=[1.0]).fix(0),
            r"node 1 has a non-finite",
        ),
        (
            lambda: Net(nodes=SQ, springs=[[0, 7]], q=[1.0]).fix(0),
            r"spring 0 refers to node 7 but the net has 4 nodes",
        ),
        (
            lambda: Net(nodes=SQ, springs=[[0, 1], [2, 2]], q=[1.0, 1.0]).fix([0, 1, 3]),
            r"spring 1 joins node 2 to itself",
        ),
        (
            lambda: Net(nodes=SQ, springs=[[0, 1], [1, 3], [1, 0]], q=[1, 1, 1.0]).fix([0, 2]),
            r"springs 0 and 2 both join nodes \(0, 1\)",
        ),
        (
            lambda: Net(nodes=SQ, springs=[[0, 1], [1, 3]], q=[1.0, 0.0]).fix(0),
            r"spring 1 has tension coefficient q = 0",
        ),
        (
            lambda: Net(nodes=[[0, 0, 0], [0, 0, 0]], springs=[[0, 1]], q=[1.0]).fix(0),
            r"spring 0 has zero length",
        ),
        (lambda: tri_net(SQ, [[0, 1, 1]]), r"triangle 0 repeats a node"),
        (
            lambda: tri_net([[0, 0, 0], [1, 0, 0], [2, 0, 0]], [[0, 1, 2]]),
            r"triangle 0 .* is degenerate",
        ),
        (lambda: tri_net(SQ, [[0, 1, 9]]), r"triangle 0 refers to node 9"),
        (
            lambda: Net(nodes=SQ, springs=[[0, 1], [1, 3], [3, 2]], q=[1, 1, 1.0]),
            r"nothing holds it",
        ),
        (
            lambda: Net(nodes=SQ, springs=[[0, 1], [2, 3]], q=[1, 1.0]).fix(0),
            r"nodes \[2, 3\] form a part of the net that nothing holds",
        ),
        (
            lambda: Net(nodes=SQ, springs=[[0, 1], [1, 3], [3, 2]], q=[1, 1, 1.0]).fix(0, "xy"),
            r"nothing holds it in z",
        ),
        (lambda: Net(nodes=np.zeros((0, 3))), r"the net has no nodes"),
        (lambda: Net(nodes=[[0, 0]]), r"nodes: expected shape"),
        (lambda: Net(nodes=[["a", 0, 0]]), r"nodes: expected numbers"),
        (lambda: Net(nodes=SQ, springs=[[0, 1.5]], q=[1.0]), r"non-integer node index"),
        (lambda: Net(nodes=SQ).fix(12), r"fixed: node 12 is out of range"),
    ],
)
def test_bad_input_is_named(make, message):
    with pytest.raises(ValueError, match=message):
        make().validate()


def test_single_fixed_node_is_valid():
    Net(nodes=[[0, 0, 0]]).fix(0).validate()


def test_json_round_trip(tmp_path):
    net, _ = grid(6)
    net.loads[7] = [0.1, -0.2, 0.3]
    net.fix(8, "z")
    p = net.to_json(tmp_path / "n.json")
    back = load_net(p)
    for k in ("nodes", "springs", "q", "fixed", "loads"):
        assert np.array_equal(getattr(back, k), getattr(net, k)), k
    assert json.loads(p.read_text())["format"] == "weingarten-net"


@pytest.mark.parametrize(
    "text, message",
    [
        ("{not json", r"is not JSON"),
        ("[1, 2]", r"a net is a JSON object"),
        ('{"springs": []}', r"missing key 'nodes'"),
        ('{"nodes": [[0,0,0]], "fixed": [[0, "w"]]}', r"fixed: expected"),
        ('{"nodes": [[0,0,0]], "loads": [[0, 1]]}', r"loads: expected"),
        ('{"nodes": [[0,0,0]], "springs": [[0, "a", 1]]}', r"springs: expected"),
        ('{"format": "other", "nodes": []}', r"format: expected"),
    ],
)
def test_bad_json_is_named(tmp_path, text, message):
    p = tmp_path / "bad.json"
    p.write_text(text)
    with pytest.raises(ValueError, match=message):
        load_net(p)
