"""Inverse design: weingarten.design against the closed forms and against jax_fdm.

1. Liew's arch (span 10 m, rho = 1 N/m, one shared force density, least load path): for each number
   of vertices, the optimum's rise and load path against the continuum (sqrt(3) d/4, rho
   d^2/sqrt(3)) and the exact discrete optimum (derivations/design.py), with both lumpings of the
   load (ours: rho d/(nv - 1) on each interior node; jax_fdm's test_arch_benchmark: rho d/nv on
   every node); jax_fdm's constrained_fdm (L-BFGS-B, tol 1e-9, as its test) on the same problem,
   first call (a fresh process: import, build and compilation included) and warm call (the same call
   again), against ours (first and warm in one process).
2. The cost of a gradient on springs-only grids up to 100k nodes: the direct solve (solve_linear),
   the equilibrium with its factorisation (design.solve), the gradient of a scalar goal given it
   (adjoint + chain), and from scratch (design.gradient), minimum of --repeats.
3. A shape fit: a grid relaxed with random q (one per spring), its shape the target, q = 1 to start:
   ours by equilibrium_fit + L-BFGS-B, ours by L-BFGS-B alone, jax_fdm by L-BFGS-B (the same goal:
   every free node to its target point, the same bounds and iteration cap), each with its time,
   iterations and the shape and q errors.

Needs the `bench` extra (jax_fdm).  Writes reports/benchmarks/design.json and prints tables.
Usage: python benchmarks/bench_design.py [--arch 5 10 20 50 100 200 500] [--grad 101 317]
       [--fit 30 100]
       [--fit-iterations 200] [--repeats 3]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from weingarten.gallery.design_cases import RHO, SPAN  # noqa: E402


# ---------------------------------------------------------------------- jax_fdm, in its own process
def _jax_arch(nvs):
    """jax_fdm's test_arch_benchmark problem for each nv: (rise, load path, seconds) of each
    call."""
    from math import fabs

    t0 = time.perf_counter()
    from jax_fdm.datastructures import FDNetwork
    from jax_fdm.equilibrium import constrained_fdm
    from jax_fdm.goals import NetworkLoadPathGoal
    from jax_fdm.losses import Loss, PredictionError
    from jax_fdm.optimization import LBFGSB
    from jax_fdm.parameters import EdgeGroupForceDensityParameter

    out = {"import_seconds": time.perf_counter() - t0, "rows": []}
    for nv in nvs:
        for call in ("first", "warm"):
            t = time.perf_counter()
            net = FDNetwork()
            for node in range(nv):
                net.add_node(node, x=-SPAN / 2 + SPAN * node / (nv - 1), y=0.0, z=0.0)
            for node in range(nv - 1):
                net.add_edge(node, node + 1)
            net.node_support(key=0)
            net.node_support(key=nv - 1)
            net.edges_forcedensities(-10.0, keys=net.edges())
            net.nodes_loads([0.0, -RHO * SPAN / nv, 0.0], keys=net.nodes())
            opt = constrained_fdm(
                net,
                optimizer=LBFGSB(),
                loss=Loss(PredictionError([NetworkLoadPathGoal()])),
                parameters=[EdgeGroupForceDensityParameter(list(net.edges()), -1000.0, -1e-3)],
                maxiter=100,
                tol=1e-9,
            )
            sec = time.perf_counter() - t
            rise = fabs(max(opt.nodes_attribute("y"), key=fabs))
            out["rows"].append(
                {"nv": nv, "call": call, "seconds": sec, "rise": rise, "load_path": opt.loadpath()}
            )
    return out


def _jax_fit(n, iterations, seed):
    """jax_fdm's shape fit of the grid problem (``fit_problem``) with L-BFGS-B."""
    from weingarten.gallery.design_cases import fit_problem

    net, Xt, qt, act = fit_problem(n, seed)
    held = net.fixed.all(axis=1)
    t0 = time.perf_counter()
    from jax_fdm.datastructures import FDNetwork
    from jax_fdm.equilibrium import constrained_fdm
    from jax_fdm.goals import NodePointGoal
    from jax_fdm.losses import Loss, SquaredError
    from jax_fdm.optimization import LBFGSB
    from jax_fdm.parameters import EdgeForceDensityParameter

    t1 = time.perf_counter()
    fd = FDNetwork()
    for i, x in enumerate(net.nodes):
        fd.add_node(i, x=float(x[0]), y=float(x[1]), z=float(x[2]))
    for i, j in net.springs:
        fd.add_edge(int(i), int(j))
    fd.nodes_supports([int(i) for i in np.flatnonzero(held)])
    fd.edges_forcedensities(1.0)
    for i in np.flatnonzero(~held):
        fd.node_load(int(i), [0.0, 0.0, float(net.loads[i, 2])])
    edges = list(fd.edges())
    params = [EdgeForceDensityParameter(edges[e], 1e-3, 100.0) for e in act]
    goals = [NodePointGoal(int(i), target=Xt[i].tolist()) for i in np.flatnonzero(~held)]
    t2 = time.perf_counter()
    opt = constrained_fdm(
        fd,
        optimizer=LBFGSB(),
        loss=Loss(SquaredError(goals)),
        parameters=params,
        maxiter=iterations,
        tol=1e-12,
    )
    t3 = time.perf_counter()
    X = np.array([opt.node_coordinates(i) for i in range(len(net.nodes))])
    q = np.array([opt.edge_forcedensity(edges[e]) for e in act])
    return {
        "solver": "jax_fdm L-BFGS-B",
        "n": n,
        "nodes": n * n,
        "parameters": len(act),
        "import_seconds": t1 - t0,
        "build_seconds": t2 - t1,
        "seconds": t3 - t2,
        "iterations_cap": iterations,
        "shape_error": float(np.abs(X - Xt).max()),
        "q_error": float(np.abs(q / qt[act] - 1).max()),
    }


def _our_first(nv):
    """Our first call in a fresh process (its wall time, imports included, is the parent's
    process_seconds)."""
    t0 = time.perf_counter()
    r, _ = our_arch(nv, "jax_fdm", 1e-12)
    return {"nv": nv, "seconds": time.perf_counter() - t0, "load_path": r.objective}


def _jax_arch_first(nv):
    """jax_fdm's first call alone in a fresh process (the parent's process_seconds: imports and
    compilation)."""
    return {"nv": nv, **_jax_arch([nv])["rows"][0]}


def _peer(kind, *args) -> dict | None:
    """Run a jax_fdm part in a fresh process (its first call then includes import and
    compilation)."""
    code = (
        f"import json, sys; sys.path.insert(0, {str(ROOT)!r}); sys.path.insert(0, "
        f"{str(ROOT / 'benchmarks')!r}); import bench_design as b; print('RESULT' + "
        f"json.dumps(b.{kind}(*{list(args)!r})))"
    )
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    wall = time.perf_counter() - t0
    for line in p.stdout.splitlines():
        if line.startswith("RESULT"):
            out = json.loads(line[6:])
            out["process_seconds"] = wall  # the whole fresh process: start, imports, the call(s)
            return out
    return {"failed": (p.stderr.strip().splitlines() or ["no output"])[-1]}


# ---------------------------------------------------------------------- ours
def our_arch(nv, lumping, tol):
    from weingarten.gallery.design_cases import optimise_arch

    t = time.perf_counter()
    r, _ = optimise_arch(nv, lumping, tol=tol)
    return r, time.perf_counter() - t


def our_fit(n, iterations, seed, start):
    from weingarten.design import goals as G
    from weingarten.design import optimise
    from weingarten.design import parameters as P
    from weingarten.gallery.design_cases import fit_problem

    net, Xt, qt, act = fit_problem(n, seed)
    free = np.flatnonzero(~net.fixed.all(axis=1))
    t = time.perf_counter()
    r = optimise(
        net,
        [P.force_densities(act, lower=1e-3, upper=100.0)],
        [G.target_positions(free, Xt[free])],
        method="L-BFGS-B",
        start=start,
        max_iterations=iterations,
    )
    sec = time.perf_counter() - t
    return {
        "solver": "weingarten " + ("equilibrium_fit + L-BFGS-B" if start else "L-BFGS-B"),
        "n": n,
        "nodes": n * n,
        "parameters": len(act),
        "seconds": sec,
        "iterations": r.iterations,
        "solves": r.solves,
        "iterations_cap": iterations,
        "shape_error": float(np.abs(r.nodes - Xt).max()),
        "q_error": float(np.abs(r.theta / qt[act] - 1).max()),
        "message": r.message,
    }


def gradient_cost(n, repeats):
    """Seconds of a direct solve, of the equilibrium with its factorisation, of a gradient given it
    and from scratch, on an n x n springs-only grid (q random per spring, the goal sum |x - t|^2 of
    every node)."""
    from tests.nets import grid
    from weingarten.design import goals as G
    from weingarten.design import gradient, solve
    from weingarten.design import parameters as P
    from weingarten.design.optimise import Objective
    from weingarten.solvers.direct import solve_linear

    rng = np.random.default_rng(1)
    net, _ = grid(n)
    net.q[:] = rng.uniform(0.5, 2.0, len(net.q))
    net.loads[:, 2] = -0.1
    goal = G.Target(G.Positions(), 1.0, "", (net.nodes + 0.01).reshape(-1))
    best = {"direct": np.inf, "solve": np.inf, "gradient_given": np.inf, "gradient_scratch": np.inf}
    for _ in range(repeats):
        t = time.perf_counter()
        solve_linear(net)
        best["direct"] = min(best["direct"], time.perf_counter() - t)
        t = time.perf_counter()
        eq = solve(net)
        best["solve"] = min(best["solve"], time.perf_counter() - t)
        prob = Objective(net, [P.force_densities()], [goal])
        theta = prob.params.values(net)
        prob._cache = {theta.tobytes(): {"eq": eq}}
        t = time.perf_counter()
        prob.objective(theta)
        best["gradient_given"] = min(best["gradient_given"], time.perf_counter() - t)
        t = time.perf_counter()
        gradient(net, [P.force_densities()], [goal])
        best["gradient_scratch"] = min(best["gradient_scratch"], time.perf_counter() - t)
    return {
        "n": n,
        "nodes": n * n,
        "springs": len(net.springs),
        **{k + "_seconds": v for k, v in best.items()},
        "gradient_over_direct": best["gradient_scratch"] / best["direct"],
        "given_over_direct": best["gradient_given"] / best["direct"],
    }


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--arch", type=int, nargs="+", default=[5, 10, 20, 50, 100, 200, 500])
    ap.add_argument("--grad", type=int, nargs="+", default=[101, 317])
    ap.add_argument("--fit", type=int, nargs="+", default=[30, 100])
    ap.add_argument("--fit-iterations", type=int, default=200)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--seed", type=int, default=4)
    ap.add_argument("--no-peer", action="store_true", help="leave jax_fdm out")
    ap.add_argument(
        "--sections",
        nargs="+",
        default=["arch", "grad", "fit"],
        choices=["arch", "grad", "fit"],
        help="the parts to run; the others are kept from the existing --out file (the 10k-node "
        "jax_fdm fit takes about 27 minutes)",
    )
    ap.add_argument("--out", default=str(ROOT / "reports" / "benchmarks" / "design.json"))
    a = ap.parse_args(argv)
    from weingarten.report.environment import environment, linear_algebra_line

    out = {"settings": vars(a), "environment": environment()}
    old = json.loads(Path(a.out).read_text()) if Path(a.out).exists() else {}
    kept = {
        "arch": ("arch", "arch_jax_fdm", "arch_first_call", "arch_jax_fdm_first_call"),
        "grad": ("gradient_cost",),
        "fit": ("shape_fit",),
    }
    for sec, keys in kept.items():
        if sec not in a.sections:
            for k in keys:
                out[k] = old.get(k)
            out.setdefault("kept_from_earlier_run", []).append(sec)

    if "arch" in a.sections:
        _arch(a, out)
    if "grad" in a.sections:
        out["gradient_cost"] = [gradient_cost(n, a.repeats) for n in a.grad]
    for r in out.get("gradient_cost") or []:
        print(
            f"grid {r['n']}^2: direct {r['direct_seconds']:.3f} s, solve+factors "
            f"{r['solve_seconds']:.3f} s, gradient given it {r['gradient_given_seconds']:.3f} s, "
            f"from scratch {r['gradient_scratch_seconds']:.3f} s ({r['gradient_over_direct']:.2f}x "
            f"the direct solve)"
        )
    if "fit" in a.sections:
        fits = []
        for n in a.fit:
            fits.append(our_fit(n, a.fit_iterations, a.seed, "equilibrium"))
            fits.append(our_fit(n, a.fit_iterations, a.seed, None))
            if not a.no_peer:
                fits.append(_peer("_jax_fit", n, a.fit_iterations, a.seed))
        out["shape_fit"] = fits
    for r in out.get("shape_fit") or []:
        if "failed" in r:
            print(f"  failed: {r['failed']}")
            continue
        print(
            f"fit {r['n']}^2 {r['solver']:>36}: {r['seconds']:8.2f} s, shape error "
            f"{r['shape_error']:.2e} m, q error {r['q_error']:.2e}"
        )
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(json.dumps(out, indent=1, default=float))
    print(f"wrote {a.out}")
    print(linear_algebra_line())  # the BLAS the peers ran on, and its threads
    return 0


def _arch(a, out):
    """Section 1 of the module docstring, into out."""
    from weingarten.gallery.design_cases import arch_study

    our_arch(5, "consistent", 1e-12)  # warm-up (imports)
    rows = arch_study(a.arch)
    for r in rows:
        r.pop("history")
        r["warm_seconds"] = min(our_arch(r["nv"], r["lumping"], 1e-12)[1] for _ in range(a.repeats))
    out["arch"] = rows
    out["arch_first_call"] = [_peer("_our_first", nv) for nv in a.arch if nv <= 200]
    out["arch_jax_fdm_first_call"] = (
        None if a.no_peer else [_peer("_jax_arch_first", nv) for nv in a.arch if nv <= 200]
    )
    out["arch_jax_fdm"] = (
        None if a.no_peer else _peer("_jax_arch", [nv for nv in a.arch if nv <= 200])
    )
    print(
        f"{'nv':>5} {'lumping':>10} {'rise err':>10} {'LP err':>10} "
        f"{'vs discrete':>11} {'its':>4} {'warm s':>8}"
    )
    for r in rows:
        print(
            f"{r['nv']:5d} {r['lumping']:>10} {r['rise_error']:10.2e} {r['load_path_error']:10.2e} "
            f"{r['load_path_vs_discrete']:11.1e} {r['iterations']:4d} {r['warm_seconds']:8.4f}"
        )
    if out["arch_jax_fdm"] and "rows" in out["arch_jax_fdm"]:
        for r in out["arch_jax_fdm"]["rows"]:
            print(
                f"  jax_fdm nv={r['nv']} {r['call']}: {r['seconds']:.3f} "
                f"s, rise {r['rise']:.9f}, LP {r['load_path']:.9f}"
            )
    for r in out["arch_first_call"]:
        print(
            f"  weingarten first call (fresh process) nv={r.get('nv')}: "
            f"{r.get('seconds', float('nan')):.3f} s, the process "
            f"{r.get('process_seconds', float('nan')):.3f} s"
        )
    for r in out["arch_jax_fdm_first_call"] or []:
        print(
            f"  jax_fdm first call (fresh process) nv={r.get('nv')}: "
            f"{r.get('seconds', float('nan')):.3f} s, the process "
            f"{r.get('process_seconds', float('nan')):.3f} s"
        )


if __name__ == "__main__":
    sys.exit(main())
