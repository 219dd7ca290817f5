"""Liew's circular gridshell (613 nodes, 1800 edges): least load path, ours against jax_fdm.

The case of jax_fdm's ``tests/test_liew_dome.py`` (Liew, "Constrained Force Density Method
optimisation for form-finding", Structures 28 (2020), section 4.2): force densities in 34 groups
(edges grouped by their midpoint's distance from the origin, rounded to 0.1 m), each in
[-5, -1e-6] N/m; every free node's x and y within 0.1 m of the file's; the load path
sum |q| L^2 minimised by SLSQP (tol 1e-6, at most 5000 iterations).  The paper's load path: 402
before, 283 after.  jax_fdm's own test of the optimum is skipped on scipy >= 1.16 (its SLSQP stops
with "Inequality constraints incompatible").

Both run in this one process run (jax_fdm in a fresh child process, whose time includes its imports
and compilation, reported apart), each from the same file, each measured the same way: load path,
edge lengths, the largest violation of the x-y band (m) and of the q bounds, the optimiser's
verdict, wall time.

The mesh is jax_fdm's fixture ``tests/data/liew_dome.json`` (the geometry from the paper's author,
not redistributed here): pass its path with --dome or set WEINGARTEN_LIEW_DOME.  Its sha256 is
recorded with the results.  Needs the `bench` extra (jax_fdm).  Writes reports/benchmarks/dome.json.

Usage: python benchmarks/bench_dome.py --dome PATH [--methods SLSQP] [--no-peer]
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

QMIN, QMAX, BAND = -5.0, -1e-6, 0.1  # N/m, N/m, m (the test's)
TOL, MAXITER = 1e-6, 5000
PAPER = {"before": 402.0, "after": 283.0}


def groups_by_radius(X, edges) -> np.ndarray:
    """The group label of each edge: its midpoint's distance from the origin, rounded to 0.1 m."""
    mid = 0.5 * (X[edges[:, 0]] + X[edges[:, 1]])
    return np.round(np.linalg.norm(mid, axis=1), 1)


def metrics(X, X0, free, edges, q) -> dict:
    """Load path (N m), edge lengths (m), band violation (m) of positions X, file positions X0."""
    L = np.linalg.norm(X[edges[:, 0]] - X[edges[:, 1]], axis=1)
    off = np.abs(X[free, :2] - X0[free, :2]).max()
    return {
        "load_path": float(np.sum(np.abs(q) * L**2)),
        "length_min": float(L.min()),
        "length_max": float(L.max()),
        "length_mean": float(L.mean()),
        "length_deviation": float(np.mean(np.abs(L - 1.0))),
        "band_violation": float(max(0.0, off - BAND)),
        "q_violation": float(max(0.0, np.max(q) - QMAX, QMIN - np.min(q))),
    }


def ours(path, method) -> dict:
    """weingarten.design.optimise on the dome: the row of the table."""
    # imported here, not at the top: the jax_fdm child process imports this module and must not
    # pay for weingarten's import and compilation (no import cycle is involved)
    from weingarten.design import goals, optimise, parameters
    from weingarten.io.networks import read_network

    t0 = time.perf_counter()
    nw = read_network(path)
    net = nw.net
    X0, E = net.nodes.copy(), net.springs
    free = np.flatnonzero(~net.fixed.all(axis=1))
    grp = groups_by_radius(X0, E)
    cons = [
        goals.Bound(goals.Positions(free, c), lower=X0[free, j] - BAND, upper=X0[free, j] + BAND)
        for j, c in enumerate("xy")
    ]
    t1 = time.perf_counter()
    res = optimise(
        net,
        parameters.force_densities(groups=grp, lower=QMIN, upper=QMAX),
        goals.load_path(),
        constraints=cons,
        method=method,
        tol=TOL,
        max_iterations=MAXITER,
    )
    t2 = time.perf_counter()
    return {
        "solver": f"weingarten {method}",
        "read_seconds": t1 - t0,
        "seconds": t2 - t1,
        "success": bool(res.success),
        "message": str(res.message),
        "iterations": int(res.iterations),
        "solves": int(res.solves),
        "failed_trial_points": int(res.stats.get("failed_trial_points", 0)),
        "groups": len(np.unique(grp)),
        "constraints": 2 * len(free),
        "force_residual": float(res.force_residual),
        **metrics(res.nodes, X0, free, E, res.net.q),
    }


def jax_fdm_dome(path) -> dict:
    """jax_fdm's constrained_fdm with SLSQP on the same problem (run in a fresh process)."""
    t0 = time.perf_counter()
    from jax_fdm.constraints import NodeXCoordinateConstraint, NodeYCoordinateConstraint
    from jax_fdm.datastructures import FDNetwork
    from jax_fdm.equilibrium import constrained_fdm, fdm
    from jax_fdm.goals import NetworkLoadPathGoal
    from jax_fdm.losses import Loss, PredictionError
    from jax_fdm.optimization import SLSQP
    from jax_fdm.parameters import EdgeGroupForceDensityParameter

    t1 = time.perf_counter()
    network = FDNetwork.from_json(str(path))
    keys = sorted(network.nodes())
    X0 = np.array([network.node_coordinates(k) for k in keys])
    edges = list(network.edges())
    E = np.array([[keys.index(u), keys.index(v)] for u, v in edges])
    by = {}
    for e, g in zip(edges, groups_by_radius(X0, E)):
        by.setdefault(float(g), []).append(e)
    params = [EdgeGroupForceDensityParameter(es, QMIN, QMAX) for es in by.values()]
    cons = []
    for k in network.nodes_free():
        x, y, _ = network.node_coordinates(k)
        cons += [
            NodeXCoordinateConstraint(k, x - BAND, x + BAND),
            NodeYCoordinateConstraint(k, y - BAND, y + BAND),
        ]
    loss = Loss(PredictionError([NetworkLoadPathGoal()], alpha=1.0))
    opt = SLSQP()
    t2 = time.perf_counter()
    row = {"solver": "jax_fdm SLSQP", "import_seconds": t1 - t0, "build_seconds": t2 - t1}
    try:
        out = constrained_fdm(
            fdm(network),
            optimizer=opt,
            loss=loss,
            parameters=params,
            maxiter=MAXITER,
            tol=TOL,
            constraints=cons,
        )
    except Exception as exc:  # jax_fdm raises on an optimiser failure: recorded, not dropped
        row.update(seconds=time.perf_counter() - t2, success=False, message=repr(exc)[:300])
        return row
    row["seconds"] = time.perf_counter() - t2
    free = np.array([keys.index(k) for k in network.nodes_free()])
    X = np.array([out.node_coordinates(k) for k in keys])
    q = np.array([out.edge_forcedensity(e) for e in edges])
    res = getattr(opt, "_result", None) or getattr(opt, "result", None)
    row.update(
        success=bool(getattr(res, "success", True)),
        message=str(getattr(res, "message", "returned")),
        iterations=int(getattr(res, "nit", -1)),
        **metrics(X, X0, free, E, q),
    )
    return row


def _peer(path) -> dict:
    code = (
        f"import json, sys; sys.path.insert(0, {str(ROOT)!r}); sys.path.insert(0, "
        f"{str(ROOT / 'benchmarks')!r}); import bench_dome as b; print('RESULT' + "
        f"json.dumps(b.jax_fdm_dome({str(path)!r}), default=float))"
    )
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    for line in p.stdout.splitlines():
        if line.startswith("RESULT"):
            out = json.loads(line[6:])
            out["process_seconds"] = time.perf_counter() - t0
            return out
    return {"solver": "jax_fdm SLSQP", "failed": (p.stderr.strip().splitlines() or ["?"])[-1]}


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--dome", default=os.environ.get("WEINGARTEN_LIEW_DOME"))
    ap.add_argument("--methods", nargs="+", default=["SLSQP"])
    ap.add_argument("--no-peer", action="store_true", help="leave jax_fdm out")
    ap.add_argument("--out", default=str(ROOT / "reports" / "benchmarks" / "dome.json"))
    a = ap.parse_args(argv)
    if not a.dome or not Path(a.dome).exists():
        ap.error(
            "give the mesh: --dome PATH or WEINGARTEN_LIEW_DOME (jax_fdm's tests/data/"
            "liew_dome.json, in its GitHub repository, not in its sdist)"
        )
    from weingarten.io.networks import read_network
    from weingarten.report.environment import environment, linear_algebra_line
    from weingarten.solvers import solve_linear

    nw = read_network(a.dome)
    X0 = nw.net.nodes
    free = np.flatnonzero(~nw.net.fixed.all(axis=1))
    base = metrics(solve_linear(nw.net).nodes, X0, free, nw.net.springs, nw.net.q)
    out = {
        "settings": vars(a),
        "environment": environment(),
        "mesh": {
            "file": Path(a.dome).name,
            "sha256": hashlib.sha256(Path(a.dome).read_bytes()).hexdigest(),
            "nodes": len(X0),
            "edges": len(nw.net.springs),
            "free": len(free),
        },
        "paper": PAPER,
        "base": base,
        "rows": [],
    }
    print(
        f"base case: load path {base['load_path']:.2f} (paper {PAPER['before']}), lengths "
        f"{base['length_min']:.3f}-{base['length_max']:.3f} m, band violation "
        f"{base['band_violation']:.3f} m (the start is outside the band)"
    )
    for m in a.methods:
        out["rows"].append(ours(a.dome, m))
    if not a.no_peer:
        out["rows"].append(_peer(a.dome))
    for r in out["rows"]:
        if "failed" in r:
            print(f"{r['solver']:>20}: failed: {r['failed']}")
            continue
        lp = r.get("load_path", float("nan"))
        print(
            f"{r['solver']:>20}: {r['seconds']:7.1f} s, load path {lp:.3f} (paper "
            f"{PAPER['after']}), band violation {r.get('band_violation', float('nan')):.2e} m, "
            f"success {r['success']}: {r['message'][:90]}"
        )
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(json.dumps(out, indent=1, default=float))
    print(f"wrote {a.out}")
    print(linear_algebra_line())
    return 0


if __name__ == "__main__":
    sys.exit(main())
