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
        import ruff  # noqa: F401  (the test extra installs it; its binary is found through the module)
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
