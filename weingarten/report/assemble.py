"""``weingarten report``: index.md and index.html, one page to read instead of the code.

The pages go in the report's folder: ``reports/`` for the full report, committed; ``reports/quick/``
for the quick one CI runs.

Sections: 1 claims (the verification summary and errata), 2 scenes (picture, oracle, measured
checks), 3 error against run time (work-precision diagrams: iteration error and discretisation error
on separate axes), 4 convergence under refinement (observed orders against theory), 5 numerical
stability on stiff and extreme cases, 6 cost growth (the springs-grid benchmark's data).  The sweeps
run through an executor (weingarten.report.sweeps); their records go to report-data.json, the
figures to figures/ (in the same folder); the pages are rendered by weingarten.report.pages (MathML
formulas, contents, folded tables).  Every page ends with the environment footer.  ``quick`` is the
reduced version CI runs.
"""

from __future__ import annotations

import json
import os
import time
from collections import Counter
from pathlib import Path

import numpy as np

from weingarten import closed_forms as cf
from weingarten import scenes
from weingarten.design import goals as G
from weingarten.design import optimise
from weingarten.design import parameters as P
from weingarten.fields import label
from weingarten.gallery import design_cases as cases
from weingarten.io.plot import picture
from weingarten.progress import Phases
from weingarten.report import figures, sweeps, verification
from weingarten.report.environment import environment, footer_markdown
from weingarten.report.numerics import accuracy, printed_arrangements
from weingarten.report.pages import (
    CONTENTS,
    cell,
    cell_code,
    cell_math,
    details,
    html_page,
    with_contents,
)
from weingarten.report.verification import errata_groups, errata_summary
from weingarten.solvers.peers import available

ROOT = Path(__file__).resolve().parents[2]  # the repository (weingarten/report/assemble.py)


def _any_size_section(d) -> list:
    """Return section 6's tables of benchmarks/bench_any_size.py as Markdown lines.

    Every method on the springs grids and the Delaunay net, the catenoid films, the multigrid under
    refinement and its memory, in one process; each table folded under a line that gives its
    headline.
    """
    if not d or not d.get("rows"):
        return ["", "No any-size benchmark: run `python benchmarks/bench_any_size.py`."]
    rows = d["rows"]
    ref = "CHOLMOD" if d.get("cholmod") else "SuperLU"
    out = [
        "",
        f"**Any net at any size** (benchmarks/bench_any_size.py, one process, every method to the "
        f"residual tolerance {d['tolerance']:g}; the minimum of {d['repeats']} repeats after a "
        f"warm-up, or the warm-up alone where it took over {d['slow']:g} s ('runs' 1); errors "
        f"against {ref}). 'weingarten SA-CG' is our own "
        "smoothed-aggregation multigrid (`weingarten.solvers.amg`, the coordinates together), the "
        "default of `solve_multilevel` and of `relax(method='auto')` for springs-only nets from "
        "20,000 nodes. Runs: "
        + ", ".join(
            f"{t} {sorted({r.get('run', '-') for r in rows if r['table'] == t})[0]}"
            for t in ("grid", "memory", "iterations", "film", "film250k", "delaunay")
            if any(r["table"] == t for r in rows)
        )
        + ".",
        "",
    ]
    table = [
        "| net | nodes | method | s | runs | error (m) | over the direct | iterations | setup s |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        if r["table"] == "grid":
            table.append(
                f"| grid {r['n']}^2 | {r['nodes']} | {r['method']} | {r['seconds']:.3f} | "
                f"{r['runs']} | {_fmt(r['error'])} | {r['over_direct']:.2f} | "
                f"{r.get('iterations', '-')} | {_fmt(r.get('setup_seconds'))} |"
            )
    dl = [r for r in rows if r["table"] == "delaunay"]
    first = next((x for x in dl if "seconds" in x), None)
    for r in dl:
        if "failed" in r:
            table.append(
                f"| Delaunay, q over 3 decades | {r['nodes']} | {r['method']} | failed: "
                f"{cell(r['failed'])} "
                "| | | | | |"
            )
            continue
        table.append(
            f"| Delaunay, q over 3 decades | {r['nodes']} | {r['method']} | {r['seconds']:.3f} | "
            f"{r['runs']} | {_fmt(r['error'])} | {r['seconds'] / first['seconds']:.2f} | "
            f"{r.get('iterations', '-')} | {_fmt(r.get('setup_seconds'))} |"
        )
    head = "every method on the springs grids and the Delaunay net"
    big_grid = (
        [
            r
            for r in rows
            if r["table"] == "grid" and r["n"] == max(x["n"] for x in rows if x["table"] == "grid")
        ]
        if any(r["table"] == "grid" for r in rows)
        else []
    )
    ours = [r for r in big_grid if r["method"] == "weingarten SA-CG"]
    if ours:
        head += (
            f": at {ours[0]['n']}^2 our multigrid {ours[0]['seconds']:.2f} s, "
            f"{ours[0]['over_direct']:.2f} of the direct solve's time"
        )
    out += details(head, table)
    films = [r for r in rows if r["table"] == "film"]
    if films:
        t = [
            "| nodes | method | s | runs | steps | factorisations | GMRES iterations | residual | "
            "largest difference from DR (m) |",
            "|---|---|---|---|---|---|---|---|---|",
        ]
        for r in films:
            t.append(
                f"| {r['nodes']} | {r['method']} | {r['seconds']:.3f} | {r['runs']} | "
                f"{r['iterations']} | {r['factorisations']} | {r['krylov_iterations']} | "
                f"{_fmt(r['residual'])} | {_fmt(r['difference'])} |"
            )
        out += details(
            f"the catenoid film of {films[0]['nodes']} nodes (tol 1e-11; before the film nodes' "
            "tangential regularisation, dynamic relaxation took 272 s): "
            + ", ".join(f"{r['method']} {r['seconds']:.2f} s" for r in films),
            t,
        )
    its = [r for r in rows if r["table"] == "iterations"]
    if its:
        out += [
            "Our multigrid under refinement (the saddle grid's L_FF, CG to 1e-10, the three "
            "coordinates together): "
            + ", ".join(f"{r['n']}^2: {r['iterations']}" for r in its)
            + " iterations; setup "
            + ", ".join(f"{r['setup_seconds']:.2f}" for r in its)
            + " s; solve "
            + ", ".join(f"{r['solve_seconds']:.2f}" for r in its)
            + " s; error against the exact discrete "
            f"solution at most {_fmt(max(r['error'] for r in its))} m.",
            "",
        ]
    big = [r for r in rows if r["table"] == "film250k"]
    if big:
        t = [
            "| case | nodes | method | s | runs | steps / iterations | GMRES iterations | residual "
            "| largest difference from Newton-Krylov (m) |",
            "|---|---|---|---|---|---|---|---|---|",
        ]
        for r in big:
            t.append(
                f"| {r['case']} | {r['nodes']} | {r['method']} | {r['seconds']:.2f} | {r['runs']} "
                f"| {r['iterations']} | {r['krylov_iterations']} | {_fmt(r['residual'])} | "
                f"{_fmt(r['difference'])} |"
            )
        out += details(
            "large films (tol 1e-10): the catenoid film alone; with zero-length springs along "
            "every 10th meridian (the cable nodes keep their full force balance, whose part around "
            "the rings has next to no stiffness); on a net of zero-length springs on every edge (a "
            "membrane over a cable net): "
            + ", ".join(f"{r['case']}, {r['method']} {r['seconds']:.1f} s" for r in big),
            t,
        )
    for r in rows:
        if r["table"] == "memory":
            out += [
                f"Memory of `solve_multilevel` at {r['n']}^2 (tracemalloc peak of its numpy "
                f"allocations): {r['peak_bytes'] / 1e6:.1f} MB, {r['bytes_per_node']:.0f} bytes "
                f"per node, against the goal of 400 per node plus 60 per spring "
                f"({r['budget_bytes'] / 1e6:.1f} MB): x{r['over_budget']:.2f}.",
                "",
            ]
    return out


def _fmt(v, spec=".3g"):
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "**no**"
    if isinstance(v, float):
        return format(v, spec) if np.isfinite(v) else str(v)
    return str(v)


def claims_section(outdir: Path, rerun: bool):
    """Return the verification results and their summary.

    Read from outdir/verification.json when present (written by ``weingarten verify --report
    --outdir OUTDIR``); otherwise, or with ``rerun``, the claims are run now and the verification
    page written beside the report.

    Parameters
    ----------
    outdir : pathlib.Path
        The report's folder.
    rerun : bool
        Whether to run the claims even when outdir/verification.json exists.

    Returns
    -------
    results : list of dict
        The claims' results (:func:`weingarten.report.verification.run`).
    summary : dict
        Their :func:`weingarten.report.verification.summary`.

    Examples
    --------
    >>> import json, tempfile
    >>> from pathlib import Path
    >>> from weingarten.report import assemble, verification
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     path = Path(tmp) / "verification.json"
    ...     _ = path.write_text(json.dumps(verification.run("LW-P-expanded")))
    ...     results, summary = assemble.claims_section(Path(tmp), rerun=False)
    >>> [r["id"] for r in results], summary["by_verdict"]
    (['LW-P-expanded'], {'erratum': 1})
    """
    path = outdir / "verification.json"
    if path.exists() and not rerun:
        results = json.loads(path.read_text())
    else:
        results = verification.run()
        verification.write_report(results, outdir)  # the page this report links to, and its json
    return results, verification.summary(results)


def build(
    outdir="reports", quick: bool = True, executor=None, progress=None, rerun_claims: bool = False
) -> dict:
    """Build the report: run its sweeps, draw its figures and write its pages.

    The claims (:func:`claims_section`); every scene, the refinement studies, the work-precision
    points, the stability cases and the catenoid films as one list of tasks through the executor
    (:func:`weingarten.report.sweeps.run_tasks`); the figures; the benchmarks' data where
    ``outdir/benchmarks`` (else the repository's reports/benchmarks) has it; the inverse design
    (:func:`design_study`); the closed forms against mpmath.  Writes report-data.json, index.md and
    index.html in outdir and the figures in outdir/figures.

    Parameters
    ----------
    outdir : str or pathlib.Path, default 'reports'
        The report's folder (made if missing).
    quick : bool, default True
        The reduced report CI runs (two or three meshes per study, one repeat per timing, fewer
        tolerances), rather than the full one.
    executor : concurrent.futures.Executor or None, default None
        Where the sweeps run; None: a process pool on this machine's cores.
    progress : bool or None, default None
        Progress bars and one line per phase; None: on a terminal.
    rerun_claims : bool, default False
        Run the claims even when outdir/verification.json exists.

    Returns
    -------
    dict
        The report's data (as written to report-data.json): ``mode``, ``claims``, ``peers``,
        ``films``, ``direct``, ``any_size``, ``design``, ``numerics``, ``printed_arrangements``,
        ``scenes``, ``refinement``, ``work_precision``, ``stability``, ``cost_fits``,
        ``scene_cost``, ``seconds`` and ``environment``.

    Examples
    --------
    >>> from weingarten.report import assemble
    >>> # skipped: the quick report takes minutes (every scene, study, solver and claim)
    >>> data = assemble.build("reports/quick", quick=True)  # doctest: +SKIP
    >>> data["mode"]  # doctest: +SKIP
    'quick'
    """
    outdir = Path(outdir)
    figdir = outdir / "figures"
    figdir.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    mode = "quick" if quick else "full"
    data = {"mode": mode}
    results, summ = claims_section(outdir, rerun_claims)
    data["claims"] = summ

    tasks = [(sweeps.scene_point, {"scene": s, "picture_dir": str(figdir)}) for s in scenes.names()]
    for sc, ref in sweeps.refinements():
        for v in ref.quick if quick else ref.full:
            tasks.append((sweeps.refinement_point, {"scene": sc, "value": v, "memory": not quick}))
    have = available()
    data["peers"] = {
        "installed": have,
        "missing": [p for p in sweeps.PEER_SOLVERS if p not in have],
    }
    for sc, (mq, mf, solvers) in sweeps.WORK_PRECISION.items():
        meshes = mq if quick else mf
        for k, mesh in enumerate(meshes):
            for solver in solvers:
                if solver in sweeps.PEER_SOLVERS and solver not in have:
                    continue
                if solver == "compas-dr" and k >= sweeps.PEER_MESHES:
                    continue
                tols = (None,) if solver in ("direct", "compas-fd") else sweeps.TOLERANCES[mode]
                if solver == "compas-dr":
                    tols = tuple(t for t in tols if t >= sweeps.PEER_MIN_TOL)
                for tol in tols:
                    tasks.append(
                        (
                            sweeps.work_precision_point,
                            {
                                "scene": sc,
                                "params": mesh,
                                "solver": solver,
                                "tol": tol or 0.0,
                                "repeats": 1 if quick else 3,
                            },
                        )
                    )
    for case in sweeps.STABILITY_CASES:
        tasks.append((sweeps.stability_point, {"case": case}))
    for hR, jit, levels in sweeps.FILM_CASES:
        for n in levels:
            tasks.append((sweeps.film_point, {"h_over_R": hR, "jitter": jit, "n_around": n}))
    say = Phases("report", progress)
    say(f"{len(tasks)} runs: scenes, refinement studies, work-precision, stability, films")
    recs = sweeps.run_tasks(
        tasks, executor=executor, progress=progress, desc=f"report: {len(tasks)} runs"
    )
    kinds = [t[0] for t in tasks]
    scene_recs = [r for k, r in zip(kinds, recs) if k is sweeps.scene_point]
    ref_recs = [r for k, r in zip(kinds, recs) if k is sweeps.refinement_point]
    wp_recs = [r for k, r in zip(kinds, recs) if k is sweeps.work_precision_point]
    st_recs = [r for k, r in zip(kinds, recs) if k is sweeps.stability_point]
    data["films"] = [r for k, r in zip(kinds, recs) if k is sweeps.film_point]

    studies = []
    for sc, ref in sweeps.refinements():
        param, theory = ref.param, ref.theory
        pts = [r for r in ref_recs if r["scene"] == sc]
        good = [p for p in pts if p["ok"] and np.isfinite(p["error"]) and p["error"] > 0]
        order = (
            scenes.observed_order([p["h"] for p in good], [p["error"] for p in good])
            if len(good) >= 2
            else float("nan")
        )
        studies.append(
            {
                "scene": sc,
                "param": param,
                "theory": theory,
                "observed": order,
                "points": pts,
                "measure": good[0]["measure"] if good else "",
            }
        )
    say("figures")
    conv_png = figures.convergence(studies, figdir / "convergence.png")
    wp_pngs = {}
    for sc in sweeps.WORK_PRECISION:
        wp_pngs[sc] = [
            figures.work_precision(
                wp_recs, sc, figdir / f"wp-{sc}-iteration.png", "iteration_error"
            )
        ]
        if any("discretisation_error" in r for r in wp_recs if r["scene"] == sc):
            wp_pngs[sc].append(
                figures.work_precision(
                    wp_recs, sc, figdir / f"wp-{sc}-discretisation.png", "discretisation_error"
                )
            )
    bench_dir = (
        outdir / "benchmarks"
        if (outdir / "benchmarks").exists()
        else ROOT / "reports" / "benchmarks"
    )
    bench_path = bench_dir / "springs_grid.json"
    cost = None
    if bench_path.exists():
        rows = json.loads(bench_path.read_text())["rows"]
        png, fits = figures.cost_growth(rows, figdir / "cost-growth.png")
        cost = {"rows": rows, "fits": fits, "png": png}
    scene_cost_png, scene_cost = figures.scene_cost(studies, figdir / "cost-scenes.png")
    compas_path = bench_dir / "compas_dr.json"
    compas = json.loads(compas_path.read_text())["rows"] if compas_path.exists() else None
    direct_path = bench_dir / "direct.json"
    data["direct"] = json.loads(direct_path.read_text()) if direct_path.exists() else None
    any_path = bench_dir / "any_size.json"
    data["any_size"] = json.loads(any_path.read_text()) if any_path.exists() else None

    say("inverse design")
    data["design"] = design_study(figdir, quick)
    design_bench = bench_dir / "design.json"
    data["design"]["bench"] = (
        json.loads(design_bench.read_text()) if design_bench.exists() else None
    )

    say("closed forms against mpmath")
    data["numerics"] = accuracy()
    data["printed_arrangements"] = printed_arrangements()
    data.update(
        scenes=scene_recs,
        refinement=studies,
        work_precision=wp_recs,
        stability=st_recs,
        cost_fits=cost["fits"] if cost else None,
        scene_cost={"png": scene_cost_png, "fits": scene_cost},
        seconds=time.perf_counter() - t0,
    )
    env = environment()
    data["environment"] = env
    (outdir / "report-data.json").write_text(json.dumps(data, indent=1, default=str))
    say("pages")
    md = with_contents(
        markdown(data, results, studies, conv_png, wp_pngs, cost, compas, env, outdir)
    )
    (outdir / "index.md").write_text(md)
    (outdir / "index.html").write_text(to_html(md))
    return data


def _full_link(outdir) -> str:
    """Return the committed full report's path, relative to a quick report's folder."""
    import os

    return os.path.relpath(ROOT / "reports" / "index.html", Path(outdir).resolve()).replace(
        os.sep, "/"
    )


def _claim(cid: str) -> str:
    """Return a claim's id linking to its row in the verification page."""
    return f"[`{cid}`](verification.html#claim-{cid})"


def _rel(p, outdir):
    return str(Path(p).resolve().relative_to(Path(outdir).resolve()))


def glance(data, env, outdir) -> list[str]:
    """Return the report's first lines after its title: one conclusion per line, with its numbers.

    A tree with uncommitted changes is said first, in bold; then the claims (how many hold, the
    errata), the certificates (on how many relaxed scenes the bound is proved, and which not), the
    largest direct benchmark (CHOLMOD, the direct and multilevel solves, on which BLAS), and the
    mutation score with its commit, each where the data has it.

    Parameters
    ----------
    data : dict
        The report's data (:func:`build`): ``claims``, ``scenes``, ``direct``.
    env : dict
        The environment (its ``git_revision``).
    outdir : str or pathlib.Path
        The report's folder (for the mutation data, as :func:`mutation_section`).

    Returns
    -------
    list of str
        Markdown lines: a heading and a bullet list.

    Examples
    --------
    >>> from weingarten.report.assemble import glance
    >>> data = {"claims": {"claims": 3, "by_verdict": {"holds": 2, "erratum": 1},
    ...         "mismatches": []}, "scenes": [], "direct": None}
    >>> lines = glance(data, {"git_revision": "c6da62d+dirty"}, "/nonexistent")
    >>> lines[2].startswith("**Built from a tree with uncommitted changes")
    True
    >>> lines[4]
    '- **Claims**: 3 checked, 2 hold and 1 erratum, each at its expected verdict.'
    """
    out = ["## At a glance", ""]
    rev = str(env.get("git_revision", "unknown"))
    if rev.endswith("+dirty"):
        out += [
            f"**Built from a tree with uncommitted changes (git {rev}): its numbers are not "
            "those of any commit.**",
            "",
        ]
    s = data.get("claims") or {}
    if s.get("claims"):
        v = s.get("by_verdict", {})
        miss = s.get("mismatches") or []
        out.append(
            f"- **Claims**: {s['claims']} checked, {v.get('holds', 0)} hold and "
            f"{v.get('erratum', 0)} "
            + ("erratum" if v.get("erratum", 0) == 1 else "errata")
            + (
                f"; **{len(miss)} not at their expected verdict** ({', '.join(miss)})."
                if miss
                else ", each at its expected verdict."
            )
        )
    certs = [(r["scene"], r["certificate"]) for r in data.get("scenes", []) if r.get("certificate")]
    if certs:
        bad = [sc for sc, c in certs if not c.get("proved")]
        out.append(
            f"- **Certificates**: the error bound and the stability are proved on "
            f"{len(certs) - len(bad)} of {len(certs)} relaxed scenes"
            + (f"; estimated on {', '.join(bad)} (section 2 says why)." if bad else ".")
        )
    bad = [r for r in data.get("stability", []) if not r.get("ok")]
    if data.get("stability"):
        limit = [r["case"] for r in bad if r["case"] in sweeps.BEYOND_THE_PROBLEMS_LIMIT]
        ours = [
            (r["case"], r.get("newton") or {})
            for r in bad
            if r["case"] not in sweeps.BEYOND_THE_PROBLEMS_LIMIT
        ]
        out.append(
            f"- **Stiff and extreme cases** (section 5): {len(data['stability']) - len(bad)} of "
            f"{len(data['stability'])} converge"
            + (f"; beyond the problem's own limit: {', '.join(limit)}" if limit else "")
            + "".join(
                f"; **the relaxation fails on {case}**, "
                + (
                    "Newton solves it from the same start (a limit of the relaxation)"
                    if nw.get("converged")
                    else (
                        f"and so does Newton ({nw['reason']})"
                        if nw
                        else "no other solver tried on it"
                    )
                )
                for case, nw in ours
            )
            + "."
        )
    d = data.get("direct")
    if d and d.get("rows"):
        n = max(r["n"] for r in d["rows"])
        t = {r["method"]: r["seconds"] for r in d["rows"] if r["n"] == n}
        blas = d.get("environment", {}).get("blas")
        ref = any(b.get("reference") for b in blas or [])
        parts = [f"{k} {t[k]:.2f} s" for k in ("cholmod", "solve_linear", "pyamg SA-CG") if k in t]
        out.append(
            f"- **Linear nets, {n}² grid**: "
            + ", ".join(parts)
            + (
                " (CHOLMOD on the reference BLAS: a fallback, not at its best)."
                if ref
                else (" (on an optimised BLAS)." if blas else ".")
            )
        )
    dome = Path(__file__).resolve().parents[2] / "reports" / "benchmarks" / "dome.json"
    if dome.exists():
        rows = {r["solver"]: r for r in json.loads(dome.read_text()).get("rows", [])}
        ours, peer = rows.get("weingarten SLSQP"), rows.get("jax_fdm SLSQP")
        if ours and "seconds" in ours:
            line = (
                f"- **Inverse design, Liew's 613-node dome** (jax_fdm's test case, 1,154 "
                f"constraints): ours {ours['seconds']:.1f} s to load path "
                f"{ours['load_path']:.2f} (paper: 283), "
                + ("converged" if ours["success"] else f"not converged ({ours['message']})")
            )
            if peer and "seconds" in peer:
                line += (
                    f"; jax_fdm's SLSQP {peer['seconds']:.1f} s to "
                    f"{peer.get('load_path', float('nan')):.2f}, "
                    + ("converged" if peer["success"] else f"stopped: {peer['message']}")
                    + f" (constraints violated by up to {peer.get('band_violation', 0):.1e} m)"
                )
            rel = os.path.relpath(dome, Path(outdir).resolve()).replace(os.sep, "/")
            out.append(line + f" ([data]({rel})).")
    path = Path(outdir) / "mutation.json"
    if not path.exists():
        path = Path(__file__).resolve().parents[2] / "reports" / "mutation.json"
    if path.exists():
        m = json.loads(path.read_text())
        c = m.get("counts", {})
        out.append(
            f"- **Mutation score**: {100 * m.get('score', 0):.1f} % of planted faults caught "
            f"({c.get('killed', 0)} killed, {c.get('survived', 0)} survived, "
            f"{c.get('equivalent', 0)} equivalent; run at "
            f"{m.get('environment', {}).get('git_revision', 'unknown')})."
        )
    return out + [""]


def markdown(data, results, studies, conv_png, wp_pngs, cost, compas, env, outdir) -> str:
    """Return the report's Markdown: its eight sections and the environment footer.

    1 claims (the summary and the errata), 2 scenes (picture, oracle, certificate, checks), 3 error
    against run time, 4 convergence under refinement and the soap films, 5 numerical stability and
    the closed forms against mpmath, 6 cost growth (benchmarks), 7 inverse design, 8 mutation score.
    Figures are linked relative to outdir.

    Parameters
    ----------
    data : dict
        The report's data (as :func:`build` collects it).
    results : list of dict
        The claims' results.
    studies : list of dict
        The refinement studies (``scene``, ``param``, ``theory``, ``observed``, ``points``,
        ``measure``).
    conv_png : pathlib.Path
        The convergence figure.
    wp_pngs : dict
        {scene: [work-precision figures]}.
    cost : dict or None
        The springs-grid benchmark: ``rows``, ``fits``, ``png``.
    compas : list of dict or None
        The rows of benchmarks/bench_compas.py.
    env : dict
        The environment (:func:`weingarten.report.environment.environment`).
    outdir : pathlib.Path
        The report's folder.

    Returns
    -------
    str
        The Markdown (with the contents marker: :func:`weingarten.report.pages.with_contents`).

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from weingarten.report import assemble, verification
    >>> data = {"mode": "quick", "seconds": 12.0, "claims": verification.summary([]),
    ...         "scenes": [], "peers": {"installed": [], "missing": []}, "work_precision": [],
    ...         "stability": [], "films": []}  # an empty report
    >>> env = {"date": "2026-01-01", "machine": "M", "processor": "P", "cpu_count": 2,
    ...        "python": "3.11", "packages": {}, "git_revision": "c6da62d"}
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     png = Path(tmp) / "figures" / "convergence.png"
    ...     md = assemble.markdown(data, [], [], png, {}, None, None, env, Path(tmp))
    >>> print(md.splitlines()[0])
    # weingarten: the report
    >>> [line for line in md.splitlines() if line.startswith("## ")][:4]
    ['## At a glance', '## 1. Claims', '## 2. Scenes', '## 3. Error against run time']
    """
    s = data["claims"]
    out = [
        "# weingarten: the report",
        "",
        "Adiels & Williams, *Weingarten surfaces, the Codazzi equations and the membrane theory "
        "for the formfinding of tension structures, shells and vaults*: every claim checked, every "
        f"scene relaxed and measured against its closed form, the solvers timed. Mode: "
        f"**{data['mode']}** (built in {data['seconds']:.0f} s wall"
        + (
            "; the quick report CI runs: two or three meshes per study, one repeat per timing. The "
            f"full report is the committed one, [reports/index.html]({_full_link(outdir)})"
            if data["mode"] == "quick"
            else ""
        )
        + "). "
        "Every claim, its proof method and its twin: [the verification report](verification.html) "
        "([Markdown](verification.md)).",
        "",
        *glance(data, env, outdir),
        CONTENTS,
        "",
    ]
    # 1 claims
    out += [
        "## 1. Claims",
        "",
        f"**{s['claims']} claims**: "
        + ", ".join(f"{v} {k}" for k, v in sorted(s["by_verdict"].items()))
        + "; by method "
        + ", ".join(f"{v} {k}" for k, v in sorted(s["by_method"].items()))
        + (
            ". Mismatches with the expected verdict: **" + ", ".join(s["mismatches"]) + "**"
            if s["mismatches"]
            else ". Every claim reached its expected verdict."
        ),
        "",
        errata_summary(results),
        "",
        "| kind | slip | erratum | reference | printed | corrected |",
        "|---|---|---|---|---|---|",
    ]
    for kind, slips in errata_groups(results).items():
        for slip, rs in slips.items():
            for r in rs:
                out.append(
                    f"| {kind} | `{slip}` | {_claim(r['id'])} | {cell(r['paper_ref'])} | "
                    f"{cell_math(r['printed'])} | {cell_math(r['corrected'])} |"
                )
    # 2 scenes
    out += [
        "",
        "## 2. Scenes",
        "",
        "Each scene reproduces a figure or a special case of the paper and is held to a closed "
        "form (`weingarten scenes`, `weingarten relax SCENE`).",
        "",
    ]
    certs = [(r["scene"], r["certificate"]) for r in data["scenes"] if r.get("certificate")]
    if certs:
        proved = [s for s, c in certs if c.get("proved")]
        others = [
            f"{s} ({c['note'].split('not proved: ')[-1]})"
            for s, c in certs
            if not c.get("proved") and "not proved: " in c["note"]
        ]
        out += [
            f"Certificates: the error bound and the stability are **proved** on {len(proved)} of "
            f"{len(certs)} scenes (`weingarten.proofs`: every rounding bounded); estimated on "
            + ("; ".join(others) if others else "none")
            + ".",
            "",
        ]
    for r in data["scenes"]:
        checks = r.get("checks", [])
        n_bad = sum(not c["ok"] for c in checks)
        status = "all checks pass" if r.get("ok") else f"**FAILED** {r.get('reason', '')}"
        out += [f"### {r['scene']} ({r.get('figure', '')})", ""]
        if r.get("picture"):
            out += [f"![{r['scene']}]({_rel(r['picture'], outdir)})", ""]
        rl = r.get("relax")
        out += [
            f"{r.get('summary', '')}. Oracle: {r.get('oracle', '')}. {status}"
            + (
                f"; relaxed in {rl['iterations']} iterations, "
                f"{rl['seconds']:.3f} s, residual {rl['residual']:.1e}"
                if rl
                else "; no relaxation (built from the closed forms)"
            )
            + ".",
            "",
        ]
        cert = r.get("certificate")
        if cert:
            verdict = {True: "**stable**", False: "**not stable**", None: "stability not known"}[
                cert["stable"]
            ]
            bound = cert["bound"]
            how = "proved" if cert.get("proved") else "estimated"
            out += [
                f"Certificate (`weingarten.certify`): {verdict} ({how})"
                + (
                    f", the relaxed state within {_fmt(bound)} m of the exact equilibrium ({how})"
                    if np.isfinite(bound)
                    else ""
                )
                + f" ({cert['note']}).",
                "",
            ]
        rows = ["| check | measured | limit | ok | oracle |", "|---|---|---|---|---|"]
        for c in checks:
            lim = (
                f"[{c['limit'][0]:.3g}, {c['limit'][1]:.3g}]"
                if c["kind"] == "range"
                else (("<= " if c["kind"] == "max" else ">= ") + f"{c['limit']:.3g}")
            )
            rows.append(
                f"| {cell(c['name'])} | {c['value']:.4g} | {lim} | "
                f"{'yes' if c['ok'] else '**no**'} | {cell(c['oracle'])} |"
            )
        head = (
            f"{r['scene']}: {len(checks)} checks "
            + ("pass" if not n_bad else f"run, {n_bad} FAIL")
            + (f", {rl['iterations']} iterations" if rl else "")
        )
        out += details(head, rows, open_=bool(n_bad) or not r.get("ok"))
    # 3 work-precision
    out += [
        "## 3. Error against run time",
        "",
        "Work-precision: for each scene with an oracle, the error against the exact discrete "
        "solution (the iteration error; each scene names its reference) and against the continuum "
        "closed form (the discretisation error), on separate plots, against wall time as the "
        "stopping tolerance and the mesh vary, "
        "per solver. Timings: one untimed warm-up (its time, with the JIT compile when numba's "
        "cache is cold, in the warm-up column; the springs benchmark of section 6 gives the cold "
        "compile on an empty cache), then the minimum of the repeats. The iteration error is drawn "
        "in the certificate's norm (the 2-norm over the free coordinates) and, dotted with open "
        "markers, the certificate's error bound from the residual alone (`Result.certificate`, "
        "`weingarten.certify`), which a user without the exact solution is given; the table gives "
        "the max-norm error, and the bound beside the 2-norm error it bounds. Failed runs are "
        "marked x and listed. Peers "
        f"(springs-only scenes; compas_dr on each scene's first {sweeps.PEER_MESHES} meshes and "
        f"down to tol {sweeps.PEER_MIN_TOL:g}): "
        + (", ".join(data["peers"]["installed"]) or "none installed")
        + (
            f"; not installed here: {', '.join(data['peers']['missing'])} "
            f'(pip install -e ".[bench]")'
            if data["peers"]["missing"]
            else ""
        )
        + ".",
        "",
    ]
    pairs = [
        (r["solver"], r["error_bound"] / r["bounded_error"], bool(r.get("bound_proved")))
        for r in data["work_precision"]
        if r.get("ok") and r.get("error_bound") is not None and (r.get("bounded_error") or 0) > 0
    ]
    if pairs:
        ratio = np.array([a for _, a, _ in pairs])
        per = {}
        for sv, a, _ in pairs:
            per.setdefault(sv, []).append(a)
        at = out.index("## 3. Error against run time") + 2  # the section opens with it
        out[at:at] = [
            f"**Conclusion**: over {len(pairs)} runs the certificate's bound holds "
            + (
                "on every one"
                if (ratio >= 1).all()
                else f"on {int((ratio >= 1).sum())}; **on {int((ratio < 1).sum())} it is below "
                "the error**"
            )
            + f" (in the same norm), proved on {sum(p for _, _, p in pairs)} of them. Its median "
            "ratio to the error: "
            + ", ".join(f"{sv} {np.median(v):.3g}x" for sv, v in sorted(per.items()))
            + " (the relaxations' residual is the slowest mode's, which the bound ||r|| / "
            "lambda_min measures exactly; Newton's error is at the rounding level, below what a "
            "residual can resolve).",
            "",
        ]
    for sc, pngs in wp_pngs.items():
        refs = sorted(
            {
                r["reference"]
                for r in data["work_precision"]
                if r["scene"] == sc and r.get("reference")
            }
        )
        out += [f"### {sc}", "", " ".join(f"![{sc}]({_rel(p, outdir)})" for p in pngs), ""]
        if refs:
            out += ["Reference: " + "; ".join(refs) + ".", ""]
        rows = [
            "| solver | nodes | tol | s (min) | s (max) | warm-up s | iterations | iteration error "
            "(max norm) "
            "| error bound (2-norm) / 2-norm error | discretisation error | ok |",
            "|---|---|---|---|---|---|---|---|---|---|---|",
        ]
        runs = [r for r in data["work_precision"] if r["scene"] == sc]
        for r in runs:
            eb, be = r.get("error_bound"), r.get("bounded_error")
            ratio = f"{_fmt(eb)} / {_fmt(be)}" if eb is not None else "-"
            rows.append(
                f"| {r['solver']} | {r.get('nodes', '-')} | {_fmt(r['tol'], '.0e')} | "
                f"{_fmt(r.get('seconds'))} | "
                f"{_fmt(max(r['repeat_seconds']) if r.get('repeat_seconds') else None)} | "
                f"{_fmt(r.get('first_seconds'))} | {r.get('iterations', '-')} | "
                f"{_fmt(r.get('iteration_error'))} | {ratio} | "
                f"{_fmt(r.get('discretisation_error'))} | {_fmt(r['ok'])}"
                + (f" {cell(r['reason'])}" if not r["ok"] else "")
                + " |"
            )
        n_bad = sum(not r["ok"] for r in runs)
        out += details(
            f"{sc}: {len(runs)} runs" + (f", {n_bad} failed" if n_bad else ", none failed"), rows
        )
    if compas:
        out += [
            "Against compas_dr (benchmarks/bench_compas.py, same net and residual):",
            "",
            "| grid | compas_dr s | weingarten s | speedup | nested s | speedup |",
            "|---|---|---|---|---|---|",
        ]
        for r in compas:
            nest = r.get("nested") or {}
            out.append(
                f"| {r['n']}^2 | {r['compas_dr']['seconds']:.2f} | "
                f"{r['weingarten']['seconds']:.3f} | {r['speedup']:.0f} | "
                f"{_fmt(nest.get('seconds'))} | {_fmt(r.get('speedup_nested'), '.0f')} |"
            )
        out.append("")
    # 4 convergence
    out += [
        "## 4. Convergence under refinement",
        "",
        f"![convergence]({_rel(conv_png, outdir)})",
        "",
        "| scene | error measure | levels | observed order | theory |",
        "|---|---|---|---|---|",
    ]
    for st in studies:
        lv = ", ".join(
            f"{p['param']}={p['value']}" + ("" if p["ok"] else " (failed)") for p in st["points"]
        )
        out.append(
            f"| {st['scene']} | {cell(st['measure'])} | {lv} | {_fmt(st['observed'], '.2f')} | "
            f"{_fmt(st['theory'], '.0f') if st['theory'] else 'see note'} |"
        )
    for st in studies:
        if not st["theory"]:
            out += [
                "",
                f"{st['scene']}: no theoretical order (the cable frame's fixed corners limit it: "
                f"{_fmt(st['observed'], '.2f')} measured here); the exact Enneper frame of the "
                "same scene converges at 2 (tests/scenes/test_scenes.py).",
            ]
    out += [
        "",
        "Soap films on any mesh (scene `catenoid-film`: a pure film between rings of radius R at "
        "separation h, its nodes moving along their normals only, film_tangent='auto'): the area "
        "and the polyhedral neck radius against the catenoid R = a cosh(h/2a), A = pi a (h + a "
        "sinh(h/a)); beyond h/R = 1.3255 the run must report that the film pinches.",
        "",
        "| h/R | jitter | n_around | converged | iterations "
        "| area error | neck error | order (area, neck) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    films = data.get("films", [])
    for hR, jit in dict.fromkeys((r["h_over_R"], r["jitter"]) for r in films):
        rows = [r for r in films if r["h_over_R"] == hR and r["jitter"] == jit]
        good = [r for r in rows if r.get("ok") and r.get("area_error")]
        orders = "-"
        if len(good) >= 2:
            h = [r["h"] for r in good]
            orders = (
                f"{scenes.observed_order(h, [r['area_error'] for r in good]):.2f}, "
                f"{scenes.observed_order(h, [r['neck_error'] for r in good]):.2f}"
            )
        for k, r in enumerate(rows):
            why = r.get("reason", r.get("error", "failed"))
            conv = (
                "yes"
                if r.get("converged")
                else "no: "
                + (
                    "the film pinches (" + why.split("the film pinches: ", 1)[1].split(";")[0] + ")"
                    if "the film pinches: " in why
                    else cell(why[:90])
                )
            )
            out.append(
                f"| {hR} | {jit} | {r['n_around']} | {conv} | {r.get('iterations', '-')} | "
                f"{_fmt(r.get('area_error'))} | {_fmt(r.get('neck_error'))} | "
                f"{orders if k == 0 else ''} |"
            )
    out.append("")
    # 5 stability
    out += [
        "## 5. Numerical stability on stiff and extreme cases",
        "",
        "Each case is relaxed and held to its reference (a direct solve or Newton); a case that "
        "must fail (beyond the compression limit) is listed with the reason the solver gave.",
        "",
    ]
    rows = [
        "| case | parameters | converged | iterations | "
        "s | error vs reference | certified error | worst node | reason |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in data["stability"]:
        how = "proved" if r.get("proved") else "estimated"
        rows.append(
            f"| {r['case']} | {cell(r.get('parameters', ''))} | {_fmt(r['ok'])} | "
            f"{r.get('iterations', '-')} | {_fmt(r.get('seconds'))} | {_fmt(r.get('error'))} "
            f"({r.get('reference', '')}) | "
            + (f"{_fmt(r.get('bound'))} ({how})" if r.get("bound") is not None else "-")
            + f" | {r.get('worst_node', '-')} | {cell(r.get('reason', ''))} |"
        )
    n_ok = sum(bool(r["ok"]) for r in data["stability"])
    out += details(
        f"{len(data['stability'])} cases: {n_ok} converged to their reference, "
        f"{len(data['stability']) - n_ok} stopped with a reason",
        rows,
        open_=True,
    )
    out += [
        "",
        "### The closed forms in float64 against mpmath at 50 digits",
        "",
        "Relative error of each generated closed form (as the solver evaluates it) at ordinary "
        "inputs, inputs scaled by 1e-6 and 1e6, and near its singular or cancelling regime; cond "
        "is the condition number sum |x_i df/dx_i| / |f| of the function itself, so an error up to "
        "about cond x 1.1e-16 is the inputs' own sensitivity. Rows with an error above 1e-12 are "
        "listed (all points: report-data.json). Where a printed arrangement lost more than its "
        "conditioning ("
        + "; ".join(
            f"{a['printed']}: {_fmt(a['printed_error'])} at {a['point']}"
            + (
                f", {_fmt(a['printed_over_cond_eps'])} x cond x eps"
                if "printed_over_cond_eps" in a
                else ""
            )
            + f"; generated {_fmt(a['generated_error'])}"
            for a in data.get("printed_arrangements", [])
        )
        + "), the derivations give a rearrangement proven equal "
        f"({', '.join(a['claim'] for a in data.get('printed_arrangements', []))}) and the "
        f"generated code uses it.",
        "",
    ]
    rows = [
        "| closed form | point | output | error | cond | error / (cond eps) | note |",
        "|---|---|---|---|---|---|---|",
    ]
    acc = data.get("numerics", [])
    for r in acc:
        if r.get("error") is None or r["error"] > 1e-12:
            rows.append(
                f"| {r['form']} | {cell(r['point'])} | {r['output']} | {_fmt(r.get('error'))} | "
                f"{_fmt(r.get('condition'))} | {_fmt(r.get('error_over_cond_eps'))} | "
                f"{r.get('note', '')} |"
            )
    worst = max(
        (r["error_over_cond_eps"] for r in acc if r.get("error_over_cond_eps") is not None),
        default=float("nan"),
    )
    n_none = sum(r.get("error") is None for r in acc)
    out += details(
        f"{len(acc)} points, {len(rows) - 2 - n_none} with an error above 1e-12"
        + (f", {n_none} not evaluated" if n_none else "")
        + "; the largest error / (cond eps) "
        f"is {_fmt(worst)}",
        rows,
    )
    # 6 cost growth
    out += ["## 6. Cost growth", ""]
    if cost:
        cold = next(
            (
                r.get("cold_first_call_20x20")
                for r in cost["rows"]
                if r.get("cold_first_call_20x20")
            ),
            None,
        )
        out += [
            f"![cost growth]({_rel(cost['png'], outdir)})",
            "",
            f"Cold start (first relax of a 20 x 20 springs grid on an empty numba cache, compile "
            f"included): {_fmt(cold)} s.",
            "",
            "Fitted exponents (time or memory against nodes): "
            + ", ".join(f"{k} {v:.2f}" for k, v in cost["fits"].items())
            + ".",
            "",
            "| grid | nodes | DR s | nested s | direct s | "
            "ms/iteration | M spring-updates/s | relax MB |",
            "|---|---|---|---|---|---|---|---|",
        ]
        for r in cost["rows"]:
            if "failed" in r:
                out.append(f"| {r['n']}^2 | failed: {r['failed']} | | | | | | |")
                continue
            out.append(
                f"| {r['n']}^2 | {r['nodes']} | {r['seconds']:.3f} | {r['nested_seconds']:.3f} | "
                f"{r['direct_seconds']:.3f} | {r['ms_per_iteration']:.2f} | "
                f"{r['spring_updates_per_s'] / 1e6:.0f} | {r['relax_traced_peak_mb']:.1f} |"
            )
    else:
        out.append("No benchmark data: run `python benchmarks/bench_springs.py`.")
    direct = data.get("direct")
    if direct and direct.get("rows"):
        out += [
            "",
            "**The direct reference** (benchmarks/bench_direct.py; springs-only grids held on "
            "their boundary in all three coordinates, one process, the minimum of "
            + str(direct["repeats"])
            + " repeats after a "
            "warm-up; errors against CHOLMOD). `solve_linear` factorises L_FF once per distinct "
            "set of free coordinates and solves those coordinates together, with CHOLMOD where "
            "scikit-sparse is installed (`weingarten.solvers.factor`); 'per coordinate' is what it "
            "did before (SuperLU three times); 'pyamg SA-CG' is `weingarten.solvers.multilevel` "
            "(smoothed-aggregation AMG preconditioning CG, to 1e-10 relative residual per "
            "coordinate: the first step of the O(N) solver).",
            "",
            "| grid | nodes | method | s | error (m) | over the "
            "fastest | backend, factorisations / iterations |",
            "|---|---|---|---|---|---|---|",
        ]
        for r in direct["rows"]:
            extra = (
                f"{r['backend']}, {r['factorisations']}"
                if "backend" in r
                else f"{r['iterations']} CG iterations, {r['levels']} levels"
                if "iterations" in r
                else ""
            )
            out.append(
                f"| {r['n']}^2 | {r['nodes']} | {r['method']} | {r['seconds']:.3f} | "
                f"{_fmt(r['error'])} | {r['over_best']:.2f} | {extra} |"
            )
    out += _any_size_section(data.get("any_size"))
    sc_cost = data.get("scene_cost", {})
    if sc_cost.get("fits"):
        out += [
            "",
            "The scenes' relaxations along their refinement studies (section 4): wall time of "
            "`relax` and, in the full report, the peak of its numpy allocations (a second, "
            "untimed run under tracemalloc), against nodes.",
            "",
            f"![scene cost growth]({_rel(sc_cost['png'], outdir)})",
            "",
            "| scene | nodes | relax s | iterations | peak MB | time exponent | memory exponent |",
            "|---|---|---|---|---|---|---|",
        ]
        for name, f in sc_cost["fits"].items():
            pts = [
                p
                for st in data["refinement"]
                if st["scene"] == name
                for p in st["points"]
                if p.get("relax_seconds")
            ]
            cols = [
                ", ".join(_fmt(p.get(k)) for p in pts)
                for k in ("nodes", "relax_seconds", "iterations", "peak_mb")
            ]
            out.append(
                f"| {name} | "
                + " | ".join(cols)
                + f" | {_fmt(f.get('time'))} | {_fmt(f.get('memory'))} |"
            )
    post = ROOT / "reports" / "benchmarks" / "postprocess.json"
    if (Path(outdir) / "benchmarks" / "postprocess.json").exists():
        post = Path(outdir) / "benchmarks" / "postprocess.json"
    if post.exists():
        rows = json.loads(post.read_text())["rows"]
        out += [
            "",
            "Post-processing against the relaxation (benchmarks/bench_postprocess.py, the catenoid "
            "scene, one process): the scene's checks, then its output fields (quadric-fit "
            "curvature, homogenised stresses) and the .vtu; the goal is post-processing within "
            "the relaxation's own time.",
            "",
            "| nodes | relax s | checks s | fields + .vtu s | post / relax | goal |",
            "|---|---|---|---|---|---|",
        ]
        for r in rows:
            out.append(
                f"| {r['nodes']} | {r['relax_s']:.2f} | {r['checks_s']:.2f} | "
                f"{r['fields_and_write_s']:.2f} | {r['post_over_relax']:.2f} | "
                f"{'met' if r['ok'] else 'missed'} |"
            )
    out += design_section(data.get("design"), outdir)
    out += mutation_section(outdir)
    out += ["", footer_markdown(env)]
    return "\n".join(out)


def design_study(figdir, quick: bool) -> dict:
    """Run the inverse design for the report and draw its figures.

    Liew's arch over a range of vertices (the optimum against the exact discrete and the continuum
    closed forms), a rise-bounded arch (SLSQP), a shape fit (least squares), and their histories
    and figures; the alignment of stress and curvature directions on the hanging shell and on a
    saddle; the linear Weingarten form-finding on patches and spheres.

    Parameters
    ----------
    figdir : pathlib.Path
        The figures' folder.
    quick : bool
        Fewer vertices, iterations and meshes (the quick report).

    Returns
    -------
    dict
        ``alignment``, ``alignment_saddle``, ``linear_weingarten``, ``arch`` (the rows without
        their histories), ``arch_png``, ``arch_fits``, ``history_png``, ``bounded`` (the
        rise-bounded arch against its closed forms) and ``fit`` (the shape fit).

    Examples
    --------
    >>> from pathlib import Path
    >>> from weingarten.report import assemble
    >>> # skipped: minutes of optimisation (the arches, the shape fit, two alignments, Appendix D)
    >>> d = assemble.design_study(Path("reports/quick/figures"), quick=True)  # doctest: +SKIP
    >>> sorted(d["bounded"])  # doctest: +SKIP
    ['iterations', 'load_path', 'load_path_closed_form', 'q', 'q_closed_form', 'rise', 'success']
    """
    nvs = (5, 11, 21, 41, 81) if quick else (5, 11, 21, 41, 81, 161, 321)
    rows = cases.arch_study(nvs)
    png, fits = figures.arch_convergence(rows, figdir / "design-arch.png")
    nv = 21
    r3 = optimise(
        cases.arch(nv),
        [P.force_densities(groups="shared", lower=-1000.0, upper=-1e-3)],
        [G.load_path()],
        constraints=[G.Bound(G.Positions([nv // 2], "z"), upper=3.0)],
    )
    net, Xt, qt, act = cases.fit_problem(12)
    start = net.copy()
    rng = np.random.default_rng(0)
    start.q[act] = qt[act] * (1 + 0.5 * rng.choice([-1, 1], len(act)))
    free = np.flatnonzero(~net.fixed.all(axis=1))
    fit = optimise(
        start, [P.force_densities(act, lower=1e-3)], [G.target_positions(free, Xt[free])], tol=1e-15
    )
    hist = {
        "arch, 81 vertices (L-BFGS-B)": next(
            r["history"] for r in rows if r["nv"] == 81 and r["lumping"] == "consistent"
        ),
        "arch, rise <= 3 m (SLSQP)": r3.history,
        f"shape fit, 12 x 12 grid, {len(act)} q (least squares)": fit.history,
    }
    hpng = figures.design_history(hist, figdir / "design-history.png")
    Q = (cases.RHO * cases.SPAN / (nv - 1)) * (nv - 1) ** 2 / (8 * 3.0)
    alignments = {}
    for case, bounds, stem in (
        ("hanging-shell", (0.5, 2.0), "design-alignment"),
        ("saddle", (0.1, 10.0), "design-alignment-saddle"),
    ):
        al = cases.alignment_study(13, 2, 40 if quick else 150, bounds=bounds, case=case)
        al_png = {
            "hist": str(
                figures.angle_histogram(al["before"], al["after"], figdir / f"{stem}-hist.png")
            )
        }
        for key in ("before", "after"):
            field = np.full(len(al["tris"]), np.nan)
            field[al[key]["triangles"]] = np.degrees(al[key]["phi"])
            paths = picture(
                figdir / f"{stem}-{key}.png",
                al[f"X_{key}"],
                al["springs_index"],
                al["tris"],
                field,
                label("misalignment"),
                title=f"{case}, {key}: angle between the principal stress and "
                f"curvature directions (mean {al[key]['mean_deg']:.1f} degrees)",
                field_on="cell",
            )
            al_png[key] = str(paths[0])
        alignment = {k: v for k, v in al.items() if not isinstance(v, np.ndarray)}
        for key in ("before", "after"):
            alignment[key] = {k: v for k, v in al[key].items() if not isinstance(v, np.ndarray)}
        alignment["png"] = al_png
        alignment["q_range"] = (float(al["q_after"].min()), float(al["q_after"].max()))
        alignment["at_bounds"] = int(
            np.sum(
                (al["q_after"] <= al["bounds"][0] * 1.0000001)
                | (al["q_after"] >= al["bounds"][1] * 0.9999999)
            )
        )
        alignments[case] = alignment
    linear_weingarten_patch = cases.linear_weingarten_study((4, 8) if quick else (4, 8, 16))
    lw_sphere = cases.linear_weingarten_sphere_study((1, 2, 3) if quick else (1, 2, 3, 4, 5))
    lw_png, lw_fits = figures.lw_convergence(
        linear_weingarten_patch, lw_sphere, figdir / "design-linear-weingarten.png"
    )
    lw = {
        "patch": linear_weingarten_patch,
        "sphere": lw_sphere,
        "png": str(lw_png),
        "fits": lw_fits,
    }
    return {
        "alignment": alignments["hanging-shell"],
        "alignment_saddle": alignments["saddle"],
        "linear_weingarten": lw,
        "arch": [{k: v for k, v in r.items() if k != "history"} for r in rows],
        "arch_png": str(png),
        "arch_fits": fits,
        "history_png": str(hpng),
        "bounded": {
            "rise": float(r3.nodes[nv // 2, 2]),
            "q": float(r3.theta[0]),
            "q_closed_form": -Q,
            "load_path": r3.objective,
            "load_path_closed_form": cf.arch_load_path(
                Q, nv - 1, cases.RHO * cases.SPAN / (nv - 1), cases.SPAN
            ),
            "iterations": r3.iterations,
            "success": r3.success,
        },
        "fit": {
            "parameters": len(act),
            "q_error": float(np.abs(fit.theta / qt[act] - 1).max()),
            "iterations": fit.iterations,
            "seconds": fit.seconds,
            "success": fit.success,
        },
    }


def lw_section(lw, outdir) -> list[str]:
    """Return section 7's linear Weingarten form-finding as Markdown lines.

    By minimising the residual of 2TH + 2SK + p and by the fold relaxation, on the cap, a skew patch
    and the sphere: the figure, the fitted slopes and a table each for the patches and the spheres.

    Parameters
    ----------
    lw : dict or None
        ``patch`` and ``sphere`` (the studies' rows), ``png`` (the figure) and ``fits``; None: not
        run.
    outdir : pathlib.Path
        The report's folder (the figure is linked relative to it).

    Returns
    -------
    list of str
        The lines (none when not run).

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from weingarten.report.assemble import lw_section
    >>> lw_section(None, ".")
    []
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     lw = {"patch": [], "sphere": [], "png": Path(tmp) / "lw.png", "fits": {"cap": 2.0}}
    ...     lines = lw_section(lw, tmp)
    >>> lines[0], [line for line in lines if line.startswith("Fitted")]
    ('### Linear Weingarten form-finding by optimisation (Appendix D)',
     ['Fitted slopes: cap 2.00.'])
    """
    if not lw:
        return []
    out = [
        "### Linear Weingarten form-finding by optimisation (Appendix D)",
        "",
        'Appendix D leaves "the practicalities of linear Weingarten form-finding" open. Two ways, '
        "side by side: the fold-element relaxation (triangles of stress T, folds S theta, pressure "
        "p; the scenes weingarten-patch and weingarten-sphere) and "
        "`weingarten.design.form_find_linear_weingarten`, which minimises the residual 2TH + 2SK + "
        "p at every "
        "free node over the shape (each node moving along a fixed direction: the vertical over a "
        "plan, the radius of a sphere; H and K from a quadric fitted to its 1-ring; Newton's "
        "method with the exact complex-step Jacobian). T = 1 N/m, S = 0.1 N, p = 0.8 N/m^2 on the "
        "patches (the scene's), T = 1, S = 0.05 and the volume of the unit sphere on the sphere. "
        "The skew patch: a round plan mapped by (x + 0.2 y^2, y + 0.15 x^2 + 0.1 x y) and its rim "
        "held at 0.1 x - 0.15 y^2 + 0.1 x y: no symmetry and no closed form.",
        "",
        f"![linear Weingarten convergence]({_rel(lw['png'], outdir)})",
        "",
        "Fitted slopes: " + ", ".join(f"{k} {v:.2f}" for k, v in lw["fits"].items()) + ".",
        "",
        "| patch | rings | nodes | optimised - relaxed (m) | distance to the cap: optimised, "
        "relaxed (m) | max / median residual (D4) / p, optimised | max / median, relaxed | "
        "optimised: Newton steps, s | relaxed: iterations, s |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in lw["patch"]:
        err = (
            f"{_fmt(r['lw_error'])}, {_fmt(r['relax_error'])}"
            if "lw_error" in r
            else "(no closed form)"
        )
        reg = " (regularised)" if r["relax_regularised"] else ""
        out.append(
            f"| {r['boundary']} | {r['rings']} | {r['nodes']} | {_fmt(r['difference'])} | {err} | "
            f"{_fmt(r['lw_residual_D4'])} / {_fmt(r['lw_residual_D4_median'])} | "
            f"{_fmt(r['relax_residual_D4'])} / {_fmt(r['relax_residual_D4_median'])} | "
            f"{r['lw_iterations']}, {r['lw_seconds']:.2f} | {r['relax_iterations']}{reg}, "
            f"{r['relax_seconds']:.2f} |"
        )
    skew = [r for r in lw["patch"] if r["boundary"] == "skew" and r["relax_regularised"]]
    out += [
        "",
        "The residual columns measure both shapes the same independent way (the scene's 2-ring "
        "quadric fits, interior nodes). On the skew patch's concentric-ring mesh the largest value "
        "sits on the mesh's six seams (where the rings' node counts step) and falls slowly; the "
        "median falls at order 2.",
    ]
    if skew:
        out += [
            "",
            f"On the skew patch the relaxation with every node's full force balance does not "
            f"converge ({skew[0]['relax_full_balance']}): off a symmetric layout the nodes drift "
            "along the surface (triangles of isotropic stress and folds give their tangential "
            "motion next to no stiffness) and the residual stops falling. With the free nodes "
            "moving along their normals (`Net.regularise_film`: the surface and its normal balance "
            "unchanged) it converges in a few hundred iterations, and the two ways meet at order "
            "2. Minimising the residual has no tangential freedom to begin with.",
        ]
    out += [
        "",
        "| sphere subdivisions | nodes | pressure, optimised (N/m^2) | its error against 2T/R - "
        "2S/R^2 | relaxed | its error | difference | optimised: Newton steps, s | relaxed: "
        "iterations, s |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in lw["sphere"]:
        rel = (
            f"{r['relax_pressure']:.8f} | {_fmt(r['relax_error'])} | {_fmt(r['difference'])}"
            if "relax_pressure" in r
            else "(the relaxation's film mesh degenerates) | | "
        )
        rs = f"{r['relax_iterations']}, {r['relax_seconds']:.2f}" if "relax_pressure" in r else ""
        out.append(
            f"| {r['subdivisions']} | {r['nodes']} | {r['lw_pressure']:.8f} | "
            f"{_fmt(r['lw_error'])} | {rel} | {r['lw_iterations']}, {r['lw_seconds']:.2f} | {rs} |"
        )
    out += [
        "",
        "The sphere's optimisation starts from a smooth perturbation (radius times 1 + 0.05 (x y + "
        "z^2)); from a random start of fixed amplitude, rough on a fine mesh, Newton found buckled "
        "roots of the discrete equations at 10,242 nodes.",
        "",
    ]
    return out


def design_section(d, outdir) -> list[str]:
    """Return section 7, inverse design (weingarten.design), as Markdown lines.

    Against the closed forms and, from benchmarks/bench_design.py, against jax_fdm and the cost of a
    gradient; the alignment studies and the linear Weingarten form-finding (:func:`lw_section`).

    Parameters
    ----------
    d : dict or None
        What :func:`design_study` returns, with ``bench`` (the benchmark's data or None); None: not
        run.
    outdir : pathlib.Path
        The report's folder (the figures are linked relative to it).

    Returns
    -------
    list of str
        The lines.

    Examples
    --------
    >>> from weingarten.report.assemble import design_section
    >>> design_section(None, ".")
    ['', '## 7. Inverse design', '', 'Not run.']
    """
    out = ["", "## 7. Inverse design", ""]
    if not d:
        return out + ["Not run."]
    out += [
        "`weingarten.design` differentiates the equilibrium exactly (the adjoint of its equations; "
        "tests hold it to finite differences, its Taylor remainder and, for springs-only nets, the "
        "direct solve's derivative). **Liew's arch** (span 10 m, load 1 N/m, one shared force "
        "density, least load path): the optimum against the exact discrete optimum and the "
        "continuum's rise sqrt(3) d/4 = 4.330127 m and load path rho d^2/sqrt(3) = 57.735 N m "
        "(Pastrana et al. (A.2), (A.3); claims "
        + ", ".join(_claim(c) for c in ("design-arch-load-path", "design-arch-continuum"))
        + "). Two lumpings of "
        "the load: rho d/(nv - 1) on each interior node (the uniform load's share; the error falls "
        "as N^-2) and jax_fdm's rho d/nv on every node (the supports' share is lost to the "
        "reactions: a load-path error of about 1/N).",
        "",
        f"![arch convergence]({_rel(d['arch_png'], outdir)})",
        "",
        "Fitted slopes: " + ", ".join(f"{k} {v:.2f}" for k, v in d["arch_fits"].items()) + ".",
        "",
    ]
    rows = [
        "| vertices | load | rise (m) | rise error | load path (N m) | load path error | against "
        "the discrete optimum (load path, q) | iterations | s |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in d["arch"]:
        rows.append(
            f"| {r['nv']} | {r['lumping']} | {r['rise']:.6f} | {_fmt(r['rise_error'])} | "
            f"{r['load_path']:.6f} | {_fmt(r['load_path_error'])} | "
            f"{_fmt(r['load_path_vs_discrete'])}, {_fmt(r['q_vs_discrete'])} | {r['iterations']} | "
            f"{r['seconds']:.3f} |"
        )
    worst = max(abs(r["load_path_vs_discrete"]) for r in d["arch"])
    out += details(
        f"{len(d['arch'])} optimisations, the largest relative difference from the exact discrete "
        f"optimum's load path {_fmt(worst)}",
        rows,
    )
    b, f = d["bounded"], d["fit"]
    out += [
        "",
        f"With the rise held to at most 3 m (a constraint, SLSQP): rise {b['rise']:.10f} m, q "
        f"{b['q']:.10f} N/m (closed form {b['q_closed_form']:.10f}), load path "
        f"{b['load_path']:.10f} N m (closed form {b['load_path_closed_form']:.10f}), "
        f"{b['iterations']} iterations. A **shape fit** (a 12 x 12 grid relaxed with random q, its "
        f"shape the target, each of {f['parameters']} force densities started 50 % off): least "
        f"squares recovers q to {_fmt(f['q_error'])} relative in {f['iterations']} iterations "
        f"({f['seconds']:.2f} s).",
        "",
        f"![optimiser histories]({_rel(d['history_png'], outdir)})",
        "",
    ]
    a = d.get("alignment")
    if a:
        b0, b1 = a["before"], a["after"]
        out += [
            "### Stress directions along curvature directions",
            "",
            "The paper's closing question: \"in general the principal curvature and principal "
            "membrane stress directions will differ, but in principle they could be made to "
            "coincide by adjusting the 'cutting pattern' of the zero-length spring net\". On its "
            f"hanging shell (Figures 1-5: {a['n']} x {a['n']} springs, {a['openings']} openings, "
            f"film triangles carrying T(z)), each spring's q was adjusted within "
            f"{a['bounds'][0]:g}..{a['bounds'][1]:g} q0 to minimise the area-weighted "
            "misalignment sum A c^2, c = (s1 - s2)(k1 - k2) sin(2 phi)/2 (the springs' stress "
            "against the second fundamental form of a quadric fitted per triangle; T is isotropic "
            "and changes no direction; weingarten.design.alignment).",
            "",
            "| | mean angle (area-weighted) | 90th percentile | largest | directions undefined | M "
            "of (12) (N/m) | P of (12) (N^2/m^2) |",
            "|---|---|---|---|---|---|---|",
        ]
        for key, v in (("before", b0), ("after", b1)):
            out.append(
                f"| {key} | {v['mean_deg']:.2f} deg | {v['p90_deg']:.2f} deg | {v['max_deg']:.2f} "
                f"deg | {v['undefined']} triangles | {v['M'][0]:.3g} .. {v['M'][1]:.3g} | "
                f"{v['P'][0]:.3g} .. {v['P'][1]:.3g} |"
            )
        w = a["worst"]
        positive = min(b1["P"][0], b1["M"][0]) > 0
        out += [
            "",
            f"{a['iterations']} iterations of L-BFGS-B ({a['message']}) in {a['seconds']:.1f} s; q "
            f"now {a['q_range'][0]:.3g}..{a['q_range'][1]:.3g} q0, {a['at_bounds']} of "
            f"{a['springs']} springs at a bound. The surface moved by up to "
            f"{a['height_change']:.3g} m in height (its sag is {a['sag']:.3g} m) and the nodes by "
            f"up to {a['plan_change']:.3g} m in plan (the net sliding over the surface). "
            "P and M of the total stress "
            + (
                "stay positive (the membrane in biaxial tension: controlled)"
                if positive
                else "do not stay positive (a principal stress turned compressive)"
            )
            + f". The directions do not coincide everywhere: of the {w['count']} triangles with "
            f"the largest 5 % of angles after, {100 * w['near_held']:.0f} % lie within 1.5 "
            f"spacings of a held node and {100 * w['near_rim']:.0f} % of an opening's free rim "
            f"({100 * w['near_either']:.0f} % of either): "
            "there the support or the rim fixes the curvature directions (a free rim is a "
            "principal stress trajectory, and meets the held edge at its own angle), and the "
            "bounds on q bind.",
            "",
            f"![angle distribution]({_rel(a['png']['hist'], outdir)})",
            "",
            f"![before]({_rel(a['png']['before'], outdir)})",
            "",
            f"![after]({_rel(a['png']['after'], outdir)})",
            "",
        ]
    a = d.get("alignment_saddle")
    if a:
        b0, b1 = a["before"], a["after"]
        w = a["worst"]
        positive = min(b1["P"][0], b1["M"][0]) > 0
        out += [
            f"**A doubly-curved spring-and-film net** (anticlastic): a {a['n']} x {a['n']} grid on "
            "the square [-1, 1]^2 m, each quad split along one diagonal, a spring of q0 = 1 N/m on "
            "every triangle edge and film triangles of T = 0.5 N/m, the rim held on the hyperbolic "
            "paraboloid z = 0.3 (x^2 - y^2) (`weingarten.gallery.design_cases.saddle_net`). The "
            "diagonals all run one way, so the springs' principal stress directions start near 45 "
            f"degrees from the curvature directions, which run close to x and y. q was adjusted "
            f"within {a['bounds'][0]:g}..{a['bounds'][1]:g} q0.",
            "",
            "| | mean angle (area-weighted) | 90th percentile | "
            "largest | M of (12) (N/m) | P of (12) (N^2/m^2) |",
            "|---|---|---|---|---|---|",
        ]
        for key, v in (("before", b0), ("after", b1)):
            out.append(
                f"| {key} | {v['mean_deg']:.2f} deg | {v['p90_deg']:.2f} deg | {v['max_deg']:.2f} "
                f"deg | {v['M'][0]:.3g} .. {v['M'][1]:.3g} | {v['P'][0]:.3g} .. {v['P'][1]:.3g} |"
            )
        out += [
            "",
            f"{a['iterations']} iterations of L-BFGS-B ({a['message']}) in {a['seconds']:.1f} s; q "
            f"now {a['q_range'][0]:.3g}..{a['q_range'][1]:.3g} q0, {a['at_bounds']} of "
            f"{a['springs']} springs at a bound; the surface moved by up to "
            f"{a['height_change']:.3g} m in height and {a['plan_change']:.3g} m "
            "in plan. P and M "
            + ("stay positive" if positive else "do not stay positive")
            + ". Where the "
            f"largest angles stay ({w['count']} triangles, the largest 5 %; "
            f"{100 * w['near_either']:.0f} % of them near a held node, "
            f"{100 * w.get('on_ruling', float('nan')):.0f} % within half a spacing of the straight "
            "line x + y = 0 of the hyperbolic paraboloid, across the diagonal springs): the "
            "springs' stress there is nearly isotropic (median (s1 - s2)/(s1 + s2) "
            f"{w['anisotropy']:.3f}, against {w['anisotropy_all']:.3f} over the net), so its "
            "directions are barely defined. The measure c vanishes with either s1 - s2 or sin 2 "
            "phi, and the optimiser took the first way out there: those angles are not a failure "
            "to align a direction that exists.",
            "",
            f"![angle distribution, saddle]({_rel(a['png']['hist'], outdir)})",
            "",
            f"![saddle before]({_rel(a['png']['before'], outdir)})",
            "",
            f"![saddle after]({_rel(a['png']['after'], outdir)})",
            "",
        ]
    out += lw_section(d.get("linear_weingarten"), outdir)
    bench = d.get("bench")
    if not bench:
        return out + [
            "No benchmark data: run `python "
            "benchmarks/bench_design.py` (the `bench` extra, jax_fdm)."
        ]
    jf = bench.get("arch_jax_fdm") or {}
    first = {r["nv"]: r for r in bench.get("arch_first_call") or [] if "nv" in r}
    jfirst = {r["nv"]: r for r in bench.get("arch_jax_fdm_first_call") or [] if "nv" in r}
    ours = {r["nv"]: r for r in bench["arch"] if r["lumping"] == "jax_fdm"}
    if jf.get("rows"):
        out += [
            "Side by side with jax_fdm (benchmarks/bench_design.py, one machine; the same problem: "
            "jax_fdm's lumping, L-BFGS-B; jax_fdm's tolerance 1e-9 as in its test, ours 1e-12). "
            "First: a fresh process doing the one call, its whole wall time (start, imports, "
            "build, compilation); warm: the same call again in a process that has made it.",
            "",
            "| vertices | jax_fdm first s | weingarten first s | jax_fdm warm s | weingarten warm "
            "s | warm ratio | jax_fdm load path | weingarten load path |",
            "|---|---|---|---|---|---|---|---|",
        ]
        by = {}
        for r in jf["rows"]:
            by.setdefault(r["nv"], {})[r["call"]] = r
        for nv, c in by.items():
            o = ours.get(nv, {})
            fo = first.get(nv, {})
            if "warm" in c and o:
                jfo = jfirst.get(nv, {})
                out.append(
                    f"| {nv} | {jfo.get('process_seconds', float('nan')):.2f} | "
                    f"{fo.get('process_seconds', float('nan')):.2f} | "
                    f"{c['warm']['seconds']:.3f} | {o['warm_seconds']:.4f} | "
                    f"{c['warm']['seconds'] / o['warm_seconds']:.0f} | "
                    f"{c['warm']['load_path']:.10f} | {o['load_path']:.10f} |"
                )
        out += [""]
    if bench.get("gradient_cost"):
        out += [
            "The cost of a gradient (springs-only grids, q random per spring, goal sum |x - t|^2; "
            "minimum of repeats): from scratch it is the forward solve with its factorisation plus "
            "one back-substitution per coordinate; the goal is at most 2x the direct solve.",
            "",
            "| nodes | springs | direct solve s | equilibrium + factors s | gradient given it s | "
            "gradient from scratch s | from scratch / direct |",
            "|---|---|---|---|---|---|---|",
        ]
        for r in bench["gradient_cost"]:
            out.append(
                f"| {r['nodes']} | {r['springs']} | {r['direct_seconds']:.3f} | "
                f"{r['solve_seconds']:.3f} | {r['gradient_given_seconds']:.3f} | "
                f"{r['gradient_scratch_seconds']:.3f} | {r['gradient_over_direct']:.2f} |"
            )
        out += [""]
    if bench.get("shape_fit"):
        out += [
            "A shape fit (a grid relaxed with random q, one parameter per spring, q = 1 to start, "
            "every free node to its target point, the same bounds and iteration cap):",
            "",
            "| nodes | parameters | solver | s | iterations | shape error (m) | q error |",
            "|---|---|---|---|---|---|---|",
        ]
        for r in bench["shape_fit"]:
            if "failed" in r:
                out.append(f"| | | failed: {cell(r['failed'])} | | | | |")
                continue
            its = r.get("iterations", f"cap {r.get('iterations_cap')}")
            out.append(
                f"| {r['nodes']} | {r['parameters']} | {r['solver']} | {r['seconds']:.2f} | {its} "
                f"| {_fmt(r['shape_error'])} | {_fmt(r['q_error'])} |"
            )
    return out


def mutation_section(outdir) -> list[str]:
    """Return section 8, the mutation score (benchmarks/mutation.py), as Markdown lines.

    From outdir/mutation.json, else the repository's reports/mutation.json: the score, per target,
    and every mutant that was not killed with the reason it is equivalent, or listed as a gap.

    Parameters
    ----------
    outdir : str or pathlib.Path
        The report's folder.

    Returns
    -------
    list of str
        The lines (a note when there is no mutation data).

    Examples
    --------
    >>> import json, tempfile
    >>> from pathlib import Path
    >>> from weingarten.report.assemble import mutation_section
    >>> mutant = {"id": "m1", "path": "weingarten/net.py", "line": 12, "function": "fix",
    ...           "status": "survived", "before": "x", "after": "y", "operator": "swap"}
    >>> d = {"counts": {"killed": 3, "survived": 1, "equivalent": 0, "timeout": 0},
    ...      "mutants": [{**mutant, "status": "killed"}] * 3 + [mutant], "score": 0.75,
    ...      "settings": {"targets": ["weingarten/net.py"], "workers": 2}, "seconds": 60.0}
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     _ = (Path(tmp) / "mutation.json").write_text(json.dumps(d))
    ...     lines = mutation_section(tmp)
    >>> lines[1], "score **75.0 %**" in lines[3]
    ('## 8. Mutation score', True)
    >>> lines[7]
    '| `weingarten/net.py` | 4 | 3 | 1 | 0 |'
    """
    path = Path(outdir) / "mutation.json"
    path = path if path.exists() else ROOT / "reports" / "mutation.json"
    out = ["", "## 8. Mutation score", ""]
    if not path.exists():
        return out + ["No mutation data: run `weingarten bench mutation` (benchmarks/mutation.py)."]
    d = json.loads(path.read_text())
    c = d["counts"]
    out += [
        f"{len(d['mutants'])} faults planted one at a time (sign flips, lost factors, swapped "
        f"arguments, dropped terms, off-by-one indices, moved boundaries) in "
        f"{len(d['settings']['targets'])} files, each run against the tests that cover its file "
        f"and, for derivations, its claims: **{c['killed']} killed**, {c['survived']} survived, "
        f"{c['equivalent']} equivalent (shown to compute the same thing), {c.get('error', 0)} "
        f"could not run, {c['timeout']} timed out (the fault made the tests hang: detected): score "
        f"**{100 * d['score']:.1f} %** ((killed + timed out) / (killed + survived + timed out + "
        f"could not run)) in {d['seconds']:.0f} s with {d['settings']['workers']} workers.",
        "",
        "| file | mutants | killed | survived | equivalent |",
        "|---|---|---|---|---|",
    ]
    by = {}
    for m in d["mutants"]:
        by.setdefault(m["path"], []).append(m["status"])
    for f, st in by.items():
        out.append(
            f"| `{f}` | {len(st)} | {st.count('killed')} | "
            f"{st.count('survived') + st.count('timeout')} | {st.count('equivalent')} |"
        )
    rest = [m for m in d["mutants"] if m["status"] != "killed"]
    if rest:
        rows = ["| mutant | where | fault | status | why |", "|---|---|---|---|---|"]
        for m in rest:
            fault = (
                f"{cell_code(m['before'][:50])} -> {cell_code(m['after'][:50])} ({m['operator']})"
            )
            rows.append(
                f"| `{m['id']}` | `{m['path']}:{m['line']}` {m['function']} | {fault} | "
                f"{m['status']} | {cell(m.get('reason') or 'a gap: no test notices')} |"
            )
        kinds = Counter(m["status"] for m in rest)
        out += [""] + details(
            f"the {len(rest)} mutants not killed ("
            + ", ".join(f"{v} {k}" for k, v in kinds.items())
            + "): each with the reason it is equivalent, or marked a gap",
            rows,
        )
    return out


def to_html(md: str) -> str:
    r"""Return the report page: weingarten.report.pages renders the Markdown.

    Tables, MathML formulas, anchors, contents; the title 'weingarten: the report'.

    Parameters
    ----------
    md : str
        The report's Markdown (:func:`markdown`).

    Returns
    -------
    str
        The HTML page.

    Examples
    --------
    >>> from weingarten.report.assemble import to_html
    >>> page = to_html("# weingarten: the report\n\nText.\n")
    >>> "<title>weingarten: the report</title>" in page, '<h1 id="weingarten-the-report">' in page
    (True, True)
    """
    return html_page(md, "weingarten: the report")
