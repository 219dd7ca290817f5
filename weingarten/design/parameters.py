"""Design parameters: which values of a net an optimiser may change.

A :class:`Parameter` is a field of the net (``"q"`` of springs, ``"triangle_stress"``, ``"fold_S"``,
``"triangle_pressure"``, ``"cable_tension"``, ``"bar_length"``, ``"elastic_length"``, a law's
``"stress_law.T0"``, ..., the nodal ``"loads"`` or the held coordinates ``"nodes"``), the elements
of it that vary, and how they are grouped: elements with the same group label share one value (one
shared force density for a whole arch, one per family of cables, ...).  Its values theta are the
field's values themselves (N/m for q, N/m for T, N for S, m for positions and lengths, N for loads),
bounded by ``lower`` and ``upper``.

Constructors named after what they vary: :func:`force_densities`, :func:`film_stress`,
:func:`fold_stress`, :func:`pressures`, :func:`cable_tensions`, :func:`bar_lengths`, :func:`loads`,
:func:`supports`, :func:`field`.
"""

from __future__ import annotations

from dataclasses import dataclass
from dataclasses import field as dc_field

import numpy as np
import scipy.sparse as sps

from weingarten.design.equilibrium import field_owner, field_values, set_field_values
from weingarten.net import Net


@dataclass
class Parameter:
    """Values of one field of a net that an optimiser varies.

    field     the field's name (see the module docstring)
    elements  the indices of the elements (or, for 'nodes' and 'loads', of the nodes) that vary;
              None: all
    groups    one label per element (elements sharing a label share a value); None: one value per
              element; 'shared': one value for them all
    coords    for 'nodes' and 'loads': the coordinates that vary ('xyz', 'z', ...)
    lower, upper  bounds on the values (None: unbounded)"""

    field: str
    elements: np.ndarray | None = None
    groups: np.ndarray | None = None
    coords: str = "xyz"
    lower: float | None = None
    upper: float | None = None
    name: str = ""
    _labels: np.ndarray = dc_field(default=None, repr=False)

    def __post_init__(self):
        if set(self.coords) - set("xyz") or not self.coords:
            raise ValueError(
                f"parameter {self.field!r}: coords must be letters of 'xyz', got {self.coords!r}"
            )
        if self.lower is not None and self.upper is not None and not self.lower < self.upper:
            raise ValueError(
                f"parameter {self.field!r}: lower bound {self.lower} is not below the upper bound "
                f"{self.upper}"
                + (
                    " (a value held fixed is not a parameter: leave those elements out)"
                    if self.lower == self.upper
                    else ""
                )
            )
        self.name = self.name or self.field

    # ---------------------------------------------------------------- the map theta -> field values
    def indices(self, net: Net) -> np.ndarray:
        """The flat indices into the field's values that vary (m_sel,)."""
        m = len(field_values(net, self.field))
        if self.field in ("nodes", "loads"):
            nodes = (
                np.arange(net.n_nodes)
                if self.elements is None
                else np.atleast_1d(np.asarray(self.elements))
            )
            cols = ["xyz".index(c) for c in self.coords]
            idx = (3 * nodes.astype(np.int64)[:, None] + np.array(cols)).ravel()
        else:
            idx = (
                np.arange(m)
                if self.elements is None
                else np.atleast_1d(np.asarray(self.elements, np.int64))
            )
        if len(idx) == 0:
            raise ValueError(f"parameter {self.name!r}: no elements selected")
        if idx.min() < 0 or idx.max() >= m:
            raise ValueError(
                f"parameter {self.name!r}: element {int(idx[(idx < 0) | (idx >= m)][0])} is out of "
                f"range (the field has {m} values)"
            )
        if len(np.unique(idx)) != len(idx):
            raise ValueError(f"parameter {self.name!r}: an element is selected twice")
        if self.field == "nodes":
            free = ~net.fixed.reshape(-1)[idx]
            if free.any():
                i = int(idx[np.argmax(free)])
                raise ValueError(
                    f"parameter {self.name!r}: node {i // 3} is free in {'xyz'[i % 3]}; only held "
                    f"coordinates (supports) are parameters, the equilibrium sets the free ones"
                )
        return idx

    def labels(self, net: Net) -> np.ndarray:
        """The parameter index (0..p-1) of each selected element."""
        idx = self.indices(net)
        if self.groups is None:
            return np.arange(len(idx))
        if isinstance(self.groups, str):
            if self.groups != "shared":
                raise ValueError(
                    f"parameter {self.name!r}: groups is 'shared', None or one label per element, "
                    f"got {self.groups!r}"
                )
            return np.zeros(len(idx), np.int64)
        g = np.asarray(self.groups)
        if self.field in ("nodes", "loads") and len(g) == len(idx) // len(self.coords):
            g = np.repeat(g, len(self.coords))
        if g.shape != (len(idx),):
            raise ValueError(
                f"parameter {self.name!r}: groups needs one label per element ({len(idx)}), got "
                f"shape {g.shape}"
            )
        return np.unique(g, return_inverse=True)[1].reshape(-1)

    def size(self, net: Net) -> int:
        return int(self.labels(net).max()) + 1

    def matrix(self, net: Net) -> sps.csr_matrix:
        """P (m_field x p): d(field values)/d theta."""
        idx, lab = self.indices(net), self.labels(net)
        m = len(field_values(net, self.field))
        return sps.csr_matrix((np.ones(len(idx)), (idx, lab)), shape=(m, int(lab.max()) + 1))

    def values(self, net: Net) -> np.ndarray:
        """theta of the net as it is (a group's value: the mean of its elements' values)."""
        idx, lab = self.indices(net), self.labels(net)
        v = field_values(net, self.field)[idx]
        return np.bincount(lab, weights=v) / np.bincount(lab)

    def apply(self, net: Net, theta) -> None:
        """Set the field's selected values from theta (p,) (in place)."""
        theta = np.asarray(theta, float)
        idx, lab = self.indices(net), self.labels(net)
        v = field_values(net, self.field)
        v[idx] = theta[lab]
        set_field_values(net, self.field, v)

    def bounds(self, net: Net) -> list:
        return [(self.lower, self.upper)] * self.size(net)

    def check(self, net: Net) -> None:
        field_owner(net, self.field)
        self.indices(net)


def field(name, elements=None, groups=None, lower=None, upper=None) -> Parameter:
    """Any differentiable field of the net's element groups (``type(group).DERIVATIVES`` lists
    them)."""
    return Parameter(name, elements, groups, lower=lower, upper=upper)


def force_densities(springs=None, groups=None, lower=None, upper=None) -> Parameter:
    """q (N/m) of the given springs (default all), one per spring or one per group label."""
    return Parameter("q", springs, groups, lower=lower, upper=upper)


def film_stress(triangles=None, groups=None, lower=None, upper=None) -> Parameter:
    """The isotropic stress T (N/m) of film triangles (constant stress law)."""
    return Parameter("triangle_stress", triangles, groups, lower=lower, upper=upper)


def fold_stress(folds=None, groups=None, lower=None, upper=None) -> Parameter:
    """S (N) of Appendix D folds."""
    return Parameter("fold_S", folds, groups, lower=lower, upper=upper)


def pressures(triangles=None, groups=None, lower=None, upper=None) -> Parameter:
    """The pressure p (N/m^2) of film triangles (constant pressure law)."""
    return Parameter("triangle_pressure", triangles, groups, lower=lower, upper=upper)


def cable_tensions(cables=None, groups=None, lower=None, upper=None) -> Parameter:
    """The tension T_c (N) of constant-tension cables."""
    return Parameter("cable_tension", cables, groups, lower=lower, upper=upper)


def bar_lengths(bars=None, groups=None, lower=None, upper=None) -> Parameter:
    """The length L0 (m) of bars of prescribed length."""
    return Parameter("bar_length", bars, groups, lower=lower, upper=upper)


def loads(nodes=None, coords="xyz", groups=None, lower=None, upper=None) -> Parameter:
    """Nodal loads (N) of the given nodes in the given coordinates."""
    return Parameter("loads", nodes, groups, coords, lower, upper)


def supports(nodes, coords="xyz", groups=None, lower=None, upper=None) -> Parameter:
    """The positions (m) of held coordinates (supports) of the given nodes."""
    return Parameter("nodes", nodes, groups, coords, lower, upper)


class Parameters:
    """Several parameters as one vector theta (their values concatenated)."""

    def __init__(self, params, net: Net):
        self.items = [params] if isinstance(params, Parameter) else list(params)
        if not self.items:
            raise ValueError("design: no parameters to vary")
        for p in self.items:
            p.check(net)
        self.sizes = [p.size(net) for p in self.items]
        self.offsets = np.concatenate([[0], np.cumsum(self.sizes)]).astype(int)
        self.matrices = [p.matrix(net) for p in self.items]
        #: the number of values of each field the parameters vary (the rows of their matrices)
        self.field_sizes = {
            p.field: P.shape[0]
            for p, P in sorted(zip(self.items, self.matrices), key=lambda t: t[0].field)
        }
        seen = {}
        for p, P in zip(self.items, self.matrices):
            rows = set(np.flatnonzero(np.asarray(P.sum(axis=1)).ravel()).tolist())
            if rows & seen.get(p.field, set()):
                raise ValueError(f"design: two parameters vary the same value of {p.field!r}")
            seen.setdefault(p.field, set()).update(rows)

    @property
    def size(self) -> int:
        return int(self.offsets[-1])

    @property
    def fields(self) -> list:
        return list(self.field_sizes)

    def values(self, net: Net) -> np.ndarray:
        return np.concatenate([p.values(net) for p in self.items])

    def apply(self, net: Net, theta) -> Net:
        """A copy of net with theta applied."""
        out = net.copy()
        for p, a, b in zip(self.items, self.offsets[:-1], self.offsets[1:]):
            p.apply(out, theta[a:b])
        return out

    def bounds(self, net: Net) -> list:
        return [b for p in self.items for b in p.bounds(net)]

    def gather(self, by_field: dict) -> np.ndarray:
        """d/d theta (r x p) from derivatives with respect to whole fields {name: (r x m_field)}."""
        return np.concatenate(
            [np.asarray(by_field[p.field] @ P) for p, P in zip(self.items, self.matrices)], axis=1
        )

    def labels(self) -> list:
        return [f"{p.name}[{k}]" for p, s in zip(self.items, self.sizes) for k in range(s)]
