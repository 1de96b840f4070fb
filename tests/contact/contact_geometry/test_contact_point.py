"""A contact point's curvatures, Hertz ellipse and Kalker coefficients
(contact.contact_geometry.contact_point), against Hertz's circle (Johnson ch. 4)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from contact.contact_geometry import contact_pair, wheelset_position
from contact.profiles import profile_from_points
from tests.contact.contact_geometry.test_pair import E, NU, _rail_circle


def test_circular_wheel_on_circular_rail_reproduces_hertz():
    """Reference: Hertz (Johnson ch. 4): equal curvature sums A = B give a circle of radius
    a = (3 N R / 4 E*)^(1/3), 1/R = A + B, E* = E / (2 (1 - nu^2)). The wheel section is a
    concave circle R_w with 1/R_w = 1/R_r - 1/r0, so B = (1/R_r - 1/R_w)/2 = 1/(2 r0) = A."""
    r0, r_rail = 0.46, 0.3
    r_wheel = 1.0 / (1.0 / r_rail - 1.0 / r0)
    u = np.linspace(-0.060, 0.060, 1201)
    wheel = profile_from_points(u, r_wheel - np.sqrt(r_wheel ** 2 - u ** 2), kind="wheel",
                                units="m", name="concave circle", flange_back_y=-0.070)
    rail = _rail_circle(r_rail)
    probe = contact_pair(wheel, rail, track_gauge=1.435, gauge_height=0.014,
                         rail_inclination=0.0, flange_back_spacing=1.36, nominal_radius=r0)
    fbs = 2.0 * (probe.rail_offset - 0.070)   # tape circles above the crown tops
    pair = contact_pair(wheel, rail, track_gauge=1.435, gauge_height=0.014,
                        rail_inclination=0.0, flange_back_spacing=fbs, nominal_radius=r0)
    pos = wheelset_position(pair, 0.0, young_modulus=E, poisson_ratio=NU)
    p = pos.main(1)
    assert abs(p.wheel_lateral) < 1e-6 and abs(p.rail_lateral) < 1e-6
    assert p.wheel_transverse_curvature == pytest.approx(-1.0 / r_wheel, rel=1e-6)
    assert p.rail_transverse_curvature == pytest.approx(1.0 / r_rail, rel=1e-6)
    assert p.wheel_longitudinal_curvature == pytest.approx(1.0 / r0, rel=1e-9)
    e_star = E / (2.0 * (1.0 - NU ** 2))
    a_circle = (3.0 * 1.0 * r0 / (4.0 * e_star)) ** (1.0 / 3.0)   # 1/R = A + B = 1/r0
    assert p.a_over_b == pytest.approx(1.0, abs=1e-5)
    assert p.hertz_a == pytest.approx(a_circle, rel=1e-5)
    assert p.hertz_b == pytest.approx(a_circle, rel=1e-5)
    assert math.isfinite(p.c11) and p.c22 > 0.0
