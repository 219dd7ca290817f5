"""The peer solvers: COMPAS's dynamic relaxation (compas_dr) and force density method (compas_fd).

They are the peers of the report's work-precision diagrams and of benchmarks/bench_compas.py,
installed by the ``bench`` extra (pip install -e ".[bench]").  Both take springs-only nets with
fixed nodes and loads (a zero-length spring of tension coefficient q is an edge of force density
q); anything else is a ValueError.

::

    available()                names of the installed peers
    compas_dr_solve(net, tol)  -> (positions (n, 3), iterations, capped)  compas_dr.solvers.dr_numpy
    compas_fd_solve(net)       -> positions (n, 3)                        compas_fd.solvers.fd_numpy

compas_dr stops on the 2-norm of its free residual vector (tol1, in N) and on the node
displacement (tol2); it is given tol1 = tol x the largest member force and tol2 = 0, so that it
stops on forces, like weingarten.relax.  The residual it then reaches in our definition (largest
out-of-balance force at a node over the largest member force) is what its points are plotted
against (:func:`residual_of`).

Examples
--------
>>> from weingarten.solvers import peers
>>> set(peers.available()) <= set(peers.PEERS)
True
"""

from __future__ import annotations

import importlib.util

import numpy as np

from weingarten.elements.springs import spring_forces_ref
from weingarten.net import Net
from weingarten.solvers.direct import stiffness

PEERS = ("compas-dr", "compas-fd")


def available() -> list[str]:
    """Return the names of the installed peers.

    Returns
    -------
    list of str
        The names in :data:`PEERS` ('compas-dr', 'compas-fd') whose package (compas_dr, compas_fd)
        can be imported, in that order.

    Examples
    --------
    >>> from weingarten.solvers.peers import available
    >>> [p for p in available() if p not in ("compas-dr", "compas-fd")]
    []
    """
    mods = {"compas-dr": "compas_dr", "compas-fd": "compas_fd"}
    return [p for p in PEERS if importlib.util.find_spec(mods[p]) is not None]


def _springs_only(net: Net, who: str):
    if set(net.features) - {"springs", "loads"}:
        raise ValueError(
            f"{who} takes springs-only nets with fixed nodes and loads, not {net.features}"
        )
    if np.any(net.fixed.any(axis=1) & ~net.fixed.all(axis=1)):
        raise ValueError(
            f"{who} fixes whole nodes only; this net has nodes held in some coordinates"
        )
    net.validate()
    return [int(i) for i in np.flatnonzero(net.fixed.all(axis=1))]


def residual_of(net: Net, X) -> float:
    """Return our residual of positions X: the largest |f| at a free node over the largest q L.

    f is the nodal load plus the spring forces, zero at held coordinates; q L is a spring's tension
    (N) at X.  The peers' results are plotted against this residual.

    Parameters
    ----------
    net : weingarten.Net
        A springs-only net with loads.
    X : array_like, shape (n, 3)
        The positions (m).

    Returns
    -------
    float
        The ratio max_i |f_i| / max q L over the springs (dimensionless).

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.solvers.peers import residual_of
    >>> net = wg.Net([[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]],
    ...              q=[1.0, 1.0], loads=[[0, 0, 0], [0, 0, -1], [0, 0, 0]]).fix([0, 2])
    >>> residual_of(net, [[0, 0, 0], [1, 0, -0.5], [2, 0, 0]])
    0.0
    >>> round(residual_of(net, net.nodes), 6)
    1.387274
    """
    X = np.asarray(X, float)
    edges, q = stiffness(net)  # a springs-only net's: its springs and their q
    d = X[edges[:, 1]] - X[edges[:, 0]]
    f = net.loads + spring_forces_ref(X, edges, q)
    f[net.fixed] = 0.0
    return float(np.linalg.norm(f, axis=1).max() / (q * np.linalg.norm(d, axis=1)).max())


def compas_dr_solve(net: Net, tol: float, kmax: int = 20000):
    """Relax a springs-only net by the dynamic relaxation of compas_dr (``dr_numpy``).

    ``compas_dr.solvers.dr_numpy`` is given tol1 = ``tol`` x the largest member force (q L at the
    net's positions, N) and tol2 = 0, so that it stops on forces.

    Parameters
    ----------
    net : weingarten.Net
        A springs-only net with loads whose held nodes are held in all three coordinates.
    tol : float
        The relative tolerance on forces.
    kmax : int, default 20000
        The iteration cap of compas_dr.

    Returns
    -------
    positions : numpy.ndarray, shape (n, 3)
        The positions compas_dr reached (m).
    iterations : int
        The iterations it took.
    capped : bool
        True when it stopped at the cap ``kmax``.

    Raises
    ------
    ValueError
        When the net has features other than springs and loads, holds a node in some coordinates
        but not all, or fails ``net.validate()`` (checked before compas_dr is imported).
    ImportError
        When compas_dr is not installed.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.solvers.peers import compas_dr_solve
    >>> net = wg.Net([[0, 0, 0], [0.3, 0.2, 0.5], [2, 0, 0]], springs=[[0, 1], [1, 2]],
    ...              q=[1.0, 1.0]).fix([0, 2]).fix(1, "z")
    >>> compas_dr_solve(net, 1e-6)
    Traceback (most recent call last):
    ...
    ValueError: compas_dr fixes whole nodes only; this net has nodes held in some ...
    """
    fixed = _springs_only(
        net, "compas_dr"
    )  # before the import: a bad net is a ValueError either way
    from compas_dr.numdata import InputData
    from compas_dr.solvers import dr_numpy

    edges, q = stiffness(net)
    fmax = float(
        (q * np.linalg.norm(net.nodes[edges[:, 1]] - net.nodes[edges[:, 0]], axis=1)).max()
    )
    data = InputData(
        vertices=net.nodes.tolist(),
        edges=[tuple(map(int, e)) for e in edges],
        fixed=fixed,
        loads=net.loads.tolist(),
        qpre=q.tolist(),
    )
    its = [0]

    def cb(k, x, crit1, crit2, args):
        its[0] = k + 1

    res = dr_numpy(data, kmax=kmax, tol1=tol * fmax, tol2=0.0, callback=cb)
    return np.asarray(res.xyz, float), its[0], its[0] >= kmax


def compas_fd_solve(net: Net):
    """Solve a springs-only net by the force density method of compas_fd (``fd_numpy``).

    The positions are those of ``compas_fd.solvers.fd_numpy``.

    Parameters
    ----------
    net : weingarten.Net
        A springs-only net with loads whose held nodes are held in all three coordinates; each
        spring's q (N/m) is its edge's force density.

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        The equilibrium positions compas_fd computes (m).

    Raises
    ------
    ValueError
        When the net has features other than springs and loads, holds a node in some coordinates
        but not all, or fails ``net.validate()`` (checked before compas_fd is imported).
    ImportError
        When compas_fd is not installed.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.solvers.peers import compas_fd_solve
    >>> film = wg.Net([[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles=[[0, 1, 2]],
    ...               triangle_stress=1.0).fix([0, 1, 2])
    >>> compas_fd_solve(film)
    Traceback (most recent call last):
    ...
    ValueError: compas_fd takes springs-only nets with fixed nodes and loads, not ...
    """
    fixed = _springs_only(net, "compas_fd")
    from compas_fd.solvers import fd_numpy

    edges, q = stiffness(net)
    res = fd_numpy(
        vertices=net.nodes.tolist(),
        fixed=fixed,
        edges=[tuple(map(int, e)) for e in edges],
        forcedensities=q.tolist(),
        loads=net.loads.tolist(),
    )
    return np.asarray(res.vertices, float)
