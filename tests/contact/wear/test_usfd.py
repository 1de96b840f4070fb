"""The USFD T-gamma/A wear function (contact.wear.usfd): branches, regimes, boundaries, area
dependence, by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from contact.wear import (
    USFD_R8T_WEAR_FUNCTION,
    usfd_mass_loss_per_distance,
    usfd_wear_depth_per_distance,
    usfd_wear_rate,
    usfd_wear_regime,
)


@pytest.mark.parametrize("tg_per_mm2, expected", [
    (5.0, 5.3 * 5.0),          # mild: 26.5
    (10.0, 53.0),              # mild
    (10.4, 55.0),              # severe from the mild limit
    (50.0, 55.0),              # severe plateau
    (77.2, 55.0),              # still severe at the limit
    (100.0, 61.9 * 100.0 - 4778.7),   # catastrophic: 1411.3
])
def test_usfd_wear_rate_branches(tg_per_mm2, expected):
    """Reference: the USFD wear function as quoted from Braghin et al. (2006), by hand:
    5.3 x (x < 10.4), 55.0 (10.4 <= x <= 77.2), 61.9 x - 4778.7 (x > 77.2), x in N/mm^2."""
    area = 80e-6                     # 80 mm^2
    tg = tg_per_mm2 * 80.0           # N
    assert usfd_wear_rate(tg, area) == pytest.approx(expected, rel=1e-12)


def test_usfd_mass_and_depth_hand_numbers():
    """Reference: by hand, T-gamma 800 N on 80 mm^2 (10 N/mm^2, mild): 53 ug/(m mm^2) * 80 mm^2
    = 4240 ug/m = 4.24e-6 kg/m; over a band 2 pi * 0.5 * 0.01 m^2 of steel 7850 kg/m^3:
    4.24e-6 / (7850 * 0.0314159) = 1.71929e-8 m/m."""
    assert usfd_mass_loss_per_distance(800.0, 80e-6) == pytest.approx(4.24e-6, rel=1e-12)
    depth = usfd_wear_depth_per_distance(800.0, 80e-6, wheel_radius=0.5, band_width=0.01)
    assert depth == pytest.approx(4.24e-6 / (7850.0 * 2 * math.pi * 0.5 * 0.01), rel=1e-12)
    assert depth == pytest.approx(1.71929e-8, rel=1e-5)


F = USFD_R8T_WEAR_FUNCTION


@pytest.mark.parametrize("x, code, expected", [
    (10.4 * (1 - 1e-9), 1, 5.3 * 10.4 * (1 - 1e-9)),     # last mild point: 55.12
    (10.4, 2, 55.0),                                      # boundary belongs to severe
    (77.2, 2, 55.0),                                      # boundary still severe
    (77.3, 3, 61.9 * 77.3 - 4778.7),                      # first catastrophic: 6.17
    (78.1, 3, 61.9 * 78.1 - 4778.7),                      # back at the plateau level: 55.69
])
def test_usfd_regime_boundaries(x, code, expected):
    """Reference: the published regimes (Lewis and Dwyer-Joyce 2004; Braghin et al. 2006) by
    hand: mild below 10.4 N/mm^2, severe from 10.4 to 77.2 inclusive, catastrophic above."""
    area = 120e-6
    assert usfd_wear_regime(x * 120.0, area) == code
    assert usfd_wear_rate(x * 120.0, area) == pytest.approx(expected, rel=1e-12)


def test_usfd_continuity_at_the_mild_limit_and_the_published_dip():
    """Reference: the published coefficients by hand: at 10.4 N/mm^2 the mild line gives
    5.3 * 10.4 = 55.12 against the plateau 55.0 (continuous within 0.22 %); at 77.2 the
    catastrophic line gives 61.9 * 77.2 - 4778.7 = -0.02, i.e. the function as published
    drops to 0 there and regains the plateau only at 4833.7 / 61.9 = 78.09 N/mm^2."""
    area = 1e-4
    below, above = usfd_wear_rate(10.4 * 100 * (1 - 1e-12), area), usfd_wear_rate(1040.0, area)
    assert abs(below - above) / above < 0.0022
    assert usfd_wear_rate(77.2 * 100 * (1 + 1e-9), area) == pytest.approx(0.0, abs=0.01)
    regain = (F.severe_rate + F.catastrophic_offset) / F.catastrophic_slope
    assert regain == pytest.approx(78.09, abs=0.005)
    assert usfd_wear_rate(regain * 100, area) == pytest.approx(55.0, rel=1e-9)


@pytest.mark.parametrize("area_mm2", [20.0, 60.0, 150.0])
def test_usfd_mild_mass_loss_depends_on_t_gamma_alone(area_mm2):
    """Reference: in the mild regime rate * A = 5.3 (T gamma / A) A = 5.3 T gamma: the mass
    worn per metre is 5.3e-9 kg/m per N of T-gamma, independent of the area; by hand 100 N
    gives 5.3e-7 kg/m on every patch larger than 100 / 10.4 = 9.6 mm^2."""
    assert usfd_mass_loss_per_distance(100.0, area_mm2 * 1e-6) == pytest.approx(5.3e-7,
                                                                                rel=1e-12)


@pytest.mark.parametrize("x", [5.0, 40.0, 120.0])
def test_usfd_mass_loss_linear_in_area_at_fixed_power_density(x):
    """Reference: the USFD rate depends on T gamma / A only, so at a fixed T gamma / A the mass
    worn per metre is proportional to the area (mild, severe and catastrophic)."""
    one = usfd_mass_loss_per_distance(x * 50.0, 50e-6)
    assert usfd_mass_loss_per_distance(x * 150.0, 150e-6) == pytest.approx(3.0 * one, rel=1e-12)


def test_usfd_samples_without_contact_wear_nothing():
    """Reference: no contact patch, no wear: area 0 gives rate, mass and depth 0 and regime
    'no contact' (code 0), also with a band width 0 at that sample."""
    tg = np.array([0.0, 800.0, 50.0])
    area = np.array([0.0, 80e-6, 0.0])
    assert list(usfd_wear_regime(tg, area)) == [0, 1, 0]
    assert list(usfd_wear_rate(tg, area)) == [0.0, 53.0, 0.0]
    depth = usfd_wear_depth_per_distance(tg, area, wheel_radius=0.5,
                                         band_width=np.array([0.0, 0.01, 0.0]))
    assert depth[0] == 0.0 and depth[2] == 0.0
    assert depth[1] == pytest.approx(4.24e-6 / (7850.0 * 2 * math.pi * 0.5 * 0.01), rel=1e-12)


def test_band_width_must_be_positive_where_material_is_worn():
    with pytest.raises(ValueError, match="band_width"):
        usfd_wear_depth_per_distance(800.0, 80e-6, wheel_radius=0.5, band_width=0.0)
