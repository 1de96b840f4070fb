"""A wheel and a rail profile placed on the track and interpolated: :class:`ContactPair`,
built by :func:`contact_pair` (gauge point, flange back spacing, rail inclination, searchable
part of the rail head), and the one-line :class:`PairError` of a pair that cannot be placed."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import CubicSpline

from contact.profiles import Profile, incline_profile


#: Rail surface steeper than this is not searched (vertical head sides) [-] (tan 85 deg).
_MAX_RAIL_SLOPE = math.tan(math.radians(85.0))


class PairError(ValueError):
    """A wheel and rail profile that cannot be placed on the track (one-line message).

    ``parameters`` names the arguments of :func:`contact_pair` concerned (``"wheel"`` and
    ``"rail"`` for the profiles), so that a caller can name its own keys.
    """

    def __init__(self, message: str, *, parameters: tuple[str, ...] = ()) -> None:
        super().__init__(message)
        self.parameters = tuple(parameters)


@dataclass(frozen=True)
class ContactPair:
    """A wheel and rail profile placed on a track: the prepared, interpolated geometry.

    Built by :func:`contact_pair`. ``wheel_offset`` [m] is the distance from the wheelset
    centre to each wheel's profile origin (tape circle), ``rail_offset`` [m] from the track
    centre to each rail's profile origin (its top, after inclination).
    """

    wheel: Profile
    rail: Profile
    track_gauge: float
    gauge_height: float
    rail_inclination: float
    flange_back_spacing: float
    nominal_radius: float
    wheel_offset: float
    rail_offset: float
    wheel_spline: CubicSpline = field(repr=False)
    rail_spline: CubicSpline = field(repr=False)
    rail_range: tuple[float, float]
    wheel_samples: np.ndarray = field(repr=False)
    rail_points: tuple[np.ndarray, np.ndarray] = field(repr=False)

    def rail_height(self, u: ArrayLike) -> np.ndarray:
        """Height of the rail surface above its top at profile coordinate u [m] (<= 0)."""
        return -self.rail_spline(u)


def contact_pair(wheel: Profile, rail: Profile, *, track_gauge: float, gauge_height: float,
                 rail_inclination: float, flange_back_spacing: float, nominal_radius: float,
                 sample_step_m: float = 5.0e-5) -> ContactPair:
    """Place a wheel and a rail profile on the track and interpolate them.

    Parameters
    ----------
    wheel, rail : Profile
        Wheel (``kind == "wheel"``) and rail profiles (:mod:`contact.profiles`).
    track_gauge : float
        Distance between the gauge points of the two rails [m] (e.g. 1.435).
    gauge_height : float
        Depth below the rail top at which the gauge is measured [m] (e.g. 0.014): the gauge
        point is the innermost point of the head between the top and this depth.
    rail_inclination : float
        Inclination of the rails towards the track centre [-] (e.g. 1/40); the part not
        already in the rail profile's points (``rail.inclination``) is applied here.
    flange_back_spacing : float
        Distance between the flange backs (inner faces) of the two wheels [m] (e.g. 1.360).
    nominal_radius : float
        Rolling radius r0 at the wheel profile's origin [m].
    sample_step_m : float
        Spacing of the wheel points of the coarse gap search [m].

    Returns
    -------
    ContactPair

    Raises
    ------
    ValueError
        Wrong profile kinds, a rail profile without a gauge point at ``gauge_height``, or
        non-positive dimensions.
    """
    if wheel.kind != "wheel" or rail.kind != "rail":
        raise PairError("contact_pair needs a wheel and a rail profile",
                        parameters=("wheel", "rail"))
    for name, value in (("track_gauge", track_gauge), ("flange_back_spacing",
                        flange_back_spacing), ("nominal_radius", nominal_radius),
                        ("gauge_height", gauge_height)):
        if not value > 0.0:
            raise PairError(f"{name} must be positive, got {value!r} [m]", parameters=(name,))
    yw, zw = wheel.arrays()
    wheel_spline = CubicSpline(yw, zw)
    yr, zr = rail.arrays()
    yr, zr = incline_profile(yr, zr, rail_inclination - rail.inclination)
    top = int(np.argmin(zr))
    zr = zr - zr[top]
    yr = yr - yr[top]
    # the searchable part of the head: y increasing and not steeper than 85 deg, around the top
    dy = np.diff(yr)
    ok = (dy > 0.0) & (np.abs(np.diff(zr)) < _MAX_RAIL_SLOPE * np.where(dy > 0.0, dy, 1.0))
    lo = top
    while lo > 0 and ok[lo - 1]:
        lo -= 1
    hi = top
    while hi < len(ok) and ok[hi]:
        hi += 1
    rail_spline = CubicSpline(yr[lo:hi + 1], zr[lo:hi + 1])
    # gauge point: innermost point of the head from the top down to gauge_height
    gauge_side = np.arange(top + 1)
    above = gauge_side[zr[:top + 1] <= gauge_height]
    first = int(above.min())
    u_gauge = float(yr[first])
    if first > 0:
        # interpolate where the gauge side crosses the gauge height
        y0, z0, y1, z1 = yr[first - 1], zr[first - 1], yr[first], zr[first]
        u_gauge = float(y0 + (gauge_height - z0) * (y1 - y0) / (z1 - z0))
    else:
        raise PairError(f"rail profile {rail.name!r} does not reach {gauge_height * 1e3:g} mm "
                        f"below its top on the gauge side (it reaches "
                        f"{float(zr[0]) * 1e3:.4g} mm): expected a gauge height up to that "
                        "depth or a deeper rail profile", parameters=("gauge_height", "rail"))
    u_gauge = min(u_gauge, float(yr[above].min()))
    rail_offset = 0.5 * track_gauge - u_gauge
    wheel_offset = 0.5 * flange_back_spacing - wheel.flange_back_y
    n = max(int((yw[-1] - yw[0]) / sample_step_m), 16)
    samples = np.linspace(yw[0], yw[-1], n + 1)
    return ContactPair(wheel, rail, float(track_gauge), float(gauge_height),
                       float(rail_inclination), float(flange_back_spacing),
                       float(nominal_radius), float(wheel_offset), float(rail_offset),
                       wheel_spline, rail_spline, (float(yr[lo]), float(yr[hi])), samples,
                       (yr, zr))
