"""The documentation pages (docs/*.md): their Python examples run as written, and every relative
link of the README and the pages resolves to a file of the repository."""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PAGES = sorted((ROOT / "docs").glob("*.md"))
BLOCKS = [
    (p.name, k, code)
    for p in PAGES
    if p.name != "gallery.md"  # its examples are tests/scenes/test_scenes.py's (checked below)
    for k, code in enumerate(re.findall(r"```python\n(.*?)```", p.read_text(), re.S))
]


@pytest.mark.parametrize("page,k,code", BLOCKS, ids=[f"{p}-block{k}" for p, k, _ in BLOCKS])
def test_docs_example_runs(page, k, code):
    exec(compile(code, f"docs/{page}", "exec"), {})


def test_every_relative_link_resolves():
    missing = []
    for page in [ROOT / "README.md", *PAGES]:
        for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", page.read_text()):
            if "://" in target:
                continue
            if not (page.parent / target).exists():
                missing.append(f"{page.relative_to(ROOT)} -> {target}")
    assert not missing, missing


def test_the_gallery_examples_are_the_scene_tests():
    """Each scene's example in docs/gallery.md is the code tests/scenes/test_scenes.py runs for it
    (at its defaults, asserting run.ok), so the gallery's output is checked there, once."""
    from weingarten import scenes

    text = (ROOT / "docs" / "gallery.md").read_text()
    runs = re.findall(r"```python\n(.*?)```", text, re.S)
    assert runs == [
        f'from weingarten import scenes\n\nrun = scenes.run("{n}")\nassert run.ok, run.table()\n'
        for n in scenes.names()
    ]
    source = (ROOT / "tests" / "scenes" / "test_scenes.py").read_text()
    assert '@pytest.mark.parametrize("name", sorted(scenes.names()))' in source
    assert "    run = scenes.run(name)\n" in source


def test_the_generated_pages_are_current():
    """docs/theory.md and docs/gallery.md are what docs/generate.py writes from the registries."""
    import runpy

    gen = runpy.run_path(str(ROOT / "docs" / "generate.py"), run_name="generate")
    assert gen["main"](["--check"]) == 0, "run: python docs/generate.py"


def test_the_readme_stays_short():
    assert len((ROOT / "README.md").read_text().splitlines()) <= 150


def test_the_site_builds_offline_with_warnings_as_errors(tmp_path):
    """mkdocs.yml: the pages and the API reference from the docstrings (mkdocstrings, numpy style),
    strict."""
    import subprocess
    import sys

    pytest.importorskip(
        "mkdocs", reason="the docs extra is not installed: pip install -e '.[docs]'"
    )
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
    out = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "-q", "-d", str(tmp_path)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        env=env,
    )
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    assert (tmp_path / "api" / "system.html").exists()
