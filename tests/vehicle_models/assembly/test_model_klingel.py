"""Kinematic oscillation of a free conical wheelset (Exudyn model, single_wheelset set)."""

import math

import numpy as np
import pytest

import studies
from contact import klingel_wavelength


def _wavelength(result) -> float:
    s, y = result["s"], result["ws1.y"]
    crossings = [s[i] - y[i] * (s[i + 1] - s[i]) / (y[i + 1] - y[i])
                 for i in range(len(y) - 1) if y[i] * y[i + 1] < 0.0]
    assert len(crossings) >= 4, "fewer than two oscillation periods recorded"
    return 2.0 * float(np.mean(np.diff(crossings)))


@pytest.fixture(scope="module")
def free_wheelset():
    return studies.simulate("single_wheelset", "straight", speed_kmh=20.0, duration_s=6.0,
                            initial_lateral_m=0.002)


def test_klingel_wavelength(free_wheelset):
    """Reference: Klingel (1883), L = 2 pi sqrt(r0 e / lambda) (Klingel's kinematic wavelength).

    Klingel's formula neglects the lateral velocity r0*d(phi)/dt that the roll of the axle
    (phi = lambda*y/e) gives the contact point; the multibody model contains it, so it runs
    about r0*lambda/(2e) = 1.4 % longer. Tolerance 2 %.
    """
    veh = free_wheelset.summary["parameters"]["vehicle"]["wheelset"]
    e = 0.5 * free_wheelset.summary["parameters"]["track"]["rail_centre_distance"]
    expected = klingel_wavelength(veh["rolling_radius"], e, veh["conicity"])
    assert free_wheelset.status == "ok"
    assert _wavelength(free_wheelset) == pytest.approx(expected, rel=0.02)


def test_wavelength_with_roll_kinematics(free_wheelset):
    """Reference: the pure-rolling equations with the contact point's roll velocity,
    y'(1 + r0 lambda/e) = psi and psi' = -lambda y/(e r0), derived by hand, give
    L = 2 pi sqrt(r0 e / lambda + r0^2). Tolerance 0.5 % (creep and gravitational stiffness
    effects are of second order at low speed)."""
    veh = free_wheelset.summary["parameters"]["vehicle"]["wheelset"]
    r0, lam = veh["rolling_radius"], veh["conicity"]
    e = 0.5 * free_wheelset.summary["parameters"]["track"]["rail_centre_distance"]
    expected = 2.0 * math.pi * math.sqrt(r0 * e / lam + r0 * r0)
    assert _wavelength(free_wheelset) == pytest.approx(expected, rel=0.005)


def test_amplitude_stays_small_at_low_speed(free_wheelset):
    """A free wheelset's kinematic oscillation is neutrally stable at low speed (inertia
    negligible): the amplitude stays within 10 % of the initial 2 mm over six seconds."""
    assert np.max(np.abs(free_wheelset["ws1.y"])) == pytest.approx(0.002, rel=0.1)
