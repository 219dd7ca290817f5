"""The direct reference at its best: springs-only n x n grids (q = 1, saddle boundary held
in all three coordinates), one process, the minimum of repeats after a warm-up, errors against
CHOLMOD:

  cholmod        scikit-sparse's CHOLMOD: one factorisation of L_FF, the three coordinates solved
                 together
  superlu once   scipy's SuperLU: one factorisation, the three coordinates together
  per coordinate SuperLU once per coordinate (what solve_linear did before: three factorisations of
  one matrix)
  solve_linear   weingarten.solve_linear now (its backend and factorisations recorded)
  pyamg SA-CG    weingarten.solvers.multilevel.solve_multilevel to 1e-10 relative residual per
                 coordinate (smoothed aggregation preconditioning CG; its iterations recorded)

Prints a table and writes reports/benchmarks/direct.json (read by the report).
Usage: python benchmarks/bench_direct.py [--sizes 101 301 1001] [--repeats 3]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
from scipy.sparse.linalg import splu

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import weingarten as wg  # noqa: E402
from tests.nets import grid  # noqa: E402
from weingarten.report.environment import environment, linear_algebra_line  # noqa: E402
from weingarten.solvers.direct import laplacian  # noqa: E402
from weingarten.solvers.factor import factorise, have_cholmod  # noqa: E402


def _system(net):
    Lp = laplacian(net).tocsc()
    F = np.flatnonzero(~net.fixed[:, 0])
    H = np.flatnonzero(net.fixed[:, 0])
    LF = Lp[F]
    rhs = net.loads[F] - LF[:, H] @ net.nodes[H]
    return LF[:, F].tocsc(), rhs, F


def per_coordinate(net):
    """solve_linear as it was before one factorisation served all coordinates: SuperLU of L_FF once
    per coordinate."""
    Lp = laplacian(net).tocsc()
    X = net.nodes.copy()
    for c in range(3):
        F = np.flatnonzero(~net.fixed[:, c])
        H = np.flatnonzero(net.fixed[:, c])
        X[F, c] = splu(Lp[F][:, F].tocsc()).solve(net.loads[F, c] - Lp[F][:, H] @ net.nodes[H, c])
    return X


def once(net, backend):
    A, rhs, F = _system(net)
    X = net.nodes.copy()
    X[F] = factorise(A, symmetric=True, backend=backend).solve(rhs)
    return X


def timed(fn, repeats):
    fn()  # warm-up
    best, out = np.inf, None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def run(sizes, repeats):
    rows = []
    for n in sizes:
        net, _ = grid(n)
        methods = {
            "superlu once": lambda: once(net, "superlu"),
            "per coordinate": lambda: per_coordinate(net),
            "solve_linear": lambda: wg.solve_linear(net),
        }
        if have_cholmod():
            methods = {"cholmod": lambda: once(net, "cholmod"), **methods}
        try:
            from weingarten.solvers.multilevel import solve_multilevel

            methods["pyamg SA-CG"] = lambda: solve_multilevel(net, tol=1e-10)
        except ImportError:
            pass
        res = {}
        for name, fn in methods.items():
            t, out = timed(fn, repeats)
            X = out.nodes if hasattr(out, "stats") else (out[0] if isinstance(out, tuple) else out)
            res[name] = {"seconds": t, "X": X}
            if name == "solve_linear":
                res[name].update(
                    backend=out.stats["backend"], factorisations=out.stats["factorisations"]
                )
            if name == "pyamg SA-CG":
                res[name].update(
                    iterations=max(out.stats["cg_iterations"]), levels=out.stats["levels"]
                )
        ref = res["cholmod" if "cholmod" in res else "superlu once"]["X"]
        for name, r in res.items():
            row = {
                "n": n,
                "nodes": net.n_nodes,
                "method": name,
                "seconds": r["seconds"],
                "error": float(np.abs(r["X"] - ref).max()),
                "over_best": r["seconds"] / min(v["seconds"] for v in res.values()),
            }
            row.update(
                {
                    k: v
                    for k, v in r.items()
                    if k in ("backend", "factorisations", "iterations", "levels")
                }
            )
            rows.append(row)
            print(
                f"{n:5d}^2 {name:15s} {r['seconds']:9.3f} s  "
                f"error {row['error']:.1e}  x{row['over_best']:.2f}"
                + (
                    f"  ({r['backend']}, {r['factorisations']} factorisation)"
                    if "backend" in r
                    else ""
                )
                + (
                    f"  ({r['iterations']} iterations, {r['levels']} levels)"
                    if "iterations" in r
                    else ""
                ),
                flush=True,
            )
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[101, 301, 1001])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", default=str(ROOT / "reports" / "benchmarks" / "direct.json"))
    a = ap.parse_args(argv)
    rows = run(a.sizes, a.repeats)
    data = {
        "rows": rows,
        "repeats": a.repeats,
        "cholmod": have_cholmod(),
        "environment": environment(),
    }
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(json.dumps(data, indent=1, default=str))
    print(f"wrote {a.out}")
    print(linear_algebra_line())  # the BLAS the peers ran on, and its threads


if __name__ == "__main__":
    main()
