"""The environment footer printed under every report: date, machine, CPUs, versions, git revision.

:data:`PACKAGES` are the packages whose versions it lists; :func:`linear_algebra` the BLAS
libraries loaded and their threads (a benchmark's peers run at their best only on an optimised
BLAS: CHOLMOD's supernodal factorisation on the reference BLAS is three times slower).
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


#: a shared library the process has loaded, by the name a BLAS goes by, and what it is
_BLAS_NAMES = (
    ("openblas", "OpenBLAS"),
    ("mkl_rt", "MKL"),
    ("libmkl", "MKL"),
    ("blis", "BLIS"),
    ("flexiblas", "FlexiBLAS"),
    ("libblas.so", "libblas"),
)


def linear_algebra() -> list[dict]:
    """Return the BLAS libraries this process has loaded, each with its threads.

    Read from the process's memory map (Linux: ``/proc/self/maps``, so that a BLAS another
    library links, such as CHOLMOD's, is seen), and from threadpoolctl where installed (threads,
    version).  A ``libblas.so`` that resolves to Debian's ``blas/`` directory is the netlib
    reference BLAS: ``reference`` True, a fallback a fair benchmark must not run its peers on.

    Returns
    -------
    list of dict
        One per library: ``library`` (OpenBLAS, MKL, BLIS, FlexiBLAS, libblas), ``path``,
        ``threads`` (None where not known), ``version`` (None where not known) and
        ``reference``.

    Examples
    --------
    >>> import numpy  # numpy's wheel loads its own OpenBLAS
    >>> from weingarten.report.environment import linear_algebra
    >>> libs = linear_algebra()
    >>> all(set(d) == {"library", "path", "threads", "version", "reference"} for d in libs)
    True
    """
    paths: list[str] = []
    try:
        with open("/proc/self/maps") as fh:
            for line in fh:
                part = line.split()
                if len(part) >= 6 and part[5] not in paths and ".so" in part[5]:
                    paths.append(part[5])
    except OSError:
        pass
    pools = {}
    try:
        from threadpoolctl import threadpool_info  # optional (the bench extra)

        pools = {os.path.realpath(i["filepath"]): i for i in threadpool_info()}
    except ImportError:
        pass
    out = []
    for path in paths:
        name = os.path.basename(path)
        kind = next((k for key, k in _BLAS_NAMES if key in name), None)
        if kind is None or "lapack" in name:
            continue
        real = os.path.realpath(path)
        info = pools.get(real, {})
        if kind == "libblas" and "openblas" in real:
            kind = "OpenBLAS"
        out.append(
            {
                "library": kind,
                "path": real,
                "threads": info.get("num_threads"),
                "version": info.get("version"),
                "reference": kind == "libblas" and "/blas/" in real,
            }
        )
    return out


def linear_algebra_line(libs: list[dict] | None = None) -> str:
    """Return the loaded BLAS libraries in one line, a reference BLAS marked as a fallback.

    Parameters
    ----------
    libs : list of dict or None, default None
        :func:`linear_algebra`'s list; None: this process's.

    Returns
    -------
    str
        ``"BLAS: OpenBLAS 0.3.21 (2 threads, libopenblasp-r0.3.21.so); ..."``.

    Examples
    --------
    >>> from weingarten.report.environment import linear_algebra_line
    >>> linear_algebra_line([{"library": "libblas", "path": "/usr/lib/x86_64-linux-gnu/blas/"
    ...                       "libblas.so.3", "threads": None, "version": None, "reference": True}])
    'BLAS: libblas (libblas.so.3) -- REFERENCE BLAS, a fallback: not at its best'
    """
    libs = linear_algebra() if libs is None else libs
    if not libs:
        return "BLAS: none loaded"
    parts = []
    for d in libs:
        what = d["library"] + (f" {d['version']}" if d["version"] else "")
        extra = ([f"{d['threads']} threads"] if d["threads"] else []) + [
            os.path.basename(d["path"])
        ]
        parts.append(
            f"{what} ({', '.join(extra)})"
            + (" -- REFERENCE BLAS, a fallback: not at its best" if d["reference"] else "")
        )
    return "BLAS: " + "; ".join(parts)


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
        of :data:`PACKAGES`), ``git_revision`` (:func:`git_revision`) and ``blas``
        (:func:`linear_algebra`: the BLAS libraries loaded when it is called, their threads).

    Examples
    --------
    >>> from weingarten.report.environment import PACKAGES, environment
    >>> env = environment()
    >>> sorted(env)
    ['blas', 'cpu_count', 'date', 'git_revision', 'machine', 'packages', 'processor', 'python']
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
        "blas": linear_algebra(),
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
