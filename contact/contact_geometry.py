"""Rigid wheel-rail contact geometry of a wheelset on two rails from real profiles.

For a profile pair, gauge, rail inclination, flange back spacing and nominal rolling radius,
:func:`contact_table` shifts a rigid wheelset laterally over the track (default +-15 mm in
0.05 mm steps), solves its roll angle and height so that both wheels touch their rails, and
finds every contact point on either side: the local minima of the vertical gap between wheel
and rail that are closed within ``contact_tolerance_m`` (tread and flange: two-point contact).
Each contact point has its rolling radius, contact angle, lateral positions on wheel and rail,
principal curvatures, Hertz ellipse shape and Kalker coefficients.

Axes (cross-section of the track, looking in the running direction)
------------------------------------------------------------------
``Y`` lateral, positive to the **left**; ``Z`` up; the track centre at ``Y = 0``, the rail
tops at ``Z = 0``. The lateral shift ``y`` of the wheelset is positive to the left, its roll
``phi`` positive when the left wheel rises (rotation about the running direction). Profile
coordinates (:mod:`contact.profiles`) are mirrored onto the right side: for both wheels and
rails ``u`` is measured towards the field side. The left rail's gauge point (the innermost
point of its head within ``gauge_height`` below its top) is at ``Y = +gauge/2``, the right
one's at ``-gauge/2``; the flange backs at ``+-flange_back_spacing/2`` of the wheelset centre.

* ``contact_angle`` [rad]: angle of the common tangent at the contact to the track plane,
  positive when the rail surface rises towards the field side (the normal force pushes the
  wheel towards the track centre): ``+atan(1/40)`` on a new 1:40 tread, about 1.2 rad on a
  70 deg flange. ``wheel_contact_angle`` is the same angle measured against the wheelset
  axle (``contact_angle = wheel_contact_angle + side * roll`` to first order).
* curvatures [1/m], positive when the surface is convex towards the other body: wheel
  transverse ``-z_w''/(1 + z_w'^2)^1.5``, rail transverse ``z_r''/(1 + z_r'^2)^1.5`` (profile
  ``z`` down), wheel longitudinal ``cos(wheel_contact_angle) / r`` (Meusnier), rail
  longitudinal 0.

The interpolated table (:class:`ContactTable`) is C1 in ``y`` (monotone piecewise cubic
Hermite, PCHIP: no overshoot at the jumps of rigid contact, which become a ramp over one grid
step) and is evaluated from plain floats with flat coefficient lists.

References
----------
.. [1] J. J. Kalker, *Three-dimensional elastic bodies in rolling contact*, Kluwer, 1990
   (creep coefficients, Table E.3 via :func:`contact.creep.kalker_coefficients`).
.. [2] K. L. Johnson, *Contact Mechanics*, Cambridge University Press, 1985, chapter 4
   (Hertz ellipse, :func:`contact.hertz.hertz_contact_ellipse`).
.. [3] S. Iwnicki (ed.), *Handbook of Railway Vehicle Dynamics*, CRC Press, 2006, chapter 3
   (wheel-rail contact geometry: rigid contact search with the roll solved, two-point
   contact, rolling radius difference).
.. [4] F. N. Fritsch, R. E. Carlson, "Monotone piecewise cubic interpolation", SIAM J. Numer.
   Anal. 17 (1980) 238-246 (the PCHIP interpolant).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import CubicSpline, PchipInterpolator

from contact.creep import MAX_SEMI_AXIS_RATIO, MIN_SEMI_AXIS_RATIO, kalker_coefficients
from contact.geometry import conical_rolling_radii, tread_contact_angle
from contact.hertz import hertz_contact_ellipse
from contact.profiles import Profile, incline_profile

__all__ = [
    "BACK_SPACING_LIMITS_M",
    "MIN_FLANGE_CLEARANCE_M",
    "ContactPair",
    "PairError",
    "back_spacing_limits",
    "flange_clearance",
    "flange_thickness",
    "off_rail_side",
    "ContactPoint",
    "ContactTable",
    "WheelsetPosition",
    "contact_pair",
    "conical_table",
    "contact_table",
    "solve_position",
    "wheelset_position",
    "FLANGE_ANGLE_RAD",
    "PATCH_SLOTS",
]

#: A contact point whose angle exceeds this is a flange contact [rad] (45 deg).
FLANGE_ANGLE_RAD = math.pi / 4.0
#: Contact points kept per wheel (the closest ones), ordered from the field side to the flange.
PATCH_SLOTS = 3
#: Rail surface steeper than this is not searched (vertical head sides) [-] (tan 85 deg).
_MAX_RAIL_SLOPE = math.tan(math.radians(85.0))
#: Local gap minima further than this above the lowest are not followed [m].
_CANDIDATE_WINDOW = 2.0e-3
#: Wheel positions of two contact points closer than this are the same point [m].
_SAME_POINT = 0.5e-3
_SIDES = (1, -1)   # left, right
_SIDE_NAMES = {1: "left", -1: "right"}

#: Service limits of the flange back spacing [m] by nominal track gauge [m]: standard gauge
#: 1357-1363 mm (EN 15313, UIC 510-2: 1360 +3/-3 mm); 1520 mm gauge 1437-1443 mm (1440 +-3 mm,
#: the Rules of Technical Operation of the 1520 mm railways, PTE, for speeds up to 120 km/h).
#: Other gauges: :func:`back_spacing_limits` shifts the standard gauge's limits by the gauge
#: difference (an estimate, said so in its reason).
BACK_SPACING_LIMITS_M = {1.435: (1.357, 1.363), 1.520: (1.437, 1.443)}
#: A nominal gauge's limits apply to tracks within this of it [m] (gauge widening in curves).
_GAUGE_FAMILY_M = 0.035
#: Least flange clearance per side of a centred wheelset in service [m]: about 2 mm, the
#: largest flange outer distance SR of EN 15313 (1426 mm for 1435 mm gauge) on the narrowest
#: track gauge in service (1430 mm, EN 13848-5); less leaves no play before the flanges.
MIN_FLANGE_CLEARANCE_M = 2.0e-3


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


def flange_thickness(wheel: Profile, height: float) -> float:
    """Lateral distance [m] from a wheel's flange back to its flange's front face at
    ``height`` [m] above the tape circle (radius increase ``z = height``, e.g. the gauge
    height: 14 mm); NaN for a wheel whose flange is lower."""
    y, z = wheel.arrays()
    crest = int(np.argmax(z))
    below = np.nonzero(z[crest:] < height)[0]
    if z[crest] < height or below.size == 0:
        return math.nan
    j = crest + int(below[0])
    y0, z0, y1, z1 = y[j - 1], z[j - 1], y[j], z[j]
    return float(y0 + (height - z0) * (y1 - y0) / (z1 - z0) - wheel.flange_back_y)


def flange_clearance(pair: ContactPair) -> float:
    """Lateral play [m] of each flange of the centred wheelset before it meets its rail's gauge
    face, at the gauge height: ``(gauge - flange_back_spacing) / 2 - flange thickness`` (S1002
    on UIC60, 1435 and 1360 mm: about 6.6 mm); negative when the flanges are wider than the
    gauge, NaN for a wheel without a flange that high."""
    thickness = flange_thickness(pair.wheel, pair.gauge_height)
    return 0.5 * (pair.track_gauge - pair.flange_back_spacing) - thickness


def back_spacing_limits(track_gauge: float) -> tuple[float, float, str]:
    """Service limits ``(low, high)`` [m] of the flange back spacing on a track gauge [m] and
    where they come from (:data:`BACK_SPACING_LIMITS_M`; other gauges: the standard gauge's
    limits shifted by the gauge difference)."""
    for nominal, (low, high) in BACK_SPACING_LIMITS_M.items():
        if abs(track_gauge - nominal) <= _GAUGE_FAMILY_M:
            return low, high, f"service limits for the {nominal * 1e3:.0f} mm gauge"
    low, high = BACK_SPACING_LIMITS_M[1.435]
    shift = track_gauge - 1.435
    return (low + shift, high + shift,
            "the 1435 mm gauge's service limits shifted by the gauge difference")


def off_rail_side(pair: ContactPair, shift: float = 0.0) -> int | None:
    """The side (+1 left, -1 right) of a wheel that has no point above its rail's head with
    the wheelset at ``shift`` [m] and no roll, or ``None`` when both wheels are on their
    rails."""
    for side in _SIDES:
        gap, _ = _gaps(pair, side, shift, 0.0, pair.wheel_samples)
        if not np.isfinite(gap).any():
            return side
    return None


@dataclass(frozen=True)
class ContactPoint:
    """One contact point of one wheel (SI units; angles and curvatures as in the module doc).

    ``separation`` [m] is its vertical gap above the closest point of that wheel (0 for the
    point that touches; at most the contact tolerance for the others).
    """

    side: int
    separation: float
    wheel_lateral: float
    rail_lateral: float
    rolling_radius: float
    contact_angle: float
    wheel_contact_angle: float
    track_lateral: float
    track_vertical: float
    wheel_longitudinal_curvature: float
    wheel_transverse_curvature: float
    rail_transverse_curvature: float
    a_over_b: float
    hertz_a: float
    hertz_b: float
    c11: float
    c22: float
    c23: float


@dataclass(frozen=True)
class WheelsetPosition:
    """The solved position of the rigid wheelset at one lateral shift, with its contacts."""

    lateral_shift: float
    roll: float
    vertical: float
    contacts: dict  # side (+1 left, -1 right) -> list of ContactPoint, field side first

    def main(self, side: int) -> ContactPoint:
        """The most loaded contact of a wheel: the closed one (smallest separation; of two
        closed within 1 nm, the steeper, which carries the lateral load)."""
        pts = self.contacts[side]
        best = min(p.separation for p in pts)
        closed = [p for p in pts if p.separation <= best + 1.0e-9]
        return max(closed, key=lambda p: p.contact_angle)


def _gaps(pair: ContactPair, side: int, shift: float, roll: float, u: np.ndarray):
    """Vertical gaps [m] of wheel points u (wheelset centre at height 0) and their rail u."""
    c, s = math.cos(roll), math.sin(roll)
    zw = pair.wheel_spline(u)
    yw = side * (pair.wheel_offset + u)
    zwh = -(pair.nominal_radius + zw)
    big_y = shift + c * yw - s * zwh
    big_z = s * yw + c * zwh
    ur = side * big_y - pair.rail_offset
    lo, hi = pair.rail_range
    inside = (ur >= lo) & (ur <= hi)
    gap = np.full(u.shape, np.inf)
    gap[inside] = big_z[inside] + pair.rail_spline(ur[inside])
    return gap, ur


def _refine(pair: ContactPair, side: int, shift: float, roll: float, u: np.ndarray,
            h: float) -> np.ndarray:
    """Newton on d(gap)/du from grid minima u (within +-h), analytic spline derivatives."""
    c, s = math.cos(roll), math.sin(roll)
    lo_u, hi_u = u - h, u + h
    ws = pair.wheel_spline
    rs = pair.rail_spline
    w_lo, w_hi = float(pair.wheel_samples[0]), float(pair.wheel_samples[-1])
    r_lo, r_hi = pair.rail_range
    for _ in range(6):
        z1 = ws(u, 1)
        z2 = ws(u, 2)
        yw = side * (pair.wheel_offset + u)
        zwh = -(pair.nominal_radius + ws(u))
        big_y = shift + c * yw - s * zwh
        ur = np.clip(side * big_y - pair.rail_offset, r_lo, r_hi)
        dy = c * side + s * z1
        dz = s * side - c * z1
        r1 = rs(ur, 1)
        r2 = rs(ur, 2)
        g1 = dz + r1 * side * dy
        g2 = -c * z2 + r2 * dy * dy + r1 * side * s * z2
        step = np.where(g2 > 0.0, g1 / np.where(g2 > 0.0, g2, 1.0), 0.0)
        u = np.clip(u - step, np.maximum(lo_u, w_lo), np.minimum(hi_u, w_hi))
        if np.all(np.abs(step) < 1.0e-12):
            break
    return u


def _minima(pair: ContactPair, side: int, shift: float, roll: float, *,
            window: float = _CANDIDATE_WINDOW):
    """Refined local minima of the gap of one wheel within ``window`` [m] of the lowest:
    (u_wheel, gap), lowest first."""
    u = pair.wheel_samples
    gap, _ = _gaps(pair, side, shift, roll, u)
    finite = np.isfinite(gap)
    if not finite.any():
        raise ValueError(f"the {_SIDE_NAMES[side]} wheel is off its rail at shift "
                         f"{shift * 1e3:.2f} mm")
    inner = (gap[1:-1] <= gap[:-2]) & (gap[1:-1] <= gap[2:]) & finite[1:-1]
    idx = np.nonzero(inner)[0] + 1
    ends = [i for i in (0, len(u) - 1) if finite[i] and
            gap[i] <= gap[1 if i == 0 else i - 1]]
    idx = np.concatenate([idx, np.array(ends, dtype=int)])
    gmin = float(np.min(gap[finite]))
    idx = idx[gap[idx] <= gmin + window]
    h = float(u[1] - u[0])
    uu = _refine(pair, side, shift, roll, u[idx].astype(float), h)
    gg, _ = _gaps(pair, side, shift, roll, uu)
    order = np.argsort(gg)
    uu, gg = uu[order], gg[order]
    keep_u, keep_g = [], []
    for a, b in zip(uu, gg):
        if all(abs(a - k) > _SAME_POINT for k in keep_u):
            keep_u.append(float(a))
            keep_g.append(float(b))
    return keep_u, keep_g


def _zone_minima(pair: ContactPair, side: int, shift: float, roll: float, zone_angle: float):
    """The closest point of the wheel's tread zone (wheel contact angle below ``zone_angle``)
    and of its flange zone (steeper): (u_wheel, gap) each, the lowest first; a zone's point is
    a refined local minimum inside it, or its sample closest to the rail (then on its edge:
    a conformal contact spanning both zones is split there)."""
    u = pair.wheel_samples
    gap, _ = _gaps(pair, side, shift, roll, u)
    steep = np.arctan(-pair.wheel_spline(u, 1)) >= zone_angle
    h = float(u[1] - u[0])
    out = []
    for zone in (~steep, steep):
        g = np.where(zone & np.isfinite(gap), gap, np.inf)
        if not np.isfinite(g).any():
            continue
        i = int(np.argmin(g))
        ui, gi = float(u[i]), float(g[i])
        if 0 < i < len(u) - 1 and zone[i - 1] and zone[i + 1]:  # interior: refine
            ur = _refine(pair, side, shift, roll, np.array([ui]), h)
            gr, _ = _gaps(pair, side, shift, roll, ur)
            if np.isfinite(gr[0]) and gr[0] <= gi:
                ui, gi = float(ur[0]), float(gr[0])
        out.append((ui, gi))
    out.sort(key=lambda p: p[1])
    return [p[0] for p in out], [p[1] for p in out]


def solve_position(pair: ContactPair, shift: float, *, roll_guess: float = 0.0,
                   tolerance: float = 1.0e-11) -> tuple[float, float]:
    """Roll [rad] and height [m] of the wheelset centre at a lateral shift [m].

    Both wheels touch: the lowest gap of the left wheel equals that of the right one
    (secant iteration on the roll, bisection as a fall-back). The height is that of the
    axle centre above the rail tops (``r0`` plus the radius increase at the contact points
    when centred; it grows as a wheel climbs its flange).
    """
    def f(phi):
        _, gl = _minima(pair, 1, shift, phi)
        _, gr = _minima(pair, -1, shift, phi)
        return gl[0] - gr[0], gl[0]

    a, b = roll_guess, roll_guess + 1.0e-4
    fa, _ = f(a)
    fb, gb = f(b)
    for _ in range(40):
        if abs(fb) < tolerance:
            return b, -gb
        if fb == fa:
            break
        c = b - fb * (b - a) / (fb - fa)
        if not abs(c - roll_guess) < 0.05:
            break
        a, fa = b, fb
        b = c
        fb, gb = f(b)
    # bisection on a bracket (f decreases with the roll: the left wheel rises)
    lo, hi = -0.05, 0.05
    flo, _ = f(lo)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        fm, gm = f(mid)
        if abs(fm) < tolerance or hi - lo < 1.0e-14:
            return mid, -gm
        if (fm > 0.0) == (flo > 0.0):
            lo, flo = mid, fm
        else:
            hi = mid
    raise ValueError(f"no roll angle found at shift {shift * 1e3:.3f} mm")


def _point(pair: ContactPair, side: int, shift: float, roll: float, vertical: float,
           u: float, separation: float, young_modulus: float,
           poisson_ratio: float) -> ContactPoint:
    ws, rs = pair.wheel_spline, pair.rail_spline
    c, s = math.cos(roll), math.sin(roll)
    z0, z1, z2 = float(ws(u)), float(ws(u, 1)), float(ws(u, 2))
    yw = side * (pair.wheel_offset + u)
    zwh = -(pair.nominal_radius + z0)
    big_y = shift + c * yw - s * zwh
    big_z = vertical + s * yw + c * zwh
    ur = side * big_y - pair.rail_offset
    r1, r2 = float(rs(ur, 1)), float(rs(ur, 2))
    radius = pair.nominal_radius + z0
    wheel_angle = math.atan(-z1)
    angle = math.atan(-r1)
    k_long = math.cos(wheel_angle) / radius
    k_wheel = -z2 / (1.0 + z1 * z1) ** 1.5
    k_rail = r2 / (1.0 + r1 * r1) ** 1.5
    a_over_b = ha = hb = c11 = c22 = c23 = math.nan
    if k_wheel + k_rail > 0.0:
        try:
            ha, hb = hertz_contact_ellipse(
                1.0, wheel_rolling_radius=1.0 / k_long,
                rail_head_radius=(1.0 / k_rail) if k_rail != 0.0 else math.inf,
                wheel_transverse_radius=(1.0 / k_wheel) if k_wheel != 0.0 else math.inf,
                young_modulus=young_modulus, poisson_ratio=poisson_ratio)
            a_over_b = ha / hb
        except ValueError:
            pass
        if MIN_SEMI_AXIS_RATIO <= a_over_b <= MAX_SEMI_AXIS_RATIO:
            c11, c22, c23 = kalker_coefficients(a_over_b, poisson_ratio)
    return ContactPoint(side, separation, u, ur, radius, angle, wheel_angle, big_y, big_z,
                        k_long, k_wheel, k_rail, a_over_b, ha, hb, c11, c22, c23)


def wheelset_position(pair: ContactPair, shift: float, *, young_modulus: float,
                      poisson_ratio: float, contact_tolerance_m: float = 1.0e-5,
                      roll_guess: float = 0.0,
                      zone_angle: float | None = None) -> WheelsetPosition:
    """Solve the wheelset at one lateral shift and describe all its contact points.

    Parameters
    ----------
    pair : ContactPair
    shift : float
        Lateral shift y of the wheelset [m], positive to the left.
    young_modulus, poisson_ratio : float
        Elastic constants of wheel and rail [Pa], [-] (Hertz semi-axes at 1 N, Kalker).
    contact_tolerance_m : float
        A further local minimum of the gap counts as a contact point when it is closed within
        this [m] (rigid two-point contact; default 10 um).
    roll_guess : float
        Start of the roll iteration [rad].
    zone_angle : float, optional
        Instead of the local minima of the gap, the closest point of each of two zones of
        the wheel: its tread (wheel contact angle below ``zone_angle`` [rad]) and its flange
        (for the elastic contact, where a conformal flange-root contact has one long overlap).

    Returns
    -------
    WheelsetPosition
        Contacts per side (at most :data:`PATCH_SLOTS`, the closest) ordered from the field
        side to the flange; ``hertz_a``/``hertz_b``
        are the semi-axes at a normal force of 1 N [m] (multiply by ``N^(1/3)``).
    """
    roll, vertical = solve_position(pair, shift, roll_guess=roll_guess)
    contacts = {}
    for side in _SIDES:
        if zone_angle is not None:
            us, gs = _zone_minima(pair, side, shift, roll, zone_angle)
        else:
            us, gs = _minima(pair, side, shift, roll,
                             window=max(_CANDIDATE_WINDOW, contact_tolerance_m))
        g0 = gs[0]
        pts = [_point(pair, side, shift, roll, vertical, u, g - g0, young_modulus,
                      poisson_ratio)
               for u, g in zip(us, gs) if g - g0 <= contact_tolerance_m][:PATCH_SLOTS]
        contacts[side] = sorted(pts, key=lambda p: -p.wheel_lateral)
    return WheelsetPosition(shift, roll, vertical, contacts)


#: Quantities of each contact slot in the table, in the ContactPoint's field names.
SLOT_FIELDS = ("separation", "wheel_lateral", "rail_lateral", "rolling_radius",
               "contact_angle", "wheel_contact_angle", "wheel_longitudinal_curvature",
               "wheel_transverse_curvature", "rail_transverse_curvature", "a_over_b",
               "hertz_a", "hertz_b", "c11", "c22", "c23")
#: Interpolated columns of the most loaded contact of each wheel.
MAIN_FIELDS = ("rolling_radius", "contact_angle", "wheel_contact_angle", "wheel_lateral",
               "rail_lateral", "wheel_longitudinal_curvature", "wheel_transverse_curvature",
               "rail_transverse_curvature")


@dataclass
class ContactTable:
    """Contact geometry against the lateral shift, sampled and C1-interpolated.

    Layout
    ------
    ``shifts``: uniform grid ``y_k = y0 + k h`` [m]; ``columns``: name -> list of floats on
    the grid: ``roll_rad``, ``vertical_m``, ``rolling_radius_difference_m`` and, per side
    (``left.`` / ``right.``), ``patches`` (contact points), the most loaded point's
    ``rolling_radius_m``, ``contact_angle_rad``, ``wheel_contact_angle_rad``,
    ``wheel_lateral_m``, ``rail_lateral_m`` and curvatures ``..._curvature_1pm`` [1/m]
    (:data:`MAIN_FIELDS`) and every slot's
    values (``left.slot0.rolling_radius`` ..., slot 0 the field-most point, NaN when absent).
    ``coefficients``: name -> flat list ``[c0, c1, c2, c3] * (n - 1)`` of the PCHIP cubic on
    each interval, ``value = c0 + t (c1 + t (c2 + t c3))`` with ``t = y - y_k``
    (:meth:`evaluate`); interpolated are ``roll_rad``, ``vertical_m``,
    ``rolling_radius_difference_m`` and the main-point columns. ``inputs`` records what the
    table was computed from.
    """

    shifts: list
    columns: dict
    coefficients: dict
    inputs: dict

    @property
    def y0(self) -> float:
        """First shift of the grid [m]."""
        return self.shifts[0]

    @property
    def step(self) -> float:
        """Grid step h [m]."""
        return (self.shifts[-1] - self.shifts[0]) / (len(self.shifts) - 1)

    def evaluate(self, name: str, shift: float, *,
                 derivative: bool = False) -> float | tuple[float, float]:
        """Interpolated value (and d/dy) of a column at a lateral shift (plain floats).

        Outside the grid the end cubic is extrapolated. HOT-ready: one index computation and
        one cubic, no numpy.
        """
        coef = self.coefficients[name]
        n = len(coef) // 4
        k = int((shift - self.shifts[0]) / self.step)
        k = 0 if k < 0 else (n - 1 if k > n - 1 else k)
        t = shift - (self.shifts[0] + k * self.step)
        c0, c1, c2, c3 = coef[4 * k:4 * k + 4]
        value = c0 + t * (c1 + t * (c2 + t * c3))
        if derivative:
            return value, c1 + t * (2.0 * c2 + 3.0 * t * c3)
        return value

    def to_dict(self) -> dict:
        """Plain JSON-serialisable form (NaN stays NaN)."""
        return {"shifts": self.shifts, "columns": self.columns,
                "coefficients": self.coefficients, "inputs": self.inputs}

    @classmethod
    def from_dict(cls, data: dict) -> "ContactTable":
        """Inverse of :meth:`to_dict`."""
        return cls(list(data["shifts"]), dict(data["columns"]), dict(data["coefficients"]),
                   dict(data["inputs"]))

    def column(self, name: str) -> np.ndarray:
        """A sampled column as a float array."""
        return np.asarray(self.columns[name], dtype=float)

    def flange_contact_angle(self, *, beyond_m: float = 1.0e-3) -> float:
        """Steepest contact angle of the main contact point from the flange contact shift
        (:meth:`flange_contact_shift`) to ``beyond_m`` [m] past it, the steeper of the two
        wheels [rad]: the flange angle of the profile pair for Nadal's limit (a rigid table,
        local-minimum slots); NaN without flange contact in the table."""
        y = self.column("lateral_shift_m")
        angles = []
        for side in _SIDES:
            start = self.flange_contact_shift(side)
            if math.isfinite(start):
                inside = (side * y >= side * start) & (side * y <= side * start + beyond_m)
                main = self.column(f"{_SIDE_NAMES[side]}.contact_angle_rad")
                angles.append(float(np.max(main[inside])))
        return max(angles) if angles else math.nan

    # derived events ------------------------------------------------------------------------

    def flange_contact_shift(self, side: int = 1) -> float:
        """Smallest shift towards ``side`` [m] (signed) at which that wheel has a contact
        point steeper than :data:`FLANGE_ANGLE_RAD`; NaN if none in the table."""
        name = _SIDE_NAMES[side]
        y = self.column("lateral_shift_m")
        steep = np.zeros(len(y), dtype=bool)
        for slot in range(PATCH_SLOTS):
            key = f"{name}.slot{slot}.contact_angle"
            if key in self.columns:
                steep |= np.nan_to_num(self.column(key), nan=0.0) > FLANGE_ANGLE_RAD
        order = np.argsort(side * y)
        for k in order:
            if side * y[k] >= 0.0 and steep[k]:
                return float(y[k])
        return math.nan

    def contact_jumps(self, side: int = 1, *, min_jump_m: float = 1.0e-3) -> list[dict]:
        """Jumps of the most loaded contact point of a wheel on its tread and flange, walking
        from the centre towards ``side``: shift before and after [m], wheel positions [m],
        rolling radius difference before and after [m]."""
        name = _SIDE_NAMES[side]
        y = self.column("lateral_shift_m")
        u = self.column(f"{name}.wheel_lateral_m")
        dr = self.column("rolling_radius_difference_m")
        order = [k for k in np.argsort(side * y) if side * y[k] >= 0.0]
        out = []
        for k0, k1 in zip(order[:-1], order[1:]):
            if abs(u[k1] - u[k0]) > min_jump_m:
                out.append({"shift_before_m": float(y[k0]), "shift_after_m": float(y[k1]),
                            "wheel_lateral_before_m": float(u[k0]),
                            "wheel_lateral_after_m": float(u[k1]),
                            "rolling_radius_difference_before_m": float(dr[k0]),
                            "rolling_radius_difference_after_m": float(dr[k1])})
        return out


def _pchip_coefficients(x: np.ndarray, v: np.ndarray) -> list:
    good = np.isfinite(v)
    if good.sum() < 2:
        return [math.nan] * (4 * (len(x) - 1))
    if not good.all():
        v = np.interp(x, x[good], v[good])
    p = PchipInterpolator(x, v)
    c = p.c  # shape (4, n-1), highest power first
    return np.column_stack([c[3], c[2], c[1], c[0]]).ravel().tolist()


def contact_table(pair: ContactPair, *, young_modulus: float, poisson_ratio: float,
                  max_shift_m: float = 0.015, step_m: float = 5.0e-5,
                  contact_tolerance_m: float = 1.0e-5,
                  zone_angle: float | None = None) -> ContactTable:
    """Rigid contact search over the lateral shift: the :class:`ContactTable` of a pair.

    Parameters
    ----------
    pair : ContactPair
    young_modulus, poisson_ratio : float
        Elastic constants [Pa], [-] (Hertz ellipse at 1 N, Kalker coefficients).
    max_shift_m : float
        The shifts run over ``[-max_shift_m, max_shift_m]`` [m].
    step_m : float
        Grid step [m] (``max_shift_m`` should be a multiple).
    contact_tolerance_m : float
        Two-point contact tolerance [m] (:func:`wheelset_position`).
    zone_angle : float, optional
        Candidate points per wheel zone (:func:`wheelset_position`).

    Returns
    -------
    ContactTable
    """
    n_half = int(round(max_shift_m / step_m))
    shifts = np.arange(-n_half, n_half + 1) * step_m
    positions: dict[int, WheelsetPosition] = {}
    for direction in (1, -1):
        guess = 0.0
        for k in range(0, n_half + 1):
            i = n_half + direction * k
            if i in positions:
                guess = positions[i].roll
                continue
            pos = wheelset_position(pair, float(shifts[i]), young_modulus=young_modulus,
                                    poisson_ratio=poisson_ratio,
                                    contact_tolerance_m=contact_tolerance_m, roll_guess=guess,
                                    zone_angle=zone_angle)
            positions[i] = pos
            guess = pos.roll
    rows = [positions[i] for i in range(len(shifts))]
    cols: dict[str, list] = {
        "lateral_shift_m": shifts.tolist(),
        "roll_rad": [p.roll for p in rows],
        "vertical_m": [p.vertical for p in rows],
    }
    interpolated = ["roll_rad", "vertical_m"]
    for side in _SIDES:
        name = _SIDE_NAMES[side]
        mains = [p.main(side) for p in rows]
        cols[f"{name}.patches"] = [len(p.contacts[side]) for p in rows]
        for f in MAIN_FIELDS:
            unit = {"rolling_radius": "_m", "contact_angle": "_rad", "wheel_contact_angle":
                    "_rad", "wheel_lateral": "_m", "rail_lateral": "_m"}.get(f, "_1pm")
            cols[f"{name}.{f}{unit}"] = [getattr(m, f) for m in mains]
            interpolated.append(f"{name}.{f}{unit}")
        for slot in range(PATCH_SLOTS):
            for f in SLOT_FIELDS:
                cols[f"{name}.slot{slot}.{f}"] = [
                    getattr(p.contacts[side][slot], f) if slot < len(p.contacts[side])
                    else math.nan for p in rows]
    cols["rolling_radius_difference_m"] = [
        a - b for a, b in zip(cols["left.rolling_radius_m"], cols["right.rolling_radius_m"])]
    interpolated.append("rolling_radius_difference_m")
    coefficients = {k: _pchip_coefficients(shifts, np.asarray(cols[k], dtype=float))
                    for k in interpolated}
    inputs = {"wheel": pair.wheel.name, "rail": pair.rail.name,
              "track_gauge_m": pair.track_gauge, "gauge_height_m": pair.gauge_height,
              "rail_inclination": pair.rail_inclination,
              "flange_back_spacing_m": pair.flange_back_spacing,
              "nominal_radius_m": pair.nominal_radius,
              "wheel_offset_m": pair.wheel_offset, "rail_offset_m": pair.rail_offset,
              "young_modulus_Pa": young_modulus, "poisson_ratio": poisson_ratio,
              "max_shift_m": max_shift_m, "step_m": step_m,
              "contact_tolerance_m": contact_tolerance_m, "zone_angle_rad": zone_angle}
    return ContactTable(shifts.tolist(), cols, coefficients, inputs)


def conical_table(*, nominal_radius: float, conicity: float, flange_clearance: float,
                  flange_angle: float, max_shift_m: float = 0.015,
                  step_m: float = 5.0e-5) -> ContactTable:
    """The conical contact model (:func:`contact.geometry.conical_rolling_radii`) as a table.

    ``r = r0 +- lambda y``, tread contact angle ``atan(lambda)``, no roll; beyond the flange
    clearance the wheel towards which the wheelset moved has a second (flange) contact point
    at ``flange_angle``, as in the conical model's flange push-out. Only the columns of the
    main contact, the patch counts and slot contact angles are filled (no curvatures).

    Parameters
    ----------
    nominal_radius, conicity, flange_clearance, flange_angle : float
        r0 [m], lambda [-], flange clearance per side [m], flange contact angle [rad].
    max_shift_m, step_m : float
        Grid of shifts [m].

    Returns
    -------
    ContactTable
    """
    n_half = int(round(max_shift_m / step_m))
    shifts = np.arange(-n_half, n_half + 1) * step_m
    radii = [conical_rolling_radii(float(y), nominal_radius=nominal_radius,
                                   conicity=conicity) for y in shifts]
    tread = tread_contact_angle(conicity)
    cols: dict[str, list] = {"lateral_shift_m": shifts.tolist(),
                             "roll_rad": [0.0] * len(shifts), "vertical_m": [0.0] * len(shifts)}
    interpolated = ["roll_rad", "vertical_m"]
    for k, side in enumerate(_SIDES):
        name = _SIDE_NAMES[side]
        flange = [side * y >= flange_clearance for y in shifts]
        cols[f"{name}.patches"] = [2 if f else 1 for f in flange]
        cols[f"{name}.rolling_radius_m"] = [r[k] for r in radii]
        cols[f"{name}.contact_angle_rad"] = [flange_angle if f else tread for f in flange]
        cols[f"{name}.slot0.contact_angle"] = [tread] * len(shifts)
        cols[f"{name}.slot1.contact_angle"] = [flange_angle if f else math.nan for f in flange]
        interpolated += [f"{name}.rolling_radius_m", f"{name}.contact_angle_rad"]
    cols["rolling_radius_difference_m"] = [r[0] - r[1] for r in radii]
    interpolated.append("rolling_radius_difference_m")
    coefficients = {k: _pchip_coefficients(shifts, np.asarray(cols[k], dtype=float))
                    for k in interpolated}
    inputs = {"wheel": "conical", "rail": "conical", "nominal_radius_m": nominal_radius,
              "conicity": conicity, "flange_clearance_m": flange_clearance,
              "flange_angle_rad": flange_angle, "max_shift_m": max_shift_m, "step_m": step_m}
    return ContactTable(shifts.tolist(), cols, coefficients, inputs)
