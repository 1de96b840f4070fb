"""One contact point of a wheel (:class:`ContactPoint`): its rolling radius, contact
angles, positions on wheel and rail, principal curvatures, Hertz ellipse at 1 N and Kalker
coefficients, computed at a solved wheelset position; :data:`FLANGE_ANGLE_RAD` tells a flange
contact from a tread contact."""

from __future__ import annotations

import math
from dataclasses import dataclass

from contact.creep import MAX_SEMI_AXIS_RATIO, MIN_SEMI_AXIS_RATIO, kalker_coefficients
from contact.contact_geometry.pair import ContactPair
from contact.hertz import hertz_contact_ellipse


#: A contact point whose angle exceeds this is a flange contact [rad] (45 deg).
FLANGE_ANGLE_RAD = math.pi / 4.0


@dataclass(frozen=True)
class ContactPoint:
    """One contact point of one wheel (SI units; angles and curvatures as in the module doc).

    ``separation`` [m] is its vertical gap above the closest point of that wheel (0 for the
    point that touches; at most the contact tolerance for the others).
    """

    side: int
    separation: float
    wheel_lateral: float
    rail_lateral: float
    rolling_radius: float
    contact_angle: float
    wheel_contact_angle: float
    track_lateral: float
    track_vertical: float
    wheel_longitudinal_curvature: float
    wheel_transverse_curvature: float
    rail_transverse_curvature: float
    a_over_b: float
    hertz_a: float
    hertz_b: float
    c11: float
    c22: float
    c23: float


def _point(pair: ContactPair, side: int, shift: float, roll: float, vertical: float,
           u: float, separation: float, young_modulus: float,
           poisson_ratio: float) -> ContactPoint:
    ws, rs = pair.wheel_spline, pair.rail_spline
    c, s = math.cos(roll), math.sin(roll)
    z0, z1, z2 = float(ws(u)), float(ws(u, 1)), float(ws(u, 2))
    yw = side * (pair.wheel_offset + u)
    zwh = -(pair.nominal_radius + z0)
    big_y = shift + c * yw - s * zwh
    big_z = vertical + s * yw + c * zwh
    ur = side * big_y - pair.rail_offset
    r1, r2 = float(rs(ur, 1)), float(rs(ur, 2))
    radius = pair.nominal_radius + z0
    wheel_angle = math.atan(-z1)
    angle = math.atan(-r1)
    k_long = math.cos(wheel_angle) / radius
    k_wheel = -z2 / (1.0 + z1 * z1) ** 1.5
    k_rail = r2 / (1.0 + r1 * r1) ** 1.5
    a_over_b = ha = hb = c11 = c22 = c23 = math.nan
    if k_wheel + k_rail > 0.0:
        try:
            ha, hb = hertz_contact_ellipse(
                1.0, wheel_rolling_radius=1.0 / k_long,
                rail_head_radius=(1.0 / k_rail) if k_rail != 0.0 else math.inf,
                wheel_transverse_radius=(1.0 / k_wheel) if k_wheel != 0.0 else math.inf,
                young_modulus=young_modulus, poisson_ratio=poisson_ratio)
            a_over_b = ha / hb
        except ValueError:
            pass
        if MIN_SEMI_AXIS_RATIO <= a_over_b <= MAX_SEMI_AXIS_RATIO:
            c11, c22, c23 = kalker_coefficients(a_over_b, poisson_ratio)
    return ContactPoint(side, separation, u, ur, radius, angle, wheel_angle, big_y, big_z,
                        k_long, k_wheel, k_rail, a_over_b, ha, hb, c11, c22, c23)
