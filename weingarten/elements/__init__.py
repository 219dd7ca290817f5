"""Element groups: one module each (springs, films, folds, cables, bars, elastic bars, slides, volume, ...).

Every module of this package that defines a :class:`~weingarten.elements.base.Group` subclass with a NAME is
found here and registered; the registry orders the groups (``ORDER``: the driver's force summation order),
knows which group owns which field (the keyword arguments of :class:`~weingarten.net.Net` and its attributes)
and which features each contributes.  Adding a group is adding a module: nothing here lists them by hand.
"""
from __future__ import annotations

import importlib
import pkgutil

from .base import Group

GROUPS: dict[str, type[Group]] = {}      # name -> class, in ORDER
FIELD_OWNER: dict[str, str] = {}         # field name -> group name
FEATURE_OWNER: dict[str, str] = {}       # feature -> group name


def _discover():
    found = []
    for info in pkgutil.iter_modules(__path__):
        if info.name.startswith("_") or info.name in ("base", "laws"):
            continue
        mod = importlib.import_module(f"{__name__}.{info.name}")
        for obj in vars(mod).values():
            if isinstance(obj, type) and issubclass(obj, Group) and obj is not Group and obj.NAME \
                    and obj.__module__ == mod.__name__:
                found.append(obj)
    for cls in sorted(found, key=lambda c: (c.ORDER, c.NAME)):
        if cls.NAME in GROUPS:
            raise ValueError(f"element group {cls.NAME!r} defined twice ({GROUPS[cls.NAME].__module__}, {cls.__module__})")
        GROUPS[cls.NAME] = cls
        for f in cls.fields():
            if f in FIELD_OWNER:
                raise ValueError(f"field {f!r} of group {cls.NAME!r} is already a field of {FIELD_OWNER[f]!r}")
            FIELD_OWNER[f] = cls.NAME
        for f in cls.FEATURES:
            if f in FEATURE_OWNER:
                raise ValueError(f"feature {f!r} of group {cls.NAME!r} already belongs to {FEATURE_OWNER[f]!r}")
            FEATURE_OWNER[f] = cls.NAME


_discover()

#: every feature, in driver order (the groups' features, then the nodal loads)
FEATURES = tuple(f for cls in GROUPS.values() for f in cls.FEATURES) + ("loads",)
#: Result fields the groups add, with their value when the group is absent
RESULT_DEFAULTS = {k: v for cls in GROUPS.values() for k, v in cls.RESULT.items()}


__all__ = ["GROUPS", "FIELD_OWNER", "FEATURE_OWNER", "FEATURES", "RESULT_DEFAULTS", "Group"]
