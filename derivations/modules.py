"""Imports the claim modules in the order of the paper (registration is on import)."""
from . import appendix_a  # noqa: F401
from . import weingarten_surfaces  # noqa: F401
from . import linear_weingarten  # noqa: F401
from . import membrane  # noqa: F401
from . import appendix_c  # noqa: F401
from . import springs  # noqa: F401
from . import appendix_bdef  # noqa: F401
from . import discrete  # noqa: F401
