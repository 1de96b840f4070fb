"""Critical speeds (vehicle_models/lagrange/critical_speed.py): each test names its
independent reference (a closed form, the roots of the textbook quartic, the bisection's
bracket)."""

import math

import numpy as np
import pytest

from studies.parameters import load_vehicle
from vehicle_models.lagrange import (LagrangeModel, classical_wheelset_critical_speed,
                                     linear_critical_speed)

SPRUNG_WHEELSET = {"single_wheelset.lateral_stiffness": 1.0e6,
                   "single_wheelset.yaw_stiffness": 1.0e6}
CLASSICAL = {"spin_creep": False, "gravitational_stiffness": False, "wheelset_roll": False}


def _classical_inputs(model: LagrangeModel, *, kinematic_factor: bool) -> dict:
    """Parameters of the closed form taken from the parameter set, as the model uses them."""
    ws = model.vehicle["wheelset"]
    sw = model.vehicle["single_wheelset"]
    f11, f22, _ = model.creep_coefficients()
    c2 = math.cos(model.tread_angle) ** 2            # lateral creep in the tilted contact plane
    lam, e, r0 = model.conicity, model.e, model.r0
    factor = 1.0 + r0 * lam / e + lam * lam if kinematic_factor else 1.0
    mass = ws["mass"] + ((lam / e) ** 2 * ws["inertia"][0] if kinematic_factor else 0.0)
    return dict(mass=mass, yaw_inertia=ws["inertia"][2],
                lateral_stiffness=sw["lateral_stiffness"], yaw_stiffness=sw["yaw_stiffness"],
                f11=f11, f22=f22 * c2, conicity=lam, rolling_radius=r0,
                contact_half_distance=e, lateral_kinematic_factor=factor)


def test_classical_wheelset_critical_speed(straight):
    """Reference: closed-form Hopf condition of the classical wheelset with lateral and yaw
    springs (Wickens 1965; Iwnicki 2006, ch. 'Stability'), spin, gravitational stiffness and
    roll kinematics switched off in the model as in the closed form. Tolerance 1 %."""
    veh = load_vehicle("single_wheelset", overrides=SPRUNG_WHEELSET)
    model = LagrangeModel(veh, straight, speed=10.0, **CLASSICAL)
    expected = classical_wheelset_critical_speed(**_classical_inputs(model,
                                                                     kinematic_factor=False))
    assert 20.0 < expected < 200.0
    found = linear_critical_speed(veh, straight, speeds=np.arange(5.0, 200.0, 5.0),
                                  **CLASSICAL)
    assert found == pytest.approx(expected, rel=0.01)


def test_critical_speed_with_roll_kinematics(straight):
    """Reference: the same closed form with the lateral factor A = 1 + r0 lambda/e + lambda^2
    and the roll inertia (lambda/e)^2 I_x of [D 5.1] (gyroscopic terms off). Tolerance 1 %."""
    veh = load_vehicle("single_wheelset", overrides=SPRUNG_WHEELSET)
    options = {"spin_creep": False, "gravitational_stiffness": False, "gyroscopic": False}
    model = LagrangeModel(veh, straight, speed=10.0, **options)
    expected = classical_wheelset_critical_speed(**_classical_inputs(model,
                                                                     kinematic_factor=True))
    found = linear_critical_speed(veh, straight, speeds=np.arange(5.0, 200.0, 5.0), **options)
    assert found == pytest.approx(expected, rel=0.01)


def test_closed_form_is_a_hopf_point(straight):
    """Reference: the roots of the textbook quartic (numpy.roots, not the model): at the
    closed-form speed one pair is purely imaginary, 5 % slower all roots are stable and 5 %
    faster one pair is unstable."""
    veh = load_vehicle("single_wheelset", overrides=SPRUNG_WHEELSET)
    p = _classical_inputs(LagrangeModel(veh, straight, speed=10.0, **CLASSICAL),
                          kinematic_factor=False)
    v_crit = classical_wheelset_critical_speed(**p)

    def roots(v):
        m, i, ky, kp = p["mass"], p["yaw_inertia"], p["lateral_stiffness"], p["yaw_stiffness"]
        f11, f22, lam, r0, e = (p["f11"], p["f22"], p["conicity"], p["rolling_radius"],
                                p["contact_half_distance"])
        lat = np.array([m, 2 * f22 / v, ky])
        yaw = np.array([i, 2 * f11 * e * e / v, kp])
        poly = np.polymul(lat, yaw)
        poly[-1] += (2 * f22) * (2 * f11 * e * lam / r0)
        return np.roots(poly)

    at = roots(v_crit)
    assert np.min(np.abs(at.real) / np.abs(at)) < 1e-6
    assert np.all(roots(0.95 * v_crit).real < 0.0)
    assert np.any(roots(1.05 * v_crit).real > 0.0)
    assert classical_wheelset_critical_speed(**{**p, "lateral_stiffness": 0.0,
                                                "yaw_stiffness": 0.0}) == 0.0


def test_uz_vehicle_critical_speed(uz, straight):
    """Reference: the bisection's own bracket: the least damped mode changes sign across the
    returned speed (and the vehicle is stable at the seed's running speeds)."""
    v = linear_critical_speed(uz, straight, speeds=np.arange(10.0, 200.0, 10.0),
                              tolerance=0.01)
    assert 60.0 < v < 200.0

    def least(speed):
        return min(md.damping_ratio for md in LagrangeModel(uz, straight, speed=speed).eigen())

    assert least(v - 0.05) > 0.0 > least(v + 0.05)
    assert least(200.0 / 3.6) > 0.0
