"""Modes of the linear equations (vehicle_models/lagrange/modes.py) against a closed form."""

import math

import pytest

from studies.parameters import load_vehicle
from vehicle_models.lagrange import LagrangeModel


def test_free_wheelset_kinematic_frequency(straight):
    """Reference: Klingel's kinematic oscillation with the contact point's roll velocity,
    f = V / L, L = 2 pi sqrt(r0 e / lambda + r0^2), at low speed (5 m/s). Tolerance 1 %."""
    veh = load_vehicle("single_wheelset")          # no springs
    speed = 5.0
    model = LagrangeModel(veh, straight, speed=speed)
    ws = veh["wheelset"]
    e = 0.5 * straight["rail_centre_distance"]
    wavelength = 2.0 * math.pi * math.sqrt(ws["rolling_radius"] * e / ws["conicity"]
                                           + ws["rolling_radius"] ** 2)
    oscillating = [md for md in model.eigen() if md.frequency_hz > 0.0]
    assert len(oscillating) == 1
    assert oscillating[0].frequency_hz == pytest.approx(speed / wavelength, rel=0.01)
    assert abs(oscillating[0].damping_ratio) < 0.01
