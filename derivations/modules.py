"""Imports the claim modules in the order of the paper (registration is on import)."""
from . import appendix_a  # noqa: F401
