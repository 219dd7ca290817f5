"""The two height laws of film triangles: the isotropic stress T(z) and a hydrostatic pressure p(z).

Each is written once and used by the kernels (numba), the Newton reference and the scenes (numpy,
through ``py_func``):

- the isotropic stress of a soap film under its own weight, T(z) = T0 + w (z - z0) (N/m): the
  paper's tangential equilibrium T,_b = w z,_b ("A soap film subject to its own weight"), the
  generated closed form ``soap_T`` of ``derivations/``;
- a hydrostatic fill, p(z) = p0 + gamma (z - z0) (N/m^2, gamma in N/m^3, along the triangle
  normal): the pressure of Figures 9-10's bridge.

Both are evaluated at a triangle's centroid height and re-evaluated as the nodes move.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import ClassVar

import numpy as np

from weingarten._generated.closed_forms import soap_T
from weingarten._numba import jit
from weingarten.elements.base import check_keys


@jit
def hydrostatic_p(z, p0, gamma, z0):
    """Return the pressure p(z) = p0 + gamma (z - z0) of a fill of unit weight gamma.

    Parameters
    ----------
    z : float or numpy.ndarray
        Heights (m).
    p0 : float
        The pressure at z0 (N/m^2).
    gamma : float
        The fill's unit weight (N/m^3).
    z0 : float
        The reference height (m).

    Returns
    -------
    float or numpy.ndarray
        The pressure (N/m^2), of the shape of z.

    Examples
    --------
    >>> from weingarten.elements.laws import hydrostatic_p
    >>> hydrostatic_p(2.0, 1.0, 10.0, 0.5)
    16.0
    """
    return p0 + gamma * (z - z0)


class _Law:
    """A linear law of the centroid height.

    Its kind is checked against ``KINDS`` and its parameters made finite floats.
    """

    NAME: ClassVar[str] = ""
    KINDS: ClassVar[tuple] = ()

    def __post_init__(self):
        if self.kind not in self.KINDS:
            raise ValueError(f"{self.NAME}: unknown kind {self.kind!r} ({' or '.join(self.KINDS)})")
        for f in fields(self):
            if f.name == "kind":
                continue
            v = float(getattr(self, f.name))
            if not np.isfinite(v):
                raise ValueError(f"{self.NAME}: {f.name} is not finite ({v})")
            setattr(self, f.name, v)

    @property
    def varies(self) -> bool:
        """Whether the law depends on the height (any kind but ``"constant"``).

        Returns
        -------
        bool
            True for a law of the height.
        """
        return self.kind != "constant"

    def as_dict(self) -> dict:
        """Return the law's fields by name (its JSON form).

        Returns
        -------
        dict
            ``kind`` and the parameters.
        """
        return {f.name: getattr(self, f.name) for f in fields(self)}

    @classmethod
    def of(cls, value):
        """Return a law from a law or a dict of its fields.

        Parameters
        ----------
        value : _Law or dict
            The law, or its fields by name.

        Returns
        -------
        _Law
            The law (value itself when it is one).

        Raises
        ------
        ValueError
            For a dict with an unknown key, or a value that is neither.
        """
        if isinstance(value, cls):
            return value
        if isinstance(value, dict):
            from dataclasses import fields

            check_keys(value, [f.name for f in fields(cls)], f"{cls.NAME}: ")
            return cls(**value)
        raise ValueError(f"{cls.NAME}: expected a {cls.__name__} or a dict, got {value!r:.60}")


@dataclass
class StressLaw(_Law):
    """How a triangle's isotropic stress is set.

    Constant (the per-triangle ``triangle_stress``), or T(z) = T0 + w (z - z0) at its centroid (a
    soap film under its own weight).  The fields are the constructor's arguments, in order.

    Attributes
    ----------
    kind : str, default "constant"
        ``"constant"`` or ``"own-weight"``.
    T0 : float, default 0.0
        The stress at z0 (N/m).
    w : float, default 0.0
        The film's own weight per unit area (N/m^2): the slope dT/dz.
    z0 : float, default 0.0
        The reference height (m).

    Raises
    ------
    ValueError
        For an unknown kind or a parameter that is not finite.

    Examples
    --------
    >>> from weingarten.elements.laws import StressLaw
    >>> law = StressLaw("own-weight", T0=1.0, w=2.0)
    >>> law.varies, law.as_dict()
    (True, {'kind': 'own-weight', 'T0': 1.0, 'w': 2.0, 'z0': 0.0})
    >>> StressLaw("weight")
    Traceback (most recent call last):
    ...
    ValueError: stress_law: unknown kind 'weight' (constant or own-weight)
    """

    NAME: ClassVar[str] = "stress_law"
    KINDS: ClassVar[tuple] = ("constant", "own-weight")
    kind: str = "constant"
    T0: float = 0.0
    w: float = 0.0
    z0: float = 0.0

    def at(self, z, constant=None):
        """Return T at heights z: the law, or ``constant`` for kind ``"constant"``.

        Parameters
        ----------
        z : array_like
            Heights (m), e.g. the triangles' centroid heights.
        constant : numpy.ndarray, optional
            The per-triangle values (N/m) returned for kind ``"constant"``.

        Returns
        -------
        numpy.ndarray or None
            The stress T (N/m) at z, or ``constant``.

        Examples
        --------
        >>> from weingarten.elements.laws import StressLaw
        >>> StressLaw("own-weight", T0=1.0, w=2.0).at([0.0, 0.5]).tolist()
        [1.0, 2.0]
        >>> StressLaw().at([0.0], constant=3.0)
        3.0
        """
        return (
            soap_T.py_func(np.asarray(z, float), self.T0, self.w, self.z0)
            if self.varies
            else constant
        )


@dataclass
class PressureLaw(_Law):
    """How a triangle's pressure is set.

    Constant (``triangle_pressure``), or hydrostatic p(z) = p0 + gamma (z - z0) at its centroid
    (N/m^2, along the triangle normal; gamma in N/m^3), re-evaluated as the nodes move.  The fields
    are the constructor's arguments, in order.

    Attributes
    ----------
    kind : str, default "constant"
        ``"constant"`` or ``"hydrostatic"``.
    p0 : float, default 0.0
        The pressure at z0 (N/m^2).
    gamma : float, default 0.0
        The fill's unit weight (N/m^3): the slope dp/dz.
    z0 : float, default 0.0
        The reference height (m).

    Raises
    ------
    ValueError
        For an unknown kind or a parameter that is not finite.

    Examples
    --------
    >>> from weingarten.elements.laws import PressureLaw
    >>> PressureLaw.of({"kind": "hydrostatic", "p0": 2.0, "gamma": 10.0}).gamma
    10.0
    >>> PressureLaw("hydrostatic", p0=float("nan"))
    Traceback (most recent call last):
    ...
    ValueError: pressure_law: p0 is not finite (nan)
    """

    NAME: ClassVar[str] = "pressure_law"
    KINDS: ClassVar[tuple] = ("constant", "hydrostatic")
    kind: str = "constant"
    p0: float = 0.0
    gamma: float = 0.0
    z0: float = 0.0

    def at(self, z, constant=None):
        """Return p at heights z: the law, or ``constant`` for kind ``"constant"``.

        Parameters
        ----------
        z : array_like
            Heights (m), e.g. the triangles' centroid heights.
        constant : numpy.ndarray, optional
            The per-triangle values (N/m^2) returned for kind ``"constant"``.

        Returns
        -------
        numpy.ndarray or None
            The pressure p (N/m^2) at z, or ``constant``.

        Examples
        --------
        >>> from weingarten.elements.laws import PressureLaw
        >>> PressureLaw("hydrostatic", p0=1.0, gamma=10.0, z0=1.0).at([1.0, 0.5]).tolist()
        [1.0, -4.0]
        """
        return (
            hydrostatic_p.py_func(np.asarray(z, float), self.p0, self.gamma, self.z0)
            if self.varies
            else constant
        )
