"""The peer solvers of the report's work-precision diagrams and of benchmarks/bench_compas.py: COMPAS's
dynamic relaxation (compas_dr) and force density method (compas_fd), installed by the ``bench`` extra
(pip install -e ".[bench]").  Both take springs-only nets with fixed nodes and loads (a zero-length spring
of tension coefficient q is an edge of force density q); anything else is a ValueError.

    available()                  names of the installed peers
    compas_dr_solve(net, tol)    -> (positions (n, 3), iterations, capped)  compas_dr.solvers.dr_numpy
    compas_fd_solve(net)         -> positions (n, 3)                         compas_fd.solvers.fd_numpy

compas_dr stops on the 2-norm of its free residual vector (tol1, in N) and on the node displacement
(tol2); it is given tol1 = tol x the largest member force and tol2 = 0, so that it stops on forces, like
weingarten.relax.  The residual it then reaches in our definition (largest out-of-balance force at a node
over the largest member force) is what its points are plotted against.
"""

from __future__ import annotations

import importlib.util

import numpy as np

from weingarten.elements.springs import spring_forces_ref
from weingarten.net import Net

PEERS = ("compas-dr", "compas-fd")


def available() -> list[str]:
    mods = {"compas-dr": "compas_dr", "compas-fd": "compas_fd"}
    return [p for p in PEERS if importlib.util.find_spec(mods[p]) is not None]


def _springs_only(net: Net, who: str):
    if set(net.features) - {"springs", "loads"}:
        raise ValueError(
            f"{who} takes springs-only nets with fixed nodes and loads, not {net.features}"
        )
    if np.any(net.fixed.any(axis=1) & ~net.fixed.all(axis=1)):
        raise ValueError(
            f"{who} fixes whole nodes only; this net has nodes held in some coordinates"
        )
    net.validate()
    return [int(i) for i in np.flatnonzero(net.fixed.all(axis=1))]


def residual_of(net: Net, X) -> float:
    """Our residual of positions X: largest |f| at a free node over the largest spring tension q L."""
    X = np.asarray(X, float)
    d = X[net.springs[:, 1]] - X[net.springs[:, 0]]
    f = net.loads + spring_forces_ref(X, net.springs, net.q)
    f[net.fixed] = 0.0
    return float(np.linalg.norm(f, axis=1).max() / (net.q * np.linalg.norm(d, axis=1)).max())


def compas_dr_solve(net: Net, tol: float, kmax: int = 20000):
    fixed = _springs_only(
        net, "compas_dr"
    )  # before the import: a bad net is a ValueError either way
    from compas_dr.numdata import InputData
    from compas_dr.solvers import dr_numpy

    fmax = float(
        (
            net.q
            * np.linalg.norm(net.nodes[net.springs[:, 1]] - net.nodes[net.springs[:, 0]], axis=1)
        ).max()
    )
    data = InputData(
        vertices=net.nodes.tolist(),
        edges=[tuple(map(int, e)) for e in net.springs],
        fixed=fixed,
        loads=net.loads.tolist(),
        qpre=net.q.tolist(),
    )
    its = [0]

    def cb(k, x, crit1, crit2, args):
        its[0] = k + 1

    res = dr_numpy(data, kmax=kmax, tol1=tol * fmax, tol2=0.0, callback=cb)
    return np.asarray(res.xyz, float), its[0], its[0] >= kmax


def compas_fd_solve(net: Net):
    fixed = _springs_only(net, "compas_fd")
    from compas_fd.solvers import fd_numpy

    res = fd_numpy(
        vertices=net.nodes.tolist(),
        fixed=fixed,
        edges=[tuple(map(int, e)) for e in net.springs],
        forcedensities=net.q.tolist(),
        loads=net.loads.tolist(),
    )
    return np.asarray(res.vertices, float)
