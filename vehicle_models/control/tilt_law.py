"""Forced body tilt: seed 000's tilt law (eq. 12-14) as pure functions of the curve, the
speed and the cant (the controller that follows it in a run: :mod:`vehicle_models.control.
tilt_control`).

Seed 000 writes the lateral acceleration in the body as (eq. 12)

``a_S = V^2/R - g (eps + eps_P delta_P) / (2S) <= 0.8 m/s^2``

with ``eps`` the cant, ``eps_P`` the lift of the body supports on the outer side and
``delta_P`` a switch (eq. 13: ``delta_P = 0`` for ``a_S < 0.8``, 1 for ``a_S >= 0.8``), and the
forced tilt angle (eq. 14) ``theta_P = eps_P delta_P / (2S) < 7 deg``. Read as geometry, eq. 12
is the small-angle form of the lateral specific force in a body rolled by the cant angle plus
the tilt: ``a = V^2/R - g h/(2S) - g theta_P``.

Derivation of the exact law used by default. In the track plane (cant angle ``phi``,
``sin phi = h/2S``) a point moving at speed V on a curve of curvature k feels the specific force
``a_t = V^2 k cos phi - g sin phi`` along the plane (outwards; :func:`track.kinematics.
uncompensated_acceleration`) and ``n = V^2 k sin phi + g cos phi`` normal to it. Tilting the body
by a further angle theta in the sense of the cant gives along the body's lateral axis

``a_b = a_t cos theta - n sin theta = F sin(delta - theta)``,  ``F = hypot(a_t, n)``,
``delta = atan2(a_t, n)``,

so the tilt that leaves exactly ``a_target`` in the body is
``theta = atan2(a_t, n) - asin(a_target / F)`` (:func:`compensating_tilt_angle`). For
``a_target = 0`` this is ``atan(a_t/n)``; to first order it is ``(a_t - a_target)/g``, the
seed's eq. 12 solved for ``theta_P`` (and the "g tan theta" rule: a body tilted by theta
turns the lateral share of gravity by g tan theta).

Sign convention: accelerations in the sense of :func:`track.kinematics.
uncompensated_acceleration` (positive outwards for a curve to the left); tilt angles have the
sign of the acceleration they compensate (positive: the body leans further in the sense of the
cant of a left curve, i.e. its left side goes down), so a right curve gives negative values
throughout. The assembly maps this to its roll coordinate.

References
----------
.. [1] Seed 000, "Determination of the effectiveness of the application of radial wheel pair
   installation and body tilt on high-speed vehicles when driving on curved sections of the
   track", section 5.2, eq. (12)-(14) and Fig. 6.
.. [2] Statics of a body on canted track: uncompensated acceleration
   ``V^2/R cos(phi) - g sin(phi)``; a tilt theta compensates about ``g tan theta``.
"""

from __future__ import annotations

import math

import numpy as np

from track.kinematics import GRAVITY, uncompensated_acceleration

__all__ = [
    "COMFORT_LIMIT_MPS2",
    "MAX_TILT_ANGLE_RAD",
    "MODES",
    "body_lateral_acceleration",
    "compensating_tilt_angle",
    "comfort_speed_limit",
    "seed_lateral_acceleration",
    "steady_tilt_angle",
    "tilt_angle_from_support_lift",
]

COMFORT_LIMIT_MPS2 = 0.8
"""Permissible lateral ("undamped") acceleration in the body [m/s^2] (seed 000, eq. 12-13)."""

MAX_TILT_ANGLE_RAD = math.radians(7.0)
"""Largest forced tilt angle allowed by the gauge [rad] (seed 000, eq. 14)."""

MODES = ("none", "on_off", "continuous")
"""Tilt control modes of :class:`TiltController`."""

_MODELS = ("exact", "seed")


def _out(value):
    value = np.asarray(value, dtype=float)
    return float(value) if value.ndim == 0 else value


def _check_model(model: str) -> None:
    if model not in _MODELS:
        raise ValueError(f"model must be one of {_MODELS}, got {model!r}")


def _check_max_angle(max_angle_rad: float) -> None:
    if not 0.0 < max_angle_rad < 0.5 * math.pi:
        raise ValueError(f"max_angle_rad must be in (0, pi/2), got {max_angle_rad!r}")


def tilt_angle_from_support_lift(support_height_increase, rail_centre_distance):
    """Forced tilt angle from the lift of the outer body supports, seed 000 eq. (14) [rad].

    ``theta_P = eps_P / (2S)`` (small angle; the seed divides by the rail-centre distance 2S,
    not by the distance of the body supports).

    Parameters
    ----------
    support_height_increase : float or array_like
        Lift eps_P of the body supports on the outer side [m].
    rail_centre_distance : float
        Distance 2S of the rail centres [m], > 0.

    Returns
    -------
    float or numpy.ndarray
        Tilt angle [rad].

    References
    ----------
    .. [1] Seed 000, eq. (14).
    """
    if not rail_centre_distance > 0.0:
        raise ValueError(f"rail_centre_distance must be positive, got {rail_centre_distance!r}")
    return _out(np.asarray(support_height_increase, dtype=float) / rail_centre_distance)


def seed_lateral_acceleration(speed, curvature, cant, rail_centre_distance, *,
                              tilt_angle_rad=0.0):
    """Lateral acceleration in the body by seed 000 eq. (12), small-angle form [m/s^2].

    ``a_S = V^2 k - g h/(2S) - g theta_P`` with ``theta_P = eps_P delta_P / (2S)`` (eq. 14).

    Parameters
    ----------
    speed : float or array_like
        Running speed V [m/s].
    curvature : float or array_like
        Curvature k = 1/R [1/m], positive for a curve to the left.
    cant : float or array_like
        Cant h [m], positive when the right rail is higher.
    rail_centre_distance : float
        Distance 2S of the rail centres [m].
    tilt_angle_rad : float or array_like, optional
        Forced tilt theta_P [rad] (sign convention of the module), default 0.

    Returns
    -------
    float or numpy.ndarray
        Lateral acceleration a_S [m/s^2].

    References
    ----------
    .. [1] Seed 000, eq. (12), (14).
    """
    if not rail_centre_distance > 0.0:
        raise ValueError(f"rail_centre_distance must be positive, got {rail_centre_distance!r}")
    v = np.asarray(speed, dtype=float)
    return _out(v * v * np.asarray(curvature, dtype=float)
                - GRAVITY * np.asarray(cant, dtype=float) / rail_centre_distance
                - GRAVITY * np.asarray(tilt_angle_rad, dtype=float))


def _track_plane_specific_force(speed, curvature, cant, rail_centre_distance):
    """Lateral (outwards, sign convention of the module) and normal specific force [m/s^2]."""
    v = np.asarray(speed, dtype=float)
    k = np.asarray(curvature, dtype=float)
    phi = np.arcsin(np.asarray(cant, dtype=float) / rail_centre_distance)
    lateral = np.asarray(uncompensated_acceleration(v, k, cant, rail_centre_distance))
    normal = v * v * k * np.sin(phi) + GRAVITY * np.cos(phi)
    return lateral, normal


def body_lateral_acceleration(speed, curvature, cant, rail_centre_distance, *,
                              tilt_angle_rad=0.0, model="exact"):
    """Quasi-static lateral acceleration along the axis of a body tilted in a curve [m/s^2].

    ``model="exact"``: ``a_b = a_t cos theta - n sin theta`` (module docstring);
    ``model="seed"``: eq. (12), :func:`seed_lateral_acceleration`. The body is assumed not to
    roll on its suspension (no roll flexibility).

    Parameters
    ----------
    speed, curvature, cant : float or array_like
        Running speed [m/s], curvature [1/m], cant [m] (project sign conventions).
    rail_centre_distance : float
        Distance 2S of the rail centres [m].
    tilt_angle_rad : float or array_like, optional
        Forced tilt relative to the track plane [rad], default 0.
    model : {"exact", "seed"}, optional
        Geometry used.

    Returns
    -------
    float or numpy.ndarray
        Lateral acceleration in the body [m/s^2].

    References
    ----------
    .. [1] Seed 000, eq. (12).
    .. [2] Statics of a body on canted track (module references).
    """
    _check_model(model)
    if model == "seed":
        return seed_lateral_acceleration(speed, curvature, cant, rail_centre_distance,
                                         tilt_angle_rad=tilt_angle_rad)
    lateral, normal = _track_plane_specific_force(speed, curvature, cant, rail_centre_distance)
    theta = np.asarray(tilt_angle_rad, dtype=float)
    return _out(lateral * np.cos(theta) - normal * np.sin(theta))


def compensating_tilt_angle(track_plane_acceleration, *, target_mps2=COMFORT_LIMIT_MPS2,
                            normal_specific_force=GRAVITY, max_angle_rad=MAX_TILT_ANGLE_RAD,
                            model="exact"):
    """Tilt that reduces a lateral acceleration to a target, saturating at a maximum [rad].

    For ``|a| <= target`` the angle is 0 (no tilt below the target). Above it
    ``model="exact"``: ``theta = atan2(|a|, n) - asin(target / hypot(a, n))`` (module
    docstring), ``model="seed"``: ``theta = (|a| - target) / g`` (eq. 12 solved for theta_P);
    then limited to ``max_angle_rad`` and given the sign of ``a``.

    Parameters
    ----------
    track_plane_acceleration : float or array_like
        Lateral specific force in the track plane a_t [m/s^2] (what a bogie-mounted sensor
        measures in a quasi-static curve).
    target_mps2 : float, optional
        Acceleration to leave in the body [m/s^2], >= 0 (default 0.8).
    normal_specific_force : float or array_like, optional
        Specific force normal to the track plane n [m/s^2] (default g, the controller's
        approximation; :func:`steady_tilt_angle` passes the exact value).
    max_angle_rad : float, optional
        Saturation of the tilt [rad] (default 7 deg, eq. 14).
    model : {"exact", "seed"}, optional
        Law used.

    Returns
    -------
    float or numpy.ndarray
        Tilt angle [rad], sign of ``track_plane_acceleration``.

    References
    ----------
    .. [1] Seed 000, eq. (12)-(14).
    """
    _check_model(model)
    _check_max_angle(max_angle_rad)
    if not target_mps2 >= 0.0:
        raise ValueError(f"target_mps2 must be >= 0, got {target_mps2!r}")
    a = np.asarray(track_plane_acceleration, dtype=float)
    mag = np.abs(a)
    if model == "seed":
        theta = (mag - target_mps2) / GRAVITY
    else:
        n = np.asarray(normal_specific_force, dtype=float)
        resultant = np.hypot(mag, n)
        ratio = np.minimum(target_mps2 / np.maximum(resultant, 1e-300), 1.0)
        theta = np.arctan2(mag, n) - np.arcsin(ratio)
    theta = np.where(mag > target_mps2, np.clip(theta, 0.0, max_angle_rad), 0.0)
    return _out(np.sign(a) * theta)


def steady_tilt_angle(speed, curvature, cant, rail_centre_distance, *,
                      limit=COMFORT_LIMIT_MPS2, max_angle_rad=MAX_TILT_ANGLE_RAD, model="exact"):
    """Quasi-static forced tilt that keeps the body acceleration at or below a limit [rad].

    Zero while the track-plane acceleration is below ``limit``; the angle that leaves exactly
    ``limit`` in the body while that angle is below ``max_angle_rad``; ``max_angle_rad`` beyond
    (the body acceleration then exceeds the limit).

    Parameters
    ----------
    speed : float or array_like
        Running speed [m/s].
    curvature : float or array_like
        Curvature [1/m] (positive: curve to the left).
    cant : float or array_like
        Cant [m] (positive: right rail higher).
    rail_centre_distance : float
        Distance 2S of the rail centres [m].
    limit : float, optional
        Permissible body acceleration [m/s^2] (default 0.8, seed 000 eq. 12).
    max_angle_rad : float, optional
        Largest tilt [rad] (default 7 deg, seed 000 eq. 14).
    model : {"exact", "seed"}, optional
        ``"exact"`` geometry (module docstring) or the seed's small-angle eq. (12).

    Returns
    -------
    float or numpy.ndarray
        Tilt angle [rad] (sign convention of the module).

    References
    ----------
    .. [1] Seed 000, eq. (12)-(14), Fig. 6.
    """
    _check_model(model)
    if not rail_centre_distance > 0.0:
        raise ValueError(f"rail_centre_distance must be positive, got {rail_centre_distance!r}")
    if model == "seed":
        a = seed_lateral_acceleration(speed, curvature, cant, rail_centre_distance)
        return compensating_tilt_angle(a, target_mps2=limit, max_angle_rad=max_angle_rad,
                                       model="seed")
    lateral, normal = _track_plane_specific_force(speed, curvature, cant, rail_centre_distance)
    return compensating_tilt_angle(lateral, target_mps2=limit, normal_specific_force=normal,
                                   max_angle_rad=max_angle_rad, model="exact")


def comfort_speed_limit(curvature, cant, rail_centre_distance, *, limit=COMFORT_LIMIT_MPS2,
                        tilt_angle_rad=0.0, model="exact") -> float:
    """Speed at which the quasi-static body acceleration reaches a limit [m/s].

    ``model="seed"``: ``V = sqrt((limit + g |h|/2S + g theta) / |k|)`` (eq. 12);
    ``model="exact"``: with ``psi = phi + theta``, ``V^2 |k| cos psi - g sin psi = limit``, i.e.
    ``V = sqrt((limit + g sin psi) / (|k| cos psi))``. For a tilting body pass
    ``tilt_angle_rad = max tilt`` to get the speed up to which the tilt can keep the limit.

    Parameters
    ----------
    curvature : float
        Curvature [1/m], nonzero (its magnitude is used).
    cant : float
        Cant [m] (magnitude used: a normally canted curve).
    rail_centre_distance : float
        Distance 2S of the rail centres [m].
    limit : float, optional
        Body acceleration limit [m/s^2] (default 0.8).
    tilt_angle_rad : float, optional
        Forced tilt [rad] (magnitude used), default 0.
    model : {"exact", "seed"}, optional
        Geometry used.

    Returns
    -------
    float
        Speed [m/s].

    References
    ----------
    .. [1] Seed 000, eq. (12), Fig. 6 (88 km/h without and 120 km/h with forced tilt on
       R = 350 m, h = 0.15 m).
    """
    _check_model(model)
    k = abs(float(curvature))
    if not k > 0.0:
        raise ValueError("curvature must be nonzero")
    if not rail_centre_distance > 0.0:
        raise ValueError(f"rail_centre_distance must be positive, got {rail_centre_distance!r}")
    h = abs(float(cant))
    theta = abs(float(tilt_angle_rad))
    if model == "seed":
        a_needed = limit + GRAVITY * h / rail_centre_distance + GRAVITY * theta
    else:
        psi = math.asin(h / rail_centre_distance) + theta
        a_needed = (limit + GRAVITY * math.sin(psi)) / math.cos(psi)
    if not a_needed > 0.0:
        return 0.0
    return math.sqrt(a_needed / k)
