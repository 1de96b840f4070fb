"""Wear indicators of studies/evaluation/metrics.py on synthetic tables with hand-computable
wear."""

from __future__ import annotations

import math

import numpy as np
import pytest

from contact.wear import (
    WHEEL_STEEL_DENSITY,
    archard_map_wear_depth_per_distance,
    contact_patch_width,
)
from studies.evaluation.metrics import steady_curve_mask, wear_indicators

R0 = 0.475
OPTIONS = dict(wheel_radius=R0, tread_ellipse_ratio=1.5, flange_ellipse_ratio=2.0,
               friction_coefficient=0.3, hardness=2.9e9)


def _table(flange_tg, flange_area, *, tread_tg=200.0, tread_area=150e-6, n=199):
    """Straight for the first 100 samples, then a left curve (outer rail right); the steady
    window is the second half of the arc (samples 149-198, 50 samples)."""
    t = np.linspace(0.0, 19.8, n)
    table = {"t": t, "speed": np.full(n, 20.0),
             "track.curvature": np.where(np.arange(n) >= 100, 1.0 / 350.0, 0.0),
             "ws1.y": np.zeros(n)}
    for side in ("left", "right"):
        table[f"ws1.{side}.flange_wear_index"] = np.zeros(n)
        table[f"ws1.{side}.wear_index"] = np.zeros(n)
        table[f"ws1.{side}.Q"] = np.full(n, 70e3)
        table[f"ws1.{side}.flange_normal_force"] = np.zeros(n)
        table[f"ws1.{side}.contact_area"] = np.full(n, tread_area)
        table[f"ws1.{side}.flange_contact_area"] = np.zeros(n)
    window = steady_curve_mask(table)
    assert window.sum() == 50
    flange_tg = np.broadcast_to(flange_tg, (50,))
    flange_area = np.broadcast_to(flange_area, (50,))
    table["ws1.right.flange_wear_index"][window] = flange_tg
    table["ws1.right.flange_contact_area"][window] = flange_area
    table["ws1.right.flange_normal_force"][window] = np.where(flange_area > 0, 30e3, 0.0)
    table["ws1.right.wear_index"][window] = flange_tg + tread_tg
    return table


def _band_depth_per_10000km(mass_per_m, width):
    return mass_per_m / (WHEEL_STEEL_DENSITY * 2 * math.pi * R0 * width) * 1e7


def test_usfd_flange_and_tread_wear_by_hand():
    """Reference: the USFD function by hand. Flange 800 N on 80 mm^2 (10 N/mm^2, mild):
    5.3e-9 kg/m per N -> 4.24e-6 kg/m, band 2 sqrt(80 mm^2 / (2 pi)) = 7.136 mm; tread 200 N
    on 150 mm^2 (1.33 N/mm^2, mild): 1.06e-6 kg/m over 2 sqrt(150 / (1.5 pi)) = 11.28 mm;
    depth = m / (rho 2 pi r0 w) per metre, times 1e7 m; masses 42.4 and 10.6 kg per 10 000 km."""
    out = wear_indicators(_table(800.0, 80e-6), **OPTIONS)
    w_f = 2 * math.sqrt(80e-6 / (2 * math.pi))
    w_t = 2 * math.sqrt(150e-6 / (1.5 * math.pi))
    assert out["wear_law"] == "usfd"
    assert out["flange_wear_band_width_m"] == pytest.approx(w_f, rel=1e-12)
    assert w_f == pytest.approx(7.136e-3, rel=1e-3)
    assert out["flange_wear_depth_per_10000km_m"] == pytest.approx(
        _band_depth_per_10000km(4.24e-6, w_f), rel=1e-12)
    assert out["tread_wear_depth_per_10000km_m"] == pytest.approx(
        _band_depth_per_10000km(1.06e-6, w_t), rel=1e-12)
    assert out["relative_flange_wear"] == pytest.approx(
        out["flange_wear_depth_per_10000km_m"] / 1e-3, rel=1e-12)
    assert out["flange_wear_mass_per_10000km_kg"] == pytest.approx(42.4, rel=1e-12)
    assert out["tread_wear_mass_per_10000km_kg"] == pytest.approx(10.6, rel=1e-12)
    assert out["flange_power_density_N_per_mm2"] == pytest.approx(10.0, rel=1e-12)
    assert out["flange_wear_regime_share"]["mild"] == pytest.approx(1.0)


def test_samples_without_flange_contact_wear_nothing():
    """Reference: distance averaging of a rate that is 0 without contact: flange contact on
    every second sample of the window (uniform speed and time step) gives half the depth of
    contact on every sample; the band width is the mean over the samples in contact."""
    full = wear_indicators(_table(800.0, 80e-6), **OPTIONS)
    half = wear_indicators(_table(np.tile([800.0, 0.0], 25), np.tile([80e-6, 0.0], 25)),
                           **OPTIONS)
    assert half["flange_wear_depth_per_10000km_m"] == pytest.approx(
        0.5 * full["flange_wear_depth_per_10000km_m"], rel=1e-2)
    assert half["flange_wear_band_width_m"] == pytest.approx(full["flange_wear_band_width_m"],
                                                             rel=1e-12)
    assert half["flange_wear_regime_share"]["no contact"] == pytest.approx(0.5, rel=1e-2)


def test_usfd_is_applied_per_sample_not_to_the_mean():
    """Reference: the USFD function is nonlinear: samples alternating 5 and 15 N/mm^2 on
    100 mm^2 wear (5.3 * 5 + 55) / 2 = 40.75 ug/(m mm^2) on average, not 5.3 * 10 = 53 at the
    mean power density (mass 100 mm^2 * 40.75 ug = 4.075e-6 kg/m, same band width)."""
    out = wear_indicators(_table(np.tile([500.0, 1500.0], 25), 100e-6), **OPTIONS)
    width = contact_patch_width(100e-6, 2.0)
    assert out["flange_wear_depth_per_10000km_m"] == pytest.approx(
        _band_depth_per_10000km(4.075e-6, width), rel=1e-2)
    assert out["flange_wear_regime_share"]["mild"] == pytest.approx(0.5, rel=1e-2)
    assert out["flange_wear_regime_share"]["severe"] == pytest.approx(0.5, rel=1e-2)


def test_archard_alternative_equals_the_contact_law():
    """Reference: second formulation - the study's Archard route is contact.wear's
    archard_map_wear_depth_per_distance on the same samples (uniform samples: plain mean)."""
    out = wear_indicators(_table(300.0, 100e-6), **(OPTIONS | {"law": "archard_jendel"}))
    width = contact_patch_width(100e-6, 2.0)
    per_m = archard_map_wear_depth_per_distance(300.0, 30e3, 100e-6, 20.0,
                                                friction_coefficient=0.3, wheel_radius=R0,
                                                band_width=width)
    assert out["wear_law"] == "archard_jendel"
    assert out["flange_wear_depth_per_10000km_m"] == pytest.approx(per_m * 1e7, rel=1e-12)


def test_missing_contact_area_columns_give_no_wear():
    table = _table(800.0, 80e-6)
    for side in ("left", "right"):
        del table[f"ws1.{side}.flange_contact_area"]
    out = wear_indicators(table, **OPTIONS)
    assert out["flange_wear_depth_per_10000km_m"] is None and out["relative_flange_wear"] is None


def test_unknown_wear_law_is_rejected():
    with pytest.raises(ValueError, match="wear law"):
        wear_indicators(_table(800.0, 80e-6), **(OPTIONS | {"law": "calibrated"}))
