"""weingarten.io.networks: a COMPAS/jax_fdm network file read into a Net, solved against the exact
discrete chain and against jax_fdm's own solve of the same file; every malformed file refused."""

import json

import numpy as np
import pytest

import weingarten as wg
from weingarten.io.networks import network_from_dict, read_network


def _chain(n, q=2.0, p=-1.0):
    """A chain of n + 1 nodes on the x axis, ends supported, load p (N) on each inner node."""
    node = {str(i): {"x": float(i)} for i in range(n + 1)}
    node["0"]["is_support"] = node[str(n)]["is_support"] = True
    for i in range(1, n):
        node[str(i)]["pz"] = p
    edge = {str(i): {str(i + 1): {"q": q}} for i in range(n)}
    return {"dtype": "compas.datastructures/Network", "data": {"node": node, "edge": edge}}


def test_a_chain_hangs_as_the_exact_discrete_parabola(tmp_path):
    # q (z[i-1] - 2 z[i] + z[i+1]) + p = 0, z = 0 at both ends: z[i] = p i (n - i) / (2 q)
    n, q, p = 12, 2.0, -1.0
    f = tmp_path / "chain.json"
    f.write_text(json.dumps(_chain(n, q, p)))
    nw = read_network(f)
    z = wg.solve_linear(nw.net).nodes[:, 2]
    i = np.arange(n + 1)
    assert np.abs(z - p * i * (n - i) / (2 * q)).max() < 1e-13
    assert nw.keys == [str(k) for k in range(n + 1)] and nw.edges.shape == (n, 2)


def test_node_keys_sort_as_integers_and_defaults_apply():
    d = _chain(10)["data"]
    d["node"] = dict(reversed(list(d["node"].items())))
    d["default_edge_attributes"] = {"q": 3.0}
    for row in d["edge"].values():
        for a in row.values():
            a.pop("q")
    nw = network_from_dict(d)
    assert nw.keys[:3] == ["0", "1", "2"] and nw.net.q.tolist() == [3.0] * 10


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda d: d.update(vertices={}), "unknown data key 'vertices'"),
        (lambda d: d.pop("edge"), "no 'edge'"),
        (lambda d: d["edge"]["0"].update({"99": {}}), "names no node '99'"),
        (lambda d: d["edge"]["1"].update({"0": {}}), "is repeated"),
        (lambda d: d["edge"]["3"].update({"3": {}}), "is a loop"),
        (lambda d: d["node"]["2"].update(z=float("nan")), "node '2' coordinate z"),
        (lambda d: d["node"]["2"].update(px="1"), "node '2' load px"),
        (lambda d: d["edge"]["0"]["1"].update(q=0.0), "q = 0"),
        (lambda d: [a.pop("is_support", None) for a in d["node"].values()], "no node is a support"),
    ],
)
def test_malformed_networks_are_refused_by_name(change, message):
    d = _chain(4)["data"]
    change(d)
    with pytest.raises(ValueError, match=message):
        network_from_dict(d)


def test_a_file_that_is_not_json_is_refused(tmp_path):
    f = tmp_path / "bad.json"
    f.write_text("{")
    with pytest.raises(ValueError, match="not a readable JSON file"):
        read_network(f)


def test_a_jax_fdm_network_solves_as_jax_fdm_solves_it(tmp_path):
    pytest.importorskip(
        "jax_fdm",
        reason="jax_fdm is in the bench extra, not the test extra (CI): it writes the file and "
        "solves it independently here; the chain test above holds the reader without it",
    )
    from jax_fdm.datastructures import FDNetwork
    from jax_fdm.equilibrium import fdm

    rng = np.random.default_rng(3)
    n = 6  # a 7 x 7 grid of nodes, the boundary supported, struts of random q, random loads
    g = FDNetwork()
    for i in range(n + 1):
        for j in range(n + 1):
            k = i * (n + 1) + j
            g.add_node(k, x=float(i), y=float(j), z=0.0)
            if i in (0, n) or j in (0, n):
                g.node_support(k)
            else:
                g.node_load(k, [0.0, 0.0, float(-rng.uniform(0.5, 1.5))])
            if i < n:
                g.add_edge(k, k + n + 1)
            if j < n:
                g.add_edge(k, k + 1)
    for e in g.edges():
        g.edge_forcedensity(e, float(-rng.uniform(0.2, 2.0)))
    f = tmp_path / "grid.json"
    g.to_json(str(f))
    ours = wg.solve_linear(read_network(f).net).nodes
    theirs = fdm(g)
    keys = sorted(theirs.nodes())
    X = np.array([theirs.node_coordinates(k) for k in keys])
    assert np.abs(ours - X).max() < 1e-10 * np.abs(X).max()
