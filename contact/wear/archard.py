"""Archard's wear law [1]_ with the wear map of Jendel [2]_: worn volume rate
``dV/dt = k_w N v_slip / H``, the map's coefficient in sliding speed and contact pressure
(:class:`WearMap`, :data:`JENDEL_WEAR_MAP`, :func:`jendel_wear_coefficient`), the depth per
metre run spread over the worn band, its energy (T-gamma) form and the map applied per sample
(:func:`archard_map_wear_depth_per_distance`); references as in :mod:`contact.wear`."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from contact.wear.checks import _check_non_negative, _check_positive, _out
from contact.wear.materials import WHEEL_STEEL_HARDNESS_PA
from contact.wear.worn_band import _spread_over_band


@dataclass(frozen=True)
class WearMap:
    """Archard wear coefficients of a wear map in sliding speed and contact pressure.

    Regions (Jendel 2002 [2]_ after Olofsson and Telliskivi), for a contact pressure below
    ``pressure_limit_share * H``: ``k_low_slip`` for ``v_slip < low_slip_limit``, ``k_severe``
    for ``low_slip_limit <= v_slip < high_slip_limit``, ``k_high_slip`` above; ``k_seizure``
    for a pressure at or above ``pressure_limit_share * H`` at any sliding speed.

    Attributes
    ----------
    k_low_slip, k_severe, k_high_slip, k_seizure : float
        Dimensionless Archard coefficients [-].
    low_slip_limit, high_slip_limit : float
        Sliding-speed boundaries [m/s].
    pressure_limit_share : float
        Pressure boundary as a share of the hardness [-].
    """

    k_low_slip: float
    k_severe: float
    k_high_slip: float
    k_seizure: float
    low_slip_limit: float = 0.2
    high_slip_limit: float = 0.7
    pressure_limit_share: float = 0.8


JENDEL_WEAR_MAP = WearMap(k_low_slip=5.0e-4, k_severe=35.0e-4, k_high_slip=5.0e-4,
                          k_seizure=350.0e-4)
"""Representative coefficients inside the ranges commonly quoted from Jendel (2002) [2]_:
(1-10)e-4 below 0.2 m/s, (30-40)e-4 between 0.2 and 0.7 m/s, (1-10)e-4 above 0.7 m/s, and
(300-400)e-4 for a pressure above 0.8 H. Unverified: the ranges were not checked against the
paper, and the values picked inside them are this project's choice (mid-range)."""


def archard_wear_volume_rate(normal_force, sliding_velocity, *, wear_coefficient,
                             hardness=WHEEL_STEEL_HARDNESS_PA):
    """Archard's rate of worn volume ``dV/dt = k_w N |v_slip| / H`` [m^3/s].

    Parameters
    ----------
    normal_force : float or array_like
        Contact normal force N [N], >= 0.
    sliding_velocity : float or array_like
        Sliding speed in the contact v_slip [m/s] (its magnitude is used).
    wear_coefficient : float or array_like
        Dimensionless Archard coefficient k_w [-], >= 0 (see :data:`JENDEL_WEAR_MAP`).
    hardness : float, optional
        Hardness H of the worn body [Pa] (default :data:`WHEEL_STEEL_HARDNESS_PA`).

    Returns
    -------
    float or numpy.ndarray
        Worn volume per unit time [m^3/s].

    References
    ----------
    .. [1] J. F. Archard, J. Appl. Phys. 24(8), 1953, pp. 981-988.
    """
    _check_positive("hardness", hardness)
    if np.any(np.asarray(normal_force, dtype=float) < 0.0):
        raise ValueError(f"normal_force must be >= 0, got {normal_force!r}")
    if np.any(np.asarray(wear_coefficient, dtype=float) < 0.0):
        raise ValueError(f"wear_coefficient must be >= 0, got {wear_coefficient!r}")
    return _out(np.asarray(wear_coefficient, dtype=float) * np.asarray(normal_force, dtype=float)
                * np.abs(np.asarray(sliding_velocity, dtype=float)) / hardness)


def archard_wear_volume(normal_force, sliding_distance, *, wear_coefficient,
                        hardness=WHEEL_STEEL_HARDNESS_PA):
    """Archard's worn volume ``V = k_w N s / H`` over a sliding distance s [m^3].

    Parameters
    ----------
    normal_force : float or array_like
        Contact normal force N [N], >= 0.
    sliding_distance : float or array_like
        Distance slid in the contact s [m] (its magnitude is used; not the running distance).
    wear_coefficient : float or array_like
        Dimensionless Archard coefficient k_w [-].
    hardness : float, optional
        Hardness H [Pa].

    Returns
    -------
    float or numpy.ndarray
        Worn volume [m^3].

    References
    ----------
    .. [1] J. F. Archard, J. Appl. Phys. 24(8), 1953, pp. 981-988.
    """
    return archard_wear_volume_rate(normal_force, sliding_distance,
                                    wear_coefficient=wear_coefficient, hardness=hardness)


def jendel_wear_coefficient(sliding_velocity, contact_pressure, *,
                            hardness=WHEEL_STEEL_HARDNESS_PA, wear_map=JENDEL_WEAR_MAP):
    """Archard coefficient from a wear map in sliding speed and contact pressure [-].

    Parameters
    ----------
    sliding_velocity : float or array_like
        Sliding speed in the contact [m/s] (magnitude used).
    contact_pressure : float or array_like
        Contact pressure [Pa]; the nominal pressure ``N / (pi a b)`` of the Hertz ellipse is the
        usual choice (whether Jendel used the mean or the peak pressure is unverified).
    hardness : float, optional
        Hardness H [Pa] that sets the seizure boundary ``pressure_limit_share * H``.
    wear_map : WearMap, optional
        Coefficients and boundaries (default :data:`JENDEL_WEAR_MAP`, unverified values).

    Returns
    -------
    float or numpy.ndarray
        Archard coefficient k_w [-] of the region each point falls in.

    References
    ----------
    .. [2] T. Jendel, Wear 253, 2002, pp. 89-99 (region boundaries and coefficient ranges as
       commonly quoted; unverified).
    """
    _check_positive("hardness", hardness)
    v = np.abs(np.asarray(sliding_velocity, dtype=float))
    p = np.asarray(contact_pressure, dtype=float)
    k = np.where(v < wear_map.low_slip_limit, wear_map.k_low_slip,
                 np.where(v < wear_map.high_slip_limit, wear_map.k_severe, wear_map.k_high_slip))
    k = np.where(p >= wear_map.pressure_limit_share * hardness, wear_map.k_seizure, k)
    return _out(k)


def archard_wear_depth_per_distance(normal_force, sliding_velocity, speed, *, wear_coefficient,
                                    wheel_radius, band_width,
                                    hardness=WHEEL_STEEL_HARDNESS_PA):
    """Mean wear depth per metre run, Archard's volume spread over a band round the wheel [m/m].

    ``dh/dx = k_w N |v_slip| / (H V 2 pi r w)``: the volume worn while the wheel runs one metre
    (``k_w N |v_slip| / (H V)``) divided by the area ``2 pi r w`` of the circumferential band of
    width w it is spread over.

    Parameters
    ----------
    normal_force : float or array_like
        Normal force of the contact N [N].
    sliding_velocity : float or array_like
        Sliding speed in that contact [m/s].
    speed : float or array_like
        Running speed V [m/s], > 0.
    wear_coefficient : float or array_like
        Archard coefficient k_w [-].
    wheel_radius : float
        Radius r of the wheel at the worn band [m].
    band_width : float or array_like
        Width w of the worn band [m], > 0 where material is worn (the patch width across the
        rolling direction, :func:`contact_patch_width`).
    hardness : float, optional
        Hardness H [Pa].

    Returns
    -------
    float or numpy.ndarray
        Wear depth normal to the worn surface per metre of running distance [m/m]; multiply by
        a running distance for a depth, or use :func:`depth_per_10000km`.

    References
    ----------
    .. [1] J. F. Archard, J. Appl. Phys. 24(8), 1953, pp. 981-988.
    """
    _check_positive("speed", speed)
    rate = archard_wear_volume_rate(normal_force, sliding_velocity,
                                    wear_coefficient=wear_coefficient, hardness=hardness)
    return _spread_over_band(np.asarray(rate) / np.asarray(speed, dtype=float),
                             wheel_radius=wheel_radius, band_width=band_width)


def energy_wear_depth_per_distance(t_gamma_index, *, wear_coefficient, friction_coefficient,
                                   wheel_radius, band_width, hardness=WHEEL_STEEL_HARDNESS_PA):
    """Archard's wear depth per metre run expressed through the T-gamma index [m/m].

    ``dh/dx = k_w T gamma / (mu H 2 pi r w)``. Exact Archard for a fully sliding contact
    (friction force ``mu N``, so ``T gamma = mu N v_slip / V``); for a contact in partial slip
    the T-gamma index is the frictional work per metre and the formula is the energy form of the
    wear law with the coefficient ``k_w / (mu H)`` [m^2/N] (Pearce and Sherratt [5]_ take wear
    proportional to T-gamma).

    Parameters
    ----------
    t_gamma_index : float or array_like
        T-gamma of the contact [N] (e.g. the table column ``ws{i}.{side}.flange_wear_index``),
        >= 0.
    wear_coefficient : float or array_like
        Archard coefficient k_w [-].
    friction_coefficient : float
        Friction coefficient mu [-] used to turn frictional work into Archard's ``N s``, > 0.
    wheel_radius : float
        Wheel radius at the worn band [m].
    band_width : float or array_like
        Width of the worn band [m], > 0 where material is worn.
    hardness : float, optional
        Hardness H [Pa].

    Returns
    -------
    float or numpy.ndarray
        Wear depth per metre of running distance [m/m].

    References
    ----------
    .. [1] J. F. Archard, J. Appl. Phys. 24(8), 1953.
    .. [5] T. G. Pearce, N. D. Sherratt, Wear 144, 1991, pp. 343-351.
    """
    _check_positive("friction_coefficient", friction_coefficient)
    _check_positive("hardness", hardness)
    tg = np.asarray(t_gamma_index, dtype=float)
    _check_non_negative("t_gamma_index", tg)
    volume = np.asarray(wear_coefficient, dtype=float) * tg / (friction_coefficient * hardness)
    return _spread_over_band(volume, wheel_radius=wheel_radius, band_width=band_width)


def archard_map_wear_depth_per_distance(t_gamma_index, normal_force, contact_area, speed, *,
                                        friction_coefficient, wheel_radius, band_width,
                                        hardness=WHEEL_STEEL_HARDNESS_PA,
                                        wear_map=JENDEL_WEAR_MAP):
    """Archard's wear depth per metre run with the coefficient of a wear map, per sample [m/m].

    For each sample the contact is taken as fully sliding: sliding speed
    ``v_slip = V T gamma / (mu N)`` (from ``T gamma = mu N v_slip / V``), contact pressure the
    nominal ``N / A``; ``k_w`` is the map's coefficient there (:func:`jendel_wear_coefficient`)
    and the depth :func:`energy_wear_depth_per_distance`. A sample without contact (``N = 0``
    or ``A = 0``) wears nothing. For a contact in partial slip the sliding speed is
    overestimated, which can move a sample into a higher region of the map.

    Parameters
    ----------
    t_gamma_index : float or array_like
        T-gamma of the contact [N], >= 0.
    normal_force : float or array_like
        Normal force of the contact [N], >= 0.
    contact_area : float or array_like
        Area of the contact patch [m^2], >= 0.
    speed : float or array_like
        Running speed V [m/s], > 0.
    friction_coefficient : float
        Friction coefficient mu [-], > 0.
    wheel_radius : float
        Wheel radius at the worn band [m].
    band_width : float or array_like
        Width of the worn band [m], > 0 where material is worn.
    hardness : float, optional
        Hardness H [Pa] (Archard and the map's seizure boundary).
    wear_map : WearMap, optional
        Coefficients (default :data:`JENDEL_WEAR_MAP`, ranges as quoted from Jendel 2002).

    Returns
    -------
    float or numpy.ndarray
        Wear depth per metre of running distance [m/m].

    References
    ----------
    .. [1] J. F. Archard, J. Appl. Phys. 24(8), 1953.
    .. [2] T. Jendel, Wear 253, 2002, pp. 89-99.
    """
    _check_positive("friction_coefficient", friction_coefficient)
    _check_positive("speed", speed)
    tg, n, area = np.broadcast_arrays(np.asarray(t_gamma_index, dtype=float),
                                      np.asarray(normal_force, dtype=float),
                                      np.asarray(contact_area, dtype=float))
    for name, value in (("t_gamma_index", tg), ("normal_force", n), ("contact_area", area)):
        _check_non_negative(name, value)
    touching = (n > 0.0) & (area > 0.0)
    v = np.broadcast_to(np.asarray(speed, dtype=float), tg.shape)
    slip = np.zeros(tg.shape)
    pressure = np.zeros(tg.shape)
    slip[touching] = v[touching] * tg[touching] / (friction_coefficient * n[touching])
    pressure[touching] = n[touching] / area[touching]
    k = np.where(touching, jendel_wear_coefficient(slip, pressure, hardness=hardness,
                                                   wear_map=wear_map), 0.0)
    return energy_wear_depth_per_distance(np.where(touching, tg, 0.0), wear_coefficient=k,
                                          friction_coefficient=friction_coefficient,
                                          wheel_radius=wheel_radius, band_width=band_width,
                                          hardness=hardness)
