"""Run criteria of studies/evaluation/criteria.py on synthetic tables, and the speed-limit
bisection."""

from __future__ import annotations

import math

import numpy as np
import pytest

from contact.safety import nadal_limit
from studies.evaluation.criteria import (
    comfort_check,
    derailment_check,
    exceedance_lengths,
    find_speed_limit,
    max_body_tilt_rad,
    sliding_mean,
)

Q0 = 60.0e3                    # static wheel load [N]
GAMMA = math.radians(70.0)
MU = 0.36


def _table(n: int = 1001, length: float = 100.0) -> dict:
    """Two wheelsets on 100 m of track, 0.1 m sample spacing, static loads, no lateral force."""
    s = np.linspace(0.0, length, n)
    table = {"t": s / 25.0, "s": s, "speed": np.full(n, 25.0),
             "track.curvature": np.where(s >= 30.0, 1.0 / 350.0, 0.0),
             "track.cant": np.where(s >= 30.0, 0.15, 0.0), "body.a_lat": np.zeros(n)}
    for ws in ("ws1", "ws2"):
        table[f"{ws}.y"] = np.zeros(n)
        for side in ("left", "right"):
            table[f"{ws}.{side}.Y"] = np.zeros(n)
            table[f"{ws}.{side}.Q"] = np.full(n, Q0)
    return table


def _stations(table, start, count):
    return slice(int(round(start / 0.1)), int(round(start / 0.1)) + count)


def test_exceedance_lengths_hand_numbers():
    """Reference: by hand, samples every 0.1 m each stand for 0.1 m of track: runs of 3 and 1
    samples cover 0.3 m and 0.1 m."""
    s = np.arange(10) * 0.1
    flags = [0, 1, 1, 1, 0, 0, 1, 0, 0, 0]
    assert exceedance_lengths(s, np.array(flags, bool)) == pytest.approx([0.3, 0.1], abs=1e-12)
    assert exceedance_lengths(s, np.zeros(10, bool)) == []


def test_sliding_mean_of_constant_linear_and_short_records():
    """Reference: means by hand: a constant is its own mean; a linear function's centred mean
    is its value at the centre; a record shorter than the window gives its overall mean."""
    s = np.linspace(0.0, 10.0, 101)
    assert np.allclose(sliding_mean(s, np.full(101, 3.0), 2.0), 3.0, rtol=0, atol=1e-12)
    mean = sliding_mean(s, 2.0 * s + 1.0, 2.0)
    interior = (s >= 1.0) & (s <= 9.0)
    assert np.allclose(mean[interior], 2.0 * s[interior] + 1.0, rtol=0, atol=1e-12)
    assert np.allclose(mean[s < 1.0], 2.0 * 1.0 + 1.0, atol=1e-12)      # window shifted inwards
    assert np.allclose(sliding_mean(s, 2.0 * s, 20.0), 10.0, atol=1e-12)


def test_nadal_exceeded_over_less_than_2_m_is_tolerated():
    """Reference: Nadal (1908) limit for 70 deg, mu = 0.36: 1.2003 (contact.safety); Y/Q = 1.3
    on the unloaded (Q = 30 kN) outer (right) wheel over 15 samples = 1.5 m < 2 m: no flange
    climbing (and a 2 m mean of sum Y = 39 kN * 1.5/2 = 29 kN, below Prud'homme's 50 kN)."""
    table = _table()
    table["ws1.right.Q"][_stations(table, 40.0, 15)] = 30e3
    table["ws1.right.Y"][_stations(table, 40.0, 15)] = 1.3 * 30e3
    out = derailment_check(table, flange_angle=GAMMA, friction=MU, static_wheel_load=Q0,
                           length_m=2.0)
    assert out["nadal_limit"] == pytest.approx(nadal_limit(GAMMA, MU), rel=1e-15)
    assert out["max_Y_over_Q"] == pytest.approx(1.3, rel=1e-12)
    assert out["max_exceedance_length_m"] == pytest.approx(1.5, abs=1e-9)
    assert not out["flange_climbing"] and out["safe"]
    assert out["wheels"]["ws1.right"]["max_exceedance_length_m"] == pytest.approx(1.5, abs=1e-9)
    assert out["wheels"]["ws2.left"]["max_exceedance_length_m"] == 0.0


def test_nadal_exceeded_over_more_than_2_m_is_flange_climbing():
    """Reference: the brief's criterion: exceeded over more than 2 m (25 samples = 2.5 m)."""
    table = _table()
    table["ws2.left.Y"][_stations(table, 60.0, 25)] = -1.25 * Q0     # left wheel: Y < 0 climbs
    out = derailment_check(table, flange_angle=GAMMA, friction=MU, static_wheel_load=Q0,
                           length_m=2.0)
    assert out["max_exceedance_length_m"] == pytest.approx(2.5, abs=1e-9)
    assert out["flange_climbing"] and not out["safe"]
    assert out["wheels"]["ws2.left"]["flange_climbing"]
    assert not out["wheels"]["ws1.right"]["flange_climbing"]


def test_prudhomme_sliding_mean_over_2_m():
    """Reference: Prud'homme's limit 10 kN + 2 Q0/3 = 50 kN for Q0 = 60 kN; a 2 m mean by
    hand: sum Y = 45 kN with a 35 kN excess over 0.5 m gives 45 + 35 * 0.5/2 = 53.75 kN > 50 kN;
    over 0.2 m it gives 48.5 kN (safe), although the peak 80 kN exceeds the limit."""
    for count, expected, shifting in ((5, 53.75e3, True), (2, 48.5e3, False)):
        table = _table()
        table["ws1.left.Y"][:] = 25e3
        table["ws1.right.Y"][:] = 20e3
        table["ws1.left.Y"][_stations(table, 50.0, count)] += 35e3
        out = derailment_check(table, flange_angle=GAMMA, friction=MU, static_wheel_load=Q0)
        assert out["prudhomme_limit_N"] == pytest.approx(50e3, rel=1e-15)
        assert out["wheelsets"]["ws1"]["max_sum_Y_N"] == pytest.approx(expected, rel=1e-9)
        assert out["track_shifting"] is shifting
        assert out["wheelsets"]["ws2"]["max_sum_Y_N"] == 0.0


def test_comfort_check_on_the_steady_arc():
    """Reference: seed 000 eq. (12)-(13), limit 0.8 m/s^2 on the quasi-static value: 0.75 on the
    arc with 0.3 m/s^2 vibration passes on the steady mean and fails on the maximum."""
    table = _table()
    on_arc = table["s"] >= 30.0
    k = np.arange(on_arc.sum())
    table["body.a_lat"][on_arc] = 0.75 + 0.3 * np.sin(0.5 * k)
    ok = comfort_check(table)
    assert ok["steady_mean_mps2"] == pytest.approx(0.75, abs=0.02) and ok["comfortable"]
    peak = comfort_check(table, statistic="max")
    assert peak["value_mps2"] == pytest.approx(1.05, abs=1e-3) and not peak["comfortable"]
    table["body.a_lat"][on_arc] = -0.85                              # right curve, too fast
    assert not comfort_check(table)["comfortable"]
    assert comfort_check(table, limit_mps2=0.9)["comfortable"]


def test_max_body_tilt():
    """Reference: the largest magnitude of the column; None without it."""
    table = _table()
    assert max_body_tilt_rad(table) is None
    table["body.tilt"] = np.linspace(0.0, -0.1, table["s"].size)
    assert max_body_tilt_rad(table) == pytest.approx(0.1, rel=1e-15)


def test_find_speed_limit_bisection():
    """Reference: a step criterion with a known limit 88.3 km/h: bisection returns a speed that
    holds while speed + tolerance fails, in 2 + ceil(log2(80/1)) = 9 evaluations."""
    calls = []

    def criterion(v):
        calls.append(v)
        return v <= 88.3

    v = find_speed_limit(criterion, low_kmh=60.0, high_kmh=140.0, tolerance_kmh=1.0)
    assert criterion(v) and not criterion(v + 1.0)
    assert 87.3 < v <= 88.3
    assert len(calls) == 2 + 7 + 2            # 9 in the search, 2 above
    fine = find_speed_limit(lambda x: x <= 88.3, low_kmh=60.0, high_kmh=140.0,
                            tolerance_kmh=0.01)
    assert fine == pytest.approx(88.3, abs=0.01)


def test_find_speed_limit_at_the_ends():
    """Reference: the documented behaviour: holds at both ends -> high_kmh; fails at low -> nan."""
    assert find_speed_limit(lambda v: True, low_kmh=50.0, high_kmh=150.0) == 150.0
    assert math.isnan(find_speed_limit(lambda v: False, low_kmh=50.0, high_kmh=150.0))
    with pytest.raises(ValueError):
        find_speed_limit(lambda v: True, low_kmh=150.0, high_kmh=50.0)
