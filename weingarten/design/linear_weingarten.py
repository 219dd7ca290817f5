"""Linear Weingarten form-finding by optimisation (Appendix D).

Appendix D: triangles of isotropic stress T (N/m), folds of tension coefficient S (N) and a pressure
p (N/m^2) are in equilibrium on a surface with 2TH + 2SK + p = 0, and "the practicalities of linear
Weingarten form-finding" are left "for further research".  The fold-element relaxation (scenes
``weingarten-patch``, ``weingarten-sphere``) is one way; this module is the other: the shape that
minimises the residual of the relation itself.

Each free node i moves along a fixed unit direction d_i (the vertical over a plan, the radius of a
sphere): x_i = x0_i + s_i d_i, so the shape has one unknown per node and no tangential gauge.  At
each free node a quadric h = a u + b v + (A u^2 + 2 B u v + C v^2)/2 is fitted by least squares to
its stencil (its 1-ring; its 2-ring where the 1-ring has fewer than 5 other nodes) in the frame (t1,
t2, d_i), the node's own offset held at 0, as :func:`weingarten.measure.curvature_fit` does with d_i
for the normal; then (Monge patch, normal along +d_i)

    H = ((1 + b^2) A - 2 a b B + (1 + a^2) C) / (2 W^3),
    K = (A C - B^2) / W^4,   W^2 = 1 + a^2 + b^2,

and the residual r_i = 2T H_i + 2S K_i + p (the generated ``lw_residual``).  The residuals (and, at
a prescribed enclosed volume V0, (V - V0)/V0 with p an unknown) are driven to zero by Newton's
method (the system is square: one residual per unknown) with a backtracking line search on their sum
of squares (Levenberg-Marquardt's step where J is exactly singular), the steps by sparse LU.  The
Jacobian is exact: the complex step over each node's stencil (the fit's normal equations are solved
without conjugation, so the step is analytic).  The fitted H and K are second-order accurate where a
node's stencil is symmetric to O(h) (a lattice, or its smooth image), first-order where it is not (a
mesh's seams); the shapes of the tests converge at the observed order 2.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sps

from weingarten.elements.volume import volume_gradient_ref, volume_ref
from weingarten.measure import _rings

__all__ = ["LWResult", "LWSystem", "lw_stencils", "lw_residuals", "lw_form_find"]

_STEP = 1e-30  # the complex step (m): f(x + i h) = f(x) + i h f'(x) + O(h^2), no cancellation


@dataclass
class LWResult:
    """The shape of a linear Weingarten form-finding.

    nodes (n, 3) m; residual (n,) 2TH + 2SK + p (N/m^2) at the free nodes, NaN at the held ones;
    pressure p (N/m^2, the multiplier of the volume when the volume is prescribed); volume (m^3,
    closed surfaces); iterations (Newton steps), seconds, history (max |residual| after each step,
    N/m^2) and how it stopped."""

    nodes: np.ndarray
    residual: np.ndarray
    pressure: float
    volume: float | None
    iterations: int
    seconds: float
    message: str
    history: list = field(default_factory=list)

    @property
    def max_residual(self) -> float:
        return float(np.nanmax(np.abs(self.residual)))


def lw_stencils(tris, n, free):
    """Per free node: its stencil (the node first, then its 1-ring; its 2-ring where the 1-ring has
    fewer than 5 other nodes), padded with repeats of the node, and the weights (1, 0 on the
    padding)."""
    tris = np.asarray(tris, np.int64)
    R1 = _rings(tris, n, 1)
    R2 = _rings(tris, n, 2)
    rows = []
    for i in np.flatnonzero(free):
        nb = R1.indices[R1.indptr[i] : R1.indptr[i + 1]]
        nb = nb[nb != i]
        if len(nb) < 5:
            nb = R2.indices[R2.indptr[i] : R2.indptr[i + 1]]
            nb = nb[nb != i]
        if len(nb) < 5:
            raise ValueError(
                f"lw_form_find: free node {i} has {len(nb)} "
                f"nodes in its 2-ring; the quadric fit needs 5"
            )
        rows.append(np.r_[i, np.sort(nb)])
    m = max(len(r) for r in rows)
    st = np.array([np.r_[r, np.full(m - len(r), r[0])] for r in rows], np.int64)
    w = np.array([np.r_[np.ones(len(r)), np.zeros(m - len(r))] for r in rows])
    return st, w


def _frames(d):
    ref = np.where((np.abs(d[:, 0]) < 0.9)[:, None], [1.0, 0, 0], [0, 1.0, 0])
    t1 = np.cross(d, ref)
    t1 /= np.linalg.norm(t1, axis=1)[:, None]
    return t1, np.cross(d, t1)


def _design(Xg, w, t1, t2, scale):
    """(M (N, m, 5), D (N, m, 3)): the weighted least-squares design matrix of the quadric over each
    stencil's plane (u, v scaled by ``scale``) and the stencil's offsets from its node."""
    D = Xg - Xg[:, :1]
    u = np.einsum("nmk,nk->nm", D, t1) / scale[:, None]
    v = np.einsum("nmk,nk->nm", D, t2) / scale[:, None]
    return np.stack([u, v, 0.5 * u * u, u * v, 0.5 * v * v], 2) * w[:, :, None], D


def _fit_HK(Xg, w, d, t1, t2, scale):
    """H, K of the quadric fitted to the gathered stencils Xg (N, m, 3) (real or complex) in the
    frames."""
    M, D = _design(Xg, w, t1, t2, scale)
    h = np.einsum("nmk,nk->nm", D, d)
    Mt = M.transpose(0, 2, 1)
    c = np.linalg.solve(Mt @ M, Mt @ (h * w)[:, :, None])[:, :, 0]
    a, b = c[:, 0] / scale, c[:, 1] / scale
    A, B, C = (c[:, k] / scale**2 for k in (2, 3, 4))
    W2 = 1 + a * a + b * b
    H = ((1 + b * b) * A - 2 * a * b * B + (1 + a * a) * C) / (2 * W2**1.5)
    K = (A * C - B * B) / (W2 * W2)
    return H, K


def _check_fits(X, st, w, t1, t2, scale, fi):
    """ValueError naming the first free node whose quadric fit is singular (its stencil's nodes on
    two lines, say)."""
    M, _ = _design(X[st], w, t1, t2, scale)
    sv = np.linalg.svd(M.transpose(0, 2, 1) @ M, compute_uv=False)
    bad = np.flatnonzero(~(sv[:, -1] > 1e-10 * sv[:, 0]))
    if len(bad):
        raise ValueError(
            f"lw_form_find: the quadric fit at free node {fi[bad[0]]} is singular (its stencil of "
            f"{int(w[bad[0]].sum())} nodes does not determine a quadric over its plane: nodes on "
            f"two lines, or the direction of motion in the surface's plane)"
        )


def lw_residuals(X, tris, free, directions, T, S, p, stencil=None):
    """r_i = 2T H_i + 2S K_i + p (N/m^2) at the free nodes (in order; ``free`` a mask or indices), H
    and K from the quadric fits in the frames of the (normalised) directions.  Real positions (the
    Jacobian's complex step goes through :class:`LWSystem`)."""
    X = np.asarray(X, float)
    fr = np.asarray(free)
    if fr.dtype != bool:
        mask = np.zeros(len(X), bool)
        mask[fr.astype(np.int64)] = True
        fr = mask
    free = fr
    st, w = lw_stencils(tris, len(X), free) if stencil is None else stencil
    d = np.asarray(directions, float)[free]
    d = d / np.linalg.norm(d, axis=1)[:, None]
    t1, t2 = _frames(d)
    scale = _scale(X, st, w, t1, t2)
    H, K = _fit_HK(X[st], w, d, t1, t2, scale)
    return 2 * T * H + 2 * S * K + p


def _scale(X, st, w, t1, t2):
    """Each stencil's rms distance from its node over the plane (m): the fit's unit of length."""
    M, _ = _design(X[st], w, t1, t2, np.ones(len(st)))
    u, v = M[:, :, 0], M[:, :, 1]
    return np.sqrt((u * u + v * v).sum(axis=1) / w[:, 1:].sum(axis=1))


class LWSystem:
    """The residuals of :func:`lw_form_find` as functions of the unknowns z (the free nodes' offsets
    s along their directions, m, then p at a prescribed volume), scaled by ``ref`` (N/m^2):
    :meth:`residual` and its exact sparse :meth:`jacobian` (complex step).  Built (and its input
    checked) by :func:`lw_form_find`."""

    def __init__(self, nodes, triangles, fixed, T, S, p, directions=None, volume=None):
        X0 = np.array(nodes, float)
        n = len(X0)
        if X0.ndim != 2 or X0.shape[1] != 3:
            raise ValueError(f"lw_form_find: nodes must be (n, 3), got {X0.shape}")
        bad = np.flatnonzero(~np.isfinite(X0).all(axis=1))
        if len(bad):
            raise ValueError(
                f"lw_form_find: node {bad[0]} has a non-finite coordinate {X0[bad[0]]}"
            )
        for name, val in (("T", T), ("S", S), ("p", p)):
            if not np.isfinite(val):
                raise ValueError(f"lw_form_find: {name} = {val} is not finite")
        tris = np.asarray(triangles, np.int64)
        if (
            tris.ndim != 2
            or tris.shape[1] != 3
            or (len(tris) and (tris.min() < 0 or tris.max() >= n))
        ):
            raise ValueError(f"lw_form_find: triangles must be (t, 3) indices of the {n} nodes")
        mask = np.zeros(n, bool)
        fx = np.asarray(fixed)
        if fx.dtype == bool:
            if fx.shape != (n,):
                raise ValueError(
                    f"lw_form_find: the fixed mask has shape {fx.shape}, the net {n} nodes"
                )
            mask[:] = fx
        else:
            mask[fx.astype(np.int64)] = True
        free = ~mask
        if not free.any():
            raise ValueError("lw_form_find: every node is held; nothing to find")
        if volume is None and not mask.any():
            raise ValueError("lw_form_find: a surface with no held node needs a prescribed volume")
        if volume is not None and not volume > 0:
            raise ValueError(f"lw_form_find: the prescribed volume {volume} must be positive")
        dirs = (
            np.tile([0.0, 0.0, 1.0], (n, 1)) if directions is None else np.array(directions, float)
        )
        if dirs.shape != (n, 3):
            raise ValueError(
                f"lw_form_find: directions must be (n, 3) = ({n}, 3), got {dirs.shape}"
            )
        nd = np.linalg.norm(dirs, axis=1)
        if np.any(~(nd[free] > 0)):
            i = np.flatnonzero(free & ~(nd > 0))[0]
            raise ValueError(
                f"lw_form_find: free node {i} has a zero or non-finite direction {dirs[i]}"
            )
        dirs[free] /= nd[free, None]
        self.X0, self.tris, self.free, self.dirs = X0, tris, free, dirs
        self.T, self.S, self.p, self.volume = float(T), float(S), float(p), volume
        self.st, self.w = lw_stencils(tris, n, free)
        self.fi = np.flatnonzero(free)
        self.col = -np.ones(n, np.int64)
        self.col[self.fi] = np.arange(len(self.fi))
        self.d = dirs[self.fi]
        self.t1, self.t2 = _frames(self.d)
        self.scale = _scale(X0, self.st, self.w, self.t1, self.t2)
        self.nf = len(self.fi)
        _check_fits(X0, self.st, self.w, self.t1, self.t2, self.scale, self.fi)
        self.closed = volume is not None
        size = float(np.ptp(X0, axis=0).max())
        # the residuals' scale: |p| counts where p is given, not where it is the volume's unknown
        # (its start)
        self.ref = (0.0 if volume is not None else abs(p)) + abs(T) / size + abs(S) / size**2
        if not self.ref > 0:
            raise ValueError(
                "lw_form_find: T = S = 0"
                + ("" if volume is not None else " and p = 0")
                + ": nothing determines the surface"
            )
        self.z0 = np.r_[np.zeros(self.nf), [p] if self.closed else []]

    def shape(self, z):
        X = self.X0.copy()
        X[self.fi] += z[: self.nf, None] * self.d
        return X

    def curvatures(self, z):
        """(H, K) at the free nodes (1/m, 1/m^2)."""
        return _fit_HK(self.shape(z)[self.st], self.w, self.d, self.t1, self.t2, self.scale)

    def pressure(self, z) -> float:
        return float(z[self.nf]) if self.closed else self.p

    def residual(self, z):
        X = self.shape(z)
        H, K = _fit_HK(X[self.st], self.w, self.d, self.t1, self.t2, self.scale)
        r = (2 * self.T * H + 2 * self.S * K + self.pressure(z)) / self.ref
        if not self.closed:
            return r
        return np.r_[r, (volume_ref(X, self.tris) - self.volume) / self.volume]

    def jacobian(self, z) -> sps.csr_matrix:
        st, w, nf = self.st, self.w, self.nf
        X = self.shape(z)
        Xg = X[st].astype(complex)
        rows, cols, vals = [], [], []
        for k in range(st.shape[1]):
            use = (w[:, k] > 0) & self.free[st[:, k]]
            if not use.any():
                continue
            Xk = Xg.copy()
            Xk[:, k] += 1j * _STEP * self.dirs[st[:, k]]
            H, K = _fit_HK(Xk, w, self.d, self.t1, self.t2, self.scale)
            dr = (2 * self.T * H.imag + 2 * self.S * K.imag) / _STEP / self.ref
            rows.append(np.flatnonzero(use))
            cols.append(self.col[st[use, k]])
            vals.append(dr[use])
        rows, cols, vals = np.concatenate(rows), np.concatenate(cols), np.concatenate(vals)
        J = sps.csr_matrix((vals, (rows, cols)), shape=(nf, nf))
        if not self.closed:
            return J
        Jp = sps.csr_matrix(np.ones((nf, 1)) / self.ref)
        gv = (
            np.einsum("ij,ij->i", volume_gradient_ref(X, self.tris)[self.fi], self.d) / self.volume
        )[None, :]
        return sps.vstack([sps.hstack([J, Jp]), sps.csr_matrix(np.c_[gv, 0.0])]).tocsr()


def lw_form_find(
    nodes,
    triangles,
    fixed,
    T: float,
    S: float,
    p: float = 0.0,
    directions=None,
    volume: float | None = None,
    tol: float = 1e-10,
    max_iterations: int = 100,
) -> LWResult:
    """The surface through the held nodes with 2TH + 2SK + p = 0 at every free node, by least
    squares.

    nodes (n, 3) m: the start (the free nodes move along ``directions`` from there); triangles (t,
    3); fixed: bool mask (n,) or indices of the held nodes; T (N/m), S (N), p (N/m^2): Appendix D's
    stress, fold tension coefficient and pressure; directions (n, 3): each free node's direction of
    motion (default +z: the surface a graph over its plan; H is signed with the normal along it);
    volume (m^3): a prescribed enclosed volume (a closed, outward-oriented surface), p then being
    found as its multiplier (the ``p`` given is the start). Stops when the largest |residual| is at
    most ``tol`` relative to |p| + |T| / L + |S| / L^2 (L the net's largest extent; |p| left out
    where p is the volume's unknown; the volume's gap relative to V0); raises RuntimeError with the
    evaluations, the residual and the worst node when it does not."""
    import time

    from scipy.sparse.linalg import splu

    sysm = LWSystem(nodes, triangles, fixed, T, S, p, directions, volume)
    nf, ref = sysm.nf, sysm.ref
    history = []
    z = sysm.z0.copy()
    t0 = time.perf_counter()
    r = sysm.residual(z)
    phi = float(r @ r)
    its, message = 0, "iteration cap"
    while its < max_iterations:
        if np.abs(r).max() <= tol:
            message = "converged"
            break
        J = sysm.jacobian(z)
        its += 1
        try:  # square: Newton's step
            step = -splu(J.tocsc()).solve(r)
        except (
            RuntimeError
        ):  # exactly singular: Levenberg-Marquardt's step, damped at rounding level
            JT = J.T.tocsc()
            N = (JT @ J).tocsc()
            N = N + sps.diags(1e-12 * N.diagonal().max() * np.ones(N.shape[0]), format="csc")
            step = -splu(N).solve(JT @ r)
        t = 1.0
        while True:  # backtracking on the sum of squares (Newton's step: a descent direction)
            z_new = z + t * step
            try:
                r_new = sysm.residual(z_new)
                phi_new = float(r_new @ r_new)
            except np.linalg.LinAlgError:  # a stencil folded flat by too long a step: shorten it
                phi_new = np.inf
            if not np.isfinite(phi_new):
                phi_new = np.inf
            if phi_new <= (1 - 1e-4 * t) * phi or t < 1e-6:
                break
            t *= 0.5
        if not phi_new < phi:
            message = f"stalled (no decrease along the Newton step at iteration {its})"
            break
        z, r, phi = z_new, r_new, phi_new
        history.append(float(np.abs(r[:nf]).max()) * ref)
    if message == "iteration cap" and np.abs(r).max() <= tol:  # the last step converged
        message = "converged"
    seconds = time.perf_counter() - t0
    X = sysm.shape(z)
    pp = sysm.pressure(z)
    res = np.full(len(X), np.nan)
    res[sysm.fi] = r[:nf] * ref
    worst = int(sysm.fi[np.argmax(np.abs(res[sysm.fi]))])
    vol = volume_ref(X, sysm.tris) if sysm.closed else None
    out = LWResult(X, res, pp, vol, its, seconds, message, history)
    gap = abs(vol - volume) / volume if sysm.closed else 0.0
    if not (out.max_residual <= tol * ref) or gap > tol:
        raise RuntimeError(
            f"lw_form_find: not converged after {its} Newton iterations: max |2TH + 2SK + p| = "
            f"{out.max_residual:.3g} N/m^2 at node {worst} (tolerance {tol * ref:.3g}), volume "
            f"gap {gap:.3g}; {message}"
        )
    return out
