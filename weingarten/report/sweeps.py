"""Sweeps behind the reports: scenes, refinement studies and work-precision points, as data.

Every sweep is a list of tasks (a function of this module and its keyword arguments) run through a
``concurrent.futures.Executor``: a process pool on this machine's cores by default, or any executor
the caller passes (a dask.distributed client's ``get_executor()`` for sweeps that outgrow one
machine).  A task never raises: a failed or diverged run comes back as a record with ``ok = False``
and its reason, so the report can mark it instead of dropping it.  Results are plain dicts
(JSON-ready); plotting is elsewhere (weingarten.report.figures).
"""

from __future__ import annotations

import os
import time
import traceback
from concurrent.futures import Executor, ProcessPoolExecutor

import numpy as np

from weingarten import scenes
from weingarten.certificate import bounded_error, certify
from weingarten.gallery.nets import quad_grid, tube
from weingarten.net import Net
from weingarten.scenes.films import catenoid_neck
from weingarten.solvers import peers
from weingarten.solvers.direct import is_linear, solve_linear
from weingarten.solvers.newton import newton
from weingarten.solvers.relax import relax


# --------------------------------------------------------------- the refinement studies (section 4)
def refinements() -> list:
    """Return the (scene name, Refinement) of every scene that declares a refinement study.

    Returns
    -------
    list of tuple
        (name, :class:`weingarten.scenes.Refinement`), in the registry's order.

    Examples
    --------
    >>> from weingarten.report.sweeps import refinements
    >>> [name for name, ref in refinements()][:4]
    ['catenoid', 'rhombi', 'soap-weight', 'weingarten-sphere']
    """
    return [
        (name, scenes.get(name).refinement)
        for name in scenes.names()
        if scenes.get(name).refinement
    ]


#: the catenoid-film study of the report (section 4): (h/R, jitter, levels of n_around); n_along = 2
#: n_around / 12
FILM_CASES = (
    (0.6, 0.0, (24, 48, 96)),
    (1.0, 0.0, (12, 24, 48)),
    (1.2, 0.0, (12, 24, 48)),
    (1.2, 0.4, (12, 24, 48)),
    (1.4, 0.0, (24, 48)),
)


def film_point(h_over_R: float, jitter: float, n_around: int) -> dict:
    """Run the catenoid film at a ring separation and mesh, and return its errors as a record.

    The scene catenoid-film at its default settings (R = 1 m) with n_along = n_around // 6 (at
    least 1): its area and neck-radius errors against the catenoid; beyond h/R = 1.3255 (no
    catenoid) the bare film is relaxed to 1e-11 and how it stopped is recorded, ok only when it
    diverged reporting that the film pinches.  A failed run is recorded, never raised.

    Parameters
    ----------
    h_over_R : float
        The rings' separation over their radius.
    jitter : float
        Random node offsets, a fraction of a spacing.
    n_around : int
        Nodes around each ring.

    Returns
    -------
    dict
        ``h_over_R``, ``jitter``, ``n_around``, ``n_along``, ``converged``, ``iterations``,
        ``reason``, ``ok``, ``seconds``; with a catenoid also ``area_error``, ``neck_error`` and
        ``h`` = 1 / n_around; ``error`` when the run raised.

    Examples
    --------
    >>> from weingarten.report.sweeps import film_point
    >>> rec = film_point(1.0, 0.0, 6)
    >>> rec["ok"], rec["n_along"], round(rec["area_error"], 6)
    (True, 1, 0.001369)
    """
    t0 = time.perf_counter()
    rec = {
        "h_over_R": h_over_R,
        "jitter": jitter,
        "n_around": n_around,
        "n_along": max(1, n_around // 6),
    }
    try:
        if catenoid_neck(1.0, h_over_R) is None:
            m = tube(n_around, rec["n_along"], 1.0, h_over_R, jitter)
            r = relax(
                Net(nodes=m.nodes, triangles=m.triangles, triangle_stress=1.0).fix(m.boundary),
                tol=1e-11,
            )
            rec.update(
                converged=r.converged,
                iterations=r.iterations,
                reason=r.reason,
                ok=(not r.converged)
                and r.reason.startswith("diverged")
                and "the film pinches" in r.reason,
            )
        else:
            run = scenes.run(
                "catenoid-film",
                n_around=n_around,
                n_along=rec["n_along"],
                h_over_R=h_over_R,
                jitter=jitter,
            )
            c = {x.name: x.value for x in run.checks}
            rec.update(
                converged=run.result.converged,
                iterations=run.result.iterations,
                reason=run.result.reason,
                area_error=c["|A - A_catenoid| / A"],
                neck_error=c["|neck - a| / a"],
                ok=run.ok,
                h=1.0 / n_around,
            )
    except Exception as exc:  # a failed run is recorded, not dropped
        rec.update(ok=False, error=f"{type(exc).__name__}: {exc}")
    rec["seconds"] = time.perf_counter() - t0
    return rec


def refinement_point(scene: str, value, memory: bool = False) -> dict:
    """Run one level of a scene's refinement study (``Scene.refinement``) and return its record.

    The error measured by the check it names, the scene's mesh size h, its nodes and the time of
    its relaxation (section 6's cost growth); with ``memory``, a second, untimed run under
    tracemalloc gives the peak of the numpy allocations of build + relax (MB).  A failed run is
    recorded (``ok`` False, its reason), never raised.

    Parameters
    ----------
    scene : str
        The scene's name.
    value : int or float
        The refined parameter's value at this level.
    memory : bool, default False
        Whether to measure the peak memory too.

    Returns
    -------
    dict
        ``scene``, ``param``, ``value``, ``h``, ``error``, ``measure`` (the check's name), ``ok``
        (the relaxation converged), ``reason``, ``seconds``, ``nodes``, ``relax_seconds``,
        ``iterations`` and ``peak_mb`` (None without ``memory``).

    Examples
    --------
    >>> from weingarten.report.sweeps import refinement_point
    >>> rec = refinement_point("weingarten-sphere", 1)
    >>> rec["ok"], rec["param"], rec["h"], rec["nodes"], rec["measure"]
    (True, 'subdivisions', 0.5, 42, '|p - (2T/R - 2S/R^2)| / p')
    >>> refinement_point("cone", 24)["reason"]
    "ValueError: scene 'cone' has no refinement study"
    """
    t0 = time.perf_counter()
    param = None
    try:
        sc = scenes.get(scene)
        ref = sc.refinement
        if ref is None:
            raise ValueError(f"scene {scene!r} has no refinement study")
        param = ref.param
        overrides = ref.params(value)
        run = scenes.run(scene, **overrides)
        seconds = time.perf_counter() - t0  # the scene alone, not the memory run below
        peak = None
        if memory and run.setup.net is not None:
            import tracemalloc

            tracemalloc.start()
            base = tracemalloc.get_traced_memory()[0]
            setup = sc.build(sc.resolve(overrides))
            relax(setup.net, **{**sc.relax_options, **setup.data.get("relax_options", {})})
            peak = (tracemalloc.get_traced_memory()[1] - base) / 2**20
            tracemalloc.stop()
        named = [c for c in run.checks if c.name == ref.check]
        if len(named) != 1:
            raise ValueError(f"scene {scene!r} has {len(named)} checks named {ref.check!r}")
        err = float(named[0].value)
        ok = run.result is None or run.result.converged
        r = run.result
        return {
            "scene": scene,
            "param": param,
            "value": value,
            "h": float(ref.mesh_size(run)),
            "error": err,
            "measure": ref.check,
            "ok": bool(ok),
            "reason": "" if ok else r.reason,
            "seconds": seconds,
            "nodes": int(run.nodes.shape[0]),
            "relax_seconds": None if r is None else float(r.seconds),
            "iterations": None if r is None else int(r.iterations),
            "peak_mb": peak,
        }
    except Exception as exc:  # recorded, not dropped
        return {
            "scene": scene,
            "param": param,
            "value": value,
            "h": float("nan"),
            "error": float("nan"),
            "measure": "",
            "ok": False,
            "reason": f"{type(exc).__name__}: {exc}",
            "seconds": time.perf_counter() - t0,
        }


def scene_point(scene: str, picture_dir: str | None = None) -> dict:
    """Run a scene at its default parameters and return its record.

    The checks, the relaxation summary, its certificate (weingarten.certify: the error bound and
    the stability verdict) and a picture (PNG) in picture_dir.  A failed run is recorded (``ok``
    False, its reason and traceback), never raised.

    Parameters
    ----------
    scene : str
        The scene's name.
    picture_dir : str or None, default None
        Where to write ``scene-NAME.png``; None: no picture.

    Returns
    -------
    dict
        :meth:`weingarten.scenes.SceneRun.as_dict` with the scene's ``oracle`` and ``summary``,
        when relaxed its ``certificate`` (``bound``, ``stable``, ``negative``, ``zero``,
        ``lambda_min``, ``note``) and the ``picture``'s path.

    Examples
    --------
    >>> from weingarten.report.sweeps import scene_point
    >>> d = scene_point("cone")
    >>> d["ok"], d["certificate"]["stable"], d["oracle"]
    (True, True, '(8), (9)')
    >>> scene_point("cones")["ok"]
    False
    """
    t0 = time.perf_counter()
    try:
        run = scenes.run(scene)
        d = run.as_dict()
        d["oracle"] = run.scene.oracle
        d["summary"] = run.scene.summary
        if run.result is not None:
            c = certify(run.setup.net, run.result)
            d["certificate"] = {
                "bound": c.bound,
                "stable": c.stable,
                "negative": c.negative,
                "zero": c.zero,
                "lambda_min": c.lambda_min,
                "note": c.note,
                "proved": c.proved,
                "kind": c.kind,
            }
        if picture_dir:
            from pathlib import Path

            d["picture"] = str(scenes.picture(run, Path(picture_dir) / f"scene-{scene}.png")[0])
        return d
    except Exception as exc:
        return {
            "scene": scene,
            "ok": False,
            "reason": f"{type(exc).__name__}: {exc}",
            "trace": traceback.format_exc(limit=3),
            "seconds": time.perf_counter() - t0,
            "checks": [],
        }


# ------------------------------------------------------------------ work-precision (section 3)
def _timed(fn, repeats, warm_up=True, times=None):
    """Return (minimum wall time of ``repeats`` calls, the last result, the warm-up's time or None).

    One untimed warm-up first (it compiles and fills caches: its time includes the JIT compile when
    numba's cache is cold). Every repeat's time is appended to ``times`` when given (the spread the
    work-precision plots draw).
    """
    first = None
    times = [] if times is None else times
    if warm_up:
        t0 = time.perf_counter()
        fn()
        first = time.perf_counter() - t0
    best, out = np.inf, None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
        best = min(best, times[-1])
    return best, out, first


def work_precision_point(
    scene: str, params: dict, solver: str, tol: float, repeats: int = 3
) -> dict:
    """Time one (scene, mesh, solver, tolerance) point and return its errors as a record.

    Wall time (min of repeats after a warm-up; the peers without one), the iteration error against
    the exact discrete solution (the scene's ``exact``, else the direct solve of a linear net, else
    Newton to 1e-14) and the discretisation error against the continuum closed form (when the scene
    has one), the error in the certificate's norm (``bounded_error``: the 2-norm over the free
    coordinates, film nodes along their normals), and for the relaxation and Newton the
    certificate's error bound (what a user without the exact solution is told; ``error_bound``,
    ``bound_proved``); errors relative to the net's size.  A failed run is recorded, never raised.

    Parameters
    ----------
    scene : str
        The scene's name.
    params : dict
        The scene's parameters (the mesh).
    solver : {'dr-kinetic', 'dr-viscous', 'newton', 'direct', 'compas-dr', 'compas-fd'}
        The solver; the peers 'compas-dr', 'compas-fd' (weingarten.peers) for springs-only scenes,
        when the bench extra is installed.
    tol : float
        The stopping tolerance (ignored by 'direct' and 'compas-fd').
    repeats : int, default 3
        The timed repeats.

    Returns
    -------
    dict
        ``scene``, ``params``, ``solver``, ``tol``, ``ok``, ``reason``, ``repeat_seconds``,
        ``seconds``, ``iterations``, ``residual``, ``nodes``, ``iteration_error`` (max norm),
        ``bounded_error`` (2-norm), and where they apply ``first_seconds`` (the warm-up's),
        ``error_bound``, ``bound_proved``, ``discretisation_error``, ``reference`` (what the
        iteration error is measured against) and for a Newton reference ``reference_bound`` (m)
        and ``reference_proved``.

    Examples
    --------
    >>> from weingarten.report.sweeps import work_precision_point
    >>> mesh = {"n_around": 6, "n_along": 4}
    >>> rec = work_precision_point("catenoid", mesh, "direct", 0.0, repeats=1)
    >>> rec["ok"], rec["nodes"], bool(rec["iteration_error"] < 1e-12)
    (True, 24, True)
    >>> rec = work_precision_point("catenoid", mesh, "newton", 1e-10, repeats=1)
    >>> rec["ok"], bool(rec["error_bound"] < 1e-10), round(rec["discretisation_error"], 6)
    (True, True, 0.013604)
    """
    rec = {
        "scene": scene,
        "params": params,
        "solver": solver,
        "tol": tol,
        "ok": False,
        "reason": "",
    }
    times = rec["repeat_seconds"] = []
    try:
        sc = scenes.get(scene)
        p = sc.resolve(params)
        setup = sc.build(p)
        net = setup.net
        d = setup.data
        if "exact" in d:
            exact = d["exact"]
            rec["reference"] = "the scene's exact discrete solution"
        elif solver == "direct" or is_linear(net):
            exact = solve_linear(net).nodes
            rec["reference"] = "the direct sparse solve of the linear equilibrium"
        else:
            ref = newton(net, tol=1e-14)
            exact = ref.nodes
            c = ref.certificate
            # the reference is Newton's, but its distance from the exact equilibrium is bounded by
            # the certificate (proved: a theorem), so a solver, Newton too, is judged against it
            # down to that bound, not against itself
            rec["reference"] = (
                f"Newton to 1e-14, {'proved' if c.proved else 'estimated'} within "
                f"{float(c.bound):.1e} m of the exact equilibrium"
            )
            rec["reference_bound"] = float(c.bound)
            rec["reference_proved"] = bool(c.proved)
        size = rec["size"] = float(np.ptp(exact, axis=0).max())  # m: the errors are relative to it
        if solver == "direct":
            t, sol, _ = _timed(lambda: solve_linear(net), repeats, times=times)
            X = sol.nodes
            rec.update(ok=True, iterations=1, residual=0.0)
        elif solver in ("compas-dr", "compas-fd"):
            # no JIT to warm up: the peers' first run is timed like the rest
            if solver == "compas-fd":
                t, X, _ = _timed(
                    lambda: peers.compas_fd_solve(net), repeats, warm_up=False, times=times
                )
                rec.update(ok=True, iterations=1)
            else:
                t, (X, its, capped), _ = _timed(
                    lambda: peers.compas_dr_solve(net, tol), repeats, warm_up=False, times=times
                )
                rec.update(ok=not capped, iterations=its, reason="iteration cap" if capped else "")
            rec["residual"] = peers.residual_of(net, X)
        elif solver == "newton":
            t, r, _ = _timed(lambda: newton(net, tol=tol), repeats, times=times)
            X = r.nodes
            rec.update(
                ok=bool(r.converged), iterations=r.iterations, residual=r.residual, reason=r.reason
            )
        else:
            kw = {"damping": "kinetic" if solver == "dr-kinetic" else "viscous"}
            t, r, rec["first_seconds"] = _timed(
                lambda: relax(net, tol=tol, max_iterations=200000, method="dr", **kw),
                repeats,
                times=times,
            )
            X = r.nodes
            rec.update(
                ok=bool(r.converged), iterations=r.iterations, residual=r.residual, reason=r.reason
            )
        rec["seconds"] = t
        rec["nodes"] = net.n_nodes
        rec["iteration_error"] = float(np.abs(X - exact).max()) / size
        # the error in the certificate's norm (2-norm over the free coordinates, film nodes along
        # their normals) for every solver, so that a plot of errors and bounds uses one norm
        rec["bounded_error"] = bounded_error(net, X, exact) / size
        if solver.startswith("dr-") or solver == "newton":
            # the certificate's bound from the residual alone (untimed), and whether it is proved
            rec["error_bound"] = float(r.certificate.bound) / size
            rec["bound_proved"] = bool(r.certificate.proved)
        if "continuum" in d:
            rec["discretisation_error"] = float(np.abs(X - d["continuum"]).max()) / size

    except Exception as exc:
        rec["reason"] = f"{type(exc).__name__}: {exc}"
    return rec


WORK_PRECISION = {
    # scene: (meshes (quick), meshes (full), solvers)
    # quick: three meshes where the discretisation error is plotted (one mesh would show a flat
    # line)
    "catenoid": (
        [
            {"n_around": 24, "n_along": 9},
            {"n_around": 48, "n_along": 17},
            {"n_around": 96, "n_along": 33},
        ],
        [
            {"n_around": 48, "n_along": 17},
            {"n_around": 96, "n_along": 33},
            {"n_around": 192, "n_along": 65},
        ],
        ("dr-kinetic", "dr-viscous", "newton", "direct", "compas-dr", "compas-fd"),
    ),
    "hanging-shell": ([{"n": 25}], [{"n": 25}, {"n": 49}], ("dr-kinetic", "dr-viscous", "newton")),
    "rhombi": (
        [
            {"n_around": 24, "n_along": 9},
            {"n_around": 48, "n_along": 17},
            {"n_around": 96, "n_along": 33},
        ],
        [
            {"n_around": 48, "n_along": 17},
            {"n_around": 96, "n_along": 33},
            {"n_around": 192, "n_along": 65},
        ],
        ("dr-kinetic", "dr-viscous", "newton", "direct", "compas-dr", "compas-fd"),
    ),
    "cable-net": (
        [{"n": 31}],
        [{"n": 31}, {"n": 61}, {"n": 121}],
        ("dr-kinetic", "dr-viscous", "newton", "direct", "compas-dr", "compas-fd"),
    ),
    "sliding-vault": (
        [{"n_along": 25, "n_across": 17}],
        [
            {"n_along": 25, "n_across": 17},
            {"n_along": 49, "n_across": 33},
            {"n_along": 97, "n_across": 65},
        ],
        ("dr-kinetic", "dr-viscous", "newton", "direct"),
    ),
}
# not here: the film scenes (weingarten-patch, soap-weight, weingarten-sphere): a film's nodes may
# slide along its surface at no cost, so the discrete solution is not unique in position (Newton
# stalls on those modes) and an "iteration error" against it is not defined; their errors are
# measured against the closed forms in section 2 and under refinement in section 4
#: peers whose points are skipped (not recorded as failures) when their package is not installed;
#: compas_dr (numpy, about 100x slower per iteration) is run down to PEER_MIN_TOL and on each
#: scene's first PEER_MESHES meshes only, so that the full report stays short (its largest meshes
#: alone took 24 CPU-minutes)
PEER_SOLVERS = ("compas-dr", "compas-fd")
PEER_MIN_TOL = 1e-8
PEER_MESHES = 2
TOLERANCES = {
    "quick": (1e-4, 1e-7, 1e-10),
    "full": (1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12),
}


# ----------------------------------------------------------- a refinement study of the largest nets
def size_point(n: int, method: str = "multilevel", tol: float = 1e-10) -> dict:
    """Build and solve one level of a refinement study of large nets, and return its record.

    The net is built and solved inside the worker that runs it (the net never crosses the wire: a
    record of figures comes back): the n x n springs-only grid on [-1, 1]^2 held on the saddle z =
    x^2 - y^2, whose exact discrete equilibrium is x, y, x^2 - y^2 at the nodes (the second
    differences of x^2 are exact), solved by relax(method=...); its error against that, the time,
    the iterations and which process ran it (pid, host).  A failed run is recorded, never raised.

    Parameters
    ----------
    n : int
        Grid nodes per side.
    method : str, default 'multilevel'
        The method of :func:`weingarten.solvers.relax.relax`.
    tol : float, default 1e-10
        The residual tolerance.

    Returns
    -------
    dict
        ``n``, ``method``, ``tol``, ``pid``, ``host``, ``ok``, ``nodes``, ``springs``, ``solver``,
        ``iterations``, ``residual``, ``converged``, ``error`` (m), ``solve_seconds`` and
        ``seconds``; ``reason`` when it raised.

    Examples
    --------
    >>> from weingarten.report.sweeps import size_point
    >>> rec = size_point(5, method="dr")
    >>> rec["ok"], rec["nodes"], rec["springs"], bool(rec["error"] < 1e-9)
    (True, 25, 40, True)
    """
    import socket

    rec = {
        "n": n,
        "method": method,
        "tol": tol,
        "pid": os.getpid(),
        "host": socket.gethostname(),
        "ok": False,
    }
    t0 = time.perf_counter()
    try:
        m = quad_grid(n, n)
        net = m.spring_net(1.0)
        b = m.boundary
        net.nodes[b, 2] = net.nodes[b, 0] ** 2 - net.nodes[b, 1] ** 2
        net.fix(b)
        exact = net.nodes.copy()
        exact[:, 2] = exact[:, 0] ** 2 - exact[:, 1] ** 2
        r = relax(net, tol=tol, method=method)
        rec.update(
            nodes=net.n_nodes,
            springs=len(net.springs),
            solver=r.solver,
            iterations=int(r.iterations),
            residual=float(r.residual),
            converged=bool(r.converged),
            error=float(np.abs(r.nodes - exact).max()),
            ok=bool(r.converged),
            solve_seconds=float(r.seconds),
        )
    except Exception as exc:  # a failed run is recorded, not dropped
        rec["reason"] = f"{type(exc).__name__}: {exc}"
    rec["seconds"] = time.perf_counter() - t0
    return rec


def size_study(
    sizes,
    method: str = "multilevel",
    executor: Executor | None = None,
    progress: bool | None = None,
):
    """Run :func:`size_point` at each size, spread over the executor's workers.

    A process pool here, or a dask cluster's ``client.get_executor()``: each worker builds and holds
    its own net, so the largest nets need no more memory on the caller than their records.

    Parameters
    ----------
    sizes : iterable of int
        The grid sizes n.
    method : str, default 'multilevel'
        The method of :func:`weingarten.solvers.relax.relax`.
    executor : concurrent.futures.Executor or None, default None
        Where to run; None: a process pool on this machine's cores (:func:`default_executor`).
    progress : bool or None, default None
        A progress bar; None: on a terminal.

    Returns
    -------
    list of dict
        The records of :func:`size_point`, in the order of the sizes.

    Examples
    --------
    >>> from concurrent.futures import ThreadPoolExecutor
    >>> from weingarten.report.sweeps import size_study
    >>> with ThreadPoolExecutor(2) as ex:
    ...     recs = size_study([5, 9], method="dr", executor=ex, progress=False)
    >>> [(r["n"], r["nodes"], r["ok"]) for r in recs]
    [(5, 25, True), (9, 81, True)]
    """
    return run_tasks(
        [(size_point, {"n": int(n), "method": method}) for n in sizes],
        executor=executor,
        progress=progress,
        desc="size study",
    )


# ------------------------------------------------------------------ running
def default_executor(workers: int | None = None) -> Executor:
    """Return a process pool for the sweeps.

    Parameters
    ----------
    workers : int or None, default None
        Its processes; None: this machine's cores.

    Returns
    -------
    concurrent.futures.ProcessPoolExecutor
        The pool (the caller shuts it down).

    Examples
    --------
    >>> from weingarten.report.sweeps import default_executor
    >>> ex = default_executor(1)
    >>> type(ex).__name__
    'ProcessPoolExecutor'
    >>> ex.shutdown()
    """
    return ProcessPoolExecutor(max_workers=workers or os.cpu_count() or 1)


def run_tasks(
    tasks, executor: Executor | None = None, progress: bool | None = None, desc: str = "sweep"
):
    """Run [(function, kwargs), ...] through the executor; return the results in task order.

    The functions are this module's (they pickle by reference); a progress bar (tqdm) on a
    terminal.  An executor made here is shut down afterwards; one passed in is left running.

    Parameters
    ----------
    tasks : list of tuple
        (function, keyword arguments) of each task.
    executor : concurrent.futures.Executor or None, default None
        Where to run; None: :func:`default_executor`.
    progress : bool or None, default None
        A progress bar; None: when stderr is a terminal.
    desc : str, default 'sweep'
        The progress bar's label.

    Returns
    -------
    list
        Each task's result.

    Examples
    --------
    >>> from concurrent.futures import ThreadPoolExecutor
    >>> from weingarten.report.sweeps import run_tasks, size_point
    >>> with ThreadPoolExecutor(1) as ex:
    ...     out = run_tasks([(size_point, {"n": 5, "method": "dr"})], executor=ex, progress=False)
    >>> out[0]["converged"]
    True
    """
    import sys

    own = executor is None
    ex = executor or default_executor()
    try:
        futs = [ex.submit(_call, fn, kw) for fn, kw in tasks]
        show = sys.stderr.isatty() if progress is None else progress
        if show:
            from concurrent.futures import as_completed

            from tqdm import tqdm

            for _ in tqdm(as_completed(futs), total=len(futs), desc=desc, leave=False):
                pass
        return [f.result() for f in futs]
    finally:
        if own:
            ex.shutdown()


def _call(fn, kw):
    return fn(**kw)


# ------------------------------------------------- stability on stiff and extreme cases (section 5)
def _saddle_grid(n=41):
    m = quad_grid(n, n)
    return m, m.spring_net(1.0)


def _against_direct(m, net, parameters):
    """Relax a springs-only grid (its boundary fixed on a saddle), with the direct sparse solve.

    Returns (net, result, the direct solve's positions, 'direct', parameters).
    """
    b = m.boundary
    L = float(np.ptp(net.nodes[:, 0]))
    net.nodes[b, 2] = (net.nodes[b, 0] ** 2 - net.nodes[b, 1] ** 2) / L
    net.fix(b)
    return (
        net,
        relax(net, tol=1e-10, max_iterations=400000),
        solve_linear(net).nodes,
        "direct",
        parameters,
    )


def _q_contrast(decades):
    def build():
        m, net = _saddle_grid()
        if decades:
            net.q = 10.0 ** np.random.default_rng(0).uniform(0, decades, len(net.q))
        return _against_direct(m, net, f"q log-uniform over {decades:g} decades, 41 x 41 grid")

    return build


def _scale(s):
    def build():
        m, net = _saddle_grid()
        net.nodes *= s
        return _against_direct(m, net, f"41 x 41 grid scaled to {s:g} m")

    return build


def _size_contrast():
    """Node spacing graded geometrically so that the largest cell is 1e4 times the smallest."""
    g = np.geomspace(1e-4, 1.0, 21)
    xs = np.unique(np.round(np.concatenate([-g[::-1], g]), 15))
    X, Y = np.meshgrid(xs, xs, indexing="ij")
    n1 = len(xs)
    m = quad_grid(n1, n1)
    m.nodes[:, 0], m.nodes[:, 1] = X.ravel(), Y.ravel()
    net = m.spring_net(1.0)
    net.nodes[:] = m.nodes
    return _against_direct(m, net, f"{n1} x {n1} grid graded 1e-4 .. 1 (element-size contrast 1e4)")


def _against_newton(net, parameters):
    r = relax(net, tol=1e-10, max_iterations=200000)
    rn = newton(net, tol=1e-12)
    return net, r, rn.nodes if rn.converged else None, "newton", parameters


def _near_degenerate():
    """Build the hanging shell with one column of cells squashed to 1e-3 of its width.

    The cells' aspect ratio is ~1e3; held to the Newton reference.
    """
    sc = scenes.get("hanging-shell")
    net = sc.build(sc.resolve({"n": 17, "openings": 0})).net
    X0 = net.nodes.copy()
    xs = np.unique(np.round(X0[:, 0], 12))
    k = len(xs) // 2
    move = np.isclose(X0[:, 0], xs[k + 1])
    net.nodes[move, 0] = xs[k] + 1e-3 * (xs[k + 1] - xs[k])
    return _against_newton(
        net, "hanging shell 17 x 17 with one column of cells 1e-3 as wide (aspect ratio 1e3)"
    )


def _bridge(w):
    def build():
        sc = scenes.get("hanging-bridge")
        net = sc.build(sc.resolve({"w": w, "gamma": 0.0})).net
        return _against_newton(
            net, f"hanging bridge, own weight w = {w} N/m^2 (net principal stress -> 0 near 1)"
        )

    return build


def _weingarten_denominator(e):
    """Return the builder of weingarten-patch at T^2 - 2Sp = e T^2.

    The denominator of (3) towards zero; the cap radius R = (T + sqrt(.))/p.
    """

    def build():
        T, S = 1.0, 1.0
        pp = (1 - e) * T * T / (2 * S)
        run = scenes.run("weingarten-patch", T=T, S=S, p=pp, a=1.0)
        return (
            run,
            "cap",
            f"weingarten-patch, T^2 - 2Sp = {e:g} T^2 (S = 1 N, p = {pp:.4g}, R = "
            f"{run.setup.data['R']:.4g} m)",
            0,
        )

    return build


def _umbilic_sphere():
    run = scenes.run("weingarten-sphere")
    return (
        run,
        "sphere_pressure",
        "weingarten-sphere: every point umbilic (kappa_I = kappa_II), S = 0.05",
        1,
    )


#: the stiff and extreme cases that fail by the problem's own nature, with why (the others' failures
#: are the solver's until another solver is shown to do them)
BEYOND_THE_PROBLEMS_LIMIT = {
    "compression-beyond-limit": "the own weight w = 1.5 N/m^2 is past w = 1, where the net's "
    "principal stress reaches zero: a membrane in compression has no equilibrium",
}

#: the stiff and extreme cases: name -> builder.  A builder returns (net, result, reference
#: positions or None, the reference's name, a description) for a relaxation held to a reference, or
#: (scene run, the reference's name, a description, the index of the check that measures the error)
#: for a scene
STABILITY = {
    "q-contrast-1e0": _q_contrast(0),
    "q-contrast-1e6": _q_contrast(6),
    "q-contrast-1e12": _q_contrast(12),
    "size-contrast-1e4": _size_contrast,
    "scale-1e-6": _scale(1e-6),
    "scale-1e6": _scale(1e6),
    "near-degenerate-triangles": _near_degenerate,
    "compression-near-limit": _bridge(0.9),
    "compression-beyond-limit": _bridge(1.5),
    "T2-2Sp-0.5": _weingarten_denominator(0.5),
    "T2-2Sp-0.1": _weingarten_denominator(0.1),
    "T2-2Sp-0.01": _weingarten_denominator(0.01),
    "umbilic-sphere": _umbilic_sphere,
}
STABILITY_CASES = tuple(STABILITY)


def _certified(net, r) -> dict:
    """Return the certificate's figures for a stability record.

    The bound relative to the net's size, whether it is proved, and the note (where a
    certificate cannot be made, why).
    """
    if net is None or r is None:
        return {"bound": None, "proved": False, "certificate": "no relaxed state"}
    size = float(np.ptp(net.nodes, axis=0).max()) or 1.0
    try:
        c = r.certificate
    except Exception as exc:  # a record, never a raise (the report's rule for its sweeps)
        return {"bound": None, "proved": False, "certificate": f"{type(exc).__name__}: {exc}"}
    bound = float(c.bound) / size if np.isfinite(c.bound) else None
    return {"bound": bound, "proved": bool(c.proved), "certificate": c.note}


def _other_solver(net) -> dict:
    """Newton from the same start, where the relaxation failed: whether another solver does it."""
    try:
        r = newton(net, tol=1e-10)
        return {"converged": bool(r.converged), "reason": r.reason, "iterations": r.iterations}
    except Exception as exc:  # recorded, never raised: the failure is what is measured
        return {"converged": False, "reason": f"{type(exc).__name__}: {exc}", "iterations": None}


def stability_point(case: str) -> dict:
    """Run one stiff or extreme case and return its record.

    Converged?, iterations, time, error against an independent reference, worst node.  Linear nets
    are held to the direct sparse solve, nonlinear ones to the Newton reference, the Appendix D
    scenes to their closed forms.  A failed case is recorded, never raised.

    Parameters
    ----------
    case : str
        A name of :data:`STABILITY` (``STABILITY_CASES``).

    Returns
    -------
    dict
        ``case``, ``ok``, ``reason``, ``parameters``, ``iterations``, ``seconds``, ``residual``,
        (for a scene whose relaxation failed) ``newton``: Newton's verdict from the same start,
        ``worst_node``, ``reference`` and ``error`` (relative to the net's size; None without a
        reference), and the certificate's ``bound`` (relative to the net's size, None where there
        is none), whether it is ``proved``, and its note (``certificate``): a certified error even
        where the reference fails.

    Examples
    --------
    >>> from weingarten.report.sweeps import stability_point
    >>> rec = stability_point("scale-1e6")
    >>> rec["ok"], rec["reference"], rec["parameters"], bool(rec["error"] < 1e-9)
    (True, 'direct', '41 x 41 grid scaled to 1e+06 m', True)
    >>> stability_point("no-such-case")["reason"]
    "KeyError: 'no-such-case'"
    """
    rec = {"case": case, "ok": False, "reason": ""}
    t0 = time.perf_counter()
    try:
        out = STABILITY[case]()
        if len(out) == 4:  # a scene run and the check that measures its error
            run, ref, rec["parameters"], check = out
            r = run.result
            rec.update(
                ok=bool(r.converged and run.ok),
                iterations=r.iterations,
                seconds=time.perf_counter() - t0,
                residual=r.residual,
                worst_node=r.worst_node,
                reason=r.reason,
                reference=ref,
                error=float(run.checks[check].value),
            )
            rec.update(_certified(run.setup.net if r is not None else None, r))
            if not rec["ok"] and run.setup.net is not None:
                rec["newton"] = _other_solver(run.setup.net)  # the problem's failure, or ours?
            return rec
        net, r, X_ref, ref, rec["parameters"] = out
        size = float(np.ptp(net.nodes, axis=0).max())
        rec.update(
            ok=bool(r.converged),
            iterations=r.iterations,
            seconds=time.perf_counter() - t0,
            residual=r.residual,
            worst_node=r.worst_node,
            reason=r.reason,
            reference=ref,
            error=float(np.abs(r.nodes - X_ref).max()) / size if X_ref is not None else None,
        )
        rec.update(_certified(net, r))
    except Exception as exc:
        rec.update(reason=f"{type(exc).__name__}: {exc}", seconds=time.perf_counter() - t0)
    return rec
