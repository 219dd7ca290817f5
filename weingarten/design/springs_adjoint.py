"""Closed-form force-density gradients of a springs-only net's equilibrium.

The gradients are written out for the linear case alone: the closed-form derivative of the direct
solve that :mod:`weingarten.design` (every element group, by the implicit-function theorem) is held
to in the tests.

The equilibrium of a linear net is, per coordinate c and on the free rows F,

    R_F(x, q) = (L(q) x)_F - f_F = 0,
    L(q) = sum_e q_e C_e^T C_e   (the q-weighted graph Laplacian),

so dR_i/dq_e = (x_i - x_j) at an end i of spring e = (i, j) and -(x_i - x_j) at j.  For a scalar
goal g(x), the adjoint lambda solves L_FF lambda_F = (dg/dx)_F (L is symmetric), lambda = 0 on held
coordinates, and

    dg/dq_e = - sum_c (lambda_i - lambda_j)(x_i - x_j)

(one extra solve per coordinate, for any number of q).

``sensitivities`` is the forward (direct-differentiation) form of the same derivative,
dx/dq_e = -L_FF^{-1} (dR/dq_e)_F, one solve per spring: the closed-form derivative of the direct
solve the tests hold the adjoint to. Units: q in N/m, x in m, so dg/dq is in (unit of g) m/N.

Examples
--------
The height of a node hung from four corners by springs of q = 1 N/m under 1 N is
z = -1 / sum q, so dz/dq_e = 1 / (sum q)^2 = 1/16 m^2/N for each spring:

>>> import numpy as np
>>> import weingarten as wg
>>> from weingarten.design.springs_adjoint import adjoint
>>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
>>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=1.0,
...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
>>> X = wg.solve_linear(net).nodes
>>> dgdx = np.zeros((5, 3))
>>> dgdx[4, 2] = 1.0
>>> adjoint(net, X, dgdx).tolist()
[0.0625, 0.0625, 0.0625, 0.0625]
"""

from __future__ import annotations

import numpy as np

from weingarten.design.equilibrium import linear_factors
from weingarten.net import Net
from weingarten.solvers.direct import laplacian

GRADIENT_FEATURES = {"springs", "loads"}


def _check(net: Net, X: np.ndarray, tol: float) -> np.ndarray:
    """Check the net's shape and state: springs and loads only, X finite and at equilibrium.

    At equilibrium: the out-of-balance force on every free coordinate below tol times the largest
    member force.
    """
    extra = set(net.features) - GRADIENT_FEATURES
    if extra or len(net.slide_nodes):
        raise ValueError(
            f"gradients: springs-only nets with fixed loads and held coordinates "
            f"(weingarten.design differentiates every element group), not "
            f"{sorted(extra | ({'slide'} if len(net.slide_nodes) else set()))}"
        )
    X = np.asarray(X, float)
    if X.shape != net.nodes.shape:
        raise ValueError(f"gradients: X has shape {X.shape}, the net has {net.nodes.shape}")
    if not np.isfinite(X).all():
        bad = int(np.flatnonzero(~np.isfinite(X).all(axis=1))[0])
        raise ValueError(f"gradients: node {bad} has a non-finite coordinate {X[bad].tolist()}")
    r = net.loads - laplacian(net) @ X
    r[net.fixed] = 0.0
    s = net.springs
    force = np.abs(net.q)[:, None] * np.abs(X[s[:, 1]] - X[s[:, 0]])
    ref = max(
        float(force.max()) if len(force) else 0.0,
        float(np.abs(net.loads).max()),
        np.finfo(float).tiny,
    )
    worst = int(np.argmax(np.abs(r).max(axis=1)))
    res = float(np.abs(r).max()) / ref
    if res > tol:
        raise ValueError(
            f"gradients: the state is not an equilibrium (residual {res:.3e} of the largest member "
            f"force at node {worst}, above {tol:g}): relax or solve_linear it first; a gradient "
            f"there would be the gradient of nothing"
        )
    return X


def adjoint(net: Net, X, dgdx, tol: float = 1e-8) -> np.ndarray:
    """Return dg/dq of a scalar goal g(x) at an equilibrium of a springs-only net, by the adjoint.

    One solve with L_FF per coordinate (L the q-weighted graph Laplacian, the factorisation of
    :func:`weingarten.design.equilibrium.linear_factors`), for any number of springs:
    dg/dq_e = - sum_c (lambda_i - lambda_j)(x_i - x_j) with L_FF lambda_F = (dg/dx)_F.

    Parameters
    ----------
    net : weingarten.Net
        A net of springs and fixed loads only (no other element group, no slides).
    X : array_like, shape (n, 3)
        Its equilibrium positions (m).
    dgdx : array_like, shape (n, 3)
        The derivative dg/dx (unit of g per m); its entries on held coordinates are ignored
        (those do not move with q).
    tol : float, default 1e-8
        The largest out-of-balance force allowed at a free coordinate, relative to the largest
        member force.

    Returns
    -------
    numpy.ndarray, shape (m,)
        The derivative dg/dq_e per spring ((unit of g) m/N).

    Raises
    ------
    ValueError
        When the net has other element groups or slides, X is not a finite (n, 3) array or not an
        equilibrium (to ``tol``), or dgdx is not a finite (n, 3) array.
    weingarten.design.Mechanism
        When a free coordinate is a mechanism (nothing holds it).

    Examples
    --------
    >>> import numpy as np
    >>> import weingarten as wg
    >>> from weingarten.design.springs_adjoint import adjoint
    >>> net = wg.Net([[0, 0, 0], [1, 0, 0], [2, 0, 0]], springs=[[0, 1], [1, 2]],
    ...              q=[1.0, 3.0], loads=[[0, 0, 0], [0, 0, -1], [0, 0, 0]]).fix([0, 2])
    >>> X = wg.solve_linear(net).nodes
    >>> float(X[1, 2])  # z = -1 / (q_0 + q_1)
    -0.25
    >>> dgdx = np.zeros((3, 3))
    >>> dgdx[1, 2] = 1.0
    >>> adjoint(net, X, dgdx).tolist()  # dz/dq_e = 1 / (q_0 + q_1)^2
    [0.0625, 0.0625]
    """
    X = _check(net, X, tol)
    G = np.asarray(dgdx, float)
    if G.shape != X.shape or not np.isfinite(G).all():
        raise ValueError(f"gradients: dg/dx must be a finite array of shape {X.shape}")
    lam = np.zeros_like(X)
    for c, (F, lu) in enumerate(linear_factors(net)):
        if lu is not None:
            lam[F, c] = lu.solve(G[F, c])
    i, j = net.springs[:, 0], net.springs[:, 1]
    return -np.einsum("ec,ec->e", lam[i] - lam[j], X[i] - X[j])


def sensitivities(net: Net, X, tol: float = 1e-8) -> np.ndarray:
    """Return dx/dq_e of a springs-only net's equilibrium by direct differentiation.

    One solve per spring and coordinate, dx/dq_e = -L_FF^{-1} (dR/dq_e)_F: a reference for small
    nets.

    Parameters
    ----------
    net : weingarten.Net
        A net of springs and fixed loads only (no other element group, no slides).
    X : array_like, shape (n, 3)
        Its equilibrium positions (m).
    tol : float, default 1e-8
        The largest out-of-balance force allowed at a free coordinate, relative to the largest
        member force.

    Returns
    -------
    numpy.ndarray, shape (m, n, 3)
        The derivative dx/dq_e for each spring e (m^2/N); held coordinates have zero sensitivity.

    Raises
    ------
    ValueError
        When the net has other element groups or slides, or X is not a finite (n, 3) array or not
        an equilibrium (to ``tol``).
    weingarten.design.Mechanism
        When a free coordinate is a mechanism (nothing holds it).

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.design.springs_adjoint import sensitivities
    >>> net = wg.Net([[0, 0, 0], [1, 0, 0], [2, 0, 0]], springs=[[0, 1], [1, 2]],
    ...              q=[1.0, 3.0], loads=[[0, 0, 0], [0, 0, -1], [0, 0, 0]]).fix([0, 2])
    >>> X = wg.solve_linear(net).nodes
    >>> S = sensitivities(net, X)
    >>> S.shape
    (2, 3, 3)
    >>> S[:, 1, 0].tolist()  # the middle node's x = (q_0 x_0 + q_1 x_2) / (q_0 + q_1)
    [-0.375, 0.125]
    >>> S[:, 1, 2].tolist()  # its z = -1 / (q_0 + q_1)
    [0.0625, 0.0625]
    """
    X = _check(net, X, tol)
    m, n = len(net.springs), net.n_nodes
    S = np.zeros((m, n, 3))
    for c, (F, lu) in enumerate(linear_factors(net)):
        if lu is None:
            continue
        pos = np.full(n, -1)
        pos[F] = np.arange(len(F))
        for e, (i, j) in enumerate(net.springs):
            dR = np.zeros(len(F))
            d = X[i, c] - X[j, c]
            if pos[i] >= 0:
                dR[pos[i]] += d
            if pos[j] >= 0:
                dR[pos[j]] -= d
            S[e, F, c] = -lu.solve(dR)
    return S
