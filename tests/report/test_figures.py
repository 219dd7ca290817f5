"""weingarten.report.figures and the records they draw: the error and the certificate's bound in one
norm, one colour per solver."""

import numpy as np
import pytest

from weingarten.report import figures, sweeps


@pytest.mark.parametrize("solver", ["dr-kinetic", "newton", "direct"])
def test_every_point_has_the_error_in_the_certificates_norm(solver):
    mesh = {"n_around": 12, "n_along": 5}
    rec = sweeps.work_precision_point("catenoid", mesh, solver, 1e-8, repeats=1)
    assert rec["ok"], rec["reason"]
    # a springs-only net: the 2-norm over the free coordinates is at least the max norm, at most
    # sqrt(3 n) times it
    e2, emax = rec["bounded_error"], rec["iteration_error"]
    assert emax <= e2 * (1 + 1e-12) + 1e-300 <= np.sqrt(3 * rec["nodes"]) * emax + 1e-300
    if solver != "direct":
        assert rec["bound_proved"] and rec["bounded_error"] <= rec["error_bound"]


def test_one_colour_per_solver_whatever_the_plot():
    assert len(set(figures.SOLVER_COLOURS.values())) == len(figures.SOLVER_COLOURS)
    for solver in sweeps.WORK_PRECISION["catenoid"][2]:
        assert figures.solver_colour(solver) == figures.SOLVER_COLOURS[solver]


def test_each_point_names_its_reference_and_a_newton_reference_is_proved():
    rec = sweeps.work_precision_point("hanging-shell", {"n": 9}, "newton", 1e-10, repeats=1)
    assert rec["ok"], rec["reason"]
    assert rec["reference"].startswith("Newton to 1e-14, proved within") and rec["reference_proved"]
    assert 0 < rec["reference_bound"] < 1e-9  # within a proved 1e-9 m of the exact equilibrium
    lin = sweeps.work_precision_point("cable-net", {"n": 11}, "direct", 0.0, 1)
    assert lin["reference"] == "the direct sparse solve of the linear equilibrium"


def test_a_failed_stiff_case_records_what_newton_does_from_the_same_start():
    # near the denominator of (3) the relaxation diverges (triangles turn inside out); the record
    # says whether another solver does better: the report tells the problem's failure from ours
    rec = sweeps.stability_point("T2-2Sp-0.01")
    assert not rec["ok"] and "diverged" in rec["reason"]
    assert set(rec["newton"]) == {"converged", "reason", "iterations"} and rec["newton"]["reason"]
