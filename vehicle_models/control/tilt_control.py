"""Forced body tilt in a run: a small deterministic controller that follows seed 000's tilt
law (eq. 12-14; the law itself: :mod:`vehicle_models.control.tilt_law`).

Pure Python (no Exudyn): the assembly calls :meth:`TiltController.update` from a PreStep user
function and applies the returned angle to the body supports.

References
----------
.. [1] Seed 000, "Determination of the effectiveness of the application of radial wheel pair
   installation and body tilt on high-speed vehicles when driving on curved sections of the
   track", section 5.2, eq. (12)-(14) and Fig. 6.
"""

from __future__ import annotations

import math

from vehicle_models.control.tilt_law import (COMFORT_LIMIT_MPS2, MAX_TILT_ANGLE_RAD, MODES,
                                             _check_max_angle, compensating_tilt_angle)

__all__ = ["TiltController"]


class TiltController:
    """Deterministic forced-tilt controller: mode, switching law and actuator dynamics.

    Input: the lateral acceleration in the track plane (as measured on a bogie, unaffected by
    the body tilt; a feed-forward law). Seed 000 eq. (13) writes the switching condition on
    ``a_S``; since ``a_S`` of eq. (12) drops below the limit once the tilt acts, the condition is
    evaluated here on its untilted part (``delta_P = 0``), which is what "determines the
    beginning and end of the action" of the device.

    Modes:

    * ``"none"``: no forced tilt (always 0);
    * ``"on_off"``: seed eq. (13): the command is ``+-on_angle`` while active, 0 otherwise; it
      switches on when ``|a| >= limit`` and off when ``|a| < limit - hysteresis``
      (``hysteresis_mps2 = 0`` is eq. 13 exactly);
    * ``"continuous"``: command :func:`compensating_tilt_angle` of ``a`` with target
      ``target_mps2`` (default the limit), normal specific force ``g``, saturated at
      ``max_angle_rad``.

    Actuator (both active modes): ``d theta/dt = clip((command - theta)/tau, -r, r)``, a
    first-order lag of time constant tau whose speed is limited to the rate r; integrated
    exactly for a command held constant over each interval between calls (so the result does
    not depend on the call spacing for a piecewise-constant command). ``tau = 0`` is a pure
    rate limiter, ``r = inf`` a pure lag, both: the angle follows the command at once.

    Parameters
    ----------
    mode : {"none", "on_off", "continuous"}
        Control mode (``"off"`` is not a mode: use ``"none"``).
    limit_mps2 : float, optional
        Comfort limit and switching threshold [m/s^2] (default 0.8).
    max_angle_rad : float, optional
        Tilt saturation [rad] (default 7 deg, eq. 14).
    time_constant_s : float, optional
        Actuator lag tau [s], >= 0 (default 0.5 s: engineering assumption, unverified).
    rate_limit_rad_s : float, optional
        Actuator rate limit r [rad/s], > 0 or inf (default 5 deg/s: assumed, of the order
        reported for service tilting trains; unverified).
    hysteresis_mps2 : float, optional
        Switching hysteresis of ``"on_off"`` [m/s^2], >= 0 (default 0).
    on_angle_rad : float, optional
        Tilt commanded by ``"on_off"`` when active [rad] (default ``max_angle_rad``).
    support_height_increase : float, optional
        Alternative to ``on_angle_rad``: the lift eps_P of the outer supports [m], giving
        ``on_angle = eps_P / (2S)`` (eq. 14).
    rail_centre_distance : float, optional
        Distance 2S [m] for eq. (14) (default 1.6 m, the 1520 mm gauge of the seeds).
    target_mps2 : float, optional
        Acceleration left in the body by ``"continuous"`` [m/s^2] (default ``limit_mps2``).
    initial_angle_rad : float, optional
        Tilt at the first call [rad] (default 0).

    References
    ----------
    .. [1] Seed 000, eq. (12)-(14).
    """

    def __init__(self, mode: str, *, limit_mps2: float = COMFORT_LIMIT_MPS2,
                 max_angle_rad: float = MAX_TILT_ANGLE_RAD, time_constant_s: float = 0.5,
                 rate_limit_rad_s: float = math.radians(5.0), hysteresis_mps2: float = 0.0,
                 on_angle_rad: float | None = None,
                 support_height_increase: float | None = None,
                 rail_centre_distance: float = 1.6, target_mps2: float | None = None,
                 initial_angle_rad: float = 0.0) -> None:
        if mode not in MODES:
            hint = " (use 'none' for no forced tilt)" if mode == "off" else ""
            raise ValueError(f"mode must be one of {MODES}, got {mode!r}{hint}")
        _check_max_angle(max_angle_rad)
        if not limit_mps2 > 0.0:
            raise ValueError(f"limit_mps2 must be positive, got {limit_mps2!r}")
        if not time_constant_s >= 0.0:
            raise ValueError(f"time_constant_s must be >= 0, got {time_constant_s!r}")
        if not rate_limit_rad_s > 0.0:
            raise ValueError(f"rate_limit_rad_s must be positive, got {rate_limit_rad_s!r}")
        if not 0.0 <= hysteresis_mps2 < limit_mps2:
            raise ValueError(f"hysteresis_mps2 must be in [0, limit_mps2), got "
                             f"{hysteresis_mps2!r}")
        if not rail_centre_distance > 0.0:
            raise ValueError(f"rail_centre_distance must be positive, got "
                             f"{rail_centre_distance!r}")
        if on_angle_rad is not None and support_height_increase is not None:
            raise ValueError("give on_angle_rad or support_height_increase, not both")
        if support_height_increase is not None:
            on_angle_rad = support_height_increase / rail_centre_distance
        if on_angle_rad is None:
            on_angle_rad = max_angle_rad
        if not 0.0 < on_angle_rad <= max_angle_rad:
            raise ValueError(f"the on/off tilt angle must be in (0, max_angle_rad], got "
                             f"{on_angle_rad!r} rad")
        target = limit_mps2 if target_mps2 is None else target_mps2
        if not target >= 0.0:
            raise ValueError(f"target_mps2 must be >= 0, got {target_mps2!r}")
        if not abs(initial_angle_rad) <= max_angle_rad:
            raise ValueError("initial_angle_rad exceeds max_angle_rad")
        self.mode = mode
        self.limit_mps2 = float(limit_mps2)
        self.max_angle_rad = float(max_angle_rad)
        self.time_constant_s = float(time_constant_s)
        self.rate_limit_rad_s = float(rate_limit_rad_s)
        self.hysteresis_mps2 = float(hysteresis_mps2)
        self.on_angle_rad = float(on_angle_rad)
        self.rail_centre_distance = float(rail_centre_distance)
        self.target_mps2 = float(target)
        self._initial_angle = float(initial_angle_rad)
        self.reset()

    def reset(self, angle_rad: float | None = None) -> None:
        """Forget the time history: no previous call, switch off, angle ``angle_rad``."""
        self._angle = self._initial_angle if angle_rad is None else float(angle_rad)
        self._command = 0.0
        self._active = False
        self._sign = 1.0
        self._time: float | None = None

    def restart(self) -> None:
        """Forget the time of the last call but keep the angle, command and switch state (a
        controller carried over to a run whose time starts again at 0)."""
        self._time = None

    @property
    def angle_rad(self) -> float:
        """Actuator tilt angle after the last call [rad]."""
        return self._angle

    @property
    def command_rad(self) -> float:
        """Commanded tilt of the last call [rad]."""
        return self._command

    @property
    def active(self) -> bool:
        """Seed's delta_P: whether the on/off device is switched on (continuous: command != 0)."""
        return self._active

    @property
    def support_height_increase(self) -> float:
        """Lift of the outer body supports eps_P = theta * 2S of the present angle [m] (eq. 14)."""
        return self._angle * self.rail_centre_distance

    def _update_command(self, a: float) -> float:
        if self.mode == "none":
            self._active = False
            return 0.0
        mag = abs(a)
        if self.mode == "on_off":
            if not self._active and mag >= self.limit_mps2:
                self._active = True
                self._sign = 1.0 if a >= 0.0 else -1.0
            elif self._active and mag < self.limit_mps2 - self.hysteresis_mps2:
                self._active = False
            if self._active and a != 0.0:
                self._sign = 1.0 if a > 0.0 else -1.0
            return self._sign * self.on_angle_rad if self._active else 0.0
        command = compensating_tilt_angle(a, target_mps2=self.target_mps2,
                                          max_angle_rad=self.max_angle_rad)
        self._active = command != 0.0
        return float(command)

    def _advance(self, dt: float) -> None:
        """Exact solution of d theta/dt = clip((c - theta)/tau, -r, r) over dt, c constant."""
        c, theta = self._command, self._angle
        err = c - theta
        if err == 0.0 or dt <= 0.0:
            return
        sign = 1.0 if err > 0.0 else -1.0
        mag = abs(err)
        rate, tau = self.rate_limit_rad_s, self.time_constant_s
        # |error| below which the lag is slower than the rate limit
        linear_band = rate * tau if math.isfinite(rate) else math.inf
        if mag > linear_band:
            t_saturated = (mag - linear_band) / rate
            if dt <= t_saturated:
                self._angle = theta + sign * rate * dt
                return
            dt -= t_saturated
            mag = linear_band
        if tau == 0.0:
            self._angle = c
            return
        self._angle = c - sign * mag * math.exp(-dt / tau)

    def update(self, t: float, measured_lateral_acceleration: float) -> float:
        """Advance to time ``t`` with the measurement taken at ``t``; return the tilt [rad].

        The command computed from the measurement is held over the interval since the previous
        call. The first call (or the first after :meth:`reset`) only sets the command. A repeated
        call at the same time does not move the actuator.

        Parameters
        ----------
        t : float
            Simulation time [s], not decreasing between calls.
        measured_lateral_acceleration : float
            Lateral acceleration in the track plane [m/s^2] (module sign convention).

        Returns
        -------
        float
            Tilt angle of the body relative to the track plane [rad], within
            ``+-max_angle_rad``.

        Raises
        ------
        ValueError
            If ``t`` is earlier than the previous call or an input is not finite.
        """
        t = float(t)
        a = float(measured_lateral_acceleration)
        if not (math.isfinite(t) and math.isfinite(a)):
            raise ValueError(f"non-finite input to TiltController.update: t={t!r}, a={a!r}")
        if self._time is None:
            dt = 0.0
        else:
            dt = t - self._time
            if dt < -1e-12 * max(1.0, abs(t)):
                raise ValueError(f"time went back from {self._time!r} to {t!r}; call reset() "
                                 f"to restart")
        self._command = self._update_command(a)
        self._advance(max(dt, 0.0))
        self._angle = max(-self.max_angle_rad, min(self.max_angle_rad, self._angle))
        self._time = t if self._time is None else max(t, self._time)
        return self._angle
