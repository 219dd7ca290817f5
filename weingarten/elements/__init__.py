"""Element groups: one module each (springs, films, folds, cables, bars, elastic bars, slides, ...).

:data:`ORDERED` lists the group classes explicitly, in the driver's force summation order (and the
order of listings); the registry knows which group owns which field (the keyword arguments of
:class:`~weingarten.net.Net` and its attributes) and which features each contributes.  Adding a
group is a new module and one line in :data:`ORDERED`.

The registry, built from :data:`ORDERED` when the package is imported: ``GROUPS`` (group name ->
class, in that order), ``FIELD_OWNER`` (field name -> group name), ``FEATURE_OWNER`` (feature ->
group name), ``FEATURES`` (every feature in driver order: the groups' features, then the nodal
loads) and ``RESULT_DEFAULTS`` (the Result fields the groups add, with their value when the group
is absent).  A group name, field or feature defined twice is a ValueError at import.

Examples
--------
>>> from weingarten.elements import FIELD_OWNER, GROUPS
>>> FIELD_OWNER["q"], GROUPS["springs"].__name__
('springs', 'Springs')
"""

from __future__ import annotations

from weingarten.elements.bars import Bars
from weingarten.elements.base import Group
from weingarten.elements.cables import Cables
from weingarten.elements.curves import Curves
from weingarten.elements.elastic_bars import ElasticBars
from weingarten.elements.films import Films
from weingarten.elements.folds import Folds
from weingarten.elements.slides import Slides
from weingarten.elements.springs import Springs
from weingarten.elements.tangent import FilmTangent
from weingarten.elements.volume import Volume

#: the groups, in the driver's order: the force-producing groups, then the film nodes' tangential
#: projection (after every force, before the slides' projection), then the constraints
ORDERED: tuple[type[Group], ...] = (
    Springs,
    Films,
    Folds,
    Cables,
    Bars,
    ElasticBars,
    FilmTangent,
    Slides,
    Curves,
    Volume,
)

GROUPS: dict[str, type[Group]] = {}  # name -> class, in ORDERED's order
FIELD_OWNER: dict[str, str] = {}  # field name -> group name
FEATURE_OWNER: dict[str, str] = {}  # feature -> group name


def _register(classes) -> None:
    for cls in classes:
        if cls.NAME in GROUPS:
            raise ValueError(
                f"element group {cls.NAME!r} defined twice ({GROUPS[cls.NAME].__module__}, "
                f"{cls.__module__})"
            )
        GROUPS[cls.NAME] = cls
        for f in cls.fields():
            if f in FIELD_OWNER:
                raise ValueError(
                    f"field {f!r} of group {cls.NAME!r} is already a field of {FIELD_OWNER[f]!r}"
                )
            FIELD_OWNER[f] = cls.NAME
        for f in cls.FEATURES:
            if f in FEATURE_OWNER:
                raise ValueError(
                    f"feature {f!r} of group {cls.NAME!r} already belongs to {FEATURE_OWNER[f]!r}"
                )
            FEATURE_OWNER[f] = cls.NAME


_register(ORDERED)

#: every feature, in driver order (the groups' features, then the nodal loads)
FEATURES = tuple(f for cls in GROUPS.values() for f in cls.FEATURES) + ("loads",)
#: Result fields the groups add, with their value when the group is absent
RESULT_DEFAULTS = {k: v for cls in GROUPS.values() for k, v in cls.RESULT.items()}


__all__ = [
    "GROUPS",
    "FIELD_OWNER",
    "FEATURE_OWNER",
    "FEATURES",
    "ORDERED",
    "RESULT_DEFAULTS",
    "Group",
]
