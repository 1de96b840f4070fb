"""Service checks of a placed profile pair: flange thickness at the gauge height, flange
clearance of the centred wheelset, the flange back spacing's service limits by track gauge
(EN 15313, UIC 510-2, PTE), the least flange clearance in service, and a wheel off its rail."""

from __future__ import annotations

import math

import numpy as np

from contact.contact_geometry.pair import ContactPair
from contact.contact_geometry.search import _SIDES, _gaps
from contact.profiles import Profile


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
