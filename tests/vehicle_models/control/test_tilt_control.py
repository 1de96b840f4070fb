"""The forced-tilt controller of vehicle_models/control/tilt_control.py: seed 000 eq. 14 and
the controller in the time domain."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vehicle_models.control.tilt_control import TiltController
from vehicle_models.control.tilt_law import compensating_tilt_angle, tilt_angle_from_support_lift


def test_support_lift_eq_14():
    """Reference: seed 000 eq. (14): theta_P = eps_P / 2S; 7 deg on 2S = 1.6 m is a lift of
    1.6 * 0.122173 = 0.195477 m."""
    assert tilt_angle_from_support_lift(0.16, 1.6) == pytest.approx(0.1, rel=1e-15)
    ctrl = TiltController("on_off", support_height_increase=0.16, rail_centre_distance=1.6,
                          time_constant_s=0.0, rate_limit_rad_s=math.inf)
    assert ctrl.on_angle_rad == pytest.approx(0.1, rel=1e-15)
    ctrl.update(0.0, 1.0)
    ctrl.update(0.1, 1.0)
    assert ctrl.support_height_increase == pytest.approx(0.16, rel=1e-14)
    with pytest.raises(ValueError):
        TiltController("on_off", support_height_increase=0.2, rail_centre_distance=1.6)


# ----------------------------------------------------------------- controller, time domain


def _run(ctrl, times, accel):
    return np.array([ctrl.update(t, accel(t)) for t in times])


def test_on_off_switches_at_the_threshold():
    """Reference: seed 000 eq. (13): delta_P = 0 for a_S < 0.8, 1 for a_S >= 0.8."""
    ctrl = TiltController("on_off", time_constant_s=0.0, rate_limit_rad_s=math.inf)
    ctrl.update(0.0, 0.79)
    assert not ctrl.active and ctrl.command_rad == 0.0
    ctrl.update(0.1, 0.8)
    assert ctrl.active and ctrl.command_rad == pytest.approx(math.radians(7.0))
    assert ctrl.angle_rad == pytest.approx(math.radians(7.0))    # no lag, no rate limit
    ctrl.update(0.2, 0.7999)
    assert not ctrl.active
    assert ctrl.update(0.3, 0.0) == 0.0


def test_on_off_hysteresis_band():
    """Reference: a switch with a hysteresis band: on at >= 0.8, off below 0.8 - 0.1."""
    ctrl = TiltController("on_off", hysteresis_mps2=0.1)
    states = []
    for k, a in enumerate([0.75, 0.8, 0.75, 0.71, 0.69, 0.75, 0.85, -0.85]):
        ctrl.update(0.01 * k, a)
        states.append(ctrl.active)
    assert states == [False, True, True, True, False, False, True, True]
    assert ctrl.command_rad == pytest.approx(-math.radians(7.0))   # right curve: other sign


def test_pure_first_order_lag():
    """Reference: analytic step response of a first-order lag, c (1 - exp(-t/tau)), for a
    command below saturation (a = 1.5 m/s^2, rate limit off)."""
    tau = 0.4
    ctrl = TiltController("continuous", time_constant_s=tau, rate_limit_rad_s=math.inf)
    command = compensating_tilt_angle(1.5)
    times = np.linspace(0.0, 2.0, 81)
    angles = _run(ctrl, times, lambda t: 1.5)
    assert np.allclose(angles, command * (1.0 - np.exp(-times / tau)), rtol=0, atol=1e-15)


def test_pure_rate_limit():
    """Reference: a ramp at the rate limit to the command: min(r t, c); the 7 deg command of
    a = 3 m/s^2 at 2 deg/s takes 3.5 s."""
    rate = math.radians(2.0)
    ctrl = TiltController("continuous", time_constant_s=0.0, rate_limit_rad_s=rate)
    times = np.linspace(0.0, 5.0, 201)
    angles = _run(ctrl, times, lambda t: 3.0)
    assert np.allclose(angles, np.minimum(rate * times, math.radians(7.0)), rtol=0, atol=1e-15)


def test_lag_and_rate_limit_respected_and_independent_of_step():
    """Reference: the actuator ODE d theta/dt = clip((c - theta)/tau, -r, r): the slope never
    exceeds r; the angle approaches c monotonically without overshoot; the exact piecewise
    solution (ramp at r until |c - theta| = r tau, then exponential) does not depend on the
    call spacing."""
    tau, rate = 0.5, math.radians(5.0)
    fine = TiltController("continuous", time_constant_s=tau, rate_limit_rad_s=rate)
    coarse = TiltController("continuous", time_constant_s=tau, rate_limit_rad_s=rate)
    t_fine = np.linspace(0.0, 4.0, 4001)
    t_coarse = t_fine[::250]
    a = lambda t: 2.5                                    # noqa: E731
    th_fine = _run(fine, t_fine, a)
    th_coarse = _run(coarse, t_coarse, a)
    assert np.allclose(th_fine[::250], th_coarse, rtol=0, atol=1e-14)
    slopes = np.diff(th_fine) / np.diff(t_fine)
    assert slopes.max() <= rate * (1 + 1e-9)
    c = compensating_tilt_angle(2.5)
    assert np.all(np.diff(th_fine) >= -1e-15) and th_fine.max() <= c + 1e-15
    # analytic: ramp until c - theta = r tau, then exponential
    t1 = (c - rate * tau) / rate
    k = np.searchsorted(t_fine, 3.0)
    expected = c - rate * tau * math.exp(-(t_fine[k] - t1) / tau)
    assert th_fine[k] == pytest.approx(expected, abs=1e-14)
    assert abs(slopes[10] - rate) < 1e-9                 # saturated at the start


def test_continuous_tilt_stays_within_7_degrees_and_returns():
    """Reference: seed 000 eq. (14), theta < 7 deg, and eq. (13): no tilt when a falls below
    the limit (the lag brings the body back)."""
    ctrl = TiltController("continuous", time_constant_s=0.2, rate_limit_rad_s=math.radians(10))
    times = np.linspace(0.0, 20.0, 2001)
    angles = _run(ctrl, times, lambda t: 4.0 if t < 10.0 else 0.3)
    assert np.max(np.abs(angles)) <= math.radians(7.0) + 1e-15
    assert angles[np.searchsorted(times, 9.9)] == pytest.approx(math.radians(7.0), abs=1e-12)
    assert abs(angles[-1]) < 1e-9


def test_none_mode_and_bad_modes():
    """Reference: the brief's modes 'none', 'on_off', 'continuous' ('off' is not one)."""
    ctrl = TiltController("none")
    assert all(ctrl.update(t, 5.0) == 0.0 for t in (0.0, 1.0, 2.0))
    with pytest.raises(ValueError, match="none"):
        TiltController("off")


def test_time_must_not_go_back_and_repeated_calls_are_idempotent():
    """Reference: a deterministic state machine: same (t, a) gives the same state; earlier t is
    an error until reset()."""
    ctrl = TiltController("continuous")
    ctrl.update(0.0, 2.0)
    first = ctrl.update(1.0, 2.0)
    assert ctrl.update(1.0, 2.0) == first
    with pytest.raises(ValueError):
        ctrl.update(0.5, 2.0)
    ctrl.reset()
    assert ctrl.update(0.5, 2.0) == 0.0


def test_restart_keeps_the_state_and_restarts_the_clock():
    """Requirement (equilibrium start): a controller carried over to a run whose time starts
    again at 0 keeps its angle, command and switch state, and continues from there exactly as
    the uninterrupted controller does (reference: the same controller without restart)."""
    kept = TiltController("on_off")
    for t in np.linspace(0.0, 3.0, 301):
        kept.update(float(t), 1.2)
    carried = TiltController("on_off")
    for t in np.linspace(0.0, 3.0, 301):
        carried.update(float(t), 1.2)
    carried.restart()
    assert carried.update(0.0, 1.2) == kept.update(3.0, 1.2)
    assert carried.active and carried.angle_rad == kept.angle_rad
    assert carried.update(0.5, 1.2) == kept.update(3.5, 1.2)
