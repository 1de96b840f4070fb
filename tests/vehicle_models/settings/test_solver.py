"""The solver's options are validated (vehicle_models.settings.solver)."""

import pytest

from vehicle_models.settings import CONTACT_FUNCTIONS, SolverSettings


def test_contact_functions_setting_is_validated():
    with pytest.raises(ValueError, match="contact_functions"):
        SolverSettings(contact_functions="fortran")


def test_symbolic_contact_functions_are_retired():
    """Issue 25: the contact law recorded with Exudyn's symbolic module is gone; the other
    connectors' symbolic element functions stay (the default)."""
    assert CONTACT_FUNCTIONS == ("compiled", "python")
    with pytest.raises(ValueError, match="contact_functions"):
        SolverSettings(contact_functions="symbolic")
    assert SolverSettings().element_functions == "symbolic"


def test_a_step_that_does_not_divide_the_sampling_period_is_refused():
    """``--step-s 0.003`` with the 10 ms default sampling sampled every 0.012012 s without a
    word; now refused, naming a step that would do."""
    with pytest.raises(ValueError, match=r"step_s \(0.003 s\) must divide output_step_s "
                                         r"\(0.01 s\).*0.0025 s would"):
        SolverSettings(step_s=0.003)
