"""Proved existence, uniqueness and stability of a constrained net's equilibrium (bars, volumes).

The problem is :mod:`weingarten.proofs.equilibrium`'s (the free coordinates x(y) = X + s + T y,
film nodes along their normals, plane slides in their planes) with constraints c(x) = 0 held by
multipliers mu: bars (c = L - L0, mu the negated tension) and enclosed volumes (c = V - V0, mu the
pressure).  Its KKT equations, in y and the scaled multipliers nu (mu = D nu, D = diag(d) scaling
each constraint's gradient row to the stiffness)::

    F(y, nu) = [ T^T (f(x) + grad c(x)^T D nu) ;  D c(x) ] = 0,

with the Jacobian J = [[T^T (df/dx + sum mu_k d^2 c_k/dx^2) T, B^T], [B, 0]], B = D grad c T.
The proof is the Newton-Kantorovich argument of the unconstrained one, in the joint unknowns
z = (y, nu):

1. A = -J at z0 = (0, nu0) in floating point (nu0 the least-squares multipliers), and a proved
   lower bound sigma on its smallest singular value: Rump's Cholesky test on A^T A, its rounding
   bounded (A is symmetric indefinite where the forces have a potential);
2. the Newton step delta = A^-1 F(z0), and about z0 + delta the Jacobian enclosed over the ball
   ||z - z0 - delta|| <= rho in ball arithmetic (the forces' and the constraints' first and second
   derivatives, multipliers within rho too), so that ||J(z) + A||_2 <= kappa sigma;
3. with kappa < 1 and eta + kappa rho <= rho (eta >= ||A^-1 F(z0 + delta)||), exactly one KKT point
   lies in the ball, none other within ``unique_within``;
4. stable: for r > 0, K + r B^T B positive definite (K the Lagrangian's reduced Hessian) makes w^T K
   w > 0 for every w with B w = 0: the second-order sufficient condition of a strict local minimum
   of the energy on the constraints.  It is proved at the KKT point from the floating-point
   K~ + r B~^T B~ (Rump's test) less the deviations of K and B over the ball.

Where the constraints' gradients are dependent at the state (redundant constraints: a taut straight
row of bars between held nodes, whose self-stress is statically indeterminate), no KKT point is
isolated (the multipliers are not determined): nothing is proved, and the reason says so.

Examples
--------
A node hanging from two bars of fixed length under a load, its KKT point proved:

>>> import numpy as np
>>> import weingarten as wg
>>> from weingarten.proofs.kkt import prove_constrained
>>> X = [[0.0, 0, 0], [2.0, 0, 0], [1.0, 0, -0.749]]
>>> net = wg.Net(X, bars=[[0, 2], [1, 2]], bar_length=1.25).fix([0, 1])
>>> net.loads[2] = [0.0, 0.0, -1.0]
>>> p = prove_constrained(net, net.nodes)
>>> bool(0.001 <= p.error_2 < 0.00101), p.stable  # the exact node: z = -0.75 m
(True, True)
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sps

from weingarten.elements.bars import Bars
from weingarten.elements.volume import Volume
from weingarten.net import Net
from weingarten.proofs.equilibrium import (
    RADIUS_STEPS,
    UNIQUE_GROWTH,
    UNIQUE_STEPS,
    EquilibriumProof,
    _assemble,
    _enclose,
    _entries,
    _factor,
    _lambda_low,
    _norm2_upper,
    _skew,
    reduction,
    why_not_proved,
)
from weingarten.rounding import (
    ETA,
    Ball,
    U,
    ball_cross,
    ball_dot,
    ball_scatter,
    down,
    gamma,
    norm2_up,
    up,
)
from weingarten.system import forces_ref, jacobian

THEOREM = (
    "proved: a unique KKT point (equilibrium and multipliers; film nodes along their normals) "
    "within the bound, by Newton-Kantorovich in the joint unknowns (the KKT matrix's proved "
    "smallest singular value and its ball-arithmetic enclosure over the ball); stable: "
    "K + r B^T B proved positive definite on the ball (the second-order sufficient condition on "
    "the constraints' tangent space)"
)

#: the penalties tried for the stability proof: r = these / the stiffness's scale
PENALTIES = (1.0, 10.0, 100.0, 1e3, 1e4)
#: the constraints' gradients count as dependent below this relative smallest singular value
DEPENDENT = 1e-10


def constraint_groups(net: Net) -> list:
    """Return the net's groups the KKT proof holds by multipliers (bars and enclosed volumes).

    Parameters
    ----------
    net : weingarten.Net
        The net.

    Returns
    -------
    list
        Its active Bars and Volume groups, in the net's order.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.proofs.kkt import constraint_groups
    >>> net = wg.Net([[0, 0, 0], [1, 0, 0]], bars=[[0, 1]], bar_length=1.0)
    >>> [g.NAME for g in constraint_groups(net)]
    ['bars']
    """
    return [g for g in net.active_groups() if isinstance(g, (Bars, Volume))]


def _bars(Xb: Ball, bars, L0, mu: Ball):
    """Return the bars' c = L - L0, their gradient entries and mu-weighted Hessian entries."""
    i, j = bars[:, 0], bars[:, 1]
    e = Xb[j] - Xb[i]
    L = ball_dot(e, e).sqrt()
    u = e / L[:, None]
    k = len(bars)
    rows = np.repeat(np.arange(k), 6)
    cols = np.concatenate([3 * i[:, None] + np.arange(3), 3 * j[:, None] + np.arange(3)], 1)
    grad = Ball(np.concatenate([-u.mid, u.mid], 1).ravel(), np.concatenate([u.rad] * 2, 1).ravel())
    P = Ball(np.broadcast_to(np.eye(3), (k, 3, 3))) - u[:, :, None] * u[:, None, :]
    S = P * (mu / L)[:, None, None]  # mu d^2 L: (I - u u^T) / L at (i, i), (j, j); - at (i, j)
    hess = _entries([(i, i, S), (j, j, S), (i, j, -S), (j, i, -S)])
    return L - Ball(L0), (rows, cols.ravel(), grad), hess


def _volume(Xb: Ball, tris, V0, mu: Ball):
    """Return c = V - V0 of an enclosed volume, its gradient entries and mu-weighted Hessian.

    V = sum x_a . (x_b x x_c) / 6; grad_a V = (x_b x x_c) / 6 for each cyclic (a, b, c), and
    d grad_a / d x_b = -[x_c]_x / 6, d grad_a / d x_c = [x_b]_x / 6
    (:func:`~weingarten.elements.volume.volume_hessian_ref`).
    """
    n = Xb.shape[0]
    x = [Xb[tris[:, a]] for a in range(3)]
    V = ball_dot(x[0], ball_cross(x[1], x[2])).sum(axis=0) / 6.0
    cyc = ((0, 1, 2), (1, 2, 0), (2, 0, 1))
    g = [ball_cross(x[b], x[c]) / 6.0 for a, b, c in cyc]
    gn = ball_scatter(
        np.concatenate([tris[:, a] for a, _, _ in cyc]),
        Ball(np.concatenate([v.mid for v in g]), np.concatenate([v.rad for v in g])),
        n,
    )
    grad = Ball(gn.mid.reshape(-1), gn.rad.reshape(-1))
    rows, cols = np.zeros(3 * n, np.int64), np.arange(3 * n)
    blocks = []
    for a, b, c in cyc:
        blocks.append((tris[:, a], tris[:, b], _skew(x[c]) * (-mu / 6.0)))
        blocks.append((tris[:, a], tris[:, c], _skew(x[b]) * (mu / 6.0)))
    return (
        Ball(np.atleast_1d(V.mid), np.atleast_1d(V.rad)) - V0,
        (rows, cols, grad),
        _entries(blocks),
    )


def _enclose_constraints(groups, Xb: Ball, mu: Ball):
    """Return c (k,), the gradient (mid, rad) CSR (k, 3n) and the Hessian (mid, rad) (3n, 3n).

    Over the box Xb with the multipliers in the balls mu (k,), every rounding included.
    """
    n3 = 3 * Xb.shape[0]
    cs, g_rows, g_cols, g_vals, h_rows, h_cols, h_vals = [], [], [], [], [], [], []
    start = 0
    for grp in groups:
        if isinstance(grp, Bars):
            k = len(grp.bars)
            c, (r, cc, gv), ((hr, hc), hv) = _bars(
                Xb, grp.bars, grp.bar_length, mu[start : start + k]
            )
        else:
            k = 1
            c, (r, cc, gv), ((hr, hc), hv) = _volume(
                Xb, grp.volume_triangles, grp.volume_target, mu[start]
            )
        cs.append(c)
        g_rows.append(r + start)
        g_cols.append(cc)
        g_vals.append(gv)
        h_rows.append(hr)
        h_cols.append(hc)
        h_vals.append(hv)
        start += k

    def cat(balls):
        return Ball(np.concatenate([b.mid for b in balls]), np.concatenate([b.rad for b in balls]))

    G = _assemble(np.concatenate(g_rows), np.concatenate(g_cols), cat(g_vals), (start, n3))
    H = _assemble(np.concatenate(h_rows), np.concatenate(h_cols), cat(h_vals), (n3, n3))
    return cat(cs), G, H


def _transpose_times(Gm, Gr, mu: Ball) -> Ball:
    """Return G^T mu over G in (Gm +- Gr) and mu's balls, the products' rounding included."""
    absG = abs(Gm)
    kc = int(np.diff(sps.csc_matrix(Gm).indptr).max()) if Gm.nnz else 0
    mid = Gm.T @ mu.mid
    am = np.abs(mu.mid)
    rad = absG.T @ mu.rad + Gr.T @ (am + mu.rad) + gamma(kc + 1) * (absG.T @ am)
    return Ball(mid, up(rad * (1 + 4 * kc * U) + ETA))


def _note(why, text):
    if why is not None:
        why.append(text)


def prove_constrained(net: Net, X, why: list | None = None) -> EquilibriumProof | None:
    """Return a proved ball about X holding exactly one stable KKT point, or None.

    See the module docstring.  None where the net is outside the proof, where the constraints'
    gradients are dependent, where the KKT matrix's smallest singular value is not proved
    positive, or where no radius closes the argument; the reason is appended to ``why``.

    Parameters
    ----------
    net : weingarten.Net
        A net of the groups :func:`weingarten.proofs.equilibrium.prove_equilibrium` covers, with
        bars and enclosed volumes.
    X : array_like, shape (n, 3)
        The state (m).
    why : list, optional
        Where the reason a proof fails is appended.

    Returns
    -------
    EquilibriumProof or None
        The proof; its ``multipliers`` (the ball's centre: N for bars, N/m^2 for a volume's
        pressure; NaN for a constraint on held nodes alone, which is not part of the problem) and
        ``multiplier_error`` (their proved distance from the exact ones).

    Raises
    ------
    ValueError
        When X has not the net's shape or is not finite.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.proofs.kkt import prove_constrained
    >>> X = [[0.0, 0, 0], [2.0, 0, 0], [1.0, 0, -0.75]]
    >>> net = wg.Net(X, bars=[[0, 2], [1, 2]], bar_length=1.25).fix([0, 1])
    >>> net.loads[2] = [0.0, 0.0, -1.0]
    >>> p = prove_constrained(net, net.nodes)  # the exact state: tensions 5/6 N
    >>> bool(p.error_2 < 1e-13), [round(float(m), 12) for m in p.multipliers]
    (True, [-0.833333333333, -0.833333333333])
    """
    X = np.asarray(X, float)
    if X.shape != net.nodes.shape or not np.isfinite(X).all():
        raise ValueError(f"prove_constrained: X must be finite, of shape {net.nodes.shape}")
    reason = why_not_proved(net, X, constraints=True)
    if reason is not None:
        _note(why, reason)
        return None
    groups = constraint_groups(net)
    free = ~net.fixed.reshape(-1)
    if not free.any() or not groups:
        _note(why, "nothing free, or no constraint: the unconstrained proof applies")
        return None
    T, shift = reduction(net, X, free)
    absT = abs(T)
    Tcoo = T.tocoo()
    nfree, m = int(free.sum()), T.shape[1]
    f0 = forces_ref(net, X).reshape(-1)[free]
    Gf = sps.vstack([g.constraint_gradient(X) for g in groups]).tocsr()[:, free]
    B0 = (Gf @ T).tocsr()
    gnorm = np.sqrt(np.asarray(B0.multiply(B0).sum(axis=1)).ravel())
    # a constraint on held coordinates alone: no motion changes it, it is not part of the problem
    live = np.flatnonzero(gnorm > 0)
    k_all, k = len(gnorm), len(live)
    Gf, B0, gnorm = Gf[live], B0[live], gnorm[live]
    BBt = (B0 @ B0.T).toarray() if k <= 2000 else None
    if BBt is None:
        _note(why, f"{k} constraints: the KKT proof is dense in the constraints (at most 2000)")
        return None
    sv = np.linalg.eigvalsh(BBt)
    if not sv[0] > DEPENDENT**2 * sv[-1]:
        _note(
            why,
            "the constraints' gradients are dependent at the state (smallest singular value "
            f"{np.sqrt(max(sv[0], 0.0)):.2g} of {np.sqrt(sv[-1]):.2g}: redundant constraints, e.g. "
            "a taut straight row of bars between held nodes, whose self-stress is statically "
            "indeterminate); the multipliers are not determined, so no KKT point is isolated "
            "and no ball can be proved",
        )
        return None
    mu0 = np.zeros(k_all)
    mu0[live] = -np.linalg.solve(BBt, B0 @ (T.T @ f0))
    sizes = [len(g.constraint_values(X)) for g in groups]
    Hc = sps.csr_matrix((3 * net.n_nodes, 3 * net.n_nodes))
    start = 0
    for g, s in zip(groups, sizes):
        Hc = Hc + g.constraint_hessian(X, mu0[start : start + s])
        start += s
    Jt = (jacobian(net, X) + Hc)[free][:, free]
    Kf = (T.T @ (-Jt) @ T).tocsc()
    Ks = ((Kf + Kf.T) * 0.5).tocsc()
    kdiag = np.abs(Ks.diagonal())
    kscale = float(kdiag.mean()) if kdiag.any() else 1.0
    d = kscale / gnorm
    Bs = (sps.diags(d) @ B0).tocsr()
    nu0 = mu0[live] / d
    A = sps.bmat([[Kf, -Bs.T], [-Bs, None]], format="csc")
    # the floating-point A against the exact Jacobian's negation at z0: the products' rounding
    # (T's columns: a coordinate or a unit normal), the symmetrisation of K left to the caller
    dev_K = (absT.T @ abs(Jt) @ absT) * gamma(24)
    dev_B = (sps.diags(d) @ abs(Gf) @ absT) * gamma(8)
    nk = int(np.diff(A.indptr).max())
    M = (A.T @ A).tocsc()
    Ms = ((M + M.T) * 0.5).tocsc()
    M_dev = abs(A).T @ abs(A) * gamma(nk + 2) + abs(Ms - M) + abs(Ms) * (2 * U)
    mu_low, how = _lambda_low(Ms)
    mu_low = down(mu_low - _norm2_upper(M_dev)) if mu_low > 0 else mu_low
    if not mu_low > 0:
        _note(why, "the KKT matrix's smallest singular value was not proved positive")
        return None
    sigma = down(np.sqrt(mu_low))
    how = f"{how} (A^T A: sigma_min of the KKT matrix)"
    solve = _factor(A, symmetric=False)
    if solve is None:
        _note(why, "the KKT matrix is singular in floating point")
        return None

    def state(y, rho):
        prod = Ball(Tcoo.data) * Ball(y[Tcoo.col], rho)
        ty = ball_scatter(Tcoo.row, prod, nfree)
        xf = Ball(X.reshape(-1))[free] + shift + ty
        mid, rad = X.reshape(-1).copy(), np.zeros(X.size)
        mid[free], rad[free] = xf.mid, xf.rad
        return Ball(mid.reshape(-1, 3), rad.reshape(-1, 3))

    def split(z, rho):
        # the box of (x, mu) for ||z' - z|| <= rho: each unknown within rho of its centre
        mu = Ball(d) * Ball(z[m:], rho)
        mid, rad = np.zeros(k_all), np.zeros(k_all)
        mid[live], rad[live] = mu.mid, mu.rad
        return state(z[:m], rho), Ball(mid, rad)

    def residual(z) -> Ball:
        Xb, mu = split(z, 0.0)
        fb, _, _ = _enclose(net, Xb)
        c, (Gm, Gr), _ = _enclose_constraints(groups, Xb, mu)
        gmu = _transpose_times(Gm, Gr, mu)
        tot = Ball(fb.mid.reshape(-1), fb.rad.reshape(-1)) + gmu
        ff = tot[free]
        top = ball_scatter(Tcoo.col, Ball(Tcoo.data) * ff[Tcoo.row], m)
        bot = Ball(d) * c[live]
        return Ball(np.concatenate([top.mid, bot.mid]), np.concatenate([top.rad, bot.rad]))

    def deviations(z, rho):
        # (||J(z') + A|| over the ball, as the nonnegative blocks of K and B)
        Xb, mu = split(z, rho)
        _, Mf, Rf = _enclose(net, Xb)
        _, (Gm, Gr), (Hm, Hr) = _enclose_constraints(groups, Xb, mu)
        JM = (Mf + Hm)[free][:, free]
        JR = (Rf + Hr)[free][:, free]
        DK = (absT.T @ (JR + abs(JM - Jt)) @ absT) * up(1.0 + gamma(24)) + dev_K
        GmF, GrF = Gm.tocsr()[live][:, free], Gr.tocsr()[live][:, free]
        DB = (sps.diags(d) @ (GrF + abs(GmF - Gf)) @ absT) * up(1.0 + gamma(8)) + dev_B
        return DK.tocsr(), DB.tocsr()

    def kappa(rho, z):
        DK, DB = deviations(z, rho)
        D = sps.bmat([[DK, DB.T], [DB, None]], format="csr")
        return up(_norm2_upper(D) / sigma), DK, DB

    z0 = np.concatenate([np.zeros(m), nu0])
    r0 = residual(z0)
    residual_2 = norm2_up(np.abs(r0.mid) + r0.rad)
    delta = solve(r0.mid)  # A delta = F(z0): the Newton step
    zc = z0 + delta
    rc = residual(zc)
    eta = up(norm2_up(np.abs(rc.mid) + rc.rad) / sigma)
    rho, k_rho, dk, db = None, None, None, None
    trial = up(2 * eta + ETA)
    for _ in range(RADIUS_STEPS):
        try:
            kk, dk_t, db_t = kappa(trial, zc)
        except (ZeroDivisionError, ValueError):
            break
        if not kk < 1:
            break
        need = up(eta / down(1.0 - kk))
        if need <= trial:
            rho, k_rho, dk, db = trial, kk, dk_t, db_t
            break
        trial = up(need * 1.05)
    if rho is None:
        _note(why, "the Newton-Kantorovich ball did not close (relax further: a smaller residual)")
        return None
    unique = rho
    for _ in range(UNIQUE_STEPS):
        nxt = unique * UNIQUE_GROWTH
        try:
            if not kappa(nxt, zc)[0] < 1:
                break
        except (ZeroDivisionError, ValueError):
            break
        unique = nxt
    stable = _stable(Ks, Bs, dk, db, kscale)
    moved = shift + ball_scatter(Tcoo.row, Ball(Tcoo.data) * Ball(delta[Tcoo.col]), nfree)
    error_2 = up(norm2_up(np.abs(moved.mid) + moved.rad) + up(_norm2_upper(absT) * rho))
    mu_c = np.full(k_all, np.nan)  # a constraint on held nodes alone has no multiplier
    mu_c[live] = d * zc[m:]
    mu_err = up(float(np.max(np.abs(d * delta[m:]) + d * rho)) * (1 + 4 * U) + ETA)
    return EquilibriumProof(
        error_2=error_2,
        error_max=error_2,
        radius=rho,
        unique_within=unique,
        lambda_low=sigma,
        kappa=k_rho,
        residual_2=residual_2,
        stable=stable,
        theorem=THEOREM,
        how=how,
        center=state(zc[:m], 0.0).mid.copy(),
        multipliers=mu_c,
        multiplier_error=mu_err,
    )


def _stable(Ks, Bs, DK, DB, kscale) -> bool:
    """Return whether K + r B^T B is proved positive definite over the ball for some penalty r.

    At the KKT point, K* >= Ks - ||DK|| and ||B* - Bs|| <= ||DB|| =: beta, so
    K* + r B*^T B* >= Ks + r Bs^T Bs - ||DK|| - r (2 ||Bs|| beta + beta^2); the floating-point
    Ks + r fl(Bs^T Bs) is proved by Rump's test, the product's rounding subtracted.
    """
    dk = _norm2_upper(DK)
    beta = _norm2_upper(DB)
    absB = abs(Bs)
    nb = _norm2_upper(absB)
    kb = int(np.diff(sps.csc_matrix(Bs).indptr).max()) if Bs.nnz else 0
    BtB = (Bs.T @ Bs).tocsc()
    BtB_dev = _norm2_upper(absB.T @ absB * gamma(kb + 2))
    for p in PENALTIES:
        r = p / kscale
        P = (Ks + BtB * r).tocsc()
        low, _ = _lambda_low(P)
        if not low > 0:
            continue
        loss = up(
            dk + r * up(BtB_dev + up(2 * nb * beta + beta * beta)) + _norm2_upper(abs(P) * (2 * U))
        )
        if low > loss:
            return True
    return False
