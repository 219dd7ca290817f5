"""The ``weingarten`` command line.

    weingarten verify [-k PATTERN] [--json FILE] [--report] [--outdir DIR]
    weingarten export [--check]
    weingarten relax --net IN.json --out OUT.json [--tol 1e-12] [--max-iterations N]
                     [--damping kinetic|viscous]
    weingarten relax SCENE [--set name=value ...] --out OUT.{json,obj,vtu} [--picture PIC.png]
    weingarten relax --mesh IN.obj --fix boundary [--q 1] [--film T] [--weight w] [--pressure p]
                     --out OUT.vtu
    weingarten relax --problem PROBLEM.toml
    weingarten scenes [-v] [--pictures DIR]
    weingarten report [--quick] [--outdir reports | reports/quick] [--workers N]
                      [--scheduler ADDRESS]
    weingarten design PROBLEM.json --out OUT.{json,obj,vtu} [--method M] [--history H.json]
                      [--save-net N.json]
    weingarten bench [springs] [compas] [mutation] [--args ...]

Exit status: 0 when every claim reaches its expected verdict (or the generated file is
current), 1 otherwise, 2 for bad usage.  Errors are one line on stderr, never a traceback.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from weingarten import scenes
from weingarten.design import optimise
from weingarten.fields import label
from weingarten.io import design_problem as dp
from weingarten.io import output
from weingarten.io import relax_problem as pb
from weingarten.io.plot import picture as draw
from weingarten.net import load_net
from weingarten.progress import Phases
from weingarten.report import assemble as report
from weingarten.report import verification
from weingarten.report.pages import require
from weingarten.report.sweeps import default_executor
from weingarten.solvers.newton import newton
from weingarten.solvers.relax import relax


def _cmd_verify(args) -> int:
    if args.report:
        _need_pages()
    t0 = time.perf_counter()
    printer = (
        None
        if args.quiet
        else (
            lambda r: print(
                f"{r['id']:42s} {r['paper_ref'][:26]:26s} "
                f"{r['method']:12s} {r['verdict']:9s} {r['seconds']:6.2f}"
                + ("" if r["ok"] else f"   <-- expected {r['expected']}: {r['detail'][:160]}"),
                flush=True,
            )
        )
    )
    if printer:
        print(f"{'id':42s} {'paper ref':26s} {'method':12s} {'verdict':9s} {'s':>6s}")
    import os

    workers = args.workers if args.workers is not None else (os.cpu_count() or 1)
    results = verification.run(args.k, progress=printer, workers=workers)
    if not results:
        print(f"weingarten verify: no claim matches {args.k!r}", file=sys.stderr)
        return 1
    s = verification.summary(results)
    wall = time.perf_counter() - t0
    print(
        f"\n{s['claims']} claims, {wall:.1f} s wall: "
        + ", ".join(f"{v} {k}" for k, v in sorted(s["by_verdict"].items()))
        + f"; slowest {s['slowest']} ({max(r['seconds'] for r in results):.2f} s)"
    )
    if args.json:
        print(f"wrote {verification.write_json(results, Path(args.json))}")
    if args.report:
        md, ht = verification.write_report(results, Path(args.outdir))
        print(f"wrote {md} and {ht}")
    if s["mismatches"]:
        print(
            f"weingarten verify: {len(s['mismatches'])} "
            f"claim(s) did not reach their expected verdict: " + ", ".join(s["mismatches"]),
            file=sys.stderr,
        )
        return 1
    return 0


def _cmd_export(args) -> int:
    # the derivations import sympy (0.3-0.5 s): only this command needs them
    from derivations import export

    text = export.render()
    if args.check:
        current = export.OUT.read_text() if export.OUT.exists() else ""
        if current != text:
            print(
                f"weingarten export: {export.OUT} is stale; run `weingarten export`",
                file=sys.stderr,
            )
            return 1
        print(f"{export.OUT} is current")
        return 0
    export.OUT.write_text(text)
    print(f"wrote {export.OUT}")
    return 0


def _parse_sets(items):
    out = {}
    for it in items or ():
        if "=" not in it:
            raise ValueError(f"--set expects name=value, got {it!r}")
        k, v = it.split("=", 1)
        out[k.strip()] = v.strip()
    return out


def _need_plots(what: str):
    """One line naming the extra, instead of a ModuleNotFoundError traceback."""
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        raise ValueError(
            f"{what} needs matplotlib: pip install 'weingarten[plots]'"
            + (" (or 'weingarten[report]')" if what == "report" else "")
        ) from None


def _need_pages():
    """Check, before a long run, for the page renderer's packages (markdown-it-py, latex2mathml).

    A missing one is one line naming the extra (a ValueError), not a traceback.
    """
    try:
        require()
    except ImportError as exc:
        raise ValueError(str(exc)) from None


def _partial_path(out: Path) -> Path:
    return out.with_name(f"{out.stem}.NOT-CONVERGED{out.suffix}")


MESH_FLAGS = (
    "springs",
    "q",
    "film",
    "weight",
    "pressure",
    "folds",
    "fix",
    "cable",
    "slide",
    "point_load",
    "triangulation",
    "orient",
)


def _mesh_problem(args) -> dict:
    """Return the problem dict of a --mesh run (the same keys as a --problem file)."""
    d = {
        "mesh": args.mesh,
        "springs": args.springs or "edges",
        "q": 1.0 if args.q is None else args.q,
        "fix": args.fix or [],
    }
    for k in ("film", "weight", "pressure", "folds"):
        if getattr(args, k) is not None:
            d[k] = getattr(args, k)
    if args.cable:
        d["cables"] = args.cable
    if args.slide:
        d["slide"] = args.slide
    if args.triangulation:
        d["triangulation"] = args.triangulation
    if args.orient:
        d["orient"] = True
    if args.point_load:
        d["point_loads"] = [[float(t) for t in p.split(",")] for p in args.point_load]
    return d


def certificate_line(c) -> str:
    """Return one line of a result's certificate for the terminal.

    Parameters
    ----------
    c : weingarten.certificate.Certificate
        The certificate (``Result.certificate``).

    Returns
    -------
    str
        ``"certificate: VERDICT; BOUND (NOTE)"``: the verdict ``stable``,
        ``NOT stable (k unstable, z zero modes)`` or ``stability not known``; the bound
        ``|x - x*| <= B m`` (3 significant digits) or ``no error bound`` where it is not finite;
        the certificate's note.

    Examples
    --------
    >>> from weingarten.certificate import Certificate
    >>> from weingarten.cli.main import certificate_line
    >>> certificate_line(Certificate(0.0123, 4.0, 0.0, 0.04, 0, 0, True, "exact"))
    'certificate: stable; |x - x*| <= 0.0123 m (exact)'
    >>> inf = float("inf")
    >>> certificate_line(Certificate(inf, -1.0, 0.0, 0.0, 2, 0, False, "a saddle"))
    'certificate: NOT stable (2 unstable, 0 zero modes); no error bound (a saddle)'
    """
    verdict = {
        True: "stable",
        False: f"NOT stable ({c.negative} unstable, {c.zero} zero modes)",
        None: "stability not known",
    }[c.stable]
    bound = f"|x - x*| <= {c.bound:.3g} m" if np.isfinite(c.bound) else "no error bound"
    return f"certificate: {verdict}; {bound} ({c.note})"


def _cmd_relax(args) -> int:
    opts = {
        "tol": args.tol,
        "max_iterations": args.max_iterations,
        "damping": args.damping,
        "viscous": args.viscous,
        "stall_window": args.stall_window,
        "chunk": args.chunk,
        "film_tangent": args.film_tangent,
        "method": args.method,
    }
    given = [
        k
        for k, v in (
            ("SCENE", args.scene),
            ("--net", args.net),
            ("--mesh", args.mesh),
            ("--problem", args.problem),
        )
        if v
    ]
    if len(given) > 1:
        raise ValueError(
            f"give one of SCENE, --net, --mesh or --problem, not {' and '.join(given)}"
        )
    if not given:
        raise ValueError(
            "give a SCENE (see `weingarten scenes`), --net "
            "IN.json, --mesh IN.obj or --problem P.toml"
        )
    stray = [f for f in MESH_FLAGS if getattr(args, f) not in (None, False)]
    if stray and not args.mesh:
        raise ValueError(
            f"--{stray[0].replace('_', '-')} is a --mesh rule: with {given[0]} it would be ignored"
            + (" (put it in the problem file)" if args.problem else "")
        )
    problem = None
    if args.problem:
        problem = pb.read(args.problem)
    elif args.mesh:
        problem = _mesh_problem(args)
    out = args.out or (problem or {}).get("out")
    if not out:
        raise ValueError("give --out OUT.{json,obj,vtu} (or 'out' in the problem file)")
    out = output.check_path(out)
    picture = args.picture or (problem or {}).get("picture")
    keep_partial = args.keep_partial or bool((problem or {}).get("keep_partial", False))
    if picture:
        _need_plots("--picture")
    if args.scene:
        sc = scenes.get(args.scene)
        sets = _parse_sets(args.set)
        opts = {k: v for k, v in opts.items() if v is not None}
        run = scenes.run(sc.name, relax_options=opts, **sets)
        print(run.table())
        if args.certify and run.result is not None:
            print(certificate_line(run.result.certificate))
        if run.result is not None and not run.result.converged:
            r = run.result
            where = "nothing written"
            if keep_partial:
                where = f"its best state written to {scenes.write(run, _partial_path(out))}"
            print(
                f"weingarten relax: did not converge: {r.reason} (iteration {r.iterations}, "
                f"residual {r.residual:.3e}, worst node {r.worst_node}); {where}",
                file=sys.stderr,
            )
            return 1
        print(f"wrote {scenes.write(run, out)}")
        if picture:
            print("wrote " + " and ".join(map(str, scenes.picture(run, picture))))
        if not run.ok:
            print(
                f"weingarten relax: scene {sc.name}: a check failed (the output was written; the "
                f"table above gives each check's value, limit and oracle): "
                + ", ".join(c.name for c in run.checks if not c.ok),
                file=sys.stderr,
            )
            return 1
        return 0
    if problem is not None:
        net, popts = pb.build(problem)
        opts = {**popts, **{k: v for k, v in opts.items() if v is not None}}
    else:
        net = load_net(args.net)
    r = relax(net, **{k: v for k, v in opts.items() if v is not None})
    print(r.summary())
    if args.certify:
        print(certificate_line(r.certificate))
    if not r.converged:
        where = "nothing written"
        if keep_partial:
            where = f"its best state written to {output.write_result(_partial_path(out), net, r)}"
        print(
            f"weingarten relax: did not converge: {r.reason} (iteration {r.iterations}, residual "
            f"{r.residual:.3e}, worst node {r.worst_node}); {where}",
            file=sys.stderr,
        )
        return 1
    say = Phases("relax")
    say(f"post-processing: the fields of {net.n_nodes} nodes and {out.name}")
    print(f"wrote {output.write_result(out, net, r)}")
    if picture:
        say(f"picture {picture}")
        paths = draw(
            picture,
            r.nodes,
            np.concatenate([net.springs, net.cables])
            if len(net.springs) + len(net.cables)
            else None,
            net.triangles if len(net.triangles) else None,
            r.triangle_stress if len(net.triangles) else None,
            label("T") if len(net.triangles) else "",
            title=f"{Path(args.mesh or args.problem or args.net).name}: relaxed ({r.iterations} "
            f"iterations, residual {r.residual:.1e})",
        )
        print("wrote " + " and ".join(map(str, paths)))
    return 0


def _cmd_scenes(args) -> int:
    if args.pictures:
        _need_plots("scenes --pictures")
        out = Path(args.pictures)
        out.mkdir(parents=True, exist_ok=True)
        bad = []
        for name in scenes.names():
            run = scenes.run(name)
            paths = scenes.picture(run, out / name)
            print(
                f"{name:22s} {'ok' if run.ok else 'CHECK FAILED':12s} "
                + " ".join(str(p) for p in paths)
            )
            if not run.ok:
                bad.append(name)
        if bad:
            print(f"weingarten scenes: checks failed in {', '.join(bad)}", file=sys.stderr)
            return 1
        return 0
    for name in scenes.names():
        sc = scenes.get(name)
        print(f"{name:20s} {sc.figure}   [oracle: {sc.oracle}]")
        if args.verbose:
            print(f"    {sc.summary}")
            for k, prm in sc.params.items():
                print(f"    --set {k}={prm.default!r:10} {prm.doc}")
    return 0


def _cmd_report(args) -> int:
    _need_plots("report")
    _need_pages()
    if args.outdir is None:
        args.outdir = "reports/quick" if args.quick else "reports"
    executor = None
    if args.scheduler:
        try:
            from dask.distributed import Client
        except ImportError as exc:
            raise ValueError(
                "--scheduler needs dask.distributed: pip install 'dask[distributed]'"
            ) from exc
        executor = Client(args.scheduler).get_executor()
    elif args.workers:
        executor = default_executor(args.workers)
    data = report.build(
        args.outdir, quick=args.quick, executor=executor, rerun_claims=args.rerun_claims
    )
    bad = [r["scene"] for r in data["scenes"] if not r.get("ok")]
    print(
        f"wrote {Path(args.outdir) / 'index.md'} and {Path(args.outdir) / 'index.html'} "
        f"({data['mode']}, {data['seconds']:.0f} s)"
    )
    if bad:
        print(f"weingarten report: scene checks failed: {', '.join(bad)}", file=sys.stderr)
        return 1
    return 0


BENCHMARKS = {
    "springs": "bench_springs.py",
    "compas": "bench_compas.py",
    "mutation": "mutation.py",
    "postprocess": "bench_postprocess.py",
}


def _cmd_design(args) -> int:
    """Optimise a design problem file and write the relaxed net.

    The history's ends and the goals are printed.
    """
    d = dp.read(args.problem)
    out = args.out or d.get("out")
    if not out:
        raise ValueError("give --out OUT.{json,obj,vtu} (or 'out' in the problem file)")
    out = output.check_path(out if args.out else Path(d["_dir"]) / out)
    net, params, goals, constraints, opts = dp.build(d)
    if args.method:
        opts["method"] = args.method
    if args.tol is not None:
        opts["tol"] = args.tol
    if args.max_iterations is not None:
        opts["max_iterations"] = args.max_iterations
    r = optimise(net, params, goals, constraints, **opts)
    print(r.summary())
    for name, v in r.goal_values.items():
        print(f"  goal {name}: {v:.10g}")
    shown = min(len(r.theta), 12)
    for name, v in zip(r.theta_names[:shown], r.theta[:shown]):
        print(f"  {name} = {v:.10g}")
    if len(r.theta) > shown:
        print(f"  ... and {len(r.theta) - shown} more parameters (in --save-net)")
    if args.history:
        hist = {k: np.asarray(v).tolist() for k, v in r.history.items()}
        Path(args.history).write_text(
            json.dumps(
                {
                    "method": r.method,
                    "message": r.message,
                    "success": r.success,
                    "theta": r.theta.tolist(),
                    "theta_names": r.theta_names,
                    "goal_values": r.goal_values,
                    "history": hist,
                }
            )
        )
        print(f"wrote {args.history}")
    if args.save_net:
        print(f"wrote {r.net.to_json(args.save_net)}")
    res = newton(
        r.net, x0=r.nodes, tol=1e-12
    )  # the Result of the final equilibrium (0-1 iterations)
    print(f"wrote {output.write_result(out, r.net, res)}")
    if not r.success:
        print(
            f"weingarten design: the optimiser stopped without converging ({r.message}); the last "
            f"state was written",
            file=sys.stderr,
        )
        return 1
    return 0


def _cmd_bench(args) -> int:
    import runpy

    root = Path(__file__).resolve().parents[2] / "benchmarks"
    names = args.names or ["springs"]
    for name in names:
        if name not in BENCHMARKS:
            raise ValueError(
                f"unknown benchmark {name!r}; the benchmarks are: {', '.join(BENCHMARKS)}"
            )
        script = root / BENCHMARKS[name]
        if not script.exists():
            raise ValueError(f"{script} not found: `weingarten bench` runs from a source checkout")
        saved = sys.argv
        sys.argv = [str(script)] + list(args.rest or [])
        try:
            runpy.run_path(str(script), run_name="__main__")
        except SystemExit as exc:
            if exc.code not in (0, None):
                return int(exc.code) if isinstance(exc.code, int) else 1
        finally:
            sys.argv = saved
    return 0


def build_parser() -> argparse.ArgumentParser:
    """Return the argument parser of the ``weingarten`` command.

    Its subcommands are ``verify``, ``export``, ``relax``, ``scenes``, ``report``, ``design`` and
    ``bench`` (the module docstring's synopsis); one is required, and each sets ``func``, the
    function that runs it with the parsed arguments, and ``command``, its name.  The
    description is the module docstring's first paragraph.

    Returns
    -------
    argparse.ArgumentParser
        The parser.

    Examples
    --------
    >>> from weingarten.cli.main import build_parser
    >>> args = build_parser().parse_args(["relax", "--net", "in.json", "--out", "out.vtu"])
    >>> args.command, args.net, args.out, args.tol, args.damping, args.certify
    ('relax', 'in.json', 'out.vtu', None, None, False)
    >>> build_parser().parse_args(["scenes", "-v"]).verbose
    True
    """
    p = argparse.ArgumentParser(prog="weingarten", description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="command", required=True)
    v = sub.add_parser("verify", help="run every claim of the paper and print a table")
    v.add_argument(
        "-k", metavar="PATTERN", help="only claims whose id or paper reference contains PATTERN"
    )
    v.add_argument("--json", metavar="FILE", help="write one object per claim to FILE")
    v.add_argument(
        "--report", action="store_true", help="write verification.md and verification.html"
    )
    v.add_argument("--outdir", default="reports", help="directory for --report (default: reports)")
    v.add_argument("--quiet", action="store_true", help="print only the summary")
    v.add_argument(
        "--workers", type=int, help="processes running the claims (default: the machine's cores)"
    )
    v.set_defaults(func=_cmd_verify)
    e = sub.add_parser(
        "export", help="regenerate weingarten/_generated/closed_forms.py from the derivations"
    )
    e.add_argument(
        "--check", action="store_true", help="only check that the committed file is current"
    )
    e.set_defaults(func=_cmd_export)
    r = sub.add_parser(
        "relax", help="relax a scene or a net given as JSON and write the relaxed result"
    )
    r.add_argument("scene", nargs="?", help="a scene name (see `weingarten scenes`)")
    r.add_argument("--net", help="input net (JSON, format weingarten-net)")
    r.add_argument(
        "--mesh", help="input mesh: OBJ (quads, n-gons), COMPAS mesh JSON, or a meshio format"
    )
    r.add_argument(
        "--problem",
        help="a problem file (TOML or JSON: the mesh and its rules; weingarten.io.relax_problem)",
    )
    r.add_argument(
        "--set", action="append", metavar="NAME=VALUE", help="scene parameter (repeatable)"
    )
    r.add_argument("--out", help="output file: .json, .obj or .vtu (checked before the relaxation)")
    r.add_argument(
        "--keep-partial",
        action="store_true",
        help="when the run does not converge, write its best "
        "state to OUT.NOT-CONVERGED.suffix (its 'converged' field false)",
    )
    mg = r.add_argument_group("--mesh rules")
    mg.add_argument(
        "--springs", choices=("edges", "quad-edges", "diagonals", "none"), help="default edges"
    )
    mg.add_argument("--q", type=float, help="tension coefficient of the springs (N/m), default 1")
    mg.add_argument(
        "--film", type=float, help="film triangles of isotropic stress T on the faces (N/m)"
    )
    mg.add_argument(
        "--weight", type=float, help="own weight per unit area (N/m^2), following the geometry"
    )
    mg.add_argument("--pressure", type=float, help="pressure along each face's normal (N/m^2)")
    mg.add_argument(
        "--folds", type=float, help="Appendix D folds of tension S (N) on the interior edges"
    )
    mg.add_argument(
        "--fix",
        action="append",
        metavar="RULE[@xyz]",
        help="hold nodes: boundary, loop:K, "
        "box:x0,y0,z0,x1,y1,z1, plane:nx,ny,nz,px,py,pz, nearest:x,y,z, nodes:i,j (repeatable)",
    )
    mg.add_argument(
        "--cable", action="append", metavar="loop:K=T", help="a boundary loop as an edge cable (N)"
    )
    mg.add_argument(
        "--slide",
        action="append",
        metavar="RULE=SURFACE",
        help="nodes sliding on plane:nx,ny,nz,"
        "px,py,pz, sphere:cx,cy,cz,r, line:px,py,pz,dx,dy,dz or curve:x,y,z;x,y,z;...[;closed] "
        "(moved onto it first)",
    )
    mg.add_argument(
        "--point-load",
        action="append",
        metavar="x,y,z,fx,fy,fz",
        help="a force (N) at the node nearest to (x, y, z)",
    )
    mg.add_argument(
        "--triangulation", choices=("fan", "centroid"), help="how faces become film triangles"
    )
    mg.add_argument("--orient", action="store_true", help="orient the faces consistently first")
    r.add_argument(
        "--picture", help="also draw the scene: PIC.png / PIC.svg (both without a suffix)"
    )
    r.add_argument(
        "--tol",
        type=float,
        default=None,
        help="residual / largest member force (default 1e-10, or the scene's own)",
    )
    r.add_argument("--max-iterations", type=int, default=None)
    r.add_argument("--damping", choices=("kinetic", "viscous"), default=None)
    r.add_argument(
        "--viscous",
        type=float,
        default=None,
        help="viscous damping coefficient c in [0, 1) (with --damping viscous; default 0.05)",
    )
    r.add_argument(
        "--stall-window",
        type=int,
        default=None,
        help="iterations without a 1 %% improvement "
        "before the run stops as stalled or oscillating (default max(5000, 50 sqrt(nodes)))",
    )
    r.add_argument(
        "--chunk",
        type=int,
        default=None,
        help="iterations per call of the compiled driver (default "
        "256; the outcome does not depend on it)",
    )
    r.add_argument(
        "--film-tangent",
        choices=("auto", "off"),
        default=None,
        help="auto (default): interior nodes of "
        "a film in tension and nothing else move along their normals only, kept apart by "
        "tangential springs (the film's surface unchanged); off: every node keeps its full force "
        "balance",
    )
    r.add_argument(
        "--method",
        choices=("auto", "dr", "multilevel", "direct", "newton", "newton-krylov"),
        default=None,
        help="the solver (default auto: from 20,000 nodes multigrid for springs-only nets "
        "and Newton-Krylov for others without constraints, dynamic relaxation otherwise); the same "
        "equilibrium and residual from each",
    )
    r.add_argument(
        "--certify",
        action="store_true",
        help="also print the certificate: the bound on the distance "
        "from the exact equilibrium (from the residual) and the stability verdict (one sparse "
        "factorisation and a few eigenpairs of the stiffness)",
    )
    r.set_defaults(func=_cmd_relax)
    sc = sub.add_parser("scenes", help="list the paper's scenes and the figure each reproduces")
    sc.add_argument(
        "-v", "--verbose", action="store_true", help="also list each scene's parameters"
    )
    sc.add_argument(
        "--pictures", metavar="DIR", help="run every scene and draw it into DIR (PNG and SVG)"
    )
    sc.set_defaults(func=_cmd_scenes)
    rp = sub.add_parser(
        "report",
        help="write index.md and index.html (reports/, or reports/quick/ with --quick): "
        "claims, scenes, work-precision, convergence, stability, cost growth",
    )
    rp.add_argument(
        "--quick", action="store_true", help="the reduced version (about 2 minutes; CI runs it)"
    )
    rp.add_argument(
        "--outdir",
        help="default: reports/quick with --quick (the committed full report in reports/ "
        "stays as it is), reports otherwise",
    )
    rp.add_argument("--workers", type=int, help="process-pool size (default: the machine's cores)")
    rp.add_argument(
        "--scheduler", metavar="ADDRESS", help="run the sweeps on a dask.distributed cluster"
    )
    rp.add_argument(
        "--rerun-claims",
        action="store_true",
        help="run the claims even if verification.json exists",
    )
    rp.set_defaults(func=_cmd_report)
    dz = sub.add_parser(
        "design",
        help="inverse design: optimise the parameters of a net (a design problem JSON: "
        "parameters, goals, constraints) and write the relaxed result",
    )
    dz.add_argument("problem", help="design problem file (.json; see weingarten.io.design_problem)")
    dz.add_argument("--out", help="the relaxed net: .json, .obj or .vtu (or 'out' in the problem)")
    dz.add_argument("--method", choices=["least-squares", "L-BFGS-B", "SLSQP", "trust-constr"])
    dz.add_argument("--tol", type=float)
    dz.add_argument("--max-iterations", type=int)
    dz.add_argument(
        "--history", help="write the optimiser's history, the parameters and the goals (JSON)"
    )
    dz.add_argument(
        "--save-net", help="write the net with the parameters found (weingarten-net JSON)"
    )
    dz.set_defaults(func=_cmd_design)
    bp = sub.add_parser(
        "bench", help="run the benchmarks (benchmarks/): springs (default), compas, mutation"
    )
    bp.add_argument("names", nargs="*", help="springs, compas")
    bp.add_argument(
        "--args", dest="rest", nargs=argparse.REMAINDER, help="arguments for the benchmark script"
    )
    bp.set_defaults(func=_cmd_bench)
    return p


def main(argv=None) -> int:
    """Run the ``weingarten`` command line.

    A ValueError, OSError or TypeError of the command is printed as one line on stderr,
    ``weingarten COMMAND: MESSAGE``, never a traceback, and the status is then 1.

    Parameters
    ----------
    argv : list of str, optional
        The arguments (without the program's name); default ``sys.argv[1:]``.

    Returns
    -------
    int
        The exit status: 0 on success (every claim reaches its expected verdict, the run
        converges and its checks pass, the generated file is current, ...), 1 otherwise (for
        ``bench``, a benchmark's own non-zero status).

    Raises
    ------
    SystemExit
        From argparse: status 2 for bad usage (an unknown command or option), 0 for ``--help``.

    Examples
    --------
    >>> import contextlib, io
    >>> from weingarten.cli.main import main
    >>> out = io.StringIO()
    >>> with contextlib.redirect_stdout(out):
    ...     status = main(["scenes"])
    >>> status, "hanging-shell" in out.getvalue()
    (0, True)
    >>> with contextlib.redirect_stderr(io.StringIO()) as err:
    ...     status = main(["relax"])
    >>> status, err.getvalue().startswith("weingarten relax: give a SCENE")
    (1, True)
    """
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except (ValueError, OSError, TypeError) as exc:
        print(f"weingarten {args.command}: {exc}", file=sys.stderr)
        return 1
