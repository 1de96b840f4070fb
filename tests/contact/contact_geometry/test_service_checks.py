"""Service checks of a profile pair (contact.contact_geometry.service_checks): flange
thickness and clearance, flange back spacing limits by gauge (issue 24)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from contact.contact_geometry import contact_pair
from contact.profiles import profile_from_points
from studies.profile_files import load_profile
from tests.contact.contact_geometry.test_pair import STANDARD


def test_flange_clearance_of_the_shipped_pair_and_of_wider_back_spacings():
    """S1002's flange is 30.8 mm thick 14 mm above the tape circle (EN 13715: 32.5 mm at
    10 mm, the flank at 70 deg: 32.5 - 4 / tan 70 deg = 31.0 mm): with 1360 mm on 1435 mm
    (75 - 61.7) / 2 = 6.65 mm per side; 1400 mm leaves -13.3 mm (flanges wider than the
    gauge)."""
    from contact.contact_geometry import flange_clearance, flange_thickness

    wheel = load_profile("S1002", kind="wheel")
    assert flange_thickness(wheel, 0.014) == pytest.approx(0.0310, abs=3e-4)
    rail = load_profile("UIC60", kind="rail")
    for fbs, expected in ((1.360, 6.65e-3), (1.370, 1.65e-3), (1.400, -13.35e-3)):
        pair = contact_pair(wheel, rail, **{**STANDARD, "flange_back_spacing": fbs})
        assert flange_clearance(pair) == pytest.approx(expected, abs=1e-4)
    cone = profile_from_points(np.linspace(-0.065, 0.06, 100), -0.05 * np.linspace(-0.065,
                               0.06, 100), kind="wheel", units="m", flange_back_y=-0.070)
    assert math.isnan(flange_thickness(cone, 0.014))


def test_back_spacing_limits_by_gauge():
    from contact.contact_geometry import back_spacing_limits

    assert back_spacing_limits(1.435)[:2] == (1.357, 1.363)
    assert back_spacing_limits(1.450)[:2] == (1.357, 1.363)        # gauge widened in a curve
    assert back_spacing_limits(1.520)[:2] == (1.437, 1.443)        # 1440 +- 3 mm
    low, high, basis = back_spacing_limits(1.000)
    assert (low, high) == pytest.approx((0.922, 0.928)) and "shifted" in basis
