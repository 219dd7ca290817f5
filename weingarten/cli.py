"""The ``weingarten`` command line.

    weingarten verify [-k PATTERN] [--json FILE] [--report] [--outdir DIR]
    weingarten export [--check]
    weingarten relax --net IN.json --out OUT.json [--tol 1e-12] [--max-iterations N] [--damping kinetic|viscous]

Exit status: 0 when every claim reaches its expected verdict (or the generated file is
current), 1 otherwise, 2 for bad usage.  Errors are one line on stderr, never a traceback.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path


def _cmd_verify(args) -> int:
    from . import verification
    t0 = time.perf_counter()
    printer = None if args.quiet else (lambda r: print(
        f"{r['id']:42s} {r['paper_ref'][:26]:26s} {r['method']:12s} {r['verdict']:9s} {r['seconds']:6.2f}"
        + ("" if r["ok"] else f"   <-- expected {r['expected']}: {r['detail'][:160]}"), flush=True))
    if printer:
        print(f"{'id':42s} {'paper ref':26s} {'method':12s} {'verdict':9s} {'s':>6s}")
    results = verification.run(args.k, progress=printer)
    if not results:
        print(f"weingarten verify: no claim matches {args.k!r}", file=sys.stderr)
        return 1
    s = verification.summary(results)
    wall = time.perf_counter() - t0
    print(f"\n{s['claims']} claims, {wall:.1f} s wall: "
          + ", ".join(f"{v} {k}" for k, v in sorted(s["by_verdict"].items()))
          + f"; slowest {s['slowest']} ({max(r['seconds'] for r in results):.2f} s)")
    if args.json:
        print(f"wrote {verification.write_json(results, Path(args.json))}")
    if args.report:
        md, ht = verification.write_report(results, Path(args.outdir))
        print(f"wrote {md} and {ht}")
    if s["mismatches"]:
        print(f"weingarten verify: {len(s['mismatches'])} claim(s) did not reach their expected verdict: "
              + ", ".join(s["mismatches"]), file=sys.stderr)
        return 1
    return 0


def _cmd_export(args) -> int:
    from derivations import export
    text = export.render()
    if args.check:
        current = export.OUT.read_text() if export.OUT.exists() else ""
        if current != text:
            print(f"weingarten export: {export.OUT} is stale; run `weingarten export`", file=sys.stderr)
            return 1
        print(f"{export.OUT} is current")
        return 0
    export.OUT.write_text(text)
    print(f"wrote {export.OUT}")
    return 0


def _cmd_relax(args) -> int:
    import json
    import os

    import numpy as np

    from .net import load_net
    from .solve import relax
    net = load_net(args.net)
    r = relax(net, tol=args.tol, max_iterations=args.max_iterations, damping=args.damping)
    print(r.summary())
    if not r.converged:
        print(f"weingarten relax: did not converge: {r.reason} (iteration {r.iterations}, residual "
              f"{r.residual:.3e}, worst node {r.worst_node}); nothing written", file=sys.stderr)
        return 1
    out = {"format": "weingarten-result", "version": 1, "converged": r.converged, "reason": r.reason,
           "iterations": r.iterations, "seconds": r.seconds, "residual": r.residual,
           "reference_force": r.reference_force, "worst_node": r.worst_node,
           "nodes": r.nodes.tolist(), "residuals": r.residuals.tolist(), "reactions": r.reactions.tolist(),
           "spring_forces": r.spring_forces.tolist(), "spring_lengths": r.spring_lengths.tolist(),
           "triangle_stress": r.triangle_stress.tolist(), "features": list(r.features),
           "pressure": r.pressure, "bar_forces": None if r.bar_forces is None else r.bar_forces.tolist(),
           "net": net.to_dict()}
    path = Path(args.out)
    tmp = path.with_name(path.name + f".tmp{os.getpid()}")
    tmp.write_text(json.dumps(out))
    tmp.replace(path)            # never a half-written file
    print(f"wrote {path}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="weingarten", description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="command", required=True)
    v = sub.add_parser("verify", help="run every claim of the paper and print a table")
    v.add_argument("-k", metavar="PATTERN", help="only claims whose id or paper reference contains PATTERN")
    v.add_argument("--json", metavar="FILE", help="write one object per claim to FILE")
    v.add_argument("--report", action="store_true", help="write verification.md and verification.html")
    v.add_argument("--outdir", default="reports", help="directory for --report (default: reports)")
    v.add_argument("--quiet", action="store_true", help="print only the summary")
    v.set_defaults(func=_cmd_verify)
    e = sub.add_parser("export", help="regenerate weingarten/_generated/closed_forms.py from the derivations")
    e.add_argument("--check", action="store_true", help="only check that the committed file is current")
    e.set_defaults(func=_cmd_export)
    r = sub.add_parser("relax", help="relax a net given as JSON and write the relaxed result")
    r.add_argument("--net", required=True, help="input net (JSON, format weingarten-net)")
    r.add_argument("--out", required=True, help="output file (JSON)")
    r.add_argument("--tol", type=float, default=1e-10, help="residual / largest member force (default 1e-10)")
    r.add_argument("--max-iterations", type=int, default=1_000_000)
    r.add_argument("--damping", choices=("kinetic", "viscous"), default="kinetic")
    r.set_defaults(func=_cmd_relax)
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except (ValueError, OSError, TypeError) as exc:
        print(f"weingarten {args.command}: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
