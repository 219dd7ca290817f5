"""The Newton reference: equilibrium by Newton's method with a sparse Jacobian.

Independent of the numba solver: residuals come from the numpy reference kernels
(``spring_forces_ref``, ``triangle_forces_ref``).  The Jacobian is exact for the springs
(-q-weighted Laplacian in each coordinate) and, for the triangle terms, central differences
grouped by a distance-2 colouring of the nodes (nodes that share no triangle neighbourhood are
perturbed together), so one Jacobian costs about 6 x (number of colours) force evaluations.
Each Newton step is a sparse LU solve of (-J + lam I) dx = f followed by a backtracking line
search on the 2-norm of the residual; lam = 0 unless that step fails (then lam grows from 1e-10 of the
largest diagonal entry), which regularises the zero-stiffness in-plane mechanisms of soap films.  Used as the reference for nonlinear nets and in the reports.
"""
from __future__ import annotations

import time

import numpy as np
import scipy.sparse as sps
from scipy.sparse.linalg import splu

from .direct import laplacian
from .kernels.springs import spring_forces_ref
from .kernels.triangles import triangle_forces_ref
from .net import Net
from .solve import Result


def _tri_stress(net: Net, X):
    if net.stress_law.kind == "own-weight":
        zc = X[net.triangles, 2].mean(axis=1)
        return net.stress_law.T0 + net.stress_law.w * (zc - net.stress_law.z0)
    return net.triangle_stress


def _tri_pressure(net: Net, X):
    if net.pressure_law.kind == "hydrostatic":
        zc = X[net.triangles, 2].mean(axis=1)
        return net.pressure_law.p0 + net.pressure_law.gamma * (zc - net.pressure_law.z0)
    return net.triangle_pressure


def forces_ref(net: Net, X) -> np.ndarray:
    """Total nodal force (n, 3) N at positions X, from the numpy reference kernels."""
    f = net.loads.copy()
    if len(net.springs):
        f += spring_forces_ref(X, net.springs, net.q)
    if len(net.triangles):
        f += triangle_forces_ref(X, net.triangles, _tri_stress(net, X), net.triangle_weight, _tri_pressure(net, X))
    if len(net.folds):
        from .kernels.folds import fold_forces_ref
        f += fold_forces_ref(X, net.folds, net.fold_S)
    return f


def _colouring(net: Net):
    """Greedy distance-2 colouring of the triangle graph's nodes (colour per node)."""
    n = net.n_nodes
    groups = [net.triangles] if len(net.triangles) else []
    if len(net.folds):
        groups.append(net.folds)
    rows = np.concatenate([g[:, a] for g in groups for a in range(g.shape[1]) for b in range(g.shape[1])])
    cols = np.concatenate([g[:, b] for g in groups for a in range(g.shape[1]) for b in range(g.shape[1])])
    A = sps.csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(n, n))
    A = ((A + sps.identity(n)) != 0).astype(np.int8)
    A2 = (A @ A).tocsr()
    colour = -np.ones(n, dtype=np.int64)
    for i in range(n):
        used = set(colour[A2.indices[A2.indptr[i]:A2.indptr[i + 1]]].tolist())
        c = 0
        while c in used:
            c += 1
        colour[i] = c
    return colour, A


def jacobian(net: Net, X, h=None) -> sps.csr_matrix:
    """d f / d x (3n x 3n, sparse) at X."""
    n = net.n_nodes
    J = sps.csr_matrix((3 * n, 3 * n))
    if len(net.springs):
        J = J - sps.kron(laplacian(net), sps.identity(3), format="csr")
    if len(net.triangles) or len(net.folds):
        colour, A = _colouring(net)
        h = h or 1e-6 * max(np.ptp(X, axis=0).max(), 1e-300)
        tri_only = Net(nodes=X, triangles=net.triangles, triangle_stress=net.triangle_stress,
                       triangle_weight=net.triangle_weight, triangle_pressure=net.triangle_pressure,
                       stress_law=net.stress_law, pressure_law=net.pressure_law, folds=net.folds, fold_S=net.fold_S)
        rows, cols, vals = [], [], []
        Acsr = A.tocsr()
        for c in range(colour.max() + 1):
            members = np.flatnonzero(colour == c)
            for d in range(3):
                Xp, Xm = X.copy(), X.copy()
                Xp[members, d] += h
                Xm[members, d] -= h
                df = (forces_ref(tri_only, Xp) - forces_ref(tri_only, Xm)) / (2 * h)
                for b in members:
                    nb = Acsr.indices[Acsr.indptr[b]:Acsr.indptr[b + 1]]
                    for e in range(3):
                        rows.append(3 * nb + e)
                        cols.append(np.full(len(nb), 3 * b + d))
                        vals.append(df[nb, e])
        J = J + sps.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(3 * n, 3 * n))
    return J.tocsr()


def newton(net: Net, tol: float = 1e-12, max_iterations: int = 60, x0=None, load_steps: int = 1) -> Result:
    """Newton's method to max residual <= tol x largest member force. Returns a :class:`Result`.

    load_steps > 1 ramps pressure, weight and nodal loads up in equal increments (each increment
    solved by Newton from the previous one): a continuation for starts far from equilibrium."""
    if load_steps > 1:
        import copy
        X = None if x0 is None else np.asarray(x0, float)
        for k in range(1, load_steps):
            part = copy.deepcopy(net)
            s = k / load_steps
            part.triangle_pressure = net.triangle_pressure * s
            part.triangle_weight = net.triangle_weight * s
            part.loads = net.loads * s
            r = newton(part, tol=max(tol, 1e-8), max_iterations=max_iterations, x0=X)
            if not r.converged:
                return r
            X = r.nodes
        return newton(net, tol=tol, max_iterations=max_iterations, x0=X)
    net.validate()
    t0 = time.perf_counter()
    X = (net.nodes if x0 is None else np.asarray(x0, float)).copy()
    free = ~net.fixed.reshape(-1)
    F = np.flatnonzero(free)

    def fref_of(X):
        out = np.abs(net.loads).max() if net.loads.size else 0.0
        if len(net.springs):
            out = max(out, (net.q * np.linalg.norm(X[net.springs[:, 1]] - X[net.springs[:, 0]], axis=1)).max())
        if len(net.triangles):
            t = net.triangles
            L = np.stack([np.linalg.norm(X[t[:, (m + 1) % 3]] - X[t[:, m]], axis=1) for m in range(3)], 1).max(1)
            A = 0.5 * np.linalg.norm(np.cross(X[t[:, 1]] - X[t[:, 0]], X[t[:, 2]] - X[t[:, 0]]), axis=1)
            out = max(out, (np.abs(_tri_stress(net, X)) * L / 2).max(), (np.abs(net.triangle_weight) * A / 3).max(),
                      (np.abs(net.triangle_pressure) * A / 3).max())
        if len(net.folds):
            from .kernels.folds import fold_angle_ref
            out = max(out, np.abs(net.fold_S * fold_angle_ref(X, net.folds)).max())
        return max(out, np.finfo(float).tiny)

    def resid(X):
        r = forces_ref(net, X).reshape(-1)
        return np.where(free, r, 0.0)

    r = resid(X)
    it, reason, ok = 0, "iteration cap", False
    hist = {"iteration": [], "residual": [], "time": []}
    for it in range(1, max_iterations + 1):
        nr = np.abs(r).max() / fref_of(X)
        hist["iteration"].append(it - 1)
        hist["residual"].append(nr)
        hist["time"].append(time.perf_counter() - t0)
        if nr <= tol:
            ok, reason = True, "converged"
            it -= 1
            break
        J = jacobian(net, X)[F][:, F].tocsc()
        # regularised step (-J + lam I) dx = r: lam = 0 first; raised when the step does not reduce the
        # residual (soap films have near-zero-stiffness in-plane mechanisms that make J singular)
        diag = max(np.abs(J.diagonal()).max(), np.finfo(float).tiny)
        best = None
        for lam in (0.0, 1e-10, 1e-8, 1e-6, 1e-4, 1e-2, 1.0):
            try:
                A = (-J + lam * diag * sps.identity(len(F), format="csc")).tocsc()
                dx = splu(A).solve(r[F])
            except RuntimeError:          # exactly singular
                continue
            if not np.all(np.isfinite(dx)):
                continue
            step = 1.0
            for _ in range(20):
                Xt = X.copy().reshape(-1)
                Xt[F] += step * dx
                Xt = Xt.reshape(-1, 3)
                rt = resid(Xt)
                if np.all(np.isfinite(rt)) and np.linalg.norm(rt) < np.linalg.norm(r):
                    best = (Xt, rt)
                    break
                step *= 0.5
            if best is not None:
                break
        if best is None:
            reason = "line search failed: no step reduces the residual"
            break
        X, r = best
    f = forces_ref(net, X)
    residuals = np.where(net.fixed, 0.0, f)
    L = np.linalg.norm(X[net.springs[:, 1]] - X[net.springs[:, 0]], axis=1) if len(net.springs) else np.zeros(0)
    fr = fref_of(X)
    res = float(np.sqrt((residuals ** 2).sum(1)).max())
    return Result(nodes=X, residuals=residuals, reactions=np.where(net.fixed, -f, 0.0), spring_forces=net.q * L,
                  spring_lengths=L, triangle_stress=np.asarray(_tri_stress(net, X), float).copy(), converged=ok,
                  reason=reason, iterations=it, seconds=time.perf_counter() - t0, residual=res / fr,
                  reference_force=fr, worst_node=int(np.argmax(np.sqrt((residuals ** 2).sum(1)))), resets=0,
                  features=net.features, history={k: np.asarray(v) for k, v in hist.items()})
