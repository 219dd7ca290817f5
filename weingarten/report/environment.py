"""The environment footer printed under every report: date, machine, CPUs, versions, git revision.

:data:`PACKAGES` are the packages whose versions it lists.
"""

from __future__ import annotations

import datetime as _dt
import os
import platform
import subprocess
import sys
from importlib import metadata
from pathlib import Path

PACKAGES = (
    "numpy",
    "scipy",
    "sympy",
    "mpmath",
    "numba",
    "llvmlite",
    "matplotlib",
    "meshio",
    "tqdm",
)


def git_revision(root: Path | None = None) -> str:
    """Return the short git revision of a working copy, marked when it has uncommitted changes.

    ``git rev-parse --short HEAD`` and ``git status --porcelain --untracked-files=no`` in root
    (5 s each at most); a change to a tracked file outside ``reports/`` (the
    report's own output) appends ``+dirty``.

    Parameters
    ----------
    root : pathlib.Path or None, default None
        The working copy; None: the repository two levels above this module.

    Returns
    -------
    str
        The revision (``"c6da62d"``, ``"c6da62d+dirty"``), or ``"unknown"`` outside a git working
        copy or without git.

    Examples
    --------
    >>> import tempfile
    >>> from weingarten.report.environment import git_revision
    >>> with tempfile.TemporaryDirectory() as tmp:  # not a git working copy
    ...     git_revision(tmp)
    'unknown'
    """
    root = root or Path(__file__).resolve().parents[2]
    try:
        rev = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"],
            cwd=root,
            capture_output=True,
            text=True,
            timeout=5,
        ).stdout.strip()
        dirty = subprocess.run(
            # reports/ is what the report writes, not what it is built from
            ["git", "status", "--porcelain", "--untracked-files=no", "--", ":(exclude)reports"],
            cwd=root,
            capture_output=True,
            text=True,
            timeout=5,
        ).stdout.strip()
        return (rev or "unknown") + ("+dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def environment() -> dict:
    """Return the machine and software a report was built on.

    Returns
    -------
    dict
        ``date`` (UTC), ``machine`` (system, release, architecture), ``processor``,
        ``cpu_count``, ``python`` (its version), ``packages`` ({name: version, or "not installed"}
        of :data:`PACKAGES`) and ``git_revision`` (:func:`git_revision`).

    Examples
    --------
    >>> from weingarten.report.environment import PACKAGES, environment
    >>> env = environment()
    >>> sorted(env)
    ['cpu_count', 'date', 'git_revision', 'machine', 'packages', 'processor', 'python']
    >>> list(env["packages"]) == list(PACKAGES)
    True
    """
    versions = {}
    for name in PACKAGES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return {
        "date": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M:%S UTC"),
        "machine": f"{platform.system()} {platform.release()} {platform.machine()}",
        "processor": platform.processor() or platform.machine(),
        "cpu_count": os.cpu_count(),
        "python": sys.version.split()[0],
        "packages": versions,
        "git_revision": git_revision(),
    }


def footer_markdown(env: dict | None = None) -> str:
    """Return the environment footer in Markdown: a horizontal rule and one line.

    Parameters
    ----------
    env : dict or None, default None
        What :func:`environment` returns; None: this machine, now.

    Returns
    -------
    str
        ``---`` and the line *Environment:* date; machine (processor), CPUs; Python; packages; git
        revision.

    Examples
    --------
    >>> from weingarten.report.environment import footer_markdown
    >>> env = {"date": "2026-01-01 00:00:00 UTC", "machine": "Linux 6.1 x86_64",
    ...        "processor": "x86_64", "cpu_count": 2, "python": "3.11.7",
    ...        "packages": {"numpy": "2.0"}, "git_revision": "c6da62d"}
    >>> print(footer_markdown(env))
    ---
    *Environment:* 2026-01-01 00:00:00 UTC; Linux 6.1 x86_64 (x86_64), 2 CPUs; Python 3.11.7;
    numpy 2.0; git c6da62d.
    """
    env = env or environment()
    pk = ", ".join(f"{k} {v}" for k, v in env["packages"].items())
    return (
        f"---\n*Environment:* {env['date']}; {env['machine']} ({env['processor']}), "
        f"{env['cpu_count']} CPUs; Python {env['python']}; {pk}; git {env['git_revision']}.\n"
    )
