"""Proved existence, uniqueness and stability of a net's equilibrium near a state.

The problem is the one the certificates bound (:func:`normal_reduction`, :func:`reduction`): the
free coordinates of the net move freely, except that film nodes move along their vertex normals at
the state X only and nodes sliding on a plane move in it, x(y) = X + s + T y (s the shift of the
sliding nodes onto their planes); its equations are G(y) = T^T f(x(y)) = 0, f the out-of-balance
forces of the net's springs (any q), cables (constant tensions) and films (a constant stress, weight
and pressure per triangle, or the laws of stress and pressure linear in the centroid's height) and
its fixed loads.  The reduced stiffness K(y) = -T^T (df/dx) T is symmetric where the forces have a
potential (springs, cables, the film's stress: the Hessian of sum T A + sum q L^2 / 2 + sum T_c L -
loads . x in y); a film's weight and an open film's pressure add a part that is not, which the proof
carries as a deviation from the symmetric K~ it inverts.

The proof, a Newton-Kantorovich argument in the form of Banach's fixed-point theorem:

1. delta, a floating-point Newton step from y = 0 (K~ delta = G(0), K~ the floating-point reduced
   stiffness at X, symmetrised);
2. lambda, a proved lower bound on lambda_min(K~)
   (:func:`~weingarten.proofs.cholesky.lambda_min_lower`);
3. for a radius rho about delta, the Jacobian of f over the whole box of states x(y),
   ||y - delta|| <= rho, enclosed entry by entry in ball arithmetic
   (:class:`weingarten.rounding.Ball`, the film's exact second derivatives of area, claim
   discrete-triangle-stiffness), so that
   ||K(y) - K~||_2 <= d(rho) on the ball, every rounding included;
4. with kappa = d(rho) / lambda < 1 and eta an upper bound on ||K~^-1 G(delta)|| (G(delta) enclosed
   in ball arithmetic), the Newton map N(y) = y + K~^-1 G(y) is a contraction of factor kappa on
   the ball and maps it into itself when eta + kappa rho <= rho: exactly one equilibrium y* lies
   within rho of delta, none other within the largest radius where kappa < 1 (``unique_within``),
   and the symmetric part of K(y*) >= (lambda - d) I > 0: the equilibrium is stable, proved (a
   strict local minimum of the energy where K is symmetric; every eigenvalue of K with a positive
   real part where it is not).

The state's distance from it is then at most ||delta|| + rho (||T y|| = ||y||: T's columns are
unit vectors on distinct coordinates).  The bound is tight: delta is the error to first order, rho
of the order of kappa ||delta|| plus the rounding.

Examples
--------
A square film (T = 1 N/m) on a saddle frame, relaxed to 1e-6, its equilibrium proved:

>>> import numpy as np
>>> import weingarten as wg
>>> from weingarten.gallery.nets import quad_grid
>>> from weingarten.proofs import prove_equilibrium
>>> m = quad_grid(7, 7)
>>> X = m.nodes.copy()
>>> X[m.boundary, 2] = 0.3 * (X[m.boundary, 0] ** 2 - X[m.boundary, 1] ** 2)
>>> net = wg.Net(X, triangles=m.triangles, triangle_stress=1.0).fix(m.boundary)
>>> r = wg.relax(net, tol=1e-6)
>>> p = prove_equilibrium(net, r.nodes)
>>> p.stable, bool(p.error_2 < 1e-4), bool(p.unique_within > 10 * p.error_2)
(True, True, True)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps
from mpmath import iv
from scipy.sparse.linalg import eigsh

from weingarten.elements.bars import Bars
from weingarten.elements.cables import Cables
from weingarten.elements.films import Films
from weingarten.elements.folds import Folds
from weingarten.elements.slides import PLANE, Slides
from weingarten.elements.springs import Springs
from weingarten.elements.tangent import FilmTangent, film_only_nodes
from weingarten.elements.volume import Volume
from weingarten.measure import vertex_normals
from weingarten.net import Net
from weingarten.proofs.cholesky import lambda_min_lower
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
from weingarten.solvers.factor import factorise
from weingarten.system import forces_ref, jacobian

#: the radii tried about delta: rho = eta / (1 - kappa) iterated at most this often
RADIUS_STEPS = 12
#: the radii tried for uniqueness: unique_within grows by this factor while kappa < 1
UNIQUE_GROWTH = 4.0
#: ... at most this often
UNIQUE_STEPS = 12

THEOREM = (
    "proved: a unique equilibrium (film nodes along their normals) within the bound, by "
    "Newton-Kantorovich (Banach's fixed-point theorem for the Newton map with the stiffness's "
    "proved lambda_min and its ball-arithmetic enclosure over the ball); stable, the reduced "
    "stiffness positive definite on the ball"
)


@dataclass
class EquilibriumProof:
    """A proved ball about a state that holds exactly one equilibrium, and its stability.

    Attributes
    ----------
    error_2 : float
        ||X - x*||_2 over the free coordinates is at most this (m), x* the equilibrium proved.
    error_max : float
        max |X - x*| is at most this (m) (the 2-norm bound: no finer one is proved).
    radius : float
        rho: x* lies within rho of the Newton-corrected state (m).
    unique_within : float
        No other equilibrium of the reduced problem lies within this of it (m).
    lambda_low : float
        A proved lower bound on the reduced stiffness's smallest eigenvalue at the state (N/m).
    kappa : float
        The Newton map's contraction factor on the ball.
    residual_2 : float
        A proved upper bound on ||T^T f(X)||_2 (N).
    stable : bool
        True: K > 0 on the whole ball, so x* is a strict local minimum of the energy.
    theorem : str
        What was proved.
    how : str
        The factorisation that proved lambda_low.
    center : numpy.ndarray, shape (n, 3)
        The Newton-corrected state X + T delta (m), the ball's centre (rounded to float64).
    multipliers : numpy.ndarray, shape (k,), optional
        A constrained net's multipliers at the ball's centre (:mod:`weingarten.proofs.kkt`: bars'
        negated tensions in N, a volume's pressure in N/m^2).
    multiplier_error : float, optional
        The exact multipliers lie within this of ``multipliers`` (max norm, their units).

    Examples
    --------
    >>> from weingarten.proofs.equilibrium import THEOREM, EquilibriumProof
    >>> p = EquilibriumProof(1e-6, 1e-6, 1e-9, 1e-2, 0.5, 1e-3, 1e-7, True, THEOREM, "")
    >>> p.theorem.startswith("proved")
    True
    """

    error_2: float
    error_max: float
    radius: float
    unique_within: float
    lambda_low: float
    kappa: float
    residual_2: float
    stable: bool
    theorem: str
    how: str
    center: np.ndarray | None = None
    multipliers: np.ndarray | None = None
    multiplier_error: float | None = None


def normal_reduction(net, X, free):
    """Return the basis of the motions a certificate bounds, and how many film nodes it reduces.

    Every free coordinate, except that film nodes (elements.tangent.film_only_nodes: free, touched
    by film triangles and folds alone, unloaded) move along their vertex normals only: Appendix D's
    T area + S sum l theta, like a film's area, does not see how the mesh lies in the surface.

    Parameters
    ----------
    net : weingarten.Net
        The net.
    X : numpy.ndarray, shape (n, 3)
        The state (m) whose vertex normals the film nodes move along.
    free : numpy.ndarray of bool, shape (3n,)
        The free coordinates.

    Returns
    -------
    T : scipy.sparse.csr_matrix, shape (free.sum(), m)
        The basis: a unit column per free coordinate, and per film node its unit normal.
    count : int
        The number of film nodes moving along their normals.

    Examples
    --------
    A springs net: every free coordinate is its own column.

    >>> import weingarten as wg
    >>> from weingarten.proofs.equilibrium import normal_reduction
    >>> net = wg.Net([[0, 0, 0], [1, 0, 0], [2, 0, 0]], springs=[[0, 1], [1, 2]]).fix([0, 2])
    >>> T, count = normal_reduction(net, net.nodes, ~net.fixed.reshape(-1))
    >>> T.shape, count
    ((3, 3), 0)
    """
    nf = int(free.sum())
    fo = film_only_nodes(net, allow=("folds",)) if len(net.triangles) else np.zeros(0, np.int64)
    if not len(fo):
        return sps.identity(nf, format="csr"), 0
    col_of = -np.ones(free.size, np.int64)
    col_of[free] = np.arange(nf)
    N = vertex_normals(X, net.triangles)
    is_fo = np.zeros(net.n_nodes, bool)
    is_fo[fo] = True
    rows, cols, vals = [], [], []
    m = 0
    for i in range(net.n_nodes):
        idx = col_of[3 * i : 3 * i + 3]
        if is_fo[i]:
            rows += list(idx)
            cols += [m] * 3
            vals += list(N[i])
            m += 1
        else:
            for c in idx[idx >= 0]:
                rows.append(c)
                cols.append(m)
                vals.append(1.0)
                m += 1
    return sps.csr_matrix((vals, (rows, cols)), shape=(nf, m)), len(fo)


def why_not_proved(net: Net, X=None, constraints: bool = False) -> str | None:
    """Return why :func:`prove_equilibrium` cannot prove the net, or None where it may.

    Parameters
    ----------
    net : weingarten.Net
        The net.
    X : array_like, shape (n, 3), optional
        The state (for a film's stress law; default the net's nodes).
    constraints : bool, default False
        Whether bars and enclosed volumes are covered too (the KKT proof,
        :func:`weingarten.proofs.kkt.prove_constrained`).

    Returns
    -------
    str or None
        The reason (a group other than springs, cables, films and folds, and, with
        ``constraints``, bars and volumes), or None.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.proofs.equilibrium import why_not_proved
    >>> X = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    >>> net = wg.Net(X, triangles=[[0, 1, 2]], triangle_stress=1.0, bars=[[0, 1]], bar_length=1.0)
    >>> why_not_proved(net)
    'the proof covers springs, cables, films and folds; this net has bars'
    """
    X = net.nodes if X is None else np.asarray(X, float)
    for g in net.active_groups():
        if isinstance(g, (Springs, Cables, Folds, FilmTangent)):
            continue
        if isinstance(g, Slides):
            why = _slides_why_not(net, g)
            if why:
                return why
            continue
        if constraints and isinstance(g, (Bars, Volume)):
            continue
        if not isinstance(g, Films):
            covers = (
                "springs, cables, films, folds, bars and volumes"
                if constraints
                else ("springs, cables, films and folds")
            )
            return f"the proof covers {covers}; this net has {g.NAME}"
    return None


def _slides_why_not(net: Net, g: Slides) -> str | None:
    """Return why the slides are outside the proof (not planes, two at a node, a held one)."""
    if np.any(g.slide_kind != PLANE):
        return "the proof covers nodes sliding on planes; this net has line or sphere slides"
    nodes = np.asarray(g.slide_nodes)
    if len(np.unique(nodes)) < len(nodes):
        return "the proof covers one plane per sliding node; a node here slides on two"
    if net.fixed[nodes].any():
        return "the proof covers sliding nodes with no held coordinate"
    return None


def _in_plane(n) -> np.ndarray:
    """Return two vectors exactly orthogonal to the float normal n (3 x 2), exact floats.

    With k the largest component of n, b_j = n_k e_j - n_j e_k for the two other j: n . b_j =
    n_j n_k - n_k n_j = 0 exactly, and the two are independent (n_k != 0).
    """
    k = int(np.argmax(np.abs(n)))
    B = np.zeros((3, 2))
    for c, j in enumerate(c for c in range(3) if c != k):
        B[j, c] = n[k]
        B[k, c] = -n[j]
    return B


def reduction(net: Net, X, free):
    """Return the basis of the motions the proof is about, and the shift onto the slides' planes.

    :func:`normal_reduction`'s basis (film nodes along their vertex normals, other free
    coordinates their own), except that a node sliding on a plane n . x = d moves in the plane:
    along two vectors exactly orthogonal to n (:func:`_in_plane`), about X shifted onto the plane
    by t n, t = (d - n . X) / (n . n) enclosed in ball arithmetic (X is on the plane only to
    rounding).

    Parameters
    ----------
    net : weingarten.Net
        The net.
    X : numpy.ndarray, shape (n, 3)
        The state (m).
    free : numpy.ndarray of bool, shape (3n,)
        The free coordinates.

    Returns
    -------
    T : scipy.sparse.csr_matrix, shape (free.sum(), m)
        The basis.
    shift : weingarten.rounding.Ball, shape (free.sum(),)
        The shift of the free coordinates onto the planes (m): zero but at sliding nodes.

    Examples
    --------
    A node sliding on the plane z = 1 from z = 1 + 2^-40: its two columns are in the plane, and
    the shift takes it back.

    >>> import numpy as np
    >>> import weingarten as wg
    >>> from weingarten.proofs.equilibrium import reduction
    >>> X = np.array([[0, 0, 0], [1, 0, 1 + 2.0**-40], [2, 0, 0]])
    >>> net = wg.Net(X, springs=[[0, 1], [1, 2]], q=1.0).fix([0, 2])
    >>> net = net.slide_on_plane(1, [0, 0, 1], [0, 0, 1.0])
    >>> T, shift = reduction(net, net.nodes, ~net.fixed.reshape(-1))
    >>> T.toarray().tolist(), float(shift.mid[2]) == -(2.0**-40)
    ([[1.0, 0.0], [0.0, 1.0], [0.0, 0.0]], True)
    """
    T, _ = normal_reduction(net, X, free)
    T = sps.csr_matrix(T)
    nf = int(free.sum())
    g = net.groups.get("slides")
    if g is None or not len(g):
        return T, Ball(np.zeros(nf))
    col_of = -np.ones(free.size, np.int64)
    col_of[free] = np.arange(nf)
    sliding = {int(i): k for k, i in enumerate(g.slide_nodes)}
    T = T.tolil()
    # a sliding node's three coordinate columns are replaced by its two in-plane ones
    rows, cols, vals = [], [], []
    keep = np.ones(T.shape[1], bool)
    smid, srad = np.zeros(nf), np.zeros(nf)
    extra = 0
    for i, k in sliding.items():
        r = col_of[3 * i : 3 * i + 3]
        old = sorted({int(c) for row in r for c in T.rows[row]})
        keep[old] = False
        prm = g.slide_params[k]
        n, d = prm[:3], prm[3]
        B = _in_plane(n)
        for c in range(2):
            for a in range(3):
                if B[a, c] != 0.0:
                    rows.append(int(r[a]))
                    cols.append(extra)
                    vals.append(B[a, c])
            extra += 1
        xi = Ball(X[i])
        t = (Ball(d) - ball_dot(Ball(n), xi)) / ball_dot(Ball(n), Ball(n))
        s = Ball(n) * t
        smid[r], srad[r] = s.mid, s.rad
    T = sps.hstack([T.tocsr(), sps.csr_matrix((vals, (rows, cols)), shape=(nf, extra))]).tocsc()
    return sps.csr_matrix(T[:, np.flatnonzero(np.concatenate([keep, np.ones(extra, bool)]))]), Ball(
        smid, srad
    )


def _skew(v: Ball) -> Ball:
    z = np.zeros(v.shape[:-1])
    m, r = v.mid, v.rad

    def mat(a):
        return np.stack(
            [
                np.stack([z, -a[..., 2], a[..., 1]], -1),
                np.stack([a[..., 2], z, -a[..., 0]], -1),
                np.stack([-a[..., 1], a[..., 0], z], -1),
            ],
            -2,
        )

    return Ball(mat(m), np.abs(mat(r)))


def _matmul(A: Ball, B: Ball) -> Ball:
    return (A[..., :, :, None] * B[..., None, :, :]).sum(axis=-2)


def _entries(blocks):
    """Return the sparse entries of 3 x 3 blocks: ((rows, cols), Ball of values).

    Each block is (row nodes (k,), column nodes (k,), Ball (k, 3, 3)): node i's block from node j.
    """
    rows, cols, mids, rads = [], [], [], []
    for i, j, blk in blocks:
        r = 3 * i[:, None, None] + np.arange(3)[None, :, None]
        cc = 3 * j[:, None, None] + np.arange(3)[None, None, :]
        rows.append(np.broadcast_to(r, blk.shape).ravel())
        cols.append(np.broadcast_to(cc, blk.shape).ravel())
        mids.append(blk.mid.ravel())
        rads.append(blk.rad.ravel())
    return (np.concatenate(rows), np.concatenate(cols)), Ball(
        np.concatenate(mids), np.concatenate(rads)
    )


def _films(Xb: Ball, tri, T, w, p, stress_law, pressure_law):
    """Return the film's forces (n, 3) and Jacobian entries (rows, cols, Ball) over the box Xb.

    T and p are the constant per-triangle values, or the laws T(z) = T0 + w_T (z_c - z0) and
    p(z) = p0 + gamma (z_c - z0) at the centroid's height z_c, evaluated over the box.
    """
    n = Xb.shape[0]
    ez = np.array([0.0, 0.0, 1.0])
    x = [Xb[tri[:, a]] for a in range(3)]
    zc = (x[0][:, 2] + x[1][:, 2] + x[2][:, 2]) / 3.0
    law_w = stress_law.w if stress_law.varies else 0.0
    law_gamma = pressure_law.gamma if pressure_law.varies else 0.0
    Tb = (Ball(stress_law.T0) + (zc - stress_law.z0) * law_w) if stress_law.varies else Ball(T)
    pb = (
        (Ball(pressure_law.p0) + (zc - pressure_law.z0) * law_gamma)
        if pressure_law.varies
        else Ball(p)
    )
    wb = Ball(w)
    c = ball_cross(x[1] - x[0], x[2] - x[0])
    cn = ball_dot(c, c).sqrt()
    two_cn = cn * 2.0
    e = [x[(a + 2) % 3] - x[(a + 1) % 3] for a in range(3)]
    g = [ball_cross(c, e[a]) / two_cn[:, None] for a in range(3)]
    idx = np.concatenate([tri[:, a] for a in range(3)])
    # -T g_a, the weight -w |c| / 6 e_z and the pressure p c / 6 at each vertex
    own = (c * pb[:, None]) / 6.0 - Ball(ez)[None, :] * ((cn * wb) / 6.0)[:, None]
    vals = [g[a] * (-Tb)[:, None] + own for a in range(3)]
    forces = ball_scatter(
        idx,
        Ball(np.concatenate([v.mid for v in vals]), np.concatenate([v.rad for v in vals])),
        n,
    )
    Se = [_skew(v) for v in e]
    Sc = _skew(c)
    blocks = []
    for a in range(3):
        for b in range(3):
            de = 1.0 if b == (a + 2) % 3 else (-1.0 if b == (a + 1) % 3 else 0.0)
            cb = (c[:, :, None] * Se[b]).sum(axis=1)  # c^T [e_b]x
            inner = -_matmul(Se[a], Se[b]) + Sc * de
            inner = inner - (g[a][:, :, None] * cb[:, None, :]) * 2.0 / cn[:, None, None]
            blk = (inner / two_cn[:, None, None]) * (-Tb)[:, None, None]
            # the weight's -(w/3) e_z g_b^T and the pressure's (p/6) [e_b]x
            blk = blk - Ball(ez)[None, :, None] * (g[b] * (wb / 3.0)[:, None])[:, None, :]
            blk = blk + Se[b] * (pb / 6.0)[:, None, None]
            if law_w:  # dT/dz_b = w / 3: -(w/3) g_a e_z^T
                blk = blk - (g[a] * (law_w / 3.0))[:, :, None] * Ball(ez)[None, None, :]
            if law_gamma:  # dp/dz_b = gamma / 3: (gamma / 18) c e_z^T
                blk = blk + (c * (law_gamma / 18.0))[:, :, None] * Ball(ez)[None, None, :]
            blocks.append((tri[:, a], tri[:, b], blk))
    return (forces, *_entries(blocks))


def _fold_angles(s: Ball, c: Ball) -> Ball:
    """Return the fold angles atan2(s, c) over the balls of s and c, by mpmath's intervals.

    mpmath's interval atan2 rounds its endpoints outwards (at 53 bits they are floats); a ball
    that reaches the angle's cut (c <= 0 and s about 0: a fold closed flat) raises ValueError.
    """
    s_lo, s_hi = down(s.mid - s.rad), up(s.mid + s.rad)
    c_lo, c_hi = down(c.mid - c.rad), up(c.mid + c.rad)
    mid, rad = np.zeros(s.shape), np.zeros(s.shape)
    prec, iv.prec = iv.prec, 53
    try:
        for e in range(s.shape[0]):
            if c_lo[e] <= 0 and s_lo[e] <= 0 <= s_hi[e]:
                raise ValueError(f"fold {e}: its angle reaches pi within the ball")
            r = iv.atan2(iv.mpf([s_lo[e], s_hi[e]]), iv.mpf([c_lo[e], c_hi[e]]))
            a, b = down(float(r.a), 1), up(float(r.b), 1)
            mid[e] = (a + b) / 2
            rad[e] = up(max(b - mid[e], mid[e] - a))
    finally:
        iv.prec = prec
    return Ball(mid, rad)


def _folds(Xb: Ball, folds, S):
    """Return the folds' forces (n, 3) and Jacobian entries over the box Xb.

    The force S theta e / l on i (the opposite on j) and its derivative S u grad(theta)^T
    -+ S theta (I - u u^T) / l (:func:`~weingarten.elements.folds.fold_jacobian`), with the
    angle's gradients of :func:`~weingarten.elements.folds.fold_angle_gradient` and the angle
    atan2((n2 x n1) . e / (l |n1| |n2|), n1 . n2 / (|n1| |n2|)) enclosed by :func:`_fold_angles`
    (positive where the far vertex l lies on n1's side:
    :func:`~weingarten.elements.folds.fold_angle_ref`).
    """
    n = Xb.shape[0]
    i, j, k, l = (folds[:, a] for a in range(4))
    e = Xb[j] - Xb[i]
    le2 = ball_dot(e, e)
    le = le2.sqrt()
    n1 = ball_cross(e, Xb[k] - Xb[i])
    n2 = ball_cross(-e, Xb[l] - Xb[j])
    n1n1, n2n2 = ball_dot(n1, n1), ball_dot(n2, n2)
    nn = n1n1.sqrt() * n2n2.sqrt()
    theta = _fold_angles(ball_dot(ball_cross(n2, n1), e) / (nn * le), ball_dot(n1, n2) / nn)
    Sb = Ball(S)
    u = e / le[:, None]
    t = u * (Sb * theta)[:, None]
    forces = ball_scatter(
        np.concatenate([i, j]),
        Ball(np.concatenate([t.mid, -t.mid]), np.concatenate([t.rad] * 2)),
        n,
    )
    gk = n1 * (le / n1n1)[:, None]
    gl = n2 * (le / n2n2)[:, None]
    r = -ball_cross(Xb[k] - Xb[j], gk) - ball_cross(Xb[l] - Xb[j], gl)
    gi = ball_cross(e, r) / le2[:, None]
    gj = -(gi + gk + gl)
    P = Ball(np.broadcast_to(np.eye(3), (len(folds), 3, 3))) - u[:, :, None] * u[:, None, :]
    StP = P * ((Sb * theta) / le)[:, None, None]
    blocks = []
    for a, (node, g) in enumerate(zip((i, j, k, l), (gi, gj, gk, gl))):
        blk = (u[:, :, None] * g[:, None, :]) * Sb[:, None, None]
        if a == 0:
            blk = blk - StP
        elif a == 1:
            blk = blk + StP
        blocks += [(i, node, blk), (j, node, -blk)]
    return (forces, *_entries(blocks))


def _cables(Xb: Ball, cables, tension):
    """Return the cables' forces (n, 3) and Jacobian entries: T_c e / L, (T_c / L)(I - u u^T)."""
    n = Xb.shape[0]
    a, b = cables[:, 0], cables[:, 1]
    e = Xb[b] - Xb[a]
    L = ball_dot(e, e).sqrt()
    Tc = Ball(tension)
    t = e * (Tc / L)[:, None]
    forces = ball_scatter(
        np.concatenate([a, b]),
        Ball(np.concatenate([t.mid, -t.mid]), np.concatenate([t.rad] * 2)),
        n,
    )
    u = e / L[:, None]
    P = Ball(np.broadcast_to(np.eye(3), (len(a), 3, 3))) - u[:, :, None] * u[:, None, :]
    S = P * (Tc / L)[:, None, None]
    pairs = ((a, a, -1.0), (b, b, -1.0), (a, b, 1.0), (b, a, 1.0))
    return (forces, *_entries([(i, j, S * sign) for i, j, sign in pairs]))


def _springs(Xb: Ball, springs, q):
    """Return the springs' forces (n, 3) and their (constant) Jacobian entries."""
    n = Xb.shape[0]
    a, b = springs[:, 0], springs[:, 1]
    t = (Xb[b] - Xb[a]) * Ball(q)[:, None]
    forces = ball_scatter(
        np.concatenate([a, b]),
        Ball(np.concatenate([t.mid, -t.mid]), np.concatenate([t.rad] * 2)),
        n,
    )
    rows, cols, vals = [], [], []
    for c in range(3):
        for i, j, s in ((a, a, -1.0), (b, b, -1.0), (a, b, 1.0), (b, a, 1.0)):
            rows.append(3 * i + c)
            cols.append(3 * j + c)
            vals.append(s * q)
    return forces, (np.concatenate(rows), np.concatenate(cols)), Ball(np.concatenate(vals))


def _assemble(rows, cols, vals: Ball, shape):
    """Return the sparse matrix of summed entries as (mid, rad) CSR, the sums' rounding included."""
    mid, rad = vals.mid, vals.rad
    M = sps.csr_matrix((mid, (rows, cols)), shape=shape)  # duplicates summed: rounded
    R = sps.csr_matrix((rad, (rows, cols)), shape=shape)
    A = sps.csr_matrix((np.abs(mid), (rows, cols)), shape=shape)
    k = int(sps.csr_matrix((np.ones_like(mid), (rows, cols)), shape=shape).max()) if len(mid) else 0
    R = R * up(1.0 + gamma(k + 1)) + A * gamma(2 * k + 4)
    R.data = up(R.data + ETA)
    return M, R


def _enclose(net: Net, Xb: Ball):
    """Return the net's forces (n, 3) as a Ball, and its Jacobian over Xb as (mid, rad) CSR."""
    n = net.n_nodes
    parts = []
    for g in net.active_groups():
        if isinstance(g, Films):
            t = len(g.triangles)
            parts.append(
                _films(
                    Xb,
                    g.triangles,
                    g.stress(net.nodes),
                    np.broadcast_to(g.triangle_weight, (t,)),
                    g.pressure(net.nodes),
                    g.stress_law,
                    g.pressure_law,
                )
            )
        elif isinstance(g, Folds):
            parts.append(_folds(Xb, g.folds, np.broadcast_to(g.fold_S, (len(g.folds),))))
        elif isinstance(g, Cables):
            parts.append(_cables(Xb, g.cables, np.broadcast_to(g.cable_tension, (len(g.cables),))))
        elif isinstance(g, Springs):
            parts.append(_springs(Xb, g.springs, g.q))
    f = Ball(net.loads)
    for fp, _, _ in parts:
        f = f + fp
    if not parts:  # loads alone (a net of bars): no force depends on the state
        Z = sps.csr_matrix((3 * n, 3 * n))
        return f, Z, Z.copy()
    rows = np.concatenate([rc[0] for _, rc, _ in parts])
    cols = np.concatenate([rc[1] for _, rc, _ in parts])
    mid = np.concatenate([v.mid for _, _, v in parts])
    rad = np.concatenate([v.rad for _, _, v in parts])
    M, R = _assemble(rows, cols, Ball(mid, rad), (3 * n, 3 * n))
    return f, M, R


def _norm2_upper(D) -> float:
    """Return an upper bound on ||D||_2 (D >= 0): sqrt(||D||_1 ||D||_inf), rounding included."""
    D = sps.csr_matrix(D)
    if D.nnz == 0:
        return 0.0
    if not D.data.min() >= 0:  # not an entrywise bound: the sums below would bound nothing
        raise RuntimeError("_norm2_upper: D has a negative or NaN entry (a defect of the caller)")
    k = int(np.diff(D.indptr).max())
    rows = up(np.asarray(D.sum(axis=1)).ravel() * up(1.0 + gamma(k + 1)))
    Dc = sps.csc_matrix(D)
    kc = int(np.diff(Dc.indptr).max())
    cols = up(np.asarray(Dc.sum(axis=0)).ravel() * up(1.0 + gamma(kc + 1)))
    return up(np.sqrt(up(float(rows.max()) * float(cols.max()))))


def _factor(A, symmetric: bool):
    """Return a solve with A (:func:`~weingarten.solvers.factor.factorise`), or None if singular."""
    try:
        f = factorise(sps.csc_matrix(A), symmetric=symmetric)
    except RuntimeError:
        return None
    return lambda b: f.solve(b).reshape(-1)


def _lambda_low(A) -> tuple[float, str]:
    """Return a proved lower bound on the symmetric A's lambda_min (-inf if none), and how."""
    m = A.shape[0]
    try:
        if m <= 3:
            est = float(np.linalg.eigvalsh(A.toarray())[0])
        else:
            solve = _factor(A, symmetric=True)
            if solve is None:
                return float("-inf"), "singular"
            op = sps.linalg.LinearOperator((m, m), matvec=solve, dtype=float)
            est = float(eigsh(A, k=1, sigma=0.0, which="LM", OPinv=op, tol=1e-8)[0][0])
    except (RuntimeError, sps.linalg.ArpackError):
        return float("-inf"), "no estimate of lambda_min"
    return lambda_min_lower(A, est)


def prove_equilibrium(net: Net, X) -> EquilibriumProof | None:
    """Return a proved ball about X holding exactly one stable equilibrium, or None.

    See the module docstring.  None where the net is outside the proof (:func:`why_not_proved`),
    where the reduced stiffness is not proved positive definite, or where no radius closes the
    argument (a residual too large for the stiffness's curvature: relax further).

    Parameters
    ----------
    net : weingarten.Net
        A net of springs and films of constant stress, with fixed loads.
    X : array_like, shape (n, 3)
        The state (m).

    Returns
    -------
    EquilibriumProof or None
        The proof.

    Raises
    ------
    ValueError
        When X has not the net's shape or is not finite.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.proofs import prove_equilibrium
    >>> X = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    >>> net = wg.Net(X, triangles=[[0, 1, 2]], triangle_stress=1.0).fix([0, 1, 2])
    >>> print(prove_equilibrium(net, net.nodes))  # nothing free: nothing to prove
    None
    """
    X = np.asarray(X, float)
    if X.shape != net.nodes.shape or not np.isfinite(X).all():
        raise ValueError(f"prove_equilibrium: X must be finite, of shape {net.nodes.shape}")
    if why_not_proved(net, X) is not None:
        return None
    free = ~net.fixed.reshape(-1)
    if not free.any():
        return None
    T, shift = reduction(net, X, free)
    absT = abs(T)
    Jt = jacobian(net, X)[free][:, free]
    K = (T.T @ (-Jt) @ T).tocsc()
    Ks = ((K + K.T) * 0.5).tocsc()
    product = (absT.T @ abs(Jt) @ absT) * gamma(24)  # the rounding of K's products
    asym = abs(Ks - K)
    symmetric = not asym.nnz or asym.max() <= 1e-12 * abs(Ks).max()
    lam_s, how = _lambda_low(Ks)  # the symmetric part: stability
    if symmetric:
        # the Newton map inverts Ks; it deviates from K by the symmetrisation and the rounding
        K_dev = product + asym + abs(Ks) * (2 * U)
        lam = lam_s
        solve = _factor(Ks, symmetric=True)
    else:
        # the Newton map inverts K itself: ||K^-1|| = 1 / sigma_min(K), sigma_min^2 the smallest
        # eigenvalue of K^T K, proved from its float product and the product's rounding
        K_dev = product
        M = (K.T @ K).tocsc()
        Ms = ((M + M.T) * 0.5).tocsc()
        nk = int(np.diff(sps.csc_matrix(K).indptr).max())
        M_dev = abs(K).T @ abs(K) * gamma(nk + 2) + abs(Ms - M) + abs(Ms) * (2 * U)
        mu, how_m = _lambda_low(Ms)
        mu = down(mu - _norm2_upper(M_dev)) if mu > 0 else mu
        lam = down(np.sqrt(mu)) if mu > 0 else mu
        how = f"{how_m} (K^T K: sigma_min of the non-symmetric K); symmetric part: {how}"
        solve = _factor(K, symmetric=False)
    if not (lam > 0) or solve is None:
        return None
    r0 = T.T @ forces_ref(net, X).reshape(-1)[free]
    delta = solve(r0)  # the Newton step: K delta = G(0)
    nfree = int(free.sum())
    Tcoo = T.tocoo()

    def state(y, rho):
        # x(y') for ||y' - y|| <= rho, as a Ball over the full net (held coordinates exact)
        ty = Ball(np.zeros(nfree))
        prod = Ball(Tcoo.data) * Ball(y[Tcoo.col], rho)  # per entry of T: T_ik (y_k +- rho)
        ty = ball_scatter(Tcoo.row, prod, nfree)
        x = Ball(X.reshape(-1))
        xf = x[free] + shift + ty
        mid, rad = X.reshape(-1).copy(), np.zeros(X.size)
        mid[free], rad[free] = xf.mid, xf.rad
        return Ball(mid.reshape(-1, 3), rad.reshape(-1, 3))

    def reduced_residual(fb: Ball) -> Ball:
        ff = Ball(fb.mid.reshape(-1)[free], fb.rad.reshape(-1)[free])
        prod = Ball(Tcoo.data) * ff[Tcoo.row]
        return ball_scatter(Tcoo.col, prod, T.shape[1])

    def kappa(rho):
        _, M, R = _enclose(net, state(delta, rho))
        D = absT.T @ (R[free][:, free] + abs(M[free][:, free] - Jt)) @ absT
        D = D * up(1.0 + gamma(24)) + K_dev
        return up(_norm2_upper(D) / lam)

    fd, _, _ = _enclose(net, state(delta, 0.0))
    g = reduced_residual(fd)
    eta = up(norm2_up(np.abs(g.mid) + g.rad) / lam)
    fx, _, _ = _enclose(net, state(np.zeros_like(delta), 0.0))
    g0 = reduced_residual(fx)
    residual_2 = norm2_up(np.abs(g0.mid) + g0.rad)
    rho, k_rho = None, None
    trial = up(2 * eta + ETA)
    for _ in range(RADIUS_STEPS):
        try:
            k = kappa(trial)
        except (ZeroDivisionError, ValueError):
            break  # a triangle degenerates within the ball
        if not k < 1:
            break
        need = up(eta / down(1.0 - k))
        if need <= trial:
            rho, k_rho = trial, k
            break
        trial = up(need * 1.05)
    if rho is None:
        return None
    unique = rho
    for _ in range(UNIQUE_STEPS):
        nxt = unique * UNIQUE_GROWTH
        try:
            if not kappa(nxt) < 1:
                break
        except (ZeroDivisionError, ValueError):
            break
        unique = nxt
    # ||x* - X|| <= ||shift + T delta|| + ||T|| rho (x* = X + shift + T y*, ||y* - delta|| <= rho)
    moved = shift + ball_scatter(Tcoo.row, Ball(Tcoo.data) * Ball(delta[Tcoo.col]), nfree)
    error_2 = up(norm2_up(np.abs(moved.mid) + moved.rad) + up(_norm2_upper(absT) * rho))
    # stable: the symmetric part of K(y) >= lam_s - d on the ball (d = kappa lam bounds
    # ||K(y) - K~||, and the symmetric part of K~ is Ks)
    stable = bool(lam_s > up(k_rho * lam)) if not symmetric else True
    return EquilibriumProof(
        error_2=error_2,
        error_max=error_2,
        radius=rho,
        unique_within=unique,
        lambda_low=lam,
        kappa=k_rho,
        residual_2=residual_2,
        stable=stable,
        theorem=THEOREM,
        how=how,
        center=state(delta, 0.0).mid.copy(),
    )
