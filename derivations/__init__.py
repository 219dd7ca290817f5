"""Symbolic derivations and checks of every identity of Adiels & Williams (the paper).

``derivations.runner.load_all()`` imports every part of the paper (its claims register themselves in
``derivations.registry``) and returns the claim registry; ``weingarten verify`` runs it.  ``claims``
holds the types and evidence builders, ``strain`` and ``surface`` the shared algebra (importing them
registers nothing). This package never imports the numerical solver.
"""
