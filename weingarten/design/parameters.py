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
:func:`supports`, :func:`field`.  :class:`Parameters` joins several into one vector theta.

Examples
--------
One force density shared by the first two springs of a net and one per spring for the others:

>>> import weingarten as wg
>>> from weingarten.design import parameters
>>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
>>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0]).fix([0, 1])
>>> p = parameters.force_densities(groups=[0, 0, 1, 2], lower=0.1)
>>> p.values(net).tolist()  # a group's value: the mean of its springs' q (N/m)
[1.5, 3.0, 4.0]
"""

from __future__ import annotations

from dataclasses import dataclass
from dataclasses import field as dc_field

import numpy as np
import scipy.sparse as sps

from weingarten.design.equilibrium import field_owner, field_values, set_field_values
from weingarten.net import Net, coordinate_indices


@dataclass
class Parameter:
    """Values of one field of a net that an optimiser varies.

    Its values theta (p of them, one per group) are the field's own values, in the field's unit
    (N/m for q and T, N for S, loads and cable tensions, N/m^2 for pressures, m for positions and
    lengths).

    Attributes
    ----------
    field : str
        The field's name (see the module docstring).
    elements : array_like of int or None, default None
        The indices of the elements (or, for 'nodes' and 'loads', of the nodes) that vary; None:
        all.
    groups : array_like or str or None, default None
        One label per element (elements sharing a label share a value; for 'nodes' and 'loads'
        one per node is repeated over ``coords``); None: one value per element; 'shared': one
        value for them all.
    coords : str, default 'xyz'
        For 'nodes' and 'loads': the coordinates that vary ('xyz', 'z', ...).
    lower : float or None, default None
        The lower bound on the values (None: unbounded), in the field's unit.
    upper : float or None, default None
        The upper bound on the values (None: unbounded), in the field's unit.
    name : str, default ''
        The parameter's name in labels and messages (empty: the field's name).

    Raises
    ------
    ValueError
        When ``coords`` is empty or has letters other than x, y, z, or ``lower`` is not below
        ``upper`` (a value held fixed is not a parameter: leave those elements out).

    Examples
    --------
    >>> from weingarten.design.parameters import Parameter
    >>> p = Parameter("q", elements=[0, 2], lower=0.0)
    >>> p.name, p.lower, p.upper
    ('q', 0.0, None)
    """

    field: str
    elements: np.ndarray | None = None
    groups: np.ndarray | None = None
    coords: str = "xyz"
    lower: float | None = None
    upper: float | None = None
    name: str = ""
    _labels: np.ndarray = dc_field(default=None, repr=False)

    def __post_init__(self):
        """Check ``coords`` and the bounds, and name the parameter after its field by default."""
        coordinate_indices(self.coords, f"parameter {self.field!r}")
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
        """Return the flat indices into the field's values that vary.

        For 'nodes' and 'loads' the field's values are the (n, 3) array flattened, so node i's
        coordinate c is 3 i + c.

        Parameters
        ----------
        net : weingarten.Net
            The net whose field is indexed.

        Returns
        -------
        numpy.ndarray of int, shape (m_sel,)
            The indices, in the order of ``elements`` (and of ``coords`` within a node).

        Raises
        ------
        ValueError
            When the net has no such field, no element is selected, an element is out of range or
            selected twice, or (for 'nodes') a selected coordinate is free: only held coordinates
            (supports) are parameters, the equilibrium sets the free ones.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> from weingarten.design.parameters import Parameter
        >>> Parameter("q", elements=[3, 1]).indices(net).tolist()
        [3, 1]
        >>> Parameter("nodes", elements=[0, 1], coords="z").indices(net).tolist()
        [2, 5]
        """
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
        """Return the parameter index (0..p-1) of each selected element.

        Parameters
        ----------
        net : weingarten.Net
            The net whose field is indexed.

        Returns
        -------
        numpy.ndarray of int, shape (m_sel,)
            The index into theta of each of :meth:`indices`; the group labels are numbered in
            sorted order.

        Raises
        ------
        ValueError
            When ``groups`` is a string other than 'shared' or does not have one label per
            element, or :meth:`indices` raises.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> from weingarten.design.parameters import Parameter
        >>> Parameter("q", groups=["b", "a", "b", "c"]).labels(net).tolist()
        [1, 0, 1, 2]
        >>> Parameter("q", groups="shared").labels(net).tolist()
        [0, 0, 0, 0]
        """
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
        """Return the number p of values the parameter has (one per group).

        Parameters
        ----------
        net : weingarten.Net
            The net whose field is indexed.

        Returns
        -------
        int
            The number of values p.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> from weingarten.design.parameters import Parameter
        >>> Parameter("q", groups=[0, 0, 1, 1]).size(net)
        2
        """
        return int(self.labels(net).max()) + 1

    def matrix(self, net: Net) -> sps.csr_matrix:
        """Return the matrix P = d(field values)/d theta.

        Parameters
        ----------
        net : weingarten.Net
            The net whose field is indexed.

        Returns
        -------
        scipy.sparse.csr_matrix, shape (m_field, p)
            One 1 per selected value, in the column of its group; m_field is the number of the
            field's values (3n for 'nodes' and 'loads').

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> from weingarten.design.parameters import Parameter
        >>> Parameter("q", elements=[0, 1, 2], groups=[0, 0, 1]).matrix(net).toarray().tolist()
        [[1.0, 0.0], [1.0, 0.0], [0.0, 1.0], [0.0, 0.0]]
        """
        idx, lab = self.indices(net), self.labels(net)
        m = len(field_values(net, self.field))
        return sps.csr_matrix((np.ones(len(idx)), (idx, lab)), shape=(m, int(lab.max()) + 1))

    def values(self, net: Net) -> np.ndarray:
        """Return theta of the net as it is.

        Parameters
        ----------
        net : weingarten.Net
            The net whose field is read.

        Returns
        -------
        numpy.ndarray, shape (p,)
            One value per group, in the field's unit: the mean of its elements' values.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> from weingarten.design.parameters import Parameter
        >>> Parameter("q", groups=[0, 0, 1, 1]).values(net).tolist()
        [1.5, 3.5]
        """
        idx, lab = self.indices(net), self.labels(net)
        v = field_values(net, self.field)[idx]
        return np.bincount(lab, weights=v) / np.bincount(lab)

    def apply(self, net: Net, theta) -> None:
        """Set the field's selected values from theta, in place.

        Each selected element takes the value of its group.

        Parameters
        ----------
        net : weingarten.Net
            The net to change.
        theta : array_like, shape (p,)
            The values, in the field's unit.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> from weingarten.design.parameters import Parameter
        >>> Parameter("q", elements=[0, 1], groups="shared").apply(net, [5.0])
        >>> net.q.tolist()
        [5.0, 5.0, 3.0, 4.0]
        """
        theta = np.asarray(theta, float)
        idx, lab = self.indices(net), self.labels(net)
        v = field_values(net, self.field)
        v[idx] = theta[lab]
        set_field_values(net, self.field, v)

    def bounds(self, net: Net) -> list:
        """Return the bounds of each value, as scipy.optimize takes them.

        Parameters
        ----------
        net : weingarten.Net
            The net whose field is indexed.

        Returns
        -------
        list of tuple
            The p pairs (lower, upper), None on an unbounded side.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> from weingarten.design.parameters import Parameter
        >>> Parameter("q", groups=[0, 0, 1, 1], lower=0.1).bounds(net)
        [(0.1, None), (0.1, None)]
        """
        return [(self.lower, self.upper)] * self.size(net)

    def check(self, net: Net) -> None:
        """Check that the net has the field and that the selection is valid.

        Parameters
        ----------
        net : weingarten.Net
            The net to check against.

        Raises
        ------
        ValueError
            When no group of the net has a derivative with respect to the field, or
            :meth:`indices` raises.

        Examples
        --------
        >>> import weingarten as wg
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> from weingarten.design.parameters import Parameter
        >>> Parameter("q").check(net)
        >>> Parameter("triangle_stress").check(net)
        Traceback (most recent call last):
        ...
        ValueError: design: the net has no parameter field 'triangle_stress' (its fields: ...)
        """
        field_owner(net, self.field)
        self.indices(net)


def field(name, elements=None, groups=None, lower=None, upper=None) -> Parameter:
    """Return a parameter of any differentiable field of the net's element groups.

    ``type(group).DERIVATIVES`` lists the fields of a group, e.g. ``"stress_law.T0"`` or
    ``"elastic_length"``.

    Parameters
    ----------
    name : str
        The field's name.
    elements : array_like of int or None, default None
        The indices of the elements that vary (None: all).
    groups : array_like or str or None, default None
        One label per element (elements sharing a label share a value); None: one value per
        element; 'shared': one value for them all.
    lower : float or None, default None
        The lower bound, in the field's unit (None: unbounded).
    upper : float or None, default None
        The upper bound, in the field's unit (None: unbounded).

    Returns
    -------
    Parameter
        The parameter of field ``name``.

    Examples
    --------
    >>> from weingarten.design import parameters
    >>> p = parameters.field("stress_law.T0", groups="shared", lower=0.0)
    >>> p.field, p.groups, p.lower
    ('stress_law.T0', 'shared', 0.0)
    """
    return Parameter(name, elements, groups, lower=lower, upper=upper)


def force_densities(springs=None, groups=None, lower=None, upper=None) -> Parameter:
    """Return the force densities q (N/m) of the given springs as a parameter.

    One value per spring, or one per group label.

    Parameters
    ----------
    springs : array_like of int or None, default None
        The indices of the springs that vary (None: all).
    groups : array_like or str or None, default None
        One label per spring (those sharing a label share a value); None: one value per spring;
        'shared': one value for them all.
    lower : float or None, default None
        The lower bound (N/m; None: unbounded).
    upper : float or None, default None
        The upper bound (N/m; None: unbounded).

    Returns
    -------
    Parameter
        The parameter of field ``"q"``.

    Examples
    --------
    >>> from weingarten.design import parameters
    >>> p = parameters.force_densities([0, 1, 2], groups=[0, 0, 1], lower=0.1)
    >>> p.field, p.lower
    ('q', 0.1)
    """
    return Parameter("q", springs, groups, lower=lower, upper=upper)


def film_stress(triangles=None, groups=None, lower=None, upper=None) -> Parameter:
    """Return the isotropic stress T (N/m) of film triangles as a parameter.

    The triangles' stress law is the constant one.

    Parameters
    ----------
    triangles : array_like of int or None, default None
        The indices of the film triangles that vary (None: all).
    groups : array_like or str or None, default None
        One label per triangle (those sharing a label share a value); None: one value per triangle;
        'shared': one value for them all.
    lower : float or None, default None
        The lower bound (N/m; None: unbounded).
    upper : float or None, default None
        The upper bound (N/m; None: unbounded).

    Returns
    -------
    Parameter
        The parameter of field ``"triangle_stress"``.

    Examples
    --------
    >>> from weingarten.design import parameters
    >>> parameters.film_stress(groups="shared").field
    'triangle_stress'
    """
    return Parameter("triangle_stress", triangles, groups, lower=lower, upper=upper)


def fold_stress(folds=None, groups=None, lower=None, upper=None) -> Parameter:
    """Return the tension coefficients S (N) of Appendix D folds as a parameter.

    Parameters
    ----------
    folds : array_like of int or None, default None
        The indices of the folds that vary (None: all).
    groups : array_like or str or None, default None
        One label per fold (those sharing a label share a value); None: one value per fold;
        'shared': one value for them all.
    lower : float or None, default None
        The lower bound (N; None: unbounded).
    upper : float or None, default None
        The upper bound (N; None: unbounded).

    Returns
    -------
    Parameter
        The parameter of field ``"fold_S"``.

    Examples
    --------
    >>> from weingarten.design import parameters
    >>> parameters.fold_stress([0, 1]).field
    'fold_S'
    """
    return Parameter("fold_S", folds, groups, lower=lower, upper=upper)


def pressures(triangles=None, groups=None, lower=None, upper=None) -> Parameter:
    """Return the pressure p (N/m^2) of film triangles as a parameter.

    The triangles' pressure law is the constant one.

    Parameters
    ----------
    triangles : array_like of int or None, default None
        The indices of the film triangles that vary (None: all).
    groups : array_like or str or None, default None
        One label per triangle (those sharing a label share a value); None: one value per triangle;
        'shared': one value for them all.
    lower : float or None, default None
        The lower bound (N/m^2; None: unbounded).
    upper : float or None, default None
        The upper bound (N/m^2; None: unbounded).

    Returns
    -------
    Parameter
        The parameter of field ``"triangle_pressure"``.

    Examples
    --------
    >>> from weingarten.design import parameters
    >>> parameters.pressures(groups="shared").field
    'triangle_pressure'
    """
    return Parameter("triangle_pressure", triangles, groups, lower=lower, upper=upper)


def cable_tensions(cables=None, groups=None, lower=None, upper=None) -> Parameter:
    """Return the tension T_c (N) of constant-tension cables as a parameter.

    Parameters
    ----------
    cables : array_like of int or None, default None
        The indices of the cable segments that vary (None: all).
    groups : array_like or str or None, default None
        One label per cable segment (those sharing a label share a value); None: one value per
        segment; 'shared': one value for them all.
    lower : float or None, default None
        The lower bound (N; None: unbounded).
    upper : float or None, default None
        The upper bound (N; None: unbounded).

    Returns
    -------
    Parameter
        The parameter of field ``"cable_tension"``.

    Examples
    --------
    >>> from weingarten.design import parameters
    >>> parameters.cable_tensions(lower=0.0).field
    'cable_tension'
    """
    return Parameter("cable_tension", cables, groups, lower=lower, upper=upper)


def bar_lengths(bars=None, groups=None, lower=None, upper=None) -> Parameter:
    """Return the length L0 (m) of bars of prescribed length as a parameter.

    Parameters
    ----------
    bars : array_like of int or None, default None
        The indices of the bars that vary (None: all).
    groups : array_like or str or None, default None
        One label per bar (those sharing a label share a value); None: one value per bar;
        'shared': one value for them all.
    lower : float or None, default None
        The lower bound (m; None: unbounded).
    upper : float or None, default None
        The upper bound (m; None: unbounded).

    Returns
    -------
    Parameter
        The parameter of field ``"bar_length"``.

    Examples
    --------
    >>> from weingarten.design import parameters
    >>> parameters.bar_lengths([0], lower=0.5, upper=2.0).field
    'bar_length'
    """
    return Parameter("bar_length", bars, groups, lower=lower, upper=upper)


def loads(nodes=None, coords="xyz", groups=None, lower=None, upper=None) -> Parameter:
    """Return the nodal loads (N) of the given nodes in the given coordinates as a parameter.

    Parameters
    ----------
    nodes : array_like of int or None, default None
        The nodes whose loads vary (None: all).
    coords : str, default 'xyz'
        The coordinates that vary ('xyz', 'z', ...).
    groups : array_like or str or None, default None
        One label per node (repeated over ``coords``) or per selected coordinate (those sharing
        a label share a value); None: one value per selected coordinate; 'shared': one value for
        them all.
    lower : float or None, default None
        The lower bound (N; None: unbounded).
    upper : float or None, default None
        The upper bound (N; None: unbounded).

    Returns
    -------
    Parameter
        The parameter of field ``"loads"``.

    Examples
    --------
    >>> from weingarten.design import parameters
    >>> p = parameters.loads([4], "z")
    >>> p.field, p.coords
    ('loads', 'z')
    """
    return Parameter("loads", nodes, groups, coords, lower, upper)


def supports(nodes, coords="xyz", groups=None, lower=None, upper=None) -> Parameter:
    """Return the positions (m) of held coordinates (supports) of the given nodes as a parameter.

    Only held coordinates are parameters: :meth:`Parameter.indices` refuses a free one.

    Parameters
    ----------
    nodes : array_like of int
        The supported nodes whose positions vary.
    coords : str, default 'xyz'
        The held coordinates that vary ('xyz', 'z', ...).
    groups : array_like or str or None, default None
        One label per node (repeated over ``coords``) or per selected coordinate (those sharing
        a label share a value); None: one value per selected coordinate; 'shared': one value for
        them all.
    lower : float or None, default None
        The lower bound (m; None: unbounded).
    upper : float or None, default None
        The upper bound (m; None: unbounded).

    Returns
    -------
    Parameter
        The parameter of field ``"nodes"``.

    Examples
    --------
    >>> from weingarten.design import parameters
    >>> p = parameters.supports([0, 1], "z", groups="shared")
    >>> p.field, p.coords, p.groups
    ('nodes', 'z', 'shared')
    """
    return Parameter("nodes", nodes, groups, coords, lower, upper)


class Parameters:
    """Several parameters as one vector theta (their values concatenated).

    Parameters
    ----------
    params : Parameter or iterable of Parameter
        The parameters, in the order of their values in theta.
    net : weingarten.Net
        The net they belong to (each is checked against it).

    Attributes
    ----------
    items : list of Parameter
        The parameters.
    sizes : list of int
        The number of values of each.
    offsets : numpy.ndarray of int, shape (len(items) + 1,)
        Where each parameter's values start in theta (and, last, the size of theta).
    matrices : list of scipy.sparse.csr_matrix
        Each parameter's :meth:`Parameter.matrix` (m_field x p_i).
    field_sizes : dict
        The number of values of each field the parameters vary (the rows of their matrices), by
        field name in sorted order.

    Raises
    ------
    ValueError
        When there are no parameters, one of them does not fit the net (:meth:`Parameter.check`),
        or two of them vary the same value of a field.

    Examples
    --------
    >>> import weingarten as wg
    >>> from weingarten.design import parameters
    >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
    >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
    ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
    >>> prm = parameters.Parameters(
    ...     [parameters.force_densities([0, 1], groups="shared"), parameters.loads([4], "z")], net)
    >>> prm.sizes, prm.offsets.tolist(), prm.field_sizes
    ([1, 1], [0, 1, 2], {'loads': 15, 'q': 4})
    >>> parameters.Parameters([parameters.force_densities(), parameters.force_densities([0])], net)
    Traceback (most recent call last):
    ...
    ValueError: design: two parameters vary the same value of 'q'
    """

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
        """The number of values p of theta.

        Returns
        -------
        int
            The sum of the parameters' sizes.

        Examples
        --------
        >>> import weingarten as wg
        >>> from weingarten.design import parameters
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> prm = parameters.Parameters([parameters.force_densities([0, 1], groups="shared"),
        ...                              parameters.loads([4], "z")], net)
        >>> prm.size
        2
        """
        return int(self.offsets[-1])

    @property
    def fields(self) -> list:
        """The names of the fields the parameters vary, sorted.

        Returns
        -------
        list of str
            The keys of ``field_sizes``.

        Examples
        --------
        >>> import weingarten as wg
        >>> from weingarten.design import parameters
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> prm = parameters.Parameters([parameters.force_densities([0, 1], groups="shared"),
        ...                              parameters.loads([4], "z")], net)
        >>> prm.fields
        ['loads', 'q']
        """
        return list(self.field_sizes)

    def values(self, net: Net) -> np.ndarray:
        """Return theta of the net as it is: every parameter's :meth:`Parameter.values`, joined.

        Parameters
        ----------
        net : weingarten.Net
            The net whose fields are read.

        Returns
        -------
        numpy.ndarray, shape (p,)
            The values, each in its field's unit.

        Examples
        --------
        >>> import weingarten as wg
        >>> from weingarten.design import parameters
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> prm = parameters.Parameters([parameters.force_densities([0, 1], groups="shared"),
        ...                              parameters.loads([4], "z")], net)
        >>> prm.values(net).tolist()  # the mean q of springs 0 and 1 (N/m), the load (N)
        [1.5, -1.0]
        """
        return np.concatenate([p.values(net) for p in self.items])

    def apply(self, net: Net, theta) -> Net:
        """Return a copy of the net with theta applied.

        Parameters
        ----------
        net : weingarten.Net
            The net (left unchanged).
        theta : array_like, shape (p,)
            The values, each in its field's unit.

        Returns
        -------
        weingarten.Net
            The copy, each parameter's values set by :meth:`Parameter.apply`.

        Examples
        --------
        >>> import weingarten as wg
        >>> from weingarten.design import parameters
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> prm = parameters.Parameters([parameters.force_densities([0, 1], groups="shared"),
        ...                              parameters.loads([4], "z")], net)
        >>> out = prm.apply(net, [2.0, -3.0])
        >>> out.q.tolist(), out.loads[4].tolist(), net.q.tolist()
        ([2.0, 2.0, 3.0, 4.0], [0.0, 0.0, -3.0], [1.0, 2.0, 3.0, 4.0])
        """
        out = net.copy()
        for p, a, b in zip(self.items, self.offsets[:-1], self.offsets[1:]):
            p.apply(out, theta[a:b])
        return out

    def bounds(self, net: Net) -> list:
        """Return the bounds of every value of theta, as scipy.optimize takes them.

        Parameters
        ----------
        net : weingarten.Net
            The net the parameters belong to.

        Returns
        -------
        list of tuple
            The p pairs (lower, upper), None on an unbounded side.

        Examples
        --------
        >>> import weingarten as wg
        >>> from weingarten.design import parameters
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> prm = parameters.Parameters([parameters.force_densities([0, 1], groups="shared"),
        ...                              parameters.loads([4], "z")], net)
        >>> prm.bounds(net)
        [(None, None), (None, None)]
        """
        return [b for p in self.items for b in p.bounds(net)]

    def gather(self, by_field: dict) -> np.ndarray:
        """Return derivatives with respect to theta from derivatives with respect to whole fields.

        The chain rule through each parameter's matrix P: d/d theta_i = d/d field @ P_i.

        Parameters
        ----------
        by_field : dict
            The derivatives of r quantities with respect to each field in ``fields``, by field name:
            arrays or sparse matrices of shape (r, m_field).

        Returns
        -------
        numpy.ndarray, shape (r, p)
            The derivatives with respect to theta, the parameters' columns in order.

        Examples
        --------
        >>> import weingarten as wg
        >>> from weingarten.design import parameters
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> prm = parameters.Parameters([parameters.force_densities([0, 1], groups="shared"),
        ...                              parameters.loads([4], "z")], net)
        >>> import numpy as np
        >>> d = {"q": np.array([[1.0, 2.0, 3.0, 4.0]]), "loads": np.arange(15.0)[None]}
        >>> prm.gather(d).tolist()  # q_0 + q_1 shared, the z load of node 4
        [[3.0, 14.0]]
        """
        return np.concatenate(
            [np.asarray(by_field[p.field] @ P) for p, P in zip(self.items, self.matrices)], axis=1
        )

    def labels(self) -> list:
        """Return a name for every value of theta.

        Returns
        -------
        list of str
            ``"name[k]"`` for the k-th value of each parameter.

        Examples
        --------
        >>> import weingarten as wg
        >>> from weingarten.design import parameters
        >>> X = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]]
        >>> net = wg.Net(X, springs=[[0, 4], [1, 4], [2, 4], [3, 4]], q=[1.0, 2.0, 3.0, 4.0],
        ...              loads=[[0, 0, 0]] * 4 + [[0, 0, -1]]).fix([0, 1, 2, 3])
        >>> prm = parameters.Parameters([parameters.force_densities([0, 1], groups="shared"),
        ...                              parameters.loads([4], "z")], net)
        >>> prm.labels()
        ['q[0]', 'loads[0]']
        """
        return [f"{p.name}[{k}]" for p, s in zip(self.items, self.sizes) for k in range(s)]
