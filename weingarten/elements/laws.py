"""The two height laws of film triangles, each written once and used by the kernels (numba), the Newton
reference and the scenes (numpy, through ``py_func``):

- the isotropic stress of a soap film under its own weight, T(z) = T0 + w (z - z0) (N/m): the paper's
  tangential equilibrium T,_b = w z,_b ("A soap film subject to its own weight"), the generated closed form
  ``soap_T`` of ``derivations/``;
- a hydrostatic fill, p(z) = p0 + gamma (z - z0) (N/m^2, gamma in N/m^3, along the triangle normal): the
  pressure of Figures 9-10's bridge.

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
    """Pressure p(z) = p0 + gamma (z - z0) (N/m^2) of a fill of unit weight gamma (N/m^3)."""
    return p0 + gamma * (z - z0)


class _Law:
    """A linear law of the centroid height: its kind is checked against KINDS and its parameters made finite floats."""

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
        return self.kind != "constant"

    def as_dict(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self)}

    @classmethod
    def of(cls, value):
        if isinstance(value, cls):
            return value
        if isinstance(value, dict):
            from dataclasses import fields

            check_keys(value, [f.name for f in fields(cls)], f"{cls.NAME}: ")
            return cls(**value)
        raise ValueError(f"{cls.NAME}: expected a {cls.__name__} or a dict, got {value!r:.60}")


@dataclass
class StressLaw(_Law):
    """How a triangle's isotropic stress is set: constant, or T(z) = T0 + w (z - z0) (soap film under own weight)."""

    NAME: ClassVar[str] = "stress_law"
    KINDS: ClassVar[tuple] = ("constant", "own-weight")
    kind: str = "constant"
    T0: float = 0.0
    w: float = 0.0
    z0: float = 0.0

    def at(self, z, constant=None):
        """T (N/m) at heights z: the law, or ``constant`` (the per-triangle values) for kind 'constant'."""
        return (
            soap_T.py_func(np.asarray(z, float), self.T0, self.w, self.z0)
            if self.varies
            else constant
        )


@dataclass
class PressureLaw(_Law):
    """How a triangle's pressure is set: constant (triangle_pressure), or hydrostatic p(z) = p0 + gamma (z - z0)
    at its centroid (N/m^2, along the triangle normal; gamma in N/m^3), re-evaluated as the nodes move."""

    NAME: ClassVar[str] = "pressure_law"
    KINDS: ClassVar[tuple] = ("constant", "hydrostatic")
    kind: str = "constant"
    p0: float = 0.0
    gamma: float = 0.0
    z0: float = 0.0

    def at(self, z, constant=None):
        """p (N/m^2) at heights z: the law, or ``constant`` (the per-triangle values) for kind 'constant'."""
        return (
            hydrostatic_p.py_func(np.asarray(z, float), self.p0, self.gamma, self.z0)
            if self.varies
            else constant
        )
