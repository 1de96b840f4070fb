"""The step policy of a run given no step (vehicle_models.settings.step_policy.case_step_policy).

Requirement (issue 15): a run given neither a step nor a Newton tolerance takes the quasi-static
settings only when nothing in the case acts faster than the vehicle's response to the
alignment (10 ms up to 60 km/h, 5 ms above); each dynamic property alone must fall back to the
2 ms default, the profile contact to its own 1.25 ms and rail-joint dips to 1 ms (less when the
sampling period is no multiple of it). The accuracy of
the quasi-static settings is measured by benchmarks/reference_case.py against a 1 ms /
Newton 1e-6 run (not repeated here: a slow comparison, see tests/studies/
test_curving_settings.py).
"""

import pytest

import studies
from studies.simulation import resolve_case
from vehicle_models.settings.solver import SolverSettings
from vehicle_models.settings.step_policy import (JOINT_DIP_STEP_S, PROFILE_COARSE_STEP_S,
                                                 PROFILE_NEWTON_TOLERANCE, PROFILE_STEP_S,
                                                 QUASI_STATIC_LONG_STEP_MAX_KMH,
                                                 QUASI_STATIC_LONG_STEP_S,
                                                 QUASI_STATIC_NEWTON_TOLERANCE,
                                                 QUASI_STATIC_STEP_S, case_step_policy)


@pytest.fixture(scope="module")
def case():
    return resolve_case("uz_highspeed_2axle", "curve_R350_h150")


@pytest.mark.parametrize("output_step_s", [None, 0.005, 0.01, 0.05])
def test_smooth_curving_case_is_quasi_static(case, output_step_s):
    veh, trk = case
    policy = case_step_policy(veh, trk, speed_kmh=100.0, initial_lateral_m=0.0,
                              output_step_s=output_step_s)
    assert policy == {"step_s": QUASI_STATIC_STEP_S,
                      "newton_relative_tolerance": QUASI_STATIC_NEWTON_TOLERANCE,
                      "policy": "quasi_static", "reason": None}


@pytest.mark.parametrize("speed_kmh, output_step_s, step_s", [
    (40.0, None, QUASI_STATIC_LONG_STEP_S), (60.0, 0.01, QUASI_STATIC_LONG_STEP_S),
    (60.0, 0.05, QUASI_STATIC_LONG_STEP_S), (60.0, 0.005, QUASI_STATIC_STEP_S),
    (60.0, 0.015, QUASI_STATIC_STEP_S), (61.0, None, QUASI_STATIC_STEP_S)])
def test_slow_smooth_curving_takes_the_long_step(case, speed_kmh, output_step_s, step_s):
    """Up to 60 km/h the quasi-static step is 10 ms when the sampling period is a multiple
    of it (measured against 1 ms / 1e-6 runs over the whole track at 40 and 60 km/h, see
    case_step_policy: steady means within 0.003 %, peaks within 0.27 %; at 80 km/h its
    peak Y/Q moved by 1.7 %)."""
    veh, trk = case
    assert QUASI_STATIC_LONG_STEP_MAX_KMH == 60.0
    policy = case_step_policy(veh, trk, speed_kmh=speed_kmh, initial_lateral_m=0.0,
                              output_step_s=output_step_s)
    assert policy == {"step_s": step_s,
                      "newton_relative_tolerance": QUASI_STATIC_NEWTON_TOLERANCE,
                      "policy": "quasi_static", "reason": None}


@pytest.mark.parametrize("change, reason", [
    (("track", "irregularities", [{"type": "random"}]), "rail irregularities"),
    (("track", "supports", {"vertical": {}}), "track supports"),
    (("wheelset", "imbalance", {"mass": 0.1}), "wheel imbalance"),
    (("vehicle", "tilt", {"mode": "continuous"}), "tilt controller"),
    (("vehicle", "steering", {"mode": "forced"}), "steering linkage"),
    (("run", "initial_lateral_m", 0.003), "initial lateral displacement"),
    (("run", "centred_off_straight", True), "centred start off straight track"),
    (("run", "speed_kmh", 200.0), "speed above 140 km/h"),
    (("run", "output_step_s", 0.002), "output step not a multiple of the quasi-static step"),
    (("run", "output_step_s", 0.012), "output step not a multiple of the quasi-static step"),
])
def test_each_dynamic_property_keeps_the_default_step(case, change, reason):
    veh, trk = dict(case[0]), dict(case[1])
    run = {"speed_kmh": 100.0, "initial_lateral_m": 0.0}
    where, key, value = change
    if where == "track":
        trk[key] = value
    elif where == "wheelset":
        veh["wheelset"] = dict(veh["wheelset"], **{key: value})
    elif where == "vehicle":
        veh[key] = value
    else:
        run[key] = value
    policy = case_step_policy(veh, trk, **run)
    defaults = SolverSettings()
    assert policy == {"step_s": defaults.step_s,
                      "newton_relative_tolerance": defaults.newton_relative_tolerance,
                      "policy": "dynamic", "reason": reason}


@pytest.mark.parametrize("output_step_s, step_s", [
    (None, PROFILE_STEP_S), (0.01, PROFILE_STEP_S), (0.005, PROFILE_STEP_S),
    (0.0025, PROFILE_STEP_S), (0.002, 1.0e-3), (0.003, 1.0e-3), (0.006, 1.2e-3),
    (0.001, 1.0e-3), (0.0005, 5.0e-4),
])
@pytest.mark.parametrize("irregular", [False, True])
def test_profile_contact_takes_its_smaller_step_dividing_the_sampling(case, output_step_s,
                                                                     step_s, irregular):
    """The profile contact (alone or with another dynamic property) runs at 1.25 ms, or at
    the largest step below it that divides the sampling period (uneven samples otherwise),
    alone at 1.25 ms with 2.5 ms away from the alignment's kinks (step_schedule):
    benchmarks/step_accuracy.py measured the 2 ms default moving the profile case's peak Y/Q
    by 1.4 % against the 1 ms / 1e-6 reference (the issue allows 1 %), 1.25 ms by 0.7 %.
    Alone, with Newton 1e-3 (all peaks within 0.57 % at 80-120 km/h); with irregularities
    1e-4."""
    veh, trk = dict(case[0]), dict(case[1])
    veh["wheelset"] = dict(veh["wheelset"], profile="S1002")
    trk["rail"] = dict(trk["rail"], profile="UIC60")
    if irregular:
        trk["irregularities"] = [{"type": "random"}]
    policy = case_step_policy(veh, trk, speed_kmh=100.0, initial_lateral_m=0.0,
                              output_step_s=output_step_s)
    assert policy["step_s"] == pytest.approx(step_s, rel=1e-12)
    period = SolverSettings().output_step_s if output_step_s is None else output_step_s
    # alone at 1.25 ms, sampled at a multiple of 2.5 ms: the coarse step away from the kinks
    coarse = (not irregular and step_s == PROFILE_STEP_S
              and round(period / PROFILE_COARSE_STEP_S, 9).is_integer())
    assert {k: v for k, v in policy.items() if k != "step_s"} == {
        "newton_relative_tolerance": 1.0e-4 if irregular else PROFILE_NEWTON_TOLERANCE,
        "policy": "dynamic", "reason": "profile contact",
        **({"coarse_step_s": PROFILE_COARSE_STEP_S} if coarse else {})}
    assert coarse == (output_step_s in (None, 0.01, 0.005, 0.0025) and not irregular)
    ratio = period / policy["step_s"]
    assert ratio == pytest.approx(round(ratio), abs=1e-9)


@pytest.mark.parametrize("output_step_s, step_s", [
    (None, JOINT_DIP_STEP_S), (0.002, 1.0e-3), (0.0015, 7.5e-4)])
@pytest.mark.parametrize("profiled", [False, True])
def test_rail_joint_dips_take_their_smaller_step(case, output_step_s, step_s, profiled):
    """Rail-joint dips (with the profile contact too: the smaller step of the two) run at
    1 ms or the largest step below it dividing the sampling period:
    benchmarks/step_accuracy.py measured 2 ms moving the peak wheel load over 0.5 m long,
    1 mm deep dips at 160 km/h by 3.8 % against the 1 ms / 1e-6 reference (the issue allows
    2 %), 1 ms / 1e-4 by 0.001 %."""
    veh, trk = dict(case[0]), dict(case[1])
    trk["irregularities"] = [{"type": "random"}, {"type": "periodic_dip"}]
    if profiled:
        veh["wheelset"] = dict(veh["wheelset"], profile="S1002")
        trk["rail"] = dict(trk["rail"], profile="UIC60")
    policy = case_step_policy(veh, trk, speed_kmh=100.0, initial_lateral_m=0.0,
                              output_step_s=output_step_s)
    assert policy["step_s"] == pytest.approx(step_s, rel=1e-12)
    assert policy["reason"] == ("profile contact" if profiled else "rail-joint dips")
    assert policy["newton_relative_tolerance"] == 1.0e-4


def test_given_step_is_kept_and_the_policy_recorded():
    """A short run: the caller's step is used and summary.json says so."""
    result = studies.simulate("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=100.0,
                              duration_s=0.02, step_s=1.0e-3)
    assert result.summary["step_policy"] == {"step_s": 1.0e-3,
                                             "newton_relative_tolerance": 1.0e-4,
                                             "policy": "given", "reason": None}
    assert result.summary["parameters"]["solver"]["step_s"] == 1.0e-3
    default = studies.simulate("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=100.0,
                               duration_s=0.02)
    assert default.summary["step_policy"]["policy"] == "quasi_static"
    assert default.summary["parameters"]["solver"]["step_s"] == QUASI_STATIC_STEP_S
    centred = studies.simulate("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=100.0,
                               duration_s=0.02, initial_station_m=150.0,
                               initial_state="centred")
    assert centred.summary["step_policy"]["reason"] == "centred start off straight track"
    assert centred.summary["parameters"]["solver"]["step_s"] == 2.0e-3
