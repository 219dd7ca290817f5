"""The Claim type, its verdicts and methods, and the evidence builders (the ways a claim is
checked).

Every checkable statement of the paper is a :class:`Claim`: an id, the paper
reference (equation label), the statement, its assumptions, the method, the verdict
it is expected to reach, and a check function returning :class:`Evidence`.  Claims are
registered by :func:`derivations.registry.claim` and run by :mod:`derivations.runner`;
this module imports neither, so importing it registers nothing.

Methods, strongest first
    ``symbolic``      the residual is reduced to zero by rational normalisation
                      (:func:`derivations.prove.is_zero`): a proof.
    ``exact-sample``  the residual is evaluated at exact rational points; used only
                      where the statement is about particular objects, not an identity.
    ``numeric``       mpmath at 50 digits; used only where no closed form exists
                      (integrals, transcendental equations), with the reason stated.

Verdicts
    ``holds``    the statement as printed is true.
    ``erratum``  the printed form fails (a witness where its residual is non-zero) and
                 the corrected form holds (by the claim's method).
    ``fails``    the statement is wrong beyond a misprint (with the counterexample).
    ``unproven`` the check could neither prove nor refute: always a defect.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from dataclasses import asdict, dataclass, field
from enum import Enum

import mpmath
import sympy as sp

from derivations import generic, prove
from derivations.conventions import THETA


class _StrEnum(str, Enum):
    """An enum whose members are their strings (in f-strings, JSON and comparisons), on Python 3.10
    too."""

    __str__ = str.__str__
    __format__ = str.__format__


class Verdict(_StrEnum):
    HOLDS = "holds"
    ERRATUM = "erratum"
    FAILS = "fails"
    UNPROVEN = "unproven"
    VACUOUS = "vacuous"  # a proof whose refuted twin was not refuted: it proves nothing


class Method(_StrEnum):
    SYMBOLIC = "symbolic"
    EXACT_SAMPLE = "exact-sample"
    NUMERIC = "numeric"


#: the kinds of erratum: a result or conclusion of the paper changes; a printed formula is wrong
#: where the paper's use of it is not affected; an index placement or symbol is wrong where the
#: intended object is clear from context
ERRATUM_KINDS = {
    "substantive": "changes a stated result or conclusion",
    "typesetting": "a printed formula is wrong; nothing the paper concludes from it changes",
    "notation": "an index placement or a symbol is wrong; "
    "the intended object is clear from context",
}

#: the verdicts a claim may be expected to reach (unproven never is)
VERDICTS = (Verdict.HOLDS, Verdict.ERRATUM, Verdict.FAILS)
METHODS = tuple(Method)


@dataclass
class Evidence:
    """A check's outcome.  ``proved`` hands over the expressions the check proved, by the name of
    the closed form they are exported as (derivations/export.py takes them from the same functions,
    and tests/test_closed_forms.py holds every generated function to an expression a claim
    proved)."""

    verdict: Verdict
    method: Method
    detail: str = ""
    proved: dict = field(default_factory=dict)
    twin: tuple | None = None  # (the perturbed statement, refuted by the same method?)
    statements: int | None = (
        None  # how many statements the proof covered (checked against Claim.cases)
    )
    shown: dict = field(
        default_factory=dict
    )  # {"printed"/"corrected": [sympy expressions]} rendered into the text
    divides_by: list = field(
        default_factory=list
    )  # the denominators the proof's normalisation divided by

    def __post_init__(self):
        self.verdict = Verdict(self.verdict)
        self.method = Method(self.method)


@dataclass
class Claim:
    id: str
    paper_ref: str
    section: str
    statement: str
    check: Callable[[], Evidence] = field(repr=False)
    method: str = "symbolic"
    expected: str = "holds"
    assumptions: str = ""
    printed: str | None = None
    corrected: str | None = None
    why_method: str | None = None
    cases: int | None = (
        None  # the cases the statement enumerates (sign pairs, ...): the proof must cover each
    )
    kind: str | None = None  # an erratum's kind (ERRATUM_KINDS)
    slip: str | None = None  # the slip an erratum shows; claims sharing one inherit the same slip

    def __post_init__(self):
        if self.method not in [m.value for m in METHODS]:
            raise ValueError(f"claim {self.id}: unknown method {self.method!r}")
        if self.expected not in [v.value for v in VERDICTS]:
            raise ValueError(f"claim {self.id}: unknown expected verdict {self.expected!r}")
        self.method, self.expected = Method(self.method), Verdict(self.expected)
        if self.expected == "erratum" and not (self.printed and self.corrected):
            raise ValueError(f"claim {self.id}: an erratum records the printed and corrected forms")
        if self.expected == "erratum":
            if self.kind not in ERRATUM_KINDS:
                raise ValueError(
                    f"claim {self.id}: an erratum says its kind, one of {', '.join(ERRATUM_KINDS)} "
                    f"(got {self.kind!r})"
                )
            self.slip = self.slip or self.id
        elif self.kind or self.slip:
            raise ValueError(f"claim {self.id}: only an erratum has a kind and a slip")
        if self.method != "symbolic" and not self.why_method:
            raise ValueError(
                f"claim {self.id}: a {self.method} check says why symbolic is out of reach"
            )


@dataclass
class ClaimResult:
    id: str
    paper_ref: str
    section: str
    statement: str
    assumptions: str
    method: str
    verdict: str
    expected: str
    printed: str | None
    corrected: str | None
    detail: str
    seconds: float
    why_method: str | None = None
    proved: dict = field(
        default_factory=dict, repr=False
    )  # closed-form name -> the expressions proved
    twin: str = ""  # the perturbed statement that the same method refuted
    vacuous: bool = False  # a proof whose twin was not refuted (or that built none)
    kind: str | None = None  # an erratum's kind and the slip it shows (Claim.kind, Claim.slip)
    slip: str | None = None
    divides_by: list = field(
        default_factory=list
    )  # what the proof assumed nonzero (its normalisation's denominators)
    source: str = ""  # the check's file (relative to the repository) and line, 'path#Lnn'

    @property
    def ok(self) -> bool:
        return self.verdict == self.expected

    def to_dict(self) -> dict:
        d = {
            k: (v.value if isinstance(v, Enum) else v)
            for k, v in asdict(self).items()
            if k != "proved"
        }
        d["proves"] = sorted(self.proved)
        d["ok"] = self.ok
        return d


def _proved(proves) -> dict:
    return {k: list(v) if isinstance(v, (list, tuple)) else [v] for k, v in (proves or {}).items()}


# ---------------------------------------------------------------------- statements and twins
@dataclass(frozen=True)
class eq:
    """The statement lhs = rhs, for the evidence builders: its residual is lhs - rhs, and its twin
    changes the right side (rhs -> 2 rhs, or 0 -> 1), which stays meaningful where sympy cancels
    lhs - rhs as it builds it (a derivation that sympy's own evaluation completes).  Scalars or
    matrices."""

    lhs: object
    rhs: object

    @property
    def residual(self):
        return self.lhs - self.rhs

    def twin(self):
        rhs = self.rhs
        if isinstance(rhs, sp.MatrixBase):
            return self.lhs - (2 * rhs if any(e != 0 for e in rhs) else rhs.applyfunc(lambda e: 1))
        return self.lhs - (2 * rhs if sp.sympify(rhs) != 0 else 1)


def _residuals(items):
    return [it.residual if isinstance(it, eq) else it for it in items]


def _scalars(residuals):
    for r in residuals:
        if isinstance(r, sp.MatrixBase):
            yield from r
        else:
            yield sp.sympify(r)


def symbolic_twin(residuals, pointwise: bool = False) -> tuple:
    """The refuted twins of a symbolic proof, one per statement, every one put to the same method
    with the same settings; (description, all refuted).  Each statement ``eq`` has its right side
    changed (rhs -> 2 rhs, 0 -> 1). Another residual that is not 0 as written has, for the full
    reduction, its first term doubled (a coefficient changed: false, since the residual itself is
    0); for the pointwise reduction, which refuses what is not rotation-covariant, a covariant
    quantity added instead (1 to a scalar or to a matrix of scalars, the unit normal of the generic
    surface to a spatial 3-vector), so that a twin is refuted by the reduction and never by its
    refusal (a NotCovariant twin counts as not refuted).  A claim whose residuals are all 0 as
    written -- a circular check that compares an expression with itself -- has no twin and is
    vacuous.  Statements 0 as built (sympy's own evaluation completed the derivation) are counted in
    the description."""

    def refuted(twin):
        try:
            return not (
                prove.is_zero_at_point([twin], THETA) if pointwise else prove.is_zero([twin])
            )
        except prove.NotCovariant:
            return False  # refused, not refuted: the twin proves nothing either way

    twins, blind, built = [], [], 0
    normal = None
    for idx, it in enumerate(residuals):
        if isinstance(it, eq):
            built += all(e == 0 for e in _scalars([it.residual]))
            twins.append((f"statement {idx} with its right side changed", it.twin()))
            continue
        if all(e == 0 for e in _scalars([it])):
            continue
        if pointwise:
            if isinstance(it, sp.MatrixBase) and it.shape == (3, 1):
                if normal is None:
                    normal = generic.position().normal
                twins.append((f"residual {idx} plus the unit normal", it + normal))
            elif isinstance(it, sp.MatrixBase):
                twins.append((f"residual {idx} with 1 added to an entry", it + sp.ones(*it.shape)))
            else:
                twins.append((f"residual {idx} plus 1", sp.sympify(it) + 1))
            continue
        for j, r in enumerate(_scalars([it])):
            if r == 0:
                continue
            t = next((t for t in sp.Add.make_args(r) if not prove.is_zero([t])), None)
            if t is not None:
                twins.append(
                    (
                        f"residual {idx}"
                        + (f"[{j}]" if isinstance(it, sp.MatrixBase) else "")
                        + f" with its term {sp.sstr(t)[:40]} doubled",
                        r + t,
                    )
                )
                break
    if not twins:
        return "every residual is 0 as written: the check compares an expression with itself", False
    for what, twin in twins:
        if not refuted(twin):
            blind.append(what)
    n = len(twins)
    head = twins[0][0] if n == 1 else f"each of {n} statements perturbed ({twins[0][0]}; ...)"
    if built:
        head += f"; {built} of them 0 as built (completed by sympy's evaluation)"
    return (head + (f"; NOT refuted: {', '.join(blind)}" if blind else ""), not blind)


# ---------------------------------------------------------------------- evidence builders
def identity(
    *residuals,
    note: str = "",
    witness: Mapping | None = None,
    pointwise: bool = False,
    proves: Mapping | None = None,
) -> Evidence:
    """Symbolic proof that every residual is identically zero.

    ``pointwise=True`` (for rotation-covariant residuals of a generic position r(theta))
    reduces at a generic point in a normalised frame (:func:`prove.at_generic_point`); a residual
    that is not covariant (a fixed direction in it) is refused there (:class:`prove.NotCovariant`,
    raised, so that the claim ends unproven), since its value in that frame proves nothing about
    other frames. If normalisation does not reach zero and a witness is given, a non-zero value
    there refutes the statement (verdict ``fails``); otherwise ``unproven``.
    ``proves``: {closed-form name: expressions} the residuals prove (handed over only when they
    hold).
    """

    statements, residuals = residuals, _residuals(residuals)
    with prove.divisors() as dv:
        ok = (
            prove.is_zero_at_point(list(residuals), THETA)
            if pointwise
            else prove.is_zero(list(residuals))
        )
    if ok:
        how = (
            "reduces to 0 at a generic point (normalised frame)"
            if pointwise
            else "residual reduces to 0"
        )
        return Evidence(
            "holds",
            "symbolic",
            (note + "; " if note else "") + how,
            _proved(proves),
            symbolic_twin(statements, pointwise),
            len(statements),
            divides_by=dv.names(),
        )
    if witness is not None:
        bad, vals = prove.nonzero_at(list(residuals), witness)
        if bad:
            return Evidence(
                "fails",
                "symbolic",
                f"residual at witness = {[prove.fmt_value(v) for v in vals]}; {note}",
            )
    return Evidence("unproven", "symbolic", "normalisation did not reach 0; " + note)


def erratum(
    printed,
    corrected,
    witness: Mapping,
    note: str = "",
    pointwise: bool = False,
    proves: Mapping | None = None,
    shows: Mapping | None = None,
) -> Evidence:
    """The printed residual is non-zero at ``witness``; the corrected residual is proven zero
    (``proves``: the expressions of the corrected form, handed over only then).  ``shows``:
    {"printed": [exprs], "corrected": [exprs]}, the expressions the residuals were built from,
    rendered (sympy's LaTeX) into the claim's printed and corrected text at its
    placeholders <<0>>, <<1>>, ..., so that the recorded forms are the checked ones."""
    printed = _residuals(printed if isinstance(printed, (list, tuple)) else [printed])
    statements = corrected if isinstance(corrected, (list, tuple)) else [corrected]
    corrected = _residuals(statements)
    bad, vals = prove.nonzero_at(printed, witness)
    if not bad and prove.is_zero(printed):
        return Evidence("holds", "symbolic", "the printed form is an identity after all")
    if not bad:
        return Evidence(
            "unproven",
            "symbolic",
            f"printed form not refuted at the witness (values {vals}); {note}",
        )

    with prove.divisors() as dv:
        ok = prove.is_zero_at_point(corrected, THETA) if pointwise else prove.is_zero(corrected)
    if not ok:
        bad_c, vals_c = prove.nonzero_at(corrected, witness)
        return Evidence(
            "fails",
            "symbolic",
            f"printed residual {[prove.fmt_value(v) for v in vals]} and the corrected form "
            f"does not reduce to 0 either (at witness {[prove.fmt_value(v) for v in vals_c]})",
        )
    wit = ", ".join(f"{k}={v}" for k, v in witness.items())
    # the witness must lie in the corrected form's domain: none of the denominators its proof
    # divided by vanish there
    for den in dv.found:
        try:
            value = prove.evaluate(den, witness)
        except ValueError:  # the witness does not fix every symbol of this factor: nothing to check
            continue
        if value == 0:
            return Evidence(
                "unproven",
                "symbolic",
                f"the witness ({wit}) makes {sp.sstr(den)} vanish, which the "
                f"corrected form's proof divides by: it lies outside the domain",
            )
    return Evidence(
        "erratum",
        "symbolic",
        f"printed residual at witness ({wit}) = {[prove.fmt_value(v) for v in vals]}; "
        f"corrected residual reduces to 0. {note}".strip(),
        _proved(proves),
        symbolic_twin(statements, pointwise),
        len(statements),
        {k: list(v) for k, v in (shows or {}).items()},
        dv.names(),
    )


def erratum_eq(
    lhs,
    printed,
    corrected,
    witness: Mapping,
    slip,
    on: Callable | None = None,
    note: str = "",
    proves: Mapping | None = None,
    show: bool = True,
) -> Evidence:
    """An erratum stated as lhs = printed (false) against lhs = corrected (true), with the slip
    named: printed - corrected = slip is proven (after ``on``, the substitution that puts the
    statement on its surface or domain), so that neither form can drift from the other unnoticed,
    and both are rendered into the claim's text at <<0>> (shows; show=False for a claim whose text
    writes them in the paper's notation).  The residuals are built here, from the same expressions
    that are shown."""
    on = on or (lambda e: e)
    slip_res = on(printed - corrected - slip)
    if not prove.is_zero([slip_res]):
        return Evidence(
            "unproven",
            "symbolic",
            f"the slip {sp.sstr(slip)} is not the difference printed - corrected",
        )
    ev = erratum(
        lhs - on(printed),
        eq(lhs, on(corrected)),
        witness,
        note=note,
        proves=proves,
        shows={"printed": [printed], "corrected": [corrected]} if show else None,
    )
    if ev.verdict == "erratum":
        ev.detail += f" The slip: printed - corrected = {sp.sstr(slip)} (proven)."
    return ev


PLACEHOLDER = re.compile(r"<<(\d+)>>")


def render(text: str | None, exprs) -> str | None:
    """text with each placeholder <<i>> replaced by the LaTeX of exprs[i]; a placeholder without its
    expression (or an expression without its placeholder) is an error: the text must show what was
    checked."""
    if text is None:
        return None
    exprs = list(exprs or [])
    used = {int(m) for m in PLACEHOLDER.findall(text)}
    if used != set(range(len(exprs))):
        raise ValueError(
            f"placeholders {sorted(used)} do not match the {len(exprs)} expressions shown"
        )
    return PLACEHOLDER.sub(lambda m: sp.latex(exprs[int(m.group(1))]), text)


def counterexample(residuals, witness: Mapping, note: str = "") -> Evidence:
    """The statement fails: some residual is non-zero at the witness."""
    bad, vals = prove.nonzero_at(residuals, witness)
    if bad:
        return Evidence(
            "fails", "exact-sample", f"residual = {[prove.fmt_value(v) for v in vals]}; {note}"
        )
    return Evidence("holds", "exact-sample", "no counterexample at the witness")


def exact_samples(residual_fn: Callable, samples, note: str = "") -> Evidence:
    """Evaluate an exact residual (sympy Rational arithmetic) at each sample; all must be 0."""
    for s in samples:
        v = residual_fn(*s) if isinstance(s, tuple) else residual_fn(s)
        vals = v if isinstance(v, (list, tuple)) else [v]
        for x in vals:
            if x != 0:
                return Evidence(
                    "fails", "exact-sample", f"non-zero residual {x} at sample {s}; {note}"
                )
    # the twin: the same residuals plus 1 at the first sample (exact arithmetic must see it)
    s0 = samples[0]
    v0 = residual_fn(*s0) if isinstance(s0, tuple) else residual_fn(s0)
    first = (v0 if isinstance(v0, (list, tuple)) else [v0])[0] + 1
    return Evidence(
        "holds",
        "exact-sample",
        f"exactly 0 at {len(samples)} rational samples. {note}".strip(),
        twin=("the first residual plus 1 at the first sample", first != 0),
    )


def numeric(residuals, scale=1, tol_digits: int = 40, note: str = "") -> Evidence:
    """mpmath residuals (computed by the caller at >= 50 digits) below 10^-tol_digits * scale."""
    worst = max(abs(mpmath.mpf(r) if not isinstance(r, mpmath.mpc) else r) for r in residuals)
    tol = mpmath.mpf(10) ** (-tol_digits) * scale
    if worst <= tol:
        # the twin: the first residual perturbed by 100 x the tolerance must be seen
        bumped = max(abs(mpmath.mpf(residuals[0]) + 100 * tol), worst)
        return Evidence(
            "holds",
            "numeric",
            (
                f"max |residual| = {mpmath.nstr(worst, 3)} <= "
                f"{mpmath.nstr(tol, 3)} at 50 digits. {note}"
            ).strip(),
            twin=("the first residual plus 100 x the tolerance", bumped > tol),
        )
    return Evidence("fails", "numeric", f"max |residual| = {mpmath.nstr(worst, 5)}; {note}")
