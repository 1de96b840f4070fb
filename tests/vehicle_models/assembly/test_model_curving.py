"""Quasi-static curving of the Exudyn vehicle on the canted R = 350 m curve."""

import pytest

import studies
from studies.evaluation.metrics import steady_curve_mask
from track import uncompensated_acceleration


@pytest.fixture(scope="module")
def curving_100():
    # start in the entry transition so that the body reaches steady curving quickly
    return studies.simulate("uz_highspeed_2axle", "curve_R350_h150", speed_kmh=100.0,
                            duration_s=7.0, initial_station_m=100.0)


def test_sum_of_lateral_rail_forces(curving_100):
    """Reference: quasi-static balance (Newton's second law for the vehicle): in steady curving the
    lateral track-plane forces of the rails on all wheels sum to the total mass times the
    uncompensated acceleration V^2/R cos(phi) - g sin(phi). Tolerance 2 %."""
    r = curving_100
    assert r.status == "ok"
    track = r.summary["parameters"]["track"]
    steady = r.summary["steady_curving"]
    a = uncompensated_acceleration(r.summary["speed_mps"], steady["curvature_1pm"],
                                   steady["cant_m"], track["rail_centre_distance"])
    assert steady["sum_Y_N"] == pytest.approx(r.summary["vehicle_mass_kg"] * a, rel=0.02)


def test_speed_is_held(curving_100):
    """Requirement: the running speed is held within 0.5 % through the curve."""
    assert curving_100.summary["max_speed_deviation"] < 0.005


def test_leading_wheelset_flanges_on_the_outer_rail(curving_100):
    """Reference: classical curving of a stiff bogie above the equilibrium speed: the leading
    wheelset runs against the outer (right) rail of a left curve - displaced by more than the
    flange clearance, the outer rail pushed out, the inner flange free - with a positive angle
    of attack towards the outside (yaw negative for a left curve)."""
    r = curving_100
    ws1 = r.summary["steady_curving"]["wheelsets"]["ws1"]
    clearance = r.summary["parameters"]["vehicle"]["wheelset"]["flange_clearance"]
    assert ws1["lateral_displacement_m"] < -clearance
    assert ws1["outer_rail_deflection_m"] > 0.0
    assert ws1["outer_flange_force_N"] > 0.0
    mask = steady_curve_mask(r.timeseries)
    assert r["ws1.left.flange"][mask].max() == 0.0
    assert ws1["angle_of_attack_rad"] < 0.0
    # push-out equals displacement beyond the clearance (seed 000 eq. 9, no irregularity)
    assert ws1["outer_rail_deflection_m"] == pytest.approx(
        -ws1["lateral_displacement_m"] - clearance, rel=1e-6)


def test_body_lateral_acceleration_exceeds_track_plane_value(curving_100):
    """Reference: a body on a roll-flexible suspension leans outwards, so its floor-plane
    lateral acceleration is larger than the track-plane uncompensated acceleration but of the
    same sign and order (roll coefficient below 0.5)."""
    r = curving_100
    steady = r.summary["steady_curving"]
    a = uncompensated_acceleration(r.summary["speed_mps"], steady["curvature_1pm"],
                                   steady["cant_m"],
                                   r.summary["parameters"]["track"]["rail_centre_distance"])
    body = r.summary["steady_body_lateral_acceleration_mps2"]
    assert a < body < 1.5 * a


def test_three_axle_bogies_run_the_curve():
    """Requirement: three-axle bogies work; 6 wheelsets reported, quasi-static balance of the
    lateral rail forces within 3 % (formulas.md) once the dry-friction sliders of its
    secondary suspension have settled."""
    r = studies.simulate("uz_locomotive_3axle", "curve_R350_h150", speed_kmh=70.0,
                         duration_s=10.0, initial_station_m=110.0)
    assert r.status == "ok"
    steady = r.summary["steady_curving"]
    assert sorted(steady["wheelsets"]) == [f"ws{i}" for i in range(1, 7)]
    a = uncompensated_acceleration(r.summary["speed_mps"], steady["curvature_1pm"],
                                   steady["cant_m"],
                                   r.summary["parameters"]["track"]["rail_centre_distance"])
    assert steady["sum_Y_N"] == pytest.approx(r.summary["vehicle_mass_kg"] * a, rel=0.03)


def test_single_wheelset_curves_against_the_outer_rail():
    """Reference: pure rolling of a free conical wheelset in a curve needs the lateral shift
    r0 e / (lambda R) = 0.46 * 0.8 / (0.05 * 350) = 21 mm, beyond the 7 mm flange clearance,
    so it runs against the outer rail: y = -(clearance + push-out) with the push-out equal to
    the flange force over the rail's lateral stiffness (seed 000 eq. 9-10), within 2 %.
    (Regression of the divergence with rotation-vector nodes on turning tracks: the model
    gives a single wheelset Euler parameters there.)"""
    r = studies.simulate("single_wheelset", "curve_R350_h150", speed_kmh=100.0,
                         duration_s=14.0)
    assert r.status == "ok"
    ws = r.summary["steady_curving"]["wheelsets"]["ws1"]
    k_r = r.summary["parameters"]["track"]["rail"]["lateral_stiffness"]
    clearance = r.summary["parameters"]["vehicle"]["wheelset"]["flange_clearance"]
    push = ws["outer_flange_force_N"] / k_r
    assert ws["outer_rail_deflection_m"] == pytest.approx(push, rel=0.02)
    assert ws["lateral_displacement_m"] == pytest.approx(-(clearance + push), rel=0.02)
