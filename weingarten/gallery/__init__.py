"""Test problems and demonstration nets, shared by the tests, the benchmarks, the docs and the
report (as ``pyamg.gallery``): net generators (:mod:`~weingarten.gallery.nets`: quad, triangular and
hexagonal grids, Gabriel graphs, rings, tubes) and the inverse-design problems
(:mod:`~weingarten.gallery.design_cases`).  The paper's scenes, each with its oracle, are
:mod:`weingarten.scenes`."""
