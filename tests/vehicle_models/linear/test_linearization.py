"""Linearisation of the Exudyn model (vehicle_models.linear.linearization)."""

import math

import numpy as np
import pytest

from studies.parameters import load_track, load_vehicle
from vehicle_models.linear.linearization import damped_modes, linearized_system


@pytest.fixture(scope="module")
def wheelset_system():
    veh = load_vehicle("single_wheelset")
    trk = load_track("straight")
    return veh, trk, linearized_system(veh, trk, speed=5.0)


def test_contact_roll_stiffness_is_in_k(wheelset_system):
    """Reference: hand statics. Rolling the axle by phi unloads one wheel and loads the other by
    k_v e phi, so the roll stiffness of the two contacts is 2 k_v e^2 (within 1 %). Guards
    against Exudyn's Lie-group Jacobian, which misses this term (see module docstring)."""
    veh, trk, (mass, stiffness, damping, names, _) = wheelset_system
    e = 0.5 * trk["rail_centre_distance"]
    i = names.index("ws1.roll")
    assert stiffness[i, i] == pytest.approx(2 * trk["rail"]["vertical_stiffness"] * e * e,
                                            rel=0.01)


def test_mass_matrix_holds_the_wheelset_inertia(wheelset_system):
    """Reference: the parameter file (mass and principal inertias of the wheelset)."""
    veh, _, (mass, _, _, names, _) = wheelset_system
    ws = veh["wheelset"]
    for comp, value in zip(("x", "y", "z", "roll", "pitch", "yaw"),
                           [ws["mass"]] * 3 + list(ws["inertia"])):
        i = names.index(f"ws1.{comp}")
        assert mass[i, i] == pytest.approx(value, rel=1e-9)


def test_kinematic_mode_of_the_free_wheelset(wheelset_system):
    """Reference: pure rolling of a conical wheelset with the roll kinematics (see
    test_model_klingel): wavelength L = 2 pi sqrt(r0 e/lambda + r0^2), so the lightly damped
    lateral mode at low speed has the frequency V/L (within 2 %)."""
    veh, trk, (mass, stiffness, damping, names, _) = wheelset_system
    modes = damped_modes(mass, stiffness, damping, names, min_frequency_hz=0.01)
    kinematic = min(modes, key=lambda m: abs(m.damping_ratio))
    r0, lam = veh["wheelset"]["rolling_radius"], veh["wheelset"]["conicity"]
    e = 0.5 * trk["rail_centre_distance"]
    wavelength = 2 * math.pi * math.sqrt(r0 * e / lam + r0 * r0)
    assert kinematic.frequency_hz == pytest.approx(5.0 / wavelength, rel=0.02)
    assert abs(kinematic.damping_ratio) < 0.05


def test_vehicle_modes_are_lateral_and_sorted():
    """Requirement: on straight track the lateral modes separate from the vertical ones (each
    kept mode has over 90 % of its kinetic energy in lateral, roll and yaw coordinates), sorted
    by frequency, the lowest a car-body mode (suspension frequencies below 2 Hz)."""
    veh, trk = load_vehicle("uz_highspeed_2axle"), load_track("straight")
    mass, stiffness, damping, names, _ = linearized_system(veh, trk, speed=150 / 3.6)
    modes = damped_modes(mass, stiffness, damping, names)
    assert len(modes) >= 10
    freqs = [m.frequency_hz for m in modes]
    assert freqs == sorted(freqs)
    assert all(m.lateral_share > 0.9 for m in modes)
    assert modes[0].label.startswith("body") and modes[0].frequency_hz < 2.0
    assert np.allclose(mass, mass.T)
