"""Archard's wear law and the Jendel wear map (contact.wear.archard), by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from contact.wear import (
    JENDEL_WEAR_MAP,
    archard_map_wear_depth_per_distance,
    archard_wear_depth_per_distance,
    archard_wear_volume,
    archard_wear_volume_rate,
    depth_per_10000km,
    energy_wear_depth_per_distance,
    jendel_wear_coefficient,
    relative_flange_wear,
    t_gamma,
    usfd_wear_rate,
)


def test_archard_volume_rate_hand_numbers():
    """Reference: Archard (1953) dV/dt = k N v / H by hand: k = 5e-4, N = 50 kN, v = 0.1 m/s,
    H = 2.5 GPa: 5e-4 * 5e4 * 0.1 / 2.5e9 = 1.0e-9 m^3/s."""
    rate = archard_wear_volume_rate(50.0e3, 0.1, wear_coefficient=5e-4, hardness=2.5e9)
    assert rate == pytest.approx(1.0e-9, rel=1e-14)


def test_archard_volume_hand_numbers():
    """Reference: Archard (1953) V = k N s / H by hand: k = 1e-3, N = 1 kN, s = 2 m, H = 1 GPa:
    1e-3 * 1e3 * 2 / 1e9 = 2e-9 m^3 (= 2 mm^3)."""
    assert archard_wear_volume(1.0e3, 2.0, wear_coefficient=1e-3, hardness=1e9) == \
        pytest.approx(2.0e-9, rel=1e-14)


def test_zero_slip_gives_zero_wear():
    """Reference: Archard (1953): no sliding, no wear (rate, depth and T-gamma routes)."""
    assert archard_wear_volume_rate(80e3, 0.0, wear_coefficient=1e-3) == 0.0
    assert archard_wear_depth_per_distance(80e3, 0.0, 30.0, wear_coefficient=1e-3,
                                           wheel_radius=0.525, band_width=0.01) == 0.0
    assert t_gamma(5e3, 0.0, 3e3, 0.0) == 0.0
    assert energy_wear_depth_per_distance(0.0, wear_coefficient=1e-3, friction_coefficient=0.3,
                                          wheel_radius=0.525, band_width=0.01) == 0.0
    assert usfd_wear_rate(0.0, 100e-6) == 0.0


@pytest.mark.parametrize("factor", [0.5, 2.0, 3.7])
def test_linear_in_normal_force_and_sliding_speed(factor):
    """Reference: Archard (1953): worn volume proportional to N and to v_slip separately."""
    base = archard_wear_volume_rate(30e3, 0.2, wear_coefficient=2e-4)
    assert archard_wear_volume_rate(factor * 30e3, 0.2, wear_coefficient=2e-4) == \
        pytest.approx(factor * base, rel=1e-13)
    assert archard_wear_volume_rate(30e3, factor * 0.2, wear_coefficient=2e-4) == \
        pytest.approx(factor * base, rel=1e-13)


def test_sliding_direction_does_not_matter_and_arrays_broadcast():
    """Reference: Archard (1953) uses the sliding distance, a magnitude."""
    rates = archard_wear_volume_rate(np.array([1e3, 2e3]), np.array([-0.1, 0.1]),
                                     wear_coefficient=1e-3, hardness=1e9)
    assert np.allclose(rates, [1e-10, 2e-10], rtol=1e-14)


def test_depth_per_distance_hand_numbers_and_10000km_conversion():
    """Reference: hand computation of the circumferential-band depth dV/(V 2 pi r w):
    k = 5e-4, N = 50 kN, v = 0.1 m/s, H = 2.5 GPa -> 1e-9 m^3/s; V = 25 m/s -> 4e-11 m^3 per
    metre; band 2 pi * 0.5 m * 0.01 m = 0.0314159 m^2 -> 1.27324e-9 m/m; x 1e7 m = 12.7324 mm
    per 10 000 km; relative wear 12.7324."""
    per_m = archard_wear_depth_per_distance(50e3, 0.1, 25.0, wear_coefficient=5e-4,
                                            hardness=2.5e9, wheel_radius=0.5, band_width=0.01)
    assert per_m == pytest.approx(4e-11 / (2 * math.pi * 0.5 * 0.01), rel=1e-13)
    assert per_m == pytest.approx(1.27324e-9, rel=1e-5)
    per_10000 = depth_per_10000km(per_m)
    assert per_10000 == pytest.approx(12.7324e-3, rel=1e-5)
    assert relative_flange_wear(per_10000) == pytest.approx(12.7324, rel=1e-5)


def test_energy_route_equals_archard_for_a_sliding_contact():
    """Reference: Archard with a fully sliding contact: friction force mu N, T-gamma =
    mu N v_slip / V, so k T-gamma / (mu H) = k N v_slip / (H V)."""
    n, v_slip, v, mu = 40e3, 0.15, 30.0, 0.35
    tg = t_gamma(mu * n, v_slip / v, 0.0, 0.0)
    a = archard_wear_depth_per_distance(n, v_slip, v, wear_coefficient=3e-4, wheel_radius=0.45,
                                        band_width=0.004)
    e = energy_wear_depth_per_distance(tg, wear_coefficient=3e-4, friction_coefficient=mu,
                                       wheel_radius=0.45, band_width=0.004)
    assert e == pytest.approx(a, rel=1e-13)


def test_jendel_wear_map_regions():
    """Reference: the wear-map regions of Jendel (2002) as quoted: boundaries 0.2 and 0.7 m/s,
    seizure above 0.8 H; coefficients inside the quoted ranges (1-10)e-4, (30-40)e-4,
    (1-10)e-4, (300-400)e-4."""
    h = 2.9e9
    k = jendel_wear_coefficient(np.array([0.1, 0.3, 1.0, 0.1]),
                                np.array([1e9, 1e9, 1e9, 0.9 * h]), hardness=h)
    assert list(k) == [JENDEL_WEAR_MAP.k_low_slip, JENDEL_WEAR_MAP.k_severe,
                       JENDEL_WEAR_MAP.k_high_slip, JENDEL_WEAR_MAP.k_seizure]
    assert 1e-4 <= JENDEL_WEAR_MAP.k_low_slip <= 10e-4
    assert 30e-4 <= JENDEL_WEAR_MAP.k_severe <= 40e-4
    assert 1e-4 <= JENDEL_WEAR_MAP.k_high_slip <= 10e-4
    assert 300e-4 <= JENDEL_WEAR_MAP.k_seizure <= 400e-4
    assert jendel_wear_coefficient(0.2, 1e9, hardness=h) == JENDEL_WEAR_MAP.k_severe
    assert jendel_wear_coefficient(0.7, 1e9, hardness=h) == JENDEL_WEAR_MAP.k_high_slip


@pytest.mark.parametrize("kwargs", [dict(hardness=0.0), dict(wear_coefficient=-1.0)])
def test_bad_input_rejected(kwargs):
    """Reference: Archard's law needs H > 0 and k >= 0."""
    options = dict(wear_coefficient=1e-3, hardness=1e9) | kwargs
    with pytest.raises(ValueError):
        archard_wear_volume_rate(1e3, 0.1, **options)


def test_archard_map_hand_numbers():
    """Reference: Archard (1953) with the Jendel (2002) map, by hand: T-gamma 300 N, N = 50 kN,
    V = 20 m/s, mu = 0.3 -> v_slip = 20 * 300 / (0.3 * 5e4) = 0.4 m/s (0.2-0.7: k = 35e-4);
    p = 5e4 / 100e-6 = 0.5 GPa < 0.8 H; volume 35e-4 * 300 / (0.3 * 2.9e9) = 1.2069e-9 m^3/m;
    over 2 pi * 0.475 m * 4 mm: 1.01097e-7 m/m. At 1/4 of the T-gamma (0.1 m/s, k = 5e-4) the
    depth is 1/4 * 5/35 of that; without contact 0."""
    kw = dict(friction_coefficient=0.3, wheel_radius=0.475, band_width=0.004)
    depth = archard_map_wear_depth_per_distance(300.0, 5e4, 100e-6, 20.0, **kw)
    assert depth == pytest.approx(35e-4 * 300 / (0.3 * 2.9e9) / (2 * math.pi * 0.475 * 0.004),
                                  rel=1e-12)
    assert depth == pytest.approx(1.01097e-7, rel=1e-5)
    low = archard_map_wear_depth_per_distance(75.0, 5e4, 100e-6, 20.0, **kw)
    assert low == pytest.approx(depth / 4 * 5 / 35, rel=1e-12)
    assert archard_map_wear_depth_per_distance(300.0, 0.0, 0.0, 20.0, **kw) == 0.0
