"""The README's Python examples run as written."""

import re
from pathlib import Path

import pytest

BLOCKS = re.findall(
    r"```python\n(.*?)```", (Path(__file__).parent.parent / "README.md").read_text(), re.S
)


@pytest.mark.parametrize("code", BLOCKS, ids=[f"block{i}" for i in range(len(BLOCKS))])
def test_readme_example_runs(code):
    exec(compile(code, "README.md", "exec"), {})


def test_readme_has_the_two_commands():
    text = (Path(__file__).parent.parent / "README.md").read_text()
    ci = (Path(__file__).parent.parent / ".ci" / "run").read_text()
    assert (
        'pip install -e ".[test]" && weingarten verify --report '
        "--outdir reports/quick && weingarten report --quick" in text
    )
    assert "python -m pytest -q" in text
    for part in (
        'pip install -e ".[test]"',
        "weingarten verify --report",
        "weingarten report --quick",
        "python -m pytest -q",
    ):
        assert part in ci, part


def test_readme_counts_are_the_registrys():
    """The README's claim and erratum counts are the registry's (they said 146 while verify checked
    148)."""
    from derivations.runner import load_all

    text = (Path(__file__).parent.parent / "README.md").read_text()
    claims = load_all()
    n = int(re.search(r"as (\d+) claims", text).group(1))
    e = int(re.search(r"\*\*(\d+) errata\*\*", text).group(1))
    assert n == len(claims)
    assert e == sum(c.expected == "erratum" for c in claims.values())
    m = re.search(
        r"(\d+) distinct slips once inherited lines count once: (\d+) substantive,\s+(\d+) "
        r"typesetting, (\d+) notation",
        text,
    )
    errata = [c for c in claims.values() if c.expected == "erratum"]
    assert int(m.group(1)) == len({c.slip for c in errata})
    for kind, g in zip(("substantive", "typesetting", "notation"), m.groups()[1:]):
        assert int(g) == len({c.slip for c in errata if c.kind == kind}), kind
