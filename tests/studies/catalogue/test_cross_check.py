"""The Exudyn multibody model against the hand-derived Lagrange model (issue 5 proofs).

Reference: a second, independent formulation - vehicle_models/lagrange.py, derived by hand from
Lagrange's equations (vehicle_models/lagrange_derivation.md), sharing only the parameter files.
"""

import math

import numpy as np
import pytest

from studies.catalogue.cross_check import kink_comparison, matched_modes
from studies.parameters import load_track, load_vehicle
from vehicle_models.lagrange import (LagrangeModel, classical_wheelset_critical_speed,
                                     linear_critical_speed)
from vehicle_models.linear.linearization import exudyn_modes
from vehicle_models.linear.stability import first_instability


@pytest.fixture(scope="module")
def sets():
    return load_vehicle("uz_highspeed_2axle"), load_track("straight")


@pytest.mark.parametrize("speed_kmh", [100.0, 150.0, 200.0])
def test_lowest_ten_modes_agree(sets, speed_kmh):
    """Issue 5 proof: natural frequencies of the lowest ten (oscillatory) modes within 3 %,
    damping ratios within 0.02, at three speeds; modes paired by their shapes (MAC > 0.9)."""
    vehicle, track = sets
    pairs = matched_modes(vehicle, track, speed_kmh=speed_kmh, number_of_modes=10,
                          max_damping_ratio=0.95)
    assert len(pairs) == 10
    for p in pairs:
        assert p["relative_frequency_difference"] < 0.03, p
        assert p["damping_ratio_difference"] < 0.02, p
        assert p["mac"] > 0.9, p


def test_linear_critical_speeds_agree(sets):
    """Issue 5 proof: the linear critical speeds of both models within 3 %."""
    vehicle, track = sets
    grid = np.arange(100.0, 501.0, 50.0)
    exu = first_instability(lambda v: min(m.damping_ratio for m in exudyn_modes(
        vehicle, track, speed=v / 3.6)), grid, tolerance=0.5)
    lag = linear_critical_speed(vehicle, track, speeds=grid / 3.6,
                                linearisation="tangent") * 3.6
    assert exu == pytest.approx(lag, rel=0.03)


def test_sprung_wheelset_against_the_closed_form():
    """Reference: the classical wheelset stability analysis (Wickens 1965; Iwnicki, Handbook of
    Railway Vehicle Dynamics, 2006, ch. 'Stability'): closed-form Hopf speed of a wheelset with
    lateral and yaw springs. The multibody wheelset also has spin creep, gravitational stiffness
    and the roll kinematics the closed form leaves out, so it agrees within 5 %; with those
    terms the Lagrange model agrees with Exudyn within 1 %."""
    veh = load_vehicle("single_wheelset", overrides={"single_wheelset.lateral_stiffness": 1.0e6,
                                                     "single_wheelset.yaw_stiffness": 1.0e6})
    trk = load_track("straight")
    exu = first_instability(lambda v: min(m.damping_ratio for m in exudyn_modes(
        veh, trk, speed=v)), np.arange(5.0, 200.0, 5.0), tolerance=0.01)
    model = LagrangeModel(veh, trk, speed=10.0)
    f11, f22, _ = model.creep_coefficients()
    ws = veh["wheelset"]
    closed = classical_wheelset_critical_speed(
        mass=ws["mass"], yaw_inertia=ws["inertia"][2], lateral_stiffness=1.0e6,
        yaw_stiffness=1.0e6, f11=f11, f22=f22 * math.cos(model.tread_angle) ** 2,
        conicity=model.conicity, rolling_radius=model.r0, contact_half_distance=model.e)
    lag = linear_critical_speed(veh, trk, speeds=np.arange(5.0, 200.0, 5.0),
                                linearisation="tangent")
    assert exu == pytest.approx(closed, rel=0.05)
    assert exu == pytest.approx(lag, rel=0.01)


def test_cosine_kink_time_histories_agree(sets):
    """Issue 5 cross-check: the leading wheelset's lateral response to a 4 mm lateral cosine
    kink at 120 km/h from both models differs by less than 5 % of its peak."""
    vehicle, _ = sets
    kink = kink_comparison(vehicle, {"start_m": 40.0, "length_m": 20.0, "amplitude_m": 0.004,
                                     "speed_kmh": 120.0, "duration_s": 3.0}, "straight")
    peak = np.max(np.abs(kink["exudyn.ws1.y"]))
    assert peak > 0.002
    assert np.max(np.abs(kink["exudyn.ws1.y"] - kink["lagrange.ws1.y"])) < 0.05 * peak
