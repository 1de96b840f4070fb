"""Wear indicators (contact.wear.indicators): T-gamma, distance average, depth per 10 000 km
and seed 000's relative wear, by hand."""

from __future__ import annotations

import pytest

from contact.wear import (
    METRES_PER_10000KM,
    REFERENCE_RIM_WEAR_PER_10000KM_M,
    depth_per_10000km,
    distance_average,
    relative_flange_wear,
    t_gamma,
)


def test_unit_conversions():
    """Reference: definitions: 10 000 km = 1e7 m; seed 000 section 5.2: 1 mm per 10 000 km is
    relative wear 1."""
    assert METRES_PER_10000KM == 1.0e7
    assert depth_per_10000km(1.0e-10) == pytest.approx(1.0e-3, rel=1e-14)
    assert relative_flange_wear(REFERENCE_RIM_WEAR_PER_10000KM_M) == 1.0
    assert relative_flange_wear(1.8e-3) == pytest.approx(1.8, rel=1e-14)


def test_t_gamma_hand_numbers():
    """Reference: T-gamma definition (Pearce & Sherratt 1991), sum of |force x creepage|:
    |-2500 * 0.001| + |-1200 * 0.0005| = 2.5 + 0.6 = 3.1 N; with the spin term
    |100 N m * 0.01 1/m| = 1.0 N: 4.1 N."""
    assert t_gamma(-2500.0, 0.001, -1200.0, 0.0005) == pytest.approx(3.1, rel=1e-14)
    assert t_gamma(-2500.0, 0.001, -1200.0, 0.0005, spin_moment=100.0, spin_creepage=0.01) \
        == pytest.approx(4.1, rel=1e-14)


def test_distance_average_weights_by_distance():
    """Reference: total depth over total distance by hand: 1 s at 10 m/s with 1e-9 m/m and 1 s
    at 30 m/s with 3e-9 m/m: (10e-9 + 90e-9) / 40 = 2.5e-9 m/m."""
    assert distance_average([1e-9, 3e-9], [10.0, 30.0]) == pytest.approx(2.5e-9, rel=1e-14)
