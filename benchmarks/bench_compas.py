"""Springs-only n x n grids (q = 1, saddle boundary): weingarten against compas_dr at the same
residual.

compas_dr (the COMPAS dynamic relaxation, numpy + scipy, Runge-Kutta steps) stops when the 2-norm of
its free residual vector falls below tol1; we set tol1 = target x the largest member force and then
measure the residual it actually reached in our definition (the largest out-of-balance force at a
node over the largest member force), and run weingarten.relax to that same residual.  After an
untimed warm-up on a small grid (so numba's compile time is not counted) every solver is timed as
the minimum of --repeats runs (the same count for both, so machine noise favours neither); compas_dr
gets an iteration cap (a capped run is recorded with its residual, not dropped).  Needs the `bench`
extra: pip install -e ".[bench]".

Prints a table and writes reports/benchmarks/compas_dr.json.
Odd sizes (51, 101, 201) also get the nested relaxation (weingarten.solvers.nested) to the same
residual.
Usage: python benchmarks/bench_compas.py [--sizes 51 101 201] [--target 1e-6] [--kmax 200000]
       [--repeats 3]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))


def run_compas(net, target, kmax):
    from weingarten.solvers.peers import compas_dr_solve, residual_of

    t0 = time.perf_counter()
    X, its, capped = compas_dr_solve(net, target, kmax=kmax)
    sec = time.perf_counter() - t0
    return {"seconds": sec, "iterations": its, "residual": residual_of(net, X), "capped": capped}, X


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[51, 101])
    ap.add_argument("--target", type=float, default=1e-6)
    ap.add_argument("--kmax", type=int, default=200000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", default=str(ROOT / "reports" / "benchmarks" / "compas_dr.json"))
    a = ap.parse_args(argv)
    try:
        import compas_dr  # noqa: F401
    except ImportError:
        print("compas_dr is not installed: pip install -e '.[bench]'", file=sys.stderr)
        return 1
    from nets import grid

    import weingarten as wg

    wg.relax(grid(10)[0], tol=1e-6)  # warm-up: compile outside the timings
    rows = []
    for n in a.sizes:
        net, _ = grid(n)
        runs = [run_compas(net, a.target, a.kmax) for _ in range(max(1, a.repeats))]
        c, Xc = min(runs, key=lambda cr: cr[0]["seconds"])
        ours = np.inf
        for _ in range(max(1, a.repeats)):
            t0 = time.perf_counter()
            r = wg.relax(net, tol=max(c["residual"], 1e-15), method="dr")
            ours = min(ours, time.perf_counter() - t0)
        X = wg.solve_linear(net).nodes
        nested = None
        if (n - 1) % 2 == 0:  # coarse-to-fine starts on the (2^k + 1)-halving hierarchy
            from weingarten.solvers.nested import prolong_grid, relax_nested

            sizes = [n]
            while (sizes[-1] - 1) % 2 == 0 and sizes[-1] > 40:
                sizes.append((sizes[-1] - 1) // 2 + 1)
            sizes = sizes[::-1]
            nets = [grid(s_)[0] for s_ in sizes[:-1]] + [net]
            rns = [
                relax_nested(
                    nets,
                    lambda k, Xc: prolong_grid(Xc, sizes[k - 1]),
                    tol=max(c["residual"], 1e-15),
                )
                for _ in range(max(1, a.repeats))
            ]
            rn = min(rns, key=lambda r_: r_.seconds)
            nested = {
                "seconds": rn.seconds,
                "residual": rn.residual,
                "converged": rn.converged,
                "levels": [s_ for s_ in sizes],
            }
        rows.append(
            {
                "n": n,
                "nodes": net.n_nodes,
                "springs": len(net.springs),
                "compas_dr": c,
                "weingarten": {
                    "seconds": ours,
                    "iterations": r.iterations,
                    "residual": r.residual,
                    "converged": r.converged,
                },
                "speedup": c["seconds"] / ours,
                "nested": nested,
                "speedup_nested": c["seconds"] / nested["seconds"] if nested else None,
                "max_diff_compas_vs_direct": float(np.abs(Xc - X).max()),
                "max_diff_weingarten_vs_direct": float(np.abs(r.nodes - X).max()),
            }
        )
    print(
        f"{'grid':>7} {'compas_dr s':>11} {'its':>7} {'residual':>9} {'weingarten s':>12} "
        f"{'its':>6} {'residual':>9} {'speedup':>8} {'nested s':>9} {'speedup':>8}"
    )
    for row in rows:
        c, w = row["compas_dr"], row["weingarten"]
        print(
            f"{row['n']:>5}^2 {c['seconds']:>11.2f} "
            f"{c['iterations']:>7}{'*' if c['capped'] else ' '}{c['residual']:>9.1e} "
            f"{w['seconds']:>12.3f} {w['iterations']:>6} {w['residual']:>9.1e} "
            f"{row['speedup']:>8.0f}"
            + (
                f" {row['nested']['seconds']:>9.3f} {row['speedup_nested']:>8.0f}"
                if row["nested"]
                else ""
            )
        )
    print("* iteration cap reached")
    from weingarten.report.environment import environment, linear_algebra_line

    out = Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(
        json.dumps(
            {
                "benchmark": "compas_dr",
                "target": a.target,
                "repeats": a.repeats,
                "rows": rows,
                "environment": environment(),
            },
            indent=1,
        )
    )
    print(f"wrote {out}")
    print(linear_algebra_line())  # the BLAS the peers ran on, and its threads
    return 0


if __name__ == "__main__":
    sys.exit(main())
