"""The rigid contact search at one shift (contact.contact_geometry.search), against the
conical model (a straight-line 'profile', Delta r = 2 lambda y) and the zone candidates
against the local minima."""

from __future__ import annotations

import math

import numpy as np
import pytest

from contact.contact_geometry import contact_pair, wheelset_position
from contact.profiles import profile_from_points
from tests.contact.contact_geometry.test_pair import E, NU, _rail_circle, s1002_pair  # noqa: F401


def test_straight_line_profile_reproduces_the_conical_model():
    """Reference: the conical model. A cone on knife-edge rails touches at fixed rail points,
    so r = r0 - lambda u with u the contact's position along the axle, which gives exactly
    Delta r = 2 lambda y_axle, y_axle = y cos(phi) + h sin(phi) the shift measured along the
    rolled axle (h the axle height): the conical model's 2 lambda y, which has no roll
    (phi = 0). Contact angle atan(lambda) to the axle. The rail here has a 1 mm crown, which
    moves its contact point by R phi: 2 lambda R |phi| < 5e-8 m."""
    lam = 0.05
    u = np.linspace(-0.065, 0.060, 600)
    cone = profile_from_points(u, -lam * u, kind="wheel", units="m", name="cone",
                               flange_back_y=-0.070)
    pair = contact_pair(cone, _rail_circle(0.001, half_width=0.0008, step=1e-5),
                        track_gauge=1.435, gauge_height=0.014, rail_inclination=0.0, flange_back_spacing=1.36, nominal_radius=0.46)
    for y in (-0.005, -0.002, 0.0, 0.001, 0.003, 0.005):
        pos = wheelset_position(pair, y, young_modulus=E, poisson_ratio=NU)
        left, right = pos.main(1), pos.main(-1)
        y_axle = y * math.cos(pos.roll) + pos.vertical * math.sin(pos.roll)
        assert left.rolling_radius - right.rolling_radius == pytest.approx(2 * lam * y_axle,
                                                                           abs=1e-7)
        assert abs(2 * lam * 0.001 * pos.roll) < 5e-8
        # the roll's share is first order small: Delta r = 2 lambda y within lambda r0 / e
        assert left.rolling_radius - right.rolling_radius == pytest.approx(
            2 * lam * y, rel=lam * 0.46 / 0.75 * 1.2, abs=1e-12)
        assert left.wheel_contact_angle == pytest.approx(math.atan(lam), abs=1e-9)
        assert right.wheel_contact_angle == pytest.approx(math.atan(lam), abs=1e-9)
        assert len(pos.contacts[1]) == len(pos.contacts[-1]) == 1
        # track-plane angle = wheel angle + side * roll
        assert left.contact_angle == pytest.approx(left.wheel_contact_angle + pos.roll,
                                                   abs=1e-9)
        assert right.contact_angle == pytest.approx(right.wheel_contact_angle - pos.roll,
                                                    abs=1e-9)


def test_zone_candidates_against_the_local_minima(s1002_pair):
    """Reference: the local-minimum search. With tread and flange zones (45 deg), the zone
    holding the closed contact gives the same point as the local-minimum search; before the
    flange contact the flange zone's closest point is its edge (wheel contact angle 45 deg,
    the conformal flange root has no second minimum) with a gap; after it, the flank's
    tangency point touches and the tread zone's edge lifts."""
    zone = math.pi / 4.0
    for y, touching in ((0.0061, 0), (0.0065, 1)):
        plain = wheelset_position(s1002_pair, y, young_modulus=E, poisson_ratio=NU)
        zoned = wheelset_position(s1002_pair, y, young_modulus=E, poisson_ratio=NU,
                                  contact_tolerance_m=8e-3, zone_angle=zone)
        assert zoned.roll == plain.roll
        tread, flange = zoned.contacts[1]  # field side first
        assert tread.wheel_contact_angle < zone <= flange.wheel_contact_angle
        closed = (tread, flange)[touching]
        other = (tread, flange)[1 - touching]
        assert closed.separation == 0.0
        assert closed.wheel_lateral == pytest.approx(plain.main(1).wheel_lateral, abs=2e-5)
        assert other.separation > 2e-5
        assert abs(other.wheel_contact_angle - zone) < 0.02  # the zone's edge
