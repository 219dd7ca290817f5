"""The command line: exit codes, JSON fields, the report files."""

import json
import subprocess
import sys


def run(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "weingarten.cli", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
    )


def test_verify_subset_writes_json_and_report(tmp_path):
    out = tmp_path / "claims.json"
    p = run(
        "verify",
        "-k",
        "codazzi",
        "--json",
        str(out),
        "--report",
        "--outdir",
        str(tmp_path / "rep"),
        "--quiet",
    )
    assert p.returncode == 0, p.stderr
    data = json.loads(out.read_text())
    assert data and all(
        {"id", "paper_ref", "statement", "method", "verdict", "printed", "corrected", "seconds"}
        <= set(d)
        for d in data
    )
    assert all("codazzi" in (d["id"] + d["paper_ref"]).lower() for d in data)
    md = (tmp_path / "rep" / "verification.md").read_text()
    html = (tmp_path / "rep" / "verification.html").read_text()
    for d in data:
        assert d["id"] in md and d["id"] in html
    assert "Environment" in md and "id='environment'" in html
    assert "<script" not in html and "http" not in html.split("<footer")[0]  # readable offline


def test_verify_erratum_json_has_printed_and_corrected(tmp_path):
    out = tmp_path / "e.json"
    p = run("verify", "-k", "LW-3-difference", "--json", str(out), "--quiet")
    assert p.returncode == 0, p.stderr
    (d,) = json.loads(out.read_text())
    assert d["verdict"] == "erratum" and d["printed"] and d["corrected"]


def test_no_match_is_an_error():
    p = run("verify", "-k", "no-such-claim-xyz")
    assert p.returncode == 1 and "no claim matches" in p.stderr and "Traceback" not in p.stderr


def test_bad_usage_exits_2():
    p = run("verify", "--nonsense")
    assert p.returncode == 2


def test_export_check_passes():
    p = run("export", "--check")
    assert p.returncode == 0, p.stderr
