"""The same relaxations on two revisions of the code, interleaved in one run: is a redesign slower?

Each case (a springs-only grid, and scenes covering films with the own-weight law, folds with a
prescribed volume, length constraints, sliding nodes) is relaxed in a fresh process per revision and
round, with a warm numba cache; a process times ``--repeats`` relaxations after one untimed warm-up
and keeps the minimum.  The rounds alternate old, new, old, new, ... so that the machine's noise
falls on both alike; the table gives each revision's best time over the rounds, iterations, and the
ratio new/old.

A case 'SOLVER/CASE' times solve_linear, newton (tol 1e-10) or relax(method='multilevel') instead
of dynamic relaxation.
Usage: python benchmarks/bench_revisions.py [--base REV] [--rounds 3] [--repeats 3]
       [--cases grid-301 ...]
``--base`` (default HEAD~1) is checked out into a temporary worktree; the new side is the working
tree. Writes reports/benchmarks/revisions.json.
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
import json, sys, time
sys.path.insert(0, {root!r} + "/tests")
import numpy as np
import weingarten as wg
case, repeats = {case!r}, {repeats}
solver, _, case = case.rpartition("/")
solver = solver or "relax"
if case.startswith("grid-"):
    from nets import grid
    net, _ = grid(int(case.split("-")[1]))
    opts = {{"tol": 1e-10}}
else:
    from weingarten import scenes
    name, _, params = case.partition(":")
    sc = scenes.get(name)
    p = sc.resolve(dict(kv.split("=") for kv in params.split(",")) if params else {{}})
    setup = sc.build(p)
    net = setup.net
    opts = {{**sc.relax_options, **setup.data.get("relax_options", {{}})}}
if solver == "relax":
    # dynamic relaxation itself, on revisions that have other methods too
    import inspect
    if "method" in inspect.signature(wg.relax).parameters:
        opts["method"] = "dr"
    call = lambda: wg.relax(net, **opts)
elif solver == "multilevel":
    call = lambda: wg.relax(net, method="multilevel", tol=opts["tol"])
elif solver == "newton":
    call = lambda: wg.newton(net, tol=1e-10)
elif solver == "solve_linear":
    call = lambda: wg.solve_linear(net)
else:
    raise SystemExit("unknown solver " + solver)
r = call()
best = float("inf")
for _ in range(repeats):
    t0 = time.perf_counter()
    r = call()
    best = min(best, time.perf_counter() - t0)
its = int(r.iterations) if hasattr(r, "iterations") else 1
conv = bool(r.converged) if hasattr(r, "converged") else True
print(json.dumps({{"seconds": best, "iterations": its, "converged": conv,
                  "nodes": int(net.n_nodes)}}))
"""

CASES = [
    "grid-101",
    "grid-301",
    "hanging-shell:n=49",
    "weingarten-sphere",
    "equal-mesh",
    "sliding-vault",
    "soap-weight:rings=16",
    "catenoid:n_around=96,n_along=33",
    "solve_linear/grid-301",
    "newton/grid-101",
    "newton/catenoid-film",
]


def run(tree: Path, case: str, repeats: int, cache: str) -> dict:
    env = {
        **os.environ,
        "PYTHONPATH": str(tree),
        "NUMBA_CACHE_DIR": cache,
        "WEINGARTEN_KERNEL_DIR": str(Path(cache) / "kernels"),
    }
    p = subprocess.run(
        [sys.executable, "-c", CHILD.format(root=str(tree), case=case, repeats=repeats)],
        capture_output=True,
        text=True,
        env=env,
        cwd=str(tree),
    )
    if p.returncode != 0:
        return {
            "error": p.stderr.strip().splitlines()[-1]
            if p.stderr.strip()
            else f"exit {p.returncode}"
        }
    return json.loads(p.stdout.strip().splitlines()[-1])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--base", default="HEAD~1")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--cases", nargs="*", default=CASES)
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        base = Path(tmp) / "base"
        subprocess.run(
            ["git", "-C", str(ROOT), "worktree", "add", "--detach", str(base), args.base],
            check=True,
            capture_output=True,
        )
        rev = subprocess.run(
            ["git", "-C", str(base), "rev-parse", "--short", "HEAD"], capture_output=True, text=True
        ).stdout.strip()
        head = subprocess.run(
            ["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True, text=True
        ).stdout.strip()
        dirty = bool(
            subprocess.run(
                ["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no"],
                capture_output=True,
                text=True,
            ).stdout.strip()
        )
        try:
            rows = []
            for case in args.cases:
                old, new = [], []
                for _ in range(args.rounds):
                    old.append(run(base, case, args.repeats, str(Path(tmp) / "cache-old")))
                    new.append(run(ROOT, case, args.repeats, str(Path(tmp) / "cache-new")))
                row = {"case": case}
                for side, recs in (("old", old), ("new", new)):
                    ok = [r for r in recs if "seconds" in r]
                    row[side] = (
                        {
                            "seconds": min(r["seconds"] for r in ok),
                            "iterations": ok[-1]["iterations"],
                            "converged": ok[-1]["converged"],
                            "nodes": ok[-1]["nodes"],
                        }
                        if ok
                        else {"error": recs[-1].get("error")}
                    )
                if "seconds" in row["old"] and "seconds" in row["new"]:
                    row["ratio"] = row["new"]["seconds"] / row["old"]["seconds"]
                rows.append(row)
                o, n = row["old"], row["new"]
                print(
                    f"{case:36s} old {o.get('seconds', float('nan')):8.4f} s "
                    f"({o.get('iterations', '-')} it)   new {n.get('seconds', float('nan')):8.4f} "
                    f"s ({n.get('iterations', '-')} it)   new/old "
                    f"{row.get('ratio', float('nan')):.3f}",
                    flush=True,
                )
        finally:
            subprocess.run(
                ["git", "-C", str(ROOT), "worktree", "remove", "--force", str(base)],
                capture_output=True,
            )
    out = ROOT / "reports" / "benchmarks" / "revisions.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(
        json.dumps(
            {
                "base": rev,
                "new": head + ("+dirty" if dirty else ""),
                "rounds": args.rounds,
                "repeats": args.repeats,
                "rows": rows,
            },
            indent=1,
        )
    )
    print(f"wrote {out.relative_to(ROOT)} (base {rev}, new {head}{'+dirty' if dirty else ''})")


if __name__ == "__main__":
    main()
