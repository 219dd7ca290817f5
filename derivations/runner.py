"""Running the claims: the paper's parts in their order, loading them (registration is on import)
and running each claim into a :class:`~derivations.claims.ClaimResult`."""

from __future__ import annotations

import importlib
import inspect
import time
from collections.abc import Callable
from pathlib import Path

import mpmath

from derivations import prove
from derivations.claims import Claim, ClaimResult, Evidence, Verdict, render
from derivations.registry import REGISTRY

#: True: a proof whose twin is not refuted gets the verdict 'vacuous' (and so fails verify and its
#: test); False only reports it (ClaimResult.vacuous), for auditing a new batch of claims
STRICT_TWINS = True

#: the parts of the paper, in its order (each a module of claims)
PARTS = (
    "appendix_a",
    "weingarten_surfaces",
    "linear_weingarten",
    "membrane",
    "appendix_c",
    "springs",
    "appendix_bdef",
    "discrete",
    "design",
)


def load_all() -> dict[str, Claim]:
    """Import every part (its claims register themselves) and return the registry, in the paper's
    order."""
    for part in PARTS:
        importlib.import_module(f"{__package__}.{part}")
    return REGISTRY


def run_claim(c: Claim) -> ClaimResult:
    t0 = time.perf_counter()
    try:
        with mpmath.workdps(prove.DPS):
            ev = c.check()
    except Exception as exc:  # a crashing check is a defect, reported as such
        ev = Evidence(Verdict.UNPROVEN, c.method, f"check raised {type(exc).__name__}: {exc}")
    dt = time.perf_counter() - t0
    detail = ev.detail
    if ev.method != c.method and ev.verdict != Verdict.UNPROVEN:
        detail = f"[method mismatch: declared {c.method}, check used {ev.method}] " + detail
        ev.verdict = Verdict.UNPROVEN
    if (
        c.cases is not None
        and ev.verdict in (Verdict.HOLDS, Verdict.ERRATUM)
        and ev.statements != c.cases
    ):
        detail = (
            f"[incomplete: the statement has {c.cases} cases, the check proved {ev.statements}] "
            + detail
        )
        ev.verdict = Verdict.UNPROVEN
    twin, vacuous = "", False
    if ev.verdict in (Verdict.HOLDS, Verdict.ERRATUM):
        # every proof has a refuted twin: a perturbed statement the same method must refute
        if ev.twin is None:
            vacuous, why = True, "[no refuted twin: the check built none] "
        elif not ev.twin[1]:
            vacuous, why = True, f"[vacuous: its twin ({ev.twin[0]}) was not refuted] "
        else:
            twin = ev.twin[0]
        if vacuous:
            detail = why + detail
            if STRICT_TWINS:
                ev.verdict = Verdict.VACUOUS
    printed, corrected = c.printed, c.corrected
    if ev.verdict == Verdict.ERRATUM or ev.shown:
        try:
            printed, corrected = (
                render(c.printed, ev.shown.get("printed")),
                render(c.corrected, ev.shown.get("corrected")),
            )
        except ValueError as exc:
            detail = f"[the recorded forms do not show the checked expressions: {exc}] " + detail
            ev.verdict = Verdict.UNPROVEN
    return ClaimResult(
        id=c.id,
        paper_ref=c.paper_ref,
        section=c.section,
        statement=c.statement,
        assumptions=c.assumptions,
        method=c.method,
        verdict=ev.verdict,
        expected=c.expected,
        printed=printed,
        corrected=corrected,
        detail=detail,
        seconds=dt,
        why_method=c.why_method,
        proved=ev.proved if ev.verdict in (Verdict.HOLDS, Verdict.ERRATUM) else {},
        twin=twin,
        vacuous=vacuous,
        kind=c.kind,
        slip=c.slip,
        divides_by=ev.divides_by if ev.verdict in (Verdict.HOLDS, Verdict.ERRATUM) else [],
        source=source_of(c.check),
    )


def source_of(fn) -> str:
    """Return where a check function is defined: 'derivations/FILE.py#Lnn', its ``def`` line
    (relative to the repository), or '' when it has no source file.

    >>> from derivations.runner import source_of
    >>> source_of(source_of).startswith("derivations/runner.py#L")
    True
    """
    fn = inspect.unwrap(fn)
    try:
        path = Path(inspect.getsourcefile(fn) or "").resolve()
        lines, line = inspect.getsourcelines(fn)  # from its first decorator: find the def
        line += next((i for i, t in enumerate(lines) if t.lstrip().startswith("def ")), 0)
    except (OSError, TypeError):
        return ""
    root = Path(__file__).resolve().parent.parent
    try:
        return f"{path.relative_to(root).as_posix()}#L{line}"
    except ValueError:
        return ""


def run_all(select: Callable[[Claim], bool] | None = None) -> list[ClaimResult]:
    claims = load_all()
    return [run_claim(c) for c in claims.values() if select is None or select(c)]
