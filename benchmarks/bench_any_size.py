"""Any net at any size: its benchmark table rerun with the new columns, in one process, every method
to the same tolerance (1e-10 of the residual), errors against CHOLMOD (SuperLU where scikit-sparse
is missing).

Springs-only n x n grids (q = 1, saddle boundary held), per method the minimum of the repeats after
a warm-up (a method whose warm-up took over SLOW seconds is timed by that run alone):

  cholmod            scikit-sparse's CHOLMOD: one factorisation of L_FF, the three coordinates
                     together
  superlu once       scipy's SuperLU, the same
  solve_linear       weingarten.solve_linear (its backend recorded)
  pyamg SA-CG        solve_multilevel(backend='pyamg'): pyamg's smoothed aggregation preconditioning
                     CG
  weingarten SA-CG   solve_multilevel(): our own (weingarten.solvers.amg), the coordinates together
  relax dr           dynamic relaxation (relax(method='dr'))
  relax nested       relax_nested on the grid hierarchy (prolong_grid)

then a random Delaunay net of q over 3 decades (--delaunay points; cholmod against our multigrid),
and the catenoid film (scene catenoid-film, n_around = --film, 16,640 nodes at 320): dynamic
relaxation, Newton with a factorisation per step, Newton's Krylov steps on an earlier factorisation
and Newton-Krylov with the multigrid preconditioner (weingarten.solvers.krylov); the catenoid film
of 250,000 nodes alone and with cables along every 10th meridian (--large-film); our multigrid's
iterations from 101^2 to 2001^2 (--refine); and the multilevel solver's memory at the largest grid
(tracemalloc peak of solve_multilevel against 400 bytes per node plus 60 per spring).

Prints the tables and writes reports/benchmarks/any_size.json (the report's section 6 reads it).
Usage: python benchmarks/bench_any_size.py [--sizes 101 301 1001] [--repeats 3] [--delaunay 1000000]
       [--film 320] [--large-film 1250] [--refine 101 ... 2001]
       [--parts grid memory iterations film film250k delaunay]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import weingarten as wg  # noqa: E402
from benchmarks.bench_direct import once  # noqa: E402
from tests.nets import delaunay, grid  # noqa: E402
from weingarten.report.environment import environment, linear_algebra_line  # noqa: E402
from weingarten.solvers.factor import have_cholmod  # noqa: E402
from weingarten.solvers.multilevel import solve_multilevel  # noqa: E402
from weingarten.solvers.nested import prolong_grid, relax_nested  # noqa: E402

SLOW = 20.0
#: the tables, in the order they run
PARTS = ("grid", "memory", "iterations", "film", "film250k", "delaunay")


def timed(fn, repeats):
    """(best seconds, output, number of timed runs): the warm-up run, then the repeats unless it was
    slow."""
    t0 = time.perf_counter()
    out = fn()
    first = time.perf_counter() - t0
    if first > SLOW:
        return first, out, 1
    best = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out, repeats


def _have_pyamg():
    try:
        import pyamg  # noqa: F401

        return True
    except ImportError:
        return False


def grids(sizes, repeats):
    rows = []
    direct = "cholmod" if have_cholmod() else "superlu"
    for n in sizes:
        net, _ = grid(n)
        hier = [n]
        while (hier[-1] - 1) % 2 == 0 and hier[-1] > 40:
            hier.append((hier[-1] - 1) // 2 + 1)
        hier = hier[::-1]
        nets = [grid(s)[0] for s in hier[:-1]] + [net]
        methods = {}
        if have_cholmod():
            methods["cholmod"] = lambda: once(net, "cholmod")
        methods["superlu once"] = lambda: once(net, "superlu")
        methods["solve_linear"] = lambda: wg.solve_linear(net)
        if _have_pyamg():
            methods["pyamg SA-CG"] = lambda: solve_multilevel(net, tol=1e-10, backend="pyamg")
        methods["weingarten SA-CG"] = lambda: solve_multilevel(net, tol=1e-10)
        methods["relax dr"] = lambda: wg.relax(net, tol=1e-10, method="dr")
        methods["relax nested"] = lambda: relax_nested(
            nets, lambda k, X: prolong_grid(X, hier[k - 1]), tol=1e-10
        )
        ref, out_rows = None, []
        for name, fn in methods.items():
            t, out, runs = timed(fn, repeats)
            X = (
                out.nodes
                if hasattr(out, "converged")
                else (out[0] if isinstance(out, tuple) else out)
            )
            if ref is None:
                ref = X
            extra = {"n": n, "nodes": net.n_nodes}
            stats = getattr(out, "stats", {})
            if "cg_iterations" in stats:
                extra.update(
                    iterations=max(stats["cg_iterations"]),
                    levels=stats["levels"],
                    setup_seconds=stats["setup_seconds"],
                )
            elif hasattr(out, "converged"):
                extra.update(iterations=int(out.iterations), converged=bool(out.converged))
            if "backend" in stats:
                extra["backend"] = stats["backend"]
            out_rows.append(
                {
                    "table": "grid",
                    "method": name,
                    "seconds": t,
                    "runs": runs,
                    "error": float(np.abs(X - ref).max()),
                    **extra,
                }
            )
        best = min(r["seconds"] for r in out_rows)
        for r in out_rows:
            r["over_best"] = r["seconds"] / best
            r["over_direct"] = r["seconds"] / out_rows[0]["seconds"]
            print(
                f"{n:5d}^2 {r['method']:17s} {r['seconds']:9.3f} s  error {r['error']:.1e}  "
                f"x{r['over_direct']:.2f} of {direct}"
                + (f"  ({r['iterations']} iterations)" if "iterations" in r else ""),
                flush=True,
            )
        rows += out_rows
    return rows


def memory(n):
    """tracemalloc peak (bytes) of solve_multilevel on the n x n grid, against 400 B/node + 60
    B/spring."""
    net, _ = grid(n)
    solve_multilevel(grid(21)[0])  # compiled, untimed, outside the trace
    tracemalloc.start()
    base = tracemalloc.get_traced_memory()[0]
    solve_multilevel(net, tol=1e-10)
    peak = tracemalloc.get_traced_memory()[1] - base
    tracemalloc.stop()
    budget = 400 * net.n_nodes + 60 * len(net.springs)
    row = {
        "table": "memory",
        "n": n,
        "nodes": net.n_nodes,
        "springs": len(net.springs),
        "peak_bytes": peak,
        "bytes_per_node": peak / net.n_nodes,
        "budget_bytes": budget,
        "over_budget": peak / budget,
    }
    print(
        f"memory {n}^2: peak {peak / 1e6:.1f} MB = {row['bytes_per_node']:.0f} B/node; budget "
        f"{budget / 1e6:.1f} MB (x{row['over_budget']:.2f})",
        flush=True,
    )
    return [row]


def delaunay_net(points, repeats):
    net, _ = delaunay(points, q_decades=3)
    rows = []
    methods = {
        "cholmod" if have_cholmod() else "superlu once": lambda: once(
            net, "cholmod" if have_cholmod() else "superlu"
        ),
        "weingarten SA-CG": lambda: solve_multilevel(net, tol=1e-10),
    }
    ref = None
    for name, fn in methods.items():
        try:
            t, out, runs = timed(fn, repeats)
        except Exception as exc:  # a failed run is recorded, not dropped
            rows.append(
                {
                    "table": "delaunay",
                    "method": name,
                    "nodes": net.n_nodes,
                    "failed": f"{type(exc).__name__}: {exc}",
                }
            )
            print(f"delaunay {name}: FAILED {exc}", flush=True)
            continue
        X = out.nodes if hasattr(out, "stats") else (out[0] if isinstance(out, tuple) else out)
        ref = X if ref is None else ref
        r = {
            "table": "delaunay",
            "method": name,
            "nodes": net.n_nodes,
            "springs": len(net.springs),
            "seconds": t,
            "runs": runs,
            "error": float(np.abs(X - ref).max()),
        }
        if "cg_iterations" in getattr(out, "stats", {}):
            r.update(
                iterations=max(out.stats["cg_iterations"]),
                levels=out.stats["levels"],
                setup_seconds=out.stats["setup_seconds"],
            )
        rows.append(r)
        print(
            f"delaunay {net.n_nodes} nodes {name:17s} {t:9.3f} s  error {r['error']:.1e}"
            + (f"  ({r['iterations']} iterations)" if "iterations" in r else ""),
            flush=True,
        )
    return rows


def film(n_around, repeats):
    from weingarten import scenes

    sc = scenes.get("catenoid-film")
    setup = sc.build(sc.resolve({"n_around": n_around}))
    net = setup.net
    rows, ref = [], None
    methods = {
        "relax dr": lambda: wg.relax(net, tol=1e-11, method="dr"),
        "newton direct": lambda: wg.newton(net, tol=1e-11, linear="direct"),
        "newton krylov": lambda: wg.newton(net, tol=1e-11, linear="krylov"),
        "newton-krylov multigrid": lambda: wg.relax(net, tol=1e-11, method="newton-krylov"),
    }
    for name, fn in methods.items():
        t, out, runs = timed(fn, repeats)
        ref = out.nodes if ref is None else ref
        r = {
            "table": "film",
            "method": name,
            "nodes": net.n_nodes,
            "seconds": t,
            "runs": runs,
            "iterations": int(out.iterations),
            "converged": bool(out.converged),
            "residual": float(out.residual),
            "factorisations": int(out.stats["factorisations"]),
            "krylov_iterations": int(out.stats["krylov_iterations"]),
            "difference": float(np.abs(out.nodes - ref).max()),
        }
        rows.append(r)
        print(
            f"catenoid film {net.n_nodes} nodes {name:14s} {t:8.3f} s  {r['iterations']} "
            f"iterations  residual {r['residual']:.1e}  |x - relax| {r['difference']:.1e}",
            flush=True,
        )
    return rows


def iterations_under_refinement(sizes):
    """Our multigrid's CG iterations to 1e-10 on the saddle grid's L_FF from 101^2 to 2001^2 (4 M
    unknowns; built as the 5-point Laplacian directly, without a Net, to keep the largest in
    memory), the held boundary's right- hand side, its error against the exact discrete solution x,
    y, x^2 - y^2, and the setup and solve times (one run each)."""
    import scipy.sparse as sps

    from weingarten.solvers import amg

    rows = []
    amg.solve(sps.identity(200, format="csr") * 2.0, np.ones((200, 3)))  # compiled, untimed
    for n in sizes:
        m = n - 2
        L1 = sps.diags([-np.ones(m - 1), 2 * np.ones(m), -np.ones(m - 1)], [-1, 0, 1])
        A = (sps.kron(sps.identity(m), L1) + sps.kron(L1, sps.identity(m))).tocsr()
        g = np.linspace(-1, 1, n)
        X, Y = np.meshgrid(g, g, indexing="ij")
        Zb = X**2 - Y**2
        B = np.zeros((m, m, 3))
        for c, Fc in enumerate((X, Y, Zb)):
            B[0, :, c] += Fc[0, 1:-1]
            B[-1, :, c] += Fc[-1, 1:-1]
            B[:, 0, c] += Fc[1:-1, 0]
            B[:, -1, c] += Fc[1:-1, -1]
        t0 = time.perf_counter()
        h = amg.hierarchy(A)
        ts = time.perf_counter() - t0
        t0 = time.perf_counter()
        sol = amg.solve(A, B.reshape(-1, 3), tol=1e-10, h=h)
        tsol = time.perf_counter() - t0
        exact = np.stack([X[1:-1, 1:-1].ravel(), Y[1:-1, 1:-1].ravel(), Zb[1:-1, 1:-1].ravel()], 1)
        r = {
            "table": "iterations",
            "n": n,
            "unknowns": m * m,
            "iterations": max(sol.iterations),
            "levels": len(h.levels),
            "operator_complexity": h.operator_complexity,
            "setup_seconds": ts,
            "solve_seconds": tsol,
            "error": float(np.abs(sol.X - exact).max()),
        }
        rows.append(r)
        print(
            f"refinement {n}^2: {r['iterations']} iterations, {r['levels']} levels, setup {ts:.2f} "
            f"s, solve {tsol:.2f} s, error {r['error']:.1e}",
            flush=True,
        )
        del A, B, h, sol
    return rows


LARGE_CASES = ("film", "film with cables", "film on a spring net")


def large_films(n_around, repeats, which=LARGE_CASES):
    """The catenoid film of n_around x (n_around / 2pi + 1) nodes (250,000 at 1250): alone; with
    zero-length springs (q = T = 1 N/m) along every 10th meridian (a film and cable net, whose cable
    nodes have next to no stiffness around the rings); and on a net of zero-length springs on every
    mesh edge (q = T = 1 N/m: a membrane over a cable net); dynamic relaxation against Newton-Krylov
    with the multigrid preconditioner, to 1e-10."""
    from weingarten.gallery.nets import tube

    nl = int(round(n_around / (2 * np.pi)))
    m = tube(n_around, nl, 1.0, 1.0)
    idx = np.arange(n_around * (nl + 1)).reshape(n_around, nl + 1)[::10]
    springs = np.stack([idx[:, :-1].ravel(), idx[:, 1:].ravel()], 1)
    make = {
        "film": lambda: wg.Net(nodes=m.nodes.copy(), triangles=m.triangles, triangle_stress=1.0),
        "film with cables": lambda: wg.Net(
            nodes=m.nodes.copy(), triangles=m.triangles, triangle_stress=1.0, springs=springs, q=1.0
        ),
        "film on a spring net": lambda: wg.Net(
            nodes=m.nodes.copy(), triangles=m.triangles, triangle_stress=1.0, springs=m.edges, q=1.0
        ),
    }
    rows = []
    for case in which:
        net = make[case]().fix(m.boundary)
        ref = None
        for name, fn in (
            ("newton-krylov multigrid", lambda: wg.relax(net, tol=1e-10, method="newton-krylov")),
            ("relax dr", lambda: wg.relax(net, tol=1e-10, method="dr", max_iterations=400_000)),
        ):
            t, out, runs = timed(fn, repeats)
            ref = out.nodes if ref is None else ref
            r = {
                "table": "film250k",
                "case": case,
                "method": name,
                "nodes": net.n_nodes,
                "seconds": t,
                "runs": runs,
                "iterations": int(out.iterations),
                "converged": bool(out.converged),
                "residual": float(out.residual),
                "krylov_iterations": int(out.stats["krylov_iterations"]),
                "difference": float(np.abs(out.nodes - ref).max()),
            }
            rows.append(r)
            print(
                f"{case} {net.n_nodes} nodes {name:24s} {t:8.2f} s  {r['iterations']} iterations "
                f"({r['krylov_iterations']} GMRES)  residual {r['residual']:.1e}  |x - nk| "
                f"{r['difference']:.1e}",
                flush=True,
            )
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[101, 301, 1001])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--delaunay", type=int, default=1_000_000)
    ap.add_argument("--film", type=int, default=320)
    ap.add_argument("--refine", type=int, nargs="+", default=[101, 201, 401, 801, 1001, 1601, 2001])
    ap.add_argument(
        "--large-film", type=int, default=1250, help="n_around of the large films (250,000 nodes)"
    )
    ap.add_argument(
        "--large-cases", nargs="+", default=list(LARGE_CASES), choices=list(LARGE_CASES)
    )
    ap.add_argument(
        "--parts",
        nargs="+",
        default=list(PARTS),
        choices=list(PARTS),
        help="run these tables only, replacing them in an existing --out (the others kept, with "
        "the run each came from)",
    )
    ap.add_argument("--out", default=str(ROOT / "reports" / "benchmarks" / "any_size.json"))
    a = ap.parse_args(argv)
    run_parts = {
        "grid": lambda: grids(a.sizes, a.repeats),
        "memory": lambda: memory(max(a.sizes)),
        "iterations": lambda: iterations_under_refinement(a.refine),
        "film": lambda: film(a.film, a.repeats) if a.film else [],
        "film250k": lambda: (
            large_films(a.large_film, a.repeats, a.large_cases) if a.large_film else []
        ),
        "delaunay": lambda: delaunay_net(a.delaunay, a.repeats) if a.delaunay else [],
    }
    stamp = time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime())
    rows = []
    for part in PARTS:
        if part in a.parts:
            rows += [{**r, "run": stamp} for r in run_parts[part]()]
    old = Path(a.out)
    if set(a.parts) != set(PARTS) and old.exists():
        kept = [
            r
            for r in json.loads(old.read_text())["rows"]
            if r["table"] not in a.parts
            or (r["table"] == "film250k" and r.get("case") not in a.large_cases)
        ]
        rows = kept + rows
    data = {
        "rows": rows,
        "repeats": a.repeats,
        "slow": SLOW,
        "cholmod": have_cholmod(),
        "pyamg": _have_pyamg(),
        "tolerance": 1e-10,
        "environment": environment(),
    }
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(json.dumps(data, indent=1, default=str))
    print(f"wrote {a.out}")
    print(linear_algebra_line())  # the BLAS the peers ran on, and its threads


if __name__ == "__main__":
    main()
