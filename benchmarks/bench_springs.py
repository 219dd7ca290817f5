"""Springs-only n x n grids (q = 1, saddle boundary): DR against the sparse direct solve.

Sizes are odd (101, 301, 1001: one more row and column than 100, 300, 1000) so that the
grids halve exactly for the nested relaxation column (weingarten.solvers.nested.relax_nested).

Prints a table and writes reports/benchmarks/springs_grid.json.  Each size runs in a fresh
process so that peak memory (ru_maxrss) and the cold and warm start are measured honestly:
  cold   first relax with an empty numba cache (compile time included)
  warm   first relax in a fresh process with a warm cache (the goal: 1.5 s at 100^2)
  then   the minimum of several timed runs after one untimed warm-up.
Usage: python benchmarks/bench_springs.py [--sizes 101 301 1001] [--repeats 3]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

CHILD = r"""
import json, resource, sys, time
t_start = time.perf_counter()
import numpy as np
sys.path.insert(0, {tests!r})
import weingarten as wg
from nets import grid
n, repeats = {n}, {repeats}
net, _ = grid(n)
t0 = time.perf_counter()
r = wg.relax(net, tol=1e-10, method="dr")
first = time.perf_counter() - t0
process_first = time.perf_counter() - t_start
times = []
for _ in range(repeats):
    t0 = time.perf_counter()
    r = wg.relax(net, tol=1e-10, method="dr")
    times.append(time.perf_counter() - t0)
best = min(times)
import tracemalloc
tracemalloc.start()
tracemalloc.reset_peak()
base = tracemalloc.get_traced_memory()[0]
r = wg.relax(net, tol=1e-10, method="dr")
traced_peak = tracemalloc.get_traced_memory()[1] - base       # numpy allocations of relax alone
tracemalloc.stop()
from weingarten.solvers.nested import relax_nested, prolong_grid
sizes = [n]
while (sizes[-1] - 1) % 2 == 0 and sizes[-1] > 40:
    sizes.append((sizes[-1] - 1) // 2 + 1)
sizes = sizes[::-1]
nets = [grid(s_)[0] for s_ in sizes[:-1]] + [net]
pro = lambda k, X: prolong_grid(X, sizes[k - 1])
relax_nested(nets, pro, tol=1e-10)
nested = min(relax_nested(nets, pro, tol=1e-10).seconds for _ in range(max(1, repeats)))
rn = relax_nested(nets, pro, tol=1e-10)
# peak before the direct solve
rss_relax = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
tref = []
for _ in range(max(1, repeats)):
    X, td = wg.solve_linear(net); tref.append(td)
err = float(np.abs(r.nodes - X).max())
print(json.dumps(dict(n=n, nodes=net.n_nodes, springs=len(net.springs), iterations=r.iterations,
    converged=r.converged, residual=r.residual, seconds=best, first_call=first,
    process_first=process_first, ms_per_iteration=1e3 * best / r.iterations,
    spring_updates_per_s=len(net.springs) * r.iterations / best,
    direct_seconds=min(tref), max_diff_vs_direct=err, peak_rss_relax_mb=rss_relax,
    relax_traced_peak_mb=traced_peak / 2**20,
    bytes_per_node_plus_40_per_spring=(traced_peak - 40 * len(net.springs)) / net.n_nodes,
    nested_seconds=nested, nested_levels=rn.history["levels"],
    nested_diff_vs_direct=float(np.abs(rn.nodes - X).max()),
    peak_rss_mb=resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)))
"""


def run_child(n, repeats, cache_dir):
    env = dict(
        os.environ, NUMBA_CACHE_DIR=cache_dir, WEINGARTEN_KERNEL_DIR=os.path.join(cache_dir, "k")
    )
    code = CHILD.format(tests=str(ROOT / "tests"), n=n, repeats=repeats)
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    if p.returncode != 0:
        return {"n": n, "failed": p.stderr.strip().splitlines()[-1] if p.stderr else "failed"}
    return json.loads(p.stdout.strip().splitlines()[-1])


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[101, 301])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", default=str(ROOT / "reports" / "benchmarks" / "springs_grid.json"))
    a = ap.parse_args(argv)
    rows = []
    with tempfile.TemporaryDirectory() as cache:
        cold = run_child(20, 0 + 1, cache)  # compiles into the empty cache
        for n in a.sizes:
            row = run_child(n, a.repeats, cache)  # warm cache, fresh process
            row["cold_first_call_20x20"] = cold.get("first_call")
            rows.append(row)
    hdr = (
        f"{'grid':>7} {'nodes':>8} {'its':>6} {'ms/it':>7} {'M upd/s':>8} {'DR s':>7} "
        f"{'nested s':>8} {'direct s':>8} {'warm start s':>12} {'RSS relax MB':>12} "
        f"{'RSS+direct':>10} {'|DR-direct|':>11}"
    )
    print(hdr)
    for r in rows:
        if "failed" in r:
            print(f"{r['n']:>5}^2 FAILED: {r['failed']}")
            continue
        print(
            f"{r['n']:>5}^2 {r['nodes']:>8} {r['iterations']:>6} {r['ms_per_iteration']:>7.2f} "
            f"{r['spring_updates_per_s'] / 1e6:>8.0f} {r['seconds']:>7.2f} "
            f"{r['nested_seconds']:>8.2f} {r['direct_seconds']:>8.2f} {r['process_first']:>12.2f} "
            f"{r['peak_rss_relax_mb']:>12.0f} {r['peak_rss_mb']:>10.0f} "
            f"{r['max_diff_vs_direct']:>11.1e}"
        )
    for r in rows:
        if "failed" not in r:
            print(
                f"{r['n']}^2: relax allocates at most {r['relax_traced_peak_mb']:.1f} MB "
                f"(tracemalloc): {r['bytes_per_node_plus_40_per_spring']:.0f} B per node beyond 40 "
                f"B per spring"
            )
    print(
        f"cold compile (first relax, empty cache, 20^2 grid): "
        f"{rows[0].get('cold_first_call_20x20', float('nan')):.2f} s"
    )
    out = Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    from weingarten.report.environment import environment, linear_algebra_line

    out.write_text(
        json.dumps(
            {"benchmark": "springs_grid", "rows": rows, "environment": environment()}, indent=1
        )
    )
    print(f"wrote {out}")
    print(linear_algebra_line())  # the BLAS the peers ran on, and its threads


if __name__ == "__main__":
    main()
