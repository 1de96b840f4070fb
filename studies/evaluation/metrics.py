"""Scalar indicators of a run, computed from its time-series table (no physics laws here).

A table is a dict of equal-length numpy arrays with the columns of
:mod:`vehicle_models.run.recording`.
"""

from __future__ import annotations

import math
import re

import numpy as np

from contact.wear import (
    USFD_REGIMES,
    WHEEL_STEEL_DENSITY,
    archard_map_wear_depth_per_distance,
    contact_patch_width,
    depth_per_10000km,
    distance_average,
    relative_flange_wear,
    usfd_wear_depth_per_distance,
    usfd_wear_regime,
)

SIDE_SIGN = {"left": 1.0, "right": -1.0}

#: Minimum share of the static wheel load for a derailment quotient to be counted [-].
MIN_LOAD_SHARE = 0.1


def wheelset_names(table: dict) -> list[str]:
    """``ws1``, ``ws2``, ... present in a table, front first."""
    names = {m.group(1) for key in table for m in [re.match(r"(ws\d+)\.y$", key)] if m}
    return sorted(names, key=lambda n: int(n[2:]))


def derailment_quotients(table: dict, wheelset: str, side: str, *,
                         static_wheel_load: float) -> np.ndarray:
    """Flange-climbing quotient Y/Q of one wheel over time [-].

    Y is the lateral force of the rail on the wheel counted positive when it pushes the flange
    away from its rail (towards the track centre), so that flanging gives a positive quotient.
    Samples with Q below ``MIN_LOAD_SHARE`` of the static wheel load give 0.
    """
    y = table[f"{wheelset}.{side}.Y"]
    q = table[f"{wheelset}.{side}.Q"]
    quotient = np.zeros_like(y)
    loaded = q > MIN_LOAD_SHARE * static_wheel_load
    quotient[loaded] = -SIDE_SIGN[side] * y[loaded] / q[loaded]
    return quotient


def steady_curve_mask(table: dict) -> np.ndarray:
    """Samples in the second half of the body's stay on the circular arc of largest curvature.

    Empty (all False) on straight track. The first half of the arc is left out so that
    transients of the transition have decayed.
    """
    curvature = np.abs(table["track.curvature"])
    mask = np.zeros(len(curvature), dtype=bool)
    if len(curvature) == 0 or curvature.max() <= 0.0:
        return mask
    on_arc = np.isclose(curvature, curvature.max(), rtol=1e-9, atol=0.0)
    indices = np.flatnonzero(on_arc)
    if len(indices) < 2:
        return mask
    first, last = indices[0], indices[-1]
    mask[(first + last) // 2: last + 1] = on_arc[(first + last) // 2: last + 1]
    return mask


def _finite_max(values) -> float | None:
    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values)]
    return float(values.max()) if values.size else None


def summary_indicators(table: dict, *, static_wheel_load: float) -> dict:
    """Maxima over the whole run and steady-curving means.

    Returns
    -------
    dict
        ``max_flange_force_N``, ``max_Y_over_Q``, ``max_rail_lateral_deflection_m``,
        ``steady_body_lateral_acceleration_mps2`` (None on straight track or for a single
        wheelset), ``steady_curving`` (per wheelset means over the steady window: lateral
        displacement, angle of attack, outer flange force, outer rail deflection), and the speed
        held (``mean_speed_mps``, ``max_speed_deviation``, relative).
    """
    names = wheelset_names(table)
    flange, quotient, deflection = [], [], []
    for ws in names:
        for side in SIDE_SIGN:
            flange.append(table[f"{ws}.{side}.flange"])
            deflection.append(table[f"{ws}.{side}.rail_deflection"])
            quotient.append(derailment_quotients(table, ws, side,
                                                 static_wheel_load=static_wheel_load))
    mask = steady_curve_mask(table)
    speed = table["speed"]
    out = {
        "max_flange_force_N": _finite_max(np.concatenate(flange)) if flange else None,
        "max_Y_over_Q": _finite_max(np.concatenate(quotient)) if quotient else None,
        "max_rail_lateral_deflection_m": (_finite_max(np.concatenate(deflection))
                                          if deflection else None),
        "steady_body_lateral_acceleration_mps2": None,
        "mean_speed_mps": float(np.mean(speed)) if len(speed) else None,
        "steady_curving": None,
    }
    if len(speed):
        nominal = float(np.median(speed))
        out["max_speed_deviation"] = float(np.max(np.abs(speed - nominal)) / nominal)
    if mask.any():
        if "body.a_lat" in table:
            out["steady_body_lateral_acceleration_mps2"] = float(np.mean(table["body.a_lat"][mask]))
        outer = "right" if np.mean(table["track.curvature"][mask]) > 0.0 else "left"
        out["steady_curving"] = {
            "outer_rail": outer,
            "curvature_1pm": float(np.mean(table["track.curvature"][mask])),
            "cant_m": float(np.mean(table["track.cant"][mask])),
            "wheelsets": {
                ws: {
                    "lateral_displacement_m": float(np.mean(table[f"{ws}.y"][mask])),
                    "angle_of_attack_rad": float(np.mean(table[f"{ws}.yaw"][mask])),
                    "outer_flange_force_N": float(np.mean(table[f"{ws}.{outer}.flange"][mask])),
                    "outer_rail_deflection_m": float(np.mean(
                        table[f"{ws}.outer_rail_deflection"][mask])),
                    "max_Y_over_Q": float(max(np.max(derailment_quotients(
                        table, ws, side, static_wheel_load=static_wheel_load)[mask])
                        for side in SIDE_SIGN)),
                }
                for ws in names
            },
            "sum_Y_N": float(np.mean(sum(table[f"{ws}.{side}.Y"][mask] for ws in names
                                         for side in SIDE_SIGN))),
        }
    return {k: (None if isinstance(v, float) and not math.isfinite(v) else v)
            for k, v in out.items()}


def wheelset_acceleration_indicators(table: dict, *, settle_s: float = 0.5) -> dict:
    """Largest and RMS wheelset accelerations, lateral and vertical (seed 001 Pic. 7).

    Taken over the samples after ``settle_s`` (the start-up transient; all samples if the run
    is shorter), from the ``ws{i}.a_lat`` and ``ws{i}.a_vert`` columns (accelerations of the
    wheelset centres along the track's lateral and normal axes). They are only as fine as the
    recorded series: sample at the time step (``output_step_s``) to catch the peaks.

    Returns
    -------
    dict
        ``wheelset_lateral_acceleration_max_mps2`` and ``..._rms_mps2`` (largest over the
        wheelsets of the peak ``|a|`` and of the RMS), the same for ``vertical``, and
        ``wheelset_accelerations`` per wheelset; None values for a table without wheelsets.
    """
    names = wheelset_names(table)
    t = table["t"]
    mask = t >= settle_s if np.any(t >= settle_s) else np.ones(len(t), bool)
    out: dict = {"wheelset_accelerations": {}}
    for direction, column in (("lateral", "a_lat"), ("vertical", "a_vert")):
        peaks, rms = [], []
        for ws in names:
            a = np.asarray(table[f"{ws}.{column}"])[mask]
            peaks.append(float(np.max(np.abs(a))) if len(a) else math.nan)
            rms.append(float(np.sqrt(np.mean(a * a))) if len(a) else math.nan)
            out["wheelset_accelerations"].setdefault(ws, {}).update(
                {f"{direction}_max_mps2": peaks[-1], f"{direction}_rms_mps2": rms[-1]})
        out[f"wheelset_{direction}_acceleration_max_mps2"] = _finite_max(peaks) if peaks else None
        out[f"wheelset_{direction}_acceleration_rms_mps2"] = _finite_max(rms) if rms else None
    return out


#: Wear laws :func:`wear_indicators` can apply (the track's ``contact.wear_law``).
WEAR_LAWS = ("usfd", "archard_jendel")


def _contact_depth_per_distance(law: str, t_gamma, normal_force, area, speed, *, band_width,
                                wheel_radius: float, friction_coefficient: float,
                                hardness: float):
    """Wear depth per metre of one contact at every sample, by the chosen published law."""
    if law == "usfd":
        return usfd_wear_depth_per_distance(t_gamma, area, wheel_radius=wheel_radius,
                                            band_width=band_width)
    return archard_map_wear_depth_per_distance(t_gamma, normal_force, area, speed,
                                               friction_coefficient=friction_coefficient,
                                               wheel_radius=wheel_radius,
                                               band_width=band_width, hardness=hardness)


def _mean_in_contact(values, area, speed, time) -> float | None:
    """Distance mean of ``values`` over the samples with a contact patch (``area > 0``)."""
    touching = (np.asarray(area) > 0.0).astype(float)
    share = distance_average(touching, speed, time=time)
    if share <= 0.0:
        return None
    return distance_average(np.asarray(values) * touching, speed, time=time) / share


def wear_indicators(table: dict, *, wheel_radius: float, tread_ellipse_ratio: float,
                    flange_ellipse_ratio: float, law: str = "usfd",
                    friction_coefficient: float, hardness: float,
                    flange_radius: float | None = None) -> dict:
    """Flange and tread wear of the leading wheelset's outer wheel, by a published wear law.

    The law (``usfd``: the USFD T-gamma/A function; ``archard_jendel``: Archard with the Jendel
    map, :mod:`contact.wear`) is applied to every sample of the steady window of the circular
    curve (:func:`steady_curve_mask`) - the flange contact with ``flange_wear_index``,
    ``flange_normal_force`` and ``flange_contact_area``, the tread contact with ``wear_index``
    minus ``flange_wear_index``, ``contact_area`` and, for Archard, ``Q`` as its normal force
    (the table has no tread normal force; ``Q`` includes the flange's share normal to the
    track plane) - and the depths per
    metre are averaged over the distance run (the wear the wheel would get running 10 000 km
    in this curve; a sample without contact wears nothing). The mass is spread over the width of
    the contact patch across the rolling direction (:func:`contact.wear.contact_patch_width`,
    from the area and the ellipse's a/b), on the circumference of the worn radius. No
    coefficient is fitted to a result: ``relative_flange_wear`` is the depth per 10 000 km over
    the seed's statistical 1 mm (seed 000 section 5.2).

    Parameters
    ----------
    table : dict
        Time-series table (columns of :mod:`vehicle_models.run.recording`).
    wheel_radius : float
        Radius of the worn circumference of the tread [m] (the rolling radius).
    flange_radius : float, optional
        Radius of the worn circumference of the flange [m] (where the flange contact sits;
        default ``wheel_radius``).
    tread_ellipse_ratio, flange_ellipse_ratio : float
        Semi-axis ratio a/b [-] of the tread and the flange contact ellipse.
    law : str
        One of :data:`WEAR_LAWS`.
    friction_coefficient : float
        Friction coefficient [-] (Archard: sliding speed from T-gamma).
    hardness : float
        Wheel hardness [Pa] (Archard).

    Returns
    -------
    dict
        ``max_wear_index_N`` (largest T-gamma of any wheel and sample), ``wear_law``, and, in a
        curve, ``flange_wear_depth_per_10000km_m``, ``tread_wear_depth_per_10000km_m``,
        ``relative_flange_wear``, ``flange_wear_band_width_m`` and ``tread_wear_band_width_m``
        (distance means over the samples in contact), ``flange_wear_mass_per_10000km_kg`` and
        ``tread_wear_mass_per_10000km_kg`` (the worn mass, independent of the band width),
        ``flange_power_density_N_per_mm2``
        (distance mean of T-gamma/A of the flange while in contact) and
        ``flange_wear_regime_share`` (share of the distance in each USFD regime); None values
        on straight track or when the table lacks the contact-area columns.
    """
    if law not in WEAR_LAWS:
        raise ValueError(f"wear law {law!r}: expected one of {', '.join(WEAR_LAWS)}")
    names = wheelset_names(table)
    keys = [f"{ws}.{side}.wear_index" for ws in names for side in SIDE_SIGN]
    out = {"max_wear_index_N": _finite_max(np.concatenate([table[k] for k in keys]))
           if keys else None, "wear_law": law,
           "flange_wear_depth_per_10000km_m": None, "tread_wear_depth_per_10000km_m": None,
           "relative_flange_wear": None, "flange_wear_band_width_m": None,
           "tread_wear_band_width_m": None, "flange_power_density_N_per_mm2": None,
           "flange_wear_mass_per_10000km_kg": None, "tread_wear_mass_per_10000km_kg": None,
           "flange_wear_regime_share": None}
    mask = steady_curve_mask(table)
    if not mask.any() or not names:
        return out
    outer = "right" if np.mean(table["track.curvature"][mask]) > 0.0 else "left"
    wheel = f"{names[0]}.{outer}"
    needed = [f"{wheel}.{c}" for c in ("flange_normal_force", "contact_area",
                                       "flange_contact_area")]
    if any(c not in table for c in needed):
        return out
    speed, time = table["speed"][mask], table["t"][mask]
    flange_tg = np.asarray(table[f"{wheel}.flange_wear_index"][mask], dtype=float)
    contacts = {
        "flange": (flange_tg, table[f"{wheel}.flange_normal_force"][mask],
                   table[f"{wheel}.flange_contact_area"][mask], flange_ellipse_ratio,
                   wheel_radius if flange_radius is None else flange_radius),
        "tread": (np.maximum(np.asarray(table[f"{wheel}.wear_index"][mask], dtype=float)
                             - flange_tg, 0.0),
                  table[f"{wheel}.Q"][mask], table[f"{wheel}.contact_area"][mask],
                  tread_ellipse_ratio, wheel_radius),
    }
    for name, (tg, force, area, ratio, radius) in contacts.items():
        area = np.asarray(area, dtype=float)
        width = contact_patch_width(area, ratio)
        rate = _contact_depth_per_distance(law, tg, np.asarray(force, dtype=float), area,
                                           speed, band_width=width, wheel_radius=radius,
                                           friction_coefficient=friction_coefficient,
                                           hardness=hardness)
        depth = float(depth_per_10000km(distance_average(rate, speed, time=time)))
        out[f"{name}_wear_depth_per_10000km_m"] = depth
        out[f"{name}_wear_band_width_m"] = _mean_in_contact(width, area, speed, time)
        mass = np.asarray(rate) * WHEEL_STEEL_DENSITY * 2.0 * math.pi * radius * width
        out[f"{name}_wear_mass_per_10000km_kg"] = float(depth_per_10000km(
            distance_average(mass, speed, time=time)))
    out["relative_flange_wear"] = float(relative_flange_wear(
        out["flange_wear_depth_per_10000km_m"]))
    tg, _, area, _, _ = contacts["flange"]
    area = np.asarray(area, dtype=float)
    density = np.divide(tg, area * 1.0e6, out=np.zeros_like(tg), where=area > 0.0)
    out["flange_power_density_N_per_mm2"] = _mean_in_contact(density, area, speed, time)
    regime = np.asarray(usfd_wear_regime(tg, area))
    out["flange_wear_regime_share"] = {
        label: distance_average((regime == code).astype(float), speed, time=time)
        for code, label in enumerate(USFD_REGIMES)}
    return out
