"""Where a yawed wheel touches its rail, and the creepages there (contact.wheelset.contact_patch).

References: an exact geometric construction (the cone and the rail line placed in space, the
touching line found by brute force over the angle about the axle, the material velocity by
finite differences of the rigid-body motion) and the hand-derived small-angle result
``xi_y = -psi / cos(gamma)`` of a flange contact that leads the axle by ``r tan(gamma) psi``
(issue text; A. H. Wickens, Fundamentals of Rail Vehicle Dynamics, 2003, ch. 2).
"""

import math

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from contact.wheelset import (TrackFrame, WheelsetContactParameters, contact_point_angle,
                              wheelset_rail_forces)

R0, LAM, CLEAR, E = 0.46, 0.05, 0.007, 0.8
GAMMA, H_F, W_H = math.radians(60.0), 0.028, 0.0375
KV, LOAD, V = 1.3e8, 70000.0, 30.0


PARAMS = WheelsetContactParameters(
    rolling_radius=R0, conicity=LAM, flange_clearance=CLEAR, flange_angle=GAMMA,
    flange_height=H_F, contact_half_distance=E, head_half_width=W_H,
    rail_lateral_stiffness=2.5e7, rail_lateral_damping=0.0, vertical_stiffness=KV,
    vertical_damping=0.0, friction_coefficient=0.3, contact_onset_length=0.0,
    reference_normal_force=LOAD, f11=9.0e6, f22=8.0e6, f23=1.0e4)


FRAME = TrackFrame((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


def _yaw_rotation(psi):
    c, s = math.cos(psi), math.sin(psi)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _touching_angle(radius, tan_gamma, side, rail_direction):
    """Brute force: the angle phi about the axle (from below, positive forwards) of the circle
    point through which a line along ``rail_direction`` (wheelset axes) touches the cone
    ``r(xi) = radius - side tan_gamma xi`` from outside. A line through a point of the circle
    either enters the wheel (its smallest ``rho - r(xi)`` is negative) or touches it (zero):
    the touching one has the largest minimum."""
    t = np.asarray(rail_direction, float) / np.linalg.norm(rail_direction)

    def clearance(phi):
        point = np.array([radius * math.sin(phi), 0.0, -radius * math.cos(phi)])

        def gap(s):
            x = point + s * t
            return math.hypot(x[0], x[2]) - (radius - side * tan_gamma * x[1])

        best = minimize_scalar(gap, bounds=(-0.2, 0.2), method="bounded",
                               options={"xatol": 1e-13})
        return min(best.fun, 0.0)

    phis = np.linspace(-0.1, 0.1, 401)
    k = int(np.argmax([clearance(p) for p in phis]))
    lo, hi = phis[max(k - 1, 0)], phis[min(k + 1, len(phis) - 1)]
    for _ in range(80):  # golden-section refinement of the maximum
        m1, m2 = lo + 0.382 * (hi - lo), lo + 0.618 * (hi - lo)
        if clearance(m1) < clearance(m2):
            lo = m1
        else:
            hi = m2
    return 0.5 * (lo + hi), clearance(0.5 * (lo + hi))


@pytest.mark.parametrize("psi_mrad", [1.0, 5.0, 20.0])
@pytest.mark.parametrize("side", [1.0, -1.0])
@pytest.mark.parametrize("tan_gamma", [math.tan(GAMMA), LAM])
def test_contact_point_against_brute_force_construction(psi_mrad, side, tan_gamma):
    """The closed-form angle of :func:`contact_point_angle` equals the brute-force touching
    angle to 1e-6 rad, for a flange (60 deg) and a tread (cone 1:20), yaw 1, 5 and 20 mrad
    against a rail that also climbs at 3 mrad; and it is ``asin(side tan(gamma) tan(psi))``
    on a level rail."""
    psi = psi_mrad * 1.0e-3
    rail = _yaw_rotation(psi).T @ np.array([1.0, 0.0, 0.003])  # rail in wheelset axes
    cos_phi, sin_phi = contact_point_angle(tuple(rail), tan_gamma, side)
    assert cos_phi ** 2 + sin_phi ** 2 == pytest.approx(1.0, abs=1e-14)
    phi_brute, gap = _touching_angle(R0 + 0.014, tan_gamma, side, rail)
    assert abs(gap) < 1.0e-9  # the line through the point touches, it does not cut
    assert math.atan2(sin_phi, cos_phi) == pytest.approx(phi_brute, abs=1.0e-6)
    level = _yaw_rotation(psi).T @ np.array([1.0, 0.0, 0.0])
    _, sin_level = contact_point_angle(tuple(level), tan_gamma, side)
    assert sin_level == pytest.approx(side * tan_gamma * math.tan(psi), rel=1e-12)


def _pressed_state(psi, side):
    """Wheelset yawed by psi, shifted 1 mm into the flange of ``side``, rolling at V with the
    tread's pure-rolling spin; global axes = track axes."""
    rot = _yaw_rotation(psi)
    axle = tuple(rot[:, 1])
    y = side * (CLEAR + 0.001)
    spin = V / R0
    centre = (0.0, y, R0 - LOAD / KV)
    omega = tuple(spin * a for a in axle)
    return centre, (V, 0.0, 0.0), axle, omega


@pytest.mark.parametrize("psi_mrad", [1.0, 5.0, 20.0])
@pytest.mark.parametrize("side", [1.0, -1.0])
def test_flange_creepages_against_finite_differences_of_the_motion(psi_mrad, side):
    """The law's flange creepages equal those of the material point at the brute-force
    contact point, its velocity from finite differences of the rigid-body motion (centre
    translating, body turning about omega), projected on the patch axes built from finite
    differences of the cone surface (rolling direction along the circle, normal from the two
    surface tangents): to 1e-7 (creepages), 1e-5 1/m (spin)."""
    psi = psi_mrad * 1.0e-3
    name = "left" if side > 0 else "right"
    centre, velocity, axle, omega = _pressed_state(psi, side)
    *_, info = wheelset_rail_forces(centre, velocity, axle, omega, FRAME, PARAMS, details=True)
    wheel = info[name]
    assert wheel["flange_normal_force"] > 0.0

    rot = _yaw_rotation(psi)
    y = centre[1]
    radius = R0 + side * LAM * y + 0.5 * H_F  # the flange circle of the law
    xi = side * (E - W_H) - y
    tan_g = math.tan(GAMMA)
    rail = rot.T @ np.array([1.0, 0.0, 0.0])
    phi, _ = _touching_angle(radius, tan_g, side, rail)

    def surface(phi_, xi_):  # cone point in wheelset axes (forward, axle, up)
        r = radius - side * tan_g * (xi_ - xi)
        return np.array([r * math.sin(phi_), xi_, -r * math.cos(phi_)])

    h = 1.0e-6
    d_phi = (surface(phi + h, xi) - surface(phi - h, xi)) / (2 * h)
    d_xi = (surface(phi, xi + h) - surface(phi, xi - h)) / (2 * h)
    along = d_phi / np.linalg.norm(d_phi)
    normal = np.cross(d_xi, d_phi)
    normal /= np.linalg.norm(normal)
    if normal[2] > 0.0:
        normal = -normal  # out of the wheel, towards the rail (downwards)
    lateral = np.cross(along, normal)

    point = np.asarray(centre) + rot @ surface(phi, xi)
    w = np.asarray(omega)

    def material(t):  # the material point at time t: translation and rotation about omega
        angle = np.linalg.norm(w) * t
        k = w / np.linalg.norm(w)
        r = point - np.asarray(centre)
        turned = (r * math.cos(angle) + np.cross(k, r) * math.sin(angle)
                  + k * np.dot(k, r) * (1 - math.cos(angle)))
        return np.asarray(centre) + np.asarray(velocity) * t + turned

    dt = 1.0e-7
    vel = rot.T @ ((material(dt) - material(-dt)) / (2 * dt))  # in wheelset axes
    assert wheel["flange_creepage_longitudinal"] == pytest.approx(vel @ along / V, abs=1e-7)
    assert wheel["flange_creepage_lateral"] == pytest.approx(vel @ lateral / V, abs=1e-7)
    assert wheel["flange_spin"] == pytest.approx(-(rot.T @ w) @ normal / V, abs=1e-5)


@pytest.mark.parametrize("psi_mrad", [1.0, 5.0, 20.0])
def test_flange_lateral_creepage_is_yaw_over_cos_gamma(psi_mrad):
    """Hand-derived small-angle result: with the lead ``r_f tan(gamma) psi`` the flange's
    lateral creepage is ``-psi / cos(gamma)`` (2 psi at 60 deg), not ``-psi cos(gamma)``
    (the spin's share ``Omega r_f sin(phi)`` in the tilted contact lateral cancels against the
    tilt of the rolling direction, so ``r_f / r`` drops out); within 1e-3 (``psi^2`` terms)."""
    psi = -psi_mrad * 1.0e-3  # right flange attacked: the axle points outwards-forwards
    *_, info = wheelset_rail_forces(*_pressed_state(psi, -1.0), FRAME, PARAMS, details=True)
    ratio = info["right"]["flange_creepage_lateral"] / psi
    assert ratio == pytest.approx(-1.0 / math.cos(GAMMA), rel=1e-3)
    # the plane-of-the-axle contact (no lead) would give cos(gamma): four times less at 60 deg
    assert abs(ratio) > 3.9 * math.cos(GAMMA)


def test_flange_friction_is_carried_by_the_rail():
    """Force balance (statics of the flange patch): the lateral force the flange patch puts
    on its rail, normal force and creep force together, equals the rail's spring reaction
    ``k push-out`` to 0.5 %: the normal force follows from the reaction less the lateral
    share of the creep force."""
    psi = -0.006
    state = _pressed_state(psi, -1.0)
    *_, info = wheelset_rail_forces(*state, FRAME, PARAMS, details=True)
    wheel = info["right"]
    n = wheel["flange_normal_force"]
    push = wheel["rail_deflection"]
    assert push == pytest.approx(0.001, rel=1e-9)
    reaction = PARAMS.rail_lateral_stiffness * push
    assert wheel["flange_force"] == pytest.approx(reaction, rel=1e-12)
    # without friction the normal force would be P / sin(gamma); the lateral creepage makes a
    # creep force whose lateral share changes it by several per cent
    assert abs(n * math.sin(GAMMA) - reaction) > 0.02 * reaction
    no_friction = wheelset_rail_forces(*state, FRAME, PARAMS.__class__(
        **{**{f: getattr(PARAMS, f) for f in PARAMS.__dataclass_fields__},
           "friction_coefficient": 1e-9}), details=True)[2]["right"]
    assert no_friction["flange_normal_force"] * math.sin(GAMMA) == pytest.approx(reaction,
                                                                                 rel=1e-6)
