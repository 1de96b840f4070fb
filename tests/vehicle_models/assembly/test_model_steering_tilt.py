"""Radial steering, forced tilt and coupler forces of the Exudyn model (issue 4)."""

import math

import numpy as np
import pytest

import studies
from studies.evaluation.metrics import steady_curve_mask
from track import GRAVITY, uncompensated_acceleration

R350 = "curve_R350_h150"


def _curving(overrides=(), speed_kmh=100.0):
    return studies.simulate("uz_highspeed_2axle", R350, speed_kmh=speed_kmh, duration_s=7.0,
                            initial_station_m=100.0, overrides=list(overrides))


@pytest.fixture(scope="module")
def standard():
    return _curving()


@pytest.fixture(scope="module")
def forced():
    return _curving(["vehicle.steering.mode=forced"])


def test_forced_steering_halves_the_angle_of_attack(standard, forced):
    """Requirement (issue 4): at the default gain the forced radial steering at least halves
    the standard vehicle's angle of attack of the leading wheelset in the circular curve."""
    aoa_std = standard.summary["steady_curving"]["wheelsets"]["ws1"]["angle_of_attack_rad"]
    aoa_forced = forced.summary["steady_curving"]["wheelsets"]["ws1"]["angle_of_attack_rad"]
    assert forced.status == "ok"
    assert abs(aoa_forced) <= 0.5 * abs(aoa_std)


def test_forced_steering_turns_wheelsets_towards_radial(forced):
    """Reference: radial geometry - in a curve of radius R a wheelset at distance a ahead of its
    bogie centre is radial when it is yawed by a/R relative to the (radial) frame. The yaws in
    the table are relative to the local track tangents, so the relative yaw is
    ws1.yaw - bogie1.yaw + a/R. With the finite linkage stiffness against the creep moments it
    reaches at least half of a/R, in the radial direction (positive in a left curve)."""
    r = forced
    mask = steady_curve_mask(r.timeseries)
    a = r.summary["parameters"]["vehicle"]["bogies"]["semi_wheelbase"]
    radius = 1.0 / r.summary["steady_curving"]["curvature_1pm"]
    relative = np.mean(r["ws1.yaw"][mask] - r["bogie1.yaw"][mask]) + a / radius
    assert 0.5 * a / radius <= relative <= 1.2 * a / radius


def test_self_steering_reduces_the_angle_of_attack(standard):
    """Requirement: soft longitudinal primary with the inter-wheelset coupling lets creep forces
    steer the leading wheelset towards radial (smaller angle of attack than standard)."""
    r = _curving(["vehicle.steering.mode=self_steering"])
    aoa = r.summary["steady_curving"]["wheelsets"]["ws1"]["angle_of_attack_rad"]
    aoa_std = standard.summary["steady_curving"]["wheelsets"]["ws1"]["angle_of_attack_rad"]
    assert r.status == "ok" and abs(aoa) < 0.7 * abs(aoa_std)


@pytest.mark.parametrize("speed_kmh", [95.0, 110.0])
def test_continuous_tilt_keeps_the_body_at_the_limit(speed_kmh):
    """Requirement (issue 4, seed 000 eq. 12-14): with tilt active in steady curving the body's
    lateral acceleration stays at or below the 0.8 m/s2 limit while the tilt angle is below
    7 degrees (tolerance 0.05 m/s2 for the residual sway of the tilted body)."""
    r = studies.simulate("uz_highspeed_2axle", R350, speed_kmh=speed_kmh,
                         duration_s=290.0 / (speed_kmh / 3.6),
                         overrides=["vehicle.tilt.mode=continuous"])
    mask = steady_curve_mask(r.timeseries)
    assert np.abs(r["body.tilt"][mask]).max() < math.radians(7.0)
    assert r.summary["steady_body_lateral_acceleration_mps2"] <= 0.85
    assert r.summary["max_body_tilt_rad"] > 0.0


def test_tilt_saturates_at_seven_degrees():
    """Requirement: beyond the speed the tilt can compensate, the angle saturates at 7 degrees
    and the body acceleration exceeds the limit. Reference for the speed: at 130 km/h the
    track-plane uncompensated acceleration alone, 2.79 m/s2 (formulas.md), needs more than
    g*tan(7 deg) = 1.2 m/s2 of compensation."""
    r = studies.simulate("uz_highspeed_2axle", R350, speed_kmh=130.0, duration_s=290.0 / 36.1,
                         overrides=["vehicle.tilt.mode=continuous"])
    mask = steady_curve_mask(r.timeseries)
    assert uncompensated_acceleration(130 / 3.6, 1 / 350, 0.15, 1.6) - 0.8 > GRAVITY * math.tan(
        math.radians(7.0))
    assert np.mean(np.abs(r["body.tilt"][mask])) == pytest.approx(math.radians(7.0), rel=1e-3)
    assert r.summary["steady_body_lateral_acceleration_mps2"] > 0.8


def test_coupler_traction_in_a_curve_changes_the_flange_force(standard):
    """Reference: statics of a chord in a curve - under traction the couplers pull along the
    track tangents at the body ends, which point inwards relative to the body axis (angle about
    end_distance / R), so the body is pulled towards the inside and the leading outer flange is
    relieved (buffing does the opposite)."""
    ws1 = standard.summary["steady_curving"]["wheelsets"]["ws1"]["outer_flange_force_N"]
    pull = _curving(["vehicle.coupler.force=200000"])
    push = _curving(["vehicle.coupler.force=-200000"])
    f_pull = pull.summary["steady_curving"]["wheelsets"]["ws1"]["outer_flange_force_N"]
    f_push = push.summary["steady_curving"]["wheelsets"]["ws1"]["outer_flange_force_N"]
    assert f_pull < ws1 < f_push
