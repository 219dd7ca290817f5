"""The report pipeline: sweeps produce the data, figures and pages show it, assemble writes it.

Sweeps produce data (:mod:`~weingarten.report.sweeps`), figures and pages read it
(:mod:`~weingarten.report.figures`, :mod:`~weingarten.report.pages`), and
:mod:`~weingarten.report.assemble` writes ``reports/index.{md,html}``;
:mod:`~weingarten.report.verification` writes the claims' page, :mod:`~weingarten.report.numerics`
measures the closed forms against mpmath and :mod:`~weingarten.report.environment` records the
machine.
"""
