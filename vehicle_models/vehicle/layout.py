"""Where the bodies of a vehicle sit, and what static load each suspension stage carries.

Pure geometry and statics of a resolved vehicle parameter set (see :mod:`studies.schema`); no
Exudyn. Positions are in the vehicle's own frame at rest on straight track: x forward from the
car-body centre [m], y to the left [m], z up from the top of rail [m].
"""

from __future__ import annotations

from dataclasses import dataclass

from track.kinematics import GRAVITY


@dataclass(frozen=True)
class Layout:
    """Stations of the bodies of a vehicle (front first).

    Attributes
    ----------
    bogie_x : tuple of float
        Longitudinal position of each bogie centre [m], front bogie first.
    wheelset_x : tuple of float
        Longitudinal position of each wheelset [m], counted from the front.
    wheelset_bogie : tuple of int
        Index of the bogie each wheelset belongs to.
    total_mass : float
        Mass of the whole vehicle, wheelsets included [kg].
    static_wheel_load : float
        Static vertical load of one wheel on its rail [N] (symmetric vehicle).
    primary_load : float
        Static vertical load carried by one axlebox spring [N].
    secondary_load : float
        Static vertical load carried by one body support [N].
    """

    bogie_x: tuple[float, ...]
    wheelset_x: tuple[float, ...]
    wheelset_bogie: tuple[int, ...]
    total_mass: float
    static_wheel_load: float
    primary_load: float
    secondary_load: float


def vehicle_layout(vehicle: dict) -> Layout:
    """Layout of a resolved vehicle set (``layout: vehicle`` or ``single_wheelset``).

    Bogies are spaced evenly between ``+semi_distance`` and ``-semi_distance``; the wheelsets of a
    two-axle bogie at ``+-semi_wheelbase`` from its centre, those of a three-axle bogie at
    ``+semi_wheelbase, 0, -semi_wheelbase``. The static loads assume a body centre of mass midway
    between the bogies and equal spring stiffnesses, as in seed 000.

    Parameters
    ----------
    vehicle : dict
        Resolved vehicle parameters.

    Returns
    -------
    Layout
    """
    wheelset_mass = vehicle["wheelset"]["mass"]
    if vehicle.get("layout", "vehicle") == "single_wheelset":
        axle_load = vehicle["single_wheelset"]["axle_load"]
        return Layout(bogie_x=(), wheelset_x=(0.0,), wheelset_bogie=(-1,), total_mass=axle_load,
                      static_wheel_load=0.5 * axle_load * GRAVITY,
                      primary_load=0.5 * (axle_load - wheelset_mass) * GRAVITY,
                      secondary_load=0.0)
    bogies = vehicle["bogies"]
    count = int(bogies["count"])
    half = bogies["semi_distance"]
    bogie_x = tuple(half - 2.0 * half * i / (count - 1) for i in range(count)) if count > 1 \
        else (0.0,)
    a = bogies["semi_wheelbase"]
    offsets = (a, -a) if int(bogies["wheelsets_per_bogie"]) == 2 else (a, 0.0, -a)
    wheelset_x = tuple(xb + dx for xb in bogie_x for dx in offsets)
    wheelset_bogie = tuple(i for i in range(count) for _ in offsets)
    n_ws = len(wheelset_x)
    body = vehicle["car_body"]["mass"]
    frame = vehicle["bogie_frame"]["mass"]
    total = body + count * frame + n_ws * wheelset_mass
    return Layout(bogie_x=bogie_x, wheelset_x=wheelset_x, wheelset_bogie=wheelset_bogie,
                  total_mass=total, static_wheel_load=0.5 * total * GRAVITY / n_ws,
                  primary_load=0.5 * (body + count * frame) * GRAVITY / n_ws,
                  secondary_load=0.5 * body * GRAVITY / count)
