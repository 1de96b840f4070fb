"""Seed 000's forced-tilt law of vehicle_models/control/tilt_law.py: eq. 12-14 against an
independent construction (the specific force projected on a body rolled by cant and tilt)
and the seed's speeds."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vehicle_models.control.tilt_law import (MAX_TILT_ANGLE_RAD, body_lateral_acceleration,
                                             comfort_speed_limit, compensating_tilt_angle,
                                             seed_lateral_acceleration, steady_tilt_angle)


G = 9.81
K = 1.0 / 350.0      # R = 350 m
H = 0.15             # cant [m]
S2 = 1.6             # 2S [m]


def _body_lateral_by_rotation(speed, radius, cant, two_s, tilt):
    """Independent geometry: specific force (-V^2/R inwards, +g up) projected on the lateral
    axis of a body rolled by the cant angle plus the tilt (inner side down)."""
    specific_force = np.array([-speed ** 2 / radius, G])         # x outwards, z up
    psi = math.asin(cant / two_s) + tilt
    inward_axis = np.array([-math.cos(psi), -math.sin(psi)])     # along the floor, inwards
    return float(specific_force @ inward_axis)


def test_comfort_limit_speed_88_kmh_on_r350_h150():
    """Reference: seed 000 section 5.2 / Fig. 6: V^2/R - g h/2S reaches 0.8 m/s^2 at about
    88 km/h on R = 350 m, h = 0.15 m, 2S = 1.6 m. By hand: 0.8 + 9.81 * 0.09375 = 1.7196875,
    * 350 = 601.890625 m^2/s^2, sqrt = 24.5335 m/s = 88.32 km/h (small-angle eq. 12); the exact
    track-plane geometry gives 88.52 km/h."""
    v_seed = comfort_speed_limit(K, H, S2, model="seed") * 3.6
    v_exact = comfort_speed_limit(K, H, S2, model="exact") * 3.6
    print(f"\n0.8 m/s^2 reached at {v_seed:.2f} km/h (seed eq. 12), {v_exact:.2f} km/h (exact)")
    assert v_seed == pytest.approx(math.sqrt(350.0 * (0.8 + G * 0.15 / 1.6)) * 3.6, rel=1e-12)
    assert v_seed == pytest.approx(88.32, abs=0.01)
    assert v_exact == pytest.approx(88.52, abs=0.01)
    assert abs(v_seed - 88.0) < 0.5 and abs(v_exact - 88.0) < 1.0
    assert seed_lateral_acceleration(v_seed / 3.6, K, H, S2) == pytest.approx(0.8, abs=1e-12)
    assert _body_lateral_by_rotation(v_exact / 3.6, 350.0, H, S2, 0.0) == pytest.approx(
        0.8, abs=1e-12)


def test_speed_with_full_7_degree_tilt():
    """Reference: seed 000 eq. (12)+(14) by hand: with theta_P = 7 deg = 0.122173 rad,
    V^2 = 350 (0.8 + 0.9196875 + 9.81 * 0.122173) = 1021.41, V = 115.05 km/h (the seed states
    120 km/h; at 120 km/h eq. 12 leaves 3.1746 - 0.9197 - 1.1985 = 1.056 m/s^2 and needs
    8.50 deg)."""
    theta = math.radians(7.0)
    v_seed = comfort_speed_limit(K, H, S2, tilt_angle_rad=theta, model="seed") * 3.6
    v_exact = comfort_speed_limit(K, H, S2, tilt_angle_rad=theta, model="exact") * 3.6
    print(f"\nwith 7 deg tilt: 0.8 m/s^2 up to {v_seed:.2f} km/h (seed eq. 12), "
          f"{v_exact:.2f} km/h (exact)")
    assert v_seed == pytest.approx(115.05, abs=0.01)
    assert _body_lateral_by_rotation(v_exact / 3.6, 350.0, H, S2, theta) == pytest.approx(
        0.8, abs=1e-12)
    a120 = seed_lateral_acceleration(120 / 3.6, K, H, S2, tilt_angle_rad=theta)
    assert a120 == pytest.approx((120 / 3.6) ** 2 / 350 - G * 0.09375 - G * theta, rel=1e-12)
    assert a120 == pytest.approx(1.056, abs=1e-3)
    needed = steady_tilt_angle(120 / 3.6, K, H, S2, max_angle_rad=1.0, model="seed")
    assert math.degrees(needed) == pytest.approx(8.50, abs=0.01)


@pytest.mark.parametrize("model", ["exact", "seed"])
@pytest.mark.parametrize("kmh", [40.0, 70.0, 85.0])
def test_no_tilt_below_the_comfort_limit(model, kmh):
    """Reference: seed 000 eq. (13): delta_P = 0 while a_S < 0.8 m/s^2 (below 88 km/h here)."""
    assert steady_tilt_angle(kmh / 3.6, K, H, S2, model=model) == 0.0


@pytest.mark.parametrize("kmh", [90.0, 100.0, 110.0])
def test_residual_equals_limit_while_below_7_degrees(kmh):
    """Reference: independent rotation of the specific-force vector into the tilted body axis
    (exact model) and seed eq. (12) (seed model): the residual is 0.8 m/s^2 while theta < 7 deg."""
    v = kmh / 3.6
    theta = steady_tilt_angle(v, K, H, S2)
    assert 0.0 < theta < MAX_TILT_ANGLE_RAD
    assert _body_lateral_by_rotation(v, 350.0, H, S2, theta) == pytest.approx(0.8, abs=1e-12)
    assert body_lateral_acceleration(v, K, H, S2, tilt_angle_rad=theta) == pytest.approx(
        0.8, abs=1e-12)
    theta_seed = steady_tilt_angle(v, K, H, S2, model="seed")
    assert seed_lateral_acceleration(v, K, H, S2, tilt_angle_rad=theta_seed) == pytest.approx(
        0.8, abs=1e-12)
    # the small-angle law differs by cos terms and n > g: 0.05 deg at 90, 0.22 deg at 110 km/h
    assert theta_seed == pytest.approx(theta, abs=math.radians(0.3))


@pytest.mark.parametrize("kmh", [120.0, 130.0, 160.0])
def test_saturation_at_7_degrees_beyond(kmh):
    """Reference: seed 000 eq. (14): theta_P < 7 deg, so above about 116 km/h the tilt stays at
    7 deg and the body acceleration exceeds 0.8 m/s^2 (rotation of the specific force)."""
    v = kmh / 3.6
    theta = steady_tilt_angle(v, K, H, S2)
    assert theta == pytest.approx(math.radians(7.0), rel=1e-15)
    assert _body_lateral_by_rotation(v, 350.0, H, S2, theta) > 0.8


def test_steady_law_on_arrays_and_right_curves():
    """Reference: symmetry of a right curve (curvature and cant negative): same magnitudes,
    opposite signs."""
    v = np.array([20.0, 28.0, 40.0])
    left = steady_tilt_angle(v, K, H, S2)
    right = steady_tilt_angle(v, -K, -H, S2)
    assert np.allclose(right, -left, rtol=0, atol=1e-15)
    assert left[0] == 0.0 and 0 < left[1] < MAX_TILT_ANGLE_RAD and left[2] == MAX_TILT_ANGLE_RAD


def test_compensating_angle_hand_numbers():
    """Reference: by hand, the body-axis component F sin(delta - theta) = target with n = g:
    a = 2 m/s^2: delta = atan(2/9.81) = 0.201117 rad, F = sqrt(4 + 96.2361) = 10.011798,
    asin(0.8/F) = 0.079991, theta = 0.121126 rad; target 0: theta = atan(a/g)."""
    assert compensating_tilt_angle(2.0) == pytest.approx(0.121126, abs=2e-6)
    assert compensating_tilt_angle(1.0, target_mps2=0.0, max_angle_rad=1.0) == pytest.approx(
        math.atan(1.0 / G), rel=1e-14)
    assert compensating_tilt_angle(-2.0) == pytest.approx(-0.121126, abs=2e-6)
    assert compensating_tilt_angle(1.5, model="seed") == pytest.approx(0.7 / G, rel=1e-14)
    assert compensating_tilt_angle(2.0, model="seed") == MAX_TILT_ANGLE_RAD   # 1.2/g > 7 deg
