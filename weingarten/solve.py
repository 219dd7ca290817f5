"""relax(): validate, pack, choose the scene's kernel, run dynamic relaxation, report.

Three layers (as in stumpy): this public function validates the net and packs flat arrays;
the generated ``@njit`` driver (:mod:`weingarten.kernels.assemble`) runs chunks of iterations;
serial ``@njit`` kernels (:mod:`weingarten.kernels.springs`, ``.triangles``) compute forces.

Convergence is on the residual: the largest out-of-balance force at a node (over its free
coordinates), relative to the largest member force (spring tension, triangle nodal force or
applied load), below ``tol``.  The run stops by itself and says why when it converges, reaches
the iteration cap, diverges (non-finite values, the net growing 1e4-fold, or the residual growing a
million-fold over its best), oscillates or stalls.  Both of the last two mean the best residual has not
improved by 1 % over ``stall_window`` iterations.  The run is called *oscillating* when over that window
no energy was taken out of the motion: no kinetic-damping reset took place and the kinetic energy's
peaks in the window's last quarter are at least half those in its first (e.g. undamped or nearly
undamped viscous relaxation); otherwise *stalled* (the damping removes energy but the residual does not
fall: e.g. a mesh degenerating under a constraint).
"""
from __future__ import annotations

import sys
import time
from dataclasses import dataclass, field

import numpy as np

from collections import namedtuple

from .kernels.assemble import ARGS, driver
from .net import Net

#: the flat arrays handed to the generated driver, named as its arguments
Packed = namedtuple("Packed", [a.strip() for a in ARGS.split(",")])


@dataclass
class Result:
    """Relaxed positions and everything needed to check equilibrium (SI units).

    nodes (n, 3) m; residuals (n, 3) N, the out-of-balance force at free coordinates (zero where
    held); reactions (n, 3) N, the support forces at held coordinates; spring_forces (m,) N
    tensions q L; spring_lengths (m,) m; triangle_stress (t,) N/m as last evaluated.
    """
    nodes: np.ndarray
    residuals: np.ndarray
    reactions: np.ndarray
    spring_forces: np.ndarray
    spring_lengths: np.ndarray
    triangle_stress: np.ndarray
    converged: bool
    reason: str
    iterations: int
    seconds: float
    residual: float                 # max residual / reference force
    reference_force: float          # N
    worst_node: int
    resets: int
    features: tuple
    history: dict = field(default_factory=dict)
    pressure: float | None = None    # the volume constraint's multiplier (N/m^2), when a volume is prescribed
    bar_forces: np.ndarray | None = None    # bar tensions (N): multiplier + penalty at the final geometry
    bar_lengths: np.ndarray | None = None

    def summary(self) -> str:
        state = "converged" if self.converged else "did not converge"
        return (f"{state} ({self.reason}) after {self.iterations} iterations in {self.seconds:.3f} s: "
                f"residual {self.residual:.3e} of the largest member force {self.reference_force:.4g} N, "
                f"worst node {self.worst_node}")


def _pack(net: Net):
    """The driver's flat arrays. Read-only arrays are the net's own (no copy); the driver mutates only T
    (own-weight law), p (hydrostatic law), the bar penalties kb and multipliers tb, the volume work arrays and kr, which are fresh."""
    s, t = net.springs, net.triangles
    law = np.array([net.stress_law.T0, net.stress_law.w, net.stress_law.z0])
    plaw = np.array([net.pressure_law.p0, net.pressure_law.gamma, net.pressure_law.z0])
    fo = net.folds
    c = np.ascontiguousarray
    return Packed(c(s[:, 0]), c(s[:, 1]), c(net.q),
                  c(t[:, 0]), c(t[:, 1]), c(t[:, 2]),
                  net.triangle_stress.copy(), c(net.triangle_weight), net.triangle_pressure.copy(), law, plaw,
                  *(c(fo[:, k]) for k in range(4)), c(net.fold_S),
                  c(net.cables[:, 0]), c(net.cables[:, 1]), c(net.cable_tension),
                  c(net.slide_nodes), c(net.slide_kind), c(net.slide_params.reshape(-1)),
                  np.zeros(len(net.slide_nodes)),
                  *(c(net.volume_triangles[:, k]) for k in range(3)),
                  np.array([net.volume_target if net.volume_target is not None else 0.0, 0.0]),
                  np.zeros(3 * net.n_nodes if net.volume_target is not None else 0),
                  c(net.bars[:, 0]), c(net.bars[:, 1]), c(net.bar_length), net.bar_stiffness.copy(),
                  np.zeros(len(net.bars)),
                  c(net.loads.reshape(-1)))


def relax(net: Net, tol: float = 1e-10, max_iterations: int = 1_000_000, damping: str = "kinetic",
          viscous: float = 0.05, safety: float = 1.1, chunk: int = 256, callback=None,
          stall_window: int | None = None, progress: bool | None = None, history_every: int = 1,
          progress_after: float = 2.0, x0=None) -> Result:
    """Relax ``net`` to equilibrium by dynamic relaxation.

    tol            stop when max residual <= tol x largest member force (1e-10 default; 1e-13 reachable)
    max_iterations iteration cap (stops with converged=False, reason 'iteration cap')
    damping        'kinetic' (Barnes kinetic damping, default) or 'viscous' (coefficient ``viscous``)
    safety         mass factor over the Gershgorin bound m = (dt^2/2) K (>= 1)
    chunk          iterations per call of the compiled driver (callbacks and progress run between chunks)
    callback       callback(iteration, x (n, 3), residual) -> True to stop; called after each chunk
                   (chunk=1 for every iteration)
    stall_window   iterations without a 1 % improvement of the best residual before 'stalled' or 'oscillating'
                   (default max(5000, 50 sqrt(n)))
    progress       tqdm bar; default: on when stderr is a terminal (shown once the run passes
                   ``progress_after`` seconds, 2 s by default); silent otherwise
    history_every  keep every k-th iteration in ``history`` (residual, kinetic energy, time)
    x0             start positions (n, 3) m instead of ``net.nodes`` (held coordinates are taken from the
                   net); e.g. a solution interpolated from a coarser net, or a previous load step
    """
    if not isinstance(net, Net):
        raise TypeError(f"relax() takes a weingarten.Net, got {type(net).__name__}")
    if not (np.isfinite(tol) and tol > 0):
        raise ValueError(f"tol must be a finite number > 0, got {tol}")
    if not (np.isfinite(viscous) and 0 <= viscous < 1):
        raise ValueError(f"viscous must be in [0, 1), got {viscous}")
    if damping not in ("kinetic", "viscous"):
        raise ValueError(f"damping must be 'kinetic' or 'viscous', got {damping!r}")
    if not (safety >= 1.0):
        raise ValueError(f"safety must be >= 1 (the masses must satisfy the stability bound), got {safety}")
    if int(max_iterations) < 1 or int(chunk) < 1 or int(history_every) < 1:
        raise ValueError("max_iterations, chunk and history_every must be positive integers")
    net.validate()
    t0 = time.perf_counter()
    feats = net.features
    drv = driver(feats)
    args = _pack(net)
    n = net.n_nodes
    x = net.nodes.reshape(-1).copy()
    if x0 is not None:
        X0 = np.asarray(x0, dtype=np.float64)
        if X0.shape != net.nodes.shape:
            raise ValueError(f"x0: expected shape {net.nodes.shape}, got {X0.shape}")
        if not np.all(np.isfinite(X0)):
            raise ValueError(f"x0: node {int(np.argmax(~np.isfinite(X0).all(axis=1)))} has a non-finite coordinate")
        x = np.where(net.fixed, net.nodes, X0).reshape(-1).copy()
    v = np.zeros_like(x)
    f = np.zeros_like(x)
    m = np.zeros(n)
    im = np.zeros(3 * n)
    free = (~net.fixed.reshape(-1)).view(np.uint8)   # 1 byte per coordinate
    dt = 1.0
    if "slide" in feats:   # the constraint reactions enter the masses (curved constraints' geometric stiffness)
        from .kernels.constraints import slide_project_forces
        drv.forces(x, f, *args)
        slide_project_forces(x, args.kn, args.kt, args.kp, args.kr, f.copy())
    drv.masses(x, m, im, free, dt, safety, *args)
    chunk = int(chunk)
    stall_window = int(stall_window or max(5000, 50 * int(np.sqrt(n))))
    hist_res = np.zeros(chunk)
    hist_ke = np.zeros(chunk)
    H = {"iteration": [], "residual": [], "kinetic_energy": [], "time": []}
    ke_prev, restart = 0.0, True
    it, resets = 0, 0
    best, best_it = np.inf, 0
    status, reason = 0, ""
    res, worst = 0.0, 0
    fref = max(drv.max_member_force(x, *args), np.finfo(float).tiny)
    bar = None
    want_bar = sys.stderr.isatty() if progress is None else bool(progress)
    kinetic = damping == "kinetic"
    x_good, it_good = x.copy(), 0
    swing = []      # per chunk: (last iteration, smallest and largest relative residual, peak kinetic energy, resets)
    size0 = max(float(np.ptp(x.reshape(-1, 3), axis=0).max()) if n else 0.0, np.finfo(float).tiny)
    while True:
        n_iter = min(chunk, int(max_iterations) - it)
        if np.isfinite(res):
            x_good[:] = x
            it_good = it
        tol_abs = tol * fref
        done, status, res, worst, ke_prev, restart, rs, outer = drv.run(
            x, v, f, m, im, free, dt, safety, n_iter, tol_abs, tol, ke_prev, restart, kinetic, viscous,
            hist_res, hist_ke, *args)
        resets += rs
        now = time.perf_counter() - t0
        if done:
            swing.append((it + done, float(hist_res[:done].min()) / fref, float(hist_res[:done].max()) / fref,
                          float(hist_ke[:done].max()), rs))
            keep = np.flatnonzero((np.arange(it, it + done) % history_every) == 0)
            H["iteration"].append(it + keep)
            H["residual"].append(hist_res[keep] / fref)
            H["kinetic_energy"].append(hist_ke[keep].copy())
            H["time"].append(np.full(len(keep), now))
        it += done
        fref = max(drv.max_member_force(x, *args), np.finfo(float).tiny)
        rel = res / fref if np.isfinite(res) else np.inf
        if status == 1 and res > tol * fref:
            status = 0          # the reference force fell during the chunk: not yet converged
        if status == 1:
            reason = "converged"
            break
        if status == 2:
            reason = (f"diverged: a force or position became non-finite at iteration {it}; the result is the last "
                      f"finite state (iteration {it_good})")
            x[:] = x_good
            break
        grown = float(np.ptp(x.reshape(-1, 3), axis=0).max())
        if grown > 1e4 * size0:
            reason = (f"diverged: the net grew {grown / size0:.3g}-fold (from {size0:.3g} m to {grown:.3g} m) by iteration "
                      f"{it}: no equilibrium holds it (e.g. a compression that nothing balances); worst node {worst}")
            status = 2
            break
        if outer:
            best, best_it = rel, it      # a multiplier update restarts the inner relaxation
        elif rel < best * 0.99:
            best, best_it = rel, it
        elif rel > 1e6 * best and it > chunk:
            reason = f"diverged: residual {rel:.3e} grew a million-fold from its best {best:.3e}"
            status = 2
            break
        if it - best_it > stall_window:
            recent = [w_ for w_ in swing if w_[0] > it - stall_window]
            lo, hi = min(w_[1] for w_ in recent), max(w_[2] for w_ in recent)
            quarter = max(1, len(recent) // 4)
            ke_first = max(w_[3] for w_ in recent[:quarter])
            ke_last = max(w_[3] for w_ in recent[-quarter:])
            if sum(w_[4] for w_ in recent) == 0 and ke_last >= 0.5 * ke_first > 0.0:
                reason = (f"oscillating: in the last {stall_window} iterations the residual swung between {lo:.3e} and "
                          f"{hi:.3e}, its best {best:.3e} did not improve by 1 %, and the kinetic energy did not decay "
                          f"(peaks {ke_first:.3e} then {ke_last:.3e} J): add damping")
            else:
                reason = f"stalled: best residual {best:.3e} not improved by 1 % in {stall_window} iterations"
            status = 3
            break
        if len(swing) > 4 * (stall_window // max(chunk, 1) + 2):
            del swing[: len(swing) // 2]
        if it >= max_iterations:
            reason = f"iteration cap {int(max_iterations)} reached"
            status = 4
            break
        if want_bar and bar is None and now > progress_after:
            from tqdm import tqdm
            bar = tqdm(total=int(max_iterations), desc="relax", unit="it", leave=False)
        if bar is not None:
            bar.n = it
            bar.set_postfix(residual=f"{rel:.2e}", refresh=False)
            bar.refresh()
        if callback is not None and callback(it, x.reshape(-1, 3).copy(), rel):
            reason = "stopped by callback"
            status = 5
            break
    if bar is not None:
        bar.close()
    # final state: total forces, then the constraint reactions removed from them (in place: the result
    # arrays are the work arrays, so relax allocates little beyond its inputs; goal (f) of issue 3)
    drv.forces(x, f, *args)
    reactions = -f.reshape(-1, 3)                 # at held coordinates: minus the total force
    pressure = None
    if "slide" in feats:
        from .kernels.constraints import slide_project_forces
        slide_project_forces(x, args.kn, args.kt, args.kp, args.kr, f)
    if "volume" in feats:
        from .kernels.constraints import volume_project_forces
        pressure = float(volume_project_forces(x, args.vi, args.vj, args.vk, im, args.g, f))
    held = net.fixed
    residuals = f.reshape(-1, 3)
    if "slide" in feats or "volume" in feats:   # free coordinates: the constraint force -(f_total - f)
        np.add(reactions, residuals, out=reactions, where=~held)
    else:
        reactions[~held] = 0.0
    residuals[held] = 0.0
    X = x.reshape(-1, 3)
    bar_f = bar_L = None
    if len(net.bars):
        bar_L = np.linalg.norm(X[net.bars[:, 1]] - X[net.bars[:, 0]], axis=1)
        bar_f = args.tb + net.bar_stiffness * (bar_L - net.bar_length)
    L = np.zeros(len(net.springs))
    if net.springs.size:
        from .kernels.springs import spring_lengths
        spring_lengths(x, args.si, args.sj, L)
    finite = bool(np.all(np.isfinite(x)))
    np.nan_to_num(residuals, copy=False, nan=np.inf)
    np.nan_to_num(reactions, copy=False, nan=np.inf)
    rnorm = np.sqrt(np.einsum("ij,ij->i", residuals, residuals))
    res_final = float(rnorm.max()) if n else 0.0
    fref = max(drv.max_member_force(x, *args), np.finfo(float).tiny)
    converged = status == 1 and finite
    if not finite:
        X = net.nodes.copy()  # never hand back NaN: the input geometry, with converged=False
    worst_node = int(np.argmax(rnorm)) if n and np.isfinite(res_final) else int(worst)
    del x_good
    return Result(nodes=X, residuals=residuals, reactions=reactions,
                  spring_forces=net.q * L, spring_lengths=L, triangle_stress=args.T.copy(), converged=bool(converged),
                  reason=reason, iterations=it, seconds=time.perf_counter() - t0,
                  residual=res_final / fref if np.isfinite(res_final) else float("inf"), reference_force=float(fref),
                  worst_node=worst_node, resets=int(resets), features=feats,
                  history={k: np.concatenate(vv) if vv else np.zeros(0) for k, vv in H.items()}, pressure=pressure,
                  bar_forces=bar_f, bar_lengths=bar_L)
