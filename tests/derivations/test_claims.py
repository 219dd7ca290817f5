"""Every claim of the paper is a test item: ``pytest -k codazzi`` runs the Codazzi claims."""

import pytest

from derivations.claims import VERDICTS
from derivations.runner import load_all, run_claim

CLAIMS = load_all()


@pytest.mark.parametrize("cid", list(CLAIMS), ids=list(CLAIMS))
def test_claim(cid):
    c = CLAIMS[cid]
    r = run_claim(c)
    assert r.verdict == c.expected, f"{cid}: {r.verdict} (expected {c.expected}): {r.detail}"
    if r.verdict in ("holds", "erratum"):
        assert r.twin and not r.vacuous, f"{cid}: no refuted twin"
    if r.verdict == "erratum":
        assert r.printed != r.corrected and "<<" not in r.printed + r.corrected, (
            r.printed,
            r.corrected,
        )
    # (no time limit here: speed is measured by `weingarten verify`, whose table and report give
    # each claim's seconds; a timed test fails on a loaded machine -- B-normal-rate took 12.9 s
    # beside a benchmark)


def test_registry_is_complete_and_well_formed():
    assert len(CLAIMS) >= 60
    labels = " ".join(c.paper_ref for c in CLAIMS.values())
    # the paper's equation labels the foundation issue names must each be covered
    for label in [
        "(A3)",
        "(A5)",
        "(A6)",
        "(A7)",
        "(A8)",
        "(A9)",
        "(A10)",
        "(A11)",
        "(A12)",
        "(A13)",
        "(A14)",
        "(A15)",
        "(1)",
        "(2)",
        "(3)",
        "(4)",
        "(5)",
        "(6)",
        "(7)",
        "(8)",
        "(9)",
        "(10)",
        "(11)",
        "(12)",
        "(B3)",
        "(B5)",
        "(B6)",
        "(B7)",
        "(B8)",
        "(B10)",
        "(B11)",
        "(C1)",
        "(C2)",
        "(C3)",
        "(C4)",
        "(C5)",
        "(C6)",
        "(C7)",
        "(C8)",
        "(C9)",
        "(C10)",
        "(D1)",
        "(D2)",
        "(D3)",
        "(D4)",
        "Appendix E",
        "Appendix F",
    ]:
        assert label in labels, f"no claim cites {label}"
    for c in CLAIMS.values():
        assert c.expected in VERDICTS
        if c.expected == "erratum":
            assert (
                c.printed and c.corrected and (c.printed != c.corrected or "<<0>>" in c.printed)
            )  # rendered: test_claim
        if c.method != "symbolic":
            assert c.why_method


def test_codazzi_equals_equilibrium_is_present():
    ids = set(CLAIMS)
    assert {
        "A12-codazzi-generic",
        "codazzi-is-equilibrium",
        "eps-eps-b-interchanged",
        "zls-P-equals-k2",
        "LW-P-sign-rule",
        "discrete-zls-cell-product",
        "discrete-schlafli",
        "discrete-triangle-force",
    } <= ids


def test_errata_say_their_kind_and_a_shared_slip_has_one_kind():
    """Each erratum is substantive, typesetting or notation; claims inheriting one slip (the 8TSH of
    P in three printed lines) share its id, so the slip is counted once, and they agree on its
    kind."""
    from derivations.claims import ERRATUM_KINDS

    errata = [c for c in CLAIMS.values() if c.expected == "erratum"]
    kinds = {}
    for c in errata:
        assert c.kind in ERRATUM_KINDS and c.slip
        assert kinds.setdefault(c.slip, c.kind) == c.kind, c.slip
    assert {c.id for c in errata if c.slip == "P-8TSH"} == {
        "LW-P-expanded",
        "LW-P-constant",
        "LW-P-third-form",
    }
    with pytest.raises(ValueError, match="says its kind"):
        from derivations.claims import Claim

        Claim(
            id="x",
            paper_ref="(1)",
            section="t",
            statement="",
            check=lambda: None,
            expected="erratum",
            printed="a",
            corrected="b",
        )


def test_claim_texts_hold_no_control_characters():
    """A LaTeX string typed without its r prefix loses its backslashes to escapes (\\t, \\a, \\b
    became a tab, a bell and a backspace in C9-product-determinant's statement): no claim text may
    hold a control character."""
    for c in CLAIMS.values():
        for text in (c.statement, c.printed, c.corrected, c.assumptions):
            assert not any(ord(ch) < 32 for ch in text or ""), (c.id, text)
