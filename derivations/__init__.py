"""Symbolic derivations and checks of every identity of Adiels & Williams (the paper).

``derivations.claims.load_all()`` imports every part of the paper and returns the
claim registry; ``weingarten verify`` runs it.  This package never imports the
numerical solver.
"""
