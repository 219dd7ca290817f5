"""Running the paper's claims and writing the verification report (``weingarten verify``).

``--workers N`` runs the claims in parallel.

sympy and the derivations are imported here, lazily: ``import weingarten`` does not load them.
"""

from __future__ import annotations

import json
import os
from collections import Counter
from pathlib import Path

from weingarten.report.environment import environment, footer_markdown
from weingarten.report.pages import (
    CONTENTS,
    cell,
    cell_math,
    details,
    with_contents,
)
from weingarten.report.pages import html_page as render

REPORTS = Path("reports")


def _run_one(claim_id: str) -> dict:
    """Run one claim by id, in this process, and return its result dict.

    A worker of ``run``: the registry is loaded once per process.
    """
    # the claims import sympy (0.3-0.5 s): loaded when claims are run or listed, not on import
    from derivations.runner import load_all, run_claim

    return run_claim(load_all()[claim_id]).to_dict()


def run(pattern: str | None = None, progress=None, workers: int = 1) -> list[dict]:
    """Run every claim, or those whose id or reference contains ``pattern``.

    ``workers`` > 1 runs them in that many processes (forked: they inherit the loaded registry;
    each claim's ``seconds`` is then its own time in its worker); ``progress`` is called with each
    result as it arrives.

    Parameters
    ----------
    pattern : str or None, default None
        A part of the claims' id or paper reference (any case); None: every claim.
    progress : callable or None, default None
        Called with each result dict as it arrives.
    workers : int, default 1
        The processes.

    Returns
    -------
    list of dict
        The results (``ClaimResult.to_dict``: ``id``, ``paper_ref``, ``section``, ``statement``,
        ``method``, ``verdict``, ``expected``, ``ok``, ``seconds``, ...), in the registry's order.

    Examples
    --------
    >>> from weingarten.report import verification
    >>> results = verification.run("LW-P-")
    >>> [(r["id"], r["verdict"], r["ok"]) for r in results]  # doctest: +NORMALIZE_WHITESPACE
    [('LW-P-expanded', 'erratum', True), ('LW-P-constant', 'erratum', True),
     ('LW-P-third-form', 'erratum', True), ('LW-P-sign-rule', 'holds', True)]
    """
    # the claims import sympy (0.3-0.5 s): loaded when claims are run or listed, not on import
    from derivations.runner import load_all

    claims = load_all()
    ids = [
        c.id
        for c in claims.values()
        if not pattern or pattern.lower() in (c.id + " " + c.paper_ref).lower()
    ]
    if workers <= 1 or len(ids) < 2:
        out = []
        for i in ids:
            r = _run_one(i)
            out.append(r)
            if progress:
                progress(r)
        return out
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor, as_completed

    done = {}
    # fork: the workers inherit the loaded registry
    with ProcessPoolExecutor(
        max_workers=min(workers, len(ids)), mp_context=mp.get_context("fork")
    ) as ex:
        futs = {ex.submit(_run_one, i): i for i in ids}
        for f in as_completed(futs):
            r = f.result()
            done[r["id"]] = r
            if progress:
                progress(r)
    return [done[i] for i in ids]


def table(results: list[dict]) -> str:
    """Return the results as a text table, a mismatch with the expected verdict flagged.

    Parameters
    ----------
    results : list of dict
        What :func:`run` returns.

    Returns
    -------
    str
        A header and one row per claim: id, paper reference, method, verdict, expected verdict,
        seconds, and ``<-- MISMATCH`` where the verdict is not the expected one.

    Examples
    --------
    >>> from weingarten.report import verification
    >>> lines = verification.table(verification.run("LW-P-expanded")).splitlines()
    >>> lines[0].split()
    ['id', 'paper', 'ref', 'method', 'verdict', 'expected', 's']
    >>> lines[1].split()[:6]
    ['LW-P-expanded', '(3),', 'product', 'P', 'symbolic', 'erratum']
    """
    rows = [f"{'id':42s} {'paper ref':28s} {'method':12s} {'verdict':9s} {'expected':9s} {'s':>6s}"]
    for r in results:
        flag = "" if r["ok"] else "  <-- MISMATCH"
        rows.append(
            f"{r['id']:42s} {r['paper_ref'][:28]:28s} {r['method']:12s} {r['verdict']:9s} "
            f"{r['expected']:9s} {r['seconds']:6.2f}{flag}"
        )
    return "\n".join(rows)


def summary(results: list[dict]) -> dict:
    """Return the counts of a run: claims, verdicts, methods, mismatches, time.

    Parameters
    ----------
    results : list of dict
        What :func:`run` returns.

    Returns
    -------
    dict
        ``claims``, ``by_verdict`` and ``by_method`` (counts), ``mismatches`` (the ids whose verdict
        is not the expected one), ``seconds`` (the sum, s) and ``slowest`` (an id, or None).

    Examples
    --------
    >>> from weingarten.report import verification
    >>> s = verification.summary(verification.run("LW-P-"))
    >>> s["claims"], s["by_verdict"], s["by_method"], s["mismatches"]
    (4, {'erratum': 3, 'holds': 1}, {'symbolic': 4}, [])
    >>> verification.summary([])["slowest"] is None
    True
    """
    return {
        "claims": len(results),
        "by_verdict": dict(Counter(r["verdict"] for r in results)),
        "by_method": dict(Counter(r["method"] for r in results)),
        "mismatches": [r["id"] for r in results if not r["ok"]],
        "seconds": round(sum(r["seconds"] for r in results), 2),
        "slowest": max(results, key=lambda r: r["seconds"])["id"] if results else None,
    }


def write_json(results: list[dict], path: Path) -> Path:
    """Write the results to a JSON file (making its folder): every field of each result.

    Parameters
    ----------
    results : list of dict
        What :func:`run` returns.
    path : str or pathlib.Path
        The file.

    Returns
    -------
    pathlib.Path
        The file written.

    Examples
    --------
    >>> import json, tempfile
    >>> from pathlib import Path
    >>> from weingarten.report import verification
    >>> results = verification.run("LW-P-expanded")
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     path = verification.write_json(results, Path(tmp) / "out" / "verification.json")
    ...     json.loads(path.read_text()) == results
    True
    """
    # every field of ClaimResult.to_dict (a list of kept keys here dropped the errata's kind and
    # slip and the proofs' divisors, so the main report, which reads this file, called every erratum
    # its own substantive slip)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(list(results), indent=1))
    return path


def errata_groups(results: list[dict]) -> dict:
    """Return the erratum results grouped by kind and slip.

    A slip that several printed lines inherit is one entry; a result without a kind counts as
    substantive, one without a slip as its own.

    Parameters
    ----------
    results : list of dict
        What :func:`run` returns.

    Returns
    -------
    dict
        {kind: {slip: [erratum results showing it]}} of the kinds (derivations.claims.ERRATUM_KINDS,
        in its order) that have any.

    Examples
    --------
    >>> from weingarten.report import verification
    >>> g = verification.errata_groups(verification.run("LW-P-"))
    >>> {kind: {slip: [r["id"] for r in rs] for slip, rs in s.items()} for kind, s in g.items()}
    {'substantive': {'P-8TSH': ['LW-P-expanded', 'LW-P-constant', 'LW-P-third-form']}}
    """
    # the claims import sympy (0.3-0.5 s): loaded when claims are run or listed, not on import
    from derivations.claims import ERRATUM_KINDS

    out: dict = {k: {} for k in ERRATUM_KINDS}
    for r in results:
        if r["verdict"] == "erratum":
            out[r.get("kind") or "substantive"].setdefault(r.get("slip") or r["id"], []).append(r)
    return {k: v for k, v in out.items() if v}


def errata_summary(results: list[dict]) -> str:
    """Return one sentence counting the distinct slips, the erratum claims and the slips by kind.

    Parameters
    ----------
    results : list of dict
        What :func:`run` returns.

    Returns
    -------
    str
        The sentence.

    Examples
    --------
    >>> from weingarten.report import verification
    >>> print(verification.errata_summary(verification.run("LW-P-")))
    1 distinct slips in 3 erratum claims (a slip that several printed lines inherit is counted
    once): 1 substantive.
    """
    g = errata_groups(results)
    n_claims = sum(len(rs) for slips in g.values() for rs in slips.values())
    return (
        f"{sum(len(s) for s in g.values())} distinct slips in {n_claims} erratum claims (a slip "
        "that several printed lines inherit is counted once): "
        + ", ".join(f"{len(s)} {k}" for k, s in g.items())
        + "."
    )


def _errata_rows(results: list[dict]):
    """Yield (kind, its description, the slip or None, result) for the errata tables.

    The slip is None where the row repeats the slip above; grouped by kind and slip (both pages).
    """
    # the claims import sympy (0.3-0.5 s): loaded when claims are run or listed, not on import
    from derivations.claims import ERRATUM_KINDS

    for kind, slips in errata_groups(results).items():
        for slip, rs in slips.items():
            for i, r in enumerate(rs):
                yield kind, ERRATUM_KINDS[kind], slip if i == 0 else None, r


def _claim_notes(r: dict) -> list[tuple[str, str]]:
    """Return the (label, text) of the notes shown under a claim's statement (both pages)."""
    notes = [
        ("assumptions", r["assumptions"]),
        (f"why {r['method']}", r.get("why_method")),
        ("twin, refuted", r.get("twin")),
        ("divides by (assumed nonzero)", ", ".join(r.get("divides_by") or ())),
    ]
    return [(k, v) for k, v in notes if v]


def _by_section(results: list[dict]) -> dict[str, list]:
    sections: dict[str, list] = {}
    for r in results:
        sections.setdefault(r["section"], []).append(r)
    return sections


def _anchor(cid: str) -> str:
    """Return the claim's id with an anchor (verification.html#claim-ID), as the report links it."""
    return f'<a id="claim-{cid}"></a>`{cid}`'


def markdown(results: list[dict], env: dict, source_root: str = "..") -> str:
    """Return the verification page's Markdown (weingarten.report.pages renders the HTML from it).

    The summary, the errata with printed and corrected formulas (a table per kind, grouped by
    slip), then every claim by section (a folded table, open where a claim missed its expected
    verdict), each with an anchor; the environment footer last.

    Parameters
    ----------
    results : list of dict
        What :func:`run` returns.
    env : dict
        The environment (:func:`weingarten.report.environment.environment`).
    source_root : str, default '..'
        The repository's root relative to the page's folder: each claim links to its check's
        source line there (``source_root/derivations/FILE.py#Lnn``).

    Returns
    -------
    str
        The Markdown (with the contents marker: :func:`weingarten.report.pages.with_contents`).

    Examples
    --------
    >>> from weingarten.report import verification
    >>> from weingarten.report.environment import environment
    >>> md = verification.markdown(verification.run("LW-P-"), environment())
    >>> [line for line in md.splitlines() if line.startswith("#")]
    ["# Verification of the paper's claims", '## Errata: printed and corrected forms',
     '### Substantive (changes a stated result or conclusion)', '## All claims',
     '### Linear Weingarten surface']
    >>> '<a id="claim-LW-P-constant"></a>' in md
    True
    """
    s = summary(results)
    out = [
        "# Verification of the paper's claims",
        "",
        "Adiels & Williams, *Weingarten surfaces, the Codazzi equations and the membrane theory "
        "for the formfinding of tension structures, shells and vaults*. Every checkable statement "
        "is a claim; `weingarten verify` re-runs them all. Methods: **symbolic** (the residual is "
        "reduced to 0 by rational normalisation: a proof), **exact-sample** (exact rational "
        "witnesses), **numeric** (mpmath at 50 digits, used only where no closed form exists). "
        "Every proof has a **twin**: a perturbed statement (its right side changed, or a term "
        "doubled) that the same method, with the same settings, must refute; a claim whose twin "
        "is not refuted is *vacuous* and fails. Back to [the report](index.html): scenes, solvers, "
        "convergence.",
        "",
        f"**{s['claims']} claims**, {s['seconds']} s of computing (summed over the claims; the "
        "wall time is shorter when `weingarten verify` runs them on several cores): "
        + ", ".join(f"{v} {k}" for k, v in sorted(s["by_verdict"].items()))
        + "; by method "
        + ", ".join(f"{v} {k}" for k, v in sorted(s["by_method"].items()))
        + (
            f". **Mismatches with the expected verdict: {', '.join(s['mismatches'])}**"
            if s["mismatches"]
            else ". Every claim reached its expected verdict."
        ),
        "",
        CONTENTS,
        "",
    ]
    out += ["## Errata: printed and corrected forms", "", errata_summary(results), ""]
    kind_now = None
    for kind, what, slip, r in _errata_rows(results):
        if kind != kind_now:
            out += ([""] if kind_now else []) + [
                f"### {kind.capitalize()} ({what})",
                "",
                "| slip | id | reference | printed | corrected | evidence |",
                "|---|---|---|---|---|---|",
            ]
            kind_now = kind
        out.append(
            f"| {'`' + slip + '`' if slip else '(same slip)'} | [`{r['id']}`](#claim-{r['id']}) | "
            f"{cell(r['paper_ref'])} | {cell_math(r['printed'])} | "
            f"{cell_math(r['corrected'])} | {cell(r['detail'][:300])} |"
        )
    out.append("")
    out += ["## All claims", ""]
    for sec, rs in _by_section(results).items():
        verdicts = Counter(r["verdict"] for r in rs)
        bad = [r["id"] for r in rs if not r["ok"]]
        rows = [
            "| id | reference | statement | method | verdict | s |",
            "|---|---|---|---|---|---|",
        ]
        for r in rs:
            rows.append(
                f"| {_anchor(r['id'])} | {cell(r['paper_ref'])} | {cell_math(r['statement'])}"
                + "".join(f"<br>*{k}:* {cell(v)}" for k, v in _claim_notes(r))
                + f" | {r['method']}"
                + (f" ([source]({source_root}/{r['source']}))" if r.get("source") else "")
                + f" | **{r['verdict']}** | {r['seconds']:.2f} |"
            )
        # folded (a link to a claim opens its block: browsers expand a <details> holding the target)
        out += [f"### {sec}", ""] + details(
            f"{len(rs)} claims: "
            + ", ".join(f"{v} {k}" for k, v in sorted(verdicts.items()))
            + (f"; NOT as expected: {', '.join(bad)}" if bad else ""),
            rows,
            open_=bool(bad),
        )
    out.append(footer_markdown(env))
    return "\n".join(out)


def html_page(results: list[dict], env: dict) -> str:
    """Return the verification page as a self-contained HTML page (no network, no script).

    The Markdown of :func:`markdown` rendered by weingarten.report.pages, formulas as MathML.

    Parameters
    ----------
    results : list of dict
        What :func:`run` returns.
    env : dict
        The environment (:func:`weingarten.report.environment.environment`).

    Returns
    -------
    str
        The HTML.

    Examples
    --------
    >>> from weingarten.report import verification
    >>> from weingarten.report.environment import environment
    >>> page = verification.html_page(verification.run("LW-P-expanded"), environment())
    >>> page.startswith("<!DOCTYPE html>"), "<title>Verification of the paper" in page
    (True, True)
    """
    return render(markdown(results, env), "Verification of the paper's claims")


def write_report(results: list[dict], outdir: Path = REPORTS) -> tuple[Path, Path]:
    """Write the verification page (.md and .html) and verification.json into a folder.

    The JSON is written first (``weingarten report`` reads it), so that it survives a failure of
    the pages; the .md gets the same contents as the page.

    Parameters
    ----------
    results : list of dict
        What :func:`run` returns.
    outdir : str or pathlib.Path, default Path('reports')
        The folder (made if missing).

    Returns
    -------
    md : pathlib.Path
        The file verification.md.
    html : pathlib.Path
        The file verification.html.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from weingarten.report import verification
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     md, html = verification.write_report(verification.run("LW-P-expanded"), tmp)
    ...     sorted(p.name for p in Path(tmp).iterdir())
    ['verification.html', 'verification.json', 'verification.md']
    """
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    env = environment()
    md = outdir / "verification.md"
    ht = outdir / "verification.html"
    write_json(
        results, outdir / "verification.json"
    )  # read by `weingarten report`; first, so it survives
    root = os.path.relpath(Path(__file__).resolve().parents[2], outdir.resolve())
    text = with_contents(markdown(results, env, Path(root).as_posix()))  # .md: the page's contents
    md.write_text(text)
    ht.write_text(render(text, "Verification of the paper's claims"))
    return md, ht
