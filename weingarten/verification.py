"""Running the paper's claims and writing the verification report (``weingarten verify``, ``--workers N`` in
parallel).

sympy and the derivations are imported here, lazily: ``import weingarten`` does not load them.
"""
from __future__ import annotations

import html
import json
import time
from collections import Counter
from pathlib import Path

from .environment import environment, footer_markdown

REPORTS = Path("reports")


def _run_one(claim_id: str) -> dict:
    """One claim by id, in this process (a worker of ``run``: the registry is loaded once per process)."""
    from derivations.runner import load_all, run_claim
    return run_claim(load_all()[claim_id]).to_dict()


def run(pattern: str | None = None, progress=None, workers: int = 1) -> list[dict]:
    """Run every claim (or those whose id or reference contains ``pattern``); list of result dicts, in the
    registry's order.  ``workers`` > 1 runs them in that many processes (each claim's ``seconds`` is then its own
    time in its worker); ``progress`` is called with each result as it arrives."""
    from derivations.runner import load_all
    claims = load_all()
    ids = [c.id for c in claims.values()
           if not pattern or pattern.lower() in (c.id + " " + c.paper_ref).lower()]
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
    with ProcessPoolExecutor(max_workers=min(workers, len(ids)), mp_context=mp.get_context("fork")) as ex:
        futs = {ex.submit(_run_one, i): i for i in ids}
        for f in as_completed(futs):
            r = f.result()
            done[r["id"]] = r
            if progress:
                progress(r)
    return [done[i] for i in ids]


def table(results: list[dict]) -> str:
    rows = [f"{'id':42s} {'paper ref':28s} {'method':12s} {'verdict':9s} {'expected':9s} {'s':>6s}"]
    for r in results:
        flag = "" if r["ok"] else "  <-- MISMATCH"
        rows.append(f"{r['id']:42s} {r['paper_ref'][:28]:28s} {r['method']:12s} {r['verdict']:9s} "
                    f"{r['expected']:9s} {r['seconds']:6.2f}{flag}")
    return "\n".join(rows)


def summary(results: list[dict]) -> dict:
    return {
        "claims": len(results),
        "by_verdict": dict(Counter(r["verdict"] for r in results)),
        "by_method": dict(Counter(r["method"] for r in results)),
        "mismatches": [r["id"] for r in results if not r["ok"]],
        "seconds": round(sum(r["seconds"] for r in results), 2),
        "slowest": max(results, key=lambda r: r["seconds"])["id"] if results else None,
    }


def write_json(results: list[dict], path: Path) -> Path:
    # every field of ClaimResult.to_dict (a list of kept keys here dropped the errata's kind and slip and the
    # proofs' divisors, so the main report, which reads this file, called every erratum its own substantive slip)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(list(results), indent=1))
    return path


def errata_groups(results: list[dict]) -> dict:
    """{kind: {slip: [erratum results showing it]}}: a slip that several printed lines inherit is one entry."""
    from derivations.claims import ERRATUM_KINDS
    out: dict = {k: {} for k in ERRATUM_KINDS}
    for r in results:
        if r["verdict"] == "erratum":
            out[r.get("kind") or "substantive"].setdefault(r.get("slip") or r["id"], []).append(r)
    return {k: v for k, v in out.items() if v}


def errata_summary(results: list[dict]) -> str:
    g = errata_groups(results)
    n_claims = sum(len(rs) for slips in g.values() for rs in slips.values())
    return (f"{sum(len(s) for s in g.values())} distinct slips in {n_claims} erratum claims (a slip that several "
            "printed lines inherit is counted once): " + ", ".join(f"{len(s)} {k}" for k, s in g.items()) + ".")


def _errata_rows(results: list[dict]):
    """(kind, its description, the slip or None where the row repeats the slip above, result) for the errata
    tables, grouped by kind and slip (both pages)."""
    from derivations.claims import ERRATUM_KINDS
    for kind, slips in errata_groups(results).items():
        for slip, rs in slips.items():
            for i, r in enumerate(rs):
                yield kind, ERRATUM_KINDS[kind], slip if i == 0 else None, r


def _claim_notes(r: dict) -> list[tuple[str, str]]:
    """(label, text) of the notes shown under a claim's statement (both pages)."""
    notes = [("assumptions", r["assumptions"]), (f"why {r['method']}", r.get("why_method")),
             ("twin, refuted", r.get("twin")), ("divides by (assumed nonzero)", ", ".join(r.get("divides_by") or ()))]
    return [(k, v) for k, v in notes if v]


def _md_escape(s: str) -> str:
    return (s or "").replace("|", "\\|").replace("\n", " ")


def _by_section(results: list[dict]) -> dict[str, list]:
    sections: dict[str, list] = {}
    for r in results:
        sections.setdefault(r["section"], []).append(r)
    return sections


def markdown(results: list[dict], env: dict) -> str:
    s = summary(results)
    out = ["# Verification of the paper's claims", "",
           "Adiels & Williams, *Weingarten surfaces, the Codazzi equations and the membrane theory for the "
           "formfinding of tension structures, shells and vaults*. Every checkable statement is a claim; "
           "`weingarten verify` re-runs them all. Methods: **symbolic** (the residual is reduced to 0 by rational "
           "normalisation: a proof), **exact-sample** (exact rational witnesses), **numeric** (mpmath at 50 digits, "
           "used only where no closed form exists). Every proof has a **twin**: a perturbed statement (its right side "
           "changed, or a term doubled) that the same method, with the same settings, must refute; a claim whose twin "
           "is not refuted is *vacuous* and fails.", "",
           f"**{s['claims']} claims** in {s['seconds']} s: "
           + ", ".join(f"{v} {k}" for k, v in sorted(s["by_verdict"].items()))
           + "; by method " + ", ".join(f"{v} {k}" for k, v in sorted(s["by_method"].items()))
           + (f". **Mismatches with the expected verdict: {', '.join(s['mismatches'])}**" if s["mismatches"] else
              ". Every claim reached its expected verdict."), ""]
    out += ["## Errata: printed and corrected forms", "", errata_summary(results), ""]
    kind_now = None
    for kind, what, slip, r in _errata_rows(results):
        if kind != kind_now:
            out += ([""] if kind_now else []) + [f"### {kind.capitalize()} ({what})", "",
                                                 "| slip | id | reference | printed | corrected | evidence |",
                                                 "|---|---|---|---|---|---|"]
            kind_now = kind
        out.append(f"| {'`' + slip + '`' if slip else '(same slip)'} | `{r['id']}` | "
                   f"{_md_escape(r['paper_ref'])} | ${_md_escape(r['printed'])}$ | "
                   f"${_md_escape(r['corrected'])}$ | {_md_escape(r['detail'])[:300]} |")
    out.append("")
    out += ["## All claims", ""]
    for sec, rs in _by_section(results).items():
        out += [f"### {sec}", "", "| id | reference | statement | method | verdict | s |", "|---|---|---|---|---|---|"]
        for r in rs:
            out.append(f"| `{r['id']}` | {_md_escape(r['paper_ref'])} | ${_md_escape(r['statement'])}$"
                       + "".join(f"<br>*{k}:* {_md_escape(v)}" for k, v in _claim_notes(r))
                       + f" | {r['method']} | **{r['verdict']}** | {r['seconds']:.2f} |")
        out.append("")
    out.append(footer_markdown(env))
    return "\n".join(out)


_CSS = """body{font-family:system-ui,sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;width:100%;margin:1em 0;font-size:14px}th,td{border:1px solid #ccc;padding:4px 6px;
vertical-align:top;text-align:left}th{background:#f0f0f0}code.tex{font-family:ui-monospace,monospace;font-size:12px;
color:#114;white-space:pre-wrap}.holds{color:#060}.erratum{color:#a50}.fails,.unproven{color:#b00;font-weight:bold}
footer{margin-top:3em;font-size:12px;color:#555;border-top:1px solid #ccc;padding-top:.5em}"""


def _tex(s: str | None) -> str:
    return f'<code class="tex">{html.escape(s or "")}</code>'


def html_page(results: list[dict], env: dict) -> str:
    """A self-contained page (no network): formulas are shown as LaTeX source."""
    s = summary(results)
    e = html.escape
    parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>Verification of the paper's claims</title>"
             f"<style>{_CSS}</style></head><body>",
             "<h1>Verification of the paper's claims</h1>",
             "<p>Adiels &amp; Williams, <i>Weingarten surfaces, the Codazzi equations and the membrane theory for the "
             "formfinding of tension structures, shells and vaults</i>. Formulas are shown as LaTeX source so the page "
             "needs no network.</p>",
             f"<p id='summary'><b>{s['claims']} claims</b> in {s['seconds']} s: "
             + ", ".join(f"{v} {e(k)}" for k, v in sorted(s["by_verdict"].items()))
             + "; by method " + ", ".join(f"{v} {e(k)}" for k, v in sorted(s["by_method"].items())) + ". "
             + (f"<span class='fails'>Mismatches: {e(', '.join(s['mismatches']))}</span>" if s["mismatches"]
                else "Every claim reached its expected verdict.") + "</p>",
             f"<h2 id='errata'>Errata: printed and corrected forms</h2><p>{e(errata_summary(results))}</p>"]
    kind_now = None
    for kind, what, slip, r in _errata_rows(results):
        if kind != kind_now:
            parts.append(("</table>" if kind_now else "") + f"<h3>{e(kind.capitalize())} ({e(what)})</h3><table><tr>"
                         "<th>slip</th><th>id</th><th>reference</th><th>printed</th><th>corrected</th><th>evidence</th></tr>")
            kind_now = kind
        parts.append(f"<tr><td>{'<code>' + e(slip) + '</code>' if slip else '(same slip)'}</td>"
                     f"<td><code>{e(r['id'])}</code></td><td>{e(r['paper_ref'])}</td><td>{_tex(r['printed'])}</td>"
                     f"<td>{_tex(r['corrected'])}</td><td>{e(r['detail'][:400])}</td></tr>")
    if kind_now:
        parts.append("</table>")
    parts.append("<h2 id='claims'>All claims</h2>")
    for sec, rs in _by_section(results).items():
        parts.append(f"<h3>{e(sec)}</h3><table><tr><th>id</th><th>reference</th><th>statement</th><th>method</th>"
                     "<th>verdict</th><th>s</th></tr>")
        for r in rs:
            extra = "".join(f"<br><i>{e(k)}:</i> {e(v)}" for k, v in _claim_notes(r))
            parts.append(f"<tr><td><code>{e(r['id'])}</code></td><td>{e(r['paper_ref'])}</td>"
                         f"<td>{_tex(r['statement'])}{extra}</td><td>{e(r['method'])}</td>"
                         f"<td class='{e(r['verdict'])}'>{e(r['verdict'])}</td><td>{r['seconds']:.2f}</td></tr>")
        parts.append("</table>")
    foot = footer_markdown(env).replace("---\n", "").replace("*", "")
    parts.append(f"<footer id='environment'>{e(foot)}</footer></body></html>")
    return "\n".join(parts)


def write_report(results: list[dict], outdir: Path = REPORTS) -> tuple[Path, Path]:
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    env = environment()
    md = outdir / "verification.md"
    ht = outdir / "verification.html"
    md.write_text(markdown(results, env))
    ht.write_text(html_page(results, env))
    write_json(results, outdir / "verification.json")     # read by `weingarten report`
    return md, ht
