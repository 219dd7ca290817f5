"""The environment footer printed under every report: date, machine, CPUs, versions, git
revision."""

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
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=root,
            capture_output=True,
            text=True,
            timeout=5,
        ).stdout.strip()
        return (rev or "unknown") + ("+dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def environment() -> dict:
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
    env = env or environment()
    pk = ", ".join(f"{k} {v}" for k, v in env["packages"].items())
    return (
        f"---\n*Environment:* {env['date']}; {env['machine']} ({env['processor']}), "
        f"{env['cpu_count']} CPUs; Python {env['python']}; {pk}; git {env['git_revision']}.\n"
    )
