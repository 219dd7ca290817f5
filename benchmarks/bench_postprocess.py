"""Post-processing against the relaxation: the catenoid scene at about 33k and 250k nodes,
in one process: the relaxation's time, then the scene's checks, its output fields (quadric-fit
curvature, homogenised stresses) and the .vtu written.  Goal: post-processing at most the
relaxation's own time.

Prints a table and writes reports/benchmarks/postprocess.json.
Usage: python benchmarks/bench_postprocess.py [--sizes 256x129 720x347]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def measure(n_around: int, n_along: int) -> dict:
    from weingarten import scenes
    from weingarten.solvers.relax import relax

    sc = scenes.get("catenoid")
    p = sc.resolve({"n_around": n_around, "n_along": n_along})
    setup = sc.build(p)
    relax(setup.net, tol=1e-6, max_iterations=50)  # compile, untimed
    t0 = time.perf_counter()
    result = relax(setup.net, **{**sc.relax_options, "tol": 1e-10})
    t_relax = time.perf_counter() - t0
    t0 = time.perf_counter()
    checks, fields = sc.check(setup, result, p)
    t_check = time.perf_counter() - t0
    run = scenes.SceneRun(sc, p, setup, result, checks, fields, 0.0)
    with tempfile.TemporaryDirectory() as d:
        t0 = time.perf_counter()
        scenes.write(run, Path(d) / "c.vtu")
        t_write = time.perf_counter() - t0
    post = t_check + t_write
    return {
        "n_around": n_around,
        "n_along": n_along,
        "nodes": setup.net.n_nodes,
        "converged": result.converged,
        "iterations": result.iterations,
        "relax_s": t_relax,
        "checks_s": t_check,
        "fields_and_write_s": t_write,
        "post_s": post,
        "post_over_relax": post / t_relax,
        "ok": post <= t_relax,
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sizes", nargs="*", default=["256x129", "720x347"])
    a = ap.parse_args(argv)
    rows = []
    print(
        f"{'nodes':>8s} {'relax s':>9s} {'checks s':>9s} "
        f"{'fields+vtu s':>13s} {'post/relax':>11s}  goal"
    )
    for s in a.sizes:
        na, nl = map(int, s.split("x"))
        r = measure(na, nl)
        rows.append(r)
        print(
            f"{r['nodes']:8d} {r['relax_s']:9.2f} {r['checks_s']:9.2f} "
            f"{r['fields_and_write_s']:13.2f} {r['post_over_relax']:11.2f}  "
            f"{'met' if r['ok'] else 'MISSED'}",
            flush=True,
        )
    out = ROOT / "reports" / "benchmarks" / "postprocess.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    from weingarten.report.environment import environment, linear_algebra_line

    out.write_text(json.dumps({"rows": rows, "environment": environment()}, indent=1, default=str))
    print(f"wrote {out}")
    print(linear_algebra_line())  # the BLAS the peers ran on, and its threads


if __name__ == "__main__":
    main()
