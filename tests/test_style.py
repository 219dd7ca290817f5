"""Code a reader can take in: ruff's lint rules and its formatter (configured in pyproject.toml, 100
columns) pass on the package, the derivations, the benchmarks and the tests."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
TREES = ["weingarten", "derivations", "benchmarks", "tests"]


def _ruff() -> list[str]:
    if shutil.which("ruff"):
        return ["ruff"]
    try:
        # the test extra installs ruff; its binary is found through the module
        import ruff  # noqa: F401
    except ImportError:
        pytest.fail("ruff is not installed: pip install -e '.[test]'")
    return [sys.executable, "-m", "ruff"]


def test_ruff_lint_passes():
    out = subprocess.run(
        _ruff() + ["check", "--no-cache", *TREES], cwd=ROOT, capture_output=True, text=True
    )
    assert out.returncode == 0, out.stdout[-4000:] + out.stderr[-2000:]


def test_ruff_format_is_applied():
    out = subprocess.run(
        _ruff() + ["format", "--check", "--no-cache", *TREES],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stdout[-4000:] + out.stderr[-2000:]


def _documented_modules() -> list[str]:
    """The package's modules that have left the docstring ratchet (pyproject.toml's per-file D
    ignores)."""
    try:
        import tomllib
    except ImportError:  # Python 3.10
        import tomli as tomllib
    cfg = tomllib.loads((ROOT / "pyproject.toml").read_text())
    ignores = cfg["tool"]["ruff"]["lint"]["per-file-ignores"]
    pending = {p for p, rules in ignores.items() if "D" in rules}
    out = []
    for path in sorted((ROOT / "weingarten").rglob("*.py")):
        rel = path.relative_to(ROOT).as_posix()
        if "_generated" not in rel and rel not in pending:
            out.append(rel)
    return out


def test_documented_modules_pass_numpydoc_validation():
    """Every public name of a documented module has the numpydoc sections
    ([tool.numpydoc_validation])."""
    pytest.importorskip("numpydoc", reason="the test extra installs numpydoc")
    modules = _documented_modules()
    assert "weingarten/system.py" in modules and "weingarten/solvers/dr.py" in modules
    out = subprocess.run(
        [sys.executable, "-m", "numpydoc", "lint", *modules],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stdout[-4000:] + out.stderr[-2000:]
