"""The claim registry: :func:`claim` registers a part's check functions as they are imported.

Only the parts of the paper (appendix_a, ..., discrete) use it; :mod:`derivations.runner` imports
them in the paper's order and runs what they registered.
"""

from __future__ import annotations

from derivations.claims import Claim

REGISTRY: dict[str, Claim] = {}


def claim(id: str, paper_ref: str, section: str, statement: str, **meta):
    """Decorator: register the decorated zero-argument check function as a claim."""

    def deco(fn):
        if id in REGISTRY:
            raise ValueError(f"duplicate claim id {id}")
        REGISTRY[id] = Claim(
            id=id, paper_ref=paper_ref, section=section, statement=statement, check=fn, **meta
        )
        return fn

    return deco
