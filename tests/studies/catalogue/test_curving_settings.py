"""The ``curving`` study's solver settings (its YAML ``solver`` section) against the defaults.

Convergence check: the same run with the dynamic cases' default step and Newton tolerance
(2 ms, 1e-4, given explicitly: without a step the policy of
vehicle_models.solver_settings.case_step_policy gives this smooth curving case the study's
settings) and with the study's coarser ones; the quasi-static curving values the study
reports must not move beyond the accuracy the other tests ask of them. A second run of one
formulation, no golden numbers.
"""

import numpy as np
import pytest

import studies
from studies.catalogue.curving import study_cases
from studies.parameters import ParameterError
from studies.registry import load_study_config, study_solver_options


@pytest.fixture(scope="module")
def runs():
    options = study_solver_options(load_study_config("curving"), "curving")
    assert options["step_s"] > 2.0e-3  # coarser than the default
    return {name: studies.simulate("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=100.0,
                                   duration_s=20.0, **opts)
            for name, opts in (("default", {"step_s": 2.0e-3}), ("curving", options))}


def test_curving_settings_keep_the_steady_curving_values(runs):
    """Reference case (100 km/h, R = 350 m, 20 s): over the last 5 s (circular curve) the
    leading wheelset's lateral displacement, yaw, outer wheel load and flange force within
    0.1 % (measured 0.01 %), the peak flange force within 0.2 % and the peak Y/Q within 3 %
    (a transient peak: the 1 ms and 2 ms runs differ by 0.4 %, measured 1.5 % here)."""
    ref, fast = runs["default"], runs["curving"]
    assert ref.status == fast.status == "ok"
    for run in (ref, fast):
        assert run["t"][-1] == pytest.approx(20.0)
    steady_ref, steady_fast = ref["t"] > 15.0, fast["t"] > 15.0
    for column in ("ws1.y", "ws1.yaw", "ws1.right.Q", "ws1.right.flange"):
        a = np.mean(ref[column][steady_ref])
        b = np.mean(fast[column][steady_fast])
        assert b == pytest.approx(a, rel=1e-3), column
    assert fast.summary["max_flange_force_N"] == pytest.approx(
        ref.summary["max_flange_force_N"], rel=2e-3)
    assert fast.summary["max_Y_over_Q"] == pytest.approx(ref.summary["max_Y_over_Q"], rel=3e-2)


def test_curving_cases_use_the_study_settings():
    """The study's vehicle runs with the study's solver section; a profile group with its own
    (empty) section gets no options, i.e. the step policy."""
    config = load_study_config("curving")
    cases = study_cases(config)
    main = [c for c in cases if c.vehicle == config["vehicle"]]
    profile = [c for c in cases if c.vehicle != config["vehicle"]]
    assert main and all(case.options == config["solver"] for case in main)
    assert profile and all(case.options == {} for case in profile)


@pytest.mark.parametrize("solver, message", [
    ({"step": 0.005}, "solver.step: unknown solver setting (did you mean 'step_s'?)"),
    ({"step_s": -1.0}, "step_s: expected a positive number"),
    ("fast", "solver: expected a mapping"),
])
def test_bad_study_solver_settings_are_parameter_errors(solver, message):
    with pytest.raises(ParameterError, match=message.replace("(", r"\(").replace(")", r"\)")
                       .replace("?", r"\?")):
        study_solver_options({"solver": solver}, "curving")


@pytest.mark.parametrize("name", ["steering_wear", "rail_deflection"])
def test_curving_run_studies_use_their_solver_settings(name):
    """The other quasi-static curving studies carry the curving settings into every case."""
    from studies.speed_sweeps import ConfigurationRuns

    config = load_study_config(name)
    options = study_solver_options(config, name)
    assert options == load_study_config("curving")["solver"]
    runs = ConfigurationRuns(None, "standard", vehicle=config["vehicle"],
                             track=config.get("track") or config["tracks"][0], overrides=(),
                             end_at_curve_share=config["end_at_curve_share"], options=options)
    assert runs.case(100.0).options == options
