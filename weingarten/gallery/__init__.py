"""Test problems and demonstration nets, shared by the tests, benchmarks, docs and report.

The gallery is in the manner of ``pyamg.gallery``: net generators
(:mod:`~weingarten.gallery.nets`: quad, triangular and hexagonal grids, Gabriel graphs, rings,
tubes) and the inverse-design problems (:mod:`~weingarten.gallery.design_cases`).  The paper's
scenes, each with its oracle, are :mod:`weingarten.scenes`.
"""
